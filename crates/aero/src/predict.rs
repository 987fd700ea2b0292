//! Semi-empirical component build-up prediction of the force coefficients, Mach 0.2 to 10.
//!
//! A [`Predictor`] is built once per [`Configuration`] and precomputes everything geometric
//! (wetted and planform areas, the nose surface slopes, fin planforms and interference factors).
//! A point then costs a few microseconds; the Mach-dependent part ([`Predictor::mach_terms`]) and
//! the Reynolds-dependent part ([`Predictor::friction_axial`]) can be computed once per axis value
//! by a table builder and combined with [`Predictor::body_coefficients_with`], or all at once
//! with [`Predictor::coefficients_grid`].
//!
//! ```
//! use aero::geometry::{Body, Configuration, Nose, NoseShape};
//! use aero::predict::{FlightCondition, Predictor, SurfaceLawNoseDrag};
//! let config = Configuration {
//!     nose: Nose { shape: NoseShape::TANGENT_PARABOLA, length_m: 1.24, base_diameter_m: 0.36 },
//!     body: Body { diameter_m: 0.36, length_m: 6.05 },
//!     boattail: None,
//!     fin_sets: vec![],
//! };
//! let predictor = Predictor::new(&config, &SurfaceLawNoseDrag).unwrap();
//! let c = predictor.coefficients(FlightCondition {
//!     mach: 2.0, reynolds: 1e8, alpha_rad: 0.05, beta_rad: 0.0,
//! });
//! assert!(c.cd > 0.0 && c.cl > 0.0 && c.cq.abs() < 1e-12);
//! ```
//!
//! # Build-up and where each piece is valid
//!
//! Axial force at zero lift, C_A0 = friction + nose pressure + base + boattail + fin pressure:
//! Against the Arcas wind-tunnel data (NASA TN D-4013/4014, tests `validate_arcas_*`) C_A0 is
//! within 10 % at M 0.6-0.8 (forebody) and +3 to +15 % at 1.5-4.63 (total); in the transonic
//! band the forebody prediction is inside the band at M 0.9, 0.95, 1.0 and 1.2 (what each
//! piece contributes is listed in `validate_arcas_transonic_drag_band`). C_N_alpha agrees with the Arcas slope as plotted in the
//! OpenRocket technical documentation (fig. 6.7(b), digitisation B of the data file) within
//! -21 % (M 1.0) to +7 % at M 0.6-3.96, within 10 % from M 1.2 on (test
//! `validate_arcas_normal_force_slope`; digitisation A of the slope is on another, unknown
//! basis, see that test).
//!
//! - **Skin friction**: fully turbulent smooth flat plate, Karman-Schoenherr with Van Driest II
//!   compressibility on an adiabatic wall (Hopkins and Inouye 1971; module `friction`), on the
//!   body wetted area with the form factor 1 + 1/(2 l/d) and on the fin wetted area (Re on the
//!   mean aerodynamic chord) with 1 + 2 t/c (Niskanen 2009, OpenRocket technical documentation,
//!   sec. 3.4.1, after Hoerner). Valid for attached turbulent flow, any Mach to about 10;
//!   roughness and laminar runs are not modelled (flight Reynolds numbers 1e6-1e9).
//! - **Nose pressure (wave) drag**: subsonic 0.8 sin^2(phi) of the joint angle phi (Niskanen sec.
//!   3.4.2); a cubic Hermite fairing between the drag-divergence Mach 0.85 and M 1.1; from
//!   M 1.1 one of two supersonic methods, by the tip:
//!   - pointed tips (parabolic series, cone, tangent ogive): the integral over the nose of a
//!     local surface-pressure law, tangent cone (Rasmussen 1967 closed form) where the local
//!     slope is below the angle at which the cone flow turns sonic and modified Newtonian
//!     (Lees 1955) joined continuously above it. Fast (a 64-element quadrature) and within
//!     +-20 % of the fineness-3 free-flight data of NASA TR R-100 at M 1.1-1.8 (typically
//!     0-18 % high; tests `validate_nose_wave_drag_*`). The tangent parabola of the paper is
//!     one of these.
//!   - blunt tips (infinite slope: power series n < 1, ellipsoid, Haack series), where that
//!     law was 20-85 % high: srocket's axisymmetric Euler solver (the `euler` crate: HLLC,
//!     MUSCL, body-fitted grid, local time stepping; cones within 1.2 % of Taylor-Maccoll,
//!     stagnation pressure within 1.5 % of Rayleigh's), when the predictor is given the
//!     [`EulerNoseDrag`] source (the nose wave drag enters through the [`NoseWaveDrag`] trait;
//!     [`SurfaceLawNoseDrag`] takes the surface law for blunt tips too), solved once per source
//!     at fixed fineness and Mach nodes and interpolated (module `nose_euler`), for nose fineness
//!     0.27-12 and M 1.1-6 (convergence checked at both fineness ends for power n 0.1-0.95,
//!     the ellipsoid and Haack C = 0 and 2/3 at M 1.1, 2 and 6; a node that does not converge
//!     is an error that names it, never a silent value); above M 6 the surface law scaled to
//!     the Euler value at M 6. Against
//!     TR R-100 the ellipsoid, power 1/4, 1/2, 3/4 and both Haack noses are within -18 % to
//!     +9 % at M 1.2-3.6; at M 1.1 von Karman (+23 %) and power 1/2 (+36 %, 0.021) miss the
//!     tolerance, where the measured drag rises later in Mach than any inviscid solution (the
//!     grid-converged inviscid result is accepted there; tests `expected_deviation_*`). A
//!     new blunt-tipped nose costs about 4 s of CPU the first time (two fineness nodes of
//!     eleven solves of about 0.2 s, spread over the rayon pool), nothing after with the same
//!     source; a design sweep solves each fineness node once (the paper's grid with a von
//!     Karman nose: about 10 nodes, half a minute; kept on disk between runs by the `srocket`
//!     command through a [`NoseFlowStore`]; the library writes nothing by itself). A nose more
//!     slender than the last node (fineness 12; the paper's grid reaches 12.75 at l = 15 m,
//!     d = 0.2 m) takes that node through the supersonic similarity rule C_D(M, f) =
//!     (12/f)^2 C_D(M', 12), beta' = beta 12/f (within 1 % of a direct solve at fineness 17);
//!     a blunter one than the first node (0.27) uses the surface law.
//! - **Base drag**: -C_p,base from tabulated power-off turbulent base-pressure data (module
//!   `flow`), bounded by vacuum, -C_p <= 2/(gamma M^2), on the base area (the boattail's aft end).
//!   The power-on (motor burning) base pressure is not modelled: srocket uses the power-off value
//!   throughout, which overstates drag during the burn.
//! - **Boattail**: the larger of two estimates, each from its own regime: the base pressure
//!   acting on the boattail annulus, times 1 for a length-to-diameter-change ratio below 1,
//!   (3 - ratio)/2 between 1 and 3, 0 above (Niskanen sec. 3.4.3; the subsonic estimate), and
//!   the transonic drag rise and supersonic linear-theory drag of a conical boattail of McCoy's
//!   MC DRAG (BRL ARBRL-TR-02293, 1981; module `boattail`), zero below M 0.85, which takes over
//!   from about M 0.95; McCoy's transonic branch up to M 1.1 and his supersonic branch from
//!   M 1.2 (the Mach numbers of his table on either side of the program's switch at 1.1), with a
//!   cubic Hermite fairing between. Where srocket departs from McCoy: his supersonic branch
//!   rises from M 1.2 to a maximum near M 1.25-1.4 through its second-order term, which is
//!   outside its range there (it crosses zero at M 1.13 on the Arcas boattail); the inviscid
//!   boattail drag of srocket's Euler solver falls monotonically instead (test
//!   `verify_boattail`), so srocket holds the branch at its maximum below that Mach number. On
//!   the Arcas boattail (12 deg, d_b/d = 0.65) the value peaks at 0.26 at M 1, is 0.132 at
//!   M 1.2 (McCoy 0.098, inviscid Euler 0.187) and 0.124 at M 1.5 (Euler 0.134), where the
//!   base-pressure estimate gives 0.05-0.06.
//! - **Fin pressure drag**: supersonic thin-airfoil (Ackeret) wave drag k (t/c)^2 cos L /
//!   sqrt(M^2 cos^2 L - 1) on the mid-chord-normal Mach, k = 4 for the double wedge (for which the
//!   second-order Busemann terms cancel in the drag), 8 for the hexagonal section (ramps of 1/4
//!   chord), from the normal Mach 1.15, integrated in strips along the span: (t/c)^2 is the
//!   area-weighted mean, which for a plate of constant thickness (`FinThickness::Constant`,
//!   t/c growing toward the tip) exceeds (t/c)^2 on the mean aerodynamic chord (Arcas fins:
//!   +4.9 %). Below it the transonic drag rise of the section: Lock's
//!   fourth-power drag creep 20 (M - M_crit)^4 from the critical Mach number of Korn's equation
//!   with simple sweep theory (kappa_A = 0.87, mid-chord sweep, t/c on the mean aerodynamic
//!   chord; Mason's "Configuration Aerodynamics" notes, ch. 7; Gur, Mason and Schetz 2010) to the
//!   drag-divergence Mach number, then a cubic Hermite fairing (value and slope at both ends) to
//!   Ackeret's value. On the Arcas fins (t/c 5.3 %, mid-chord sweep 16 deg) M_crit = 0.74 and
//!   M_DD = 0.85, which raises the fin pressure drag at M 0.9/0.95/1.0 from 0.001/0.017/0.045
//!   to 0.046/0.074/0.098 and brings M 0.9 and 0.95 into the transonic band. Korn's kappa_A is
//!   for conventional round-nosed sections; a sharp double wedge has its suction peak at the
//!   ridge and, if anything, an earlier onset, so this is not a conservative upper bound
//!   either. The incompressible form factors of the skin-friction term are not corrected for
//!   compressibility (subcritical Prandtl-Glauert-type growth of their pressure part, about
//!   +0.005 body and +0.006 fins at M 0.9 on the Arcas: see the report in
//!   `validate_arcas_transonic_drag_band`); rounded leading edge (flat-plate profile)
//!   drag from Hoerner's stagnation correlation and square trailing edge drag from the base
//!   pressure (Niskanen sec. 3.4.2).
//!
//! Normal and side force at combined alpha and beta: the total angle of attack alpha_t =
//! arccos(cos alpha cos beta) and the incidence plane (containing the axis and the wind) give a
//! roll-independent normal force C_N,t(alpha_t), split into C_N = C_N,t sin(alpha) cos(beta) /
//! sin(alpha_t) and C_Y = -C_N,t sin(beta) / sin(alpha_t), then projected with `to_wind`:
//! - **Body**: Jorgensen's slender-body plus viscous crossflow form (NASA TR R-474, 1977, after
//!   Allen and Perkins, NACA TR-1048, 1951): C_N = (S_base/S) sin(2 a) cos(a/2) + eta C_dc
//!   (A_p/S) sin^2 a, with the crossflow drag C_dc of a cylinder at the crossflow Mach M sin a
//!   and the Allen-Perkins efficiency eta(l/d) (1 for supersonic crossflow). Slender-body theory
//!   is meant for fineness >~ 5 and small angles; the crossflow term dominates on slender
//!   bodies at a few degrees and keeps the estimate reasonable up to ~30 deg.
//!   Above M 1 the potential part 2 S_b/S is replaced by the linearized supersonic theory of
//!   the inclined body of revolution (Tsien 1938, axial doublets solved by marching; module
//!   `linear_body`), which has what slender-body theory lacks: the nose lift carried over onto
//!   the cylinder and a smaller boattail loss (Arcas at M 2.96: 2.05 /rad against 0.85). A
//!   cubic Hermite fairing joins it from M 1 (slender body) to M 1.2. First-order theory
//!   under-predicts the lift of steep pointed noses (a cone with t = beta tan(delta) = 0.3:
//!   1.70 against about 2; at t = 0.5: 1.45), and it needs the body inside the Mach cone
//!   (beta dR/dx < 1). So it is used while beta R_n/L_n of the nose (its equivalent cone) is at
//!   most 0.3 and beta dR/dx at most 0.95 everywhere, and the value there is held at higher
//!   Mach numbers: for the paper's tangent parabola of fineness 3.4 from M 2.3, for the Arcas
//!   ogive from M 3.0. A nose too steep for the theory at M 1.2 ends the fairing at its hold
//!   Mach number, so the body lift tends to slender-body theory continuously as the nose gets
//!   steeper. Noses with a blunt tip (infinite slope: power series n < 1, ellipsoid, Haack
//!   series) keep slender-body theory at all speeds.
//! - **Fins**: lift-curve slope from the DATCOM/Barrowman subsonic formula up to M 1, linear
//!   supersonic theory 4/beta with the tip correction (1 - 1/(2 A beta)) from beta = max(1/A,
//!   0.5), a Hermite fairing between; (N/2) panels effective for N panels in any roll position
//!   (Barrowman 1967: exact for N = 4 in cruciform, within a few per cent for N = 3), times the
//!   slender-body interference factors K_W(B) + K_B(W) of NACA TR-1307. Linear in sin(alpha_t):
//!   no fin stall, no canard downwash on the tails, no vortex interference.
//!
//! Axial force is taken independent of the angle of attack (C_A = C_A0); the drag rise with
//! incidence comes from the normal force tilted by alpha_t.
//!
//! # Outside the range
//!
//! - **Very blunt configurations** (the corner l = 3 m, d = 1.5 m of the paper's grid: nose
//!   fineness 0.34, body fineness 2): none of the slender-body pieces apply. srocket still
//!   evaluates the same formulas; the nose is then mostly in the modified-Newtonian branch at
//!   supersonic speeds (roughly right), but the subsonic and transonic nose drag (a bluff
//!   forebody) is underestimated and C_N_alpha is a rough guess. The numbers are finite and
//!   smooth, and should be treated as order-of-magnitude.
//! - **Mach beyond 10**: the same perfect-gas (gamma = 1.4) formulas are used, unclamped; they
//!   approach Mach-independent limits (modified Newtonian, vacuum base pressure, Van Driest II),
//!   with no real-gas or rarefaction effects.
//! - **Mach below 0.2**: the subsonic formulas hold down to M -> 0.
//! - **Invalid conditions** (Mach or Reynolds number not positive and finite) give NaN
//!   coefficients rather than a default.

