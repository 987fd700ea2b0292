//! The three guidance laws of the paper's section 5, the gravity turn of unguided vehicles, and
//! a factory for them.

use std::f64::consts::FRAC_PI_2;

use dynamics::angles::{thrust_angles, wrap_pi};
use dynamics::flight::Launch;
use dynamics::frames::{
    Dcm, LaunchFrame, dcm_ba_from_li, dcm_rv_from_ecef, r2, r3,
    up_east_north_from_elevation_azimuth,
};
use dynamics::{Guidance, GuidanceInput, Phase};
use nalgebra::Vector3;

use crate::GuidanceError;
use crate::sun::{sun_at_site, sun_equatorial};

/// Below this horizontal length of a unit vector its azimuth is taken as undefined.
const VERTICAL_EPS: f64 = 1e-12;

/// LI yaw psi (azimuth from north towards east) of the launch heading zeta_R0 (measured from
/// east towards north): psi = pi/2 - zeta_R0, wrapped to (-pi, pi].
pub fn launch_azimuth_rad(heading_rad: f64) -> f64 {
    wrap_pi(FRAC_PI_2 - heading_rad)
}

/// Pitch and yaw (theta, psi) of a direction given in LI (N, E, D) components, so that with
/// roll 0 the body x axis points along it. A vertical direction takes `fallback_yaw_rad`.
fn pitch_yaw_of_li_direction(x_li: &Vector3<f64>, fallback_yaw_rad: f64) -> (f64, f64) {
    let horizontal = x_li.x.hypot(x_li.y);
    let theta = (-x_li.z).atan2(horizontal);
    let psi = if horizontal > VERTICAL_EPS * x_li.norm() {
        wrap_pi(x_li.y.atan2(x_li.x))
    } else {
        fallback_yaw_rad
    };
    (theta, psi)
}

/// The local geocentric east and north unit vectors at the unit radial `up` (ECEF); at a pole
/// east is taken along ECEF y.
fn east_north(up: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let east = Vector3::z().cross(up);
    let east = if east.norm() > VERTICAL_EPS {
        east / east.norm()
    } else {
        Vector3::y() // at a pole; any horizontal direction
    };
    (east, up.cross(&east))
}

/// BA from ECI with the body x axis along `x_ecef` and roll 0 in the LI Euler angles of the
/// launch frame whose LI-from-ECI rotation is `dcm_li_from_eci` (a law computes it once, from
/// [`LaunchFrame::dcm_li_from_eci`]; a vertical axis takes the yaw `fallback_yaw_rad`).
fn attitude_along(
    dcm_li_from_eci: &Dcm,
    x_ecef: &Vector3<f64>,
    input: &GuidanceInput,
    fallback_yaw_rad: f64,
) -> Dcm {
    let dcm_li_from_eci = *dcm_li_from_eci;
    let x_li = dcm_li_from_eci * (input.dcm_ecef_from_eci.inverse() * x_ecef);
    let (theta, psi) = pitch_yaw_of_li_direction(&x_li, fallback_yaw_rad);
    dcm_ba_from_li(0.0, theta, psi) * dcm_li_from_eci
}

fn check_finite(what: &'static str, value: f64) -> Result<(), GuidanceError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(GuidanceError::InvalidParameter {
            what,
            value,
            allowed: "must be finite",
        })
    }
}

