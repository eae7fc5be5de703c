//! `tyrering campbell` of the default full tyre over 21 speeds (0-200 km/h in steps of 10,
//! 80 modes per speed; issue 13 asks for < 5 s), side by side: the reduced model in the spin
//! (the default, `analysis::campbell_reduced`) and a whole analysis per speed
//! (`--per-speed`), and one speed alone (the per-speed cost). Criterion's minimum of 10
//! samples.
//!
//! ```sh
//! cargo bench --bench campbell -- reduced --warm-up-time 1 --measurement-time 5
//! cargo bench --bench campbell -- one_speed --warm-up-time 1 --measurement-time 5
//! cargo bench --bench campbell            # also the 21 per-speed analyses, minutes
//! ```

use criterion::{criterion_group, criterion_main, Criterion};
use tyrering::analysis::campbell::{campbell_analysis, spins_of_speeds, CampbellRequest};
use tyrering::analysis::campbell_reduced::{campbell_reduced_analysis, DEFAULT_SAMPLES};
use tyrering::config::Config;
use tyrering::model::Variant;

fn request(config: &Config, speeds_kmh: &[f64]) -> CampbellRequest {
    CampbellRequest {
        variant: Variant::Full,
        spins: spins_of_speeds(config, speeds_kmh),
        f_max_hz: 300.0,
        count: 80,
        solver: None,
    }
}

fn benches(c: &mut Criterion) {
    let config = Config::paper_default();
    let mut g = c.benchmark_group("campbell_full");
    g.sample_size(10);
    let one = request(&config, &[100.0]);
    g.bench_function("one_speed_100_kmh", |b| {
        b.iter(|| campbell_analysis(&config, &one).unwrap())
    });
    let speeds: Vec<f64> = (0..=20).map(|k| 10.0 * k as f64).collect();
    let all = request(&config, &speeds);
    g.bench_function("reduced_21_speeds_0_200_kmh", |b| {
        b.iter(|| campbell_reduced_analysis(&config, &all, DEFAULT_SAMPLES).unwrap())
    });
    g.bench_function("per_speed_21_speeds_0_200_kmh", |b| {
        b.iter(|| campbell_analysis(&config, &all).unwrap())
    });
    g.finish();
}

criterion_group!(campbell, benches);
criterion_main!(campbell);
