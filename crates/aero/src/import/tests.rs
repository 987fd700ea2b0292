//! The readers on the hand-made files of `tests/data/import`.
use super::*;
use crate::BodyCoefficients;
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/import")
        .join(name)
}

fn opts() -> ImportOptions {
    ImportOptions {
        reynolds_length_m: Some(1.11),
        ..Default::default()
    }
}

fn import_err(r: Result<AeroTable, AeroError>) -> (usize, String) {
    match r {
        Err(AeroError::Import { line, message, .. }) => (line, message),
        other => panic!("expected an import error, got {other:?}"),
    }
}

#[test]
fn for006_mach_sweep_at_one_altitude() {
    let t = load(&data("for006_sweep.dat"), Format::DatcomFor006, &opts()).unwrap();
    let ax = t.axes();
    assert_eq!(ax.mach, vec![0.5, 1.5]);
    assert_eq!(
        ax.reynolds.len(),
        1,
        "one condition per Mach: Reynolds-independent"
    );
    assert_eq!(ax.beta_rad, vec![0.0]);
    let want_alpha: Vec<f64> = [0.0, 2.0, 4.0, 8.0]
        .iter()
        .map(|d: &f64| d.to_radians())
        .collect();
    assert_eq!(ax.alpha_rad, want_alpha);
    // REF AREA = 0.013 M**2 as printed
    assert!((t.reference_area_m2() - 0.013).abs() < 1e-15);
    assert_eq!(t.reference_length_m(), 1.11);
    // the knot values are the projection of the file's CN, CA at alpha = 4 deg, Mach 1.5:
    // CN 0.512, CA 0.402 -> CD = CA cos a + CN sin a, CL = CN cos a - CA sin a
    let a = 4f64.to_radians();
    let w = t.at(1, 0, 2, 0);
    let (cd, cl) = (
        0.402 * a.cos() + 0.512 * a.sin(),
        0.512 * a.cos() - 0.402 * a.sin(),
    );
    assert!((w.cd - cd).abs() < 1e-14, "cd expected {cd}, got {}", w.cd);
    assert!((w.cl - cl).abs() < 1e-14, "cl expected {cl}, got {}", w.cl);
    // the file's own CD column (second table) agrees to its 3 printed decimals
    assert!(
        (w.cd - 0.437).abs() < 1e-3,
        "DATCOM prints CD 0.437, we get {}",
        w.cd
    );
    assert!(
        (w.cl - 0.483).abs() < 1e-3,
        "DATCOM prints CL 0.483, we get {}",
        w.cl
    );
}

#[test]
fn for006_two_sideslips_and_area_override() {
    let o = ImportOptions {
        reference_area_m2: Some(0.0126677),
        ..opts()
    };
    let t = load(&data("for006_beta.dat"), Format::DatcomFor006, &o).unwrap();
    assert_eq!(t.axes().beta_rad, vec![0.0, 2f64.to_radians()]);
    assert_eq!(t.reference_area_m2(), 0.0126677);
    // at alpha 0, beta 2 deg: CY = -0.070, CA = 0.240, CN = 0
    let b = 2f64.to_radians();
    let w = t.at(0, 0, 0, 1);
    let want = BodyCoefficients {
        ca: 0.240,
        cy: -0.070,
        cn: 0.0,
    }
    .to_wind(0.0, b);
    assert!(
        (w.cq - want.cq).abs() < 1e-14 && (w.cd - want.cd).abs() < 1e-14,
        "{w:?}"
    );
    assert!(
        w.cq > 0.0,
        "positive sideslip with CY < 0 gives C_Q > 0 here: {w:?}"
    );
}

#[test]
fn for006_bad_files_name_the_line() {
    let (line, msg) = import_err(load(
        &data("for006_bad_value.dat"),
        Format::DatcomFor006,
        &opts(),
    ));
    assert_eq!(line, 21, "{msg}");
    assert!(msg.contains("CA") && msg.contains("NDM"), "{msg}");

    let (line, msg) = import_err(load(
        &data("for006_incomplete.dat"),
        Format::DatcomFor006,
        &opts(),
    ));
    assert!(msg.contains("grid not complete"), "{msg}");
    assert_eq!(line, 48, "{msg}");

    let e = load(
        &data("for006_sweep.dat"),
        Format::DatcomFor006,
        &ImportOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(e, AeroError::InvalidGeometry { .. }), "{e}");
    let (line, _) = import_err(load(&data("missing.dat"), Format::DatcomFor006, &opts()));
    assert_eq!(line, 0);
}

#[test]
fn for042_by_column_names() {
    let o = ImportOptions {
        reference_area_m2: Some(0.0127),
        ..opts()
    };
    let t = load(&data("for042_small.csv"), Format::DatcomFor042, &o).unwrap();
    assert_eq!(t.axes().mach, vec![0.8, 2.0]);
    assert_eq!(t.axes().alpha_rad.len(), 3);
    let a = 2f64.to_radians();
    let w = t.at(1, 0, 1, 0);
    let want = BodyCoefficients {
        ca: 0.310,
        cy: 0.0,
        cn: 0.150,
    }
    .to_wind(a, 0.0);
    assert!(
        (w.cd - want.cd).abs() < 1e-14 && (w.cl - want.cl).abs() < 1e-14,
        "{w:?}"
    );

    let (line, msg) = import_err(load(
        &data("for042_missing_ca.csv"),
        Format::DatcomFor042,
        &o,
    ));
    assert_eq!(line, 2, "{msg}");
    assert!(msg.contains("missing column CA"), "{msg}");
}

#[test]
fn rasaero_power_off_and_on() {
    let base = ImportOptions {
        reference_area_m2: Some(0.0182),
        ..opts()
    };
    let off = load(&data("rasaero_small.csv"), Format::RasAeroCsv, &base).unwrap();
    let on = load(
        &data("rasaero_small.csv"),
        Format::RasAeroCsv,
        &ImportOptions {
            rasaero_power: RasAeroPower::On,
            ..base
        },
    )
    .unwrap();
    let ax = off.axes();
    assert_eq!(ax.mach, vec![0.5, 1.0, 2.0]);
    assert_eq!(
        ax.alpha_rad, ax.beta_rad,
        "sideslip axis built from the alpha axis"
    );
    // pitch plane: C_D reproduces the file's CD Power-Off / Power-On columns at alpha 2 deg
    // (Mach 1: 0.6012 / 0.4513, printed to 4 decimals)
    let d_off = off.at(1, 0, 1, 0).cd;
    let d_on = on.at(1, 0, 1, 0).cd;
    assert!(
        (d_off - 0.6012).abs() < 1e-4,
        "power-off CD 0.6012 vs {d_off}"
    );
    assert!((d_on - 0.4513).abs() < 1e-4, "power-on CD 0.4513 vs {d_on}");
    // axial symmetry: a pure sideslip equals a pure angle of attack rotated by 90 deg
    let pitch = off.at(1, 0, 1, 0);
    let yaw = off.at(1, 0, 0, 1);
    assert!((pitch.cd - yaw.cd).abs() < 1e-14, "{pitch:?} {yaw:?}");
    assert!(
        (pitch.cl.abs() - yaw.cq.abs()).abs() < 1e-3 * pitch.cl.abs(),
        "{pitch:?} {yaw:?}"
    );
    assert!(
        !off.lookup(1.5, 3e8, 0.01, -0.02).clamped,
        "Reynolds-independent"
    );

    let (line, msg) = import_err(load(&data("rasaero_bad.csv"), Format::RasAeroCsv, &base));
    assert_eq!(line, 4, "{msg}");
    assert!(msg.contains("Alpha"), "{msg}");
}
