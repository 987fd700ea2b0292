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
    /// The interval's left knot and length (what places a position in it).
    x0: f64,
    h: f64,
}

impl Stencil {
    /// The stencil of interval `i` of `knots` (strictly increasing, at least two knots) at
    /// `x` (inside the interval). Knots `i - 1 ..= i + 2` clipped to the axis are used.
    pub(crate) fn new(knots: &[f64], i: usize, x: f64) -> Self {
        Self::interval(knots, i).at(x)
    }

    /// The stencil of interval `i` of `knots` without a position: everything that depends on
    /// the knots alone (an axis makes one per interval, once), placed by [`Self::at`].
    pub(crate) fn interval(knots: &[f64], i: usize) -> Self {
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
            basis: [0.0; 4],
            dl,
            dr,
            x0: knots[i],
            h: h[left],
        }
    }

    /// This interval's stencil at `x` (inside the interval): the Hermite basis there.
    #[inline(always)]
    pub(crate) fn at(mut self, x: f64) -> Self {
        let hi = self.h;
        let t = (x - self.x0) * self.inv_h[self.left];
        let omt = 1.0 - t;
        self.basis = [
            (1.0 + 2.0 * t) * omt * omt,
            t * t * (3.0 - 2.0 * t),
            hi * t * omt * omt,
            hi * t * t * (t - 1.0),
        ];
        self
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
            x0: 0.0,
            h: 0.0,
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

/// The rule of the PCHIP derivative at one knot of an axis: which values it reads and how it
/// combines their slopes. It depends on the knots only, so one axis' rules serve every line of
/// data along it (the table's beta derivatives apply them to hundreds of lines).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KnotRule {
    /// Index of the first value of the stencil.
    first: usize,
    /// Number of values in the stencil, 2..=4.
    n: usize,
    /// Inverse spacings of the stencil intervals.
    inv_h: [f64; 3],
    /// How the slopes make the derivative.
    rule: Deriv,
}

impl KnotRule {
    /// The rule at knot `i` of `knots` (strictly increasing, at least two knots): the rule at
    /// the left end of the interval starting there (the right end of the last interval for the
    /// last knot), as the stencils apply it.
    pub(crate) fn new(knots: &[f64], i: usize) -> Self {
        let n = knots.len();
        debug_assert!(n >= 2 && i < n);
        let iv = i.min(n - 2);
        let st = Stencil::new(knots, iv, knots[i]);
        KnotRule {
            first: iv.saturating_sub(1),
            n: st.n,
            inv_h: st.inv_h,
            rule: if i == iv { st.dl } else { st.dr },
        }
    }

    /// The derivative of the data `values` (one value per knot of the axis) at the rule's knot.
    #[cfg(test)]
    pub(crate) fn apply(&self, values: &[f64]) -> f64 {
        let line: Vec<[f64; 1]> = values.iter().map(|&v| [v]).collect();
        self.apply_k(&line)[0]
    }

    /// [`Self::apply`] to `K` interleaved quantities at once.
    #[inline(always)]
    pub(crate) fn apply_k<const K: usize>(&self, values: &[[f64; K]]) -> [f64; K] {
        let v = &values[self.first..self.first + self.n];
        let mut out = [0.0; K];
        for (k, d) in out.iter_mut().enumerate() {
            let mut s = [0.0; 3];
            for j in 0..self.n - 1 {
                s[j] = (v[j + 1][k] - v[j][k]) * self.inv_h[j];
            }
            *d = deriv(self.rule, &s);
        }
        out
    }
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
    fn knot_rules_are_the_interpolants_slopes_at_the_knots() {
        // Each knot's rule must give the slope the stencils' interpolant has there: compare with
        // a one-sided difference of `interpolate_1d` into the interval the rule belongs to (the
        // interpolant is cubic there, so the difference is h f''/2 from the slope, f'' of order
        // 30 on these data, plus rounding 1e-16 / h: both below 1e-6 with h = 1e-8).
        let k = [0.0, 0.3, 1.0, 1.1, 2.5, 4.0];
        let v = [0.2, 1.0, 0.7, 0.75, -0.4, 0.1];
        let h = 1e-8;
        for i in 0..k.len() {
            let d = KnotRule::new(&k, i).apply(&v);
            let fd = if i + 1 < k.len() {
                (interpolate_1d(&k, &v, k[i] + h) - v[i]) / h
            } else {
                (v[i] - interpolate_1d(&k, &v, k[i] - h)) / h
            };
            assert!(
                (d - fd).abs() < 1e-6,
                "knot {i}: rule {d}, interpolant's slope {fd}, tolerance 1e-6"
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
