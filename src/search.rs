//! The mission's design problem: the glue between a mission file and the `design` crate.

use std::sync::Arc;

use aero::AeroTable;
use anyhow::Result;
use design::{AeroSource as DesignAero, DesignProblem, Scenario};
use dynamics::flight::{Flight, Recording, StopAt, UpperStage, Vehicle};
use dynamics::models::AeroModel;

pub use design::{
    ActiveConstraint, Evaluation, Evaluator, GridPoint, NoOptimum, Optimum, Outcome, Tables,
};

use std::time::Instant;

use crate::mission::{Mission, VehicleSpec};
use dynamics::flight::Motor;

/// A mission with its design problem built once (guidance law, imported table, coefficients).
#[derive(Debug)]
pub struct SearchContext {
    /// The mission.
    pub mission: Mission,
    /// The design problem.
    pub problem: DesignProblem,
    /// The explicit vehicle's motor (read from its file once).
    pub motor: Option<Motor>,
    /// The header of the explicit vehicle's `.eng` file.
    pub motor_file: Option<crate::mission::MotorFileHeader>,
    /// The geometry-free aerodynamics of an explicit vehicle (`[aero] source = "constant"` or
    /// `"cd_mach"`).
    pub geometry_free: Option<crate::mission::GeometryFreeAero>,
    /// The explicit vehicle's upper stages, read.
    pub stages: Vec<crate::mission::ResolvedStage>,
    /// The supersonic wave drag of blunt-tipped noses, shared by every configuration (also
    /// inside `problem`).
    pub nose_flow: Arc<aero::EulerNoseDrag>,
}

/// A vehicle ready to fly, with its sizing (sized vehicles).
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The dynamics' vehicle.
    pub vehicle: Vehicle,
    /// The sizing (sized vehicles).
    pub sized: Option<sizing::SizedRocket>,
}

impl SearchContext {
    /// Builds the design problem of a mission (reads an imported table, builds the guidance).
    pub fn new(mission: Mission) -> Result<Self> {
        let coefficients = match &mission.vehicle {
            VehicleSpec::Sized(c) => *c,
            VehicleSpec::Explicit(_) => sizing::Coefficients::paper(design::CALIBRATED_ISP_S),
        };
        let resolved = mission
            .resolve()
            .map_err(crate::error::BadInput::from_error)?;
        let nose_flow = Arc::new(aero::EulerNoseDrag::new());
        let aero = match resolved.imported {
            Some(table) => DesignAero::Imported(table),
            None => DesignAero::Predicted {
                axes: mission.aero_axes.clone(),
                nose_flow: nose_flow.clone(),
            },
        };
        let model = dynamics::flight::FlightModel {
            wind: resolved.wind.clone(),
            ..mission.flight.clone()
        };
        let mut scenario = Scenario::new(mission.earth, mission.launch, &mission.guidance, model)?
            .with_drag_scale(mission.drag_scale);
        if let Some(a) = resolved.atmosphere {
            scenario.atmosphere = dynamics::wind::atmosphere::Air::Sounding(a);
        }
        let space = mission.design.clone();
        Ok(Self {
            problem: DesignProblem {
                scenario,
                coefficients,
                space,
                aero,
            },
            motor: resolved.motor,
            motor_file: resolved.motor_file,
            geometry_free: resolved.geometry_free,
            stages: resolved.stages,
            nose_flow,
            mission,
        })
    }

    /// The sizing coefficients.
    pub fn coefficients(&self) -> &sizing::Coefficients {
        &self.problem.coefficients
    }

    /// The same context with `nose_flow` as the source of the nose wave drag (the command
    /// passes one that keeps its nodes on disk; [`Self::new`] keeps them in memory).
    pub fn with_nose_flow(mut self, nose_flow: Arc<aero::EulerNoseDrag>) -> Self {
        if let DesignAero::Predicted { nose_flow: n, .. } = &mut self.problem.aero {
            *n = nose_flow.clone();
        }
        self.nose_flow = nose_flow;
        self
    }

    /// The imported table, if the mission has one.
    pub fn imported(&self) -> Option<&Arc<AeroTable>> {
        match &self.problem.aero {
            DesignAero::Imported(t) => Some(t),
            DesignAero::Predicted { .. } => None,
        }
    }

