//! Robust design (`design.target_probability`): the minimum-volume rocket whose microgravity
//! time reaches each target with probability p under the mission's `[dispersion]`.
//!
//! The method:
//! 1. **Common random numbers.** Draws 0..N of the dispersion's seed
//!    ([`crate::dispersion::draw`], the same as `srocket disperse`'s first N runs) are flown for
//!    every configuration, each to the end of the microgravity window. The merit of (l, d)
//!    ([`RobustMerit`]) is the (1 - p)-quantile of Delta T_mg over them
//!    ([`estimate::quantile`]), corrected with a control variate: Delta T_mg linearised in the
//!    deviations at (l, d) (two flights per dispersed input, [`LinearModel`]) has an exact
//!    quantile, and the merit is q_N(T) + (q(T_lin) - q_N(T_lin)), the empirical quantile plus
//!    the error the same N draws make on the linear model's (the control-variate quantile of
//!    Hesterberg and Nelson, Management Science 44(9), 1998). Where Delta T_mg is nearly linear
//!    in the deviations most of the N-draw sampling error cancels; it stays consistent however
//!    nonlinear. With the draws fixed the merit is continuous in (l, d), and "P(Delta T_mg >=
//!    target) >= p" is "quantile >= target". The design crate's refinement (Brent on the
//!    slender bound, the contour diameter, the golden volume search) runs unchanged on it
//!    ([`design::optimise_all_with`]).
//! 2. **Confirmation.** At each robust optimum an independent, larger sample (the
//!    dispersion's `runs` draws, from streams 2^32 + i of the seed) gives the probability with
//!    Wilson's 95 % interval, and a control-variate estimate ([`confirm`]). The nominal
//!    optimum of the same (payload, target) is flown with the same draws, and both samples of
//!    Delta T_mg are kept ([`distribution::Distribution`]) for the plot of the two survival
//!    curves ([`outputs`]).
//!
//! | module | holds |
//! |---|---|
//! | this one | the merit, the search, the confirmation |
//! | [`estimate`] | the quantile, Wilson's interval, the control-variate estimator |
//! | [`distribution`] | a confirmation sample of Delta T_mg, kept whole or thinned |
//! | [`report`] | summary.json's `robust`, `robust.csv`, the terminal table |
//! | [`outputs`] | each robust optimum's files: its flight's plots and MCAP, the survival plot |
//! | [`plot`] | the survival plot |

pub mod distribution;
pub mod estimate;
pub mod outputs;
mod plot;
pub mod report;

use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::Result;
use design::{DesignError, Evaluation, Evaluator, Merit, Outcome};
use dynamics::flight::{Recording, StopAt, Vehicle};
use rayon::prelude::*;

use crate::dispersion::{Deviations, draw};
use crate::mission::RobustDesign;
use crate::mission::dispersion::{DispersionSpec, Draw, INPUTS};
use crate::search::{NoOptimum, Optimum, SearchContext, SearchOutcome};

use distribution::Distribution;
use estimate::{Controlled, Interval, Z_95};

/// The first stream of the confirmation sample: far from the search's streams 0..N, so the
/// two samples are independent whatever N.
pub const CONFIRM_STREAM: u64 = 1 << 32;
/// The first stream of the draws that give the control's expectation.
pub const CONTROL_STREAM: u64 = 1 << 33;
/// Draws of the linear model that give the control's expectation (no flights).
pub const CONTROL_DRAWS: u64 = 1 << 16;
/// Draws of the uniform inputs behind the linear model's quantile in the search (the first
/// of the control's; none are used without uniform inputs).
pub const UNIFORM_DRAWS: u64 = 1 << 12;

/// Progress of the robust search.
#[allow(missing_debug_implementations)]
pub struct Progress<'a> {
    /// `n` more flights are to be flown.
    pub planned: &'a (dyn Fn(u64) + Sync),
    /// One more flight flown.
    pub flown: &'a (dyn Fn() + Sync),
}

