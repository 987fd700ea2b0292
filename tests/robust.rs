//! Robust design (`design.target_probability`): zero sigmas give the nominal optimum exactly, a
//! higher probability never gives a smaller volume, the same seed gives the same answers on any
//! number of threads, `srocket check` names the new keys with their line, value and range, and
//! `srocket run` writes each robust optimum's survival plot and its data (the confirmation's
//! draws), its flight's plots and MCAP log, under names of their own.
//!
//! The searches run on a small version of `missions/malindi_sun_robust.toml`: one payload
//! (50 kg; two for the files), one target (600 s), a coarse grid around the optimum, 20 common
//! draws and 100 independent ones.

use std::path::{Path, PathBuf};

use std::collections::BTreeSet;

use serde_json::Value;
use srocket::mission::Mission;
use srocket::robust::{self, RobustOutcome};
use srocket::search::{self, SearchContext};
use testkit::mcap_check::check_mcap;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn shipped() -> String {
    std::fs::read_to_string(repo().join("missions/malindi_sun_robust.toml")).unwrap()
}

/// The shipped robust mission made small, with `p`, `runs` draws and the sigmas scaled by
/// `sigma_scale`.
fn small(p: f64, runs: u64, sigma_scale: f64) -> String {
    let mut text = shipped()
        .replace("payloads_kg = [50.0, 100.0, 200.0]", "payloads_kg = [50.0]")
        .replace(
            "microgravity_targets_s = [600.0, 900.0]",
            "microgravity_targets_s = [600.0]",
        )
        .replace(
            "length_m = { min = 3.0, max = 15.0, step = 1.0 }",
            "length_m = { min = 6.0, max = 9.0, step = 1.0 }",
        )
        .replace(
            "diameter_m = { min = 0.20, max = 1.50, step = 0.05 }",
            "diameter_m = { min = 0.30, max = 0.60, step = 0.1 }",
        )
        .replace(
            "target_probability = 0.95",
            &format!("target_probability = {p}"),
        )
        .replace("robust_runs = 100", &format!("robust_runs = {runs}"))
        .replace("runs = 1000\n", "runs = 100\n");
    for (key, sigma) in [
        ("thrust_scale", 0.01),
        ("burn_time_scale", 0.01),
        ("liftoff_mass_kg", 2.0),
        ("propellant_mass_kg", 1.5),
        ("drag_scale", 0.05),
        ("elevation_deg", 0.2),
        ("azimuth_deg", 1.0),
    ] {
        let from = format!("{key} = {{ sigma = {sigma:?} }}");
        assert!(text.contains(&from), "{from} in the shipped mission");
        text = text.replace(
            &from,
            &format!("{key} = {{ sigma = {:?} }}", sigma * sigma_scale),
        );
    }
    text
}

/// The nominal and robust searches of `text`.
fn solve(text: &str) -> (search::SearchOutcome, RobustOutcome) {
    let mission = Mission::from_toml(&repo().join("missions/small_robust.toml"), text)
        .unwrap_or_else(|e| panic!("{e}"));
    let ctx = SearchContext::new(mission).unwrap();
    let nominal = search::search(&ctx, &search::Progress::none()).unwrap();
    let r = robust::search(
        &ctx,
        &nominal,
        ctx.mission.robust.unwrap(),
        ctx.mission.dispersion.as_ref().unwrap(),
        &robust::Progress::none(),
    )
    .unwrap();
    (nominal, r)
}

#[test]
fn regress_zero_sigmas_give_the_nominal_optimum_exactly() {
    let (nominal, r) = solve(&small(0.95, 20, 0.0));
    assert_eq!(r.optima.len(), 1, "{:?}", r.unmet);
    let (n, o) = (&nominal.optima[0], &r.optima[0].optimum);
    // every draw is the nominal flight, so the merit is the nominal Delta T_mg bit for bit
    assert_eq!(
        (o.length_m.to_bits(), o.diameter_m.to_bits()),
        (n.length_m.to_bits(), n.diameter_m.to_bits()),
        "expected the nominal optimum (l {}, d {}), got (l {}, d {}), threshold: identical",
        n.length_m,
        n.diameter_m,
        o.length_m,
        o.diameter_m
    );
    assert_eq!(r.optima[0].merit_s, n.evaluation.microgravity_s());
    assert_eq!(r.failures, 0);
    // the nominal optimum flown with the confirmation's draws is the same rocket: same sample
    let c = &r.optima[0].confirmation;
    let nc = c
        .nominal
        .as_ref()
        .expect("the nominal optimum flown with the draws");
    assert_eq!(nc.distribution, c.distribution);
    assert_eq!((nc.hits, nc.plain), (c.hits, c.plain));
}

