//! Mission files: a typed TOML schema in two layers (cargo's schema/semantics split).
//!
//! 1. [`file::MissionFile`]: plain serde structs with `deny_unknown_fields`, so a typo in a
//!    physics input fails instead of falling back to a default.
//! 2. [`Mission`]: validated, in SI units and radians. [`Mission::load`] reports every problem
//!    it finds, each with the file, line and column, the key path, the bad value and the
//!    allowed range.

pub mod file;
mod span;

use std::fmt;
use std::path::{Path, PathBuf};

use aero::{FinProfile, NoseShape, TableAxes};
use dynamics::Epoch;
use dynamics::flight::{Formulation, Launch};

use file::MissionFile;

/// The schema version this build reads.
pub const SCHEMA_VERSION: i64 = 1;

/// One problem in a mission file.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    /// 1-based line, when it could be located.
    pub line: Option<usize>,
    /// 1-based column, when it could be located.
    pub column: Option<usize>,
    /// Dotted key path (`vehicle.sized.specific_impulse_s`), empty for syntax errors.
    pub key: String,
    /// What is wrong and what is allowed.
    pub message: String,
}

/// A mission file that cannot be used, with every problem found.
#[derive(Debug, Clone, PartialEq)]
pub struct MissionError {
    /// The file.
    pub path: PathBuf,
    /// The problems, in file order where known.
    pub problems: Vec<Problem>,
}

impl fmt::Display for MissionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.problems.len();
        writeln!(
            f,
            "{} has {n} problem{}:",
            self.path.display(),
            if n == 1 { "" } else { "s" }
        )?;
        for p in &self.problems {
            write!(f, "  {}", self.path.display())?;
            if let Some(line) = p.line {
                write!(f, ":{line}")?;
                if let Some(col) = p.column {
                    write!(f, ":{col}")?;
                }
            }
            if p.key.is_empty() {
                writeln!(f, ": {}", p.message)?;
            } else {
                writeln!(f, ": `{}`: {}", p.key, p.message)?;
            }
        }
        Ok(())
    }
}

impl std::error::Error for MissionError {}

/// How the vehicle is defined.
#[derive(Debug, Clone, PartialEq)]
pub enum VehicleSpec {
    /// The paper's scaling laws; (l, d, m_U) come from the design grid or the command line.
    Sized(sizing::Coefficients),
    /// A real vehicle.
    Explicit(ExplicitVehicle),
}

/// A real vehicle from the mission file.
#[derive(Debug, Clone, PartialEq)]
pub struct ExplicitVehicle {
    /// Its aerodynamic configuration (also used for the coast).
    pub configuration: aero::Configuration,
    /// Liftoff mass, kg.
    pub liftoff_kg: f64,
    /// Propellant, kg.
    pub propellant_kg: f64,
    /// Mass after burnout, kg.
    pub coast_kg: f64,
    /// Motor.
    pub motor: dynamics::flight::Motor,
}

/// The guidance law and its parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GuidanceSpec {
    /// Eq. (23): attitude fixed in LI. `None` means the default (READING.md item 14).
    ConstantAttitude {
        /// Roll phi, rad.
        roll_rad: f64,
        /// Pitch theta, rad (default gamma_R0).
        pitch_rad: Option<f64>,
        /// Yaw psi from north, rad (default the launch azimuth).
        yaw_rad: Option<f64>,
    },
    /// Eq. (24).
    NearRadial,
    /// Eq. (25)-(29).
    SunPointing {
        /// Cone half-angle about the zenith, rad.
        eta_rad: f64,
        /// Sun angle in the body frame, rad.
        iota_s_rad: f64,
    },
}

impl GuidanceSpec {
    /// The law's name as written in mission files.
    pub fn name(&self) -> &'static str {
        match self {
            GuidanceSpec::ConstantAttitude { .. } => "constant_attitude",
            GuidanceSpec::NearRadial => "near_radial",
            GuidanceSpec::SunPointing { .. } => "sun_pointing",
        }
    }
}

/// Where the aerodynamic tables come from.
#[derive(Debug, Clone, PartialEq)]
pub enum AeroSource {
    /// srocket's semi-empirical prediction on the given axes.
    Predicted,
    /// An imported file (path resolved relative to the mission file).
    Imported {
        /// The file.
        path: PathBuf,
        /// Its format.
        format: ImportFormat,
        /// What the file does not carry.
        options: aero::import::ImportOptions,
    },
}

/// Formats of imported aerodynamic data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImportFormat {
    /// Missile DATCOM printed output.
    DatcomFor006,
    /// Missile DATCOM CSV output.
    DatcomFor042,
    /// RASAero II CSV export.
    RasAero,
}

/// Which trajectories get an MCAP log.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogSelection {
    /// None.
    None,
    /// The optimum of every (payload, target).
    Optima,
    /// Every flown configuration.
    All,
}

/// The design search.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignSpace {
    /// m_U values, kg.
    pub payloads_kg: Vec<f64>,
    /// Delta T_mg targets, s.
    pub microgravity_targets_s: Vec<f64>,
    /// The l grid, m.
    pub lengths_m: Vec<f64>,
    /// The d grid, m.
    pub diameters_m: Vec<f64>,
    /// l/d lower bound (eq. 30).
    pub slenderness_min: f64,
    /// l/d upper bound (eq. 30).
    pub slenderness_max: f64,
    /// Precision of the refined optimum in l, m.
    pub length_tolerance_m: f64,
    /// Precision of the refined optimum in d, m.
    pub diameter_tolerance_m: f64,
    /// Structural limit on Q alpha_tot, Pa deg.
    pub max_q_alpha_total_pa_deg: f64,
}

