//! The flight's events so far as one message: `/events/list` (`srocket.EventList`, JSON), sent
//! with every event beside its `foxglove.Log` line on `/events`.
//!
//! Why (README "Foxglove", read in Lichtblick 1.28.1's source): after a seek a viewer restores
//! the latest message of each topic at or before the seek time, and the Log panel starts empty
//! and shows only what it then receives, so with one log message per event it shows only the
//! latest event. The latest `/events/list` message holds every event up to its time, so a panel
//! that shows the latest message (the layout's Table panel, `/events/list.events`) lists every
//! event up to any seek time, and while playing it grows event by event.

use serde_json::{Value, json};

use crate::foxglove::time_json;

/// Name of the event-list schema.
pub const EVENT_LIST_SCHEMA_NAME: &str = "srocket.EventList";

/// One row of the list: the time as the log writes it (`T+79.17 s`), the event's name and the
/// rest of its log line.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct EventRow {
    pub(crate) t_s: f64,
    pub(crate) event: String,
    pub(crate) detail: String,
}

impl EventRow {
    /// The row as JSON text, its keys in the order a table shows them (a Table panel makes its
    /// columns in the order of the keys; `serde_json`'s maps would sort them).
    fn json(&self) -> String {
        let quoted = |s: &str| Value::String(s.to_string()).to_string();
        format!(
            "{{\"time\":{},\"event\":{},\"detail\":{}}}",
            quoted(&format!("T+{:.2} s", self.t_s)),
            quoted(&self.event),
            quoted(&self.detail)
        )
    }
}

/// The events written so far.
#[derive(Debug, Default)]
pub(crate) struct EventList {
    rows: Vec<String>,
}

impl EventList {
    /// Adds `row` and returns the `srocket.EventList` message (JSON) of every row so far at
    /// `unix_nanos`.
    pub(crate) fn push(&mut self, row: &EventRow, unix_nanos: u64) -> Vec<u8> {
        self.rows.push(row.json());
        format!(
            "{{\"timestamp\":{},\"events\":[{}]}}",
            time_json(unix_nanos),
            self.rows.join(",")
        )
        .into_bytes()
    }
}

/// The JSON schema of `srocket.EventList` (in the subset of JSON Schema Foxglove's and
/// Lichtblick's parsers read: objects with properties, one `type` each, arrays of objects).
pub fn event_list_schema() -> Value {
    let text = |d: &str| json!({ "type": "string", "description": d });
    json!({
        "title": EVENT_LIST_SCHEMA_NAME,
        "description": "Every event of an srocket flight up to the message's time, in time order",
        "type": "object",
        "properties": {
            "timestamp": {
                "type": "object",
                "title": "time",
                "description": "Time of the latest event",
                "properties": {
                    "sec": { "type": "integer", "minimum": 0 },
                    "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 }
                },
                "required": ["sec", "nsec"]
            },
            "events": {
                "type": "array",
                "description": "The events so far, oldest first",
                "items": {
                    "type": "object",
                    "properties": {
                        "time": text("Time since liftoff, `T+<s> s`, to 0.01 s"),
                        "event": text("Event name (liftoff, burnout, apogee, ...)"),
                        "detail": text("The rest of the event's /events log line"),
                    },
                    "required": ["time", "event", "detail"]
                }
            }
        },
        "required": ["timestamp", "events"]
    })
}
