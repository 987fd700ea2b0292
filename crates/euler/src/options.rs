//! Solver settings: grid size, grid sequencing, time stepping, convergence, domain, and the
//! extra body-node clustering of whole-body grids.

/// Solver settings. `Default` is the production setting.
#[derive(Debug, Clone)]
pub struct EulerOptions {
    /// Cells along the body (tip to outflow) on the finest grid; rounded up to a multiple of
    /// 2^(levels-1).
    pub ni: usize,
    /// Cells from the body to the outer boundary on the finest grid; rounded likewise.
    pub nj: usize,
    /// Number of grid levels in the sequence (1 = finest grid only).
    pub levels: usize,
    /// CFL number of the local time step.
    pub cfl: f64,
    /// Iterations of first-order start on the coarsest level.
    pub first_order_iterations: usize,
    /// Maximum iterations per level.
    pub max_iterations: usize,
    /// Convergence: relative change of the drag over the last `window` iterations below this
    /// on the finest level (coarse levels use 10 times this).
    pub drag_tolerance: f64,
    /// Window of iterations for the drag criterion.
    pub window: usize,
    /// Convergence alternative: density residual dropped by this factor from its maximum.
    pub residual_drop: f64,
    /// Length of the cylinder behind the nose in the grid, in base radii.
    pub tail_radii: f64,
    /// Wall-normal size of the first cell, in base radii.
    pub wall_spacing: f64,
    /// Scale of the outer boundary (standoff margin and vertex radius); 1 = production.
    pub outer_scale: f64,
}

impl Default for EulerOptions {
    fn default() -> Self {
        EulerOptions {
            ni: 96,
            nj: 48,
            levels: 3,
            cfl: 0.9,
            first_order_iterations: 100,
            max_iterations: 4000,
            drag_tolerance: 1e-3,
            window: 100,
            residual_drop: 1e-4,
            tail_radii: 1.5,
            wall_spacing: 0.01,
            outer_scale: 1.0,
        }
    }
}

/// Extra body-node clustering of the afterbody of [`body_wave_drag`](crate::body_wave_drag) (none on the nose-only
/// grid of [`nose_wave_drag`](crate::nose_wave_drag)).
#[derive(Debug, Clone, Copy)]
pub struct AfterbodyClustering {
    /// Peak of the added node density at each afterbody break (base density 1).
    pub break_peak: f64,
    /// e-folding arclength of that peak, base radii.
    pub break_width: f64,
    /// Added density over sloped segments (boattail).
    pub sloped_plateau: f64,
}

impl AfterbodyClustering {
    /// Nodes clustered at the afterbody breaks and over a boattail: the setting checked on the
    /// Arcas body (boattail drag within 1 % from 400 x 48 to 800 x 96; without it 1.2 % lower).
    pub const BOATTAIL: AfterbodyClustering = AfterbodyClustering {
        break_peak: 6.0,
        break_width: 0.25,
        sloped_plateau: 3.0,
    };
}

impl Default for AfterbodyClustering {
    fn default() -> Self {
        AfterbodyClustering {
            break_peak: 0.0,
            break_width: 0.25,
            sloped_plateau: 0.0,
        }
    }
}
