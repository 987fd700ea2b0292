//! `regress_*`: pins srocket's own answers for the paper's (50 kg, 10 min) rocket, so that a
//! change in the physics shows up here first. These are not published values: when a change is
//! intended, re-pin them in the same commit and say why.

use std::path::Path;

use dynamics::flight::{EventKind, Recording, StopAt};
use srocket::mission::Mission;
use srocket::search::SearchContext;

fn close(what: &str, actual: f64, expected: f64, tol: f64) {
    assert!(
        (actual - expected).abs() <= tol,
        "{what}: expected {expected}, got {actual}, tolerance {tol}"
    );
}

#[test]
fn regress_near_radial_7_29_by_0_3645_with_50_kg() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("missions/malindi_radial.toml");
    let ctx = SearchContext::new(Mission::load(&path).unwrap()).unwrap();
    let prepared = ctx
        .prepare_cli(Some(7.29), Some(0.3645), Some(50.0))
        .unwrap();
    let flight = ctx
        .fly(
            &prepared,
            &Recording {
                stop_at: StopAt::Impact,
                sample_interval_s: None,
            },
        )
        .unwrap();
    let s = &flight.summary;
    // Pinned on 2026-12-13 (Isp 248.312 s, predicted aerodynamics with the Korn-Lock fin drag rise and the linear supersonic body lift, US76, rtol 1e-9).
    close("microgravity time (s)", s.microgravity_s, 600.00, 0.05);
    close("apogee (km)", s.apogee_altitude_m / 1e3, 486.43, 0.05);
    close(
        "burnout altitude (km)",
        s.burnout_altitude_m / 1e3,
        60.07,
        0.02,
    );
    close("burnout speed (m/s)", s.burnout_speed_m_s, 2768.6, 0.5);
    close("max Q (kPa)", s.max_q_pa / 1e3, 92.75, 0.05);
    let kinds: Vec<EventKind> = flight.events.iter().map(|e| e.kind).collect();
    assert_eq!(
        kinds,
        [
            EventKind::Liftoff,
            EventKind::MaxDynamicPressure,
            EventKind::Burnout,
            EventKind::MicrogravityStart,
            EventKind::Apogee,
            EventKind::MicrogravityEnd,
            EventKind::Impact
        ]
    );
}
