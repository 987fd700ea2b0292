//! Roots of a function of one variable on a bracket: Brent's method and bisection.

/// Brent's method (R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 4;
/// the ZEROIN formulation of Forsythe, Malcolm and Moler, *Computer Methods for Mathematical
/// Computations*, 1977): inverse quadratic interpolation and secant steps safeguarded by bisection.
///
/// `f(a) = fa` and `f(b) = fb` must have opposite signs (neither zero). `a` may be greater than
/// `b`. Returns the end of the final bracket (of width ≤ `tol` plus round-off) that lies on the
/// same side of the root as `b`, i.e. a point where `f` has the sign of `fb` or is zero. With
/// `b` the end of an integration step, the returned time is at or just past the crossing, so
/// the event function has already changed sign there.
pub fn brent_after<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    tol: f64,
) -> f64 {
    let side = fb;
    let (mut a, mut fa, mut b, mut fb) = (a, fa, b, fb);
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb == 0.0 {
            return b;
        }
        if (fb > 0.0) == (fc > 0.0) {
            // b and c on the same side: the bracket is [a, b]; restart from it.
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            // Keep b the best estimate.
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 {
            break;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                // Secant.
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                // Inverse quadratic interpolation.
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * xm * q - (tol1 * q).abs()) && p < (0.5 * e * q).abs() {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b);
    }
    // The bracket is [b, c] (or b is a root). Return its end on the side of `side`.
    if fb == 0.0 || (fb > 0.0) == (side > 0.0) {
        b
    } else {
        c
    }
}

/// [`brent_after`] for a fallible function, as the design search uses it: returns `a` if
/// `fa == 0` and `b` if `fb == 0` without evaluating `f`; otherwise `f(a) = fa` and `f(b) = fb`
/// must have opposite signs. The first error ends the iteration (it is passed to Brent as a
/// zero, which stops it at once) and is returned.
pub fn try_brent_after<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    tol: f64,
) -> Result<f64, E> {
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    let mut error = None;
    let root = brent_after(
        |x| match f(x) {
            Ok(v) => v,
            Err(e) => {
                error.get_or_insert(e);
                0.0
            }
        },
        a,
        fa,
        b,
        fb,
        tol,
    );
    match error {
        Some(e) => Err(e),
        None => Ok(root),
    }
}

/// Bisection of the bracket `[a, b]` (a < b) of a monotone predicate that is false at `a` and
/// true at `b`: halves it while `b - a > tol` and returns its upper end, the smallest examined
/// point where `holds` is true (so the answer always satisfies the predicate). The midpoint is
/// `0.5 (a + b)`; each halving costs one evaluation.
pub fn bisect_threshold(mut holds: impl FnMut(f64) -> bool, a: f64, b: f64, tol: f64) -> f64 {
    let result: Result<f64, std::convert::Infallible> =
        try_bisect_threshold(|x| Ok(holds(x)), a, b, tol);
    match result {
        Ok(x) => x,
        Err(never) => match never {},
    }
}

/// [`bisect_threshold`] for a fallible predicate; the first error ends the search.
pub fn try_bisect_threshold<E>(
    mut holds: impl FnMut(f64) -> Result<bool, E>,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<f64, E> {
    let (mut a, mut b) = (a, b);
    for _ in 0..crate::minimize::MAX_BRACKET_STEPS {
        if !(b - a > tol) {
            break;
        }
        let m = 0.5 * (a + b);
        if holds(m)? {
            b = m;
        } else {
            a = m;
        }
    }
    Ok(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cos_root_on_the_far_side() {
        let tol = 1e-12;
        let root = std::f64::consts::FRAC_PI_2;
        let t = brent_after(f64::cos, 1.0, 1.0f64.cos(), 2.0, 2.0f64.cos(), tol);
        assert!(
            t.cos() <= 0.0,
            "returned point must be past the root: cos({t}) = {}",
            t.cos()
        );
        assert!(
            (t - root).abs() <= tol + 1e-15,
            "expected {root}, got {t}, tol {tol}"
        );
        // Reversed interval.
        let t = brent_after(f64::cos, 2.0, 2.0f64.cos(), 1.0, 1.0f64.cos(), tol);
        assert!(
            t.cos() >= 0.0,
            "returned point must be on b's side: cos({t}) = {}",
            t.cos()
        );
        assert!(
            (t - root).abs() <= tol + 1e-15,
            "expected {root}, got {t}, tol {tol}"
        );
    }

    #[test]
    fn counts_few_evaluations_on_a_smooth_function() {
        let mut n = 0;
        let t = brent_after(
            |x| {
                n += 1;
                x * x * x - 2.0
            },
            0.0,
            -2.0,
            2.0,
            6.0,
            1e-12,
        );
        let root = 2.0f64.cbrt();
        assert!((t - root).abs() <= 1e-12, "expected {root}, got {t}");
        assert!(
            n < 20,
            "Brent should converge superlinearly, took {n} evaluations"
        );
    }

    #[test]
    fn try_brent_finds_the_wallis_cubic_and_stops_at_the_first_error() {
        let f = |x: f64| Ok::<f64, String>(x * x * x - 2.0 * x - 5.0);
        let r = try_brent_after(f, 2.0, -1.0, 3.0, 16.0, 1e-12).unwrap();
        // The classic root 2.0945514815423265 (Wallis).
        let expected = 2.094_551_481_542_326_5;
        assert!((r - expected).abs() < 1e-11, "expected {expected}, got {r}");
        // A zero at an end is returned without evaluating f.
        let mut calls = 0;
        let r = try_brent_after(
            |_| {
                calls += 1;
                Ok::<f64, String>(1.0)
            },
            2.0,
            0.0,
            3.0,
            1.0,
            1e-12,
        );
        assert_eq!((r, calls), (Ok(2.0), 0));
        let mut calls = 0;
        let r = try_brent_after(
            |x| {
                calls += 1;
                if calls == 1 {
                    Err(format!("failed at {x}"))
                } else {
                    Ok(x - 2.5)
                }
            },
            2.0,
            -0.5,
            3.0,
            0.5,
            1e-12,
        );
        assert!(r.is_err() && calls == 1, "{r:?} after {calls} calls");
    }

    #[test]
    fn bisection_returns_the_true_end_of_a_bracket_narrower_than_tol() {
        let threshold = 0.123_456_789;
        let mut calls = 0;
        let x = bisect_threshold(
            |x| {
                calls += 1;
                x >= threshold
            },
            0.0,
            1.0,
            1e-6,
        );
        assert!(
            x >= threshold && x - threshold <= 1e-6,
            "expected within 1e-6 above {threshold}, got {x}"
        );
        // 2^-20 < 1e-6 <= 2^-19: twenty halvings.
        assert_eq!(calls, 20, "halvings");
        let r: Result<f64, &str> = try_bisect_threshold(|_| Err("no"), 0.0, 1.0, 1e-6);
        assert_eq!(r, Err("no"));
        // Already narrow: no evaluation, the upper end.
        assert_eq!(bisect_threshold(|_| unreachable!(), 0.0, 1e-9, 1e-6), 1e-9);
    }
}
