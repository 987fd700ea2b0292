//! Unit tests of the linear-theory body solution: closed-form cones, slender limits, panel
//! convergence, shoulders, the two formulations, errors.

use super::input::*;
use super::march::*;

/// Tangent ogive of length `ln_m` and base radius `r_m` on `n` intervals: aero's
/// NoseShape::TangentOgive (rho = (R^2 + L^2)/(2R), r = sqrt(rho^2 - (L - x)^2) + R - rho).
fn tangent_ogive(ln_m: f64, r_m: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let lam = ln_m / r_m;
    let rho = 0.5 * (1.0 + lam * lam);
    (0..=n)
        .map(|k| {
            let f = k as f64 / n as f64;
            let u = lam * (1.0 - f);
            let r = if k == 0 {
                0.0
            } else {
                r_m * ((rho * rho - u * u).max(0.0).sqrt() + 1.0 - rho)
            };
            (f * ln_m, r)
        })
        .unzip()
}

/// Tangent parabola r = R xi (2 - xi), xi = x/L (the paper's nose).
fn tangent_parabola(ln_m: f64, r_m: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    (0..=n)
        .map(|k| {
            let f = k as f64 / n as f64;
            (f * ln_m, r_m * f * (2.0 - f))
        })
        .unzip()
}

/// Arcas body (NASA TN D-4013/4014 geometry, `crates/aero/data/validation/README.md`): tangent
/// ogive 0.270 m, r 0.0286 m; cylinder 0.724 m; conical boattail 0.0458 m to r 0.0186 m.
fn arcas() -> (Vec<f64>, Vec<f64>) {
    let (mut x, mut r) = tangent_ogive(0.270, 0.0286, 80);
    x.push(0.270 + 0.724);
    r.push(0.0286);
    x.push(0.270 + 0.724 + 0.0458);
    r.push(0.0186);
    (x, r)
}

/// Closed-form first-order (Tsien) linear-theory cone, derived for this module: g = C xi,
/// Phi_r = -(C/delta^2) A(t), A = (sqrt(1 - t^2) + t^2 acosh(1/t))/2, t = beta tan(delta);
/// Phi_r = -1 gives C; C_N_alpha (base area) = C sqrt(1 - t^2)/delta^2.
fn cone_closed_form(t: f64) -> f64 {
    let w = (1.0 - t * t).sqrt();
    2.0 * w / (w + t * t * (1.0 / t).acosh())
}

#[test]
fn cone_reproduces_the_closed_form_linear_solution() {
    // exact to rounding: the conical doublet distribution g = C xi is piecewise linear
    for (mach, delta_deg) in [
        (1.2, 3.0),
        (2.0, 5.0),
        (3.0, 10.0),
        (4.0, 12.0),
        (1.5, 25.0),
    ] {
        let beta = (mach * mach - 1.0f64).sqrt();
        let tan_d = f64::to_radians(delta_deg).tan();
        let lift = normal_force_slope(&[0.0, 2.0], &[0.0, 2.0 * tan_d], mach, 2.0 * tan_d).unwrap();
        let expected = cone_closed_form(beta * tan_d);
        assert!(
            (lift.cn_alpha_per_rad - expected).abs() < 1e-9,
            "M {mach} cone {delta_deg} deg: expected {expected}, got {}, threshold 1e-9",
            lift.cn_alpha_per_rad
        );
        // the trapezoidal moment of a linear loading has an O(h^2) error
        assert!(
            (lift.xcp_m - 4.0 / 3.0).abs() < 1e-4,
            "cone x_cp: expected 2L/3 = 1.3333, got {}, threshold 1e-4",
            lift.xcp_m
        );
    }
}

