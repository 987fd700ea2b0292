//! The Earth model: a sphere with a point-mass field, rotating at a constant rate.
//!
//! Constants from `docs/READING.md` item 10 (the paper does not state them).

use nalgebra::Vector3;

/// Equatorial radius, m (WGS-84 semi-major axis, used as the sphere's radius).
pub const EARTH_RADIUS_M: f64 = 6_378_137.0;
/// Gravitational parameter, m^3/s^2 (WGS-84 / EGM-96 value 398600.4418 km^3/s^2).
pub const EARTH_MU_M3_S2: f64 = 3.986_004_418e14;
/// Rotation rate, rad/s (IERS mean angular velocity 7.2921159e-5 rad/s; the paper's
/// nomenclature writes deg/s^2, a typo).
pub const EARTH_OMEGA_RAD_S: f64 = 7.292_115_9e-5;
/// Standard gravity, m/s^2, defined once in the `atmosphere` crate.
pub use atmosphere::STANDARD_GRAVITY_M_S2;

/// Shape and gravity model. Only the sphere exists today; WGS-84 and J2 slot in here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// A sphere with a central (point-mass) field.
    Sphere,
}

/// The Earth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Earth {
    /// Reference radius, m.
    pub radius_m: f64,
    /// Gravitational parameter, m^3/s^2.
    pub mu_m3_s2: f64,
    /// Rotation rate about +z (north), rad/s.
    pub omega_rad_s: f64,
    /// Shape and gravity model.
    pub shape: Shape,
}

impl Earth {
    /// Checks that the radius and the gravitational parameter are finite and positive and the
    /// rotation rate finite.
    pub fn validate(&self) -> Result<(), crate::error::DynamicsError> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        crate::error::require(
            pos(self.radius_m),
            "earth.radius_m",
            self.radius_m,
            "finite and > 0",
        )?;
        crate::error::require(
            pos(self.mu_m3_s2),
            "earth.mu_m3_s2",
            self.mu_m3_s2,
            "finite and > 0",
        )?;
        crate::error::require(
            self.omega_rad_s.is_finite(),
            "earth.omega_rad_s",
            self.omega_rad_s,
            "finite",
        )
    }

    /// The paper's spherical, rotating Earth.
    pub const SPHERICAL: Earth = Earth {
        radius_m: EARTH_RADIUS_M,
        mu_m3_s2: EARTH_MU_M3_S2,
        omega_rad_s: EARTH_OMEGA_RAD_S,
        shape: Shape::Sphere,
    };

    /// The same sphere without rotation (for analytic checks).
    pub fn non_rotating(self) -> Earth {
        Earth {
            omega_rad_s: 0.0,
            ..self
        }
    }

    /// Gravitational acceleration at `r_m` (any Earth-centred frame), m/s^2 (eq. 16).
    pub fn gravity(&self, r_m: &Vector3<f64>) -> Vector3<f64> {
        let r2 = r_m.norm_squared();
        let r = r2.sqrt();
        -self.mu_m3_s2 / (r2 * r) * r_m
    }

    /// Altitude above the reference sphere, m.
    pub fn altitude_m(&self, r_m: &Vector3<f64>) -> f64 {
        r_m.norm() - self.radius_m
    }

    /// Angular velocity vector of ECEF relative to ECI, rad/s (in either frame: it is the
    /// common z axis).
    pub fn omega_vector(&self) -> Vector3<f64> {
        Vector3::new(0.0, 0.0, self.omega_rad_s)
    }

    /// Great-circle distance (m) and initial bearing (rad clockwise from north, in [0, 2 pi))
    /// on the surface from `from` to `to`, each (latitude, longitude) in rad: the spherical law
    /// of cosines and the forward-azimuth formula (e.g. Snyder, "Map Projections: A Working
    /// Manual", USGS PP 1395, eq. 5-3a and 5-4b).
    pub fn surface_range_bearing(&self, from: (f64, f64), to: (f64, f64)) -> (f64, f64) {
        let ((p1, l1), (p2, l2)) = (from, to);
        let dl = l2 - l1;
        let c = p1.sin() * p2.sin() + p1.cos() * p2.cos() * dl.cos();
        let range_m = self.radius_m * c.clamp(-1.0, 1.0).acos();
        let y = dl.sin() * p2.cos();
        let x = p1.cos() * p2.sin() - p1.sin() * p2.cos() * dl.cos();
        (range_m, y.atan2(x).rem_euclid(std::f64::consts::TAU))
    }
}
