//! Boundary conditions by ghost cells (two layers): slip wall by mirroring the wall-adjacent
//! states across the wall (the HLLC flux of the mirrored pair is the wall pressure flux), axis
//! by mirroring the radial velocity (its faces have zero area), far field by the free stream
//! through the Riemann solver, outflow by zero-gradient extrapolation (supersonic exit).

use crate::gas::{mirror, to_prim};
use crate::solver::Solver;

impl Solver<'_> {
    /// Primitive variables and ghost cells from `q`; returns the first bad cell.
    pub(crate) fn fill_primitives(&mut self) -> Result<(), (usize, usize)> {
        let (ni, nj) = (self.g.ni, self.g.nj);
        for i in 0..ni {
            for j in 0..nj {
                let w = to_prim(&self.q[i * nj + j]);
                if !(w[0] > 0.0 && w[3] > 0.0 && w[1].is_finite() && w[2].is_finite()) {
                    return Err((i, j));
                }
                let k = self.wi(i as isize, j as isize);
                self.w[k] = w;
            }
        }
        for i in 0..ni as isize {
            let n = self.g.fj_n[i as usize * (nj + 1)];
            for (gj, src) in [(-1isize, 0isize), (-2, 1)] {
                let a = self.w[self.wi(i, src)];
                let k = self.wi(i, gj);
                self.w[k] = mirror(&a, n);
            }
            for gj in [nj as isize, nj as isize + 1] {
                let k = self.wi(i, gj);
                self.w[k] = self.free;
            }
        }
        for j in 0..nj as isize {
            for (gi, src) in [(-1isize, 0isize), (-2, 1)] {
                let a = self.w[self.wi(src, j)];
                let k = self.wi(gi, j);
                self.w[k] = [a[0], a[1], -a[2], a[3]];
            }
            let a = self.w[self.wi(ni as isize - 1, j)];
            for gi in [ni as isize, ni as isize + 1] {
                let k = self.wi(gi, j);
                self.w[k] = a;
            }
        }
        Ok(())
    }
}
