//! The scaling laws of Pallone, Pontani and Teofilatto (2018), section 2, read as
//! `docs/READING.md` items 1-5 say.
//!
//! A single-stage solid rocket is defined by its total length l and diameter d; the nose, the
//! fins, the masses, the thrust and the burn time follow:
//!
//! - geometry (eq. 1-5): l_ogive = C_ogive l, l_body = l - l_ogive, A_P = l_body d,
//!   A_C = A_P/45 and A_T = A_P/12 per panel, h_C = sqrt(4/3 A_C), h_T = sqrt(2 A_T) (eq. 4 with
//!   its subscripts swapped back), canard leading edge at d_C = l_ogive + 0.4 m, tail leading
//!   edge at d_T = l - h_T;
//! - masses (eq. 6-9): V_body = pi d^2/4 l_body, m_stage = C_m0 V_body = m_p + m_S,
//!   m0 = m_stage + m_U + m_aux, m_S = eps m_stage (eq. 9 with the typo fixed and its m_U read
//!   as the whole ogive m_U + m_aux);
//! - propulsion (eq. 10-12): T = n0 g0 m0, mdot = T/(Isp g0), t_B = m_p/mdot.
//!
//! ```
//! let coefficients = sizing::Coefficients::paper(400.0);
//! let rocket = sizing::size(
//!     &sizing::Design { length_m: 7.29, diameter_m: 0.36, payload_kg: 50.0 },
//!     &coefficients,
//! )
//! .unwrap();
//! assert!((rocket.masses.structure_kg
//!     / (rocket.masses.propellant_kg + rocket.masses.structure_kg) - 0.11).abs() < 1e-12);
//! ```
#![deny(missing_docs)]

use std::f64::consts::PI;

use aero::{Body, Configuration, FinProfile, FinSet, Nose, NoseShape};
use serde::Serialize;

/// Standard gravity g0, m/s^2 (CGPM 1901, exact; READING.md item 10).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.806_65;

/// Errors of the sizing laws. Every variant names the quantity, its value and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SizingError {
    /// An input is out of its physical range.
    #[error("{what} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// Which input.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range.
        allowed: String,
    },
    /// The derived layout does not fit in the rocket's length.
    #[error(
        "the layout does not fit: {what} ({value_m:.3} m) exceeds {limit_what} ({limit_m:.3} m)"
    )]
    DoesNotFit {
        /// What is too long.
        what: &'static str,
        /// Its value, m.
        value_m: f64,
        /// What it is compared with.
        limit_what: &'static str,
        /// That limit, m.
        limit_m: f64,
    },
}

/// The auxiliary mass of the ogive (paper Table 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AuxiliaryMass {
    /// Parachute, kg (Table 2: 10).
    pub parachute_kg: f64,
    /// Heat shield, kg (Table 2: 35).
    pub heat_shield_kg: f64,
    /// Metal case, kg (Table 2: 5).
    pub metal_case_kg: f64,
}

impl AuxiliaryMass {
    /// Total m_aux, kg.
    pub fn total_kg(&self) -> f64 {
        self.parachute_kg + self.heat_shield_kg + self.metal_case_kg
    }
}

/// The planform of one fin set, relative to its root chord h (READING.md item 3: Figure 2 is
/// missing, so these are srocket's choices, all mission options).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Planform {
    /// Tip chord over root chord (canards 0.5, tails 0).
    pub taper_ratio: f64,
    /// Trailing-edge sweep, rad (0: trailing edge perpendicular to the body axis).
    pub te_sweep_rad: f64,
}

