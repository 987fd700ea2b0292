//! What a solve returns.

/// One wall face of the finest grid.
#[derive(Debug, Clone, Copy)]
pub struct WallPoint {
    /// Face mid-point x from the tip, in base radii.
    pub x: f64,
    /// Face mid-point radius, in base radii.
    pub r: f64,
    /// Pressure coefficient (p - p_inf) / q_inf.
    pub cp: f64,
}

/// Result of one solve.
#[derive(Debug, Clone)]
pub struct EulerResult {
    /// Pressure (wave) drag coefficient on the base area pi R^2 of the nose
    /// ([`nose_wave_drag`](crate::nose_wave_drag)) or of the monitored segment ([`body_wave_drag`](crate::body_wave_drag)).
    pub cd: f64,
    /// Total iterations over all levels.
    pub iterations: usize,
    /// Final density residual relative to its maximum on the finest level (stalls near
    /// 1e-2 on pointed tips, see the crate docs; convergence is judged on the drag).
    pub residual: f64,
    /// Whether the finest level met the convergence criterion.
    pub converged: bool,
    /// Wall pressure coefficients on the finest grid (the whole body in the grid: nose and
    /// cylinder, or nose and afterbody segments), tip first.
    pub wall: Vec<WallPoint>,
    /// Body nodes of the finest grid (x, r), base radii: face k of `wall` is between nodes
    /// k and k + 1.
    pub wall_nodes: Vec<(f64, f64)>,
    /// Body face index at the end of each segment (nose, then afterbody segments).
    pub segment_faces: Vec<usize>,
    /// Pressure drag of each segment on pi R^2 (integral of C_p d(r^2)), nose first.
    pub segment_cd: Vec<f64>,
    /// Smallest Mach number of the last cell column (the outflow).
    pub exit_min_mach: f64,
    /// Largest |drag change| over the last window relative to the window before, finest level
    /// (the convergence measure).
    pub drag_change: f64,
}