impl Progress<'_> {
    /// No reports.
    pub fn none() -> Progress<'static> {
        Progress {
            planned: &|_| {},
            flown: &|| {},
        }
    }
}

/// Flies a vehicle of the problem with deviations to the end of the microgravity window.
struct Flyer<'a> {
    ctx: &'a SearchContext,
    progress: &'a Progress<'a>,
    flights: AtomicU64,
    failures: AtomicU64,
}

impl Flyer<'_> {
    /// Delta T_mg of `vehicle` under `dev`, s; a flight that fails gives no microgravity (0 s)
    /// and is counted.
    fn microgravity_s(&self, vehicle: &Vehicle, dev: &Deviations) -> f64 {
        self.flights.fetch_add(1, Ordering::Relaxed);
        let flown =
            crate::dispersion::apply(self.ctx, vehicle, self.ctx.problem.scenario.clone(), dev)
                .and_then(|(v, s)| {
                    Ok(s.fly(
                        &v,
                        &Recording {
                            stop_at: StopAt::MicrogravityEnd,
                            sample_interval_s: None,
                        },
                    )?)
                });
        (self.progress.flown)();
        match flown {
            Ok(f) => f.summary.microgravity_s,
            Err(_) => {
                self.failures.fetch_add(1, Ordering::Relaxed);
                0.0
            }
        }
    }

    /// Delta T_mg of every draw at (l, d, m_U), in draw order.
    fn times(
        &self,
        evaluator: &Evaluator<'_>,
        draws: &[Deviations],
        design: &sizing::Design,
    ) -> Result<Vec<f64>, DesignError> {
        let tables = evaluator.tables_memo(design.length_m, design.diameter_m)?;
        let prepared = evaluator.prepare(design, &tables)?;
        (self.progress.planned)(draws.len() as u64);
        Ok(draws
            .par_iter()
            .map(|dev| self.microgravity_s(&prepared.vehicle, dev))
            .collect())
    }
}

/// The robust merit: the (1 - p)-quantile of Delta T_mg over the common draws, corrected by
/// the linear model's (module docs).
struct RobustMerit<'a> {
    flyer: &'a Flyer<'a>,
    spec: &'a DispersionSpec,
    draws: Vec<Deviations>,
    /// Draws of the uniform inputs for the linear model's exact quantile.
    uniform_draws: Vec<Deviations>,
    level: f64,
}

impl RobustMerit<'_> {
    /// (corrected quantile, empirical quantile), s.
    fn quantiles_s(
        &self,
        evaluator: &Evaluator<'_>,
        design: &sizing::Design,
    ) -> Result<(f64, f64), DesignError> {
        let mut t = self.flyer.times(evaluator, &self.draws, design)?;
        t.sort_by(f64::total_cmp);
        let q = estimate::quantile(&t, self.level);
        let model = linearise(self.flyer, evaluator, self.spec, design)?;
        let mut t_lin: Vec<f64> = self.draws.iter().map(|d| model.at(d)).collect();
        t_lin.sort_by(f64::total_cmp);
        let q_lin_n = estimate::quantile(&t_lin, self.level);
        let q_lin = linear_quantile(self.spec, &model, self.level, &self.uniform_draws);
        // zero sigmas: a zero gradient, q_lin = q_lin_n = the nominal, the merit q exactly
        Ok((q + (q_lin - q_lin_n), q))
    }
}

impl Merit for RobustMerit<'_> {
    fn microgravity_s(
        &self,
        evaluator: &Evaluator<'_>,
        length_m: f64,
        diameter_m: f64,
        payload_kg: f64,
    ) -> Result<f64, DesignError> {
        let design = sizing::Design {
            length_m,
            diameter_m,
            payload_kg,
        };
        Ok(self.quantiles_s(evaluator, &design)?.0)
    }

    fn flights_per_call(&self) -> usize {
        self.draws.len() + 1 + 2 * dispersed(self.spec)
    }

    /// A grid point whose nominal flight misses the target is taken to miss it with a
    /// probability p >= 0.5 too (the (1 - p)-quantile is at most the median, which sits near
    /// the nominal for small deviations), so that a search off the slender bound does not fly
    /// the draws at every grid point; the others are asked of the merit. Only the start of the
    /// golden volume search off the bound depends on it.
    fn grid_point_meets(&self, e: &Evaluation, target_s: f64) -> Option<bool> {
        (self.level <= 0.5 && e.microgravity_s() < target_s).then_some(false)
    }
}

