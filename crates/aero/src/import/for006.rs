//! Missile DATCOM printed output `for006.dat` (layout in the module docs of [`super`]).
//!
//! Completeness against the file's own declaration: the input cards DATCOM echoes (`CASE
//! INPUTS ... FOLLOWING ARE THE CARDS INPUT FOR THIS CASE`) hold the `$FLTCON` namelist with
//! `NMACH`, `MACH`, `NALPHA`; when present, every declared Mach number must have its force
//! table and every force table `NALPHA` rows, so that a file cut short is refused instead of
//! becoming a smaller table. A file that ends inside a flight-condition block or a force table
//! is refused too.

use super::point::{Ctx, Parsed, Point, Short};
use super::validate;
use crate::{AeroError, BodyCoefficients};

fn unit_length_m(unit: &str) -> Option<f64> {
    match unit.trim().to_ascii_uppercase().as_str() {
        "M" => Some(1.0),
        "FT" => Some(0.3048),
        "IN" => Some(0.0254),
        "CM" => Some(0.01),
        "MM" => Some(0.001),
        _ => None,
    }
}

/// The number (and the word after it) that follows `key` and an `=` on `line`.
fn after_key<'l>(line: &'l str, key: &str) -> Option<(&'l str, Option<&'l str>)> {
    let start = line.find(key)? + key.len();
    let rest = line[start..].trim_start().strip_prefix('=')?;
    let mut it = rest.split_whitespace();
    let value = it.next()?;
    Some((value, it.next()))
}

#[derive(Debug, Default, Clone, Copy)]
struct Condition {
    line: usize,
    mach: Option<f64>,
    reynolds_per_m: Option<f64>,
    altitude: Option<f64>,
    beta_deg: Option<f64>,
    roll_deg: Option<f64>,
    area_m2: Option<f64>,
}

/// The flight conditions a file declares in its echoed `$FLTCON` namelist.
#[derive(Debug, Default)]
struct Declared {
    line: usize,
    nmach: Option<f64>,
    mach: Vec<f64>,
    nalpha: Option<f64>,
}

/// Printed Mach numbers (`F10.2`) match declared ones to half their last digit.
const PRINTED_MACH_TOLERANCE: f64 = 0.005 + 1e-9;

/// The first `$FLTCON` namelist echoed without card numbers, if any.
fn declared(lines: &[&str]) -> Option<Declared> {
    let start = lines.iter().position(|l| {
        l.split_whitespace()
            .next()
            .is_some_and(|t| t.eq_ignore_ascii_case("$FLTCON"))
    })?;
    let mut d = Declared {
        line: start + 1,
        ..Default::default()
    };
    let mut name = String::new();
    let mut first = true;
    'lines: for l in &lines[start..] {
        let l = if first {
            first = false;
            l.trim_start().get(7..).unwrap_or("")
        } else {
            l
        };
        for token in l.split(|c: char| c == ',' || c.is_whitespace()) {
            let (token, end) = match token.split_once('$') {
                Some((t, _)) => (t, true),
                None => (token, false),
            };
            let value = match token.split_once('=') {
                Some((n, v)) => {
                    name = n.split('(').next().unwrap_or("").to_ascii_uppercase();
                    v
                }
                None => token,
            };
            if let Ok(x) = value.replace(['D', 'd'], "E").parse::<f64>() {
                match name.as_str() {
                    "NMACH" => d.nmach = Some(x),
                    "NALPHA" => d.nalpha = Some(x),
                    "MACH" if d.mach.len() < validate::MAX_AXIS_KNOTS => d.mach.push(x),
                    _ => {}
                }
            }
            if end {
                break 'lines;
            }
        }
    }
    Some(d)
}