mod boattail;
mod fins;
mod flow;
mod friction;
mod lift;
mod linear_body;
mod nose_euler;
mod nose_flow;
mod terms;

pub use nose_euler::EulerNoseDrag;
pub use nose_flow::{
    NoseFlowKey, NoseFlowNode, NoseFlowStore, NoseWaveDrag, NoseWaveTable, SurfaceLawNoseDrag,
};
pub use terms::{AxialBreakdown, FlightCondition, MachTerms};

use crate::{AeroError, BodyCoefficients, Configuration, WindCoefficients};
use fins::{FinTerms, fin_pressure_drag, fin_terms};
use flow::{SurfacePressureLaw, hermite_fair};

/// Predicts the wind-axis coefficients of `config` at `condition` (reference area pi d^2/4),
/// the nose wave drag from `nose_flow`.
///
/// Convenience wrapper that builds a [`Predictor`] each call; build the predictor once when
/// evaluating many points. Panics on an invalid geometry (use [`Predictor::new`] to get the error).
pub fn predict(
    config: &Configuration,
    condition: FlightCondition,
    nose_flow: &dyn NoseWaveDrag,
) -> WindCoefficients {
    match Predictor::new(config, nose_flow) {
        Ok(p) => p.coefficients(condition),
        Err(e) => panic!("predict: {e}"),
    }
}

