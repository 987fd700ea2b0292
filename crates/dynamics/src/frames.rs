//! The reference frames of the paper's section 4.1 and the rotations between them.
//!
//! `R_j(x)` is the elementary rotation *of the frame* about axis j by x (READING.md item 13): if
//! frame B is frame A turned by x about axis j, components transform as `v_B = R_j(x) v_A`.
//! A matrix named `dcm_b_from_a` maps components in A to components in B.
//!
//! Chains (READING.md item 13):
//! - ECEF = R3(theta_G) ECI
//! - LH = R2(-La) R3(lambda_G) ECEF, axes (r, E, N)
//! - AO = R1(zeta_R) LH, axes (r, theta_r, h_r)
//! - RV = R3(-gamma_R) AO, axes (n_R, v_R, h_R)
//! - WA = R2(sigma) RV, axes (n_W, v_W, h_W)
//! - ABA = R3(-alpha) R1(beta) WA, axes (i_B, j_B, k_B)
//! - BA = R_A ABA (eq. 14), axes (x_B, y_B, z_B)
//! - ALI = R2(-L_L) R3(lambda_aL) ECI, axes (r_0, E_0, N_0); LI = R_B ALI (eq. 15), axes (N, E, down)
//! - BA = R1(phi) R2(theta) R3(psi) LI
//!
//! ALI coincides with the LH frame of the launch site at the launch instant (lambda_aL is the
//! site's inertial longitude then); LI is the site's North-East-Down frame frozen at liftoff.

use nalgebra::{Matrix3, Rotation3, Vector3};

/// A rotation between two frames; the name of the value says both ends (`dcm_b_from_a`).
pub type Dcm = Rotation3<f64>;

fn dcm(m: Matrix3<f64>) -> Dcm {
    Rotation3::from_matrix_unchecked(m)
}

/// Elementary frame rotation about axis 1 by `x` rad.
pub fn r1(x: f64) -> Dcm {
    let (s, c) = x.sin_cos();
    dcm(Matrix3::new(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c))
}

/// Elementary frame rotation about axis 2 by `x` rad.
pub fn r2(x: f64) -> Dcm {
    let (s, c) = x.sin_cos();
    dcm(Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c))
}

/// Elementary frame rotation about axis 3 by `x` rad.
pub fn r3(x: f64) -> Dcm {
    let (s, c) = x.sin_cos();
    dcm(Matrix3::new(c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0))
}

/// R_A of eq. (14): BA from ABA (x_B = j_B, y_B = -k_B, z_B = -i_B).
pub fn dcm_ba_from_aba() -> Dcm {
    dcm(Matrix3::new(0.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0))
}

/// R_B of eq. (15): LI from ALI (i_0 = N_0, j_0 = E_0, k_0 = -r_0).
pub fn dcm_li_from_ali() -> Dcm {
    dcm(Matrix3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0))
}

/// ECEF from ECI at Greenwich sidereal angle `theta_g_rad`.
pub fn dcm_ecef_from_eci(theta_g_rad: f64) -> Dcm {
    r3(theta_g_rad)
}

/// LH (r, E, N) from ECEF at geocentric latitude `lat_rad` and longitude `lon_rad`.
pub fn dcm_lh_from_ecef(lat_rad: f64, lon_rad: f64) -> Dcm {
    r2(-lat_rad) * r3(lon_rad)
}

/// AO from LH at heading `zeta_rad` (from east towards north).
pub fn dcm_ao_from_lh(zeta_rad: f64) -> Dcm {
    r1(zeta_rad)
}

/// RV from AO at relative flight-path angle `gamma_rad`.
pub fn dcm_rv_from_ao(gamma_rad: f64) -> Dcm {
    r3(-gamma_rad)
}

