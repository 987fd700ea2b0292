//! The MCAP writer: one flight as a Foxglove-ready, zstd-compressed, chunked and indexed file.
//!
//! Topics (every message's `timestamp` equals its log time, the launch epoch plus the time since
//! liftoff). The per-state topics (`/tf`, `/tf_static`, `/rocket/location`, `/rocket/state`,
//! `/rocket/plot`, `/rocket/scene`) are protobuf with `google.protobuf.FileDescriptorSet` schemas (the Foxglove
//! SDK's encoding; vendored `foxglove/proto/`, see `foxglove.rs`), the other scenes and the log JSON
//! with `jsonschema` schemas (vendored `foxglove/schemas/`):
//!
//! | topic | schema | content |
//! |---|---|---|
//! | `/tf_static` | `foxglove.FrameTransform` | `earth` (ECEF) -> `map` (launch-site ENU), once at t = 0 |
//! | `/tf` | `foxglove.FrameTransforms` | one message per time step holding both moving transforms: `map` -> `base_link` (rocket position in ENU and attitude) and `map` -> `rocket_enu` (same position, ENU axes: a camera frame that keeps "up" up) |
//! | `/rocket/location` | `foxglove.LocationFix` | latitude, longitude, altitude, course, ENU velocity |
//! | `/rocket/state` | `srocket.RocketState` | every `Sample` field in convenient units |
//! | `/rocket/plot` | `srocket.PlotState` | the plotted fields of `/rocket/state`, at the states that draw them to 0.1 % of their range (`plot_keep.rs`: a Plot panel reads its topic's whole history message by message) |
//! | `/rocket/scene` | `foxglove.SceneUpdate` | at every state: the scaled rocket, the Sun direction, the trajectory so far (a line strip of at most `max_trajectory_points`) |
//! | `/rocket/level` | `foxglove.SceneUpdate` | the microgravity level, once at t = 0 |
//! | `/rocket/marker` | `foxglove.SceneUpdate` | the rocket's label (fixed size on the screen, frame-locked in `rocket_enu`), once at t = 0 |
//! | `/events` | `foxglove.Log` | one message per located event (and each spent stage's impact) |
//! | `/events/list` | `srocket.EventList` (JSON) | with each `/events` message: every event so far (`event_list.rs`: a seek restores only the latest message) |
//!
//! A staged vehicle's spent stages are in `/rocket/scene` too, from their separation on: each its
//! own entity (`spent_stage_N`: a grey marker, its label and its track so far), drawn where it is
//! at the message's time and where it lies once it has come down.
//!
//! The seek rule: at any time t, the latest message of each topic at or before t draws the
//! whole scene (a seek restores only those): `/tf` carries every moving frame, `/rocket/scene`
//! the rocket and the trail's last segment, `/rocket/trail` the rest of the trail so far, and what never changes (`earth` -> `map`, the level,
//! the Sun arrow that follows `rocket_enu`) is on topics of its own, sent once at t = 0. One state per time step, strictly increasing. The mission file is an attachment; the sizing is the metadata
//! record "sizing"; run information is the metadata record "srocket".

use std::borrow::Cow;
use std::collections::BTreeMap;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use dynamics::flight::{EventKind, Phase, Sample};
use mcap::records::{MessageHeader, Metadata};
use nalgebra::UnitQuaternion;
use serde_json::Value;

use crate::atomic::AtomicFile;
use crate::event_list::{EVENT_LIST_SCHEMA_NAME, EventList, EventRow, event_list_schema};
use crate::finite::{FiniteGuard, NonFinitePolicy, ensure_no_null};
use crate::foxglove::{self as fx, Rgba};
use crate::geo::SiteFrame;
use crate::scene::{level_entity, marker_entity, rocket_entity, sun_entity};
use crate::trail::Trail;
use crate::{FlightRecord, FlightSink, OutputError, TimelineItem, timeline};

/// Color of the trajectory line strip.
const TRAIL_COLOR: Rgba = Rgba(1.0, 0.55, 0.1, 1.0);

