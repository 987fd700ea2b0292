//! US Standard Atmosphere 1976 from -5 km to 1000 km geometric altitude.
//!
//! Source: *U.S. Standard Atmosphere, 1976*, NOAA-S/T 76-1562, NOAA, NASA and USAF, Washington
//! D.C., October 1976 (Tables I and II give the properties it defines; Table III the speed of
//! sound and viscosity).
//!
//! - **-5 km to 86 km**: the standard's closed form, exactly: geopotential altitude with
//!   r0 = 6356.766 km, seven layers of linear molecular-scale temperature, the hydrostatic
//!   pressure formulas, density from the ideal gas with M0 = 28.9644 kg/kmol and
//!   R* = 8314.32 J/(kmol K), speed of sound sqrt(gamma R* T_M / M0) with gamma = 1.4, and
//!   Sutherland's viscosity (beta = 1.458e-6, S = 110.4 K). The reported temperature is the
//!   kinetic temperature T = T_M M/M0, where M/M0 is the standard's ratio table from 80 km to
//!   86 km (1 below 80 km). The standard's printed tables use M = M0 up to 86 km, so between
//!   80 km and 86 km their T column is T_M, up to 0.042 % above the kinetic T returned here
//!   (which, unlike T_M, is continuous at 86 km). Viscosity uses the kinetic T.
//! - **86 km to 1000 km**: the standard's upper-atmosphere model (temperature segments
//!   86-91 km isothermal, 91-110 km elliptical, 110-120 km linear, 120-1000 km exponential to
//!   T_inf = 1000 K; number densities of N2, O, O2, Ar, He and H from the diffusion equations),
//!   integrated once per process when the first [`Us76`] is built and stored as cubic Hermite
//!   polynomials of ln(rho) and ln(n) on a 0.25 km grid. Pressure is n k T.
//!   Speed of sound above 86 km is sqrt(gamma p / rho) = sqrt(gamma R* T / M) with the kinetic
//!   temperature, the local mean molecular weight M and gamma = 1.4 still: an approximation
//!   (atomic oxygen dominates above ~200 km, with gamma near 5/3, and the gas is no continuum
//!   there). Viscosity above 86 km is Sutherland's law at the kinetic temperature, outside the
//!   range where it was fitted. Both are continuous at 86 km and serve only diagnostics: srocket
//!   switches aerodynamic forces off above 100 km and uses the upper density for a residual-drag
//!   estimate.
//! - **At 86 km** the two parts meet with small jumps that are in the standard itself: its
//!   86 km number densities imply M = 28.9495 kg/kmol where the lower part has
//!   M0 * 0.999579 = 28.9522, so pressure steps up by 1.2e-4 (relative), density by 3e-5 and
//!   speed of sound by 5e-5. 86 km itself belongs to the lower part, as in the standard's
//!   Table I.
//! - **Above 1000 km**: ln(rho) and ln(n) continue linearly with their slopes at 1000 km (the
//!   local scale heights of the last table interval, about 290 km for density); temperature,
//!   speed of sound and viscosity keep their 1000 km values. Density tends to 0, never NaN.
//! - **Below -5 km**: the properties at -5 km are returned (clamped).
//! - A NaN altitude gives NaN properties (the NaN came from the caller's state; returning it
//!   lets the caller's NaN check name where it arose). [`Us76::try_properties`] rejects it.
//!
//! ```
//! use atmosphere::{Atmosphere, Us76};
//! let atm = Us76::new();
//! let sea_level = atm.properties(0.0);
//! assert!((sea_level.density_kg_m3 - 1.2250).abs() < 1e-4);
//! let thermosphere = atm.properties(300e3);
//! assert!((thermosphere.density_kg_m3 / 1.916e-11 - 1.0).abs() < 1e-3);
//! ```
#![deny(missing_docs)]

mod lower;
mod upper;

use std::sync::OnceLock;

use lower::LowerAtmosphere;
use upper::UpperTable;

/// Atmospheric state at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Properties {
    /// Kinetic temperature, K.
    pub temperature_k: f64,
    /// Pressure, Pa.
    pub pressure_pa: f64,
    /// Mass density, kg/m^3.
    pub density_kg_m3: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound_m_s: f64,
    /// Dynamic viscosity (Sutherland), Pa s.
    pub dynamic_viscosity_pa_s: f64,
}

/// An atmosphere model: properties as a function of geometric altitude above the reference
/// sphere. Implementations never fail: outside their range they document what they return.
pub trait Atmosphere: Send + Sync {
    /// Properties at geometric altitude `altitude_m`.
    fn properties(&self, altitude_m: f64) -> Properties;
}

/// Errors of the atmosphere crate.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum AtmosphereError {
    /// The altitude is NaN.
    #[error("altitude is not a number: {altitude_m} m")]
    NanAltitude {
        /// The offending altitude, m.
        altitude_m: f64,
    },
}