/// Number of nose surface elements in the wave-drag integral.
const NOSE_ELEMENTS: usize = 64;
/// Drag-divergence Mach number of the nose wave drag (start of the transonic fairing).
const NOSE_DRAG_DIVERGENCE_MACH: f64 = 0.85;
/// Lowest Mach number at which the supersonic nose surface-pressure law is used.
const NOSE_SUPERSONIC_MACH: f64 = 1.1;
/// Mach number from which the body normal-force slope is the linear supersonic theory's (a
/// cubic Hermite fairing from slender-body theory at M 1 up to here).
const LINEAR_BODY_MACH: f64 = 1.2;
/// Largest beta R_n/L_n (the nose's equivalent cone) at which the linear supersonic theory is
/// used; above it (higher Mach numbers) the value at this limit is held. On a cone, where the
/// whole nose is that steep, first-order theory is then 15 % below slender-body theory
/// (1.70 against 2 at t = 0.3, closed form in `linear_body`); ogive and parabola tips are
/// steeper than their equivalent cone but small.
const LINEAR_BODY_MAX_BETA_CONE: f64 = 0.3;
/// Largest beta dR/dx anywhere on the body at which the theory is used (it needs < 1: the body
/// inside the Mach cone of every surface point).
const LINEAR_BODY_MAX_BETA_SLOPE: f64 = 0.95;
/// Axial panels of the linear-theory body solution (within 1 % of 1600 panels on the Arcas
/// body, test `linear_body::tests::panel_convergence_on_the_arcas_body`).
const LINEAR_BODY_PANELS: usize = 200;
/// Stations on the nose of the linear-theory body polyline.
const LINEAR_BODY_NOSE_STATIONS: usize = 48;

