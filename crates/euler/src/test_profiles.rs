//! Nose profiles for the unit tests (the `aero` crate owns the production shapes).

/// Tangent ogive r/R at x/L = `xi` of a nose of length `lam` base radii: a circular arc of
/// radius (1 + lam^2)/2 tangent to the cylinder at the base.
pub(crate) fn tangent_ogive(xi: f64, lam: f64) -> f64 {
    let rho = 0.5 * (1.0 + lam * lam);
    let from_base = lam * (1.0 - xi);
    (rho * rho - from_base * from_base).max(0.0).sqrt() + 1.0 - rho
}
