//! Supersonic wave drag of blunt-tipped noses from the `euler` crate's solver, tabulated
//! lazily over fineness and Mach number: the [`EulerNoseDrag`] source.
//!
//! The inviscid nose wave drag on the base area depends only on the nose shape, its fineness
//! L/d and the Mach number. A solve takes about 0.2 s on the grid used here, far too long to
//! repeat for every configuration of a design sweep, so the solutions are computed at fixed
//! nodes and interpolated:
//! - Mach nodes [`MACH_NODES`] from 1.1 to 6, monotone cubic (PCHIP) in Mach between them;
//! - fineness nodes 3 * 2^(k/4) (every 19 %, fineness 3 of the NASA TR R-100 noses is a node),
//!   linear in (log fineness, log drag) between the two nodes around the wanted fineness (exact
//!   for a power law, which the wave drag nearly is); a fineness on a node uses that node.
//!
//! A node (one shape, one fineness, all Mach nodes) is solved once per source value, its Mach
//! numbers in parallel through rayon (so a source used from inside a rayon sweep shares its
//! pool). Predictors that need a node being solved share the work: each takes the Mach numbers
//! nobody has started and then waits only for solves running on other threads (each solve is
//! serial, so the wait always ends; no thread ever waits on a rayon job it might itself be
//! holding up). Interpolation in fineness is checked against a direct solve in the tests
//! (`fineness_interpolation_matches_a_direct_solve`).
//!
//! Nodes can also persist: with a [`NoseFlowStore`] a node is read from it if it holds one
//! that matches the Mach nodes, and saved to it once solved. The store key carries a
//! fingerprint (`euler::REVISION` and a hash of the solver options and the Mach nodes), so a
//! source never reads values solved with other numerics.

use std::collections::HashMap;
use std::panic::AssertUnwindSafe;
use std::sync::{Arc, Condvar, Mutex, MutexGuard};

use euler::{EulerOptions, nose_wave_drag};
use rayon::prelude::*;

use super::nose_flow::{
    NoseFlowKey, NoseFlowNode, NoseFlowStore, NoseWaveDrag, NoseWaveTable, ShapeKey, shape_key,
};
use crate::AeroError;
use crate::geometry::NoseShape;

/// Mach numbers at which the Euler solutions are tabulated.
const MACH_NODES: [f64; 11] = [1.1, 1.2, 1.3, 1.4, 1.6, 1.8, 2.0, 2.5, 3.0, 4.0, 6.0];
/// Smallest fineness-node index: 3 * 2^(-14/4) = 0.27.
const K_MIN: i32 = -14;
/// Largest fineness-node index: 3 * 2^(8/4) = 12 (at 17 a power-1/4 nose at M 6 does not
/// converge on the table grid).
const K_MAX: i32 = 8;

/// Fineness L/d of node `k`.
fn fineness_node(k: i32) -> f64 {
    3.0 * 2f64.powf(f64::from(k) / 4.0)
}

/// Solver settings of the tabulated nodes: a 64 x 32 grid, half the cells of the solver's
/// default 96 x 48 and about twice as fast, within 2 % of it (test
/// `table_grid_agrees_with_the_default_grid`; within 1 % of a 192 x 96 grid in six cases).
fn table_options() -> EulerOptions {
    EulerOptions {
        ni: 64,
        nj: 32,
        ..EulerOptions::default()
    }
}

/// One Mach solve of a node.
#[derive(Debug, Clone)]
enum Task {
    /// Nobody has started it.
    Open,
    /// A thread is solving it (serially).
    Claimed,
    /// Solved, or the solver's message.
    Done(Result<f64, String>),
}

/// A node being solved or solved: its Mach solves and, once all are done, its values.
#[derive(Debug)]
struct NodeState {
    /// Whether the store was asked for the node.
    store_checked: bool,
    tasks: Vec<Task>,
    values: Option<Result<Vec<f64>, String>>,
}

#[derive(Debug)]
struct NodeSlot {
    state: Mutex<NodeState>,
    done: Condvar,
}

