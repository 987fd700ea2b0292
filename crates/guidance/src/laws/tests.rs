//! Unit tests of the guidance laws at synthetic states.

use std::f64::consts::{FRAC_PI_2, PI};

use dynamics::Epoch;
use dynamics::angles::attitude_angles;
use dynamics::frames::{
    LazySpherical, SphericalState, dcm_ecef_from_eci, elevation_azimuth_from_up_east_north,
};

use super::*;

const OMEGA_E_RAD_S: f64 = 7.292_115_9e-5; // READING.md item 10
const R_E_M: f64 = 6_378_137.0;

fn malindi(epoch: Epoch) -> Launch {
    Launch {
        epoch,
        latitude_rad: (-2.938f64).to_radians(),
        longitude_rad: 40.213f64.to_radians(),
        altitude_m: 1.0,
        elevation_rad: 86f64.to_radians(),
        heading_rad: 0.0,
        speed_m_s: 8.0,
        time_s: 0.0,
        rail_length_m: 0.0,
        tip_off: dynamics::flight::TipOff::NONE,
    }
}

fn launch() -> Launch {
    malindi(Epoch::from_utc(2026, 3, 20, 9, 0, 0.0).unwrap())
}

/// A guidance input for a relative state given in the spherical variables.
fn input(
    launch: &Launch,
    t_s: f64,
    phase: Phase,
    burn_time_s: f64,
    s: SphericalState,
) -> GuidanceInput {
    let dcm = dcm_ecef_from_eci(launch.epoch.gmst_rad() + OMEGA_E_RAD_S * t_s);
    let (r_ecef, v_rel) = s.to_ecef();
    let omega = Vector3::new(0.0, 0.0, OMEGA_E_RAD_S);
    GuidanceInput {
        t_s,
        phase,
        burn_time_s,
        r_eci_m: dcm.inverse() * r_ecef,
        v_eci_m_s: dcm.inverse() * (v_rel + omega.cross(&r_ecef)),
        r_ecef_m: r_ecef,
        v_rel_ecef_m_s: v_rel,
        v_air_ecef_m_s: v_rel,
        spherical: LazySpherical::of_ecef(r_ecef, v_rel),
        dcm_ecef_from_eci: dcm,
    }
}

fn liftoff_state(l: &Launch) -> SphericalState {
    SphericalState {
        r_m: R_E_M + l.altitude_m,
        lon_rad: l.longitude_rad,
        lat_rad: l.latitude_rad,
        gamma_rad: l.elevation_rad,
        v_m_s: l.speed_m_s,
        zeta_rad: l.heading_rad,
    }
}

/// A spread of synthetic flight states (rad, m, m/s).
fn states() -> Vec<SphericalState> {
    let mut out = Vec::new();
    for (i, gamma_deg) in [-60.0, -5.0, 10.0, 45.0, 80.0, 86.0, 89.5]
        .iter()
        .enumerate()
    {
        for (j, zeta_deg) in [-170.0, -90.0, -20.0, 0.0, 35.0, 120.0].iter().enumerate() {
            out.push(SphericalState {
                r_m: R_E_M + 1.0e3 + 4.0e4 * i as f64,
                lon_rad: (40.213f64 + 0.3 * j as f64).to_radians(),
                lat_rad: (-2.938f64 + 0.2 * i as f64 - 0.4).to_radians(),
                gamma_rad: f64::to_radians(*gamma_deg),
                v_m_s: 50.0 + 300.0 * j as f64,
                zeta_rad: f64::to_radians(*zeta_deg),
            });
        }
    }
    out
}

fn body_x_eci(dcm_ba_from_eci: &Dcm) -> Vector3<f64> {
    dcm_ba_from_eci.inverse() * Vector3::x()
}

fn angle_between(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.cross(b).norm().atan2(a.dot(b))
}

