//! The topics written for what a viewer does with them (README "Foxglove"): `/events/list`
//! holds every event so far (a seek restores only the latest message of a topic),
//! `/rocket/plot` draws every state's plotted values within its tolerance from a few messages
//! (a Plot panel reads its topic message by message), `/rocket/marker` labels the rocket.

mod common;

use std::collections::BTreeMap;

use output::{FlightSink, McapSink};
use serde_json::Value;

/// Every decoded message of a written synthetic flight, per topic, as (log time, message).
fn messages() -> (
    BTreeMap<String, Vec<(u64, Value)>>,
    dynamics::flight::Flight,
) {
    let flight = common::synthetic_flight(2.0);
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    let dir = tempfile::tempdir().unwrap();
    let mut sink = McapSink::in_dir(dir.path());
    sink.write(&record).unwrap();
    let bytes = std::fs::read(&sink.written()[0].path).unwrap();
    let by_topic = common::messages_by_topic("synthetic.mcap", &bytes);
    (by_topic, flight)
}

#[test]
fn each_event_list_holds_every_event_so_far() {
    let (m, _flight) = messages();
    let logs = &m["/events"];
    let lists = &m["/events/list"];
    assert_eq!(lists.len(), logs.len(), "one list per event");
    let schema = output::event_list_schema();
    let validator = jsonschema::validator_for(&schema).unwrap();
    for (i, ((t_list, list), (t_log, log))) in lists.iter().zip(logs).enumerate() {
        assert_eq!(t_list, t_log, "list {i} and its event at the same time");
        assert!(
            validator.is_valid(list),
            "list {i} vs event_list_schema: {list}"
        );
        let rows = list["events"].as_array().unwrap();
        assert_eq!(
            rows.len(),
            i + 1,
            "list {i}: {} rows, expected {}",
            rows.len(),
            i + 1
        );
        // row k is event k, its text that of the k-th log line
        for (k, row) in rows.iter().enumerate() {
            let text = logs[k].1["message"].as_str().unwrap();
            let expected = format!(
                "{} {}: {}",
                row["time"].as_str().unwrap(),
                row["event"].as_str().unwrap(),
                row["detail"].as_str().unwrap()
            );
            assert_eq!(text, expected, "list {i}, row {k} vs the log line");
        }
        // the table's columns in reading order: time, event, detail
        let keys: Vec<&str> = rows[0]
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        assert_eq!(keys.len(), 3, "row keys {keys:?}");
        let _ = log;
    }
    let last = lists.last().unwrap().1["events"].as_array().unwrap();
    let names: Vec<&str> = last.iter().map(|r| r["event"].as_str().unwrap()).collect();
    assert_eq!(names.first(), Some(&"liftoff"), "events {names:?}");
    assert_eq!(names.last(), Some(&"impact"), "events {names:?}");
}

/// The row keys as written, in file order (serde_json's map would sort them on reading).
#[test]
fn event_rows_are_written_time_event_detail() {
    let flight = common::synthetic_flight(2.0);
    let sizing = common::sizing();
    let record = common::record(&flight, &sizing);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("f.mcap");
    output::write_mcap(&path, &record, &output::McapOptions::default()).unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let mut seen = 0;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        if m.channel.topic == "/events/list" {
            let text = std::str::from_utf8(&m.data).unwrap();
            let (t, e, d) = (
                text.find("\"time\"").unwrap(),
                text.find("\"event\"").unwrap(),
                text.find("\"detail\"").unwrap(),
            );
            assert!(t < e && e < d, "row keys out of order in {text}");
            seen += 1;
        }
    }
    assert!(seen > 0, "no /events/list message");
}

