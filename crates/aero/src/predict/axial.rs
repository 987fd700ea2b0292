//! The zero-lift axial force of a [`Predictor`]: the nose pressure (wave) drag at all speeds,
//! the pressure terms (nose, base, boattail, fins) and the skin friction.

use super::fins::fin_pressure_drag;
use super::flow::{self, SurfacePressureLaw, hermite_fair};
use super::friction;
use super::{AxialBreakdown, NOSE_DRAG_DIVERGENCE_MACH, NOSE_SUPERSONIC_MACH, Predictor};

impl Predictor {
    /// Supersonic nose wave drag (on the nose base area, which is the reference area): the
    /// integral of C_p d(r^2)/R^2 over the nose with the local surface-pressure law.
    ///
    /// A nose with a table from the [`NoseWaveDrag`] source (blunt tips with [`EulerNoseDrag`])
    /// uses it instead up to its last Mach node (6), and above it the surface-pressure law
    /// scaled by the ratio of the two at that node, so the drag is continuous.
    ///
    /// [`NoseWaveDrag`]: super::NoseWaveDrag
    /// [`EulerNoseDrag`]: super::EulerNoseDrag
    pub(super) fn nose_wave_supersonic(&self, mach: f64) -> f64 {
        match &self.nose_table {
            Some(table) if mach <= table.top_mach() => table.wave_drag(mach),
            Some(_) => self.nose_table_ratio * self.nose_wave_law(mach),
            None => self.nose_wave_law(mach),
        }
    }

    /// The supersonic nose wave drag from the local surface-pressure law (tangent cone and
    /// modified Newtonian).
    pub(super) fn nose_wave_law(&self, mach: f64) -> f64 {
        let law = SurfacePressureLaw::new(mach);
        self.nose_elements
            .iter()
            .map(|&(sin_theta, w)| law.surface_cp(sin_theta) * w)
            .sum()
    }

    /// Nose pressure drag at `mach`, all speeds.
    pub(super) fn nose_pressure(&self, mach: f64) -> f64 {
        if mach <= NOSE_DRAG_DIVERGENCE_MACH {
            self.nose_subsonic
        } else if mach < NOSE_SUPERSONIC_MACH {
            let (w1, m1) = self.nose_supersonic_start;
            let y0 = self.nose_subsonic;
            hermite_fair(
                mach,
                NOSE_DRAG_DIVERGENCE_MACH,
                y0,
                0.0,
                NOSE_SUPERSONIC_MACH,
                w1,
                m1,
            )
        } else {
            self.nose_wave_supersonic(mach)
        }
    }

    /// Zero-lift axial force of the pressure terms (no friction), split: (nose, base, boattail,
    /// fins).
    pub(super) fn pressure_parts(&self, mach: f64) -> (f64, f64, f64, f64) {
        let base_cp = flow::base_cp_magnitude(mach);
        let nose = self.nose_pressure(mach);
        let base = base_cp * self.base_ratio;
        // the larger of the base-pressure estimate (subsonic) and the transonic/supersonic wave
        // drag (McCoy 1981): see the module docs
        let boattail =
            (base_cp * self.boattail_ratio).max(self.boattail_wave.map_or(0.0, |w| w.drag(mach)));
        let fins = self
            .fins
            .iter()
            .map(|f| fin_pressure_drag(f, mach, base_cp))
            .sum();
        (nose, base, boattail, fins)
    }

    /// Skin-friction axial-force coefficient of body and fins at `mach` and Reynolds number
    /// `reynolds` on the total length (NaN when either is not positive and finite).
    pub fn friction_axial(&self, mach: f64, reynolds: f64) -> f64 {
        if !(mach.is_finite() && mach > 0.0 && reynolds.is_finite() && reynolds > 0.0) {
            return f64::NAN;
        }
        let body = friction::turbulent_skin_friction(mach, reynolds) * self.body_friction_area;
        let fins: f64 = self
            .fins
            .iter()
            .map(|f| {
                friction::turbulent_skin_friction(mach, reynolds * f.mac_over_length)
                    * f.form_factor
                    * f.wetted_ratio
            })
            .sum();
        body + fins
    }

    /// The zero-lift axial force split into its components.
    pub fn axial_breakdown(&self, mach: f64, reynolds: f64) -> AxialBreakdown {
        let (nose_pressure, base, boattail, fin_pressure) = self.pressure_parts(mach);
        AxialBreakdown {
            friction: self.friction_axial(mach, reynolds),
            nose_pressure,
            base,
            boattail,
            fin_pressure,
        }
    }
}
