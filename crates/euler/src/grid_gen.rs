//! Generation of the body-fitted C-type grid: body nodes clustered at the tip, the nose joint
//! and (optionally) the afterbody breaks; straight rays from the body to an outer hyperbola
//! ahead of the bow shock (Billig 1967), geometrically stretched towards the wall.

use std::f64::consts::PI;

use crate::body::{Body, Outer};
use crate::error::EulerError;
use crate::grid::Grid;
use crate::options::{AfterbodyClustering, EulerOptions};

/// Places n+1 nodes on [0, 1] with node density proportional to `density(t)`.
fn distribute(n: usize, density: &dyn Fn(f64) -> f64) -> Vec<f64> {
    const M: usize = 4000;
    let mut cum = vec![0.0; M + 1];
    for k in 0..M {
        let (t0, t1) = (k as f64 / M as f64, (k + 1) as f64 / M as f64);
        cum[k + 1] = cum[k] + 0.5 * (density(t0) + density(t1)) * (t1 - t0);
    }
    let total = cum[M];
    let mut out = Vec::with_capacity(n + 1);
    let mut k = 0;
    for m in 0..=n {
        let target = total * m as f64 / n as f64;
        while k < M - 1 && cum[k + 1] < target {
            k += 1;
        }
        let f = ((target - cum[k]) / (cum[k + 1] - cum[k])).clamp(0.0, 1.0);
        out.push((k as f64 + f) / M as f64);
    }
    out[0] = 0.0;
    out[n] = 1.0;
    out
}

pub(crate) fn build_grid(
    profile: &dyn Fn(f64) -> f64,
    fineness: f64,
    mach: f64,
    opts: &EulerOptions,
) -> Result<Grid, EulerError> {
    let length = 2.0 * fineness;
    let body = Body::new(profile, length, opts.tail_radii)?;
    build_grid_on(&body, mach, opts, 0, &AfterbodyClustering::default())
}