    /// The names of the explicit vehicle's parachutes, in the mission's order (none for a sized
    /// vehicle).
    pub fn parachute_names(&self) -> Vec<String> {
        match &self.mission.vehicle {
            VehicleSpec::Explicit(e) => e.recovery.iter().map(|p| p.name.clone()).collect(),
            VehicleSpec::Sized(_) => Vec::new(),
        }
    }

    /// An evaluator of the problem (with its own table memo and flight count).
    pub fn evaluator(&self) -> Evaluator<'_> {
        Evaluator::new(&self.problem)
    }

    /// Tables for a sized (l, d).
    pub fn tables(&self, length_m: f64, diameter_m: f64) -> Result<Tables> {
        Ok(self.evaluator().tables(length_m, diameter_m)?)
    }

    /// The sized vehicle of (l, d, m_U) and its tables.
    pub fn prepare_design(
        &self,
        length_m: f64,
        diameter_m: f64,
        payload_kg: f64,
    ) -> Result<(Tables, Prepared)> {
        let design = sizing::Design {
            length_m,
            diameter_m,
            payload_kg,
        };
        let tables = self.tables(length_m, diameter_m)?;
        let prepared = self.prepare_sized(&design, &tables)?;
        Ok((tables, prepared))
    }

    /// A sized vehicle with its tables.
    pub fn prepare_sized(&self, design: &sizing::Design, tables: &Tables) -> Result<Prepared> {
        let p = self.evaluator().prepare(design, tables)?;
        Ok(Prepared {
            vehicle: p.vehicle,
            sized: Some(p.sized),
        })
    }

    /// A vehicle from the command line: (l, d, m_U) for sized vehicles, nothing for explicit ones.
    pub fn prepare_cli(
        &self,
        length_m: Option<f64>,
        diameter_m: Option<f64>,
        payload_kg: Option<f64>,
    ) -> Result<Prepared> {
        match &self.mission.vehicle {
            VehicleSpec::Sized(_) => {
                let (Some(l), Some(d), Some(m)) = (length_m, diameter_m, payload_kg) else {
                    return Err(crate::error::BadInput(anyhow::anyhow!(
                        "the mission's vehicle is sized: give --length, --diameter and --payload"
                    ))
                    .into());
                };
                use crate::mission::ranges::{self as r, Range, Short};
                let arg = |flag: &str, v: f64, range: &Range| {
                    if range.contains(v) {
                        Ok(())
                    } else {
                        Err(crate::error::bad(anyhow::anyhow!(
                            "{flag} {} {} is out of range; allowed: {range} {}",
                            Short(v),
                            range.unit,
                            range.unit
                        )))
                    }
                };
                arg("--length", l, &r::SIZED_LENGTH_M)?;
                arg("--diameter", d, &r::SIZED_DIAMETER_M)?;
                arg("--payload", m, &r::PAYLOAD_KG)?;
                let design = sizing::Design {
                    length_m: l,
                    diameter_m: d,
                    payload_kg: m,
                };
                sizing::size(&design, self.coefficients())
                    .map_err(crate::error::BadInput::from_error)?;
                Ok(self.prepare_design(l, d, m)?.1)
            }
            VehicleSpec::Explicit(e) => {
                if length_m.is_some() || diameter_m.is_some() || payload_kg.is_some() {
                    return Err(crate::error::BadInput(anyhow::anyhow!(
                        "the mission's vehicle is explicit: --length, --diameter and --payload do not apply"
                    ))
                    .into());
                }
                // The same aerodynamics powered and coasting (nothing separates), except a
                // drag curve's power-on and power-off columns and a predicted table's base
                // with a nozzle exit (`body.nozzle_exit_diameter_m`).
                let (aero_powered, aero_coast): (Arc<dyn AeroModel>, Arc<dyn AeroModel>) =
                    match (&self.geometry_free, self.imported(), &e.configuration) {
                        (Some(g), _, _) => (g.powered.clone(), g.coast.clone()),
                        (None, Some(t), _) => (t.clone(), t.clone()),
                        (None, None, Some(config)) => {
                            let table = Arc::new(AeroTable::predict(
                                config,
                                &self.mission.aero_axes,
                                &*self.nose_flow,
                            )?);
                            // with a nozzle exit, the power-on base drag while the motor burns
                            let powered = match e.powered_configuration() {
                                Some(on) if e.nozzle_exit_diameter_m.is_some() => {
                                    Arc::new(AeroTable::predict(
                                        &on,
                                        &self.mission.aero_axes,
                                        &*self.nose_flow,
                                    )?)
                                }
                                _ => table.clone(),
                            };
                            (powered, table)
                        }
                        // refused when the mission was loaded
                        (None, None, None) => {
                            return Err(crate::error::bad(anyhow::anyhow!(
                                "the explicit vehicle has no nose and body to predict its \
                                 aerodynamics from"
                            )));
                        }
                    };
                Ok(Prepared {
                    vehicle: Vehicle {
                        liftoff_mass_kg: e.liftoff_kg,
                        motor: self.motor.clone().expect("resolved with the mission"),
                        coast_mass_kg: e.coast_kg,
                        aero_powered,
                        aero_coast,
                        recovery: e.recovery.clone(),
                        upper_stages: (e.stages.iter().zip(&self.stages))
                            .map(|(spec, read)| UpperStage {
                                stack_mass_kg: spec.stack_kg,
                                motor: read.motor.clone(),
                                coast_mass_kg: spec.coast_kg,
                                separation_delay_s: spec.separation_delay_s,
                                ignition_delay_s: spec.ignition_delay_s,
                                aero_powered: read.powered.clone(),
                                aero_coast: read.coast.clone(),
                            })
                            .collect(),
                    },
                    sized: None,
                })
            }
        }
    }

    /// Flies a prepared vehicle with the mission's guidance.
    pub fn fly(
        &self,
        prepared: &Prepared,
        stop_at: StopAt,
        sample_interval_s: Option<f64>,
    ) -> Result<Flight> {
        Ok(self.problem.scenario.fly(
            &prepared.vehicle,
            &Recording {
                stop_at,
                sample_interval_s,
            },
        )?)
    }
}