impl NodeSlot {
    fn lock(&self) -> MutexGuard<'_, NodeState> {
        self.state.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// Blunt-tipped noses from Euler solutions tabulated over fineness and Mach nodes (module
/// docs); pointed tips, and noses blunter than the first fineness node (0.27), take the
/// surface-pressure law (`None`). Solved nodes are kept in the value (share it by `Arc` between
/// the predictors of a sweep) and, with [`Self::with_store`], in a store.
#[derive(Debug)]
pub struct EulerNoseDrag {
    options: EulerOptions,
    fingerprint: String,
    store: Option<Arc<dyn NoseFlowStore>>,
    memo: Mutex<HashMap<(ShapeKey, i32), Arc<NodeSlot>>>,
}

impl Default for EulerNoseDrag {
    fn default() -> Self {
        Self::new()
    }
}

impl EulerNoseDrag {
    /// Mach numbers at which the Euler solutions are tabulated.
    pub const MACH_NODES: [f64; 11] = MACH_NODES;

    /// Solver settings of the production tabulation: the solver's defaults on a 64 x 32 grid
    /// (within 2 % of its default 96 x 48, about twice as fast).
    pub fn table_options() -> EulerOptions {
        table_options()
    }

    /// The production tabulation ([`Self::table_options`], [`Self::MACH_NODES`]), in memory only.
    pub fn new() -> Self {
        Self::with_solver_options(table_options())
    }

    /// The tabulation on other solver settings (a coarse grid for quick tests); its
    /// fingerprint differs, so a store never mixes its nodes with the production ones.
    pub fn with_solver_options(options: EulerOptions) -> Self {
        let fingerprint = fingerprint(&options);
        Self {
            options,
            fingerprint,
            store: None,
            memo: Mutex::new(HashMap::new()),
        }
    }

    /// Reads nodes from `store` and saves the ones solved there.
    pub fn with_store(mut self, store: Arc<dyn NoseFlowStore>) -> Self {
        self.store = Some(store);
        self
    }

    /// `euler::REVISION` and a hash of the solver options and the Mach nodes: the part of the
    /// store key that changes with the numerics.
    pub fn fingerprint(&self) -> &str {
        &self.fingerprint
    }

    /// Range of fineness ratios covered by the nodes (0.27 to 12).
    pub fn fineness_range() -> (f64, f64) {
        (fineness_node(K_MIN), fineness_node(K_MAX))
    }