/// The methods a [`Predictor`] chose where the choice depends on the configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Methods {
    /// Supersonic nose wave drag from the Euler solver (blunt tip) instead of the
    /// tangent-cone/Newtonian surface law.
    pub nose_wave_euler: bool,
    /// Linear supersonic body lift from M 1.2 up to this Mach number, held above it; None:
    /// slender-body theory at all speeds.
    pub linear_body_hold_mach: Option<f64>,
    /// Boattail: McCoy's supersonic branch held at its maximum below this Mach number (module
    /// `boattail`); None without a boattail or where the branch falls from M 1.2 on.
    pub boattail_hold_mach: Option<f64>,
}

impl std::fmt::Display for Methods {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.nose_wave_euler {
            write!(
                f,
                "supersonic nose wave drag from the Euler solver (blunt tip)"
            )?;
        } else {
            write!(
                f,
                "supersonic nose wave drag from the tangent-cone/Newtonian law"
            )?;
        }
        match self.linear_body_hold_mach {
            Some(m) => write!(
                f,
                "; body lift: slender body to M 1, linear supersonic theory M {LINEAR_BODY_MACH}-{m:.2}, held above"
            ),
            None => write!(f, "; body lift: slender-body theory at all speeds"),
        }?;
        if let Some(m) = self.boattail_hold_mach {
            write!(
                f,
                "; boattail: McCoy, supersonic branch held at its maximum below M {m:.2}"
            )?;
        }
        Ok(())
    }
}