/// The linear model of Delta T_mg in the deviations at a configuration, by finite
/// differences: the control variate's source.
#[derive(Debug, Clone, serde::Serialize)]
pub struct LinearModel {
    /// Delta T_mg of the undeviated flight, s.
    pub nominal_s: f64,
    /// d Delta T_mg / d deviation for each input of [`INPUTS`] (0 where not dispersed), s per
    /// unit of the input.
    pub gradient: Vec<f64>,
}

/// The inputs `spec` disperses (a normal with a positive sigma, a uniform of positive width).
fn dispersed(spec: &DispersionSpec) -> usize {
    (spec.draws.iter())
        .filter(|d| match **d {
            Draw::Normal(s) => s > 0.0,
            Draw::Uniform(lo, hi) => lo < hi,
            Draw::None => false,
        })
        .count()
}

/// The exact `level`-quantile of the linear model: its normal inputs' part is normal, the
/// uniform inputs' part is averaged over `uniform_draws`; solved by bisection (the nominal
/// exactly when nothing is dispersed).
fn linear_quantile(
    spec: &DispersionSpec,
    model: &LinearModel,
    level: f64,
    uniform_draws: &[Deviations],
) -> f64 {
    let (sigma, uniform) = split(spec, model);
    if uniform.is_empty() || uniform_draws.is_empty() {
        if sigma == 0.0 {
            return model.nominal_s;
        }
        return model.nominal_s + sigma * estimate::inverse_normal_cdf(level);
    }
    let shifts: Vec<f64> = (uniform_draws.iter())
        .map(|d| uniform.iter().map(|&k| model.gradient[k] * d[k]).sum())
        .collect();
    if sigma == 0.0 {
        let mut t: Vec<f64> = shifts.iter().map(|s| model.nominal_s + s).collect();
        t.sort_by(f64::total_cmp);
        return estimate::quantile(&t, level);
    }
    let cdf = |q: f64| {
        shifts
            .iter()
            .map(|s| estimate::normal_cdf((q - model.nominal_s - s) / sigma))
            .sum::<f64>()
            / shifts.len() as f64
    };
    let (smin, smax) = shifts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &s| {
            (a.min(s), b.max(s))
        });
    let (mut lo, mut hi) = (
        model.nominal_s + smin - 12.0 * sigma,
        model.nominal_s + smax + 12.0 * sigma,
    );
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if cdf(mid) < level {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-9 {
            break;
        }
    }
    0.5 * (lo + hi)
}

/// The linear model's normal part's sigma, s, and the uniform inputs' indices.
fn split(spec: &DispersionSpec, model: &LinearModel) -> (f64, Vec<usize>) {
    let mut sigma2 = 0.0;
    let mut uniform = Vec::new();
    for (k, d) in spec.draws.iter().enumerate() {
        match *d {
            Draw::Normal(s) => sigma2 += (model.gradient[k] * s).powi(2),
            Draw::Uniform(lo, hi) if lo < hi => uniform.push(k),
            _ => {}
        }
    }
    (sigma2.sqrt(), uniform)
}

impl LinearModel {
    fn at(&self, dev: &Deviations) -> f64 {
        self.nominal_s
            + self
                .gradient
                .iter()
                .zip(dev)
                .map(|(g, x)| g * x)
                .sum::<f64>()
    }
}

