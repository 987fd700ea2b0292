//! Eq. (22) and the Cartesian ECEF form integrate the same trajectory where (22) is regular.

use dynamics::Earth;
use dynamics::flight::{EventKind, FlightModel, Formulation, Recording, fly};
use testkit::attitude::along_launch_direction;
use testkit::launch::malindi;
use testkit::models::ExponentialAtmosphere;
use testkit::vehicles::{paper_aero, paper_rocket};

/// Powered ascent and coast of the paper rocket (Isp 250 s, simple aerodynamics below 100 km,
/// exponential atmosphere) launched at gamma_R = 80 deg so that gamma_R stays away from 90 deg
/// and v_R from 0, flown with both formulations at rtol 1e-11.
///
/// Tolerances: both runs integrate the same ODE in different coordinates, each with a global
/// error of roughly 1e2 rtol relative (Dormand-Prince over a few hundred steps), so at rtol
/// 1e-11 they must agree to ~1e-9 relative: 1 cm in the burnout altitude (~60 km), 1e-5 m/s
/// in the burnout speed, 1e-9 rad in gamma_R, 1 cm in apogee altitude (~470 km), 1e-5 s in
/// the event times, 1e-6 relative in the located maxima (Brent to 1e-6 s on a flat peak).
/// Measured (this machine): 1.2e-6 m, 1e-8 m/s, 2.6e-11 rad, 3.4e-5 m, 1.1e-8 s, 2.8e-8 s.
#[test]
fn spherical_and_cartesian_trajectories_agree_where_eq_22_is_regular() {
    let earth = Earth::SPHERICAL;
    let launch = malindi(80.0);
    let vehicle = paper_rocket(250.0, Some(paper_aero()));
    let guidance = along_launch_direction(&earth, &launch);
    let mut options = FlightModel::paper();
    options.rtol = 1e-11;
    options.atol_position_m = 1e-5;
    options.atol_velocity_m_s = 1e-8;
    options.atol_mass_kg = 1e-8;
    let run = |formulation| {
        let mut o = options.clone();
        o.formulation = formulation;
        fly(
            &earth,
            &ExponentialAtmosphere,
            &launch,
            &vehicle,
            &guidance,
            &o,
            &Recording::default(),
        )
        .unwrap()
    };
    let cart = run(Formulation::Cartesian);
    let sph = run(Formulation::Spherical);
    let (c, s) = (&cart.summary, &sph.summary);
    let checks = [
        (
            "burnout altitude (m)",
            c.burnout_altitude_m,
            s.burnout_altitude_m,
            1e-2,
        ),
        (
            "burnout speed (m/s)",
            c.burnout_speed_m_s,
            s.burnout_speed_m_s,
            1e-5,
        ),
        (
            "burnout gamma (rad)",
            c.burnout_gamma_rad,
            s.burnout_gamma_rad,
            1e-9,
        ),
        (
            "apogee altitude (m)",
            c.apogee_altitude_m,
            s.apogee_altitude_m,
            1e-2,
        ),
        ("apogee time (s)", c.apogee_time_s, s.apogee_time_s, 1e-5),
        (
            "time above 100 km (s)",
            c.microgravity_s,
            s.microgravity_s,
            1e-5,
        ),
        ("max Q (Pa)", c.max_q_pa, s.max_q_pa, 1e-6 * c.max_q_pa),
        (
            "max Q alpha_tot (Pa deg)",
            c.max_q_alpha_total_pa_deg,
            s.max_q_alpha_total_pa_deg,
            1e-6 * c.max_q_alpha_total_pa_deg,
        ),
    ];
    for (what, a, b, tol) in checks {
        assert!(
            (a - b).abs() <= tol,
            "{what}: Cartesian {a}, eq. (22) {b}, difference {:e} > {tol:e}",
            (a - b).abs()
        );
    }
    // The flight really is a powered, aerodynamic, above-100-km case.
    assert!(
        c.burnout_altitude_m > 10_000.0 && c.apogee_altitude_m > 200_000.0,
        "{c:?}"
    );
    assert!(c.max_q_pa > 1e4, "max Q {} Pa", c.max_q_pa);
    let kinds: Vec<_> = cart.events.iter().map(|e| e.kind).collect();
    let kinds_s: Vec<_> = sph.events.iter().map(|e| e.kind).collect();
    assert_eq!(kinds, kinds_s);
    assert_eq!(
        kinds,
        [
            EventKind::Liftoff,
            EventKind::MaxDynamicPressure,
            EventKind::Burnout,
            EventKind::MicrogravityStart,
            EventKind::Apogee,
            EventKind::MicrogravityEnd
        ]
    );
}
