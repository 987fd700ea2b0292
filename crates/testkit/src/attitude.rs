//! Fixed attitudes for flights that need no guidance law: the body x axis along a direction,
//! and along the launch's initial velocity.

use dynamics::flight::Launch;
use dynamics::frames::{Dcm, SphericalState, dcm_ecef_from_eci};
use dynamics::{Earth, FixedInertialAttitude};
use nalgebra::{Matrix3, Rotation3, Vector3};

/// A body attitude (the DCM to the body axes BA from ECI, frames as `docs/READING.md` item 13
/// reads section 4.1) with x_B along `dir_eci` (any length); y_B = z_ECI x x_B normalised
/// (x_ECI x x_B when `dir_eci` is within 26 deg of the z axis), z_B = x_B x y_B. The roll is the
/// tests' choice (any fixed roll would do), not the paper's.
pub fn attitude_along(dir_eci: &Vector3<f64>) -> Dcm {
    let x = dir_eci.normalize();
    let helper = if x.z.abs() < 0.9 {
        Vector3::z()
    } else {
        Vector3::x()
    };
    let y = helper.cross(&x).normalize();
    let z = x.cross(&y);
    Rotation3::from_matrix_unchecked(Matrix3::from_rows(&[
        x.transpose(),
        y.transpose(),
        z.transpose(),
    ]))
}

/// A constant inertial attitude, x_B along the launch's initial velocity relative to the
/// Earth (elevation and heading of `launch`, Table 4 for [`crate::launch::malindi`]) at the
/// launch epoch, roll as [`attitude_along`]: the constant-attitude guidance of eq. (23) of
/// `docs/pallone-pontani-teofilatto-2018.txt` with the default pitch and heading of
/// `docs/READING.md` item 14, without the guidance crate.
pub fn along_launch_direction(earth: &Earth, launch: &Launch) -> FixedInertialAttitude {
    let s = SphericalState {
        r_m: earth.radius_m + launch.altitude_m,
        lon_rad: launch.longitude_rad,
        lat_rad: launch.latitude_rad,
        gamma_rad: launch.elevation_rad,
        v_m_s: 1.0,
        zeta_rad: launch.heading_rad,
    };
    let (_, dir_ecef) = s.to_ecef();
    let dir_eci = dcm_ecef_from_eci(launch.epoch.gmst_rad()).inverse() * dir_ecef;
    FixedInertialAttitude {
        dcm_ba_from_eci: attitude_along(&dir_eci),
    }
}
