//! Rocket geometry: nose, cylindrical body, optional boattail, fin sets.
//!
//! All lengths in metres, positions measured from the nose tip along the body axis.
//!
//! Besides the types (the contract between sizing, prediction and the mission file) this module
//! computes the geometric quantities the prediction needs: the nose profile r(x) and its volume,
//! wetted and planform areas, the same for the cylinder and the boattail, and the planform of a
//! fin set (mean aerodynamic chord, aspect ratio, mid-chord sweep). [`Configuration::validate`]
//! checks every length and ratio and names the offending value.

use serde::{Deserialize, Serialize};

use crate::AeroError;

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

/// Fin section profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FinProfile {
    /// Symmetric double wedge (diamond).
    DoubleWedge,
    /// Flat plate with rounded leading edge and square trailing edge.
    FlatPlate,
    /// Modified double wedge / hexagonal.
    Hexagonal,
}

/// A set of identical trapezoidal fins equally spaced around the body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FinSet {
    /// Number of panels (3, 4, ...); the paper's sets have 4 in cruciform.
    pub count: u32,
    /// Root chord, m.
    pub root_chord_m: f64,
    /// Tip chord, m (0 for a delta).
    pub tip_chord_m: f64,
    /// Exposed semi-span of one panel (body surface to tip), m.
    pub span_m: f64,
    /// Leading-edge sweep angle, rad.
    pub le_sweep_rad: f64,
    /// Axial position of the root leading edge from the nose tip, m.
    pub le_position_m: f64,
    /// Maximum thickness: a fixed fraction of the chord, or a constant thickness.
    pub thickness: FinThickness,
    /// Section profile.
    pub profile: FinProfile,
}

/// How the maximum thickness of a fin section varies along the span.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FinThickness {
    /// The same thickness over chord t/c at every span station (the thickness tapers with the
    /// chord, as on machined or moulded fins).
    Ratio(f64),
    /// The same thickness in metres at every span station (a plate fin: plywood, aluminium or
    /// fibreglass sheet), so t/c grows from root to tip.
    Constant(f64),
}

impl FinSet {
    /// Planform area of one panel, m^2.
    pub fn panel_area_m2(&self) -> f64 {
        0.5 * (self.root_chord_m + self.tip_chord_m) * self.span_m
    }

    /// Thickness over chord on the mean aerodynamic chord.
    pub fn thickness_ratio_mac(&self) -> f64 {
        match self.thickness {
            FinThickness::Ratio(tau) => tau,
            FinThickness::Constant(t) => t / self.mean_aerodynamic_chord_m(),
        }
    }

    /// Largest thickness over chord of the panel: at the tip for a constant thickness
    /// (infinite on a pointed tip).
    pub fn thickness_ratio_max(&self) -> f64 {
        match self.thickness {
            FinThickness::Ratio(tau) => tau,
            FinThickness::Constant(t) => t / self.tip_chord_m,
        }
    }

    /// Integral of the thickness along the span, m^2 (the frontal area of a leading or a
    /// trailing edge of one panel, before sweep): t/c times the panel area, or t times the span.
    pub fn thickness_span_integral_m2(&self) -> f64 {
        match self.thickness {
            FinThickness::Ratio(tau) => tau * self.panel_area_m2(),
            FinThickness::Constant(t) => t * self.span_m,
        }
    }

    /// Area-weighted mean thickness over chord, (1/S) integral of (t/c) c dy: the t/c of the
    /// form factor of the skin friction (which acts on the area).
    pub fn thickness_ratio_area_mean(&self) -> f64 {
        self.thickness_span_integral_m2() / self.panel_area_m2()
    }

    /// Area-weighted mean of (t/c)^2, (1/S) integral of (t/c)^2 c dy: the thickness factor of
    /// the strip-integrated thin-airfoil wave drag. For a constant thickness t on the chord
    /// c(y) = c_r + (c_t - c_r) y/s this is t^2 s ln(c_r/c_t) / ((c_r - c_t) S), which exceeds
    /// (t/c_MAC)^2 because the thin tip sections count with the square of their t/c.
    pub fn thickness_ratio_square_mean(&self) -> f64 {
        match self.thickness {
            FinThickness::Ratio(tau) => tau * tau,
            FinThickness::Constant(t) => {
                let (cr, ct) = (self.root_chord_m, self.tip_chord_m);
                let x = (cr - ct) / cr;
                // integral of dy / c over the span = (s / c_r) ln(1/(1-x)) / x, with its series
                // 1 + x/2 + x^2/3 + ... near a rectangular panel (x -> 0)
                let log_ratio = if x.abs() < 1e-4 {
                    1.0 + x / 2.0 + x * x / 3.0
                } else {
                    -(-x).ln_1p() / x
                };
                t * t * self.span_m / cr * log_ratio / self.panel_area_m2()
            }
        }
    }
}

