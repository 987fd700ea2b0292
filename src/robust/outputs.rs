//! Each robust optimum's files, named `robust_optimum_<m>kg_<t>min*` so that they never meet
//! the nominal optimum's `optimum_<m>kg_<t>min*`:
//!
//! - `<stem>_survival.svg` (with `output.plots`): the fraction of the confirmation draws whose
//!   Delta T_mg reaches t, against t, for the robust optimum and for the nominal optimum flown
//!   with the same draws, the target and p marked ([`super::plot`]);
//! - `<stem>_survival.csv`: the data of that plot, the sorted Delta T_mg of both;
//! - the robust vehicle's undeviated flight to impact, written as a nominal optimum's
//!   ([`crate::outputs::write_optimum`]): `<stem>.svg`, `<stem>_track.svg`, `<stem>_drag.svg`
//!   (with `output.plots`) and `<stem>.mcap` (unless `output.log` is "none").

use std::io::Write;
use std::path::Path;

use anyhow::{Context as _, Result};
use rayon::prelude::*;

use super::plot::{Curve, SurvivalPlot};
use super::{RobustOptimum, RobustOutcome};
use crate::mission::LogSelection;
use crate::search::{Optimum, SearchContext};

/// At most this many points of each survival curve are drawn (every draw below).
pub const PLOT_POINTS: usize = 2000;

/// The columns of `<stem>_survival.csv`.
pub const SURVIVAL_CSV_HEADER: &str = "rank,robust_microgravity_s,nominal_microgravity_s";

/// The stem of a robust optimum's files, e.g. `robust_optimum_50kg_10min`.
pub fn robust_name(o: &Optimum) -> String {
    format!("robust_{}", crate::outputs::optimum_name(o))
}

/// Which of the optional files a run writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Written {
    /// SVG plots (`output.plots`).
    pub plots: bool,
    /// MCAP logs (`output.log` not "none").
    pub mcap: bool,
}

impl Written {
    /// What `ctx`'s mission writes with the log selection `log`.
    pub fn of(ctx: &SearchContext, log: LogSelection) -> Self {
        Self {
            plots: ctx.mission.output.plots,
            mcap: log != LogSelection::None,
        }
    }

    /// The names of the files of the robust optimum whose stem is `stem`, in the order of the
    /// module docs.
    pub fn files(self, stem: &str) -> Vec<String> {
        let mut out = Vec::new();
        if self.plots {
            out.push(format!("{stem}_survival.svg"));
        }
        out.push(format!("{stem}_survival.csv"));
        if self.plots {
            out.extend([
                format!("{stem}.svg"),
                format!("{stem}_track.svg"),
                format!("{stem}_drag.svg"),
            ]);
        }
        if self.mcap {
            out.push(format!("{stem}.mcap"));
        }
        out
    }
}

/// Writes every robust optimum's files into `dir` (module docs).
pub fn write_all(
    ctx: &SearchContext,
    r: &RobustOutcome,
    dir: &Path,
    written: Written,
) -> Result<()> {
    r.optima.par_iter().try_for_each(|o| -> Result<()> {
        let stem = robust_name(&o.optimum);
        crate::outputs::write_optimum(ctx, &o.optimum, &stem, dir, written.mcap)?;
        let csv = dir.join(format!("{stem}_survival.csv"));
        output::atomic::write_file(&csv, |w| write_survival_rows(w, o))
            .with_context(|| format!("cannot write {}", csv.display()))?;
        if written.plots {
            let svg = super::plot::survival_svg(&survival_plot(ctx, r, o))
                .with_context(|| format!("survival plot of {stem}"))?;
            output::atomic::write_bytes(dir.join(format!("{stem}_survival.svg")), svg.as_bytes())?;
        }
        Ok(())
    })
}

/// The rows of `<stem>_survival.csv`: the kept order statistics of both samples, rank by rank
/// (the same ranks: both samples have the confirmation's draws); the nominal column empty
/// without a nominal optimum.
fn write_survival_rows(w: &mut dyn Write, o: &RobustOptimum) -> Result<()> {
    writeln!(w, "{SURVIVAL_CSV_HEADER}")?;
    let c = &o.confirmation;
    let robust = &c.distribution;
    let nominal = c.nominal.as_ref().map(|n| &n.distribution);
    for (i, t) in robust.sorted_s().iter().enumerate() {
        let n = nominal.map_or(String::new(), |n| format!("{}", n.sorted_s()[i]));
        writeln!(w, "{},{t},{n}", robust.rank(i))?;
    }
    Ok(())
}

/// The survival plot of `o`: the curves of its confirmation sample; the legend gives the
/// fractions of the draws reaching the target (exact, the plain estimates, also where the
/// sample is thinned).
fn survival_plot(ctx: &SearchContext, r: &RobustOutcome, o: &RobustOptimum) -> SurvivalPlot {
    let c = &o.confirmation;
    let target_s = o.optimum.target_s;
    // the reported estimate beside the plain fraction the curve shows, where they differ
    let controlled = c.controlled.map_or(String::new(), |cv| {
        let i = cv.interval;
        format!(
            " (control variate: {:.4} [{:.4}, {:.4}])",
            i.estimate, i.low, i.high
        )
    });
    let robust = Curve {
        label: format!(
            "robust optimum (l = {:.3} m, d = {:.4} m): {:.4} of the draws reach the \
             target{controlled}",
            o.optimum.length_m, o.optimum.diameter_m, c.plain.estimate
        ),
        points: c.distribution.survival_points(PLOT_POINTS),
    };
    let nominal = (o.nominal.as_ref())
        .zip(c.nominal.as_ref())
        .map(|(n, nc)| Curve {
            label: format!(
                "nominal optimum (l = {:.3} m, d = {:.4} m), same draws: {:.4}",
                n.length_m, n.diameter_m, nc.plain.estimate
            ),
            points: nc.distribution.survival_points(PLOT_POINTS),
        });
    SurvivalPlot {
        title: format!(
            "{}: m_U = {:.0} kg, {:.0} min, {} dispersed draws",
            ctx.mission.name,
            o.optimum.payload_kg,
            target_s / 60.0,
            c.runs
        ),
        target_s,
        target_probability: r.target_probability,
        robust,
        nominal,
    }
}
