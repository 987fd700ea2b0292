//! The right-hand side: the fixed inputs of one flight ([`Context`]), everything known at one
//! instant ([`Point`]), and the public [`FlightRhs`] for benchmarks.

use std::cell::Cell;
use std::f64::consts::PI;
use std::marker::PhantomData;

use nalgebra::{Rotation3, Vector3};
use ode::OdeSystem;

use super::layout::{Cartesian, Decoded, Layout, Spherical};
use super::model::{FlightModel, Formulation};
use super::vehicle::{Launch, StageTimes, Vehicle};
use crate::earth::Earth;
use crate::eom::{self, AeroForce, Forces, STATE_DIM, State};
use crate::error::DynamicsError;
use crate::frames::{self, Dcm};
use crate::models::{AeroModel, Guidance, GuidanceInput, Phase};
use atmosphere::Atmosphere;

/// One segment of the integration: a phase with the aerodynamics on or off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Segment {
    pub(super) phase: Phase,
    pub(super) aero_on: bool,
    /// Past apogee: the ogive falls back into the atmosphere. srocket assumes it weathervanes
    /// (zero incidence, drag only): the ascent attitude law means nothing for a re-entering
    /// payload module, and holding it would fly the ogive tail-first at alpha ~ 180 deg, far
    /// outside any aerodynamic table.
    pub(super) descent: bool,
    /// On the launch rail: the motion is constrained along it and the body x axis lies along it.
    pub(super) on_rail: bool,
    /// The open parachute (an index into the vehicle's recovery list): its drag replaces the
    /// vehicle's aerodynamics (see [`super::recovery`]).
    pub(super) parachute: Option<u8>,
    /// The stack that flies (0: the whole vehicle; see [`Vehicle::stack`]).
    pub(super) stack: u8,
}

impl Segment {
    /// A segment off the rail without a parachute.
    pub(super) fn free(phase: Phase, aero_on: bool, descent: bool) -> Self {
        Self {
            phase,
            aero_on,
            descent,
            on_rail: false,
            parachute: None,
            stack: 0,
        }
    }
}

/// The launch rail, fixed to the Earth: its foot and its direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Rail {
    /// Position of the vehicle at t = 0, ECEF, m.
    pub(super) start_ecef_m: Vector3<f64>,
    /// Unit vector along the rail (launch elevation and heading), ECEF.
    pub(super) direction_ecef: Vector3<f64>,
    /// Length to travel before the vehicle is free, m.
    pub(super) length_m: f64,
    /// Body attitude on the rail, BA from ECEF: x along the rail.
    pub(super) dcm_ba_from_ecef: Dcm,
}

/// Everything the right-hand side and the samples need at one instant.
pub(super) struct Point {
    pub(super) state: Decoded,
    pub(super) r_eci_m: Vector3<f64>,
    pub(super) v_eci_m_s: Vector3<f64>,
    /// Velocity relative to the air, ECEF, m/s (the relative velocity less the wind).
    pub(super) v_air_ecef_m_s: Vector3<f64>,
    pub(super) dcm_ba_from_eci: Dcm,
    pub(super) thrust_n: f64,
    pub(super) forces: Forces,
}

/// The fixed inputs of one flight, in the layout `L`.
pub(super) struct Context<'a, L> {
    pub(super) earth: &'a Earth,
    pub(super) atmosphere: &'a dyn Atmosphere,
    pub(super) vehicle: &'a Vehicle,
    guidance: &'a dyn Guidance,
    pub(super) model: &'a FlightModel,
    theta_g0_rad: f64,
    pub(super) dcm_li_from_eci: Dcm,
    /// The last burnout, s (the end of the powered flight).
    pub(super) burn_time_s: f64,
    /// When each stage ignites, burns out and separates from the one below.
    pub(super) schedule: Vec<StageTimes>,
    /// The launch rail, if it has a length.
    pub(super) rail: Option<Rail>,
    pub(super) lookups: Cell<u64>,
    pub(super) clamped: Cell<u64>,
    /// The clamped look-ups by phase and edge.
    pub(super) clamp_tallies: Cell<super::clamps::ClampTallies>,
    layout: PhantomData<L>,
}

