//! Design studies (issue 14): sensitivities against central differences of whole analyses,
//! a sweep against the same `--set` runs one by one, mode tracking through crossings built on
//! purpose, and bad input refused before any run.

use std::process::Command;

use tyrering::analysis::modes::modes_report;
use tyrering::analysis::sensitivity::{
    sensitivity_analysis, MatrixDerivative, Method, MethodChoice, SensitivityOptions,
    SensitivityReport,
};
use tyrering::analysis::study::{format_value, run_study, Factor, RunStatus, StudySpec};
use tyrering::config::{Config, SolverChoice};
use tyrering::model::Variant;

/// The largest relative difference of the eigenvalue-derivative sensitivities from the
/// whole-analysis ones over all entries with `|S| > floor`, and the number of entries compared.
fn worst_relative(
    eigen: &SensitivityReport,
    whole: &SensitivityReport,
    floor: f64,
) -> (f64, usize) {
    assert_eq!(eigen.modes.len(), whole.modes.len());
    let mut worst = 0.0f64;
    let mut compared = 0;
    for (i, row) in whole.frequency.iter().enumerate() {
        for (j, w) in row.iter().enumerate() {
            let w = w.expect("the whole analyses tracked every mode");
            let e = eigen.frequency[i][j].expect("eigen derivative");
            if w.abs() > floor {
                worst = worst.max((e / w - 1.0).abs());
                compared += 1;
            }
        }
    }
    (worst, compared)
}

fn options(variant: Variant, params: &[&str], method: MethodChoice) -> SensitivityOptions {
    SensitivityOptions {
        variant,
        params: params.iter().map(|s| s.to_string()).collect(),
        method,
        ..Default::default()
    }
}

#[test]
fn eigenvalue_derivatives_match_central_differences_of_whole_analyses_ring_only() {
    let config = Config::paper_default();
    let params = [
        "treadband.storage_modulus",
        "treadband.poisson_ratio",
        "treadband.density",
        "treadband.thickness",
        "treadband.width",
        "sidewall.radial_stiffness",
        "sidewall.tangential_stiffness",
        "sidewall.axial_stiffness",
        "sidewall.mass",
    ];
    let eigen = sensitivity_analysis(
        &config,
        &options(Variant::RingOnly, &params, MethodChoice::Auto),
    )
    .unwrap();
    assert!(eigen.parameters.iter().all(|p| p.method == Method::Eigen));
    let whole = sensitivity_analysis(
        &config,
        &options(Variant::RingOnly, &params, MethodChoice::Whole),
    )
    .unwrap();
    assert!(whole.parameters.iter().all(|p| p.method == Method::Whole));
    // measured: 3.6e-4 (the width on the (2,1) axial mode), most below 1e-5; the issue asks 1 %
    let (worst, compared) = worst_relative(&eigen, &whole, 0.01);
    assert!(compared > 50, "{compared}");
    assert!(worst < 2e-3, "worst relative difference {worst:.3e}");
    // an independent reference: the axial mode is the rigid ring's axial translation on the
    // axial springs (Eq. 22, omega^2 = k_a / (rho h) per unit area), f ~ sqrt(k_a): S = 1/2
    let axial = eigen.modes.iter().position(|m| m.label == "axial").unwrap();
    let ka = params
        .iter()
        .position(|p| *p == "sidewall.axial_stiffness")
        .unwrap();
    let s = eigen.frequency[axial][ka].unwrap();
    assert!((s - 0.5).abs() < 2e-3, "S(axial, k_a) = {s}"); // measured 0.49994
}

