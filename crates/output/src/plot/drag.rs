//! A drag curve: C_D versus Mach.

use std::path::Path;

use plotters::prelude::*;

use super::{C1, FONT, padded_range, plot_err};
use crate::OutputError;
use crate::atomic::write_bytes;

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
