//! Unit tests of the plot helpers: the colour map, the padded ranges, the cell edges.

use plotters::prelude::RGBColor;

use super::map::{cell_edges, viridis};
use super::*;

#[test]
fn viridis_ends_and_clamps() {
    assert_eq!(viridis(0.0), RGBColor(68, 1, 84));
    assert_eq!(viridis(1.0), RGBColor(253, 231, 37));
    assert_eq!(viridis(2.0), viridis(1.0));
    assert_eq!(viridis(f64::NAN), viridis(0.0));
}

#[test]
fn ranges_pad_and_survive_flat_data() {
    let r = padded_range([0.0, 10.0].into_iter());
    assert!(
        (r.start + 0.5).abs() < 1e-12 && (r.end - 10.5).abs() < 1e-12,
        "{r:?}"
    );
    let r = padded_range([5.0, 5.0, f64::NAN].into_iter());
    assert!(r.start < 5.0 && r.end > 5.0, "{r:?}");
    assert_eq!(padded_range(std::iter::empty()), 0.0..1.0);
}

#[test]
fn cell_edges_bracket_nodes() {
    assert_eq!(cell_edges(&[1.0, 2.0, 4.0]), vec![1.0, 1.5, 3.0, 4.0]);
}

/// The points a line draws: every point left out lies within the tolerance (6e-4 of the axis
/// range) of the chord between its kept neighbours, both points of a jump (two samples at one
/// time) are kept, and a smooth 10 Hz series keeps a few dozen of its points.
#[test]
fn lines_draw_few_points_within_their_tolerance() {
    // a coast's altitude, km, at 10 Hz, with a jump at t = 30 s (a repeated time)
    let mut pts: Vec<(f64, f64)> = (0..7000)
        .map(|k| {
            let t = k as f64 * 0.1;
            (t, 2.5 * t - 0.0049 * t * t)
        })
        .collect();
    pts.insert(301, (30.0, 40.0));
    let span = 400.0;
    let kept = drawn_points(pts.clone(), [700.0, span]);
    assert!(
        kept.len() < 150,
        "{} of {} points kept",
        kept.len(),
        pts.len()
    );
    assert!(
        kept.contains(&pts[300]) && kept.contains(&pts[301]),
        "the jump"
    );
    assert_eq!(
        (kept[0], *kept.last().unwrap()),
        (pts[0], pts[pts.len() - 1])
    );
    let tol = 6e-4 * span;
    for w in kept.windows(2) {
        let (a, b) = (w[0], w[1]);
        for p in pts.iter().filter(|p| p.0 > a.0 && p.0 < b.0) {
            let line = a.1 + (b.1 - a.1) * (p.0 - a.0) / (b.0 - a.0);
            assert!(
                (p.1 - line).abs() <= tol * (1.0 + 1e-9),
                "{p:?} off the chord"
            );
        }
    }
}
