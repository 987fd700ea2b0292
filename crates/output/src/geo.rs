//! Local East-North-Up frames and the rotations the Foxglove transforms need.
//!
//! Foxglove's `FrameTransform` gives the pose of a child frame in its parent: a point p_child
//! maps to p_parent = R p_child + t, so its rotation is `q_parent_from_child` in srocket's
//! naming (it maps child components to parent components).

use dynamics::flight::Sample;
use dynamics::frames::{Dcm, dcm_lh_from_ecef};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::LaunchSite;

/// ENU (East, North, Up) from LH (r, E, N): a permutation of the axes.
fn dcm_enu_from_lh() -> Dcm {
    Rotation3::from_matrix_unchecked(Matrix3::new(
        0.0, 1.0, 0.0, //
        0.0, 0.0, 1.0, //
        1.0, 0.0, 0.0,
    ))
}

/// Local East-North-Up from ECEF at latitude `lat_rad` and longitude `lon_rad` (geocentric on
/// the sphere; at a geodetic latitude, the local geodetic frame of the ellipsoid).
/// Built on `dynamics::frames::dcm_lh_from_ecef` (LH = R2(-La) R3(lambda_G) ECEF, READING.md
/// item 13) so that the two stay consistent.
pub fn dcm_enu_from_ecef(lat_rad: f64, lon_rad: f64) -> Dcm {
    dcm_enu_from_lh() * dcm_lh_from_ecef(lat_rad, lon_rad)
}

/// Position of the launch site (the origin of the `map` frame), ECEF, m, on a sphere of radius
/// `radius_m`.
pub fn site_r_ecef_m(site: &LaunchSite, radius_m: f64) -> Vector3<f64> {
    let (slat, clat) = site.latitude_rad.sin_cos();
    let (slon, clon) = site.longitude_rad.sin_cos();
    (radius_m + site.altitude_m) * Vector3::new(clat * clon, clat * slon, slat)
}

/// The sphere radius implied by a sample (|r| minus the altitude above the sphere), m.
pub fn radius_from_sample_m(sample: &Sample) -> f64 {
    sample.r_ecef_m.norm() - sample.altitude_m
}

/// The launch-site frame `map` (ENU at the site) seen from `earth` (ECEF).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiteFrame {
    /// Origin of `map`, ECEF, m.
    pub origin_ecef_m: Vector3<f64>,
    /// Rotation taking ECEF components to the site's ENU components.
    pub dcm_enu_from_ecef: Dcm,
    /// Radius of the reference sphere, m (on the ellipsoid: the geocentric radius of its
    /// surface under the site).
    pub radius_m: f64,
}

impl SiteFrame {
    /// The frame of `site` on a sphere of radius `radius_m`.
    pub fn new(site: &LaunchSite, radius_m: f64) -> Self {
        Self {
            origin_ecef_m: site_r_ecef_m(site, radius_m),
            dcm_enu_from_ecef: dcm_enu_from_ecef(site.latitude_rad, site.longitude_rad),
            radius_m,
        }
    }

    /// The frame of `site` on `earth`: on the sphere [`SiteFrame::new`] with its radius; on the
    /// ellipsoid the origin is the site's geodetic position and ENU is the local geodetic frame
    /// (up along the ellipsoid's normal), and the reference sphere of the scene (the
    /// microgravity level's cap) is the one through the ellipsoid's surface under the site (a
    /// picture: the events use the geodetic altitude).
    pub fn on_earth(site: &LaunchSite, earth: &dynamics::Earth) -> Self {
        if !earth.is_ellipsoid() {
            return Self::new(site, earth.radius_m);
        }
        let at = |altitude_m| {
            earth.ecef_from_geodetic(&dynamics::earth::Geodetic {
                latitude_rad: site.latitude_rad,
                longitude_rad: site.longitude_rad,
                altitude_m,
            })
        };
        Self {
            origin_ecef_m: at(site.altitude_m),
            dcm_enu_from_ecef: dcm_enu_from_ecef(site.latitude_rad, site.longitude_rad),
            radius_m: at(0.0).norm(),
        }
    }

    /// Rotation of `map` in `earth` (maps ENU components to ECEF components).
    pub fn q_ecef_from_enu(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_rotation_matrix(&self.dcm_enu_from_ecef.inverse())
    }

    /// Position relative to the site, in the site's ENU axes, m.
    pub fn r_enu_m(&self, r_ecef_m: &Vector3<f64>) -> Vector3<f64> {
        self.dcm_enu_from_ecef * (r_ecef_m - self.origin_ecef_m)
    }

    /// Rotation of the body frame in `map`: maps body components to site-ENU components.
    /// `q_body_from_ecef` maps ECEF components to body components, so
    /// q_enu_from_body = q_enu_from_ecef * q_body_from_ecef^-1.
    pub fn q_enu_from_body(&self, q_body_from_ecef: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
        let q_enu_from_ecef = UnitQuaternion::from_rotation_matrix(&self.dcm_enu_from_ecef);
        q_enu_from_ecef * q_body_from_ecef.inverse()
    }

    /// A point at altitude `altitude_m` above the sphere, at great-circle angle `angle_rad`
    /// from the site in direction `azimuth_rad` (from east towards north), in site ENU, m.
    pub fn shell_point_enu_m(
        &self,
        altitude_m: f64,
        angle_rad: f64,
        azimuth_rad: f64,
    ) -> Vector3<f64> {
        let rr = self.radius_m + altitude_m;
        let (sa, ca) = angle_rad.sin_cos();
        let (sz, cz) = azimuth_rad.sin_cos();
        let origin_up = self.origin_ecef_m.norm();
        Vector3::new(rr * sa * cz, rr * sa * sz, rr * ca - origin_up)
    }

