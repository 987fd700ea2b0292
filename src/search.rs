//! The design search of the paper's section 6: sweep the (l, d) grid for every payload, then
//! refine the minimum-volume configuration that reaches each microgravity target past the grid.
//!
//! The optimum minimises the total volume, which for the paper's self-similar configurations is
//! proportional to l d^2 (the iso-volume curves are the paper's "equilateral hyperbolas" in the
//! (l, d^2) plane), subject to Delta T_mg(l, d) >= target and s_min <= l/d <= s_max (eq. 30).
//!
//! Refinement (READING.md item 19: Tables 5-6 are not grid points):
//! 1. On the slender bound d = l/s_max, Delta T_mg grows with l; Brent's method finds the
//!    shortest l on the bound that reaches the target (to the length tolerance).
//! 2. The contour Delta T_mg = target is then followed off the bound: for a given l, the
//!    smallest d that reaches the target is found by bisection (to the diameter tolerance), and
//!    the volume l d(l)^2 is minimised over l by golden-section search. If the volume decreases
//!    off the bound, the optimum is a tangency point; otherwise the slender bound is active.

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use aero::AeroTable;
use anyhow::{Context as _, Result};
use atmosphere::Us76;
use dynamics::Earth;
use dynamics::flight::{Flight, FlightModel, Motor, Recording, StopAt, Summary, Vehicle};
use rayon::prelude::*;
use serde::Serialize;

use crate::guidance_glue;
use crate::mission::{AeroSource, Mission, VehicleSpec};

/// Everything that does not change between the flights of one search.
pub struct SearchContext {
    /// The mission.
    pub mission: Mission,
    /// The sizing coefficients (sized vehicles only).
    pub coefficients: sizing::Coefficients,
    /// The atmosphere.
    pub atmosphere: Us76,
    /// The Earth.
    pub earth: Earth,
    /// An imported table, shared by every configuration.
    pub imported: Option<Arc<AeroTable>>,
    /// Flights flown so far (for progress and reports).
    pub flights: AtomicUsize,
}

impl std::fmt::Debug for SearchContext {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SearchContext")
            .field("mission", &self.mission.name)
            .finish_non_exhaustive()
    }
}

/// One flown configuration.
#[derive(Debug, Clone, Serialize)]
pub struct Evaluation {
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// m_U, kg.
    pub payload_kg: f64,
    /// Total volume, m^3.
    pub volume_m3: f64,
    /// Liftoff mass, kg.
    pub liftoff_mass_kg: f64,
    /// Propellant, kg.
    pub propellant_kg: f64,
    /// Thrust, N.
    pub thrust_n: f64,
    /// Burn time, s.
    pub burn_time_s: f64,
    /// The flight's headline numbers.
    pub summary: Summary,
    /// Impact point latitude, deg (NaN when the flight stopped before impact).
    pub impact_latitude_deg: f64,
    /// Impact point longitude, deg.
    pub impact_longitude_deg: f64,
    /// Ground range from the launch site to impact, km.
    pub impact_range_km: f64,
}

impl Evaluation {
    /// Delta T_mg, s.
    pub fn microgravity_s(&self) -> f64 {
        self.summary.microgravity_s
    }
}

/// The flight model (the physics) of a mission.
pub fn flight_model(mission: &Mission) -> FlightModel {
    let f = &mission.flight;
    FlightModel {
        formulation: f.formulation,
        rtol: f.rtol,
        atol_position_m: f.atol_position_m,
        atol_velocity_m_s: f.atol_velocity_m_s,
        atol_mass_kg: f.atol_mass_kg,
        aero_ceiling_m: f.aero_ceiling_m,
        microgravity_altitude_m: f.microgravity_altitude_m,
        max_time_s: f.max_time_s,
        descent_attitude: f.descent_attitude,
    }
}

/// A vehicle ready to fly, with its sizing.
#[allow(missing_debug_implementations)]
pub struct Prepared {
    /// The dynamics' vehicle.
    pub vehicle: Vehicle,
    /// The sizing (sized vehicles).
    pub sized: Option<sizing::SizedRocket>,
}

