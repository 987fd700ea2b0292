//! The Dormand–Prince 5(4) integrator with event location.

use crate::dense::DenseOutput;
use crate::error::OdeError;
use crate::event::{Event, EventAction, EventRecord, locate};
use crate::options::Options;
use crate::stats::Stats;
use crate::stepper::{StepStatus, Stepper};
use crate::system::{OdeSystem, Vector};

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