/// Checks every input of a flight but the recording, in the order of the error reports: the
/// Earth and the layout's limits on it, the vehicle, the launch, the layout's limits on the
/// launch, the model.
pub(super) fn validate<L: Layout>(
    earth: &Earth,
    launch: &Launch,
    vehicle: &Vehicle,
    model: &FlightModel,
) -> Result<(), DynamicsError> {
    earth.validate()?;
    L::check_earth(earth)?;
    vehicle.validate()?;
    launch.validate()?;
    L::check_launch(launch)?;
    model.validate()
}

impl<'a, L: Layout> Context<'a, L> {
    pub(super) fn new(
        earth: &'a Earth,
        atmosphere: &'a dyn Atmosphere,
        launch: &Launch,
        vehicle: &'a Vehicle,
        guidance: &'a dyn Guidance,
        model: &'a FlightModel,
    ) -> Self {
        let theta_g0 = launch.epoch.gmst_rad();
        let schedule = vehicle.schedule();
        Context {
            earth,
            atmosphere,
            vehicle,
            guidance,
            model,
            // at the start (t = 0 of the flight's clock): GMST(epoch) + omega_E time_s
            theta_g0_rad: launch.theta_g_start_rad(earth),
            dcm_li_from_eci: frames::dcm_li_from_eci(
                launch.latitude_rad,
                launch.longitude_rad + theta_g0,
            ),
            burn_time_s: schedule.last().map_or(0.0, |s| s.burnout_s),
            schedule,
            rail: (launch.rail_length_m > 0.0).then(|| Self::rail(earth, launch)),
            lookups: Cell::new(0),
            clamped: Cell::new(0),
            clamp_tallies: Cell::new(Default::default()),
            layout: PhantomData,
        }
    }

    /// The rail of `launch`: from the initial position along the launch elevation and heading.
    fn rail(earth: &Earth, launch: &Launch) -> Rail {
        let unit_speed = Launch {
            speed_m_s: 1.0,
            ..*launch
        };
        let d = L::decode(&L::initial_state(earth, &unit_speed, 1.0));
        let direction = d.v_rel_ecef_m_s.normalize();
        Rail {
            start_ecef_m: d.r_ecef_m,
            direction_ecef: direction,
            length_m: launch.rail_length_m,
            dcm_ba_from_ecef: Rotation3::rotation_between(&direction, &Vector3::x())
                .unwrap_or_else(|| Rotation3::from_axis_angle(&Vector3::z_axis(), PI)),
        }
    }

    /// Distance travelled along the rail, m (0 without a rail).
    pub(super) fn rail_travel_m(&self, y: &State) -> f64 {
        self.rail.map_or(0.0, |rail| {
            (L::decode(y).r_ecef_m - rail.start_ecef_m).dot(&rail.direction_ecef)
        })
    }

    /// Speed along the rail, m/s (0 without a rail).
    pub(super) fn rail_speed_m_s(&self, y: &State) -> f64 {
        self.rail.map_or(0.0, |rail| {
            L::decode(y).v_rel_ecef_m_s.dot(&rail.direction_ecef)
        })
    }

    /// The state at t = 0 from the launch conditions (Table 4), in the layout `L`.
    pub(super) fn initial_state(&self, launch: &Launch) -> State {
        L::initial_state(self.earth, launch, self.vehicle.liftoff_mass_kg)
    }

    /// The aerodynamics of the segment's stack in its phase.
    pub(super) fn model_of(&self, seg: Segment) -> &dyn AeroModel {
        let stack = self.vehicle.stack(usize::from(seg.stack));
        match seg.phase {
            Phase::Powered => stack.aero_powered,
            Phase::Coast => stack.aero_coast,
        }
    }

    pub(super) fn altitude_m(&self, y: &State) -> f64 {
        L::altitude_m(self.earth, y)
    }

    /// Dynamic pressure rho v^2 / 2 (eq. 31) on the air-relative speed, Pa.
    pub(super) fn dynamic_pressure_pa(&self, y: &State) -> f64 {
        let rho = self.atmosphere.properties(self.altitude_m(y)).density_kg_m3;
        let v = if self.model.wind.0.is_none() {
            L::speed_m_s(y)
        } else {
            self.air_velocity(&L::decode(y)).norm()
        };
        0.5 * rho * v * v
    }