#[test]
fn eigenvalue_derivatives_match_whole_analyses_on_the_full_model() {
    let config = Config::paper_default();
    let params = ["treadband.storage_modulus", "cavity.bulk_modulus"];
    let eigen = sensitivity_analysis(
        &config,
        &options(Variant::Full, &params, MethodChoice::Auto),
    )
    .unwrap();
    let whole = sensitivity_analysis(
        &config,
        &options(Variant::Full, &params, MethodChoice::Whole),
    )
    .unwrap();
    // The whole analyses differentiate the reduced model, whose acoustic truncation (rigid-wall
    // modes below 1500 Hz + static corrections) leaves the air-dominated modes a residual of
    // up to 5.9e-2 (`tyrering modes`); the eigenvalue derivatives are those of the exact block
    // eigenvalues. Measured: relative 1.1e-3 at most where |S| > 0.05 (acoustic 1 on K),
    // absolute 4.8e-4 at most (acoustic 1 on K; 2.8e-4 = 1.6 % of its small S = 0.018 on E').
    let (worst, compared) = worst_relative(&eigen, &whole, 0.05);
    assert!(compared >= 12, "{compared}"); // 14: E' on 13 modes, K on acoustic 1
    assert!(worst < 1e-2, "worst relative difference {worst:.3e}");
    let mut worst_abs = 0.0f64;
    for (e, w) in eigen
        .frequency
        .iter()
        .flatten()
        .zip(whole.frequency.iter().flatten())
    {
        worst_abs = worst_abs.max((e.unwrap() - w.unwrap()).abs());
    }
    assert!(
        worst_abs < 1.5e-3,
        "worst absolute difference {worst_abs:.3e}"
    );
    // the first acoustic mode follows the speed of sound sqrt(K / rho): S(K) near +1/2, less
    // the structure's share of its energy
    let ac = eigen
        .modes
        .iter()
        .position(|m| m.label == "acoustic 1")
        .unwrap();
    let s = eigen.frequency[ac][1].unwrap();
    assert!(s > 0.3 && s < 0.5, "S(acoustic 1, K) = {s}");
}

/// The largest absolute difference of the frequency sensitivities.
fn worst_absolute(eigen: &SensitivityReport, whole: &SensitivityReport) -> f64 {
    let mut worst = 0.0f64;
    for (e, w) in eigen
        .frequency
        .iter()
        .flatten()
        .zip(whole.frequency.iter().flatten())
    {
        worst = worst.max((e.unwrap() - w.unwrap()).abs());
    }
    worst
}

#[test]
fn scaled_and_reinflated_matrix_derivatives_match_whole_analyses_on_the_full_model() {
    // the densities and the air's density by the exact scaling of one part's nominal block
    // matrix, the pressure and N_yy by the nominal sector model re-inflated with the changed
    // loads (their effect is the prestate's alone): no rebuild; each against two complete
    // analyses
    let config = Config::paper_default();
    let params = [
        "treadband.density",
        "sidewall.mass",
        "wheel.density",
        "cavity.density",
        "tyre.inflation_pressure",
        "prestress.axial_edge_tension",
    ];
    let eigen = sensitivity_analysis(
        &config,
        &options(Variant::Full, &params, MethodChoice::Auto),
    )
    .unwrap();
    let kinds: Vec<MatrixDerivative> = eigen.parameters.iter().map(|p| p.matrices).collect();
    assert_eq!(
        kinds,
        [
            MatrixDerivative::Scaled,
            MatrixDerivative::Scaled,
            MatrixDerivative::Scaled,
            MatrixDerivative::Scaled,
            MatrixDerivative::ReinflatedInPlace,
            MatrixDerivative::ReinflatedInPlace,
        ]
    );
    assert!(eigen.parameters.iter().all(|p| p.method == Method::Eigen));
    let whole = sensitivity_analysis(
        &config,
        &options(Variant::Full, &params, MethodChoice::Whole),
    )
    .unwrap();
    let (worst, compared) = worst_relative(&eigen, &whole, 0.05);
    eprintln!("scaled/reinflated vs whole: worst relative {worst:.3e} over {compared}, worst absolute {:.3e}", worst_absolute(&eigen, &whole));
    assert!(compared >= 30, "{compared}");
    // measured: 1.0e-6 relative, 4.7e-7 absolute (the whole analyses' exact modes differ by
    // the step's O(dp^2)); the issue asks 1 %
    assert!(worst < 1e-5, "worst relative difference {worst:.3e}");
    assert!(worst_absolute(&eigen, &whole) < 5e-6);
    // independent bounds (Rayleigh's quotient of the conservative part): a parameter that only
    // scales a mass matrix (or the air's density, which scales K_f by 1/rho and so only
    // softens) can never raise a frequency, and lowers it at most as 1/sqrt(p): -1/2 <= S <= 0;
    // the (2,0) mode is the treadband's, S(rho) near -1/2
    for row in &eigen.frequency {
        for s in &row[..4] {
            let s = s.unwrap();
            assert!((-0.5 - 1e-3..=1e-3).contains(&s), "mass-only S = {s}");
        }
    }
    let r20 = eigen.modes.iter().position(|m| m.label == "(2,0)").unwrap();
    let s = eigen.frequency[r20][0].unwrap();
    assert!(s < -0.40 && s > -0.5, "S((2,0), rho) = {s}");
}

