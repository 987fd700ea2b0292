//! Events: location, direction filters, backward integration, stops, several events in a step,
//! tagged payloads, resets.

use super::*;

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