pub(super) fn parse(text: &str, ctx: &Ctx, length_m: f64) -> Result<Parsed, AeroError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut points = Vec::new();
    let mut area: Option<(f64, usize)> = None;
    let mut cond: Option<Condition> = None;
    // (Mach, first line, rows) of each force table
    let mut tables: Vec<(f64, usize, usize)> = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let n = i + 1;
        let l = lines[i];
        if l.contains("FLIGHT CONDITIONS AND REFERENCE QUANTITIES") {
            cond = Some(Condition {
                line: n,
                ..Default::default()
            });
            i += 1;
            continue;
        }
        let Some(c) = cond.as_mut() else {
            i += 1;
            continue;
        };
        if let Some((v, _)) = after_key(l, "MACH NO") {
            let m = ctx.num(n, "MACH NO", v)?;
            c.mach = Some(validate::mach(ctx, n, "MACH NO", m)?);
        }
        if let Some((v, unit)) = after_key(l, "REYNOLDS NO") {
            let re = ctx.num(n, "REYNOLDS NO", v)?;
            let re = validate::reynolds(ctx, n, "REYNOLDS NO", re)?;
            let unit = unit.unwrap_or("");
            let per = unit
                .strip_prefix('/')
                .and_then(unit_length_m)
                .ok_or_else(|| {
                    ctx.err(
                        n,
                        format!("REYNOLDS NO: unknown unit {:?}", super::point::clip(unit)),
                    )
                })?;
            c.reynolds_per_m = Some(re / per);
        }
        if let Some((v, _)) = after_key(l, "ALTITUDE") {
            c.altitude = Some(ctx.num(n, "ALTITUDE", v)?);
        }
        if let Some((v, _)) = after_key(l, "SIDESLIP") {
            let b = ctx.num(n, "SIDESLIP", v)?;
            c.beta_deg = Some(validate::incidence_deg(ctx, n, "SIDESLIP", b)?);
        }
        if let Some((v, _)) = after_key(l, "ROLL") {
            c.roll_deg = Some(ctx.num(n, "ROLL", v)?);
        }
        if let Some((v, unit)) = after_key(l, "REF AREA") {
            let a = ctx.num(n, "REF AREA", v)?;
            let unit = unit.unwrap_or("");
            let u = unit
                .strip_suffix("**2")
                .and_then(unit_length_m)
                .ok_or_else(|| {
                    ctx.err(
                        n,
                        format!("REF AREA: unknown unit {:?}", super::point::clip(unit)),
                    )
                })?;
            let a = validate::range(ctx, n, "REF AREA", a * u * u, (0.0, true), 1e6, "m^2")?;
            c.area_m2 = Some(a);
        }
        let header: Vec<&str> = l.split_whitespace().collect();
        let is_force_table =
            header.first() == Some(&"ALPHA") && header.contains(&"CN") && header.contains(&"CA");
        if !is_force_table {
            i += 1;
            continue;
        }
        // the static force table of this flight condition
        let col = |name: &str| header.iter().position(|h| *h == name);
        let (ia, icy) = (0, col("CY"));
        let (Some(icn), Some(ica)) = (col("CN"), col("CA")) else {
            unreachable!("checked above")
        };
        let c = *c;
        let mach = c
            .mach
            .ok_or_else(|| ctx.err(n, format!("no 'MACH NO =' since line {}", c.line)))?;
        let re_per_m = c
            .reynolds_per_m
            .ok_or_else(|| ctx.err(n, format!("no 'REYNOLDS NO =' since line {}", c.line)))?;
        let re = validate::reynolds(ctx, c.line, "REYNOLDS NO x length", re_per_m * length_m)?;
        let beta_deg = c
            .beta_deg
            .ok_or_else(|| ctx.err(n, format!("no 'SIDESLIP =' since line {}", c.line)))?;
        if let Some(r) = c.roll_deg.filter(|r| *r != 0.0) {
            return Err(ctx.err(
                c.line,
                format!(
                    "ROLL = {} deg: only roll angle 0 can be tabulated",
                    Short(r)
                ),
            ));
        }
        if let Some(a) = c.area_m2 {
            match area {
                None => area = Some((a, n)),
                Some((a0, l0)) if (a - a0).abs() > 1e-9 * a0 => {
                    return Err(ctx.err(
                        n,
                        format!(
                            "REF AREA {} m^2 differs from the {} m^2 of line {l0}: one table has \
                             one reference area",
                            Short(a),
                            Short(a0)
                        ),
                    ));
                }
                _ => {}
            }
        }
        if icy.is_none() && beta_deg != 0.0 {
            return Err(ctx.err(n, "no CY column at non-zero sideslip"));
        }
        let mut j = i + 1;
        let mut rows = 0;
        let mut ended = false;
        while j < lines.len() {
            let row = lines[j].trim();
            let nj = j + 1;
            if row.is_empty() {
                if rows > 0 {
                    ended = true;
                    break;
                }
                j += 1;
                continue;
            }
            let fields: Vec<&str> = row.split_whitespace().collect();
            if ctx.num(nj, "ALPHA", fields[0]).is_err() {
                ended = true;
                break; // the table ended
            }
            if fields.len() != header.len() {
                return Err(ctx.err(
                    nj,
                    format!(
                        "expected {} values ({}), found {}",
                        header.len(),
                        header.join(" "),
                        fields.len()
                    ),
                ));
            }
            validate::row_count(ctx, nj, points.len())?;
            let alpha_deg = ctx.num(nj, "ALPHA", fields[ia])?;
            let alpha_deg = validate::incidence_deg(ctx, nj, "ALPHA", alpha_deg)?;
            let body = BodyCoefficients {
                cn: ctx.num(nj, "CN", fields[icn])?,
                ca: ctx.num(nj, "CA", fields[ica])?,
                cy: match icy {
                    Some(k) => ctx.num(nj, "CY", fields[k])?,
                    None => 0.0,
                },
            };
            let p = Point {
                line: nj,
                mach,
                reynolds: Some(re),
                altitude: c.altitude,
                alpha_rad: alpha_deg.to_radians(),
                beta_rad: beta_deg.to_radians(),
                body,
            };
            validate::coefficients(ctx, &p, ["CA", "CN", "CY"])?;
            points.push(p);
            rows += 1;
            j += 1;
        }
        if rows == 0 {
            return Err(ctx.err(n, "force table without rows"));
        }
        if !ended {
            return Err(ctx.err(
                j,
                format!(
                    "the file ends inside the force table of line {n} (mach {}): it is cut short",
                    Short(mach)
                ),
            ));
        }
        tables.push((mach, n, rows));
        // one force table per flight-condition block
        cond = None;
        i = j;
    }
    if let Some(c) = cond {
        return Err(ctx.err(
            c.line,
            "the file ends inside this flight-condition block, before its force table: it is \
             cut short",
        ));
    }
    if points.is_empty() {
        return Err(ctx.err(
            1,
            "no 'FLIGHT CONDITIONS AND REFERENCE QUANTITIES' block with an ALPHA CN ... CA table",
        ));
    }
    if let Some(d) = declared(&lines) {
        complete(ctx, &d, &tables)?;
    }
    Ok(Parsed {
        points,
        area_m2: area.map(|a| a.0),
    })
}