/// Aerodynamic tables of one (l, d): whole vehicle and ogive.
#[derive(Clone)]
#[allow(missing_debug_implementations)]
pub struct Tables {
    /// Powered phase.
    pub vehicle: Arc<AeroTable>,
    /// Coast phase.
    pub ogive: Arc<AeroTable>,
}

impl SearchContext {
    /// Builds the search context of a mission.
    pub fn new(mission: Mission) -> Result<Self> {
        let coefficients = match &mission.vehicle {
            VehicleSpec::Sized(c) => *c,
            VehicleSpec::Explicit(_) => {
                sizing::Coefficients::paper(crate::commands::CALIBRATED_ISP_S)
            }
        };
        let imported = match &mission.aero_source {
            AeroSource::Predicted => None,
            AeroSource::Imported {
                path,
                format,
                options,
            } => Some(Arc::new(crate::commands::import_table(
                path, *format, options,
            )?)),
        };
        Ok(Self {
            mission,
            coefficients,
            atmosphere: Us76::new(),
            earth: Earth::SPHERICAL,
            imported,
            flights: AtomicUsize::new(0),
        })
    }

    /// Tables for a sized (l, d).
    pub fn tables(&self, length_m: f64, diameter_m: f64) -> Result<Tables> {
        if let Some(t) = &self.imported {
            return Ok(Tables {
                vehicle: t.clone(),
                ogive: t.clone(),
            });
        }
        // The payload does not change the geometry: size with any payload.
        let sized = sizing::size(
            &sizing::Design {
                length_m,
                diameter_m,
                payload_kg: 0.0,
            },
            &self.coefficients,
        )?;
        let axes = &self.mission.aero_axes;
        let vehicle = AeroTable::predict(&sized.vehicle, axes).with_context(|| {
            format!("aerodynamic table of l = {length_m} m, d = {diameter_m} m")
        })?;
        let ogive = AeroTable::predict(&sized.ogive, axes).with_context(|| {
            format!("ogive aerodynamic table of l = {length_m} m, d = {diameter_m} m")
        })?;
        Ok(Tables {
            vehicle: Arc::new(vehicle),
            ogive: Arc::new(ogive),
        })
    }

