//! One aerodynamic table look-up (interior and clamped) on the paper's axes, and building the
//! table of the paper's l = 7.29 m, d = 0.36 m configuration with the semi-empirical predictor,
//! and one Euler solve of a blunt-tipped nose.
use std::hint::black_box;

use aero::predict::FlightCondition;
use aero::{AeroTable, Configuration, SurfaceLawNoseDrag, TableAxes, WindCoefficients};
use criterion::{Criterion, criterion_group, criterion_main};

/// A smooth synthetic field with a transonic drag peak (the same shape the table tests use).
fn synthetic(c: FlightCondition) -> WindCoefficients {
    let peak = 0.5 * (-((c.mach - 1.1) / 0.15).powi(2)).exp();
    let at2 = c.alpha_rad.powi(2) + c.beta_rad.powi(2);
    WindCoefficients {
        cd: 0.3 + peak + 0.02 * (9.0 - c.reynolds.log10()) / 5.0 + 3.0 * at2,
        cl: (10.0 + c.mach) * c.alpha_rad,
        cq: -(10.0 + c.mach) * c.beta_rad,
    }
}

/// The paper's sized configuration (READING.md items 2-3): l = 7.29 m, d = 0.36 m (Table 5),
/// from the sizing crate (the payload does not change the geometry).
fn paper_config() -> Configuration {
    let design = sizing::Design {
        length_m: 7.29,
        diameter_m: 0.36,
        payload_kg: 50.0,
    };
    sizing::size(&design, &sizing::Coefficients::paper(248.312))
        .unwrap()
        .vehicle
}

fn table() -> AeroTable {
    AeroTable::from_fn(TableAxes::paper_default(), 0.1, 7.29, |c| Ok(synthetic(c))).unwrap()
}

fn lookup(c: &mut Criterion) {
    let t = table();
    c.bench_function("aero_table/lookup_interior", |b| {
        b.iter(|| {
            t.lookup(
                black_box(1.37),
                black_box(3.3e7),
                black_box(0.021),
                black_box(-0.004),
            )
        })
    });
    c.bench_function("aero_table/lookup_clamped", |b| {
        b.iter(|| {
            t.lookup(
                black_box(0.05),
                black_box(2e3),
                black_box(0.2),
                black_box(0.0),
            )
        })
    });
    c.bench_function("aero_table/predict_paper_config", |b| {
        let config = paper_config();
        let axes = TableAxes::paper_default();
        b.iter(|| AeroTable::predict(black_box(&config), &axes, &SurfaceLawNoseDrag).unwrap())
    });
    let predicted = AeroTable::predict(
        &paper_config(),
        &TableAxes::paper_default(),
        &SurfaceLawNoseDrag,
    )
    .unwrap();
    c.bench_function("aero_table/lookup_interior_predicted", |b| {
        b.iter(|| {
            predicted.lookup(
                black_box(1.37),
                black_box(3.3e7),
                black_box(0.021),
                black_box(-0.004),
            )
        })
    });
    c.bench_function("aero_table/from_values_paper_axes", |b| {
        let axes = TableAxes::paper_default();
        let n = axes.len();
        let cd: Vec<f64> = (0..n).map(|i| 0.3 + 1e-4 * i as f64).collect();
        let cl = vec![0.1; n];
        let cq = vec![0.0; n];
        b.iter(|| AeroTable::from_values(axes.clone(), 0.1, 7.29, &cd, &cl, &cq).unwrap())
    });
}

/// One Euler solve of a blunt-tipped nose's wave drag (von Karman, fineness 3, production
/// grid), what a new blunt-tipped nose costs per fineness node and Mach node.
fn euler_nose(c: &mut Criterion) {
    use aero::geometry::NoseShape;
    use euler::{EulerOptions, nose_wave_drag};
    let shape = NoseShape::Haack { c: 0.0 };
    let profile = |xi: f64| shape.radius_ratio(xi, 6.0);
    let mut group = c.benchmark_group("aero_euler");
    group.sample_size(10);
    for mach in [1.1, 2.0] {
        group.bench_function(format!("von_karman_fineness_3_mach_{mach}"), |b| {
            b.iter(|| nose_wave_drag(&profile, 3.0, black_box(mach), &EulerOptions::default()))
        });
    }
    group.finish();
}

criterion_group!(benches, lookup, euler_nose);
criterion_main!(benches);
