//! Plots and MCAP logs of a run, written through the `output` crate's sinks.

use std::io::Write;
use std::path::Path;

use anyhow::{Context as _, Result};
use dynamics::flight::{Flight, StopAt};
use output::{
    FlightRecord, FlightSink, LaunchSite, MapOptimum, McapSink, MicrogravityMap, VehicleOutline,
};
use rayon::prelude::*;

use crate::mission::LogSelection;
use crate::search::{GridPoint, Optimum, Prepared, SearchContext};

/// Flattens a sizing into (key, value) pairs for MCAP metadata.
fn sizing_pairs(sized: Option<&sizing::SizedRocket>) -> Vec<(String, String)> {
    fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, String)>) {
        match v {
            serde_json::Value::Object(map) => {
                for (k, v) in map {
                    let key = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    walk(&key, v, out);
                }
            }
            other => out.push((prefix.to_string(), other.to_string())),
        }
    }
    let mut out = Vec::new();
    if let Some(s) = sized
        && let Ok(v) = serde_json::to_value(s)
    {
        walk("", &v, &mut out);
    }
    out
}

/// The sun's unit vector in ECEF at launch, for sun-pointing flights.
fn sun_unit_ecef(ctx: &SearchContext) -> Option<nalgebra::Vector3<f64>> {
    use dynamics::Guidance as _;
    let law = &ctx.problem.scenario.guidance;
    let s = law.sun_direction_eci()?;
    let theta = ctx
        .mission
        .launch
        .theta_g_start_rad(&ctx.problem.scenario.earth);
    Some(dynamics::frames::dcm_ecef_from_eci(theta) * s)
}

/// Flies `prepared` with samples at the mission's rate, to impact.
pub fn fly_sampled(ctx: &SearchContext, prepared: &Prepared) -> Result<Flight> {
    let rate = ctx.mission.output.sample_rate_hz;
    ctx.fly(prepared, StopAt::Impact, Some(1.0 / rate))
}

/// The record the sinks are given for one flight.
pub fn record_for<'a>(
    ctx: &'a SearchContext,
    prepared: &Prepared,
    flight: &'a Flight,
    name: &'a str,
    sizing: &'a [(String, String)],
) -> FlightRecord<'a> {
    record_with_spent(ctx, prepared, flight, name, sizing, &[])
}

/// [`record_for`] with the spent stages of a staged vehicle, drawn in its MCAP scene.
pub fn record_with_spent<'a>(
    ctx: &'a SearchContext,
    prepared: &Prepared,
    flight: &'a Flight,
    name: &'a str,
    sizing: &'a [(String, String)],
    spent_stages: &'a [output::SpentTrack<'a>],
) -> FlightRecord<'a> {
    let launch = &ctx.mission.launch;
    FlightRecord {
        name,
        flight,
        epoch: launch.epoch,
        site: LaunchSite {
            latitude_rad: launch.latitude_rad,
            longitude_rad: launch.longitude_rad,
            altitude_m: launch.altitude_m,
        },
        mission_text: &ctx.mission.text,
        mission_file_name: ctx
            .mission
            .path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("mission.toml"),
        sizing,
        outline: vehicle_outline(ctx, prepared),
        earth: ctx.problem.scenario.earth,
        guidance: ctx.mission.guidance.name(),
        sun_unit_ecef: sun_unit_ecef(ctx),
        microgravity_altitude_m: ctx.problem.scenario.model.microgravity_altitude_m,
        spent_stages,
    }
}

/// The outline the writers draw: a sized rocket's l, d and ogive length l_ogive (eq. 1), or
/// an explicit geometry's overall length, body diameter and nose length.
fn vehicle_outline(ctx: &SearchContext, prepared: &Prepared) -> VehicleOutline {
    match (&prepared.sized, &ctx.mission.vehicle) {
        (Some(s), _) => VehicleOutline {
            length_m: s.design.length_m,
            diameter_m: s.design.diameter_m,
            nose_length_m: s.geometry.ogive_length_m,
        },
        (None, crate::mission::VehicleSpec::Explicit(e)) => match &e.configuration {
            Some(c) => VehicleOutline {
                length_m: c.total_length_m(),
                diameter_m: c.reference_diameter_m(),
                nose_length_m: c.nose.length_m,
            },
            // no geometry (a geometry-free [aero] source): a 10-calibre rocket with a
            // 2-calibre nose, of the reference area's diameter
            None => {
                let area_m2 = prepared.vehicle.aero_powered.reference_area_m2();
                let d = (area_m2 / std::f64::consts::FRAC_PI_4).sqrt();
                VehicleOutline {
                    length_m: 10.0 * d,
                    diameter_m: d,
                    nose_length_m: 2.0 * d,
                }
            }
        },
        // not reached: a sized vehicle is always prepared with its sizing
        (None, crate::mission::VehicleSpec::Sized(c)) => VehicleOutline {
            length_m: 1.0,
            diameter_m: 0.1,
            nose_length_m: c.ogive_length_ratio,
        },
    }
}