    /// A sized vehicle with its tables.
    pub fn prepare_sized(&self, design: &sizing::Design, tables: &Tables) -> Result<Prepared> {
        let sized = sizing::size(design, &self.coefficients)?;
        let p = &sized.propulsion;
        let vehicle = Vehicle {
            liftoff_mass_kg: sized.masses.liftoff_kg,
            motor: Motor::Constant {
                thrust_n: p.thrust_n,
                burn_time_s: p.burn_time_s,
                propellant_kg: sized.masses.propellant_kg,
            },
            coast_mass_kg: sized.masses.ogive_kg,
            aero_powered: tables.vehicle.clone(),
            aero_coast: tables.ogive.clone(),
        };
        Ok(Prepared {
            vehicle,
            sized: Some(sized),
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
                    return Err(crate::commands::BadInput(anyhow::anyhow!(
                        "the mission's vehicle is sized: give --length, --diameter and --payload"
                    ))
                    .into());
                };
                let design = sizing::Design {
                    length_m: l,
                    diameter_m: d,
                    payload_kg: m,
                };
                sizing::size(&design, &self.coefficients)
                    .map_err(crate::commands::BadInput::from_error)?;
                let tables = self.tables(l, d)?;
                self.prepare_sized(&design, &tables)
            }
            VehicleSpec::Explicit(e) => {
                if length_m.is_some() || diameter_m.is_some() || payload_kg.is_some() {
                    return Err(crate::commands::BadInput(anyhow::anyhow!(
                        "the mission's vehicle is explicit: --length, --diameter and --payload do not apply"
                    ))
                    .into());
                }
                let table = match &self.imported {
                    Some(t) => t.clone(),
                    None => Arc::new(AeroTable::predict(
                        &e.configuration,
                        &self.mission.aero_axes,
                    )?),
                };
                Ok(Prepared {
                    vehicle: Vehicle {
                        liftoff_mass_kg: e.liftoff_kg,
                        motor: e.motor.clone(),
                        coast_mass_kg: e.coast_kg,
                        aero_powered: table.clone(),
                        aero_coast: table,
                    },
                    sized: None,
                })
            }
        }
    }

    /// Flies a prepared vehicle with the mission's guidance and flight model.
    pub fn fly(&self, prepared: &Prepared, recording: &Recording) -> Result<Flight> {
        let guidance = guidance_glue::build(&self.mission.guidance, &self.mission.launch)?;
        self.flights.fetch_add(1, Ordering::Relaxed);
        Ok(dynamics::flight::fly(
            &self.earth,
            &self.atmosphere,
            &self.mission.launch,
            &prepared.vehicle,
            &guidance,
            &flight_model(&self.mission),
            recording,
        )?)
    }

    /// Sizes, flies to impact and summarises one configuration.
    pub fn evaluate(&self, design: &sizing::Design, tables: &Tables) -> Result<Evaluation> {
        let prepared = self.prepare_sized(design, tables)?;
        let flight = self.fly(
            &prepared,
            &Recording {
                stop_at: StopAt::Impact,
                sample_interval_s: None,
            },
        )?;
        let sized = prepared.sized.as_ref().expect("sized");
        Ok(self.evaluation(design, sized, &flight))
    }

    fn evaluation(
        &self,
        design: &sizing::Design,
        sized: &sizing::SizedRocket,
        flight: &Flight,
    ) -> Evaluation {
        let impact = flight
            .events
            .iter()
            .find(|e| e.kind == dynamics::flight::EventKind::Impact)
            .map(|e| e.sample);
        let (lat, lon, range) = match impact {
            Some(s) => {
                let l = &self.mission.launch;
                // Great-circle range on the sphere.
                let c = l.latitude_rad.sin() * s.latitude_rad.sin()
                    + l.latitude_rad.cos()
                        * s.latitude_rad.cos()
                        * (s.longitude_rad - l.longitude_rad).cos();
                (
                    s.latitude_rad.to_degrees(),
                    s.longitude_rad.to_degrees(),
                    self.earth.radius_m * c.clamp(-1.0, 1.0).acos() / 1e3,
                )
            }
            None => (f64::NAN, f64::NAN, f64::NAN),
        };
        Evaluation {
            length_m: design.length_m,
            diameter_m: design.diameter_m,
            payload_kg: design.payload_kg,
            volume_m3: sized.volumes.total_m3,
            liftoff_mass_kg: sized.masses.liftoff_kg,
            propellant_kg: sized.masses.propellant_kg,
            thrust_n: sized.propulsion.thrust_n,
            burn_time_s: sized.propulsion.burn_time_s,
            summary: flight.summary,
            impact_latitude_deg: lat,
            impact_longitude_deg: lon,
            impact_range_km: range,
        }
    }

    /// Delta T_mg at (l, d, m_U), stopping at the end of the microgravity window (fast).
    pub fn microgravity_s(&self, length_m: f64, diameter_m: f64, payload_kg: f64) -> Result<f64> {
        let design = sizing::Design {
            length_m,
            diameter_m,
            payload_kg,
        };
        let tables = self.tables(length_m, diameter_m)?;
        let prepared = self.prepare_sized(&design, &tables)?;
        let flight = self.fly(
            &prepared,
            &Recording {
                stop_at: StopAt::MicrogravityEnd,
                sample_interval_s: None,
            },
        )?;
        Ok(flight.summary.microgravity_s)
    }
}

/// One grid point of the sweep.
#[derive(Debug, Clone, Serialize)]
pub struct GridPoint {
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// m_U, kg.
    pub payload_kg: f64,
    /// The flight, or why it could not be flown.
    pub outcome: Result<Evaluation, String>,
}

