//! A hand-written, generic Dormand–Prince 5(4) integrator with dense output and event location.
//!
//! This crate knows nothing about rockets: it integrates `dy/dt = f(t, y)` for a fixed-size
//! state `y` in `R^N`. The method, the error norm, the PI step-size controller, the initial step
//! and the dense output follow Hairer's `dopri5.f` (E. Hairer, S. P. Nørsett, G. Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., Springer 1993, sections II.4–II.6 and
//! the appendix), so its step counts can be compared with that code's (see the
//! `validate_arenstorf_dopri5` test).
//!
//! Events are continuous functions `g(t, y)`; after every accepted step their sign at the step
//! end is compared with the sign at the step start, and a crossing in the requested direction is
//! located on the dense output with Brent's method (the [`numeric`] crate). The handler then stops, continues, or resets
//! the state (the integration restarts there with a fresh first stage, so discontinuities only
//! ever fall on step boundaries). An event may carry a tag of any type (what it means to the
//! caller), copied into the record of every crossing: [`Event::tagged`] and
//! [`Dopri5::integrate_tagged`].
//!
//! ```
//! use ode::{Dopri5, Direction, Event, EventAction, Options, StopReason, Vector};
//!
//! // y'' = -y, y(0) = 1, y'(0) = 0: y = cos t. Stop where y falls through zero.
//! let mut f = |_t: f64, y: &Vector<2>| Vector::<2>::new(y[1], -y[0]);
//! let solver = Dopri5::new(Options::new(1e-10, 1e-10)).unwrap();
//! let mut events = [Event::new("y = 0", Direction::Falling, |_t, y: &Vector<2>| y[0], |_t, _y| EventAction::Stop)];
//! let out = solver
//!     .integrate(&mut f, 0.0, Vector::<2>::new(1.0, 0.0), 10.0, &mut events, &mut |_dense| {})
//!     .unwrap();
//! assert_eq!(out.reason, StopReason::Event(0));
//! assert!((out.t - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
//! ```
#![deny(missing_docs)]

mod dense;
mod stepper;
mod tableau;

pub use dense::DenseOutput;
pub use stepper::{StepStatus, Stepper};

use nalgebra::SVector;

/// A state vector of dimension `N`.
pub type Vector<const N: usize> = SVector<f64, N>;

/// The right-hand side of `dy/dt = f(t, y)`.
pub trait OdeSystem<const N: usize> {
    /// Evaluates `f(t, y)`.
    fn rhs(&mut self, t: f64, y: &Vector<N>) -> Vector<N>;
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: FnMut(f64, &Vector<N>) -> Vector<N>,
{
    fn rhs(&mut self, t: f64, y: &Vector<N>) -> Vector<N> {
        self(t, y)
    }
}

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

/// Which sign changes of an event function count. Directions refer to physical time (as in
/// Orekit): `Rising` means g increases with t through zero, also when integrating backwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    /// g goes from negative to positive.
    Rising,
    /// g goes from positive to negative.
    Falling,
    /// Either.
    Either,
}

/// What the integrator does when an event fires.
#[derive(Debug, Clone, PartialEq)]
pub enum EventAction<const N: usize> {
    /// Stop integrating at the event.
    Stop,
    /// Record it and go on.
    Continue,
    /// Replace the state at the event time and go on (a new step starts there).
    Reset(Vector<N>),
}

/// A boxed event function `g(t, y)`.
pub type EventFn<'a, const N: usize> = Box<dyn FnMut(f64, &Vector<N>) -> f64 + 'a>;

/// A boxed event handler: called at the located crossing with `(t, y)`, says what to do.
pub type EventHandler<'a, const N: usize> = Box<dyn FnMut(f64, &Vector<N>) -> EventAction<N> + 'a>;

/// A continuous event function g(t, y) with a crossing direction, a handler and a tag `T`: what
/// the event means to the caller, copied into the [`EventRecord`] of every crossing (`()` for an
/// untagged event).
pub struct Event<'a, const N: usize, T = ()> {
    /// Name for reports.
    pub name: &'static str,
    /// Which crossings count.
    pub direction: Direction,
    /// The event function.
    pub g: EventFn<'a, N>,
    /// Called at the located crossing; says what to do.
    pub action: EventHandler<'a, N>,
    /// What the event means to the caller; copied into its records.
    pub tag: T,
}

