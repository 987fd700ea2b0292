//! SVG figures: the histories of one flight (the paper's Figures 12-14), the microgravity map
//! over (l, d^2) (Figures 9-11) and a drag curve.
//!
//! Files are drawn into memory and written through a temporary file renamed at the end.
//!
//! One job per module: `flight` ([`plot_flight`]), `track` ([`plot_ground_track`]), `map`
//! ([`MicrogravityMap`], [`plot_microgravity_map`]), `drag` ([`plot_drag_curve`]); the shared style and helpers are
//! here.

use std::ops::Range;
use std::path::Path;

use plotters::prelude::*;

use crate::OutputError;

mod drag;
mod flight;
mod map;
#[cfg(test)]
mod tests;
mod track;

pub use drag::plot_drag_curve;
pub use flight::{azimuth_deg, plot_flight};
pub use map::{MapOptimum, MicrogravityMap, plot_microgravity_map};
pub use track::plot_ground_track;

const FONT: &str = "sans-serif";

fn plot_err(path: &Path, e: impl std::fmt::Display) -> OutputError {
    OutputError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// A drawn line's tolerance, per coordinate, as a fraction of its axis range: a fifth of a
/// pixel on the histories' panels (plot areas of about 420 x 330 pixels), two fifths on the
/// ground track's (about 700 x 575); plotters rounds every point to a whole pixel anyway.
const DRAW_TOLERANCE_FRACTION: f64 = 6e-4;

/// The points of a line (`pts`, in order of their sample times) that draw it: every point left
/// out lies within [`DRAW_TOLERANCE_FRACTION`] of its axis range (`spans`, x then y) of the
/// straight line between the kept points around it, in both coordinates (the swinging door of
/// `/rocket/plot`, `plot_keep.rs`, with the point's index as its parameter). A history at 10 Hz
/// then draws a few dozen to a few hundred points a series instead of seven thousand, and looks
/// the same. Points that repeat the x of a neighbour (a jump at one time: the mass at a
/// separation) are kept.
fn drawn_points(pts: Vec<(f64, f64)>, spans: [f64; 2]) -> Vec<(f64, f64)> {
    let n = pts.len();
    if n < 3 || spans.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return pts;
    }
    let param: Vec<f64> = (0..n).map(|j| j as f64).collect();
    let v: Vec<[f64; 2]> = pts.iter().map(|&(x, y)| [x, y]).collect();
    let forced: Vec<bool> = (0..n)
        .map(|j| (j > 0 && pts[j].0 == pts[j - 1].0) || (j + 1 < n && pts[j + 1].0 == pts[j].0))
        .collect();
    let tol = spans.map(|s| DRAW_TOLERANCE_FRACTION * s);
    let kept = crate::plot_keep::swinging_door(&param, &v, |_| tol, &forced, f64::INFINITY);
    pts.into_iter()
        .zip(kept)
        .filter_map(|(p, k)| k.then_some(p))
        .collect()
}

/// Data range of finite values, padded by 5 %; a flat or empty series gets a unit range.
fn padded_range(values: impl Iterator<Item = f64>) -> Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(1.0) {
        let pad = (lo.abs() * 0.1).max(1.0);
        return (lo - pad)..(hi + pad);
    }
    (lo - 0.05 * span)..(hi + 0.05 * span)
}

/// Decimals enough to tell ticks apart over a range of width `span` (about 5-10 ticks).
fn tick_decimals(span: f64) -> usize {
    if !(span.is_finite() && span > 0.0) {
        return 1;
    }
    (1.0 - (span / 5.0).log10().floor()).clamp(0.0, 6.0) as usize
}

const C1: RGBColor = RGBColor(31, 119, 180);
const C2: RGBColor = RGBColor(214, 39, 40);
const C3: RGBColor = RGBColor(44, 160, 44);
