//! Statistics, errors and step-size limits: evaluation counts, non-finite derivatives, blow-ups,
//! step limits, invalid options, stop reasons, empty intervals, h_min.

use super::*;

#[test]
fn counts_rhs_evaluations_like_dopri5() {
    let mut n = 0usize;
    let mut f = |t: f64, y: &Vector<2>| {
        n += 1;
        oscillator(t, y)
    };
    let solver = Dopri5::new(Options::new(1e-8, 1e-8)).unwrap();
    let out = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            10.0,
            &mut [],
            &mut no_observer(),
        )
        .unwrap();
    let s = out.stats;
    assert_eq!(s.rhs_evaluations, n, "rhs_evaluations counts every call");
    assert_eq!(
        n,
        2 + 6 * s.steps,
        "dopri5.f: NFCN = 2 + 6 NSTEP with HINIT"
    );
    assert!(s.steps >= s.accepted_steps + s.rejected_steps);
}

#[test]
fn reports_non_finite_rhs() {
    let mut f = |t: f64, y: &Vector<2>| {
        if t > 1.0 {
            Vector::<2>::new(y[1], f64::NAN)
        } else {
            oscillator(t, y)
        }
    };
    let solver = Dopri5::new(Options::new(1e-8, 1e-8)).unwrap();
    let err = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            10.0,
            &mut [],
            &mut no_observer(),
        )
        .unwrap_err();
    match err {
        OdeError::NonFinite { t, component, .. } => {
            assert_eq!(component, 1, "the NaN is in component 1");
            assert!(
                t <= 1.0 && t > 0.5,
                "reported at the start of the failing step, got t = {t}"
            );
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
}

#[test]
fn reports_step_too_small_at_a_blow_up() {
    // y' = y^2, y(0) = 1 blows up at t = 1.
    let mut opts = Options::<1>::new(1e-8, 1e-8);
    opts.h_min = 1e-8;
    let solver = Dopri5::new(opts).unwrap();
    let mut f = |_t: f64, y: &Vector<1>| Vector::<1>::new(y[0] * y[0]);
    let err = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<1>::new(1.0),
            2.0,
            &mut [],
            &mut |_d: &DenseOutput<1>| {},
        )
        .unwrap_err();
    match err {
        OdeError::StepTooSmall { t, h, h_min } => {
            assert!(h.abs() < h_min, "h = {h:e} below h_min = {h_min:e}");
            assert!(
                t < 1.0 && t > 0.99,
                "fails just before the blow-up at t = 1, got {t}"
            );
        }
        other => panic!("expected StepTooSmall, got {other:?}"),
    }
}

#[test]
fn reports_too_many_steps() {
    let mut opts = Options::new(1e-10, 1e-10);
    opts.max_steps = 10;
    let solver = Dopri5::new(opts).unwrap();
    let err = solver
        .integrate(
            &mut oscillator,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            100.0,
            &mut [],
            &mut no_observer(),
        )
        .unwrap_err();
    assert!(
        matches!(err, OdeError::TooManySteps { max_steps: 10, .. }),
        "got {err:?}"
    );
}

#[test]
fn rejects_bad_options() {
    let mut o = Options::<2>::new(1e-6, 1e-6);
    o.controller = Controller {
        beta: 0.3,
        ..Controller::DOPRI5
    };
    assert!(matches!(
        Dopri5::new(o).unwrap_err(),
        OdeError::InvalidOptions {
            name: "controller.beta",
            ..
        }
    ));
    let mut o = Options::<2>::new(1e-6, 1e-6);
    o.atol[1] = -1.0;
    assert!(matches!(
        Dopri5::new(o).unwrap_err(),
        OdeError::InvalidOptions { name: "atol", .. }
    ));
    let o = Options::<2>::new(f64::NAN, 1e-6);
    assert!(matches!(
        Dopri5::new(o).unwrap_err(),
        OdeError::InvalidOptions { name: "rtol", .. }
    ));
}

#[test]
fn stepper_reports_why_it_stopped() {
    let solver = Dopri5::new(Options::new(1e-8, 1e-8)).unwrap();
    let mut f = oscillator;
    let mut st = solver
        .stepper(&mut f, 0.0, Vector::<2>::new(1.0, 0.0), 1.0)
        .unwrap();
    let mut n = 0;
    loop {
        let status = st.step(&mut f).unwrap();
        n += 1;
        assert_eq!(st.dense().t_end(), st.t());
        if status == StepStatus::ReachedEnd {
            break;
        }
        assert!(st.t() < 1.0);
    }
    assert_eq!(st.t(), 1.0);
    assert_eq!(n, st.stats().accepted_steps);
    assert_eq!(
        st.step(&mut f).unwrap(),
        StepStatus::ReachedEnd,
        "stays finished"
    );
}

#[test]
fn zero_length_interval_returns_the_initial_state() {
    let solver = Dopri5::new(Options::new(1e-8, 1e-8)).unwrap();
    let out = solver
        .integrate(
            &mut oscillator,
            1.0,
            Vector::<2>::new(1.0, 2.0),
            1.0,
            &mut [],
            &mut no_observer(),
        )
        .unwrap();
    assert_eq!(
        (out.t, out.y, out.stats.rhs_evaluations),
        (1.0, Vector::<2>::new(1.0, 2.0), 0)
    );
}

#[test]
fn h_min_above_the_automatic_first_step_is_not_an_error() {
    // HINIT picks a first step of ~0.004 for the oscillator at 1e-10, and the tolerance allows
    // steps of ~0.04; h_min = 0.01 in between raises the first step instead of failing.
    let first_step = |h_min: f64| {
        let mut opts = Options::<2>::new(1e-10, 1e-10);
        opts.h_min = h_min;
        let solver = Dopri5::new(opts).unwrap();
        let mut steps = Vec::new();
        let mut obs = |d: &DenseOutput<2>| steps.push(d.step_size().abs());
        let out = solver
            .integrate(
                &mut oscillator,
                0.0,
                Vector::<2>::new(1.0, 0.0),
                1.0,
                &mut [],
                &mut obs,
            )
            .unwrap();
        assert_eq!(out.t, 1.0);
        steps.pop(); // the last step lands on t_end and may be shorter
        steps
    };
    let free = first_step(0.0);
    assert!(
        free[0] < 0.01,
        "premise: HINIT's first step {} is below 0.01",
        free[0]
    );
    let raised = first_step(0.01);
    let smallest = raised.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        smallest >= 0.01,
        "steps before the last must be >= h_min = 0.01, smallest {smallest}"
    );
}
