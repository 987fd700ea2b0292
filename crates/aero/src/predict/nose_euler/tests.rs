use super::*;

use std::sync::atomic::{AtomicUsize, Ordering};

/// A store in memory that counts what it is asked.
#[derive(Debug, Default)]
struct MemoryStore {
    nodes: Mutex<HashMap<String, NoseFlowNode>>,
    loads: AtomicUsize,
    saves: AtomicUsize,
}

impl NoseFlowStore for MemoryStore {
    fn load(&self, key: &NoseFlowKey) -> Option<NoseFlowNode> {
        self.loads.fetch_add(1, Ordering::SeqCst);
        self.nodes.lock().unwrap().get(&key.id()).cloned()
    }
    fn save(&self, key: &NoseFlowKey, node: &NoseFlowNode) {
        self.saves.fetch_add(1, Ordering::SeqCst);
        self.nodes.lock().unwrap().insert(key.id(), node.clone());
    }
}

/// A coarse grid (32 x 16, two levels): about 15 ms a solve, for the default test tier.
fn coarse() -> EulerOptions {
    EulerOptions {
        ni: 32,
        nj: 16,
        levels: 2,
        ..table_options()
    }
}

#[test]
fn tabulated_nodes_round_trip_through_a_store() {
    // smoke test of the tabulating source on a coarse grid: concurrent predictors share one
    // solve of a node, a second source reads it back from the store bit for bit, and a stored
    // node that does not match the Mach nodes is solved again
    let shape = NoseShape::Power { n: 0.5 };
    let store = Arc::new(MemoryStore::default());
    let first = EulerNoseDrag::with_solver_options(coarse()).with_store(store.clone());
    let solved: Vec<Vec<f64>> = (0..8)
        .into_par_iter()
        .map(|_| first.mach_node_values(shape, 3.0).unwrap())
        .collect();
    assert!(solved.iter().all(|v| v == &solved[0]), "{solved:?}");
    assert_eq!(solved[0].len(), MACH_NODES.len());
    assert!(solved[0].iter().all(|&v| v > 0.0 && v.is_finite()));
    assert_eq!(store.saves.load(Ordering::SeqCst), 1, "node 0 saved once");
    assert_eq!(store.loads.load(Ordering::SeqCst), 1, "store asked once");

    let second = EulerNoseDrag::with_solver_options(coarse()).with_store(store.clone());
    let read = second.mach_node_values(shape, 3.0).unwrap();
    assert!(
        read.iter()
            .zip(&solved[0])
            .all(|(a, b)| a.to_bits() == b.to_bits()),
        "not bit-exact: {read:?} vs {:?}",
        solved[0]
    );
    assert_eq!(
        store.saves.load(Ordering::SeqCst),
        1,
        "read back, not solved"
    );

    // the stored node with another Mach grid: refused, solved again, stored again
    for node in store.nodes.lock().unwrap().values_mut() {
        node.mach[0] = 1.15;
    }
    let third = EulerNoseDrag::with_solver_options(coarse()).with_store(store.clone());
    assert_eq!(third.mach_node_values(shape, 3.0).unwrap(), solved[0]);
    assert_eq!(store.saves.load(Ordering::SeqCst), 2, "solved again");

    // a pointed tip has no table; a blunt one below the first node neither
    assert_eq!(first.supersonic_table(NoseShape::Cone, 3.0), Ok(None));
    assert_eq!(first.supersonic_table(shape, 0.2), Ok(None));
}

#[test]
fn fingerprints_follow_the_numerics() {
    let production = EulerNoseDrag::new();
    assert!(
        production
            .fingerprint()
            .starts_with(&format!("e{}-", euler::REVISION)),
        "{}",
        production.fingerprint()
    );
    assert_eq!(production.fingerprint(), EulerNoseDrag::new().fingerprint());
    assert_ne!(
        production.fingerprint(),
        EulerNoseDrag::with_solver_options(coarse()).fingerprint()
    );
}

