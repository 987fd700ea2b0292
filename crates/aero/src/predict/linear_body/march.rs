//! The marching solution for the doublet distribution (see the module docs of
//! [`super`]) and the integrated normal-force slope and centre of pressure.

use super::input::{Formulation, LinearBodyError, Options, check, resample};

/// Normal-force slope and centre of pressure of the body at zero incidence.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyLift {
    /// dC_N/d(alpha) per rad on the reference area pi r_ref^2.
    pub cn_alpha_per_rad: f64,
    /// Centre of pressure from the nose tip (x = 0), m.
    pub xcp_m: f64,
    /// Largest beta |dR/dx| on the body: linear theory needs it small (see the module docs).
    pub max_beta_slope: f64,
    /// Number of panels used.
    pub panels: usize,
}

/// Normal-force slope per rad on the reference area pi r_ref^2, and centre of pressure from
/// x = 0, of a pointed body of revolution given by stations `x_m` (strictly increasing, from the
/// nose tip at 0) and `radii_m` (piecewise linear between the stations, 0 at the tip), in
/// linearized supersonic flow at free-stream Mach `mach` (> 1); default [`Options`].
#[cfg(test)]
pub fn normal_force_slope(
    x_m: &[f64],
    radii_m: &[f64],
    mach: f64,
    ref_radius_m: f64,
) -> Result<BodyLift, LinearBodyError> {
    normal_force_slope_with(x_m, radii_m, mach, ref_radius_m, &Options::default())
}

/// [`normal_force_slope`] with explicit numerical options.
pub fn normal_force_slope_with(
    x_m: &[f64],
    radii_m: &[f64],
    mach: f64,
    ref_radius_m: f64,
    options: &Options,
) -> Result<BodyLift, LinearBodyError> {
    let sol = solve(x_m, radii_m, mach, ref_radius_m, options)?;
    Ok(sol.lift)
}

/// Full solution on the stations: for diagnostics and tests.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Integrated result.
    pub lift: BodyLift,
    /// Stations, m.
    pub x_m: Vec<f64>,
    /// Radii at the stations, m.
    pub radius_m: Vec<f64>,
    /// Panel ends on the axis, xi_i = x_i - beta R_i, m.
    pub xi_m: Vec<f64>,
    /// Doublet strength g at the panel ends (per unit U alpha), m.
    pub doublet_m: Vec<f64>,
    /// dC_N_alpha/dx at the stations, per rad per m (on the reference area).
    pub dcn_dx_per_m: Vec<f64>,
    /// Phi at the surface points (per unit U alpha), m: the slender-body value is R.
    pub surface_potential_m: Vec<f64>,
}

impl Solution {
    /// Part of C_N_alpha (per rad, on the reference area) carried between stations `x0_m` and
    /// `x1_m` (trapezoidal rule on the stations inside; exact split at input stations, which are
    /// always stations): e.g. the nose, cylinder and boattail shares.
    #[cfg(test)]
    pub fn cn_alpha_between(&self, x0_m: f64, x1_m: f64) -> f64 {
        let mut cn = 0.0;
        for i in 0..self.x_m.len() - 1 {
            let (xa, xb) = (self.x_m[i], self.x_m[i + 1]);
            if xa >= x0_m && xb <= x1_m {
                cn += 0.5 * (xb - xa) * (self.dcn_dx_per_m[i] + self.dcn_dx_per_m[i + 1]);
            }
        }
        cn
    }
}

/// Panel-end terms for the field point at `x` with b = beta r, one per panel end of `xi`, into
/// `out`: at a = x - xi_j, (S, T, V) = (sqrt(a^2 - b^2), (a S + b^2 acosh(a/b))/2,
/// (a S - b^2 acosh(a/b))/2), all 0 for a <= b (outside the Mach cone). Two passes, the
/// square roots of every end first (`roots` holds them), then the logarithms and the terms:
/// the logarithm calls are then independent and the processor overlaps them (one loop made
/// each wait for its own square root; the same numbers, about a fifth faster).
fn kernel_terms(out: &mut [(f64, f64, f64)], xi: &[f64], x: f64, b: f64, roots: &mut Vec<f64>) {
    roots.clear();
    // NaN outside the cone, where it is not used
    roots.extend(
        xi.iter()
            .map(|&xi_j| ((x - xi_j - b) * (x - xi_j + b)).sqrt()),
    );
    for ((t, &xi_j), &s) in out.iter_mut().zip(xi).zip(roots.iter()) {
        let a = x - xi_j;
        *t = if a <= b {
            (0.0, 0.0, 0.0)
        } else {
            let b2a = b * b * ((a + s) / b).ln();
            (s, 0.5 * (a * s + b2a), 0.5 * (a * s - b2a))
        };
    }
}

/// For every station, the first station of the run it belongs to: consecutive stations with the
/// same radius (bit for bit, as the resampling of a cylinder makes them) and the same spacing
/// (to 1e-9 of it; resampled stations are evenly spaced to rounding).
fn uniform_runs(x: &[f64], r: &[f64]) -> Vec<usize> {
    let mut run = vec![0; x.len()];
    for i in 1..x.len() {
        let start = run[i - 1];
        let same_radius = r[i] == r[start];
        let h = x[i] - x[i - 1];
        let same_spacing = i - 1 == start || {
            let h0 = x[start + 1] - x[start];
            (h - h0).abs() <= 1e-9 * h0
        };
        run[i] = if same_radius && same_spacing {
            start
        } else if r[i] == r[i - 1] {
            i - 1 // a spacing change: a new run from the previous station
        } else {
            i // a radius change: a new run at this station
        };
    }
    run
}