/// RV (n_R, v_R, h_R) from ECEF for a relative state given by its spherical coordinates.
pub fn dcm_rv_from_ecef(lat_rad: f64, lon_rad: f64, zeta_rad: f64, gamma_rad: f64) -> Dcm {
    dcm_rv_from_ao(gamma_rad) * dcm_ao_from_lh(zeta_rad) * dcm_lh_from_ecef(lat_rad, lon_rad)
}

/// ALI (r_0, E_0, N_0) from ECI for a launch site at latitude `lat_rad` whose inertial
/// longitude at the launch instant is `lambda_al_rad` (= longitude + theta_G0).
pub fn dcm_ali_from_eci(lat_rad: f64, lambda_al_rad: f64) -> Dcm {
    r2(-lat_rad) * r3(lambda_al_rad)
}

/// LI (North, East, Down at the launch instant) from ECI.
pub fn dcm_li_from_eci(lat_rad: f64, lambda_al_rad: f64) -> Dcm {
    dcm_li_from_ali() * dcm_ali_from_eci(lat_rad, lambda_al_rad)
}

/// BA from LI for the attitude angles roll `phi`, pitch `theta`, yaw `psi` (rad).
pub fn dcm_ba_from_li(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> Dcm {
    r1(phi_rad) * r2(theta_rad) * r3(psi_rad)
}

/// WA (n_W, v_W, h_W) from RV at bank angle `sigma_rad`: WA = R2(sigma) RV.
pub fn dcm_wa_from_rv(sigma_rad: f64) -> Dcm {
    r2(sigma_rad)
}

/// ABA (i_B, j_B, k_B) from WA at angle of attack `alpha_rad` and sideslip `beta_rad`:
/// ABA = R3(-alpha) R1(beta) WA.
pub fn dcm_aba_from_wa(alpha_rad: f64, beta_rad: f64) -> Dcm {
    r3(-alpha_rad) * r1(beta_rad)
}

/// BA from RV for the aerodynamic angles: BA = R_A R3(-alpha) R1(beta) R2(sigma) RV.
/// The relative wind (RV axis 2) is then `(cos a cos b, sin b, sin a cos b)` in body axes.
pub fn dcm_ba_from_rv(alpha_rad: f64, beta_rad: f64, sigma_rad: f64) -> Dcm {
    dcm_ba_from_aba() * dcm_aba_from_wa(alpha_rad, beta_rad) * dcm_wa_from_rv(sigma_rad)
}

/// LH (r, E, N) from ECI at Greenwich sidereal angle `theta_g_rad`, for a point at geocentric
/// latitude `lat_rad` and longitude `lon_rad`.
pub fn dcm_lh_from_eci(lat_rad: f64, lon_rad: f64, theta_g_rad: f64) -> Dcm {
    dcm_lh_from_ecef(lat_rad, lon_rad) * dcm_ecef_from_eci(theta_g_rad)
}

/// Unit vector of a direction given by its elevation above the horizontal plane and its
/// azimuth from north towards east, in a local frame with axes (r = up, E, N) such as LH or
/// ALI (eq. 26 with lambda read as the elevation, READING.md item 16).
pub fn up_east_north_from_elevation_azimuth(elevation_rad: f64, azimuth_rad: f64) -> Vector3<f64> {
    let (se, ce) = elevation_rad.sin_cos();
    let (sa, ca) = azimuth_rad.sin_cos();
    Vector3::new(se, ce * sa, ce * ca)
}

/// Elevation above the horizontal plane, rad in [-pi/2, pi/2], and azimuth from north towards
/// east, rad in (-pi, pi], of a vector given in a local (up, E, N) frame. A vertical vector gets
/// azimuth 0.
pub fn elevation_azimuth_from_up_east_north(v_uen: &Vector3<f64>) -> (f64, f64) {
    let horizontal = v_uen.y.hypot(v_uen.z);
    let elevation = v_uen.x.atan2(horizontal);
    let azimuth = if horizontal > 0.0 {
        crate::wrap::wrap_pi(v_uen.y.atan2(v_uen.z))
    } else {
        0.0
    };
    (elevation, azimuth)
}

/// The launch site and instant, which fix the inertial frames ALI and LI (eq. 15).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LaunchFrame {
    /// Geocentric (= geographic on the sphere) latitude L_L of the site, rad.
    pub latitude_rad: f64,
    /// Longitude of the site, rad (east positive).
    pub longitude_rad: f64,
    /// Greenwich sidereal angle theta_G0 at the launch instant, rad.
    pub theta_g0_rad: f64,
}

