//! srocket's output sinks: MCAP logs that open well in Foxglove, SVG plots and CSV.
//!
//! Every writer takes a [`FlightRecord`]: one flown trajectory plus what is needed to present it
//! (launch epoch and site, the mission file, the sizing, the vehicle's outline, the Earth, the
//! guidance law).
//! Writers implement [`FlightSink`] (the idea of ripgrep's `Sink`: the producer does not know where
//! its output goes):
//!
//! - [`McapSink`]: a zstd-compressed, chunked and indexed MCAP file with Foxglove schemas
//!   (`/tf`, `/tf_static`, `/rocket/location`, `/rocket/state`, `/rocket/scene` (the rocket
//!   and the trail's last segment), `/rocket/trail` (the trail's kept points, sent when they
//!   change), `/rocket/level` (the microgravity altitude), `/rocket/sun` (the Sun arrow, on
//!   sun-pointing flights), `/events`), the mission file as an attachment and the sizing as
//!   metadata;
//! - [`footprint`]: a dispersion's nominal track and impact footprint (`foxglove.GeoJSON`) for
//!   the Map panel;
//! - [`CsvSink`]: one row per sample or event;
//! - [`MemorySink`]: keeps owned copies, for tests.
//!
//! Every file goes through the one atomic writer, [`atomic`]: written under a temporary name in
//! the target directory, forced to disk and renamed when complete (the directory forced to disk
//! after), so that a failed write never leaves a file that looks finished; only regular files
//! or new paths are ever replaced, and files are created 0644.
//!
//! The [`plot`] module draws SVG figures: the state and control histories of one flight, the
//! microgravity map over (l, d^2) and a drag curve.
//!
//! ```no_run
//! # fn demo(record: &output::FlightRecord<'_>) -> Result<(), output::OutputError> {
//! use output::{FlightSink, McapSink};
//! let mut sink = McapSink::in_dir("runs");
//! sink.write(record)?;
//! output::plot::plot_flight("runs/flight.svg", record)?;
//! # Ok(()) }
//! ```
#![deny(missing_docs)]

pub mod atomic;
pub mod contour;
mod csv_sink;
mod error;
mod event_list;
pub mod finite;
pub mod footprint;
pub mod foxglove;
pub mod geo;
mod mcap_sink;
mod memory;
pub mod plot;
mod plot_keep;
mod record;
mod scene;
mod spent;
mod trail;

pub use csv_sink::CsvSink;
pub use error::OutputError;
pub use event_list::{EVENT_LIST_SCHEMA_NAME, event_list_schema};
pub use finite::{FiniteGuard, NonFinitePolicy};
pub use mcap_sink::{McapOptions, McapSink, McapWriteSummary, write_mcap};
pub use memory::{MemorySink, OwnedFlightRecord};
pub use plot::{MapOptimum, MicrogravityMap};
pub use record::{
    FlightRecord, LaunchSite, TimelineItem, VehicleOutline, event_label, km_text, timeline,
};
pub use spent::SpentTrack;

/// Somewhere a finished flight can be written (an MCAP file, a CSV file, memory).
pub trait FlightSink {
    /// Writes one flight. A failed write leaves no partial output that looks complete.
    fn write(&mut self, record: &FlightRecord<'_>) -> Result<(), OutputError>;
}
