//! Which states `/rocket/plot` carries: enough of them to draw each plotted value within a small
//! fraction of its range, every event's state, and at least one every [`MAX_GAP_S`].
//!
//! Why (README "Foxglove", measured in Lichtblick 1.28.1): a Plot panel reads its topic's whole
//! history through the player's message-range iterator, which fetches the messages from the
//! file reader's worker in batches of 17 ms of log time. At 10 Hz that is two messages per
//! round trip between the threads, and five panels took minutes to draw a 716 s flight on a
//! busy machine; the time grew with the number of messages on the topic, not their size. The
//! states between the kept ones lie on the straight line between their neighbours to within the
//! tolerance, so the plots look the same; every state is on `/rocket/state`.
//!
//! The choice is a swinging-door trend compression (Bristol, "Swinging Door Trending", ISA
//! 1990): from the last kept state a, a later state e can be the next one kept when the chord
//! from a to e passes within the tolerance of every state between them; that holds while the
//! chord's slope stays inside the intersection of the slope intervals the states in between
//! allow, which one pass keeps up to date.

use crate::TimelineItem;
use crate::geo::SiteFrame;

/// The plotted values: altitude (km), speed (m/s), Q (kPa), Q alpha_tot (kPa deg), Mach,
/// downrange (km).
const SERIES: usize = 6;

/// Tolerance as a fraction of each value's range over the flight (Q: over its leg, as the
/// layout plots the ascent and the descent apart): 0.1 %, a quarter of a pixel on a plot
/// 250 pixels high.
pub(crate) const TOLERANCE_FRACTION: f64 = 1e-3;

/// The longest time between two kept states, s.
pub(crate) const MAX_GAP_S: f64 = 10.0;

fn values(item: &TimelineItem<'_>, site: &SiteFrame) -> [f64; SERIES] {
    let s = item.sample();
    [
        s.altitude_m / 1000.0,
        s.speed_m_s,
        s.dynamic_pressure_pa / 1000.0,
        s.q_alpha_total_pa_deg / 1000.0,
        s.mach,
        site.downrange_km(&s.r_ecef_m),
    ]
}

fn leg(item: &TimelineItem<'_>) -> usize {
    crate::foxglove::leg_number(item.sample()) as usize
}

