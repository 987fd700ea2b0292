//! Writes a synthetic flight to MCAP, reads it back with the mcap crate's reader and checks the
//! file's structure and every message against its schema.

mod common;

use std::collections::{BTreeMap, HashMap};

use mcap::Summary;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use output::{FlightSink, McapOptions, McapSink, NonFinitePolicy, OutputError, write_mcap};
use serde_json::Value;
use testkit::mcap_check::{McapContents, check_mcap_bytes};

fn written_file() -> (tempfile::TempDir, Vec<u8>, dynamics::flight::Flight) {
    let flight = common::synthetic_flight(2.0);
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    let dir = tempfile::tempdir().unwrap();
    let mut sink = McapSink::in_dir(dir.path());
    sink.write(&record).unwrap();
    let path = sink.written()[0].path.clone();
    assert_eq!(path, dir.path().join("synthetic_m50_10min.mcap"));
    let bytes = std::fs::read(&path).unwrap();
    // nothing but the finished file in the directory
    let entries: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        entries.len(),
        1,
        "expected only the .mcap file, found {entries:?}"
    );
    (dir, bytes, flight)
}

/// `bytes` read back and checked whole by `testkit::mcap_check::check_mcap_bytes`, `visit`
/// seeing every message.
fn check(bytes: &[u8], visit: &mut dyn FnMut(&str, u64, &Value)) -> McapContents {
    check_mcap_bytes(
        "synthetic_m50_10min.mcap",
        bytes,
        common::MISSION_TEXT,
        common::MISSION_FILE_NAME,
        visit,
    )
}

#[test]
fn summary_compression_chunks_attachment_metadata() {
    let (_dir, bytes, flight) = written_file();
    println!(
        "MCAP size for {} samples: {} bytes",
        flight.samples.len(),
        bytes.len()
    );
    // zstd chunks with message indexes, statistics counting every message, the attachment (the
    // mission file) and the metadata records: checked by check_mcap_bytes
    let c = check(&bytes, &mut |_, _, _| {});
    let summary = Summary::read(&bytes)
        .unwrap()
        .expect("the file has a summary section");
    let stats = summary.stats.as_ref().expect("statistics record");
    let epoch_ns = common::epoch().unix_nanos();
    assert_eq!(
        stats.message_start_time, epoch_ns,
        "first log time is the launch epoch"
    );
    let end_t = flight.events.last().unwrap().sample.t_s;
    let expected_end = epoch_ns + (end_t * 1e9).round() as u64;
    assert_eq!(
        stats.message_end_time, expected_end,
        "last log time is the impact"
    );

    // metadata: the sizing and the run
    let expected: BTreeMap<String, String> = common::sizing().into_iter().collect();
    assert_eq!(c.sizing, expected);
    assert!(!c.run.is_empty(), "no srocket metadata record");
    assert_eq!(c.run["guidance"], "sun-pointing");
    assert_eq!(c.run["launch_epoch_utc"], "2026-03-20T09:00:00.000Z");
}

