//! Damped modes of the spinning tyre (`modes --speed-kmh V --damped`,
//! `tyrering::analysis::rotation_damped`):
//!
//! - against the analytical rotating ring on a foundation with dashpots that turn with it
//!   (`analytical::rotating_ring::rotating_shear_deformable_order_damped`: Huang & Soedel's
//!   ring, the paper's Eqs. 1-2 plus shear, with the Table 5 style dashpots c_3, c_theta in
//!   the co-rotating frame): the FE ring-only model with the analytical ring's assumptions,
//!   no tread hysteresis, in-plane (n,0) forward and backward waves, n = 2..6, 50-200 km/h:
//!   damped frequency and damping ratio;
//! - the light-damping limit: with all damping 1e-3 of the default, the damped waves are the
//!   undamped gyroscopic waves (`rotation::rotating_modes`), same labels and directions;
//! - the command: JSON rows in both frames carrying their damping ratio, the decay rate
//!   common to both frames, `--calibrated` (calibrated at rest, then spun) and the refusal of
//!   mode-shape outputs.

mod common_cli;
mod common_ring;

use common_cli::{tmpdir, tyrering};
use common_ring::{config, rel, ANALYTICAL_RING};
use tyrering::analysis::rotation::{rotating_modes, Direction};
use tyrering::analysis::rotation_damped::{damped_rotating_modes, DampedRotatingMode};
use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::analytical::report::ring_model;
use tyrering::analytical::ring::PretensionModel;
use tyrering::analytical::rotating_ring::rotating_shear_deformable_order_damped;
use tyrering::config::{Config, SolverChoice};
use tyrering::model::rotation::spin_of_speed;
use tyrering::model::Variant;
use tyrering::post::identify::ModeFamily;

const HZ: f64 = 1.0 / std::f64::consts::TAU;

fn system(c: &Config, count: usize) -> TyreSystem {
    TyreSystem::build(
        c,
        Variant::RingOnly,
        &SystemOptions {
            structural_modes: count,
            solver: Some(SolverChoice::Cyclic),
            ..Default::default()
        },
    )
    .expect("system builds")
}

fn radial_wave(modes: &[DampedRotatingMode], n: usize, d: Direction) -> &DampedRotatingMode {
    modes
        .iter()
        .find(|m| {
            m.wave.n == n
                && m.wave.a == 0
                && m.wave.direction == d
                && m.wave.id.family == ModeFamily::Radial
        })
        .unwrap_or_else(|| panic!("no ({n},0) {d:?} wave"))
}

#[test]
fn damped_waves_match_the_analytical_rotating_ring_with_dashpots() {
    let mut worst_f: f64 = 0.0;
    let mut worst_z: f64 = 0.0;
    eprintln!(
        "{:>5} {:>2} {:>4} {:>9} {:>9} {:>8} {:>8}",
        "km/h", "n", "dir", "FE Hz", "ring Hz", "FE zeta", "ring z"
    );
    for speed in [50.0, 100.0, 200.0] {
        let base = config(&ANALYTICAL_RING);
        let spin = spin_of_speed(speed, base.tyre.outer_radius);
        let mut o: Vec<String> = ANALYTICAL_RING.iter().map(|s| s.to_string()).collect();
        o.push("prestress.pressure_surface=mid".into());
        o.push("treadband.loss_factor=0".into());
        o.push(format!("tyre.rotation_speed={spin}"));
        let refs: Vec<&str> = o.iter().map(|s| s.as_str()).collect();
        let c = config(&refs);
        let modes = damped_rotating_modes(&system(&c, 60)).expect("damped waves");
        let ring = ring_model(&c, PretensionModel::Equilibrium).unwrap();
        let g = ring.youngs_modulus / (2.0 * (1.0 + c.treadband.poisson_ratio));
        let sp = c.sidewall_parameters().unwrap();
        for n in 2..=6u32 {
            let waves = rotating_shear_deformable_order_damped(
                &ring,
                n,
                g,
                5.0 / 6.0,
                spin,
                sp.radial_damping,
                sp.tangential_damping,
            );
            for (d, analytical) in [
                (Direction::Forward, waves.forward[0]),
                (Direction::Backward, waves.backward[0]),
            ] {
                let fe = radial_wave(&modes, n as usize, d);
                let (f_fe, f_an) = (
                    fe.wave.frequency_rotating_hz,
                    analytical.frequency_rad_s * HZ,
                );
                let (z_fe, z_an) = (fe.damping_ratio_rotating, analytical.damping_ratio());
                eprintln!(
                    "{speed:>5.0} {n:>2} {:>4} {f_fe:>9.3} {f_an:>9.3} {z_fe:>8.5} {z_an:>8.5}",
                    if d == Direction::Forward {
                        "fwd"
                    } else {
                        "bwd"
                    }
                );
                worst_f = worst_f.max(rel(f_fe, f_an).abs());
                worst_z = worst_z.max(rel(z_fe, z_an).abs());
            }
        }
    }
    eprintln!(
        "worst: frequency {:.3} %, damping ratio {:.3} %",
        100.0 * worst_f,
        100.0 * worst_z
    );
    // measured 0.196 % (frequency: the shell against the ring, as for the undamped waves of
    // `rotation_ring_huang_soedel`) and 0.160 % (damping ratio)
    assert!(worst_f < 0.006, "frequency {worst_f}");
    assert!(worst_z < 0.005, "damping ratio {worst_z}");
}