/// Solves for the doublet distribution and integrates the normal force (see the module docs).
pub fn solve(
    x_in_m: &[f64],
    radii_in_m: &[f64],
    mach: f64,
    ref_radius_m: f64,
    options: &Options,
) -> Result<Solution, LinearBodyError> {
    check(x_in_m, radii_in_m, mach, ref_radius_m)?;
    let beta = (mach * mach - 1.0).sqrt();
    for k in 0..x_in_m.len() - 1 {
        let slope = (radii_in_m[k + 1] - radii_in_m[k]) / (x_in_m[k + 1] - x_in_m[k]);
        if beta * slope >= 1.0 {
            return Err(LinearBodyError::MachConeInsideBody {
                x_m: x_in_m[k],
                beta_slope: beta * slope,
            });
        }
    }
    let (x, r, slope) = resample(x_in_m, radii_in_m, options.panels);
    let n = x.len() - 1; // panels
    let xi: Vec<f64> = x.iter().zip(&r).map(|(x, r)| x - beta * r).collect();
    let tangency = options.formulation == Formulation::SurfaceTangency;

    // s[j] = g' on panel j; g[i] at xi_i.
    let mut s = vec![0.0; n];
    let mut g = vec![0.0; n + 1];
    let mut phi_x = vec![0.0; n + 1];
    let mut phi = vec![0.0; n + 1];
    // terms at the panel ends for the current field point
    let mut st = vec![(0.0, 0.0, 0.0); n + 1];
    let mut roots = Vec::with_capacity(n + 1);
    let run = uniform_runs(&x, &r);
    for i in 1..=n {
        let (xi_pt, ri) = (x[i], r[i]);
        let b = beta * ri;
        // On a run of equal radii and equal spacing (a cylinder), the field point and every
        // panel end of the run move one station together, so the terms of panel ends j >= 1
        // into the run are the previous field point's at j - 1 (the same distance x - xi to
        // rounding): only the ends before the run are new. This removes most of the square-law
        // work of a long cylinder.
        let fresh = if i >= 2 && run[i] == run[i - 1] && i - 1 > run[i] {
            st.copy_within(run[i]..i - 1, run[i] + 1);
            run[i] + 1
        } else {
            i
        };
        kernel_terms(&mut st[..fresh], &xi[..fresh], xi_pt, b, &mut roots);
        st[i] = (0.0, 0.0, 0.0); // a = b exactly at the own Mach-cone foot
        // known part from panels 0..i-1 (excluding the unknown s[i-1])
        let (mut sum_t, mut sum_s, mut sum_v) = (0.0, 0.0, 0.0);
        for j in 0..i - 1 {
            sum_t += s[j] * (st[j].1 - st[j + 1].1);
            sum_s += s[j] * (st[j].0 - st[j + 1].0);
            sum_v += s[j] * (st[j].2 - st[j + 1].2);
        }
        let (cs, ct, cv) = (st[i - 1].0, st[i - 1].1, st[i - 1].2);
        // Phi_r = -(sum_t + s ct)/r^2, Phi_x = (sum_s + s cs)/r
        // BC: Phi_r - eps R' Phi_x = -1
        let eps_slope = if tangency { slope[i] } else { 0.0 };
        let coef = -ct / (ri * ri) - eps_slope * cs / ri;
        let rhs = -1.0 + sum_t / (ri * ri) + eps_slope * sum_s / ri;
        let si = rhs / coef;
        s[i - 1] = si;
        g[i] = g[i - 1] + si * (xi[i] - xi[i - 1]);
        phi_x[i] = (sum_s + si * cs) / ri;
        phi[i] = (sum_v + si * cv) / ri;
    }

    let s_ref = std::f64::consts::PI * ref_radius_m * ref_radius_m;
    let dcn_dx: Vec<f64> = (0..=n)
        .map(|i| {
            let factor = if tangency {
                1.0 + slope[i] * slope[i]
            } else {
                1.0
            };
            2.0 * std::f64::consts::PI * r[i] * phi_x[i] * factor / s_ref
        })
        .collect();
    let (mut cn, mut moment) = (0.0, 0.0);
    for i in 0..n {
        let h = x[i + 1] - x[i];
        cn += 0.5 * h * (dcn_dx[i] + dcn_dx[i + 1]);
        moment += 0.5 * h * (x[i] * dcn_dx[i] + x[i + 1] * dcn_dx[i + 1]);
    }
    let max_beta_slope = slope.iter().fold(0.0f64, |m, s| m.max(beta * s.abs()));
    Ok(Solution {
        lift: BodyLift {
            cn_alpha_per_rad: cn,
            xcp_m: moment / cn,
            max_beta_slope,
            panels: n,
        },
        x_m: x,
        radius_m: r,
        xi_m: xi,
        doublet_m: g,
        dcn_dx_per_m: dcn_dx,
        surface_potential_m: phi,
    })
}