/// Every coefficient of the scaling laws. [`Coefficients::paper`] gives the paper's values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coefficients {
    /// C_ogive = l_ogive / l (eq. 1; paper 0.17).
    pub ogive_length_ratio: f64,
    /// C_m0, initial mass of the stage per cylinder volume, kg/m^3 (eq. 6; paper 1092.3, from the
    /// Black Brant VC).
    pub stage_density_kg_m3: f64,
    /// Structural coefficient eps = m_S/(m_p + m_S) (eq. 8; paper 0.11).
    pub structural_coefficient: f64,
    /// n0, liftoff thrust over weight (eq. 10; paper 3).
    pub liftoff_thrust_to_weight: f64,
    /// Specific impulse, s (not stated by the paper; calibrated, READING.md item 5).
    pub specific_impulse_s: f64,
    /// m_aux (Table 2).
    pub auxiliary_mass: AuxiliaryMass,
    /// Canard planform area of one panel over A_P (eq. 3; paper 1/45).
    pub canard_area_ratio: f64,
    /// Tail planform area of one panel over A_P (eq. 3; paper 1/12).
    pub tail_area_ratio: f64,
    /// Fixed distance from the nose base to the canard leading edge, m (eq. 5; paper 0.4).
    pub canard_offset_m: f64,
    /// Number of canard panels (paper 4, cruciform).
    pub canard_count: u32,
    /// Number of tail panels (paper 4, cruciform).
    pub tail_count: u32,
    /// Canard planform.
    pub canard_planform: Planform,
    /// Tail planform.
    pub tail_planform: Planform,
    /// Nose shape (READING.md item 2: tangent parabola).
    pub nose_shape: NoseShape,
    /// Fin section profile (READING.md item 3: double wedge).
    pub fin_profile: FinProfile,
    /// Fin thickness over chord (READING.md item 3: 0.05).
    pub fin_thickness_ratio: f64,
}

impl Coefficients {
    /// The paper's coefficients with the given specific impulse.
    pub fn paper(specific_impulse_s: f64) -> Self {
        Self {
            ogive_length_ratio: 0.17,
            stage_density_kg_m3: 1092.3,
            structural_coefficient: 0.11,
            liftoff_thrust_to_weight: 3.0,
            specific_impulse_s,
            auxiliary_mass: AuxiliaryMass {
                parachute_kg: 10.0,
                heat_shield_kg: 35.0,
                metal_case_kg: 5.0,
            },
            canard_area_ratio: 1.0 / 45.0,
            tail_area_ratio: 1.0 / 12.0,
            canard_offset_m: 0.4,
            canard_count: 4,
            tail_count: 4,
            canard_planform: Planform {
                taper_ratio: 0.5,
                te_sweep_rad: 0.0,
            },
            tail_planform: Planform {
                taper_ratio: 0.0,
                te_sweep_rad: 0.0,
            },
            nose_shape: NoseShape::TANGENT_PARABOLA,
            fin_profile: FinProfile::DoubleWedge,
            fin_thickness_ratio: 0.05,
        }
    }

    /// Checks every coefficient's range.
    pub fn validate(&self) -> Result<(), SizingError> {
        let open01 = |what, v: f64| {
            if v > 0.0 && v < 1.0 {
                Ok(())
            } else {
                Err(out_of_range(what, v, "0 < value < 1"))
            }
        };
        let positive = |what, v: f64| {
            if v > 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(out_of_range(what, v, "a finite value > 0"))
            }
        };
        let non_negative = |what, v: f64| {
            if v >= 0.0 && v.is_finite() {
                Ok(())
            } else {
                Err(out_of_range(what, v, "a finite value >= 0"))
            }
        };
        open01("ogive length ratio C_ogive", self.ogive_length_ratio)?;
        positive("stage density C_m0 (kg/m^3)", self.stage_density_kg_m3)?;
        open01("structural coefficient eps", self.structural_coefficient)?;
        if !(self.liftoff_thrust_to_weight > 1.0 && self.liftoff_thrust_to_weight.is_finite()) {
            return Err(out_of_range(
                "liftoff thrust-to-weight n0",
                self.liftoff_thrust_to_weight,
                "a finite value > 1 (the rocket must lift off)",
            ));
        }
        positive("specific impulse (s)", self.specific_impulse_s)?;
        non_negative("parachute mass (kg)", self.auxiliary_mass.parachute_kg)?;
        non_negative("heat shield mass (kg)", self.auxiliary_mass.heat_shield_kg)?;
        non_negative("metal case mass (kg)", self.auxiliary_mass.metal_case_kg)?;
        non_negative("canard area ratio", self.canard_area_ratio)?;
        non_negative("tail area ratio", self.tail_area_ratio)?;
        non_negative("canard offset (m)", self.canard_offset_m)?;
        for (what, p) in [
            ("canard taper ratio", self.canard_planform),
            ("tail taper ratio", self.tail_planform),
        ] {
            if !(0.0..=1.0).contains(&p.taper_ratio) {
                return Err(out_of_range(what, p.taper_ratio, "0 <= value <= 1"));
            }
            if !(p.te_sweep_rad.abs() < 1.2) {
                return Err(out_of_range(
                    "fin trailing-edge sweep (rad)",
                    p.te_sweep_rad,
                    "|value| < 1.2 rad (about 69 deg)",
                ));
            }
        }
        let max_ratio = aero::geometry::MAX_FIN_THICKNESS_RATIO;
        if !(self.fin_thickness_ratio > 0.0 && self.fin_thickness_ratio <= max_ratio) {
            return Err(out_of_range(
                "fin thickness ratio",
                self.fin_thickness_ratio,
                &format!("0 < value <= {max_ratio}"),
            ));
        }
        Ok(())
    }
}

