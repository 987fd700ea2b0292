//! `summary.json`: one schema for `srocket run` and `srocket fly`.
//!
//! Top level: `schema_version`, `srocket_version`, `command` ("run" or "fly"), `mission`,
//! `mission_file`, `mission_text`, `guidance`, `specific_impulse_s` (sized vehicles), `sun`
//! (sun-pointing guidance), `timing`, and then `flight` (fly: the flight) or `search` (run: the
//! optima, each with its flight, the unmet targets and the grid; with `design.target_probability`
//! also `robust`: both optima side by side, the probability, the nominal optimum's under the
//! same draws and the names of each robust optimum's `files`). A flight is always the same
//! object: `name`, `sizing`, `summary` (headline numbers, angles in degrees), `impact` and
//! `events` (empty where only the headline numbers were kept).

use dynamics::flight::{EventKind, Flight, FlightEvent, Summary};
use serde::Serialize;

use crate::search::{ActiveConstraint, Evaluation, NoOptimum, Optimum, SearchContext};

/// The version of this schema; it changes when a key changes meaning or goes away.
pub const SCHEMA_VERSION: u32 = 1;

/// The whole file.
#[derive(Debug, Serialize)]
pub struct SummaryFile<'a> {
    /// [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// srocket's version.
    pub srocket_version: &'static str,
    /// "run" or "fly".
    pub command: &'static str,
    /// Mission name.
    pub mission: &'a str,
    /// Mission file as given.
    pub mission_file: String,
    /// Mission text.
    pub mission_text: &'a str,
    /// Guidance law.
    pub guidance: &'static str,
    /// Specific impulse of a sized vehicle, s.
    pub specific_impulse_s: Option<f64>,
    /// Where the sun sits relative to the attitude (sun-pointing guidance).
    pub sun: Option<guidance::SunPointingReport>,
    /// Wall-clock timing.
    pub timing: Timing,
    /// `fly`: the flight.
    pub flight: Option<FlightJson>,
    /// `run`: the design search.
    pub search: Option<SearchJson>,
    /// `run` with `design.target_probability`: the robust design search's section, as
    /// `crate::robust::report::RobustJson` serialises it (the run command fills it, so that
    /// this schema does not depend on the search that uses it: no module circle).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub robust: Option<serde_json::Value>,
}

impl<'a> SummaryFile<'a> {
    /// The common part for a command on `ctx`.
    pub fn new(command: &'static str, ctx: &'a SearchContext, timing: Timing) -> Self {
        let sized = matches!(ctx.mission.vehicle, crate::mission::VehicleSpec::Sized(_));
        Self {
            schema_version: SCHEMA_VERSION,
            srocket_version: env!("CARGO_PKG_VERSION"),
            command,
            mission: &ctx.mission.name,
            mission_file: ctx.mission.path.display().to_string(),
            mission_text: &ctx.mission.text,
            guidance: ctx.mission.guidance.name(),
            specific_impulse_s: sized.then_some(ctx.coefficients().specific_impulse_s),
            sun: ctx.problem.scenario.guidance.sun_pointing_report().copied(),
            timing,
            flight: None,
            search: None,
            robust: None,
        }
    }

    /// The file as pretty-printed JSON.
    pub fn to_json(&self) -> serde_json::Result<String> {
        serde_json::to_string_pretty(self)
    }
}

/// Wall-clock time of the phases of a command, s (absent phases 0).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct Timing {
    /// Sweeping the grid (run).
    pub sweep_s: f64,
    /// Refining the optima (run).
    pub refinement_s: f64,
    /// Flying (fly).
    pub flight_s: f64,
    /// Writing the outputs.
    pub output_s: f64,
    /// Everything.
    pub total_s: f64,
}

