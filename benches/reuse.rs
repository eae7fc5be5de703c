//! What a rebuild takes over from the previous system (issues 11 and 13):
//! [`TyreSystem::build`] afresh against [`TyreSystem::build_reusing`] chained, side by side in
//! one run, for three Campbell speeds of the default full tyre (0, 100, 200 km/h; 80 modes,
//! the forward and backward waves of each) and for two calibration iterates (the
//! parameterization's spring stiffnesses and 10 % stiffer ones; the three calibration modes).
//!
//! ```sh
//! cargo bench --bench reuse -- --warm-up-time 1 --measurement-time 5
//! ```

use criterion::{criterion_group, criterion_main, Criterion};
use tyrering::analysis::calibrate::calibration_modes_reusing;
use tyrering::analysis::campbell::spins_of_speeds;
use tyrering::analysis::rotation::rotating_modes;
use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::Config;
use tyrering::model::Variant;

/// The three speeds' wave counts, building each system afresh or from the previous one.
fn campbell_speeds(config: &Config, spins: &[f64], reuse: bool) -> usize {
    let options = SystemOptions {
        structural_modes: 80,
        ..Default::default()
    };
    let mut previous: Option<TyreSystem> = None;
    let mut waves = 0;
    for &spin in spins {
        let mut c = config.clone();
        c.tyre.rotation_speed = spin;
        let system = if reuse {
            TyreSystem::build_reusing(&c, Variant::Full, &options, previous.take())
        } else {
            TyreSystem::build(&c, Variant::Full, &options)
        }
        .unwrap();
        waves += rotating_modes(&system).unwrap().len();
        previous = Some(system);
    }
    waves
}

/// Two calibration iterates' modes, building each system afresh or from the previous one.
fn calibration_iterates(configs: &[Config], reuse: bool) -> f64 {
    let mut previous: Option<TyreSystem> = None;
    let mut sum = 0.0;
    for c in configs {
        let (modes, system) =
            calibration_modes_reusing(c, Variant::Full, 40, previous.take()).unwrap();
        sum += modes.translation_hz;
        previous = reuse.then_some(system);
    }
    sum
}

fn benches(c: &mut Criterion) {
    let config = Config::paper_default();
    let mut g = c.benchmark_group("rebuild");
    g.sample_size(10);
    let spins = spins_of_speeds(&config, &[0.0, 100.0, 200.0]);
    for (name, reuse) in [("fresh", false), ("reusing", true)] {
        g.bench_function(format!("campbell_3_speeds_{name}"), |b| {
            b.iter(|| campbell_speeds(&config, &spins, reuse))
        });
    }
    let sp = config.sidewall_parameters().unwrap();
    let iterates: Vec<Config> = [1.0, 1.1]
        .iter()
        .map(|s| {
            let mut c = config.clone();
            c.sidewall.axial_stiffness = Some(s * sp.axial_stiffness);
            c.sidewall.tangential_stiffness = Some(s * sp.tangential_stiffness);
            c.sidewall.radial_stiffness = Some(s * sp.radial_stiffness);
            c
        })
        .collect();
    for (name, reuse) in [("fresh", false), ("reusing", true)] {
        g.bench_function(format!("calibration_2_iterates_{name}"), |b| {
            b.iter(|| calibration_iterates(&iterates, reuse))
        });
    }
    g.finish();
}

criterion_group!(reuse, benches);
criterion_main!(reuse);