#[test]
fn slender_cone_tends_to_two() {
    // slender-body theory: C_N_alpha = 2 on the base area as beta tan(delta) -> 0
    let mut previous = 0.0;
    for t in [0.2, 0.05, 0.01, 0.002] {
        let tan_d = 0.05;
        let mach = ((t / tan_d) * (t / tan_d) + 1.0f64).sqrt();
        let cn = normal_force_slope(&[0.0, 1.0], &[0.0, tan_d], mach, tan_d)
            .unwrap()
            .cn_alpha_per_rad;
        assert!(
            cn > previous,
            "t {t}: {cn} not above {previous} (should rise towards 2)"
        );
        previous = cn;
    }
    assert!(
        (previous - 2.0).abs() < 1e-4,
        "t 0.002: expected 2, got {previous}, threshold 1e-4"
    );
}

#[test]
fn nose_cylinder_and_boattail_slender_limits() {
    // slender-body theory: nose-cylinder 2, boattail 2 ((d_b/d)^2 - 1), at beta R/L -> 0
    let (mut x, mut r) = tangent_parabola(5.0, 0.25, 100);
    x.push(15.0);
    r.push(0.25);
    let mach = 1.0001; // beta = 0.014, beta R / L_nose = 7e-4
    let sol = solve(&x, &r, mach, 0.25, &Options::default()).unwrap();
    let cn = sol.lift.cn_alpha_per_rad;
    assert!(
        (cn - 2.0).abs() < 1e-3,
        "nose-cylinder: expected 2, got {cn}, threshold 1e-3"
    );
    x.push(16.0);
    r.push(0.15);
    let sol = solve(&x, &r, mach, 0.25, &Options::default()).unwrap();
    let boattail = sol.cn_alpha_between(15.0, 16.0);
    let expected = 2.0 * ((0.15f64 / 0.25).powi(2) - 1.0);
    assert!(
        (boattail - expected).abs() < 0.005 * expected.abs(),
        "boattail: expected {expected}, got {boattail}, threshold 0.5 %"
    );
}

#[test]
fn panel_convergence_on_the_arcas_body() {
    let (x, r) = arcas();
    for mach in [1.503, 2.305, 3.965] {
        let fine = normal_force_slope_with(
            &x,
            &r,
            mach,
            0.0286,
            &Options {
                panels: 1600,
                ..Options::default()
            },
        )
        .unwrap()
        .cn_alpha_per_rad;
        // the default and the predictor's setting
        for panels in [200, super::super::LINEAR_BODY_PANELS] {
            let coarse = normal_force_slope_with(
                &x,
                &r,
                mach,
                0.0286,
                &Options {
                    panels,
                    ..Options::default()
                },
            )
            .unwrap()
            .cn_alpha_per_rad;
            assert!(
                (coarse - fine).abs() < 0.01 * fine,
                "M {mach}: {panels} panels {coarse} vs 1600 panels {fine}, threshold 1 %"
            );
        }
    }
}

#[test]
fn no_oscillation_behind_a_shoulder() {
    // First-kind Volterra marching can oscillate: look for zig-zags in the increments of
    // g' on the cylinder behind a 10 deg cone (a slope discontinuity), both formulations.
    let rb = 1.0;
    let ln = rb / 10f64.to_radians().tan();
    for formulation in [Formulation::FirstOrder, Formulation::SurfaceTangency] {
        for mach in [1.2, 2.0, 3.0] {
            let o = Options {
                formulation,
                ..Options::default()
            };
            let sol = solve(&[0.0, ln, ln + 10.0], &[0.0, rb, rb], mach, rb, &o).unwrap();
            let s: Vec<f64> = (0..sol.xi_m.len() - 1)
                .filter(|&j| sol.x_m[j] >= ln)
                .map(|j| {
                    (sol.doublet_m[j + 1] - sol.doublet_m[j]) / (sol.xi_m[j + 1] - sol.xi_m[j])
                })
                .collect();
            let d: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
            // a zig-zag is two sign flips in a row; isolated flips are the smooth, damped
            // undulation of the carry-over, which is physical
            let flip = |k: usize| d[k] * d[k + 1] < 0.0;
            let zigzags = (0..d.len().saturating_sub(2))
                .filter(|&k| flip(k) && flip(k + 1))
                .count();
            assert!(
                zigzags == 0,
                "{formulation:?} M {mach}: {zigzags} zig-zags in the g' increments (threshold 0)"
            );
        }
    }
    // Near M = 1 (beta R below a panel length) the slender-body g = d(R^2)/dx jumps at the
    // shoulder, which a continuous g cannot follow: a damped overshoot over a few panels.
    let sol = solve(
        &[0.0, ln, ln + 10.0],
        &[0.0, rb, rb],
        1.0001,
        rb,
        &Options::default(),
    )
    .unwrap();
    let j = sol.x_m.iter().position(|&x| x == ln).unwrap();
    let ratio = sol.doublet_m[j + 4].abs() / sol.doublet_m[j];
    assert!(
        ratio < 0.01,
        "M 1.0001: |g| 4 panels behind the shoulder is {ratio} of g there (threshold 0.01)"
    );
}

