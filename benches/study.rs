//! `tyrering sweep` of the default full tyre: 4 runs over the inflation pressure (1.8-2.6 bar),
//! 40 modes per run, tracked onto the nominal design (issue 14 asks for 200 runs in < 1 min
//! on the 2-core machine, i.e. 0.3 s wall per run). Each sample runs the nominal design and
//! the 4 runs; criterion's minimum of 10 samples.
//!
//! ```sh
//! cargo bench --bench study -- sweep_full_4_runs --warm-up-time 1 --measurement-time 5
//! ```

use criterion::{criterion_group, criterion_main, Criterion};
use tyrering::analysis::study::{run_study, Factor, StudySpec};
use tyrering::config::Config;
use tyrering::model::Variant;

fn benches(c: &mut Criterion) {
    let config = Config::paper_default();
    let mut g = c.benchmark_group("study_full");
    g.sample_size(10);
    let spec = StudySpec {
        factors: vec![Factor::parse("tyre.inflation_pressure=1.8e5:2.6e5:4").unwrap()],
        variant: Variant::Full,
        ..Default::default()
    };
    g.bench_function("sweep_full_4_runs", |b| {
        b.iter(|| run_study(&config, &spec).unwrap())
    });
    g.finish();
}

criterion_group!(study, benches);
criterion_main!(study);