#[test]
fn with_light_damping_the_damped_waves_are_the_gyroscopic_waves() {
    let spin = spin_of_speed(150.0, 0.316);
    let sp = config(&[]).sidewall_parameters().unwrap();
    let c = config(&[
        &format!("tyre.rotation_speed={spin}"),
        "treadband.loss_factor=1.5e-4",
        &format!("sidewall.radial_damping={}", 1e-3 * sp.radial_damping),
        &format!(
            "sidewall.tangential_damping={}",
            1e-3 * sp.tangential_damping
        ),
        &format!("sidewall.axial_damping={}", 1e-3 * sp.axial_damping),
    ]);
    let s = system(&c, 40);
    let undamped = rotating_modes(&s).expect("waves");
    let damped = damped_rotating_modes(&s).expect("damped waves");
    let mut worst: f64 = 0.0;
    for u in undamped.iter().take(30) {
        let d = damped
            .iter()
            .min_by(|a, b| {
                let da = (a.wave.frequency_rotating_hz - u.frequency_rotating_hz).abs();
                let db = (b.wave.frequency_rotating_hz - u.frequency_rotating_hz).abs();
                da.total_cmp(&db)
            })
            .unwrap();
        assert_eq!(d.wave.label, u.label, "{} Hz", u.frequency_rotating_hz);
        assert_eq!(d.wave.direction, u.direction, "{}", u.label);
        worst = worst.max(rel(d.wave.frequency_rotating_hz, u.frequency_rotating_hz).abs());
        assert!(
            d.damping_ratio_rotating < 1e-4,
            "{}: {}",
            u.label,
            d.damping_ratio_rotating
        );
    }
    eprintln!("worst frequency difference {worst:.2e}");
    // measured 1.8e-9: the zeta^2 shift of damped frequencies, zeta ~ 3e-5
    assert!(worst < 1e-8, "{worst}");
}

#[test]
fn the_command_reports_both_frames_with_their_damping_and_calibrates_at_rest() {
    let d = tmpdir("damped-spin");
    let json = d.join("m.json");
    let out = tyrering()
        .args([
            "modes",
            "--variant",
            "ring-only",
            "--count",
            "12",
            "--speed-kmh",
            "120",
            "--damped",
            "--json",
        ])
        .arg(&json)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let modes = v["modes"].as_array().unwrap();
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(modes.len(), 12);
    assert_eq!(rows.len(), 24);
    let spin = v["rotation_speed_rad_s"].as_f64().unwrap();
    for (m, pair) in modes.iter().zip(rows.chunks(2)) {
        let (rot, fix) = (&pair[0], &pair[1]);
        assert_eq!(rot["frame"], "rotating");
        assert_eq!(fix["frame"], "fixed");
        for key in ["label", "n", "a", "speed_kmh", "direction", "frequency_hz"] {
            assert!(!fix[key].is_null(), "{key}");
        }
        // the decay rate is that of both frames: zeta |lambda| = sigma in each
        let sigma = m["decay_rate_per_s"].as_f64().unwrap();
        for r in pair {
            let w = std::f64::consts::TAU * r["frequency_hz"].as_f64().unwrap();
            let z = r["damping_ratio"].as_f64().unwrap();
            let lambda = sigma.hypot(w);
            assert!((z * lambda / sigma - 1.0).abs() < 1e-9, "{}", m["label"]);
        }
        // f_fixed = f_rot + sign n Omega / 2 pi
        let n = m["n"].as_f64().unwrap();
        let sign = match m["direction"].as_str().unwrap() {
            "forward" => 1.0,
            "backward" => -1.0,
            _ => 0.0,
        };
        let shift = fix["frequency_hz"].as_f64().unwrap() - rot["frequency_hz"].as_f64().unwrap();
        assert!(
            (shift - sign * n * spin * HZ).abs() < 1e-9,
            "{}",
            m["label"]
        );
        // a backward wave looks more damped from the ground, a forward one less
        let (zr, zf) = (
            rot["damping_ratio"].as_f64().unwrap(),
            fix["damping_ratio"].as_f64().unwrap(),
        );
        if sign < 0.0 {
            assert!(zf > zr, "{}", m["label"]);
        } else if sign > 0.0 {
            assert!(zf < zr, "{}", m["label"]);
        }
    }
    // mode shapes of travelling waves are refused, naming the outputs, and nothing is written
    let vtu = d.join("m.vtu");
    let out = tyrering()
        .args([
            "modes",
            "--variant",
            "ring-only",
            "--speed-kmh",
            "120",
            "--vtu",
        ])
        .arg(&vtu)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--vtu"));
    assert!(!vtu.exists());
    // --calibrated: calibrated on the tyre at rest, then spun
    let out = tyrering()
        .args([
            "modes",
            "--variant",
            "ring-only",
            "--count",
            "6",
            "--speed-kmh",
            "120",
            "--calibrated",
            "--json",
            "-",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("calibrat"), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((v["speed_kmh"].as_f64().unwrap() - 120.0).abs() < 1e-9);
    let _ = std::fs::remove_dir_all(&d);
}
