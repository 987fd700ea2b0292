//! `srocket size`: the paper's scaling laws for one (l, d, m_U).

use std::io::Write;

use anyhow::Result;

use super::load_mission;
use crate::cli::{Format, SizeArgs};
use crate::error::bad;
use crate::mission::VehicleSpec;

/// `srocket size`.
pub(super) fn size(args: &SizeArgs) -> Result<()> {
    let (coefficients, smin, smax) = match &args.mission {
        Some(path) => {
            let m = load_mission(path)?;
            match m.vehicle {
                VehicleSpec::Sized(c) => (c, m.design.slenderness_min, m.design.slenderness_max),
                VehicleSpec::Explicit(_) => {
                    return Err(bad(anyhow::anyhow!(
                        "{} defines an explicit vehicle; `srocket size` needs [vehicle.sized]",
                        path.display()
                    )));
                }
            }
        }
        None => (
            sizing::Coefficients::paper(design::CALIBRATED_ISP_S),
            5.0,
            20.0,
        ),
    };
    let design = sizing::Design {
        length_m: args.length,
        diameter_m: args.diameter,
        payload_kg: args.payload,
    };
    let rocket = sizing::size(&design, &coefficients).map_err(bad)?;
    // The design search enforces eq. (30); a single sizing only warns, because the paper's own
    // optima sit on the bound with d rounded (7.29 m / 0.36 m = 20.25).
    if let Err(e) = sizing::check_slenderness(&design, smin, smax) {
        eprintln!("warning: {e}; the design search would not accept this configuration");
    }
    let mut out = std::io::stdout().lock();
    match args.format {
        Format::Json => {
            serde_json::to_writer_pretty(&mut out, &rocket)?;
            writeln!(out)?;
        }
        Format::Table => crate::report::write_sizing(&mut out, &rocket)?,
    }
    Ok(())
}
