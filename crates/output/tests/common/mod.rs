//! A synthetic flight for the writers' tests (the real `fly()` is built elsewhere): a
//! near-vertical arc eastwards from Malindi over a flat local ENU frame, 60 s of constant net
//! acceleration then a ballistic coast to impact, sampled every 2 s, with the events located
//! between samples.
#![allow(dead_code)]

use dynamics::Epoch;
use dynamics::flight::{EventKind, Flight, FlightEvent, Phase, Sample, Summary};
use dynamics::frames::SphericalState;
use dynamics::ode::Stats;
use nalgebra::{UnitQuaternion, Vector3};
use output::geo::SiteFrame;
use output::{FlightRecord, LaunchSite};
use testkit::launch;

pub const RADIUS_M: f64 = 6_378_137.0;
pub const BURN_S: f64 = 60.0;
pub const A_UP_M_S2: f64 = 40.0;
pub const G_M_S2: f64 = 9.81;
pub const HORIZONTAL_RATIO: f64 = 0.08;

/// The Malindi launch site of the paper's Table 4 (`docs/READING.md` item 12).
pub fn site() -> LaunchSite {
    LaunchSite {
        latitude_rad: launch::LATITUDE_DEG.to_radians(),
        longitude_rad: launch::LONGITUDE_DEG.to_radians(),
        altitude_m: launch::ALTITUDE_M,
    }
}

/// The tests' launch epoch, 2026-03-20 09:00 UTC.
pub fn epoch() -> Epoch {
    launch::epoch()
}

/// Position and velocity in the site's ENU frame at time t.
pub fn enu_state(t: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (h, vz) = if t <= BURN_S {
        (0.5 * A_UP_M_S2 * t * t, A_UP_M_S2 * t)
    } else {
        let hb = 0.5 * A_UP_M_S2 * BURN_S * BURN_S;
        let vb = A_UP_M_S2 * BURN_S;
        let tau = t - BURN_S;
        (hb + vb * tau - 0.5 * G_M_S2 * tau * tau, vb - G_M_S2 * tau)
    };
    let vx = HORIZONTAL_RATIO * A_UP_M_S2 * t.min(BURN_S);
    let x = if t <= BURN_S {
        0.5 * HORIZONTAL_RATIO * A_UP_M_S2 * t * t
    } else {
        0.5 * HORIZONTAL_RATIO * A_UP_M_S2 * BURN_S * BURN_S + vx * (t - BURN_S)
    };
    // +8 m/s upwards at t = 0 (paper Table 4) so the direction of flight is defined at liftoff
    (
        Vector3::new(x, 0.0, h + 8.0 * t),
        Vector3::new(vx, 0.0, vz + 8.0),
    )
}

pub fn frame() -> SiteFrame {
    SiteFrame::new(&site(), RADIUS_M)
}

pub fn sample_at(t: f64) -> Sample {
    let f = frame();
    let (r_enu, v_enu) = enu_state(t);
    let dcm_ecef_from_enu = f.dcm_enu_from_ecef.inverse();
    let r_ecef = f.origin_ecef_m + dcm_ecef_from_enu * r_enu;
    let v_ecef = dcm_ecef_from_enu * v_enu;
    let sph = SphericalState::from_ecef(&r_ecef, &v_ecef);
    let altitude = r_ecef.norm() - RADIUS_M;
    let speed = v_ecef.norm();
    let rho = 1.225 * (-altitude.max(0.0) / 7200.0).exp();
    let q = 0.5 * rho * speed * speed;
    let alpha = 0.02 * (t / 7.0).sin();
    let beta = 0.01 * (t / 11.0).cos();
    let alpha_tot = (alpha.cos() * beta.cos()).acos();
    let powered = t <= BURN_S;
    // body x along the velocity
    let q_body_from_ecef = UnitQuaternion::rotation_between(&v_ecef, &Vector3::x())
        .unwrap_or_else(UnitQuaternion::identity);
    Sample {
        t_s: t,
        phase: if powered {
            Phase::Powered
        } else {
            Phase::Coast
        },
        r_ecef_m: r_ecef,
        v_rel_ecef_m_s: v_ecef,
        r_eci_m: r_ecef,
        v_eci_m_s: v_ecef,
        altitude_m: altitude,
        latitude_rad: sph.lat_rad,
        longitude_rad: sph.lon_rad,
        gamma_rad: sph.gamma_rad,
        speed_m_s: speed,
        heading_rad: sph.zeta_rad,
        mass_kg: if powered { 1500.0 - 15.0 * t } else { 200.0 },
        mach: speed / 300.0,
        reynolds: 1e6 * rho * speed,
        dynamic_pressure_pa: q,
        alpha_rad: alpha,
        beta_rad: beta,
        sigma_rad: 0.0,
        alpha_total_rad: alpha_tot,
        q_alpha_total_pa_deg: q * alpha_tot.to_degrees(),
        alpha_t_rad: if powered {
            0.05 * (1.0 - t / BURN_S)
        } else {
            0.0
        },
        beta_t_rad: 0.0,
        roll_rad: 0.0,
        pitch_rad: sph.gamma_rad,
        yaw_rad: std::f64::consts::FRAC_PI_2,
        q_body_from_ecef,
        cd: 0.3 + 0.1 * (-(speed / 300.0 - 1.0).powi(2)).exp(),
        cl: 0.1 * alpha,
        cq: 0.1 * beta,
        thrust_n: if powered { 60_000.0 } else { 0.0 },
        thrust_accel_m_s2: if powered { A_UP_M_S2 + G_M_S2 } else { 0.0 },
        aero_accel_m_s2: if altitude < 100_000.0 {
            q * 0.3 * 0.1 / 200.0
        } else {
            0.0
        },
        residual_accel_m_s2: if powered { A_UP_M_S2 + G_M_S2 } else { 0.0 },
        drag_diagnostic_m_s2: q * 0.3 * 0.1 / 200.0,
    }
}

