//! Counters of an integration.

/// Counters, kept as `dopri5.f` keeps them so that they can be compared with its output.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Right-hand-side evaluations actually made (dopri5.f NFCN: 1 at the start, 1 in HINIT,
    /// 6 per attempted step; plus, here, 1 per restart after a reset and 1 more if HINIT runs
    /// again. dopri5.f counts 2 at the start even when the initial step is given.)
    pub rhs_evaluations: usize,
    /// Accepted steps (dopri5.f NACCPT).
    pub accepted_steps: usize,
    /// Rejected steps after the first accepted one (dopri5.f NREJCT: rejections before the first
    /// accepted step are not counted here, only in `steps`).
    pub rejected_steps: usize,
    /// All attempted steps, accepted or rejected (dopri5.f NSTEP).
    pub steps: usize,
}
