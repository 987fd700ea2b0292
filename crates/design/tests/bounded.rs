//! Every loop of the refinement ends, whatever the bounds and tolerances (a slenderness band a
//! few ulp wide used to spin forever in the walk along the target contour).

use design::{AeroSource, DesignProblem, DesignSpace, Evaluator, Outcome, Scenario};
use dynamics::flight::FlightModel;
use dynamics::{Earth, Epoch};

fn problem(space: DesignSpace) -> DesignProblem {
    // Table 4's launch at the epoch of the shipped missions (missions/malindi_*.toml)
    let launch =
        testkit::launch::malindi_at(Epoch::from_utc(2026, 3, 20, 9, 25, 0.0).unwrap(), 86.0);
    DesignProblem {
        scenario: Scenario::new(
            Earth::SPHERICAL,
            launch,
            &guidance::GuidanceSpec::NearRadial(None),
            FlightModel::paper(),
        )
        .unwrap(),
        coefficients: sizing::Coefficients::paper(248.312),
        space,
        aero: AeroSource::Predicted {
            axes: aero::TableAxes::paper_default(),
            nose_flow: std::sync::Arc::new(aero::EulerNoseDrag::new()),
        },
    }
}

#[test]
fn a_slenderness_band_of_one_ulp_ends_the_refinement() {
    let space = DesignSpace {
        payloads_kg: vec![50.0],
        microgravity_targets_s: vec![600.0],
        lengths_m: vec![7.0, 8.0],
        diameters_m: vec![0.35, 0.40],
        slenderness_min: 20.0,
        slenderness_max: 20.000_000_000_000_004,
        ..DesignSpace::default()
    };
    let problem = problem(space);
    let evaluator = Evaluator::new(&problem);
    let grid = design::sweep(&evaluator, &|_| {});
    let outcome = design::optimise(&evaluator, &grid, 50.0, 600.0).unwrap();
    match outcome {
        Outcome::Optimum(o) => {
            let s = o.length_m / o.diameter_m;
            assert!(
                (20.0..=20.000_000_000_001).contains(&s),
                "l/d = {s}, expected inside the band [20, 20 + 4e-15] up to round-off"
            );
            // Brent on the bound, the probe's walk (at most 24 steps) and one last flight.
            assert!(
                o.refinement_flights < 100,
                "{} refinement flights",
                o.refinement_flights
            );
        }
        Outcome::Unreachable(n) => panic!("expected an optimum: {}", n.reason),
    }
}

#[test]
fn a_target_out_of_reach_is_an_outcome_not_an_error() {
    let space = DesignSpace {
        payloads_kg: vec![50.0],
        microgravity_targets_s: vec![5000.0],
        lengths_m: vec![7.0, 8.0],
        diameters_m: vec![0.35, 0.40],
        ..DesignSpace::default()
    };
    let problem = problem(space);
    let evaluator = Evaluator::new(&problem);
    let grid = design::sweep(&evaluator, &|_| {});
    match design::optimise(&evaluator, &grid, 50.0, 5000.0).unwrap() {
        Outcome::Unreachable(n) => assert!(n.reason.contains("reaches 5000 s"), "{}", n.reason),
        Outcome::Optimum(o) => panic!("5000 s reached at l = {} m", o.length_m),
    }
}
