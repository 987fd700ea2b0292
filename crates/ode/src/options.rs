//! Integration options and the step-size controller.

use crate::error::OdeError;
use crate::system::Vector;

/// Hairer's PI step-size controller parameters (dopri5.f defaults).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Controller {
    /// Safety factor (dopri5.f: 0.9).
    pub safety: f64,
    /// Lower bound of the step ratio h_new/h (dopri5.f: fac1 = 0.2).
    pub fac_min: f64,
    /// Upper bound of the step ratio h_new/h (dopri5.f: fac2 = 10).
    pub fac_max: f64,
    /// PI stabilisation exponent beta (dopri5.f: 0.04).
    pub beta: f64,
}

impl Controller {
    /// dopri5.f's published defaults: safety 0.9, fac1 0.2, fac2 10, beta 0.04
    /// (the exponent of the error is then expo1 = 0.2 − 0.75 β = 0.17).
    pub const DOPRI5: Controller = Controller {
        safety: 0.9,
        fac_min: 0.2,
        fac_max: 10.0,
        beta: 0.04,
    };
}

impl Default for Controller {
    fn default() -> Self {
        Controller::DOPRI5
    }
}

/// Integration options.
#[derive(Debug, Clone, PartialEq)]
pub struct Options<const N: usize> {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance, one per component.
    pub atol: Vector<N>,
    /// Initial step; `None` selects it automatically (Hairer's algorithm).
    pub h_initial: Option<f64>,
    /// Smallest allowed step magnitude. The first step and the steps the controller proposes
    /// after an accepted step are raised to it; a rejected step that would need a smaller one
    /// is [`OdeError::StepTooSmall`]. (The final step may be shorter, to land on `t_end`.)
    pub h_min: f64,
    /// Largest allowed step magnitude.
    pub h_max: f64,
    /// Maximum number of steps (accepted plus rejected) per `integrate` call.
    pub max_steps: usize,
    /// Step-size controller.
    pub controller: Controller,
    /// Time tolerance to which event times are located.
    pub event_time_tol: f64,
}

impl<const N: usize> Options<N> {
    /// Tolerances `rtol` and `atol` (the same for every component) with dopri5.f's defaults for the
    /// rest: automatic initial step, `h_min = 0`, `h_max = ∞` (dopri5.f uses |t_end − t0|, which
    /// the stepper applies anyway), `max_steps = 100_000` (NMAX), the dopri5.f controller, and
    /// `event_time_tol = 1e-10`.
    pub fn new(rtol: f64, atol: f64) -> Self {
        Self::with_atol(rtol, Vector::repeat(atol))
    }

    /// Like [`Options::new`] with one absolute tolerance per component.
    pub fn with_atol(rtol: f64, atol: Vector<N>) -> Self {
        Self {
            rtol,
            atol,
            h_initial: None,
            h_min: 0.0,
            h_max: f64::INFINITY,
            max_steps: 100_000,
            controller: Controller::DOPRI5,
            event_time_tol: 1e-10,
        }
    }

    /// Checks the ranges (dopri5.f's, where it has them).
    pub fn validate(&self) -> Result<(), OdeError> {
        let bad = |name, value, reason| {
            Err(OdeError::InvalidOptions {
                name,
                value,
                reason,
            })
        };
        if !(self.rtol.is_finite() && self.rtol >= 0.0) {
            return bad("rtol", self.rtol, "must be finite and >= 0");
        }
        for &a in self.atol.iter() {
            if !(a.is_finite() && a >= 0.0) {
                return bad("atol", a, "every component must be finite and >= 0");
            }
            if a == 0.0 && self.rtol == 0.0 {
                return bad("atol", a, "may be 0 only when rtol > 0");
            }
        }
        if let Some(h) = self.h_initial
            && !(h.is_finite() && h != 0.0)
        {
            return bad("h_initial", h, "must be finite and non-zero");
        }
        if !(self.h_min.is_finite() && self.h_min >= 0.0) {
            return bad("h_min", self.h_min, "must be finite and >= 0");
        }
        if self.h_max.is_nan() || self.h_max <= 0.0 || self.h_max < self.h_min {
            return bad("h_max", self.h_max, "must be > 0 and >= h_min");
        }
        if self.max_steps == 0 {
            return bad("max_steps", 0.0, "must be >= 1");
        }
        let c = self.controller;
        if !(c.safety > 1e-4 && c.safety < 1.0) {
            return bad(
                "controller.safety",
                c.safety,
                "must lie in (1e-4, 1) (dopri5.f)",
            );
        }
        if !(c.fac_min > 0.0 && c.fac_min <= 1.0) {
            return bad("controller.fac_min", c.fac_min, "must lie in (0, 1]");
        }
        if !(c.fac_max >= 1.0 && c.fac_max.is_finite()) {
            return bad("controller.fac_max", c.fac_max, "must be finite and >= 1");
        }
        if !(0.0..=0.2).contains(&c.beta) {
            return bad("controller.beta", c.beta, "must lie in [0, 0.2] (dopri5.f)");
        }
        if !(self.event_time_tol.is_finite() && self.event_time_tol > 0.0) {
            return bad(
                "event_time_tol",
                self.event_time_tol,
                "must be finite and > 0",
            );
        }
        Ok(())
    }
}

impl<const N: usize> Default for Options<N> {
    /// `Options::new(1e-6, 1e-6)`.
    fn default() -> Self {
        Self::new(1e-6, 1e-6)
    }
}
