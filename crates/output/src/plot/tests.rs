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
