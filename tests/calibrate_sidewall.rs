//! FE-based sidewall calibration (Section 4.1 of the paper; `tyrering calibrate`).
//!
//! 1. On the model the analytical parameterization describes (Section 2: springs distributed
//!    over the ring, no sidewall mass, uninflated, no tread damping, so Eqs. 19, 20 and 22 are
//!    its exact rigid and n = 1 modes), the calibration must be the identity: the FE model
//!    already has the measured frequencies at the analytical stiffness (measured errors
//!    1e-11, 8.6e-5, 1.3e-5; tolerance 5e-4, so the first analysis is within the calibration
//!    tolerance 2e-4 and nothing changes), and its complex modes give back the measured damping
//!    ratios (axial and torsion to 3e-10 and 8.6e-5, tolerance 5e-4; the translation
//!    0.55 % high, tolerance 2 %: open, the FE (1,0) mode is not exactly Eq. 25's rigid
//!    translation; with the default tread loss factor 0.15 it is 1.5 % high).
//! 2. On a coarse full model (flexible wheel, cavity) it must converge to the measured damped
//!    frequencies within 0.1 %, and the config it writes must reproduce them when read back.

use tyrering::analysis::calibrate::{calibrate, calibration_modes, CalibrationParams};
use tyrering::config::Config;
use tyrering::model::Variant;

fn config(overrides: &[&str]) -> Config {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Config::load(None, &o).expect("valid overrides")
}

#[test]
fn calibration_is_the_identity_on_the_analytical_ring() {
    let c = config(&[
        "sidewall.placement=distributed",
        "sidewall.mass=0",
        "sidewall.exact_translation_equation=true",
        "prestress.enabled=false",
        "treadband.poisson_ratio=0",
        "treadband.loss_factor=0",
    ]);
    let r = calibrate(
        &c,
        &CalibrationParams {
            variant: Variant::RingOnly,
            ..Default::default()
        },
    )
    .expect("calibration runs");
    eprintln!("{}", r.to_text());
    assert!(r.converged);
    let first = &r.steps[0];
    eprintln!(
        "first errors {:?}, changes {:?} %, damping {:?}",
        first.errors, r.change_percent, first.modes.damping_ratios
    );
    for (i, e) in first.errors.iter().enumerate() {
        assert!(e.abs() < 5e-4, "mode {i}: analytical stiffness off by {e}");
    }
    assert_eq!(
        r.steps.len(),
        1,
        "the analytical stiffness is already calibrated"
    );
    for (i, ch) in r.change_percent.iter().enumerate() {
        assert!(*ch == 0.0, "stiffness {i} changed by {ch} %");
    }
    // the complex modes of the reduced damped model give back the measured damping ratios
    // the dashpots were derived from (Eq. 25, rigid-ring modes; the tread's hysteretic
    // damping is switched off, the analytical model has none)
    let mm = &c.measured_modes;
    let measured = [
        mm.axial_damping_ratio,
        mm.torsion_damping_ratio,
        mm.translation_damping_ratio,
    ];
    eprintln!("measured damping {measured:?}");
    for (k, (z, zm)) in first.modes.damping_ratios.iter().zip(measured).enumerate() {
        let tol = if k < 2 { 5e-4 } else { 0.02 };
        assert!(
            (z / zm - 1.0).abs() < tol,
            "damping ratio {z} vs measured {zm}"
        );
    }
}

#[test]
fn calibration_of_a_coarse_full_model_converges_and_round_trips() {
    let c = config(&[
        "mesh.circumferential_elements=48",
        "mesh.axial_elements=6",
        "wheel.mesh.circumferential_elements=48",
        "wheel.mesh.meridional_element_size=0.012",
        "cavity.circumferential_elements=48",
    ]);
    let params = CalibrationParams::default();
    let r = calibrate(&c, &params).expect("calibration runs");
    eprintln!("{}", r.to_text());
    assert!(r.converged, "{:?}", r.steps.last().map(|s| s.errors));
    assert!(r.steps.len() <= 8, "{} analyses", r.steps.len());
    let last = r.last();
    for e in last.errors {
        assert!(e.abs() <= 1e-3, "{e}");
    }
    // the frequencies start too low (wheel flexibility, cavity, sidewall mass): every
    // stiffness goes up, as in the paper
    assert!(
        r.change_percent.iter().all(|&p| p > 0.0),
        "{:?}",
        r.change_percent
    );
    // the written config is a valid config that gives the calibrated frequencies
    let text = r.apply_to(&c).expect("applies").to_toml_string();
    let back =
        Config::from_toml_str(&text, "calibrated.toml", &[]).expect("the written config loads");
    assert_eq!(back.sidewall.radial_stiffness, Some(r.calibrated.radial));
    let m = calibration_modes(&back, Variant::Full, params.structural_modes).expect("modes");
    let measured = r.measured_hz;
    for (f, t) in [m.axial_hz, m.torsion_hz, m.translation_hz]
        .iter()
        .zip(measured)
    {
        assert!((f / t - 1.0).abs() <= 1e-3, "{f} vs {t}");
    }
}

/// From perturbed starts (each stiffness 30-40 % off, given explicitly in `[sidewall]`) the
/// calibration reaches the same stiffness as from the analytical parameterization (the
/// ring-only model with the paper's edge springs and the sidewall mass, where the analytical
/// values are some percent off).
#[test]
fn calibration_converges_from_perturbed_starts() {
    let params = CalibrationParams {
        variant: Variant::RingOnly,
        tolerance: 1e-5,
        ..Default::default()
    };
    let base = config(&[]);
    let from_analytical = calibrate(&base, &params).expect("calibration runs");
    assert!(from_analytical.converged);
    let sp = base.sidewall_parameters().expect("parameters");
    for (fa, ft, fr) in [(0.7, 1.3, 0.6), (1.4, 0.65, 1.35)] {
        let o = [
            format!("sidewall.axial_stiffness={}", fa * sp.axial_stiffness),
            format!(
                "sidewall.tangential_stiffness={}",
                ft * sp.tangential_stiffness
            ),
            format!("sidewall.radial_stiffness={}", fr * sp.radial_stiffness),
        ];
        let c = Config::load(None, &o).expect("valid overrides");
        let r = calibrate(&c, &params).expect("calibration runs");
        eprintln!("{}", r.to_text());
        assert!(
            r.converged,
            "from ({fa}, {ft}, {fr}): {:?}",
            r.last().errors
        );
        assert!(r.steps.len() <= 10, "{} analyses", r.steps.len());
        let (a, b) = (r.calibrated, from_analytical.calibrated);
        for (x, y) in [
            (a.axial, b.axial),
            (a.tangential, b.tangential),
            (a.radial, b.radial),
        ] {
            assert!((x / y - 1.0).abs() < 1e-3, "{x} vs {y}");
        }
    }
}