/// A spent stage flown from its separation to its impact.
#[derive(Debug, Clone)]
pub struct SpentFlight {
    /// The stage, from 1.
    pub stage: u8,
    /// Its name.
    pub name: String,
    /// Its drag coefficient and reference area, m^2.
    pub cd: f64,
    /// Reference area of `cd`, m^2.
    pub reference_area_m2: f64,
    /// Its flight, on the mission clock.
    pub flight: Flight,
}

impl SearchContext {
    /// The names of the explicit vehicle's stages, from the first (one name for a sized or
    /// single-stage vehicle).
    pub fn stage_names(&self) -> Vec<String> {
        let mut names = vec!["stage 1".to_string()];
        if let VehicleSpec::Explicit(e) = &self.mission.vehicle {
            names.extend(e.stages.iter().map(|s| s.name.clone()));
        }
        names
    }

    /// Flies every spent stage of `flight` (the vehicle's, `prepared`) to its impact, with
    /// its `spent` drag (a constant C_D, drag only) and the samples every `sample_interval_s`.
    pub fn fly_spent(
        &self,
        prepared: &Prepared,
        flight: &Flight,
        sample_interval_s: Option<f64>,
    ) -> Result<Vec<SpentFlight>> {
        self.fly_spent_in(
            &self.problem.scenario,
            &prepared.vehicle,
            flight,
            sample_interval_s,
        )
    }

