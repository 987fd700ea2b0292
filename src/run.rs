//! `srocket run`: the design search and everything it leaves behind.

use std::io::Write;
use std::path::Path;
use std::time::Instant;

use anyhow::{Context as _, Result};
use serde::Serialize;

use crate::mission::{LogSelection, Mission};
use crate::search::{self, GridPoint, NoOptimum, Optimum, Outcome, SearchContext};

/// Wall-clock time of the phases of a run, s.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Timing {
    /// Sweeping the grid.
    pub sweep_s: f64,
    /// Refining the optima.
    pub refinement_s: f64,
    /// Writing the outputs.
    pub output_s: f64,
    /// Everything.
    pub total_s: f64,
}

/// What a run found.
#[derive(Debug, Serialize)]
pub struct RunResult {
    /// srocket's version.
    pub srocket_version: &'static str,
    /// Mission name.
    pub mission: String,
    /// Mission file.
    pub mission_file: String,
    /// Guidance law.
    pub guidance: &'static str,
    /// Specific impulse used, s.
    pub specific_impulse_s: f64,
    /// The optima.
    pub optima: Vec<Optimum>,
    /// Targets that could not be met.
    pub unmet: Vec<NoOptimum>,
    /// Grid points flown.
    pub grid_flights: usize,
    /// Grid points that could not be sized or flown, with the reason.
    pub grid_failures: Vec<(f64, f64, f64, String)>,
    /// Flights in total.
    pub total_flights: usize,
    /// Where the sun sits relative to the attitude (sun-pointing guidance).
    pub sun: Option<guidance::SunPointingReport>,
    /// Timing.
    pub timing: Timing,
}

/// Runs the sweep and the refinement (no output).
pub fn search(ctx: &SearchContext, quiet: bool) -> Result<(Vec<GridPoint>, RunResult)> {
    let t0 = Instant::now();
    let d = &ctx.mission.design;
    prepare_nose_flow(ctx, quiet)?;
    let cells = (d.lengths_m.len() * d.diameters_m.len()) as u64;
    let bar = progress_bar(cells, quiet, "sweep");
    let evaluator = ctx.evaluator();
    let grid = design::sweep(&evaluator, &|_done| bar.inc(1));
    bar.finish_and_clear();
    let sweep_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let jobs = (d.payloads_kg.len() * d.microgravity_targets_s.len()) as u64;
    let bar = progress_bar(jobs, quiet, "refine");
    let results = design::optimise_all(&evaluator, &grid)?;
    bar.finish_and_clear();
    let refinement_s = t1.elapsed().as_secs_f64();
    let (mut optima, mut unmet) = (Vec::new(), Vec::new());
    for r in results {
        match r {
            Outcome::Optimum(o) => optima.push(*o),
            Outcome::Unreachable(n) => unmet.push(n),
        }
    }
    let grid_failures = grid
        .iter()
        .filter_map(|p| {
            p.outcome
                .as_ref()
                .err()
                .map(|e| (p.length_m, p.diameter_m, p.payload_kg, e.clone()))
        })
        .collect();
    let result = RunResult {
        srocket_version: env!("CARGO_PKG_VERSION"),
        mission: ctx.mission.name.clone(),
        mission_file: ctx.mission.path.display().to_string(),
        guidance: ctx.mission.guidance.name(),
        specific_impulse_s: ctx.coefficients().specific_impulse_s,
        optima,
        unmet,
        grid_flights: grid.len(),
        grid_failures,
        total_flights: evaluator.flights(),
        sun: ctx.problem.scenario.guidance.sun_pointing_report().copied(),
        timing: Timing {
            sweep_s,
            refinement_s,
            ..Timing::default()
        },
    };
    Ok((grid, result))
}

/// Solves the Euler nose-flow nodes a sized vehicle with a blunt-tipped nose needs over the
/// grid (the predictors would do it on first use; this shows the progress of that one-off
/// work, about 2 s of CPU per node). Nothing to do for a pointed nose or an imported table.
fn prepare_nose_flow(ctx: &SearchContext, quiet: bool) -> Result<()> {
    let c = ctx.coefficients();
    if ctx.imported().is_some() || !c.nose_shape.has_blunt_tip() {
        return Ok(());
    }
    let d = &ctx.mission.design;
    let fineness: Vec<f64> = d
        .lengths_m
        .iter()
        .flat_map(|&l| {
            d.diameters_m
                .iter()
                .map(move |&dd| c.ogive_length_ratio * l / dd)
        })
        .collect();
    let bar = progress_bar(0, quiet, "nose");
    let prepared = ctx
        .nose_flow
        .prepare(c.nose_shape, &fineness, &|done, total| {
            bar.set_length(total as u64);
            bar.set_position(done as u64);
        });
    bar.finish_and_clear();
    if let Err(e) = prepared {
        // not fatal: the configurations that need the failed node fail in the sweep and are
        // reported with the grid failures
        eprintln!("warning: {e}");
    }
    Ok(())
}

fn progress_bar(len: u64, quiet: bool, what: &str) -> indicatif::ProgressBar {
    if quiet {
        return indicatif::ProgressBar::hidden();
    }
    // Draws on stderr only when it is a terminal (indicatif hides itself otherwise).
    let bar = indicatif::ProgressBar::new(len);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix:>7} [{bar:40}] {pos}/{len} {elapsed}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_prefix(what.to_string());
    bar
}

