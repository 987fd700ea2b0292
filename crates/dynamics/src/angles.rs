//! Angles derived from the attitude and the relative velocity (the paper leaves them out "for
//! brevity"): alpha, beta, sigma, alpha_tot (eq. 32), the thrust angles alpha_T, beta_T (eq. 20)
//! and the attitude angles (phi, theta, psi) of BA = R1(phi) R2(theta) R3(psi) LI.
//!
//! # Derivations (READING.md item 13)
//!
//! **Aerodynamic angles.** The chain RV -> WA -> ABA -> BA is
//! `BA = R_A R3(-alpha) R1(beta) R2(sigma) RV`. The relative wind is along `v_R` (RV axis 2),
//! which `R2(sigma)` leaves alone, `R1(beta)` turns into `(0, cos b, -sin b)` and `R3(-alpha)`
//! into `(-sin a cos b, cos a cos b, -sin b)` in ABA; `R_A` (x_B = j_B, y_B = -k_B, z_B = -i_B)
//! gives, in body axes,
//!
//! ```text
//! v_B / |v| = (cos alpha cos beta, sin beta, sin alpha cos beta)
//! ```
//!
//! so `beta = asin(v_y)` in [-pi/2, pi/2] and `alpha = atan2(v_z, v_x)` in (-pi, pi]. With
//! alpha and beta known, `R2(sigma) = R1(-beta) R3(alpha) R_A^T dcm_ba_from_rv` and sigma is read
//! off its (3,1) and (1,3) entries. At beta = +-pi/2 (wind along y_B) alpha is undefined; alpha
//! is then whatever atan2 returns and sigma absorbs the rest, so the chain still reproduces the
//! rotation.
//!
//! **Thrust angles.** Eq. (20): `T_RV / T = (cos b_T sin a_T, cos b_T cos a_T, sin b_T)`, so
//! `beta_T = asin(T_h)` and `alpha_T = atan2(T_n, T_v)`, ranges of eq. (21).
//!
//! **Attitude angles.** Expanding `R1(phi) R2(theta) R3(psi)` gives a first row
//! `(cos th cos ps, cos th sin ps, -sin th)` (x_B in LI), second-row third entry
//! `sin ph cos th` and third-row third entry `cos ph cos th`. Hence `theta = asin(-M13)`,
//! `psi = atan2(M12, M11)`, `phi = atan2(M23, M33)`. theta is the elevation of x_B above the
//! launch horizontal (positive up, since k_0 points down) and psi its azimuth from north towards
//! east. At theta = +-pi/2 (x_B along the launch vertical) only phi -+ psi is defined; the
//! function then returns phi = 0 and `psi = atan2(-M21, M22)`.

use nalgebra::Vector3;

use crate::frames::{Dcm, dcm_ba_from_aba, r1, r3};

/// Below this value of cos(theta) the attitude angles are treated as gimbal-locked.
const GIMBAL_LOCK_COS: f64 = 1e-12;

pub use crate::wrap::wrap_pi;

/// atan2 mapped into (-pi, pi] (atan2 may return -pi for a -0.0 argument).
fn atan2_pi(y: f64, x: f64) -> f64 {
    let a = y.atan2(x);
    if a <= -std::f64::consts::PI {
        std::f64::consts::PI
    } else {
        a
    }
}

/// Aerodynamic angles.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroAngles {
    /// Angle of attack alpha, rad, in (-pi, pi] (Table 3).
    pub alpha_rad: f64,
    /// Sideslip beta, rad, in [-pi/2, pi/2] (Table 3 gives (-pi/2, pi/2]; -pi/2 itself is the
    /// gimbal-locked wind along -y_B).
    pub beta_rad: f64,
    /// Bank angle sigma (WA = R2(sigma) RV), rad, in (-pi, pi] (Table 3).
    pub sigma_rad: f64,
    /// Total angle of attack arccos(cos alpha cos beta) (eq. 32), rad.
    pub alpha_total_rad: f64,
}

/// alpha, beta, sigma from the body attitude and the relative-velocity frame, both given
/// relative to the same frame F (for example ECEF): `dcm_ba_from_f` and `dcm_rv_from_f`.
///
/// The function cannot see the speed: at zero relative speed the RV frame is undefined and the
/// caller should use `AeroAngles::default()` (all 0) instead.
pub fn aero_angles(dcm_ba_from_f: &Dcm, dcm_rv_from_f: &Dcm) -> AeroAngles {
    let dcm_ba_from_rv = dcm_ba_from_f * dcm_rv_from_f.inverse();
    // Relative wind direction (RV axis 2) in body components.
    let v_b = dcm_ba_from_rv * Vector3::y();
    let v_b = v_b / v_b.norm();
    let beta = v_b.y.clamp(-1.0, 1.0).asin();
    let alpha = atan2_pi(v_b.z, v_b.x);
    // R2(sigma) = R1(-beta) R3(alpha) R_A^T BA_from_RV.
    let dcm_aba_from_rv = dcm_ba_from_aba().inverse() * dcm_ba_from_rv;
    let n = (r1(-beta) * r3(alpha) * dcm_aba_from_rv).into_inner();
    // R2(s) = [[c, 0, -s], [0, 1, 0], [s, 0, c]].
    let sigma = atan2_pi(n[(2, 0)] - n[(0, 2)], n[(0, 0)] + n[(2, 2)]);
    AeroAngles {
        alpha_rad: alpha,
        beta_rad: beta,
        sigma_rad: sigma,
        alpha_total_rad: v_b.x.clamp(-1.0, 1.0).acos(), // eq. (32)
    }
}