/// A flight's headline numbers (angles in degrees).
#[derive(Debug, Clone, Serialize)]
pub struct FlightSummaryJson {
    /// Time above the microgravity altitude with the engine off, s.
    pub microgravity_s: f64,
    /// Apogee altitude, m.
    pub apogee_altitude_m: f64,
    /// Time of apogee, s.
    pub apogee_time_s: f64,
    /// Burnout time, s.
    pub burnout_time_s: f64,
    /// Burnout altitude, m.
    pub burnout_altitude_m: f64,
    /// Burnout relative speed, m/s.
    pub burnout_speed_m_s: f64,
    /// Burnout flight-path angle, deg.
    pub burnout_gamma_deg: f64,
    /// Maximum dynamic pressure of the ascent, Pa.
    pub max_q_pa: f64,
    /// Its time, s.
    pub max_q_time_s: f64,
    /// Maximum Q alpha_tot of the ascent, Pa deg.
    pub max_q_alpha_total_pa_deg: f64,
    /// Its time, s.
    pub max_q_alpha_total_time_s: f64,
    /// Maximum dynamic pressure of the descent in the atmosphere, Pa (null: the flight ended
    /// before).
    pub max_q_descent_pa: Option<f64>,
    /// Its time, s.
    pub max_q_descent_time_s: Option<f64>,
    /// Largest drag deceleration in the microgravity window (diagnostic), m/s^2.
    pub max_microgravity_drag_m_s2: f64,
    /// Aerodynamic look-ups clamped to a table edge.
    pub clamped_lookups: u64,
    /// Aerodynamic look-ups.
    pub lookups: u64,
    /// Time of the last state, s.
    pub end_time_s: f64,
    /// Time of the rail exit, s (null without a rail).
    pub rail_exit_time_s: Option<f64>,
    /// Speed at the rail exit, m/s.
    pub rail_exit_speed_m_s: Option<f64>,
    /// Downward speed at impact under an open parachute, m/s (null without one).
    pub descent_rate_m_s: Option<f64>,
    /// The clamped look-ups by phase and table edge (only those that happened).
    pub clamped: Vec<ClampJson>,
}

/// What a clamp at `edge` means for the flight, in words.
pub fn clamp_meaning(edge: aero::Edge) -> &'static str {
    use aero::Edge;
    match edge {
        Edge::MachBelow => {
            "harmless: slow flight (near the pad, at apogee or under a canopy), where the dynamic pressure is small"
        }
        Edge::MachAbove => {
            "matters: the drag is held at the table's last Mach number; extend `aero.mach`"
        }
        Edge::ReynoldsBelow | Edge::ReynoldsAbove => {
            "minor: only the skin friction is held at the table's Reynolds edge; extend `aero.reynolds`"
        }
        Edge::AlphaAbove => {
            "matters: the forces are held at the table's largest angle of attack; extend `aero.alpha_deg`"
        }
        Edge::BetaAbove => {
            "matters: the forces are held at the table's largest sideslip; extend `aero.beta_deg`"
        }
    }
}

/// The clamped look-ups at one table edge in one phase.
#[derive(Debug, Clone, Serialize)]
pub struct ClampJson {
    /// "powered" or "coast".
    pub phase: &'static str,
    /// The edge: mach_below, mach_above, reynolds_below, reynolds_above, alpha_above,
    /// beta_above.
    pub edge: &'static str,
    /// Look-ups held there.
    pub lookups: u64,
    /// Time of the first, s.
    pub first_time_s: f64,
    /// Time of the last, s.
    pub last_time_s: f64,
    /// What it means for the flight.
    pub meaning: &'static str,
}

impl ClampJson {
    /// The non-empty tallies of a summary.
    fn of(tallies: &dynamics::flight::ClampTallies) -> Vec<Self> {
        let mut out = Vec::new();
        for (phase, row) in ["powered", "coast"].into_iter().zip(tallies) {
            for edge in aero::Edge::ALL {
                let c = &row[edge.index()];
                if c.lookups > 0 {
                    out.push(Self {
                        phase,
                        edge: edge.name(),
                        lookups: c.lookups,
                        first_time_s: c.first_time_s,
                        last_time_s: c.last_time_s,
                        meaning: clamp_meaning(edge),
                    });
                }
            }
        }
        out
    }
}

impl From<&Summary> for FlightSummaryJson {
    fn from(s: &Summary) -> Self {
        Self {
            microgravity_s: s.microgravity_s,
            apogee_altitude_m: s.apogee_altitude_m,
            apogee_time_s: s.apogee_time_s,
            burnout_time_s: s.burnout_time_s,
            burnout_altitude_m: s.burnout_altitude_m,
            burnout_speed_m_s: s.burnout_speed_m_s,
            burnout_gamma_deg: s.burnout_gamma_rad.to_degrees(),
            max_q_pa: s.max_q_pa,
            max_q_time_s: s.max_q_time_s,
            max_q_alpha_total_pa_deg: s.max_q_alpha_total_pa_deg,
            max_q_alpha_total_time_s: s.max_q_alpha_total_time_s,
            max_q_descent_pa: s.max_q_descent_pa,
            max_q_descent_time_s: s.max_q_descent_time_s,
            max_microgravity_drag_m_s2: s.max_microgravity_drag_m_s2,
            clamped_lookups: s.clamped_lookups,
            lookups: s.lookups,
            end_time_s: s.end_time_s,
            rail_exit_time_s: s.rail_exit_time_s,
            rail_exit_speed_m_s: s.rail_exit_speed_m_s,
            descent_rate_m_s: s.descent_rate_m_s,
            clamped: ClampJson::of(&s.clamp_tallies),
        }
    }
}

