//! Assembling a file's points into the (Mach, Reynolds, alpha, beta) grid of an
//! [`AeroTable`] (the Reynolds and sideslip rules are in the module docs of [`super`]).

use std::collections::BTreeMap;

use super::point::{Ctx, Point, Short};
use super::validate;
use crate::table::{GridBuilder, end_slope_1d, interpolate_1d};
use crate::{AeroError, AeroTable, BodyCoefficients};

/// Reynolds knot of a table whose file carries no Reynolds number at all (RASAero): the axis
/// has length one, so the value only appears in the CSV output.
const REYNOLDS_UNRESOLVED: f64 = 1e7;

fn key(x: f64) -> i64 {
    // grid coordinates as printed: equal when equal to 1e-9 relative
    (x * 1e9).round() as i64
}

pub(super) fn assemble(
    points: Vec<Point>,
    ctx: &Ctx,
    area_m2: f64,
    length_m: f64,
    axisymmetric: bool,
) -> Result<AeroTable, AeroError> {
    let points: Vec<Point> = points.into_iter().filter(|p| p.alpha_rad >= 0.0).collect();
    if points.is_empty() {
        return Err(ctx.err(1, "no rows at alpha >= 0"));
    }
    check_size(&points, ctx, axisymmetric)?;
    // Reynolds numbers per (Mach, beta)
    let mut per_condition: BTreeMap<(i64, i64), Vec<&Point>> = BTreeMap::new();
    for p in &points {
        per_condition
            .entry((key(p.mach), key(p.beta_rad)))
            .or_default()
            .push(p);
    }
    let has_re = points.iter().all(|p| p.reynolds.is_some());
    let mut single = true;
    for group in per_condition.values() {
        let distinct = |f: &dyn Fn(&Point) -> Option<f64>| {
            let mut v: Vec<i64> = group
                .iter()
                .filter_map(|p| f(p).map(|x| key(x.log10().max(-300.0) * 1e3)))
                .collect();
            v.sort_unstable();
            v.dedup();
            v.len()
        };
        if has_re {
            if distinct(&|p| p.reynolds) > 1 {
                single = false;
            }
        } else if distinct(&|p| p.altitude.map(|a| a.abs() + 1.0)) > 1 {
            return Err(ctx.err(
                group[0].line,
                format!(
                    "several altitudes at mach {} but no Reynolds number column: the Reynolds \
                     axis cannot be built",
                    Short(group[0].mach)
                ),
            ));
        }
    }
    let single_re = if has_re && single {
        let n = points.len() as f64;
        Some(
            10f64.powf(
                points
                    .iter()
                    .map(|p| p.reynolds.unwrap_or(1.0).log10())
                    .sum::<f64>()
                    / n,
            ),
        )
    } else if has_re {
        None
    } else {
        Some(REYNOLDS_UNRESOLVED)
    };
    let reynolds_of = |p: &Point| single_re.unwrap_or(p.reynolds.unwrap_or(REYNOLDS_UNRESOLVED));

    let mut grid = GridBuilder::new(ctx.source);
    let beta_zero_only = points.iter().all(|p| p.beta_rad == 0.0);
    if axisymmetric && beta_zero_only {
        // group the pitch-plane curves by (Mach, Reynolds)
        let mut curves: BTreeMap<(i64, i64), Vec<&Point>> = BTreeMap::new();
        for p in &points {
            curves
                .entry((key(p.mach), key(reynolds_of(p).log10())))
                .or_default()
                .push(p);
        }
        for curve in curves.values_mut() {
            curve.sort_by(|a, b| a.alpha_rad.total_cmp(&b.alpha_rad));
            for w in curve.windows(2) {
                if key(w[0].alpha_rad) == key(w[1].alpha_rad) {
                    return Err(ctx.err(
                        w[1].line,
                        format!(
                            "duplicate point mach {}, alpha {} deg (first at line {})",
                            Short(w[1].mach),
                            Short(w[1].alpha_rad.to_degrees()),
                            w[0].line
                        ),
                    ));
                }
            }
            extend_axisymmetric(curve, reynolds_of(curve[0]), &mut grid)?;
        }
    } else {
        for p in &points {
            let w = p.body.to_wind(p.alpha_rad, p.beta_rad);
            grid.push(
                p.line,
                [p.mach, reynolds_of(p), p.alpha_rad, p.beta_rad],
                [w.cd, w.cl, w.cq],
            )?;
        }
    }
    grid.finish(area_m2, length_m)
}