/// Sweeps the mission's grid for every payload, in parallel. `progress` is called once per
/// (l, d) with the number done.
pub fn sweep(ctx: &SearchContext, progress: &(dyn Fn(usize) + Sync)) -> Vec<GridPoint> {
    let d = &ctx.mission.design;
    let cells: Vec<(f64, f64)> = d
        .lengths_m
        .iter()
        .flat_map(|&l| d.diameters_m.iter().map(move |&dd| (l, dd)))
        .collect();
    let done = AtomicUsize::new(0);
    let mut points: Vec<GridPoint> = cells
        .par_iter()
        .flat_map_iter(|&(l, dd)| {
            let tables = ctx.tables(l, dd);
            let out: Vec<GridPoint> = d
                .payloads_kg
                .iter()
                .map(|&m| {
                    let design = sizing::Design {
                        length_m: l,
                        diameter_m: dd,
                        payload_kg: m,
                    };
                    let outcome = match &tables {
                        Ok(t) => ctx.evaluate(&design, t).map_err(|e| format!("{e:#}")),
                        Err(e) => Err(format!("{e:#}")),
                    };
                    GridPoint {
                        length_m: l,
                        diameter_m: dd,
                        payload_kg: m,
                        outcome,
                    }
                })
                .collect();
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            out
        })
        .collect();
    points.sort_by(|a, b| {
        (a.payload_kg, a.length_m, a.diameter_m)
            .partial_cmp(&(b.payload_kg, b.length_m, b.diameter_m))
            .expect("finite grid")
    });
    points
}

/// Which constraint holds the optimum.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ActiveConstraint {
    /// l/d = s_max (the slender bound; all six of the paper's optima).
    SlenderBound,
    /// l/d = s_min.
    BulkyBound,
    /// The target contour is tangent to an iso-volume curve inside the bounds.
    Tangency,
}

/// A refined optimum.
#[derive(Debug, Clone, Serialize)]
pub struct Optimum {
    /// m_U, kg.
    pub payload_kg: f64,
    /// Delta T_mg target, s.
    pub target_s: f64,
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// Slenderness l/d.
    pub slenderness: f64,
    /// The active constraint.
    pub active: ActiveConstraint,
    /// Flights used by the refinement.
    pub refinement_flights: usize,
    /// The optimum flown to impact.
    pub evaluation: Evaluation,
    /// Q alpha_tot below the structural limit (section 6).
    pub structurally_ok: bool,
}

/// Why no optimum exists.
#[derive(Debug, Clone, Serialize)]
pub struct NoOptimum {
    /// m_U, kg.
    pub payload_kg: f64,
    /// Target, s.
    pub target_s: f64,
    /// Explanation.
    pub reason: String,
}

/// Brent's root finder on [a, b] (f(a), f(b) of opposite signs) to `tol` in x, for a
/// fallible function: the integrator crate's [`numeric::root::brent_after`], stopped at the first
/// error.
fn brent(
    mut f: impl FnMut(f64) -> Result<f64>,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    tol: f64,
) -> Result<f64> {
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    let mut error = None;
    let root = numeric::root::brent_after(
        |x| match f(x) {
            Ok(v) => v,
            Err(e) => {
                // A zero ends Brent's iteration at once; the error is returned below.
                error.get_or_insert(e);
                0.0
            }
        },
        a,
        fa,
        b,
        fb,
        tol,
    );
    match error {
        Some(e) => Err(e),
        None => Ok(root),
    }
}

