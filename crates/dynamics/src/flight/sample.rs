//! Derived quantities at one instant ([`Sample`]): the state in every frame, the flight
//! condition, the aerodynamic angles and coefficients, the attitude and the accelerations (as
//! JSBSim's `FGAuxiliary` derives alpha, beta, Mach and qbar from the state).

use nalgebra::{UnitQuaternion, Vector3};

use super::layout::Layout;
use super::rhs::{Context, Segment, alpha_total_rad};
use crate::angles;
use crate::eom::State;
use crate::frames;
use crate::models::Phase;

/// Derived quantities at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time on the mission clock, s: since liftoff for a launch, [`super::Launch::time_s`] plus
    /// the time since the start for a flight that starts in flight.
    pub t_s: f64,
    /// Phase.
    pub phase: Phase,
    /// Position, ECEF, m.
    pub r_ecef_m: Vector3<f64>,
    /// Earth-relative velocity, ECEF, m/s.
    pub v_rel_ecef_m_s: Vector3<f64>,
    /// Position, ECI, m.
    pub r_eci_m: Vector3<f64>,
    /// Inertial velocity, ECI, m/s.
    pub v_eci_m_s: Vector3<f64>,
    /// Altitude above the Earth model's figure, m: above the sphere, or the height above the
    /// ellipsoid.
    pub altitude_m: f64,
    /// Latitude, rad: the geocentric La on the sphere, the geodetic latitude on the ellipsoid.
    pub latitude_rad: f64,
    /// Longitude lambda_G, rad.
    pub longitude_rad: f64,
    /// Relative flight-path angle gamma_R above the local horizontal (of the sphere, or of the
    /// ellipsoid), rad.
    pub gamma_rad: f64,
    /// Relative speed v_R, m/s.
    pub speed_m_s: f64,
    /// Relative heading zeta_R (east towards north) in the local horizontal (of the sphere, or of
    /// the ellipsoid), rad.
    pub heading_rad: f64,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Mach number.
    pub mach: f64,
    /// Reynolds number on the reference length.
    pub reynolds: f64,
    /// Dynamic pressure Q (eq. 31), Pa.
    pub dynamic_pressure_pa: f64,
    /// Angle of attack, rad.
    pub alpha_rad: f64,
    /// Sideslip, rad.
    pub beta_rad: f64,
    /// Bank angle sigma, rad.
    pub sigma_rad: f64,
    /// Total angle of attack (eq. 32), rad.
    pub alpha_total_rad: f64,
    /// Q alpha_tot, Pa deg (the paper's structural index).
    pub q_alpha_total_pa_deg: f64,
    /// In-plane thrust angle alpha_T (eq. 20) of the body x axis (the thrust axis; also given
    /// while coasting), rad.
    pub alpha_t_rad: f64,
    /// Out-of-plane thrust angle beta_T (eq. 20) of the body x axis, rad.
    pub beta_t_rad: f64,
    /// Attitude roll phi (BA from LI), rad.
    pub roll_rad: f64,
    /// Attitude pitch theta (BA from LI), rad.
    pub pitch_rad: f64,
    /// Attitude yaw psi (BA from LI), rad.
    pub yaw_rad: f64,
    /// Body attitude relative to ECEF (rotates ECEF components into body components).
    pub q_body_from_ecef: UnitQuaternion<f64>,
    /// Drag coefficient.
    pub cd: f64,
    /// Lift coefficient.
    pub cl: f64,
    /// Side-force coefficient.
    pub cq: f64,
    /// Thrust, N.
    pub thrust_n: f64,
    /// Magnitude of the thrust acceleration, m/s^2.
    pub thrust_accel_m_s2: f64,
    /// Magnitude of the applied aerodynamic acceleration, m/s^2 (0 above the ceiling).
    pub aero_accel_m_s2: f64,
    /// Magnitude of the non-gravitational acceleration (thrust + applied aero), m/s^2.
    pub residual_accel_m_s2: f64,
    /// Drag deceleration the atmosphere would exert even above the ceiling, m/s^2 (diagnostic
    /// of microgravity quality; not applied above the ceiling): Q S C_D / m with the current
    /// phase's aerodynamic model (the ogive's while coasting).
    pub drag_diagnostic_m_s2: f64,
}