#[test]
fn launch_azimuth_converts_heading() {
    assert!((launch_azimuth_rad(0.0) - FRAC_PI_2).abs() < 1e-15); // east
    assert!(launch_azimuth_rad(FRAC_PI_2).abs() < 1e-15); // north
    assert!((launch_azimuth_rad(PI) + FRAC_PI_2).abs() < 1e-15); // west
}

#[test]
fn constant_attitude_default_is_fixed_and_along_launch_velocity() {
    let l = launch();
    let g = ConstantAttitude::from_launch(&l).unwrap();
    assert_eq!(g.angles_rad(), (0.0, l.elevation_rad, FRAC_PI_2));
    let first = g.attitude(&input(&l, 0.0, Phase::Powered, 60.0, liftoff_state(&l)));
    // At liftoff the thrust axis is along the relative velocity: alpha_T = beta_T = 0.
    let inp0 = input(&l, 0.0, Phase::Powered, 60.0, liftoff_state(&l));
    let (at, bt) = thrust_angles_of_attitude(&first, &inp0);
    assert!(
        at.abs() < 1e-9 && bt.abs() < 1e-9,
        "alpha_T {at}, beta_T {bt} at liftoff, expected 0 (tol 1e-9)"
    );
    for (k, s) in states().into_iter().enumerate() {
        let t = 7.0 * k as f64;
        let phase = if t < 60.0 {
            Phase::Powered
        } else {
            Phase::Coast
        };
        let a = g.attitude(&input(&l, t, phase, 60.0, s));
        let d = (a.matrix() - first.matrix()).abs().max();
        assert_eq!(d, 0.0, "attitude changed at t = {t}");
        let (phi, theta, psi) =
            attitude_angles(&(a * g.launch_frame().dcm_li_from_eci().inverse()));
        let err = phi
            .abs()
            .max((theta - l.elevation_rad).abs())
            .max((psi - FRAC_PI_2).abs());
        assert!(
            err < 1e-12,
            "angles ({phi}, {theta}, {psi}) vs (0, 86 deg, 90 deg), err {err}"
        );
    }
}

#[test]
fn constant_attitude_explicit_angles_and_bad_pitch() {
    let l = launch();
    let g = ConstantAttitude::with_angles(&l, 0.3, 1.2, -2.5).unwrap();
    let a = g.attitude(&input(&l, 0.0, Phase::Powered, 60.0, liftoff_state(&l)));
    let (phi, theta, psi) = attitude_angles(&(a * g.launch_frame().dcm_li_from_eci().inverse()));
    assert!((phi - 0.3).abs() < 1e-12 && (theta - 1.2).abs() < 1e-12 && (psi + 2.5).abs() < 1e-12);
    let e = ConstantAttitude::with_angles(&l, 0.0, 2.0, 0.0).unwrap_err();
    assert!(
        matches!(e, GuidanceError::InvalidParameter { value, .. } if value == 2.0),
        "{e}"
    );
}