/// A parachute that opened.
#[derive(Debug, Clone, Serialize)]
pub struct ParachuteJson {
    /// Its name in the mission.
    pub name: String,
    /// Opening time, s.
    pub time_s: f64,
    /// Opening altitude, m.
    pub altitude_m: f64,
    /// Speed at opening, m/s.
    pub speed_m_s: f64,
    /// Dynamic pressure at opening, Pa.
    pub dynamic_pressure_pa: f64,
}

impl ParachuteJson {
    /// The parachutes that opened in `flight`, named from the vehicle's list `names`.
    pub fn of_flight(flight: &Flight, names: &[String]) -> Vec<Self> {
        flight
            .events
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::ParachuteOpen { parachute } => Some(Self {
                    name: names
                        .get(usize::from(parachute))
                        .cloned()
                        .unwrap_or_else(|| format!("parachute {}", parachute + 1)),
                    time_s: e.sample.t_s,
                    altitude_m: e.sample.altitude_m,
                    speed_m_s: e.sample.speed_m_s,
                    dynamic_pressure_pa: e.sample.dynamic_pressure_pa,
                }),
                _ => None,
            })
            .collect()
    }
}

/// Where the flight came down (a ballistic body without parachute).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ImpactJson {
    /// Time, s.
    pub time_s: Option<f64>,
    /// Latitude, deg.
    pub latitude_deg: f64,
    /// Longitude, deg.
    pub longitude_deg: f64,
    /// Great-circle range from the launch site, km.
    pub range_km: f64,
    /// Initial great-circle bearing from the launch site, deg clockwise from north (0..360).
    pub bearing_deg: f64,
}

impl ImpactJson {
    /// The impact at (`lat_rad`, `lon_rad`), its range and bearing from `ctx`'s launch site.
    pub fn at(ctx: &SearchContext, time_s: Option<f64>, lat_rad: f64, lon_rad: f64) -> Self {
        let l = &ctx.mission.launch;
        let (range_m, bearing_rad) = ctx
            .problem
            .scenario
            .earth
            .surface_range_bearing((l.latitude_rad, l.longitude_rad), (lat_rad, lon_rad));
        Self {
            time_s,
            latitude_deg: lat_rad.to_degrees(),
            longitude_deg: lon_rad.to_degrees(),
            range_km: range_m / 1e3,
            bearing_deg: bearing_rad.to_degrees(),
        }
    }
}

/// One located event.
#[derive(Debug, Clone, Serialize)]
pub struct EventJson {
    /// What happened.
    pub event: EventKind,
    /// Time, s.
    pub t_s: f64,
    /// Altitude, m.
    pub altitude_m: f64,
    /// Relative speed, m/s.
    pub speed_m_s: f64,
    /// Latitude, deg.
    pub latitude_deg: f64,
    /// Longitude, deg.
    pub longitude_deg: f64,
    /// The stage of a stage event (`stage_burnout`, `separation`, `ignition`), from 1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage: Option<u8>,
}

impl From<&FlightEvent> for EventJson {
    fn from(e: &FlightEvent) -> Self {
        Self {
            stage: e.kind.stage(),
            event: e.kind,
            t_s: e.sample.t_s,
            altitude_m: e.sample.altitude_m,
            speed_m_s: e.sample.speed_m_s,
            latitude_deg: e.sample.latitude_rad.to_degrees(),
            longitude_deg: e.sample.longitude_rad.to_degrees(),
        }
    }
}

/// One flight.
#[derive(Debug, Clone, Serialize)]
pub struct FlightJson {
    /// The flight's name (the stem of its files).
    pub name: String,
    /// The sizing of a sized vehicle.
    pub sizing: Option<sizing::SizedRocket>,
    /// Headline numbers.
    pub summary: FlightSummaryJson,
    /// The impact point, if the flight reached the ground.
    pub impact: Option<ImpactJson>,
    /// Located events in time order (empty where only the headline numbers were kept).
    pub events: Vec<EventJson>,
    /// The parachutes that opened, in time order.
    pub recovery: Vec<ParachuteJson>,
    /// The spent stages of a staged vehicle, each flown from its separation to its impact.
    pub spent_stages: Vec<SpentStageJson>,
}

/// A spent stage: where it separated and where it came down.
#[derive(Debug, Clone, Serialize)]
pub struct SpentStageJson {
    /// The stage, from 1.
    pub stage: u8,
    /// Its name.
    pub name: String,
    /// Mass after the separation, kg.
    pub mass_kg: f64,
    /// The drag it falls with: C_D on `reference_area_m2`.
    pub cd: f64,
    /// Reference area of `cd`, m^2.
    pub reference_area_m2: f64,
    /// The separation, s.
    pub separation_time_s: f64,
    /// Altitude at the separation, m.
    pub separation_altitude_m: f64,
    /// Speed at the separation, m/s.
    pub separation_speed_m_s: f64,
    /// Its highest altitude, m.
    pub apogee_altitude_m: f64,
    /// Where it came down.
    pub impact: Option<ImpactJson>,
}

