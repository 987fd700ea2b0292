//! Force coefficients in body and wind axes and the conversion between them.

/// Body-axis force coefficients (standard aeronautical signs): the force is
/// `q S (-C_A x_B + C_Y y_B - C_N z_B)`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyCoefficients {
    /// Axial-force coefficient (positive rearwards).
    pub ca: f64,
    /// Side-force coefficient (positive along +y_B).
    pub cy: f64,
    /// Normal-force coefficient (positive along -z_B).
    pub cn: f64,
}

/// Wind-axis coefficients of the paper (eq. 17-19): drag along -v_W, lift along n_W, side force
/// along h_W.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WindCoefficients {
    /// Drag coefficient C_D.
    pub cd: f64,
    /// Lift coefficient C_L.
    pub cl: f64,
    /// Side-force coefficient C_Q.
    pub cq: f64,
}

impl BodyCoefficients {
    /// Projects body-axis coefficients on the wind axes at angle of attack `alpha_rad` and
    /// sideslip `beta_rad`. With the relative wind `(ca cb, sb, sa cb)` in body axes,
    /// n_W = (sa, 0, -ca) and h_W = (ca sb, -cb, sa sb) (both in body axes).
    pub fn to_wind(self, alpha_rad: f64, beta_rad: f64) -> WindCoefficients {
        self.to_wind_trig(alpha_rad.sin_cos(), beta_rad.sin_cos())
    }

    /// [`Self::to_wind`] from `(sin, cos)` of alpha and of beta (a table builder computes them
    /// once per angle pair).
    pub(crate) fn to_wind_trig(
        self,
        (sa, ca): (f64, f64),
        (sb, cb): (f64, f64),
    ) -> WindCoefficients {
        // force / (q S) in body axes
        let f = [-self.ca, self.cy, -self.cn];
        let v = [ca * cb, sb, sa * cb];
        let n = [sa, 0.0, -ca];
        let h = [ca * sb, -cb, sa * sb];
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        WindCoefficients {
            cd: -dot(f, v),
            cl: dot(f, n),
            cq: dot(f, h),
        }
    }
}

impl WindCoefficients {
    /// The inverse of [`BodyCoefficients::to_wind`].
    pub fn to_body(self, alpha_rad: f64, beta_rad: f64) -> BodyCoefficients {
        let (sa, ca) = alpha_rad.sin_cos();
        let (sb, cb) = beta_rad.sin_cos();
        let v = [ca * cb, sb, sa * cb];
        let n = [sa, 0.0, -ca];
        let h = [ca * sb, -cb, sa * sb];
        // f = -cd v + cl n + cq h (body axes)
        let f: [f64; 3] =
            std::array::from_fn(|i| -self.cd * v[i] + self.cl * n[i] + self.cq * h[i]);
        BodyCoefficients {
            ca: -f[0],
            cy: f[1],
            cn: -f[2],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn body_wind_round_trip() {
        let b = BodyCoefficients {
            ca: 0.4,
            cy: -0.1,
            cn: 0.3,
        };
        for &(a, s) in &[(0.0, 0.0), (0.05, 0.02), (-0.08, 0.07), (0.3, -0.2)] {
            let w = b.to_wind(a, s);
            let back = w.to_body(a, s);
            assert!((back.ca - b.ca).abs() < 1e-14);
            assert!((back.cy - b.cy).abs() < 1e-14);
            assert!((back.cn - b.cn).abs() < 1e-14);
        }
    }

    #[test]
    fn pitch_plane_is_the_textbook_projection() {
        // C_D = C_A cos a + C_N sin a, C_L = C_N cos a - C_A sin a at zero sideslip.
        let b = BodyCoefficients {
            ca: 0.4,
            cy: 0.0,
            cn: 0.3,
        };
        let a: f64 = 0.1;
        let w = b.to_wind(a, 0.0);
        assert!((w.cd - (0.4 * a.cos() + 0.3 * a.sin())).abs() < 1e-15);
        assert!((w.cl - (0.3 * a.cos() - 0.4 * a.sin())).abs() < 1e-15);
        assert!(w.cq.abs() < 1e-15);
    }
}