/// For each of `items` (a flight's timeline), whether `/rocket/plot` carries its state. Only the
/// states written (the last item of each time, as the MCAP writer writes them) can be kept.
pub(crate) fn plot_keep(items: &[TimelineItem<'_>], site: &SiteFrame) -> Vec<bool> {
    let written: Vec<usize> = (0..items.len())
        .filter(|&k| items.get(k + 1).is_none_or(|n| n.t_s() != items[k].t_s()))
        .collect();
    let t: Vec<f64> = written.iter().map(|&k| items[k].t_s()).collect();
    let v: Vec<[f64; SERIES]> = written.iter().map(|&k| values(&items[k], site)).collect();
    let legs: Vec<usize> = written.iter().map(|&k| leg(&items[k])).collect();
    // the range of each value over each leg (Q) or the whole flight (the others)
    let mut lo = [[f64::INFINITY; SERIES]; 2];
    let mut hi = [[f64::NEG_INFINITY; SERIES]; 2];
    for (x, &l) in v.iter().zip(&legs) {
        for i in 0..SERIES {
            for leg in 0..2 {
                if i != 2 || leg == l {
                    lo[leg][i] = lo[leg][i].min(x[i]);
                    hi[leg][i] = hi[leg][i].max(x[i]);
                }
            }
        }
    }
    let mut tol = [[0.0; SERIES]; 2];
    for leg in 0..2 {
        for i in 0..SERIES {
            let range = hi[leg][i] - lo[leg][i];
            tol[leg][i] = if range.is_finite() {
                TOLERANCE_FRACTION * range
            } else {
                0.0
            };
        }
    }
    // forced: the first and last states, every event's, each side of a change of leg
    let forced: Vec<bool> = (0..written.len())
        .map(|j| {
            j == 0
                || j + 1 == written.len()
                || matches!(items[written[j]], TimelineItem::Event(_))
                || legs[j] != legs[j - 1]
                || legs.get(j + 1).is_some_and(|&n| n != legs[j])
        })
        .collect();
    let kept = swinging_door(&t, &v, |j| tol[legs[j]], &forced, MAX_GAP_S);
    let mut keep = vec![false; items.len()];
    for (j, &k) in written.iter().enumerate() {
        keep[k] = kept[j];
    }
    keep
}

/// The swinging door over the points (`t[j]`, `v[j]`), `t` strictly increasing: point j may be
/// left out when the chord between the kept points around it passes within `tol(j)` of it in
/// every series; the first, the last and the `forced` points are kept, and no two kept points
/// are more than `max_gap` apart (unless they are neighbours). Shared with the SVG histories
/// (`plot::flight`).
pub(crate) fn swinging_door<const N: usize>(
    t: &[f64],
    v: &[[f64; N]],
    tol: impl Fn(usize) -> [f64; N],
    forced: &[bool],
    max_gap: f64,
) -> Vec<bool> {
    let n = t.len();
    let mut kept = vec![false; n];
    if n == 0 {
        return kept;
    }
    kept[0] = true;
    let mut a = 0;
    // slope interval allowed by the points strictly between a and the candidate
    let mut lo = [f64::NEG_INFINITY; N];
    let mut hi = [f64::INFINITY; N];
    let mut e = 1;
    while e < n {
        let dt = t[e] - t[a];
        let fits = (0..N).all(|i| {
            let s = (v[e][i] - v[a][i]) / dt;
            lo[i] <= s && s <= hi[i]
        });
        if !fits || dt > max_gap {
            // the chord to e - 1 was fine (checked at the previous step): keep e - 1, from
            // which the chord to its neighbour e has nothing in between
            a = e - 1;
            kept[a] = true;
            lo = [f64::NEG_INFINITY; N];
            hi = [f64::INFINITY; N];
        }
        if forced[e] {
            kept[e] = true;
            a = e;
            lo = [f64::NEG_INFINITY; N];
            hi = [f64::INFINITY; N];
        } else {
            let dt = t[e] - t[a];
            let tol_e = tol(e);
            for i in 0..N {
                lo[i] = lo[i].max((v[e][i] - tol_e[i] - v[a][i]) / dt);
                hi[i] = hi[i].min((v[e][i] + tol_e[i] - v[a][i]) / dt);
            }
        }
        e += 1;
    }
    kept[n - 1] = true;
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every left-out point lies within its tolerance of the chord between the kept points
    /// around it, and the gaps respect `max_gap`.
    fn check(t: &[f64], v: &[[f64; 1]], tol: f64, max_gap: f64, kept: &[bool]) {
        let idx: Vec<usize> = (0..t.len()).filter(|&j| kept[j]).collect();
        assert_eq!(idx[0], 0);
        assert_eq!(*idx.last().unwrap(), t.len() - 1);
        for w in idx.windows(2) {
            let (a, b) = (w[0], w[1]);
            assert!(
                b == a + 1 || t[b] - t[a] <= max_gap,
                "gap {a}..{b}: {} s > {max_gap} s",
                t[b] - t[a]
            );
            for j in a + 1..b {
                let line = v[a][0] + (v[b][0] - v[a][0]) * (t[j] - t[a]) / (t[b] - t[a]);
                let err = (v[j][0] - line).abs();
                assert!(
                    err <= tol * (1.0 + 1e-9),
                    "point {j}: {err} off the chord {a}..{b}, tolerance {tol}"
                );
            }
        }
    }

    #[test]
    fn parabola_within_tolerance_and_few_points() {
        // a ballistic altitude, km, at 10 Hz
        let t: Vec<f64> = (0..6000).map(|k| k as f64 * 0.1).collect();
        let v: Vec<[f64; 1]> = t.iter().map(|&t| [2.5 * t - 0.0049 * t * t]).collect();
        let forced = vec![false; t.len()];
        let tol = 0.3;
        let kept = swinging_door(&t, &v, |_| [tol], &forced, 10.0);
        let n = kept.iter().filter(|&&k| k).count();
        check(&t, &v, tol, 10.0, &kept);
        assert!(n < 120, "{n} of 6000 points kept, expected fewer than 120");
    }

    #[test]
    fn a_step_and_forced_points_are_kept() {
        let t: Vec<f64> = (0..200).map(|k| k as f64 * 0.1).collect();
        let v: Vec<[f64; 1]> = (0..200)
            .map(|k| [if k < 100 { 0.0 } else { 5.0 }])
            .collect();
        let mut forced = vec![false; 200];
        forced[42] = true;
        let kept = swinging_door(&t, &v, |_| [0.01], &forced, 1000.0);
        check(&t, &v, 0.01, 1000.0, &kept);
        assert!(
            kept[42] && kept[99] && kept[100],
            "step or forced point left out"
        );
        // a straight line with a long gap limit: only the ends, the forced point and the step
        assert_eq!(kept.iter().filter(|&&k| k).count(), 5);
    }
}