/// A prediction model of one configuration, with everything geometric precomputed.
#[derive(Debug, Clone)]
pub struct Predictor {
    reference_area_m2: f64,
    reference_length_m: f64,
    fineness: f64,
    /// Body wetted area / S_ref times the body form factor.
    body_friction_area: f64,
    /// Nose surface elements: (sine of the local slope angle, 2 (r/R) d(r/R)) weights of the
    /// drag integral.
    nose_elements: Vec<(f64, f64)>,
    /// Subsonic nose pressure-drag coefficient 0.8 sin^2(joint angle).
    nose_subsonic: f64,
    /// Supersonic wave drag table of a blunt-tipped nose from the [`NoseWaveDrag`] source
    /// (None: the surface-pressure law is used).
    nose_table: Option<NoseWaveTable>,
    /// Table over surface-law wave drag at the table's last Mach node (scales the law above
    /// it).
    nose_table_ratio: f64,
    /// Nose wave drag and its Mach slope at [`NOSE_SUPERSONIC_MACH`].
    nose_supersonic_start: (f64, f64),
    /// Base area / S_ref.
    base_ratio: f64,
    /// Boattail annulus area / S_ref times the length factor.
    boattail_ratio: f64,
    /// Transonic and supersonic boattail wave drag (McCoy 1981), when there is a boattail.
    boattail_wave: Option<boattail::BoattailWave>,
    /// Body planform area / S_ref.
    planform_ratio: f64,
    fins: Vec<FinTerms>,
    /// The body as a polyline for the linear supersonic normal-force theory; None when the
    /// nose tip is blunt (infinite slope), where that theory does not apply.
    linear_body: Option<LinearBody>,
}

/// The body of revolution for [`linear_body`], with the Mach range where it is used.
#[derive(Debug, Clone)]
struct LinearBody {
    /// Stations from the nose tip, m.
    x_m: Vec<f64>,
    /// Radii at the stations, m.
    radius_m: Vec<f64>,
    /// Reference radius d/2, m.
    ref_radius_m: f64,
    /// Mach number above which the value is held ([`LINEAR_BODY_MAX_BETA_CONE`],
    /// [`LINEAR_BODY_MAX_BETA_SLOPE`]).
    hold_mach: f64,
    /// End of the transonic fairing: [`LINEAR_BODY_MACH`], or the hold Mach number if lower.
    fair_end_mach: f64,
    /// Value and Mach slope at `fair_end_mach`.
    start: (f64, f64),
    /// Value at `hold_mach`.
    hold_value: f64,
}

impl Predictor {
    /// Validates `config` and precomputes its geometric quantities; the supersonic nose wave
    /// drag comes from `nose_flow` ([`SurfaceLawNoseDrag`] for the surface-pressure law on
    /// every nose, [`EulerNoseDrag`] for Euler solutions on blunt tips).
    pub fn new(config: &Configuration, nose_flow: &dyn NoseWaveDrag) -> Result<Self, AeroError> {
        config.validate()?;
        let s_ref = config.reference_area_m2();
        let l_ref = config.reference_length_m();
        let d = config.body.diameter_m;
        let fineness = config.fineness();
        let body_friction_area =
            config.body_wetted_area_m2() / s_ref * (1.0 + 1.0 / (2.0 * fineness));

        let nose = &config.nose;
        let lam = nose.length_m / nose.base_radius_m();
        let nose_elements: Vec<(f64, f64)> = crate::geometry::nose_nodes(NOSE_ELEMENTS)
            .map(|(xi, dxi)| {
                let r = nose.shape.radius_ratio(xi, lam);
                let dr_dxi = nose.shape.radius_ratio_slope(xi, lam);
                let theta = (dr_dxi / lam).atan();
                (theta.sin(), 2.0 * r * dr_dxi * dxi)
            })
            .collect();
        let nose_subsonic = 0.8 * nose.joint_angle_rad().sin().powi(2);
        let nose_table = nose_flow.supersonic_table(nose.shape, nose.fineness())?;

        let base_ratio = config.base_area_m2() / s_ref;
        let boattail_ratio = config.boattail.map_or(0.0, |bt| {
            let gamma = bt.length_m / (d - bt.aft_diameter_m).max(1e-12);
            let factor = if gamma < 1.0 {
                1.0
            } else if gamma < 3.0 {
                0.5 * (3.0 - gamma)
            } else {
                0.0
            };
            factor * (1.0 - (bt.aft_diameter_m / d).powi(2))
        });
        let boattail_wave = config.boattail.map(|bt| {
            boattail::BoattailWave::new(
                bt.length_m / d,
                bt.aft_diameter_m / d,
                nose.length_m / d,
                config.body.length_m / d,
            )
        });
        let planform_ratio = config.body_planform_area_m2() / s_ref;

        let fins = config
            .fin_sets
            .iter()
            .map(|f| fin_terms(f, config, s_ref, l_ref))
            .collect();

        let mut p = Predictor {
            reference_area_m2: s_ref,
            reference_length_m: l_ref,
            fineness,
            body_friction_area,
            nose_elements,
            nose_subsonic,
            nose_table,
            nose_table_ratio: 1.0,
            nose_supersonic_start: (0.0, 0.0),
            base_ratio,
            boattail_ratio,
            boattail_wave,
            planform_ratio,
            fins,
            linear_body: None,
        };
        p.linear_body = p.linear_body_model(config);
        if let Some(table) = &p.nose_table {
            let top = table.top_mach();
            p.nose_table_ratio = table.wave_drag(top) / p.nose_wave_law(top);
        }
        let h = 0.01;
        let w0 = p.nose_wave_supersonic(NOSE_SUPERSONIC_MACH);
        let w1 = p.nose_wave_supersonic(NOSE_SUPERSONIC_MACH + h);
        p.nose_supersonic_start = (w0, (w1 - w0) / h);
        Ok(p)
    }

