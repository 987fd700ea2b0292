//! The input of the linear-theory body solution: the formulation and numerical options, the
//! errors, the checks of the stations and radii, and their resampling onto panels.

/// How the boundary condition and the incidence part of the pressure are linearized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// Phi_r = -1 at r = R(x) and C_p = -2 phi_x / U (Tsien's first-order problem).
    #[default]
    FirstOrder,
    /// Phi_r - R' Phi_x = -1 at r = R(x) and C_p incidence part -2 alpha cos(theta) Phi_x (1 + R'^2).
    SurfaceTangency,
}

/// Numerical options of [`normal_force_slope_with`](super::normal_force_slope_with).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Target number of axial panels (stations are added so that every input station is kept;
    /// 0 uses the input stations as they are).
    pub panels: usize,
    /// Boundary condition and pressure linearization.
    pub formulation: Formulation,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            panels: 200,
            formulation: Formulation::FirstOrder,
        }
    }
}

/// Invalid input to the linear-theory body solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinearBodyError {
    /// Mach number not finite or not above 1.
    #[error("Mach {mach} is not supersonic (need M > 1)")]
    NotSupersonic {
        /// The Mach number given.
        mach: f64,
    },
    /// Fewer than two stations, or stations and radii of different lengths.
    #[error("{stations} stations and {radii} radii: need at least 2 of each, equal counts")]
    BadStations {
        /// Number of stations.
        stations: usize,
        /// Number of radii.
        radii: usize,
    },
    /// Stations not starting at 0, not strictly increasing or not finite.
    #[error("station {index} at x = {x_m} m: stations must start at 0 and increase strictly")]
    StationsNotIncreasing {
        /// Index of the offending station.
        index: usize,
        /// Its value, m.
        x_m: f64,
    },
    /// Radius at the tip not 0, or a radius elsewhere not positive and finite.
    #[error(
        "radius {radius_m} m at station {index}: the tip radius must be 0 and the others positive"
    )]
    BadRadius {
        /// Index of the offending station.
        index: usize,
        /// Its radius, m.
        radius_m: f64,
    },
    /// Reference radius not positive and finite.
    #[error("reference radius {ref_radius_m} m must be positive and finite")]
    BadReferenceRadius {
        /// The reference radius given, m.
        ref_radius_m: f64,
    },
    /// beta dR/dx >= 1 on a segment: the body surface is steeper than the Mach cone, outside
    /// linear theory (and the marching scheme).
    #[error(
        "beta dR/dx = {beta_slope:.3} >= 1 on the segment from x = {x_m} m: outside linear theory"
    )]
    MachConeInsideBody {
        /// Start of the segment, m.
        x_m: f64,
        /// beta dR/dx there.
        beta_slope: f64,
    },
}

/// Resamples the polyline (x, r) so that every input station is kept and no interval exceeds
/// about L / `panels`; returns the stations, radii and the slope of the interval ending at each
/// station (0 at the tip).
pub(super) fn resample(
    x_m: &[f64],
    radii_m: &[f64],
    panels: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let length_m = x_m[x_m.len() - 1];
    let mut xs = vec![x_m[0]];
    let mut rs = vec![radii_m[0]];
    let mut slopes = vec![0.0];
    for k in 0..x_m.len() - 1 {
        let (x0, x1, r0, r1) = (x_m[k], x_m[k + 1], radii_m[k], radii_m[k + 1]);
        let n = if panels == 0 {
            1
        } else {
            (((x1 - x0) / length_m * panels as f64).round() as usize).max(1)
        };
        let slope = (r1 - r0) / (x1 - x0);
        for m in 1..=n {
            let f = m as f64 / n as f64;
            xs.push(if m == n { x1 } else { x0 + f * (x1 - x0) });
            rs.push(if m == n { r1 } else { r0 + f * (r1 - r0) });
            slopes.push(slope);
        }
    }
    (xs, rs, slopes)
}

pub(super) fn check(
    x_m: &[f64],
    radii_m: &[f64],
    mach: f64,
    ref_radius_m: f64,
) -> Result<(), LinearBodyError> {
    if !(mach.is_finite() && mach > 1.0) {
        return Err(LinearBodyError::NotSupersonic { mach });
    }
    if x_m.len() < 2 || x_m.len() != radii_m.len() {
        return Err(LinearBodyError::BadStations {
            stations: x_m.len(),
            radii: radii_m.len(),
        });
    }
    if !(ref_radius_m.is_finite() && ref_radius_m > 0.0) {
        return Err(LinearBodyError::BadReferenceRadius { ref_radius_m });
    }
    if x_m[0] != 0.0 {
        return Err(LinearBodyError::StationsNotIncreasing {
            index: 0,
            x_m: x_m[0],
        });
    }
    for i in 1..x_m.len() {
        if !(x_m[i].is_finite() && x_m[i] > x_m[i - 1]) {
            return Err(LinearBodyError::StationsNotIncreasing {
                index: i,
                x_m: x_m[i],
            });
        }
    }
    if radii_m[0] != 0.0 {
        return Err(LinearBodyError::BadRadius {
            index: 0,
            radius_m: radii_m[0],
        });
    }
    for (i, &r) in radii_m.iter().enumerate().skip(1) {
        if !(r.is_finite() && r > 0.0) {
            return Err(LinearBodyError::BadRadius {
                index: i,
                radius_m: r,
            });
        }
    }
    Ok(())
}
