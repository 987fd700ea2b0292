//! Property tests of the prediction: symmetry, small-angle consistency, roll independence,
//! finiteness and continuity over the flight envelope, for the paper's sized configuration
//! (l = 7.29 m, d = 0.36 m) and the blunt corner of its grid (l = 3 m, d = 1.5 m).

mod common;

use aero::predict::{FlightCondition, Predictor, SurfaceLawNoseDrag};

fn configs() -> Vec<(&'static str, Predictor)> {
    vec![
        (
            "paper 7.29 x 0.36",
            Predictor::new(&common::paper(7.29, 0.36), &SurfaceLawNoseDrag).unwrap(),
        ),
        (
            "blunt corner 3 x 1.5",
            Predictor::new(&common::paper(3.0, 1.5), &SurfaceLawNoseDrag).unwrap(),
        ),
    ]
}

fn cond(mach: f64, alpha_deg: f64, beta_deg: f64) -> FlightCondition {
    FlightCondition {
        mach,
        reynolds: 5e7,
        alpha_rad: alpha_deg.to_radians(),
        beta_rad: beta_deg.to_radians(),
    }
}

const MACHS: [f64; 12] = [
    0.2, 0.5, 0.8, 0.95, 1.0, 1.05, 1.2, 1.5, 2.0, 3.5, 6.0, 10.0,
];
const ANGLES_DEG: [f64; 6] = [0.0, 1.0, 2.5, 4.0, 7.0, 10.0];

#[test]
fn drag_even_lift_odd_in_alpha_side_force_odd_in_beta() {
    for (name, p) in configs() {
        for &m in &MACHS {
            for &a in &ANGLES_DEG {
                for &b in &ANGLES_DEG {
                    let c = p.coefficients(cond(m, a, b));
                    let ma = p.coefficients(cond(m, -a, b));
                    let mb = p.coefficients(cond(m, a, -b));
                    let tol = 1e-12 * (1.0 + c.cd.abs());
                    let ctx = format!("{name} M {m} alpha {a} beta {b}");
                    assert!(
                        (ma.cd - c.cd).abs() < tol,
                        "{ctx}: C_D(-a) {} vs {}",
                        ma.cd,
                        c.cd
                    );
                    assert!(
                        (mb.cd - c.cd).abs() < tol,
                        "{ctx}: C_D(-b) {} vs {}",
                        mb.cd,
                        c.cd
                    );
                    assert!(
                        (ma.cl + c.cl).abs() < tol,
                        "{ctx}: C_L(-a) {} vs -{}",
                        ma.cl,
                        c.cl
                    );
                    assert!(
                        (mb.cq + c.cq).abs() < tol,
                        "{ctx}: C_Q(-b) {} vs -{}",
                        mb.cq,
                        c.cq
                    );
                    assert!((ma.cq - c.cq).abs() < tol, "{ctx}: C_Q even in alpha");
                    assert!((mb.cl - c.cl).abs() < tol, "{ctx}: C_L even in beta");
                }
            }
        }
    }
}

#[test]
fn lift_slope_is_normal_force_slope_minus_axial_force_at_small_alpha() {
    // C_L = C_N cos a - C_A sin a, so dC_L/da(0) = C_N_alpha - C_A0. The viscous crossflow
    // term (O(alpha^2) in C_N) adds about 1.6 alpha_rad relative at l/d = 20, i.e. 3e-5 at
    // 0.001 deg; threshold 1e-3.
    for (name, p) in configs() {
        for &m in &MACHS {
            let a = 0.001_f64.to_radians();
            let c = p.coefficients(cond(m, 0.001, 0.0));
            let c0 = p.coefficients(cond(m, 0.0, 0.0));
            let expected = (p.normal_force_slope(m) - c0.cd) * a;
            let rel = (c.cl - expected).abs() / expected.abs();
            assert!(
                rel < 1e-3,
                "{name} M {m}: C_L {} vs (C_N_alpha - C_A0) alpha {expected} (rel {rel:e}, threshold 1e-3)",
                c.cl
            );
            assert!(c.cl > 0.0, "{name} M {m}: C_L {} not positive", c.cl);
        }
    }
}

#[test]
fn normal_force_depends_on_the_total_angle_only() {
    // four panels in cruciform: roll-independent, so sqrt(C_N^2 + C_Y^2) depends on alpha_t only
    for (name, p) in configs() {
        for &m in &[0.5, 1.2, 4.0] {
            let reference = p.body_coefficients(cond(m, 8.0, 0.0));
            // pick beta so that cos a cos b = cos 8 deg with a = 5 deg
            let a = 5f64.to_radians();
            let b = (8f64.to_radians().cos() / a.cos()).acos();
            let c = p.body_coefficients(FlightCondition {
                mach: m,
                reynolds: 5e7,
                alpha_rad: a,
                beta_rad: b,
            });
            let n_ref = reference.cn.hypot(reference.cy);
            let n = c.cn.hypot(c.cy);
            assert!(
                (n - n_ref).abs() < 1e-12 * n_ref,
                "{name} M {m}: |C_N,t| {n} vs {n_ref}"
            );
            assert!(
                (c.ca - reference.ca).abs() < 1e-14,
                "{name}: C_A changed with roll"
            );
        }
    }
}

