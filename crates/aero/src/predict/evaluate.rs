//! Evaluating a [`Predictor`]: the Mach-dependent terms, the normal force at combined alpha
//! and beta, body- and wind-axis coefficients at a point and on a grid.

use super::{FlightCondition, MachTerms, Predictor, flow, lift};
use crate::{BodyCoefficients, WindCoefficients};

impl Predictor {
    /// The Mach-dependent part of the prediction at `mach`.
    pub fn mach_terms(&self, mach: f64) -> MachTerms {
        if !(mach.is_finite() && mach > 0.0) {
            return MachTerms {
                mach,
                pressure_axial: f64::NAN,
                base_axial: f64::NAN,
                fin_normal_slope: f64::NAN,
                body_normal_slope: f64::NAN,
            };
        }
        let (nose, base, boattail, fins, protuberance) = self.pressure_parts(mach);
        let fin_normal_slope = self
            .fins
            .iter()
            .map(|f| {
                f.lift_factor * lift::fin_lift_slope(mach, f.aspect, f.mid_sweep_rad, f.face_slope)
            })
            .sum();
        MachTerms {
            mach,
            pressure_axial: nose + base + boattail + fins + protuberance,
            base_axial: base,
            fin_normal_slope,
            body_normal_slope: self.body_normal_slope(mach),
        }
    }

    /// C_N,t / sin(alpha_t) of the whole configuration at total angle `alpha_t_rad`.
    fn normal_over_sin(&self, terms: &MachTerms, alpha_t_rad: f64) -> f64 {
        let (sa, ca) = alpha_t_rad.sin_cos();
        let crossflow_mach = terms.mach * sa;
        let eta = flow::crossflow_efficiency(self.fineness, crossflow_mach);
        let cdc = flow::crossflow_drag(crossflow_mach);
        // Jorgensen (NASA TR R-474) eq. for C_N divided by sin(alpha_t):
        // (S_b/S) 2 cos a cos(a/2) + eta C_dc (A_p/S) sin a, with the potential slope
        // 2 S_b/S replaced by the linear supersonic theory's above M 1 (`body_normal_slope`)
        let body = terms.body_normal_slope * ca * (0.5 * alpha_t_rad).cos()
            + eta * cdc * self.planform_ratio * sa;
        body + terms.fin_normal_slope
    }

    /// Normal-force slope dC_N/d(alpha) at zero incidence, per rad.
    pub fn normal_force_slope(&self, mach: f64) -> f64 {
        self.normal_over_sin(&self.mach_terms(mach), 0.0)
    }

    /// Body-axis coefficients from cached Mach terms and friction (see [`Self::mach_terms`] and
    /// [`Self::friction_axial`]) at angle of attack `alpha_rad` and sideslip `beta_rad`.
    pub fn body_coefficients_with(
        &self,
        terms: &MachTerms,
        friction_axial: f64,
        alpha_rad: f64,
        beta_rad: f64,
    ) -> BodyCoefficients {
        let inc = Incidence::new(alpha_rad, beta_rad);
        inc.body(
            terms,
            friction_axial,
            self.normal_over_sin(terms, inc.alpha_t_rad),
        )
    }
    /// Body-axis coefficients at `condition`.
    pub fn body_coefficients(&self, condition: FlightCondition) -> BodyCoefficients {
        let terms = self.mach_terms(condition.mach);
        let friction = self.friction_axial(condition.mach, condition.reynolds);
        self.body_coefficients_with(&terms, friction, condition.alpha_rad, condition.beta_rad)
    }

    /// Wind-axis coefficients C_D, C_L, C_Q at `condition` (reference area pi d^2/4).
    pub fn coefficients(&self, condition: FlightCondition) -> WindCoefficients {
        self.body_coefficients(condition)
            .to_wind(condition.alpha_rad, condition.beta_rad)
    }

    /// Wind-axis coefficients on the full grid `mach` x `reynolds` x `alpha_rad` x `beta_rad`,
    /// in row-major order (Mach slowest, beta fastest): index
    /// `((i_m * n_re + i_re) * n_alpha + i_alpha) * n_beta + i_beta`. The same numbers as
    /// [`Self::coefficients`] point by point, with each part computed once where it is
    /// constant: the trigonometry once per (alpha, beta), the Mach terms once per Mach number,
    /// the normal force once per (Mach, alpha, beta) (it does not depend on the Reynolds
    /// number), the friction once per (Mach, Reynolds).
    pub fn coefficients_grid(
        &self,
        mach: &[f64],
        reynolds: &[f64],
        alpha_rad: &[f64],
        beta_rad: &[f64],
    ) -> Vec<WindCoefficients> {
        let angles: Vec<Incidence> = alpha_rad
            .iter()
            .flat_map(|&a| beta_rad.iter().map(move |&b| Incidence::new(a, b)))
            .collect();
        let mut normal = vec![0.0; angles.len()];
        let mut out = Vec::with_capacity(mach.len() * reynolds.len() * angles.len());
        for &m in mach {
            let terms = self.mach_terms(m);
            for (g, inc) in normal.iter_mut().zip(&angles) {
                *g = self.normal_over_sin(&terms, inc.alpha_t_rad);
            }
            for &re in reynolds {
                let friction = self.friction_axial(m, re);
                for (&g, inc) in normal.iter().zip(&angles) {
                    out.push(
                        inc.body(&terms, friction, g)
                            .to_wind_trig(inc.alpha, inc.beta),
                    );
                }
            }
        }
        out
    }
}

/// The trigonometry of one (alpha, beta) pair.
struct Incidence {
    /// (sin, cos) of alpha.
    alpha: (f64, f64),
    /// (sin, cos) of beta.
    beta: (f64, f64),
    /// The total angle of attack: cos(alpha_t) = cos a cos b (eq. 32).
    alpha_t_rad: f64,
}

impl Incidence {
    fn new(alpha_rad: f64, beta_rad: f64) -> Self {
        let (sa, ca) = alpha_rad.sin_cos();
        let (sb, cb) = beta_rad.sin_cos();
        Incidence {
            alpha: (sa, ca),
            beta: (sb, cb),
            alpha_t_rad: (ca * cb).clamp(-1.0, 1.0).acos(),
        }
    }

    /// Body-axis coefficients with the configuration's C_N,t / sin(alpha_t) `normal_over_sin`
    /// at this incidence: the normal force along the crossflow components of the relative wind
    /// (sin b, sin a cos b), whose magnitude is sin alpha_t.
    fn body(
        &self,
        terms: &MachTerms,
        friction_axial: f64,
        normal_over_sin: f64,
    ) -> BodyCoefficients {
        let ((sa, _), (sb, cb)) = (self.alpha, self.beta);
        BodyCoefficients {
            ca: terms.pressure_axial + friction_axial,
            cy: -normal_over_sin * sb,
            cn: normal_over_sin * sa * cb,
        }
    }
}
