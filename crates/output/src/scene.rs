//! The entities of the MCAP writer's 3D scene that are built from the record: the rocket model
//! (from the vehicle outline) and the microgravity level (on the record's Earth).

use dynamics::flight::Phase;
use nalgebra::{UnitQuaternion, Vector3};

use crate::finite::FiniteGuard;
use crate::foxglove::{self as fx, Entity, Rgba};
use crate::geo::SiteFrame;
use crate::{FlightRecord, OutputError};

/// Thickness of the rocket's axis line in screen pixels (see [`rocket_entity`]).
pub(crate) const AXIS_LINE_PX: f64 = 4.0;

/// The rocket as a body cylinder and a nose cone along +x of `base_link`, scaled by `scale`,
/// with the record's outline (the nose at its real length), centred on the rocket's position;
/// after burnout only the ogive (the nose, docs/READING.md item 9) flies on, centred there too
/// (in its place in the whole rocket it would be drawn hundreds of metres ahead of the
/// trajectory's end, apart from it). Along the model's axis, from its tail to the nose tip,
/// a line [`AXIS_LINE_PX`] screen pixels thick (a scale-invariant line primitive): from tens of
/// km the model, 200 times larger, is still one or two pixels wide, the line keeps it visible,
/// and from close up it disappears inside the model.
pub(crate) fn rocket_entity(
    g: &mut FiniteGuard,
    record: &FlightRecord<'_>,
    phase: Phase,
    scale: f64,
) -> Result<Entity, OutputError> {
    let l = record.outline.length_m * scale;
    let d = record.outline.diameter_m * scale;
    let nose = record.outline.nose_length_m * scale;
    // the cylinder primitive's axis is z; turn z onto the body's x (the nose direction)
    let z_to_x = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), std::f64::consts::FRAC_PI_2);
    let mut e = Entity::new("rocket", "base_link", true);
    if phase == Phase::Powered {
        let body = l - nose;
        e.cylinders.push(fx::cylinder(
            g,
            &Vector3::new(-l / 2.0 + body / 2.0, 0.0, 0.0),
            &z_to_x,
            &Vector3::new(d, d, body),
            1.0,
            1.0,
            Rgba(0.85, 0.85, 0.9, 1.0),
        )?);
    }
    let nose_color = Rgba(0.9, 0.2, 0.15, 1.0);
    // the nose's tip: the front of the whole rocket, or of the ogive alone
    let tip_x = if phase == Phase::Powered {
        l / 2.0
    } else {
        nose / 2.0
    };
    e.cylinders.push(fx::cylinder(
        g,
        &Vector3::new(tip_x - nose / 2.0, 0.0, 0.0),
        &z_to_x,
        &Vector3::new(d, d, nose),
        1.0,
        0.0,
        nose_color,
    )?);
    let tail_x = if phase == Phase::Powered {
        -l / 2.0
    } else {
        -nose / 2.0
    };
    e.lines.push(fx::line(
        g,
        fx::LINE_STRIP,
        &[
            Vector3::new(tail_x, 0.0, 0.0),
            Vector3::new(tip_x, 0.0, 0.0),
        ],
        AXIS_LINE_PX,
        nose_color,
    )?);
    Ok(e)
}

/// The microgravity level: a translucent cap of the sphere at `altitude_m`, centred on the
/// site, reaching past the flight's farthest point, and its rim.
pub(crate) fn level_entity(
    g: &mut FiniteGuard,
    site: &SiteFrame,
    altitude_m: f64,
    max_angle_rad: f64,
) -> Result<Entity, OutputError> {
    const RINGS: usize = 8;
    const SECTORS: usize = 48;
    let min_angle = 300_000.0 / site.radius_m; // at least 300 km across the ground
    let cap = (1.3 * max_angle_rad).max(min_angle).min(0.5);
    let mut points = vec![site.shell_point_enu_m(altitude_m, 0.0, 0.0)];
    for r in 1..=RINGS {
        let a = cap * r as f64 / RINGS as f64;
        for k in 0..SECTORS {
            let az = std::f64::consts::TAU * k as f64 / SECTORS as f64;
            points.push(site.shell_point_enu_m(altitude_m, a, az));
        }
    }
    let idx = |ring: usize, k: usize| -> u32 {
        if ring == 0 {
            0
        } else {
            (1 + (ring - 1) * SECTORS + k % SECTORS) as u32
        }
    };
    let mut indices = Vec::new();
    for k in 0..SECTORS {
        indices.extend([idx(0, 0), idx(1, k), idx(1, k + 1)]);
    }
    for r in 1..RINGS {
        for k in 0..SECTORS {
            let (a, b, c, d) = (idx(r, k), idx(r, k + 1), idx(r + 1, k), idx(r + 1, k + 1));
            indices.extend([a, c, b, b, c, d]);
        }
    }
    let rim: Vec<_> = (0..SECTORS)
        .map(|k| points[idx(RINGS, k) as usize])
        .collect();
    let mut e = Entity::new("microgravity_level", "map", false);
    e.triangles.push(fx::triangles(
        g,
        &points,
        &indices,
        Rgba(0.2, 0.5, 1.0, 0.15),
    )?);
    e.lines.push(fx::line(
        g,
        fx::LINE_LOOP,
        &rim,
        1.5,
        Rgba(0.3, 0.6, 1.0, 0.8),
    )?);
    e.texts.push(fx::text(
        g,
        &points[0],
        &format!("{} km", crate::km_text(altitude_m)),
        14.0,
        Rgba(0.5, 0.75, 1.0, 1.0),
    )?);
    Ok(e)
}

