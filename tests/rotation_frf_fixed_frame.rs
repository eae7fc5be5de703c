//! The fixed-frame FRF of the spinning tyre (`analysis::rotation_frf`, `docs/rotation.md`): a
//! force fixed in space, responses at ground-fixed points and the spindle loads, each harmonic
//! solved at its shifted rotating-frame frequency `w +/- n Omega`. Ring-only variant, 48 x 6
//! mesh (cyclic path, 48 sectors).
//!
//! - At rest it is the stationary subspace FRF (the two travelling halves of every harmonic
//!   add up to it), to round-off.
//! - At 100 km/h each radial `(n,0)` peak of the tread point receptance sits at the ground-fixed
//!   frequencies `f_rot +/- n Omega / 2 pi` of the forward and backward waves that the
//!   gyroscopic eigen solve (`analysis::rotation::rotating_modes`) reports, and the spindle
//!   moment `Mx` of an axial drive at the `(1,1)` waves' fixed-frame frequencies (`n = 1`:
//!   the spindle's frequency shift), not at their rotating-frame ones.
//! - Reciprocity of a gyroscopic system: with symmetric `K`, `M`, `C`, `H` and a skew `G`,
//!   `D(w, Omega)^T = D(w, -Omega)`, and the fixed-frame sum keeps it (`Pi_k^T = Pi_{-k}`):
//!   `H_ij(w, Omega) = H_ji(w, -Omega)`. The inflated tangent is not symmetric (follower
//!   pressure, `frf_reciprocity`), so this runs without inflation pressure: the prestate is the
//!   centrifugal one, whose load stiffness `-Omega^2 M_c` is symmetric.
//! - The undamped gyroscopic roots stay on the imaginary axis at 0, 100 and 200 km/h (no
//!   spurious flutter below the critical speed), ring-only and full (wheel and cavity, 48
//!   sectors). The full variant's default basis, whose acoustic part holds the rigid-wall modes
//!   to 1500 Hz and the quasi-static pressure fields of the structural basis, leaves the roots
//!   in the band off the axis by up to 1.75e-4 relative (fwd / bwd waves of one harmonic with
//!   opposite signs, not a flutter pair of equal frequencies); with the modes to 600 Hz and no
//!   quasi-static fields it is 1e-7. The off-axis part comes with that ill-conditioned part of
//!   the reduced state matrix (roots to ~10 kHz), not with the speed band: it is checked at
//!   both bases.

mod common_cli;

use common_cli::{tmpdir, tyrering};
use faer::c64;
use tyrering::analysis::frf::{parse_point, point_terms};
use tyrering::analysis::rotation::{gyroscopic_roots, rotating_modes, Direction, RotatingMode};
use tyrering::analysis::rotation_frf::fixed_frame_frf;
use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::Config;
use tyrering::model::rotation::spin_of_speed;
use tyrering::model::Variant;
use tyrering::post::identify::ModeFamily;
use tyrering::solve::frf::{Observation, ResponseKind, SparseVector};

const MESH: [&str; 2] = ["mesh.circumferential_elements=48", "mesh.axial_elements=6"];

/// The wheel and the cavity of the full variant on the ring's 48 sectors.
const FULL_MESH: [&str; 3] = [
    "wheel.mesh.circumferential_elements=48",
    "wheel.mesh.meridional_element_size=0.012",
    "cavity.circumferential_elements=48",
];

fn config(extra: &[String]) -> Config {
    let mut sets: Vec<String> = MESH.iter().map(|s| s.to_string()).collect();
    sets.extend(extra.iter().cloned());
    Config::load(None, &sets).expect("valid overrides")
}

fn spin_at(config: &Config, speed_kmh: f64) -> String {
    format!(
        "tyre.rotation_speed={}",
        spin_of_speed(speed_kmh, config.tyre.effective_rolling_radius())
    )
}

/// The system with the static corrections of `points`, and their unit forces.
fn system_with_points(c: &Config, points: &[&str]) -> (TyreSystem, Vec<(String, SparseVector)>) {
    system_of(c, Variant::RingOnly, points)
}