#[test]
fn a_higher_probability_never_gives_a_smaller_volume() {
    let mut last: Option<(f64, f64)> = None;
    for p in [0.5, 0.8, 0.95] {
        let (nominal, r) = solve(&small(p, 20, 1.0));
        let v = r.optima[0].optimum.evaluation.volume_m3;
        let v_nominal = nominal.optima[0].evaluation.volume_m3;
        if p >= 0.8 {
            // the dispersion costs propellant: above the median the robust rocket is larger
            assert!(
                v > v_nominal,
                "p = {p}: expected a volume above the nominal {v_nominal} m^3, got {v} m^3"
            );
        }
        if let Some((p0, v0)) = last {
            assert!(
                v >= v0,
                "p = {p}: expected a volume >= {v0} m^3 (that of p = {p0}), got {v} m^3, threshold 0"
            );
        }
        last = Some((p, v));
    }
}

#[test]
fn the_same_seed_gives_identical_answers_on_any_thread_count() {
    let text = small(0.9, 20, 1.0);
    let answer = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let (_, r) = pool.install(|| solve(&text));
        let o = &r.optima[0];
        let c = &o.confirmation;
        (
            o.optimum.length_m.to_bits(),
            o.optimum.diameter_m.to_bits(),
            o.merit_s.to_bits(),
            c.hits,
            c.best().estimate.to_bits(),
            c.best().low.to_bits(),
            c.best().high.to_bits(),
            r.flights,
        )
    };
    let one = answer(1);
    for threads in [2, 3] {
        assert_eq!(answer(threads), one, "{threads} threads against 1");
    }
}

/// The error text of `text` as a mission.
fn problems(text: &str) -> String {
    match Mission::from_toml(Path::new("robust.toml"), text) {
        Ok(_) => panic!("expected problems"),
        Err(e) => e.to_string(),
    }
}

/// The 1-based line of the first line of `text` that starts with `key`.
fn line_of(text: &str, key: &str) -> usize {
    text.lines().position(|l| l.starts_with(key)).unwrap() + 1
}

#[test]
fn check_names_the_robust_keys_with_line_value_and_range() {
    let text = shipped();
    assert!(Mission::from_toml(Path::new("ok.toml"), &text).is_ok());

    // no [dispersion]: the error names both
    let cut = text.find("\n[dispersion]").unwrap();
    let no_dispersion = &text[..cut];
    let msg = problems(no_dispersion);
    let line = line_of(no_dispersion, "target_probability");
    assert!(
        msg.contains(&format!("robust.toml:{line}"))
            && msg.contains("`design.target_probability`")
            && msg.contains("[dispersion]"),
        "{msg}"
    );

    let bad_p = text.replace("target_probability = 0.95", "target_probability = 1.0");
    let msg = problems(&bad_p);
    assert!(
        msg.contains(&format!(
            "robust.toml:{}",
            line_of(&bad_p, "target_probability")
        )) && msg.contains("`design.target_probability`: 1 is out of range")
            && msg.contains("0 < value < 1"),
        "{msg}"
    );

    let few = text.replace("robust_runs = 100", "robust_runs = 5");
    let msg = problems(&few);
    assert!(
        msg.contains(&format!("robust.toml:{}", line_of(&few, "robust_runs")))
            && msg.contains(
                "`design.robust_runs`: 5 is out of range; allowed: 10 <= value <= 100000"
            ),
        "{msg}"
    );

    let tail = text.replace("robust_runs = 100", "robust_runs = 10");
    let msg = problems(&tail);
    assert!(
        msg.contains("`design.robust_runs`: 10 draws cannot resolve the 5 % tail")
            && msg.contains("at least 1/(1 - p) = 20 draws"),
        "{msg}"
    );

    let many = text.replace("runs = 1000\n", "runs = 2000000\n");
    let msg = problems(&many);
    assert!(
        msg.contains("`dispersion.runs`: 2000000 is out of range for a robust design")
            && msg.contains("allowed: 1 <= value <= 1000000"),
        "{msg}"
    );

    let alone = text.replace("target_probability = 0.95\n", "");
    let msg = problems(&alone);
    assert!(
        msg.contains(
            "`design.robust_runs`: 100 draws per configuration apply to the robust search only"
        ),
        "{msg}"
    );
}

