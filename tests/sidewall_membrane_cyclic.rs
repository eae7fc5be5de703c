//! The membrane sidewall (issue 12 item 3) on the cyclic-symmetry path against the 3-D path on
//! the same mesh (as `tests/cyclic_vs_3d.rs` for the springs): the walls share DOFs with the
//! ring edge and the rim's bead seats at coincident nodes, which the sector map must pair
//! correctly (`model::sector`), and the sector model keeps one sector of the wall elements.
//! Same discretization, so the same undamped modes to round-off (measured below; labels of
//! all 40 modes equal on both variants).

use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::{Config, SolverChoice};
use tyrering::model::Variant;

const COARSE: &[&str] = &[
    "sidewall.model=membrane",
    "mesh.circumferential_elements=36",
    "mesh.axial_elements=4",
    "mesh.sidewall_elements=4",
    "wheel.mesh.circumferential_elements=36",
];

fn frequencies(
    variant: Variant,
    solver: SolverChoice,
    count: usize,
) -> (Vec<(String, f64)>, String) {
    let o: Vec<String> = COARSE.iter().map(|s| s.to_string()).collect();
    let c = Config::load(None, &o).expect("valid overrides");
    let system = TyreSystem::build(
        &c,
        variant,
        &SystemOptions {
            structural_modes: count,
            solver: Some(solver),
            ..Default::default()
        },
    )
    .expect("system builds");
    let mut modes = system.undamped_modes().expect("modes");
    modes.truncate(count);
    (
        modes
            .iter()
            .map(|m| (m.id.label.clone(), m.frequency_hz))
            .collect(),
        system.path.name.to_string(),
    )
}

fn worst_difference(variant: Variant, count: usize) -> f64 {
    let (a, pa) = frequencies(variant, SolverChoice::ThreeD, count);
    let (b, pb) = frequencies(variant, SolverChoice::Cyclic, count);
    assert_eq!((pa.as_str(), pb.as_str()), ("3d", "cyclic"));
    assert_eq!(a.len(), b.len());
    let mut worst = 0.0f64;
    for (x, y) in a.iter().zip(&b) {
        worst = worst.max((y.1 / x.1 - 1.0).abs());
    }
    let same_labels = a.iter().zip(&b).filter(|(x, y)| x.0 == y.0).count();
    eprintln!(
        "{}: {} modes up to {:.1} Hz, worst frequency difference {worst:.2e}, {same_labels} equal labels",
        variant.name(),
        a.len(),
        a.last().map_or(0.0, |m| m.1)
    );
    // members of a double mode and near-coincident wall modes may swap labels; the labels
    // of the lowest ten (rigid-belt and low ring modes) must agree
    for (x, y) in a.iter().zip(&b).take(10) {
        assert_eq!(x.0, y.0, "{} Hz", x.1);
    }
    worst
}

#[test]
fn membrane_ring_only_cyclic_equals_3d() {
    // measured 4.2e-13 (40 modes up to 178 Hz)
    let w = worst_difference(Variant::RingOnly, 40);
    assert!(w < 1e-11, "{w:e}");
}

#[test]
fn membrane_no_cavity_cyclic_equals_3d() {
    // measured 2.4e-9 (40 modes up to 184 Hz): the Lanczos convergence of the larger
    // wheel-coupled problem, as the springs' 2e-10 of `tests/cyclic_vs_3d.rs`
    let w = worst_difference(Variant::NoCavity, 40);
    assert!(w < 1e-8, "{w:e}");
}
