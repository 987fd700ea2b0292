//! `srocket aero`: a vehicle's aerodynamic table, the methods used, CSV and plot.

use std::io::Write;

use anyhow::Result;

use super::{load_mission, nose_flow};
use crate::cli::AeroArgs;
use crate::error::bad;
use crate::mission::VehicleSpec;

/// `srocket aero`.
pub(super) fn aero(args: &AeroArgs) -> Result<()> {
    let mission = load_mission(&args.mission)?;
    // only a regular file or a new path is written (checked again when written)
    for path in args.csv.iter().chain(&args.plot) {
        output::atomic::check_target(path).map_err(bad)?;
    }
    let ctx = crate::search::SearchContext::new(mission)?.with_nose_flow(nose_flow());
    let (table, what, predicted) = match &ctx.mission.vehicle {
        VehicleSpec::Sized(_) => {
            let (Some(l), Some(d)) = (args.length, args.diameter) else {
                return Err(bad(anyhow::anyhow!(
                    "the mission's vehicle is sized: give --length and --diameter"
                )));
            };
            let sized = sizing::size(
                &sizing::Design {
                    length_m: l,
                    diameter_m: d,
                    payload_kg: 0.0,
                },
                ctx.coefficients(),
            )
            .map_err(bad)?;
            let t = ctx.tables(l, d)?;
            let predicted = |config| ctx.imported().is_none().then_some(config);
            if args.ogive {
                let what = format!("ogive of l = {l} m, d = {d} m");
                (t.ogive, what, predicted(sized.ogive))
            } else {
                let what = format!("vehicle l = {l} m, d = {d} m");
                (t.vehicle, what, predicted(sized.vehicle))
            }
        }
        VehicleSpec::Explicit(e) => {
            let (table, config) = match ctx.imported() {
                Some(t) => (t.clone(), None),
                None => (
                    std::sync::Arc::new(
                        aero::AeroTable::predict(
                            &e.configuration,
                            &ctx.mission.aero_axes,
                            &*ctx.nose_flow,
                        )
                        .map_err(bad)?,
                    ),
                    Some(e.configuration.clone()),
                ),
            };
            (
                table,
                format!("explicit vehicle of {}", ctx.mission.name),
                config,
            )
        }
    };
    let mut out = std::io::stdout().lock();
    crate::report::write_aero_table(&mut out, &table, &what)?;
    match &predicted {
        // built (and its nose flow solved) once already for the table: this is cheap
        Some(config) => {
            let methods = aero::predict::Predictor::new(config, &*ctx.nose_flow)?.methods();
            writeln!(out, "  methods: {methods}")?;
            crate::report::write_configuration(&mut out, config)?;
        }
        None => writeln!(out, "  imported table (aero.source)")?,
    }
    if let Some(path) = &args.csv {
        output::atomic::write_file(path, |mut w| -> Result<()> {
            table.write_csv(&mut w)?;
            Ok(())
        })?;
        writeln!(out, "table written to {}", path.display())?;
    }
    if let Some(path) = &args.plot {
        let machs: Vec<f64> = (0..=98).map(|i| 0.2 + 0.1 * i as f64).collect();
        let cds: Vec<f64> = machs
            .iter()
            .map(|&m| table.lookup(m, 1e7, 0.0, 0.0).coefficients.cd)
            .collect();
        output::plot::plot_drag_curve(
            path,
            &machs,
            &cds,
            &format!("C_D at zero incidence, Re = 1e7: {what}"),
        )?;
        writeln!(out, "C_D plot written to {}", path.display())?;
    }
    Ok(())
}