    /// [`Self::fly_spent`] in `scenario` (a dispersed run's launch, wind and drag scale) for
    /// the vehicle that flew `flight`.
    pub fn fly_spent_in(
        &self,
        scenario: &Scenario,
        vehicle: &Vehicle,
        flight: &Flight,
        sample_interval_s: Option<f64>,
    ) -> Result<Vec<SpentFlight>> {
        let VehicleSpec::Explicit(e) = &self.mission.vehicle else {
            return Ok(Vec::new());
        };
        let names = self.stage_names();
        let mut out = Vec::with_capacity(flight.separations.len());
        for sep in &flight.separations {
            let i = usize::from(sep.stage) - 1;
            // stage 1's drag is the vehicle's `spent`, stage k's the k-th entry's
            let drag = if i == 0 {
                e.spent
            } else {
                e.stages[i - 1].spent
            };
            let stack_area_m2 = if i == 0 {
                vehicle.aero_coast.reference_area_m2()
            } else {
                vehicle.upper_stages[i - 1].aero_coast.reference_area_m2()
            };
            let area_m2 = drag.reference_area_m2.unwrap_or(stack_area_m2);
            let aero = aero::SimpleAero::new(
                aero::DragLaw::Constant(drag.cd),
                0.0,
                area_m2,
                (4.0 * area_m2 / std::f64::consts::PI).sqrt(),
            )?;
            let recording = Recording {
                stop_at: StopAt::Impact,
                sample_interval_s,
            };
            out.push(SpentFlight {
                stage: sep.stage,
                name: names[i].clone(),
                cd: drag.cd,
                reference_area_m2: area_m2,
                flight: scenario.fly_spent(sep, Arc::new(aero), &recording)?,
            });
        }
        Ok(out)
    }
}

/// What the design search of a mission found.
#[derive(Debug)]
pub struct SearchOutcome {
    /// Every flown grid point, ordered by (payload, l, d).
    pub grid: Vec<GridPoint>,
    /// The optima, in the order of the design space's (payload, target) pairs.
    pub optima: Vec<Optimum>,
    /// The targets no configuration meets.
    pub unmet: Vec<NoOptimum>,
    /// Flights flown in all (grid and refinement).
    pub total_flights: usize,
    /// Wall-clock time of the sweep (with the nose-flow preparation), s.
    pub sweep_s: f64,
    /// Wall-clock time of the refinement, s.
    pub refinement_s: f64,
}

/// Where the search reports its progress.
#[allow(missing_debug_implementations)]
pub struct Progress<'a> {
    /// Euler nose-flow nodes solved (done, total).
    pub nose: &'a (dyn Fn(usize, usize) + Sync),
    /// One more (l, d) cell of the grid swept.
    pub cell: &'a (dyn Fn() + Sync),
}

impl Progress<'_> {
    /// No progress reports.
    pub fn none() -> Progress<'static> {
        Progress {
            nose: &|_, _| {},
            cell: &|| {},
        }
    }
}

/// The sweep and the refinement of the mission's design space (no output).
pub fn search(ctx: &SearchContext, progress: &Progress<'_>) -> Result<SearchOutcome> {
    let t0 = Instant::now();
    prepare_nose_flow(ctx, progress.nose);
    let evaluator = ctx.evaluator();
    let grid = design::sweep(&evaluator, &|_| (progress.cell)());
    let sweep_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let (mut optima, mut unmet) = (Vec::new(), Vec::new());
    for outcome in design::optimise_all(&evaluator, &grid)? {
        match outcome {
            Outcome::Optimum(o) => optima.push(*o),
            Outcome::Unreachable(n) => unmet.push(n),
        }
    }
    Ok(SearchOutcome {
        grid,
        optima,
        unmet,
        total_flights: evaluator.flights(),
        sweep_s,
        refinement_s: t1.elapsed().as_secs_f64(),
    })
}

/// Solves the Euler nose-flow nodes a sized vehicle with a blunt-tipped nose needs over the
/// grid (the predictors would do it on first use; this reports the progress of that one-off
/// work, about 2 s of CPU per node). Nothing to do for a pointed nose or an imported table. A
/// failure is not fatal: the configurations that need the failed node fail in the sweep and
/// are reported with the grid failures.
fn prepare_nose_flow(ctx: &SearchContext, progress: &(dyn Fn(usize, usize) + Sync)) {
    let c = ctx.coefficients();
    if ctx.imported().is_some() || !c.nose_shape.has_blunt_tip() {
        return;
    }
    let fineness: Vec<f64> = ctx
        .problem
        .space
        .cells()
        .iter()
        .map(|&(l, d)| c.ogive_length_ratio * l / d)
        .collect();
    if let Err(e) = ctx.nose_flow.prepare(c.nose_shape, &fineness, progress) {
        eprintln!("warning: {e}");
    }
}
