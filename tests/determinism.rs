//! Every output of `srocket run` except the wall-clock timing is the same whatever the number of
//! threads (issue 12: on 75d3460 `refinement_flights` in `summary.json` depended on it, because
//! the refinement shared one table memo between threads).
//!
//! The sun-pointing mission with its grid cut to l = 6..12 m, d = 0.2..0.8 m and the 50 kg payload,
//! so that the search still refines both optima (10 and 15 min) in a few seconds; run with one and with two rayon
//! threads (`RAYON_NUM_THREADS`), then every file compared byte for byte (`summary.json` without
//! its `timing`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

fn mission(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("missions")
        .join(name)
}

/// `malindi_sun.toml` with a smaller design space.
fn small_mission(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(mission("malindi_sun.toml")).unwrap();
    let replaced = text
        .replace("payloads_kg = [50.0, 100.0, 200.0]", "payloads_kg = [50.0]")
        .replace(
            "length_m = { min = 3.0, max = 15.0, step = 1.0 }",
            "length_m = { min = 6.0, max = 12.0, step = 1.0 }",
        )
        .replace(
            "diameter_m = { min = 0.20, max = 1.50, step = 0.05 }",
            "diameter_m = { min = 0.20, max = 0.80, step = 0.05 }",
        );
    assert_ne!(
        replaced, text,
        "the design section of malindi_sun.toml moved"
    );
    let path = dir.join("small_sun.toml");
    std::fs::write(&path, replaced).unwrap();
    path
}

/// Every file of a flat output directory, by name (summary.json parsed, its timing removed).
fn outputs(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut files = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        let name = e.file_name().into_string().unwrap();
        let mut bytes = std::fs::read(e.path()).unwrap();
        if name == "summary.json" {
            let mut v: Value = serde_json::from_slice(&bytes).unwrap();
            assert!(v["timing"].is_object(), "summary.json has its timing");
            v.as_object_mut().unwrap().remove("timing");
            bytes = serde_json::to_vec_pretty(&v).unwrap();
        }
        files.insert(name, bytes);
    }
    files
}

#[test]
fn one_and_two_threads_write_the_same_results() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_mission(tmp.path());
    let mut runs = Vec::new();
    for threads in ["1", "2"] {
        let out = tmp.path().join(format!("threads{threads}"));
        let ran = Command::new(env!("CARGO_BIN_EXE_srocket"))
            .current_dir(tmp.path())
            .env("SROCKET_CACHE_DIR", "")
            .env("RAYON_NUM_THREADS", threads)
            .arg("run")
            .arg(&file)
            .arg("--output")
            .arg(&out)
            .arg("--quiet")
            .output()
            .unwrap();
        assert!(
            ran.status.success(),
            "srocket run with {threads} thread(s): {}",
            String::from_utf8_lossy(&ran.stderr)
        );
        runs.push(outputs(&out));
    }
    let (one, two) = (&runs[0], &runs[1]);
    assert_eq!(
        one.keys().collect::<Vec<_>>(),
        two.keys().collect::<Vec<_>>(),
        "the same files"
    );
    assert!(
        one.keys().filter(|n| n.ends_with(".mcap")).count() == 2,
        "two optima logged: {:?}",
        one.keys()
    );
    let differ: Vec<&String> = one.keys().filter(|n| one[*n] != two[*n]).collect();
    assert!(
        differ.is_empty(),
        "files that differ between 1 and 2 threads: {differ:?}"
    );
}
