//! JSON values shared by the messages: times, vectors and quaternions through the guard.

use nalgebra::{UnitQuaternion, Vector3};
use serde_json::{Value, json};

use crate::OutputError;
use crate::finite::FiniteGuard;

/// `{sec, nsec}` of a Unix time in nanoseconds.
pub fn time_json(unix_nanos: u64) -> Value {
    json!({ "sec": unix_nanos / 1_000_000_000, "nsec": unix_nanos % 1_000_000_000 })
}

/// Splits a Unix time in nanoseconds into (sec, nsec).
pub fn sec_nsec(unix_nanos: u64) -> (u64, u32) {
    (
        unix_nanos / 1_000_000_000,
        (unix_nanos % 1_000_000_000) as u32,
    )
}

/// `{x, y, z}` with every component through the guard.
pub fn vec3_json(g: &mut FiniteGuard, field: &str, v: &Vector3<f64>) -> Result<Value, OutputError> {
    Ok(json!({
        "x": g.num_lazy(|| format!("{field}.x"), v.x)?,
        "y": g.num_lazy(|| format!("{field}.y"), v.y)?,
        "z": g.num_lazy(|| format!("{field}.z"), v.z)?,
    }))
}

/// `{x, y, z, w}` with every component through the guard.
pub fn quat_json(
    g: &mut FiniteGuard,
    field: &str,
    q: &UnitQuaternion<f64>,
) -> Result<Value, OutputError> {
    let c = q.coords; // (i, j, k, w)
    Ok(json!({
        "x": g.num_lazy(|| format!("{field}.x"), c.x)?,
        "y": g.num_lazy(|| format!("{field}.y"), c.y)?,
        "z": g.num_lazy(|| format!("{field}.z"), c.z)?,
        "w": g.num_lazy(|| format!("{field}.w"), c.w)?,
    }))
}
