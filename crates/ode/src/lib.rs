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
mod dopri5;
mod error;
mod event;
mod options;
mod stats;
mod stepper;
mod system;
mod tableau;

pub use dense::DenseOutput;
pub use dopri5::{Dopri5, Outcome, StopReason};
pub use error::OdeError;
pub use event::{Direction, Event, EventAction, EventFn, EventHandler, EventRecord};
pub use options::{Controller, Options};
pub use stats::Stats;
pub use stepper::{StepStatus, Stepper};
pub use system::{OdeSystem, Vector};