    /// The methods chosen for this configuration (see [`Methods`]).
    pub fn methods(&self) -> Methods {
        Methods {
            nose_wave_euler: self.nose_table.is_some(),
            linear_body_hold_mach: self.linear_body.as_ref().map(|m| m.hold_mach),
            boattail_hold_mach: self.boattail_wave.and_then(|b| b.supersonic_hold_mach()),
        }
    }

    /// Reference area pi d^2 / 4, m^2.
    pub fn reference_area_m2(&self) -> f64 {
        self.reference_area_m2
    }

    /// Reference length of the Reynolds number (total length), m.
    pub fn reference_length_m(&self) -> f64 {
        self.reference_length_m
    }

    /// Supersonic nose wave drag (on the nose base area, which is the reference area): the
    /// integral of C_p d(r^2)/R^2 over the nose with the local surface-pressure law.
    ///
    /// A nose with a table from the [`NoseWaveDrag`] source (blunt tips with [`EulerNoseDrag`])
    /// uses it instead up to its last Mach node (6), and above it the surface-pressure law
    /// scaled by the ratio of the two at that node, so the drag is continuous.
    fn nose_wave_supersonic(&self, mach: f64) -> f64 {
        match &self.nose_table {
            Some(table) if mach <= table.top_mach() => table.wave_drag(mach),
            Some(_) => self.nose_table_ratio * self.nose_wave_law(mach),
            None => self.nose_wave_law(mach),
        }
    }

    /// The supersonic nose wave drag from the local surface-pressure law (tangent cone and
    /// modified Newtonian).
    fn nose_wave_law(&self, mach: f64) -> f64 {
        let law = SurfacePressureLaw::new(mach);
        self.nose_elements
            .iter()
            .map(|&(sin_theta, w)| law.surface_cp(sin_theta) * w)
            .sum()
    }

    /// Nose pressure drag at `mach`, all speeds.
    fn nose_pressure(&self, mach: f64) -> f64 {
        if mach <= NOSE_DRAG_DIVERGENCE_MACH {
            self.nose_subsonic
        } else if mach < NOSE_SUPERSONIC_MACH {
            let (w1, m1) = self.nose_supersonic_start;
            let y0 = self.nose_subsonic;
            hermite_fair(
                mach,
                NOSE_DRAG_DIVERGENCE_MACH,
                y0,
                0.0,
                NOSE_SUPERSONIC_MACH,
                w1,
                m1,
            )
        } else {
            self.nose_wave_supersonic(mach)
        }
    }

    /// Zero-lift axial force of the pressure terms (no friction), split: (nose, base, boattail,
    /// fins).
    fn pressure_parts(&self, mach: f64) -> (f64, f64, f64, f64) {
        let base_cp = flow::base_cp_magnitude(mach);
        let nose = self.nose_pressure(mach);
        let base = base_cp * self.base_ratio;
        // the larger of the base-pressure estimate (subsonic) and the transonic/supersonic wave
        // drag (McCoy 1981): see the module docs
        let boattail =
            (base_cp * self.boattail_ratio).max(self.boattail_wave.map_or(0.0, |w| w.drag(mach)));
        let fins = self
            .fins
            .iter()
            .map(|f| fin_pressure_drag(f, mach, base_cp))
            .sum();
        (nose, base, boattail, fins)
    }