/// [`system_with_points`] of a variant.
fn system_of(
    c: &Config,
    variant: Variant,
    points: &[&str],
) -> (TyreSystem, Vec<(String, SparseVector)>) {
    let pre = tyrering::model::structural::StructuralModel::build(c, variant).unwrap();
    let forces: Vec<(String, SparseVector)> = points
        .iter()
        .map(|p| {
            (
                p.to_string(),
                point_terms(&pre, &parse_point(p).unwrap()).unwrap(),
            )
        })
        .collect();
    let system = TyreSystem::build(
        c,
        variant,
        &SystemOptions {
            structural_modes: 40,
            static_corrections: forces.iter().map(|f| f.1.clone()).collect(),
            ..Default::default()
        },
    )
    .expect("system builds");
    (system, forces)
}

fn max_abs(v: &[c64]) -> f64 {
    v.iter().map(|z| z.norm()).fold(0.0, f64::max)
}

#[test]
fn at_rest_the_fixed_frame_frf_is_the_stationary_frf() {
    let c = config(&[]);
    let points = [
        "radial@0deg",
        "tangential@120deg,y=0.04",
        "axial@200deg,y=0.06",
    ];
    let (system, forces) = system_with_points(&c, &points);
    let spindle = system.structure.spindle_loads(&system.prestate, None);
    let mut outputs: Vec<(Observation, ResponseKind)> = forces
        .iter()
        .map(|(n, f)| {
            (
                Observation::combination(n.clone(), f.clone()),
                ResponseKind::Mobility,
            )
        })
        .collect();
    outputs.push((spindle[0].clone(), ResponseKind::Receptance));
    outputs.push((spindle[3].clone(), ResponseKind::Receptance));
    outputs.push((spindle[4].clone(), ResponseKind::Receptance));
    let freqs: Vec<f64> = (0..200).map(|k| 5.0 + 1.5 * k as f64).collect();
    let fixed = fixed_frame_frf(&system, &forces, &outputs, &freqs).unwrap();
    let stationary = system.frf_subspace(&forces, &outputs, &freqs).unwrap();
    let mut worst = 0.0f64;
    for (o, per_input) in fixed.values.iter().enumerate() {
        for (i, v) in per_input.iter().enumerate() {
            let w = &stationary.values[o][i];
            let scale = max_abs(w);
            assert!(scale > 0.0, "output {o} input {i} is zero");
            let d: Vec<c64> = v.iter().zip(w).map(|(a, b)| a - b).collect();
            worst = worst.max(max_abs(&d) / scale);
        }
    }
    eprintln!("at rest: fixed-frame vs stationary FRF, worst relative difference {worst:.2e}");
    assert!(worst < 2e-14, "{worst:e}");
}

/// The local maximum of `|h|` nearest `f` within `window` Hz.
fn nearest_peak(freqs: &[f64], h: &[c64], f: f64, window: f64) -> Option<f64> {
    (1..h.len() - 1)
        .filter(|&k| h[k].norm() > h[k - 1].norm() && h[k].norm() >= h[k + 1].norm())
        .map(|k| {
            // parabolic interpolation of |h| through the three samples
            let (a, b, cc) = (h[k - 1].norm(), h[k].norm(), h[k + 1].norm());
            let df = freqs[k + 1] - freqs[k];
            freqs[k] + 0.5 * df * (a - cc) / (a - 2.0 * b + cc)
        })
        .filter(|p| (p - f).abs() <= window)
        .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()))
}

fn wave(
    modes: &[RotatingMode],
    n: usize,
    a: usize,
    family: Option<ModeFamily>,
    d: Direction,
) -> &RotatingMode {
    modes
        .iter()
        .find(|m| {
            m.n == n && m.a == a && m.direction == d && family.is_none_or(|f| m.id.family == f)
        })
        .unwrap_or_else(|| panic!("no ({n},{a}) {d:?} wave"))
}