fn out_of_range(what: &'static str, value: f64, allowed: &str) -> SizingError {
    SizingError::OutOfRange {
        what,
        value,
        allowed: allowed.to_string(),
    }
}

/// A design point: the two free parameters and the payload.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Design {
    /// Total length l, m.
    pub length_m: f64,
    /// Diameter d, m.
    pub diameter_m: f64,
    /// Scientific payload m_U, kg.
    pub payload_kg: f64,
}

impl Design {
    /// Slenderness l/d.
    pub fn slenderness(&self) -> f64 {
        self.length_m / self.diameter_m
    }
}

/// One fin set's sized planform.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SizedFins {
    /// Planform area of one panel, m^2 (A_C or A_T).
    pub panel_area_m2: f64,
    /// Root chord h, m (h_C or h_T, eq. 4).
    pub root_chord_m: f64,
    /// Tip chord, m.
    pub tip_chord_m: f64,
    /// Exposed span of one panel, m (from the area and the chords).
    pub span_m: f64,
    /// Leading-edge sweep, rad.
    pub le_sweep_rad: f64,
    /// Root leading edge from the nose tip, m (d_C or d_T, eq. 5).
    pub le_position_m: f64,
}

/// Geometry (eq. 1-5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Geometry {
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// l_ogive, m (eq. 1).
    pub ogive_length_m: f64,
    /// l_body, m (eq. 2).
    pub body_length_m: f64,
    /// A_P = l_body d, m^2 (eq. 3).
    pub reference_planform_m2: f64,
    /// Canards.
    pub canards: SizedFins,
    /// Tails.
    pub tails: SizedFins,
    /// Reference area pi d^2/4, m^2 (eq. 13).
    pub reference_area_m2: f64,
}

/// Volumes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Volumes {
    /// V_body, the cylinder pi d^2/4 l_body, m^3 (eq. 6, READING.md item 4).
    pub body_m3: f64,
    /// The nose, m^3.
    pub nose_m3: f64,
    /// Total (nose plus cylinder), the quantity the design search minimises, m^3.
    pub total_m3: f64,
}

/// Masses (eq. 6-9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Masses {
    /// m0, liftoff mass, kg (eq. 7).
    pub liftoff_kg: f64,
    /// m_0body = C_m0 V_body, the stage (propellant plus structure), kg (eq. 6).
    pub stage_kg: f64,
    /// m_p, propellant, kg (eq. 9).
    pub propellant_kg: f64,
    /// m_S, structure, kg (eq. 9).
    pub structure_kg: f64,
    /// m_U, payload, kg.
    pub payload_kg: f64,
    /// m_aux, kg (Table 2).
    pub auxiliary_kg: f64,
    /// The ogive that coasts after burnout, m_U + m_aux, kg.
    pub ogive_kg: f64,
    /// u of eq. (9), read with m_U as the whole ogive: m_p = m0 (1 - u).
    pub mass_ratio_u: f64,
}

