//! Accuracy and dense output: fifth-order global error, tolerance proportionality, the
//! interpolant against the analytic solution.

use super::*;

/// Integrates y' = y cos t, y(0) = 1 (exact: exp(sin t)) to t = 2 with a fixed step `h`, made
/// fixed by a tolerance so loose that every step is accepted and by h_max = h.
fn fixed_step_error(h: f64) -> f64 {
    let mut opts = Options::<1>::new(1.0, 1e6);
    opts.h_initial = Some(h);
    opts.h_max = h;
    let solver = Dopri5::new(opts).unwrap();
    let mut f = |t: f64, y: &Vector<1>| Vector::<1>::new(y[0] * t.cos());
    let out = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<1>::new(1.0),
            2.0,
            &mut [],
            &mut |_d: &DenseOutput<1>| {},
        )
        .unwrap();
    assert_eq!(
        out.stats.rejected_steps, 0,
        "fixed-step run must not reject"
    );
    assert_eq!(
        out.stats.accepted_steps,
        (2.0 / h).round() as usize,
        "h = {h}"
    );
    (out.y[0] - 2.0f64.sin().exp()).abs()
}

#[test]
fn global_error_is_fifth_order_with_fixed_steps() {
    // Halving h divides the global error of a 5th-order method by 2^5 = 32 (asymptotically).
    let hs = [0.1, 0.05, 0.025, 0.0125];
    let errs: Vec<f64> = hs.iter().map(|&h| fixed_step_error(h)).collect();
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("errors {:e} -> {:e}: observed order {order:.3}", w[0], w[1]);
        assert!(
            (4.7..=5.5).contains(&order),
            "observed order: expected 5 within [4.7, 5.5], got {order} (errors {:e}, {:e})",
            w[0],
            w[1]
        );
    }
}

#[test]
fn adaptive_error_follows_tolerance() {
    // Error per unit step control: the global error on the oscillator over 10 periods should
    // fall roughly in proportion to the tolerance (Hairer et al. I, fig. 4.2's "tolerance
    // proportionality"); we require a drop of at least 30x per 100x of tolerance and an error
    // below 100 tol.
    let mut prev: Option<f64> = None;
    for tol in [1e-5, 1e-7, 1e-9, 1e-11] {
        let solver = Dopri5::new(Options::new(tol, tol)).unwrap();
        let t_end = 20.0 * PI;
        let out = solver
            .integrate(
                &mut oscillator,
                0.0,
                Vector::<2>::new(1.0, 0.0),
                t_end,
                &mut [],
                &mut no_observer(),
            )
            .unwrap();
        let err = (out.y - Vector::<2>::new(t_end.cos(), -t_end.sin())).norm();
        println!(
            "tol {tol:e}: error {err:e}, {} steps",
            out.stats.accepted_steps
        );
        assert!(
            err < 100.0 * tol,
            "error {err:e} should be below 100 tol = {:e}",
            100.0 * tol
        );
        if let Some(p) = prev {
            assert!(
                p / err > 30.0,
                "error should drop >30x per 100x tol: {p:e} -> {err:e}"
            );
        }
        prev = Some(err);
    }
}

#[test]
fn dense_output_matches_the_analytic_solution() {
    let tol = 1e-9;
    let solver = Dopri5::new(Options::new(tol, tol)).unwrap();
    let mut max_err: f64 = 0.0;
    let mut last_end = 0.0;
    let mut steps = 0;
    let mut obs = |d: &DenseOutput<2>| {
        assert_eq!(d.t_start(), last_end, "dense outputs must tile [t0, t_end]");
        last_end = d.t_end();
        steps += 1;
        for k in 0..=10 {
            let t = d.t_start() + (d.t_end() - d.t_start()) * f64::from(k) / 10.0;
            let y = d.eval(t);
            max_err = max_err
                .max((y[0] - t.cos()).abs())
                .max((y[1] + t.sin()).abs());
        }
    };
    let out = solver
        .integrate(
            &mut oscillator,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            10.0,
            &mut [],
            &mut obs,
        )
        .unwrap();
    assert_eq!(last_end, 10.0);
    assert_eq!(steps, out.stats.accepted_steps);
    // The interpolant is 4th-order: inside a step its error is of the same size as the local
    // error the controller keeps below tol, on top of the global error at the step ends.
    // Threshold: 100 tol (the global error at the end is ~10 tol, see the run's output).
    let end_err = (out.y[0] - 10f64.cos()).abs();
    println!("max dense error {max_err:e}, end error {end_err:e}");
    assert!(
        max_err < 100.0 * tol,
        "max dense-output error: expected < {:e}, got {max_err:e}",
        100.0 * tol
    );
}

#[test]
fn dense_output_is_exact_for_a_quartic() {
    // y' = 4 t^3 + 1: y = t^4 + t. The continuous extension has order 4, so it reproduces
    // polynomial solutions of degree <= 4 up to round-off.
    let mut opts = Options::<1>::new(1e-3, 1e-3);
    opts.h_initial = Some(0.5);
    let solver = Dopri5::new(opts).unwrap();
    let mut f = |t: f64, _y: &Vector<1>| Vector::<1>::new(4.0 * t.powi(3) + 1.0);
    let mut max_err: f64 = 0.0;
    let mut obs = |d: &DenseOutput<1>| {
        for k in 0..=8 {
            let t = d.t_start() + (d.t_end() - d.t_start()) * f64::from(k) / 8.0;
            max_err = max_err.max((d.eval(t)[0] - (t.powi(4) + t)).abs());
        }
    };
    solver
        .integrate(&mut f, 0.0, Vector::<1>::new(0.0), 2.0, &mut [], &mut obs)
        .unwrap();
    assert!(
        max_err < 1e-13,
        "dense output of a quartic: expected exact (< 1e-13), got error {max_err:e}"
    );
}
