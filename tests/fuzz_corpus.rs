//! Replays the committed fuzz corpus and crasher inputs of the mission loader
//! (`fuzz/corpus/mission`, `fuzz/crashers/mission`) through the calls of the fuzz target
//! (`fuzz/fuzz_targets/mission.rs`), on the stable toolchain in every `cargo test`: none may
//! panic (issue 12). The importers' corpora are replayed by `crates/aero/tests/fuzz_corpus.rs`.

use std::path::Path;

use srocket::mission::Mission;

/// The calls of the fuzz target.
fn replay(text: &str) {
    match Mission::from_toml(Path::new("fuzz.toml"), text) {
        Ok(m) => assert!(!m.name.trim().is_empty()),
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

#[test]
fn regress_fuzz_corpus_mission() {
    let fuzz = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut files = Vec::new();
    for dir in ["corpus", "crashers"] {
        let Ok(entries) = std::fs::read_dir(fuzz.join(dir).join("mission")) else {
            continue;
        };
        files.extend(entries.map(|e| e.unwrap().path()).filter(|p| p.is_file()));
    }
    files.sort();
    assert!(!files.is_empty(), "no mission corpus");
    let started = std::time::Instant::now();
    for path in &files {
        let bytes = std::fs::read(path).unwrap();
        let Ok(text) = std::str::from_utf8(&bytes) else {
            continue;
        };
        if std::panic::catch_unwind(|| replay(text)).is_err() {
            panic!("{} panics the mission loader", path.display());
        }
    }
    let s = started.elapsed().as_secs_f64();
    // Generous (a loaded machine); the replay takes well under a second.
    assert!(s < 10.0, "{} inputs took {s:.1} s", files.len());
}
