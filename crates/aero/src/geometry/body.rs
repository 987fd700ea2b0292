//! The cylindrical body and the conical boattail: wetted and planform areas, volumes.

use serde::{Deserialize, Serialize};

/// The cylindrical body behind the nose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Diameter, m.
    pub diameter_m: f64,
    /// Length of the cylinder, m.
    pub length_m: f64,
}

/// A conical boattail at the base.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Boattail {
    /// Length, m.
    pub length_m: f64,
    /// Aft (base) diameter, m.
    pub aft_diameter_m: f64,
}

impl Body {
    /// Wetted area pi d L, m^2.
    pub fn wetted_area_m2(&self) -> f64 {
        std::f64::consts::PI * self.diameter_m * self.length_m
    }

    /// Volume pi d^2 L / 4, m^3.
    pub fn volume_m3(&self) -> f64 {
        std::f64::consts::PI * 0.25 * self.diameter_m * self.diameter_m * self.length_m
    }

    /// Planform area d L, m^2.
    pub fn planform_area_m2(&self) -> f64 {
        self.diameter_m * self.length_m
    }
}

impl Boattail {
    /// Wetted area of the conical frustum from `fore_diameter_m` to the aft diameter, m^2.
    pub fn wetted_area_m2(&self, fore_diameter_m: f64) -> f64 {
        let (r1, r2) = (0.5 * fore_diameter_m, 0.5 * self.aft_diameter_m);
        std::f64::consts::PI * (r1 + r2) * (self.length_m.powi(2) + (r1 - r2).powi(2)).sqrt()
    }

    /// Volume of the frustum, m^3.
    pub fn volume_m3(&self, fore_diameter_m: f64) -> f64 {
        let (r1, r2) = (0.5 * fore_diameter_m, 0.5 * self.aft_diameter_m);
        std::f64::consts::PI * self.length_m / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2)
    }

    /// Planform area, m^2.
    pub fn planform_area_m2(&self, fore_diameter_m: f64) -> f64 {
        0.5 * (fore_diameter_m + self.aft_diameter_m) * self.length_m
    }

    /// Half-angle of the cone, rad (positive when the boattail narrows).
    pub fn half_angle_rad(&self, fore_diameter_m: f64) -> f64 {
        (0.5 * (fore_diameter_m - self.aft_diameter_m) / self.length_m).atan()
    }
}