impl LaunchFrame {
    /// From the site and the launch epoch (theta_G0 = GMST of the epoch).
    pub fn new(latitude_rad: f64, longitude_rad: f64, epoch: &crate::time::Epoch) -> Self {
        Self {
            latitude_rad,
            longitude_rad,
            theta_g0_rad: epoch.gmst_rad(),
        }
    }

    /// Inertial longitude of the site at the launch instant, lambda_aL = longitude + theta_G0,
    /// rad in (-pi, pi].
    pub fn inertial_longitude_rad(&self) -> f64 {
        crate::wrap::wrap_pi(self.longitude_rad + self.theta_g0_rad)
    }

    /// ALI (r_0, E_0, N_0) from ECI: R2(-L_L) R3(lambda_aL).
    pub fn dcm_ali_from_eci(&self) -> Dcm {
        dcm_ali_from_eci(self.latitude_rad, self.inertial_longitude_rad())
    }

    /// LI (i_0 = N, j_0 = E, k_0 = down at the launch instant) from ECI (eq. 15).
    pub fn dcm_li_from_eci(&self) -> Dcm {
        dcm_li_from_eci(self.latitude_rad, self.inertial_longitude_rad())
    }

    /// LI from ECEF at `t_s` seconds after launch, with Earth rotation rate `omega_e_rad_s`
    /// (theta_G = theta_G0 + omega_E t, section 4.1 item 2).
    pub fn dcm_li_from_ecef(&self, t_s: f64, omega_e_rad_s: f64) -> Dcm {
        self.dcm_li_from_eci()
            * dcm_ecef_from_eci(self.theta_g0_rad + omega_e_rad_s * t_s).inverse()
    }

    /// BA from ECI for the attitude angles (phi, theta, psi) relative to LI.
    pub fn dcm_ba_from_eci(&self, phi_rad: f64, theta_rad: f64, psi_rad: f64) -> Dcm {
        dcm_ba_from_li(phi_rad, theta_rad, psi_rad) * self.dcm_li_from_eci()
    }
}

/// Spherical relative-state coordinates of the paper's eq. (22).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SphericalState {
    /// Radius, m.
    pub r_m: f64,
    /// Longitude lambda_G, rad.
    pub lon_rad: f64,
    /// Geocentric latitude La, rad.
    pub lat_rad: f64,
    /// Relative flight-path angle gamma_R, rad.
    pub gamma_rad: f64,
    /// Relative speed v_R, m/s.
    pub v_m_s: f64,
    /// Relative heading zeta_R (from east towards north), rad.
    pub zeta_rad: f64,
}

impl SphericalState {
    /// From ECEF position and Earth-relative velocity (both in ECEF, m and m/s).
    /// At v = 0 the angles gamma and zeta are returned as 0.
    pub fn from_ecef(r_ecef_m: &Vector3<f64>, v_ecef_m_s: &Vector3<f64>) -> Self {
        let r = r_ecef_m.norm();
        let lon = r_ecef_m.y.atan2(r_ecef_m.x);
        let lat = (r_ecef_m.z / r).clamp(-1.0, 1.0).asin();
        let v_lh = dcm_lh_from_ecef(lat, lon) * v_ecef_m_s;
        let v = v_lh.norm();
        let (gamma, zeta) = if v > 0.0 {
            ((v_lh.x / v).clamp(-1.0, 1.0).asin(), v_lh.z.atan2(v_lh.y))
        } else {
            (0.0, 0.0)
        };
        Self {
            r_m: r,
            lon_rad: lon,
            lat_rad: lat,
            gamma_rad: gamma,
            v_m_s: v,
            zeta_rad: zeta,
        }
    }