/// Writes one flight's plot and (optionally) its MCAP log into `dir`, named `name`.
pub fn write_flight(
    ctx: &SearchContext,
    prepared: &Prepared,
    flight: &Flight,
    name: &str,
    dir: &Path,
    mcap: bool,
) -> Result<()> {
    write_flight_with_spent(ctx, prepared, flight, name, dir, mcap, &[])
}

/// [`write_flight`] with the spent stages of a staged vehicle in the MCAP scene.
pub fn write_flight_with_spent(
    ctx: &SearchContext,
    prepared: &Prepared,
    flight: &Flight,
    name: &str,
    dir: &Path,
    mcap: bool,
    spent_stages: &[output::SpentTrack<'_>],
) -> Result<()> {
    let sizing = sizing_pairs(prepared.sized.as_ref());
    let record = record_with_spent(ctx, prepared, flight, name, &sizing, spent_stages);
    if ctx.mission.output.plots {
        output::plot::plot_flight(dir.join(format!("{name}.svg")), &record)
            .with_context(|| format!("plot of {name}"))?;
        output::plot::plot_ground_track(dir.join(format!("{name}_track.svg")), &record)
            .with_context(|| format!("ground track of {name}"))?;
    }
    if mcap {
        McapSink::in_dir(dir)
            .write(&record)
            .with_context(|| format!("MCAP log of {name}"))?;
    }
    Ok(())
}

/// The stem of an optimum's files, e.g. `optimum_50kg_10min`.
pub fn optimum_name(o: &Optimum) -> String {
    format!("optimum_{:.0}kg_{:.0}min", o.payload_kg, o.target_s / 60.0)
}

/// Writes an optimum's files into `dir`, named `name`: its flight to impact sampled at the
/// mission's rate, with its plots and drag curve when `output.plots` and its MCAP log when
/// `mcap` ([`write_flight`]).
pub fn write_optimum(
    ctx: &SearchContext,
    o: &Optimum,
    name: &str,
    dir: &Path,
    mcap: bool,
) -> Result<()> {
    let (tables, prepared) = ctx.prepare_design(o.length_m, o.diameter_m, o.payload_kg)?;
    let flight = fly_sampled(ctx, &prepared)?;
    write_flight(ctx, &prepared, &flight, name, dir, mcap)?;
    if ctx.mission.output.plots {
        let machs: Vec<f64> = (0..=98).map(|i| 0.2 + 0.1 * i as f64).collect();
        let re = 1e7;
        let cds: Vec<f64> = machs
            .iter()
            .map(|&m| tables.vehicle.lookup(m, re, 0.0, 0.0).coefficients.cd)
            .collect();
        output::plot::plot_drag_curve(
            dir.join(format!("{name}_drag.svg")),
            &machs,
            &cds,
            &format!(
                "C_D at zero incidence, Re = 1e7: l = {:.3} m, d = {:.4} m",
                o.length_m, o.diameter_m
            ),
        )?;
    }
    Ok(())
}

/// Writes the plots and logs of a run into `dir`; returns notes for the user on what was not
/// drawn and why.
pub fn write_all(
    ctx: &SearchContext,
    grid: &[GridPoint],
    optima: &[Optimum],
    dir: &Path,
    log: LogSelection,
) -> Result<Vec<String>> {
    let mut notes = Vec::new();
    let design = &ctx.mission.design;
    // The optima: state histories and controls (Figures 12-14), drag curve, MCAP.
    optima.par_iter().try_for_each(|o| {
        write_optimum(ctx, o, &optimum_name(o), dir, log != LogSelection::None)
    })?;
    // The microgravity maps (Figures 9-11), one per payload: a contour map needs a grid, so a
    // search along one length or one diameter (a legitimate 1-D study) draws none.
    let gridded = design.lengths_m.len() >= 2 && design.diameters_m.len() >= 2;
    if ctx.mission.output.plots && !gridded {
        notes.push(format!(
            "no microgravity maps: they need at least 2 values of design.length_m and of design.diameter_m ({} and {} here)",
            design.lengths_m.len(),
            design.diameters_m.len()
        ));
    }
    if ctx.mission.output.plots && gridded {
        for &m in &design.payloads_kg {
            let mut mg = vec![f64::NAN; design.lengths_m.len() * design.diameters_m.len()];
            for p in grid.iter().filter(|p| p.payload_kg == m) {
                let (Some(i), Some(j)) = (
                    design.lengths_m.iter().position(|&l| l == p.length_m),
                    design.diameters_m.iter().position(|&d| d == p.diameter_m),
                ) else {
                    continue;
                };
                if let Ok(e) = &p.outcome {
                    mg[i * design.diameters_m.len() + j] = e.microgravity_s();
                }
            }
            let optima = optima
                .iter()
                .filter(|o| o.payload_kg == m)
                .map(|o| MapOptimum {
                    label: format!("{:.0} min", o.target_s / 60.0),
                    length_m: o.length_m,
                    diameter_m: o.diameter_m,
                })
                .collect();
            let map = MicrogravityMap {
                lengths_m: design.lengths_m.clone(),
                diameters_m: design.diameters_m.clone(),
                microgravity_s: mg,
                optima,
                slenderness_bounds: (design.slenderness_min, design.slenderness_max),
                targets_s: design.microgravity_targets_s.clone(),
                title: format!(
                    "{}: microgravity time, m_U = {m:.0} kg ({})",
                    ctx.mission.name,
                    ctx.mission.guidance.name()
                ),
            };
            output::plot::plot_microgravity_map(
                dir.join(format!("microgravity_map_{m:.0}kg.svg")),
                &map,
            )?;
        }
    }
    // Every grid flight, when asked: MCAP only, at 1 Hz at most (a thousand 10 Hz logs would
    // take gigabytes and minutes).
    if log == LogSelection::All {
        let all_dir = dir.join("all");
        std::fs::create_dir_all(&all_dir)?;
        let rate = ctx.mission.output.sample_rate_hz.min(1.0);
        grid.par_iter()
            .filter(|p| p.outcome.is_ok())
            .try_for_each(|p| -> Result<()> {
                let (_, prepared) = ctx.prepare_design(p.length_m, p.diameter_m, p.payload_kg)?;
                let flight = ctx.fly(&prepared, StopAt::Impact, Some(1.0 / rate))?;
                let name = format!(
                    "l{:.2}_d{:.2}_{:.0}kg",
                    p.length_m, p.diameter_m, p.payload_kg
                );
                let sizing = sizing_pairs(prepared.sized.as_ref());
                let record = record_for(ctx, &prepared, &flight, &name, &sizing);
                McapSink::in_dir(&all_dir)
                    .write(&record)
                    .with_context(|| format!("MCAP log of {name}"))?;
                Ok(())
            })?;
    }
    Ok(notes)
}

/// Writes `sweep.csv`: one row per flown configuration (flown to the end of the microgravity
/// window, so no impact columns: `srocket fly` gives any configuration's impact).
pub fn write_sweep_csv(path: &Path, grid: &[GridPoint]) -> Result<()> {
    output::atomic::write_file(path, |w| write_sweep_rows(w, grid))
        .with_context(|| format!("cannot write {}", path.display()))
}

fn write_sweep_rows(w: &mut dyn Write, grid: &[GridPoint]) -> Result<()> {
    writeln!(
        w,
        "length_m,diameter_m,payload_kg,slenderness,volume_m3,liftoff_mass_kg,propellant_kg,thrust_n,burn_time_s,\
         microgravity_s,apogee_km,burnout_altitude_km,burnout_speed_m_s,max_q_pa,max_q_alpha_total_pa_deg,\
         max_microgravity_drag_m_s2,clamped_lookups,status"
    )?;
    for p in grid {
        match &p.outcome {
            Ok(e) => {
                let s = &e.summary;
                writeln!(
                    w,
                    "{},{},{},{:.4},{:.6},{:.3},{:.3},{:.2},{:.4},{:.3},{:.4},{:.4},{:.3},{:.1},{:.1},{:.4e},{},ok",
                    p.length_m,
                    p.diameter_m,
                    p.payload_kg,
                    p.length_m / p.diameter_m,
                    e.volume_m3,
                    e.liftoff_mass_kg,
                    e.propellant_kg,
                    e.thrust_n,
                    e.burn_time_s,
                    s.microgravity_s,
                    s.apogee_altitude_m / 1e3,
                    s.burnout_altitude_m / 1e3,
                    s.burnout_speed_m_s,
                    s.max_q_pa,
                    s.max_q_alpha_total_pa_deg,
                    s.max_microgravity_drag_m_s2,
                    s.clamped_lookups
                )?;
            }
            Err(reason) => {
                writeln!(
                    w,
                    "{},{},{},{:.4},,,,,,,,,,,,,,\"{}\"",
                    p.length_m,
                    p.diameter_m,
                    p.payload_kg,
                    p.length_m / p.diameter_m,
                    reason.replace('"', "'")
                )?;
            }
        }
    }
    Ok(())
}