impl DesignSpace {
    /// No design search (explicit vehicles).
    pub fn empty() -> Self {
        Self {
            payloads_kg: Vec::new(),
            microgravity_targets_s: Vec::new(),
            lengths_m: Vec::new(),
            diameters_m: Vec::new(),
            slenderness_min: 5.0,
            slenderness_max: 20.0,
            length_tolerance_m: 0.005,
            diameter_tolerance_m: 0.0005,
            max_q_alpha_total_pa_deg: 150_000.0,
        }
    }
}

/// Flight and integrator settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightSettings {
    /// Equations integrated.
    pub formulation: Formulation,
    /// Relative tolerance.
    pub rtol: f64,
    /// m.
    pub atol_position_m: f64,
    /// m/s.
    pub atol_velocity_m_s: f64,
    /// kg.
    pub atol_mass_kg: f64,
    /// Aerodynamic forces below this altitude, m.
    pub aero_ceiling_m: f64,
    /// Microgravity above this altitude, m.
    pub microgravity_altitude_m: f64,
    /// Longest flight, s.
    pub max_time_s: f64,
    /// Attitude of the falling ogive inside the atmosphere.
    pub descent_attitude: dynamics::flight::DescentAttitude,
}

/// Output settings.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputSettings {
    /// Output directory.
    pub directory: PathBuf,
    /// Which trajectories get an MCAP log.
    pub log: LogSelection,
    /// Sample rate of logged trajectories, Hz.
    pub sample_rate_hz: f64,
    /// Write SVG plots.
    pub plots: bool,
}

/// A validated mission in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    /// The file it came from.
    pub path: PathBuf,
    /// Its text (attached to logs).
    pub text: String,
    /// Name.
    pub name: String,
    /// Launch conditions.
    pub launch: Launch,
    /// The vehicle.
    pub vehicle: VehicleSpec,
    /// The design search.
    pub design: DesignSpace,
    /// The guidance law.
    pub guidance: GuidanceSpec,
    /// Aerodynamic source.
    pub aero_source: AeroSource,
    /// Aerodynamic table axes (predicted tables).
    pub aero_axes: TableAxes,
    /// Flight settings.
    pub flight: FlightSettings,
    /// Output settings.
    pub output: OutputSettings,
}

impl Mission {
    /// Reads, parses and validates a mission file.
    pub fn load(path: &Path) -> Result<Mission, LoadError> {
        let text = std::fs::read_to_string(path).map_err(|source| LoadError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Mission::from_toml(path, &text).map_err(LoadError::Invalid)
    }

    /// Parses and validates mission text; `path` names it in errors and anchors relative paths.
    pub fn from_toml(path: &Path, text: &str) -> Result<Mission, MissionError> {
        let file: MissionFile = toml::from_str(text).map_err(|e| {
            let (line, column) = e.span().map(|s| span::line_column(text, s.start)).unzip();
            MissionError {
                path: path.to_path_buf(),
                problems: vec![Problem {
                    line,
                    column,
                    key: String::new(),
                    message: e.message().trim().to_string(),
                }],
            }
        })?;
        let mut v = Validator {
            text,
            problems: Vec::new(),
        };
        let mission = v.mission(path, text, &file);
        if v.problems.is_empty() {
            Ok(mission.expect("no problems means a mission"))
        } else {
            let mut problems = v.problems;
            problems.sort_by_key(|p| (p.line.unwrap_or(usize::MAX), p.column));
            Err(MissionError {
                path: path.to_path_buf(),
                problems,
            })
        }
    }

    /// The directory the mission file is in (relative input paths are resolved from it).
    pub fn base_dir(&self) -> &Path {
        self.path.parent().unwrap_or(Path::new("."))
    }
}

/// Failure to load a mission.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file cannot be read.
    #[error("cannot read mission file {}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// The file is not a valid mission.
    #[error("{0}")]
    Invalid(MissionError),
}

/// Collects problems while converting a [`MissionFile`].
struct Validator<'t> {
    text: &'t str,
    problems: Vec<Problem>,
}

/// How an interval bound is checked.
#[derive(Clone, Copy)]
enum Bound {
    Closed(f64),
    Open(f64),
    Unbounded,
}