/// Presentation options of the MCAP writer.
#[derive(Debug, Clone, PartialEq)]
pub struct McapOptions {
    /// Scale factor of the rocket model in the 3D scene (a real 8 m rocket is invisible from
    /// 100 km away).
    pub model_scale: f64,
    /// Largest number of points of the trajectory line strip on `/rocket/trail` (decimated
    /// beyond that, see
    /// `Trail`).
    pub max_trajectory_points: usize,
    /// What to do with NaN or infinite values.
    pub non_finite: NonFinitePolicy,
    /// Target uncompressed chunk size, bytes.
    pub chunk_size_bytes: u64,
    /// zstd level (0: the library's default, 3).
    pub zstd_level: u32,
}

impl Default for McapOptions {
    fn default() -> Self {
        Self {
            model_scale: 200.0,
            max_trajectory_points: 128,
            non_finite: NonFinitePolicy::Reject,
            chunk_size_bytes: mcap::WriteOptions::DEFAULT_CHUNK_SIZE,
            // level 1 (zstd's "fast" strategy): on these logs, whose per-state messages
            // repeat long runs of the previous ones, both faster and smaller than the default 3
            // (bench `mcap_write`, README "Foxglove")
            zstd_level: 1,
        }
    }
}

/// What one MCAP write produced.
#[derive(Debug, Clone, PartialEq)]
pub struct McapWriteSummary {
    /// The finished file.
    pub path: PathBuf,
    /// Messages written.
    pub messages: u64,
    /// Non-finite values replaced (0 under `NonFinitePolicy::Reject`).
    pub replaced_non_finite: u64,
}

/// Writes MCAP files, either to one fixed path or to `<dir>/<record name>.mcap`.
#[derive(Debug, Clone)]
pub struct McapSink {
    target: Target,
    options: McapOptions,
    written: Vec<McapWriteSummary>,
}

#[derive(Debug, Clone)]
enum Target {
    File(PathBuf),
    Dir(PathBuf),
}

impl McapSink {
    /// Writes every record to `path` (a later record replaces an earlier file).
    pub fn to_file(path: impl Into<PathBuf>) -> Self {
        Self {
            target: Target::File(path.into()),
            options: McapOptions::default(),
            written: vec![],
        }
    }

    /// Writes each record to `<dir>/<name>.mcap` (name sanitized to `[A-Za-z0-9._-]`).
    pub fn in_dir(dir: impl Into<PathBuf>) -> Self {
        Self {
            target: Target::Dir(dir.into()),
            options: McapOptions::default(),
            written: vec![],
        }
    }

    /// With these options.
    pub fn with_options(mut self, options: McapOptions) -> Self {
        self.options = options;
        self
    }

    /// Where `record` goes.
    pub fn path_for(&self, record: &FlightRecord<'_>) -> PathBuf {
        match &self.target {
            Target::File(p) => p.clone(),
            Target::Dir(d) => d.join(format!("{}.mcap", sanitize(record.name))),
        }
    }

    /// Files written so far.
    pub fn written(&self) -> &[McapWriteSummary] {
        &self.written
    }
}

impl FlightSink for McapSink {
    fn write(&mut self, record: &FlightRecord<'_>) -> Result<(), OutputError> {
        let path = self.path_for(record);
        let summary = write_mcap(&path, record, &self.options)?;
        self.written.push(summary);
        Ok(())
    }
}

/// A file-name-safe version of `name`.
pub(crate) fn sanitize(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.chars().all(|c| c == '.') {
        "flight".to_string()
    } else {
        s
    }
}

fn media_type(file_name: &str) -> &'static str {
    match Path::new(file_name).extension().and_then(|e| e.to_str()) {
        Some("toml") => "application/toml",
        Some("json") => "application/json",
        _ => "text/plain",
    }
}

