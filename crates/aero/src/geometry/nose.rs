//! The nose: its profile shapes r(x), their slopes, and the nose integrals (volume, wetted and
//! planform areas, planform centroid) on a quadrature clustered at the tip and the base.

use serde::{Deserialize, Serialize};

/// Nose profile shapes r(x) for 0 <= x <= L, r(L) = R.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum NoseShape {
    /// Parabolic series r = R ((2 (x/L) - K (x/L)^2) / (2 - K)); K = 1 is the tangent parabola
    /// `r = R (x/L)(2 - x/L)` (the paper's "parabolic" nose, READING.md item 2).
    Parabolic {
        /// Parabolic-series parameter K in [0, 1].
        k: f64,
    },
    /// Power series r = R (x/L)^n, 0 < n <= 1 (n = 1 is the cone).
    Power {
        /// Exponent n.
        n: f64,
    },
    /// Tangent ogive (circular arc tangent to the body).
    TangentOgive,
    /// Cone.
    Cone,
    /// Haack series; C = 0 is the von Karman (LD-Haack) nose, C = 1/3 the LV-Haack.
    Haack {
        /// Haack parameter C.
        c: f64,
    },
    /// Ellipsoid (half prolate spheroid) r = R sqrt(1 - (1 - x/L)^2), blunt at the tip.
    Ellipsoid,
}

impl NoseShape {
    /// The paper's nose: the tangent parabola (K = 1).
    pub const TANGENT_PARABOLA: NoseShape = NoseShape::Parabolic { k: 1.0 };
}

/// The nose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Nose {
    /// Profile.
    pub shape: NoseShape,
    /// Length, m.
    pub length_m: f64,
    /// Base diameter, m (equal to the body diameter).
    pub base_diameter_m: f64,
}

/// Number of quadrature nodes used for the nose integrals (volume, wetted area, planform).
const NOSE_QUADRATURE_NODES: usize = 256;

/// Midpoint nodes in t of the substitution x/L = (1 - cos(pi t))/2, which clusters nodes at the
/// tip and at the base and removes the integrable infinite slopes of the power-series and Haack
/// noses at the tip. Yields (x/L, d(x/L)) pairs.
pub(crate) fn nose_nodes(n: usize) -> impl Iterator<Item = (f64, f64)> {
    let pi = std::f64::consts::PI;
    (0..n).map(move |i| {
        let t = (i as f64 + 0.5) / n as f64;
        let xi = 0.5 * (1.0 - (pi * t).cos());
        let dxi = 0.5 * pi * (pi * t).sin() / n as f64;
        (xi, dxi)
    })
}

impl NoseShape {
    /// r/R at x/L = `xi` in [0, 1]; `length_over_radius` = L/R is used by the tangent ogive only.
    ///
    /// Profiles: parabolic and power series, cone, ellipsoid (Niskanen 2009, OpenRocket technical
    /// documentation, sec. 3.1 and app. B); Haack series r/R = sqrt((theta - sin(2 theta)/2 +
    /// C sin^3 theta)/pi), theta = arccos(1 - 2 x/L) (ibid.); tangent ogive of radius
    /// rho = (R^2 + L^2)/(2R), r = sqrt(rho^2 - (L - x)^2) + R - rho.
    pub fn radius_ratio(&self, xi: f64, length_over_radius: f64) -> f64 {
        let xi = xi.clamp(0.0, 1.0);
        match *self {
            NoseShape::Parabolic { k } => (2.0 * xi - k * xi * xi) / (2.0 - k),
            NoseShape::Power { n } => xi.powf(n),
            NoseShape::Cone => xi,
            NoseShape::TangentOgive => {
                let lam = length_over_radius;
                let rho = 0.5 * (1.0 + lam * lam);
                let u = lam * (1.0 - xi);
                ((rho * rho - u * u).max(0.0)).sqrt() + 1.0 - rho
            }
            NoseShape::Haack { c } => {
                let th = (1.0 - 2.0 * xi).acos();
                let s = th.sin();
                ((th - 0.5 * (2.0 * th).sin() + c * s * s * s).max(0.0) / std::f64::consts::PI)
                    .sqrt()
            }
            NoseShape::Ellipsoid => (xi * (2.0 - xi)).max(0.0).sqrt(),
        }
    }

