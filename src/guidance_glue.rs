//! Builds the guidance law of a mission.

use anyhow::Result;
use dynamics::flight::Launch;
use guidance::{GuidanceLaw, SunPointingOptions};

use crate::mission::GuidanceSpec;

/// The law of `spec` for `launch`.
pub fn build(spec: &GuidanceSpec, launch: &Launch) -> Result<GuidanceLaw> {
    Ok(GuidanceLaw::build(&self::spec(spec, launch)?, launch)?)
}

/// The guidance crate's spec of the mission's law.
pub fn spec(spec: &GuidanceSpec, launch: &Launch) -> Result<guidance::GuidanceSpec> {
    Ok(match *spec {
        GuidanceSpec::ConstantAttitude {
            roll_rad,
            pitch_rad,
            yaw_rad,
        } => {
            let defaults = guidance::ConstantAttitude::from_launch(launch)?.angles_rad();
            guidance::GuidanceSpec::ConstantAttitude(Some([
                roll_rad,
                pitch_rad.unwrap_or(defaults.1),
                yaw_rad.unwrap_or(defaults.2),
            ]))
        }
        GuidanceSpec::NearRadial => guidance::GuidanceSpec::NearRadial(None),
        GuidanceSpec::SunPointing {
            eta_rad,
            iota_s_rad,
        } => guidance::GuidanceSpec::SunPointing(SunPointingOptions {
            cone_half_angle_rad: eta_rad,
            sun_body_angle_rad: iota_s_rad,
        }),
    })
}