#[test]
fn near_radial_obeys_eq_24_at_many_states() {
    let l = launch();
    let g = NearRadial::from_launch(&l).unwrap();
    let t_b = 55.0;
    let frame = l.frame();
    for s in states() {
        for (t, phase) in [
            (0.0, Phase::Powered),
            (11.0, Phase::Powered),
            (27.5, Phase::Powered),
            (54.9, Phase::Powered),
            (55.0, Phase::Coast),
            (300.0, Phase::Coast),
        ] {
            let inp = input(&l, t, phase, t_b, s);
            let a = g.attitude(&inp);
            let fraction = if phase == Phase::Coast { 1.0 } else { t / t_b };
            let elevation = l.elevation_rad + fraction * (FRAC_PI_2 - l.elevation_rad);
            // eq. (24): alpha_T = gamma_R0 + (t/t_B)(pi/2 - gamma_R0) - gamma_R, beta_T = 0.
            let (at, bt) = thrust_angles_of_attitude(&a, &inp);
            let expected = wrap_pi(elevation - s.gamma_rad);
            assert!(
                wrap_pi(at - expected).abs() < 1e-9 && bt.abs() < 1e-9,
                "t {t}: (alpha_T, beta_T) expected ({expected}, 0), got ({at}, {bt}), tol 1e-9"
            );
            // The body x axis at that elevation above the local horizontal.
            let x_ecef = inp.dcm_ecef_from_eci * body_x_eci(&a);
            let up = inp.r_ecef_m / inp.r_ecef_m.norm();
            let el = FRAC_PI_2 - angle_between(&up, &x_ecef);
            assert!(
                (el - elevation).abs() < 1e-9,
                "t {t}: elevation expected {elevation}, got {el}"
            );
            // Roll 0: phi = 0 in the LI Euler angles.
            let (phi, _, _) = attitude_angles(&(a * frame.dcm_li_from_eci().inverse()));
            assert!(phi.abs() < 1e-9, "roll expected 0, got {phi}");
            let (c, _) = g.commanded_thrust_angles_rad(&inp);
            assert!(wrap_pi(c - expected).abs() < 1e-12);
        }
    }
}

#[test]
fn near_radial_coast_keeps_body_axis_radial() {
    let l = launch();
    let g = NearRadial::from_launch(&l).unwrap();
    for s in states() {
        let inp = input(&l, 400.0, Phase::Coast, 55.0, s);
        let x_ecef = inp.dcm_ecef_from_eci * body_x_eci(&g.attitude(&inp));
        let up = inp.r_ecef_m / inp.r_ecef_m.norm();
        let ang = angle_between(&x_ecef, &up);
        assert!(
            ang < 1e-7,
            "coast: body x off the local vertical by {ang} rad (tol 1e-7)"
        );
    }
}

#[test]
fn near_radial_vertical_velocity_uses_launch_heading() {
    let l = launch();
    let g = NearRadial::from_launch(&l).unwrap();
    let mut s = liftoff_state(&l);
    s.gamma_rad = FRAC_PI_2;
    let inp = input(&l, 0.0, Phase::Powered, 55.0, s);
    let x_ecef = g.thrust_direction_ecef(&inp);
    let lh = dynamics::frames::dcm_lh_from_ecef(
        inp.spherical.get().lat_rad,
        inp.spherical.get().lon_rad,
    ) * x_ecef;
    let (el, az) = elevation_azimuth_from_up_east_north(&lh);
    assert!((el - l.elevation_rad).abs() < 1e-9, "elevation {el}");
    assert!((az - FRAC_PI_2).abs() < 1e-9, "azimuth {az}, expected east");
}

/// Sun unit vector in ECI from an elevation and azimuth at the site.
fn sun_from_site(l: &Launch, elevation_rad: f64, azimuth_rad: f64) -> Vector3<f64> {
    let frame = l.frame();
    frame.dcm_ali_from_eci().inverse()
        * up_east_north_from_elevation_azimuth(elevation_rad, azimuth_rad)
}

