//! The survival plot of a robust optimum (SVG, plotters): the fraction of the confirmation
//! draws whose Delta T_mg reaches t, against t, for the robust optimum and for the nominal
//! optimum flown with the same draws, with the target time and the probability p marked.

use anyhow::{Result, anyhow};
use plotters::prelude::*;

/// One survival curve: exact (t s, fraction of the draws with Delta T_mg >= t) points,
/// ascending in t ([`super::distribution::Distribution::survival_points`]).
#[derive(Debug, Clone)]
pub struct Curve {
    /// The legend's text.
    pub label: String,
    /// The points.
    pub points: Vec<(f64, f64)>,
}

/// What the plot shows.
#[derive(Debug, Clone)]
pub struct SurvivalPlot {
    /// The caption.
    pub title: String,
    /// The microgravity target, s.
    pub target_s: f64,
    /// The probability asked for.
    pub target_probability: f64,
    /// The robust optimum's curve.
    pub robust: Curve,
    /// The nominal optimum's, under the same draws.
    pub nominal: Option<Curve>,
}

fn err<E: std::fmt::Display>(e: E) -> anyhow::Error {
    anyhow!("survival plot: {e}")
}

/// The left end of the t axis: the smallest t at which a curve is still above 0.999 (so that
/// one failed flight, counted as 0 s, does not squash the plot), or the target if smaller.
fn left_end_s(p: &SurvivalPlot) -> f64 {
    let curves = std::iter::once(&p.robust).chain(&p.nominal);
    let mut lo = p.target_s;
    for c in curves {
        if let Some(&(t, _)) = c.points.iter().rev().find(|(_, s)| *s >= 0.999) {
            lo = lo.min(t);
        } else if let Some(&(t, _)) = c.points.first() {
            lo = lo.min(t);
        }
    }
    lo
}

/// The staircase of a survival function through its exact points: S(t) is the point's
/// fraction from the previous point's t (exclusive) to its own t, 0 beyond the last; x clamped
/// to [lo, hi].
fn staircase(points: &[(f64, f64)], lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(2 * points.len() + 2);
    let Some(&(_, first)) = points.first() else {
        return out;
    };
    out.push((lo, first));
    for (i, &(t, s)) in points.iter().enumerate() {
        let next = points.get(i + 1).map_or(0.0, |p| p.1);
        let t = t.clamp(lo, hi);
        out.push((t, s));
        out.push((t, next));
    }
    out.push((hi, 0.0));
    out
}

/// The SVG text of the plot.
pub fn survival_svg(p: &SurvivalPlot) -> Result<String> {
    let all_t = || {
        std::iter::once(&p.robust)
            .chain(&p.nominal)
            .flat_map(|c| c.points.iter().map(|q| q.0))
    };
    let lo = left_end_s(p);
    let hi = all_t().fold(p.target_s, f64::max);
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    let (x0, x1) = (lo - pad, hi + pad);
    let gray = RGBColor(110, 110, 110);
    // the legend below the chart, so that it never hides the curves where they cross the
    // target and p
    let mut legend: Vec<(String, ShapeStyle)> = Vec::new();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 680)).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let (top, bottom) = root.split_vertically(580);
        let mut chart = ChartBuilder::on(&top)
            .caption(&p.title, ("sans-serif", 18))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(65)
            .build_cartesian_2d(x0..x1, 0.0..1.02)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc("microgravity time t, s")
            .y_desc("fraction of the draws with Delta T_mg >= t")
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(err)?;
        let curves = [(Some(&p.robust), BLUE), (p.nominal.as_ref(), RED)];
        for (curve, color) in curves {
            let Some(c) = curve else { continue };
            chart
                .draw_series(LineSeries::new(
                    staircase(&c.points, x0, x1),
                    color.stroke_width(2),
                ))
                .map_err(err)?;
            legend.push((c.label.clone(), color.stroke_width(2)));
        }
        chart
            .draw_series(DashedLineSeries::new(
                [(p.target_s, 0.0), (p.target_s, 1.02)],
                6,
                4,
                BLACK.stroke_width(1),
            ))
            .map_err(err)?;
        legend.push((
            format!("target: Delta T_mg = {:.0} s (dashed)", p.target_s),
            BLACK.stroke_width(1),
        ));
        chart
            .draw_series(DashedLineSeries::new(
                [(x0, p.target_probability), (x1, p.target_probability)],
                3,
                3,
                gray.stroke_width(1),
            ))
            .map_err(err)?;
        legend.push((
            format!("p = {} (dashed)", p.target_probability),
            gray.stroke_width(1),
        ));
        for (k, (label, style)) in legend.iter().enumerate() {
            let y = 12 + 22 * k as i32;
            bottom
                .draw(&PathElement::new([(80, y), (104, y)], *style))
                .map_err(err)?;
            bottom
                .draw(&Text::new(label.as_str(), (112, y - 7), ("sans-serif", 13)))
                .map_err(err)?;
        }
        root.present().map_err(err)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_staircase_holds_each_fraction_up_to_its_time_and_falls_to_zero() {
        let pts = [(1.0, 1.0), (2.0, 0.5), (4.0, 0.25)];
        assert_eq!(
            staircase(&pts, 0.0, 5.0),
            vec![
                (0.0, 1.0),
                (1.0, 1.0),
                (1.0, 0.5),
                (2.0, 0.5),
                (2.0, 0.25),
                (4.0, 0.25),
                (4.0, 0.0),
                (5.0, 0.0)
            ]
        );
    }

    #[test]
    fn the_plot_names_its_axes_target_probability_and_curves() {
        let curve = |label: &str, shift: f64| Curve {
            label: label.to_string(),
            points: (0..50)
                .map(|i| (590.0 + shift + i as f64, 1.0 - i as f64 / 50.0))
                .collect(),
        };
        let svg = survival_svg(&SurvivalPlot {
            title: "test".into(),
            target_s: 600.0,
            target_probability: 0.95,
            robust: curve("robust optimum", 5.0),
            nominal: Some(curve("nominal optimum", -5.0)),
        })
        .unwrap();
        for text in [
            "microgravity time t, s",
            "fraction of the draws with Delta T_mg &gt;= t",
            "target: Delta T_mg = 600 s (dashed)",
            "p = 0.95 (dashed)",
            "robust optimum",
            "nominal optimum",
        ] {
            assert!(svg.contains(text), "expected {text:?} in the SVG");
        }
    }
}
