//! The state layout, chosen once per flight: [`Cartesian`] (ECEF position, Earth-relative
//! velocity, mass) or [`Spherical`] (eq. 22's variables, mass). Each flight is flown by code
//! generic over a [`Layout`]; a single `match` on [`Formulation`] picks the instantiation.

use nalgebra::Vector3;

use super::model::{FlightModel, Formulation};
use super::tip_off::TipOff;
use super::vehicle::Launch;
use crate::angles::wrap_pi;
use crate::earth::{Earth, Gravity, Shape};
use crate::eom::{self, CartesianState, Forces, SphericalInputs, State};
use crate::error::{DynamicsError, require};
use crate::frames::LazySpherical;

/// A decoded state: the same quantities whatever the layout.
#[derive(Debug, Clone, PartialEq)]
pub struct Decoded {
    /// Position relative to the Earth's centre, ECEF, m.
    pub r_ecef_m: Vector3<f64>,
    /// Velocity relative to the rotating Earth, ECEF, m/s.
    pub v_rel_ecef_m_s: Vector3<f64>,
    /// Mass, kg.
    pub mass_kg: f64,
    /// The relative state in the paper's spherical variables, angles wrapped into the ranges
    /// of Table 3.
    pub spherical: LazySpherical,
}

impl Decoded {
    /// Altitude above the Earth model's figure, m: r - R on the sphere (from the spherical
    /// state, as eq. 22 has it), the height above the ellipsoid otherwise.
    pub fn altitude_m(&self, earth: &Earth) -> f64 {
        if earth.is_ellipsoid() {
            earth.altitude_m(&self.r_ecef_m)
        } else {
            self.spherical.r_m() - earth.radius_m
        }
    }
}

/// How a 7-component integrated state is laid out, and what follows from the layout.
pub trait Layout {
    /// The formulation this layout integrates.
    const FORMULATION: Formulation;

    /// The layout's own limits on the launch conditions (its singularities).
    fn check_launch(launch: &Launch) -> Result<(), DynamicsError>;

    /// The layout's own limits on the Earth model.
    fn check_earth(earth: &Earth) -> Result<(), DynamicsError>;

    /// The state at t = 0 from the launch conditions (Table 4) and the liftoff mass.
    fn initial_state(earth: &Earth, launch: &Launch, mass_kg: f64) -> State;

    /// Position, velocity, mass and the spherical relative state.
    fn decode(y: &State) -> Decoded;

    /// Altitude above the Earth model's figure (the sphere, or the ellipsoid), m.
    fn altitude_m(earth: &Earth, y: &State) -> f64;

    /// Earth-relative speed, m/s.
    fn speed_m_s(y: &State) -> f64;

    /// Radial component of the relative (= radial inertial) velocity, m/s.
    fn radial_velocity_m_s(y: &State) -> f64;

    /// The same state with the mass replaced (separation at burnout).
    fn with_mass(y: &State, mass_kg: f64) -> State;

    /// The integrator's absolute tolerance per component.
    fn atol(model: &FlightModel, earth: &Earth) -> State;

    /// dy/dt from the state, its decoding and the non-gravitational forces.
    fn derivative(earth: &Earth, y: &State, decoded: &Decoded, forces: &Forces) -> State;

    /// `dy` constrained to a launch rail fixed to the Earth along the unit vector `u_ecef`: the
    /// rail carries every force across it, and a vehicle at rest does not slide back down it.
    fn along_rail(y: &State, dy: State, u_ecef: &Vector3<f64>) -> State;

    /// `y` with its Earth-relative velocity turned by `tip_off` (see [`TipOff`]).
    fn tipped(earth: &Earth, y: &State, tip_off: &TipOff) -> State;
}

/// `(r_ecef_m, v_rel_ecef_m_s, mass_kg)`: no singularity (the default).
#[derive(Debug, Clone, Copy, Default)]
pub struct Cartesian;

/// `(r, lambda_G, La, gamma_R, v_R, zeta_R, mass_kg)`, eq. (22): singular at gamma_R = +-90 deg
/// and v_R = 0. The angles are integrated unwrapped.
#[derive(Debug, Clone, Copy, Default)]
pub struct Spherical;

impl Layout for Cartesian {
    const FORMULATION: Formulation = Formulation::Cartesian;

    fn check_launch(_: &Launch) -> Result<(), DynamicsError> {
        Ok(())
    }

    fn check_earth(_: &Earth) -> Result<(), DynamicsError> {
        Ok(())
    }

    fn initial_state(earth: &Earth, launch: &Launch, mass_kg: f64) -> State {
        let (r, v) = launch.initial_ecef(earth);
        CartesianState {
            r_ecef_m: r,
            v_rel_ecef_m_s: v,
            mass_kg,
        }
        .to_vector()
    }

