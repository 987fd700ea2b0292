//! The interfaces through which aerodynamics and guidance enter a flight.

use nalgebra::Vector3;

use crate::frames::{Dcm, LazySpherical};

/// Flight phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Motor burning, whole vehicle.
    Powered,
    /// After burnout: the ogive (payload module) alone.
    Coast,
}

impl Phase {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Powered => "powered",
            Phase::Coast => "coast",
        }
    }
}

/// Aerodynamic coefficients of one vehicle (or of the ogive after separation).
pub trait AeroModel: Send + Sync {
    /// Reference area, m^2.
    fn reference_area_m2(&self) -> f64;
    /// Reference length of the Reynolds number, m.
    fn reference_length_m(&self) -> f64;
    /// Wind-axis coefficients at one condition (angles in rad, of either sign).
    fn coefficients(&self, mach: f64, reynolds: f64, alpha_rad: f64, beta_rad: f64)
    -> aero::Lookup;
    /// The edges a clamped look-up at this condition was held at (for the clamp report; asked
    /// only when [`aero::Lookup::clamped`] is set). None by default.
    fn clamp_edges(
        &self,
        _mach: f64,
        _reynolds: f64,
        _alpha_rad: f64,
        _beta_rad: f64,
    ) -> aero::Edges {
        aero::Edges::default()
    }
}

impl AeroModel for aero::AeroTable {
    fn reference_area_m2(&self) -> f64 {
        aero::AeroTable::reference_area_m2(self)
    }
    fn reference_length_m(&self) -> f64 {
        aero::AeroTable::reference_length_m(self)
    }
    fn coefficients(
        &self,
        mach: f64,
        reynolds: f64,
        alpha_rad: f64,
        beta_rad: f64,
    ) -> aero::Lookup {
        self.lookup(mach, reynolds, alpha_rad, beta_rad)
    }
    fn clamp_edges(&self, mach: f64, reynolds: f64, alpha_rad: f64, beta_rad: f64) -> aero::Edges {
        self.edges(mach, reynolds, alpha_rad, beta_rad)
    }
}

/// A geometry-free model (a constant C_D or a drag curve, `aero::drag_curve`): Reynolds
/// independent.
impl AeroModel for aero::SimpleAero {
    fn reference_area_m2(&self) -> f64 {
        aero::SimpleAero::reference_area_m2(self)
    }
    fn reference_length_m(&self) -> f64 {
        aero::SimpleAero::reference_length_m(self)
    }
    fn coefficients(&self, mach: f64, _: f64, alpha_rad: f64, beta_rad: f64) -> aero::Lookup {
        self.lookup(mach, alpha_rad, beta_rad)
    }
    fn clamp_edges(&self, mach: f64, _: f64, _: f64, _: f64) -> aero::Edges {
        self.edges(mach)
    }
}

/// Another model with its drag coefficient multiplied by a factor (a sensitivity study's
/// `drag_scale`); lift and side force unchanged. The factor is applied here and nowhere else.
#[derive(Clone)]
pub struct ScaledDrag {
    /// The model scaled.
    pub inner: std::sync::Arc<dyn AeroModel>,
    /// The factor on C_D.
    pub drag_scale: f64,
}

impl std::fmt::Debug for ScaledDrag {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ScaledDrag")
            .field("drag_scale", &self.drag_scale)
            .finish_non_exhaustive()
    }
}

impl AeroModel for ScaledDrag {
    fn reference_area_m2(&self) -> f64 {
        self.inner.reference_area_m2()
    }
    fn reference_length_m(&self) -> f64 {
        self.inner.reference_length_m()
    }
    fn coefficients(
        &self,
        mach: f64,
        reynolds: f64,
        alpha_rad: f64,
        beta_rad: f64,
    ) -> aero::Lookup {
        let mut l = self.inner.coefficients(mach, reynolds, alpha_rad, beta_rad);
        l.coefficients.cd *= self.drag_scale;
        l
    }
    fn clamp_edges(&self, mach: f64, reynolds: f64, alpha_rad: f64, beta_rad: f64) -> aero::Edges {
        self.inner.clamp_edges(mach, reynolds, alpha_rad, beta_rad)
    }
}

