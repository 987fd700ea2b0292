//! Accuracy, dense output, events and error handling of `Dopri5::integrate`.

use std::f64::consts::{FRAC_PI_2, PI};

use ode::{
    Controller, DenseOutput, Direction, Dopri5, Event, EventAction, OdeError, Options, StepStatus,
    StopReason, Vector,
};

/// y'' = -y as a first-order system; with y(0) = (1, 0) the solution is (cos t, -sin t).
fn oscillator(_t: f64, y: &Vector<2>) -> Vector<2> {
    Vector::<2>::new(y[1], -y[0])
}

fn no_observer() -> impl FnMut(&DenseOutput<2>) {
    |_d: &DenseOutput<2>| {}
}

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

/// Runs the oscillator (y0 = cos t) over [t0, t_end] with one event g = y0 (Continue),
/// returning the recorded events.
fn cos_crossings(direction: Direction, t_end: f64) -> Vec<ode::EventRecord<2>> {
    let mut opts = Options::new(1e-12, 1e-12);
    opts.event_time_tol = 1e-13;
    let solver = Dopri5::new(opts).unwrap();
    let mut events = [Event::new(
        "cos t = 0",
        direction,
        |_t, y: &Vector<2>| y[0],
        |_t, _y| EventAction::Continue,
    )];
    let out = solver
        .integrate(
            &mut oscillator,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            t_end,
            &mut events,
            &mut no_observer(),
        )
        .unwrap();
    assert_eq!(out.reason, StopReason::ReachedEnd);
    out.events
}

/// Threshold for event times on cos t: the root of the numerical solution differs from the
/// exact one by (global error)/|slope| with |slope| = 1 at the roots; at rtol = atol = 1e-12
/// the global error over 20 time units is below 1e-10 (measured ~1e-11), plus event_time_tol.
const T_EVENT_THR: f64 = 2e-10;

fn check_times(events: &[ode::EventRecord<2>], expected: &[f64]) {
    let got: Vec<f64> = events.iter().map(|e| e.t).collect();
    let worst = got
        .iter()
        .zip(expected)
        .map(|(g, e)| (g - e).abs())
        .fold(0.0, f64::max);
    println!("{} events, worst time error {worst:e}", got.len());
    assert_eq!(
        got.len(),
        expected.len(),
        "event count: expected times {expected:?}, got {got:?}"
    );
    for (e, &t) in events.iter().zip(expected) {
        assert!(
            (e.t - t).abs() <= T_EVENT_THR,
            "event time: expected {t}, got {}, |diff| {:e} > {T_EVENT_THR:e}",
            e.t,
            (e.t - t).abs()
        );
        // The recorded state is the state at the located time.
        assert!(
            (e.y[0] - e.t.cos()).abs() < 1e-10,
            "state at the event: cos({}) vs {}",
            e.t,
            e.y[0]
        );
    }
}

#[test]
fn events_locate_cos_crossings() {
    let events = cos_crossings(Direction::Either, 20.0);
    let expected: Vec<f64> = (0..)
        .map(|k| FRAC_PI_2 + PI * f64::from(k))
        .take_while(|&t| t < 20.0)
        .collect();
    check_times(&events, &expected);
    for e in &events {
        assert_eq!(e.index, 0);
    }
}

#[test]
fn events_filter_by_direction() {
    // cos t falls through zero at pi/2 + 2k pi and rises at 3 pi/2 + 2k pi.
    let falling: Vec<f64> = (0..)
        .map(|k| FRAC_PI_2 + 2.0 * PI * f64::from(k))
        .take_while(|&t| t < 20.0)
        .collect();
    let rising: Vec<f64> = (0..)
        .map(|k| 1.5 * PI + 2.0 * PI * f64::from(k))
        .take_while(|&t| t < 20.0)
        .collect();
    check_times(&cos_crossings(Direction::Falling, 20.0), &falling);
    check_times(&cos_crossings(Direction::Rising, 20.0), &rising);
}