#[test]
fn sun_pointing_obeys_the_cone_law_on_a_grid() {
    let l = launch();
    let frame = l.frame();
    let zenith_eci = frame.dcm_ali_from_eci().inverse() * Vector3::x();
    let eta = 10f64.to_radians();
    for el_deg in [-30.0, 0.0, 20.0, 60.0, 79.9, 80.0, 80.1, 85.0, 89.0] {
        for az_deg in [-150.0, -90.0, -10.0, 0.0, 45.0, 135.0, 180.0] {
            for iota_deg in [-170.0, -90.0, 0.0, 30.0, 90.0, 180.0] {
                let (el, az) = (f64::to_radians(el_deg), f64::to_radians(az_deg));
                let sun = sun_from_site(&l, el, az);
                let opts = SunPointingOptions {
                    cone_half_angle_rad: eta,
                    sun_body_angle_rad: f64::to_radians(iota_deg),
                };
                let g = SunPointing::with_sun_direction(&l, &sun, opts).unwrap();
                let a = g.attitude(&input(&l, 0.0, Phase::Powered, 60.0, liftoff_state(&l)));
                let x = body_x_eci(&a);
                let from_zenith = angle_between(&x, &zenith_eci);
                assert!(
                    from_zenith <= eta + 1e-9,
                    "x_B {from_zenith} rad from zenith > eta"
                );
                let rep = g.report();
                if el >= FRAC_PI_2 - eta {
                    let off = angle_between(&x, &sun);
                    assert!(
                        rep.sun_inside_cone && off < 1e-9,
                        "sun inside the cone: x_B off the sun by {off}"
                    );
                } else {
                    assert!(!rep.sun_inside_cone);
                    let x_ali = frame.dcm_ali_from_eci() * x;
                    let (xe, xa) = elevation_azimuth_from_up_east_north(&x_ali);
                    assert!(
                        (xe - (FRAC_PI_2 - eta)).abs() < 1e-9,
                        "x_B elevation {xe}, expected 80 deg"
                    );
                    assert!(
                        wrap_pi(xa - az).abs() < 1e-9,
                        "x_B azimuth {xa}, expected {az}"
                    );
                    // The sun lies at the requested iota_s in body axes.
                    let sb = a * sun;
                    let iota = sb.z.atan2(sb.y);
                    let want = f64::to_radians(iota_deg);
                    assert!(
                        wrap_pi(iota - want).abs() < 1e-9,
                        "iota expected {want}, got {iota}"
                    );
                    assert_eq!(rep.sun_body_angle_rad, Some(wrap_pi(want)));
                    let off = angle_between(&x, &sun);
                    assert!(
                        (off - (FRAC_PI_2 - eta - el)).abs() < 1e-9,
                        "off-axis {off}"
                    );
                    assert!((rep.sun_off_axis_rad - off).abs() < 1e-9);
                }
                // The attitude is fixed in LI for the whole flight.
                for s in states().into_iter().take(5) {
                    let b = g.attitude(&input(&l, 123.0, Phase::Coast, 60.0, s));
                    assert_eq!(b, a);
                }
                assert_eq!(g.sun_direction_eci(), Some(sun / sun.norm()));
            }
        }
    }
}

#[test]
fn sun_pointing_default_iota_is_roll_zero() {
    let l = launch();
    let g = SunPointing::with_sun_direction(
        &l,
        &sun_from_site(&l, 0.5, 1.0),
        SunPointingOptions::default(),
    )
    .unwrap();
    assert!(
        g.report().roll_rad.abs() < 1e-12,
        "roll {}",
        g.report().roll_rad
    );
}

#[test]
fn sun_pointing_sun_on_axis_is_degenerate_roll_zero() {
    let l = launch();
    let g = SunPointing::with_sun_direction(
        &l,
        &sun_from_site(&l, 1.5, 0.3),
        SunPointingOptions::default(),
    )
    .unwrap();
    let r = g.report();
    assert!(
        r.sun_inside_cone && r.sun_body_angle_rad.is_none() && r.roll_rad == 0.0,
        "{r:?}"
    );
    assert!(r.sun_off_axis_rad < 1e-12 && (r.sun_body[0] - 1.0).abs() < 1e-12);
}

#[test]
fn sun_pointing_rejects_bad_parameters() {
    let l = launch();
    for eta in [0.0, -0.1, 2.0, f64::NAN] {
        let o = SunPointingOptions {
            cone_half_angle_rad: eta,
            ..Default::default()
        };
        assert!(
            SunPointing::with_sun_direction(&l, &Vector3::x(), o).is_err(),
            "eta {eta} accepted"
        );
    }
    assert!(
        SunPointing::with_sun_direction(&l, &Vector3::zeros(), SunPointingOptions::default())
            .is_err()
    );
}