/// The Sun arrow, in `rocket_enu` (the rocket's position with ENU axes, frame-locked), so that
/// one message (on `/rocket/sun`, sent once) draws it beside the rocket at every time. It runs
/// parallel to the Sun direction `sun_enu` (need not be unit), offset sideways so that none of
/// it enters the ball that holds the scaled rocket model (the model of [`rocket_entity`] lies
/// inside the ball of radius [`model_radius_m`] about the `base_link` origin, whatever its
/// attitude): every point of the arrow is at least `offset` from the rocket, and `offset` is
/// that radius plus the arrow's own head radius plus one model diameter. The shaft is one model
/// diameter thick, the head three (a sun-pointing rocket is seen beside a thin arrow, not
/// inside a thick one).
pub(crate) fn sun_entity(
    g: &mut FiniteGuard,
    outline: &crate::VehicleOutline,
    model_scale: f64,
    sun_enu: &Vector3<f64>,
) -> Result<Entity, OutputError> {
    let u = sun_enu.normalize();
    let d_model = outline.diameter_m * model_scale;
    let length_m = (5.0 * model_scale * outline.length_m).max(20_000.0);
    let shaft_d = d_model;
    let head_d = 3.0 * d_model;
    // sideways: horizontal and perpendicular to the Sun, or east when the Sun is at the zenith
    let side = u.cross(&Vector3::z());
    let side = if side.norm() > 1e-6 {
        side.normalize()
    } else {
        Vector3::x()
    };
    let offset_m = model_radius_m(outline, model_scale) + head_d / 2.0 + d_model;
    let tail = side * offset_m;
    let mut e = Entity::new("sun_direction", "rocket_enu", true);
    let yellow = Rgba(1.0, 0.85, 0.0, 1.0);
    e.arrows.push(fx::arrow_sized(
        g,
        &tail,
        &u,
        [0.9 * length_m, shaft_d, 0.1 * length_m, head_d],
        yellow,
    )?);
    e.texts.push(fx::text(
        g,
        &(tail + u * length_m * 1.05),
        "Sun",
        14.0,
        yellow,
    )?);
    Ok(e)
}

/// The rocket's label, in `rocket_enu` (frame-locked: one message, on `/rocket/marker`, sent
/// once, draws it at every time): the text "rocket" at a fixed size on the screen, just above the
/// ball that holds the scaled model ([`model_radius_m`]), so that the rocket is found at any
/// zoom.
pub(crate) fn marker_entity(
    g: &mut FiniteGuard,
    outline: &crate::VehicleOutline,
    model_scale: f64,
) -> Result<Entity, OutputError> {
    let mut e = Entity::new("rocket_marker", "rocket_enu", true);
    let above_m = 1.2 * model_radius_m(outline, model_scale);
    e.texts.push(fx::text(
        g,
        &Vector3::new(0.0, 0.0, above_m),
        "rocket",
        15.0,
        Rgba(1.0, 0.45, 0.35, 1.0),
    )?);
    Ok(e)
}

/// Radius of the ball about the `base_link` origin that holds the scaled rocket model of
/// [`rocket_entity`] (a cylinder from -l/2 to l/2 along x of diameter d): the half-diagonal of
/// its axial section, sqrt((l/2)^2 + (d/2)^2), times the scale.
pub(crate) fn model_radius_m(outline: &crate::VehicleOutline, model_scale: f64) -> f64 {
    model_scale * (0.5 * outline.length_m).hypot(0.5 * outline.diameter_m)
}
