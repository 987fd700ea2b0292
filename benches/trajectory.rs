//! Benchmarks of the trajectory engine (crate `dynamics`) on the cases its tests use: one
//! right-hand-side evaluation (Cartesian and eq. 22, with and without aerodynamics), and one
//! full Malindi flight of the paper's (m_U = 50 kg, 10 min) rocket, l = 7.29 m, d = 0.36 m
//! (Table 5), ascent and coast to the 100 km down-crossing, at the paper's tolerances
//! (FlightModel::paper(): rtol 1e-9).
//!
//! Sizing as READING.md items 4-5 read eq. (6)-(12): V_body = pi d^2/4 (0.83 l),
//! m0 = C_m0 V_body + m_U + m_aux (C_m0 = 1092.3 kg/m^3, m_U = m_aux = 50 kg),
//! m_p = 0.89 C_m0 V_body, T = 3 g0 m0, Isp = 400 s, t_B = m_p Isp g0 / T; the ogive
//! (m_U + m_aux = 100 kg) coasts.
use std::hint::black_box;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use dynamics::atmosphere::Us76;
use dynamics::earth::STANDARD_GRAVITY_M_S2;
use dynamics::flight::{
    FlightModel, FlightRhs, Formulation, Launch, Motor, Phase, Recording, Vehicle, fly,
};
use dynamics::frames::{Dcm, SphericalState, dcm_ecef_from_eci};
use dynamics::ode::OdeSystem;
use dynamics::{AeroModel, Earth, Epoch, FixedInertialAttitude};
use nalgebra::{Matrix3, Rotation3, Vector3};

/// C_D = 0.3 + 2 alpha_tot^2, C_L = 3 alpha, C_Q = -3 beta on the body diameter (the
/// dynamics tests' simple model).
struct SimpleAero;

impl AeroModel for SimpleAero {
    fn reference_area_m2(&self) -> f64 {
        std::f64::consts::PI * 0.36 * 0.36 / 4.0
    }
    fn reference_length_m(&self) -> f64 {
        7.29
    }
    fn coefficients(&self, _: f64, _: f64, a: f64, b: f64) -> aero::Lookup {
        aero::Lookup {
            coefficients: aero::WindCoefficients {
                cd: 0.3 + 2.0 * (a * a + b * b),
                cl: 3.0 * a,
                cq: -3.0 * b,
            },
            clamped: false,
        }
    }
}

fn paper_rocket(aero: bool) -> Vehicle {
    let (l, d) = (7.29, 0.36);
    let c_m0 = 1092.3;
    let v_body = std::f64::consts::PI * d * d / 4.0 * (0.83 * l);
    let m0 = c_m0 * v_body + 100.0;
    let mp = 0.89 * c_m0 * v_body;
    let thrust = 3.0 * STANDARD_GRAVITY_M_S2 * m0;
    let isp = 400.0;
    let model: Arc<dyn AeroModel> = if aero {
        Arc::new(SimpleAero)
    } else {
        Arc::new(dynamics::Vacuum)
    };
    Vehicle {
        liftoff_mass_kg: m0,
        motor: Motor::Constant {
            thrust_n: thrust,
            burn_time_s: mp * isp * STANDARD_GRAVITY_M_S2 / thrust,
            propellant_kg: mp,
        },
        coast_mass_kg: 100.0,
        aero_powered: model.clone(),
        aero_coast: model,
    }
}

/// Table 4: Malindi, gamma_R = 86 deg, east, v_R = 8 m/s, 1 m up.
fn malindi() -> Launch {
    Launch {
        epoch: Epoch::from_utc(2026, 3, 20, 9, 0, 0.0).unwrap(),
        latitude_rad: (-2.938f64).to_radians(),
        longitude_rad: 40.213f64.to_radians(),
        altitude_m: 1.0,
        elevation_rad: 86f64.to_radians(),
        heading_rad: 0.0,
        speed_m_s: 8.0,
    }
}

/// Thrust fixed in inertial space along the launch direction.
fn guidance(earth: &Earth, launch: &Launch) -> FixedInertialAttitude {
    let s = SphericalState {
        r_m: earth.radius_m + launch.altitude_m,
        lon_rad: launch.longitude_rad,
        lat_rad: launch.latitude_rad,
        gamma_rad: launch.elevation_rad,
        v_m_s: 1.0,
        zeta_rad: launch.heading_rad,
    };
    let x = (dcm_ecef_from_eci(launch.epoch.gmst_rad()).inverse() * s.to_ecef().1).normalize();
    let y = Vector3::z().cross(&x).normalize();
    let z = x.cross(&y);
    let dcm: Dcm = Rotation3::from_matrix_unchecked(Matrix3::from_rows(&[
        x.transpose(),
        y.transpose(),
        z.transpose(),
    ]));
    FixedInertialAttitude {
        dcm_ba_from_eci: dcm,
    }
}

fn bench_trajectory(c: &mut Criterion) {
    let earth = Earth::SPHERICAL;
    let atmosphere = Us76::new();
    let launch = malindi();
    let law = guidance(&earth, &launch);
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