#[test]
fn cylinder_loading_decays_far_aft() {
    // Behind the nose the cylinder loading (carry-over) changes sign and decays: after 40
    // diameters it is below 1 % of the peak nose loading.
    let (mut x, mut r) = tangent_ogive(0.27, 0.0286, 60);
    x.push(0.27 + 80.0 * 0.0286);
    r.push(0.0286);
    for mach in [1.503, 2.965] {
        let sol = solve(
            &x,
            &r,
            mach,
            0.0286,
            &Options {
                panels: 600,
                ..Options::default()
            },
        )
        .unwrap();
        let peak = sol.dcn_dx_per_m.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let last = sol.dcn_dx_per_m[sol.dcn_dx_per_m.len() - 1].abs();
        assert!(
            last < 0.01 * peak,
            "M {mach}: loading at the end {last} vs peak {peak}, threshold 1 %"
        );
    }
}

#[test]
fn surface_potential_form_agrees_with_the_pressure_integral() {
    // With Phi_r = -1: int R Phi_x dx = R_L Phi_s(L) + int R' (R - Phi_s) dx (by parts).
    let (x, r) = arcas();
    for mach in [1.503, 3.965] {
        let sol = solve(&x, &r, mach, 0.0286, &Options::default()).unwrap();
        let n = sol.x_m.len() - 1;
        let mut integral = 0.0;
        for i in 0..n {
            let slope = (sol.radius_m[i + 1] - sol.radius_m[i]) / (sol.x_m[i + 1] - sol.x_m[i]);
            let mid = |v: &[f64]| 0.5 * (v[i] + v[i + 1]);
            integral += (sol.x_m[i + 1] - sol.x_m[i])
                * slope
                * (mid(&sol.radius_m) - mid(&sol.surface_potential_m));
        }
        let by_parts =
            2.0 * (sol.radius_m[n] * sol.surface_potential_m[n] + integral) / (0.0286 * 0.0286);
        let cn = sol.lift.cn_alpha_per_rad;
        assert!(
            (by_parts - cn).abs() < 0.01 * cn,
            "M {mach}: by parts {by_parts} vs pressure integral {cn}, threshold 1 %"
        );
    }
}

#[test]
fn errors_name_the_offending_values() {
    let x = [0.0, 1.0];
    let r = [0.0, 0.1];
    assert_eq!(
        normal_force_slope(&x, &r, 1.0, 0.1),
        Err(LinearBodyError::NotSupersonic { mach: 1.0 })
    );
    assert!(matches!(
        normal_force_slope(&x, &r, 12.0, 0.1),
        Err(LinearBodyError::MachConeInsideBody { beta_slope, .. }) if beta_slope > 1.0
    ));
    assert!(matches!(
        normal_force_slope(&[0.0, 1.0, 1.0], &[0.0, 0.1, 0.1], 2.0, 0.1),
        Err(LinearBodyError::StationsNotIncreasing { index: 2, .. })
    ));
    assert!(matches!(
        normal_force_slope(&x, &[0.01, 0.1], 2.0, 0.1),
        Err(LinearBodyError::BadRadius { index: 0, .. })
    ));
    assert!(matches!(
        normal_force_slope(&x, &r, 2.0, 0.0),
        Err(LinearBodyError::BadReferenceRadius { .. })
    ));
}