    /// Great-circle angle between the site and a position, rad.
    pub fn central_angle_rad(&self, r_ecef_m: &Vector3<f64>) -> f64 {
        self.origin_ecef_m.angle(r_ecef_m)
    }

    /// Great-circle distance from the site to the point below `r_ecef_m` on the sphere of the
    /// site's radius, km (the `downrange_km` of `/rocket/state`, `/rocket/plot` and their
    /// plots).
    pub fn downrange_km(&self, r_ecef_m: &Vector3<f64>) -> f64 {
        self.central_angle_rad(r_ecef_m) * self.radius_m / 1000.0
    }
}

/// Earth-relative velocity in the local ENU axes at the sample's own position, m/s.
pub fn v_local_enu_m_s(sample: &Sample) -> Vector3<f64> {
    dcm_enu_from_ecef(sample.latitude_rad, sample.longitude_rad) * sample.v_rel_ecef_m_s
}

/// Course over ground measured clockwise from north, rad in [0, 2 pi), from the paper's heading
/// zeta_R (measured from east towards north): course = pi/2 - zeta_R.
pub fn course_from_north_rad(heading_from_east_rad: f64) -> f64 {
    (std::f64::consts::FRAC_PI_2 - heading_from_east_rad).rem_euclid(std::f64::consts::TAU)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn assert_vec_close(actual: Vector3<f64>, expected: Vector3<f64>, tol: f64) {
        let err = (actual - expected).norm();
        assert!(
            err <= tol,
            "expected {expected}, got {actual}: error {err} > tolerance {tol}"
        );
    }

    #[test]
    fn enu_axes_at_lat0_lon0() {
        // At (0, 0): East = +y_ECEF, North = +z_ECEF, Up = +x_ECEF.
        let d = dcm_enu_from_ecef(0.0, 0.0);
        assert_vec_close(d * Vector3::y(), Vector3::x(), 1e-15);
        assert_vec_close(d * Vector3::z(), Vector3::y(), 1e-15);
        assert_vec_close(d * Vector3::x(), Vector3::z(), 1e-15);
    }

    #[test]
    fn site_is_at_the_origin_and_up_is_radial() {
        let site = LaunchSite {
            latitude_rad: -2.938_f64.to_radians(),
            longitude_rad: 40.213_f64.to_radians(),
            altitude_m: 1.0,
        };
        let f = SiteFrame::new(&site, 6_378_137.0);
        assert_vec_close(f.r_enu_m(&f.origin_ecef_m), Vector3::zeros(), 1e-6);
        let above = f.origin_ecef_m * (1.0 + 1000.0 / f.origin_ecef_m.norm());
        assert_vec_close(f.r_enu_m(&above), Vector3::new(0.0, 0.0, 1000.0), 1e-6);
        // the shell point straight above at 100 km agrees
        assert_vec_close(
            f.shell_point_enu_m(100_000.0, 0.0, 0.3),
            Vector3::new(0.0, 0.0, 100_000.0 - 1.0),
            1e-6,
        );
        // the ECEF-from-ENU quaternion maps Up to the radial direction
        let up_ecef = f.q_ecef_from_enu() * Vector3::z();
        assert_vec_close(up_ecef, f.origin_ecef_m.normalize(), 1e-12);
    }

    #[test]
    fn on_the_ellipsoid_up_is_the_normal_and_the_origin_geodetic() {
        let earth = dynamics::Earth::WGS84;
        let site = LaunchSite {
            latitude_rad: 69.294_f64.to_radians(),
            longitude_rad: 16.021_f64.to_radians(),
            altitude_m: 20.0,
        };
        let f = SiteFrame::on_earth(&site, &earth);
        let g = earth.geodetic_from_ecef(&f.origin_ecef_m);
        assert_relative_eq!(g.latitude_rad, site.latitude_rad, epsilon = 1e-12);
        assert_relative_eq!(g.altitude_m, 20.0, epsilon = 1e-6);
        let above = earth.ecef_from_geodetic(&dynamics::earth::Geodetic {
            altitude_m: 1020.0,
            ..g
        });
        assert_vec_close(f.r_enu_m(&above), Vector3::new(0.0, 0.0, 1000.0), 1e-6);
        // the sphere keeps its own frame
        assert_eq!(
            SiteFrame::on_earth(&site, &dynamics::Earth::SPHERICAL),
            SiteFrame::new(&site, dynamics::Earth::SPHERICAL.radius_m)
        );
    }

    #[test]
    fn body_rotation_round_trip() {
        let site = LaunchSite {
            latitude_rad: 0.4,
            longitude_rad: -1.1,
            altitude_m: 0.0,
        };
        let f = SiteFrame::new(&site, 6.4e6);
        let q_body_from_ecef = UnitQuaternion::from_euler_angles(0.3, -0.7, 2.0);
        let q = f.q_enu_from_body(&q_body_from_ecef);
        // a vector given in body axes, mapped to ENU, equals the ECEF vector mapped to ENU
        let v_ecef = Vector3::new(0.2, -0.5, 0.9);
        let v_body = q_body_from_ecef * v_ecef;
        assert_vec_close(q * v_body, f.dcm_enu_from_ecef * v_ecef, 1e-12);
    }

    #[test]
    fn course_conversion() {
        use std::f64::consts::{FRAC_PI_2, PI};
        assert_relative_eq!(course_from_north_rad(0.0), FRAC_PI_2); // east
        assert_relative_eq!(course_from_north_rad(FRAC_PI_2), 0.0); // north
        assert_relative_eq!(course_from_north_rad(PI), 1.5 * PI); // west
    }
}