/// Finds the optimum for one (payload, target) from the sweep.
pub fn optimise(
    ctx: &SearchContext,
    grid: &[GridPoint],
    payload_kg: f64,
    target_s: f64,
) -> Result<Result<Optimum, NoOptimum>> {
    let design = &ctx.mission.design;
    let (smin, smax) = (design.slenderness_min, design.slenderness_max);
    let start_flights = ctx.flights.load(Ordering::Relaxed);
    let no = |reason: String| {
        Ok(Err(NoOptimum {
            payload_kg,
            target_s,
            reason,
        }))
    };
    let mg = |l: f64, d: f64| ctx.microgravity_s(l, d, payload_kg);

    // Feasible grid points inside the bounds, by volume.
    let feasible: Vec<&Evaluation> = grid
        .iter()
        .filter(|p| p.payload_kg == payload_kg)
        .filter_map(|p| p.outcome.as_ref().ok())
        .filter(|e| {
            let s = e.length_m / e.diameter_m;
            e.microgravity_s() >= target_s && s >= smin && s <= smax
        })
        .collect();
    let lengths = &design.lengths_m;
    let (l_lo, l_hi) = (lengths[0], *lengths.last().expect("non-empty grid"));

    // 1. The slender bound d = l/s_max: shortest l that reaches the target.
    let mut bound_samples = Vec::new();
    for &l in lengths {
        match mg(l, l / smax) {
            Ok(t) => bound_samples.push((l, t)),
            Err(_) => continue,
        }
    }
    let mut on_bound: Option<f64> = None;
    if let Some(i) = bound_samples.iter().position(|&(_, t)| t >= target_s) {
        if i == 0 {
            on_bound = Some(bound_samples[0].0);
        } else {
            let (la, ta) = bound_samples[i - 1];
            let (lb, tb) = bound_samples[i];
            let l = brent(
                |l| Ok(mg(l, l / smax)? - target_s),
                la,
                lb,
                ta - target_s,
                tb - target_s,
                design.length_tolerance_m * 0.2,
            )?;
            on_bound = Some(l);
        }
    }

    // 2. Off the bound: the smallest d reaching the target at a given l (None: infeasible).
    let d_tol = design.diameter_tolerance_m;
    let contour_d = |l: f64| -> Result<Option<f64>> {
        let d_lo = l / smax;
        let d_hi = l / smin;
        if mg(l, d_lo)? >= target_s {
            return Ok(Some(d_lo));
        }
        // Walk up in d until the target is reached, then bisect.
        let step = (d_hi - d_lo) / 12.0;
        let mut prev = d_lo;
        let mut d = d_lo;
        while d < d_hi {
            d = (d + step).min(d_hi);
            if mg(l, d)? >= target_s {
                let (mut a, mut b) = (prev, d);
                while b - a > 0.5 * d_tol {
                    let m = 0.5 * (a + b);
                    if mg(l, m)? >= target_s { b = m } else { a = m }
                }
                return Ok(Some(b));
            }
            prev = d;
        }
        Ok(None)
    };
    let volume = |l: f64, d: f64| l * d * d;

    let best_grid = feasible.iter().min_by(|a, b| {
        volume(a.length_m, a.diameter_m).total_cmp(&volume(b.length_m, b.diameter_m))
    });
    let (mut l_opt, mut d_opt, mut active) = match (on_bound, best_grid) {
        (Some(l), _) => (l, l / smax, ActiveConstraint::SlenderBound),
        (None, Some(g)) => (g.length_m, g.diameter_m, ActiveConstraint::Tangency),
        (None, None) => {
            return no(format!(
                "no configuration of the grid (l {l_lo}..{l_hi} m, {smin} <= l/d <= {smax}) reaches {target_s} s"
            ));
        }
    };

    // Is the volume lower just off the slender bound (a tangency inside the bounds)?
    let probe = (l_opt - 0.03 * l_opt).max(l_lo);
    let probe_d = contour_d(probe)?;
    let better_off_bound = probe_d.is_some_and(|d| volume(probe, d) < volume(l_opt, d_opt));
    if better_off_bound || active == ActiveConstraint::Tangency {
        // Golden-section search of l d(l)^2 over a bracket around the current best.
        let mut a = (l_opt - 0.35 * l_opt).max(l_lo);
        let mut b = l_opt.min(l_hi);
        let phi = 0.5 * (5f64.sqrt() - 1.0);
        let cost =
            |l: f64| -> Result<f64> { Ok(contour_d(l)?.map_or(f64::INFINITY, |d| volume(l, d))) };
        let mut x1 = b - phi * (b - a);
        let mut x2 = a + phi * (b - a);
        let mut f1 = cost(x1)?;
        let mut f2 = cost(x2)?;
        while b - a > design.length_tolerance_m {
            if f1 <= f2 {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - phi * (b - a);
                f1 = cost(x1)?;
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + phi * (b - a);
                f2 = cost(x2)?;
            }
        }
        let l = 0.5 * (a + b);
        if let Some(d) = contour_d(l)?
            && volume(l, d) < volume(l_opt, d_opt)
        {
            l_opt = l;
            d_opt = d;
            let s = l / d;
            active = if (s - smax).abs() < 1e-6 * smax {
                ActiveConstraint::SlenderBound
            } else if (s - smin).abs() < 1e-6 * smin {
                ActiveConstraint::BulkyBound
            } else {
                ActiveConstraint::Tangency
            };
        }
    }

    let design_pt = sizing::Design {
        length_m: l_opt,
        diameter_m: d_opt,
        payload_kg,
    };
    let tables = ctx.tables(l_opt, d_opt)?;
    let evaluation = ctx.evaluate(&design_pt, &tables)?;
    let structurally_ok =
        evaluation.summary.max_q_alpha_total_pa_deg < design.max_q_alpha_total_pa_deg;
    Ok(Ok(Optimum {
        payload_kg,
        target_s,
        length_m: l_opt,
        diameter_m: d_opt,
        slenderness: l_opt / d_opt,
        active,
        refinement_flights: ctx.flights.load(Ordering::Relaxed) - start_flights,
        evaluation,
        structurally_ok,
    }))
}