/// Propulsion (eq. 10-12).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Propulsion {
    /// T = n0 g0 m0, N (eq. 10).
    pub thrust_n: f64,
    /// mdot = T/(Isp g0), kg/s (eq. 11, as a positive flow).
    pub mass_flow_kg_s: f64,
    /// t_B = m_p/mdot, s (eq. 12).
    pub burn_time_s: f64,
    /// Isp, s.
    pub specific_impulse_s: f64,
    /// Total impulse T t_B, N s.
    pub total_impulse_n_s: f64,
    /// Ideal velocity increment Isp g0 ln(m0 / (m0 - m_p)), m/s.
    pub ideal_delta_v_m_s: f64,
}

/// Everything the scaling laws derive from a [`Design`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SizedRocket {
    /// The design point.
    pub design: Design,
    /// Geometry.
    pub geometry: Geometry,
    /// Volumes.
    pub volumes: Volumes,
    /// Masses.
    pub masses: Masses,
    /// Propulsion.
    pub propulsion: Propulsion,
    /// The whole vehicle's aerodynamic configuration (powered phase).
    #[serde(skip)]
    pub vehicle: Configuration,
    /// The ogive's configuration (coast phase): the nose and the payload module up to the
    /// canards' trailing edge, with the canards.
    #[serde(skip)]
    pub ogive: Configuration,
}

fn sized_fins(
    panel_area_m2: f64,
    root_chord_m: f64,
    planform: Planform,
    le_position_m: f64,
) -> SizedFins {
    let tip_chord_m = planform.taper_ratio * root_chord_m;
    let span_m = if root_chord_m + tip_chord_m > 0.0 {
        2.0 * panel_area_m2 / (root_chord_m + tip_chord_m)
    } else {
        0.0
    };
    // Leading edge from the root chord, the tip chord and the trailing-edge sweep.
    let le_sweep_rad = if span_m > 0.0 {
        ((root_chord_m - tip_chord_m + span_m * planform.te_sweep_rad.tan()) / span_m).atan()
    } else {
        0.0
    };
    SizedFins {
        panel_area_m2,
        root_chord_m,
        tip_chord_m,
        span_m,
        le_sweep_rad,
        le_position_m,
    }
}