#[test]
fn every_message_validates_and_times_agree() {
    let (_dir, bytes, flight) = written_file();
    let epoch_ns = common::epoch().unix_nanos();
    let mut scene_max_points = 0usize;
    let mut tf_at: HashMap<u64, Value> = HashMap::new();
    // the decoded protobuf states against srocket's JSON schema of the same fields (the
    // checker validates the foxglove.* messages against the vendored schemas)
    let state_validator = jsonschema::validator_for(&output::foxglove::state_schema()).unwrap();
    let mut states = 0usize;
    // every message valid against its schema, every timestamp (also the scene entities') equal
    // to its log time: checked by check_mcap_bytes; what is particular to the topics here
    let c = check(&bytes, &mut |topic, log_time, msg| match topic {
        "/rocket/scene" | "/rocket/trail" => {
            for e in msg["entities"].as_array().unwrap() {
                for l in e["lines"].as_array().unwrap() {
                    scene_max_points = scene_max_points.max(l["points"].as_array().unwrap().len());
                }
            }
        }
        "/rocket/state" => {
            let t = msg["t_s"].as_f64().unwrap();
            assert_eq!(
                epoch_ns + (t * 1e9).round() as u64,
                log_time,
                "state t_s vs log time"
            );
            assert!(msg["phase"].is_i64() && msg["phase_name"].is_string());
            if let Err(e) = state_validator.validate(msg) {
                panic!("/rocket/state at {log_time} does not match state_schema(): {e}\n{msg}");
            }
            // every sample's values as computed: protobuf doubles are the f64s themselves
            if let Some(s) = flight.samples.iter().find(|s| s.t_s == t) {
                assert_eq!(
                    msg["reynolds"].as_f64(),
                    Some(s.reynolds),
                    "reynolds at {t}"
                );
                assert_eq!(
                    msg["altitude_m"].as_f64(),
                    Some(s.altitude_m),
                    "altitude at {t}"
                );
            }
            states += 1;
        }
        "/tf" => {
            // one foxglove.FrameTransforms per time step with both moving frames
            let tfs = msg["transforms"].as_array().unwrap();
            let children: Vec<&str> = tfs
                .iter()
                .map(|t| t["child_frame_id"].as_str().unwrap())
                .collect();
            assert_eq!(children, ["base_link", "rocket_enu"], "/tf at {log_time}");
            for t in tfs {
                assert_eq!(t["parent_frame_id"], "map");
            }
            tf_at.insert(log_time, tfs[0].clone());
        }
        "/tf_static" => {
            assert_eq!(msg["parent_frame_id"], "earth");
            assert_eq!(msg["child_frame_id"], "map");
            assert_eq!(log_time, epoch_ns);
        }
        _ => {}
    });
    let schemas: BTreeMap<String, String> = [
        ("/tf", "foxglove.FrameTransforms"),
        ("/tf_static", "foxglove.FrameTransform"),
        ("/rocket/location", "foxglove.LocationFix"),
        ("/rocket/state", "srocket.RocketState"),
        ("/rocket/plot", "srocket.PlotState"),
        ("/rocket/scene", "foxglove.SceneUpdate"),
        ("/rocket/marker", "foxglove.SceneUpdate"),
        ("/rocket/level", "foxglove.SceneUpdate"),
        ("/rocket/sun", "foxglove.SceneUpdate"),
        ("/rocket/trail", "foxglove.SceneUpdate"),
        ("/events", "foxglove.Log"),
        ("/events/list", "srocket.EventList"),
    ]
    .into_iter()
    .map(|(t, s)| (t.to_string(), s.to_string()))
    .collect();
    assert_eq!(c.channels, schemas, "topics and their schemas");
    assert_eq!(states, c.counts["/rocket/state"]);
    // the per-state topics are protobuf (Foxglove decodes them with the descriptor in the
    // schema record), the scenes sent once or when they change and the log JSON
    let summary = Summary::read(&bytes).unwrap().unwrap();
    for ch in summary.channels.values() {
        let protobuf = [
            "/tf",
            "/tf_static",
            "/rocket/location",
            "/rocket/state",
            "/rocket/plot",
            "/rocket/scene",
        ]
        .contains(&ch.topic.as_str());
        let (message, schema) = if protobuf {
            ("protobuf", "protobuf")
        } else {
            ("json", "jsonschema")
        };
        assert_eq!(ch.message_encoding, message, "{}", ch.topic);
        assert_eq!(ch.schema.as_ref().unwrap().encoding, schema, "{}", ch.topic);
    }
    let counts = &c.counts;
    let events = &c.events;
    println!("messages per topic: {counts:?}");
    // one state per distinct time: liftoff shares t = 0 with the first sample, burnout t = 60 s
    // with a sample
    let mut times: Vec<f64> = flight.samples.iter().map(|s| s.t_s).collect();
    times.extend(flight.events.iter().map(|e| e.sample.t_s));
    times.sort_by(f64::total_cmp);
    times.dedup();
    let n_states = times.len();
    assert_eq!(n_states, flight.samples.len() + flight.events.len() - 2);
    assert_eq!(counts["/rocket/state"], n_states);
    assert_eq!(counts["/rocket/location"], n_states);
    assert_eq!(counts["/tf"], n_states);
    assert_eq!(counts["/tf_static"], 1);
    assert_eq!(counts["/events"], flight.events.len());
    assert_eq!(counts["/events/list"], flight.events.len());
    assert_eq!(counts["/rocket/marker"], 1);
    // the plot topic: a few of the states (tests/viewer_topics.rs checks what they draw)
    assert!(counts["/rocket/plot"] >= 2 && counts["/rocket/plot"] < n_states);
    // the scene with every state, the level once
    assert_eq!(counts["/rocket/scene"], n_states);
    assert_eq!(counts["/rocket/level"], 1);
    assert_eq!(counts["/rocket/sun"], 1);
    // the trail when its kept points change: at most once per state, and far fewer
    assert!(counts["/rocket/trail"] >= 1 && counts["/rocket/trail"] <= n_states);
    assert!(
        scene_max_points <= 500,
        "trajectory line of {scene_max_points} points > 500"
    );

    // each event's log message sits at its located time and reads well
    for (e, (t, text)) in flight.events.iter().zip(events) {
        assert_eq!(*t, epoch_ns + (e.sample.t_s * 1e9).round() as u64);
        assert!(
            text.contains(e.kind.label()),
            "event text `{text}` lacks `{}`",
            e.kind.label()
        );
        assert!(
            text.contains("km") && text.contains("m/s"),
            "event text `{text}`"
        );
    }

    // base_link at apogee: position in ENU and the body x axis along the velocity
    let apogee = flight
        .events
        .iter()
        .find(|e| e.kind == dynamics::flight::EventKind::Apogee)
        .unwrap();
    let t_ns = epoch_ns + (apogee.sample.t_s * 1e9).round() as u64;
    let tf = &tf_at[&t_ns];
    let (r_enu, v_enu) = common::enu_state(apogee.sample.t_s);
    let tr = &tf["translation"];
    let got = Vector3::new(
        tr["x"].as_f64().unwrap(),
        tr["y"].as_f64().unwrap(),
        tr["z"].as_f64().unwrap(),
    );
    assert!(
        (got - r_enu).norm() < 1e-3,
        "base_link at apogee: expected {r_enu}, got {got}, tolerance 1 mm"
    );
    let q = &tf["rotation"];
    let q = UnitQuaternion::from_quaternion(Quaternion::new(
        q["w"].as_f64().unwrap(),
        q["x"].as_f64().unwrap(),
        q["y"].as_f64().unwrap(),
        q["z"].as_f64().unwrap(),
    ));
    let nose = q * Vector3::x();
    let expected = v_enu.normalize();
    assert!(
        (nose - expected).norm() < 1e-9,
        "body x in map: expected {expected}, got {nose}, tolerance 1e-9"
    );
}

