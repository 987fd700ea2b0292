//! Grid sequencing (Blazek 2015, sec. 9.4): the solution on every `2^k`-th node, coarsest
//! first, each injected as the initial guess of the next finer grid; the result on the finest.

use crate::error::EulerError;
use crate::gas::{Cons, GAMMA, Prim, to_prim};
use crate::grid::Grid;
use crate::options::EulerOptions;
use crate::result::{EulerResult, WallPoint};
use crate::solver::Solver;

/// Grid sequence coarsest to finest on `fine`, at CFL number `cfl`.
pub(crate) fn solve_sequence(
    fine: &Grid,
    mach: f64,
    cfl: f64,
    opts: &EulerOptions,
) -> Result<EulerResult, EulerError> {
    let opts = &EulerOptions {
        cfl,
        ..opts.clone()
    };
    let free: Prim = [1.0, mach, 0.0, 1.0 / GAMMA];
    let mut total = 0;
    let mut q_prev: Option<(Vec<Cons>, usize, usize)> = None;
    let mut last = (false, 1.0, f64::NAN);
    let mut wall = Vec::new();
    let mut wall_nodes = Vec::new();
    let mut exit_min_mach = f64::INFINITY;
    let mut cd = 0.0;
    for level in (0..opts.levels).rev() {
        let coarse;
        let g = if level == 0 {
            fine
        } else {
            coarse = fine.coarsened(level as u32)?;
            &coarse
        };
        let mut s = Solver::new(g, free);
        let first_order = if let Some((qc, _cni, cnj)) = &q_prev {
            // inject the coarse solution
            for i in 0..g.ni {
                for j in 0..g.nj {
                    s.q[i * g.nj + j] = qc[(i / 2) * cnj + j / 2];
                }
            }
            0
        } else {
            opts.first_order_iterations
        };
        let tol = if level == 0 {
            opts.drag_tolerance
        } else {
            10.0 * opts.drag_tolerance
        };
        let (it, conv, rr, dc) = s.run(level, first_order, tol, opts)?;
        total += it;
        last = (conv, rr, dc);
        let q_inf = 0.5 * mach * mach;
        cd = s.drag(q_inf);
        if level == 0 {
            wall = (0..g.ni)
                .map(|i| {
                    let (x0, r0) = g.node(i, 0);
                    let (x1, r1) = g.node(i + 1, 0);
                    WallPoint {
                        x: 0.5 * (x0 + x1),
                        r: 0.5 * (r0 + r1),
                        cp: (s.p_wall[i] - free[3]) / q_inf,
                    }
                })
                .collect();
            wall_nodes = (0..=g.ni).map(|i| g.node(i, 0)).collect();
            for j in 0..g.nj {
                let w = to_prim(&s.q[(g.ni - 1) * g.nj + j]);
                let mach_c = (w[1] * w[1] + w[2] * w[2]).sqrt() / (GAMMA * w[3] / w[0]).sqrt();
                exit_min_mach = exit_min_mach.min(mach_c);
            }
        }
        q_prev = Some((s.q.clone(), g.ni, g.nj));
    }
    let mut segment_cd = Vec::new();
    let mut lo = 0;
    for &b in &fine.breaks {
        segment_cd.push(
            (lo..b)
                .map(|k| {
                    let (r0, r1) = (wall_nodes[k].1, wall_nodes[k + 1].1);
                    wall[k].cp * (r1 * r1 - r0 * r0)
                })
                .sum(),
        );
        lo = b;
    }
    Ok(EulerResult {
        cd,
        iterations: total,
        residual: last.1,
        converged: last.0,
        wall,
        wall_nodes,
        segment_faces: fine.breaks.clone(),
        segment_cd,
        exit_min_mach,
        drag_change: last.2,
    })
}