/// Applies the scaling laws to `design`.
///
/// Rejects, with the value and the allowed range: a non-positive or non-finite length,
/// diameter or payload; invalid coefficients; a layout that does not fit (the canards behind the
/// tails, or the nose plus the canard offset longer than the rocket); a stage without propellant.
/// The slenderness bounds of the design search are not checked here (see
/// [`check_slenderness`]).
pub fn size(design: &Design, coefficients: &Coefficients) -> Result<SizedRocket, SizingError> {
    coefficients.validate()?;
    let Design {
        length_m: l,
        diameter_m: d,
        payload_kg,
    } = *design;
    if !(l > 0.0 && l.is_finite()) {
        return Err(out_of_range("length l (m)", l, "a finite value > 0"));
    }
    if !(d > 0.0 && d.is_finite()) {
        return Err(out_of_range("diameter d (m)", d, "a finite value > 0"));
    }
    if !(payload_kg >= 0.0 && payload_kg.is_finite()) {
        return Err(out_of_range(
            "payload m_U (kg)",
            payload_kg,
            "a finite value >= 0",
        ));
    }
    let c = coefficients;

    // Geometry, eq. (1)-(5).
    let ogive_length_m = c.ogive_length_ratio * l; // eq. (1)
    let body_length_m = l - ogive_length_m; // eq. (2)
    let reference_planform_m2 = body_length_m * d; // eq. (3)
    let canard_area = c.canard_area_ratio * reference_planform_m2;
    let tail_area = c.tail_area_ratio * reference_planform_m2;
    // eq. (4), subscripts swapped back (READING.md item 3); generalised to any taper ratio so
    // that the span equals the root chord: A = (1 + taper)/2 h^2.
    let h_c = (2.0 * canard_area / (1.0 + c.canard_planform.taper_ratio)).sqrt();
    let h_t = (2.0 * tail_area / (1.0 + c.tail_planform.taper_ratio)).sqrt();
    let d_c = ogive_length_m + c.canard_offset_m; // eq. (5)
    let d_t = l - h_t; // eq. (5)
    let canards = sized_fins(canard_area, h_c, c.canard_planform, d_c);
    let tails = sized_fins(tail_area, h_t, c.tail_planform, d_t);
    if d_c + h_c > d_t {
        return Err(SizingError::DoesNotFit {
            what: "canard trailing edge l_ogive + 0.4 m + h_C",
            value_m: d_c + h_c,
            limit_what: "tail leading edge l - h_T",
            limit_m: d_t,
        });
    }

    // Masses, eq. (6)-(9).
    let body_m3 = PI * d * d / 4.0 * body_length_m;
    let stage_kg = c.stage_density_kg_m3 * body_m3; // eq. (6)
    let auxiliary_kg = c.auxiliary_mass.total_kg();
    let ogive_kg = payload_kg + auxiliary_kg;
    let liftoff_kg = stage_kg + ogive_kg; // eq. (7)
    let structure_kg = c.structural_coefficient * stage_kg; // eq. (8)
    let propellant_kg = stage_kg - structure_kg;
    // eq. (9) with m_U read as the ogive: u = (m_og + eps m0 - eps m_og)/m0, m_p = m0 (1 - u).
    let mass_ratio_u = (ogive_kg + c.structural_coefficient * (liftoff_kg - ogive_kg)) / liftoff_kg;
    if propellant_kg <= 0.0 {
        return Err(out_of_range(
            "propellant mass m_p (kg)",
            propellant_kg,
            "> 0",
        ));
    }

    // Propulsion, eq. (10)-(12).
    let g0 = STANDARD_GRAVITY_M_S2;
    let thrust_n = c.liftoff_thrust_to_weight * g0 * liftoff_kg; // eq. (10)
    let mass_flow_kg_s = thrust_n / (c.specific_impulse_s * g0); // eq. (11)
    let burn_time_s = propellant_kg / mass_flow_kg_s; // eq. (12)

    let nose = Nose {
        shape: c.nose_shape,
        length_m: ogive_length_m,
        base_diameter_m: d,
    };
    let nose_m3 = nose.volume_m3();
    let fin_set = |count, f: &SizedFins| FinSet {
        count,
        root_chord_m: f.root_chord_m,
        tip_chord_m: f.tip_chord_m,
        span_m: f.span_m,
        le_sweep_rad: f.le_sweep_rad,
        le_position_m: f.le_position_m,
        thickness: aero::FinThickness::Ratio(c.fin_thickness_ratio),
        profile: c.fin_profile,
    };
    let canard_set = fin_set(c.canard_count, &canards);
    let mut fin_sets = Vec::new();
    if c.canard_count > 0 && canard_area > 0.0 {
        fin_sets.push(canard_set);
    }
    if c.tail_count > 0 && tail_area > 0.0 {
        fin_sets.push(fin_set(c.tail_count, &tails));
    }
    let vehicle = Configuration {
        nose,
        body: Body {
            diameter_m: d,
            length_m: body_length_m,
        },
        boattail: None,
        fin_sets,
    };
    let ogive = Configuration {
        nose,
        body: Body {
            diameter_m: d,
            length_m: c.canard_offset_m + h_c,
        },
        boattail: None,
        fin_sets: if c.canard_count > 0 && canard_area > 0.0 {
            vec![canard_set]
        } else {
            Vec::new()
        },
    };

    Ok(SizedRocket {
        design: *design,
        geometry: Geometry {
            length_m: l,
            diameter_m: d,
            ogive_length_m,
            body_length_m,
            reference_planform_m2,
            canards,
            tails,
            reference_area_m2: PI * d * d / 4.0,
        },
        volumes: Volumes {
            body_m3,
            nose_m3,
            total_m3: body_m3 + nose_m3,
        },
        masses: Masses {
            liftoff_kg,
            stage_kg,
            propellant_kg,
            structure_kg,
            payload_kg,
            auxiliary_kg,
            ogive_kg,
            mass_ratio_u,
        },
        propulsion: Propulsion {
            thrust_n,
            mass_flow_kg_s,
            burn_time_s,
            specific_impulse_s: c.specific_impulse_s,
            total_impulse_n_s: thrust_n * burn_time_s,
            ideal_delta_v_m_s: c.specific_impulse_s
                * g0
                * (liftoff_kg / (liftoff_kg - propellant_kg)).ln(),
        },
        vehicle,
        ogive,
    })
}

