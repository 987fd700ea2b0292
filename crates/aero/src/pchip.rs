//! Local monotone piecewise-cubic Hermite (PCHIP) interpolation on stencils of up to four knots.
//!
//! The knot derivatives are the ones of Fritsch and Carlson, "Monotone piecewise cubic
//! interpolation", SIAM J. Numer. Anal. 17(2) 238-246 (1980), in the weighted-harmonic-mean form
//! of Fritsch and Butland, "A method for constructing local monotone piecewise cubic
//! interpolants", SIAM J. Sci. Stat. Comput. 5(2) 300-304 (1984); the end-point derivative is
//! the shape-preserving three-point formula of Moler, "Numerical Computing with MATLAB" (2004),
//! section 3.4 (`pchip`). Interior derivative at knot k, with slopes `s_b` before and `s_a`
//! after and spacings `h_b`, `h_a`:
//! `d = 0` if `s_b s_a <= 0`, else `(w_b + w_a) / (w_b / s_b + w_a / s_a)` with
//! `w_b = 2 h_a + h_b`, `w_a = h_a + 2 h_b`. Because every derivative depends only on the two
//! adjacent slopes, the interpolant on one interval depends only on the (up to) four knots
//! around it: the "local 4-point stencil".

/// How one end derivative of the interval is formed from the stencil slopes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Deriv {
    /// The slope of stencil interval `0` (two-knot stencil: linear interpolation).
    Linear(usize),
    /// Weighted harmonic mean of slopes `b` and `b + 1` (interior knot).
    Interior {
        /// Index of the slope before the knot.
        b: usize,
        /// Weight on the slope before the knot, `2 h_a + h_b`.
        wb: f64,
        /// Weight on the slope after the knot, `h_a + 2 h_b`.
        wa: f64,
    },
    /// Three-point end formula `c_near s_near + c_far s_far`, then limited.
    End {
        /// Slope of the interval at the end.
        near: usize,
        /// Slope of the next interval inwards.
        far: usize,
        /// `(2 h_near + h_far) / (h_near + h_far)`.
        c_near: f64,
        /// `-h_near / (h_near + h_far)`.
        c_far: f64,
    },
}

/// A position on one axis: the stencil around it and the data-independent weights.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stencil {
    /// Number of knots in the stencil, 1..=4.
    pub n: usize,
    /// Index within the stencil of the interval's left knot.
    pub left: usize,
    /// Inverse spacings of the stencil intervals.
    pub inv_h: [f64; 3],
    /// Hermite basis `h00, h01, h h10, h h11` at the position.
    pub basis: [f64; 4],
    /// Derivative rule at the left knot.
    pub dl: Deriv,
    /// Derivative rule at the right knot.
    pub dr: Deriv,
}

impl Stencil {
    /// The stencil of interval `i` of `knots` (strictly increasing, at least two knots) at
    /// `x` (inside the interval). Knots `i - 1 ..= i + 2` clipped to the axis are used.
    pub(crate) fn new(knots: &[f64], i: usize, x: f64) -> Self {
        let n_knots = knots.len();
        debug_assert!(n_knots >= 2 && i + 1 < n_knots);
        let first = i.saturating_sub(1);
        let last = (i + 2).min(n_knots - 1);
        let n = last - first + 1;
        let left = i - first;
        let mut h = [0.0; 3];
        let mut inv_h = [0.0; 3];
        for j in 0..n - 1 {
            h[j] = knots[first + j + 1] - knots[first + j];
            inv_h[j] = 1.0 / h[j];
        }
        let hi = h[left];
        let t = (x - knots[i]) * inv_h[left];
        let omt = 1.0 - t;
        let basis = [
            (1.0 + 2.0 * t) * omt * omt,
            t * t * (3.0 - 2.0 * t),
            hi * t * omt * omt,
            hi * t * t * (t - 1.0),
        ];
        let has_before = left >= 1;
        let has_after = left + 2 < n;
        let interior = |b: usize| Deriv::Interior {
            b,
            wb: 2.0 * h[b + 1] + h[b],
            wa: h[b + 1] + 2.0 * h[b],
        };
        let end = |near: usize, far: usize| Deriv::End {
            near,
            far,
            c_near: (2.0 * h[near] + h[far]) / (h[near] + h[far]),
            c_far: -h[near] / (h[near] + h[far]),
        };
        let dl = if has_before {
            interior(left - 1)
        } else if has_after {
            end(left, left + 1)
        } else {
            Deriv::Linear(left)
        };
        let dr = if has_after {
            interior(left)
        } else if has_before {
            end(left, left - 1)
        } else {
            Deriv::Linear(left)
        };
        Stencil {
            n,
            left,
            inv_h,
            basis,
            dl,
            dr,
        }
    }