#[test]
fn damping_parameters_leave_the_frequencies_and_match_the_damping_ratios_of_whole_analyses() {
    let config = Config::paper_default();
    let params = [
        "treadband.loss_factor",
        "sidewall.radial_damping",
        "sidewall.tangential_damping",
        "sidewall.axial_damping",
    ];
    let undamped = sensitivity_analysis(
        &config,
        &options(Variant::RingOnly, &params, MethodChoice::Auto),
    )
    .unwrap();
    assert!(undamped
        .parameters
        .iter()
        .all(|p| p.matrices == MatrixDerivative::Zero));
    assert!(undamped.frequency.iter().flatten().all(|s| *s == Some(0.0)));
    let damped = |method| SensitivityOptions {
        damped: true,
        ..options(Variant::RingOnly, &params, method)
    };
    let eigen = sensitivity_analysis(&config, &damped(MethodChoice::Auto)).unwrap();
    assert!(eigen
        .parameters
        .iter()
        .all(|p| p.matrices == MatrixDerivative::Scaled));
    let whole = sensitivity_analysis(&config, &damped(MethodChoice::Whole)).unwrap();
    // the whole analyses' undamped frequencies do not move either
    assert!(whole
        .frequency
        .iter()
        .flatten()
        .all(|s| s.unwrap().abs() < 1e-9));
    let (e, w) = (eigen.damping.unwrap(), whole.damping.unwrap());
    let mut worst = 0.0f64;
    let mut compared = 0;
    for (re, rw) in e.iter().zip(&w) {
        for (a, b) in re.iter().zip(rw) {
            let (a, b) = (a.unwrap(), b.unwrap());
            if b.abs() > 0.05 {
                worst = worst.max((a / b - 1.0).abs());
                compared += 1;
            }
        }
    }
    eprintln!("damping ratios vs whole: worst relative {worst:.3e} over {compared}");
    // measured 3.6e-6 (the derivative of the exact complex eigenvalue against the whole
    // analyses' exact complex modes); the reduced models' complex modes on the nominal basis
    // were off by up to 33 % ((1,1) axial on eta: 0.089 against 0.067)
    assert!(compared >= 30, "{compared}");
    assert!(worst < 3e-5, "worst relative difference {worst:.3e}");
    // an independent check: to first order in the damping, zeta is proportional to a common
    // factor on every damping constant (the ring-only model's are eta and the three
    // dashpots), so their normalized sensitivities add to 1, up to the second-order terms
    // (O(zeta^2), larger where non-proportional damping mixes close modes of one harmonic)
    let mut worst_sum = 0.0f64;
    for (i, row) in e.iter().enumerate() {
        let sum: f64 = row.iter().map(|s| s.unwrap()).sum();
        eprintln!("{}: sum of S_zeta {sum:.6}", eigen.modes[i].label);
        worst_sum = worst_sum.max((sum - 1.0).abs());
    }
    eprintln!("sum of S_zeta: worst |sum - 1| {worst_sum:.3e}");
    assert!(worst_sum < 3e-2, "{worst_sum}");
}