#[test]
fn coefficients_are_finite_and_physical_over_the_envelope() {
    for (name, p) in configs() {
        for i in 0..=98 {
            let m = 0.2 + 0.1 * i as f64;
            for &re in &[1e5, 1e6, 1e8, 1e9] {
                for &a in &ANGLES_DEG {
                    for &b in &ANGLES_DEG {
                        let c = p.coefficients(FlightCondition {
                            mach: m,
                            reynolds: re,
                            alpha_rad: a.to_radians(),
                            beta_rad: b.to_radians(),
                        });
                        let ctx = format!("{name} M {m:.1} Re {re:e} alpha {a} beta {b}: {c:?}");
                        assert!(
                            c.cd.is_finite() && c.cl.is_finite() && c.cq.is_finite(),
                            "{ctx}"
                        );
                        assert!(c.cd > 0.0 && c.cd < 10.0, "{ctx}");
                        assert!(c.cl >= 0.0 && c.cq >= 0.0, "{ctx}");
                    }
                }
            }
        }
    }
}

#[test]
fn coefficients_are_continuous_in_mach() {
    // no jumps between the subsonic, transonic and supersonic branches: steps of 0.001 in Mach
    // change C_D and C_L (at 4 deg) by less than 1 %
    for (name, p) in configs() {
        let mut last = p.coefficients(cond(0.2, 4.0, 0.0));
        for i in 1..=9800 {
            let m = 0.2 + 0.001 * i as f64;
            let c = p.coefficients(cond(m, 4.0, 0.0));
            for (what, x, y) in [("C_D", last.cd, c.cd), ("C_L", last.cl, c.cl)] {
                assert!(
                    (y - x).abs() < 0.01 * x.abs(),
                    "{name} M {m:.3}: {what} jumps {x} -> {y} (threshold 1 %)"
                );
            }
            last = c;
        }
    }
}

#[test]
fn grid_matches_pointwise_prediction() {
    let p = Predictor::new(&common::paper(7.29, 0.36), &SurfaceLawNoseDrag).unwrap();
    let mach = [0.5, 1.1, 3.0];
    let re = [1e6, 1e8];
    let alpha: Vec<f64> = [0.0, 2.0, 10.0]
        .iter()
        .map(|d: &f64| d.to_radians())
        .collect();
    let beta: Vec<f64> = [0.0, 5.0].iter().map(|d: &f64| d.to_radians()).collect();
    let grid = p.coefficients_grid(&mach, &re, &alpha, &beta);
    assert_eq!(grid.len(), 3 * 2 * 3 * 2);
    for (im, &m) in mach.iter().enumerate() {
        for (ir, &r) in re.iter().enumerate() {
            for (ia, &a) in alpha.iter().enumerate() {
                for (ib, &b) in beta.iter().enumerate() {
                    let g = grid[((im * re.len() + ir) * alpha.len() + ia) * beta.len() + ib];
                    let c = p.coefficients(FlightCondition {
                        mach: m,
                        reynolds: r,
                        alpha_rad: a,
                        beta_rad: b,
                    });
                    assert_eq!(g, c, "M {m} Re {r} alpha {a} beta {b}");
                }
            }
        }
    }
}

#[test]
fn invalid_conditions_give_nan_not_a_default() {
    let p = Predictor::new(&common::paper(7.29, 0.36), &SurfaceLawNoseDrag).unwrap();
    for (m, re) in [
        (0.0, 1e7),
        (-1.0, 1e7),
        (f64::NAN, 1e7),
        (2.0, 0.0),
        (2.0, f64::INFINITY),
    ] {
        let c = p.coefficients(FlightCondition {
            mach: m,
            reynolds: re,
            alpha_rad: 0.05,
            beta_rad: 0.0,
        });
        assert!(c.cd.is_nan(), "M {m} Re {re}: C_D {}", c.cd);
    }
}

#[test]
fn drag_of_the_paper_rocket_is_plausible() {
    // order-of-magnitude bands for a slender finned rocket (l/d 20): subsonic C_D0 0.2-0.6,
    // peak near M 1-1.3 higher than subsonic, hypersonic lower than the peak
    let p = Predictor::new(&common::paper(7.29, 0.36), &SurfaceLawNoseDrag).unwrap();
    let cd = |m: f64| p.coefficients(cond(m, 0.0, 0.0)).cd;
    let (sub, peak, hyper) = (cd(0.5), cd(1.15), cd(8.0));
    println!("C_D0: M 0.5 {sub:.3}, M 1.15 {peak:.3}, M 8 {hyper:.3}");
    assert!((0.2..0.6).contains(&sub), "subsonic C_D0 {sub}");
    assert!(
        peak > sub && peak > hyper,
        "transonic peak {peak}, sub {sub}, hyper {hyper}"
    );
}