/// The standard acceleration of gravity g0 = 9.806 65 m/s^2, exact by definition (3rd CGPM,
/// 1901), and the sea-level gravity g0 of the US Standard Atmosphere 1976. The one definition in
/// srocket: `sizing` and `dynamics::earth` re-export it.
pub const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;

/// Lowest geometric altitude of the standard, m; below it properties are clamped.
pub const MIN_ALTITUDE_M: f64 = lower::Z_MIN_M;
/// Geometric altitude where the lower and upper parts of the standard meet, m.
pub const LOWER_TOP_ALTITUDE_M: f64 = lower::Z_TOP_M;
/// Highest geometric altitude of the standard, m; above it density is extrapolated.
pub const MAX_ALTITUDE_M: f64 = upper::Z12_KM * 1000.0;

/// The upper-atmosphere table, built once per process and shared by every [`Us76`].
static UPPER_TABLE: OnceLock<UpperTable> = OnceLock::new();

/// US Standard Atmosphere 1976 (NOAA/NASA/USAF, 1976).
#[derive(Debug, Clone)]
pub struct Us76 {
    lower: LowerAtmosphere,
    upper: &'static UpperTable,
    /// Properties at 1000 km (temperature, speed of sound and viscosity are held above).
    top: Properties,
    /// Properties at -5 km (returned below it).
    bottom: Properties,
}

impl Us76 {
    /// Builds the model (precomputes the layer bases and, on the first call in a process, the
    /// upper-atmosphere table).
    pub fn new() -> Self {
        let lower = LowerAtmosphere::new();
        let upper = UPPER_TABLE.get_or_init(UpperTable::build);
        let bottom = lower.properties(lower::Z_MIN_M);
        let top = upper_properties(upper, upper::Z12_KM);
        Self {
            lower,
            upper,
            top,
            bottom,
        }
    }

    /// Like [`Atmosphere::properties`], but a NaN altitude is an error.
    pub fn try_properties(&self, altitude_m: f64) -> Result<Properties, AtmosphereError> {
        if altitude_m.is_nan() {
            return Err(AtmosphereError::NanAltitude { altitude_m });
        }
        Ok(self.properties(altitude_m))
    }

    /// Molecular-scale temperature T_M = T M0 / M, K (the temperature of the standard's
    /// speed-of-sound and density formulas below 86 km, and its Table I T column there).
    pub fn molecular_temperature_k(&self, altitude_m: f64) -> f64 {
        if altitude_m <= lower::Z_TOP_M {
            self.lower
                .molecular_temperature_k(altitude_m.max(lower::Z_MIN_M))
        } else {
            let p = self.properties(altitude_m);
            p.temperature_k * lower::M0_KG_KMOL / self.mean_molecular_weight_kg_kmol(altitude_m)
        }
    }

    /// Mean molecular weight M, kg/kmol (the standard's Table II): M0 below 80 km, M0 times the
    /// ratio table from 80 km to 86 km, rho N_A / n above.
    pub fn mean_molecular_weight_kg_kmol(&self, altitude_m: f64) -> f64 {
        if altitude_m <= lower::Z_TOP_M {
            lower::M0_KG_KMOL * lower::molecular_weight_ratio(altitude_m)
        } else {
            let (ln_rho, ln_n) = self.upper.log_rho_n(altitude_m * 1e-3);
            (ln_rho - ln_n).exp() * upper::N_AVOGADRO_KMOL
        }
    }
}

/// Properties from the upper table at `z_km` in [86, 1000].
#[inline]
fn upper_properties(table: &UpperTable, z_km: f64) -> Properties {
    let (ln_rho, ln_n) = table.log_rho_n(z_km);
    let (t_k, _) = upper::temperature_k(z_km);
    let density = ln_rho.exp();
    let pressure = ln_n.exp() * upper::K_BOLTZMANN_J_K * t_k;
    Properties {
        temperature_k: t_k,
        pressure_pa: pressure,
        density_kg_m3: density,
        speed_of_sound_m_s: (lower::GAMMA * pressure / density).sqrt(),
        dynamic_viscosity_pa_s: lower::sutherland_pa_s(t_k),
    }
}

impl Default for Us76 {
    fn default() -> Self {
        Self::new()
    }
}

impl Atmosphere for Us76 {
    #[inline]
    fn properties(&self, altitude_m: f64) -> Properties {
        if altitude_m <= lower::Z_TOP_M {
            if altitude_m < lower::Z_MIN_M {
                return self.bottom;
            }
            return self.lower.properties(altitude_m);
        }
        let z_km = altitude_m * 1e-3;
        if z_km > upper::Z12_KM {
            let (ln_rho, ln_n) = self.upper.log_rho_n(z_km);
            return Properties {
                density_kg_m3: ln_rho.exp(),
                pressure_pa: ln_n.exp() * upper::K_BOLTZMANN_J_K * self.top.temperature_k,
                ..self.top
            };
        }
        upper_properties(self.upper, z_km)
    }
}

#[cfg(test)]
mod tests;