fn check_pitch(what: &'static str, value: f64) -> Result<(), GuidanceError> {
    if value.is_finite() && (-FRAC_PI_2..=FRAC_PI_2).contains(&value) {
        Ok(())
    } else {
        Err(GuidanceError::InvalidParameter {
            what,
            value,
            allowed: "must lie in [-pi/2, pi/2] rad (Table 3)",
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Constant attitude, eq. (23)
// ---------------------------------------------------------------------------------------------

/// Constant-attitude guidance, eq. (23): (phi, theta, psi) fixed in LI for the whole flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantAttitude {
    frame: LaunchFrame,
    roll_rad: f64,
    pitch_rad: f64,
    yaw_rad: f64,
    dcm_ba_from_eci: Dcm,
}

impl ConstantAttitude {
    /// READING.md item 14 defaults: pitch = gamma_R0 (launch elevation), yaw = launch azimuth
    /// ([`launch_azimuth_rad`] of zeta_R0), roll 0.
    pub fn from_launch(launch: &Launch) -> Result<Self, GuidanceError> {
        Self::with_angles(
            launch,
            0.0,
            launch.elevation_rad,
            launch_azimuth_rad(launch.heading_rad),
        )
    }

    /// Explicit attitude angles (rad): roll and yaw any finite value (wrapped to (-pi, pi]),
    /// pitch in [-pi/2, pi/2].
    pub fn with_angles(
        launch: &Launch,
        roll_rad: f64,
        pitch_rad: f64,
        yaw_rad: f64,
    ) -> Result<Self, GuidanceError> {
        check_finite("constant_attitude.roll", roll_rad)?;
        check_pitch("constant_attitude.pitch", pitch_rad)?;
        check_finite("constant_attitude.yaw", yaw_rad)?;
        let frame = launch.frame();
        let (roll_rad, yaw_rad) = (wrap_pi(roll_rad), wrap_pi(yaw_rad));
        Ok(Self {
            frame,
            roll_rad,
            pitch_rad,
            yaw_rad,
            dcm_ba_from_eci: frame.dcm_ba_from_eci(roll_rad, pitch_rad, yaw_rad),
        })
    }

    /// (roll phi, pitch theta, yaw psi) relative to LI, rad.
    pub fn angles_rad(&self) -> (f64, f64, f64) {
        (self.roll_rad, self.pitch_rad, self.yaw_rad)
    }

    /// The launch frame.
    pub fn launch_frame(&self) -> &LaunchFrame {
        &self.frame
    }
}

impl Guidance for ConstantAttitude {
    fn name(&self) -> &str {
        "constant_attitude"
    }
    fn attitude(&self, _: &GuidanceInput) -> Dcm {
        self.dcm_ba_from_eci
    }
}

// ---------------------------------------------------------------------------------------------
// Near radial, eq. (24)
// ---------------------------------------------------------------------------------------------

/// Near-radial guidance, eq. (24) (READING.md item 15): the thrust axis lies in the vertical
/// plane of the Earth-relative velocity (beta_T = 0) at elevation
/// `gamma_R0 + (t/t_B)(pi/2 - gamma_R0)` above the local horizontal, i.e.
/// `alpha_T = gamma_R0 + (t/t_B)(pi/2 - gamma_R0) - gamma_R`. Roll 0 (phi = 0 in LI).
///
/// During the coast (READING.md item 17) the law keeps its burnout value: the body x axis
/// stays along the current local vertical (alpha_T + gamma_R = pi/2).
///
/// Where the horizontal relative velocity vanishes (vertical flight) the vertical plane is taken
/// at the launch heading zeta_R0; where x_B is along the LI vertical, the yaw is the launch
/// azimuth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NearRadial {
    /// LI from ECI of the launch frame (fixed for the flight: computed once).
    dcm_li_from_eci: Dcm,
    gamma_r0_rad: f64,
    heading0_rad: f64,
    launch_azimuth_rad: f64,
}

impl NearRadial {
    /// gamma_R0 = the launch elevation (the paper: "gamma_R0 = theta_0 ... equal to the initial
    /// flight path angle").
    pub fn from_launch(launch: &Launch) -> Result<Self, GuidanceError> {
        Self::with_initial_pitch(launch, launch.elevation_rad)
    }

    /// An explicit initial pitch gamma_R0 in [-pi/2, pi/2] rad.
    pub fn with_initial_pitch(launch: &Launch, gamma_r0_rad: f64) -> Result<Self, GuidanceError> {
        check_pitch("near_radial.initial_pitch", gamma_r0_rad)?;
        check_finite("launch.heading", launch.heading_rad)?;
        Ok(Self {
            dcm_li_from_eci: launch.frame().dcm_li_from_eci(),
            gamma_r0_rad,
            heading0_rad: launch.heading_rad,
            launch_azimuth_rad: launch_azimuth_rad(launch.heading_rad),
        })
    }

    /// gamma_R0, rad.
    pub fn initial_pitch_rad(&self) -> f64 {
        self.gamma_r0_rad
    }

    /// Commanded elevation of the thrust axis above the local horizontal,
    /// `alpha_T + gamma_R = gamma_R0 + (t/t_B)(pi/2 - gamma_R0)`, with t/t_B clamped to
    /// [0, 1] and 1 in the coast phase.
    pub fn commanded_elevation_rad(&self, t_s: f64, burn_time_s: f64, phase: Phase) -> f64 {
        let fraction = match phase {
            Phase::Coast => 1.0,
            Phase::Powered if burn_time_s > 0.0 => (t_s / burn_time_s).clamp(0.0, 1.0),
            Phase::Powered => 1.0,
        };
        self.gamma_r0_rad + fraction * (FRAC_PI_2 - self.gamma_r0_rad)
    }

    /// The thrust angles the law commands, eq. (24): (alpha_T, beta_T = 0), rad.
    pub fn commanded_thrust_angles_rad(&self, input: &GuidanceInput) -> (f64, f64) {
        let e = self.commanded_elevation_rad(input.t_s, input.burn_time_s, input.phase);
        (wrap_pi(e - input.spherical.get().gamma_rad), 0.0)
    }

    /// Unit thrust (body x) direction in ECEF.
    pub fn thrust_direction_ecef(&self, input: &GuidanceInput) -> Vector3<f64> {
        let r = input.r_ecef_m;
        let up = r / r.norm();
        let v = input.v_rel_ecef_m_s;
        let v_h = v - up * up.dot(&v);
        let along = if v_h.norm() > 1e-9 * v.norm().max(1.0) {
            v_h / v_h.norm()
        } else {
            // Vertical or zero relative velocity: the launch heading at the current place.
            let (east, north) = east_north(&up);
            east * self.heading0_rad.cos() + north * self.heading0_rad.sin()
        };
        let e = self.commanded_elevation_rad(input.t_s, input.burn_time_s, input.phase);
        up * e.sin() + along * e.cos()
    }
}

impl Guidance for NearRadial {
    fn name(&self) -> &str {
        "near_radial"
    }
    fn attitude(&self, input: &GuidanceInput) -> Dcm {
        let x_ecef = self.thrust_direction_ecef(input);
        attitude_along(
            &self.dcm_li_from_eci,
            &x_ecef,
            input,
            self.launch_azimuth_rad,
        )
    }
}

// ---------------------------------------------------------------------------------------------
// Sun pointing, eq. (25)-(29)
// ---------------------------------------------------------------------------------------------

/// Parameters of the sun-pointing law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SunPointingOptions {
    /// eta: largest angle between the thrust axis and the launch vertical r_0, rad
    /// (paper: 10 deg). In (0, pi/2].
    pub cone_half_angle_rad: f64,
    /// iota_s: requested angle of the sun's projection on the body y-z plane, from +y_B towards
    /// +z_B, rad (see the crate docs). Default pi/2 (sun on the +z_B side, roll 0).
    pub sun_body_angle_rad: f64,
}

impl Default for SunPointingOptions {
    fn default() -> Self {
        Self {
            cone_half_angle_rad: 10f64.to_radians(),
            sun_body_angle_rad: FRAC_PI_2,
        }
    }
}

/// Where the sun sits relative to the sun-pointing attitude (for logs and reports).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SunPointingReport {
    /// Sun unit vector, ECI (eq. 25).
    pub sun_eci: [f64; 3],
    /// Sun elevation lambda_0 above the launch horizontal, rad (eq. 26).
    pub sun_elevation_rad: f64,
    /// Sun azimuth xi_0 from north towards east at the site, rad.
    pub sun_azimuth_rad: f64,
    /// Thrust-axis elevation lambda_T = max(lambda_0, pi/2 - eta), rad.
    pub thrust_elevation_rad: f64,
    /// Thrust-axis azimuth xi_T = xi_0, rad.
    pub thrust_azimuth_rad: f64,
    /// The sun lies within eta of the launch vertical (so the thrust axis points at it).
    pub sun_inside_cone: bool,
    /// The sun is above the launch horizontal.
    pub sun_above_horizon: bool,
    /// Sun unit vector in body axes (x_B, y_B, z_B).
    pub sun_body: [f64; 3],
    /// Angle between the thrust axis x_B and the sun, rad.
    pub sun_off_axis_rad: f64,
    /// Achieved iota_s, rad; `None` when the sun lies on the x_B axis (iota_s undefined: the
    /// roll is then 0).
    pub sun_body_angle_rad: Option<f64>,
    /// Requested iota_s, rad.
    pub requested_sun_body_angle_rad: f64,
    /// eta, rad.
    pub cone_half_angle_rad: f64,
    /// Roll phi relative to LI, rad.
    pub roll_rad: f64,
    /// Pitch theta relative to LI (= lambda_T), rad.
    pub pitch_rad: f64,
    /// Yaw psi relative to LI (= xi_T), rad.
    pub yaw_rad: f64,
}

