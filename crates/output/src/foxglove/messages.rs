//! The messages of the log: frame transforms, location fixes and rocket states (protobuf),
//! log lines (JSON).

use dynamics::flight::{Phase, Sample};
use nalgebra::{UnitQuaternion, Vector3};
use serde_json::{Value, json};

use super::proto::{self, ProtoWriter};
use super::{FieldKind, STATE_FIELDS, time_json};
use crate::OutputError;
use crate::finite::FiniteGuard;
use crate::geo::{SiteFrame, course_from_north_rad, v_local_enu_m_s};

/// Foxglove's `LogLevel` INFO.
pub const LOG_LEVEL_INFO: u8 = 2;
/// Foxglove's `LogLevel` WARNING.
pub const LOG_LEVEL_WARNING: u8 = 3;

/// A `foxglove.FrameTransform`, protobuf-encoded (`foxglove/proto/foxglove/FrameTransform.proto`).
pub fn frame_transform(
    g: &mut FiniteGuard,
    unix_nanos: u64,
    parent: &str,
    child: &str,
    translation_m: &Vector3<f64>,
    rotation: &UnitQuaternion<f64>,
) -> Result<Vec<u8>, OutputError> {
    let mut w = ProtoWriter::new(g);
    w.time(1, unix_nanos);
    w.string(2, parent);
    w.string(3, child);
    w.vec3(4, "translation", translation_m)?;
    w.quat(5, "rotation", rotation)?;
    Ok(w.finish())
}

/// A `foxglove.FrameTransforms` (`transforms = 1`) of already encoded
/// `foxglove.FrameTransform` messages (from [`frame_transform`]).
pub fn frame_transforms(transforms: &[Vec<u8>]) -> Vec<u8> {
    let len: usize = transforms.iter().map(|t| t.len() + 3).sum();
    let mut out = Vec::with_capacity(len);
    for t in transforms {
        proto::push_bytes(&mut out, 1, t);
    }
    out
}

/// The rocket's color on the map.
const FIX_COLOR: [f64; 4] = [1.0, 0.45, 0.1, 1.0];

/// A `foxglove.LocationFix` of the rocket (frame `base_link`), with the course and the local
/// ENU velocity, protobuf-encoded (`foxglove/proto/foxglove/LocationFix.proto`). Latitude is
/// geocentric on the sphere; altitude is above the sphere.
pub fn location_fix(
    g: &mut FiniteGuard,
    unix_nanos: u64,
    s: &Sample,
) -> Result<Vec<u8>, OutputError> {
    let mut w = ProtoWriter::new(g);
    w.num(1, "latitude", s.latitude_rad.to_degrees())?;
    w.num(2, "longitude", s.longitude_rad.to_degrees())?;
    w.num(3, "altitude", s.altitude_m)?;
    w.packed_doubles(4, &[0.0; 9]);
    // position_covariance_type UNKNOWN
    w.int(5, 0);
    w.time(6, unix_nanos);
    w.string(7, "base_link");
    let mut color = Vec::with_capacity(36);
    for (i, c) in FIX_COLOR.iter().enumerate() {
        proto::push_double(&mut color, i as u32 + 1, *c);
    }
    w.message(8, &color);
    w.num(10, "heading", course_from_north_rad(s.heading_rad))?;
    w.vec3(11, "velocity", &v_local_enu_m_s(s))?;
    Ok(w.finish())
}

/// A `foxglove.Log` message.
pub fn log(unix_nanos: u64, level: u8, message: &str, file: &str) -> Value {
    json!({
        "timestamp": time_json(unix_nanos),
        "level": level,
        "message": message,
        "name": "srocket",
        "file": file,
        "line": 0,
    })
}

/// Phase as a number: 0 powered, 1 coast.
pub fn phase_number(p: Phase) -> i64 {
    match p {
        Phase::Powered => 0,
        Phase::Coast => 1,
    }
}

/// Leg of the flight as a number: 0 ascent (relative flight-path angle gamma_R >= 0), 1
/// descent.
pub fn leg_number(s: &Sample) -> i64 {
    if s.gamma_rad >= 0.0 { 0 } else { 1 }
}

/// The fields of an srocket message in the order of its table (`STATE_FIELDS`,
/// `PLOT_FIELDS`), numbered from 1 (the descriptor of `state::descriptor_set`): each write
/// checks its name against the table.
pub(super) struct StateWriter<'g> {
    pub(super) w: ProtoWriter<'g>,
    pub(super) next: usize,
    pub(super) fields: &'static [(&'static str, FieldKind, &'static str)],
}

