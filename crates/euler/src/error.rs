//! The solver's error type (a hand-written `std::error::Error`: the crate is std only).

use std::fmt;

/// Errors of the Euler nose solver.
#[derive(Debug, Clone, PartialEq)]
pub enum EulerError {
    /// Mach number not supersonic or not finite.
    Mach {
        /// Offending Mach number.
        mach: f64,
    },
    /// Fineness ratio L / (2R) out of the supported range.
    Fineness {
        /// Offending fineness ratio.
        fineness: f64,
        /// Smallest supported.
        min: f64,
        /// Largest supported.
        max: f64,
    },
    /// The profile is not finite, negative, above 1 or does not reach r/R = 1 at x/L = 1.
    Profile {
        /// x/L where it failed.
        xi: f64,
        /// r/R returned there.
        r: f64,
    },
    /// Grid too small or options out of range.
    Options {
        /// Which option.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A grid cell with non-positive area (crossed rays).
    Grid {
        /// Cell index along the body.
        i: usize,
        /// Cell index away from the body.
        j: usize,
        /// Its signed area.
        area: f64,
    },
    /// The solution became non-finite or non-physical (negative density or pressure).
    Diverged {
        /// Grid level (0 = finest).
        level: usize,
        /// Iteration on that level.
        iteration: usize,
        /// Cell index along the body.
        i: usize,
        /// Cell index away from the body.
        j: usize,
    },
}

impl fmt::Display for EulerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            EulerError::Mach { mach } => write!(f, "Mach number {mach} is not supersonic"),
            EulerError::Fineness { fineness, min, max } => {
                write!(f, "fineness {fineness} outside {min}..{max}")
            }
            EulerError::Profile { xi, r } => write!(f, "bad nose profile r/R = {r} at x/L = {xi}"),
            EulerError::Options { name, value } => write!(f, "option {name} = {value} invalid"),
            EulerError::Grid { i, j, area } => {
                write!(f, "grid cell ({i}, {j}) has non-positive area {area}")
            }
            EulerError::Diverged {
                level,
                iteration,
                i,
                j,
            } => write!(
                f,
                "solution diverged at cell ({i}, {j}), level {level}, iteration {iteration}"
            ),
        }
    }
}

impl std::error::Error for EulerError {}
