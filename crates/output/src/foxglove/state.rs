//! The `srocket.RocketState` schema: its fields, and the JSON schema and protobuf descriptor
//! generated from them.

use serde_json::{Map, Value, json};

use super::STATE_SCHEMA_NAME;
use super::proto;

/// Kinds of fields of the state message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    /// A finite number.
    Number,
    /// An integer.
    Integer,
    /// A string.
    String,
    /// `{sec, nsec}`.
    Time,
    /// `{x, y, z}` of numbers.
    Vector3,
    /// `{x, y, z, w}` of numbers.
    Quaternion,
}

/// The fields of `srocket.RocketState`: name, kind, description (with the unit).
pub const STATE_FIELDS: &[(&str, FieldKind, &str)] = {
    use FieldKind::*;
    &[
        ("timestamp", Time, "Time of the state: launch epoch + t_s"),
        ("t_s", Number, "Time since liftoff, s"),
        (
            "phase",
            Integer,
            "Flight phase as a number: 0 powered, 1 coast",
        ),
        ("phase_name", String, "Flight phase: powered or coast"),
        (
            "leg",
            Integer,
            "Leg of the flight: 0 ascent (gamma_R >= 0), 1 descent (gamma_R < 0); \
             a plot filters on it (`/rocket/state{leg==0}`) to scale the ascent apart",
        ),
        (
            "altitude_m",
            Number,
            "Altitude above the reference sphere, m",
        ),
        (
            "altitude_km",
            Number,
            "Altitude above the reference sphere, km",
        ),
        ("latitude_deg", Number, "Geocentric latitude, deg"),
        ("longitude_deg", Number, "Longitude, deg"),
        (
            "downrange_km",
            Number,
            "Great-circle distance from the launch site on the sphere, km",
        ),
        (
            "position_map_m",
            Vector3,
            "Position relative to the launch site, site East-North-Up axes, m",
        ),
        ("speed_m_s", Number, "Earth-relative speed v_R, m/s"),
        (
            "velocity_enu_m_s",
            Vector3,
            "Earth-relative velocity, local East-North-Up axes, m/s",
        ),
        (
            "gamma_deg",
            Number,
            "Relative flight-path angle gamma_R, deg",
        ),
        (
            "heading_deg",
            Number,
            "Relative heading zeta_R from east towards north, deg",
        ),
        (
            "course_deg",
            Number,
            "Course over ground clockwise from north, deg",
        ),
        ("mass_kg", Number, "Mass, kg"),
        ("mach", Number, "Mach number"),
        (
            "reynolds",
            Number,
            "Reynolds number on the reference length",
        ),
        ("dynamic_pressure_pa", Number, "Dynamic pressure Q, Pa"),
        ("dynamic_pressure_kpa", Number, "Dynamic pressure Q, kPa"),
        ("alpha_deg", Number, "Angle of attack, deg"),
        ("beta_deg", Number, "Sideslip angle, deg"),
        ("sigma_deg", Number, "Bank angle sigma, deg"),
        (
            "alpha_total_deg",
            Number,
            "Total angle of attack (eq. 32), deg",
        ),
        ("q_alpha_total_pa_deg", Number, "Q alpha_tot, Pa deg"),
        ("q_alpha_total_kpa_deg", Number, "Q alpha_tot, kPa deg"),
        (
            "alpha_t_deg",
            Number,
            "In-plane thrust angle alpha_T (eq. 20), deg",
        ),
        (
            "beta_t_deg",
            Number,
            "Out-of-plane thrust angle beta_T (eq. 20), deg",
        ),
        ("roll_deg", Number, "Attitude roll phi (BA from LI), deg"),
        (
            "pitch_deg",
            Number,
            "Attitude pitch theta (BA from LI), deg",
        ),
        ("yaw_deg", Number, "Attitude yaw psi (BA from LI), deg"),
        (
            "q_body_from_ecef",
            Quaternion,
            "Attitude: rotates ECEF components into body components",
        ),
        ("r_ecef_m", Vector3, "Position, ECEF, m"),
        (
            "v_rel_ecef_m_s",
            Vector3,
            "Earth-relative velocity, ECEF, m/s",
        ),
        ("r_eci_m", Vector3, "Position, ECI, m"),
        ("v_eci_m_s", Vector3, "Inertial velocity, ECI, m/s"),
        ("cd", Number, "Drag coefficient"),
        ("cl", Number, "Lift coefficient"),
        ("cq", Number, "Side-force coefficient"),
        ("thrust_n", Number, "Thrust, N"),
        ("thrust_kn", Number, "Thrust, kN"),
        (
            "thrust_accel_m_s2",
            Number,
            "Thrust acceleration magnitude, m/s^2",
        ),
        (
            "aero_accel_m_s2",
            Number,
            "Applied aerodynamic acceleration magnitude, m/s^2",
        ),
        (
            "residual_accel_m_s2",
            Number,
            "Non-gravitational acceleration magnitude, m/s^2",
        ),
        (
            "drag_diagnostic_m_s2",
            Number,
            "Drag deceleration the atmosphere would exert, m/s^2",
        ),
    ]
};

fn time_schema(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "time",
        "description": description,
        "properties": {
            "sec": { "type": "integer", "minimum": 0 },
            "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 }
        },
        "required": ["sec", "nsec"]
    })
}