/// Sun-pointing guidance, eq. (25)-(29) (READING.md item 16): the attitude is fixed in LI for
/// the whole flight; the thrust axis points at the sun's azimuth xi_0 at elevation
/// `lambda_T = max(lambda_0, pi/2 - eta)` (the sun itself when it is within eta of the zenith);
/// the roll puts the sun at the requested body angle iota_s.
///
/// With lambda read as the elevation above the local horizontal (READING.md item 16) and the
/// LI Euler angles of this crate (theta = elevation, psi = azimuth from north), eq. (27) reduces
/// to theta = lambda_T, psi = xi_T. (Eq. (27) as printed, sin theta = cos l_T cos x_T, follows
/// the literal eq. (26), in which lambda_0 is an angle from the r_0-E_0 plane; it is not used.)
/// Eq. (28)-(29) are replaced by the direct construction: with `s' = R2(theta) R3(psi) s_LI`,
/// roll phi = atan2(s'_z, s'_y) - iota_s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SunPointing {
    sun_eci: Vector3<f64>,
    report: SunPointingReport,
    dcm_ba_from_eci: Dcm,
}

impl SunPointing {
    /// The sun at the launch epoch from the solar ephemeris ([`sun_equatorial`]).
    pub fn from_launch(
        launch: &Launch,
        options: SunPointingOptions,
    ) -> Result<Self, GuidanceError> {
        let sun = sun_equatorial(&launch.epoch)?;
        Self::with_sun_direction(launch, &sun.direction_eci(), options)
    }

