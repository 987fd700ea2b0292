//! The crate's error type.

use std::path::PathBuf;

/// Errors of the output crate. Every I/O variant names the file; its message does not repeat
/// the cause, which is its `source()` (print the chain, as anyhow's `{:#}` does, to see both;
/// issue 12: the OS error was printed twice).
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// Creating, writing, flushing or renaming a file failed.
    #[error("I/O error on {path}")]
    Io {
        /// The file (or, for a temporary file, its directory).
        path: PathBuf,
        /// Cause.
        #[source]
        source: std::io::Error,
    },
    /// The path to be written exists and is not a regular file (a symbolic link, directory,
    /// FIFO, socket or device node): refused and left untouched.
    #[error(
        "refusing to write {path}: it is {found}; srocket writes only regular files or new paths"
    )]
    UnsafeTarget {
        /// The path.
        path: PathBuf,
        /// What is there ("a symbolic link", "a FIFO", ...).
        found: &'static str,
    },
    /// The MCAP writer failed.
    #[error("MCAP error writing {path}")]
    Mcap {
        /// The target file.
        path: PathBuf,
        /// Cause.
        #[source]
        source: mcap::McapError,
    },
    /// Drawing a plot failed.
    #[error("plot error writing {path}: {message}")]
    Plot {
        /// The target file.
        path: PathBuf,
        /// What the plotting library said.
        message: String,
    },
    /// A value to be written is NaN or infinite and the policy is to refuse it.
    #[error("non-finite value {value} in field `{field}` at t = {t_s} s")]
    NonFinite {
        /// Field name (message field or column).
        field: String,
        /// Time since liftoff of the offending record, s.
        t_s: f64,
        /// The value.
        value: f64,
    },
    /// Samples or events are not in time order.
    #[error("time goes backwards: {what} at t = {t_s} s follows t = {previous_t_s} s")]
    TimeOrder {
        /// Which record.
        what: String,
        /// Its time, s.
        t_s: f64,
        /// The previous record's time, s.
        previous_t_s: f64,
    },
    /// An input to a writer is inconsistent or out of range.
    #[error("invalid {what}: {detail}")]
    InvalidInput {
        /// Which input.
        what: &'static str,
        /// What is wrong, with the offending values.
        detail: String,
    },
    /// Serializing a message to JSON failed.
    #[error("JSON serialization of a `{topic}` message failed")]
    Json {
        /// Topic of the message.
        topic: String,
        /// Cause.
        #[source]
        source: serde_json::Error,
    },
}

impl OutputError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io {
            path: path.into(),
            source,
        }
    }
}
