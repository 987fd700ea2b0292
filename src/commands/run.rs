//! `srocket run`: the design search, and everything it leaves behind.

use std::io::Write;
use std::time::Instant;

use anyhow::Result;

use super::{load_mission, nose_flow};
use crate::cli::RunArgs;
use crate::error::bad;
use crate::mission::{LogSelection, VehicleSpec};
use crate::outputs::optimum_name;
use crate::robust::RobustOutcome;
use crate::robust::outputs::Written;
use crate::robust::report::RobustJson;
use crate::search::{Progress, SearchContext, SearchOutcome};
use crate::summary::{GridFailureJson, OptimumJson, SearchJson, SummaryFile, Timing};

pub(super) fn run(args: &RunArgs) -> Result<()> {
    let started = Instant::now();
    let mut mission = load_mission(&args.mission)?;
    if let Some(dir) = &args.output {
        mission.output.directory = dir.clone();
    }
    if !matches!(mission.vehicle, VehicleSpec::Sized(_)) {
        return Err(bad(anyhow::anyhow!(
            "`srocket run` sweeps the paper's sized rockets; {} has an explicit vehicle: use `srocket fly`",
            args.mission.display()
        )));
    }
    // Refuse an unusable output path (and take its lock) before the search, not after it.
    let staging = crate::staging::Staging::begin(
        &mission.output.directory,
        &format!("srocket run {}", args.mission.display()),
    )?;
    let ctx = SearchContext::new(mission)?.with_nose_flow(nose_flow());
    let outcome = search_with_progress(&ctx, args.quiet)?;
    let robust = robust_with_progress(&ctx, &outcome, args.quiet)?;
    let t_out = Instant::now();
    let log = if args.log_all {
        LogSelection::All
    } else {
        ctx.mission.output.log
    };
    crate::outputs::write_sweep_csv(&staging.dir().join("sweep.csv"), &outcome.grid)?;
    let notes =
        crate::outputs::write_all(&ctx, &outcome.grid, &outcome.optima, staging.dir(), log)?;
    let written = Written::of(&ctx, log);
    let robust = match robust {
        Some((r, spec_runs)) => {
            crate::robust::outputs::write_all(&ctx, &r, staging.dir(), written)?;
            Some(RobustJson::new(&r, spec_runs, written))
        }
        None => None,
    };
    let timing = Timing {
        sweep_s: outcome.sweep_s,
        refinement_s: outcome.refinement_s,
        output_s: t_out.elapsed().as_secs_f64(),
        total_s: started.elapsed().as_secs_f64(),
        ..Timing::default()
    };
    let mut file = SummaryFile::new("run", &ctx, timing);
    file.search = Some(search_json(&outcome));
    if let Some(r) = &robust {
        crate::robust::report::write_csv(&staging.dir().join("robust.csv"), r)?;
        file.robust = Some(serde_json::to_value(r)?);
    }
    output::atomic::write_bytes(
        staging.dir().join("summary.json"),
        file.to_json()?.as_bytes(),
    )?;
    let dir = staging.commit()?;
    let mut out = std::io::stdout().lock();
    crate::report::write_optima_table(&mut out, &file, &ctx.problem.space.microgravity_targets_s)?;
    if let Some(r) = &robust {
        crate::robust::report::write_table(&mut out, r)?;
    }
    for note in &notes {
        writeln!(out, "note: {note}")?;
    }
    if let Some(r) = &robust {
        crate::robust::report::write_files(&mut out, r, &dir)?;
    }
    writeln!(out, "results in {}", dir.display())?;
    Ok(())
}

/// The search with progress bars for the nose-flow nodes and the sweep.
fn search_with_progress(ctx: &SearchContext, quiet: bool) -> Result<SearchOutcome> {
    let nose = crate::progress::bar(0, quiet, "nose");
    let cells = ctx.problem.space.cells().len() as u64;
    let sweep = crate::progress::bar(cells, quiet, "sweep");
    let outcome = crate::search::search(
        ctx,
        &Progress {
            nose: &|done, total| {
                nose.set_length(total as u64);
                nose.set_position(done as u64);
            },
            cell: &|| sweep.inc(1),
        },
    );
    nose.finish_and_clear();
    sweep.finish_and_clear();
    outcome
}

/// The robust search (`design.target_probability`), with a progress bar on its flights; with
/// the confirmation's draws per optimum (`dispersion.runs`).
fn robust_with_progress(
    ctx: &SearchContext,
    outcome: &SearchOutcome,
    quiet: bool,
) -> Result<Option<(RobustOutcome, u64)>> {
    let (Some(robust), Some(spec)) = (ctx.mission.robust, &ctx.mission.dispersion) else {
        return Ok(None);
    };
    let bar = crate::progress::bar(0, quiet, "robust");
    let r = crate::robust::search(
        ctx,
        outcome,
        robust,
        spec,
        &crate::robust::Progress {
            planned: &|n| bar.inc_length(n),
            flown: &|| bar.inc(1),
        },
    );
    bar.finish_and_clear();
    Ok(Some((r?, spec.runs)))
}

/// The `search` part of `summary.json`.
fn search_json(outcome: &SearchOutcome) -> SearchJson {
    SearchJson {
        optima: outcome
            .optima
            .iter()
            .map(|o| OptimumJson::new(o, optimum_name(o)))
            .collect(),
        unmet: outcome.unmet.clone(),
        grid_flights: outcome.grid.len(),
        grid_failures: outcome
            .grid
            .iter()
            .filter_map(|p| {
                p.outcome.as_ref().err().map(|reason| GridFailureJson {
                    length_m: p.length_m,
                    diameter_m: p.diameter_m,
                    payload_kg: p.payload_kg,
                    reason: reason.clone(),
                })
            })
            .collect(),
        total_flights: outcome.total_flights,
    }
}