    /// The body polyline and the Mach range of the linear supersonic theory, or None when the
    /// nose tip is blunt (infinite slope: power series n < 1, ellipsoid, Haack series), the
    /// body is steeper than the Mach cone already at M 1.001, or the theory fails.
    fn linear_body_model(&self, config: &Configuration) -> Option<LinearBody> {
        let nose = &config.nose;
        if nose.shape.has_blunt_tip() {
            return None;
        }
        let n = LINEAR_BODY_NOSE_STATIONS;
        let mut x_m: Vec<f64> = (0..=n)
            .map(|k| nose.length_m * k as f64 / n as f64)
            .collect();
        let mut radius_m: Vec<f64> = x_m.iter().map(|&x| nose.radius_m(x)).collect();
        radius_m[0] = 0.0;
        let cylinder_end_m = nose.length_m + config.body.length_m;
        if config.body.length_m > 0.0 {
            x_m.push(cylinder_end_m);
            radius_m.push(0.5 * config.body.diameter_m);
        }
        if let Some(bt) = config.boattail {
            x_m.push(cylinder_end_m + bt.length_m);
            radius_m.push(0.5 * bt.aft_diameter_m);
        }
        // only rising surfaces bring the Mach cone inside the body (a boattail does not)
        let max_slope = x_m
            .windows(2)
            .zip(radius_m.windows(2))
            .map(|(x, r)| (r[1] - r[0]) / (x[1] - x[0]))
            .fold(0.0, f64::max);
        let beta_limit = (LINEAR_BODY_MAX_BETA_CONE * nose.length_m / nose.base_radius_m())
            .min(LINEAR_BODY_MAX_BETA_SLOPE / max_slope.max(1e-12));
        let hold_mach = (1.0 + beta_limit * beta_limit).sqrt();
        if hold_mach <= 1.001 {
            return None;
        }
        let mut model = LinearBody {
            x_m,
            radius_m,
            ref_radius_m: 0.5 * config.body.diameter_m,
            hold_mach,
            fair_end_mach: LINEAR_BODY_MACH.min(hold_mach),
            start: (0.0, 0.0),
            hold_value: 0.0,
        };
        model.hold_value = model.solve(hold_mach)?;
        let v0 = model.solve(model.fair_end_mach)?;
        let h = (hold_mach - model.fair_end_mach).min(0.01);
        let slope = if h > 1e-9 {
            (model.solve(model.fair_end_mach + h)? - v0) / h
        } else {
            0.0 // the fairing ends where the value is held
        };
        model.start = (v0, slope);
        Some(model)
    }

    /// Potential-flow normal-force slope of the body at `mach`, per rad: slender-body theory
    /// 2 S_base/S_ref up to M 1 (and at every Mach number when there is no linear-theory
    /// model), a cubic Hermite fairing to the linear supersonic theory at M 1.2 (or at the hold
    /// Mach number if that is lower, so a steeper nose approaches slender-body theory
    /// continuously), that theory up to its hold Mach number, held above.
    fn body_normal_slope(&self, mach: f64) -> f64 {
        let slender = 2.0 * self.base_ratio;
        let Some(model) = &self.linear_body else {
            return slender;
        };
        if mach <= 1.0 {
            slender
        } else if mach < model.fair_end_mach {
            let (v1, m1) = model.start;
            hermite_fair(mach, 1.0, slender, 0.0, model.fair_end_mach, v1, m1)
        } else if mach < model.hold_mach {
            model.solve(mach).unwrap_or(slender)
        } else {
            model.hold_value
        }
    }

    /// The Mach-dependent part of the prediction at `mach`.
    pub fn mach_terms(&self, mach: f64) -> MachTerms {
        if !(mach.is_finite() && mach > 0.0) {
            return MachTerms {
                mach,
                pressure_axial: f64::NAN,
                base_axial: f64::NAN,
                fin_normal_slope: f64::NAN,
                body_normal_slope: f64::NAN,
            };
        }
        let (nose, base, boattail, fins) = self.pressure_parts(mach);
        let fin_normal_slope = self
            .fins
            .iter()
            .map(|f| f.lift_factor * lift::fin_lift_slope(mach, f.aspect, f.mid_sweep_rad))
            .sum();
        MachTerms {
            mach,
            pressure_axial: nose + base + boattail + fins,
            base_axial: base,
            fin_normal_slope,
            body_normal_slope: self.body_normal_slope(mach),
        }
    }

    /// Skin-friction axial-force coefficient of body and fins at `mach` and Reynolds number
    /// `reynolds` on the total length (NaN when either is not positive and finite).
    pub fn friction_axial(&self, mach: f64, reynolds: f64) -> f64 {
        if !(mach.is_finite() && mach > 0.0 && reynolds.is_finite() && reynolds > 0.0) {
            return f64::NAN;
        }
        let body = friction::turbulent_skin_friction(mach, reynolds) * self.body_friction_area;
        let fins: f64 = self
            .fins
            .iter()
            .map(|f| {
                friction::turbulent_skin_friction(mach, reynolds * f.mac_over_length)
                    * f.form_factor
                    * f.wetted_ratio
            })
            .sum();
        body + fins
    }