/// All optima of a mission, in parallel over (payload, target).
pub fn optimise_all(
    ctx: &SearchContext,
    grid: &[GridPoint],
) -> Result<Vec<Result<Optimum, NoOptimum>>> {
    let d = &ctx.mission.design;
    let jobs: Vec<(f64, f64)> = d
        .payloads_kg
        .iter()
        .flat_map(|&m| d.microgravity_targets_s.iter().map(move |&t| (m, t)))
        .collect();
    jobs.par_iter()
        .map(|&(m, t)| optimise(ctx, grid, m, t))
        .collect()
}

/// The Isp at which Delta T_mg(l, l/s_max, m_U) equals `target_s` at `length_m`: with the
/// slender bound active (as for all six of the paper's optima) that puts the optimum at
/// `length_m`. Brent on Isp over [150, 600] s to 1e-3 s.
pub fn calibrate_isp(
    mission: &Mission,
    coefficients: sizing::Coefficients,
    payload_kg: f64,
    target_s: f64,
    length_m: f64,
    verbose: bool,
) -> Result<f64> {
    let smax = mission.design.slenderness_max;
    let f = |isp: f64| -> Result<f64> {
        let mut m = mission.clone();
        let c = sizing::Coefficients {
            specific_impulse_s: isp,
            ..coefficients
        };
        m.vehicle = VehicleSpec::Sized(c);
        let ctx = SearchContext::new(m)?;
        let t = ctx.microgravity_s(length_m, length_m / smax, payload_kg)?;
        if verbose {
            eprintln!("  Isp {isp:9.4} s -> Delta T_mg {t:9.3} s");
        }
        Ok(t - target_s)
    };
    let (a, b) = (150.0, 600.0);
    let (fa, fb) = (f(a)?, f(b)?);
    if fa.signum() == fb.signum() {
        anyhow::bail!(
            "no Isp in [{a}, {b}] s gives {target_s} s at l = {length_m} m (Delta T_mg - target: {fa:.1} s, {fb:.1} s)"
        );
    }
    brent(f, a, b, fa, fb, 1e-3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_a_cubic_root() {
        let f = |x: f64| Ok(x * x * x - 2.0 * x - 5.0);
        let r = brent(f, 2.0, 3.0, -1.0, 16.0, 1e-12).unwrap();
        // The classic root 2.0945514815423265 (Wallis).
        assert!((r - 2.094_551_481_542_326_5).abs() < 1e-11, "{r}");
    }
}
