//! Events: continuous functions g(t, y) with a direction, a handler and a tag, located on
//! the dense output.

use crate::dense::DenseOutput;
use crate::system::Vector;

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

/// Finds the first crossing of `ev.g` in `(ta, tb]` given its values at both ends, on `dense`.
pub(crate) fn locate<const N: usize, T>(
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