#[test]
fn sweep_exact_off_gives_the_reduced_models_values_and_auto_the_refined_ones() {
    for exact in [Some(false), None, Some(true)] {
        let spec = StudySpec {
            exact,
            ..axial_stiffness_sweep(2, false)
        };
        let r = run_study(&Config::paper_default(), &spec).unwrap();
        for run in &r.runs {
            let set = format!("sidewall.axial_stiffness={}", format_value(run.values[0]));
            let mut config = Config::load(None, &[set]).unwrap();
            config.exact_modes = exact;
            let one = modes_report(&config, Variant::RingOnly, spec.count, false).unwrap();
            config.exact_modes = if exact == Some(false) {
                None
            } else {
                Some(false)
            };
            let other = modes_report(&config, Variant::RingOnly, spec.count, false).unwrap();
            let mut differs = 0;
            for m in &run.modes {
                let j = m.run_entry.expect("every mode tracked");
                let f = m.frequency_hz.unwrap();
                assert_eq!(
                    f.to_bits(),
                    one.modes[j].frequency_hz.to_bits(),
                    "{exact:?}"
                );
                if f != other.modes[j].frequency_hz {
                    differs += 1;
                }
            }
            // refinement moves most modes (by up to ~1e-4 relative on ring-only)
            assert!(
                differs * 2 > run.modes.len(),
                "{exact:?}: {differs} of {}",
                run.modes.len()
            );
        }
    }
}

fn axial_stiffness_sweep(count: usize, damped: bool) -> StudySpec {
    StudySpec {
        factors: vec![
            Factor::parse(&format!("sidewall.axial_stiffness=1.8e6:6e6:{count}")).unwrap(),
        ],
        variant: Variant::RingOnly,
        damped,
        ..Default::default()
    }
}

#[test]
fn a_sweep_equals_the_same_set_runs_one_by_one_bit_for_bit() {
    let spec = axial_stiffness_sweep(3, true);
    let base = Config::paper_default();
    let r = run_study(&base, &spec).unwrap();
    assert_eq!(r.runs.len(), 3);
    for run in &r.runs {
        assert_eq!(run.status, RunStatus::Ok);
        let set = format!("sidewall.axial_stiffness={}", format_value(run.values[0]));
        let one = modes_report(
            &Config::load(None, &[set]).unwrap(),
            Variant::RingOnly,
            spec.count,
            true,
        )
        .unwrap();
        let mut found = 0;
        for m in &run.modes {
            let j = m.run_entry.expect("every mode tracked");
            assert_eq!(
                m.frequency_hz.unwrap().to_bits(),
                one.modes[j].frequency_hz.to_bits()
            );
            assert_eq!(
                m.damping_ratio.unwrap().to_bits(),
                one.modes[j].damping_ratio.unwrap().to_bits()
            );
            assert_eq!(m.run_label.as_deref(), Some(one.modes[j].label.as_str()));
            found += 1;
        }
        assert_eq!(found, r.nominal.len());
    }
}