    /// A given sun direction (ECI, any nonzero length), e.g. for tests or another ephemeris.
    pub fn with_sun_direction(
        launch: &Launch,
        sun_eci: &Vector3<f64>,
        options: SunPointingOptions,
    ) -> Result<Self, GuidanceError> {
        let eta = options.cone_half_angle_rad;
        if !(eta > 0.0 && eta <= FRAC_PI_2) {
            return Err(GuidanceError::InvalidParameter {
                what: "sun_pointing.cone_half_angle",
                value: eta,
                allowed: "must lie in (0, pi/2] rad",
            });
        }
        check_finite("sun_pointing.sun_body_angle", options.sun_body_angle_rad)?;
        let norm = sun_eci.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(GuidanceError::InvalidParameter {
                what: "sun_pointing.sun_direction_norm",
                value: norm,
                allowed: "must be finite and nonzero",
            });
        }
        let sun_eci = sun_eci / norm;
        let frame = launch.frame();
        let site = sun_at_site(&frame, &sun_eci); // eq. (26)
        let lambda_0 = site.elevation_rad;
        let xi_0 = site.azimuth_rad;
        let lambda_t = lambda_0.max(FRAC_PI_2 - eta);
        let xi_t = xi_0;
        let (theta, psi) = (lambda_t, xi_t);

