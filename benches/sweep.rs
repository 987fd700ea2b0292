//! The design search of `srocket run` (sweep of the paper grid for three payloads, then the
//! refinement of the six optima), without writing outputs; and the three guidance laws in a row
//! (the full paper reproduction). Run with `cargo bench --bench sweep`.

use std::path::Path;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use srocket::mission::Mission;
use srocket::search::{Progress, SearchContext};

fn mission(file: &str) -> Mission {
    Mission::load(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("missions")
            .join(file),
    )
    .unwrap()
}

fn search(file: &str) -> usize {
    let ctx = SearchContext::new(mission(file)).unwrap();
    let result = srocket::search::search(&ctx, &Progress::none()).unwrap();
    result.optima.len()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sweep");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(20));
    g.bench_function("malindi_sun_search", |b| {
        b.iter(|| search("malindi_sun.toml"))
    });
    g.bench_function("three_laws_search", |b| {
        b.iter(|| {
            [
                "malindi_radial.toml",
                "malindi_constant.toml",
                "malindi_sun.toml",
            ]
            .iter()
            .map(|f| search(f))
            .sum::<usize>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