impl<'a, const N: usize> Event<'a, N> {
    /// Boxes an event function and its handler (an untagged event).
    pub fn new(
        name: &'static str,
        direction: Direction,
        g: impl FnMut(f64, &Vector<N>) -> f64 + 'a,
        action: impl FnMut(f64, &Vector<N>) -> EventAction<N> + 'a,
    ) -> Self {
        Self::tagged((), name, direction, g, action)
    }
}

impl<'a, const N: usize, T> Event<'a, N, T> {
    /// Boxes an event function and its handler, with the tag its records carry.
    pub fn tagged(
        tag: T,
        name: &'static str,
        direction: Direction,
        g: impl FnMut(f64, &Vector<N>) -> f64 + 'a,
        action: impl FnMut(f64, &Vector<N>) -> EventAction<N> + 'a,
    ) -> Self {
        Self {
            name,
            direction,
            g: Box::new(g),
            action: Box::new(action),
            tag,
        }
    }
}

impl<const N: usize, T: std::fmt::Debug> std::fmt::Debug for Event<'_, N, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Event")
            .field("name", &self.name)
            .field("direction", &self.direction)
            .field("tag", &self.tag)
            .finish_non_exhaustive()
    }
}

impl Direction {
    /// Whether `g` changing from `g_a` (at the start of a step, not zero) to `g_b` (at its end,
    /// possibly zero) is a crossing in this direction. Directions refer to physical time: when
    /// integrating backwards (`forward == false`) a change from negative to positive along the
    /// integration is a *falling* crossing, because g decreases as t increases.
    fn crosses(self, g_a: f64, g_b: f64, forward: bool) -> bool {
        let changed = (g_a < 0.0 && g_b >= 0.0) || (g_a > 0.0 && g_b <= 0.0);
        if !changed {
            return false;
        }
        let rising = (g_a < 0.0) == forward;
        match self {
            Direction::Rising => rising,
            Direction::Falling => !rising,
            Direction::Either => true,
        }
    }
}

/// An event that fired.
#[derive(Debug, Clone, PartialEq)]
pub struct EventRecord<const N: usize, T = ()> {
    /// Index into the `events` slice passed to `integrate`.
    pub index: usize,
    /// The event's tag.
    pub tag: T,
    /// Located time.
    pub t: f64,
    /// State at the located time (before any reset).
    pub y: Vector<N>,
}

/// Counters, kept as `dopri5.f` keeps them so that they can be compared with its output.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Right-hand-side evaluations actually made (dopri5.f NFCN: 1 at the start, 1 in HINIT,
    /// 6 per attempted step; plus, here, 1 per restart after a reset and 1 more if HINIT runs
    /// again. dopri5.f counts 2 at the start even when the initial step is given.)
    pub rhs_evaluations: usize,
    /// Accepted steps (dopri5.f NACCPT).
    pub accepted_steps: usize,
    /// Rejected steps after the first accepted one (dopri5.f NREJCT: rejections before the first
    /// accepted step are not counted here, only in `steps`).
    pub rejected_steps: usize,
    /// All attempted steps, accepted or rejected (dopri5.f NSTEP).
    pub steps: usize,
}

/// Why `integrate` returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// Reached `t_end`.
    ReachedEnd,
    /// An event with `EventAction::Stop` fired; the index into `events`.
    Event(usize),
}

/// The result of one `integrate` call.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome<const N: usize, T = ()> {
    /// Final time.
    pub t: f64,
    /// Final state.
    pub y: Vector<N>,
    /// Why it stopped.
    pub reason: StopReason,
    /// Every event that fired, in time order.
    pub events: Vec<EventRecord<N, T>>,
    /// Counters for this call.
    pub stats: Stats,
    /// The last accepted step size, a good initial step for a continuation.
    pub h_last: f64,
}

