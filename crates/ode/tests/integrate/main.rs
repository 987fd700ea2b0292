//! Accuracy, dense output, events and error handling of `Dopri5::integrate`.

use std::f64::consts::{FRAC_PI_2, PI};

use ode::{
    Controller, DenseOutput, Direction, Dopri5, Event, EventAction, OdeError, Options, StepStatus,
    StopReason, Vector,
};

/// y'' = -y as a first-order system; with y(0) = (1, 0) the solution is (cos t, -sin t).
fn oscillator(_t: f64, y: &Vector<2>) -> Vector<2> {
    Vector::<2>::new(y[1], -y[0])
}

fn no_observer() -> impl FnMut(&DenseOutput<2>) {
    |_d: &DenseOutput<2>| {}
}

mod accuracy;
mod errors;
mod events;
