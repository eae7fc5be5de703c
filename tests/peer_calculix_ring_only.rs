//! The ring-only tyre against an independent code: CalculiX 2.20 on the same physical model,
//! meshed with solid C3D8I bricks instead of tyrering's shells (the stored reference
//! `tests/fixtures/calculix_ring_only_c3d8i.txt`, written by `scripts/calculix_peer.py`;
//! issue 11's peer).
//!
//! The model both programs solve: the default treadband (R 0.30895 m, h 14.1 mm, b 185 mm,
//! E' 4.5e8 Pa, nu 0.45, rho 1452 kg/m3), uninflated, without sidewall mass, with consistent
//! mass, on the paper's edge springs (Section 3.3; `k A_ring / 2` per edge and direction, the
//! constants of Eqs. 19-28 for the default config).
//!
//! Tolerances, from the measured agreement (2026-12-17):
//! - the rigid-belt modes (axial, (1,1), torsion, (1,0)) are governed by the springs and the
//!   ring's mass, which both models share exactly: measured 0.004-0.05 %, asserted 0.15 %;
//! - every mode below 300 Hz: measured -0.06 % .. +1.41 % (the (8,0) mode), growing with the
//!   circumferential order n as the two discretizations' bending errors differ (shell MITC4
//!   against two layers of bricks with incompatible modes, both 90 elements around); asserted
//!   2.5 %;
//! - multiplicities: every CalculiX double mode (two equal values) is a double mode here.
//!
//! On a refined mesh (360 x 48 here, 360 x 48 x 2 bricks in
//! `calculix_ring_only_c3d8i_360x48.txt`) both discretizations have converged to within
//! about 0.4 % (CalculiX's (8,0) moves 279.4 -> 275.3 -> 274.3 Hz from 90 to 180 to 360
//! elements around; ours 283.3 -> 275.7 -> 273.8 Hz): the two models then agree to the
//! shell-against-solid modelling difference, measured -0.24 % .. +0.32 % below 300 Hz (the
//! breathing mode, where the solid's through-thickness strain at nu = 0.45 counts), asserted
//! 0.6 %; the rigid-belt modes 0.001-0.044 %, asserted 0.15 %.

use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::{Config, SolverChoice};
use tyrering::model::Variant;

fn calculix_reference(text: &str) -> Vec<f64> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .nth(1)
                .expect("two columns")
                .parse()
                .expect("a frequency")
        })
        .collect()
}

/// tyrering's lowest `count` modes of the same model on a mesh of `around x across` shells:
/// (frequency, label, multiplicity).
fn tyrering_modes(count: usize, around: usize, across: usize) -> Vec<(f64, String, usize)> {
    let overrides = vec![
        "prestress.enabled=false".to_string(),
        "sidewall.mass=0".to_string(),
        "mesh.mass_matrix=consistent".to_string(),
        format!("mesh.circumferential_elements={around}"),
        format!("mesh.axial_elements={across}"),
    ];
    let config = Config::load(None, &overrides).expect("valid overrides");
    let system = TyreSystem::build(
        &config,
        Variant::RingOnly,
        &SystemOptions {
            structural_modes: count,
            solver: Some(SolverChoice::Cyclic),
            ..Default::default()
        },
    )
    .expect("system builds");
    let mut modes = system.undamped_modes().expect("modes");
    modes.truncate(count);
    modes
        .iter()
        .map(|m| {
            let multiplicity = if m.pair.is_some() { 2 } else { 1 };
            (m.frequency_hz, m.id.label.clone(), multiplicity)
        })
        .collect()
}

/// Asserts every mode below 300 Hz against the reference: the rigid-belt modes within
/// `rigid_tolerance`, the others within `tolerance`, and the multiplicities; returns the
/// worst relative difference and its label.
fn compare(
    ours: &[(f64, String, usize)],
    reference: &[f64],
    rigid_tolerance: f64,
    tolerance: f64,
) -> (f64, String) {
    assert_eq!(reference.len(), 80);
    assert_eq!(ours.len(), 80);
    let mut worst = (0.0f64, String::new());
    for (i, ((f, label, multiplicity), f_ref)) in ours.iter().zip(reference).enumerate() {
        if *f_ref >= 300.0 {
            continue;
        }
        let e = f / f_ref - 1.0;
        let bound = match label.as_str() {
            "axial" | "(1,1)" | "torsion" | "(1,0)" if *f_ref < 100.0 => rigid_tolerance,
            _ => tolerance,
        };
        assert!(
            e.abs() < bound,
            "mode {} {label}: {f:.4} Hz vs CalculiX {f_ref:.4} Hz ({:+.3} %)",
            i + 1,
            100.0 * e
        );
        if e.abs() > worst.0.abs() {
            worst = (e, label.clone());
        }
        // a CalculiX double mode is one of ours, and a single one is single
        let calculix_double = reference
            .iter()
            .enumerate()
            .any(|(j, g)| j != i && (g / f_ref - 1.0).abs() < 1e-6);
        assert_eq!(
            *multiplicity == 2,
            calculix_double,
            "mode {} {label} at {f:.4} Hz: multiplicity {multiplicity}",
            i + 1
        );
    }
    eprintln!("worst below 300 Hz: {} {:+.3} %", worst.1, 100.0 * worst.0);
    worst
}

#[test]
fn ring_only_shell_model_matches_calculix_solid_bricks() {
    let reference = calculix_reference(include_str!("fixtures/calculix_ring_only_c3d8i.txt"));
    compare(&tyrering_modes(80, 90, 12), &reference, 1.5e-3, 2.5e-2);
}

#[test]
fn refined_ring_only_matches_refined_calculix_to_the_shell_solid_difference() {
    let reference =
        calculix_reference(include_str!("fixtures/calculix_ring_only_c3d8i_360x48.txt"));
    compare(&tyrering_modes(80, 360, 48), &reference, 1.5e-3, 6e-3);
}
