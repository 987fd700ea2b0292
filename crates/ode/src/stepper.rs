//! One adaptive Dormand–Prince 5(4) step at a time, following `dopri5.f` (subroutine DOPCOR)
//! of Hairer, Nørsett and Wanner (*Solving ODEs I*, 2nd ed., Springer 1993, appendix; code
//! version of 2004) step for step, so that step counts can be compared with it.

use crate::dense::DenseOutput;
use crate::error::OdeError;
use crate::options::Options;
use crate::stats::Stats;
use crate::system::{OdeSystem, Vector};
use crate::tableau::*;

/// The unit round-off `dopri5.f` uses by default (WORK(1) = 2.3D-16).
const UROUND: f64 = 2.3e-16;

/// Why [`Stepper::step`] returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepStatus {
    /// A step was accepted; `t_end` has not been reached yet.
    Accepted,
    /// A step was accepted and it ended exactly at `t_end`.
    ReachedEnd,
}

/// A low-level Dormand–Prince 5(4) stepper: each call to [`Stepper::step`] performs one accepted
/// step (retrying rejected attempts internally) and leaves its dense output in
/// [`Stepper::dense`]. [`crate::Dopri5::integrate`] is built on it; use it directly to drive the
/// integration yourself.
#[derive(Debug, Clone)]
pub struct Stepper<const N: usize> {
    options: Options<N>,
    /// Effective largest step: min(options.h_max, |t_end − t0|) as in dopri5.f (HMAX default XEND−X).
    h_max: f64,
    /// +1 forwards, −1 backwards (dopri5.f POSNEG).
    posneg: f64,
    t_end: f64,
    t: f64,
    y: Vector<N>,
    /// f(t, y): the first stage of the next step (FSAL).
    k1: Vector<N>,
    /// The step size to try next (signed).
    h: f64,
    /// The last accepted step (signed).
    h_last: f64,
    /// Error of the previous accepted step (dopri5.f FACOLD), for the PI controller.
    facold: f64,
    /// Whether the previous attempt was rejected (dopri5.f REJECT).
    reject: bool,
    finished: bool,
    stats: Stats,
    dense: DenseOutput<N>,
}

/// The first non-finite component of `v`, if any.
fn first_non_finite<const N: usize>(v: &Vector<N>) -> Option<usize> {
    v.iter().position(|x| !x.is_finite())
}

