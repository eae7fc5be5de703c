//! `tyrering sweep` of the default full tyre, 40 modes per run, tracked onto the nominal
//! design (issue 14 asks for 200 runs in < 1 min on the 2-core machine, i.e. 0.3 s wall per
//! run). Each sample runs the nominal design and the runs; criterion's minimum of 10 samples.
//!
//! - `sweep_full_4_runs`: 4 runs over the inflation pressure (1.8-2.6 bar);
//! - `sweep_mass_4_runs_reuse` / `sweep_mass_4_runs_fresh`: 4 runs over the sidewall mass
//!   (0.6-2.4 kg), the runs taking over the nominal design's symmetry, rim stations, cavity
//!   and circulant blocks ([`StudySpec::reuse_parts`], the default) or building every run
//!   from scratch (the old path). Same results bit for bit (`tests/study_reuse.rs`).
//!
//! ```sh
//! cargo bench --bench study -- sweep_full_4_runs --warm-up-time 1 --measurement-time 5
//! cargo bench --bench study -- sweep_mass_4_runs --warm-up-time 1 --measurement-time 5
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
    for reuse_parts in [true, false] {
        let spec = StudySpec {
            factors: vec![Factor::parse("sidewall.mass=0.6:2.4:4").unwrap()],
            variant: Variant::Full,
            reuse_parts,
            ..Default::default()
        };
        let name = if reuse_parts { "reuse" } else { "fresh" };
        g.bench_function(format!("sweep_mass_4_runs_{name}"), |b| {
            b.iter(|| run_study(&config, &spec).unwrap())
        });
    }
    g.finish();
}

criterion_group!(study, benches);
criterion_main!(study);
