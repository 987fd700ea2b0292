//! The subcommands: load and validate, call the library crates, print and write.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};

use crate::cli::{
    AeroArgs, CalibrateArgs, CheckArgs, FlyArgs, Format, GuidanceArg, RunArgs, SizeArgs,
};
use crate::mission::{LoadError, Mission, VehicleSpec};
use dynamics::flight::StopAt;

/// The specific impulse the shipped missions use, s: the value at which the (50 kg, 10 min)
/// near-radial optimum of the paper's Table 5 has l = 7.29 m (found by `srocket calibrate`,
/// READING.md item 5). `srocket size` without `--mission` uses it too.
pub const CALIBRATED_ISP_S: f64 = 248.312;

/// An error caused by the user's input (exit code 2).
#[derive(Debug, thiserror::Error)]
#[error(transparent)]
pub struct BadInput(#[from] pub anyhow::Error);

impl BadInput {
    /// Wraps any error as bad input.
    pub fn from_error(err: impl std::error::Error + Send + Sync + 'static) -> Self {
        Self(err.into())
    }
}

/// True when `err` was caused by bad input.
pub fn is_bad_input(err: &anyhow::Error) -> bool {
    err.chain().any(|e| {
        e.is::<BadInput>() || e.is::<LoadError>() || e.is::<crate::mission::MissionError>()
    })
}

/// Where the command keeps the Euler nose-flow solutions of blunt-tipped noses between runs:
/// `$SROCKET_CACHE_DIR` (empty: nowhere, memory only), else `$XDG_CACHE_HOME/srocket`, else
/// `$HOME/.cache/srocket`, else nowhere (a relative `XDG_CACHE_HOME` is ignored, as the XDG
/// base directory specification says).
pub fn nose_flow_cache_dir() -> Option<std::path::PathBuf> {
    let var = |name: &str| std::env::var_os(name);
    match var("SROCKET_CACHE_DIR") {
        Some(dir) if dir.is_empty() => None,
        Some(dir) => Some(dir.into()),
        None => var("XDG_CACHE_HOME")
            .filter(|d| std::path::Path::new(d).is_absolute())
            .map(|d| std::path::PathBuf::from(d).join("srocket"))
            .or_else(|| {
                var("HOME")
                    .filter(|d| !d.is_empty())
                    .map(|h| std::path::PathBuf::from(h).join(".cache/srocket"))
            }),
    }
}

fn bad(err: impl Into<anyhow::Error>) -> anyhow::Error {
    BadInput(err.into()).into()
}

/// Loads a mission; every failure is bad input.
pub fn load_mission(path: &Path) -> Result<Mission> {
    Mission::load(path).map_err(bad)
}

/// `srocket check`.
pub fn check(args: &CheckArgs) -> Result<()> {
    let mut failed = 0;
    for path in &args.missions {
        match Mission::load(path) {
            Ok(m) => println!(
                "{}: ok ({}, guidance {})",
                path.display(),
                m.name,
                m.guidance.name()
            ),
            Err(e) => {
                failed += 1;
                eprint!("{e}");
                if !e.to_string().ends_with('\n') {
                    eprintln!();
                }
            }
        }
    }
    if failed > 0 {
        Err(bad(anyhow::anyhow!(
            "{failed} of {} mission files have problems",
            args.missions.len()
        )))
    } else {
        Ok(())
    }
}

/// `srocket size`.
pub fn size(args: &SizeArgs) -> Result<()> {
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
        None => (sizing::Coefficients::paper(CALIBRATED_ISP_S), 5.0, 20.0),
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

/// `srocket run`.
pub fn run(args: &RunArgs) -> Result<()> {
    let started = std::time::Instant::now();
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
    // Refuse an unusable output path before the search, not after it.
    let out_dir = &mission.output.directory;
    if out_dir.exists() && !out_dir.is_dir() {
        return Err(bad(anyhow::anyhow!(
            "output directory {} exists and is not a directory; choose another path",
            out_dir.display()
        )));
    }
    let ctx = crate::search::SearchContext::new(mission)?;
    let (grid, mut result) = crate::run::search(&ctx, args.quiet)?;
    let t_out = std::time::Instant::now();
    let staging = crate::run::Staging::begin(&ctx.mission.output.directory)?;
    crate::run::write_sweep_csv(&staging.dir().join("sweep.csv"), &grid)?;
    crate::outputs::write_all(
        &ctx,
        &grid,
        &result,
        staging.dir(),
        crate::run::log_selection(&ctx.mission, args.log_all),
    )?;
    result.timing.output_s = t_out.elapsed().as_secs_f64();
    result.timing.total_s = started.elapsed().as_secs_f64();
    let summary = serde_json::json!({
        "result": &result,
        "mission_text": &ctx.mission.text,
    });
    let path = staging.dir().join("summary.json");
    std::fs::write(&path, serde_json::to_string_pretty(&summary)?)
        .with_context(|| format!("cannot write {}", path.display()))?;
    let dir = staging.commit()?;
    let mut out = std::io::stdout().lock();
    crate::run::write_optima_table(&mut out, &ctx.mission, &result)?;
    writeln!(out, "results in {}", dir.display())?;
    Ok(())
}

/// `srocket fly`.
pub fn fly(args: &FlyArgs) -> Result<()> {
    let mut mission = load_mission(&args.mission)?;
    if let Some(g) = args.guidance {
        mission.guidance = match g {
            GuidanceArg::ConstantAttitude => crate::mission::GuidanceSpec::ConstantAttitude {
                roll_rad: 0.0,
                pitch_rad: None,
                yaw_rad: None,
            },
            GuidanceArg::NearRadial => crate::mission::GuidanceSpec::NearRadial,
            GuidanceArg::SunPointing => match mission.guidance {
                s @ crate::mission::GuidanceSpec::SunPointing { .. } => s,
                _ => crate::mission::GuidanceSpec::SunPointing {
                    eta_rad: 10f64.to_radians(),
                    iota_s_rad: std::f64::consts::FRAC_PI_2,
                },
            },
        };
    }
    let started = std::time::Instant::now();
    let ctx = crate::search::SearchContext::new(mission)?;
    let prepared = ctx.prepare_cli(args.length, args.diameter, args.payload)?;
    let stop = if args.microgravity_end {
        StopAt::MicrogravityEnd
    } else {
        StopAt::Impact
    };
    let rate = ctx.mission.output.sample_rate_hz;
    let flight = ctx.fly(
        &prepared,
        &dynamics::flight::Recording {
            stop_at: stop,
            sample_interval_s: Some(1.0 / rate),
        },
    )?;
    let name = match &prepared.sized {
        Some(s) => format!(
            "fly_l{:.3}_d{:.4}_{:.0}kg",
            s.design.length_m, s.design.diameter_m, s.design.payload_kg
        ),
        None => format!("fly_{}", crate::mission::slug(&ctx.mission.name)),
    };
    let dir = args.output.clone().unwrap_or_else(|| {
        // Beside the run's directory, which a re-run replaces as a whole.
        let mut d = ctx.mission.output.directory.clone().into_os_string();
        d.push("-fly");
        std::path::PathBuf::from(d).join(&name)
    });
    let staging = crate::run::Staging::begin(&dir)?;
    crate::outputs::write_flight(&ctx, &prepared, &flight, &name, staging.dir(), true)?;
    output::FlightSink::write(
        &mut output::CsvSink::to_file(staging.dir().join(format!("{name}.csv"))),
        &crate::outputs::record_for(&ctx, &prepared, &flight, &name, &[]),
    )
    .context("CSV of the samples")?;
    let law = crate::guidance_glue::build(&ctx.mission.guidance, &ctx.mission.launch)?;
    let summary = serde_json::json!({
        "srocket_version": env!("CARGO_PKG_VERSION"),
        "mission": ctx.mission.name,
        "guidance": ctx.mission.guidance.name(),
        "sizing": prepared.sized,
        "summary": crate::outputs::summary_json(&flight),
        "events": flight.events.iter().map(|e| serde_json::json!({
            "event": e.kind,
            "t_s": e.sample.t_s,
            "altitude_m": e.sample.altitude_m,
            "speed_m_s": e.sample.speed_m_s,
            "latitude_deg": e.sample.latitude_rad.to_degrees(),
            "longitude_deg": e.sample.longitude_rad.to_degrees(),
        })).collect::<Vec<_>>(),
        "sun": law.sun_pointing_report(),
        "mission_text": ctx.mission.text,
    });
    std::fs::write(
        staging.dir().join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    let dir = staging.commit()?;
    let mut out = std::io::stdout().lock();
    if let Some(sized) = &prepared.sized {
        crate::report::write_sizing(&mut out, sized)?;
    }
    writeln!(out, "Guidance: {}", ctx.mission.guidance.name())?;
    if let Some(r) = law.sun_pointing_report() {
        crate::report::write_sun(&mut out, r)?;
    }
    crate::report::write_flight(&mut out, &flight)?;
    writeln!(
        out,
        "{} samples at {rate} Hz; results in {} ({:.2} s)",
        flight.samples.len(),
        dir.display(),
        started.elapsed().as_secs_f64()
    )?;
    Ok(())
}

/// `srocket aero`.
pub fn aero(args: &AeroArgs) -> Result<()> {
    let mission = load_mission(&args.mission)?;
    let ctx = crate::search::SearchContext::new(mission)?;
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
                &ctx.coefficients,
            )
            .map_err(bad)?;
            let t = ctx.tables(l, d)?;
            let predicted = |config| ctx.imported.is_none().then_some(config);
            if args.ogive {
                let what = format!("ogive of l = {l} m, d = {d} m");
                (t.ogive, what, predicted(sized.ogive))
            } else {
                let what = format!("vehicle l = {l} m, d = {d} m");
                (t.vehicle, what, predicted(sized.vehicle))
            }
        }
        VehicleSpec::Explicit(e) => {
            let (table, config) = match &ctx.imported {
                Some(t) => (t.clone(), None),
                None => (
                    std::sync::Arc::new(
                        aero::AeroTable::predict(&e.configuration, &ctx.mission.aero_axes)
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
            let methods = aero::predict::Predictor::new(config)?.methods();
            writeln!(out, "  methods: {methods}")?;
            crate::report::write_configuration(&mut out, config)?;
        }
        None => writeln!(out, "  imported table (aero.source)")?,
    }
    if let Some(path) = &args.csv {
        crate::run::write_atomically(path, |mut w| Ok(table.write_csv(&mut w)?))?;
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

/// `srocket calibrate`: the Isp at which the (payload, target) optimum on the slender bound
/// has the requested length (READING.md item 5).
pub fn calibrate(args: &CalibrateArgs) -> Result<()> {
    let mission = load_mission(&args.mission).context("calibration mission")?;
    let VehicleSpec::Sized(coefficients) = mission.vehicle else {
        return Err(bad(anyhow::anyhow!("calibration needs a sized vehicle")));
    };
    let isp = crate::search::calibrate_isp(
        &mission,
        coefficients,
        args.payload,
        args.target,
        args.length,
        !args.quiet,
    )?;
    println!(
        "Isp = {isp:.3} s puts the ({} kg, {} s) optimum at l = {} m on l/d = {} ({})",
        args.payload,
        args.target,
        args.length,
        mission.design.slenderness_max,
        mission.guidance.name()
    );
    Ok(())
}

/// Reads an imported aerodynamic table.
pub fn import_table(
    path: &Path,
    format: crate::mission::ImportFormat,
    options: &aero::import::ImportOptions,
) -> Result<aero::AeroTable> {
    use crate::mission::ImportFormat;
    let f = match format {
        ImportFormat::DatcomFor006 => aero::import::Format::DatcomFor006,
        ImportFormat::DatcomFor042 => aero::import::Format::DatcomFor042,
        ImportFormat::RasAero => aero::import::Format::RasAeroCsv,
    };
    aero::import::load(path, f, options).map_err(bad)
}
