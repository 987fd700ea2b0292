//! The axes prepared for the look-up: knots in the interpolation coordinate, mirrored about 0
//! for the angles, with the data offsets, and the precomputed derivatives along beta.

use crate::pchip::{self, Stencil};

/// One axis prepared for the look-up.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Axis {
    /// Knots in the interpolation coordinate (log10 for Reynolds), mirrored about 0 for the
    /// angles: `[-a_{n-1}, ..., -a_1, 0, a_1, ..., a_{n-1}]`.
    pub(super) knots: Vec<f64>,
    /// For every knot: offset of its data in the interleaved table (real index times stride).
    pub(super) offset: Vec<usize>,
    /// For every knot: true for a mirrored (ghost) knot.
    pub(super) ghost: Vec<bool>,
    /// For every interval: its stencil without a position (see [`Stencil::interval`]).
    intervals: Vec<Stencil>,
    /// Clamp range in the interpolation coordinate.
    lo: f64,
    pub(super) hi: f64,
    /// Coordinates off a length-one axis are not flagged (Reynolds).
    exempt_single: bool,
}

impl Axis {
    pub(super) fn new(
        values: &[f64],
        stride: usize,
        mirrored: bool,
        log: bool,
        exempt_single: bool,
    ) -> Self {
        let map = |x: f64| if log { x.log10() } else { x };
        let mut knots = Vec::new();
        let mut offset = Vec::new();
        let mut ghost = Vec::new();
        if mirrored {
            for (i, &x) in values.iter().enumerate().skip(1).rev() {
                knots.push(-map(x));
                offset.push(i * stride);
                ghost.push(true);
            }
        }
        for (i, &x) in values.iter().enumerate() {
            knots.push(map(x));
            offset.push(i * stride);
            ghost.push(false);
        }
        let intervals = (0..knots.len().saturating_sub(1))
            .map(|i| Stencil::interval(&knots, i))
            .collect();
        Axis {
            knots,
            offset,
            ghost,
            intervals,
            lo: map(values[0]),
            hi: map(values[values.len() - 1]),
            exempt_single,
        }
    }

    /// Which side of the axis `x` lies off (the condition [`Axis::locate`] flags): `(below,
    /// above)`.
    pub(super) fn off(&self, x: f64) -> (bool, bool) {
        if self.knots.len() == 1 {
            let off = !self.exempt_single && x != self.lo;
            return (off && x < self.lo, off && !(x < self.lo));
        }
        (x < self.lo, x > self.hi)
    }

    /// Clamps `x`, finds its stencil and writes the data offsets and ghost flags of the
    /// stencil knots. Returns (stencil, clamped).
    #[inline(always)]
    pub(super) fn locate(
        &self,
        x: f64,
        offs: &mut [usize; 4],
        ghosts: &mut [bool; 4],
    ) -> (Stencil, bool) {
        let n = self.knots.len();
        if n == 1 {
            offs[0] = self.offset[0];
            ghosts[0] = false;
            let clamped = !self.exempt_single && x != self.lo;
            return (Stencil::single(), clamped);
        }
        let clamped = !(x >= self.lo && x <= self.hi);
        let xc = if x < self.lo {
            self.lo
        } else if x > self.hi {
            self.hi
        } else {
            x
        };
        let i = pchip::interval(&self.knots, xc);
        let st = self.intervals[i].at(xc);
        let first = i.saturating_sub(1);
        offs[..st.n].copy_from_slice(&self.offset[first..first + st.n]);
        ghosts[..st.n].copy_from_slice(&self.ghost[first..first + st.n]);
        (st, clamped)
    }
}

/// Derivatives along beta on the mirrored beta axis (C_Q odd, C_D and C_L even in beta) at
/// every real knot of every beta line. The knot rules depend on the axis alone: they are made
/// once and applied to every line.
pub(super) fn beta_derivatives(beta: &Axis, data: &[[f64; 3]], nb: usize) -> Vec<[f64; 3]> {
    let mut out = vec![[0.0; 3]; data.len()];
    let n_ext = beta.knots.len();
    if n_ext == 1 {
        return out; // one knot: constant along beta
    }
    let first_real = n_ext - nb;
    let rules: Vec<pchip::KnotRule> = (first_real..n_ext)
        .map(|i| pchip::KnotRule::new(&beta.knots, i))
        .collect();
    let mut line = vec![[0.0; 3]; n_ext];
    for start in (0..data.len()).step_by(nb) {
        for (j, y) in line.iter_mut().enumerate() {
            let [cd, cl, cq] = data[start + beta.offset[j]];
            *y = [cd, cl, if beta.ghost[j] { -cq } else { cq }];
        }
        for (ib, rule) in rules.iter().enumerate() {
            out[start + ib] = rule.apply_k(&line);
        }
    }
    out
}