/// Unix time in nanoseconds of `t_s` after the launch epoch.
fn log_time_ns(epoch_ns: u64, t_s: f64) -> Result<u64, OutputError> {
    if !t_s.is_finite() || t_s < 0.0 {
        return Err(OutputError::InvalidInput {
            what: "sample time",
            detail: format!("t_s = {t_s} s: log times need a finite t_s >= 0"),
        });
    }
    Ok(epoch_ns + (t_s * 1e9).round() as u64)
}

struct Channels {
    tf_static: u16,
    tf: u16,
    location: u16,
    state: u16,
    plot: u16,
    scene: u16,
    level: u16,
    marker: u16,
    trail: u16,
    /// `/rocket/sun`, for flights with a Sun direction.
    sun: Option<u16>,
    events: u16,
    event_list: u16,
}

struct Out<'p> {
    writer: mcap::Writer<BufWriter<AtomicFile>>,
    path: &'p Path,
    sequence: BTreeMap<u16, u32>,
    messages: u64,
}

impl Out<'_> {
    fn mcap_err(&self, source: mcap::McapError) -> OutputError {
        OutputError::Mcap {
            path: self.path.to_path_buf(),
            source,
        }
    }

    fn send(
        &mut self,
        channel: u16,
        topic: &str,
        log_time: u64,
        t_s: f64,
        msg: &Value,
    ) -> Result<(), OutputError> {
        ensure_no_null(msg, topic, t_s)?;
        let data = serde_json::to_vec(msg).map_err(|source| OutputError::Json {
            topic: topic.to_string(),
            source,
        })?;
        self.send_bytes(channel, log_time, &data)
    }

    /// An event: its line on `/events` (`text` at `level`) and the list of every event so far
    /// on `/events/list`, at mission time `row.t_s`.
    fn send_event(
        &mut self,
        channels: &Channels,
        list: &mut EventList,
        epoch_ns: u64,
        (level, text, row): (u8, &str, &EventRow),
        file: &str,
    ) -> Result<(), OutputError> {
        let t_ns = log_time_ns(epoch_ns, row.t_s)?;
        let msg = fx::log(t_ns, level, text, file);
        self.send(channels.events, "/events", t_ns, row.t_s, &msg)?;
        let msg = list.push(row, t_ns);
        self.send_bytes(channels.event_list, t_ns, &msg)
    }

    /// A spent stage's event, its text as before the event list (`<event> at t = <t> s: ...`).
    fn send_spent_event(
        &mut self,
        channels: &Channels,
        list: &mut EventList,
        epoch_ns: u64,
        row: &EventRow,
        file: &str,
    ) -> Result<(), OutputError> {
        let text = format!("{} at t = {:.2} s: {}", row.event, row.t_s, row.detail);
        self.send_event(
            channels,
            list,
            epoch_ns,
            (fx::LOG_LEVEL_INFO, &text, row),
            file,
        )
    }

    fn send_bytes(&mut self, channel: u16, log_time: u64, data: &[u8]) -> Result<(), OutputError> {
        let seq = self.sequence.entry(channel).or_insert(0);
        *seq += 1;
        let header = MessageHeader {
            channel_id: channel,
            sequence: *seq,
            log_time,
            publish_time: log_time,
        };
        self.messages += 1;
        self.writer
            .write_to_known_channel(&header, data)
            .map_err(|e| self.mcap_err(e))
    }
}