    /// The single-knot stencil (axis of length one).
    pub(crate) fn single() -> Self {
        Stencil {
            n: 1,
            left: 0,
            inv_h: [0.0; 3],
            basis: [1.0, 0.0, 0.0, 0.0],
            dl: Deriv::Linear(0),
            dr: Deriv::Linear(0),
        }
    }

    /// Interpolates `K` interleaved quantities from the stencil values `y[0..n]`.
    #[inline(always)]
    pub(crate) fn eval<const K: usize>(&self, y: &[[f64; K]; 4]) -> [f64; K] {
        if self.n == 4 {
            return self.eval_interior(y);
        }
        if self.n == 1 {
            return y[0];
        }
        let l = self.left;
        let [h00, h01, h10, h11] = self.basis;
        let mut out = [0.0; K];
        for k in 0..K {
            let mut s = [0.0; 3];
            for j in 0..self.n - 1 {
                s[j] = (y[j + 1][k] - y[j][k]) * self.inv_h[j];
            }
            let dl = deriv(self.dl, &s);
            let dr = deriv(self.dr, &s);
            out[k] = h00 * y[l][k] + h01 * y[l + 1][k] + h10 * dl + h11 * dr;
        }
        out
    }
}

impl Stencil {
    /// Straight-line evaluation of the common case: four knots, both interval ends interior.
    #[inline(always)]
    fn eval_interior<const K: usize>(&self, y: &[[f64; K]; 4]) -> [f64; K] {
        let (
            Deriv::Interior {
                wb: wbl, wa: wal, ..
            },
            Deriv::Interior {
                wb: wbr, wa: war, ..
            },
        ) = (self.dl, self.dr)
        else {
            unreachable!("a four-knot stencil has interior derivatives at both ends")
        };
        let [h00, h01, h10, h11] = self.basis;
        let [i0, i1, i2] = self.inv_h;
        let mut out = [0.0; K];
        for k in 0..K {
            let s0 = (y[1][k] - y[0][k]) * i0;
            let s1 = (y[2][k] - y[1][k]) * i1;
            let s2 = (y[3][k] - y[2][k]) * i2;
            let dl = harmonic(s0, s1, wbl, wal);
            let dr = harmonic(s1, s2, wbr, war);
            out[k] = h00 * y[1][k] + h01 * y[2][k] + h10 * dl + h11 * dr;
        }
        out
    }
}

/// Weighted harmonic mean of the slopes before (`sb`) and after (`sa`) a knot, zero at an
/// extremum (Fritsch-Butland form of the Fritsch-Carlson derivative).
#[inline(always)]
fn harmonic(sb: f64, sa: f64, wb: f64, wa: f64) -> f64 {
    let den = wb * sa + wa * sb;
    let d = (wb + wa) * sb * sa / den;
    if sb * sa > 0.0 { d } else { 0.0 }
}

#[inline(always)]
fn deriv(rule: Deriv, s: &[f64; 3]) -> f64 {
    match rule {
        Deriv::Linear(j) => s[j],
        Deriv::Interior { b, wb, wa } => harmonic(s[b], s[b + 1], wb, wa),
        Deriv::End {
            near,
            far,
            c_near,
            c_far,
        } => {
            let (sn, sf) = (s[near], s[far]);
            let d = c_near * sn + c_far * sf;
            if sign(d) != sign(sn) {
                0.0
            } else if sign(sn) != sign(sf) && d.abs() > 3.0 * sn.abs() {
                3.0 * sn
            } else {
                d
            }
        }
    }
}

