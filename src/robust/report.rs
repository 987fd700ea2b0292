//! What the robust search leaves: summary.json's `robust` object, `robust.csv` (one row per
//! (payload, target)), the terminal table and the list of each optimum's files
//! ([`super::outputs`]).

use std::io::{self, Write};
use std::path::Path;

use anyhow::Result;
use serde::Serialize;

use super::estimate::{Controlled, Interval};
use super::outputs::{Written, robust_name};
use super::{LinearModel, NominalConfirmation, RobustOptimum, RobustOutcome};
use crate::mission::dispersion::INPUTS;
use crate::search::{ActiveConstraint, NoOptimum, Optimum};
use crate::summary::FlightJson;

/// One configuration: (l, d) and its volume.
#[derive(Debug, Clone, Serialize)]
pub struct ConfigurationJson {
    /// l, m.
    pub length_m: f64,
    /// d, m.
    pub diameter_m: f64,
    /// l/d.
    pub slenderness: f64,
    /// Total volume, m^3.
    pub volume_m3: f64,
    /// Liftoff mass, kg.
    pub liftoff_mass_kg: f64,
    /// The active constraint.
    pub active: ActiveConstraint,
}

impl ConfigurationJson {
    fn of(o: &Optimum) -> Self {
        Self {
            length_m: o.length_m,
            diameter_m: o.diameter_m,
            slenderness: o.slenderness,
            volume_m3: o.evaluation.volume_m3,
            liftoff_mass_kg: o.evaluation.liftoff_mass_kg,
            active: o.active,
        }
    }
}

/// The probability at a robust optimum.
#[derive(Debug, Clone, Serialize)]
pub struct ProbabilityJson {
    /// The reported estimate with its 95 % interval (control variate where it exists).
    pub estimate: f64,
    /// Lower end of the 95 % interval.
    pub ci95_low: f64,
    /// Upper end.
    pub ci95_high: f64,
    /// "control_variate" or "wilson": which interval is reported.
    pub method: &'static str,
    /// Independent draws flown.
    pub runs: u64,
    /// Of them, reaching the target.
    pub hits: u64,
    /// Flights that failed (counted as no microgravity).
    pub failures: u64,
    /// The plain fraction with Wilson's 95 % interval.
    pub plain: Interval,
    /// The control-variate estimate.
    pub control_variate: Option<Controlled>,
    /// The control's expectation.
    pub control_mean: f64,
    /// The (1 - p)-quantile of Delta T_mg over these draws, s.
    pub quantile_s: f64,
    /// The linear model of Delta T_mg behind the control: the undeviated Delta T_mg, s, and
    /// its slope per unit of each dispersed input.
    pub linear_model: LinearModelJson,
    /// The nominal optimum flown with the same draws (null without one).
    pub nominal: Option<NominalConfirmation>,
}

/// [`LinearModel`] with the inputs named.
#[derive(Debug, Clone, Serialize)]
pub struct LinearModelJson {
    /// Delta T_mg of the undeviated flight, s.
    pub nominal_s: f64,
    /// d Delta T_mg / d input, s per unit of the input (its name's unit), dispersed inputs only.
    pub gradient: std::collections::BTreeMap<&'static str, f64>,
}

impl LinearModelJson {
    fn of(m: &LinearModel) -> Self {
        Self {
            nominal_s: m.nominal_s,
            gradient: (INPUTS.iter().zip(&m.gradient))
                .filter(|(_, g)| **g != 0.0)
                .map(|((name, _), g)| (*name, *g))
                .collect(),
        }
    }
}

/// One (payload, target) of the robust search.
#[derive(Debug, Clone, Serialize)]
pub struct RobustOptimumJson {
    /// m_U, kg.
    pub payload_kg: f64,
    /// Delta T_mg target, s.
    pub target_s: f64,
    /// The nominal optimum (the paper's problem).
    pub nominal: Option<ConfigurationJson>,
    /// The robust optimum.
    pub robust: ConfigurationJson,
    /// The price of robustness: robust volume over nominal volume, minus 1, %.
    pub volume_increase_pct: Option<f64>,
    /// The merit at the optimum: the (1 - p)-quantile of Delta T_mg over the search's draws
    /// with the linear model's correction, s.
    pub search_quantile_s: f64,
    /// The plain empirical (1 - p)-quantile over the search's draws, s.
    pub search_empirical_quantile_s: f64,
    /// The probability of reaching the target, from the independent sample.
    pub probability: ProbabilityJson,
    /// Flights the refinement flew (every draw of every configuration, the final flight to
    /// impact included).
    pub refinement_flights: usize,
    /// The robust optimum's undeviated flight to impact (its name is the stem of its files).
    pub flight: FlightJson,
    /// The files written for this optimum, in the output directory.
    pub files: Vec<String>,
}