    /// d(r/R)/d(x/L) at x/L = `xi` (infinite at the tip of the blunt profiles).
    pub fn radius_ratio_slope(&self, xi: f64, length_over_radius: f64) -> f64 {
        let xi = xi.clamp(0.0, 1.0);
        match *self {
            NoseShape::Parabolic { k } => (2.0 - 2.0 * k * xi) / (2.0 - k),
            NoseShape::Power { n } => n * xi.powf(n - 1.0),
            NoseShape::Cone => 1.0,
            NoseShape::TangentOgive => {
                let lam = length_over_radius;
                let rho = 0.5 * (1.0 + lam * lam);
                let u = lam * (1.0 - xi);
                lam * u / (rho * rho - u * u).max(0.0).sqrt()
            }
            NoseShape::Haack { c } => {
                let th = (1.0 - 2.0 * xi).acos();
                let r = self.radius_ratio(xi, length_over_radius);
                th.sin() * (2.0 + 3.0 * c * th.cos()) / (std::f64::consts::PI * r)
            }
            NoseShape::Ellipsoid => (1.0 - xi) / self.radius_ratio(xi, length_over_radius),
        }
    }

    /// True when the tip is blunt: its slope is infinite (power series n < 1, ellipsoid,
    /// Haack series), so no attached conical flow starts there.
    pub fn has_blunt_tip(&self) -> bool {
        match *self {
            NoseShape::Power { n } => n < 1.0,
            NoseShape::Ellipsoid | NoseShape::Haack { .. } => true,
            NoseShape::Parabolic { .. } | NoseShape::Cone | NoseShape::TangentOgive => false,
        }
    }

    /// Checks the shape parameter; `Err((name, value, allowed))` when out of range.
    pub(super) fn check(&self) -> Result<(), (&'static str, f64, &'static str)> {
        match *self {
            NoseShape::Parabolic { k } if !(0.0..=1.0).contains(&k) => {
                Err(("nose.shape.k (parabolic series)", k, "0 <= K <= 1"))
            }
            NoseShape::Power { n } if !(n > 0.0 && n <= 1.0) => {
                Err(("nose.shape.n (power series)", n, "0 < n <= 1"))
            }
            NoseShape::Haack { c } if !(0.0..=2.0 / 3.0).contains(&c) => {
                Err(("nose.shape.c (Haack series)", c, "0 <= C <= 2/3"))
            }
            _ => Ok(()),
        }
    }
}

impl Nose {
    /// Base radius R, m.
    pub fn base_radius_m(&self) -> f64 {
        0.5 * self.base_diameter_m
    }

    /// Fineness ratio L/d.
    pub fn fineness(&self) -> f64 {
        self.length_m / self.base_diameter_m
    }

    /// Local radius r(x), m, at `x_m` from the tip (clamped to the nose).
    pub fn radius_m(&self, x_m: f64) -> f64 {
        let r = self.base_radius_m();
        r * self
            .shape
            .radius_ratio(x_m / self.length_m, self.length_m / r)
    }

    /// Local slope dr/dx at `x_m` from the tip.
    pub fn slope(&self, x_m: f64) -> f64 {
        let r = self.base_radius_m();
        r / self.length_m
            * self
                .shape
                .radius_ratio_slope(x_m / self.length_m, self.length_m / r)
    }

    /// Angle between the nose surface and the body axis at the nose-cylinder joint, rad
    /// (0 for the tangent ogive and the tangent parabola; Haack noses have a nonzero angle).
    pub fn joint_angle_rad(&self) -> f64 {
        self.slope(self.length_m).atan()
    }

    fn integrate(&self, f: impl Fn(f64, f64) -> f64) -> f64 {
        let r = self.base_radius_m();
        let lam = self.length_m / r;
        nose_nodes(NOSE_QUADRATURE_NODES)
            .map(|(xi, dxi)| {
                let rr = r * self.shape.radius_ratio(xi, lam);
                let slope = r / self.length_m * self.shape.radius_ratio_slope(xi, lam);
                f(rr, slope) * dxi * self.length_m
            })
            .sum()
    }

    /// Volume, m^3: integral of pi r^2 dx.
    pub fn volume_m3(&self) -> f64 {
        self.integrate(|r, _| std::f64::consts::PI * r * r)
    }

    /// Wetted (lateral surface) area, m^2: integral of 2 pi r sqrt(1 + r'^2) dx.
    pub fn wetted_area_m2(&self) -> f64 {
        self.integrate(|r, s| 2.0 * std::f64::consts::PI * r * (1.0 + s * s).sqrt())
    }

    /// Planform (side-projected) area, m^2: integral of 2 r dx.
    pub fn planform_area_m2(&self) -> f64 {
        self.integrate(|r, _| 2.0 * r)
    }

    /// Centroid of the planform area from the tip, m.
    pub fn planform_centroid_m(&self) -> f64 {
        let r = self.base_radius_m();
        let lam = self.length_m / r;
        let mut moment = 0.0;
        let mut area = 0.0;
        for (xi, dxi) in nose_nodes(NOSE_QUADRATURE_NODES) {
            let da = 2.0 * r * self.shape.radius_ratio(xi, lam) * dxi * self.length_m;
            moment += da * xi * self.length_m;
            area += da;
        }
        moment / area
    }
}
