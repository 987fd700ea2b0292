//! The largest value of a smooth function of the state over a flight (max Q, max Q alpha_tot),
//! located by Brent maximisation on the dense output.

use ode::DenseOutput;

use crate::eom::{STATE_DIM, State};

/// Time tolerance of the max-Q and max-Q-alpha searches, s.
const MAX_Q_TIME_TOL_S: f64 = 1e-6;

/// A candidate extremum with the state there and the caller's context `C` (the segment).
#[derive(Debug, Clone, Copy)]
pub(super) struct Peak<C> {
    pub(super) t_s: f64,
    pub(super) value: f64,
    pub(super) y: State,
    pub(super) at: C,
}

/// Tracks the largest value of a smooth function of the state over the accepted steps of the
/// segments it is shown: at each step end, and by Brent maximisation on the dense output of the
/// two steps around every local maximum.
#[derive(Debug)]
pub(super) struct PeakTracker<C> {
    /// The previous step of the current segment with the function at its ends.
    prev: Option<(DenseOutput<STATE_DIM>, f64, f64)>,
    best: Option<Peak<C>>,
}

impl<C> Default for PeakTracker<C> {
    fn default() -> Self {
        Self {
            prev: None,
            best: None,
        }
    }
}

impl<C: Copy> PeakTracker<C> {
    /// The largest value seen.
    pub(super) fn best(&self) -> Option<Peak<C>> {
        self.best
    }

    fn offer(&mut self, peak: Peak<C>) {
        if self.best.as_ref().is_none_or(|b| peak.value > b.value) {
            self.best = Some(peak);
        }
    }

    fn maximize(&mut self, f: &dyn Fn(f64, &State) -> f64, at: C, d: &DenseOutput<STATE_DIM>) {
        let (t0, t1) = (d.t_start(), d.t_end());
        if t1 <= t0 {
            return;
        }
        let (t, value) =
            numeric::minimize::brent_maximize(|t| f(t, &d.eval(t)), t0, t1, MAX_Q_TIME_TOL_S);
        self.offer(Peak {
            t_s: t,
            value,
            y: d.eval(t),
            at,
        });
    }

    /// One accepted step of the current segment.
    pub(super) fn step(
        &mut self,
        f: &dyn Fn(f64, &State) -> f64,
        at: C,
        d: &DenseOutput<STATE_DIM>,
    ) {
        let (ta, tb) = (d.t_start(), d.t_end());
        let f_a = match &self.prev {
            Some((_, _, f_end)) => *f_end,
            None => f(ta, &d.eval(ta)),
        };
        let f_b = f(tb, &d.eval(tb));
        let falling = f_b < f_a;
        match self.prev.take() {
            None => {
                // First step of the segment: its start is a candidate, and a peak inside the
                // step if the function falls over it.
                self.offer(Peak {
                    t_s: ta,
                    value: f_a,
                    y: d.eval(ta),
                    at,
                });
                if falling {
                    self.maximize(f, at, d);
                }
            }
            Some((p, f_pa, f_pb)) => {
                if falling && f_pb >= f_pa {
                    // Rose over the previous step and falls over this one: the peak is in one
                    // of the two.
                    self.maximize(f, at, &p);
                    self.maximize(f, at, d);
                }
            }
        }
        self.prev = Some((d.clone(), f_a, f_b));
    }

    /// End of a segment: if the function was still rising, the end is a candidate.
    pub(super) fn finish(&mut self, at: C) {
        if let Some((d, f_a, f_b)) = self.prev.take()
            && f_b >= f_a
        {
            self.offer(Peak {
                t_s: d.t_end(),
                value: f_b,
                y: d.eval(d.t_end()),
                at,
            });
        }
    }
}