        let dcm_li_from_eci = frame.dcm_li_from_eci();
        let sun_li = dcm_li_from_eci * sun_eci;
        let s1 = r2(theta) * r3(psi) * sun_li; // sun after pitch and yaw, before roll
        let rho = s1.y.hypot(s1.z);
        let iota_s = wrap_pi(options.sun_body_angle_rad);
        let (phi, achieved) = if rho > VERTICAL_EPS {
            let phi = wrap_pi(s1.z.atan2(s1.y) - iota_s);
            (phi, Some(iota_s))
        } else {
            (0.0, None)
        };
        let dcm_ba_from_li = dcm_ba_from_li(phi, theta, psi);
        let sun_body = dcm_ba_from_li * sun_li;
        let off_axis = sun_body.y.hypot(sun_body.z).atan2(sun_body.x);
        let report = SunPointingReport {
            sun_eci: [sun_eci.x, sun_eci.y, sun_eci.z],
            sun_elevation_rad: lambda_0,
            sun_azimuth_rad: xi_0,
            thrust_elevation_rad: lambda_t,
            thrust_azimuth_rad: xi_t,
            sun_inside_cone: lambda_0 >= FRAC_PI_2 - eta,
            sun_above_horizon: lambda_0 > 0.0,
            sun_body: [sun_body.x, sun_body.y, sun_body.z],
            sun_off_axis_rad: off_axis,
            sun_body_angle_rad: achieved,
            requested_sun_body_angle_rad: iota_s,
            cone_half_angle_rad: eta,
            roll_rad: phi,
            pitch_rad: theta,
            yaw_rad: psi,
        };
        Ok(Self {
            sun_eci,
            report,
            dcm_ba_from_eci: dcm_ba_from_li * dcm_li_from_eci,
        })
    }

    /// Where the sun sits in the body frame, and the angles of the law.
    pub fn report(&self) -> &SunPointingReport {
        &self.report
    }

    /// Thrust (body x) direction in the launch frame ALI (r_0 = up, E_0, N_0).
    pub fn thrust_direction_ali(&self) -> Vector3<f64> {
        up_east_north_from_elevation_azimuth(
            self.report.thrust_elevation_rad,
            self.report.thrust_azimuth_rad,
        )
    }
}

impl Guidance for SunPointing {
    fn name(&self) -> &str {
        "sun_pointing"
    }
    fn attitude(&self, _: &GuidanceInput) -> Dcm {
        self.dcm_ba_from_eci
    }
    fn sun_direction_eci(&self) -> Option<Vector3<f64>> {
        Some(self.sun_eci)
    }
}

// ---------------------------------------------------------------------------------------------
// Factory
// ---------------------------------------------------------------------------------------------

/// The attitude of the constant-attitude law relative to LI, rad; each angle left `None` takes
/// the default of [`ConstantAttitude::from_launch`] (roll 0, pitch gamma_R0, yaw the launch
/// azimuth).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ConstantAttitudeOptions {
    /// Roll phi, rad.
    pub roll_rad: Option<f64>,
    /// Pitch theta, rad.
    pub pitch_rad: Option<f64>,
    /// Yaw psi from north towards east, rad.
    pub yaw_rad: Option<f64>,
}

/// Which law to fly, with its parameters (SI, rad); the mission file and the command line map
/// onto this, and its defaults are the only ones.
// The pitch program's fixed-size table (768 bytes) keeps the spec and the law `Copy`; both are
// built once per study or flight, never in a hot loop.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GuidanceSpec {
    /// Eq. (23).
    ConstantAttitude(ConstantAttitudeOptions),
    /// Eq. (24). `None`: gamma_R0 = the launch elevation; otherwise that initial pitch.
    NearRadial(Option<f64>),
    /// Eq. (25)-(29).
    SunPointing(SunPointingOptions),
    /// Zero angle of attack after the rail (unguided, fin-stabilised vehicles).
    GravityTurn,
    /// A table of elevation and azimuth against time (guided vehicles).
    PitchProgram(PitchProgramSpec),
}