/// Time of the coast-phase crossing of altitude h (up or down), s, on the flat model.
fn coast_crossing(h: f64, down: bool) -> f64 {
    let hb = 0.5 * A_UP_M_S2 * BURN_S * BURN_S + 8.0 * BURN_S;
    let vb = A_UP_M_S2 * BURN_S + 8.0;
    let disc = (vb * vb - 2.0 * G_M_S2 * (h - hb)).sqrt();
    BURN_S
        + if down {
            (vb + disc) / G_M_S2
        } else {
            (vb - disc) / G_M_S2
        }
}

/// The flight, sampled every `dt` s.
pub fn synthetic_flight(dt: f64) -> Flight {
    let vb = A_UP_M_S2 * BURN_S + 8.0;
    let apogee_t = BURN_S + vb / G_M_S2;
    // ENU "up" is not altitude far from the site, but close enough here for event times; the
    // events carry the exact state at those times, which is what the writers check.
    let mg_start = coast_crossing(100_000.0, false);
    let mg_end = coast_crossing(100_000.0, true);
    let impact = coast_crossing(0.0, true);
    let max_q_t = (0..6000)
        .map(|k| k as f64 * 0.01)
        .max_by(|a, b| {
            sample_at(*a)
                .dynamic_pressure_pa
                .partial_cmp(&sample_at(*b).dynamic_pressure_pa)
                .unwrap()
        })
        .unwrap();
    let mut events = vec![
        (EventKind::Liftoff, 0.0),
        (EventKind::MaxDynamicPressure, max_q_t),
        (EventKind::Burnout, BURN_S),
        (EventKind::MicrogravityStart, mg_start),
        (EventKind::Apogee, apogee_t),
        (EventKind::MicrogravityEnd, mg_end),
        (EventKind::Impact, impact),
    ];
    events.sort_by(|a, b| a.1.partial_cmp(&b.1).unwrap());
    let events: Vec<FlightEvent> = events
        .into_iter()
        .map(|(kind, t)| FlightEvent {
            kind,
            sample: sample_at(t),
        })
        .collect();
    let n = (impact / dt).floor() as usize;
    let samples: Vec<Sample> = (0..=n).map(|k| sample_at(k as f64 * dt)).collect();
    let apogee = sample_at(apogee_t);
    let max_q = sample_at(max_q_t);
    let burnout = sample_at(BURN_S);
    let summary = Summary {
        apogee_altitude_m: apogee.altitude_m,
        apogee_time_s: apogee_t,
        microgravity_s: mg_end - mg_start,
        burnout_time_s: BURN_S,
        burnout_altitude_m: burnout.altitude_m,
        burnout_speed_m_s: burnout.speed_m_s,
        burnout_gamma_rad: burnout.gamma_rad,
        max_q_pa: max_q.dynamic_pressure_pa,
        max_q_time_s: max_q_t,
        max_q_alpha_total_pa_deg: samples
            .iter()
            .map(|s| s.q_alpha_total_pa_deg)
            .fold(0.0, f64::max),
        max_microgravity_drag_m_s2: 0.0,
        clamped_lookups: 0,
        lookups: 0,
        ..Summary::default()
    };
    Flight {
        events,
        samples,
        summary,
        stats: Stats::default(),
        separations: Vec::new(),
    }
}

pub const MISSION_TEXT: &str = "schema_version = 1\n[payload]\nmass_kg = 50\n";
/// The name the record gives its mission file (the MCAP attachment's name).
pub const MISSION_FILE_NAME: &str = "m50-10min.toml";

pub fn sizing() -> Vec<(String, String)> {
    vec![
        ("length_m".into(), "7.29".into()),
        ("diameter_m".into(), "0.36".into()),
        ("liftoff_mass_kg".into(), "1234.5".into()),
    ]
}

/// A record of `flight` with a Sun direction.
pub fn record<'a>(flight: &'a Flight, sizing: &'a [(String, String)]) -> FlightRecord<'a> {
    let sun_ecef = frame().dcm_enu_from_ecef.inverse() * Vector3::new(0.3, 0.2, 0.93).normalize();
    FlightRecord {
        name: "synthetic m50 10min",
        flight,
        epoch: epoch(),
        site: site(),
        mission_text: MISSION_TEXT,
        mission_file_name: MISSION_FILE_NAME,
        sizing,
        outline: output::VehicleOutline {
            length_m: 7.29,
            diameter_m: 0.36,
            nose_length_m: 0.17 * 7.29,
        },
        earth: dynamics::Earth::SPHERICAL,
        guidance: "sun-pointing",
        microgravity_altitude_m: 100_000.0,
        sun_unit_ecef: Some(sun_ecef),
        spent_stages: &[],
    }
}

/// Every message of an MCAP file's `bytes`, per topic in log-time order as (log time, decoded
/// message), read back and checked whole by `testkit::mcap_check::check_mcap_bytes` (`name`
/// names the file in its messages).
pub fn messages_by_topic(
    name: &str,
    bytes: &[u8],
) -> std::collections::BTreeMap<String, Vec<(u64, serde_json::Value)>> {
    let mut by_topic: std::collections::BTreeMap<String, Vec<(u64, serde_json::Value)>> =
        Default::default();
    testkit::mcap_check::check_mcap_bytes(
        name,
        bytes,
        MISSION_TEXT,
        MISSION_FILE_NAME,
        &mut |topic, t, msg| {
            by_topic
                .entry(topic.to_string())
                .or_default()
                .push((t, msg.clone()));
        },
    );
    by_topic
}