/// A complete axisymmetric configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Configuration {
    /// Nose.
    pub nose: Nose,
    /// Cylinder.
    pub body: Body,
    /// Optional boattail behind the cylinder.
    pub boattail: Option<Boattail>,
    /// Fin sets (canards, tails).
    pub fin_sets: Vec<FinSet>,
}

impl Configuration {
    /// Total length from nose tip to base, m.
    pub fn total_length_m(&self) -> f64 {
        self.nose.length_m + self.body.length_m + self.boattail.map_or(0.0, |b| b.length_m)
    }

    /// Reference diameter (the body's), m.
    pub fn reference_diameter_m(&self) -> f64 {
        self.body.diameter_m
    }

    /// Reference area pi d^2 / 4 (paper eq. 13), m^2.
    pub fn reference_area_m2(&self) -> f64 {
        std::f64::consts::PI * 0.25 * self.body.diameter_m.powi(2)
    }

    /// Reference length for the Reynolds number: the total length, m.
    pub fn reference_length_m(&self) -> f64 {
        self.total_length_m()
    }
}

/// Number of quadrature nodes used for the nose integrals (volume, wetted area, planform).
const NOSE_QUADRATURE_NODES: usize = 256;

/// Largest fin thickness over chord accepted anywhere on a panel (thin-airfoil methods).
pub const MAX_FIN_THICKNESS_RATIO: f64 = 0.3;