/// Writes `record` to `path` as an MCAP file (through a temporary file renamed at the end).
pub fn write_mcap(
    path: &Path,
    record: &FlightRecord<'_>,
    options: &McapOptions,
) -> Result<McapWriteSummary, OutputError> {
    check_options(options)?;
    record.outline.validate()?;
    let items = timeline(record.flight)?;
    let mut guard = FiniteGuard::new(options.non_finite)?;
    let radius_m = record.earth.radius_m;
    if !(radius_m.is_finite() && radius_m > 0.0) {
        return Err(OutputError::InvalidInput {
            what: "earth radius",
            detail: format!("{radius_m} m must be finite and > 0"),
        });
    }
    let site = SiteFrame::on_earth(&record.site, &record.earth);
    let epoch_ns = record.epoch.unix_nanos();

    let temp = AtomicFile::create(path)?;
    let mcap_err = |source| OutputError::Mcap {
        path: path.to_path_buf(),
        source,
    };
    let writer = mcap::WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .compression_level(options.zstd_level)
        .compression_threads(0)
        .chunk_size(Some(options.chunk_size_bytes))
        .use_chunks(true)
        .emit_chunk_indexes(true)
        .emit_message_indexes(true)
        .emit_statistics(true)
        .emit_summary_offsets(true)
        .emit_attachment_indexes(true)
        .emit_metadata_indexes(true)
        .library(concat!("srocket-output ", env!("CARGO_PKG_VERSION")))
        .create(BufWriter::new(temp))
        .map_err(mcap_err)?;
    let mut out = Out {
        writer,
        path,
        sequence: BTreeMap::new(),
        messages: 0,
    };

    // attachment and metadata first: each finishes the open chunk, and a chunk holding only
    // schema and channel records would carry no messages
    write_attachment_and_metadata(&mut out, record, epoch_ns)?;
    let sun_enu = record
        .sun_unit_ecef
        .map(|s| site.dcm_enu_from_ecef * s)
        .filter(|s| s.norm() > 0.0);
    let channels = add_channels(&mut out, sun_enu.is_some())?;

    // the whole flight's extent, for the size of the level disc
    let max_angle_rad = items
        .iter()
        .map(|i| site.central_angle_rad(&i.sample().r_ecef_m))
        .fold(0.0_f64, f64::max);
    let mg_alt_m = record.microgravity_altitude_m;
    if !mg_alt_m.is_finite() {
        return Err(OutputError::InvalidInput {
            what: "microgravity altitude",
            detail: format!("{mg_alt_m} m must be finite"),
        });
    }
    let level = level_entity(&mut guard, &site, mg_alt_m, max_angle_rad)?;

    // earth -> map, once
    let tf_static = fx::frame_transform(
        &mut guard,
        epoch_ns,
        "earth",
        "map",
        &site.origin_ecef_m,
        &site.q_ecef_from_enu(),
    )?;
    out.send_bytes(channels.tf_static, epoch_ns, &tf_static)?;

    // The static scene (the microgravity level) on its own topic, once: the latest message of
    // `/rocket/level` at or before any t is this one, so a seek always finds it.
    let level_scene = fx::scene_update(epoch_ns, vec![level]);
    out.send(channels.level, "/rocket/level", epoch_ns, 0.0, &level_scene)?;

    let mut trail = Trail::new(options.max_trajectory_points, items.len());
    // the states `/rocket/plot` carries (`plot_keep.rs`)
    let plot_keep = crate::plot_keep::plot_keep(&items, &site);
    // the rocket model is the same at every state of a phase: encoded once per phase
    let rocket_powered = rocket_entity(&mut guard, record, Phase::Powered, options.model_scale)?
        .proto_after_timestamp()?;
    let rocket_coast = rocket_entity(&mut guard, record, Phase::Coast, options.model_scale)?
        .proto_after_timestamp()?;
    let spent = crate::spent::SpentScene::new(
        record.spent_stages,
        &site,
        options.model_scale * record.outline.diameter_m,
    )?;
    let spent_events = crate::spent::spent_events(record.spent_stages);
    let mut next_spent_event = 0;
    let mut event_list = EventList::default();
    // The Sun arrow on its own topic, once (a layout can toggle it): frame-locked in
    // `rocket_enu`, it follows the rocket, and the one message draws it at every time.
    if let (Some(sun), Some(channel)) = (sun_enu, channels.sun) {
        let e = sun_entity(&mut guard, &record.outline, options.model_scale, &sun)?;
        out.send(
            channel,
            "/rocket/sun",
            epoch_ns,
            0.0,
            &fx::scene_update(epoch_ns, vec![e]),
        )?;
    }
    // The rocket's label, once, frame-locked in `rocket_enu` like the Sun arrow.
    let marker = marker_entity(&mut guard, &record.outline, options.model_scale)?;
    out.send(
        channels.marker,
        "/rocket/marker",
        epoch_ns,
        0.0,
        &fx::scene_update(epoch_ns, vec![marker]),
    )?;
    for (k, item) in items.iter().enumerate() {
        let s = item.sample();
        let t_ns = log_time_ns(epoch_ns, s.t_s)?;
        guard.at(s.t_s);
        // the spent stages' events up to now, in time order with the vehicle's
        while let Some(row) = spent_events.get(next_spent_event)
            && row.t_s <= s.t_s
        {
            out.send_spent_event(
                &channels,
                &mut event_list,
                epoch_ns,
                row,
                record.mission_file_name,
            )?;
            next_spent_event += 1;
        }
        // One state per time: an event located at a sample's time (liftoff at t = 0) shares
        // the time step with it, and the last state of that time (the event's) is written.
        let same_time_follows = items.get(k + 1).is_some_and(|n| n.t_s() == s.t_s);
        if !same_time_follows {
            let r_enu = site.r_enu_m(&s.r_ecef_m);
            let q_enu_from_body = site.q_enu_from_body(&s.q_body_from_ecef);
            let tf = fx::frame_transform(
                &mut guard,
                t_ns,
                "map",
                "base_link",
                &r_enu,
                &q_enu_from_body,
            )?;
            let tf_level = fx::frame_transform(
                &mut guard,
                t_ns,
                "map",
                "rocket_enu",
                &r_enu,
                &UnitQuaternion::identity(),
            )?;
            // both in one message: a seek restores only the latest message of each topic, and
            // with one message per frame the other frame would be missing
            out.send_bytes(channels.tf, t_ns, &fx::frame_transforms(&[tf, tf_level]))?;

            let fix = fx::location_fix(&mut guard, t_ns, s)?;
            out.send_bytes(channels.location, t_ns, &fix)?;

            let state = fx::rocket_state(&mut guard, t_ns, s, &site)?;
            out.send_bytes(channels.state, t_ns, &state)?;
            if plot_keep[k] {
                let plot = fx::plot_state(&mut guard, t_ns, s, &site)?;
                out.send_bytes(channels.plot, t_ns, &plot)?;
            }

            // The scene at every state (see `Trail`): after a seek to any t the latest
            // `/rocket/scene` and `/rocket/trail` messages draw the rocket and the trail so far.
            if trail.push(&mut guard, r_enu)? {
                let mut msg = fx::SceneJson::with_capacity(trail.kept_json().len() + 512);
                msg.strip(
                    t_ns,
                    "trajectory",
                    "map",
                    trail.kept_json(),
                    2.0,
                    TRAIL_COLOR,
                );
                out.send_bytes(channels.trail, t_ns, &msg.finish())?;
            }
            let mut scene = fx::SceneProto::with_capacity(1024);
            let rocket = match s.phase {
                Phase::Powered => &rocket_powered,
                Phase::Coast => &rocket_coast,
            };
            scene.entity_cached(rocket, t_ns);
            for e in spent.entities(&mut guard, s.t_s)? {
                scene.entity(&e, t_ns)?;
            }
            scene.strip(
                t_ns,
                "trajectory_head",
                "map",
                trail.head_points(),
                2.0,
                TRAIL_COLOR,
            );
            out.send_bytes(channels.scene, t_ns, &scene.finish())?;
        }

        if let TimelineItem::Event(e) = item {
            let level = if e.kind == EventKind::EndOfWindow {
                fx::LOG_LEVEL_WARNING
            } else {
                fx::LOG_LEVEL_INFO
            };
            let row = event_row(e.kind, s, mg_alt_m);
            let text = format!("T+{:.2} s {}: {}", row.t_s, row.event, row.detail);
            out.send_event(
                &channels,
                &mut event_list,
                epoch_ns,
                (level, &text, &row),
                record.mission_file_name,
            )?;
        }
    }

    for row in &spent_events[next_spent_event..] {
        // a spent stage that comes down after the vehicle's last state
        out.send_spent_event(
            &channels,
            &mut event_list,
            epoch_ns,
            row,
            record.mission_file_name,
        )?;
    }
    let messages = out.messages;
    let Out { mut writer, .. } = out;
    writer.finish().map_err(mcap_err)?;
    let buffered = writer.into_inner();
    let temp = buffered
        .into_inner()
        .map_err(|e| OutputError::io(path, e.into_error()))?;
    temp.commit()?;
    Ok(McapWriteSummary {
        path: path.to_path_buf(),
        messages,
        replaced_non_finite: guard.replaced(),
    })
}

