//! The table itself: its constructors (prediction, a function, value arrays), their checks,
//! and access to the grid points.

use super::axes::{TableAxes, unindex};
use super::prepared::{Axis, beta_derivatives};
use crate::predict::FlightCondition;
use crate::{AeroError, Configuration, WindCoefficients};

/// C_D, C_L, C_Q tabulated on [`TableAxes`].
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTable {
    pub(super) axes: TableAxes,
    pub(super) reference_area_m2: f64,
    pub(super) reference_length_m: f64,
    /// `[cd, cl, cq]` per grid point, row-major (see [`TableAxes::index`]).
    pub(super) data: Vec<[f64; 3]>,
    /// PCHIP derivatives of `data` along beta at every grid point (the first reduction of the
    /// look-up works on raw data, so its knot derivatives are fixed).
    pub(super) dbeta: Vec<[f64; 3]>,
    pub(super) prepared: [Axis; 4],
}

impl AeroTable {
    /// Builds a table by predicting every grid point of `axes` for `config` with
    /// [`Predictor`](crate::predict::Predictor) (reference area pi d^2/4, eq. 13; reference
    /// length the total length), the supersonic nose wave drag from `nose_flow`.
    pub fn predict(
        config: &Configuration,
        axes: &TableAxes,
        nose_flow: &dyn crate::predict::NoseWaveDrag,
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        let p = crate::predict::Predictor::new(config, nose_flow)?;
        // same row-major order as the table (Mach slowest, beta fastest)
        let data = p
            .coefficients_grid(&axes.mach, &axes.reynolds, &axes.alpha_rad, &axes.beta_rad)
            .into_iter()
            .map(|w| [w.cd, w.cl, w.cq])
            .collect();
        Self::build(
            axes.clone(),
            p.reference_area_m2(),
            p.reference_length_m(),
            data,
        )
    }

    /// Builds a table by evaluating `f` at every grid point (in row-major order).
    pub fn from_fn(
        axes: TableAxes,
        reference_area_m2: f64,
        reference_length_m: f64,
        mut f: impl FnMut(FlightCondition) -> Result<WindCoefficients, AeroError>,
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        let mut data = Vec::with_capacity(axes.len());
        for &mach in &axes.mach {
            for &reynolds in &axes.reynolds {
                for &alpha_rad in &axes.alpha_rad {
                    for &beta_rad in &axes.beta_rad {
                        let w = f(FlightCondition {
                            mach,
                            reynolds,
                            alpha_rad,
                            beta_rad,
                        })?;
                        data.push([w.cd, w.cl, w.cq]);
                    }
                }
            }
        }
        Self::build(axes, reference_area_m2, reference_length_m, data)
    }

    /// Builds a table from the three coefficient arrays, each of `axes.len()` values in
    /// row-major order: Mach slowest, then Reynolds, then alpha, beta fastest (see
    /// [`TableAxes::index`]).
    pub fn from_values(
        axes: TableAxes,
        reference_area_m2: f64,
        reference_length_m: f64,
        cd: &[f64],
        cl: &[f64],
        cq: &[f64],
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        let n = axes.len();
        for v in [cd, cl, cq] {
            if v.len() != n {
                return Err(AeroError::ShapeMismatch {
                    expected: n,
                    actual: v.len(),
                });
            }
        }
        let data = (0..n).map(|i| [cd[i], cl[i], cq[i]]).collect();
        Self::build(axes, reference_area_m2, reference_length_m, data)
    }

    pub(super) fn build(
        axes: TableAxes,
        reference_area_m2: f64,
        reference_length_m: f64,
        data: Vec<[f64; 3]>,
    ) -> Result<Self, AeroError> {
        axes.validate()?;
        for (what, value) in [
            ("reference_area_m2", reference_area_m2),
            ("reference_length_m", reference_length_m),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(AeroError::InvalidGeometry {
                    what: what.into(),
                    value,
                    allowed: "finite and > 0".into(),
                });
            }
        }
        if data.len() != axes.len() {
            return Err(AeroError::ShapeMismatch {
                expected: axes.len(),
                actual: data.len(),
            });
        }
        for (i, v) in data.iter().enumerate() {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                let (m, r, a, b) = unindex(&axes, i);
                return Err(AeroError::InvalidAxis {
                    axis: ["cd", "cl", "cq"][k],
                    reason: format!(
                        "data value {} is not finite at mach {}, reynolds {}, alpha {} deg, \
                         beta {} deg",
                        v[k],
                        axes.mach[m],
                        axes.reynolds[r],
                        axes.alpha_rad[a].to_degrees(),
                        axes.beta_rad[b].to_degrees()
                    ),
                });
            }
        }
        let nb = axes.beta_rad.len();
        let na = axes.alpha_rad.len();
        let nr = axes.reynolds.len();
        let prepared = [
            Axis::new(&axes.mach, nr * na * nb, false, false, false),
            Axis::new(&axes.reynolds, na * nb, false, true, true),
            Axis::new(&axes.alpha_rad, nb, true, false, false),
            Axis::new(&axes.beta_rad, 1, true, false, false),
        ];
        let dbeta = beta_derivatives(&prepared[3], &data, nb);
        Ok(AeroTable {
            axes,
            reference_area_m2,
            reference_length_m,
            data,
            dbeta,
            prepared,
        })
    }

    /// The axes.
    pub fn axes(&self) -> &TableAxes {
        &self.axes
    }

    /// Reference area, m^2.
    pub fn reference_area_m2(&self) -> f64 {
        self.reference_area_m2
    }

    /// Reference length for the Reynolds number, m.
    pub fn reference_length_m(&self) -> f64 {
        self.reference_length_m
    }

    /// The tabulated coefficients at grid point `(i_mach, i_re, i_alpha, i_beta)`.
    pub fn at(
        &self,
        i_mach: usize,
        i_re: usize,
        i_alpha: usize,
        i_beta: usize,
    ) -> WindCoefficients {
        let [cd, cl, cq] = self.data[self.axes.index(i_mach, i_re, i_alpha, i_beta)];
        WindCoefficients { cd, cl, cq }
    }
}
