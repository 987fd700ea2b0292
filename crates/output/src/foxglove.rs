//! Foxglove schemas and the messages srocket writes with them.
//!
//! The per-state messages (`/tf`, `/tf_static`, `/rocket/location`, `/rocket/state`,
//! `/rocket/scene`) are protobuf, the encoding the Foxglove SDK writes: eight bytes a number
//! instead of up to 24 characters of JSON, less than half the bytes to compress. Their
//! `foxglove.*` descriptors (`google.protobuf.FileDescriptorSet`s, imports included) are
//! vendored in `foxglove/proto/`, generated from `@foxglove/schemas` 2.1.0 by
//! `foxglove/proto/generate.sh`; the scenes sent once or when they change (`/rocket/trail`,
//! `/rocket/level`, `/rocket/sun`) and the event log (`foxglove.Log`) stay JSON, with the `foxglove.*`
//! JSON schemas vendored unchanged from the same npm package (MIT, Foxglove Technologies Inc),
//! see `foxglove/schemas/README.md`. srocket's own `srocket.RocketState` schema is generated
//! here from [`STATE_FIELDS`]: its protobuf descriptor ([`state_descriptor_set`]) and a JSON
//! schema ([`state_schema`]) that the tests check decoded states against, inside the subset
//! Foxglove's JSON-schema parser reads (objects with properties, one `type` per property, no
//! `null`, no type unions).
//!
//! One job per module: `state` (the `srocket.RocketState` fields and schemas), `json` (times,
//! vectors, quaternions), `writer` (JSON numbers and times straight into a buffer), `proto`
//! (protobuf fields straight into a buffer), `proto_json` (JSON values encoded through a
//! descriptor), `messages` (frame transforms, location fixes, logs, rocket states), `plot_state` (the
//! compact `srocket.PlotState` of `/rocket/plot`),
//! `primitives` (scene entities and their primitives), `scene_proto` (the per-state scene in
//! protobuf); the vendored schemas are here.

mod json;
mod messages;
mod plot_state;
mod primitives;
mod proto;
mod proto_json;
mod scene_proto;
mod state;
#[cfg(test)]
mod tests;
mod writer;

pub use json::{quat_json, sec_nsec, time_json, vec3_json};
pub use messages::{
    LOG_LEVEL_INFO, LOG_LEVEL_WARNING, frame_transform, frame_transforms, leg_number, location_fix,
    log, phase_number, rocket_state,
};
pub use plot_state::{PLOT_FIELDS, plot_descriptor_set, plot_schema, plot_state};
pub use primitives::{
    Entity, LINE_LOOP, LINE_STRIP, Rgba, SceneJson, arrow, arrow_sized, cylinder, line, pose_json,
    scene_update, text, triangles,
};
pub use scene_proto::SceneProto;
pub use state::{FieldKind, STATE_FIELDS, state_descriptor_set, state_schema};
pub(crate) use writer::push_num;

/// `foxglove.FrameTransform` JSON schema (vendored).
pub const FRAME_TRANSFORM_SCHEMA: &str =
    include_str!("../../../foxglove/schemas/FrameTransform.json");
/// `foxglove.FrameTransforms` JSON schema (vendored): every moving transform of one time step
/// in one message, so that the latest `/tf` message alone holds the whole moving tree (see
/// <https://docs.foxglove.dev/docs/sdk/schemas/frame-transforms>).
pub const FRAME_TRANSFORMS_SCHEMA: &str =
    include_str!("../../../foxglove/schemas/FrameTransforms.json");
/// `foxglove.LocationFix` JSON schema (vendored).
pub const LOCATION_FIX_SCHEMA: &str = include_str!("../../../foxglove/schemas/LocationFix.json");
/// `foxglove.Log` JSON schema (vendored).
pub const LOG_SCHEMA: &str = include_str!("../../../foxglove/schemas/Log.json");
/// `foxglove.SceneUpdate` JSON schema (vendored).
pub const SCENE_UPDATE_SCHEMA: &str = include_str!("../../../foxglove/schemas/SceneUpdate.json");
/// Name of srocket's state schema.
pub const STATE_SCHEMA_NAME: &str = "srocket.RocketState";
/// Name of srocket's plot schema (`/rocket/plot`).
pub const PLOT_SCHEMA_NAME: &str = "srocket.PlotState";
/// `foxglove.FrameTransform` protobuf descriptor set (vendored, `foxglove/proto/`).
pub const FRAME_TRANSFORM_DESCRIPTOR: &[u8] =
    include_bytes!("../../../foxglove/proto/FrameTransform.bin");
/// `foxglove.FrameTransforms` protobuf descriptor set (vendored, `foxglove/proto/`).
pub const FRAME_TRANSFORMS_DESCRIPTOR: &[u8] =
    include_bytes!("../../../foxglove/proto/FrameTransforms.bin");
/// `foxglove.LocationFix` protobuf descriptor set (vendored, `foxglove/proto/`).
pub const LOCATION_FIX_DESCRIPTOR: &[u8] =
    include_bytes!("../../../foxglove/proto/LocationFix.bin");
/// `foxglove.SceneUpdate` protobuf descriptor set (vendored, `foxglove/proto/`).
pub const SCENE_UPDATE_DESCRIPTOR: &[u8] =
    include_bytes!("../../../foxglove/proto/SceneUpdate.bin");