fn check_options(o: &McapOptions) -> Result<(), OutputError> {
    let bad = |what: &'static str, detail: String| Err(OutputError::InvalidInput { what, detail });
    if !(o.model_scale > 0.0 && o.model_scale.is_finite()) {
        return bad(
            "model_scale",
            format!("{} must be finite and > 0", o.model_scale),
        );
    }
    if o.max_trajectory_points < 2 {
        return bad(
            "max_trajectory_points",
            format!("{} must be >= 2", o.max_trajectory_points),
        );
    }
    if o.chunk_size_bytes == 0 {
        return bad(
            "chunk_size_bytes",
            "0: chunks must have a positive target size".into(),
        );
    }
    Ok(())
}

fn add_channels(out: &mut Out<'_>, with_sun: bool) -> Result<Channels, OutputError> {
    let state_schema = fx::state_descriptor_set();
    let no_meta = BTreeMap::new();
    let mut add = |schema: &str, protobuf: bool, data: &[u8], topic: &str| {
        let (schema_encoding, message_encoding) = if protobuf {
            ("protobuf", "protobuf")
        } else {
            ("jsonschema", "json")
        };
        let sid = out
            .writer
            .add_schema(schema, schema_encoding, data)
            .map_err(|e| out_err(out.path, e))?;
        out.writer
            .add_channel(sid, topic, message_encoding, &no_meta)
            .map_err(|e| out_err(out.path, e))
    };
    let scene = fx::SCENE_UPDATE_SCHEMA.as_bytes();
    Ok(Channels {
        tf_static: add(
            "foxglove.FrameTransform",
            true,
            fx::FRAME_TRANSFORM_DESCRIPTOR,
            "/tf_static",
        )?,
        tf: add(
            "foxglove.FrameTransforms",
            true,
            fx::FRAME_TRANSFORMS_DESCRIPTOR,
            "/tf",
        )?,
        location: add(
            "foxglove.LocationFix",
            true,
            fx::LOCATION_FIX_DESCRIPTOR,
            "/rocket/location",
        )?,
        state: add(fx::STATE_SCHEMA_NAME, true, &state_schema, "/rocket/state")?,
        plot: add(
            fx::PLOT_SCHEMA_NAME,
            true,
            &fx::plot_descriptor_set(),
            "/rocket/plot",
        )?,
        scene: add(
            "foxglove.SceneUpdate",
            true,
            fx::SCENE_UPDATE_DESCRIPTOR,
            "/rocket/scene",
        )?,
        level: add("foxglove.SceneUpdate", false, scene, "/rocket/level")?,
        marker: add("foxglove.SceneUpdate", false, scene, "/rocket/marker")?,
        trail: add("foxglove.SceneUpdate", false, scene, "/rocket/trail")?,
        sun: if with_sun {
            Some(add("foxglove.SceneUpdate", false, scene, "/rocket/sun")?)
        } else {
            None
        },
        events: add("foxglove.Log", false, fx::LOG_SCHEMA.as_bytes(), "/events")?,
        event_list: add(
            EVENT_LIST_SCHEMA_NAME,
            false,
            event_list_schema().to_string().as_bytes(),
            "/events/list",
        )?,
    })
}

