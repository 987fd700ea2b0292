//! Inviscid axisymmetric Euler solver for the supersonic pressure (wave) drag of a body of
//! revolution (gamma = 1.4), std only.
//!
//! The solver knows a body as a profile r/R = f(x/L) of the nose, its fineness L/(2R) and
//! (for a whole body) straight afterbody segments, all in base radii; and the free-stream Mach
//! number. [`nose_wave_drag`] solves a nose followed by a short cylinder, [`body_wave_drag`] a
//! whole body segment by segment. Each solve is serial and deterministic; run several in
//! parallel from the caller (the `aero` crate tabulates nose solutions over fineness and Mach
//! nodes through rayon). [`REVISION`] names the numerics, for caches of results.
//!
//! ```
//! use euler::{EulerOptions, nose_wave_drag};
//!
//! // A 10 deg half-angle cone (fineness 0.5 / tan 10 deg = 2.84) at Mach 2, on a coarse grid.
//! let fineness = 0.5 / 10f64.to_radians().tan();
//! let options = EulerOptions { ni: 32, nj: 16, levels: 2, ..EulerOptions::default() };
//! let result = nose_wave_drag(&|xi: f64| xi, fineness, 2.0, &options).unwrap();
//! assert!(result.converged);
//! // Taylor-Maccoll: p_c/p_inf = 1.29 on this cone (NACA Report 1135, chart 6), so
//! // C_p = 0.29 / (0.7 M^2) = 0.104 over the whole cone, which is its wave drag on pi R^2
//! assert!((result.cd - 0.104).abs() < 0.005, "{}", result.cd);
//! ```
//!
//! Method (all textbook, written from the equations, no code copied):
//! - Cell-centred finite volume on a structured, body-fitted grid in the meridional (x, r)
//!   plane (Blazek, *Computational Fluid Dynamics: Principles and Applications*, 3rd ed. 2015,
//!   ch. 3-4 and 11; module `grid`). Axisymmetric form: cell volume V = A r_c per radian, face
//!   area = length times the face mid-radius, and the radial-momentum source p A (A the planar
//!   cell area); with straight faces this preserves a uniform axial stream exactly.
//! - Grid (C type in the meridional plane; modules `body`, `grid_gen`): i runs along the body
//!   from the tip over the nose and a short cylinder, j runs outward along straight rays from
//!   the body to an outer hyperbola ahead of the bow shock. Ray i = 0 is the symmetry axis
//!   upstream of the tip, so blunt tips (infinite slope) and pointed tips (a fan of rays) use
//!   the same topology. Body nodes are clustered at the tip and at the nose/cylinder joint,
//!   rays are clustered at the wall (geometric). The outer boundary follows Billig's sphere
//!   correlations for the bow shock standoff and vertex radius (Billig, J. Spacecraft Rockets
//!   4(6), 1967) with a margin, opening at the free-stream Mach angle plus a margin.
//! - Fluxes (module `hllc`): HLLC approximate Riemann solver with Einfeldt (Roe-average) wave
//!   speeds (Toro, *Riemann Solvers and Numerical Methods for Fluid Dynamics*, 3rd ed. 2009,
//!   sec. 10.4-10.6).
//! - Second order (module `muscl`) by MUSCL extrapolation of the primitive variables in index
//!   space with the van Albada limiter (Toro sec. 13.4 and 14.1; Blazek sec. 4.3.3).
//! - Steady state (modules `stepping`, `sequence`) by explicit multistage time stepping with
//!   local time steps (Blazek sec. 6.1.1 and 6.1.4), first-order start, grid sequencing
//!   (coarse solution injected as the initial guess of the next finer grid, Blazek sec. 9.4).
//! - Boundaries (module `boundary`): slip wall by a mirrored ghost cell (the HLLC flux of the
//!   mirrored pair is the wall pressure flux), axis by mirroring (zero face area), far field by
//!   a free-stream ghost state through the Riemann solver, outflow by zero-gradient
//!   extrapolation (supersonic exit).
//!
//! Drag (module `drag`): the wall pressure from the wall flux, minus p_inf, integrated over the
//! nose faces, on the base area pi R^2.
//!
//! Convergence: each level stops when the mean drag of the last `window` iterations differs
//! from the mean of the window before by less than `drag_tolerance` (10x looser on coarse
//! levels), or when the density residual has dropped by `residual_drop`. On pointed tips the
//! residual stalls near 1e-1..1e-2 of its maximum: a small limit cycle confined to the few
//! sliver cells of the ray fan at the tip; the drag is steady to better than 1e-4 there.
//! If the explicit scheme diverges, the whole sequence is retried once at half the CFL number.
//!
//! Limits: supersonic free stream only (M > 1; the exit is treated as supersonic). Near M 1.05
//! convergence is slow (about 3000 iterations, 3 s). The grid and domain are sized from the
//! free-stream Mach number only; no solution adaptation.
#![deny(missing_docs)]

mod body;
mod boundary;
mod drag;
mod error;
mod gas;
mod grid;
mod grid_gen;
mod hllc;
mod muscl;
mod options;
mod result;
mod sequence;
mod solver;
mod stepping;
#[cfg(test)]
mod test_profiles;

