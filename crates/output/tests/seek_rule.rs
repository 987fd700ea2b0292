//! The seek rule of the MCAP writer: a Foxglove-compatible viewer restores, after a seek to t,
//! only the latest message of each topic at or before t; those messages alone must draw the
//! whole scene (every frame the scene uses, the whole trajectory so far, the microgravity
//! level, the Sun). Checked at many pseudo-random t (fixed seed) on a written file, with the file read
//! back and validated by testkit's MCAP checker. Also: one state per time step (strictly
//! increasing times on every per-state topic), and the level and the event names following the
//! record's microgravity altitude.

mod common;

use std::collections::{BTreeMap, HashMap};

use nalgebra::Vector3;
use output::{McapOptions, write_mcap};
use serde_json::Value;

/// Every message of a written file, per topic, in time order (validated by the checker).
fn messages(
    record: &output::FlightRecord<'_>,
    options: &McapOptions,
) -> BTreeMap<String, Vec<(u64, Value)>> {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("seek.mcap");
    write_mcap(&path, record, options).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    common::messages_by_topic("seek.mcap", &bytes)
}

/// The latest message of `list` at or before `t`.
fn latest(list: &[(u64, Value)], t: u64) -> Option<&(u64, Value)> {
    let n = list.partition_point(|(lt, _)| *lt <= t);
    n.checked_sub(1).map(|i| &list[i])
}

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::new(
        v["x"].as_f64().unwrap(),
        v["y"].as_f64().unwrap(),
        v["z"].as_f64().unwrap(),
    )
}

fn entity<'a>(scene: &'a Value, id: &str) -> Option<&'a Value> {
    scene["entities"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["id"] == id)
}

#[test]
fn latest_message_of_each_topic_draws_the_whole_scene_at_any_time() {
    let flight = common::synthetic_flight(0.5);
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    // a small strip so that the test sees the stride double many times
    let max_points = 40;
    let options = McapOptions {
        max_trajectory_points: max_points,
        ..McapOptions::default()
    };
    let m = messages(&record, &options);
    let states = &m["/rocket/state"];
    // the rocket's map position at each state time, from the state message itself
    let positions: Vec<(u64, Vector3<f64>)> = states
        .iter()
        .map(|(t, s)| (*t, vec3(&s["position_map_m"])))
        .collect();
    let first_t = states[0].0;
    let last_t = states.last().unwrap().0;

    // a fixed-seed LCG (Knuth's MMIX constants): reproducible pseudo-random seek times over
    // the whole file and a little past its end
    let mut x: u64 = 0x5eed_2026;
    let span = last_t - first_t + 2_000_000_000;
    let mut seeks: Vec<u64> = (0..400)
        .map(|_| {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            first_t + (x >> 11) % span
        })
        .collect();
    // and the edges: the first instant, the last state, just after the first state
    seeks.extend([first_t, last_t, first_t + 1]);

    for &t in &seeks {
        // frames: the static and the moving transforms, from the latest message of each
        let mut parent: HashMap<String, String> = HashMap::new();
        for topic in ["/tf_static", "/tf"] {
            let (_, msg) = latest(&m[topic], t).unwrap_or_else(|| panic!("t {t}: no {topic}"));
            let list: Vec<&Value> = match msg.get("transforms") {
                Some(a) => a.as_array().unwrap().iter().collect(),
                None => vec![msg],
            };
            for tf in list {
                parent.insert(
                    tf["child_frame_id"].as_str().unwrap().to_string(),
                    tf["parent_frame_id"].as_str().unwrap().to_string(),
                );
            }
        }
        let resolves = |frame: &str| {
            let mut f = frame.to_string();
            for _ in 0..10 {
                if f == "earth" {
                    return true;
                }
                match parent.get(&f) {
                    Some(p) => f = p.clone(),
                    None => return false,
                }
            }
            false
        };
        for f in ["map", "base_link", "rocket_enu"] {
            assert!(resolves(f), "t {t}: frame {f} not in the tree {parent:?}");
        }

        // the events: the latest `/events/list` lists every event logged up to t
        let logged = m["/events"].iter().filter(|(et, _)| *et <= t).count();
        let listed =
            latest(&m["/events/list"], t).map_or(0, |(_, l)| l["events"].as_array().unwrap().len());
        assert_eq!(listed, logged, "t {t}: events listed vs logged up to t");
        // the rocket's label, sent once
        assert!(
            latest(&m["/rocket/marker"], t).is_some(),
            "t {t}: no marker"
        );

        // the scene: rocket, Sun, the whole trail up to the latest state
        let (scene_t, scene) = latest(&m["/rocket/scene"], t).unwrap();
        let (state_t, _) = latest(states, t).unwrap();
        assert_eq!(
            scene_t, state_t,
            "t {t}: the scene is not the latest state's"
        );
        let (tf_t, _) = latest(&m["/tf"], t).unwrap();
        assert_eq!(tf_t, state_t, "t {t}: /tf is not the latest state's");
        let (level_t, level) = latest(&m["/rocket/level"], t).unwrap();
        assert_eq!(*level_t, first_t);
        let level_e = entity(level, "microgravity_level")
            .unwrap_or_else(|| panic!("t {t}: no level in {level}"));
        assert_eq!(level_e["texts"][0]["text"], "100 km");
        let (sun_t, sun) = latest(&m["/rocket/sun"], t).unwrap();
        assert_eq!(*sun_t, first_t);
        assert!(entity(sun, "sun_direction").is_some(), "t {t}: no Sun");
        for e in scene["entities"]
            .as_array()
            .unwrap()
            .iter()
            .chain(level["entities"].as_array().unwrap())
            .chain(sun["entities"].as_array().unwrap())
        {
            let f = e["frame_id"].as_str().unwrap();
            assert!(
                resolves(f),
                "t {t}: entity {} in unknown frame {f}",
                e["id"]
            );
        }
        for id in ["rocket", "trajectory_head"] {
            assert!(entity(scene, id).is_some(), "t {t}: no {id} in the scene");
        }
        // the trail: the kept points (the latest `/rocket/trail`) and its last segment (in the
        // scene), which starts at the last kept point
        let (_, trail) = latest(&m["/rocket/trail"], t).unwrap();
        let strip_points = |e: &Value| -> Vec<Vector3<f64>> {
            let strip = &e["lines"][0];
            assert_eq!(strip["type"], 0, "a line strip");
            strip["points"]
                .as_array()
                .unwrap()
                .iter()
                .map(vec3)
                .collect()
        };
        let mut pts = strip_points(entity(trail, "trajectory").unwrap());
        let head = strip_points(entity(scene, "trajectory_head").unwrap());
        assert_eq!(
            head.len(),
            2,
            "t {t}: the last segment has {} points",
            head.len()
        );
        assert_eq!(
            head[0],
            *pts.last().unwrap(),
            "t {t}: the last segment does not start at the last kept point"
        );
        if head[1] != head[0] {
            pts.push(head[1]);
        }
        let so_far = positions.partition_point(|(pt, _)| pt <= state_t);
        assert!(pts.len() <= max_points, "t {t}: {} points", pts.len());
        assert!(
            pts.len() >= so_far.min(max_points / 2),
            "t {t}: {} points for {so_far} states",
            pts.len()
        );
        // from the launch to the rocket's latest position, through earlier states in order
        assert_eq!(pts[0], positions[0].1, "t {t}: the trail starts elsewhere");
        assert_eq!(
            *pts.last().unwrap(),
            positions[so_far - 1].1,
            "t {t}: the trail does not reach the rocket"
        );
        let mut k = 0;
        for p in &pts {
            while k < so_far && positions[k].1 != *p {
                k += 1;
            }
            assert!(k < so_far, "t {t}: trail point {p} is no state up to t");
        }
    }
}

