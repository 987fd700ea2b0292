//! Resolving a loaded mission: reading the files it names (an explicit vehicle's `.eng` thrust
//! curve, an imported aerodynamic table). Loading ([`super::Mission::from_toml`]) reads no file;
//! this step reads them all and reports each failure at the mission key that names the file.

use std::path::Path;
use std::sync::Arc;

use aero::AeroTable;
use dynamics::flight::Motor;
use dynamics::flight::propulsion::eng::{EngCurve, EngError};

use super::check::Validator;
use super::error::MissionError;
use super::model::{AeroSource, Mission, MotorSpec, VehicleSpec};

/// What the files named by a mission hold.
#[derive(Debug, Clone)]
pub struct Resolved {
    /// The explicit vehicle's motor (`None` for sized vehicles, whose motor comes from the
    /// sizing of each configuration).
    pub motor: Option<Motor>,
    /// The imported aerodynamic table (`None` for predicted tables).
    pub imported: Option<Arc<AeroTable>>,
}

/// A RASP `.eng` thrust curve (the one call of the dynamics crate's reader).
pub fn read_thrust_curve(path: &Path) -> Result<EngCurve, EngError> {
    dynamics::flight::propulsion::eng::read(path)
}

impl Mission {
    /// Reads every file the mission names, reporting all failures at once.
    pub fn resolve(&self) -> Result<Resolved, MissionError> {
        let mut v = Validator::new(&self.text, Vec::new());
        let motor = match &self.vehicle {
            VehicleSpec::Sized(_) => None,
            VehicleSpec::Explicit(e) => match &e.motor {
                MotorSpec::Constant {
                    thrust_n,
                    burn_time_s,
                } => Some(Motor::Constant {
                    thrust_n: *thrust_n,
                    burn_time_s: *burn_time_s,
                    propellant_kg: e.propellant_kg,
                }),
                MotorSpec::Curve { path } => match read_thrust_curve(path) {
                    Ok(EngCurve {
                        propellant_kg: curve_kg,
                        ..
                    }) if (curve_kg - e.propellant_kg).abs() > 0.01 * e.propellant_kg => {
                        v.problem(
                            "vehicle.explicit.mass.propellant_kg",
                            format!(
                                "{} kg differs from the {curve_kg} kg of propellant in the thrust \
                                 curve {} (more than 1 %); the burn would not use the curve's \
                                 impulse consistently",
                                e.propellant_kg,
                                path.display()
                            ),
                        );
                        None
                    }
                    Ok(curve) => match curve.into_thrust_curve(e.propellant_kg) {
                        Ok(c) => Some(Motor::Curve(c)),
                        Err(err) => {
                            v.problem("vehicle.explicit.motor.file", err.to_string());
                            None
                        }
                    },
                    Err(err) => {
                        v.problem("vehicle.explicit.motor.file", err.to_string());
                        None
                    }
                },
            },
        };
        let imported = match &self.aero_source {
            AeroSource::Predicted => None,
            AeroSource::Imported {
                path,
                format,
                options,
            } => match aero::import::load(path, *format, options) {
                Ok(table) => Some(Arc::new(table)),
                Err(err) => {
                    v.problem("aero.path", err.to_string());
                    None
                }
            },
        };
        if v.problems.is_empty() {
            Ok(Resolved { motor, imported })
        } else {
            Err(MissionError::new(self.path.clone(), v.problems))
        }
    }
}
