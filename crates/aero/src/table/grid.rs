//! Assembling a table from scattered grid points (a CSV or an imported file).

use super::axes::{TableAxes, unindex};
use super::build::AeroTable;
use crate::AeroError;

/// Collects scattered grid points (from a CSV or an imported file, each with its line) and
/// assembles them into a table, rejecting duplicates and incomplete grids with the line.
#[derive(Debug)]
pub(crate) struct GridBuilder {
    source: String,
    /// (mach, reynolds, alpha_rad, beta_rad), coefficients, line.
    points: Vec<([f64; 4], [f64; 3], usize)>,
}

/// Two coordinates closer than this (relative) are the same knot.
const SAME_KNOT_REL: f64 = 1e-9;

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME_KNOT_REL * a.abs().max(b.abs()).max(1e-300) || a == b
}

impl GridBuilder {
    pub(crate) fn new(source: &str) -> Self {
        GridBuilder {
            source: source.to_string(),
            points: Vec::new(),
        }
    }

    fn err(&self, line: usize, message: String) -> AeroError {
        AeroError::Import {
            path: self.source.clone(),
            line,
            message,
        }
    }

    /// Adds one point; coordinates (mach, reynolds, alpha_rad, beta_rad).
    pub(crate) fn push(
        &mut self,
        line: usize,
        coords: [f64; 4],
        coefficients: [f64; 3],
    ) -> Result<(), AeroError> {
        for (k, name) in ["mach", "reynolds", "alpha", "beta"].iter().enumerate() {
            if !coords[k].is_finite() {
                return Err(self.err(line, format!("{name} = {} is not finite", coords[k])));
            }
        }
        if let Some(k) = coefficients.iter().position(|c| !c.is_finite()) {
            return Err(self.err(
                line,
                format!(
                    "{} = {} is not finite",
                    ["cd", "cl", "cq"][k],
                    coefficients[k]
                ),
            ));
        }
        self.points.push((coords, coefficients, line));
        Ok(())
    }

    /// Assembles the table.
    pub(crate) fn finish(
        self,
        reference_area_m2: f64,
        reference_length_m: f64,
    ) -> Result<AeroTable, AeroError> {
        if self.points.is_empty() {
            return Err(self.err(1, "no data rows".into()));
        }
        let first_line = self.points.iter().map(|p| p.2).min().unwrap_or(1);
        let mut knots: [Vec<f64>; 4] = Default::default();
        for (k, axis) in knots.iter_mut().enumerate() {
            let mut v: Vec<f64> = self.points.iter().map(|p| p.0[k]).collect();
            v.sort_by(f64::total_cmp);
            v.dedup_by(|a, b| same(*a, *b));
            *axis = v;
        }
        let [mach, reynolds, alpha_rad, beta_rad] = knots;
        let axes = TableAxes {
            mach,
            reynolds,
            alpha_rad,
            beta_rad,
        };
        axes.validate()
            .map_err(|e| self.err(first_line, format!("the grid in the file: {e}")))?;
        let find = |v: &[f64], x: f64| v.iter().position(|&k| same(k, x));
        let mut slot: Vec<Option<usize>> = vec![None; axes.len()];
        let mut data = vec![[0.0; 3]; axes.len()];
        for (c, coef, line) in &self.points {
            let idx = axes.index(
                find(&axes.mach, c[0]).unwrap_or(0),
                find(&axes.reynolds, c[1]).unwrap_or(0),
                find(&axes.alpha_rad, c[2]).unwrap_or(0),
                find(&axes.beta_rad, c[3]).unwrap_or(0),
            );
            if let Some(prev) = slot[idx] {
                return Err(self.err(
                    *line,
                    format!(
                        "duplicate point mach {}, reynolds {}, alpha {} deg, beta {} deg \
                         (first at line {prev})",
                        c[0],
                        c[1],
                        c[2].to_degrees(),
                        c[3].to_degrees()
                    ),
                ));
            }
            slot[idx] = Some(*line);
            data[idx] = *coef;
        }
        if let Some(missing) = slot.iter().position(Option::is_none) {
            let (m, r, a, b) = unindex(&axes, missing);
            // name the first line of the Mach block that lacks the point
            let line = self
                .points
                .iter()
                .filter(|p| same(p.0[0], axes.mach[m]))
                .map(|p| p.2)
                .min()
                .unwrap_or(first_line);
            return Err(self.err(
                line,
                format!(
                    "grid not complete: no point for mach {}, reynolds {}, alpha {} deg, beta {} deg \
                     (axes {} mach x {} reynolds x {} alpha x {} beta)",
                    axes.mach[m],
                    axes.reynolds[r],
                    axes.alpha_rad[a].to_degrees(),
                    axes.beta_rad[b].to_degrees(),
                    axes.mach.len(),
                    axes.reynolds.len(),
                    axes.alpha_rad.len(),
                    axes.beta_rad.len()
                ),
            ));
        }
        AeroTable::build(axes, reference_area_m2, reference_length_m, data)
    }
}
