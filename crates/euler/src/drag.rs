//! Drag integration: the wall pressure (from the wall flux) minus p_inf over the body faces,
//! on the base area pi R^2.

use crate::solver::Solver;

impl Solver<'_> {
    /// Drag coefficient on pi R^2 from the last wall pressures.
    pub(crate) fn drag(&self, q_inf: f64) -> f64 {
        let g = self.g;
        let nj = g.nj;
        let mut d = 0.0;
        let lo = if g.monitor == 0 {
            0
        } else {
            g.breaks[g.monitor - 1]
        };
        for i in lo..g.breaks[g.monitor] {
            let n = g.fj_n[i * (nj + 1)];
            let a = g.fj_a[i * (nj + 1)];
            d += (self.p_wall[i] - self.free[3]) * (-n[0]) * a;
        }
        // 2 pi per radian, over q_inf pi R^2 with R = 1
        2.0 * d / q_inf
    }
}