    fn decode(y: &State) -> Decoded {
        let c = CartesianState::from_vector(y);
        Decoded {
            spherical: LazySpherical::of_ecef(c.r_ecef_m, c.v_rel_ecef_m_s),
            r_ecef_m: c.r_ecef_m,
            v_rel_ecef_m_s: c.v_rel_ecef_m_s,
            mass_kg: c.mass_kg,
        }
    }

    fn altitude_m(earth: &Earth, y: &State) -> f64 {
        if earth.is_ellipsoid() {
            earth.altitude_m(&Vector3::new(y[0], y[1], y[2]))
        } else {
            (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt() - earth.radius_m
        }
    }

    fn speed_m_s(y: &State) -> f64 {
        (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]).sqrt()
    }

    fn radial_velocity_m_s(y: &State) -> f64 {
        let r = (y[0] * y[0] + y[1] * y[1] + y[2] * y[2]).sqrt();
        (y[0] * y[3] + y[1] * y[4] + y[2] * y[5]) / r
    }

    fn with_mass(y: &State, mass_kg: f64) -> State {
        CartesianState {
            mass_kg,
            ..CartesianState::from_vector(y)
        }
        .to_vector()
    }

    fn atol(model: &FlightModel, _: &Earth) -> State {
        let (p, v, m) = (
            model.atol_position_m,
            model.atol_velocity_m_s,
            model.atol_mass_kg,
        );
        State::from([p, p, p, v, v, v, m])
    }

    fn derivative(earth: &Earth, _: &State, d: &Decoded, forces: &Forces) -> State {
        eom::cartesian_derivative(earth, &d.r_ecef_m, &d.v_rel_ecef_m_s, d.mass_kg, forces)
    }

    fn along_rail(y: &State, dy: State, u_ecef: &Vector3<f64>) -> State {
        let v = Vector3::new(y[3], y[4], y[5]);
        let a = Vector3::new(dy[3], dy[4], dy[5]);
        let speed = v.dot(u_ecef);
        let mut a_along = a.dot(u_ecef);
        if speed <= 0.0 && a_along < 0.0 {
            // At rest with the weight along the rail above the thrust: the rail holds it.
            a_along = 0.0;
        }
        let (r_dot, v_dot) = (speed * u_ecef, a_along * u_ecef);
        State::from([r_dot.x, r_dot.y, r_dot.z, v_dot.x, v_dot.y, v_dot.z, dy[6]])
    }

    fn tipped(earth: &Earth, y: &State, tip_off: &TipOff) -> State {
        tip_off.cartesian(earth, y)
    }
}

impl Layout for Spherical {
    const FORMULATION: Formulation = Formulation::Spherical;

    fn check_launch(launch: &Launch) -> Result<(), DynamicsError> {
        require(
            launch.elevation_rad.abs() < std::f64::consts::FRAC_PI_2,
            "launch.elevation_rad",
            launch.elevation_rad,
            "|gamma_R| < pi/2 with the spherical formulation (eq. 22 is singular there)",
        )?;
        require(
            launch.speed_m_s > 0.0,
            "launch.speed_m_s",
            launch.speed_m_s,
            "> 0 with the spherical formulation (eq. 22 is singular at v_R = 0)",
        )
    }

    fn check_earth(earth: &Earth) -> Result<(), DynamicsError> {
        // Eq. (22) is written for a sphere and a central field: its r is the altitude's
        // reference and its gravity has no latitude component.
        if let Shape::Ellipsoid { flattening } = earth.shape {
            return Err(DynamicsError::InvalidInput {
                what: "earth.flattening",
                value: flattening,
                allowed: "0 (a sphere) with the spherical formulation (eq. 22 holds on a sphere only)",
            });
        }
        if let Gravity::J2 { j2 } = earth.gravity {
            return Err(DynamicsError::InvalidInput {
                what: "earth.j2",
                value: j2,
                allowed: "none (point gravity) with the spherical formulation (eq. 22 has a central field only)",
            });
        }
        Ok(())
    }

    fn initial_state(earth: &Earth, launch: &Launch, mass_kg: f64) -> State {
        eom::spherical_vector(&launch.initial_spherical_state(earth), mass_kg)
    }

    fn decode(y: &State) -> Decoded {
        let (mut s, m) = eom::spherical_from_vector(y);
        s.lon_rad = wrap_pi(s.lon_rad);
        s.zeta_rad = wrap_pi(s.zeta_rad);
        let (r, v) = s.to_ecef();
        Decoded {
            r_ecef_m: r,
            v_rel_ecef_m_s: v,
            mass_kg: m,
            spherical: LazySpherical::known(s, r, v),
        }
    }

