//! The microgravity map over (l, d^2): filled cells, target contours, slenderness bounds,
//! iso-volume curves through the optima, a colour bar.

use std::path::Path;

use plotters::prelude::*;

use super::{FONT, plot_err, tick_decimals};
use crate::OutputError;
use crate::atomic::write_bytes;
use crate::contour::contour_segments;

/// A design optimum marked on the microgravity map.
#[derive(Debug, Clone, PartialEq)]
pub struct MapOptimum {
    /// Legend text, e.g. "10 min".
    pub label: String,
    /// Length l, m.
    pub length_m: f64,
    /// Diameter d, m.
    pub diameter_m: f64,
}

/// Microgravity time over the (l, d) design grid.
#[derive(Debug, Clone, PartialEq)]
pub struct MicrogravityMap {
    /// Lengths l, m, increasing.
    pub lengths_m: Vec<f64>,
    /// Diameters d, m, increasing.
    pub diameters_m: Vec<f64>,
    /// Microgravity time, s, row-major `[l][d]` (`microgravity_s[i * diameters_m.len() + j]`),
    /// NaN where the design was not flown (e.g. outside the slenderness bounds).
    pub microgravity_s: Vec<f64>,
    /// Optima to mark; each gets its iso-volume curve l d^2 = const.
    pub optima: Vec<MapOptimum>,
    /// Slenderness bounds (min, max) of l/d (the paper: 5 and 20).
    pub slenderness_bounds: (f64, f64),
    /// Contour levels to draw, s (the paper: 600 and 900).
    pub targets_s: Vec<f64>,
    /// Figure title.
    pub title: String,
}