/// Thrust angles (alpha_T, beta_T) of eq. (20) for a thrust direction given in RV components
/// (n_R, v_R, h_R); any nonzero length. Ranges of eq. (21): alpha_T in (-pi, pi], beta_T in
/// [-pi/2, pi/2]. A zero vector gives (0, 0).
pub fn thrust_angles(thrust_dir_rv: &Vector3<f64>) -> (f64, f64) {
    let norm = thrust_dir_rv.norm();
    if norm == 0.0 || !norm.is_finite() {
        return (0.0, 0.0);
    }
    let d = thrust_dir_rv / norm;
    let beta_t = d.z.clamp(-1.0, 1.0).asin();
    let alpha_t = atan2_pi(d.x, d.y);
    (alpha_t, beta_t)
}

/// Attitude angles (phi, theta, psi) of BA = R1(phi) R2(theta) R3(psi) LI, in the ranges of
/// Table 3 (phi, psi in (-pi, pi], theta in [-pi/2, pi/2]). theta is the elevation of the body x
/// axis above the launch horizontal, psi its azimuth from north towards east. At
/// theta = +-pi/2 the function returns phi = 0 (see the module docs).
pub fn attitude_angles(dcm_ba_from_li: &Dcm) -> (f64, f64, f64) {
    let m = dcm_ba_from_li.matrix();
    let cos_theta = m[(0, 0)].hypot(m[(0, 1)]);
    let theta = (-m[(0, 2)]).atan2(cos_theta);
    if cos_theta < GIMBAL_LOCK_COS {
        let psi = atan2_pi(-m[(1, 0)], m[(1, 1)]);
        return (0.0, theta, psi);
    }
    let psi = atan2_pi(m[(0, 1)], m[(0, 0)]);
    let phi = atan2_pi(m[(1, 2)], m[(2, 2)]);
    (phi, theta, psi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::{dcm_ba_from_li, r2};
    use std::f64::consts::{FRAC_PI_2, PI};

    fn max_abs_diff(a: &Dcm, b: &Dcm) -> f64 {
        (a.matrix() - b.matrix()).abs().max()
    }

    fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        (0..n).map(move |i| lo + (hi - lo) * (i as f64 + 0.5) / n as f64)
    }

    /// Angles (rad) equal modulo 2 pi.
    fn angle_diff(a: f64, b: f64) -> f64 {
        wrap_pi(a - b).abs()
    }

    #[test]
    fn wrap_pi_range() {
        assert_eq!(wrap_pi(PI), PI);
        assert_eq!(wrap_pi(-PI), PI);
        assert!((wrap_pi(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_pi(-0.5) + 0.5).abs() < 1e-15);
        assert!((wrap_pi(7.0) - (7.0 - 2.0 * PI)).abs() < 1e-12);
    }

    #[test]
    fn relative_wind_in_body_axes_matches_chain() {
        // v_B = (cos a cos b, sin b, sin a cos b) from BA = R_A R3(-a) R1(b) R2(s) RV.
        for a in grid(-PI, PI, 13) {
            for b in grid(-FRAC_PI_2, FRAC_PI_2, 7) {
                for s in grid(-PI, PI, 5) {
                    let ba_rv = dcm_ba_from_aba() * r3(-a) * r1(b) * r2(s);
                    let v = ba_rv * Vector3::y();
                    let expected = Vector3::new(a.cos() * b.cos(), b.sin(), a.sin() * b.cos());
                    let err = (v - expected).norm();
                    assert!(
                        err < 1e-14,
                        "a {a} b {b} s {s}: expected {expected}, got {v}, err {err} > 1e-14"
                    );
                }
            }
        }
    }

    #[test]
    fn aero_angles_recover_the_angles_that_built_the_attitude() {
        // Frame F = an arbitrary RV-from-F rotation; the round trip must not depend on it.
        let dcm_rv_from_f = r1(0.3) * r2(-1.1) * r3(2.2);
        for a in grid(-PI, PI, 24) {
            for b in grid(-FRAC_PI_2, FRAC_PI_2, 12) {
                for s in grid(-PI, PI, 12) {
                    let ba_f = dcm_ba_from_aba() * r3(-a) * r1(b) * r2(s) * dcm_rv_from_f;
                    let got = aero_angles(&ba_f, &dcm_rv_from_f);
                    let errs = [
                        angle_diff(got.alpha_rad, a),
                        (got.beta_rad - b).abs(),
                        angle_diff(got.sigma_rad, s),
                    ];
                    let worst = errs.iter().cloned().fold(0.0, f64::max);
                    assert!(
                        worst < 1e-12,
                        "expected (a, b, s) = ({a}, {b}, {s}), got {got:?}, error {worst} > 1e-12"
                    );
                    let tot = (a.cos() * b.cos()).acos();
                    assert!(
                        (got.alpha_total_rad - tot).abs() < 1e-7,
                        "alpha_tot {tot} vs {}",
                        got.alpha_total_rad
                    );
                    assert!(got.alpha_rad > -PI && got.alpha_rad <= PI);
                    assert!(got.sigma_rad > -PI && got.sigma_rad <= PI);
                }
            }
        }
    }

    #[test]
    fn aero_angles_at_sideslip_lock_still_rebuild_the_rotation() {
        let dcm_rv_from_f = r3(0.7);
        for s in grid(-PI, PI, 9) {
            let ba_f = dcm_ba_from_aba() * r3(-0.4) * r1(FRAC_PI_2) * r2(s) * dcm_rv_from_f;
            let g = aero_angles(&ba_f, &dcm_rv_from_f);
            let rebuilt = dcm_ba_from_aba()
                * r3(-g.alpha_rad)
                * r1(g.beta_rad)
                * r2(g.sigma_rad)
                * dcm_rv_from_f;
            let err = max_abs_diff(&rebuilt, &ba_f);
            assert!(
                err < 1e-7,
                "rebuilt rotation differs by {err} > 1e-7 ({g:?})"
            );
        }
    }

    #[test]
    fn zero_angles_when_body_x_along_wind() {
        // alpha = beta = sigma = 0: x_B = v_R, y_B = h_R... check via the chain itself.
        let ba_rv = dcm_ba_from_aba();
        let g = aero_angles(&ba_rv, &Dcm::identity());
        assert!(
            g.alpha_rad.abs() < 1e-15 && g.beta_rad.abs() < 1e-15 && g.sigma_rad.abs() < 1e-15,
            "{g:?}"
        );
        assert_eq!(ba_rv * Vector3::y(), Vector3::x());
    }

    #[test]
    fn thrust_angles_round_trip_eq_20() {
        for a in grid(-PI, PI, 36) {
            for b in grid(-FRAC_PI_2, FRAC_PI_2, 18) {
                let d = 3.5 * Vector3::new(b.cos() * a.sin(), b.cos() * a.cos(), b.sin());
                let (at, bt) = thrust_angles(&d);
                let err = angle_diff(at, a).max((bt - b).abs());
                assert!(
                    err < 1e-13,
                    "expected ({a}, {b}), got ({at}, {bt}), err {err} > 1e-13"
                );
            }
        }
        assert_eq!(thrust_angles(&Vector3::zeros()), (0.0, 0.0));
        // Straight back along -v_R: alpha_T = pi, not -pi (eq. 21).
        assert_eq!(thrust_angles(&Vector3::new(-0.0, -1.0, 0.0)).0, PI);
    }

    #[test]
    fn attitude_angles_round_trip_in_table_3_ranges() {
        for phi in grid(-PI, PI, 24) {
            for theta in grid(-FRAC_PI_2, FRAC_PI_2, 24) {
                for psi in grid(-PI, PI, 24) {
                    let m = dcm_ba_from_li(phi, theta, psi);
                    let (p, t, s) = attitude_angles(&m);
                    let err = angle_diff(p, phi)
                        .max((t - theta).abs())
                        .max(angle_diff(s, psi));
                    assert!(
                        err < 1e-11,
                        "expected ({phi}, {theta}, {psi}), got ({p}, {t}, {s}), err {err} > 1e-11"
                    );
                }
            }
        }
    }

    #[test]
    fn attitude_angles_at_gimbal_lock_rebuild_the_rotation() {
        for theta in [FRAC_PI_2, -FRAC_PI_2] {
            for phi in grid(-PI, PI, 7) {
                for psi in grid(-PI, PI, 7) {
                    let m = dcm_ba_from_li(phi, theta, psi);
                    let (p, t, s) = attitude_angles(&m);
                    assert_eq!(p, 0.0);
                    let err = max_abs_diff(&dcm_ba_from_li(p, t, s), &m);
                    assert!(
                        err < 1e-12,
                        "theta {theta}: rebuilt differs by {err} > 1e-12"
                    );
                }
            }
        }
    }

    #[test]
    fn pitch_is_elevation_and_yaw_is_azimuth_from_north() {
        // x_B at elevation 30 deg towards east: theta = 30 deg, psi = 90 deg.
        let m = dcm_ba_from_li(0.0, 30f64.to_radians(), 90f64.to_radians());
        let x_li = m.inverse() * Vector3::x(); // (N, E, D)
        let expected = Vector3::new(0.0, 30f64.to_radians().cos(), -30f64.to_radians().sin());
        assert!(
            (x_li - expected).norm() < 1e-15,
            "x_B in LI {x_li}, expected {expected}"
        );
    }
}
