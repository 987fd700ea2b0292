//! Unit tests of the schemas and the time helpers.

use serde_json::{Value, json};

use super::*;

#[test]
fn vendored_schemas_parse_and_are_named() {
    for (text, title) in [
        (FRAME_TRANSFORM_SCHEMA, "foxglove.FrameTransform"),
        (FRAME_TRANSFORMS_SCHEMA, "foxglove.FrameTransforms"),
        (LOCATION_FIX_SCHEMA, "foxglove.LocationFix"),
        (LOG_SCHEMA, "foxglove.Log"),
        (SCENE_UPDATE_SCHEMA, "foxglove.SceneUpdate"),
    ] {
        let v: Value = serde_json::from_str(text).unwrap();
        assert_eq!(v["title"], title);
    }
}

/// Foxglove's parser subset: every property has exactly one `type` string, never "null".
fn check_subset(schema: &Value, path: &str) {
    let t = schema.get("type");
    assert!(
        matches!(t, Some(Value::String(s)) if s != "null"),
        "{path}: type must be one string, got {t:?}"
    );
    if let Some(props) = schema.get("properties").and_then(Value::as_object) {
        for (k, v) in props {
            check_subset(v, &format!("{path}.{k}"));
        }
    }
}

#[test]
fn state_schema_stays_in_foxglove_subset_and_lists_all_fields() {
    let s = state_schema();
    check_subset(&s, "state");
    let props = s["properties"].as_object().unwrap();
    assert_eq!(
        props.len(),
        STATE_FIELDS.len(),
        "duplicate field names in STATE_FIELDS"
    );
    assert_eq!(s["required"].as_array().unwrap().len(), STATE_FIELDS.len());
}

#[test]
fn time_splits_nanoseconds() {
    assert_eq!(
        time_json(1_700_000_000_123_456_789),
        json!({"sec": 1_700_000_000u64, "nsec": 123_456_789u64})
    );
    assert_eq!(sec_nsec(5_000_000_001), (5, 1));
}