    fn altitude_m(earth: &Earth, y: &State) -> f64 {
        y[0] - earth.radius_m
    }

    fn speed_m_s(y: &State) -> f64 {
        y[4].abs()
    }

    fn radial_velocity_m_s(y: &State) -> f64 {
        y[4] * y[3].sin()
    }

    fn with_mass(y: &State, mass_kg: f64) -> State {
        let (s, _) = eom::spherical_from_vector(y);
        eom::spherical_vector(&s, mass_kg)
    }

    fn atol(model: &FlightModel, earth: &Earth) -> State {
        let (p, v, m) = (
            model.atol_position_m,
            model.atol_velocity_m_s,
            model.atol_mass_kg,
        );
        // Angles: the position tolerance over the radius for (lambda_G, La); the velocity
        // tolerance over a reference speed of 1 km/s for (gamma_R, zeta_R).
        let ang_pos = p / earth.radius_m;
        let ang_vel = v / 1000.0;
        State::from([p, ang_pos, ang_pos, ang_vel, v, ang_vel, m])
    }

    fn derivative(earth: &Earth, y: &State, _: &Decoded, forces: &Forces) -> State {
        // Integrate the unwrapped angles; the derivative does not depend on wrapping.
        let (s, m) = eom::spherical_from_vector(y);
        let inputs = SphericalInputs::from_forces(forces, &s, m);
        eom::spherical_derivative(earth, &s, m, &inputs)
    }

    /// Holds gamma_R and zeta_R at their values (the rail's direction in the local frame, which
    /// turns by at most the rail length over the radius, 1.6e-6 rad for 10 m, along a rail that
    /// is straight in ECEF) and keeps dv_R/dt, the acceleration along the velocity; `u_ecef` is
    /// implied by the state.
    fn along_rail(y: &State, mut dy: State, _: &Vector3<f64>) -> State {
        dy[3] = 0.0;
        dy[5] = 0.0;
        if y[4] <= 0.0 && dy[4] < 0.0 {
            dy[4] = 0.0;
        }
        dy
    }

    fn tipped(_: &Earth, y: &State, tip_off: &TipOff) -> State {
        tip_off.spherical(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::time::Epoch;

    fn launch() -> Launch {
        Launch {
            epoch: Epoch::from_utc(2026, 3, 20, 9, 25, 0.0).unwrap(),
            latitude_rad: (-2.938f64).to_radians(),
            longitude_rad: 40.213f64.to_radians(),
            altitude_m: 1.0,
            elevation_rad: 86f64.to_radians(),
            heading_rad: 0.3,
            speed_m_s: 8.0,
            time_s: 0.0,
            rail_length_m: 0.0,
            tip_off: TipOff::NONE,
        }
    }

    /// Both layouts describe the same launch state: decoded position, velocity, altitude,
    /// speed and radial velocity agree, and a mass reset touches only the mass.
    #[test]
    fn the_two_layouts_agree_on_the_launch_state() {
        let earth = Earth::SPHERICAL;
        let yc = Cartesian::initial_state(&earth, &launch(), 800.0);
        let ys = Spherical::initial_state(&earth, &launch(), 800.0);
        let (dc, ds) = (Cartesian::decode(&yc), Spherical::decode(&ys));
        assert!((dc.r_ecef_m - ds.r_ecef_m).norm() < 1e-6, "{dc:?} {ds:?}");
        assert!((dc.v_rel_ecef_m_s - ds.v_rel_ecef_m_s).norm() < 1e-9);
        assert_eq!((dc.mass_kg, ds.mass_kg), (800.0, 800.0));
        let pairs = [
            (
                Cartesian::altitude_m(&earth, &yc),
                Spherical::altitude_m(&earth, &ys),
                1e-6,
            ),
            (Cartesian::speed_m_s(&yc), Spherical::speed_m_s(&ys), 1e-12),
            (
                Cartesian::radial_velocity_m_s(&yc),
                Spherical::radial_velocity_m_s(&ys),
                1e-9,
            ),
        ];
        for (c, s, tol) in pairs {
            assert!(
                (c - s).abs() < tol,
                "cartesian {c}, spherical {s}, threshold {tol}"
            );
        }
        for (y, y2) in [
            (yc, Cartesian::with_mass(&yc, 100.0)),
            (ys, Spherical::with_mass(&ys, 100.0)),
        ] {
            assert_eq!(y.fixed_rows::<6>(0), y2.fixed_rows::<6>(0));
            assert_eq!(y2[6], 100.0);
        }
    }
}
