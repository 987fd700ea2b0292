//! The errors of the dynamics crate.

/// Errors of the dynamics crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The integrator failed.
    #[error("integration failed in phase {phase}: {source}")]
    Integration {
        /// Flight phase.
        phase: &'static str,
        /// Cause.
        #[source]
        source: ode::OdeError,
    },
    /// An input is out of range.
    #[error("invalid {what} = {value}: {allowed}")]
    InvalidInput {
        /// Which input.
        what: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        allowed: &'static str,
    },
    /// A date or time that does not exist.
    #[error("invalid epoch: {0}")]
    InvalidEpoch(String),
}

/// `Ok` if `ok`, else [`DynamicsError::InvalidInput`] with these texts.
pub(crate) fn require(
    ok: bool,
    what: &'static str,
    value: f64,
    allowed: &'static str,
) -> Result<(), DynamicsError> {
    if ok {
        Ok(())
    } else {
        Err(DynamicsError::InvalidInput {
            what,
            value,
            allowed,
        })
    }
}