#[test]
fn scene_has_rocket_level_trajectory_and_sun() {
    let (_dir, bytes, _flight) = written_file();
    let mut last_scene = None;
    let mut level = None;
    let mut sun = None;
    let mut trail = None;
    // every message decoded (protobuf or JSON) by the checker
    check(&bytes, &mut |topic, _, msg| match topic {
        "/rocket/trail" => trail = Some(msg.clone()),
        "/rocket/sun" => sun = Some(msg.clone()),
        "/rocket/scene" => last_scene = Some(msg.clone()),
        "/rocket/level" => level = Some(msg.clone()),
        _ => {}
    });
    let scene = last_scene.expect("scene messages");
    let level = level.expect("level message");
    let sun = sun.expect("sun message");
    let ids: Vec<&str> = scene["entities"]
        .as_array()
        .unwrap()
        .iter()
        .chain(level["entities"].as_array().unwrap())
        .chain(sun["entities"].as_array().unwrap())
        .chain(
            trail.as_ref().expect("trail message")["entities"]
                .as_array()
                .unwrap(),
        )
        .map(|e| e["id"].as_str().unwrap())
        .collect();
    for id in [
        "rocket",
        "trajectory",
        "trajectory_head",
        "microgravity_level",
        "sun_direction",
    ] {
        assert!(ids.contains(&id), "entity {id} missing from {ids:?}");
    }
    let rocket = scene["entities"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["id"] == "rocket")
        .unwrap();
    assert_eq!(rocket["frame_id"], "base_link");
    // scaled x200: the nose cone of a 7.29 m vehicle is 0.17 * 7.29 * 200 m long
    let cone = rocket["cylinders"].as_array().unwrap().last().unwrap();
    let len = cone["size"]["z"].as_f64().unwrap();
    let expected = 0.17 * 7.29 * 200.0;
    assert!(
        (len - expected).abs() < 1e-9,
        "cone length {len}, expected {expected}"
    );
    assert_eq!(cone["top_scale"], 0.0);
}