    /// ECEF position (m) and Earth-relative velocity (m/s), both in ECEF.
    pub fn to_ecef(&self) -> (Vector3<f64>, Vector3<f64>) {
        let dcm_ecef_from_lh = dcm_lh_from_ecef(self.lat_rad, self.lon_rad).inverse();
        let r = dcm_ecef_from_lh * Vector3::new(self.r_m, 0.0, 0.0);
        let (sg, cg) = self.gamma_rad.sin_cos();
        let (sz, cz) = self.zeta_rad.sin_cos();
        let v_lh = self.v_m_s * Vector3::new(sg, cg * cz, cg * sz);
        (r, dcm_ecef_from_lh * v_lh)
    }
}

/// The [`SphericalState`] of a state known by its ECEF position and Earth-relative velocity,
/// converted the first time it is asked for: most right-hand sides of a flight never ask (the
/// near-radial, sun-pointing, gravity-turn and pitch-program laws work with the vectors), and
/// the conversion costs two arc tangents, two arc sines and a rotation. The same numbers as
/// [`SphericalState::from_ecef`], which it calls.
#[derive(Debug, Clone)]
pub struct LazySpherical {
    r_ecef_m: Vector3<f64>,
    v_ecef_m_s: Vector3<f64>,
    value: std::cell::OnceCell<SphericalState>,
}

impl LazySpherical {
    /// The spherical state of ECEF position `r_ecef_m` and Earth-relative velocity
    /// `v_ecef_m_s`, converted when first asked for.
    pub fn of_ecef(r_ecef_m: Vector3<f64>, v_ecef_m_s: Vector3<f64>) -> Self {
        LazySpherical {
            r_ecef_m,
            v_ecef_m_s,
            value: std::cell::OnceCell::new(),
        }
    }

    /// A state whose spherical variables are known (the spherical layout integrates them);
    /// `r_ecef_m` and `v_ecef_m_s` are the same state in ECEF.
    pub fn known(state: SphericalState, r_ecef_m: Vector3<f64>, v_ecef_m_s: Vector3<f64>) -> Self {
        LazySpherical {
            r_ecef_m,
            v_ecef_m_s,
            value: std::cell::OnceCell::from(state),
        }
    }

    /// The spherical state.
    pub fn get(&self) -> &SphericalState {
        self.value
            .get_or_init(|| SphericalState::from_ecef(&self.r_ecef_m, &self.v_ecef_m_s))
    }

    /// The radius, m, without the angles: `get().r_m`, the norm of the position until then.
    pub fn r_m(&self) -> f64 {
        match self.value.get() {
            Some(s) => s.r_m,
            None => self.r_ecef_m.norm(), // as `SphericalState::from_ecef` computes it
        }
    }
}

impl PartialEq for LazySpherical {
    fn eq(&self, other: &Self) -> bool {
        self.get() == other.get()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wrap::wrap_pi;
    use std::f64::consts::{FRAC_PI_2, PI};

    const TOL: f64 = 1e-13;

    fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        (0..n).map(move |i| lo + (hi - lo) * (i as f64 + 0.5) / n as f64)
    }

    fn assert_proper_rotation(m: &Dcm, what: &str) {
        let m = m.matrix();
        let orth = (m.transpose() * m - Matrix3::identity()).abs().max();
        let det = m.determinant();
        assert!(orth < TOL, "{what}: |M^T M - I| = {orth} > {TOL}");
        assert!(
            (det - 1.0).abs() < TOL,
            "{what}: det expected 1, got {det}, threshold {TOL}"
        );
    }

    fn assert_same(a: &Dcm, b: &Dcm, what: &str) {
        let d = (a.matrix() - b.matrix()).abs().max();
        assert!(d < TOL, "{what}: matrices differ by {d} > {TOL}");
    }

