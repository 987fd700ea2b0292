//! The ogive's descent through the atmosphere: past apogee it weathervanes (zero incidence,
//! drag only), and the structural index Q alpha_tot is an ascent quantity.

use dynamics::Earth;
use dynamics::flight::{EventKind, FlightModel, Recording, StopAt, fly};
use testkit::attitude::along_launch_direction;
use testkit::launch::malindi;
use testkit::models::ExponentialAtmosphere;
use testkit::vehicles::{paper_aero, paper_rocket};

#[test]
fn descent_below_the_ceiling_is_at_zero_incidence() {
    let earth = Earth::SPHERICAL;
    // A launch at 80 deg: the fixed inertial attitude is far from the velocity on the way down.
    let launch = malindi(80.0);
    let guidance = along_launch_direction(&earth, &launch);
    let vehicle = paper_rocket(250.0, Some(paper_aero()));
    let recording = Recording {
        stop_at: StopAt::Impact,
        sample_interval_s: Some(1.0),
    };
    let flight = fly(
        &earth,
        &ExponentialAtmosphere,
        &launch,
        &vehicle,
        &guidance,
        &FlightModel::paper(),
        &recording,
    )
    .unwrap();
    let apogee = flight
        .events
        .iter()
        .find(|e| e.kind == EventKind::Apogee)
        .unwrap()
        .sample;
    assert_eq!(
        flight
            .events
            .iter()
            .filter(|e| e.kind == EventKind::Apogee)
            .count(),
        1,
        "a drag-only descent has one apogee"
    );
    let mut descent_in_air = 0;
    for s in flight
        .samples
        .iter()
        .filter(|s| s.t_s > apogee.t_s && s.altitude_m < 100e3)
    {
        descent_in_air += 1;
        assert!(
            s.alpha_total_rad.abs() < 1e-9,
            "t = {} s, altitude {} m: alpha_tot = {} rad, expected 0 (threshold 1e-9)",
            s.t_s,
            s.altitude_m,
            s.alpha_total_rad
        );
    }
    assert!(
        descent_in_air > 10,
        "only {descent_in_air} descent samples below 100 km"
    );
    // The structural index is the ascent's: its time is before apogee.
    assert!(
        flight.summary.max_q_alpha_total_time_s < apogee.t_s,
        "max Q alpha_tot at {} s, after apogee at {} s",
        flight.summary.max_q_alpha_total_time_s,
        apogee.t_s
    );
    assert!(flight.summary.max_q_time_s < apogee.t_s);
}