#[test]
#[ignore = "slow: 22 table-grid Euler solves and two direct ones, about 5 s of CPU"]
fn fineness_interpolation_matches_a_direct_solve() {
    // von Karman nose at fineness 2.2 (between the nodes 2.12 and 2.52, the farthest from
    // both is 2.31) against a direct Euler solve at 2.2: interpolation error within 2 % at
    // M 1.2 and 2
    let shape = NoseShape::Haack { c: 0.0 };
    let fineness = 2.2;
    let interpolated = EulerNoseDrag::new()
        .mach_node_values(shape, fineness)
        .unwrap();
    let profile = |xi: f64| shape.radius_ratio(xi, 2.0 * fineness);
    for (i, mach) in [(1, 1.2), (6, 2.0)] {
        assert_eq!(MACH_NODES[i], mach);
        let direct = nose_wave_drag(&profile, fineness, mach, &table_options())
            .unwrap()
            .cd;
        let err = (interpolated[i] - direct) / direct;
        assert!(
            err.abs() < 0.02,
            "M {mach}: interpolated {:.5}, direct {direct:.5} ({:+.2} %, threshold 2 %)",
            interpolated[i],
            100.0 * err
        );
    }
}

#[test]
#[ignore = "slow: four Euler solves, two on the 96 x 48 default grid, about 3 s"]
fn table_grid_agrees_with_the_default_grid() {
    for (shape, mach) in [
        (NoseShape::Haack { c: 0.0 }, 1.2),
        (NoseShape::Power { n: 0.25 }, 2.0),
    ] {
        let profile = |xi: f64| shape.radius_ratio(xi, 6.0);
        let solve =
            |options: &EulerOptions| nose_wave_drag(&profile, 3.0, mach, options).unwrap().cd;
        let (table, default) = (solve(&table_options()), solve(&EulerOptions::default()));
        let err = (table - default) / default;
        assert!(
            err.abs() < 0.02,
            "{shape:?} M {mach}: 64 x 32 {table:.5}, 96 x 48 {default:.5} ({:+.2} %, threshold 2 %)",
            100.0 * err
        );
    }
}

#[test]
#[ignore = "slow: 42 table-grid Euler solves at the fineness ends, about 15 s of CPU"]
fn the_extreme_fineness_nodes_converge() {
    // the tabulated range (fineness 0.27 and 12) on the table grid, at the ends and the
    // middle of the Mach range, for shape parameters near the ends of their ranges too:
    // converged, finite and positive
    let shapes = [
        NoseShape::Power { n: 0.1 },
        NoseShape::Power { n: 0.25 },
        NoseShape::Power { n: 0.75 },
        NoseShape::Power { n: 0.95 },
        NoseShape::Ellipsoid,
        NoseShape::Haack { c: 0.0 },
        NoseShape::Haack { c: 2.0 / 3.0 },
    ];
    let cases: Vec<(NoseShape, f64, f64)> = shapes
        .iter()
        .flat_map(|&shape| {
            [K_MIN, K_MAX].into_iter().flat_map(move |k| {
                [MACH_NODES[0], 2.0, MACH_NODES[MACH_NODES.len() - 1]]
                    .map(|mach| (shape, fineness_node(k), mach))
            })
        })
        .collect();
    let failures: Vec<String> = cases
        .par_iter()
        .filter_map(|&(shape, fineness, mach)| {
            let profile = |xi: f64| shape.radius_ratio(xi, 2.0 * fineness);
            match nose_wave_drag(&profile, fineness, mach, &table_options()) {
                Ok(r) if r.converged && r.cd.is_finite() && r.cd > 0.0 => None,
                Ok(r) => Some(format!(
                    "{shape:?} fineness {fineness:.3} M {mach}: cd {}, converged {}",
                    r.cd, r.converged
                )),
                Err(e) => Some(format!("{shape:?} fineness {fineness:.3} M {mach}: {e}")),
            }
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
