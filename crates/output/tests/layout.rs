//! The Foxglove layout shipped in `foxglove/srocket-layout.json` refers only to panels it
//! defines, to topics the MCAP writer produces and to fields of their messages.

use std::collections::BTreeSet;

use output::foxglove::{PLOT_FIELDS, STATE_FIELDS};
use serde_json::Value;

const TOPICS: &[&str] = &[
    "/tf",
    "/tf_static",
    "/rocket/location",
    "/rocket/state",
    "/rocket/plot",
    "/rocket/scene",
    "/rocket/marker",
    "/rocket/level",
    "/rocket/sun",
    "/rocket/trail",
    "/events",
    "/events/list",
];

/// A plot path `/topic{field==value}.field` as (topic, filter (field, value), field): the
/// message-path filter of Foxglove and Lichtblick (`{field==value}` after the topic name).
fn split_path(v: &str) -> (&str, Option<(&str, &str)>, &str) {
    let (head, field) = v.rsplit_once('.').unwrap();
    match head.split_once('{') {
        Some((topic, filter)) => {
            let filter = filter
                .strip_suffix('}')
                .unwrap_or_else(|| panic!("{v}: filter"));
            let (k, value) = filter.split_once("==").unwrap_or_else(|| panic!("{v}: =="));
            (topic, Some((k, value)), field)
        }
        None => (head, None, field),
    }
}

fn layout() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../foxglove/srocket-layout.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn leaves(node: &Value, out: &mut BTreeSet<String>) {
    match node {
        Value::String(id) => {
            out.insert(id.clone());
        }
        Value::Object(m) => {
            leaves(&m["first"], out);
            leaves(&m["second"], out);
        }
        other => panic!("unexpected layout node {other}"),
    }
}

#[test]
fn layout_panels_topics_and_fields_exist() {
    let l = layout();
    let configs = l["configById"].as_object().unwrap();
    let mut ids = BTreeSet::new();
    leaves(&l["layout"], &mut ids);
    let defined: BTreeSet<String> = configs.keys().cloned().collect();
    assert_eq!(ids, defined, "panels in the tree vs panels configured");
    let types: BTreeSet<&str> = ids.iter().map(|id| id.split('!').next().unwrap()).collect();
    for t in ["3D", "map", "Plot", "RosOut", "RawMessages", "Table"] {
        assert!(types.contains(t), "no {t} panel");
    }

    // the plots read the compact `/rocket/plot` (a Plot panel reads its topic's whole history
    // message by message; README "Foxglove")
    let fields: BTreeSet<&str> = PLOT_FIELDS.iter().map(|f| f.0).collect();
    let state_fields: BTreeSet<&str> = STATE_FIELDS.iter().map(|f| f.0).collect();
    assert!(
        fields.is_subset(&state_fields),
        "plot fields not in the state"
    );
    let mut plotted = vec![];
    for (id, cfg) in configs {
        if id.starts_with("Plot!") {
            for p in cfg["paths"].as_array().unwrap() {
                let v = p["value"].as_str().unwrap();
                let (topic, filter, field) = split_path(v);
                assert_eq!(topic, "/rocket/plot", "{id}: {v}");
                assert!(
                    fields.contains(field),
                    "{id}: field {field} not in the plot message"
                );
                if let Some((k, value)) = filter {
                    assert!(fields.contains(k), "{id}: filter on {k}, not a plot field");
                    assert!(value.parse::<i64>().is_ok(), "{id}: filter value {value}");
                }
                plotted.push(match filter {
                    Some((k, value)) => format!("{field} if {k}=={value}"),
                    None => field.to_string(),
                });
            }
        }
    }
    // Q of the ascent and of the descent in panels of their own: the re-entry Q (MPa) would
    // flatten the ascent's maximum (about 100 kPa) on one axis
    for f in [
        "altitude_km",
        "speed_m_s",
        "dynamic_pressure_kpa if leg==0",
        "dynamic_pressure_kpa if leg==1",
        "q_alpha_total_kpa_deg",
    ] {
        assert!(plotted.iter().any(|p| p == f), "{f} is not plotted");
    }
    let three_d = &configs["3D!srocket-scene"];
    assert_eq!(three_d["followTf"], "rocket_enu");
    let far = three_d["cameraState"]["far"].as_f64().unwrap();
    assert!(far >= 1.0e6, "far plane {far} m: want thousands of km");
    for t in three_d["topics"].as_object().unwrap().keys() {
        assert!(TOPICS.contains(&t.as_str()), "3D topic {t}");
    }
    assert_eq!(
        configs["map!srocket-map"]["followTopic"],
        "/rocket/location"
    );
    assert_eq!(configs["RosOut!srocket-events"]["topicToRender"], "/events");
    // every event so far, also after a seek (the latest /events/list message)
    assert_eq!(
        configs["Table!srocket-event-list"]["topicPath"],
        "/events/list.events"
    );
    assert!(
        three_d["topics"]["/rocket/marker"]["visible"] == true,
        "the rocket's label is shown"
    );
    assert_eq!(
        configs["RawMessages!srocket-state"]["topicPath"],
        "/rocket/state"
    );
}

/// Foxglove reads a panel's title from `foxglovePanelTitle`, Lichtblick (the open-source fork of
/// Foxglove Studio) from `lichtblickPanelTitle`: every titled panel carries both, equal.
#[test]
fn panel_titles_for_foxglove_and_lichtblick() {
    let l = layout();
    let mut titled = 0;
    for (id, cfg) in l["configById"].as_object().unwrap() {
        let foxglove = cfg.get("foxglovePanelTitle");
        let lichtblick = cfg.get("lichtblickPanelTitle");
        assert_eq!(
            foxglove, lichtblick,
            "{id}: foxglovePanelTitle vs lichtblickPanelTitle"
        );
        if let Some(t) = foxglove {
            assert!(t.as_str().is_some_and(|t| !t.is_empty()), "{id}: title {t}");
            titled += 1;
        }
    }
    assert!(titled >= 5, "only {titled} titled panels");
}

/// Transform preloading is on in the 3D panel, so that after a seek the transform tree holds
/// every frame at the seek time. The key is Lichtblick's 3D panel setting
/// `scene.transforms.enablePreloading` (the "transforms > settings" node of
/// `packages/suite-base/src/panels/ThreeDeeRender/renderables/FrameAxes.ts` in
/// github.com/lichtblick-suite/lichtblick).
#[test]
fn three_d_panel_preloads_transforms() {
    let l = layout();
    let t = &l["configById"]["3D!srocket-scene"]["scene"]["transforms"];
    assert_eq!(t["enablePreloading"], true, "3D scene.transforms: {t}");
}
