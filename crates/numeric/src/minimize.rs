//! Minima and maxima of a function of one variable on an interval: Brent's method and
//! golden-section search.

/// (3 - sqrt 5) / 2, the golden-section fraction of Brent's `localmin`.
const GOLDEN_FRACTION: f64 = 0.381_966_011_250_105_1;

/// Minimises `f` on `[a, b]` by Brent's method: golden-section steps with parabolic
/// interpolation (R. P. Brent, *Algorithms for Minimization without Derivatives*, 1973, ch. 5,
/// procedure `localmin`). Returns the abscissa and the value there. `tol` is the absolute
/// tolerance on the abscissa, to which a relative sqrt(eps) is added as in Brent; at most 200
/// iterations. The ends may be given in either order. For a unimodal `f` the result is the
/// minimum (an end, within the tolerance, if `f` is monotone).
pub fn brent_minimize(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    const C: f64 = GOLDEN_FRACTION;
    let eps = f64::EPSILON.sqrt();
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + C * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        let tol1 = eps * x.abs() + tol / 3.0;
        let tol2 = 2.0 * tol1;
        if (x - m).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            // Fit a parabola through (v, w, x).
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let e_old = e;
            e = d;
            if p.abs() < (0.5 * q * e_old).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(m - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = C * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = f(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, fx)
}

/// Maximises `f` on `[a, b]`: [`brent_minimize`] of `-f`. Returns the abscissa and `f` there.
pub fn brent_maximize(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    let (x, neg) = brent_minimize(|t| -f(t), a, b, tol);
    (x, -neg)
}

/// Most steps of a bracketing search (golden section, bisection): 200 halvings take any f64
/// bracket below round-off.
pub const MAX_BRACKET_STEPS: usize = 200;

/// Golden-section search for the minimum of a unimodal `f` on `[a, b]` (a < b): the bracket
/// shrinks by 1/phi = (sqrt 5 - 1) / 2 per evaluation, keeping the side of the smaller of the
/// two interior values (the left one on a tie), while `b - a > tol`; returns the midpoint of
/// the final bracket. Two evaluations to start, then one per step.
pub fn golden_section_minimize(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    let result: Result<f64, std::convert::Infallible> =
        try_golden_section_minimize(|x| Ok(f(x)), a, b, tol);
    match result {
        Ok(x) => x,
        Err(never) => match never {},
    }
}

/// [`golden_section_minimize`] for a fallible function; the first error ends the search. An
/// infinite value (an infeasible point) is an ordinary, worst value.
pub fn try_golden_section_minimize<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<f64, E> {
    let (mut a, mut b) = (a, b);
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - phi * (b - a);
    let mut x2 = a + phi * (b - a);
    let mut f1 = f(x1)?;
    let mut f2 = f(x2)?;
    // Each step shrinks the bracket by 0.618; the cap ends the search on a tolerance below
    // round-off (or NaN) instead of looping forever.
    for _ in 0..MAX_BRACKET_STEPS {
        if !(b - a > tol) {
            break;
        }
        if f1 <= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - phi * (b - a);
            f1 = f(x1)?;
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + phi * (b - a);
            f2 = f(x2)?;
        }
    }
    Ok(0.5 * (a + b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_the_maximum_of_a_parabola_and_of_a_peak_at_an_end() {
        let (x, f) = brent_maximize(|x| 3.0 - (x - 1.234_567).powi(2), 0.0, 5.0, 1e-9);
        assert!(
            (x - 1.234_567).abs() < 1e-6,
            "x = {x}, expected 1.234567, threshold 1e-6"
        );
        assert!(
            (f - 3.0).abs() < 1e-12,
            "f = {f}, expected 3, threshold 1e-12"
        );
        let (x, _) = brent_maximize(|x| -x, 2.0, 3.0, 1e-9);
        assert!(
            (x - 2.0).abs() < 1e-6,
            "x = {x}, expected 2 (the lower end), threshold 1e-6"
        );
    }

    #[test]
    fn brent_minimum_mirrors_the_maximum_bit_for_bit() {
        let f = |x: f64| (x - 0.3).cos() * (1.0 + x * x).ln();
        let (x_max, f_max) = brent_maximize(f, -1.0, 2.0, 1e-10);
        let (x_min, g_min) = brent_minimize(|x| -f(x), 2.0, -1.0, 1e-10);
        assert_eq!((x_max, f_max), (x_min, -g_min));
        // A minimum away from the ends: cosh has its minimum 1 at 0.
        let (x, fx) = brent_minimize(f64::cosh, -1.0, 3.0, 1e-10);
        assert!(
            x.abs() < 1e-7 && (fx - 1.0).abs() < 1e-14,
            "x = {x}, f = {fx}"
        );
    }

    #[test]
    fn golden_section_brackets_the_minimum_to_the_tolerance() {
        let mut calls = 0;
        let x = golden_section_minimize(
            |x| {
                calls += 1;
                (x - 0.7).powi(2)
            },
            0.0,
            2.0,
            1e-6,
        );
        assert!(
            (x - 0.7).abs() < 1e-6,
            "x = {x}, expected 0.7, threshold 1e-6"
        );
        // 2 phi^n <= 1e-6 after n = 31 steps (phi^30 = 5.4e-7): two starting evaluations + 31.
        assert_eq!(calls, 33, "evaluations");
        // Infeasible points (infinity) are avoided; errors end the search.
        let x =
            golden_section_minimize(|x| if x > 1.5 { f64::INFINITY } else { -x }, 0.0, 2.0, 1e-9);
        assert!((x - 1.5).abs() < 1e-8, "x = {x}, expected 1.5");
        let r: Result<f64, &str> = try_golden_section_minimize(|_| Err("no"), 0.0, 1.0, 1e-6);
        assert_eq!(r, Err("no"));
    }
}
