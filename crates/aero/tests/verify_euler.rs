//! Verification of srocket's axisymmetric Euler nose solver (the `euler` crate) against
//! exact inviscid solutions. Its validation against measured nose drag is
//! `validate_nose_wave_drag.rs`.
//!
//! Cones: the cone surface pressure from the Euler solver against a Taylor-Maccoll conical-flow solution
//! integrated here (Taylor and Maccoll, Proc. R. Soc. A 139, 1933; ODE in the form of
//! Anderson, Modern Compressible Flow, 3rd ed., sec. 10.4).
//!
//! Tolerance: |Cp_euler - Cp_TM| <= 2 % of Cp_TM at every wall face with 0.3 <= x/L <= 0.9
//! on the cone part of a cone-cylinder (half-angles 10 and 20 deg, M 2 and 3).
//! The integrator itself is checked against NACA Report 1135 (Ames Research Staff 1953),
//! charts 5 and 6 (cone shock angle and surface pressure), read to chart accuracy:
//! 10 deg cone at M 2: shock 31.2 deg, p_c/p_inf 1.29.
//!
//! Blunt tips and the supported range:
//!
//! Stagnation pressure: on a blunt nose the wall pressure at the stagnation point equals the
//! pitot pressure behind a normal shock (Rayleigh pitot formula, NACA Report 1135, eq. 100).
//! Tolerance: the first wall face (within 0.01 R of the axis) within 2 % of Cp_max.
//!
//! Range: fineness 0.5 and 10, blunt and pointed, M 1.1 and 6 must converge to a finite,
//! positive drag.

use aero::geometry::NoseShape;
use euler::{EulerOptions, nose_wave_drag};

const G: f64 = 1.4;

/// r/R = profile(x/L) of an aero nose shape of fineness L/d.
fn profile(shape: NoseShape, fineness: f64) -> impl Fn(f64) -> f64 {
    let lam = 2.0 * fineness;
    move |xi: f64| shape.radius_ratio(xi, lam)
}

/// Taylor-Maccoll: returns (cone half-angle rad, cone surface p/p_inf) for shock angle `beta`.
fn taylor_maccoll(mach: f64, beta: f64) -> (f64, f64) {
    let mn1 = mach * beta.sin();
    let delta = (2.0 / beta.tan() * (mn1 * mn1 - 1.0)
        / (mach * mach * (G + (2.0 * beta).cos()) + 2.0))
        .atan();
    let mn2 = ((1.0 + 0.5 * (G - 1.0) * mn1 * mn1) / (G * mn1 * mn1 - 0.5 * (G - 1.0))).sqrt();
    let m2 = mn2 / (beta - delta).sin();
    let p2 = 1.0 + 2.0 * G / (G + 1.0) * (mn1 * mn1 - 1.0);
    let v = (2.0 / ((G - 1.0) * m2 * m2) + 1.0).powf(-0.5);
    // y = (V_r, V_theta), d/dtheta, integrate from beta towards the axis (negative step)
    let rhs = |th: f64, y: [f64; 2]| -> [f64; 2] {
        let a2 = 0.5 * (G - 1.0) * (1.0 - y[0] * y[0] - y[1] * y[1]);
        [
            y[1],
            (y[1] * y[1] * y[0] - a2 * (2.0 * y[0] + y[1] / th.tan())) / (a2 - y[1] * y[1]),
        ]
    };
    let mut y = [v * (beta - delta).cos(), -v * (beta - delta).sin()];
    let mut th = beta;
    let h = -1e-5;
    loop {
        let k1 = rhs(th, y);
        let k2 = rhs(
            th + 0.5 * h,
            [y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]],
        );
        let k3 = rhs(
            th + 0.5 * h,
            [y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]],
        );
        let k4 = rhs(th + h, [y[0] + h * k3[0], y[1] + h * k3[1]]);
        let yn = [
            y[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            y[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
        ];
        if yn[1] >= 0.0 {
            // linear interpolation to V_theta = 0
            let f = y[1] / (y[1] - yn[1]);
            let thc = th + f * h;
            let vc = y[0] + f * (yn[0] - y[0]);
            let mc2 = 2.0 / (G - 1.0) * vc * vc / (1.0 - vc * vc);
            let pc = p2
                * ((1.0 + 0.5 * (G - 1.0) * m2 * m2) / (1.0 + 0.5 * (G - 1.0) * mc2))
                    .powf(G / (G - 1.0));
            return (thc, pc);
        }
        y = yn;
        th += h;
    }
}