/// summary.json's `robust`.
#[derive(Debug, Clone, Serialize)]
pub struct RobustJson {
    /// The probability asked for.
    pub target_probability: f64,
    /// Common draws per configuration (`design.robust_runs`).
    pub search_runs: u64,
    /// Independent draws at each optimum (`dispersion.runs`).
    pub confirm_runs: u64,
    /// `dispersion.seed`.
    pub seed: u64,
    /// The optima.
    pub optima: Vec<RobustOptimumJson>,
    /// Targets no configuration reaches with the probability.
    pub unmet: Vec<NoOptimum>,
    /// Flights of the robust search and its confirmation.
    pub flights: u64,
    /// Of them, failed.
    pub failures: u64,
    /// Wall-clock time of the robust search, s.
    pub search_s: f64,
    /// Wall-clock time of the confirmation, s.
    pub confirm_s: f64,
}

impl RobustJson {
    /// The JSON of a robust search whose files are `written` ([`super::outputs`]).
    pub fn new(r: &RobustOutcome, confirm_runs: u64, written: Written) -> Self {
        Self {
            target_probability: r.target_probability,
            search_runs: r.runs,
            confirm_runs,
            seed: r.seed,
            optima: r.optima.iter().map(|o| optimum_json(o, written)).collect(),
            unmet: r.unmet.clone(),
            flights: r.flights,
            failures: r.failures,
            search_s: r.search_s,
            confirm_s: r.confirm_s,
        }
    }
}

fn optimum_json(o: &RobustOptimum, written: Written) -> RobustOptimumJson {
    let c = &o.confirmation;
    let stem = robust_name(&o.optimum);
    let best = c.best();
    let robust = ConfigurationJson::of(&o.optimum);
    let nominal = o.nominal.as_ref().map(ConfigurationJson::of);
    RobustOptimumJson {
        payload_kg: o.optimum.payload_kg,
        target_s: o.optimum.target_s,
        volume_increase_pct: (nominal.as_ref())
            .map(|n| 100.0 * (robust.volume_m3 / n.volume_m3 - 1.0)),
        nominal,
        robust,
        search_quantile_s: o.merit_s,
        search_empirical_quantile_s: o.empirical_s,
        probability: ProbabilityJson {
            estimate: best.estimate,
            ci95_low: best.low,
            ci95_high: best.high,
            method: if c.controlled.is_some() {
                "control_variate"
            } else {
                "wilson"
            },
            runs: c.runs,
            hits: c.hits,
            failures: c.failures,
            plain: c.plain,
            control_variate: c.controlled,
            control_mean: c.control_mean,
            quantile_s: c.quantile_s,
            linear_model: LinearModelJson::of(&c.linear_model),
            nominal: c.nominal.clone(),
        },
        refinement_flights: o.optimum.refinement_flights,
        files: written.files(&stem),
        flight: FlightJson::of_evaluation(stem, &o.optimum.evaluation),
    }
}

/// The columns of `robust.csv`.
pub const CSV_HEADER: &str = "payload_kg,target_s,target_probability,nominal_length_m,\
nominal_diameter_m,nominal_volume_m3,robust_length_m,robust_diameter_m,robust_volume_m3,\
volume_increase_pct,active,search_runs,search_quantile_s,confirm_runs,failures,probability,\
ci95_low,ci95_high,method,plain_probability,plain_ci95_low,plain_ci95_high,flight_factor,\
nominal_probability,nominal_ci95_low,nominal_ci95_high";

/// Writes `robust.csv` (atomically).
pub fn write_csv(path: &Path, r: &RobustJson) -> Result<()> {
    let mut s = String::from(CSV_HEADER);
    s.push('\n');
    let num = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
    for o in &r.optima {
        let p = &o.probability;
        let n = o.nominal.as_ref();
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
            o.payload_kg,
            o.target_s,
            r.target_probability,
            num(n.map(|n| n.length_m)),
            num(n.map(|n| n.diameter_m)),
            num(n.map(|n| n.volume_m3)),
            o.robust.length_m,
            o.robust.diameter_m,
            o.robust.volume_m3,
            num(o.volume_increase_pct),
            active_name(o.robust.active),
            r.search_runs,
            o.search_quantile_s,
            p.runs,
            p.failures,
            p.estimate,
            p.ci95_low,
            p.ci95_high,
            p.method,
            p.plain.estimate,
            p.plain.low,
            p.plain.high,
            num(p.control_variate.map(|c| c.flight_factor)),
            num(p.nominal.as_ref().map(|n| n.plain.estimate)),
            num(p.nominal.as_ref().map(|n| n.plain.low)),
            num(p.nominal.as_ref().map(|n| n.plain.high)),
        ));
    }
    output::atomic::write_bytes(path, s.as_bytes())?;
    Ok(())
}

