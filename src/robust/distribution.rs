//! The distribution of Delta T_mg over a confirmation sample, kept for its plot and its CSV.
//!
//! The confirmation flies up to 10^6 draws per optimum (`dispersion.runs`), twice (the robust
//! and the nominal optimum). Keeping them all would cost 16 MB per (payload, target), so a
//! [`Distribution`] keeps the sorted sample whole up to [`MAX_KEPT`] values and, above, the
//! [`MAX_KEPT`] order statistics at evenly spaced ranks (the smallest and the largest among
//! them). Every kept value is an exact order statistic with its rank, so the empirical survival
//! function is exact at every kept value and, between two of them, off by at most one rank
//! step, (n - 1)/(MAX_KEPT - 1) draws, 1.0e-5 of the sample at 10^6 draws: far below the
//! width of the probability's 95 % interval (about 8.5e-4 at 10^6 draws and p = 0.95).

/// At most this many values are kept per sample (0.8 MB of f64).
pub const MAX_KEPT: usize = 100_000;

/// A sorted sample of Delta T_mg, whole or thinned to [`MAX_KEPT`] order statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct Distribution {
    /// Draws in the sample.
    runs: u64,
    /// The kept order statistics, ascending, s.
    sorted_s: Vec<f64>,
}

impl Distribution {
    /// The distribution of `times_s` (Delta T_mg of each draw, s; not empty, no NaN).
    pub fn new(mut times_s: Vec<f64>) -> Self {
        assert!(!times_s.is_empty(), "the distribution of no draws");
        times_s.sort_by(f64::total_cmp);
        let runs = times_s.len() as u64;
        let sorted_s = if times_s.len() <= MAX_KEPT {
            times_s
        } else {
            (0..MAX_KEPT)
                .map(|i| times_s[rank_of(i, times_s.len(), MAX_KEPT)])
                .collect()
        };
        Self { runs, sorted_s }
    }

    /// Draws in the sample.
    pub fn runs(&self) -> u64 {
        self.runs
    }

    /// Whether every draw is kept (the sample is not thinned).
    pub fn is_whole(&self) -> bool {
        self.sorted_s.len() as u64 == self.runs
    }

    /// The kept values, ascending, s.
    pub fn sorted_s(&self) -> &[f64] {
        &self.sorted_s
    }

    /// The rank (0-based, ascending, among all the draws) of kept value `i`.
    pub fn rank(&self, i: usize) -> u64 {
        rank_of(i, self.runs as usize, self.sorted_s.len()) as u64
    }

    /// The fraction of the draws whose Delta T_mg is at least `t_s`: exact for a whole sample,
    /// within one rank step of a thinned one (module docs).
    pub fn fraction_at_least(&self, t_s: f64) -> f64 {
        let k = self.sorted_s.partition_point(|&v| v < t_s);
        if k == self.sorted_s.len() {
            return 0.0;
        }
        (self.runs - self.rank(k)) as f64 / self.runs as f64
    }

    /// The empirical survival function P(Delta T_mg >= t) as (t s, fraction) points at no
    /// more than `max_points` of the kept values (all of them when fewer), each point exact:
    /// the fraction of the draws at or above the kept value.
    pub fn survival_points(&self, max_points: usize) -> Vec<(f64, f64)> {
        let m = self.sorted_s.len();
        let take = max_points.clamp(2, m.max(2)).min(m);
        let n = self.runs as f64;
        let mut out: Vec<(f64, f64)> = Vec::with_capacity(take);
        for j in 0..take {
            let i = rank_of(j, m, take);
            let t = self.sorted_s[i];
            // the first kept value equal to t gives the fraction at or above t (ties)
            let first = self.sorted_s.partition_point(|&v| v < t);
            let p = (self.runs - self.rank(first)) as f64 / n;
            if out.last().is_none_or(|last| last.0 != t) {
                out.push((t, p));
            }
        }
        out
    }
}

/// The index among `n` sorted values of the `i`-th of `m` evenly spaced ones (the first and
/// the last included; every index when m = n).
fn rank_of(i: usize, n: usize, m: usize) -> usize {
    if m <= 1 {
        return 0;
    }
    (i as u128 * (n as u128 - 1) / (m as u128 - 1)) as usize
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_small_sample_is_kept_whole_and_its_survival_is_exact() {
        let d = Distribution::new(vec![3.0, 1.0, 2.0, 2.0, 5.0]);
        assert!(d.is_whole());
        assert_eq!(d.sorted_s(), &[1.0, 2.0, 2.0, 3.0, 5.0]);
        for (t, p) in [(0.0, 1.0), (1.0, 1.0), (1.5, 0.8), (2.0, 0.8), (2.5, 0.4)] {
            assert_eq!(d.fraction_at_least(t), p, "P(T >= {t})");
        }
        assert_eq!(d.fraction_at_least(5.0), 0.2);
        assert_eq!(d.fraction_at_least(5.1), 0.0);
        // one point per distinct value, the tie counted at its first rank
        assert_eq!(
            d.survival_points(100),
            vec![(1.0, 1.0), (2.0, 0.8), (3.0, 0.4), (5.0, 0.2)]
        );
    }

    #[test]
    fn a_large_sample_keeps_exact_order_statistics_at_even_ranks() {
        let n = 3 * MAX_KEPT + 7;
        // a permutation of 0..n, so the value is its own rank
        let times: Vec<f64> = (0..n).map(|i| ((i * 7919) % n) as f64).collect();
        let d = Distribution::new(times);
        assert!(!d.is_whole());
        assert_eq!(d.runs(), n as u64);
        assert_eq!(d.sorted_s().len(), MAX_KEPT);
        assert_eq!(d.sorted_s()[0], 0.0);
        assert_eq!(*d.sorted_s().last().unwrap(), (n - 1) as f64);
        for i in [0, 1, 17, MAX_KEPT / 2, MAX_KEPT - 1] {
            assert_eq!(d.sorted_s()[i], d.rank(i) as f64, "kept value {i}");
        }
        // exact at a kept value, within one rank step between two
        let step = (n - 1) as f64 / (MAX_KEPT - 1) as f64 / n as f64;
        for t in [d.sorted_s()[1234], 0.5 * n as f64, 12_345.5] {
            let exact = (n as f64 - t.ceil()) / n as f64;
            let got = d.fraction_at_least(t);
            assert!(
                (got - exact).abs() <= step,
                "P(T >= {t}): expected {exact}, got {got}, threshold {step}"
            );
        }
        assert_eq!(
            d.fraction_at_least(d.sorted_s()[1234]),
            (n as f64 - d.sorted_s()[1234]) / n as f64
        );
        let pts = d.survival_points(500);
        assert_eq!(pts.len(), 500);
        assert_eq!(pts[0], (0.0, 1.0));
        assert_eq!(pts[499], ((n - 1) as f64, 1.0 / n as f64));
    }
}