#[test]
fn one_state_per_time_step() {
    let flight = common::synthetic_flight(2.0);
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    let m = messages(&record, &McapOptions::default());
    // every topic but the event log and list (two events may share a time) holds at most one
    // message per log time
    let topics: Vec<&String> = m.keys().filter(|t| !t.starts_with("/events")).collect();
    assert_eq!(topics.len(), 10, "topics {topics:?}");
    for topic in topics {
        let times: Vec<u64> = m[topic].iter().map(|(t, _)| *t).collect();
        assert!(
            times.windows(2).all(|w| w[0] < w[1]),
            "{topic}: times not strictly increasing"
        );
    }
    let t_s: Vec<f64> = m["/rocket/state"]
        .iter()
        .map(|(_, s)| s["t_s"].as_f64().unwrap())
        .collect();
    assert!(t_s.windows(2).all(|w| w[0] < w[1]), "state t_s");
    assert_eq!(t_s[0], 0.0, "the first state is liftoff");
    // every event still logged, liftoff included
    assert_eq!(m["/events"].len(), flight.events.len());
}

#[test]
fn level_and_event_names_follow_the_microgravity_altitude() {
    let flight = common::synthetic_flight(2.0);
    let sizing = common::sizing();
    let mut record = common::record(&flight, &sizing);
    record.microgravity_altitude_m = 85_000.0;
    let m = messages(&record, &McapOptions::default());
    let level = entity(&m["/rocket/level"][0].1, "microgravity_level").unwrap();
    assert_eq!(level["texts"][0]["text"], "85 km");
    // the disc's centre is 85 km above the sphere over the site: straight up in map
    let centre = vec3(&level["texts"][0]["pose"]["position"]);
    let expected = 85_000.0 - common::site().altitude_m;
    assert!(
        (centre.z - expected).abs() < 1e-6 && centre.xy().norm() < 1e-6,
        "level centre {centre}, expected z {expected}"
    );
    let texts: Vec<&str> = m["/events"]
        .iter()
        .map(|(_, e)| e["message"].as_str().unwrap())
        .collect();
    assert!(texts.iter().any(|t| t.contains("85 km up:")), "{texts:?}");
    assert!(texts.iter().any(|t| t.contains("85 km down:")), "{texts:?}");
    assert!(!texts.iter().any(|t| t.contains("100 km")), "{texts:?}");
    assert_eq!(
        output::event_label(dynamics::flight::EventKind::MicrogravityEnd, 85_500.0),
        "85.5 km down"
    );
}
