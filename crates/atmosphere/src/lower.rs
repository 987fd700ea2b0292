//! The lower atmosphere, -5 km to 86 km geometric altitude.
//!
//! Source: U.S. Standard Atmosphere, 1976, NOAA-S/T 76-1562 (NOAA, NASA, USAF, Washington
//! D.C., 1976), section 1.2: geopotential altitude (eq. 18), the seven layers of linear
//! molecular-scale temperature in geopotential altitude (Table 4, eq. 23), the hydrostatic
//! pressure formulas (eqs. 33a, 33b), the density from the ideal gas law (eq. 42), the molecular
//! weight ratio M/M0 from 80 km to 86 km (Table 8, used for the kinetic temperature, eq. 22), the
//! speed of sound (eq. 50) and Sutherland's viscosity (eq. 51).

use crate::Properties;

/// Standard gravity at sea level, m/s^2 (the standard's g0).
pub(crate) use crate::STANDARD_GRAVITY_M_S2 as G0_M_S2;
/// Effective Earth radius for geopotential altitude, m (the standard's r0 = 6356.766 km).
pub(crate) const R0_M: f64 = 6_356_766.0;
/// Sea-level mean molecular weight of air, kg/kmol (the standard's M0).
pub(crate) const M0_KG_KMOL: f64 = 28.9644;
/// Universal gas constant, J/(kmol K) (the standard's R* = 8.31432e3).
pub(crate) const R_STAR_J_KMOL_K: f64 = 8_314.32;
/// Ratio of specific heats of air (the standard's gamma).
pub(crate) const GAMMA: f64 = 1.4;
/// Sutherland's constant beta, kg/(s m K^(1/2)).
pub(crate) const SUTHERLAND_BETA: f64 = 1.458e-6;
/// Sutherland's constant S, K.
pub(crate) const SUTHERLAND_S_K: f64 = 110.4;
/// Sea-level pressure, Pa.
const P0_PA: f64 = 101_325.0;
/// Sea-level temperature, K.
const T0_K: f64 = 288.15;

/// Lowest geometric altitude the standard defines, m; below it the model clamps.
pub(crate) const Z_MIN_M: f64 = -5_000.0;
/// Top of the lower atmosphere, geometric, m.
pub(crate) const Z_TOP_M: f64 = 86_000.0;

/// Geopotential altitude at the base of each layer, m' (Table 4).
const H_BASE_M: [f64; 7] = [
    0.0, 11_000.0, 20_000.0, 32_000.0, 47_000.0, 51_000.0, 71_000.0,
];
/// Molecular-scale temperature gradient in each layer, K/m' (Table 4).
const LAPSE_K_M: [f64; 7] = [-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002];

/// M/M0 from 80 km to 86 km geometric altitude at 0.5 km steps (Table 8), interpolated linearly.
const M_RATIO_80_86: [f64; 13] = [
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870, 0.999829, 0.999786,
    0.999741, 0.999694, 0.999641, 0.999579,
];
/// Altitude where the M/M0 table starts, m.
const Z_M_RATIO_START_M: f64 = 80_000.0;
/// Step of the M/M0 table, m.
const Z_M_RATIO_STEP_M: f64 = 500.0;

/// g0 M0 / R*, K/m': the hydrostatic constant of eqs. 33a and 33b.
const HYDROSTATIC_K_M: f64 = G0_M_S2 * M0_KG_KMOL / R_STAR_J_KMOL_K;

/// One layer of Table 4 with its base values precomputed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Layer {
    /// Geopotential altitude of the base, m'.
    h_base_m: f64,
    /// Molecular-scale temperature at the base, K.
    t_m_base_k: f64,
    /// Gradient of molecular-scale temperature, K/m'.
    lapse_k_m: f64,
    /// Pressure at the base, Pa.
    p_base_pa: f64,
    /// For a non-zero lapse rate, g0 M0 / (R* L) (exponent of eq. 33a); for a zero lapse rate,
    /// g0 M0 / (R* T_b) in 1/m' (coefficient of eq. 33b).
    exponent: f64,
}

/// The seven layers with base temperatures and pressures chained up from sea level.
#[derive(Debug, Clone)]
pub(crate) struct LowerAtmosphere {
    layers: [Layer; 7],
}

/// Geopotential altitude from geometric altitude, both in m (eq. 18).
#[inline]
pub(crate) fn geopotential_m(z_m: f64) -> f64 {
    R0_M * z_m / (R0_M + z_m)
}

/// Sutherland's law for the dynamic viscosity, Pa s (eq. 51).
#[inline]
pub(crate) fn sutherland_pa_s(t_k: f64) -> f64 {
    SUTHERLAND_BETA * t_k * t_k.sqrt() / (t_k + SUTHERLAND_S_K)
}