#[test]
fn srocket_check_accepts_the_shipped_robust_mission() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_srocket"))
        .args(["check", "missions/malindi_sun_robust.toml"])
        .current_dir(repo())
        .output()
        .unwrap();
    let so = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{so}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        so.contains("robust design: P >= 0.95, 100 draws per configuration"),
        "{so}"
    );
}

/// `srocket run` of the mission `text` into a temporary directory: (the directory, its output
/// directory, stdout); panics with both streams unless it succeeds.
fn run(text: &str) -> (tempfile::TempDir, PathBuf, String) {
    let tmp = tempfile::tempdir().unwrap();
    let mission = tmp.path().join("small_robust.toml");
    std::fs::write(&mission, text).unwrap();
    let out_dir = tmp.path().join("out");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_srocket"))
        .arg("run")
        .arg(&mission)
        .arg("--output")
        .arg(&out_dir)
        .arg("--quiet")
        .env("SROCKET_CACHE_DIR", "")
        .output()
        .unwrap();
    let so = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{so}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (tmp, out_dir, so)
}

#[test]
fn run_writes_the_robust_table_summary_and_csv() {
    let (_tmp, out_dir, so) = run(&small(0.9, 20, 1.0));
    assert!(
        so.contains("Robust optima: P(Delta T_mg >= target) >= 0.9"),
        "{so}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("summary.json")).unwrap())
            .unwrap();
    let r = &summary["robust"];
    assert_eq!(r["target_probability"], 0.9);
    assert_eq!(r["search_runs"], 20);
    assert_eq!(r["confirm_runs"], 100);
    let o = &r["optima"][0];
    let (v_n, v_r) = (
        o["nominal"]["volume_m3"].as_f64().unwrap(),
        o["robust"]["volume_m3"].as_f64().unwrap(),
    );
    let pct = o["volume_increase_pct"].as_f64().unwrap();
    assert!(
        (pct - 100.0 * (v_r / v_n - 1.0)).abs() < 1e-9,
        "volume increase: expected {}, got {pct}, threshold 1e-9",
        100.0 * (v_r / v_n - 1.0)
    );
    let p = &o["probability"];
    let (lo, est, hi) = (
        p["ci95_low"].as_f64().unwrap(),
        p["estimate"].as_f64().unwrap(),
        p["ci95_high"].as_f64().unwrap(),
    );
    assert!(lo <= est && est <= hi && hi <= 1.0 && lo >= 0.0, "{p}");
    let csv = std::fs::read_to_string(out_dir.join("robust.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 2, "{csv}");
    assert_eq!(lines[0], srocket::robust::report::CSV_HEADER);
    assert_eq!(
        lines[0].split(',').count(),
        lines[1].split(',').count(),
        "{csv}"
    );
}

/// The small mission with two payloads, 50 and 100 kg: two robust optima.
fn two_payloads(text: &str) -> String {
    let from = "payloads_kg = [50.0]";
    assert!(text.contains(from), "{from} in the small mission");
    text.replace(from, "payloads_kg = [50.0, 100.0]")
}

fn read_summary(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

/// The names in `dir`.
fn entries(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect()
}

/// The names in a JSON array of strings.
fn strings(v: &Value) -> Vec<String> {
    (v.as_array().unwrap().iter())
        .map(|s| s.as_str().unwrap().to_string())
        .collect()
}

/// The nominal optima's files (plots on, MCAP logs of the optima): their stems are
/// summary.json's flight names.
fn nominal_files(summary: &Value) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for o in summary["search"]["optima"].as_array().unwrap() {
        let stem = o["flight"]["name"].as_str().unwrap();
        for suffix in [".svg", "_track.svg", "_drag.svg", ".mcap"] {
            out.insert(format!("{stem}{suffix}"));
        }
    }
    out
}

/// The survival data of the robust optimum `o` (summary.json) are its confirmation's draws:
/// every draw's Delta T_mg, sorted, for it and for the nominal optimum; the fractions reaching
/// the target are the plain estimates, the (1 - p)-quantile is summary.json's; the plot
/// shows those fractions, the target and p.
fn check_survival(dir: &Path, o: &Value, p: f64) {
    let stem = o["flight"]["name"].as_str().unwrap();
    let prob = &o["probability"];
    let target_s = o["target_s"].as_f64().unwrap();
    let runs = prob["runs"].as_u64().unwrap();
    let csv = std::fs::read_to_string(dir.join(format!("{stem}_survival.csv"))).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some(srocket::robust::outputs::SURVIVAL_CSV_HEADER),
        "{stem}"
    );
    let rows: Vec<(u64, f64, f64)> = lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 3, "{stem}: row `{l}`");
            (
                f[0].parse().unwrap(),
                f[1].parse().unwrap(),
                f[2].parse().unwrap(),
            )
        })
        .collect();
    // 100 draws: every one kept
    assert_eq!(rows.len() as u64, runs, "{stem}: rows against the draws");
    for (i, w) in rows.windows(2).enumerate() {
        assert_eq!(w[0].0, i as u64, "{stem}: rank");
        assert!(
            w[0].1 <= w[1].1 && w[0].2 <= w[1].2,
            "{stem}: not sorted at rank {i}"
        );
    }
    let reach = |col: fn(&(u64, f64, f64)) -> f64| {
        rows.iter().filter(|r| col(r) >= target_s).count() as u64
    };
    let (hits, nominal_hits) = (reach(|r| r.1), reach(|r| r.2));
    let fraction = |k: u64| k as f64 / runs as f64;
    assert_eq!(hits, prob["hits"].as_u64().unwrap(), "{stem}: hits");
    assert_eq!(
        fraction(hits),
        prob["plain"]["estimate"].as_f64().unwrap(),
        "{stem}: the plot's fraction reaching the target against the plain estimate"
    );
    let nominal = &prob["nominal"];
    assert_eq!(nominal_hits, nominal["hits"].as_u64().unwrap(), "{stem}");
    assert_eq!(
        fraction(nominal_hits),
        nominal["plain"]["estimate"].as_f64().unwrap(),
        "{stem}: the nominal curve's fraction against its plain estimate"
    );
    // the nominal optimum sits on the target: it reaches it about half the time, the robust
    // one with p (to within the 100 draws' sampling error)
    assert!(
        nominal_hits < hits,
        "{stem}: expected the nominal optimum to reach the target in fewer than the robust \
         one's {hits} of the same draws, got {nominal_hits}"
    );
    // Hyndman and Fan's definition 7 on the CSV's column
    let h = (runs - 1) as f64 * (1.0 - p);
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    let q = rows[lo].1 + frac * (rows[lo + 1].1 - rows[lo].1);
    assert_eq!(q, prob["quantile_s"].as_f64().unwrap(), "{stem}: quantile");
    let svg = std::fs::read_to_string(dir.join(format!("{stem}_survival.svg"))).unwrap();
    for text in [
        format!("{:.4} of the draws reach the target", fraction(hits)),
        format!("same draws: {:.4}", fraction(nominal_hits)),
        format!("target: Delta T_mg = {target_s:.0} s (dashed)"),
        format!("p = {p} (dashed)"),
        "microgravity time t, s".to_string(),
        "fraction of the draws with Delta T_mg &gt;= t".to_string(),
    ] {
        assert!(
            svg.contains(&text),
            "{stem}_survival.svg: expected `{text}`"
        );
    }
}