#[test]
fn peaks_split_to_the_fixed_frame_frequencies_of_the_waves() {
    // light damping, so that a peak is the undamped frequency to within the resolution
    let base = config(&[]);
    let light: Vec<String> = [
        "treadband.loss_factor=0.01",
        "sidewall.radial_damping=60",
        "sidewall.tangential_damping=80",
        "sidewall.axial_damping=15",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let mut sets = light.clone();
    sets.push(spin_at(&base, 100.0));
    let c = config(&sets);
    let spin = c.tyre.rotation_speed;
    let points = ["radial@0deg", "axial@0deg,y=0.06"];
    let (system, forces) = system_with_points(&c, &points);
    let modes = rotating_modes(&system).unwrap();
    let spindle = system.structure.spindle_loads(&system.prestate, None);
    let outputs = vec![
        (
            Observation::combination("radial@0deg", forces[0].1.clone()),
            ResponseKind::Receptance,
        ),
        (spindle[3].clone(), ResponseKind::Receptance),
    ];
    let df = 0.02;
    let freqs: Vec<f64> = (0..12500).map(|k| 30.0 + df * k as f64).collect();
    let h = fixed_frame_frf(&system, &forces, &outputs, &freqs).unwrap();
    let radial = &h.values[0][0];
    let mut worst = 0.0f64;
    for n in 2..=5 {
        for d in [Direction::Forward, Direction::Backward] {
            let m = wave(&modes, n, 0, Some(ModeFamily::Radial), d);
            let predicted = m.frequency_fixed_hz;
            // the fixed-frame frequency is the rotating one moved by n Omega / 2 pi
            let shift = d.sign() * n as f64 * spin / std::f64::consts::TAU;
            assert!((predicted - m.frequency_rotating_hz - shift).abs() < 1e-9);
            let peak = nearest_peak(&freqs, radial, predicted, 1.0).unwrap_or_else(|| {
                panic!("({n},0) {d:?}: no peak within 1 Hz of {predicted:.3} Hz")
            });
            let e = (peak - predicted).abs() / predicted;
            eprintln!(
                "({n},0) {d:?}: rotating {:.3} Hz, fixed {predicted:.3} Hz, FRF peak {peak:.3} Hz ({e:.2e})",
                m.frequency_rotating_hz
            );
            worst = worst.max(e);
        }
    }
    // the spindle moment about x of an axial drive: the (1,1) rocking waves, n = 1
    let mx = &h.values[1][1];
    for d in [Direction::Forward, Direction::Backward] {
        let m = wave(&modes, 1, 1, None, d);
        let predicted = m.frequency_fixed_hz;
        let peak = nearest_peak(&freqs, mx, predicted, 1.0)
            .unwrap_or_else(|| panic!("(1,1) {d:?}: no spindle-mx peak near {predicted:.3} Hz"));
        let e = (peak - predicted).abs() / predicted;
        eprintln!(
            "spindle-mx (1,1) {d:?}: rotating {:.3} Hz, fixed {predicted:.3} Hz, FRF peak {peak:.3} Hz ({e:.2e})",
            m.frequency_rotating_hz
        );
        worst = worst.max(e);
        // no peak at the rotating-frame frequency, which lies 8-14 Hz away
        assert!(
            nearest_peak(&freqs, mx, m.frequency_rotating_hz, 1.0).is_none(),
            "spindle-mx has a peak at the rotating-frame (1,1) {d:?} frequency"
        );
    }
    eprintln!("worst relative peak offset {worst:.2e}");
    assert!(worst < 1e-3, "{worst:e}");
}

#[test]
fn fixed_frame_frf_is_reciprocal_with_the_spin_reversed() {
    let base = config(&[]);
    let unpressurized = |speed: f64| {
        let mut sets: Vec<String> = [
            "tyre.inflation_pressure=0",
            "prestress.axial_edge_tension=0",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        sets.push(spin_at(&base, speed));
        config(&sets)
    };
    let points = [
        "radial@0deg",
        "tangential@120deg,y=0.04",
        "axial@200deg,y=0.06",
    ];
    let freqs: Vec<f64> = (0..60).map(|k| 10.0 + 4.5 * k as f64).collect();
    let frf = |c: &Config| {
        let (system, forces) = system_with_points(c, &points);
        let outputs: Vec<(Observation, ResponseKind)> = forces
            .iter()
            .map(|(n, f)| {
                (
                    Observation::combination(n.clone(), f.clone()),
                    ResponseKind::Receptance,
                )
            })
            .collect();
        fixed_frame_frf(&system, &forces, &outputs, &freqs).unwrap()
    };
    let ahead = frf(&unpressurized(100.0));
    let behind = frf(&unpressurized(-100.0));
    let (mut reciprocal, mut plain) = (0.0f64, 0.0f64);
    for i in 0..points.len() {
        for j in 0..points.len() {
            if i == j {
                continue;
            }
            let hij = &ahead.values[i][j];
            let scale = max_abs(hij);
            let d: Vec<c64> = hij
                .iter()
                .zip(&behind.values[j][i])
                .map(|(a, b)| a - b)
                .collect();
            reciprocal = reciprocal.max(max_abs(&d) / scale);
            let d: Vec<c64> = hij
                .iter()
                .zip(&ahead.values[j][i])
                .map(|(a, b)| a - b)
                .collect();
            plain = plain.max(max_abs(&d) / scale);
        }
    }
    eprintln!(
        "H_ij(Omega) vs H_ji(-Omega): {reciprocal:.2e}; H_ij(Omega) vs H_ji(Omega): {plain:.2e}"
    );
    assert!(reciprocal < 2e-9, "{reciprocal:e}");
    // the spin makes the FRFs non-reciprocal at the same Omega: the check can tell
    assert!(plain > 1e-2, "{plain:e}");
}

/// The largest `|Re lambda| / |lambda|` of the gyroscopic roots in the band of the reported
/// waves (up to 5 % above the highest), and the number of roots.
fn off_axis_in_band(system: &TyreSystem) -> (f64, usize, f64) {
    let roots = gyroscopic_roots(system).unwrap();
    let modes = rotating_modes(system).unwrap();
    let top = modes.last().map_or(0.0, |m| m.frequency_rotating_hz);
    let worst = roots
        .iter()
        .filter(|(_, l)| {
            let f = l.norm() / std::f64::consts::TAU;
            f > 1.0 && f <= 1.05 * top
        })
        .map(|(_, l)| l.re.abs() / l.norm())
        .fold(0.0, f64::max);
    (worst, roots.len(), top)
}

#[test]
fn undamped_gyroscopic_modes_stay_real_below_the_critical_speed() {
    let base = config(&[]);
    // (variant, acoustic basis: cutoff (Hz) and static corrections, limit)
    let cases = [
        (Variant::RingOnly, 1500.0, true, 3e-9),
        (Variant::Full, 1500.0, true, 6e-4),
        (Variant::Full, 600.0, false, 1e-6),
    ];
    let mut failures = Vec::new();
    for (variant, cutoff, corrections, limit) in cases {
        for speed in [0.0, 100.0, 200.0] {
            let mut sets: Vec<String> = FULL_MESH.iter().map(|s| s.to_string()).collect();
            sets.push(spin_at(&base, speed));
            let c = config(&sets);
            let system = TyreSystem::build(
                &c,
                variant,
                &SystemOptions {
                    structural_modes: 40,
                    acoustic_cutoff_hz: cutoff,
                    acoustic_static_correction: corrections,
                    ..Default::default()
                },
            )
            .unwrap();
            // the stationary undamped modes of the same system (G left out): no flutter pair
            system.undamped_modes().expect("no flutter");
            let (worst, roots, top) = off_axis_in_band(&system);
            assert_eq!(roots == 0, speed == 0.0);
            eprintln!(
                "{} (acoustic cutoff {cutoff} Hz, static corrections {corrections}) at {speed} km/h: {roots} roots, worst |Re lambda| / |lambda| below {top:.1} Hz: {worst:.2e}",
                variant.name()
            );
            if worst >= limit {
                failures.push(format!("{} at {speed} km/h: {worst:e}", variant.name()));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

#[test]
fn cli_frf_at_a_road_speed_is_the_fixed_frames() {
    let dir = tmpdir("frf-speed");
    let mesh: Vec<String> = MESH
        .iter()
        .flat_map(|s| ["--set".to_string(), s.to_string()])
        .collect();
    let run = |extra: &[&str], json: &std::path::Path| {
        let out = tyrering()
            .args(["frf", "--variant", "ring-only", "--drive", "radial@0deg"])
            .args(["--response", "radial@0deg", "--response", "spindle-fx"])
            .args([
                "--fmin",
                "50",
                "--fmax",
                "150",
                "--df",
                "5",
                "--speed-kmh",
                "100",
            ])
            .args(&mesh)
            .args(extra)
            .arg("--json")
            .arg(json)
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stdout).to_string(),
            String::from_utf8_lossy(&out.stderr).to_string(),
        )
    };
    let fixed = dir.join("fixed.json");
    let (code, stdout, stderr) = run(&[], &fixed);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stdout.contains("fixed frame: drives and responses fixed in space"),
        "{stdout}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&fixed).unwrap()).unwrap();
    assert_eq!(v["frame"], "fixed");
    assert!(v["rotation_speed_rad_s"].as_f64().unwrap() > 80.0);
    let rotating = dir.join("rotating.json");
    let (code, _, stderr) = run(&["--frame", "rotating"], &rotating);
    assert_eq!(code, Some(0), "{stderr}");
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&rotating).unwrap()).unwrap();
    assert_eq!(r["frame"], "rotating");
    let mag = |v: &serde_json::Value| -> Vec<f64> {
        v["variants"][0]["pairs"][0]["magnitude"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (a, b) = (mag(&v), mag(&r));
    let differ = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs() / x.abs().max(y.abs()))
        .fold(0.0, f64::max);
    assert!(differ > 0.05, "the two frames agree ({differ:e})");
    // the direct solve (each harmonic block's sparse LU at w +- n Omega) and the 3-D path (the
    // drive split into harmonics by the 3-D mesh's sector map) give the fixed frame too: the
    // magnitudes agree with the cyclic subspace FRF to the reduced model's error
    // (tests/rotation_frf_paths.rs compares the complex values of every path and method)
    // the largest difference relative to the largest magnitude; measured 1.4e-4 (direct, the
    // subspace's error) and 6.3e-4 (3-D: the 3-D basis's error besides)
    for (extra, name, tolerance) in [
        (&["--method", "direct"][..], "direct.json", 1e-3),
        (&["--solver", "3d"][..], "three_d.json", 3e-3),
    ] {
        let path = dir.join(name);
        let (code, stdout, stderr) = run(extra, &path);
        assert_eq!(code, Some(0), "{extra:?}: {stderr}");
        assert!(stdout.contains("fixed frame"), "{extra:?}: {stdout}");
        let w: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(w["frame"], "fixed");
        let c = mag(&w);
        let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let worst = a
            .iter()
            .zip(&c)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
            / scale;
        eprintln!("{extra:?}: magnitude vs the cyclic subspace {worst:e}");
        assert!(worst < tolerance, "{extra:?}: {worst:e}");
    }
}

#[test]
fn the_cavity_peak_reaches_the_spindle_split_by_the_spin() {
    // the full variant (coarse, 48 sectors), light tread damping: the vertical spindle force
    // of a radial force at the contact point shows the cavity mode (n = 1) at the fixed-frame
    // frequencies of its forward and backward waves (Thompson 1995; Feng & Gu 2011)
    let base = config(&[]);
    let mut sets: Vec<String> = FULL_MESH.iter().map(|s| s.to_string()).collect();
    sets.push("treadband.loss_factor=0.01".into());
    sets.push(spin_at(&base, 100.0));
    let c = config(&sets);
    let (system, forces) = system_of(&c, Variant::Full, &["radial@90deg"]);
    let modes = rotating_modes(&system).unwrap();
    let spindle = system
        .structure
        .spindle_loads(&system.prestate, system.cavity.as_ref());
    let outputs = vec![(spindle[2].clone(), ResponseKind::Receptance)];
    let df = 0.01;
    let freqs: Vec<f64> = (0..10000).map(|k| 180.0 + df * k as f64).collect();
    let h = fixed_frame_frf(&system, &forces, &outputs, &freqs).unwrap();
    let fz = &h.values[0][0];
    let mut worst = 0.0f64;
    for d in [Direction::Forward, Direction::Backward] {
        let m = modes
            .iter()
            .find(|m| m.id.family == ModeFamily::Acoustic && m.n == 1 && m.direction == d)
            .unwrap_or_else(|| panic!("no acoustic 1 {d:?} wave"));
        let predicted = m.frequency_fixed_hz;
        let peak = nearest_peak(&freqs, fz, predicted, 2.0).unwrap_or_else(|| {
            panic!("acoustic 1 {d:?}: no spindle-fz peak near {predicted:.3} Hz")
        });
        let e = (peak - predicted).abs() / predicted;
        eprintln!(
            "spindle-fz, acoustic 1 {d:?}: rotating {:.3} Hz, fixed {predicted:.3} Hz, FRF peak {peak:.3} Hz ({e:.2e})",
            m.frequency_rotating_hz
        );
        worst = worst.max(e);
    }
    assert!(worst < 1e-3, "{worst:e}");
}