/// Rotates one pitch-plane curve C_N(alpha), C_A(alpha) into every (alpha, beta) of the
/// alpha x alpha grid, for a body with axial symmetry.
fn extend_axisymmetric(
    curve: &[&Point],
    reynolds: f64,
    grid: &mut GridBuilder,
) -> Result<(), AeroError> {
    let alpha: Vec<f64> = curve.iter().map(|p| p.alpha_rad).collect();
    // mirrored knots: C_N odd, C_A even in the total angle
    let mut knots = Vec::new();
    let mut cn = Vec::new();
    let mut ca = Vec::new();
    for p in curve.iter().rev().filter(|p| p.alpha_rad > 0.0) {
        knots.push(-p.alpha_rad);
        cn.push(-p.body.cn);
        ca.push(p.body.ca);
    }
    for p in curve {
        knots.push(p.alpha_rad);
        cn.push(p.body.cn);
        ca.push(p.body.ca);
    }
    let a_max = alpha[alpha.len() - 1];
    let slope = end_slope_1d(&knots, &cn);
    let mach = curve[0].mach;
    for (ia, &a) in alpha.iter().enumerate() {
        for &b in &alpha {
            let (sa, cosa) = a.sin_cos();
            let (sb, cb) = b.sin_cos();
            let total = (cosa * cb).clamp(-1.0, 1.0).acos();
            let (cn_t, ca_t) = if total <= a_max {
                (
                    interpolate_1d(&knots, &cn, total),
                    interpolate_1d(&knots, &ca, total),
                )
            } else {
                (cn[cn.len() - 1] + slope * (total - a_max), ca[ca.len() - 1])
            };
            // the normal force opposes the cross-flow (0, sin b, sin a cos b) / sin(alpha_t)
            let s = total.sin();
            let (cy, cn_b) = if s > 0.0 {
                (-cn_t * sb / s, cn_t * sa * cb / s)
            } else {
                (0.0, 0.0)
            };
            let body = BodyCoefficients {
                ca: ca_t,
                cy,
                cn: cn_b,
            };
            let w = body.to_wind(a, b);
            grid.push(curve[ia].line, [mach, reynolds, a, b], [w.cd, w.cl, w.cq])?;
        }
    }
    Ok(())
}

/// Refuses a table of a single Mach number (every look-up would be clamped: what is left of
/// a file cut short) and tables too large to build ([`validate::MAX_AXIS_KNOTS`],
/// [`validate::MAX_TABLE_CELLS`]), before anything is built.
fn check_size(points: &[Point], ctx: &Ctx, axisymmetric: bool) -> Result<(), AeroError> {
    let axis = |name: &str, f: &dyn Fn(&Point) -> f64| {
        validate::knots(ctx, name, points.iter().map(|p| key(f(p))).collect())
    };
    let mach = axis("mach", &|p| p.mach)?;
    if mach < 2 {
        return Err(ctx.err(
            points[0].line,
            format!(
                "the file has one Mach number only ({}); a flight needs a table over Mach (is \
                 the file cut short?)",
                Short(points[0].mach)
            ),
        ));
    }
    let reynolds = axis("reynolds", &|p| p.reynolds.map_or(0.0, |r| r.log10()))?;
    let alpha = axis("alpha", &|p| p.alpha_rad)?;
    let beta = axis("beta", &|p| p.beta_rad)?;
    let beta = if axisymmetric && beta == 1 {
        alpha
    } else {
        beta
    };
    validate::cells(ctx, [mach, reynolds, alpha, beta])
}
