//! The continuous extension (dense output) of one accepted Dormand–Prince step.

use crate::system::Vector;

/// The continuous extension of one accepted step, valid on `[t_start, t_end]`.
///
/// This is the 4th-order interpolant of `dopri5.f` (Hairer, Nørsett, Wanner I, section II.6,
/// function CONTD5, after Shampine 1986): with `θ = (t − t_old)/h`,
/// `y(t) = r1 + θ (r2 + (1−θ) (r3 + θ (r4 + (1−θ) r5)))`, where
/// `r1 = y_old`, `r2 = y_new − y_old`, `r3 = h k1 − r2`, `r4 = r2 − h k7 − r3` and
/// `r5 = h Σ d_i k_i`.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseOutput<const N: usize> {
    /// Time at the start of the step.
    pub(crate) t_old: f64,
    /// The full step `t_new − t_old` (signed).
    pub(crate) h: f64,
    /// Upper end of the validity interval (`t_old + h`, or an event time inside the step).
    pub(crate) t_end: f64,
    /// The five coefficient vectors r1..r5.
    pub(crate) r: [Vector<N>; 5],
}

impl<const N: usize> DenseOutput<N> {
    /// An empty interpolant at `(t, y)` (constant, zero length).
    pub(crate) fn constant(t: f64, y: Vector<N>) -> Self {
        Self {
            t_old: t,
            h: 0.0,
            t_end: t,
            r: [
                y,
                Vector::zeros(),
                Vector::zeros(),
                Vector::zeros(),
                Vector::zeros(),
            ],
        }
    }

    /// Start of the step.
    pub fn t_start(&self) -> f64 {
        self.t_old
    }

    /// End of the step (or the event time when the step ended at an event).
    pub fn t_end(&self) -> f64 {
        self.t_end
    }

    /// The step size of the underlying Runge–Kutta step (signed; negative when integrating
    /// backwards). For a truncated output this is still the full step.
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// The interpolated state at `t` in `[t_start, t_end]` (4th-order accurate; outside that
    /// interval the polynomial extrapolates, which is not meaningful).
    pub fn eval(&self, t: f64) -> Vector<N> {
        if self.h == 0.0 {
            return self.r[0];
        }
        let s = (t - self.t_old) / self.h;
        let s1 = 1.0 - s;
        // Same nesting as CONTD5.
        self.r[0] + (self.r[1] + (self.r[2] + (self.r[3] + self.r[4] * s1) * s) * s1) * s
    }

    /// The same interpolant with its validity interval cut at `t` (an event time inside the step).
    pub(crate) fn truncated(&self, t: f64) -> Self {
        let mut d = self.clone();
        d.t_end = t;
        d
    }
}