#[inline(always)]
fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// Index `i` of the interval `[knots[i], knots[i + 1]]` holding `x` (clamped into the axis
/// beforehand); `knots.len() >= 2`.
#[inline(always)]
pub(crate) fn interval(knots: &[f64], x: f64) -> usize {
    let p = knots.partition_point(|&k| k <= x);
    p.saturating_sub(1).min(knots.len() - 2)
}

/// The PCHIP derivative at every knot (the same rules the stencils apply); used to precompute
/// the derivatives along the innermost table axis, whose data do not depend on the look-up.
pub(crate) fn knot_derivatives(knots: &[f64], values: &[f64]) -> Vec<f64> {
    let n = knots.len();
    if n == 1 {
        return vec![0.0];
    }
    let mut d = vec![0.0; n];
    for (i, di) in d.iter_mut().enumerate() {
        let iv = i.min(n - 2);
        let st = Stencil::new(knots, iv, knots[i]);
        let first = iv.saturating_sub(1);
        let mut s = [0.0; 3];
        for j in 0..st.n - 1 {
            s[j] = (values[first + j + 1] - values[first + j]) * st.inv_h[j];
        }
        *di = deriv(if i == iv { st.dl } else { st.dr }, &s);
    }
    d
}

/// 1-D PCHIP of `values` on `knots` at `x` (clamped to the knots), for table construction.
pub(crate) fn interpolate_1d(knots: &[f64], values: &[f64], x: f64) -> f64 {
    debug_assert_eq!(knots.len(), values.len());
    if knots.len() == 1 {
        return values[0];
    }
    let x = x.clamp(knots[0], knots[knots.len() - 1]);
    let i = interval(knots, x);
    let st = Stencil::new(knots, i, x);
    let first = i.saturating_sub(1);
    let mut y = [[0.0; 1]; 4];
    for (j, yj) in y.iter_mut().enumerate().take(st.n) {
        yj[0] = values[first + j];
    }
    st.eval(&y)[0]
}

/// The PCHIP derivative of `values` on `knots` at the last knot (for linear continuation).
pub(crate) fn end_slope_1d(knots: &[f64], values: &[f64]) -> f64 {
    let n = knots.len();
    if n < 2 {
        return 0.0;
    }
    let x = knots[n - 1];
    let i = n - 2;
    let st = Stencil::new(knots, i, x);
    let first = i.saturating_sub(1);
    let mut s = [0.0; 3];
    for j in 0..st.n - 1 {
        s[j] = (values[first + j + 1] - values[first + j]) * st.inv_h[j];
    }
    deriv(st.dr, &s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_knots_is_linear() {
        let k = [1.0, 3.0];
        let v = [2.0, 6.0];
        for &x in &[1.0, 1.5, 2.0, 2.7, 3.0] {
            let got = interpolate_1d(&k, &v, x);
            let want = 2.0 * x;
            assert!(
                (got - want).abs() < 1e-14,
                "x {x}: expected {want}, got {got}"
            );
        }
    }

    #[test]
    fn reproduces_a_line_on_uneven_knots() {
        // PCHIP is exact for linear data: every derivative equals the common slope.
        let k = [0.0, 0.3, 1.0, 1.1, 2.5, 4.0];
        let v: Vec<f64> = k.iter().map(|x| 0.5 - 2.0 * x).collect();
        for i in 0..=400 {
            let x = 4.0 * i as f64 / 400.0;
            let got = interpolate_1d(&k, &v, x);
            let want = 0.5 - 2.0 * x;
            assert!(
                (got - want).abs() < 1e-13,
                "x {x}: expected {want}, got {got}, tol 1e-13"
            );
        }
    }

    #[test]
    fn limited_end_slope() {
        // A peak at the second knot: the end derivative is set to zero when the three-point
        // formula points the other way.
        let k = [0.0, 1.0, 2.0];
        let v = [0.0, 1.0, -5.0];
        let d = end_slope_1d(&k, &v);
        assert!(
            d < 0.0,
            "right-end slope must follow the last interval, got {d}"
        );
    }
}