impl StateWriter<'_> {
    fn field(&mut self, name: &str) -> u32 {
        debug_assert_eq!(self.fields[self.next].0, name, "field {}", self.next + 1);
        self.next += 1;
        self.next as u32
    }

    pub(super) fn num(&mut self, k: &str, v: f64) -> Result<(), OutputError> {
        let f = self.field(k);
        self.w.num(f, k, v)
    }

    pub(super) fn int(&mut self, k: &str, v: i64) {
        let f = self.field(k);
        self.w.int(f, v);
    }

    fn string(&mut self, k: &str, v: &str) {
        let f = self.field(k);
        self.w.string(f, v);
    }

    pub(super) fn time(&mut self, k: &str, unix_nanos: u64) {
        let f = self.field(k);
        self.w.time(f, unix_nanos);
    }

    fn vec3(&mut self, k: &str, v: &Vector3<f64>) -> Result<(), OutputError> {
        let f = self.field(k);
        self.w.vec3(f, k, v)
    }

    fn quat(&mut self, k: &str, q: &UnitQuaternion<f64>) -> Result<(), OutputError> {
        let f = self.field(k);
        self.w.quat(f, k, q)
    }
}

/// The `srocket.RocketState` message of a sample, protobuf-encoded (one per sample: the hot
/// path of a log).
pub fn rocket_state(
    g: &mut FiniteGuard,
    unix_nanos: u64,
    s: &Sample,
    site: &SiteFrame,
) -> Result<Vec<u8>, OutputError> {
    g.at(s.t_s);
    let deg = |x: f64| x.to_degrees();
    let mut w = StateWriter {
        w: ProtoWriter::new(g),
        next: 0,
        fields: STATE_FIELDS,
    };
    w.time("timestamp", unix_nanos);
    w.num("t_s", s.t_s)?;
    w.int("phase", phase_number(s.phase));
    w.string("phase_name", s.phase.name());
    w.int("leg", leg_number(s));
    w.num("altitude_m", s.altitude_m)?;
    w.num("altitude_km", s.altitude_m / 1000.0)?;
    w.num("latitude_deg", deg(s.latitude_rad))?;
    w.num("longitude_deg", deg(s.longitude_rad))?;
    w.num("downrange_km", site.downrange_km(&s.r_ecef_m))?;
    w.vec3("position_map_m", &site.r_enu_m(&s.r_ecef_m))?;
    w.num("speed_m_s", s.speed_m_s)?;
    w.vec3("velocity_enu_m_s", &v_local_enu_m_s(s))?;
    w.num("gamma_deg", deg(s.gamma_rad))?;
    w.num("heading_deg", deg(s.heading_rad))?;
    w.num("course_deg", deg(course_from_north_rad(s.heading_rad)))?;
    w.num("mass_kg", s.mass_kg)?;
    w.num("mach", s.mach)?;
    w.num("reynolds", s.reynolds)?;
    w.num("dynamic_pressure_pa", s.dynamic_pressure_pa)?;
    w.num("dynamic_pressure_kpa", s.dynamic_pressure_pa / 1000.0)?;
    w.num("alpha_deg", deg(s.alpha_rad))?;
    w.num("beta_deg", deg(s.beta_rad))?;
    w.num("sigma_deg", deg(s.sigma_rad))?;
    w.num("alpha_total_deg", deg(s.alpha_total_rad))?;
    w.num("q_alpha_total_pa_deg", s.q_alpha_total_pa_deg)?;
    w.num("q_alpha_total_kpa_deg", s.q_alpha_total_pa_deg / 1000.0)?;
    w.num("alpha_t_deg", deg(s.alpha_t_rad))?;
    w.num("beta_t_deg", deg(s.beta_t_rad))?;
    w.num("roll_deg", deg(s.roll_rad))?;
    w.num("pitch_deg", deg(s.pitch_rad))?;
    w.num("yaw_deg", deg(s.yaw_rad))?;
    w.quat("q_body_from_ecef", &s.q_body_from_ecef)?;
    w.vec3("r_ecef_m", &s.r_ecef_m)?;
    w.vec3("v_rel_ecef_m_s", &s.v_rel_ecef_m_s)?;
    w.vec3("r_eci_m", &s.r_eci_m)?;
    w.vec3("v_eci_m_s", &s.v_eci_m_s)?;
    w.num("cd", s.cd)?;
    w.num("cl", s.cl)?;
    w.num("cq", s.cq)?;
    w.num("thrust_n", s.thrust_n)?;
    w.num("thrust_kn", s.thrust_n / 1000.0)?;
    w.num("thrust_accel_m_s2", s.thrust_accel_m_s2)?;
    w.num("aero_accel_m_s2", s.aero_accel_m_s2)?;
    w.num("residual_accel_m_s2", s.residual_accel_m_s2)?;
    w.num("drag_diagnostic_m_s2", s.drag_diagnostic_m_s2)?;
    debug_assert_eq!(w.next, STATE_FIELDS.len());
    Ok(w.w.finish())
}
