//! SVG figures: the histories of one flight (the paper's Figures 12-14), the microgravity map
//! over (l, d^2) (Figures 9-11) and a drag curve.
//!
//! Files are drawn into memory and written through a temporary file renamed at the end.

use std::ops::Range;
use std::path::Path;

use dynamics::flight::{EventKind, Sample};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::atomic::write_bytes;
use crate::contour::contour_segments;
use crate::{FlightRecord, OutputError, timeline};

const FONT: &str = "sans-serif";
/// Structural index limit of the paper, Pa deg (READING.md item 20).
const Q_ALPHA_LIMIT_PA_DEG: f64 = 150_000.0;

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

fn plot_err(path: &Path, e: impl std::fmt::Display) -> OutputError {
    OutputError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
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

/// A plotted series: legend label, value of a sample, colour.
type Series = (&'static str, fn(&Sample) -> f64, RGBColor);

/// Decimals enough to tell ticks apart over a range of width `span` (about 5-10 ticks).
fn tick_decimals(span: f64) -> usize {
    if !(span.is_finite() && span > 0.0) {
        return 1;
    }
    (1.0 - (span / 5.0).log10().floor()).clamp(0.0, 6.0) as usize
}

/// One panel of the flight figure.
struct Panel {
    title: &'static str,
    y_label: &'static str,
    series: Vec<Series>,
    limit: Option<(&'static str, f64)>,
}

const C1: RGBColor = RGBColor(31, 119, 180);
const C2: RGBColor = RGBColor(214, 39, 40);
const C3: RGBColor = RGBColor(44, 160, 44);

fn flight_panels() -> Vec<Panel> {
    vec![
        Panel {
            title: "Altitude",
            y_label: "h (km)",
            series: vec![("h", |s| s.altitude_m / 1000.0, C1)],
            limit: None,
        },
        Panel {
            title: "Relative speed",
            y_label: "v_R (m/s)",
            series: vec![("v_R", |s| s.speed_m_s, C1)],
            limit: None,
        },
        Panel {
            title: "Flight-path angle",
            y_label: "γ_R (deg)",
            series: vec![("γ_R", |s| s.gamma_rad.to_degrees(), C1)],
            limit: None,
        },
        Panel {
            title: "Heading (from east to north)",
            y_label: "ζ_R (deg)",
            series: vec![("ζ_R", |s| s.heading_rad.to_degrees(), C1)],
            limit: None,
        },
        Panel {
            title: "Thrust angles",
            y_label: "angle (deg)",
            series: vec![
                ("α_T", |s| s.alpha_t_rad.to_degrees(), C1),
                ("β_T", |s| s.beta_t_rad.to_degrees(), C2),
            ],
            limit: None,
        },
        Panel {
            title: "Attitude (BA from LI)",
            y_label: "angle (deg)",
            series: vec![
                ("roll φ", |s| s.roll_rad.to_degrees(), C1),
                ("pitch θ", |s| s.pitch_rad.to_degrees(), C2),
                ("yaw ψ", |s| s.yaw_rad.to_degrees(), C3),
            ],
            limit: None,
        },
        Panel {
            title: "Dynamic pressure",
            y_label: "Q (kPa)",
            series: vec![("Q", |s| s.dynamic_pressure_pa / 1000.0, C1)],
            limit: None,
        },
        Panel {
            title: "Structural index",
            y_label: "Q α_tot (kPa deg)",
            series: vec![("Q α_tot", |s| s.q_alpha_total_pa_deg / 1000.0, C1)],
            limit: Some(("limit 150 kPa deg", Q_ALPHA_LIMIT_PA_DEG / 1000.0)),
        },
        Panel {
            title: "Aerodynamic angles",
            y_label: "angle (deg)",
            series: vec![
                ("α", |s| s.alpha_rad.to_degrees(), C1),
                ("β", |s| s.beta_rad.to_degrees(), C2),
                ("α_tot", |s| s.alpha_total_rad.to_degrees(), C3),
            ],
            limit: None,
        },
        Panel {
            title: "Mach number",
            y_label: "M",
            series: vec![("M", |s| s.mach, C1)],
            limit: None,
        },
        Panel {
            title: "Mass",
            y_label: "m (kg)",
            series: vec![("m", |s| s.mass_kg, C1)],
            limit: None,
        },
        Panel {
            title: "Thrust",
            y_label: "T (kN)",
            series: vec![("T", |s| s.thrust_n / 1000.0, C1)],
            limit: None,
        },
    ]
}

/// The state and control histories of one flight as a 4 x 3 panel SVG, with the burnout,
/// apogee and microgravity window marked.
pub fn plot_flight(path: impl AsRef<Path>, record: &FlightRecord<'_>) -> Result<(), OutputError> {
    let path = path.as_ref();
    let items = timeline(record.flight)?;
    let samples: Vec<&Sample> = items.iter().map(|i| i.sample()).collect();
    if samples.len() < 2 {
        return Err(OutputError::InvalidInput {
            what: "flight to plot",
            detail: format!("{} samples and events: need at least 2", samples.len()),
        });
    }
    let markers: Vec<(f64, &'static str)> = record
        .flight
        .events
        .iter()
        .filter(|e| {
            matches!(
                e.kind,
                EventKind::Burnout
                    | EventKind::Apogee
                    | EventKind::MicrogravityStart
                    | EventKind::MicrogravityEnd
            )
        })
        .map(|e| (e.sample.t_s, e.kind.label()))
        .collect();
    let t_range = padded_range(samples.iter().map(|s| s.t_s));
    let t_range = t_range.start.max(0.0)..t_range.end;

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1500, 1650)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| plot_err(path, e))?;
        let title = format!(
            "{}: guidance {}, l = {:.2} m, d = {:.2} m, microgravity {:.1} s, apogee {:.1} km",
            record.name,
            record.guidance,
            record.outline.length_m,
            record.outline.diameter_m,
            record.flight.summary.microgravity_s,
            record.flight.summary.apogee_altitude_m / 1000.0
        );
        let body = root
            .titled(&title, (FONT, 22))
            .map_err(|e| plot_err(path, e))?;
        for (k, (area, panel)) in body
            .split_evenly((4, 3))
            .iter()
            .zip(flight_panels())
            .enumerate()
        {
            draw_panel(
                path,
                area,
                &panel,
                &samples,
                &markers,
                k == 0,
                t_range.clone(),
            )?;
        }
        root.present().map_err(|e| plot_err(path, e))?;
    }
    write_bytes(path, svg.as_bytes())
}

fn draw_panel(
    path: &Path,
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &Panel,
    samples: &[&Sample],
    markers: &[(f64, &'static str)],
    label_markers: bool,
    t_range: Range<f64>,
) -> Result<(), OutputError> {
    let e = |x| plot_err(path, x);
    let mut values: Vec<f64> = panel
        .series
        .iter()
        .flat_map(|(_, f, _)| samples.iter().map(move |s| f(s)))
        .collect();
    if let Some((_, v)) = panel.limit {
        values.push(v);
        values.push(0.0);
    }
    let y_range = padded_range(values.into_iter());
    let mut chart = ChartBuilder::on(area)
        .caption(panel.title, (FONT, 17))
        .margin(10)
        .x_label_area_size(38)
        .y_label_area_size(62)
        .build_cartesian_2d(t_range.clone(), y_range.clone())
        .map_err(e)?;
    let (xd, yd) = (
        tick_decimals(t_range.end - t_range.start).saturating_sub(1),
        tick_decimals(y_range.end - y_range.start).saturating_sub(1),
    );
    let x_fmt = move |v: &f64| format!("{v:.xd$}");
    let y_fmt = move |v: &f64| format!("{v:.yd$}");
    chart
        .configure_mesh()
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .x_desc("time since liftoff t (s)")
        .y_desc(panel.y_label)
        .label_style((FONT, 12))
        .axis_desc_style((FONT, 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    for (t, label) in markers {
        chart
            .draw_series(DashedLineSeries::new(
                [(*t, y_range.start), (*t, y_range.end)],
                4,
                4,
                RGBColor(150, 150, 150).stroke_width(1),
            ))
            .map_err(e)?;
        if label_markers {
            let font = (FONT, 11)
                .into_font()
                .transform(FontTransform::Rotate270)
                .color(&RGBColor(110, 110, 110));
            let y = y_range.start + 0.35 * (y_range.end - y_range.start);
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((*t, y)) + Text::new(label.to_string(), (2, 0), font),
                ))
                .map_err(e)?;
        }
    }
    for (label, f, color) in &panel.series {
        let pts: Vec<(f64, f64)> = samples
            .iter()
            .map(|s| (s.t_s, f(s)))
            .filter(|(t, v)| t.is_finite() && v.is_finite())
            .collect();
        let color = *color;
        chart
            .draw_series(LineSeries::new(pts, color.stroke_width(2)))
            .map_err(e)?
            .label(*label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
    }
    if let Some((label, v)) = panel.limit {
        chart
            .draw_series(DashedLineSeries::new(
                [(t_range.start, v), (t_range.end, v)],
                8,
                5,
                RED.stroke_width(2),
            ))
            .map_err(e)?
            .label(label)
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], RED.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 12))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .draw()
        .map_err(e)?;
    Ok(())
}

/// Viridis at five anchors (matplotlib's `viridis`, S. van der Walt and N. Smith, CC0),
/// interpolated linearly: `f` in [0, 1].
fn viridis(f: f64) -> RGBColor {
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
fn cell_edges(nodes: &[f64]) -> Vec<f64> {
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

/// C_D versus Mach as a line with its points.
pub fn plot_drag_curve(
    path: impl AsRef<Path>,
    machs: &[f64],
    cds: &[f64],
    title: &str,
) -> Result<(), OutputError> {
    let path = path.as_ref();
    if machs.len() != cds.len() || machs.len() < 2 {
        return Err(OutputError::InvalidInput {
            what: "drag curve",
            detail: format!(
                "{} Mach numbers and {} C_D values: need equal lengths >= 2",
                machs.len(),
                cds.len()
            ),
        });
    }
    let e = |x| plot_err(path, x);
    let pts: Vec<(f64, f64)> = machs
        .iter()
        .zip(cds)
        .map(|(m, c)| (*m, *c))
        .filter(|(m, c)| m.is_finite() && c.is_finite())
        .collect();
    let x_range = padded_range(pts.iter().map(|p| p.0));
    let y_range = padded_range(pts.iter().map(|p| p.1).chain(std::iter::once(0.0)));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FONT, 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(x_range, y_range)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc("Mach number M")
            .y_desc("drag coefficient C_D")
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 16))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(pts.clone(), C1.stroke_width(2)))
            .map_err(e)?
            .label("C_D(M)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], C1.stroke_width(2)));
        chart
            .draw_series(pts.iter().map(|p| Circle::new(*p, 3, C1.filled())))
            .map_err(e)?;
        chart
            .configure_series_labels()
            .label_font((FONT, 13))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    write_bytes(path, svg.as_bytes())
}

#[cfg(test)]
mod tests {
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
}
