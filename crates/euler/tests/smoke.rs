//! Coarse-grid smoke tests of the two solver paths, for the default test tier (a fraction of a
//! second each). The verification against exact solutions (Taylor-Maccoll cones, Rayleigh
//! pitot pressure, the convergence range) and the whole-body boattail study run in the slow
//! tier (`cargo test --workspace --release -- --ignored`): `crates/aero/tests/verify_euler.rs`,
//! `crates/aero/tests/verify_boattail.rs`.

use euler::{AfterbodyClustering, EulerError, EulerOptions, body_wave_drag, nose_wave_drag};

/// 32 x 16 cells on two levels: about ten times cheaper than the 64 x 32 table grid.
fn coarse() -> EulerOptions {
    EulerOptions {
        ni: 32,
        nj: 16,
        levels: 2,
        ..EulerOptions::default()
    }
}

/// A hemisphere-cylinder (r/R = sqrt(1 - (1 - x/L)^2), fineness 0.5) at M 3: the stagnation
/// point is near the Rayleigh pitot pressure (C_p,max = 1.756 at M 3; +13 % on this coarse
/// grid, within 2 % on the default grid in `verify_euler`), and the drag is finite and
/// positive.
#[test]
fn nose_solve_on_a_coarse_grid() {
    let hemisphere = |xi: f64| (1.0 - (1.0 - xi) * (1.0 - xi)).max(0.0).sqrt();
    let r = nose_wave_drag(&hemisphere, 0.5, 3.0, &coarse()).unwrap();
    assert!(r.converged, "{} iterations", r.iterations);
    assert!(r.cd > 0.5 && r.cd < 1.5, "cd {}", r.cd);
    let (g, m2) = (1.4f64, 9.0);
    let p02 = ((g + 1.0).powi(2) * m2 / (4.0 * g * m2 - 2.0 * (g - 1.0))).powf(g / (g - 1.0))
        * (1.0 - g + 2.0 * g * m2)
        / (g + 1.0);
    let cp_max = (p02 - 1.0) / (0.5 * g * m2);
    let err = (r.wall[0].cp - cp_max) / cp_max;
    assert!(
        err.abs() < 0.15,
        "stagnation C_p {:.4}, Rayleigh {cp_max:.4}, error {:+.1} % (threshold 15 %)",
        r.wall[0].cp,
        100.0 * err
    );
    assert_eq!(r.segment_cd.len(), 2, "nose and cylinder");
    assert!(
        (r.segment_cd[0] - r.cd).abs() < 0.02 * r.cd,
        "{:?}",
        r.segment_cd
    );
    // subsonic free streams are refused
    assert_eq!(
        nose_wave_drag(&hemisphere, 0.5, 0.9, &coarse()).unwrap_err(),
        EulerError::Mach { mach: 0.9 }
    );
}

/// A cone-cylinder with a 10 deg conical boattail and a sting at M 2: suction on the boattail
/// is drag (positive), the cylinder carries almost none, and the cone nose drag is that of the
/// nose-only path on the same grid within a few per cent.
#[test]
fn whole_body_solve_on_a_coarse_grid() {
    let fineness = 1.5;
    let cone = |xi: f64| xi;
    let taper = 10f64.to_radians().tan();
    let afterbody = [
        (4.0, 1.0),
        (2.0, 1.0 - 2.0 * taper),
        (2.0, 1.0 - 2.0 * taper),
    ];
    let options = EulerOptions { ni: 64, ..coarse() };
    let r = body_wave_drag(
        &cone,
        fineness,
        &afterbody,
        2.0,
        &options,
        &AfterbodyClustering::BOATTAIL,
        2,
    )
    .unwrap();
    assert!(r.converged, "{} iterations", r.iterations);
    assert_eq!(r.segment_cd.len(), 4, "nose, cylinder, boattail, sting");
    assert!(
        r.exit_min_mach > 1.0,
        "outflow subsonic: {}",
        r.exit_min_mach
    );
    let [nose, cylinder, boattail, _] = r.segment_cd[..] else {
        unreachable!()
    };
    assert!(boattail > 0.0, "boattail {boattail}");
    assert!(cylinder.abs() < 0.02, "cylinder {cylinder}");
    assert!(
        (r.cd - boattail).abs() < 1e-12,
        "the monitor is the boattail"
    );
    let nose_only = nose_wave_drag(&cone, fineness, 2.0, &options).unwrap().cd;
    assert!(
        ((nose - nose_only) / nose_only).abs() < 0.05,
        "nose {nose:.4} on the body, {nose_only:.4} alone"
    );
}