    #[test]
    fn every_rotation_is_proper_and_round_trips() {
        for x in grid(-PI, PI, 9) {
            for y in grid(-FRAC_PI_2, FRAC_PI_2, 5) {
                for z in grid(-PI, PI, 5) {
                    let all = [
                        (r1(x), "r1"),
                        (r2(x), "r2"),
                        (r3(x), "r3"),
                        (dcm_ecef_from_eci(x), "ecef<-eci"),
                        (dcm_lh_from_ecef(y, x), "lh<-ecef"),
                        (dcm_ao_from_lh(x), "ao<-lh"),
                        (dcm_rv_from_ao(y), "rv<-ao"),
                        (dcm_rv_from_ecef(y, x, z, y), "rv<-ecef"),
                        (dcm_wa_from_rv(x), "wa<-rv"),
                        (dcm_aba_from_wa(x, y), "aba<-wa"),
                        (dcm_ba_from_aba(), "R_A"),
                        (dcm_ba_from_rv(x, y, z), "ba<-rv"),
                        (dcm_ali_from_eci(y, x), "ali<-eci"),
                        (dcm_li_from_ali(), "R_B"),
                        (dcm_li_from_eci(y, x), "li<-eci"),
                        (dcm_ba_from_li(x, y, z), "ba<-li"),
                        (dcm_lh_from_eci(y, x, z), "lh<-eci"),
                    ];
                    for (m, what) in all {
                        assert_proper_rotation(&m, what);
                        assert_same(&(m.inverse() * m), &Dcm::identity(), what);
                    }
                }
            }
        }
    }

    #[test]
    fn elementary_rotations_turn_the_frame() {
        // Frame rotated by +90 deg about axis 3: the old x axis is the new -y axis.
        let v = r3(FRAC_PI_2) * Vector3::x();
        assert!((v - Vector3::new(0.0, -1.0, 0.0)).norm() < TOL, "{v}");
        assert!((r1(FRAC_PI_2) * Vector3::y() - Vector3::new(0.0, 0.0, -1.0)).norm() < TOL);
        assert!((r2(FRAC_PI_2) * Vector3::z() - Vector3::new(-1.0, 0.0, 0.0)).norm() < TOL);
    }

    #[test]
    fn constant_matrices_match_eq_14_and_15() {
        // eq. (14): x_B = j_B, y_B = -k_B, z_B = -i_B (rows are the BA axes in ABA).
        let ra = dcm_ba_from_aba();
        assert_eq!(ra * Vector3::y(), Vector3::x());
        assert_eq!(ra * Vector3::z(), -Vector3::y());
        assert_eq!(ra * Vector3::x(), -Vector3::z());
        // eq. (15): i_0 = N_0, j_0 = E_0, k_0 = -r_0.
        let rb = dcm_li_from_ali();
        assert_eq!(rb * Vector3::z(), Vector3::x());
        assert_eq!(rb * Vector3::y(), Vector3::y());
        assert_eq!(rb * Vector3::x(), -Vector3::z());
    }