/// No aerodynamic force at all (vacuum vehicle).
#[derive(Debug, Clone, Copy, Default)]
pub struct Vacuum;

impl AeroModel for Vacuum {
    fn reference_area_m2(&self) -> f64 {
        0.0
    }
    fn reference_length_m(&self) -> f64 {
        1.0
    }
    fn coefficients(&self, _: f64, _: f64, _: f64, _: f64) -> aero::Lookup {
        aero::Lookup {
            coefficients: aero::WindCoefficients::default(),
            clamped: false,
        }
    }
}

/// What a guidance law may look at.
#[derive(Debug, Clone, PartialEq)]
pub struct GuidanceInput {
    /// Time since liftoff, s.
    pub t_s: f64,
    /// Flight phase.
    pub phase: Phase,
    /// Burn time t_B of the motor, s.
    pub burn_time_s: f64,
    /// Position of the vehicle relative to the Earth's centre, ECI, m.
    pub r_eci_m: Vector3<f64>,
    /// Inertial velocity, ECI, m/s.
    pub v_eci_m_s: Vector3<f64>,
    /// Position, ECEF, m.
    pub r_ecef_m: Vector3<f64>,
    /// Velocity relative to the rotating Earth, ECEF, m/s.
    pub v_rel_ecef_m_s: Vector3<f64>,
    /// Velocity relative to the air (`v_rel_ecef_m_s` less the wind), ECEF, m/s: the same as
    /// `v_rel_ecef_m_s` without a wind.
    pub v_air_ecef_m_s: Vector3<f64>,
    /// The relative state in the paper's spherical variables (converted when first asked for:
    /// `spherical.get()`).
    pub spherical: LazySpherical,
    /// ECEF from ECI at this instant.
    pub dcm_ecef_from_eci: Dcm,
}

/// A guidance law: the body attitude at every instant of the flight, powered and coasting. The
/// thrust acts along the body x axis.
pub trait Guidance: Send + Sync {
    /// Short name for logs ("near_radial", ...).
    fn name(&self) -> &str;
    /// Body attitude: BA from ECI.
    fn attitude(&self, input: &GuidanceInput) -> Dcm;
    /// Sun unit vector in ECI, if the law uses the sun (for logs and scenes).
    fn sun_direction_eci(&self) -> Option<Vector3<f64>> {
        None
    }
}

/// Thrust along a fixed inertial direction, body roll about it arbitrary (tests, benches).
#[derive(Debug, Clone, Copy)]
pub struct FixedInertialAttitude {
    /// BA from ECI, constant.
    pub dcm_ba_from_eci: Dcm,
}

impl Guidance for FixedInertialAttitude {
    fn name(&self) -> &str {
        "fixed_inertial"
    }
    fn attitude(&self, _: &GuidanceInput) -> Dcm {
        self.dcm_ba_from_eci
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scaled_drag_multiplies_the_drag_only() {
        let law = aero::DragLaw::Constant(0.4);
        let simple = aero::SimpleAero::new(law, 10.0, 0.02, 2.0).unwrap();
        let base = simple.coefficients(0.8, 1e6, 0.05, 0.02);
        let scaled = ScaledDrag {
            inner: std::sync::Arc::new(simple),
            drag_scale: 1.5,
        };
        let s = scaled.coefficients(0.8, 1e6, 0.05, 0.02);
        assert!((s.coefficients.cd - 1.5 * base.coefficients.cd).abs() < 1e-15);
        assert_eq!(s.coefficients.cl, base.coefficients.cl);
        assert_eq!(s.coefficients.cq, base.coefficients.cq);
        assert_eq!(scaled.reference_area_m2(), 0.02);
        assert_eq!(scaled.reference_length_m(), 2.0);
    }
}