    /// Velocity relative to the air at a decoded state, ECEF, m/s: the Earth-relative velocity
    /// less the wind there ([`crate::wind`]); the Earth-relative velocity itself without a wind.
    pub(super) fn air_velocity(&self, state: &Decoded) -> Vector3<f64> {
        if self.model.wind.0.is_none() {
            return state.v_rel_ecef_m_s;
        }
        let altitude_m = state.altitude_m(self.earth);
        match self.model.wind.ecef_m_s(&state.r_ecef_m, altitude_m) {
            Some(w) => state.v_rel_ecef_m_s - w,
            None => state.v_rel_ecef_m_s,
        }
    }

    pub(super) fn point(&self, seg: Segment, t_s: f64, y: &State, count: bool) -> Point {
        self.point_with(seg, t_s, y, count, true)
    }

    /// The point without the table look-up: its aerodynamic force carries the flow (Q, Mach,
    /// Reynolds, alpha, beta) and no force, for quantities of the flow alone (Q alpha_tot).
    pub(super) fn point_flow(&self, seg: Segment, t_s: f64, y: &State) -> Point {
        self.point_with(seg, t_s, y, false, false)
    }

    fn point_with(&self, seg: Segment, t_s: f64, y: &State, count: bool, lookup: bool) -> Point {
        let state = L::decode(y);
        let (r, v) = (state.r_ecef_m, state.v_rel_ecef_m_s);
        let theta_g = eom::theta_g_rad(self.earth, self.theta_g0_rad, t_s);
        let dcm_ecef_from_eci = frames::dcm_ecef_from_eci(theta_g);
        let (r_eci, v_eci) = eom::eci_from_ecef(self.earth, theta_g, &r, &v);
        let v_air = self.air_velocity(&state);
        let input = GuidanceInput {
            t_s,
            phase: seg.phase,
            burn_time_s: self.burn_time_s,
            r_eci_m: r_eci,
            v_eci_m_s: v_eci,
            r_ecef_m: r,
            v_rel_ecef_m_s: v,
            v_air_ecef_m_s: v_air,
            spherical: state.spherical.clone(),
            dcm_ecef_from_eci,
        };
        let mut dcm_ba_from_eci = self.guidance.attitude(&input);
        let mut dcm_ba_from_ecef = dcm_ba_from_eci * dcm_ecef_from_eci.inverse();
        if let (true, Some(rail)) = (seg.on_rail, self.rail) {
            // On the rail the vehicle lies along it, whatever the law commands.
            dcm_ba_from_ecef = rail.dcm_ba_from_ecef;
            dcm_ba_from_eci = rail.dcm_ba_from_ecef * dcm_ecef_from_eci;
        } else if (seg.descent || seg.parachute.is_some()) && seg.aero_on && v_air.norm() > 0.0 {
            // Weathervaning re-entry: body x along the air-relative velocity.
            if let Some(q) = Rotation3::rotation_between(&v_air.normalize(), &Vector3::x()) {
                dcm_ba_from_ecef = q;
                dcm_ba_from_eci = q * dcm_ecef_from_eci;
            }
        }
        let (thrust_n, mdot) = match seg.phase {
            Phase::Powered => {
                let k = usize::from(seg.stack);
                // the stage's own clock starts at its ignition (0 for the first stage)
                (self.vehicle.stack(k).motor)
                    .thrust_and_mass_flow(t_s - self.schedule[k].ignition_s)
            }
            Phase::Coast => (0.0, 0.0),
        };
        let thrust_ecef = if thrust_n != 0.0 {
            thrust_n * (dcm_ba_from_ecef.inverse() * Vector3::x())
        } else {
            Vector3::zeros()
        };
        let aero = if seg.aero_on {
            let model = self.model_of(seg);
            if let Some(chute) = seg.parachute {
                let props = self.atmosphere.properties(state.altitude_m(self.earth));
                self.parachute_force(chute, &props, &v_air)
            } else if model.reference_area_m2() > 0.0 && !lookup {
                let props = self.atmosphere.properties(state.altitude_m(self.earth));
                eom::aero_flow(model, &props, &v_air, &dcm_ba_from_ecef)
                    .map_or_else(AeroForce::default, |f| f.without_force())
            } else if model.reference_area_m2() > 0.0 {
                let props = self.atmosphere.properties(state.altitude_m(self.earth));
                let a = eom::aero_force(model, &props, &v_air, &dcm_ba_from_ecef);
                if count {
                    self.lookups.set(self.lookups.get() + 1);
                    if a.clamped {
                        self.clamped.set(self.clamped.get() + 1);
                        self.tally_clamp(model, seg.phase, t_s, &a);
                    }
                }
                a
            } else {
                AeroForce::default()
            }
        } else {
            AeroForce::default()
        };
        Point {
            state,
            r_eci_m: r_eci,
            v_eci_m_s: v_eci,
            v_air_ecef_m_s: v_air,
            dcm_ba_from_eci,
            thrust_n,
            forces: Forces {
                thrust_ecef_n: thrust_ecef,
                aero,
                dcm_ba_from_ecef,
                mass_flow_kg_s: mdot,
            },
        }
    }

