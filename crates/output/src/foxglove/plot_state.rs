//! `srocket.PlotState` on `/rocket/plot`: the few values the layout's plots draw, one message
//! per state beside the full `/rocket/state`.
//!
//! Why a topic of its own (README "Foxglove", measured in Lichtblick 1.28.1): a Plot panel
//! reads its topic's whole history message by message, in round trips to the file reader's
//! worker of 17 ms of log time each, two messages at 10 Hz; five panels on the 7169 states of a
//! 716 s flight had drawn a tenth to a third of it after 60 s. This topic carries only the
//! states that draw the plotted values (`plot_keep.rs`: 211 of 7169), and the same panels draw
//! the whole flight about 10 s after the file opens. The values are the ones of
//! `/rocket/state`, bit for bit.

use dynamics::flight::Sample;

use super::messages::{StateWriter, leg_number};
use super::proto::ProtoWriter;
use super::state::{descriptor_set, json_schema};
use super::{FieldKind, PLOT_SCHEMA_NAME};
use crate::OutputError;
use crate::finite::FiniteGuard;
use crate::geo::SiteFrame;

/// The fields of `srocket.PlotState`: name, kind, description (with the unit); each is the
/// `/rocket/state` field of the same name.
pub const PLOT_FIELDS: &[(&str, FieldKind, &str)] = {
    use FieldKind::*;
    &[
        ("timestamp", Time, "Time of the state: launch epoch + t_s"),
        ("t_s", Number, "Time since liftoff, s"),
        (
            "leg",
            Integer,
            "Leg of the flight: 0 ascent (gamma_R >= 0), 1 descent (gamma_R < 0)",
        ),
        (
            "altitude_km",
            Number,
            "Altitude above the reference sphere, km",
        ),
        (
            "downrange_km",
            Number,
            "Great-circle distance from the launch site on the sphere, km",
        ),
        ("speed_m_s", Number, "Earth-relative speed v_R, m/s"),
        ("mach", Number, "Mach number"),
        ("dynamic_pressure_kpa", Number, "Dynamic pressure Q, kPa"),
        ("q_alpha_total_kpa_deg", Number, "Q alpha_tot, kPa deg"),
    ]
};

/// The protobuf schema of `srocket.PlotState` (a `google.protobuf.FileDescriptorSet`, built
/// like `state_descriptor_set`'s from [`PLOT_FIELDS`]).
pub fn plot_descriptor_set() -> Vec<u8> {
    descriptor_set("PlotState", PLOT_FIELDS)
}

/// The JSON schema of `srocket.PlotState` decoded to JSON (what the tests check it against).
pub fn plot_schema() -> serde_json::Value {
    json_schema(
        PLOT_SCHEMA_NAME,
        "The plotted values of an srocket flight at one instant (the same as /rocket/state's)",
        PLOT_FIELDS,
    )
}

/// The `srocket.PlotState` message of a sample, protobuf-encoded.
pub fn plot_state(
    g: &mut FiniteGuard,
    unix_nanos: u64,
    s: &Sample,
    site: &SiteFrame,
) -> Result<Vec<u8>, OutputError> {
    g.at(s.t_s);
    let mut w = StateWriter {
        w: ProtoWriter::new(g),
        next: 0,
        fields: PLOT_FIELDS,
    };
    w.time("timestamp", unix_nanos);
    w.num("t_s", s.t_s)?;
    w.int("leg", leg_number(s));
    w.num("altitude_km", s.altitude_m / 1000.0)?;
    w.num("downrange_km", site.downrange_km(&s.r_ecef_m))?;
    w.num("speed_m_s", s.speed_m_s)?;
    w.num("mach", s.mach)?;
    w.num("dynamic_pressure_kpa", s.dynamic_pressure_pa / 1000.0)?;
    w.num("q_alpha_total_kpa_deg", s.q_alpha_total_pa_deg / 1000.0)?;
    debug_assert_eq!(w.next, PLOT_FIELDS.len());
    Ok(w.w.finish())
}
