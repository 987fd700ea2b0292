//! The Foxglove layout shipped in `foxglove/srocket-layout.json` refers only to panels it
//! defines, to topics the MCAP writer produces and to fields of the state message.

use std::collections::BTreeSet;

use output::foxglove::STATE_FIELDS;
use serde_json::Value;

const TOPICS: &[&str] = &[
    "/tf",
    "/tf_static",
    "/rocket/location",
    "/rocket/state",
    "/rocket/scene",
    "/rocket/level",
    "/events",
];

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
    for t in ["3D", "map", "Plot", "RosOut", "RawMessages"] {
        assert!(types.contains(t), "no {t} panel");
    }

    let fields: BTreeSet<&str> = STATE_FIELDS.iter().map(|f| f.0).collect();
    let mut plotted = vec![];
    for (id, cfg) in configs {
        if id.starts_with("Plot!") {
            for p in cfg["paths"].as_array().unwrap() {
                let v = p["value"].as_str().unwrap();
                let (topic, field) = v.split_once('.').unwrap();
                assert_eq!(topic, "/rocket/state", "{id}: {v}");
                assert!(
                    fields.contains(field),
                    "{id}: field {field} not in the state message"
                );
                plotted.push(field.to_string());
            }
        }
    }
    for f in [
        "altitude_km",
        "speed_m_s",
        "dynamic_pressure_kpa",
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