#[test]
fn run_writes_each_robust_optimum_survival_plot_flight_plots_and_mcap() {
    let text = two_payloads(&small(0.9, 20, 1.0));
    let (_tmp, dir, so) = run(&text);
    let summary = read_summary(&dir);
    let optima = summary["robust"]["optima"].as_array().unwrap();
    assert_eq!(optima.len(), 2, "{}", summary["robust"]["unmet"]);
    let nominal = nominal_files(&summary);
    let mut robust = BTreeSet::new();
    for o in optima {
        let (m, t) = (
            o["payload_kg"].as_f64().unwrap(),
            o["target_s"].as_f64().unwrap(),
        );
        let stem = o["flight"]["name"].as_str().unwrap();
        assert_eq!(stem, format!("robust_optimum_{m:.0}kg_{:.0}min", t / 60.0));
        let files = strings(&o["files"]);
        let expected: Vec<String> = [
            "_survival.svg",
            "_survival.csv",
            ".svg",
            "_track.svg",
            "_drag.svg",
            ".mcap",
        ]
        .iter()
        .map(|s| format!("{stem}{s}"))
        .collect();
        assert_eq!(files, expected, "summary.json's files of {stem}");
        assert!(
            so.contains(&format!("  {}\n", files.join(" "))),
            "stdout names the files of {stem}:\n{so}"
        );
        for f in &files {
            let meta =
                std::fs::symlink_metadata(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
            assert!(meta.is_file() && meta.len() > 0, "{f}: {meta:?}");
            robust.insert(f.clone());
        }
        check_survival(&dir, o, 0.9);
        // the log is the robust vehicle's, flown to impact
        let c = check_mcap(
            &dir.join(format!("{stem}.mcap")),
            &text,
            "small_robust.toml",
        );
        for (meta, field) in [
            ("design.length_m", "length_m"),
            ("design.diameter_m", "diameter_m"),
        ] {
            let got: f64 = c.sizing[meta].parse().unwrap();
            assert_eq!(got, o["robust"][field].as_f64().unwrap(), "{stem}: {meta}");
        }
        let last = c.events.last().map(|e| e.1.as_str()).unwrap_or("");
        assert!(last.contains("impact"), "{stem}: last event `{last}`");
    }
    assert!(
        robust.is_disjoint(&nominal),
        "robust and nominal names meet: {:?}",
        robust.intersection(&nominal).collect::<Vec<_>>()
    );
    // every file accounted for: none overwritten by another, nothing else written
    let mut expected: BTreeSet<String> = [
        ".srocket-output",
        "summary.json",
        "sweep.csv",
        "robust.csv",
        "microgravity_map_50kg.svg",
        "microgravity_map_100kg.svg",
    ]
    .map(String::from)
    .into();
    expected.extend(nominal);
    expected.extend(robust);
    assert_eq!(entries(&dir), expected);
}

#[test]
fn log_none_writes_no_robust_mcap_and_plots_false_no_robust_svg() {
    let text = small(0.9, 20, 1.0);
    for (key, from, to, suffixes) in [
        (
            "log",
            "log = \"optima\"",
            "log = \"none\"",
            &[
                "_survival.svg",
                "_survival.csv",
                ".svg",
                "_track.svg",
                "_drag.svg",
            ][..],
        ),
        (
            "plots",
            "plots = true",
            "plots = false",
            &["_survival.csv", ".mcap"][..],
        ),
    ] {
        assert!(text.contains(from), "{from} in the small mission");
        let (_tmp, dir, so) = run(&text.replace(from, to));
        let summary = read_summary(&dir);
        let o = &summary["robust"]["optima"][0];
        let stem = o["flight"]["name"].as_str().unwrap();
        let files = strings(&o["files"]);
        let expected: Vec<String> = suffixes.iter().map(|s| format!("{stem}{s}")).collect();
        assert_eq!(files, expected, "{to}: summary.json's files of {stem}");
        // exactly the listed robust files are written
        let all = entries(&dir);
        let written: BTreeSet<&String> = all.iter().filter(|f| f.starts_with("robust_")).collect();
        assert_eq!(written, files.iter().collect(), "{to}: robust files");
        let unwanted = if key == "log" { ".mcap" } else { ".svg" };
        let found: Vec<&String> = all.iter().filter(|f| f.ends_with(unwanted)).collect();
        assert!(found.is_empty(), "{to} wrote {found:?}");
        assert!(
            !so.contains(unwanted),
            "{to}: stdout names a {unwanted} file:\n{so}"
        );
    }
}

/// The shipped mission's six robust optima (README, "Robust design"), as run on 2026-12-25:
/// the robust 50 kg / 10 min length, and every probability near 0.95.
#[test]
#[ignore = "slow: the whole robust search of missions/malindi_sun_robust.toml (about 26 000 flights, 30-90 s on 2 shared cores)"]
fn regress_the_shipped_robust_mission() {
    let text = shipped();
    let (_, r) = solve(&text);
    assert_eq!(r.optima.len(), 6, "{:?}", r.unmet);
    let l = r.optima[0].optimum.length_m;
    // our own answer (README), re-pinned on 2026-12-25 after the linear-body march reused the
    // cylinder's kernel terms: the tables changed by at most 8.8e-16 relative, and the robust
    // refinement's answer moved within its 5 mm length tolerance, from 7.472266070592271 m
    // (the quantile merit is piecewise smooth in its order statistics, so rounding-level
    // inputs can move the converged point anywhere inside the tolerance; the answer is still
    // the same bit for bit from run to run and across thread counts)
    assert!(
        (l - 7.472_764_907_682_039).abs() < 1e-9,
        "50 kg / 600 s robust length: expected 7.472764907682039 m, got {l} m, threshold 1e-9 m"
    );
    for o in &r.optima {
        let p = o.confirmation.best();
        assert!(
            (0.94..=0.96).contains(&p.estimate) && p.low <= 0.95 && 0.95 <= p.high,
            "{} kg / {} s: expected P near 0.95 with its interval covering it, got {p:?}, threshold [0.94, 0.96]",
            o.optimum.payload_kg,
            o.optimum.target_s
        );
        let n = o.nominal.as_ref().unwrap();
        assert!(o.optimum.evaluation.volume_m3 > n.evaluation.volume_m3);
    }
}