fn out_err(path: &Path, source: mcap::McapError) -> OutputError {
    OutputError::Mcap {
        path: path.to_path_buf(),
        source,
    }
}

fn write_attachment_and_metadata(
    out: &mut Out<'_>,
    record: &FlightRecord<'_>,
    epoch_ns: u64,
) -> Result<(), OutputError> {
    let attachment = mcap::Attachment {
        log_time: epoch_ns,
        create_time: epoch_ns,
        name: record.mission_file_name.to_string(),
        media_type: media_type(record.mission_file_name).to_string(),
        data: Cow::Borrowed(record.mission_text.as_bytes()),
    };
    out.writer
        .attach(&attachment)
        .map_err(|e| out.mcap_err(e))?;

    let mut sizing = BTreeMap::new();
    for (k, v) in record.sizing {
        if sizing.insert(k.clone(), v.clone()).is_some() {
            return Err(OutputError::InvalidInput {
                what: "sizing metadata",
                detail: format!("key `{k}` appears twice"),
            });
        }
    }
    out.writer
        .write_metadata(&Metadata {
            name: "sizing".into(),
            metadata: sizing,
        })
        .map_err(|e| out.mcap_err(e))?;

    let s = &record.flight.summary;
    let mut run = BTreeMap::new();
    let mut put = |k: &str, v: String| {
        run.insert(k.to_string(), v);
    };
    put("name", record.name.to_string());
    put("guidance", record.guidance.to_string());
    put("launch_epoch_utc", record.epoch.to_iso8601());
    put(
        "site_latitude_deg",
        format!("{}", record.site.latitude_rad.to_degrees()),
    );
    put(
        "site_longitude_deg",
        format!("{}", record.site.longitude_rad.to_degrees()),
    );
    put("site_altitude_m", format!("{}", record.site.altitude_m));
    put("vehicle_length_m", format!("{}", record.outline.length_m));
    put(
        "vehicle_diameter_m",
        format!("{}", record.outline.diameter_m),
    );
    put(
        "vehicle_nose_length_m",
        format!("{}", record.outline.nose_length_m),
    );
    put("earth_radius_m", format!("{}", record.earth.radius_m));
    put("apogee_altitude_m", format!("{}", s.apogee_altitude_m));
    put("microgravity_s", format!("{}", s.microgravity_s));
    put("max_q_pa", format!("{}", s.max_q_pa));
    put(
        "max_q_alpha_total_pa_deg",
        format!("{}", s.max_q_alpha_total_pa_deg),
    );
    put("mission_file", record.mission_file_name.to_string());
    out.writer
        .write_metadata(&Metadata {
            name: "srocket".into(),
            metadata: run,
        })
        .map_err(|e| out.mcap_err(e))?;
    Ok(())
}

/// An event of the vehicle as a row of the event list: its name and the state at it (the
/// `/events` line is `T+<t> s <event>: <detail>`).
pub(crate) fn event_row(kind: EventKind, s: &Sample, microgravity_altitude_m: f64) -> EventRow {
    EventRow {
        t_s: s.t_s,
        event: crate::event_label(kind, microgravity_altitude_m).into_owned(),
        detail: format!(
            "altitude {:.3} km, speed {:.1} m/s, Q {:.2} kPa",
            s.altitude_m / 1000.0,
            s.speed_m_s,
            s.dynamic_pressure_pa / 1000.0
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sanitized_names() {
        assert_eq!(sanitize("m50 10min/opt"), "m50_10min_opt");
        assert_eq!(sanitize(""), "flight");
        assert_eq!(sanitize(".."), "flight");
    }

    #[test]
    fn log_times_refuse_negative_or_nan() {
        assert_eq!(log_time_ns(1_000, 1.5).unwrap(), 1_500_001_000);
        assert!(log_time_ns(0, -1.0).is_err());
        assert!(log_time_ns(0, f64::NAN).is_err());
    }
}