/// The confirmation of one robust optimum.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Confirmation {
    /// Independent draws flown.
    pub runs: u64,
    /// Of them, reaching the target.
    pub hits: u64,
    /// Flights that failed (counted as no microgravity).
    pub failures: u64,
    /// The fraction reaching the target with Wilson's 95 % interval.
    pub plain: Interval,
    /// The control-variate estimate (None when the indicator or the control does not vary).
    pub controlled: Option<Controlled>,
    /// The control's expectation (the linear model's probability of reaching the target).
    pub control_mean: f64,
    /// The linear model the control comes from.
    pub linear_model: LinearModel,
    /// The (1 - p)-quantile of Delta T_mg over the confirmation draws, s.
    pub quantile_s: f64,
    /// Delta T_mg over the confirmation draws.
    #[serde(skip)]
    pub distribution: Distribution,
    /// The nominal optimum of the same (payload, target) flown with the same draws (None
    /// without a nominal optimum).
    pub nominal: Option<NominalConfirmation>,
}

/// The nominal optimum flown with a robust optimum's confirmation draws: why it falls short.
#[derive(Debug, Clone, serde::Serialize)]
pub struct NominalConfirmation {
    /// Of the draws, reaching the target.
    pub hits: u64,
    /// Flights that failed (counted as no microgravity).
    pub failures: u64,
    /// The fraction reaching the target with Wilson's 95 % interval.
    pub plain: Interval,
    /// The (1 - p)-quantile of its Delta T_mg over the draws, s.
    pub quantile_s: f64,
    /// Its Delta T_mg over the draws.
    #[serde(skip)]
    pub distribution: Distribution,
}

impl Confirmation {
    /// The reported estimate: the control-variate one where it exists, else the plain one.
    pub fn best(&self) -> Interval {
        self.controlled.map_or(self.plain, |c| c.interval)
    }
}

/// One robust optimum with its nominal counterpart.
#[derive(Debug, Clone)]
pub struct RobustOptimum {
    /// The robust optimum (its `evaluation` is the undeviated flight to impact).
    pub optimum: Optimum,
    /// The nominal optimum of the same (payload, target), if it exists.
    pub nominal: Option<Optimum>,
    /// The merit at the optimum: the corrected (1 - p)-quantile over the search's draws, s.
    pub merit_s: f64,
    /// The plain empirical (1 - p)-quantile over the search's draws, s.
    pub empirical_s: f64,
    /// The independent estimate of the probability.
    pub confirmation: Confirmation,
}

/// What the robust search found.
#[derive(Debug, Clone)]
pub struct RobustOutcome {
    /// The probability asked for.
    pub target_probability: f64,
    /// Draws per configuration.
    pub runs: u64,
    /// The seed.
    pub seed: u64,
    /// The optima, in the order of the design space's (payload, target) pairs.
    pub optima: Vec<RobustOptimum>,
    /// The targets no configuration reaches with the probability.
    pub unmet: Vec<NoOptimum>,
    /// Flights flown by the robust search and its confirmation (the nominal optima flown with
    /// the confirmation's draws included, the nominal search not).
    pub flights: u64,
    /// Of them, failed (counted as no microgravity).
    pub failures: u64,
    /// Wall-clock time of the robust search, s.
    pub search_s: f64,
    /// Wall-clock time of the confirmation, s.
    pub confirm_s: f64,
}