#[test]
fn sun_pointing_at_real_epochs_malindi() {
    // Local solar noon, March equinox 2024 (about 09:27 UTC): the sun is ~3 deg from the zenith,
    // inside the 10 deg cone, so the thrust axis is the sun direction.
    let noon = malindi(Epoch::from_utc(2024, 3, 20, 9, 27, 0.0).unwrap());
    let g = SunPointing::from_launch(&noon, SunPointingOptions::default()).unwrap();
    let r = *g.report();
    assert!(r.sun_inside_cone, "{r:?}");
    let x = body_x_eci(&g.attitude(&input(
        &noon,
        0.0,
        Phase::Powered,
        60.0,
        liftoff_state(&noon),
    )));
    let sun = g.sun_direction_eci().unwrap();
    assert!(angle_between(&x, &sun) < 1e-9);
    assert!((FRAC_PI_2 - r.sun_elevation_rad).to_degrees() < 4.0);

    // Three hours earlier (06:27 UTC) the sun stands about 45 deg high in the east: outside the
    // cone, the thrust axis sits at exactly 80 deg elevation at the sun's azimuth.
    let morning = malindi(Epoch::from_utc(2024, 3, 20, 6, 27, 0.0).unwrap());
    let g = SunPointing::from_launch(&morning, SunPointingOptions::default()).unwrap();
    let r = *g.report();
    assert!(!r.sun_inside_cone && r.sun_above_horizon, "{r:?}");
    let frame = morning.frame();
    let x = body_x_eci(&g.attitude(&input(
        &morning,
        0.0,
        Phase::Powered,
        60.0,
        liftoff_state(&morning),
    )));
    let (xe, xa) = elevation_azimuth_from_up_east_north(&(frame.dcm_ali_from_eci() * x));
    assert!(
        (xe.to_degrees() - 80.0).abs() < 1e-9,
        "x_B elevation {} deg",
        xe.to_degrees()
    );
    assert!(wrap_pi(xa - r.sun_azimuth_rad).abs() < 1e-9);
    let el = r.sun_elevation_rad.to_degrees();
    assert!(
        (el - 45.0).abs() < 3.0,
        "sun elevation {el} deg, expected ~45"
    );
    assert!(
        (r.sun_azimuth_rad.to_degrees() - 90.0).abs() < 5.0,
        "sun azimuth {} deg",
        r.sun_azimuth_rad.to_degrees()
    );
}

#[test]
fn factory_builds_each_law() {
    let l = launch();
    let specs = [
        (
            GuidanceSpec::ConstantAttitude(Default::default()),
            "constant_attitude",
        ),
        (
            GuidanceSpec::ConstantAttitude(ConstantAttitudeOptions {
                roll_rad: Some(0.0),
                pitch_rad: Some(1.0),
                yaw_rad: Some(0.5),
            }),
            "constant_attitude",
        ),
        (GuidanceSpec::NearRadial(None), "near_radial"),
        (GuidanceSpec::NearRadial(Some(1.4)), "near_radial"),
        (
            GuidanceSpec::SunPointing(SunPointingOptions::default()),
            "sun_pointing",
        ),
    ];
    for (spec, name) in specs {
        let law = GuidanceLaw::build(&spec, &l).unwrap();
        assert_eq!(law.name(), name);
        assert_eq!(law.sun_direction_eci().is_some(), name == "sun_pointing");
        assert_eq!(law.sun_pointing_report().is_some(), name == "sun_pointing");
        let boxed: Box<dyn Guidance> = Box::new(law);
        let a = boxed.attitude(&input(&l, 1.0, Phase::Powered, 60.0, liftoff_state(&l)));
        assert!(
            ((a.matrix().transpose() * a.matrix()) - nalgebra::Matrix3::identity())
                .abs()
                .max()
                < 1e-12
        );
    }
    assert!(GuidanceLaw::build(&GuidanceSpec::NearRadial(Some(3.0)), &l).is_err());
}