    #[test]
    fn lh_axes_are_up_east_north() {
        for lat in grid(-1.5, 1.5, 7) {
            for lon in grid(-PI, PI, 7) {
                let m = dcm_lh_from_ecef(lat, lon).inverse(); // columns: r, E, N in ECEF
                let r = Vector3::new(lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin());
                let east = Vector3::new(-lon.sin(), lon.cos(), 0.0);
                let north = r.cross(&east);
                for (got, want, name) in [
                    (m * Vector3::x(), r, "r"),
                    (m * Vector3::y(), east, "E"),
                    (m * Vector3::z(), north, "N"),
                ] {
                    assert!(
                        (got - want).norm() < TOL,
                        "{name} at ({lat}, {lon}): {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn ali_is_lh_of_the_site_at_launch_and_li_is_ned() {
        let epoch = crate::time::Epoch::from_utc(2026, 3, 20, 9, 0, 0.0).unwrap();
        let (lat, lon) = ((-2.938f64).to_radians(), 40.213f64.to_radians());
        let lf = LaunchFrame::new(lat, lon, &epoch);
        assert_same(
            &lf.dcm_ali_from_eci(),
            &dcm_lh_from_eci(lat, lon, epoch.gmst_rad()),
            "ALI vs LH at launch",
        );
        let ned = dcm_li_from_ali() * dcm_lh_from_ecef(lat, lon);
        assert_same(
            &lf.dcm_li_from_ecef(0.0, 7.292_115_9e-5),
            &ned,
            "LI vs NED at t = 0",
        );
        // Composition BA<-ECI.
        assert_same(
            &lf.dcm_ba_from_eci(0.1, 0.2, 0.3),
            &(dcm_ba_from_li(0.1, 0.2, 0.3) * lf.dcm_li_from_eci()),
            "BA<-ECI",
        );
        let l = lf.inertial_longitude_rad();
        assert!((wrap_pi(l - lon - epoch.gmst_rad())).abs() < TOL && l > -PI && l <= PI);
    }

    #[test]
    fn chain_from_eci_to_body_round_trips() {
        let (lat, lon, theta_g) = (0.4, -2.0, 1.3);
        for zeta in grid(-PI, PI, 5) {
            for gamma in grid(-FRAC_PI_2, FRAC_PI_2, 5) {
                for a in grid(-PI, PI, 4) {
                    let ba_eci = dcm_ba_from_rv(a, 0.3, -0.7)
                        * dcm_rv_from_ao(gamma)
                        * dcm_ao_from_lh(zeta)
                        * dcm_lh_from_eci(lat, lon, theta_g);
                    let back = dcm_lh_from_eci(lat, lon, theta_g).inverse()
                        * dcm_ao_from_lh(zeta).inverse()
                        * dcm_rv_from_ao(gamma).inverse()
                        * dcm_ba_from_rv(a, 0.3, -0.7).inverse();
                    assert_same(&(back * ba_eci), &Dcm::identity(), "ECI->BA->ECI");
                    assert_proper_rotation(&ba_eci, "BA<-ECI");
                }
            }
        }
    }

    #[test]
    fn rv_axis_2_is_the_relative_velocity() {
        for zeta in grid(-PI, PI, 8) {
            for gamma in grid(-FRAC_PI_2, FRAC_PI_2, 8) {
                let s = SphericalState {
                    r_m: 6.4e6,
                    lon_rad: 0.7,
                    lat_rad: -0.05,
                    gamma_rad: gamma,
                    v_m_s: 100.0,
                    zeta_rad: zeta,
                };
                let (r, v) = s.to_ecef();
                let v_rv = dcm_rv_from_ecef(s.lat_rad, s.lon_rad, zeta, gamma) * v;
                let e = (v_rv - Vector3::new(0.0, 100.0, 0.0)).norm();
                assert!(e < 1e-10, "v in RV {v_rv}, expected (0, 100, 0)");
                let back = SphericalState::from_ecef(&r, &v);
                assert!(
                    (back.gamma_rad - gamma).abs() < 1e-12
                        && wrap_pi(back.zeta_rad - zeta).abs() < 1e-12
                );
            }
        }
    }

    #[test]
    fn elevation_azimuth_round_trip() {
        for el in grid(-FRAC_PI_2, FRAC_PI_2, 11) {
            for az in grid(-PI, PI, 11) {
                let v = up_east_north_from_elevation_azimuth(el, az);
                let (e, a) = elevation_azimuth_from_up_east_north(&(2.0 * v));
                assert!(
                    (e - el).abs() < TOL && wrap_pi(a - az).abs() < 1e-12,
                    "({el}, {az}) -> ({e}, {a})"
                );
            }
        }
        // Azimuth 90 deg is east.
        let v = up_east_north_from_elevation_azimuth(0.0, FRAC_PI_2);
        assert!((v - Vector3::y()).norm() < TOL);
    }
}