fn components_schema(description: &str, names: &[&str]) -> Value {
    let props: Map<String, Value> = names
        .iter()
        .map(|n| ((*n).to_string(), json!({ "type": "number" })))
        .collect();
    json!({
        "type": "object",
        "description": description,
        "properties": props,
        "required": names,
    })
}

/// The JSON schema of `srocket.RocketState`, generated from [`STATE_FIELDS`].
pub fn state_schema() -> Value {
    json_schema(
        STATE_SCHEMA_NAME,
        "State of an srocket flight at one instant, in convenient units",
        STATE_FIELDS,
    )
}

/// The JSON schema of a message of `fields` (an srocket protobuf message decoded to JSON, as
/// the tests read it back).
pub(crate) fn json_schema(
    title: &str,
    description: &str,
    fields: &[(&str, FieldKind, &str)],
) -> Value {
    let mut props = Map::new();
    for (name, kind, description) in fields {
        let p = match kind {
            FieldKind::Number => json!({ "type": "number", "description": description }),
            FieldKind::Integer => json!({ "type": "integer", "description": description }),
            FieldKind::String => json!({ "type": "string", "description": description }),
            FieldKind::Time => time_schema(description),
            FieldKind::Vector3 => components_schema(description, &["x", "y", "z"]),
            FieldKind::Quaternion => components_schema(description, &["x", "y", "z", "w"]),
        };
        props.insert((*name).to_string(), p);
    }
    let required: Vec<&str> = fields.iter().map(|f| f.0).collect();
    json!({
        "title": title,
        "description": description,
        "type": "object",
        "properties": props,
        "required": required,
    })
}

/// protobuf's `FieldDescriptorProto.Type` of a field kind, and the message type's name.
fn proto_type(kind: FieldKind) -> (i64, Option<&'static str>) {
    match kind {
        FieldKind::Number => (1, None),  // TYPE_DOUBLE
        FieldKind::Integer => (5, None), // TYPE_INT32
        FieldKind::String => (9, None),  // TYPE_STRING
        FieldKind::Time => (11, Some(".google.protobuf.Timestamp")),
        FieldKind::Vector3 => (11, Some(".foxglove.Vector3")),
        FieldKind::Quaternion => (11, Some(".foxglove.Quaternion")),
    }
}

/// The protobuf schema of `srocket.RocketState`: a `google.protobuf.FileDescriptorSet` (what an
/// MCAP schema record of encoding `protobuf` holds) of the vendored files it imports
/// (`foxglove/proto/RocketStateImports.bin`: `google.protobuf.Timestamp`, `foxglove.Vector3`,
/// `foxglove.Quaternion`) and `srocket/RocketState.proto`, built here from [`STATE_FIELDS`]:
/// field `i + 1` is `STATE_FIELDS[i]`. The descriptor messages and their field numbers are
/// protobuf's `google/protobuf/descriptor.proto`.
pub fn state_descriptor_set() -> Vec<u8> {
    descriptor_set("RocketState", STATE_FIELDS)
}

/// The `google.protobuf.FileDescriptorSet` of the message `srocket.<message>` of `fields`
/// (field `i + 1` is `fields[i]`), in the file `srocket/<message>.proto`, with the vendored
/// files it may import (see [`state_descriptor_set`]).
pub(crate) fn descriptor_set(message_name: &str, fields: &[(&str, FieldKind, &str)]) -> Vec<u8> {
    let mut message = Vec::with_capacity(2048);
    proto::push_bytes(&mut message, 1, message_name.as_bytes());
    for (i, (name, kind, _)) in fields.iter().enumerate() {
        let (ty, type_name) = proto_type(*kind);
        proto::push_nested(&mut message, 2, |f| {
            proto::push_bytes(f, 1, name.as_bytes());
            proto::push_int(f, 3, i as i64 + 1);
            proto::push_int(f, 4, 1); // LABEL_OPTIONAL
            proto::push_int(f, 5, ty);
            if let Some(t) = type_name {
                proto::push_bytes(f, 6, t.as_bytes());
            }
        });
    }
    let mut file = Vec::with_capacity(message.len() + 256);
    proto::push_bytes(
        &mut file,
        1,
        format!("srocket/{message_name}.proto").as_bytes(),
    );
    proto::push_bytes(&mut file, 2, b"srocket");
    for dep in [
        "google/protobuf/timestamp.proto",
        "foxglove/Vector3.proto",
        "foxglove/Quaternion.proto",
    ] {
        proto::push_bytes(&mut file, 3, dep.as_bytes());
    }
    proto::push_bytes(&mut file, 4, &message);
    proto::push_bytes(&mut file, 12, b"proto3");
    // a FileDescriptorSet is `repeated FileDescriptorProto file = 1`: appending one more file
    // to the vendored set's bytes is the set of all of them
    let mut set = ROCKET_STATE_IMPORTS.to_vec();
    proto::push_bytes(&mut set, 1, &file);
    set
}

/// The vendored descriptors `srocket.RocketState` imports.
const ROCKET_STATE_IMPORTS: &[u8] =
    include_bytes!("../../../../foxglove/proto/RocketStateImports.bin");