/// The force tables read against the file's declared cases.
fn complete(ctx: &Ctx, d: &Declared, tables: &[(f64, usize, usize)]) -> Result<(), AeroError> {
    if let Some(nmach) = d.nmach
        && !d.mach.is_empty()
        && nmach != d.mach.len() as f64
    {
        return Err(ctx.err(
            d.line,
            format!(
                "$FLTCON declares NMACH = {} but lists {} MACH values",
                Short(nmach),
                d.mach.len()
            ),
        ));
    }
    let missing: Vec<String> = d
        .mach
        .iter()
        .filter(|m| {
            !tables
                .iter()
                .any(|t| (t.0 - **m).abs() <= PRINTED_MACH_TOLERANCE)
        })
        .map(|m| Short(*m).to_string())
        .collect();
    if !missing.is_empty() {
        return Err(ctx.err(
            d.line,
            format!(
                "$FLTCON declares {} Mach numbers but the file has no force table for mach {} \
                 (the file is cut short, or DATCOM stopped early)",
                d.mach.len(),
                missing.join(", ")
            ),
        ));
    }
    if let Some(nalpha) = d.nalpha
        && let Some(t) = tables.iter().find(|t| t.2 as f64 != nalpha)
    {
        return Err(ctx.err(
            t.1,
            format!(
                "the force table of mach {} has {} rows, but $FLTCON (line {}) declares \
                 NALPHA = {}",
                Short(t.0),
                t.2,
                d.line,
                Short(nalpha)
            ),
        ));
    }
    Ok(())
}
