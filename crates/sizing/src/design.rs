//! A design point (the two free parameters and the payload) and its slenderness constraint.

use serde::Serialize;

use crate::error::SizingError;

/// A design point: the two free parameters and the payload.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Design {
    /// Total length l, m.
    pub length_m: f64,
    /// Diameter d, m.
    pub diameter_m: f64,
    /// Scientific payload m_U, kg.
    pub payload_kg: f64,
}

impl Design {
    /// Slenderness l/d.
    pub fn slenderness(&self) -> f64 {
        self.length_m / self.diameter_m
    }
}

/// Checks the slenderness constraint of eq. (30), `min <= l/d <= max`.
pub fn check_slenderness(design: &Design, min: f64, max: f64) -> Result<(), SizingError> {
    let s = design.slenderness();
    if s >= min && s <= max {
        Ok(())
    } else {
        Err(SizingError::OutOfRange {
            what: "slenderness l/d",
            value: s,
            allowed: format!("{min} <= l/d <= {max} (eq. 30)"),
        })
    }
}
