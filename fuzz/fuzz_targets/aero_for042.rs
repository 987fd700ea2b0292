//! Text -> the aerodynamic importer of this format under each option set: no panic, hang or
//! OOM. The same calls as `crates/aero/tests/fuzz_corpus.rs`.
#![no_main]

use aero::import::{Format, ImportOptions, RasAeroPower, parse};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let plain = ImportOptions {
        reynolds_length_m: Some(1.11),
        ..Default::default()
    };
    let full = ImportOptions {
        reference_area_m2: Some(0.0127),
        datcom_length_unit_m: Some(1.0),
        rasaero_power: RasAeroPower::On,
        axisymmetric_sideslip: true,
        ..plain
    };
    for options in [plain, full] {
        if let Ok(table) = parse(text, "fuzz", Format::DatcomFor042, &options) {
            assert!(table.reference_area_m2() > 0.0);
        }
    }
});