/// The robust search of the mission's design space, after the nominal `nominal`; `spec` is
/// the mission's `[dispersion]`.
pub fn search(
    ctx: &SearchContext,
    nominal: &SearchOutcome,
    robust: RobustDesign,
    spec: &DispersionSpec,
    progress: &Progress<'_>,
) -> Result<RobustOutcome> {
    let t0 = std::time::Instant::now();
    let flyer = Flyer {
        ctx,
        progress,
        flights: AtomicU64::new(0),
        failures: AtomicU64::new(0),
    };
    let merit = RobustMerit {
        flyer: &flyer,
        spec,
        draws: (0..robust.runs).map(|i| draw(spec, spec.seed, i)).collect(),
        uniform_draws: (0..UNIFORM_DRAWS)
            .map(|i| draw(spec, spec.seed, CONTROL_STREAM + i))
            .collect(),
        level: 1.0 - robust.target_probability,
    };
    let evaluator = ctx.evaluator();
    let outcomes = design::optimise_all_with(&evaluator, &nominal.grid, &merit)?;
    let search_s = t0.elapsed().as_secs_f64();
    let t1 = std::time::Instant::now();
    let (mut optima, mut unmet) = (Vec::new(), Vec::new());
    for outcome in outcomes {
        match outcome {
            Outcome::Unreachable(n) => unmet.push(n),
            Outcome::Optimum(o) => {
                let design = sizing::Design {
                    length_m: o.length_m,
                    diameter_m: o.diameter_m,
                    payload_kg: o.payload_kg,
                };
                let (merit_s, empirical_s) = merit.quantiles_s(&evaluator, &design)?;
                let nominal = (nominal.optima.iter())
                    .find(|n| n.payload_kg == o.payload_kg && n.target_s == o.target_s)
                    .cloned();
                let nominal_design = nominal.as_ref().map(|n| sizing::Design {
                    length_m: n.length_m,
                    diameter_m: n.diameter_m,
                    payload_kg: n.payload_kg,
                });
                let confirmation = confirm(
                    &flyer,
                    &evaluator,
                    spec,
                    robust,
                    &design,
                    nominal_design.as_ref(),
                    o.target_s,
                )?;
                optima.push(RobustOptimum {
                    optimum: *o,
                    nominal,
                    merit_s,
                    empirical_s,
                    confirmation,
                });
            }
        }
    }
    Ok(RobustOutcome {
        target_probability: robust.target_probability,
        runs: robust.runs,
        seed: spec.seed,
        optima,
        unmet,
        flights: flyer.flights.load(Ordering::Relaxed) + evaluator.flights() as u64,
        failures: flyer.failures.load(Ordering::Relaxed),
        search_s,
        confirm_s: t1.elapsed().as_secs_f64(),
    })
}

/// The probability that `design` reaches `target_s`, from the dispersion's `runs` independent
/// draws (streams [`CONFIRM_STREAM`] + i of the seed); the nominal optimum `nominal_design`,
/// when given, is flown with the same draws.
///
/// The control variate: C = 1{T_lin(x) >= target}, where T_lin is Delta T_mg linearised in the
/// deviations x at the undeviated flight (central differences at +-1 sigma of each normal
/// input, the bounds of each uniform one: two flights per dispersed input). C agrees with the
/// flown indicator Y = 1{T(x) >= target} wherever Delta T_mg is nearly linear in the
/// deviations over their spread, and its expectation needs no flight: the normal inputs' part
/// of T_lin is normal, so E[C] = E_u[Phi((T_lin(u) - target)/sigma_n)] over the uniform
/// inputs u alone, averaged over [`CONTROL_DRAWS`] draws (exact without uniform inputs). The
/// estimate, E[C] + mean(Y - C) ([`estimate::control_variate`]), stays unbiased however poor
/// the linearisation (a poor control only narrows the interval less).
fn confirm(
    flyer: &Flyer<'_>,
    evaluator: &Evaluator<'_>,
    spec: &DispersionSpec,
    robust: RobustDesign,
    design: &sizing::Design,
    nominal_design: Option<&sizing::Design>,
    target_s: f64,
) -> Result<Confirmation> {
    let level = 1.0 - robust.target_probability;
    let failed_before = flyer.failures.load(Ordering::Relaxed);
    let draws: Vec<Deviations> = (0..spec.runs)
        .map(|i| draw(spec, spec.seed, CONFIRM_STREAM + i))
        .collect();
    let times = flyer.times(evaluator, &draws, design)?;
    let failures = flyer.failures.load(Ordering::Relaxed) - failed_before;
    let nominal = match nominal_design {
        None => None,
        Some(n) => {
            let failed_before = flyer.failures.load(Ordering::Relaxed);
            let mut t = flyer.times(evaluator, &draws, n)?;
            let hits = t.iter().filter(|&&v| v >= target_s).count() as u64;
            t.sort_by(f64::total_cmp);
            Some(NominalConfirmation {
                hits,
                failures: flyer.failures.load(Ordering::Relaxed) - failed_before,
                plain: estimate::wilson(hits, spec.runs, Z_95),
                // of every draw, before a large sample is thinned
                quantile_s: estimate::quantile(&t, level),
                distribution: Distribution::new(t),
            })
        }
    };
    let linear_model = linearise(flyer, evaluator, spec, design)?;
    let y: Vec<bool> = times.iter().map(|&t| t >= target_s).collect();
    let c: Vec<bool> = (draws.iter())
        .map(|d| linear_model.at(d) >= target_s)
        .collect();
    let (control_mean, control_var) = control_mean(spec, &linear_model, target_s);
    let hits = y.iter().filter(|&&v| v).count() as u64;
    let mut sorted = times;
    sorted.sort_by(f64::total_cmp);
    Ok(Confirmation {
        runs: spec.runs,
        hits,
        failures,
        plain: estimate::wilson(hits, spec.runs, Z_95),
        controlled: estimate::control_variate(&y, &c, control_mean, control_var),
        control_mean,
        linear_model,
        quantile_s: estimate::quantile(&sorted, level),
        distribution: Distribution::new(sorted),
        nominal,
    })
}

