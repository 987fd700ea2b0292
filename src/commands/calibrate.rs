//! `srocket calibrate`: the specific impulse that puts an optimum at a given length.

use std::io::Write as _;

use anyhow::{Context, Result};

use super::load_mission;
use crate::cli::CalibrateArgs;
use crate::error::bad;
use crate::mission::VehicleSpec;

/// `srocket calibrate`: the Isp at which the (payload, target) optimum on the slender bound
/// has the requested length (READING.md item 5).
pub(super) fn calibrate(args: &CalibrateArgs) -> Result<()> {
    let mission = load_mission(&args.mission).context("calibration mission")?;
    if !matches!(mission.vehicle, VehicleSpec::Sized(_)) {
        return Err(bad(anyhow::anyhow!("calibration needs a sized vehicle")));
    }
    let ctx = crate::search::SearchContext::new(mission)?;
    let quiet = args.quiet;
    let isp = design::calibrate_isp(
        &ctx.problem,
        args.payload,
        args.target,
        args.length,
        &mut |isp, t| {
            if !quiet {
                eprintln!("  Isp {isp:9.4} s -> Delta T_mg {t:9.3} s");
            }
        },
    )?;
    let mission = &ctx.mission;
    writeln!(
        std::io::stdout().lock(),
        "Isp = {isp:.3} s puts the ({} kg, {} s) optimum at l = {} m on l/d = {} ({})",
        args.payload,
        args.target,
        args.length,
        mission.design.slenderness_max,
        mission.guidance.name()
    )?;
    Ok(())
}
