//! Where the flight went over the ground (issue 18 item 2): altitude versus downrange, and a
//! map-like east-north view of the track relative to the launch site, both in km.

use std::path::Path;

use dynamics::flight::{EventKind, Sample};
use plotters::prelude::*;

use super::{C1, C2, FONT, drawn_points, padded_range, plot_err, tick_decimals};
use crate::atomic::write_bytes;
use crate::{FlightRecord, OutputError, timeline};

/// One sample seen from the launch site: ground range, east and north (azimuthal equidistant
/// about the site: the great-circle distance along the initial bearing), and altitude, km.
#[derive(Debug, Clone, Copy)]
struct Ground {
    range_km: f64,
    east_km: f64,
    north_km: f64,
    altitude_km: f64,
}

fn ground(record: &FlightRecord<'_>, s: &Sample) -> Ground {
    let site = (record.site.latitude_rad, record.site.longitude_rad);
    let (range_m, bearing_rad) = record
        .earth
        .surface_range_bearing(site, (s.latitude_rad, s.longitude_rad));
    let range_km = range_m / 1e3;
    Ground {
        range_km,
        east_km: range_km * bearing_rad.sin(),
        north_km: range_km * bearing_rad.cos(),
        altitude_km: s.altitude_m / 1e3,
    }
}

/// The ground track of one flight as a two-panel SVG: altitude versus downrange (apogee and
/// impact marked) and the east-north track from the launch site with equal scales.
pub fn plot_ground_track(
    path: impl AsRef<Path>,
    record: &FlightRecord<'_>,
) -> Result<(), OutputError> {
    let path = path.as_ref();
    let e = |x| plot_err(path, x);
    let items = timeline(record.flight)?;
    let points: Vec<Ground> = items
        .iter()
        .map(|i| ground(record, i.sample()))
        .filter(|g| g.range_km.is_finite() && g.altitude_km.is_finite())
        .collect();
    if points.len() < 2 {
        return Err(OutputError::InvalidInput {
            what: "flight to plot",
            detail: format!("{} samples and events: need at least 2", points.len()),
        });
    }
    let marks: Vec<(String, Ground)> = record
        .flight
        .events
        .iter()
        .filter(|ev| {
            matches!(
                ev.kind,
                EventKind::Apogee | EventKind::Impact | EventKind::Burnout
            )
        })
        .map(|ev| {
            let g = ground(record, &ev.sample);
            let label = match ev.kind {
                EventKind::Impact => format!("impact {:.1} km from the site", g.range_km),
                EventKind::Apogee => format!("apogee {:.1} km", g.altitude_km),
                _ => "burnout".to_string(),
            };
            (label, g)
        })
        .collect();

    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1500, 700)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let title = format!(
            "{}: ground track from the launch site ({:.4} deg N, {:.4} deg E)",
            record.name,
            record.site.latitude_rad.to_degrees(),
            record.site.longitude_rad.to_degrees()
        );
        let body = root.titled(&title, (FONT, 22)).map_err(e)?;
        let (left, right) = body.split_horizontally(800);

        // altitude versus downrange
        let x = padded_range(points.iter().map(|g| g.range_km));
        let x = x.start.max(0.0)..x.end;
        let y = padded_range(points.iter().map(|g| g.altitude_km));
        let y = y.start.min(0.0)..y.end;
        let mut chart = ChartBuilder::on(&left)
            .caption("Altitude versus downrange", (FONT, 17))
            .margin(10)
            .x_label_area_size(38)
            .y_label_area_size(62)
            .build_cartesian_2d(x.clone(), y.clone())
            .map_err(e)?;
        let (xd, yd) = (
            tick_decimals(x.end - x.start).saturating_sub(1),
            tick_decimals(y.end - y.start).saturating_sub(1),
        );
        let x_fmt = move |v: &f64| format!("{v:.xd$}");
        let y_fmt = move |v: &f64| format!("{v:.yd$}");
        chart
            .configure_mesh()
            .x_label_formatter(&x_fmt)
            .y_label_formatter(&y_fmt)
            .x_desc("ground range from the launch site (km)")
            .y_desc("h (km)")
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 14))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(
                drawn_points(
                    points.iter().map(|g| (g.range_km, g.altitude_km)).collect(),
                    [x.end - x.start, y.end - y.start],
                ),
                C1.stroke_width(2),
            ))
            .map_err(e)?;
        for (label, g) in &marks {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((g.range_km, g.altitude_km))
                        + Circle::new((0, 0), 4, C2.filled())
                        + Text::new(label.clone(), (6, -14), (FONT, 12)),
                ))
                .map_err(e)?;
        }

        // east-north, equal scales about the track's centre
        let (ex, nx) = (
            padded_range(points.iter().map(|g| g.east_km).chain([0.0])),
            padded_range(points.iter().map(|g| g.north_km).chain([0.0])),
        );
        let half = 0.5 * (ex.end - ex.start).max(nx.end - nx.start);
        let (ce, cn) = (0.5 * (ex.start + ex.end), 0.5 * (nx.start + nx.end));
        let (ex, nx) = ((ce - half)..(ce + half), (cn - half)..(cn + half));
        let d = tick_decimals(2.0 * half).saturating_sub(1);
        let fmt = move |v: &f64| format!("{v:.d$}");
        let mut map = ChartBuilder::on(&right)
            .caption("Ground track (north up)", (FONT, 17))
            .margin(10)
            .x_label_area_size(38)
            .y_label_area_size(62)
            .build_cartesian_2d(ex, nx)
            .map_err(e)?;
        map.configure_mesh()
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .x_desc("east of the launch site (km)")
            .y_desc("north of the launch site (km)")
            .label_style((FONT, 12))
            .axis_desc_style((FONT, 14))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(e)?;
        map.draw_series(LineSeries::new(
            drawn_points(
                points.iter().map(|g| (g.east_km, g.north_km)).collect(),
                [2.0 * half, 2.0 * half],
            ),
            C1.stroke_width(2),
        ))
        .map_err(e)?;
        map.draw_series(std::iter::once(
            EmptyElement::at((0.0, 0.0))
                + TriangleMarker::new((0, 0), 6, BLACK.filled())
                + Text::new("launch site", (8, 4), (FONT, 12)),
        ))
        .map_err(e)?;
        for (label, g) in marks.iter().filter(|(l, _)| !l.starts_with("burnout")) {
            map.draw_series(std::iter::once(
                EmptyElement::at((g.east_km, g.north_km))
                    + Circle::new((0, 0), 4, C2.filled())
                    + Text::new(label.clone(), (6, -14), (FONT, 12)),
            ))
            .map_err(e)?;
        }
        root.present().map_err(e)?;
    }
    write_bytes(path, svg.as_bytes())
}