#[test]
fn failed_write_leaves_no_file() {
    let mut flight = common::synthetic_flight(2.0);
    let mid = flight.samples.len() / 2;
    flight.samples[mid].mach = f64::NAN;
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flight.mcap");
    let err = write_mcap(&path, &record, &McapOptions::default()).unwrap_err();
    match &err {
        OutputError::NonFinite { field, t_s, .. } => {
            assert_eq!(field, "mach");
            assert_eq!(*t_s, flight.samples[mid].t_s);
        }
        other => panic!("expected NonFinite, got {other}"),
    }
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "a failed write left {left:?}");

    // an earlier finished file at the same path survives a failed rewrite untouched
    std::fs::write(&path, b"previous run").unwrap();
    assert!(write_mcap(&path, &record, &McapOptions::default()).is_err());
    assert_eq!(std::fs::read(&path).unwrap(), b"previous run");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);

    // a missing directory is an I/O error naming it
    let missing = dir.path().join("nope").join("f.mcap");
    match write_mcap(&missing, &record, &McapOptions::default()).unwrap_err() {
        OutputError::Io { path, .. } => assert!(path.ends_with("nope"), "{path:?}"),
        other => panic!("expected Io, got {other}"),
    }
}

#[test]
fn replace_policy_writes_valid_numbers() {
    let mut flight = common::synthetic_flight(5.0);
    flight.samples[3].reynolds = f64::NAN;
    flight.samples[4].cd = f64::INFINITY;
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.mcap");
    let options = McapOptions {
        non_finite: NonFinitePolicy::Replace(0.0),
        ..McapOptions::default()
    };
    let summary = write_mcap(&path, &record, &options).unwrap();
    assert_eq!(summary.replaced_non_finite, 2);
    let bytes = std::fs::read(&path).unwrap();
    // the checker refuses null and non-finite numbers in every decoded message; the two
    // replaced values read back as the replacement
    let mut replaced = Vec::new();
    check(&bytes, &mut |topic, _, msg| {
        if topic == "/rocket/state" {
            let t = msg["t_s"].as_f64().unwrap();
            if t == flight.samples[3].t_s {
                replaced.push(("reynolds", msg["reynolds"].as_f64().unwrap()));
            }
            if t == flight.samples[4].t_s {
                replaced.push(("cd", msg["cd"].as_f64().unwrap()));
            }
        }
    });
    assert_eq!(replaced, [("reynolds", 0.0), ("cd", 0.0)]);
}

#[test]
fn the_schema_check_is_not_vacuous() {
    // a LocationFix without its required covariance, and one with a null latitude (what
    // serde_json makes of a NaN), both fail the vendored schema
    let schema: Value = serde_json::from_str(output::foxglove::LOCATION_FIX_SCHEMA).unwrap();
    let v = jsonschema::validator_for(&schema).unwrap();
    let good = serde_json::json!({
        "timestamp": {"sec": 1, "nsec": 2}, "frame_id": "base_link",
        "latitude": 1.0, "longitude": 2.0, "altitude": 3.0,
        "position_covariance": [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        "position_covariance_type": 0
    });
    assert!(v.is_valid(&good));
    let mut missing = good.clone();
    missing
        .as_object_mut()
        .unwrap()
        .remove("position_covariance");
    assert!(!v.is_valid(&missing));
    let mut null = good.clone();
    null["latitude"] = serde_json::json!(f64::NAN);
    assert!(!v.is_valid(&null));
}
