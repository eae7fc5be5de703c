//! The cyclic-symmetry path against the 3-D path, side by side in one run (issue 11): the
//! whole `modes` analysis (build, inflate, reduce, undamped and complex modes, exact modes
//! where the path refines by default, identification) of the ring-only tyre (inflated, and
//! uninflated as in the issue's table: `--set prestress.enabled=false`) and of the full
//! default tyre (with and without exact modes), calibration, and a 600-point FRF of the full
//! model (one drive, three responses). The 3-D full-model runs take 20-50 s each, so that
//! group takes criterion's minimum of 10 samples and is opt-in (`TYRERING_BENCH_3D_FULL=1`).
//!
//! ```sh
//! cargo bench --bench cyclic
//! cargo bench --bench cyclic -- ring_only_80_modes_unstressed --warm-up-time 1 --measurement-time 5
//! TYRERING_BENCH_3D_FULL=1 cargo bench --bench cyclic
//! ```

use criterion::{criterion_group, criterion_main, Criterion};
use tyrering::analysis::calibrate::{calibrate, CalibrationParams};
use tyrering::analysis::frf::{
    frequency_grid, frf_analysis, parse_point, parse_response, FrfRequest,
};
use tyrering::analysis::modes::modes_report;
use tyrering::config::{Config, SolverChoice};
use tyrering::model::Variant;

fn config(solver: SolverChoice) -> Config {
    let mut c = Config::paper_default();
    c.solver = solver;
    c
}

fn benches(c: &mut Criterion) {
    let full_3d = std::env::var_os("TYRERING_BENCH_3D_FULL").is_some();
    let mut g = c.benchmark_group("modes_whole_analysis");
    g.sample_size(10);
    for (name, solver) in [
        ("cyclic", SolverChoice::Cyclic),
        ("3d", SolverChoice::ThreeD),
    ] {
        let cfg = config(solver);
        g.bench_function(format!("ring_only_80_modes_{name}"), |b| {
            b.iter(|| modes_report(&cfg, Variant::RingOnly, 80, false).unwrap())
        });
        let mut unstressed = cfg.clone();
        unstressed.prestress.enabled = false;
        g.bench_function(format!("ring_only_80_modes_unstressed_{name}"), |b| {
            b.iter(|| modes_report(&unstressed, Variant::RingOnly, 80, false).unwrap())
        });
        if solver == SolverChoice::Cyclic || full_3d {
            g.bench_function(format!("full_80_modes_damped_{name}"), |b| {
                b.iter(|| modes_report(&cfg, Variant::Full, 80, true).unwrap())
            });
        }
        if solver == SolverChoice::Cyclic {
            // `--exact off`: the reduced model's values (the refinement's share of the job)
            let mut reduced = cfg.clone();
            reduced.exact_modes = Some(false);
            g.bench_function(format!("full_80_modes_damped_exact_off_{name}"), |b| {
                b.iter(|| modes_report(&reduced, Variant::Full, 80, true).unwrap())
            });
        }
    }
    g.finish();
    let mut g = c.benchmark_group("full_model_jobs");
    g.sample_size(10);
    for (name, solver) in [
        ("cyclic", SolverChoice::Cyclic),
        ("3d", SolverChoice::ThreeD),
    ] {
        if solver == SolverChoice::ThreeD && !full_3d {
            continue;
        }
        let cfg = config(solver);
        let req = FrfRequest::new(
            Variant::Full,
            vec![parse_point("radial@0deg").unwrap()],
            vec![
                parse_response("radial@0deg").unwrap(),
                parse_response("radial@180deg").unwrap(),
                parse_response("spindle-fx").unwrap(),
            ],
            frequency_grid(0.5, 300.0, 0.5).unwrap(),
        );
        g.bench_function(format!("frf_600_points_{name}"), |b| {
            b.iter(|| frf_analysis(&cfg, &req).unwrap())
        });
        g.bench_function(format!("calibrate_{name}"), |b| {
            b.iter(|| calibrate(&cfg, &CalibrationParams::default()).unwrap())
        });
    }
    g.finish();
}

criterion_group!(cyclic_benches, benches);
criterion_main!(cyclic_benches);
