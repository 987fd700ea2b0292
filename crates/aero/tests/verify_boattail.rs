//! Verification of the boattail pressure drag against inviscid solutions of srocket's
//! axisymmetric Euler solver on the whole Arcas wind-tunnel body (`euler::body_wave_drag`).
//!
//! What is checked, and against what:
//! - the solver at the boattail shoulder: the mean C_p of the first four boattail faces
//!   against the exact 2-D Prandtl-Meyer expansion through the boattail angle (NACA Report
//!   1135, eqs. 171-172, evaluated here independently), within 5 % (the corner is smeared over
//!   about two faces; the axisymmetric relief is of order s/r there);
//! - the premise of srocket's departure from McCoy's MC DRAG (module `predict::boattail`):
//!   the inviscid boattail drag falls monotonically with Mach from M 1.2 on, where McCoy's
//!   supersonic branch still rises (0.098 at M 1.2, 0.124 at 1.5);
//! - the predicted boattail drag is below the inviscid one at M 1.2, 1.5 and 2 (the boundary
//!   layer, 1.4 cm thick at the end of the 1 m body against a 1 cm radius step, weakens the
//!   expansion) and, at M 1.5 and 2, where McCoy's expansion in t/beta holds, within 12 % of it
//!   (measured 7 % and 3 %).
//!
//! Euler set-up (checked by a helper run at 400x48, 600x72 and 800x96: boattail drag within
//! 0.9 % at M 1.15-1.5 and 1 % at M 2; the nose part within 0.4 % of `nose_wave_drag`): the
//! real 25.3 R cylinder, the boattail cone continued 0.6 R before a 3 R cylindrical
//! sting-like extension, boattail nodes clustered.

use aero::geometry::NoseShape;
use aero::predict::{Predictor, SurfaceLawNoseDrag};
use euler::{AfterbodyClustering, EulerOptions, body_wave_drag};

mod common;

const GAMMA: f64 = 1.4;

/// Prandtl-Meyer function, rad.
fn prandtl_meyer(mach: f64) -> f64 {
    let b = (mach * mach - 1.0).sqrt();
    let k = ((GAMMA + 1.0) / (GAMMA - 1.0)).sqrt();
    k * (b / k).atan() - b.atan()
}

/// C_p behind a 2-D expansion by `turn` rad from `mach` (isentropic).
fn expansion_cp(mach: f64, turn: f64) -> f64 {
    let target = prandtl_meyer(mach) + turn;
    let (mut lo, mut hi) = (mach, 50.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if prandtl_meyer(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let m2 = 0.5 * (lo + hi);
    let p0_ratio = |m: f64| (1.0 + 0.5 * (GAMMA - 1.0) * m * m).powf(-GAMMA / (GAMMA - 1.0));
    (p0_ratio(m2) / p0_ratio(mach) - 1.0) / (0.5 * GAMMA * mach * mach)
}

struct Inviscid {
    mach: f64,
    boattail_cd: f64,
    shoulder_cp: f64,
}

fn arcas_inviscid(mach: f64) -> Inviscid {
    let r = 2.86; // body radius, cm
    let fineness = 27.0 / 5.72;
    let lam = 2.0 * fineness;
    let profile = move |xi: f64| NoseShape::TangentOgive.radius_ratio(xi, lam);
    let (bt_len, aft) = (4.58 / r, 3.72 / 5.72);
    let slope = (1.0 - aft) / bt_len;
    let continuation = 0.6;
    let r_sting = aft - continuation * slope;
    let afterbody = [
        (72.4 / r, 1.0),
        (bt_len, aft),
        (continuation, r_sting),
        (3.0, r_sting),
    ];
    let opts = EulerOptions {
        ni: 400,
        nj: 48,
        max_iterations: 20_000,
        drag_tolerance: 1e-4,
        window: 200,
        ..EulerOptions::default()
    };
    let clustering = AfterbodyClustering::BOATTAIL;
    let res = body_wave_drag(&profile, fineness, &afterbody, mach, &opts, &clustering, 2)
        .unwrap_or_else(|e| panic!("M {mach}: {e}"));
    assert!(res.converged, "M {mach}: not converged");
    assert!(
        res.exit_min_mach > 1.0,
        "M {mach}: exit Mach {}",
        res.exit_min_mach
    );
    let lo = res.segment_faces[1];
    let shoulder_cp = res.wall[lo..lo + 4].iter().map(|w| w.cp).sum::<f64>() / 4.0;
    Inviscid {
        mach,
        boattail_cd: res.segment_cd[2],
        shoulder_cp,
    }
}

#[test]
#[ignore = "slow: four whole-body Euler solves of the Arcas body on a 400 x 48 grid, about 35 s of CPU"]
fn verify_boattail_drag_against_inviscid_euler() {
    let machs = [1.2, 1.3, 1.5, 2.0];
    let runs: Vec<Inviscid> = std::thread::scope(|s| {
        let handles: Vec<_> = machs
            .iter()
            .map(|&m| s.spawn(move || arcas_inviscid(m)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let config = common::arcas();
    let predictor = Predictor::new(&config, &SurfaceLawNoseDrag).unwrap();
    // the departure from McCoy is named in the methods line (`srocket aero`)
    let methods = predictor.methods();
    let hold = methods
        .boattail_hold_mach
        .expect("the Arcas boattail is held");
    assert!((1.3..1.4).contains(&hold), "{methods:?}");
    let named = format!("boattail: McCoy, supersonic branch held at its maximum below M {hold:.2}");
    assert!(methods.to_string().contains(&named), "{methods}");
    let turn = ((1.0f64 - 3.72 / 5.72) / (2.0 * 4.58 / 5.72)).atan();
    let mut failures = Vec::new();
    for run in &runs {
        let m = run.mach;
        let pm = expansion_cp(m, turn);
        let predicted = predictor.axial_breakdown(m, 1e7).boattail;
        println!(
            "M {m}: shoulder C_p {:.3} (Prandtl-Meyer {pm:.3}); boattail C_D inviscid {:.4}, \
             predicted {predicted:.4} (ratio {:.2})",
            run.shoulder_cp,
            run.boattail_cd,
            predicted / run.boattail_cd
        );
        if ((run.shoulder_cp - pm) / pm).abs() > 0.05 {
            failures.push(format!(
                "M {m}: shoulder C_p {:.3} vs Prandtl-Meyer {pm:.3} (> 5 %)",
                run.shoulder_cp
            ));
        }
        if predicted > run.boattail_cd {
            failures.push(format!(
                "M {m}: predicted {predicted:.4} above the inviscid {:.4}",
                run.boattail_cd
            ));
        }
        // at M 1.2 and 1.3 (inside the hold, McCoy's expansion out of range) only the bound
        if m >= 1.5 && (predicted / run.boattail_cd - 1.0).abs() > 0.12 {
            failures.push(format!(
                "M {m}: predicted {predicted:.4} vs inviscid {:.4} (> 12 %)",
                run.boattail_cd
            ));
        }
    }
    for w in runs.windows(2) {
        if w[1].boattail_cd >= w[0].boattail_cd {
            failures.push(format!(
                "inviscid boattail drag not falling: M {} {:.4} -> M {} {:.4}",
                w[0].mach, w[0].boattail_cd, w[1].mach, w[1].boattail_cd
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
