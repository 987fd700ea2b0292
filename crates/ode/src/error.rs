//! Integration failures.

/// Integration failures.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OdeError {
    /// The step fell below `h_min`.
    #[error("step size underflow at t = {t}: h = {h:e} is below h_min = {h_min:e}")]
    StepTooSmall {
        /// Time.
        t: f64,
        /// Step size.
        h: f64,
        /// Minimum step.
        h_min: f64,
    },
    /// The state or its derivative became NaN or infinite.
    #[error("state is not finite at t = {t} (step h = {h:e}), component {component}")]
    NonFinite {
        /// Time.
        t: f64,
        /// Step size.
        h: f64,
        /// The first non-finite component.
        component: usize,
    },
    /// `max_steps` was exceeded.
    #[error("more than {max_steps} steps before reaching t_end; stopped at t = {t}")]
    TooManySteps {
        /// Time.
        t: f64,
        /// The limit.
        max_steps: usize,
    },
    /// Options out of range.
    #[error("invalid integrator option {name} = {value}: {reason}")]
    InvalidOptions {
        /// Option name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is allowed.
        reason: &'static str,
    },
}