#[test]
fn tracking_follows_modes_through_crossings_not_sort_order() {
    // k_a from 1.8e6 to 6e6 N/m3 lifts the axial mode (45 Hz) through the torsion mode
    // (71 Hz, harmonic 0 both) and the (1,1) axial mode (57 Hz) through the (1,0) radial mode
    // (82 Hz, harmonic 1 both): two crossings inside one harmonic each
    let spec = axial_stiffness_sweep(5, false);
    let r = run_study(&Config::paper_default(), &spec).unwrap();
    let index = |label: &str| r.nominal.iter().position(|m| m.label == label).unwrap();
    let (axial, torsion, a11, r10) = (
        index("axial"),
        index("torsion"),
        index("(1,1)"),
        index("(1,0)"),
    );
    let f = |run: usize, mode: usize| r.runs[run].modes[mode].frequency_hz.unwrap();
    let last = r.runs.len() - 1;
    // the crossings happen: order at the ends is swapped
    assert!(f(0, axial) < f(0, torsion) && f(last, axial) > f(last, torsion));
    assert!(f(0, a11) < f(0, r10) && f(last, a11) > f(last, r10));
    let k0 = r.runs[0].values[0];
    let f0 = f(0, axial);
    for (k, run) in r.runs.iter().enumerate() {
        // each curve keeps its own identity: the run's own identification agrees
        for (mode, label) in [
            (axial, "axial"),
            (torsion, "torsion"),
            (a11, "(1,1)"),
            (r10, "(1,0)"),
        ] {
            assert_eq!(run.modes[mode].run_label.as_deref(), Some(label), "run {k}");
            assert!(run.modes[mode].mac.unwrap() > 0.99, "run {k} {label}");
        }
        // independent reference: the rigid ring's axial translation, Eq. 22, f ~ sqrt(k_a)
        let expected = f0 * (run.values[0] / k0).sqrt();
        assert!(
            (f(k, axial) / expected - 1.0).abs() < 3e-3,
            "run {k}: {} vs {expected}",
            f(k, axial)
        ); // measured 7e-4 at the far end
           // torsion does not feel k_a (Eq. 19): constant but for the prestate's 6.6e-6
        assert!((f(k, torsion) / f(0, torsion) - 1.0).abs() < 5e-5);
    }
}

#[test]
fn a_failing_run_is_reported_and_the_study_goes_on() {
    // the ring with 89 elements around and the wheel with 90 have no common period: the
    // cyclic path refuses the first run, the second (90) is the nominal design
    let spec = StudySpec {
        factors: vec![Factor::parse("mesh.circumferential_elements=89:90:2").unwrap()],
        variant: Variant::NoCavity,
        solver: SolverChoice::Cyclic,
        count: 20,
        ..Default::default()
    };
    let r = run_study(&Config::paper_default(), &spec).unwrap();
    assert_eq!(r.failed(), 1);
    assert_eq!(r.runs[0].status, RunStatus::Failed);
    assert!(
        r.runs[0]
            .message
            .as_deref()
            .unwrap()
            .contains("not rotationally periodic"),
        "{:?}",
        r.runs[0].message
    );
    assert_eq!(r.runs[1].status, RunStatus::Ok);
    let csv = r.table().to_csv();
    assert!(csv.lines().nth(1).unwrap().contains("failed"), "{csv}");
}

fn tyrering(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tyrering"))
        .args(args)
        .output()
        .expect("run tyrering")
}

