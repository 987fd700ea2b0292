//! Analytic stand-ins for the production models: an exponential atmosphere (for US76) and a
//! simple aerodynamic model (for the predicted tables), cheap and smooth.

use dynamics::AeroModel;
use dynamics::atmosphere::{Atmosphere, Properties};

/// Isothermal exponential atmosphere: rho = 1.225 exp(-h / 7200 m) kg/m^3 (h clamped at
/// -5 km), T = 250 K, p = rho R T with R = 287.053 J/(kg K), a = 317 m/s, mu = 1.6e-5 Pa s.
/// A test stand-in for the US Standard Atmosphere 1976 that the paper's flights use
/// (`docs/READING.md` item 10): 1.225 kg/m^3 and 287.053 J/(kg K) are US76's sea-level density
/// and gas constant; the scale height, temperature, speed of sound and viscosity are the tests'
/// round values, not a fit.
#[derive(Debug, Clone, Copy)]
pub struct ExponentialAtmosphere;

impl Atmosphere for ExponentialAtmosphere {
    fn properties(&self, altitude_m: f64) -> Properties {
        let rho = 1.225 * (-altitude_m.max(-5000.0) / 7200.0).exp();
        Properties {
            temperature_k: 250.0,
            pressure_pa: rho * 287.053 * 250.0,
            density_kg_m3: rho,
            speed_of_sound_m_s: 317.0,
            dynamic_viscosity_pa_s: 1.6e-5,
        }
    }
}

/// C_D = cd0 + 2 alpha_tot^2, C_L = 3 alpha, C_Q = -3 beta (angles in rad, alpha_tot^2 taken
/// as alpha^2 + beta^2), on the body's cross-section pi d^2 / 4 (eq. 13 of
/// `docs/pallone-pontani-teofilatto-2018.txt`, `docs/READING.md` item 6); independent of Mach
/// and Reynolds, never clamped. `cd0` and the slopes 2 and 3 per rad are the tests' round
/// values, not the paper's (its coefficients come from Missile DATCOM, section 3).
#[derive(Debug, Clone, Copy)]
pub struct SimpleAero {
    /// Reference diameter, m (the reference area is pi d^2 / 4, eq. 13).
    pub diameter_m: f64,
    /// Reference length, m.
    pub length_m: f64,
    /// Drag coefficient at zero incidence.
    pub cd0: f64,
}

impl AeroModel for SimpleAero {
    fn reference_area_m2(&self) -> f64 {
        std::f64::consts::PI * self.diameter_m * self.diameter_m / 4.0
    }
    fn reference_length_m(&self) -> f64 {
        self.length_m
    }
    fn coefficients(&self, _: f64, _: f64, a: f64, b: f64) -> aero::Lookup {
        aero::Lookup {
            coefficients: aero::WindCoefficients {
                cd: self.cd0 + 2.0 * (a * a + b * b),
                cl: 3.0 * a,
                cq: -3.0 * b,
            },
            clamped: false,
        }
    }
}
