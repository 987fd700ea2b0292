//! Angle wrapping, the one leaf that `frames`, `angles` and `time` all use.

/// Wraps an angle into (-pi, pi].
pub fn wrap_pi(x_rad: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let y = x_rad.rem_euclid(TAU); // [0, 2 pi)
    if y > PI { y - TAU } else { y }
}