    /// Solves ahead of time every node that predictors of `shape` at the fineness ratios
    /// `fineness` (nose length over base diameter) will read, calling `progress(done, total)`
    /// first and after each node; returns the number of nodes (0 for a pointed tip, which
    /// needs none). Optional: a predictor solves what it needs itself; this lets a caller show
    /// the progress of that one-off work (about 2 s of CPU per node) before a sweep.
    pub fn prepare(
        &self,
        shape: NoseShape,
        fineness: &[f64],
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<usize, AeroError> {
        if !shape.has_blunt_tip() {
            return Ok(0);
        }
        // a nose more slender than the last node uses that node (similarity rule)
        let hi = Self::fineness_range().1;
        let mut ks: Vec<i32> = fineness
            .iter()
            .flat_map(|&f| nodes_for(f.min(hi)))
            .collect();
        ks.sort_unstable();
        ks.dedup();
        progress(0, ks.len());
        // nodes in parallel (each also spreads its Mach numbers over the pool); the count and
        // the report under one lock, so the reports come in order
        let done = Mutex::new(0usize);
        ks.par_iter().try_for_each(|&k| {
            self.node(shape, k)?;
            let mut n = done.lock().unwrap_or_else(|p| p.into_inner());
            *n += 1;
            progress(*n, ks.len());
            Ok::<(), AeroError>(())
        })?;
        Ok(ks.len())
    }

    /// The wave drag of `shape` at fineness `fineness` (within [`Self::fineness_range`]) at
    /// each of [`Self::MACH_NODES`], interpolated between fineness nodes.
    pub fn mach_node_values(&self, shape: NoseShape, fineness: f64) -> Result<Vec<f64>, AeroError> {
        let ks = nodes_for(fineness);
        let (Some(&below), Some(&last)) = (ks.first(), ks.last()) else {
            let (lo, hi) = Self::fineness_range();
            return Err(AeroError::NoseFlowSolver {
                shape: format!("{shape:?}"),
                fineness,
                reason: format!("fineness outside the tabulated range {lo:.3}..{hi:.3}"),
            });
        };
        if below == last {
            return self.node(shape, below);
        }
        let u = 4.0 * (fineness / 3.0).log2();
        let (lo, hi) = (self.node(shape, below)?, self.node(shape, last)?);
        // linear in (log fineness, log drag): exact for a power law cd ~ fineness^-p
        let t = u - f64::from(below);
        Ok(lo
            .iter()
            .zip(&hi)
            .map(|(&a, &b)| {
                if a > 0.0 && b > 0.0 {
                    (a.ln() + t * (b.ln() - a.ln())).exp()
                } else {
                    a + t * (b - a)
                }
            })
            .collect())
    }

    /// Node `k` of `shape`: from the memo, else from the store, else solved (and then saved).
    fn node(&self, shape: NoseShape, k: i32) -> Result<Vec<f64>, AeroError> {
        let slot = {
            let mut memo = self.memo.lock().unwrap_or_else(|p| p.into_inner());
            Arc::clone(memo.entry((shape_key(shape), k)).or_insert_with(|| {
                Arc::new(NodeSlot {
                    state: Mutex::new(NodeState {
                        store_checked: false,
                        tasks: vec![Task::Open; MACH_NODES.len()],
                        values: None,
                    }),
                    done: Condvar::new(),
                })
            }))
        };
        let fineness = fineness_node(k);
        let key = NoseFlowKey {
            fingerprint: self.fingerprint.clone(),
            shape,
            node: k,
            fineness,
        };
        self.load_once(&slot, &key);
        if let Some(values) = slot.lock().values.clone() {
            return self.named(values, shape, fineness);
        }
        // take every Mach solve nobody has started (in parallel), then wait for the rest
        (0..MACH_NODES.len()).into_par_iter().for_each(|i| {
            let claimed = {
                let mut state = slot.lock();
                let open = matches!(state.tasks[i], Task::Open);
                if open {
                    state.tasks[i] = Task::Claimed;
                }
                open
            };
            if claimed {
                // serial: nothing between the claim and the result waits on anything (and a
                // panic is an error of this Mach number, so no waiter is left waiting)
                let solved = std::panic::catch_unwind(AssertUnwindSafe(|| {
                    self.solve(shape, fineness, MACH_NODES[i])
                }))
                .unwrap_or_else(|_| Err(format!("Mach {}: the solver panicked", MACH_NODES[i])));
                self.finish(&slot, &key, i, solved);
            }
        });
        let mut state = slot.lock();
        while state.values.is_none() {
            state = slot.done.wait(state).unwrap_or_else(|p| p.into_inner());
        }
        let values = state.values.clone().expect("values set");
        drop(state);
        self.named(values, shape, fineness)
    }

    /// The node's values, or its solver message as an error naming the node.
    fn named(
        &self,
        values: Result<Vec<f64>, String>,
        shape: NoseShape,
        fineness: f64,
    ) -> Result<Vec<f64>, AeroError> {
        values.map_err(|reason| AeroError::NoseFlowSolver {
            shape: format!("{shape:?}"),
            fineness,
            reason,
        })
    }

    /// Asks the store for the node, once per slot (nodes that do not match the Mach nodes
    /// are ignored and solved again).
    fn load_once(&self, slot: &NodeSlot, key: &NoseFlowKey) {
        let Some(store) = &self.store else { return };
        let mut state = slot.lock();
        if state.store_checked {
            return;
        }
        state.store_checked = true;
        let loaded = store.load(key).filter(|node| {
            node.mach == MACH_NODES
                && node.wave_drag.len() == MACH_NODES.len()
                && node.wave_drag.iter().all(|v| v.is_finite())
        });
        if let Some(node) = loaded {
            state.tasks = node.wave_drag.iter().map(|&v| Task::Done(Ok(v))).collect();
            state.values = Some(Ok(node.wave_drag));
            slot.done.notify_all();
        }
    }

    /// Records Mach solve `i`; the thread that completes the node assembles its values, saves
    /// them to the store and wakes the waiting threads.
    fn finish(&self, slot: &NodeSlot, key: &NoseFlowKey, i: usize, solved: Result<f64, String>) {
        let completed = {
            let mut state = slot.lock();
            state.tasks[i] = Task::Done(solved);
            let all: Option<Vec<Result<f64, String>>> = state
                .tasks
                .iter()
                .map(|t| match t {
                    Task::Done(r) => Some(r.clone()),
                    _ => None,
                })
                .collect();
            match all {
                Some(results) if state.values.is_none() => {
                    let values: Result<Vec<f64>, String> = results.into_iter().collect();
                    state.values = Some(values.clone());
                    slot.done.notify_all();
                    values.ok()
                }
                _ => None,
            }
        };
        if let (Some(values), Some(store)) = (completed, &self.store) {
            store.save(
                key,
                &NoseFlowNode {
                    mach: MACH_NODES.to_vec(),
                    wave_drag: values,
                },
            );
        }
    }

    /// One Euler solve of `shape` at fineness `fineness` and Mach `mach`.
    fn solve(&self, shape: NoseShape, fineness: f64, mach: f64) -> Result<f64, String> {
        let length_over_radius = 2.0 * fineness;
        let profile = move |xi: f64| shape.radius_ratio(xi, length_over_radius);
        match nose_wave_drag(&profile, fineness, mach, &self.options) {
            Ok(r) if r.converged => Ok(r.cd),
            Ok(r) => Err(format!(
                "Mach {mach}: not converged after {} iterations (drag {})",
                r.iterations, r.cd
            )),
            Err(e) => Err(format!("Mach {mach}: {e}")),
        }
    }
}

impl NoseWaveDrag for EulerNoseDrag {
    /// Blunt tips from fineness 0.27 on; a nose more slender than the last node (12) takes that
    /// node through the supersonic similarity rule (see [`NoseWaveTable::wave_drag`]).
    fn supersonic_table(
        &self,
        shape: NoseShape,
        fineness: f64,
    ) -> Result<Option<NoseWaveTable>, AeroError> {
        let (fineness_min, fineness_max) = Self::fineness_range();
        if !(shape.has_blunt_tip() && fineness >= fineness_min) {
            return Ok(None);
        }
        let values = self.mach_node_values(shape, fineness.min(fineness_max))?;
        let similarity = (fineness_max / fineness).min(1.0);
        NoseWaveTable::new(MACH_NODES.to_vec(), values, similarity).map(Some)
    }
}

/// `euler::REVISION` and the FNV-1a (64 bit) hash of the settings that determine a node's
/// values: the solver options, the Mach nodes and the fineness-node rule.
fn fingerprint(options: &EulerOptions) -> String {
    let settings = format!("{MACH_NODES:?} {options:?} fineness 3 * 2^(k/4)");
    let hash = settings.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    format!("e{}-{hash:016x}", euler::REVISION)
}

/// The fineness nodes [`EulerNoseDrag::mach_node_values`] reads for `fineness` (empty outside
/// the range).
fn nodes_for(fineness: f64) -> Vec<i32> {
    let (lo, hi) = EulerNoseDrag::fineness_range();
    if !(lo..=hi).contains(&fineness) {
        return Vec::new();
    }
    let u = 4.0 * (fineness / 3.0).log2();
    if (u - u.round()).abs() < 1e-9 {
        return vec![u.round() as i32];
    }
    let below = (u.floor() as i32).clamp(K_MIN, K_MAX - 1);
    vec![below, below + 1]
}

#[cfg(test)]
mod tests;