/// Shock angle and cone p/p_inf for a cone half-angle (bisection on the shock angle, weak branch).
fn cone(mach: f64, half_angle: f64) -> (f64, f64) {
    let (mut lo, mut hi) = ((1.0 / mach).asin() + 1e-6, (1.0 / mach).asin() + 0.6);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if taylor_maccoll(mach, mid).0 < half_angle {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let beta = 0.5 * (lo + hi);
    (beta, taylor_maccoll(mach, beta).1)
}

#[test]
fn taylor_maccoll_matches_naca_1135() {
    let (beta, pc) = cone(2.0, 10f64.to_radians());
    let beta_deg = beta.to_degrees();
    println!("10 deg cone M 2: shock {beta_deg:.2} deg, p_c/p_inf {pc:.4}");
    assert!(
        (beta_deg - 31.2).abs() <= 0.3,
        "shock angle: expected 31.2, got {beta_deg:.2}, threshold 0.3 deg"
    );
    assert!(
        (pc - 1.29).abs() <= 0.02,
        "p_c/p_inf: expected 1.29, got {pc:.4}, threshold 0.02"
    );
}

#[test]
#[ignore = "slow: four default-grid Euler solves of cones, about 2 s"]
fn validate_cone_surface_pressure_taylor_maccoll() {
    let mut failures = Vec::new();
    for deg in [10.0f64, 20.0] {
        let half = deg.to_radians();
        let fineness = 0.5 / half.tan();
        let length = 2.0 * fineness;
        for mach in [2.0, 3.0] {
            let (beta, pc) = cone(mach, half);
            let cp_tm = (pc - 1.0) / (0.5 * G * mach * mach);
            let r = nose_wave_drag(&|x: f64| x, fineness, mach, &EulerOptions::default()).unwrap();
            assert!(r.converged, "cone {deg} M {mach} not converged");
            let mut worst = 0.0f64;
            for w in r
                .wall
                .iter()
                .filter(|w| w.x >= 0.3 * length && w.x <= 0.9 * length)
            {
                let err = (w.cp - cp_tm) / cp_tm;
                if err.abs() > worst.abs() {
                    worst = err;
                }
                if err.abs() > 0.02 {
                    failures.push(format!(
                        "cone {deg} M {mach} x/L {:.3}: expected Cp {cp_tm:.5}, Euler {:.5}, error {:.2} % > 2 %",
                        w.x / length, w.cp, 100.0 * err
                    ));
                }
            }
            println!(
                "cone {deg} deg M {mach}: TM shock {:.2} deg Cp {cp_tm:.5}; Euler worst error {:+.2} % (cd {:.5}, {} it)",
                beta.to_degrees(),
                100.0 * worst,
                r.cd,
                r.iterations
            );
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn cp_max(mach: f64) -> f64 {
    let g: f64 = 1.4;
    let m2 = mach * mach;
    let p02 = ((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))).powf(g / (g - 1.0))
        * (1.0 - g + 2.0 * g * m2)
        / (g + 1.0);
    (p02 - 1.0) / (0.5 * g * m2)
}

#[test]
#[ignore = "slow: nine default-grid Euler solves of blunt noses, about 4 s"]
fn verify_stagnation_pressure_blunt_noses() {
    let mut failures = Vec::new();
    for (name, shape) in [
        ("hemisphere", NoseShape::Ellipsoid),
        ("power_0.25", NoseShape::Power { n: 0.25 }),
        ("power_0.5", NoseShape::Power { n: 0.5 }),
    ] {
        let profile = profile(shape, 0.5);
        for mach in [1.2, 3.0, 6.0] {
            let r = nose_wave_drag(&profile, 0.5, mach, &EulerOptions::default()).unwrap();
            let w = r.wall[0];
            let expected = cp_max(mach);
            let err = (w.cp - expected) / expected;
            println!(
                "{name} M {mach}: stagnation Cp {:.4} at r {:.4}, Rayleigh {expected:.4}, error {:+.2} %",
                w.cp,
                w.r,
                100.0 * err
            );
            assert!(w.r < 0.01, "first wall face at r {} not near the axis", w.r);
            if err.abs() > 0.02 {
                failures.push(format!("{name} M {mach}: expected Cp {expected:.4}, Euler {:.4}, |error| {:.2} % > 2 %", w.cp, 100.0 * err.abs()));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "slow: sixteen default-grid Euler solves at the fineness and Mach ends (M 1.1 slow to converge), about 10 s"]
fn verify_range_converges() {
    let mut failures = Vec::new();
    for fineness in [0.5, 10.0] {
        for (name, shape) in [
            ("power_0.25", NoseShape::Power { n: 0.25 }),
            ("tangent_ogive", NoseShape::TangentOgive),
            ("cone", NoseShape::Cone),
            ("von_karman", NoseShape::Haack { c: 0.0 }),
        ] {
            let profile = profile(shape, fineness);
            for mach in [1.1, 6.0] {
                match nose_wave_drag(&profile, fineness, mach, &EulerOptions::default()) {
                    Ok(r) => {
                        println!(
                            "{name} fineness {fineness} M {mach}: cd {:.5}, {} it, converged {}",
                            r.cd, r.iterations, r.converged
                        );
                        if !(r.converged && r.cd.is_finite() && r.cd > 0.0) {
                            failures.push(format!(
                                "{name} fineness {fineness} M {mach}: cd {}, converged {}",
                                r.cd, r.converged
                            ));
                        }
                    }
                    Err(e) => failures.push(format!("{name} fineness {fineness} M {mach}: {e}")),
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