impl Validator<'_> {
    fn problem(&mut self, key: &str, message: String) {
        let (line, column) = span::locate(self.text, key).unzip();
        self.problems.push(Problem {
            line,
            column,
            key: key.to_string(),
            message,
        });
    }

    /// Checks `lo (<|<=) value (<|<=) hi`, finite, and returns the value.
    fn range(&mut self, key: &str, value: f64, lo: Bound, hi: Bound, unit: &str) -> f64 {
        let ok_lo = match lo {
            Bound::Closed(b) => value >= b,
            Bound::Open(b) => value > b,
            Bound::Unbounded => true,
        };
        let ok_hi = match hi {
            Bound::Closed(b) => value <= b,
            Bound::Open(b) => value < b,
            Bound::Unbounded => true,
        };
        if !(value.is_finite() && ok_lo && ok_hi) {
            let lo_s = match lo {
                Bound::Closed(b) => format!("{b} <= "),
                Bound::Open(b) => format!("{b} < "),
                Bound::Unbounded => String::new(),
            };
            let hi_s = match hi {
                Bound::Closed(b) => format!(" <= {b}"),
                Bound::Open(b) => format!(" < {b}"),
                Bound::Unbounded => String::new(),
            };
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            };
            self.problem(
                key,
                format!("{value}{unit} is out of range; allowed: {lo_s}value{hi_s}{unit}"),
            );
        }
        value
    }

    /// A fin's thickness: exactly one of `thickness_ratio` (t/c) and `thickness_m` (a plate of
    /// constant thickness, whose t/c is largest at the tip chord).
    fn fin_thickness(
        &mut self,
        fk: &dyn Fn(&str) -> String,
        fin: &file::ExplicitFinsFile,
    ) -> aero::FinThickness {
        use Bound::{Closed, Open};
        let max_ratio = aero::geometry::MAX_FIN_THICKNESS_RATIO;
        match (fin.thickness_ratio, fin.thickness_m) {
            (Some(ratio), None) => aero::FinThickness::Ratio(self.range(
                &fk("thickness_ratio"),
                ratio,
                Open(0.0),
                Closed(max_ratio),
                "",
            )),
            (None, Some(t)) if fin.tip_chord_m > 0.0 => aero::FinThickness::Constant(self.range(
                &fk("thickness_m"),
                t,
                Open(0.0),
                Closed(max_ratio * fin.tip_chord_m),
                "m",
            )),
            (None, Some(t)) => {
                self.problem(
                    &fk("thickness_m"),
                    format!(
                        "a constant thickness ({t} m) needs a positive tip chord (tip_chord_m \
                         is {}; t/c <= {max_ratio} is allowed at the tip); give thickness_ratio \
                         instead",
                        fin.tip_chord_m
                    ),
                );
                aero::FinThickness::Constant(t)
            }
            (Some(_), Some(_)) => {
                self.problem(
                    &fk("thickness_m"),
                    "give either thickness_ratio (t/c) or thickness_m (constant), not both".into(),
                );
                aero::FinThickness::Ratio(max_ratio)
            }
            (None, None) => {
                self.problem(
                    &fk("thickness_ratio"),
                    "needs thickness_ratio (t/c at every station) or thickness_m (a plate of \
                     constant thickness)"
                        .into(),
                );
                aero::FinThickness::Ratio(max_ratio)
            }
        }
    }

    fn choice<'a>(&mut self, key: &str, value: &'a str, allowed: &[&str]) -> Option<&'a str> {
        if allowed.contains(&value) {
            Some(value)
        } else {
            let list = allowed
                .iter()
                .map(|a| format!("\"{a}\""))
                .collect::<Vec<_>>()
                .join(", ");
            self.problem(key, format!("\"{value}\" is not one of {list}"));
            None
        }
    }

    fn mission(&mut self, path: &Path, text: &str, f: &MissionFile) -> Option<Mission> {
        if f.schema_version != SCHEMA_VERSION {
            self.problem(
                "schema_version",
                format!(
                    "{} is not supported; this srocket reads schema_version = {SCHEMA_VERSION}",
                    f.schema_version
                ),
            );
        }
        if f.name.trim().is_empty() {
            self.problem("name", "must not be empty".into());
        }
        if let Some(earth) = &f.earth {
            self.choice("earth.model", &earth.model, &["spherical"]);
        }
        let launch = self.launch(&f.launch);
        let vehicle = self.vehicle(path, &f.vehicle);
        let design = match (&f.design, &f.vehicle.sized) {
            (Some(d), _) => self.design(d),
            (None, Some(_)) => {
                self.problem(
                    "vehicle.sized",
                    "a sized vehicle needs a [design] section (payloads, targets, the (l, d) grid)"
                        .into(),
                );
                DesignSpace::empty()
            }
            (None, None) => DesignSpace::empty(),
        };
        let guidance = self.guidance(&f.guidance);
        let (aero_source, aero_axes) = self.aero(path, f.aero.as_ref());
        let flight = self.flight(f.flight.as_ref(), launch.as_ref());
        let output = self.output(f.output.as_ref(), &f.name);
        Some(Mission {
            path: path.to_path_buf(),
            text: text.to_string(),
            name: f.name.clone(),
            launch: launch?,
            vehicle: vehicle?,
            design,
            guidance: guidance?,
            aero_source: aero_source?,
            aero_axes: aero_axes?,
            flight,
            output: output?,
        })
    }

    fn launch(&mut self, l: &file::LaunchFile) -> Option<Launch> {
        use Bound::*;
        let lat = self.range(
            "launch.latitude_deg",
            l.latitude_deg,
            Closed(-89.0),
            Closed(89.0),
            "deg",
        );
        let lon = self.range(
            "launch.longitude_deg",
            l.longitude_deg,
            Closed(-180.0),
            Closed(360.0),
            "deg",
        );
        let alt = self.range(
            "launch.altitude_m",
            l.altitude_m,
            Closed(0.0),
            Closed(10_000.0),
            "m",
        );
        let el = self.range(
            "launch.elevation_deg",
            l.elevation_deg,
            Open(0.0),
            Closed(90.0),
            "deg",
        );
        let az = self.range(
            "launch.azimuth_deg",
            l.azimuth_deg,
            Closed(0.0),
            Open(360.0),
            "deg",
        );
        let speed = self.range(
            "launch.speed_m_s",
            l.speed_m_s,
            Closed(0.0),
            Closed(1000.0),
            "m/s",
        );
        let epoch = self.epoch("launch.epoch", &l.epoch);
        // The paper's heading zeta_R is measured from east towards north (READING.md item 12);
        // mission files use the navigator's azimuth, clockwise from north.
        let heading = std::f64::consts::FRAC_PI_2 - az.to_radians();
        Some(Launch {
            epoch: epoch?,
            latitude_rad: lat.to_radians(),
            longitude_rad: lon.to_radians(),
            altitude_m: alt,
            elevation_rad: el.to_radians(),
            heading_rad: heading,
            speed_m_s: speed,
        })
    }

    fn epoch(&mut self, key: &str, dt: &toml::value::Datetime) -> Option<Epoch> {
        let (Some(date), Some(time)) = (dt.date, dt.time) else {
            self.problem(
                key,
                format!("{dt} needs a date and a time, e.g. 2026-03-20T09:00:00Z"),
            );
            return None;
        };
        let Some(offset) = dt.offset else {
            self.problem(
                key,
                format!("{dt} has no UTC offset; write it in UTC with a Z, e.g. {dt}Z"),
            );
            return None;
        };
        let offset_minutes = match offset {
            toml::value::Offset::Z => 0,
            toml::value::Offset::Custom { minutes } => minutes,
        };
        let second = time.second.unwrap_or(0) as f64 + time.nanosecond.unwrap_or(0) as f64 * 1e-9;
        match Epoch::from_utc(
            date.year as i32,
            date.month as u32,
            date.day as u32,
            time.hour as u32,
            time.minute as u32,
            second,
        ) {
            Ok(e) => Some(e.plus_seconds(-60.0 * offset_minutes as f64)),
            Err(err) => {
                self.problem(key, err.to_string());
                None
            }
        }
    }

    fn nose_shape(
        &mut self,
        key: &str,
        shape: &str,
        k: Option<f64>,
        n: Option<f64>,
        c: Option<f64>,
    ) -> Option<NoseShape> {
        use Bound::*;
        let name = self.choice(
            &format!("{key}.shape"),
            shape,
            &[
                "parabolic",
                "power",
                "tangent_ogive",
                "cone",
                "haack",
                "ellipsoid",
            ],
        )?;
        let need = |param: &str, v: Option<f64>, lo: Bound, hi: Bound, this: &mut Self| match v {
            Some(v) => Some(this.range(&format!("{key}.{param}"), v, lo, hi, "")),
            None => {
                this.problem(
                    &format!("{key}.shape"),
                    format!("shape \"{name}\" needs the parameter `{param}`"),
                );
                None
            }
        };
        let extra = |p: &str, v: Option<f64>, this: &mut Self| {
            if v.is_some() {
                this.problem(
                    &format!("{key}.{p}"),
                    format!("shape \"{name}\" takes no parameter `{p}`"),
                );
            }
        };
        Some(match name {
            "parabolic" => {
                extra("n", n, self);
                extra("c", c, self);
                NoseShape::Parabolic {
                    k: need("k", k, Closed(0.0), Closed(1.0), self)?,
                }
            }
            "power" => {
                extra("k", k, self);
                extra("c", c, self);
                NoseShape::Power {
                    n: need("n", n, Open(0.0), Closed(1.0), self)?,
                }
            }
            "haack" => {
                extra("k", k, self);
                extra("n", n, self);
                NoseShape::Haack {
                    c: need("c", c, Closed(0.0), Closed(2.0 / 3.0), self)?,
                }
            }
            other => {
                extra("k", k, self);
                extra("n", n, self);
                extra("c", c, self);
                match other {
                    "cone" => NoseShape::Cone,
                    "ellipsoid" => NoseShape::Ellipsoid,
                    _ => NoseShape::TangentOgive,
                }
            }
        })
    }

    fn fin_profile(&mut self, key: &str, profile: &str) -> Option<FinProfile> {
        Some(
            match self.choice(key, profile, &["double_wedge", "flat_plate", "hexagonal"])? {
                "double_wedge" => FinProfile::DoubleWedge,
                "flat_plate" => FinProfile::FlatPlate,
                _ => FinProfile::Hexagonal,
            },
        )
    }

    fn vehicle(&mut self, path: &Path, v: &file::VehicleFile) -> Option<VehicleSpec> {
        match (&v.sized, &v.explicit) {
            (Some(s), None) => self.sized(s).map(VehicleSpec::Sized),
            (None, Some(e)) => self.explicit(path, e).map(VehicleSpec::Explicit),
            (Some(_), Some(_)) => {
                self.problem(
                    "vehicle.explicit",
                    "give either [vehicle.sized] or [vehicle.explicit], not both".into(),
                );
                None
            }
            (None, None) => {
                self.problem(
                    "vehicle",
                    "needs [vehicle.sized] (the paper's scaling laws) or [vehicle.explicit]".into(),
                );
                None
            }
        }
    }

    fn sized(&mut self, s: &file::SizedFile) -> Option<sizing::Coefficients> {
        use Bound::*;
        let k = "vehicle.sized";
        let key = |name: &str| format!("{k}.{name}");
        let c = sizing::Coefficients {
            ogive_length_ratio: self.range(
                &key("ogive_length_ratio"),
                s.ogive_length_ratio,
                Open(0.0),
                Closed(0.6),
                "",
            ),
            stage_density_kg_m3: self.range(
                &key("stage_density_kg_m3"),
                s.stage_density_kg_m3,
                Open(0.0),
                Closed(5000.0),
                "kg/m^3",
            ),
            structural_coefficient: self.range(
                &key("structural_coefficient"),
                s.structural_coefficient,
                Open(0.0),
                Open(1.0),
                "",
            ),
            liftoff_thrust_to_weight: self.range(
                &key("liftoff_thrust_to_weight"),
                s.liftoff_thrust_to_weight,
                Open(1.0),
                Closed(50.0),
                "",
            ),
            specific_impulse_s: self.range(
                &key("specific_impulse_s"),
                s.specific_impulse_s,
                Closed(50.0),
                Closed(1000.0),
                "s",
            ),
            auxiliary_mass: sizing::AuxiliaryMass {
                parachute_kg: self.range(
                    &key("auxiliary_mass.parachute_kg"),
                    s.auxiliary_mass.parachute_kg,
                    Closed(0.0),
                    Closed(10_000.0),
                    "kg",
                ),
                heat_shield_kg: self.range(
                    &key("auxiliary_mass.heat_shield_kg"),
                    s.auxiliary_mass.heat_shield_kg,
                    Closed(0.0),
                    Closed(10_000.0),
                    "kg",
                ),
                metal_case_kg: self.range(
                    &key("auxiliary_mass.metal_case_kg"),
                    s.auxiliary_mass.metal_case_kg,
                    Closed(0.0),
                    Closed(10_000.0),
                    "kg",
                ),
            },
            canard_area_ratio: self.range(
                &key("canard_area_ratio"),
                s.canard_area_ratio,
                Closed(0.0),
                Closed(0.5),
                "",
            ),
            tail_area_ratio: self.range(
                &key("tail_area_ratio"),
                s.tail_area_ratio,
                Closed(0.0),
                Closed(0.5),
                "",
            ),
            canard_offset_m: self.range(
                &key("canard_offset_m"),
                s.canard_offset_m,
                Closed(0.0),
                Closed(10.0),
                "m",
            ),
            canard_count: self.count(&key("canard_count"), s.canard_count),
            tail_count: self.count(&key("tail_count"), s.tail_count),
            canard_planform: sizing::Planform {
                taper_ratio: self.range(
                    &key("canard_taper_ratio"),
                    s.canard_taper_ratio,
                    Closed(0.0),
                    Closed(1.0),
                    "",
                ),
                te_sweep_rad: self
                    .range(
                        &key("fin_trailing_edge_sweep_deg"),
                        s.fin_trailing_edge_sweep_deg,
                        Open(-60.0),
                        Open(60.0),
                        "deg",
                    )
                    .to_radians(),
            },
            tail_planform: sizing::Planform {
                taper_ratio: self.range(
                    &key("tail_taper_ratio"),
                    s.tail_taper_ratio,
                    Closed(0.0),
                    Closed(1.0),
                    "",
                ),
                te_sweep_rad: s.fin_trailing_edge_sweep_deg.to_radians(),
            },
            nose_shape: self.nose_shape(
                &key("nose"),
                &s.nose.shape,
                s.nose.k,
                s.nose.n,
                s.nose.c,
            )?,
            fin_profile: self.fin_profile(&key("fin_profile"), &s.fin_profile)?,
            fin_thickness_ratio: self.range(
                &key("fin_thickness_ratio"),
                s.fin_thickness_ratio,
                Open(0.0),
                Closed(aero::geometry::MAX_FIN_THICKNESS_RATIO),
                "",
            ),
        };
        Some(c)
    }

    fn count(&mut self, key: &str, n: u32) -> u32 {
        if n != 0 && !(2..=8).contains(&n) {
            self.problem(
                key,
                format!("{n} panels is out of range; allowed: 0 or 2 <= value <= 8"),
            );
        }
        n
    }

    fn explicit(&mut self, path: &Path, e: &file::ExplicitFile) -> Option<ExplicitVehicle> {
        use Bound::*;
        let k = "vehicle.explicit";
        let d = self.range(
            &format!("{k}.body.diameter_m"),
            e.body.diameter_m,
            Open(0.0),
            Closed(20.0),
            "m",
        );
        let body_len = self.range(
            &format!("{k}.body.length_m"),
            e.body.length_m,
            Closed(0.0),
            Closed(200.0),
            "m",
        );
        let nose_len = self.range(
            &format!("{k}.nose.length_m"),
            e.nose.length_m,
            Open(0.0),
            Closed(50.0),
            "m",
        );
        let shape = self.nose_shape(
            &format!("{k}.nose"),
            &e.nose.shape,
            e.nose.k,
            e.nose.n,
            e.nose.c,
        );
        let boattail = e.boattail.as_ref().map(|b| aero::Boattail {
            length_m: self.range(
                &format!("{k}.boattail.length_m"),
                b.length_m,
                Open(0.0),
                Closed(50.0),
                "m",
            ),
            aft_diameter_m: self.range(
                &format!("{k}.boattail.aft_diameter_m"),
                b.aft_diameter_m,
                Open(0.0),
                Closed(d),
                "m",
            ),
        });
        let total = nose_len + body_len + boattail.map_or(0.0, |b| b.length_m);
        let mut fin_sets = Vec::new();
        for (i, fin) in e.fins.iter().enumerate() {
            let fk = |name: &str| format!("{k}.fins[{i}].{name}");
            let root = self.range(
                &fk("root_chord_m"),
                fin.root_chord_m,
                Open(0.0),
                Closed(total),
                "m",
            );
            fin_sets.push(aero::FinSet {
                count: self.count(&fk("count"), fin.count),
                root_chord_m: root,
                tip_chord_m: self.range(
                    &fk("tip_chord_m"),
                    fin.tip_chord_m,
                    Closed(0.0),
                    Closed(root.max(0.0)),
                    "m",
                ),
                span_m: self.range(&fk("span_m"), fin.span_m, Open(0.0), Closed(20.0), "m"),
                le_sweep_rad: self
                    .range(
                        &fk("le_sweep_deg"),
                        fin.le_sweep_deg,
                        Open(-80.0),
                        Open(80.0),
                        "deg",
                    )
                    .to_radians(),
                le_position_m: self.range(
                    &fk("le_position_m"),
                    fin.le_position_m,
                    Closed(0.0),
                    Closed((total - root).max(0.0)),
                    "m",
                ),
                thickness: self.fin_thickness(&fk, fin),
                profile: self
                    .fin_profile(&fk("profile"), &fin.profile)
                    .unwrap_or(FinProfile::DoubleWedge),
            });
        }
        let m = &e.mass;
        let liftoff = self.range(
            &format!("{k}.mass.liftoff_kg"),
            m.liftoff_kg,
            Open(0.0),
            Closed(1e7),
            "kg",
        );
        let prop = self.range(
            &format!("{k}.mass.propellant_kg"),
            m.propellant_kg,
            Open(0.0),
            Open(liftoff),
            "kg",
        );
        let coast = self.range(
            &format!("{k}.mass.coast_kg"),
            m.coast_kg,
            Open(0.0),
            Closed(liftoff - prop),
            "kg",
        );
        let motor = self.motor(path, &e.motor, prop);
        Some(ExplicitVehicle {
            configuration: aero::Configuration {
                nose: aero::Nose {
                    shape: shape?,
                    length_m: nose_len,
                    base_diameter_m: d,
                },
                body: aero::Body {
                    diameter_m: d,
                    length_m: body_len,
                },
                boattail,
                fin_sets,
            },
            liftoff_kg: liftoff,
            propellant_kg: prop,
            coast_kg: coast,
            motor: motor?,
        })
    }

    fn motor(
        &mut self,
        path: &Path,
        m: &file::ExplicitMotorFile,
        propellant_kg: f64,
    ) -> Option<dynamics::flight::Motor> {
        use Bound::*;
        let k = "vehicle.explicit.motor";
        match self.choice(&format!("{k}.kind"), &m.kind, &["constant", "curve"])? {
            "constant" => {
                let (Some(t), Some(tb)) = (m.thrust_n, m.burn_time_s) else {
                    self.problem(
                        &format!("{k}.kind"),
                        "kind = \"constant\" needs thrust_n and burn_time_s".into(),
                    );
                    return None;
                };
                Some(dynamics::flight::Motor::Constant {
                    thrust_n: self.range(&format!("{k}.thrust_n"), t, Open(0.0), Closed(1e8), "N"),
                    burn_time_s: self.range(
                        &format!("{k}.burn_time_s"),
                        tb,
                        Open(0.0),
                        Closed(1000.0),
                        "s",
                    ),
                    propellant_kg,
                })
            }
            _ => {
                let Some(file) = &m.file else {
                    self.problem(
                        &format!("{k}.kind"),
                        "kind = \"curve\" needs file = \"motor.eng\"".into(),
                    );
                    return None;
                };
                let eng_path = path.parent().unwrap_or(Path::new(".")).join(file);
                match dynamics::flight::propulsion::eng::read(&eng_path) {
                    Ok(curve)
                        if (curve.propellant_kg - propellant_kg).abs() > 0.01 * propellant_kg =>
                    {
                        self.problem(
                            "vehicle.explicit.mass.propellant_kg",
                            format!(
                                "{propellant_kg} kg differs from the {} kg of propellant in the thrust curve {} (more than 1 %); the burn would not use the curve's impulse consistently",
                                curve.propellant_kg,
                                eng_path.display()
                            ),
                        );
                        None
                    }
                    Ok(curve) => match curve.into_thrust_curve(propellant_kg) {
                        Ok(c) => Some(dynamics::flight::Motor::Curve(c)),
                        Err(e) => {
                            self.problem(&format!("{k}.file"), format!("{e}"));
                            None
                        }
                    },
                    Err(e) => {
                        self.problem(&format!("{k}.file"), format!("{e}"));
                        None
                    }
                }
            }
        }
    }

    fn grid(&mut self, key: &str, r: &file::RangeFile, unit: &str) -> Vec<f64> {
        use Bound::*;
        let min = self.range(&format!("{key}.min"), r.min, Open(0.0), Unbounded, unit);
        let max = self.range(&format!("{key}.max"), r.max, Closed(min), Unbounded, unit);
        let step = self.range(&format!("{key}.step"), r.step, Open(0.0), Unbounded, unit);
        if !(min > 0.0 && max >= min && step > 0.0) {
            return Vec::new();
        }
        let n = ((max - min) / step + 1e-9).floor() as usize + 1;
        if n > 2000 {
            self.problem(
                &format!("{key}.step"),
                format!("{step} gives {n} grid values; allowed: at most 2000"),
            );
            return Vec::new();
        }
        (0..n).map(|i| min + step * i as f64).collect()
    }

    fn design(&mut self, d: &file::DesignFile) -> DesignSpace {
        use Bound::*;
        if d.payloads_kg.is_empty() {
            self.problem(
                "design.payloads_kg",
                "needs at least one payload mass".into(),
            );
        }
        for (i, &p) in d.payloads_kg.iter().enumerate() {
            self.range(
                &format!("design.payloads_kg[{i}]"),
                p,
                Closed(0.0),
                Closed(1e5),
                "kg",
            );
        }
        if d.microgravity_targets_s.is_empty() {
            self.problem(
                "design.microgravity_targets_s",
                "needs at least one target".into(),
            );
        }
        for (i, &t) in d.microgravity_targets_s.iter().enumerate() {
            self.range(
                &format!("design.microgravity_targets_s[{i}]"),
                t,
                Open(0.0),
                Closed(7200.0),
                "s",
            );
        }
        let smin = self.range(
            "design.slenderness.min",
            d.slenderness.min,
            Closed(1.0),
            Unbounded,
            "",
        );
        let smax = self.range(
            "design.slenderness.max",
            d.slenderness.max,
            Open(smin),
            Closed(100.0),
            "",
        );
        DesignSpace {
            payloads_kg: d.payloads_kg.clone(),
            microgravity_targets_s: d.microgravity_targets_s.clone(),
            lengths_m: self.grid("design.length_m", &d.length_m, "m"),
            diameters_m: self.grid("design.diameter_m", &d.diameter_m, "m"),
            slenderness_min: smin,
            slenderness_max: smax,
            length_tolerance_m: self.range(
                "design.length_tolerance_m",
                d.length_tolerance_m,
                Open(0.0),
                Closed(0.5),
                "m",
            ),
            diameter_tolerance_m: self.range(
                "design.diameter_tolerance_m",
                d.diameter_tolerance_m,
                Open(0.0),
                Closed(0.05),
                "m",
            ),
            max_q_alpha_total_pa_deg: self.range(
                "design.max_q_alpha_total_pa_deg",
                d.max_q_alpha_total_pa_deg,
                Open(0.0),
                Unbounded,
                "Pa deg",
            ),
        }
    }

    fn guidance(&mut self, g: &file::GuidanceFile) -> Option<GuidanceSpec> {
        use Bound::*;
        let law = self.choice(
            "guidance.law",
            &g.law,
            &["constant_attitude", "near_radial", "sun_pointing"],
        )?;
        let not_for = |this: &mut Self, name: &str, v: Option<f64>| {
            if v.is_some() {
                this.problem(
                    &format!("guidance.{name}"),
                    format!("is not a parameter of law \"{law}\""),
                );
            }
        };
        match law {
            "constant_attitude" => {
                not_for(self, "eta_deg", g.eta_deg);
                not_for(self, "iota_s_deg", g.iota_s_deg);
                Some(GuidanceSpec::ConstantAttitude {
                    roll_rad: self
                        .range(
                            "guidance.roll_deg",
                            g.roll_deg.unwrap_or(0.0),
                            Open(-180.0),
                            Closed(180.0),
                            "deg",
                        )
                        .to_radians(),
                    pitch_rad: g.pitch_deg.map(|p| {
                        self.range("guidance.pitch_deg", p, Open(-90.0), Closed(90.0), "deg")
                            .to_radians()
                    }),
                    yaw_rad: g.yaw_deg.map(|p| {
                        self.range("guidance.yaw_deg", p, Closed(0.0), Open(360.0), "deg")
                            .to_radians()
                    }),
                })
            }
            "near_radial" => {
                for (n, v) in [
                    ("roll_deg", g.roll_deg),
                    ("pitch_deg", g.pitch_deg),
                    ("yaw_deg", g.yaw_deg),
                    ("eta_deg", g.eta_deg),
                    ("iota_s_deg", g.iota_s_deg),
                ] {
                    not_for(self, n, v);
                }
                Some(GuidanceSpec::NearRadial)
            }
            _ => {
                for (n, v) in [
                    ("roll_deg", g.roll_deg),
                    ("pitch_deg", g.pitch_deg),
                    ("yaw_deg", g.yaw_deg),
                ] {
                    not_for(self, n, v);
                }
                let Some(eta) = g.eta_deg else {
                    self.problem(
                        "guidance.law",
                        "law \"sun_pointing\" needs eta_deg (the paper's 10)".into(),
                    );
                    return None;
                };
                Some(GuidanceSpec::SunPointing {
                    eta_rad: self
                        .range("guidance.eta_deg", eta, Open(0.0), Open(90.0), "deg")
                        .to_radians(),
                    iota_s_rad: self
                        .range(
                            "guidance.iota_s_deg",
                            g.iota_s_deg.unwrap_or(0.0),
                            Open(-180.0),
                            Closed(180.0),
                            "deg",
                        )
                        .to_radians(),
                })
            }
        }
    }

    fn axis(
        &mut self,
        key: &str,
        values: &[f64],
        lo: Bound,
        hi: Bound,
        unit: &str,
        from_zero: bool,
    ) {
        if values.is_empty() {
            self.problem(key, "must not be empty".into());
            return;
        }
        for (i, &v) in values.iter().enumerate() {
            self.range(&format!("{key}[{i}]"), v, lo, hi, unit);
        }
        if let Some(i) = values.windows(2).position(|w| !(w[1] > w[0])) {
            self.problem(
                key,
                format!(
                    "must increase strictly; value {} at index {} follows {}",
                    values[i + 1],
                    i + 1,
                    values[i]
                ),
            );
        }
        if from_zero && values[0] != 0.0 {
            self.problem(
                key,
                format!(
                    "must start at 0 (negative angles come from symmetry), not {}",
                    values[0]
                ),
            );
        }
    }

    fn aero(
        &mut self,
        path: &Path,
        a: Option<&file::AeroFile>,
    ) -> (Option<AeroSource>, Option<TableAxes>) {
        use Bound::*;
        let default = TableAxes::paper_default();
        let Some(a) = a else {
            return (Some(AeroSource::Predicted), Some(default));
        };
        let source = {
            let s = a.source.as_deref().unwrap_or("predicted");
            match self.choice(
                "aero.source",
                s,
                &["predicted", "datcom_for006", "datcom_for042", "rasaero"],
            ) {
                Some("predicted") => {
                    if a.path.is_some() {
                        self.problem(
                            "aero.path",
                            "is only read when aero.source is an import format".into(),
                        );
                    }
                    Some(AeroSource::Predicted)
                }
                Some(fmt) => {
                    let format = match fmt {
                        "datcom_for006" => ImportFormat::DatcomFor006,
                        "datcom_for042" => ImportFormat::DatcomFor042,
                        _ => ImportFormat::RasAero,
                    };
                    let options = aero::import::ImportOptions {
                        reference_area_m2: a.reference_area_m2.map(|v| {
                            self.range("aero.reference_area_m2", v, Open(0.0), Closed(1e3), "m^2")
                        }),
                        reynolds_length_m: match a.reference_length_m {
                            Some(v) => Some(self.range(
                                "aero.reference_length_m",
                                v,
                                Open(0.0),
                                Closed(500.0),
                                "m",
                            )),
                            None => {
                                self.problem("aero.source", format!("source \"{fmt}\" needs aero.reference_length_m (the Reynolds length)"));
                                None
                            }
                        },
                        datcom_length_unit_m: a.datcom_length_unit_m.map(|v| {
                            self.range("aero.datcom_length_unit_m", v, Open(0.0), Closed(10.0), "m")
                        }),
                        rasaero_power: match a
                            .rasaero_power
                            .as_deref()
                            .map(|p| self.choice("aero.rasaero_power", p, &["off", "on"]))
                        {
                            Some(Some("on")) => aero::import::RasAeroPower::On,
                            _ => aero::import::RasAeroPower::Off,
                        },
                        axisymmetric_sideslip: true,
                    };
                    match &a.path {
                        Some(p) => Some(AeroSource::Imported {
                            path: path.parent().unwrap_or(Path::new(".")).join(p),
                            format,
                            options,
                        }),
                        None => {
                            self.problem(
                                "aero.source",
                                format!("source \"{fmt}\" needs aero.path"),
                            );
                            None
                        }
                    }
                }
                None => None,
            }
        };
        let mach = a.mach.clone().unwrap_or(default.mach.clone());
        let reynolds = a.reynolds.clone().unwrap_or(default.reynolds.clone());
        let alpha_deg = a
            .alpha_deg
            .clone()
            .unwrap_or(default.alpha_rad.iter().map(|x| x.to_degrees()).collect());
        let beta_deg = a
            .beta_deg
            .clone()
            .unwrap_or(default.beta_rad.iter().map(|x| x.to_degrees()).collect());
        let before = self.problems.len();
        self.axis("aero.mach", &mach, Open(0.0), Closed(30.0), "", false);
        self.axis(
            "aero.reynolds",
            &reynolds,
            Open(0.0),
            Closed(1e11),
            "",
            false,
        );
        self.axis(
            "aero.alpha_deg",
            &alpha_deg,
            Closed(0.0),
            Closed(30.0),
            "deg",
            true,
        );
        self.axis(
            "aero.beta_deg",
            &beta_deg,
            Closed(0.0),
            Closed(30.0),
            "deg",
            true,
        );
        let axes = (self.problems.len() == before).then(|| TableAxes {
            mach,
            reynolds,
            alpha_rad: alpha_deg.iter().map(|x| x.to_radians()).collect(),
            beta_rad: beta_deg.iter().map(|x| x.to_radians()).collect(),
        });
        (source, axes)
    }

    fn flight(&mut self, f: Option<&file::FlightFile>, launch: Option<&Launch>) -> FlightSettings {
        use Bound::*;
        let empty = file::FlightFile {
            formulation: None,
            rtol: None,
            atol_position_m: None,
            atol_velocity_m_s: None,
            atol_mass_kg: None,
            aero_ceiling_km: None,
            microgravity_altitude_km: None,
            max_time_s: None,
            descent_attitude: None,
        };
        let f = f.unwrap_or(&empty);
        let formulation = match self.choice(
            "flight.formulation",
            f.formulation.as_deref().unwrap_or("cartesian"),
            &["cartesian", "spherical"],
        ) {
            Some("spherical") => {
                if launch.is_some_and(|l| {
                    l.elevation_rad >= std::f64::consts::FRAC_PI_2 - 1e-9 || l.speed_m_s <= 0.0
                }) {
                    self.problem(
                        "flight.formulation",
                        "\"spherical\" (eq. 22) is singular at a vertical launch or zero speed; use \"cartesian\"".into(),
                    );
                }
                Formulation::Spherical
            }
            _ => Formulation::Cartesian,
        };
        FlightSettings {
            formulation,
            rtol: self.range(
                "flight.rtol",
                f.rtol.unwrap_or(1e-9),
                Closed(1e-14),
                Closed(1e-2),
                "",
            ),
            atol_position_m: self.range(
                "flight.atol_position_m",
                f.atol_position_m.unwrap_or(1e-3),
                Open(0.0),
                Closed(1e3),
                "m",
            ),
            atol_velocity_m_s: self.range(
                "flight.atol_velocity_m_s",
                f.atol_velocity_m_s.unwrap_or(1e-6),
                Open(0.0),
                Closed(10.0),
                "m/s",
            ),
            atol_mass_kg: self.range(
                "flight.atol_mass_kg",
                f.atol_mass_kg.unwrap_or(1e-6),
                Open(0.0),
                Closed(10.0),
                "kg",
            ),
            aero_ceiling_m: 1e3
                * self.range(
                    "flight.aero_ceiling_km",
                    f.aero_ceiling_km.unwrap_or(100.0),
                    Open(0.0),
                    Closed(1000.0),
                    "km",
                ),
            microgravity_altitude_m: 1e3
                * self.range(
                    "flight.microgravity_altitude_km",
                    f.microgravity_altitude_km.unwrap_or(100.0),
                    Open(0.0),
                    Closed(2000.0),
                    "km",
                ),
            max_time_s: self.range(
                "flight.max_time_s",
                f.max_time_s.unwrap_or(3600.0),
                Open(0.0),
                Closed(86_400.0),
                "s",
            ),
            descent_attitude: match self.choice(
                "flight.descent_attitude",
                f.descent_attitude.as_deref().unwrap_or("weathervane"),
                &["weathervane", "guidance"],
            ) {
                Some("guidance") => dynamics::flight::DescentAttitude::Guidance,
                _ => dynamics::flight::DescentAttitude::Weathervane,
            },
        }
    }

    fn output(&mut self, o: Option<&file::OutputFile>, name: &str) -> Option<OutputSettings> {
        use Bound::*;
        let default_dir = PathBuf::from("out").join(slug(name));
        let Some(o) = o else {
            return Some(OutputSettings {
                directory: default_dir,
                log: LogSelection::Optima,
                sample_rate_hz: 10.0,
                plots: true,
            });
        };
        let log = match self.choice(
            "output.log",
            o.log.as_deref().unwrap_or("optima"),
            &["none", "optima", "all"],
        )? {
            "none" => LogSelection::None,
            "all" => LogSelection::All,
            _ => LogSelection::Optima,
        };
        if o.directory.as_deref().is_some_and(|d| d.trim().is_empty()) {
            self.problem("output.directory", "must not be empty".into());
        }
        Some(OutputSettings {
            directory: o
                .directory
                .as_ref()
                .map(PathBuf::from)
                .unwrap_or(default_dir),
            log,
            sample_rate_hz: self.range(
                "output.sample_rate_hz",
                o.sample_rate_hz.unwrap_or(10.0),
                Open(0.0),
                Closed(1000.0),
                "Hz",
            ),
            plots: o.plots.unwrap_or(true),
        })
    }
}

/// A file-name-safe version of a mission name.
pub fn slug(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    let s = s.trim_matches('_').to_string();
    if s.is_empty() { "mission".into() } else { s }
}