/// Integration failures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OdeError {
    /// The step fell below `h_min`.
    #[error("step size underflow at t = {t}: h = {h:e} is below h_min = {h_min:e}")]
    StepTooSmall {
        /// Time.
        t: f64,
        /// Step size.
        h: f64,
        /// Minimum step.
        h_min: f64,
    },
    /// The state or its derivative became NaN or infinite.
    #[error("state is not finite at t = {t} (step h = {h:e}), component {component}")]
    NonFinite {
        /// Time.
        t: f64,
        /// Step size.
        h: f64,
        /// The first non-finite component.
        component: usize,
    },
    /// `max_steps` was exceeded.
    #[error("more than {max_steps} steps before reaching t_end; stopped at t = {t}")]
    TooManySteps {
        /// Time.
        t: f64,
        /// The limit.
        max_steps: usize,
    },
    /// Options out of range.
    #[error("invalid integrator option {name} = {value}: {reason}")]
    InvalidOptions {
        /// Option name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        reason: &'static str,
    },
}

/// The Dormand–Prince 5(4) integrator.
#[derive(Debug, Clone)]
pub struct Dopri5<const N: usize> {
    options: Options<N>,
}

impl<const N: usize> Dopri5<N> {
    /// Checks the options and builds an integrator.
    pub fn new(options: Options<N>) -> Result<Self, OdeError> {
        options.validate()?;
        Ok(Self { options })
    }

    /// The options.
    pub fn options(&self) -> &Options<N> {
        &self.options
    }

    /// A low-level stepper at `(t0, y0)` towards `t_end` with these options.
    pub fn stepper<S: OdeSystem<N> + ?Sized>(
        &self,
        system: &mut S,
        t0: f64,
        y0: Vector<N>,
        t_end: f64,
    ) -> Result<Stepper<N>, OdeError> {
        Stepper::new(&self.options, system, t0, y0, t_end)
    }