/// Writes `sweep.csv`: one row per flown configuration.
pub fn write_sweep_csv(path: &Path, grid: &[GridPoint]) -> Result<()> {
    output::atomic::write_file(path, |w| write_sweep_rows(w, grid))
        .with_context(|| format!("cannot write {}", path.display()))
}

fn write_sweep_rows(w: &mut dyn Write, grid: &[GridPoint]) -> Result<()> {
    writeln!(
        w,
        "length_m,diameter_m,payload_kg,slenderness,volume_m3,liftoff_mass_kg,propellant_kg,thrust_n,burn_time_s,\
         microgravity_s,apogee_km,burnout_altitude_km,burnout_speed_m_s,max_q_pa,max_q_alpha_total_pa_deg,\
         max_microgravity_drag_m_s2,impact_latitude_deg,impact_longitude_deg,impact_range_km,clamped_lookups,status"
    )?;
    for p in grid {
        match &p.outcome {
            Ok(e) => {
                let s = &e.summary;
                writeln!(
                    w,
                    "{},{},{},{:.4},{:.6},{:.3},{:.3},{:.2},{:.4},{:.3},{:.4},{:.4},{:.3},{:.1},{:.1},{:.4e},{:.5},{:.5},{:.3},{},ok",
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
                    e.impact_latitude_deg,
                    e.impact_longitude_deg,
                    e.impact_range_km,
                    s.clamped_lookups
                )?;
            }
            Err(reason) => {
                writeln!(
                    w,
                    "{},{},{},{:.4},,,,,,,,,,,,,,,,,\"{}\"",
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

/// Prints the optima like the paper's Tables 5 and 6.
pub fn write_optima_table(
    w: &mut impl Write,
    mission: &Mission,
    r: &RunResult,
) -> std::io::Result<()> {
    writeln!(
        w,
        "srocket {}: {} (guidance {}, Isp {:.2} s)",
        r.srocket_version, mission.name, r.guidance, r.specific_impulse_s
    )?;
    for &target in &mission.design.microgravity_targets_s {
        writeln!(w)?;
        writeln!(
            w,
            "Optimal configurations, Delta T_mg >= {target:.0} s ({:.0} min)",
            target / 60.0
        )?;
        writeln!(
            w,
            "  {:>6} {:>7} {:>7} {:>6} {:>8} {:>8} {:>8} {:>8} {:>6} {:>8} {:>8} {:>8} {:>8} {:>8} {:>9}  active",
            "m_U kg",
            "l m",
            "d m",
            "l/d",
            "V m^3",
            "m0 kg",
            "m_p kg",
            "T kN",
            "t_B s",
            "h_bo km",
            "v_bo m/s",
            "apo km",
            "dT_mg s",
            "maxQ kPa",
            "Qa Pa deg",
        )?;
        for o in r.optima.iter().filter(|o| o.target_s == target) {
            let e = &o.evaluation;
            let s = &e.summary;
            writeln!(
                w,
                "  {:>6.0} {:>7.3} {:>7.4} {:>6.2} {:>8.4} {:>8.1} {:>8.1} {:>8.2} {:>6.2} {:>8.2} {:>8.1} {:>8.1} {:>8.1} {:>8.2} {:>9.0}  {}{}",
                o.payload_kg,
                o.length_m,
                o.diameter_m,
                o.length_m / o.diameter_m,
                e.volume_m3,
                e.liftoff_mass_kg,
                e.propellant_kg,
                e.thrust_n / 1e3,
                e.burn_time_s,
                s.burnout_altitude_m / 1e3,
                s.burnout_speed_m_s,
                s.apogee_altitude_m / 1e3,
                s.microgravity_s,
                s.max_q_pa / 1e3,
                s.max_q_alpha_total_pa_deg,
                match o.active {
                    search::ActiveConstraint::SlenderBound => "l/d max",
                    search::ActiveConstraint::BulkyBound => "l/d min",
                    search::ActiveConstraint::Tangency => "tangency",
                },
                if o.structurally_ok {
                    ""
                } else {
                    "  STRUCTURAL LIMIT EXCEEDED (Q alpha_tot)"
                }
            )?;
        }
        for n in r.unmet.iter().filter(|n| n.target_s == target) {
            writeln!(w, "  {:>6.0}  no optimum: {}", n.payload_kg, n.reason)?;
        }
    }
    if let Some(sun) = &r.sun {
        writeln!(w)?;
        crate::report::write_sun(w, sun)?;
    }
    writeln!(w)?;
    writeln!(
        w,
        "{} grid flights ({} could not be flown), {} flights in all; sweep {:.2} s, refinement {:.2} s, output {:.2} s, total {:.2} s",
        r.grid_flights,
        r.grid_failures.len(),
        r.total_flights,
        r.timing.sweep_s,
        r.timing.refinement_s,
        r.timing.output_s,
        r.timing.total_s
    )?;
    Ok(())
}

/// Which trajectories get logs.
pub fn log_selection(mission: &Mission, log_all: bool) -> LogSelection {
    if log_all {
        LogSelection::All
    } else {
        mission.output.log
    }
}