/// Checks the slenderness constraint of eq. (30), `min <= l/d <= max`.
pub fn check_slenderness(design: &Design, min: f64, max: f64) -> Result<(), SizingError> {
    let s = design.slenderness();
    if s >= min && s <= max {
        Ok(())
    } else {
        Err(SizingError::OutOfRange {
            what: "slenderness l/d",
            value: s,
            allowed: format!("{min} <= l/d <= {max} (eq. 30)"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(actual: f64, expected: f64, rel: f64, what: &str) {
        assert!(
            ((actual - expected) / expected).abs() <= rel,
            "{what}: expected {expected}, got {actual}, relative tolerance {rel}"
        );
    }

    /// Hand-computed (a calculator, from eq. 1-12 as READING.md reads them) for l = 7.29 m, d = 0.36 m, m_U = 50 kg,
    /// Isp = 250 s with the paper's coefficients.
    #[test]
    fn pins_the_formulas_at_7_29_by_0_36() {
        let r = size(
            &Design {
                length_m: 7.29,
                diameter_m: 0.36,
                payload_kg: 50.0,
            },
            &Coefficients::paper(250.0),
        )
        .unwrap();
        let g = &r.geometry;
        close(g.ogive_length_m, 1.2393, 1e-12, "l_ogive = 0.17 l");
        close(g.body_length_m, 6.0507, 1e-12, "l_body");
        close(g.reference_planform_m2, 2.178252, 1e-12, "A_P");
        close(g.canards.panel_area_m2, 0.04840560, 1e-6, "A_C = A_P/45");
        close(g.tails.panel_area_m2, 0.181521, 1e-12, "A_T = A_P/12");
        close(
            g.canards.root_chord_m,
            0.2540488,
            1e-6,
            "h_C = sqrt(4/3 A_C)",
        );
        close(g.tails.root_chord_m, 0.6025297, 1e-6, "h_T = sqrt(2 A_T)");
        close(
            g.canards.le_position_m,
            1.6393,
            1e-12,
            "d_C = l_ogive + 0.4",
        );
        close(g.tails.le_position_m, 6.6874703, 1e-6, "d_T = l - h_T");
        close(
            g.canards.span_m,
            g.canards.root_chord_m,
            1e-12,
            "canard span = h_C",
        );
        close(
            r.volumes.body_m3,
            0.6158862,
            1e-6,
            "V_body = pi d^2/4 l_body",
        );
        let m = &r.masses;
        close(m.stage_kg, 672.7325, 1e-6, "m_0body = C_m0 V_body");
        close(m.liftoff_kg, 772.7325, 1e-6, "m0");
        close(m.propellant_kg, 598.7320, 1e-6, "m_p");
        close(m.structure_kg, 74.00058, 1e-6, "m_S");
        let p = &r.propulsion;
        close(p.thrust_n, 22733.75, 1e-6, "T = 3 g0 m0");
        close(p.burn_time_s, 64.56869, 1e-6, "t_B = m_p Isp g0 / T");
    }

    /// Hand-computed for l = 12 m, d = 0.8 m, m_U = 200 kg, Isp = 300 s.
    #[test]
    fn pins_the_formulas_at_12_by_0_8() {
        let r = size(
            &Design {
                length_m: 12.0,
                diameter_m: 0.8,
                payload_kg: 200.0,
            },
            &Coefficients::paper(300.0),
        )
        .unwrap();
        close(r.geometry.body_length_m, 9.96, 1e-12, "l_body");
        close(r.geometry.tails.root_chord_m, 1.152389, 1e-6, "h_T");
        close(r.geometry.canards.root_chord_m, 0.4858898, 1e-6, "h_C");
        close(r.volumes.body_m3, 5.006442, 1e-6, "V_body");
        close(r.masses.liftoff_kg, 5718.537, 1e-6, "m0");
        close(r.masses.propellant_kg, 4866.998, 1e-6, "m_p");
        close(r.propulsion.thrust_n, 168239.1, 1e-6, "T");
        close(r.propulsion.burn_time_s, 85.10914, 1e-6, "t_B");
    }

    #[test]
    fn identities_hold_over_the_paper_grid() {
        for isp in [220.0, 400.0] {
            let c = Coefficients::paper(isp);
            for li in 3..=15 {
                for di in 0..=26 {
                    let design = Design {
                        length_m: li as f64,
                        diameter_m: 0.2 + 0.05 * di as f64,
                        payload_kg: 100.0,
                    };
                    let Ok(r) = size(&design, &c) else { continue };
                    let m = &r.masses;
                    let p = &r.propulsion;
                    let sum = m.propellant_kg + m.structure_kg + m.payload_kg + m.auxiliary_kg;
                    close(sum, m.liftoff_kg, 1e-13, "m0 = m_p + m_S + m_U + m_aux");
                    close(
                        m.structure_kg / (m.propellant_kg + m.structure_kg),
                        0.11,
                        1e-13,
                        "eps = m_S/(m_p + m_S)",
                    );
                    close(
                        p.thrust_n * p.burn_time_s,
                        isp * STANDARD_GRAVITY_M_S2 * m.propellant_kg,
                        1e-13,
                        "T t_B = Isp g0 m_p",
                    );
                    close(
                        m.liftoff_kg * (1.0 - m.mass_ratio_u),
                        m.propellant_kg,
                        1e-12,
                        "eq. (9)",
                    );
                    // The tangent parabola holds 8/15 of its enveloping cylinder. The volume
                    // comes from aero's 256-node nose quadrature (about 6e-6 relative on this
                    // shape; aero pins its closed forms to 1e-4).
                    let cyl = PI * design.diameter_m.powi(2) / 4.0 * r.geometry.ogive_length_m;
                    close(r.volumes.nose_m3, 8.0 / 15.0 * cyl, 1e-5, "nose volume");
                }
            }
        }
    }

    #[test]
    fn rejects_impossible_inputs() {
        let c = Coefficients::paper(250.0);
        let err = size(
            &Design {
                length_m: 7.0,
                diameter_m: 0.0,
                payload_kg: 50.0,
            },
            &c,
        )
        .unwrap_err();
        assert!(err.to_string().contains("diameter d (m) = 0"), "{err}");
        let err = size(
            &Design {
                length_m: 7.0,
                diameter_m: -0.3,
                payload_kg: 50.0,
            },
            &c,
        )
        .unwrap_err();
        assert!(matches!(err, SizingError::OutOfRange { value, .. } if value == -0.3));
        let err = size(
            &Design {
                length_m: 7.0,
                diameter_m: 0.3,
                payload_kg: 50.0,
            },
            &Coefficients {
                ogive_length_ratio: 1.2,
                ..c
            },
        )
        .unwrap_err();
        assert!(err.to_string().contains("C_ogive = 1.2"), "{err}");
        // A 0.6 m rocket: nose + 0.4 m + canards run into the tails.
        let err = size(
            &Design {
                length_m: 0.6,
                diameter_m: 0.2,
                payload_kg: 50.0,
            },
            &c,
        )
        .unwrap_err();
        assert!(matches!(err, SizingError::DoesNotFit { .. }), "{err}");
        let slender = Design {
            length_m: 15.0,
            diameter_m: 0.5,
            payload_kg: 50.0,
        };
        let err = check_slenderness(&slender, 5.0, 20.0).unwrap_err();
        assert!(err.to_string().contains("l/d = 30"), "{err}");
        assert!(check_slenderness(&slender, 5.0, 30.0).is_ok());
    }
}