    pub(super) fn derivative(&self, seg: Segment, t_s: f64, y: &State) -> State {
        let p = self.point(seg, t_s, y, true);
        let dy = L::derivative(self.earth, y, &p.state, &p.forces);
        match (seg.on_rail, self.rail) {
            (true, Some(rail)) => L::along_rail(y, dy, &rail.direction_ecef),
            _ => dy,
        }
    }

    /// Counts a clamped look-up at each edge it was held at (the clamp report).
    fn tally_clamp(&self, model: &dyn AeroModel, phase: Phase, t_s: f64, a: &AeroForce) {
        let edges = model.clamp_edges(a.mach, a.reynolds, a.alpha_rad, a.beta_rad);
        let mut tallies = self.clamp_tallies.get();
        let row = match phase {
            Phase::Powered => 0,
            Phase::Coast => 1,
        };
        for edge in edges.iter() {
            tallies[row][edge.index()].add(t_s);
        }
        self.clamp_tallies.set(tallies);
    }

    /// The drag of the open parachute `chute` at the air-relative velocity `v_air_ecef_m_s`, as an
    /// aerodynamic force: `Q (C_D S)` against the velocity, no lift. Its drag coefficient is
    /// given on the coast model's reference area (on 1 m^2 if that has none), so that the
    /// recorded C_D stays comparable with the vehicle's.
    fn parachute_force(
        &self,
        chute: u8,
        props: &atmosphere::Properties,
        v_air_ecef_m_s: &Vector3<f64>,
    ) -> AeroForce {
        let speed = v_air_ecef_m_s.norm();
        let cd_area_m2 = self.vehicle.recovery[usize::from(chute)].cd_area_m2;
        if speed == 0.0 {
            return AeroForce::default();
        }
        let coast = self.vehicle.final_coast_aero();
        let s_ref = coast.reference_area_m2();
        let s_ref = if s_ref > 0.0 { s_ref } else { 1.0 };
        let q_pa = 0.5 * props.density_kg_m3 * speed * speed;
        let drag_n = q_pa * cd_area_m2;
        AeroForce {
            dynamic_pressure_pa: q_pa,
            mach: speed / props.speed_of_sound_m_s,
            reynolds: props.density_kg_m3 * speed * coast.reference_length_m()
                / props.dynamic_viscosity_pa_s,
            coefficients: aero::WindCoefficients {
                cd: cd_area_m2 / s_ref,
                ..Default::default()
            },
            drag_n,
            force_ecef_n: -drag_n / speed * v_air_ecef_m_s,
            ..AeroForce::default()
        }
    }

    /// Q alpha_tot (Pa deg) at a state (eq. 31-32).
    pub(super) fn q_alpha_total(&self, seg: Segment, t_s: f64, y: &State) -> f64 {
        let p = self.point_flow(seg, t_s, y);
        let a = &p.forces.aero;
        a.dynamic_pressure_pa * alpha_total_rad(a.alpha_rad, a.beta_rad).to_degrees()
    }

    /// Drag diagnostic Q S C_D / m with the segment's phase model, whatever the ceiling.
    pub(super) fn drag_diagnostic(&self, seg: Segment, t_s: f64, y: &State) -> f64 {
        let p = self.point(
            Segment {
                aero_on: false,
                ..seg
            },
            t_s,
            y,
            false,
        );
        self.aero_always(seg, &p).0.drag_n / p.state.mass_kg
    }