    /// Integrates from `(t0, y0)` towards `t_end` (which may be before `t0`), locating events on
    /// the dense output. `observer` sees the dense output of every accepted step (truncated at
    /// the event time when an event stops or resets the integration there).
    ///
    /// Events: after each accepted step every `g` is evaluated at the step end; a sign change
    /// since the step start in the event's direction is located with Brent's method to
    /// `options.event_time_tol` (the located time is the end of the final bracket on the far
    /// side of the crossing, so `g` has already changed sign there). Several events in one step
    /// are handled in time order. A `g` that is exactly zero at the start of a step (e.g. at
    /// `t0`), and an event that has just fired (`Continue` or `Reset`), take their sign from a
    /// point `event_time_tol` later, so they do not fire again at once (after a reset the new
    /// state may sit a hair on the old side of the surface). Two crossings of the same `g`
    /// inside one step cancel and are not seen.
    pub fn integrate<S: OdeSystem<N> + ?Sized>(
        &self,
        system: &mut S,
        t0: f64,
        y0: Vector<N>,
        t_end: f64,
        events: &mut [Event<'_, N>],
        observer: &mut dyn FnMut(&DenseOutput<N>),
    ) -> Result<Outcome<N>, OdeError> {
        self.integrate_tagged(system, t0, y0, t_end, events, observer)
    }

    /// [`Dopri5::integrate`] with tagged events: each [`EventRecord`] carries a clone of the tag
    /// of the event that fired.
    pub fn integrate_tagged<S: OdeSystem<N> + ?Sized, T: Clone>(
        &self,
        system: &mut S,
        t0: f64,
        y0: Vector<N>,
        t_end: f64,
        events: &mut [Event<'_, N, T>],
        observer: &mut dyn FnMut(&DenseOutput<N>),
    ) -> Result<Outcome<N, T>, OdeError> {
        let mut records = Vec::new();
        if t_end == t0 {
            if let Some(component) = y0.iter().position(|x| !x.is_finite()) {
                return Err(OdeError::NonFinite {
                    t: t0,
                    h: 0.0,
                    component,
                });
            }
            return Ok(Outcome {
                t: t0,
                y: y0,
                reason: StopReason::ReachedEnd,
                events: records,
                stats: Stats::default(),
                h_last: self.options.h_initial.unwrap_or(0.0),
            });
        }
        let tol = self.options.event_time_tol;
        let mut stepper = Stepper::new(&self.options, system, t0, y0, t_end)?;
        // Per-event work arrays, allocated once per call (not per step).
        let mut g_start: Vec<f64> = events.iter_mut().map(|e| (e.g)(t0, &y0)).collect();
        let mut g_end = vec![0.0; events.len()];
        let mut roots: Vec<Option<f64>> = vec![None; events.len()];
        loop {
            let status = stepper.step(system)?;
            let ta = stepper.dense().t_start();
            let tb = stepper.t();
            let yb = *stepper.y();
            let forward = tb > ta;
            for (i, ev) in events.iter_mut().enumerate() {
                g_end[i] = (ev.g)(tb, &yb);
                roots[i] = locate(ev, ta, g_start[i], tb, g_end[i], stepper.dense(), tol);
            }
            // Handle the located crossings in time order.
            let mut restarted = false;
            loop {
                let mut first: Option<(usize, f64)> = None;
                for (i, r) in roots.iter().enumerate() {
                    if let Some(t) = *r {
                        let earlier = match first {
                            None => true,
                            Some((_, tf)) => {
                                if forward {
                                    t < tf
                                } else {
                                    t > tf
                                }
                            }
                        };
                        if earlier {
                            first = Some((i, t));
                        }
                    }
                }
                let Some((e, te)) = first else { break };
                let ye = if te == tb {
                    yb
                } else {
                    stepper.dense().eval(te)
                };
                records.push(EventRecord {
                    index: e,
                    tag: events[e].tag.clone(),
                    t: te,
                    y: ye,
                });
                let action = (events[e].action)(te, &ye);
                match action {
                    EventAction::Stop => {
                        observer(&stepper.dense().truncated(te));
                        return Ok(Outcome {
                            t: te,
                            y: ye,
                            reason: StopReason::Event(e),
                            events: records,
                            stats: stepper.stats(),
                            h_last: stepper.h_last(),
                        });
                    }
                    EventAction::Reset(y_new) => {
                        observer(&stepper.dense().truncated(te));
                        let h_last = stepper.h_last();
                        stepper.restart(system, te, y_new)?;
                        for (i, ev) in events.iter_mut().enumerate() {
                            // The event that fired counts as on its surface (see `locate`).
                            g_start[i] = if i == e { 0.0 } else { (ev.g)(te, &y_new) };
                        }
                        if te == t_end {
                            return Ok(Outcome {
                                t: te,
                                y: y_new,
                                reason: StopReason::ReachedEnd,
                                events: records,
                                stats: stepper.stats(),
                                h_last,
                            });
                        }
                        restarted = true;
                        break;
                    }
                    EventAction::Continue => {
                        // Look for a further crossing of the same g later in this step; the
                        // other events' roots are unaffected.
                        // It counts as on its surface at te (see `locate`).
                        roots[e] = if te == tb {
                            None
                        } else {
                            locate(&mut events[e], te, 0.0, tb, g_end[e], stepper.dense(), tol)
                        };
                    }
                }
            }
            if restarted {
                // The rest of the step after the reset was discarded; the observer has seen it.
                continue;
            }
            observer(stepper.dense());
            g_start.copy_from_slice(&g_end);
            if status == StepStatus::ReachedEnd {
                return Ok(Outcome {
                    t: tb,
                    y: yb,
                    reason: StopReason::ReachedEnd,
                    events: records,
                    stats: stepper.stats(),
                    h_last: stepper.h_last(),
                });
            }
        }
    }
}

/// Finds the first crossing of `ev.g` in `(ta, tb]` given its values at both ends, on `dense`.
fn locate<const N: usize, T>(
    ev: &mut Event<'_, N, T>,
    ta: f64,
    ga: f64,
    tb: f64,
    gb: f64,
    dense: &DenseOutput<N>,
    tol: f64,
) -> Option<f64> {
    let (mut ta, mut ga) = (ta, ga);
    if ga == 0.0 {
        // On the surface at the start (exactly zero at t0, or it has just fired here): take
        // the sign `tol` later so that it does not fire again at once.
        let dt = tb - ta;
        let tp = ta + tol.min(0.5 * dt.abs()).copysign(dt);
        ga = (ev.g)(tp, &dense.eval(tp));
        ta = tp;
        if ga == 0.0 {
            return None;
        }
    }
    if !ev.direction.crosses(ga, gb, tb > ta) {
        return None;
    }
    if gb == 0.0 {
        return Some(tb);
    }
    let g = &mut ev.g;
    Some(numeric::root::brent_after(
        |t| g(t, &dense.eval(t)),
        ta,
        ga,
        tb,
        gb,
        tol,
    ))
}