impl SpentStageJson {
    /// The spent stage `s`, its impact range from `ctx`'s launch site.
    pub fn of(ctx: &SearchContext, s: &crate::search::SpentFlight) -> Self {
        let first = s.flight.events.first().map(|e| e.sample);
        Self {
            stage: s.stage,
            name: s.name.clone(),
            mass_kg: first.map_or(f64::NAN, |e| e.mass_kg),
            cd: s.cd,
            reference_area_m2: s.reference_area_m2,
            separation_time_s: first.map_or(f64::NAN, |e| e.t_s),
            separation_altitude_m: first.map_or(f64::NAN, |e| e.altitude_m),
            separation_speed_m_s: first.map_or(f64::NAN, |e| e.speed_m_s),
            apogee_altitude_m: s.flight.summary.apogee_altitude_m,
            impact: impact_of(ctx, &s.flight),
        }
    }
}

/// The impact event of `flight`, if it has one.
fn impact_of(ctx: &SearchContext, flight: &Flight) -> Option<ImpactJson> {
    (flight.events.iter())
        .find(|e| e.kind == EventKind::Impact)
        .map(|e| {
            let s = &e.sample;
            ImpactJson::at(ctx, Some(s.t_s), s.latitude_rad, s.longitude_rad)
        })
}

impl FlightJson {
    /// A flown flight with its events; the impact range from `ctx`'s Earth and launch site.
    pub fn of_flight(
        ctx: &SearchContext,
        name: &str,
        sized: Option<&sizing::SizedRocket>,
        flight: &Flight,
    ) -> Self {
        let impact = impact_of(ctx, flight);
        Self {
            name: name.to_string(),
            sizing: sized.cloned(),
            summary: (&flight.summary).into(),
            impact,
            events: flight.events.iter().map(EventJson::from).collect(),
            recovery: ParachuteJson::of_flight(flight, &ctx.parachute_names()),
            spent_stages: Vec::new(),
        }
    }

    /// A design-search evaluation (headline numbers and impact only).
    pub fn of_evaluation(name: String, e: &Evaluation) -> Self {
        let impact = e.impact_latitude_deg.is_finite().then_some(ImpactJson {
            time_s: None,
            latitude_deg: e.impact_latitude_deg,
            longitude_deg: e.impact_longitude_deg,
            range_km: e.impact_range_km,
            bearing_deg: e.impact_bearing_deg,
        });
        Self {
            name,
            sizing: None,
            summary: (&e.summary).into(),
            impact,
            events: Vec::new(),
            recovery: Vec::new(),
            spent_stages: Vec::new(),
        }
    }
}

/// A refined optimum.
#[derive(Debug, Clone, Serialize)]
pub struct OptimumJson {
    /// m_U, kg.
    pub payload_kg: f64,
    /// Delta T_mg target, s.
    pub target_s: f64,
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// l/d.
    pub slenderness: f64,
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
    /// The active constraint.
    pub active: ActiveConstraint,
    /// Flights the refinement flew.
    pub refinement_flights: usize,
    /// Q alpha_tot below the structural limit.
    pub structurally_ok: bool,
    /// The optimum flown to impact.
    pub flight: FlightJson,
}

impl OptimumJson {
    /// The entry of an optimum; its flight is named as its files.
    pub fn new(o: &Optimum, name: String) -> Self {
        let e = &o.evaluation;
        Self {
            payload_kg: o.payload_kg,
            target_s: o.target_s,
            length_m: o.length_m,
            diameter_m: o.diameter_m,
            slenderness: o.slenderness,
            volume_m3: e.volume_m3,
            liftoff_mass_kg: e.liftoff_mass_kg,
            propellant_kg: e.propellant_kg,
            thrust_n: e.thrust_n,
            burn_time_s: e.burn_time_s,
            active: o.active,
            refinement_flights: o.refinement_flights,
            structurally_ok: o.structurally_ok,
            flight: FlightJson::of_evaluation(name, e),
        }
    }
}

/// A grid point that could not be sized or flown.
#[derive(Debug, Clone, Serialize)]
pub struct GridFailureJson {
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// m_U, kg.
    pub payload_kg: f64,
    /// Why.
    pub reason: String,
}

/// The design search of a run.
#[derive(Debug, Clone, Serialize)]
pub struct SearchJson {
    /// The optima.
    pub optima: Vec<OptimumJson>,
    /// Targets that no configuration meets.
    pub unmet: Vec<NoOptimum>,
    /// Grid points flown.
    pub grid_flights: usize,
    /// Grid points that could not be sized or flown.
    pub grid_failures: Vec<GridFailureJson>,
    /// Flights in all.
    pub total_flights: usize,
}