/// Viridis at five anchors (matplotlib's `viridis`, S. van der Walt and N. Smith, CC0),
/// interpolated linearly: `f` in [0, 1].
pub(super) fn viridis(f: f64) -> RGBColor {
    const ANCHORS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let f = if f.is_finite() {
        f.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = f * 4.0;
    let k = (x.floor() as usize).min(3);
    let u = x - k as f64;
    let (a, b) = (ANCHORS[k], ANCHORS[k + 1]);
    let mix = |p: f64, q: f64| (p + u * (q - p)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn check_map(map: &MicrogravityMap) -> Result<(), OutputError> {
    let bad = |detail: String| {
        Err(OutputError::InvalidInput {
            what: "microgravity map",
            detail,
        })
    };
    let increasing = |v: &[f64]| {
        v.len() >= 2 && v.windows(2).all(|w| w[0] < w[1]) && v.iter().all(|x| x.is_finite())
    };
    if !increasing(&map.lengths_m) {
        return bad(format!(
            "lengths must be >= 2 finite increasing values: {:?}",
            map.lengths_m
        ));
    }
    if !increasing(&map.diameters_m) || map.diameters_m[0] <= 0.0 {
        return bad(format!(
            "diameters must be >= 2 positive increasing values: {:?}",
            map.diameters_m
        ));
    }
    let n = map.lengths_m.len() * map.diameters_m.len();
    if map.microgravity_s.len() != n {
        return bad(format!(
            "{} values for a {} x {} grid",
            map.microgravity_s.len(),
            map.lengths_m.len(),
            map.diameters_m.len()
        ));
    }
    let (lo, hi) = map.slenderness_bounds;
    if !(lo > 0.0 && hi > lo) {
        return bad(format!(
            "slenderness bounds ({lo}, {hi}) must satisfy 0 < min < max"
        ));
    }
    Ok(())
}

/// Cell edges around grid nodes: midpoints, and the outer nodes themselves.
pub(super) fn cell_edges(nodes: &[f64]) -> Vec<f64> {
    let mut e = vec![nodes[0]];
    e.extend(nodes.windows(2).map(|w| 0.5 * (w[0] + w[1])));
    e.push(nodes[nodes.len() - 1]);
    e
}

/// The microgravity time over (l, d^2) as a filled map with contour lines at `targets_s`
/// (marching squares), the iso-volume curve l d^2 = const through each optimum, the
/// slenderness bounds and the optima.
pub fn plot_microgravity_map(
    path: impl AsRef<Path>,
    map: &MicrogravityMap,
) -> Result<(), OutputError> {
    let path = path.as_ref();
    check_map(map)?;
    let e = |x| plot_err(path, x);
    let xs = &map.lengths_m;
    let d2: Vec<f64> = map.diameters_m.iter().map(|d| d * d).collect();
    let nd = d2.len();
    let x_range = xs[0]..xs[xs.len() - 1];
    let y_range = d2[0]..d2[nd - 1];
    let finite: Vec<f64> = map
        .microgravity_s
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let (vmin, vmax) = if finite.is_empty() {
        (0.0, 1.0)
    } else {
        let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if hi > lo {
            (lo, hi)
        } else {
            (lo - 1.0, hi + 1.0)
        }
    };

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1100, 800)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let body = root.titled(&map.title, (FONT, 22)).map_err(e)?;
        let (main, bar) = body.split_horizontally(960);
        let mut chart = ChartBuilder::on(&main)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x_range.clone(), y_range.clone())
            .map_err(e)?;
        let yd = tick_decimals(y_range.end - y_range.start);
        let y_fmt = move |v: &f64| format!("{v:.yd$}");
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&y_fmt)
            .x_desc("vehicle length l (m)")
            .y_desc("diameter squared d² (m²)")
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 16))
            .draw()
            .map_err(e)?;

        // filled cells
        let xe = cell_edges(xs);
        let ye = cell_edges(&d2);
        let mut cells = Vec::with_capacity(map.microgravity_s.len());
        for i in 0..xs.len() {
            for j in 0..nd {
                let v = map.microgravity_s[i * nd + j];
                let color = if v.is_finite() {
                    viridis((v - vmin) / (vmax - vmin)).filled()
                } else {
                    RGBColor(232, 232, 232).filled()
                };
                cells.push(Rectangle::new(
                    [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
                    color,
                ));
            }
        }
        chart.draw_series(cells).map_err(e)?;

        // contours of the targets
        for (k, target) in map.targets_s.iter().enumerate() {
            let segs = contour_segments(xs, &d2, &map.microgravity_s, *target);
            let style = if k % 2 == 0 {
                WHITE.stroke_width(3)
            } else {
                BLACK.stroke_width(3)
            };
            let mut drawn = chart
                .draw_series(
                    segs.iter()
                        .map(|s| PathElement::new(vec![s[0], s[1]], style)),
                )
                .map_err(e)?;
            drawn = drawn
                .label(format!("Δt_mg = {target:.0} s"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
            let _ = drawn;
            // label at the segment nearest the right end of the plot
            if let Some(s) = segs.iter().max_by(|a, b| {
                a[0].0
                    .partial_cmp(&b[0].0)
                    .unwrap_or(std::cmp::Ordering::Equal)
            }) {
                let color = if k % 2 == 0 { WHITE } else { BLACK };
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{target:.0} s"),
                        s[0],
                        (FONT, 15).into_font().color(&color),
                    )))
                    .map_err(e)?;
            }
        }

        // slenderness bounds: l/d = r  <=>  d^2 = (l / r)^2
        let curve = |f: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
            (0..=300)
                .map(|k| x_range.start + (x_range.end - x_range.start) * k as f64 / 300.0)
                .map(|x| (x, f(x)))
                .filter(|(_, y)| *y >= y_range.start && *y <= y_range.end)
                .collect()
        };
        let (lo, hi) = map.slenderness_bounds;
        for (ratio, color) in [(lo, RGBColor(200, 30, 30)), (hi, RGBColor(230, 120, 0))] {
            let pts = curve(&|x: f64| (x / ratio).powi(2));
            if pts.len() >= 2 {
                let label_at = pts[pts.len() / 2];
                chart
                    .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                    .map_err(e)?
                    .label(format!("l/d = {ratio}"))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("l/d = {ratio}"),
                        label_at,
                        (FONT, 14).into_font().color(&color),
                    )))
                    .map_err(e)?;
            }
        }

        // iso-volume curves and optima
        let opt_colors = [
            RGBColor(255, 105, 180),
            RGBColor(0, 220, 255),
            RGBColor(255, 150, 0),
            RGBColor(190, 255, 60),
        ];
        for (k, opt) in map.optima.iter().enumerate() {
            let color = opt_colors[k % opt_colors.len()];
            let c = opt.length_m * opt.diameter_m * opt.diameter_m;
            let pts = curve(&|x: f64| c / x);
            if pts.len() >= 2 {
                chart
                    .draw_series(DashedLineSeries::new(pts, 6, 4, color.stroke_width(2)))
                    .map_err(e)?
                    .label(format!("l d² = {c:.3} m³ ({})", opt.label))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
            }
            let p = (opt.length_m, opt.diameter_m * opt.diameter_m);
            chart
                .draw_series([
                    Circle::new(p, 7, BLACK.filled()),
                    Circle::new(p, 5, color.filled()),
                ])
                .map_err(e)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!(
                        "{}: l = {:.2} m, d = {:.3} m",
                        opt.label, opt.length_m, opt.diameter_m
                    ),
                    p,
                    (FONT, 14).into_font().color(&BLACK),
                )))
                .map_err(e)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font((FONT, 13))
            // grey, so that the white 600 s contour shows in the legend
            .background_style(RGBColor(170, 170, 170).mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(e)?;

        // colour bar
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(15)
            .margin_bottom(60)
            .margin_right(10)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, vmin..vmax)
            .map_err(e)?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&|v| format!("{v:.0}"))
            .y_desc("microgravity time Δt_mg (s)")
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 14))
            .draw()
            .map_err(e)?;
        let steps = 100;
        cb.draw_series((0..steps).map(|k| {
            let a = vmin + (vmax - vmin) * k as f64 / steps as f64;
            let b = vmin + (vmax - vmin) * (k + 1) as f64 / steps as f64;
            Rectangle::new(
                [(0.0, a), (1.0, b)],
                viridis((k as f64 + 0.5) / steps as f64).filled(),
            )
        }))
        .map_err(e)?;
        root.present().map_err(e)?;
    }
    write_bytes(path, svg.as_bytes())
}
