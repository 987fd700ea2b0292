//! Mission text -> `Mission::from_toml` (and the message of a refusal): no panic, hang or OOM.
//! The same calls as `tests/fuzz_corpus.rs`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        match srocket::mission::Mission::from_toml(std::path::Path::new("fuzz.toml"), text) {
            Ok(m) => assert!(!m.name.trim().is_empty()),
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
});
