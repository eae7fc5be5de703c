//! Calibration of the membrane sidewall (`sidewall.model = "membrane"`, issue 12 item 3;
//! `analysis::calibrate_membrane`): the wall's membrane stiffness (E_m with E_theta), shear
//! modulus G and bending modulus E_b against the undamped axial, torsion and (1,0)
//! frequencies that the measured damped ones give by Eq. 25.
//!
//! 1. From a start 25-40 % off the calibrated moduli (the full model, cyclic path) the Newton
//!    iteration converges within a bounded number of iterations; the written config, read
//!    back and analysed afresh, reproduces the targets, computed here from Table 4 by Eq. 25,
//!    to the calibration tolerance.
//! 2. A target no wall can reach (an axial mode at 150 Hz, above the torsion and the (1,0)
//!    modes) is refused as bad input naming the measured mode, not iterated without end.

use tyrering::analysis::calibrate::CalibrationParams;
use tyrering::analysis::calibrate_membrane::{
    calibrate_membrane, calibrate_sidewall, undamped_calibration_frequencies, SidewallCalibration,
};
use tyrering::config::Config;
use tyrering::model::Variant;

fn config(overrides: &[String]) -> Config {
    Config::load(None, overrides).expect("valid overrides")
}

/// The moduli `tyrering calibrate --set sidewall.model=membrane` reached from the defaults
/// (docs/sidewall.md), perturbed.
fn perturbed_start() -> Vec<String> {
    vec![
        "sidewall.model=membrane".into(),
        format!("sidewall.membrane.meridional_modulus={}", 0.75 * 3.6667e10),
        format!(
            "sidewall.membrane.circumferential_modulus={}",
            0.75 * 8.4616e8
        ),
        format!("sidewall.membrane.shear_modulus={}", 1.3 * 6.8287e6),
        format!("sidewall.membrane.bending_modulus={}", 0.6 * 6.7601e7),
    ]
}

#[test]
fn membrane_calibration_converges_and_reproduces_the_measured_modes() {
    let c = config(&perturbed_start());
    let params = CalibrationParams::default();
    let r = match calibrate_sidewall(&c, &params).expect("calibration runs") {
        SidewallCalibration::Membrane(r) => r,
        SidewallCalibration::Springs(_) => panic!("the membrane model calibrates its wall"),
    };
    eprintln!("{}", r.to_text());
    assert!(r.converged, "{:?}", r.last().errors);
    assert!(r.iterations <= 8, "{} Newton iterations", r.iterations);
    // the targets from Table 4 by Eq. 25, independently of the code's own
    let mm = &c.measured_modes;
    let targets = [
        (mm.axial_frequency, mm.axial_damping_ratio),
        (mm.torsion_frequency, mm.torsion_damping_ratio),
        (mm.translation_frequency, mm.translation_damping_ratio),
    ]
    .map(|(f, z)| f / (1.0 - z * z).sqrt());
    // the written config, read back and analysed afresh
    let text = r.apply_to(&c).expect("applies").to_toml_string();
    let back =
        Config::from_toml_str(&text, "calibrated.toml", &[]).expect("the written config loads");
    assert_eq!(
        back.sidewall.membrane.shear_modulus,
        r.calibrated.shear_modulus
    );
    let f = undamped_calibration_frequencies(&back, Variant::Full, params.structural_modes)
        .expect("modes");
    eprintln!("read back: {f:?} Hz, targets {targets:?} Hz");
    for (fi, ti) in f.iter().zip(targets) {
        assert!(
            (fi / ti - 1.0).abs() <= params.tolerance,
            "{fi} Hz vs the target {ti} Hz"
        );
    }
    // the hoop modulus keeps its ratio to the meridional one (the lamina's orthotropy)
    let ratio = r.calibrated.circumferential_modulus / r.calibrated.meridional_modulus;
    let ratio0 = r.initial.circumferential_modulus / r.initial.meridional_modulus;
    assert!((ratio / ratio0 - 1.0).abs() < 1e-12);
}

#[test]
fn an_unreachable_target_is_bad_input() {
    let mut o = vec!["sidewall.model=membrane".to_string()];
    o.push("measured_modes.axial_frequency=150".into());
    let c = config(&o);
    let err = calibrate_membrane(
        &c,
        &CalibrationParams {
            variant: Variant::RingOnly,
            ..Default::default()
        },
    )
    .expect_err("no wall has an axial mode above its torsion and (1,0) modes");
    let msg = err.to_string();
    eprintln!("{msg}");
    assert!(err.is_bad_input(), "{msg}");
    assert!(msg.contains("measured_modes"), "{msg}");
}