    /// The zero-lift axial force split into its components.
    pub fn axial_breakdown(&self, mach: f64, reynolds: f64) -> AxialBreakdown {
        let (nose_pressure, base, boattail, fin_pressure) = self.pressure_parts(mach);
        AxialBreakdown {
            friction: self.friction_axial(mach, reynolds),
            nose_pressure,
            base,
            boattail,
            fin_pressure,
        }
    }

    /// C_N,t / sin(alpha_t) of the whole configuration at total angle `alpha_t_rad`.
    fn normal_over_sin(&self, terms: &MachTerms, alpha_t_rad: f64) -> f64 {
        let (sa, ca) = alpha_t_rad.sin_cos();
        let crossflow_mach = terms.mach * sa;
        let eta = flow::crossflow_efficiency(self.fineness, crossflow_mach);
        let cdc = flow::crossflow_drag(crossflow_mach);
        // Jorgensen (NASA TR R-474) eq. for C_N divided by sin(alpha_t):
        // (S_b/S) 2 cos a cos(a/2) + eta C_dc (A_p/S) sin a, with the potential slope
        // 2 S_b/S replaced by the linear supersonic theory's above M 1 (`body_normal_slope`)
        let body = terms.body_normal_slope * ca * (0.5 * alpha_t_rad).cos()
            + eta * cdc * self.planform_ratio * sa;
        body + terms.fin_normal_slope
    }

    /// Normal-force slope dC_N/d(alpha) at zero incidence, per rad.
    pub fn normal_force_slope(&self, mach: f64) -> f64 {
        self.normal_over_sin(&self.mach_terms(mach), 0.0)
    }

    /// Body-axis coefficients from cached Mach terms and friction (see [`Self::mach_terms`] and
    /// [`Self::friction_axial`]) at angle of attack `alpha_rad` and sideslip `beta_rad`.
    pub fn body_coefficients_with(
        &self,
        terms: &MachTerms,
        friction_axial: f64,
        alpha_rad: f64,
        beta_rad: f64,
    ) -> BodyCoefficients {
        let (sa, ca) = alpha_rad.sin_cos();
        let (sb, cb) = beta_rad.sin_cos();
        // total angle of attack: cos(alpha_t) = cos a cos b (eq. 32)
        let alpha_t = (ca * cb).clamp(-1.0, 1.0).acos();
        let g = self.normal_over_sin(terms, alpha_t);
        // crossflow components of the relative wind (sin b, sin a cos b); |.| = sin alpha_t.
        BodyCoefficients {
            ca: terms.pressure_axial + friction_axial,
            cy: -g * sb,
            cn: g * sa * cb,
        }
    }

    /// Body-axis coefficients at `condition`.
    pub fn body_coefficients(&self, condition: FlightCondition) -> BodyCoefficients {
        let terms = self.mach_terms(condition.mach);
        let friction = self.friction_axial(condition.mach, condition.reynolds);
        self.body_coefficients_with(&terms, friction, condition.alpha_rad, condition.beta_rad)
    }

    /// Wind-axis coefficients C_D, C_L, C_Q at `condition` (reference area pi d^2/4).
    pub fn coefficients(&self, condition: FlightCondition) -> WindCoefficients {
        self.body_coefficients(condition)
            .to_wind(condition.alpha_rad, condition.beta_rad)
    }

    /// Wind-axis coefficients on the full grid `mach` x `reynolds` x `alpha_rad` x `beta_rad`,
    /// in row-major order (Mach slowest, beta fastest): index
    /// `((i_m * n_re + i_re) * n_alpha + i_alpha) * n_beta + i_beta`. Computes the Mach terms
    /// once per Mach number and the friction once per (Mach, Reynolds) pair.
    pub fn coefficients_grid(
        &self,
        mach: &[f64],
        reynolds: &[f64],
        alpha_rad: &[f64],
        beta_rad: &[f64],
    ) -> Vec<WindCoefficients> {
        let mut out =
            Vec::with_capacity(mach.len() * reynolds.len() * alpha_rad.len() * beta_rad.len());
        for &m in mach {
            let terms = self.mach_terms(m);
            for &re in reynolds {
                let friction = self.friction_axial(m, re);
                for &a in alpha_rad {
                    for &b in beta_rad {
                        out.push(
                            self.body_coefficients_with(&terms, friction, a, b)
                                .to_wind(a, b),
                        );
                    }
                }
            }
        }
        out
    }
}

impl LinearBody {
    /// The linear-theory C_N_alpha at `mach` (None if the solution fails, which the Mach
    /// range excludes).
    fn solve(&self, mach: f64) -> Option<f64> {
        let options = linear_body::Options {
            panels: LINEAR_BODY_PANELS,
            ..linear_body::Options::default()
        };
        linear_body::normal_force_slope_with(
            &self.x_m,
            &self.radius_m,
            mach,
            self.ref_radius_m,
            &options,
        )
        .ok()
        .map(|lift| lift.cn_alpha_per_rad)
    }
}

#[cfg(test)]
mod tests;
