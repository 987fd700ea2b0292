//! Great-circle range and bearing on the spherical Earth (`Earth::surface_range_bearing`),
//! against cases whose answers follow from the geometry alone.

use std::f64::consts::{FRAC_PI_2, PI};

use dynamics::Earth;

const R: f64 = dynamics::earth::EARTH_RADIUS_M;

fn deg(a: f64) -> f64 {
    a.to_radians()
}

/// Along the equator and along a meridian the range is R times the angle, the bearing the
/// direction of travel (tolerance 1 um: the round-off of acos at these angles is below 1e-8 m).
#[test]
fn along_the_equator_and_a_meridian() {
    let e = Earth::SPHERICAL;
    let cases = [
        ((0.0, 0.0), (0.0, deg(10.0)), deg(10.0), FRAC_PI_2),
        ((0.0, 0.0), (0.0, deg(-10.0)), deg(10.0), 3.0 * FRAC_PI_2),
        (
            (deg(-20.0), deg(40.0)),
            (deg(15.0), deg(40.0)),
            deg(35.0),
            0.0,
        ),
        (
            (deg(15.0), deg(40.0)),
            (deg(-20.0), deg(40.0)),
            deg(35.0),
            PI,
        ),
    ];
    for (from, to, angle, bearing) in cases {
        let (range_m, b) = e.surface_range_bearing(from, to);
        assert!(
            (range_m - R * angle).abs() < 1e-6,
            "{from:?} -> {to:?}: range {range_m} m, expected {}",
            R * angle
        );
        assert!(
            (b - bearing).abs() < 1e-12,
            "{from:?} -> {to:?}: bearing {b} rad, expected {bearing}"
        );
    }
}

/// Leaving the equator at 45 deg east, a quarter of a great circle later one is at the
/// vertex: latitude 45 deg, 90 deg of longitude on (the great circle through (0, 0) with
/// azimuth 45 deg has its highest point there; Napier's rules).
#[test]
fn a_quarter_great_circle_from_the_equator() {
    let (range_m, b) = Earth::SPHERICAL.surface_range_bearing((0.0, 0.0), (deg(45.0), deg(90.0)));
    assert!((range_m - R * FRAC_PI_2).abs() < 1e-6, "range {range_m} m");
    assert!(
        (b - deg(45.0)).abs() < 1e-12,
        "bearing {} deg",
        b.to_degrees()
    );
}