#[test]
fn backward_integration_with_events() {
    // From 0 back to -20: cos t (physical time) rises through zero at -pi/2 - 2k pi and
    // falls at -3pi/2 - 2k pi.
    let rising: Vec<f64> = (0..)
        .map(|k| -FRAC_PI_2 - 2.0 * PI * f64::from(k))
        .take_while(|&t| t > -20.0)
        .collect();
    let falling: Vec<f64> = (0..)
        .map(|k| -1.5 * PI - 2.0 * PI * f64::from(k))
        .take_while(|&t| t > -20.0)
        .collect();
    check_times(&cos_crossings(Direction::Rising, -20.0), &rising);
    check_times(&cos_crossings(Direction::Falling, -20.0), &falling);

    // And the backward solution itself.
    let solver = Dopri5::new(Options::new(1e-10, 1e-10)).unwrap();
    let mut last_end = 0.0;
    let mut obs = |d: &DenseOutput<2>| {
        assert!(
            d.t_end() < d.t_start(),
            "backward steps run from t_start down to t_end"
        );
        assert_eq!(d.t_start(), last_end);
        last_end = d.t_end();
        let tm = 0.5 * (d.t_start() + d.t_end());
        assert!(
            (d.eval(tm)[0] - tm.cos()).abs() < 1e-8,
            "dense output backwards at {tm}"
        );
    };
    let out = solver
        .integrate(
            &mut oscillator,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            -10.0,
            &mut [],
            &mut obs,
        )
        .unwrap();
    assert_eq!(out.t, -10.0);
    let err = (out.y - Vector::<2>::new((-10f64).cos(), -(-10f64).sin())).norm();
    assert!(
        err < 1e-8,
        "backward end state error: expected < 1e-8, got {err:e}"
    );
}

#[test]
fn event_zero_at_t0_does_not_fire() {
    // g = y1 = -sin t is exactly zero at t0 = 0; it next crosses at pi.
    let solver = Dopri5::new(Options::new(1e-10, 1e-10)).unwrap();
    let mut events = [Event::new(
        "sin t = 0",
        Direction::Either,
        |_t, y: &Vector<2>| y[1],
        |_t, _y| EventAction::Stop,
    )];
    let out = solver
        .integrate(
            &mut oscillator,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            10.0,
            &mut events,
            &mut no_observer(),
        )
        .unwrap();
    assert_eq!(out.reason, StopReason::Event(0));
    assert!(
        (out.t - PI).abs() < 1e-8,
        "expected the first crossing at pi, got {}",
        out.t
    );
}

#[test]
fn stop_truncates_the_dense_output() {
    let solver = Dopri5::new(Options::new(1e-10, 1e-10)).unwrap();
    let mut events = [Event::new(
        "cos t = 0",
        Direction::Falling,
        |_t, y: &Vector<2>| y[0],
        |_t, _y| EventAction::Stop,
    )];
    let mut last: Option<DenseOutput<2>> = None;
    let mut obs = |d: &DenseOutput<2>| last = Some(d.clone());
    let out = solver
        .integrate(
            &mut oscillator,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            10.0,
            &mut events,
            &mut obs,
        )
        .unwrap();
    assert_eq!(out.reason, StopReason::Event(0));
    assert!(
        (out.t - FRAC_PI_2).abs() < 1e-9,
        "stop time: expected pi/2, got {}",
        out.t
    );
    assert!(
        out.y[0] <= 0.0,
        "stopped just past the crossing: y0 = {:e}",
        out.y[0]
    );
    assert_eq!(out.events.len(), 1);
    assert_eq!(out.events[0].t, out.t);
    assert_eq!(out.events[0].y, out.y);
    let last = last.unwrap();
    assert_eq!(
        last.t_end(),
        out.t,
        "observer's last dense output ends at the event"
    );
    assert!(last.t_start() < out.t);
    assert_eq!(last.eval(out.t), out.y);
}

