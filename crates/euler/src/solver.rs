//! The flow solver on one grid: the conservative cell states, the primitive states with two
//! ghost layers, and the finite-volume residual (HLLC fluxes of MUSCL states through every
//! face, the axisymmetric source) with the local time steps (Blazek 2015, sec. 6.1.4).

use crate::gas::{Cons, Prim, add_scaled, spectral_radius, to_cons};
use crate::grid::Grid;
use crate::hllc::hllc;
use crate::muscl::muscl;

/// Flow solver on one grid.
pub(crate) struct Solver<'g> {
    pub(crate) g: &'g Grid,
    /// Conservative cell states, [i * nj + j].
    pub(crate) q: Vec<Cons>,
    /// Primitive states with two ghost layers, [(i+2) * (nj+4) + (j+2)].
    pub(crate) w: Vec<Prim>,
    pub(crate) res: Vec<Cons>,
    pub(crate) dt: Vec<f64>,
    pub(crate) free: Prim,
    /// Wall pressure on each body face from the last residual evaluation.
    pub(crate) p_wall: Vec<f64>,
}

impl<'g> Solver<'g> {
    pub(crate) fn new(g: &'g Grid, free: Prim) -> Self {
        let n = g.ni * g.nj;
        Solver {
            g,
            q: vec![to_cons(&free); n],
            w: vec![free; (g.ni + 4) * (g.nj + 4)],
            res: vec![[0.0; 4]; n],
            dt: vec![0.0; n],
            free,
            p_wall: vec![free[3]; g.ni],
        }
    }

    #[inline]
    pub(crate) fn wi(&self, i: isize, j: isize) -> usize {
        ((i + 2) as usize) * (self.g.nj + 4) + (j + 2) as usize
    }

    /// Residual (net outward flux minus source) into `res`, and the local time steps.
    pub(crate) fn residual(&mut self, second_order: bool, cfl: f64, with_dt: bool) {
        let g = self.g;
        let (ni, nj) = (g.ni, g.nj);
        for r in self.res.iter_mut() {
            *r = [0.0; 4];
        }
        if with_dt {
            for d in self.dt.iter_mut() {
                *d = 0.0;
            }
        }
        let stride = (nj + 4) as isize;
        // i-faces (skip i = 0: on the axis, zero area)
        for i in 1..=ni {
            for j in 0..nj {
                let k = self.wi(i as isize, j as isize) as isize;
                let c1 = &self.w[(k - stride) as usize];
                let c2 = &self.w[k as usize];
                let (wl, wr) = if second_order {
                    muscl(
                        &self.w[(k - 2 * stride) as usize],
                        c1,
                        c2,
                        &self.w[(k + stride) as usize],
                    )
                } else {
                    (*c1, *c2)
                };
                let n = g.fi_n[i * nj + j];
                let a = g.fi_a[i * nj + j];
                let f = hllc(&wl, &wr, n);
                // spectral radius for the time step, from the cell-centre states
                let (lam_l, lam_r) = (spectral_radius(c1, n, a), spectral_radius(c2, n, a));
                let c = (i - 1) * nj + j;
                add_scaled(&mut self.res[c], &f, a);
                if with_dt {
                    self.dt[c] += lam_l;
                }
                if i < ni {
                    let c = i * nj + j;
                    add_scaled(&mut self.res[c], &f, -a);
                    if with_dt {
                        self.dt[c] += lam_r;
                    }
                }
            }
        }
        // j-faces
        for i in 0..ni {
            for j in 0..=nj {
                let k = self.wi(i as isize, j as isize);
                let c1 = &self.w[k - 1];
                let c2 = &self.w[k];
                let (wl, wr) = if second_order {
                    muscl(&self.w[k - 2], c1, c2, &self.w[k + 1])
                } else {
                    (*c1, *c2)
                };
                let n = g.fj_n[i * (nj + 1) + j];
                let a = g.fj_a[i * (nj + 1) + j];
                let f = hllc(&wl, &wr, n);
                if j == 0 {
                    self.p_wall[i] = f[1] * n[0] + f[2] * n[1];
                }
                let (lam_l, lam_r) = (spectral_radius(c1, n, a), spectral_radius(c2, n, a));
                if j > 0 {
                    let c = i * nj + j - 1;
                    add_scaled(&mut self.res[c], &f, a);
                    if with_dt {
                        self.dt[c] += lam_l;
                    }
                }
                if j < nj {
                    let c = i * nj + j;
                    add_scaled(&mut self.res[c], &f, -a);
                    if with_dt {
                        self.dt[c] += lam_r;
                    }
                }
            }
        }
        // axisymmetric source p A in the radial momentum; local time step
        for i in 0..ni {
            for j in 0..nj {
                let c = i * nj + j;
                let p = self.w[self.wi(i as isize, j as isize)][3];
                self.res[c][2] -= p * g.area[c];
                // dt = CFL V / (half the sum of the face spectral radii)
                if with_dt {
                    self.dt[c] = cfl * g.vol[c] / (0.5 * self.dt[c]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::Body;
    use crate::gas::GAMMA;
    use crate::grid_gen::{build_grid, build_grid_on};
    use crate::options::{AfterbodyClustering, EulerOptions};
    use crate::test_profiles::tangent_ogive;

    #[test]
    fn body_grid_preserves_free_stream() {
        // ogive, cylinder, 12.3 deg boattail, cone continuation, sting (the Arcas example)
        let lam = 2.0 * 4.72;
        let profile = move |xi: f64| tangent_ogive(xi, lam);
        let body = Body::with_afterbody(
            &profile,
            lam,
            &[(10.0, 1.0), (1.6, 0.65), (0.6, 0.52), (3.0, 0.52)],
        )
        .unwrap();
        let opts = EulerOptions {
            ni: 256,
            ..EulerOptions::default()
        };
        let g = build_grid_on(&body, 1.2, &opts, 2, &AfterbodyClustering::BOATTAIL).unwrap();
        assert_eq!(g.breaks.len(), 5);
        assert_eq!(*g.breaks.last().unwrap(), g.ni);
        let free = [1.0, 1.2, 0.0, 1.0 / GAMMA];
        let mut s = Solver::new(&g, free);
        s.fill_primitives().unwrap();
        s.residual(true, 0.5, true);
        for i in 0..g.ni {
            for j in 2..g.nj {
                let r = s.res[i * g.nj + j];
                for m in 0..4 {
                    assert!(
                        r[m].abs() < 1e-9 * g.vol[i * g.nj + j].max(1e-3) * 1e3,
                        "cell {i} {j}: {r:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn free_stream_is_preserved() {
        let profile = |x: f64| x.sqrt();
        let opts = EulerOptions::default();
        let g = build_grid(&profile, 3.0, 2.0, &opts).unwrap();
        let free = [1.0, 2.0, 0.0, 1.0 / GAMMA];
        let mut s = Solver::new(&g, free);
        s.fill_primitives().unwrap();
        s.residual(true, 0.5, true);
        // interior cells away from the wall (the wall ghost is not free stream)
        for i in 0..g.ni {
            for j in 2..g.nj {
                let r = s.res[i * g.nj + j];
                for m in 0..4 {
                    assert!(
                        r[m].abs() < 1e-9 * g.vol[i * g.nj + j].max(1e-3) * 1e3,
                        "cell {i} {j}: {r:?}"
                    );
                }
            }
        }
    }
}