pub use error::EulerError;
pub use options::{AfterbodyClustering, EulerOptions};
pub use result::{EulerResult, WallPoint};

use body::Body;
use grid_gen::{build_grid, build_grid_on};
use sequence::solve_sequence;

/// Revision of the solver's numerics. Bump it with every change that can move a result
/// (scheme, grid generation, boundary conditions, convergence test, the meaning or default of
/// an option): stores of results key on it, and a new revision never reads an old one's.
pub const REVISION: u32 = 1;

/// x/L in [0, 1], profile(0) = 0, profile(1) = 1, followed by a cylinder of radius R.
/// `fineness` is L / (2R).
pub fn nose_wave_drag(
    profile: &dyn Fn(f64) -> f64,
    fineness: f64,
    mach: f64,
    opts: &EulerOptions,
) -> Result<EulerResult, EulerError> {
    if !(mach.is_finite() && mach > 1.0 && mach <= 20.0) {
        return Err(EulerError::Mach { mach });
    }
    let (fmin, fmax) = (0.25, 20.0);
    if !(fineness.is_finite() && (fmin..=fmax).contains(&fineness)) {
        return Err(EulerError::Fineness {
            fineness,
            min: fmin,
            max: fmax,
        });
    }
    if !(1..=5).contains(&opts.levels) {
        return Err(EulerError::Options {
            name: "levels",
            value: opts.levels as f64,
        });
    }
    if opts.ni < 8 || opts.nj < 8 {
        return Err(EulerError::Options {
            name: "ni/nj",
            value: opts.ni.min(opts.nj) as f64,
        });
    }
    if !(opts.cfl > 0.0 && opts.cfl < 2.0) {
        return Err(EulerError::Options {
            name: "cfl",
            value: opts.cfl,
        });
    }
    let fine = build_grid(profile, fineness, mach, opts)?;
    // one retry at half the CFL number if the explicit scheme blows up
    match solve_sequence(&fine, mach, opts.cfl, opts) {
        Err(EulerError::Diverged { .. }) => solve_sequence(&fine, mach, 0.5 * opts.cfl, opts),
        other => other,
    }
}

/// Inviscid pressure drag of a whole body of revolution, segment by segment: the nose
/// r/R = profile(x/L) of fineness L/(2R) as in [`nose_wave_drag`], followed by straight
/// segments `afterbody[k] = (length, end radius)` in base radii (cylinder, conical boattail,
/// a cylindrical sting-like extension, ...). The grid runs along the whole body with node
/// clustering at the tip, the nose joint and every afterbody break (`clus`); the rays behind
/// the nose are vertical (cells on sloped segments are sheared by the slope angle). The
/// outflow (end of the last segment) must be supersonic. Convergence is judged on the drag of
/// segment `monitor` (0 = nose). `segment_cd` of the result holds the integral of
/// C_p d(r^2)/R^2 over each segment: positive = drag (suction on a boattail is drag).
///
/// A converging segment straight into a cylinder makes a compression corner whose subsonic
/// pocket, at low supersonic Mach, feeds back onto the segment: continue the cone a little
/// before the cylinder and integrate over the real part only. Used to verify the boattail
/// method (test `verify_boattail`); the predictor does not call it (a whole body costs 5-30 s
/// per Mach number on one core).
pub fn body_wave_drag(
    profile: &dyn Fn(f64) -> f64,
    fineness: f64,
    afterbody: &[(f64, f64)],
    mach: f64,
    opts: &EulerOptions,
    clus: &AfterbodyClustering,
    monitor: usize,
) -> Result<EulerResult, EulerError> {
    if !(mach.is_finite() && mach > 1.0 && mach <= 20.0) {
        return Err(EulerError::Mach { mach });
    }
    if afterbody.is_empty() || monitor > afterbody.len() {
        return Err(EulerError::Options {
            name: "afterbody/monitor",
            value: monitor as f64,
        });
    }
    let body = Body::with_afterbody(profile, 2.0 * fineness, afterbody)?;
    let fine = build_grid_on(&body, mach, opts, monitor, clus)?;
    match solve_sequence(&fine, mach, opts.cfl, opts) {
        Err(EulerError::Diverged { .. }) => solve_sequence(&fine, mach, 0.5 * opts.cfl, opts),
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_profiles::tangent_ogive;

    #[test]
    fn too_few_cells_for_the_segments_is_an_error() {
        let profile = |xi: f64| tangent_ogive(xi, 9.44);
        let opts = EulerOptions {
            ni: 16,
            ..EulerOptions::default()
        };
        let afterbody = [(10.0, 1.0), (1.6, 0.65), (0.6, 0.52), (3.0, 0.52)];
        let clustering = AfterbodyClustering::default();
        let r = body_wave_drag(&profile, 4.72, &afterbody, 1.5, &opts, &clustering, 2);
        assert!(
            matches!(r, Err(EulerError::Options { name, .. }) if name.starts_with("ni")),
            "{r:?}"
        );
        let r = body_wave_drag(
            &profile,
            4.72,
            &[(f64::NAN, 1.0)],
            1.5,
            &opts,
            &clustering,
            1,
        );
        assert!(
            matches!(r, Err(EulerError::Options { value, .. }) if value.is_nan()),
            "{r:?}"
        );
    }
}