impl GuidanceSpec {
    /// The law's name as mission files and reports write it.
    pub fn name(&self) -> &'static str {
        match self {
            Self::ConstantAttitude(_) => "constant_attitude",
            Self::NearRadial(_) => "near_radial",
            Self::SunPointing(_) => "sun_pointing",
            Self::GravityTurn => "gravity_turn",
            Self::PitchProgram(_) => "pitch_program",
        }
    }
}

/// One of the three laws, built from the mission parameters.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GuidanceLaw {
    /// Eq. (23).
    ConstantAttitude(ConstantAttitude),
    /// Eq. (24).
    NearRadial(NearRadial),
    /// Eq. (25)-(29).
    SunPointing(SunPointing),
    /// Zero angle of attack.
    GravityTurn(GravityTurn),
    /// A table of attitudes against time.
    PitchProgram(PitchProgram),
}

impl GuidanceLaw {
    /// Builds the law of `spec` for `launch`.
    pub fn build(spec: &GuidanceSpec, launch: &Launch) -> Result<Self, GuidanceError> {
        Ok(match *spec {
            GuidanceSpec::ConstantAttitude(o) => {
                let (roll, pitch, yaw) = ConstantAttitude::from_launch(launch)?.angles_rad();
                Self::ConstantAttitude(ConstantAttitude::with_angles(
                    launch,
                    o.roll_rad.unwrap_or(roll),
                    o.pitch_rad.unwrap_or(pitch),
                    o.yaw_rad.unwrap_or(yaw),
                )?)
            }
            GuidanceSpec::NearRadial(None) => Self::NearRadial(NearRadial::from_launch(launch)?),
            GuidanceSpec::NearRadial(Some(g)) => {
                Self::NearRadial(NearRadial::with_initial_pitch(launch, g)?)
            }
            GuidanceSpec::SunPointing(options) => {
                Self::SunPointing(SunPointing::from_launch(launch, options)?)
            }
            GuidanceSpec::GravityTurn => Self::GravityTurn(GravityTurn::from_launch(launch)?),
            GuidanceSpec::PitchProgram(p) => Self::PitchProgram(PitchProgram::new(p, launch)),
        })
    }

    /// The sun-pointing report, for the sun-pointing law.
    pub fn sun_pointing_report(&self) -> Option<&SunPointingReport> {
        match self {
            Self::SunPointing(s) => Some(s.report()),
            _ => None,
        }
    }

    fn inner(&self) -> &dyn Guidance {
        match self {
            Self::ConstantAttitude(g) => g,
            Self::NearRadial(g) => g,
            Self::SunPointing(g) => g,
            Self::GravityTurn(g) => g,
            Self::PitchProgram(g) => g,
        }
    }
}

impl Guidance for GuidanceLaw {
    fn name(&self) -> &str {
        self.inner().name()
    }
    fn attitude(&self, input: &GuidanceInput) -> Dcm {
        self.inner().attitude(input)
    }
    fn sun_direction_eci(&self) -> Option<Vector3<f64>> {
        self.inner().sun_direction_eci()
    }
}

/// Thrust angles (alpha_T, beta_T) of eq. (20) that an attitude gives at a state: the body x
/// axis expressed in the RV frame of the state.
pub fn thrust_angles_of_attitude(dcm_ba_from_eci: &Dcm, input: &GuidanceInput) -> (f64, f64) {
    let s = input.spherical.get();
    let dcm_rv_from_eci =
        dcm_rv_from_ecef(s.lat_rad, s.lon_rad, s.zeta_rad, s.gamma_rad) * input.dcm_ecef_from_eci;
    let x_rv = dcm_rv_from_eci * (dcm_ba_from_eci.inverse() * Vector3::x());
    thrust_angles(&x_rv)
}

mod gravity_turn;
mod pitch_program;
#[cfg(test)]
mod tests;

pub use gravity_turn::GravityTurn;
pub use pitch_program::{MAX_PITCH_POINTS, PitchProgram, PitchProgramSpec};