/// The finite-difference linear model at `design`.
fn linearise(
    flyer: &Flyer<'_>,
    evaluator: &Evaluator<'_>,
    spec: &DispersionSpec,
    design: &sizing::Design,
) -> Result<LinearModel, DesignError> {
    // the undeviated flight, then each dispersed input at its two points
    let mut points: Vec<(usize, f64)> = Vec::new();
    for (k, d) in spec.draws.iter().enumerate() {
        match *d {
            Draw::Normal(s) if s > 0.0 => points.extend([(k, s), (k, -s)]),
            Draw::Uniform(lo, hi) if lo < hi => points.extend([(k, hi), (k, lo)]),
            _ => {}
        }
    }
    let mut devs: Vec<Deviations> = vec![[0.0; INPUTS.len()]];
    devs.extend(points.iter().map(|&(k, x)| {
        let mut d = [0.0; INPUTS.len()];
        d[k] = x;
        d
    }));
    let t = flyer.times(evaluator, &devs, design)?;
    let mut gradient = vec![0.0; INPUTS.len()];
    for (pair, ts) in points.chunks(2).zip(t[1..].chunks(2)) {
        let (k, a) = pair[0];
        let b = pair[1].1;
        gradient[k] = (ts[0] - ts[1]) / (a - b);
    }
    Ok(LinearModel {
        nominal_s: t[0],
        gradient,
    })
}

/// E[1{T_lin >= target}] and the variance of its estimate.
fn control_mean(spec: &DispersionSpec, model: &LinearModel, target_s: f64) -> (f64, f64) {
    let (sigma, uniform) = split(spec, model);
    let p_given = |shift: f64| {
        let m = model.nominal_s + shift - target_s;
        if sigma > 0.0 {
            estimate::normal_cdf(m / sigma)
        } else {
            f64::from(u8::from(m >= 0.0))
        }
    };
    if uniform.is_empty() {
        return (p_given(0.0), 0.0);
    }
    let (mut sum, mut sum2) = (0.0, 0.0);
    for i in 0..CONTROL_DRAWS {
        let d = draw(spec, spec.seed, CONTROL_STREAM + i);
        let shift: f64 = uniform.iter().map(|&k| model.gradient[k] * d[k]).sum();
        let p = p_given(shift);
        sum += p;
        sum2 += p * p;
    }
    let n = CONTROL_DRAWS as f64;
    let mean = sum / n;
    let var = ((sum2 / n - mean * mean).max(0.0)) / (n - 1.0);
    (mean, var)
}