    /// The phase model's aerodynamics at a point whether or not they are applied, and the
    /// atmosphere there.
    pub(super) fn aero_always(
        &self,
        seg: Segment,
        p: &Point,
    ) -> (AeroForce, atmosphere::Properties) {
        let props = self.atmosphere.properties(p.state.altitude_m(self.earth));
        let a = match seg.parachute {
            Some(chute) => self.parachute_force(chute, &props, &p.v_air_ecef_m_s),
            None => eom::aero_force(
                self.model_of(seg),
                &props,
                &p.v_air_ecef_m_s,
                &p.forces.dcm_ba_from_ecef,
            ),
        };
        (a, props)
    }
}

/// Total angle of attack arccos(cos alpha cos beta) (eq. 32), rad.
pub(super) fn alpha_total_rad(alpha_rad: f64, beta_rad: f64) -> f64 {
    (alpha_rad.cos() * beta_rad.cos()).clamp(-1.0, 1.0).acos()
}

/// The right-hand side of one segment, borrowed from the flight's context.
pub(super) struct Rhs<'c, 'a, L> {
    pub(super) ctx: &'c Context<'a, L>,
    pub(super) seg: Segment,
}

impl<L: Layout> OdeSystem<STATE_DIM> for Rhs<'_, '_, L> {
    fn rhs(&mut self, t: f64, y: &State) -> State {
        self.ctx.derivative(self.seg, t, y)
    }
}

/// The context in the layout the model's formulation chose.
enum AnyContext<'a> {
    Cartesian(Context<'a, Cartesian>),
    Spherical(Context<'a, Spherical>),
}

/// The right-hand side that [`fly`](super::fly) integrates in one phase, for benchmarks and for
/// callers that drive the `ode` integrator themselves. The state layout is the formulation's
/// (see [`super::layout`]), chosen when it is built.
pub struct FlightRhs<'a> {
    ctx: AnyContext<'a>,
    seg: Segment,
    y0: State,
}

impl std::fmt::Debug for FlightRhs<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlightRhs")
            .field("phase", &self.seg.phase)
            .field("aero_on", &self.seg.aero_on)
            .finish_non_exhaustive()
    }
}

impl<'a> FlightRhs<'a> {
    /// The right-hand side of `phase` with the aerodynamic forces on (see
    /// [`FlightRhs::with_aero`]), for the flight that [`fly`](super::fly) would fly with these
    /// inputs (validated the same way).
    pub fn new(
        earth: &'a Earth,
        atmosphere: &'a dyn Atmosphere,
        launch: &Launch,
        vehicle: &'a Vehicle,
        guidance: &'a dyn Guidance,
        model: &'a FlightModel,
        phase: Phase,
    ) -> Result<Self, DynamicsError> {
        let (ctx, y0) = match model.formulation {
            Formulation::Cartesian => {
                validate::<Cartesian>(earth, launch, vehicle, model)?;
                let c = Context::new(earth, atmosphere, launch, vehicle, guidance, model);
                let y0 = c.initial_state(launch);
                (AnyContext::Cartesian(c), y0)
            }
            Formulation::Spherical => {
                validate::<Spherical>(earth, launch, vehicle, model)?;
                let c = Context::new(earth, atmosphere, launch, vehicle, guidance, model);
                let y0 = c.initial_state(launch);
                (AnyContext::Spherical(c), y0)
            }
        };
        Ok(Self {
            ctx,
            seg: Segment::free(phase, true, false),
            y0,
        })
    }

    /// The same with the aerodynamic forces switched on or off (off above the ceiling).
    pub fn with_aero(mut self, aero_on: bool) -> Self {
        self.seg.aero_on = aero_on;
        self
    }

    /// The state at liftoff.
    pub fn initial_state(&self) -> State {
        self.y0
    }
}

impl OdeSystem<STATE_DIM> for FlightRhs<'_> {
    fn rhs(&mut self, t: f64, y: &State) -> State {
        match &self.ctx {
            AnyContext::Cartesian(c) => c.derivative(self.seg, t, y),
            AnyContext::Spherical(c) => c.derivative(self.seg, t, y),
        }
    }
}