/// Largest fin leading-edge sweep, rad (80.2 deg); the sweep is at least 0 (no forward sweep).
pub const MAX_FIN_LE_SWEEP_RAD: f64 = 1.4;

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
    fn check(&self) -> Result<(), (&'static str, f64, &'static str)> {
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

impl FinSet {
    /// Taper ratio tip/root.
    pub fn taper_ratio(&self) -> f64 {
        self.tip_chord_m / self.root_chord_m
    }

    /// Mean aerodynamic chord of the trapezoidal panel, m:
    /// (2/3) (c_r + c_t - c_r c_t / (c_r + c_t)).
    pub fn mean_aerodynamic_chord_m(&self) -> f64 {
        let (cr, ct) = (self.root_chord_m, self.tip_chord_m);
        2.0 / 3.0 * (cr + ct - cr * ct / (cr + ct))
    }

    /// Aspect ratio of two panels joined at their roots, (2 s)^2 / (2 S) = 2 s^2 / S.
    pub fn aspect_ratio(&self) -> f64 {
        2.0 * self.span_m * self.span_m / self.panel_area_m2()
    }

    /// Sweep angle of the line at chord fraction `fraction` (0 = leading edge, 0.5 = mid-chord,
    /// 1 = trailing edge), rad: tan L_f = tan L_LE - f (c_r - c_t) / s.
    pub fn sweep_at_rad(&self, fraction: f64) -> f64 {
        (self.le_sweep_rad.tan() - fraction * (self.root_chord_m - self.tip_chord_m) / self.span_m)
            .atan()
    }

    /// Mid-chord sweep angle, rad.
    pub fn mid_chord_sweep_rad(&self) -> f64 {
        self.sweep_at_rad(0.5)
    }

    /// Exposed planform area of all panels, m^2.
    pub fn exposed_area_m2(&self) -> f64 {
        f64::from(self.count) * self.panel_area_m2()
    }

    /// Wetted area of all panels (both faces; thickness neglected), m^2.
    pub fn wetted_area_m2(&self) -> f64 {
        2.0 * self.exposed_area_m2()
    }

    /// Tip-to-tip span of a pair of opposite panels on a body of `body_diameter_m`, m.
    pub fn total_span_m(&self, body_diameter_m: f64) -> f64 {
        body_diameter_m + 2.0 * self.span_m
    }

    /// Axial position of the root trailing edge from the nose tip, m.
    pub fn root_te_position_m(&self) -> f64 {
        self.le_position_m + self.root_chord_m
    }

    /// Axial position of the tip trailing edge from the nose tip, m.
    pub fn tip_te_position_m(&self) -> f64 {
        self.le_position_m + self.span_m * self.le_sweep_rad.tan() + self.tip_chord_m
    }

    /// Axial position of the centroid of the panel area from the nose tip, m.
    pub fn area_centroid_m(&self) -> f64 {
        let (cr, ct, s) = (self.root_chord_m, self.tip_chord_m, self.span_m);
        let xt = s * self.le_sweep_rad.tan();
        // centroid of a trapezoid with parallel sides cr (LE at 0) and ct (LE at xt)
        let x = (xt * (cr + 2.0 * ct) / 3.0 + (cr * cr + cr * ct + ct * ct) / 3.0) / (cr + ct);
        self.le_position_m + x
    }
}

impl Configuration {
    /// Body base (aft) diameter, m: the boattail's aft diameter or the cylinder's.
    pub fn base_diameter_m(&self) -> f64 {
        self.boattail
            .map_or(self.body.diameter_m, |b| b.aft_diameter_m)
    }

    /// Body base area, m^2.
    pub fn base_area_m2(&self) -> f64 {
        std::f64::consts::PI * 0.25 * self.base_diameter_m().powi(2)
    }

    /// Fineness ratio of the whole body, l/d.
    pub fn fineness(&self) -> f64 {
        self.total_length_m() / self.body.diameter_m
    }

    /// Wetted area of the body of revolution (nose, cylinder, boattail), m^2.
    pub fn body_wetted_area_m2(&self) -> f64 {
        self.nose.wetted_area_m2()
            + self.body.wetted_area_m2()
            + self
                .boattail
                .map_or(0.0, |b| b.wetted_area_m2(self.body.diameter_m))
    }

    /// Planform area of the body of revolution, m^2.
    pub fn body_planform_area_m2(&self) -> f64 {
        self.nose.planform_area_m2()
            + self.body.planform_area_m2()
            + self
                .boattail
                .map_or(0.0, |b| b.planform_area_m2(self.body.diameter_m))
    }

    /// Volume of the body of revolution, m^3.
    pub fn body_volume_m3(&self) -> f64 {
        self.nose.volume_m3()
            + self.body.volume_m3()
            + self
                .boattail
                .map_or(0.0, |b| b.volume_m3(self.body.diameter_m))
    }

    /// Checks every length and ratio; the error names the quantity, its value and the allowed
    /// range.
    pub fn validate(&self) -> Result<(), AeroError> {
        fn err(what: impl Into<String>, value: f64, allowed: &str) -> AeroError {
            AeroError::InvalidGeometry {
                what: what.into(),
                value,
                allowed: allowed.to_string(),
            }
        }
        let positive = |what: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(err(what, v, "finite and > 0 m"))
            }
        };
        positive("nose.length_m", self.nose.length_m)?;
        positive("nose.base_diameter_m", self.nose.base_diameter_m)?;
        positive("body.diameter_m", self.body.diameter_m)?;
        if !(self.body.length_m.is_finite() && self.body.length_m >= 0.0) {
            return Err(err(
                "body.length_m",
                self.body.length_m,
                "finite and >= 0 m",
            ));
        }
        let d = self.body.diameter_m;
        if (self.nose.base_diameter_m - d).abs() > 1e-9 * d {
            return Err(err(
                "nose.base_diameter_m",
                self.nose.base_diameter_m,
                &format!("equal to body.diameter_m = {d} m"),
            ));
        }
        self.nose
            .shape
            .check()
            .map_err(|(what, value, allowed)| err(what, value, allowed))?;
        // a circular arc tangent to the cylinder reaches the axis only if L >= R (L = R: a
        // hemisphere)
        if self.nose.shape == NoseShape::TangentOgive
            && self.nose.length_m < self.nose.base_radius_m()
        {
            return Err(err(
                "nose.length_m (tangent ogive)",
                self.nose.length_m,
                &format!(
                    ">= the base radius {} m (a shorter tangent ogive does not close)",
                    self.nose.base_radius_m()
                ),
            ));
        }
        if let Some(bt) = self.boattail {
            positive("boattail.length_m", bt.length_m)?;
            if !(bt.aft_diameter_m > 0.0 && bt.aft_diameter_m <= d) {
                return Err(err(
                    "boattail.aft_diameter_m",
                    bt.aft_diameter_m,
                    &format!("0 < aft diameter <= body diameter {d} m"),
                ));
            }
        }
        let l = self.total_length_m();
        for (i, f) in self.fin_sets.iter().enumerate() {
            let p = |name: &str| format!("fin_sets[{i}].{name}");
            if !(1..=8).contains(&f.count) {
                return Err(err(p("count"), f64::from(f.count), "1..=8 panels"));
            }
            positive(&p("root_chord_m"), f.root_chord_m)?;
            positive(&p("span_m"), f.span_m)?;
            if !(f.tip_chord_m.is_finite()
                && f.tip_chord_m >= 0.0
                && f.tip_chord_m <= f.root_chord_m)
            {
                return Err(err(
                    p("tip_chord_m"),
                    f.tip_chord_m,
                    &format!("0 <= tip chord <= root chord {} m", f.root_chord_m),
                ));
            }
            if !(f.le_sweep_rad.is_finite()
                && (0.0..=MAX_FIN_LE_SWEEP_RAD).contains(&f.le_sweep_rad))
            {
                return Err(err(
                    p("le_sweep_rad"),
                    f.le_sweep_rad,
                    "0 <= sweep <= 1.4 rad (80 deg)",
                ));
            }
            match f.thickness {
                FinThickness::Ratio(tau) => {
                    if !(tau > 0.0 && tau <= MAX_FIN_THICKNESS_RATIO) {
                        return Err(err(
                            p("thickness_ratio"),
                            tau,
                            &format!("0 < t/c <= {MAX_FIN_THICKNESS_RATIO}"),
                        ));
                    }
                }
                FinThickness::Constant(t) => {
                    // t/c is largest at the tip: a pointed tip cannot have a constant thickness
                    let t_max = MAX_FIN_THICKNESS_RATIO * f.tip_chord_m;
                    if !(t > 0.0 && t <= t_max) {
                        return Err(err(
                            p("thickness_m"),
                            t,
                            &format!(
                                "0 < thickness <= {t_max:.5} m (t/c <= {MAX_FIN_THICKNESS_RATIO} at the tip chord {} m)",
                                f.tip_chord_m
                            ),
                        ));
                    }
                }
            }
            if !(f.le_position_m.is_finite() && f.le_position_m >= 0.0) {
                return Err(err(
                    p("le_position_m"),
                    f.le_position_m,
                    "finite and >= 0 m",
                ));
            }
            let te = f.root_te_position_m();
            if te > l * (1.0 + 1e-9) {
                return Err(err(
                    p("le_position_m"),
                    f.le_position_m,
                    &format!("root trailing edge ({te} m) inside the body length {l} m"),
                ));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn nose(shape: NoseShape) -> Nose {
        Nose {
            shape,
            length_m: 3.0,
            base_diameter_m: 1.0,
        }
    }

    fn config() -> Configuration {
        Configuration {
            nose: nose(NoseShape::TANGENT_PARABOLA),
            body: Body {
                diameter_m: 1.0,
                length_m: 10.0,
            },
            boattail: None,
            fin_sets: vec![FinSet {
                count: 4,
                root_chord_m: 1.0,
                tip_chord_m: 0.5,
                span_m: 1.0,
                le_sweep_rad: 0.3,
                le_position_m: 12.0,
                thickness: FinThickness::Ratio(0.05),
                profile: FinProfile::DoubleWedge,
            }],
        }
    }

    #[test]
    fn profiles_start_at_zero_and_end_at_the_base_radius() {
        for shape in [
            NoseShape::Parabolic { k: 0.5 },
            NoseShape::TANGENT_PARABOLA,
            NoseShape::Power { n: 0.5 },
            NoseShape::TangentOgive,
            NoseShape::Cone,
            NoseShape::Haack { c: 1.0 / 3.0 },
            NoseShape::Ellipsoid,
        ] {
            let n = nose(shape);
            assert!(n.radius_m(0.0).abs() < 1e-12, "{shape:?} tip");
            assert!((n.radius_m(3.0) - 0.5).abs() < 1e-12, "{shape:?} base");
            // the analytic slope matches a central difference
            for x in [0.5, 1.5, 2.5] {
                let h = 1e-6;
                let fd = (n.radius_m(x + h) - n.radius_m(x - h)) / (2.0 * h);
                assert!(
                    (n.slope(x) - fd).abs() < 1e-6,
                    "{shape:?} x {x}: {} vs {fd}",
                    n.slope(x)
                );
            }
        }
        // tangent noses have no joint angle
        assert!(nose(NoseShape::TangentOgive).joint_angle_rad().abs() < 1e-9);
        assert!(nose(NoseShape::TANGENT_PARABOLA).joint_angle_rad().abs() < 1e-12);
    }

    #[test]
    fn nose_integrals_match_closed_forms() {
        let (r, l) = (0.5_f64, 3.0_f64);
        let cone = nose(NoseShape::Cone);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-4 * b;
        assert!(close(cone.volume_m3(), PI * r * r * l / 3.0));
        assert!(close(
            cone.wetted_area_m2(),
            PI * r * (r * r + l * l).sqrt()
        ));
        assert!(close(cone.planform_area_m2(), r * l));
        // tangent parabola: V = 8/15 pi R^2 L, planform 4/3 R L
        let par = nose(NoseShape::TANGENT_PARABOLA);
        assert!(close(par.volume_m3(), 8.0 / 15.0 * PI * r * r * l));
        assert!(close(par.planform_area_m2(), 4.0 / 3.0 * r * l));
        // half prolate spheroid: V = 2/3 pi R^2 L
        assert!(close(
            nose(NoseShape::Ellipsoid).volume_m3(),
            2.0 / 3.0 * PI * r * r * l
        ));
        // von Karman: V = pi R^2 L / 2 (Haack C = 0)
        assert!(close(
            nose(NoseShape::Haack { c: 0.0 }).volume_m3(),
            0.5 * PI * r * r * l
        ));
    }

    #[test]
    fn fin_planform_quantities() {
        let f = config().fin_sets[0];
        // MAC of a trapezoid with c_r 1, c_t 0.5: 2/3 (1.5 - 0.5/1.5) = 7/9
        assert!((f.mean_aerodynamic_chord_m() - 7.0 / 9.0).abs() < 1e-12);
        assert!((f.aspect_ratio() - 2.0 / 0.75).abs() < 1e-12);
        let mid = f.mid_chord_sweep_rad();
        assert!((mid.tan() - (0.3f64.tan() - 0.25)).abs() < 1e-12);
        assert!((f.exposed_area_m2() - 3.0).abs() < 1e-12);
        assert!((f.wetted_area_m2() - 6.0).abs() < 1e-12);
    }

    /// Midpoint-rule span integral of g(t/c(y), c(y)) over one panel, divided by its area.
    fn span_mean(f: &FinSet, g: impl Fn(f64, f64) -> f64) -> f64 {
        let n = 20_000;
        let dy = f.span_m / n as f64;
        let sum: f64 = (0..n)
            .map(|i| {
                let eta = (i as f64 + 0.5) / n as f64;
                let c = f.root_chord_m + eta * (f.tip_chord_m - f.root_chord_m);
                let t = match f.thickness {
                    FinThickness::Ratio(tau) => tau * c,
                    FinThickness::Constant(t) => t,
                };
                g(t / c, c) * dy
            })
            .sum();
        sum / f.panel_area_m2()
    }

    #[test]
    fn constant_thickness_means_match_a_span_quadrature() {
        // closed forms against a 20000-point midpoint rule (error ~1e-9 here)
        for (root, tip) in [(1.0, 0.5), (1.0, 0.999_99), (1.0, 0.1), (0.08585, 0.05499)] {
            let mut f = config().fin_sets[0];
            f.root_chord_m = root;
            f.tip_chord_m = tip;
            f.thickness = FinThickness::Constant(0.02 * tip);
            let sq = span_mean(&f, |tc, c| tc * tc * c);
            let lin = span_mean(&f, |tc, c| tc * c);
            assert!(
                (f.thickness_ratio_square_mean() - sq).abs() < 1e-7 * sq,
                "{root}/{tip}: {} vs {sq}",
                f.thickness_ratio_square_mean()
            );
            assert!((f.thickness_ratio_area_mean() - lin).abs() < 1e-7 * lin);
            assert!((f.thickness_ratio_max() - 0.02).abs() < 1e-12);
            // the thin tip counts with (t/c)^2: above the square of t/c on the MAC
            assert!(f.thickness_ratio_square_mean() >= f.thickness_ratio_mac().powi(2) * 0.999_999);
        }
        // a rectangular panel: both descriptions are the same fin
        let mut a = config().fin_sets[0];
        a.tip_chord_m = a.root_chord_m;
        let mut b = a;
        a.thickness = FinThickness::Ratio(0.04);
        b.thickness = FinThickness::Constant(0.04 * a.root_chord_m);
        for (x, y) in [
            (a.thickness_ratio_mac(), b.thickness_ratio_mac()),
            (a.thickness_ratio_area_mean(), b.thickness_ratio_area_mean()),
            (
                a.thickness_ratio_square_mean(),
                b.thickness_ratio_square_mean(),
            ),
            (
                a.thickness_span_integral_m2(),
                b.thickness_span_integral_m2(),
            ),
        ] {
            assert!((x - y).abs() < 1e-12 * x.abs(), "{x} vs {y}");
        }
        // the Arcas fins (t = 0.381 cm): (t/c)^2 strip mean 4.9 % above (t/c_MAC)^2
        let mut arcas = config().fin_sets[0];
        arcas.root_chord_m = 0.08585;
        arcas.tip_chord_m = 0.05499;
        arcas.span_m = 0.05342;
        arcas.thickness = FinThickness::Constant(0.00381);
        let ratio = arcas.thickness_ratio_square_mean() / arcas.thickness_ratio_mac().powi(2);
        assert!((ratio - 1.049).abs() < 0.002, "{ratio}");
    }

    #[test]
    fn constant_thickness_needs_a_tip_chord() {
        let mut c = config();
        c.fin_sets[0].thickness = FinThickness::Constant(0.1); // t/c 0.2 at the 0.5 m tip
        assert!(c.validate().is_ok());
        c.fin_sets[0].thickness = FinThickness::Constant(0.2); // 0.4 at the tip
        assert!(matches!(
            c.validate(),
            Err(AeroError::InvalidGeometry { what, .. }) if what == "fin_sets[0].thickness_m"
        ));
        c.fin_sets[0].tip_chord_m = 0.0;
        c.fin_sets[0].thickness = FinThickness::Constant(0.001);
        match c.validate() {
            Err(AeroError::InvalidGeometry { what, allowed, .. }) => {
                assert_eq!(what, "fin_sets[0].thickness_m");
                assert!(allowed.contains("tip chord 0 m"), "{allowed}");
            }
            other => panic!("expected InvalidGeometry, got {other:?}"),
        }
    }

    #[test]
    fn validate_names_the_value_and_the_range() {
        assert!(config().validate().is_ok());
        let mut c = config();
        c.fin_sets[0].thickness = FinThickness::Ratio(0.4);
        match c.validate() {
            Err(AeroError::InvalidGeometry {
                what,
                value,
                allowed,
            }) => {
                assert_eq!(what, "fin_sets[0].thickness_ratio");
                assert_eq!(value, 0.4);
                assert!(allowed.contains("0.3"), "{allowed}");
            }
            other => panic!("expected InvalidGeometry, got {other:?}"),
        }
        let mut c = config();
        c.fin_sets[0].le_position_m = 12.5; // trailing edge at 13.5 > 13
        assert!(matches!(
            c.validate(),
            Err(AeroError::InvalidGeometry { .. })
        ));
        let mut c = config();
        c.body.length_m = -1.0;
        assert!(matches!(
            c.validate(),
            Err(AeroError::InvalidGeometry { .. })
        ));
        let mut c = config();
        c.nose.shape = NoseShape::Power { n: 0.0 };
        assert!(matches!(
            c.validate(),
            Err(AeroError::InvalidGeometry { .. })
        ));
        // a tangent ogive shorter than its base radius does not close
        let mut c = config();
        c.fin_sets.clear(); // the shorter nose would move the fins off the body
        c.nose.shape = NoseShape::TangentOgive;
        c.nose.length_m = 0.9 * c.nose.base_radius_m();
        match c.validate() {
            Err(AeroError::InvalidGeometry { what, .. }) => {
                assert_eq!(what, "nose.length_m (tangent ogive)")
            }
            other => panic!("expected InvalidGeometry, got {other:?}"),
        }
        c.nose.length_m = c.nose.base_radius_m(); // the hemisphere is allowed
        assert!(c.validate().is_ok(), "{:?}", c.validate());
        let mut c = config();
        c.boattail = Some(Boattail {
            length_m: 0.5,
            aft_diameter_m: 1.2,
        });
        assert!(matches!(
            c.validate(),
            Err(AeroError::InvalidGeometry { .. })
        ));
    }
}
