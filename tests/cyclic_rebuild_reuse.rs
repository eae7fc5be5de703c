//! `TyreSystem::build_reusing` (issues 11 and 13): a system built from the previous
//! calibration iterate's or Campbell speed's parts (cavity model, cyclic symmetry, the cavity's
//! circulant blocks, rim stations) against the same system built afresh, the second path
//! being the reference.
//!
//! The reused parts are the values a fresh build makes, so the frequencies must agree bit for
//! bit (asserted: equal). The stiffer springs and the spin must still act (the reuse keeps
//! nothing they move): checked by the modes moving by more than 1 %. A previous system whose
//! config differs in anything else (the cavity's bulk modulus here, which moves the acoustic
//! modes by some 4 %) must not be taken over: its result equals the fresh build's.

use tyrering::analysis::rotation::rotating_modes;
use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::Config;
use tyrering::model::Variant;

const COARSE: &[&str] = &[
    "mesh.circumferential_elements=36",
    "mesh.axial_elements=4",
    "cavity.circumferential_elements=36",
    "cavity.axial_elements=6",
    "cavity.radial_elements=2",
    "wheel.mesh.circumferential_elements=36",
];

fn config(extra: &[&str]) -> Config {
    let o: Vec<String> = COARSE.iter().chain(extra).map(|s| s.to_string()).collect();
    Config::load(None, &o).expect("valid overrides")
}

fn options() -> SystemOptions {
    SystemOptions {
        structural_modes: 30,
        ..Default::default()
    }
}

/// Undamped and damped frequencies (Hz) of a system, ascending.
fn frequencies(system: &TyreSystem) -> (Vec<f64>, Vec<f64>) {
    let undamped: Vec<f64> = system
        .undamped_modes()
        .expect("modes")
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    let mut damped: Vec<f64> = system
        .complex_modes()
        .expect("complex modes")
        .iter()
        .map(|m| m.damped_frequency_hz)
        .collect();
    damped.sort_by(|a, b| a.total_cmp(b));
    (undamped, damped)
}

/// The largest relative difference over the modes both lists hold.
fn worst(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max)
}

fn build(c: &Config, previous: Option<TyreSystem>) -> TyreSystem {
    TyreSystem::build_reusing(c, Variant::Full, &options(), previous).expect("system builds")
}

#[test]
fn a_calibration_iterate_built_from_the_previous_equals_a_fresh_build() {
    let first = config(&[]);
    let sp = first.sidewall_parameters().expect("parameters");
    let mut next = first.clone();
    next.sidewall.axial_stiffness = Some(1.1 * sp.axial_stiffness);
    next.sidewall.tangential_stiffness = Some(1.2 * sp.tangential_stiffness);
    next.sidewall.radial_stiffness = Some(1.8 * sp.radial_stiffness);
    let previous = build(&first, None);
    let reused = build(&next, Some(previous));
    let fresh = build(&next, None);
    assert_eq!(reused.path.name, "cyclic");
    let (ru, rd) = frequencies(&reused);
    let (fu, fd) = frequencies(&fresh);
    assert_eq!(ru, fu);
    assert_eq!(rd, fd);
    // and the stiffer springs did change the modes (the reuse kept nothing they move)
    let (pu, _) = frequencies(&build(&first, None));
    assert!(worst(&pu, &fu) > 1e-2);
}

#[test]
fn a_campbell_speed_built_from_the_previous_equals_a_fresh_build() {
    let at = |omega: f64| {
        let mut c = config(&[]);
        c.tyre.rotation_speed = omega;
        c
    };
    let previous = build(&at(0.0), None);
    let reused = build(&at(80.0), Some(previous));
    let fresh = build(&at(80.0), None);
    let waves = |s: &TyreSystem| -> Vec<f64> {
        let mut f: Vec<f64> = rotating_modes(s)
            .expect("waves")
            .iter()
            .map(|m| m.frequency_rotating_hz)
            .collect();
        f.sort_by(|a, b| a.total_cmp(b));
        f
    };
    let (rw, fw) = (waves(&reused), waves(&fresh));
    assert_eq!(rw, fw);
    // the spin did split the double modes (nothing it changes was kept from rest)
    let rest = waves(&build(&at(0.0), None));
    assert!(worst(&rest, &fw) > 1e-2);
}

#[test]
fn a_previous_system_of_another_cavity_is_not_taken_over() {
    let previous = build(&config(&[]), None);
    let softer = config(&["cavity.bulk_modulus=1.3e5"]);
    let reused = build(&softer, Some(previous));
    let fresh = build(&softer, None);
    let (ru, rd) = frequencies(&reused);
    let (fu, fd) = frequencies(&fresh);
    assert_eq!(ru, fu);
    assert_eq!(rd, fd);
}