pub(crate) fn build_grid_on(
    body: &Body,
    mach: f64,
    opts: &EulerOptions,
    monitor: usize,
    clus: &AfterbodyClustering,
) -> Result<Grid, EulerError> {
    let m = 1usize << (opts.levels - 1);
    let ni = opts.ni.div_ceil(m) * m;
    let nj = opts.nj.div_ceil(m) * m;
    let length = body.x[body.x.len() - 1 - (body.s_breaks.len() - 1)];
    let s_end = *body.s.last().unwrap();
    let s_j = body.s_joint;
    let nseg = body.s_breaks.len();
    // segment start arclengths
    let mut seg_a = vec![0.0];
    seg_a.extend_from_slice(&body.s_breaks[..nseg - 1]);

    // body node density: clustered at the tip and at the joint (and at afterbody breaks)
    let w_tip = 0.1 * s_j.min(2.0);
    let density = |s: f64| {
        let mut d = 1.0 + 6.0 * (-s / w_tip).exp() + 3.0 * (-(s - s_j).abs() / 0.25).exp();
        if clus.break_peak > 0.0 {
            for &sb in &body.s_breaks[1..nseg - 1] {
                d += clus.break_peak * (-(s - sb).abs() / clus.break_width).exp();
            }
        }
        if clus.sloped_plateau > 0.0 {
            let on_sloped =
                (1..nseg).any(|k| body.sloped[k] && s > seg_a[k] && s < body.s_breaks[k]);
            if on_sloped {
                d += clus.sloped_plateau;
            }
        }
        d
    };
    let n_int = 2000;
    let integ = |a: f64, b: f64| -> f64 {
        (0..n_int)
            .map(|k| {
                density(a + (b - a) * (k as f64 + 0.5) / n_int as f64) * (b - a) / n_int as f64
            })
            .sum()
    };
    let total = integ(0.0, s_end);
    // every segment needs at least one coarsest-level cell (m fine cells)
    if ni < m * nseg {
        return Err(EulerError::Options {
            name: "ni (too few cells for the segments)",
            value: ni as f64,
        });
    }
    let mut breaks = Vec::with_capacity(nseg);
    for k in 0..nseg {
        let b = if k == nseg - 1 {
            ni
        } else {
            let frac = integ(0.0, body.s_breaks[k]) / total;
            let lo = breaks.last().map_or(m, |&p: &usize| p + m);
            (((ni as f64 * frac) / m as f64).round() as usize * m)
                .clamp(lo, ni - m * (nseg - 1 - k))
        };
        breaks.push(b);
    }
    let ni_nose = breaks[0];
    let mut sb: Vec<f64> = vec![0.0];
    let mut prev = 0;
    for k in 0..nseg {
        let (a, b) = (seg_a[k], body.s_breaks[k]);
        let seg = distribute(breaks[k] - prev, &|t| density(a + t * (b - a)));
        sb.extend(seg.into_iter().skip(1).map(|t| a + t * (b - a)));
        prev = breaks[k];
    }
    let pts: Vec<(f64, f64)> = sb.iter().map(|&s| body.at(s)).collect();

    // ray angles: body normal, axis (pi) at the tip, vertical at the outflow; smoothed
    let mut ang = vec![0.0; ni + 1];
    ang[0] = PI;
    for i in 1..ni {
        let (xa, ra) = pts[i - 1];
        let (xb, rb) = pts[i + 1];
        ang[i] = (rb - ra).atan2(xb - xa) + 0.5 * PI;
    }
    ang[ni] = 0.5 * PI;
    for i in 0..=ni {
        if pts[i].0 >= length - 1e-12 && i > ni_nose {
            ang[i] = 0.5 * PI;
        }
    }
    for _ in 0..(ni / 2) {
        let prev = ang.clone();
        for i in 1..ni {
            ang[i] = 0.25 * (prev[i - 1] + 2.0 * prev[i] + prev[i + 1]);
        }
    }

    // outer boundary from Billig's sphere correlations with R_sphere = R (conservative)
    let standoff = 0.143 * (3.24 / (mach * mach)).exp();
    let x0 = -(1.5 * standoff + 0.5) * opts.outer_scale;
    let rc = (1.143 * (0.54 / (mach - 1.0).powf(1.2)).exp()).min(8.0);
    let mu = (1.0 / mach).asin();
    let b = (mu + 12f64.to_radians()).clamp(25f64.to_radians(), 78f64.to_radians());
    let outer = Outer {
        x0,
        c: 1.5 * rc * opts.outer_scale,
        tan_b: b.tan(),
    };

    let mut x = vec![0.0; (ni + 1) * (nj + 1)];
    let mut r = vec![0.0; (ni + 1) * (nj + 1)];
    for i in 0..=ni {
        let (xb, rb) = pts[i];
        let (dx, dr) = (ang[i].cos(), ang[i].sin());
        // ray length to the outer boundary: g(t) = x - x_outer(r) decreases along the ray
        let g = |t: f64| xb + t * dx - outer.x_of_r((rb + t * dr).max(0.0));
        let (mut lo, mut hi) = (0.0, 1.0);
        while g(hi) > 0.0 {
            hi *= 2.0;
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if g(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let d = 0.5 * (lo + hi);
        // geometric stretching with first spacing wall_spacing: solve the exponent a
        let first = opts.wall_spacing.min(0.5 * d / nj as f64);
        let ratio = first / d;
        let f = |a: f64| ((a / nj as f64).exp() - 1.0) / (a.exp() - 1.0) - ratio;
        let (mut alo, mut ahi) = (1e-6, 60.0);
        for _ in 0..100 {
            let mid = 0.5 * (alo + ahi);
            if f(mid) > 0.0 {
                alo = mid;
            } else {
                ahi = mid;
            }
        }
        let a = 0.5 * (alo + ahi);
        for j in 0..=nj {
            let eta = j as f64 / nj as f64;
            let t = d * ((a * eta).exp() - 1.0) / (a.exp() - 1.0);
            let k = i * (nj + 1) + j;
            x[k] = xb + t * dx;
            r[k] = if i == 0 { 0.0 } else { rb + t * dr };
        }
    }
    Grid::from_nodes(ni, nj, x, r, breaks, monitor)
}
