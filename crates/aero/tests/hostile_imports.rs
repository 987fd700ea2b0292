//! Hostile imported tables (issue 12, "imports accepted as nonsense"): each hand-made from the
//! well-formed files of `tests/data/import`, each refused with the file, the line and what is
//! wrong. Every one of these was accepted before (a for006 cut in half flew as a one-Mach
//! table, C_A = -50 flew, a negative REF AREA read "differs from" itself).

use std::path::PathBuf;

use aero::AeroError;
use aero::import::{Format, ImportOptions, parse};

fn data(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/import")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

fn opts() -> ImportOptions {
    ImportOptions {
        reynolds_length_m: Some(1.11),
        reference_area_m2: Some(0.0127),
        ..Default::default()
    }
}

/// The (line, message) of the refusal of `text`.
fn refused(text: &str, format: Format) -> (usize, String) {
    match parse(text, "hostile.dat", format, &opts()) {
        Err(AeroError::Import {
            path,
            line,
            message,
        }) => {
            assert_eq!(path, "hostile.dat");
            (line, message)
        }
        other => panic!("expected an import error, got {other:?}"),
    }
}

fn first_lines(text: &str, n: usize) -> String {
    text.lines().take(n).map(|l| format!("{l}\n")).collect()
}

#[test]
fn regress_for006_cut_in_half_is_refused() {
    let sweep = data("for006_sweep.dat");
    // after the first Mach block: one Mach number is left
    let (line, msg) = refused(&first_lines(&sweep, 32), Format::DatcomFor006);
    assert!(msg.contains("one Mach number only (0.5)"), "{msg}");
    assert_eq!(line, 20, "{msg}");
    // inside the second block's header, and inside its force table
    let (line, msg) = refused(&first_lines(&sweep, 41), Format::DatcomFor006);
    assert!(
        msg.contains("ends inside this flight-condition block"),
        "{msg}"
    );
    assert_eq!(line, 39, "{msg}");
    let (_, msg) = refused(&first_lines(&sweep, 49), Format::DatcomFor006);
    assert!(msg.contains("ends inside the force table"), "{msg}");
}

/// The input-card echo of a real for006.dat (Missile DATCOM REV 3/99) declaring the cases.
fn with_echo(body: &str, nmach: &str, mach: &str, nalpha: &str) -> String {
    format!(
        "1         ***** THE USAF AUTOMATED MISSILE DATCOM * REV 3/99 *****     CASE   1\n    \
         CASE INPUTS\n    FOLLOWING ARE THE CARDS INPUT FOR THIS CASE\n\n CASEID srocket_test\n  \
         $FLTCON NALPHA={nalpha},\n         ALPHA=-2.0, 0.0, 2.0, 4.0, 8.0,\n         BETA=0.0,\n \
                 NMACH={nmach},\n         MACH={mach},\n         ALT=0.0, 0.0,$\n{body}"
    )
}

#[test]
fn regress_for006_smaller_than_declared_is_refused() {
    let sweep = data("for006_sweep.dat");
    // the echo as the file declares it: accepted
    let ok = with_echo(&sweep, "2.0", "0.5, 1.5", "5.0");
    parse(&ok, "ok.dat", Format::DatcomFor006, &opts()).unwrap();
    let (line, msg) = refused(
        &with_echo(&sweep, "3.0", "0.5, 1.5, 2.0", "5.0"),
        Format::DatcomFor006,
    );
    assert!(msg.contains("no force table for mach 2"), "{msg}");
    assert_eq!(line, 6, "{msg}");
    let (_, msg) = refused(
        &with_echo(&sweep, "3.0", "0.5, 1.5", "5.0"),
        Format::DatcomFor006,
    );
    assert!(msg.contains("NMACH = 3 but lists 2 MACH values"), "{msg}");
    let (_, msg) = refused(
        &with_echo(&sweep, "2.0", "0.5, 1.5", "6.0"),
        Format::DatcomFor006,
    );
    assert!(
        msg.contains("has 5 rows") && msg.contains("NALPHA = 6"),
        "{msg}"
    );
}

#[test]
fn regress_for006_out_of_range_values_name_the_line() {
    let sweep = data("for006_sweep.dat");
    let cases = [
        (
            "MACH NO  =       1.50",
            "MACH NO  =    1.0E300",
            "MACH NO = 1e300 is out of range",
        ),
        (
            "REF AREA =      0.013",
            "REF AREA =     -0.013",
            "REF AREA = -0.013 m^2 is out of range",
        ),
        (
            "REYNOLDS NO = 3.480E+07",
            "REYNOLDS NO = -3.48E+07",
            "REYNOLDS NO = -34800000 is out",
        ),
        (
            "SIDESLIP =       0.00",
            "SIDESLIP =     120.00",
            "SIDESLIP = 120 deg is out of range",
        ),
        (
            "          8.00     1.097",
            "        180.00     1.097",
            "ALPHA = 180 deg is out of range",
        ),
        (
            "0.512    -2.304     0.402",
            "0.512    -2.304   -50.000",
            "CA = -50 is out of range",
        ),
        (
            "0.512    -2.304     0.402",
            "1.0E9    -2.304     0.402",
            "CN = 1000000000 is out",
        ),
        (
            "0.512    -2.304     0.402",
            "NaN    -2.304     0.402",
            "CN: not a finite number",
        ),
    ];
    for (from, to, want) in cases {
        assert!(sweep.contains(from), "{from}");
        let text = sweep.replacen(from, to, 1);
        let (line, msg) = refused(&text, Format::DatcomFor006);
        assert!(msg.contains(want), "{to}: {msg}");
        let at = text.lines().position(|l| l.contains(to)).unwrap() + 1;
        assert_eq!(line, at, "{to}: {msg}");
    }
    // no "REF AREA -0.013 m^2 differs from -0.013 m^2": a real difference reads as one
    let text = sweep.replacen("REF AREA =      0.013", "REF AREA =      0.020", 1);
    let (_, msg) = refused(&text, Format::DatcomFor006);
    assert!(
        msg.contains("REF AREA 0.013 m^2 differs from the 0.02 m^2 of line"),
        "{msg}"
    );
}

#[test]
fn regress_for042_cut_short_is_refused_at_its_sizes_line() {
    let small = data("for042_small.csv");
    let (line, msg) = refused(&first_lines(&small, 6), Format::DatcomFor042);
    assert!(msg.contains("NALPHA = 3 but mach 2 has 1 angles"), "{msg}");
    assert_eq!(line, 1);
    let (line, msg) = refused(&first_lines(&small, 5), Format::DatcomFor042);
    assert!(
        msg.contains("NMACH = 2 but its rows give 1 Mach numbers"),
        "{msg}"
    );
    assert_eq!(line, 1);
    let (line, msg) = refused(
        &small.replacen("1, 2.0000, 0.0000", "1, 1e300, 0.0000", 1),
        Format::DatcomFor042,
    );
    assert!(
        msg.contains("MACH = 1e300 is out of range; allowed: 0 < MACH <= 30"),
        "{msg}"
    );
    assert_eq!(line, 6);
}

#[test]
fn regress_rasaero_angles_and_coefficients_are_bounded() {
    let small = data("rasaero_small.csv");
    for (from, to, want) in [
        ("2.0,4,", "2.0,180,", "Alpha = 180 deg is out of range"),
        ("2.0,4,", "2.0,1e300,", "Alpha = 1e300 deg is out of range"),
        ("2.0,4,", "31,4,", "Mach = 31 is out of range"),
        (
            "2.0,4,0.5650,0.5650,0.4552,0.5210",
            "2.0,4,0.5650,0.5650,0.4552,-50",
            "= -50 is out",
        ),
    ] {
        assert!(small.contains(from), "{from}");
        let text = small.replacen(from, to, 1);
        let (line, msg) = refused(&text, Format::RasAeroCsv);
        assert!(msg.contains(want), "{to}: {msg}");
        assert_eq!(line, 10, "{to}: {msg}");
    }
}

#[test]
fn regress_missing_options_and_huge_grids() {
    let small = data("rasaero_small.csv");
    let e = parse(
        &small,
        "r.csv",
        Format::RasAeroCsv,
        &ImportOptions {
            reynolds_length_m: Some(1.0),
            ..Default::default()
        },
    )
    .unwrap_err();
    match e {
        AeroError::InvalidGeometry { what, allowed, .. } => {
            assert_eq!(what, "reference_area_m2");
            assert!(allowed.contains("this file does not carry it"), "{allowed}");
        }
        other => panic!("{other:?}"),
    }
    // 2 Mach x 1100 angles, rotated into sideslip: 2.4 million cells, refused before building
    let mut text = String::from("Mach,Alpha,CA Power-Off,CN\n");
    for m in ["0.5", "1.5"] {
        for i in 0..1100 {
            text.push_str(&format!("{m},{},0.3,0.1\n", i as f64 * 0.08));
        }
    }
    let started = std::time::Instant::now();
    let (_, msg) = refused(&text, Format::RasAeroCsv);
    assert!(msg.contains("at most 1048576 are built"), "{msg}");
    assert!(started.elapsed().as_secs_f64() < 5.0);
}