#[test]
fn several_events_in_one_step_are_handled_in_time_order() {
    // y' = 1 is integrated exactly, so one step covers [0, 1]; the events sit at 0.3 (Continue),
    // 0.6 (Stop) and 0.9 (Stop), listed in the slice in reverse order.
    let mut opts = Options::<1>::new(1e-6, 1e-6);
    opts.h_initial = Some(1.0);
    let solver = Dopri5::new(opts).unwrap();
    let mut f = |_t: f64, _y: &Vector<1>| Vector::<1>::new(1.0);
    let mut events = [
        Event::new(
            "0.9",
            Direction::Rising,
            |_t, y: &Vector<1>| y[0] - 0.9,
            |_t, _y| EventAction::Stop,
        ),
        Event::new(
            "0.6",
            Direction::Rising,
            |_t, y: &Vector<1>| y[0] - 0.6,
            |_t, _y| EventAction::Stop,
        ),
        Event::new(
            "0.3",
            Direction::Rising,
            |_t, y: &Vector<1>| y[0] - 0.3,
            |_t, _y| EventAction::Continue,
        ),
    ];
    let out = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<1>::new(0.0),
            1.0,
            &mut events,
            &mut |_d: &DenseOutput<1>| {},
        )
        .unwrap();
    assert_eq!(out.stats.accepted_steps, 1, "one step expected");
    let got: Vec<(usize, f64)> = out.events.iter().map(|e| (e.index, e.t)).collect();
    assert_eq!(got.len(), 2, "events: {got:?}");
    assert_eq!(got[0].0, 2);
    assert_eq!(got[1].0, 1);
    assert!(
        (got[0].1 - 0.3).abs() < 1e-9 && (got[1].1 - 0.6).abs() < 1e-9,
        "times {got:?}"
    );
    assert_eq!(out.reason, StopReason::Event(1));
}

/// What the events of `tagged_events_carry_their_payload` mean.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mark {
    Third,
    TwoThirds { stop: bool },
}

#[test]
fn tagged_events_carry_their_payload_into_the_records() {
    let solver = Dopri5::new(Options::<1>::new(1e-9, 1e-9)).unwrap();
    let mut f = |_t: f64, _y: &Vector<1>| Vector::<1>::new(1.0);
    let mut events = [
        Event::tagged(
            Mark::TwoThirds { stop: true },
            "2/3",
            Direction::Rising,
            |_t, y: &Vector<1>| y[0] - 2.0 / 3.0,
            |_t, _y| EventAction::Stop,
        ),
        Event::tagged(
            Mark::Third,
            "1/3",
            Direction::Rising,
            |_t, y: &Vector<1>| y[0] - 1.0 / 3.0,
            |_t, _y| EventAction::Continue,
        ),
    ];
    let out = solver
        .integrate_tagged(
            &mut f,
            0.0,
            Vector::<1>::new(0.0),
            1.0,
            &mut events,
            &mut |_d: &DenseOutput<1>| {},
        )
        .unwrap();
    let tags: Vec<Mark> = out.events.iter().map(|e| e.tag).collect();
    assert_eq!(tags, [Mark::Third, Mark::TwoThirds { stop: true }]);
    assert_eq!(out.events[1].index, 0);
    assert_eq!(out.reason, StopReason::Event(0));
}

#[test]
fn reset_bouncing_ball() {
    bouncing_ball(Direction::Falling);
}

#[test]
fn reset_does_not_refire_with_either_direction() {
    // After the reset the ball sits a hair below the ground moving up; that must not count as
    // a new crossing.
    bouncing_ball(Direction::Either);
}

