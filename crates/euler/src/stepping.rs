//! Steady state by explicit two-stage time stepping with local time steps (Blazek 2015,
//! sec. 6.1.1 and 6.1.4), first-order start, and the drag-based convergence test.

use crate::error::EulerError;
use crate::gas::add_scaled;
use crate::options::EulerOptions;
use crate::solver::Solver;

impl Solver<'_> {
    /// Iterates until converged or `max_it`; returns (iterations, converged, residual ratio,
    /// relative drag change of the last window).
    pub(crate) fn run(
        &mut self,
        level: usize,
        first_order: usize,
        tol: f64,
        opts: &EulerOptions,
    ) -> Result<(usize, bool, f64, f64), EulerError> {
        let (max_it, cfl, window, drop) = (
            opts.max_iterations,
            opts.cfl,
            opts.window,
            opts.residual_drop,
        );
        // two-stage scheme U1 = U0 - a1 dt/V R(U0), U2 = U0 - dt/V R(U1) (Blazek sec. 6.1.1)
        const ALPHA: [f64; 2] = [0.5, 1.0];
        let q_inf = 0.5 * self.free[0] * (self.free[1] * self.free[1]);
        let n = self.q.len();
        let mut q0 = vec![[0.0; 4]; n];
        let mut hist: Vec<f64> = Vec::with_capacity(max_it);
        let mut res_max = 0.0f64;
        let mut res_ratio = 1.0;
        let mut change = f64::NAN;
        for it in 0..max_it {
            let second = it >= first_order;
            q0.copy_from_slice(&self.q);
            for (stage, &alpha) in ALPHA.iter().enumerate() {
                if let Err((i, j)) = self.fill_primitives() {
                    return Err(EulerError::Diverged {
                        level,
                        iteration: it,
                        i,
                        j,
                    });
                }
                // the local time step is frozen over the stages
                self.residual(second, cfl, stage == 0);
                if stage == 0 {
                    let mut s = 0.0;
                    for c in 0..n {
                        let r = self.res[c][0] / self.g.vol[c];
                        s += r * r * self.dt[c] * self.dt[c];
                    }
                    let rn = (s / n as f64).sqrt();
                    if second {
                        res_max = res_max.max(rn);
                        res_ratio = rn / res_max;
                    }
                }
                for (c, q) in self.q.iter_mut().enumerate() {
                    let f = alpha * self.dt[c] / self.g.vol[c];
                    *q = q0[c];
                    add_scaled(q, &self.res[c], -f);
                }
            }
            if !second {
                continue;
            }
            let cd = self.drag(q_inf);
            if !cd.is_finite() {
                return Err(EulerError::Diverged {
                    level,
                    iteration: it,
                    i: 0,
                    j: 0,
                });
            }
            hist.push(cd);
            let k = hist.len();
            if k >= 2 * window && k.is_multiple_of(10) {
                // mean drag of the last window against the window before (robust to the
                // small limiter-induced oscillation of the residual)
                let m1: f64 = hist[k - window..].iter().sum::<f64>() / window as f64;
                let m0: f64 = hist[k - 2 * window..k - window].iter().sum::<f64>() / window as f64;
                let scale = m1.abs().max(1e-3);
                change = (m1 - m0).abs() / scale;
                if (m1 - m0).abs() <= tol * scale || res_ratio < drop {
                    return Ok((it + 1, true, res_ratio, change));
                }
            }
        }
        Ok((max_it, false, res_ratio, change))
    }
}