impl<L: Layout> Context<'_, L> {
    /// The derived quantities at `(t_s, y)` in segment `seg`.
    pub(super) fn sample(&self, seg: Segment, t_s: f64, y: &State) -> Sample {
        let p = self.point(seg, t_s, y, false);
        let s = p.state.spherical.get();
        let (a, _) = self.aero_always(seg, &p);
        let dcm_ba_from_ecef = p.forces.dcm_ba_from_ecef;
        let dcm_rv_from_ecef =
            frames::dcm_rv_from_ecef(s.lat_rad, s.lon_rad, s.zeta_rad, s.gamma_rad);
        let sigma = if s.v_m_s > 0.0 {
            angles::aero_angles(&dcm_ba_from_ecef, &dcm_rv_from_ecef).sigma_rad
        } else {
            0.0
        };
        let alpha_total = alpha_total_rad(a.alpha_rad, a.beta_rad);
        let body_x_rv = dcm_rv_from_ecef * (dcm_ba_from_ecef.inverse() * Vector3::x());
        let (alpha_t, beta_t) = angles::thrust_angles(&body_x_rv);
        let dcm_ba_from_li = p.dcm_ba_from_eci * self.dcm_li_from_eci.inverse();
        let (roll, pitch, yaw) = angles::attitude_angles(&dcm_ba_from_li);
        let m = p.state.mass_kg;
        let applied = &p.forces.aero.force_ecef_n;
        let drag_diag = a.drag_n / m;
        // On the ellipsoid the position and the velocity's direction are reported in the local
        // geodetic frame; sigma and the thrust angles stay those of eq. (22)'s RV frame.
        let (altitude_m, latitude_rad, gamma_rad, heading_rad) = if self.earth.is_ellipsoid() {
            let g = self.earth.geodetic_from_ecef(&p.state.r_ecef_m);
            let v_uen =
                frames::dcm_lh_from_ecef(g.latitude_rad, g.longitude_rad) * p.state.v_rel_ecef_m_s;
            let (gamma, heading) = if s.v_m_s > 0.0 {
                (
                    (v_uen.x / s.v_m_s).clamp(-1.0, 1.0).asin(),
                    v_uen.z.atan2(v_uen.y),
                )
            } else {
                (0.0, 0.0)
            };
            (g.altitude_m, g.latitude_rad, gamma, heading)
        } else {
            (
                s.r_m - self.earth.radius_m,
                s.lat_rad,
                s.gamma_rad,
                s.zeta_rad,
            )
        };
        Sample {
            t_s,
            phase: seg.phase,
            r_ecef_m: p.state.r_ecef_m,
            v_rel_ecef_m_s: p.state.v_rel_ecef_m_s,
            r_eci_m: p.r_eci_m,
            v_eci_m_s: p.v_eci_m_s,
            altitude_m,
            latitude_rad,
            longitude_rad: s.lon_rad,
            gamma_rad,
            speed_m_s: s.v_m_s,
            heading_rad,
            mass_kg: m,
            mach: a.mach,
            reynolds: a.reynolds,
            dynamic_pressure_pa: a.dynamic_pressure_pa,
            alpha_rad: a.alpha_rad,
            beta_rad: a.beta_rad,
            sigma_rad: sigma,
            alpha_total_rad: alpha_total,
            q_alpha_total_pa_deg: a.dynamic_pressure_pa * alpha_total.to_degrees(),
            alpha_t_rad: alpha_t,
            beta_t_rad: beta_t,
            roll_rad: roll,
            pitch_rad: pitch,
            yaw_rad: yaw,
            q_body_from_ecef: UnitQuaternion::from_rotation_matrix(&dcm_ba_from_ecef),
            cd: a.coefficients.cd,
            cl: a.coefficients.cl,
            cq: a.coefficients.cq,
            thrust_n: p.thrust_n,
            thrust_accel_m_s2: p.thrust_n / m,
            aero_accel_m_s2: applied.norm() / m,
            residual_accel_m_s2: (p.forces.thrust_ecef_n + applied).norm() / m,
            drag_diagnostic_m_s2: drag_diag,
        }
    }
}