impl<const N: usize> Stepper<N> {
    /// Starts a stepper at `(t0, y0)` heading for `t_end` (before or after `t0`, not equal).
    /// Evaluates `f(t0, y0)` and, when `options.h_initial` is `None`, chooses the first step
    /// with `dopri5.f`'s HINIT (one more evaluation).
    pub fn new<S: OdeSystem<N> + ?Sized>(
        options: &Options<N>,
        system: &mut S,
        t0: f64,
        y0: Vector<N>,
        t_end: f64,
    ) -> Result<Self, OdeError> {
        options.validate()?;
        for (name, value) in [("t0", t0), ("t_end", t_end)] {
            if !value.is_finite() {
                return Err(OdeError::InvalidOptions {
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        if t_end == t0 {
            return Err(OdeError::InvalidOptions {
                name: "t_end",
                value: t_end,
                reason: "must differ from t0",
            });
        }
        let posneg = (t_end - t0).signum();
        let h_max = options.h_max.abs().min((t_end - t0).abs());
        let mut s = Self {
            options: options.clone(),
            h_max,
            posneg,
            t_end,
            t: t0,
            y: y0,
            k1: Vector::zeros(),
            h: 0.0,
            h_last: 0.0,
            facold: 1e-4,
            reject: false,
            finished: false,
            stats: Stats::default(),
            dense: DenseOutput::constant(t0, y0),
        };
        s.restart(system, t0, y0)?;
        Ok(s)
    }

    /// Restarts at `(t, y)` (after a discontinuity, e.g. a state reset at an event): a fresh first
    /// stage `f(t, y)` is evaluated, the controller memory is cleared, and the next step is chosen
    /// as at the start (HINIT, or `options.h_initial`). Counters keep accumulating.
    pub fn restart<S: OdeSystem<N> + ?Sized>(
        &mut self,
        system: &mut S,
        t: f64,
        y: Vector<N>,
    ) -> Result<(), OdeError> {
        if let Some(component) = first_non_finite(&y) {
            return Err(OdeError::NonFinite {
                t,
                h: 0.0,
                component,
            });
        }
        self.t = t;
        self.y = y;
        self.facold = 1e-4;
        self.reject = false;
        self.finished = (self.t_end - t) * self.posneg <= 0.0;
        self.dense = DenseOutput::constant(t, y);
        self.k1 = system.rhs(t, &y);
        self.stats.rhs_evaluations += 1;
        if let Some(component) = first_non_finite(&self.k1) {
            return Err(OdeError::NonFinite {
                t,
                h: 0.0,
                component,
            });
        }
        let h = match self.options.h_initial {
            Some(h) => h.abs().min(self.h_max),
            None => self.hinit(system)?.abs(),
        };
        // h_min <= h_max is checked by `Options::validate`.
        self.h = h.max(self.options.h_min) * self.posneg;
        Ok(())
    }

    /// dopri5.f's HINIT: a first step such that h^5 · max(‖f0‖, ‖f'‖) ≈ 0.01 (Hairer et al. I,
    /// section II.4, "starting step size"), using one extra evaluation of f.
    fn hinit<S: OdeSystem<N> + ?Sized>(&mut self, system: &mut S) -> Result<f64, OdeError> {
        const IORD: f64 = 5.0;
        let rtol = self.options.rtol;
        let atol = &self.options.atol;
        let (y, f0) = (&self.y, &self.k1);
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            let sk = atol[i] + rtol * y[i].abs();
            dnf += (f0[i] / sk).powi(2);
            dny += (y[i] / sk).powi(2);
        }
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1.0e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(self.h_max);
        h = h.copysign(self.posneg);
        // An explicit Euler step, then the second derivative from the difference of slopes.
        let y1 = y + f0 * h;
        let f1 = system.rhs(self.t + h, &y1);
        self.stats.rhs_evaluations += 1;
        if let Some(component) = first_non_finite(&f1) {
            return Err(OdeError::NonFinite {
                t: self.t + h,
                h,
                component,
            });
        }
        let mut der2 = 0.0;
        for i in 0..N {
            let sk = atol[i] + rtol * y[i].abs();
            der2 += ((f1[i] - f0[i]) / sk).powi(2);
        }
        der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if der12 <= 1e-15 {
            1.0e-6_f64.max(h.abs() * 1.0e-3)
        } else {
            (0.01 / der12).powf(1.0 / IORD)
        };
        let h = (100.0 * h.abs()).min(h1).min(self.h_max);
        Ok(h.copysign(self.posneg))
    }

    /// Performs one accepted step (rejected attempts are retried inside) and reports whether it
    /// reached `t_end`. Afterwards [`Stepper::t`], [`Stepper::y`] and [`Stepper::dense`] describe
    /// the new point and the step just taken. Calling it again after `ReachedEnd` returns
    /// `ReachedEnd` without stepping.
    pub fn step<S: OdeSystem<N> + ?Sized>(
        &mut self,
        system: &mut S,
    ) -> Result<StepStatus, OdeError> {
        if self.finished {
            return Ok(StepStatus::ReachedEnd);
        }
        let Controller {
            safety,
            fac_min,
            fac_max,
            beta,
        } = self.options.controller;
        let expo1 = 0.2 - beta * 0.75;
        let facc1 = 1.0 / fac_min;
        let facc2 = 1.0 / fac_max;
        let rtol = self.options.rtol;
        let (t, y, k1) = (self.t, self.y, self.k1);
        loop {
            let mut h = self.h;
            if self.stats.steps >= self.options.max_steps {
                return Err(OdeError::TooManySteps {
                    t,
                    max_steps: self.options.max_steps,
                });
            }
            if 0.1 * h.abs() <= t.abs() * UROUND || h.abs() < self.options.h_min {
                return Err(OdeError::StepTooSmall {
                    t,
                    h,
                    h_min: self.options.h_min,
                });
            }
            let mut last = false;
            if (t + 1.01 * h - self.t_end) * self.posneg > 0.0 {
                h = self.t_end - t;
                last = true;
            }
            self.stats.steps += 1;

            // The six new stages (dopri5.f's order of operations).
            let k2 = system.rhs(t + C2 * h, &(y + k1 * (h * A21)));
            let k3 = system.rhs(t + C3 * h, &(y + (k1 * A31 + k2 * A32) * h));
            let k4 = system.rhs(t + C4 * h, &(y + (k1 * A41 + k2 * A42 + k3 * A43) * h));
            let k5 = system.rhs(
                t + C5 * h,
                &(y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
            );
            let ysti = y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h;
            let tph = if last { self.t_end } else { t + h };
            let k6 = system.rhs(tph, &ysti);
            let y1 = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
            let k7 = system.rhs(tph, &y1);
            self.stats.rhs_evaluations += 6;
            for k in [&k2, &k3, &k4, &k5, &k6, &k7, &y1] {
                if let Some(component) = first_non_finite(k) {
                    return Err(OdeError::NonFinite { t, h, component });
                }
            }

            // Error estimate: RMS of (y1 - y1_hat) / sk, sk = atol_i + rtol max(|y0_i|, |y1_i|).
            let errv = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
            let mut err = 0.0;
            for i in 0..N {
                let sk = self.options.atol[i] + rtol * y[i].abs().max(y1[i].abs());
                err += (errv[i] / sk).powi(2);
            }
            err = (err / N as f64).sqrt();

            // Hairer's PI (Lund-stabilised) controller, fac_min <= h_new/h <= fac_max.
            let fac11 = err.powf(expo1);
            let fac = fac11 / self.facold.powf(beta);
            let fac = facc2.max(facc1.min(fac / safety));
            let mut hnew = h / fac;
            if err <= 1.0 {
                self.facold = err.max(1.0e-4);
                self.stats.accepted_steps += 1;
                let ydiff = y1 - y;
                let bspl = k1 * h - ydiff;
                let r5 = (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h;
                let r4 = ydiff - k7 * h - bspl;
                self.dense = DenseOutput {
                    t_old: t,
                    h,
                    t_end: tph,
                    r: [y, ydiff, bspl, r4, r5],
                };
                self.k1 = k7;
                self.y = y1;
                self.t = tph;
                self.h_last = h;
                if last {
                    self.h = hnew;
                    self.finished = true;
                    return Ok(StepStatus::ReachedEnd);
                }
                if hnew.abs() > self.h_max {
                    hnew = self.posneg * self.h_max;
                }
                if self.reject {
                    hnew = self.posneg * hnew.abs().min(h.abs());
                }
                // Not part of dopri5.f (which has no h_min): a proposal below h_min is raised to
                // it; only a rejected step that would need less is an error.
                if hnew.abs() < self.options.h_min {
                    hnew = self.posneg * self.options.h_min;
                }
                self.reject = false;
                self.h = hnew;
                return Ok(StepStatus::Accepted);
            }
            // Rejected: shrink (no PI memory), and count it only after the first accepted step
            // (dopri5.f: IF (NACCPT.GE.1) NREJCT=NREJCT+1).
            self.h = h / facc1.min(fac11 / safety);
            self.reject = true;
            if self.stats.accepted_steps >= 1 {
                self.stats.rejected_steps += 1;
            }
        }
    }

    /// Current time.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Current state.
    pub fn y(&self) -> &Vector<N> {
        &self.y
    }
    /// `f(t, y)` at the current point (the first stage of the next step).
    pub fn derivative(&self) -> &Vector<N> {
        &self.k1
    }
    /// The dense output of the last accepted step (a zero-length constant before the first).
    pub fn dense(&self) -> &DenseOutput<N> {
        &self.dense
    }
    /// The step the controller will try next (signed).
    pub fn h_next(&self) -> f64 {
        self.h
    }
    /// The last accepted step (signed; 0 before the first).
    pub fn h_last(&self) -> f64 {
        self.h_last
    }
    /// Counters since the stepper was created.
    pub fn stats(&self) -> Stats {
        self.stats
    }
    /// Whether `t_end` has been reached.
    pub fn finished(&self) -> bool {
        self.finished
    }
}

use crate::options::Controller;