#[test]
fn bad_input_exits_2_before_any_run_and_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("tyrering-studies-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out.csv");
    let plot = dir.join("plot.png");
    let o = out.to_str().unwrap();
    let p = plot.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["sweep", "--vary", "tyre.inflation_presure=1.8e5:2.6e5:3"],
            "inflation_presure",
        ),
        (
            vec!["sweep", "--vary", "treadband.poisson_ratio=0.3:0.6:4"],
            "treadband.poisson_ratio",
        ),
        (
            vec!["sweep", "--vary", "tyre.inflation_pressure=1.8e5:2.6e5:0"],
            "N = 0",
        ),
        (
            vec![
                "sweep",
                "--vary",
                "tyre.inflation_pressure=1.8e5:2.6e5:200",
                "--vary",
                "treadband.storage_modulus=4e8:5e8:200",
            ],
            "40000 runs",
        ),
        (
            vec![
                "sweep",
                "--vary",
                "treadband.storage_modulus=normal(4.5e8,2e7)",
            ],
            "--samples",
        ),
        (
            vec![
                "sweep",
                "--samples",
                "20",
                "--vary",
                "treadband.storage_modulus=normal(4.5e8,5e8)",
            ],
            "treadband.storage_modulus",
        ),
        (
            vec![
                "sweep",
                "--vary",
                "tyre.inflation_pressure=1.8e5:2.6e5:3",
                "--vary",
                "treadband.storage_modulus=4e8:5e8:3",
                "--plot",
                p,
            ],
            "1-D sweep",
        ),
        (
            vec!["sensitivity", "--params", "treadband.modulus"],
            "treadband.modulus",
        ),
        (
            vec![
                "sensitivity",
                "--variant",
                "ring-only",
                "--params",
                "cavity.bulk_modulus",
            ],
            "no cavity",
        ),
    ];
    for (args, needle) in cases {
        let mut all = args.clone();
        all.extend(["--variant", "ring-only", "--out", o]);
        if args[0] == "sensitivity" {
            all = args.clone();
            all.extend(["--csv", o]);
        }
        let r = tyrering(&all);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{all:?}: {err}");
        assert!(err.contains(needle), "{all:?}: {err}");
        assert!(!out.exists() && !plot.exists(), "{all:?} wrote a file");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_pinned_nominal_design_has_every_default_parameter_and_the_same_sidewall_mass() {
    // the default config leaves the sidewall mass to the construction estimate; the pinned
    // design states it, so `sidewall.mass` (a default parameter) can be perturbed, and
    // the mass split (walls, beads, ring-edge share) is the unpinned design's, bit for bit
    let config = Config::paper_default();
    assert!(config.sidewall.mass.is_none());
    let pinned = tyrering::analysis::sensitivity::pinned(&config).unwrap();
    let (a, b) = (config.sidewall_mass(), pinned.sidewall_mass());
    assert_eq!(a.wall.to_bits(), b.wall.to_bits());
    assert_eq!(a.beads.to_bits(), b.beads.to_bits());
    assert_eq!(a.ring_fraction.to_bits(), b.ring_fraction.to_bits());
    let m = tyrering::analysis::sensitivity::nominal_value(&pinned, "sidewall.mass").unwrap();
    assert_eq!(m, config.sidewall_mass_total().0);
    assert!(m > 0.0, "{m}");
}

#[test]
fn the_cli_sweep_passes_exact_through() {
    // `sweep --exact off|auto` on the CLI: the frequency columns differ, and each is the
    // `modes --exact` run of the same `--set` (to the digits its CSV prints)
    let dir = std::env::temp_dir().join(format!("tyrering-studies-exact-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let column = |path: &std::path::Path, name: &str| -> Vec<String> {
        // the cells of a CSV line; labels such as "(1,1)" are quoted
        let cells = |line: &str| -> Vec<String> {
            let (mut out, mut cell, mut quoted) = (Vec::new(), String::new(), false);
            for ch in line.chars() {
                match ch {
                    '"' => quoted = !quoted,
                    ',' if !quoted => out.push(std::mem::take(&mut cell)),
                    c => cell.push(c),
                }
            }
            out.push(cell);
            out
        };
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        let header = cells(lines.next().unwrap());
        let j = header.iter().position(|h| h == name).unwrap();
        lines.map(|l| cells(l)[j].clone()).collect()
    };
    let mut frequencies = Vec::new();
    for exact in ["off", "auto"] {
        let out = dir.join(format!("sweep-{exact}.csv"));
        let o = tyrering(&[
            "sweep",
            "--variant",
            "ring-only",
            "--vary",
            "sidewall.axial_stiffness=2e6:2e6:1",
            "--exact",
            exact,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let modes = dir.join(format!("modes-{exact}.csv"));
        let o = tyrering(&[
            "modes",
            "--variant",
            "ring-only",
            "--count",
            "40",
            "--set",
            "sidewall.axial_stiffness=2e6",
            "--exact",
            exact,
            "--csv",
            modes.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let swept = column(&out, "frequency_hz");
        let single = column(&modes, "frequency_hz");
        // every tracked frequency is one of the `modes` run's, to its CSV's three decimals
        for f in &swept {
            let f: f64 = f.parse().unwrap();
            assert!(
                single.contains(&format!("{f:.3}")),
                "--exact {exact}: {f} Hz is not among the modes run's {single:?}"
            );
        }
        frequencies.push(swept);
    }
    assert_ne!(frequencies[0], frequencies[1]);
    let o = tyrering(&[
        "sweep",
        "--vary",
        "tyre.inflation_pressure=2e5:2.2e5:2",
        "--exact",
        "maybe",
    ]);
    assert_eq!(o.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).ok();
}
