//! The state and control histories of one flight: twelve panels, events marked.

use std::ops::Range;
use std::path::Path;

use dynamics::flight::{EventKind, Sample};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{C1, C2, C3, FONT, drawn_points, padded_range, plot_err, tick_decimals};
use crate::atomic::write_bytes;
use crate::{FlightRecord, OutputError, timeline};

/// Structural index limit of the paper, Pa deg (READING.md item 20).
const Q_ALPHA_LIMIT_PA_DEG: f64 = 150_000.0;

/// A plotted series: legend label, value of a sample, colour.
type Series = (&'static str, fn(&Sample) -> f64, RGBColor);

/// The azimuth of a heading, deg clockwise from north in [0, 360), from the paper's zeta_R
/// (from east towards north): 90 deg - zeta_R.
pub fn azimuth_deg(heading_rad: f64) -> f64 {
    (90.0 - heading_rad.to_degrees()).rem_euclid(360.0)
}

/// One panel of the flight figure.
struct Panel {
    title: &'static str,
    y_label: &'static str,
    series: Vec<Series>,
    limit: Option<(&'static str, f64)>,
    /// Mark the ascent's and the descent's max Q (the Q panel: the re-entry's maximum, often
    /// the larger, would otherwise be read as the ascent's).
    peaks: bool,
}

fn flight_panels() -> Vec<Panel> {
    vec![
        Panel {
            title: "Altitude",
            y_label: "h (km)",
            series: vec![("h", |s| s.altitude_m / 1000.0, C1)],
            limit: None,
            peaks: false,
        },
        Panel {
            title: "Relative speed",
            y_label: "v_R (m/s)",
            series: vec![("v_R", |s| s.speed_m_s, C1)],
            limit: None,
            peaks: false,
        },
        Panel {
            title: "Flight-path angle",
            y_label: "γ_R (deg)",
            series: vec![("γ_R", |s| s.gamma_rad.to_degrees(), C1)],
            limit: None,
            peaks: false,
        },
        Panel {
            // the mission's convention (`launch.azimuth_deg`), not the paper's zeta_R (from east
            // towards north), which the CSV keeps as `heading_deg`
            title: "Azimuth (clockwise from north)",
            y_label: "azimuth (deg)",
            series: vec![("azimuth", |s| azimuth_deg(s.heading_rad), C1)],
            limit: None,
            peaks: false,
        },
        Panel {
            title: "Thrust angles",
            y_label: "angle (deg)",
            series: vec![
                ("α_T", |s| s.alpha_t_rad.to_degrees(), C1),
                ("β_T", |s| s.beta_t_rad.to_degrees(), C2),
            ],
            limit: None,
            peaks: false,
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
            peaks: false,
        },
        Panel {
            title: "Dynamic pressure",
            y_label: "Q (kPa)",
            series: vec![("Q", |s| s.dynamic_pressure_pa / 1000.0, C1)],
            limit: None,
            peaks: true,
        },
        Panel {
            title: "Structural index",
            y_label: "Q α_tot (kPa deg)",
            series: vec![("Q α_tot", |s| s.q_alpha_total_pa_deg / 1000.0, C1)],
            limit: Some(("limit 150 kPa deg", Q_ALPHA_LIMIT_PA_DEG / 1000.0)),
            peaks: false,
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
            peaks: false,
        },
        Panel {
            title: "Mach number",
            y_label: "M",
            series: vec![("M", |s| s.mach, C1)],
            limit: None,
            peaks: false,
        },
        Panel {
            title: "Mass",
            y_label: "m (kg)",
            series: vec![("m", |s| s.mass_kg, C1)],
            limit: None,
            peaks: false,
        },
        Panel {
            title: "Thrust",
            y_label: "T (kN)",
            series: vec![("T", |s| s.thrust_n / 1000.0, C1)],
            limit: None,
            peaks: false,
        },
    ]
}

/// The state and control histories of one flight as a 4 x 3 panel SVG, with the rail exit,
/// burnout, apogee, microgravity window and parachute openings marked.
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
    let markers: Vec<(f64, std::borrow::Cow<'static, str>)> = record
        .flight
        .events
        .iter()
        .filter(|e| {
            matches!(
                e.kind,
                EventKind::RailExit
                    | EventKind::Burnout
                    | EventKind::Apogee
                    | EventKind::MicrogravityStart
                    | EventKind::MicrogravityEnd
                    | EventKind::ParachuteOpen { .. }
            )
        })
        .map(|e| {
            (
                e.sample.t_s,
                crate::event_label(e.kind, record.microgravity_altitude_m),
            )
        })
        .collect();
    let s = &record.flight.summary;
    let mut peaks = Vec::new();
    if record
        .flight
        .events
        .iter()
        .any(|e| e.kind == EventKind::MaxDynamicPressure)
    {
        peaks.push((
            format!("max Q ascent {:.1} kPa", s.max_q_pa / 1000.0),
            s.max_q_time_s,
            s.max_q_pa / 1000.0,
        ));
    }
    if let (Some(q), Some(t)) = (s.max_q_descent_pa, s.max_q_descent_time_s) {
        peaks.push((
            format!("max Q descent {:.1} kPa", q / 1000.0),
            t,
            q / 1000.0,
        ));
    }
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
                Marks {
                    events: &markers,
                    peaks: if panel.peaks { &peaks[..] } else { &[] },
                    label_events: k == 0,
                },
                t_range.clone(),
            )?;
        }
        root.present().map_err(|e| plot_err(path, e))?;
    }
    write_bytes(path, svg.as_bytes())
}

/// What a panel marks: the events (labelled on one panel), and the peaks of its series.
#[derive(Clone, Copy)]
struct Marks<'a> {
    events: &'a [(f64, std::borrow::Cow<'static, str>)],
    peaks: &'a [(String, f64, f64)],
    label_events: bool,
}

fn draw_panel(
    path: &Path,
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &Panel,
    samples: &[&Sample],
    marks: Marks<'_>,
    t_range: Range<f64>,
) -> Result<(), OutputError> {
    let Marks {
        events: markers,
        peaks,
        label_events: label_markers,
    } = marks;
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
        let pts = drawn_points(
            pts,
            [t_range.end - t_range.start, y_range.end - y_range.start],
        );
        let color = *color;
        chart
            .draw_series(LineSeries::new(pts, color.stroke_width(2)))
            .map_err(e)?
            .label(*label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
    }
    for (label, t, v) in peaks {
        chart
            .draw_series(std::iter::once(
                EmptyElement::at((*t, *v))
                    + Circle::new((0, 0), 4, C2.filled())
                    + Text::new(label.clone(), (6, 2), (FONT, 11)),
            ))
            .map_err(e)?;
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