/// M/M0 at geometric altitude `z_m` (1 below 80 km; Table 8 from 80 km to 86 km).
#[inline]
pub(crate) fn molecular_weight_ratio(z_m: f64) -> f64 {
    if z_m <= Z_M_RATIO_START_M {
        return 1.0;
    }
    let x = ((z_m - Z_M_RATIO_START_M) / Z_M_RATIO_STEP_M).min(12.0);
    let i = (x as usize).min(11);
    let frac = x - i as f64;
    M_RATIO_80_86[i] + (M_RATIO_80_86[i + 1] - M_RATIO_80_86[i]) * frac
}

impl LowerAtmosphere {
    /// Chains the base temperature and pressure of each layer up from sea level (eqs. 23, 33a,
    /// 33b), as the standard does to obtain its Table 4 values.
    pub(crate) fn new() -> Self {
        let mut layers = [Layer {
            h_base_m: 0.0,
            t_m_base_k: T0_K,
            lapse_k_m: 0.0,
            p_base_pa: P0_PA,
            exponent: 0.0,
        }; 7];
        let mut t_b = T0_K;
        let mut p_b = P0_PA;
        for b in 0..7 {
            let lapse = LAPSE_K_M[b];
            let exponent = if lapse == 0.0 {
                HYDROSTATIC_K_M / t_b
            } else {
                HYDROSTATIC_K_M / lapse
            };
            layers[b] = Layer {
                h_base_m: H_BASE_M[b],
                t_m_base_k: t_b,
                lapse_k_m: lapse,
                p_base_pa: p_b,
                exponent,
            };
            if b + 1 < 7 {
                let dh = H_BASE_M[b + 1] - H_BASE_M[b];
                let (t_next, p_next) = layers[b].at(dh);
                t_b = t_next;
                p_b = p_next;
            }
        }
        Self { layers }
    }

    /// Base molecular-scale temperature (K) and pressure (Pa) of layer `b` (0..7).
    #[cfg(test)]
    pub(crate) fn base(&self, b: usize) -> (f64, f64, f64) {
        let l = &self.layers[b];
        (l.h_base_m, l.t_m_base_k, l.p_base_pa)
    }

    /// Properties at geometric altitude `z_m`, which the caller keeps in [-5 km, 86 km].
    #[inline]
    pub(crate) fn properties(&self, z_m: f64) -> Properties {
        let h_m = geopotential_m(z_m);
        // Layer index: the number of layer bases (above the first) at or below h.
        let b = self.layers[1..]
            .iter()
            .filter(|l| h_m >= l.h_base_m)
            .count();
        let layer = &self.layers[b];
        let (t_m_k, p_pa) = layer.at(h_m - layer.h_base_m);
        let t_k = t_m_k * molecular_weight_ratio(z_m); // eq. 22
        Properties {
            temperature_k: t_k,
            pressure_pa: p_pa,
            density_kg_m3: p_pa * M0_KG_KMOL / (R_STAR_J_KMOL_K * t_m_k), // eq. 42
            speed_of_sound_m_s: (GAMMA * R_STAR_J_KMOL_K * t_m_k / M0_KG_KMOL).sqrt(), // eq. 50
            dynamic_viscosity_pa_s: sutherland_pa_s(t_k),                 // eq. 51
        }
    }

    /// Molecular-scale temperature T_M (K) at geometric altitude `z_m` in [-5 km, 86 km].
    #[inline]
    pub(crate) fn molecular_temperature_k(&self, z_m: f64) -> f64 {
        let h_m = geopotential_m(z_m);
        let b = self.layers[1..]
            .iter()
            .filter(|l| h_m >= l.h_base_m)
            .count();
        let layer = &self.layers[b];
        layer.t_m_base_k + layer.lapse_k_m * (h_m - layer.h_base_m)
    }
}

impl Layer {
    /// Molecular-scale temperature (K) and pressure (Pa) at `dh_m` m' above the layer base
    /// (eq. 23 and eq. 33a for a non-zero gradient, eq. 33b for a zero gradient).
    #[inline]
    fn at(&self, dh_m: f64) -> (f64, f64) {
        let t_m_k = self.t_m_base_k + self.lapse_k_m * dh_m;
        let p_pa = if self.lapse_k_m == 0.0 {
            self.p_base_pa * (-self.exponent * dh_m).exp()
        } else {
            self.p_base_pa * (self.t_m_base_k / t_m_k).powf(self.exponent)
        };
        (t_m_k, p_pa)
    }
}
