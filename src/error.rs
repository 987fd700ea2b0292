//! The binary's error kinds and exit codes (STYLE.md: 0 ok, 1 the run failed, 2 bad input).

use std::process::ExitCode;

/// An error caused by the user's input (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error(transparent)]
pub struct BadInput(#[from] pub anyhow::Error);

impl BadInput {
    /// Wraps any error as bad input.
    pub fn from_error(err: impl std::error::Error + Send + Sync + 'static) -> Self {
        Self(err.into())
    }
}

/// `err` as bad input (exit code 2).
pub fn bad(err: impl Into<anyhow::Error>) -> anyhow::Error {
    BadInput(err.into()).into()
}

/// True when `err` was caused by bad input: anything marked [`BadInput`], a mission that does
/// not load, an output directory or file srocket may not replace, a design point the sizing
/// laws refuse.
pub fn is_bad_input(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.is::<BadInput>()
            || e.is::<crate::mission::LoadError>()
            || e.is::<crate::mission::MissionError>()
            || e.is::<crate::staging::OutputDirError>()
            || matches!(
                e.downcast_ref::<output::OutputError>(),
                Some(output::OutputError::UnsafeTarget { .. })
            )
    })
}

/// True when the command stopped because its standard output was closed (`srocket check
/// missions/*.toml | head -1`): not a failure, and nothing to say, as for other Unix tools.
pub fn is_closed_output(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.downcast_ref::<std::io::Error>()
            .is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// The exit code of a command's result.
pub fn exit_code(result: &anyhow::Result<()>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) if is_closed_output(err) => ExitCode::SUCCESS,
        Err(err) if is_bad_input(err) => ExitCode::from(2),
        Err(_) => ExitCode::from(1),
    }
}