fn bouncing_ball(direction: Direction) {
    // Height x, velocity v, x'' = -g; at x = 0 falling, v -> -v (elastic). From x0 = 1 at rest,
    // the ball hits the ground at t_k = (2k + 1) sqrt(2 x0 / g).
    const G: f64 = 9.81;
    let mut f = |_t: f64, y: &Vector<2>| Vector::<2>::new(y[1], -G);
    let solver = Dopri5::new(Options::new(1e-10, 1e-10)).unwrap();
    let mut events = [Event::new(
        "ground",
        direction,
        |_t, y: &Vector<2>| y[0],
        |_t, y: &Vector<2>| EventAction::Reset(Vector::<2>::new(y[0], -y[1])),
    )];
    let mut starts = Vec::new();
    let mut obs = |d: &DenseOutput<2>| starts.push((d.t_start(), d.t_end()));
    let out = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<2>::new(1.0, 0.0),
            5.0,
            &mut events,
            &mut obs,
        )
        .unwrap();
    let t1 = (2.0 / G).sqrt();
    let expected: Vec<f64> = (0..)
        .map(|k| f64::from(2 * k + 1) * t1)
        .take_while(|&t| t < 5.0)
        .collect();
    let got: Vec<f64> = out.events.iter().map(|e| e.t).collect();
    assert_eq!(
        got.len(),
        expected.len(),
        "bounce times: expected {expected:?}, got {got:?}"
    );
    for (g, e) in got.iter().zip(&expected) {
        assert!((g - e).abs() < 1e-8, "bounce time: expected {e}, got {g}");
    }
    for e in &out.events {
        assert!(
            e.y[1] < 0.0,
            "recorded state is before the reset (falling): v = {}",
            e.y[1]
        );
    }
    // Every bounce is a step boundary: some dense output ends and the next starts there.
    for e in &out.events {
        assert!(
            starts.iter().any(|&(_, te)| te == e.t),
            "a step ends at the bounce {}",
            e.t
        );
        assert!(
            starts.iter().any(|&(ts, _)| ts == e.t),
            "a step starts at the bounce {}",
            e.t
        );
    }
    assert_eq!(out.reason, StopReason::ReachedEnd);
    assert_eq!(out.t, 5.0);
    // Energy is conserved by the elastic bounce: x(5) from the last bounce.
    let t_last = *expected.last().unwrap();
    let v0 = G * t1;
    let dt = 5.0 - t_last;
    let x_exact = v0 * dt - 0.5 * G * dt * dt;
    assert!(
        (out.y[0] - x_exact).abs() < 1e-7,
        "height at t = 5: expected {x_exact}, got {}",
        out.y[0]
    );
}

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
fn reset_exactly_at_a_step_end() {
    // A time event g = t - 0.5 with a first step of exactly 0.5: g is exactly zero at the end of
    // the first step, where the state is reset y -> y + 10.
    let mut opts = Options::<1>::new(1e-8, 1e-8);
    opts.h_initial = Some(0.5);
    let solver = Dopri5::new(opts).unwrap();
    let mut f = |_t: f64, _y: &Vector<1>| Vector::<1>::new(1.0);
    let mut events = [Event::new(
        "t = 0.5",
        Direction::Rising,
        |t, _y: &Vector<1>| t - 0.5,
        |_t, y: &Vector<1>| EventAction::Reset(y.add_scalar(10.0)),
    )];
    let mut spans = Vec::new();
    let mut obs = |d: &DenseOutput<1>| spans.push((d.t_start(), d.t_end()));
    let out = solver
        .integrate(
            &mut f,
            0.0,
            Vector::<1>::new(0.0),
            2.0,
            &mut events,
            &mut obs,
        )
        .unwrap();
    assert_eq!(out.events.len(), 1, "events: {:?}", out.events);
    assert_eq!(out.events[0].t, 0.5);
    assert_eq!(spans[0], (0.0, 0.5), "first step ends at the event");
    for w in spans.windows(2) {
        assert_eq!(w[0].1, w[1].0, "dense outputs tile the interval: {spans:?}");
    }
    assert!(
        spans.iter().all(|&(a, b)| b > a),
        "no zero-length outputs: {spans:?}"
    );
    assert!(
        (out.y[0] - 12.0).abs() < 1e-12,
        "y(2): expected 12, got {}",
        out.y[0]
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
