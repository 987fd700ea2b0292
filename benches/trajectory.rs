//! Benchmarks of the trajectory engine (crate `dynamics`) on the cases its tests use: one
//! right-hand-side evaluation (Cartesian and eq. 22, with and without aerodynamics), and one
//! full Malindi flight (Table 4, `testkit::launch::malindi`) of the paper's (m_U = 50 kg, 10 min)
//! rocket, l = 7.29 m, d = 0.36 m (Table 5, `testkit::vehicles::paper_rocket`, Isp = 400 s),
//! thrust fixed in inertial space along the launch direction, US76, ascent and coast to the
//! 100 km down-crossing, at the paper's tolerances (FlightModel::paper(): rtol 1e-9).
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dynamics::Earth;
use dynamics::atmosphere::Us76;
use dynamics::flight::{FlightModel, FlightRhs, Formulation, Phase, Recording, Vehicle, fly};
use dynamics::ode::OdeSystem;
use testkit::{attitude, launch, vehicles};

/// The paper rocket at Isp = 400 s, in vacuum or with the whole vehicle's simple aerodynamics
/// (C_D0 = 0.3, reference length l) before and after burnout alike.
fn paper_rocket(aero: bool) -> Vehicle {
    let (whole, _ogive) = vehicles::paper_aero();
    vehicles::paper_rocket(400.0, aero.then_some((whole, whole)))
}

fn bench_trajectory(c: &mut Criterion) {
    let earth = Earth::SPHERICAL;
    let atmosphere = Us76::new();
    let launch = launch::malindi(86.0);
    let law = attitude::along_launch_direction(&earth, &launch);
    let vacuum = paper_rocket(false);
    let with_aero = paper_rocket(true);

    for (name, formulation) in [
        ("cartesian", Formulation::Cartesian),
        ("spherical_eq22", Formulation::Spherical),
    ] {
        let options = FlightModel {
            formulation,
            ..FlightModel::paper()
        };
        let mut rhs = FlightRhs::new(
            &earth,
            &atmosphere,
            &launch,
            &with_aero,
            &law,
            &options,
            Phase::Powered,
        )
        .unwrap();
        let y0 = rhs.initial_state();
        c.bench_function(&format!("trajectory/rhs_{name}_powered_aero"), |b| {
            b.iter(|| rhs.rhs(black_box(10.0), black_box(&y0)))
        });
        let mut rhs = rhs.with_aero(false);
        c.bench_function(&format!("trajectory/rhs_{name}_powered_vacuum"), |b| {
            b.iter(|| rhs.rhs(black_box(10.0), black_box(&y0)))
        });
    }

    let paper = FlightModel::paper();
    let events_only = Recording::default();
    let f = fly(
        &earth,
        &atmosphere,
        &launch,
        &vacuum,
        &law,
        &paper,
        &events_only,
    )
    .unwrap();
    eprintln!(
        "malindi vacuum: apogee {:.1} km, microgravity {:.1} s, {} steps, {} RHS evaluations",
        f.summary.apogee_altitude_m / 1e3,
        f.summary.microgravity_s,
        f.stats.accepted_steps,
        f.stats.rhs_evaluations
    );
    c.bench_function("trajectory/malindi_vacuum_to_100km_down", |b| {
        b.iter(|| {
            fly(
                &earth,
                &atmosphere,
                &launch,
                black_box(&vacuum),
                &law,
                &paper,
                &events_only,
            )
            .unwrap()
        })
    });
    let spherical = FlightModel {
        formulation: Formulation::Spherical,
        ..FlightModel::paper()
    };
    c.bench_function("trajectory/malindi_vacuum_to_100km_down_eq22", |b| {
        b.iter(|| {
            fly(
                &earth,
                &atmosphere,
                &launch,
                black_box(&vacuum),
                &law,
                &spherical,
                &events_only,
            )
            .unwrap()
        })
    });
    let f = fly(
        &earth,
        &atmosphere,
        &launch,
        &with_aero,
        &law,
        &paper,
        &events_only,
    )
    .unwrap();
    eprintln!(
        "malindi simple aero: apogee {:.1} km, microgravity {:.1} s, max Q {:.0} Pa, {} steps",
        f.summary.apogee_altitude_m / 1e3,
        f.summary.microgravity_s,
        f.summary.max_q_pa,
        f.stats.accepted_steps
    );
    c.bench_function("trajectory/malindi_simple_aero_to_100km_down", |b| {
        b.iter(|| {
            fly(
                &earth,
                &atmosphere,
                &launch,
                black_box(&with_aero),
                &law,
                &paper,
                &events_only,
            )
            .unwrap()
        })
    });
    let sampled = Recording {
        sample_interval_s: Some(1.0),
        ..Recording::default()
    };
    c.bench_function("trajectory/malindi_simple_aero_samples_1s", |b| {
        b.iter(|| {
            fly(
                &earth,
                &atmosphere,
                &launch,
                black_box(&with_aero),
                &law,
                &paper,
                &sampled,
            )
            .unwrap()
        })
    });
}

criterion_group!(benches, bench_trajectory);
criterion_main!(benches);
