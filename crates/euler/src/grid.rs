//! The structured grid and its finite-volume metrics (Blazek 2015, ch. 3-4): nodes
//! (ni+1) x (nj+1), cells ni x nj, in the meridional (x, r) plane. Axisymmetric form: cell
//! volume V = integral of r dA per radian, face area = length times the face mid-radius.

use crate::error::EulerError;

/// Structured grid: nodes (ni+1) x (nj+1), cells ni x nj, index [i * (nj+1) + j] for nodes.
pub(crate) struct Grid {
    pub(crate) ni: usize,
    pub(crate) nj: usize,
    /// Node coordinates, base radii.
    pub(crate) x: Vec<f64>,
    pub(crate) r: Vec<f64>,
    /// Cell planar area and axisymmetric volume (per radian).
    pub(crate) area: Vec<f64>,
    pub(crate) vol: Vec<f64>,
    /// i-faces (ni+1) x nj: unit normal towards +i and axisymmetric area.
    pub(crate) fi_n: Vec<[f64; 2]>,
    pub(crate) fi_a: Vec<f64>,
    /// j-faces ni x (nj+1): unit normal towards +j and axisymmetric area.
    pub(crate) fj_n: Vec<[f64; 2]>,
    pub(crate) fj_a: Vec<f64>,
    /// Body face index at the end of each body segment (nose first, then the afterbody
    /// segments); the last one is `ni`. The nose faces are `0..breaks[0]`.
    pub(crate) breaks: Vec<usize>,
    /// Segment whose drag is the convergence monitor (0 = nose).
    pub(crate) monitor: usize,
}

impl Grid {
    pub(crate) fn node(&self, i: usize, j: usize) -> (f64, f64) {
        let k = i * (self.nj + 1) + j;
        (self.x[k], self.r[k])
    }

    /// Builds the metrics from node coordinates.
    pub(crate) fn from_nodes(
        ni: usize,
        nj: usize,
        x: Vec<f64>,
        r: Vec<f64>,
        breaks: Vec<usize>,
        monitor: usize,
    ) -> Result<Grid, EulerError> {
        let mut g = Grid {
            ni,
            nj,
            x,
            r,
            area: vec![0.0; ni * nj],
            vol: vec![0.0; ni * nj],
            fi_n: vec![[0.0; 2]; (ni + 1) * nj],
            fi_a: vec![0.0; (ni + 1) * nj],
            fj_n: vec![[0.0; 2]; ni * (nj + 1)],
            fj_a: vec![0.0; ni * (nj + 1)],
            breaks,
            monitor,
        };
        for i in 0..ni {
            for j in 0..nj {
                let p = [
                    g.node(i, j),
                    g.node(i + 1, j),
                    g.node(i + 1, j + 1),
                    g.node(i, j + 1),
                ];
                // shoelace area and the first moment about the axis (integral of r dA)
                let mut a = 0.0;
                let mut mr = 0.0;
                for k in 0..4 {
                    let (x0, r0) = p[k];
                    let (x1, r1) = p[(k + 1) % 4];
                    let cross = x0 * r1 - x1 * r0;
                    a += cross;
                    mr += cross * (r0 + r1);
                }
                a *= 0.5;
                mr /= 6.0;
                if a.is_nan() || mr.is_nan() || a <= 0.0 || mr <= 0.0 {
                    return Err(EulerError::Grid { i, j, area: a });
                }
                g.area[i * nj + j] = a;
                g.vol[i * nj + j] = mr;
            }
        }
        for i in 0..=ni {
            for j in 0..nj {
                let (x0, r0) = g.node(i, j);
                let (x1, r1) = g.node(i, j + 1);
                let len = (x1 - x0).hypot(r1 - r0);
                g.fi_n[i * nj + j] = [(r1 - r0) / len, -(x1 - x0) / len];
                g.fi_a[i * nj + j] = len * 0.5 * (r0 + r1);
            }
        }
        for i in 0..ni {
            for j in 0..=nj {
                let (x0, r0) = g.node(i, j);
                let (x1, r1) = g.node(i + 1, j);
                let len = (x1 - x0).hypot(r1 - r0);
                g.fj_n[i * (nj + 1) + j] = [-(r1 - r0) / len, (x1 - x0) / len];
                g.fj_a[i * (nj + 1) + j] = len * 0.5 * (r0 + r1);
            }
        }
        Ok(g)
    }

    /// Every `2^k`-th node of this grid.
    pub(crate) fn coarsened(&self, k: u32) -> Result<Grid, EulerError> {
        let s = 1usize << k;
        let (ni, nj) = (self.ni / s, self.nj / s);
        let mut x = Vec::with_capacity((ni + 1) * (nj + 1));
        let mut r = Vec::with_capacity((ni + 1) * (nj + 1));
        for i in 0..=ni {
            for j in 0..=nj {
                let (xx, rr) = self.node(i * s, j * s);
                x.push(xx);
                r.push(rr);
            }
        }
        let breaks = self.breaks.iter().map(|b| b / s).collect();
        Grid::from_nodes(ni, nj, x, r, breaks, self.monitor)
    }
}