#[test]
fn plot_topic_draws_every_state_within_its_tolerance() {
    let (m, _flight) = messages();
    let states = &m["/rocket/state"];
    let plots = &m["/rocket/plot"];
    let validator = jsonschema::validator_for(&output::foxglove::plot_schema()).unwrap();
    let by_time: BTreeMap<u64, &Value> = states.iter().map(|(t, v)| (*t, v)).collect();
    // every plotted value is the state's, bit for bit
    for (t, p) in plots {
        assert!(
            validator.is_valid(p),
            "/rocket/plot at {t} vs plot_schema: {p}"
        );
        let s = by_time[t];
        for (name, _, _) in output::foxglove::PLOT_FIELDS {
            assert_eq!(p[name], s[*name], "{name} at {t}: plot vs state");
        }
    }
    assert_eq!(
        plots.first().unwrap().0,
        states.first().unwrap().0,
        "first state"
    );
    assert_eq!(
        plots.last().unwrap().0,
        states.last().unwrap().0,
        "last state"
    );
    println!("/rocket/plot: {} of {} states", plots.len(), states.len());
    assert!(
        plots.len() * 2 < states.len(),
        "{} plot messages for {} states: expected far fewer",
        plots.len(),
        states.len()
    );
    // every state between two plot messages lies on the line between them, within 0.1 % of the
    // value's range (Q: of its leg's range) plus rounding
    let fields = [
        "altitude_km",
        "speed_m_s",
        "q_alpha_total_kpa_deg",
        "mach",
        "downrange_km",
    ];
    let range = |f: &str, leg: Option<i64>| {
        let vals = states
            .iter()
            .filter(|(_, s)| leg.is_none_or(|l| s["leg"].as_i64() == Some(l)))
            .map(|(_, s)| s[f].as_f64().unwrap());
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        hi - lo
    };
    let sec = |t: u64| t as f64 * 1e-9;
    for w in plots.windows(2) {
        let ((ta, a), (tb, b)) = (&w[0], &w[1]);
        for (t, s) in states.iter().filter(|(t, _)| t > ta && t < tb) {
            let x = (sec(*t) - sec(*ta)) / (sec(*tb) - sec(*ta));
            let leg = s["leg"].as_i64().unwrap();
            for (f, r) in fields.iter().map(|f| (*f, range(f, None))).chain([(
                "dynamic_pressure_kpa",
                range("dynamic_pressure_kpa", Some(leg)),
            )]) {
                let (va, vb) = (a[f].as_f64().unwrap(), b[f].as_f64().unwrap());
                let line = va + (vb - va) * x;
                let err = (s[f].as_f64().unwrap() - line).abs();
                let tol = 1e-3 * r * (1.0 + 1e-6) + 1e-9;
                assert!(
                    err <= tol,
                    "{f} at {t}: {err} off the line between the plot messages at {ta} and {tb}, \
                     tolerance {tol}"
                );
            }
        }
    }
}

#[test]
fn rocket_is_labelled_and_has_an_axis_line() {
    let (m, _flight) = messages();
    let marker = &m["/rocket/marker"];
    assert_eq!(marker.len(), 1, "the marker once");
    let e = &marker[0].1["entities"][0];
    assert_eq!(e["id"], "rocket_marker");
    assert_eq!(e["frame_id"], "rocket_enu");
    assert_eq!(e["frame_locked"], true);
    let text = &e["texts"][0];
    assert_eq!(text["text"], "rocket");
    assert_eq!(
        text["scale_invariant"], true,
        "a label of fixed size on the screen"
    );
    // the model's axis line, in pixels, along body x from the tail to the nose tip
    let scene = &m["/rocket/scene"].first().unwrap().1;
    let rocket = scene["entities"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["id"] == "rocket")
        .unwrap();
    let line = &rocket["lines"][0];
    assert_eq!(line["scale_invariant"], true);
    assert!(line["thickness"].as_f64().unwrap() >= 3.0, "{line}");
    let xs: Vec<f64> = line["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["x"].as_f64().unwrap())
        .collect();
    // 7.29 m x 200, centred: from -729 m to +729 m while the motor burns
    assert!(
        (xs[0] + 729.0).abs() < 1e-6 && (xs[1] - 729.0).abs() < 1e-6,
        "axis line {xs:?}"
    );
}