fn active_name(a: ActiveConstraint) -> &'static str {
    match a {
        ActiveConstraint::SlenderBound => "slender_bound",
        ActiveConstraint::BulkyBound => "bulky_bound",
        ActiveConstraint::Tangency => "tangency",
    }
}

/// The terminal table: both optima side by side, the price of robustness and the probability.
pub fn write_table(w: &mut impl Write, r: &RobustJson) -> io::Result<()> {
    writeln!(w)?;
    writeln!(
        w,
        "Robust optima: P(Delta T_mg >= target) >= {} under [dispersion] ({} common draws per \
         configuration, seed {}; probability from {} independent draws, 95 % interval)",
        r.target_probability, r.search_runs, r.seed, r.confirm_runs
    )?;
    writeln!(
        w,
        "  {:>6} {:>8} | {:>7} {:>7} {:>8} {:>6} | {:>7} {:>7} {:>8} {:>7} | {:>9} {:>23} {:>7}",
        "m_U kg",
        "target s",
        "l m",
        "d m",
        "V m^3",
        "P",
        "l m",
        "d m",
        "V m^3",
        "+V %",
        "q s",
        "P (95 % CI)",
        "x flights",
    )?;
    writeln!(w, "  {:>15} | {:^31} | {:^33} |", "", "nominal", "robust")?;
    for o in &r.optima {
        let p = &o.probability;
        let (nl, nd, nv) = o
            .nominal
            .as_ref()
            .map_or((f64::NAN, f64::NAN, f64::NAN), |n| {
                (n.length_m, n.diameter_m, n.volume_m3)
            });
        let np = p.nominal.as_ref().map_or(f64::NAN, |n| n.plain.estimate);
        writeln!(
            w,
            "  {:>6.0} {:>8.0} | {:>7.3} {:>7.4} {:>8.4} {:>6.3} | {:>7.3} {:>7.4} {:>8.4} {:>7.1} | {:>9.1} {:>7.4} [{:.4}, {:.4}] {:>7}{}",
            o.payload_kg,
            o.target_s,
            nl,
            nd,
            nv,
            np,
            o.robust.length_m,
            o.robust.diameter_m,
            o.robust.volume_m3,
            o.volume_increase_pct.unwrap_or(f64::NAN),
            o.search_quantile_s,
            p.estimate,
            p.ci95_low,
            p.ci95_high,
            p.control_variate
                .map_or("-".to_string(), |c| format!("{:.1}x", c.flight_factor)),
            if p.failures > 0 {
                format!("  ({} failed flights)", p.failures)
            } else {
                String::new()
            }
        )?;
    }
    for n in &r.unmet {
        writeln!(
            w,
            "  {:>6.0} {:>8.0}  no robust optimum: {}",
            n.payload_kg, n.target_s, n.reason
        )?;
    }
    writeln!(
        w,
        "  nominal P: the fraction of the same independent draws in which the nominal optimum \
         reaches the target; q s: the (1 - p)-quantile of Delta T_mg over the common draws \
         (control-variate corrected); x flights: the plain estimate would need that many times \
         the independent draws for as narrow an interval as the control variate's"
    )?;
    writeln!(
        w,
        "{} robust flights ({} failed) in {:.2} s search + {:.2} s confirmation",
        r.flights, r.failures, r.search_s, r.confirm_s
    )?;
    Ok(())
}

/// The robust optima's files in `dir`, one line per optimum (the file names of
/// summary.json's `files`).
pub fn write_files(w: &mut impl Write, r: &RobustJson, dir: &Path) -> io::Result<()> {
    if r.optima.is_empty() {
        return Ok(());
    }
    writeln!(
        w,
        "robust optima's files in {} (<stem>_survival.*: Delta T_mg over the independent \
         draws, robust and nominal optimum; the others: the robust vehicle's undeviated flight):",
        dir.display()
    )?;
    for o in &r.optima {
        writeln!(w, "  {}", o.files.join(" "))?;
    }
    Ok(())
}
