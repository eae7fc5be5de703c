//! The membrane sidewall's hysteretic damping (issue 12): the loss matrix is each part's loss
//! factor times its *material* (elastic) tangent at the inflated prestate
//! (`StructuralModel::hysteretic_stiffness`), with no loss on the geometric (prestress)
//! stiffness nor on the follower-pressure load stiffness.
//!
//! Independent check: the modal strain energy method (Ungar & Kerwin, "Loss factors of
//! viscoelastic systems in terms of energy concepts", JASA 34, 1962; Johnson & Kienholz, AIAA
//! J. 20, 1982; Nashif, Jones & Henderson, *Vibration Damping*, 1985, Ch. 5): for a lightly
//! damped mode `phi` of the undamped problem, the loss factor is the energy-weighted sum of
//! the parts' loss factors,
//!
//! `eta_mode = sum_parts eta_p U_elastic,p / U_total`, `zeta = eta_mode / 2`,
//!
//! with `U_elastic,p = 1/2 phi^T K_material,p phi` the elastic strain energy of part `p` in the
//! mode and `U_total = 1/2 phi^T K_T phi` the mode's whole potential energy (material +
//! prestress + pressure load stiffness). It is computed here element by element from the
//! undamped 3-D mode shape and the elements' material tangent at the part states of the
//! prestate, not from the assembled loss matrix nor from the complex eigen solver; it holds to
//! first order in the loss (the coupling of the undamped modes by a non-proportional `H` is
//! second order) and for a symmetric tangent (with the open pressure surface its left and
//! right eigenvectors differ: measured below).

use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::{Config, SolverChoice};
use tyrering::element::shell::ElementState;
use tyrering::element::Element;
use tyrering::model::Variant;

/// The walls of `docs/studies/membrane_calibrated.toml` (the calibrated full model), where the
/// reference-geometry loss matrix gave 15-27 % damping ratios.
const CALIBRATED_WALL: &[&str] = &[
    "sidewall.membrane.meridional_modulus=36652269024.05401",
    "sidewall.membrane.circumferential_modulus=845821592.8627849",
    "sidewall.membrane.shear_modulus=6833169.04269524",
    "sidewall.membrane.bending_modulus=67644455.0053785",
];

fn system(extra: &[&str], variant: Variant, solver: SolverChoice, count: usize) -> TyreSystem {
    system_refined(extra, variant, solver, count, None)
}

fn system_refined(
    extra: &[&str],
    variant: Variant,
    solver: SolverChoice,
    count: usize,
    refine: Option<bool>,
) -> TyreSystem {
    let mut o: Vec<String> = vec!["sidewall.model=membrane".into()];
    o.extend(extra.iter().map(|s| s.to_string()));
    let c = Config::load(None, &o).expect("valid overrides");
    TyreSystem::build(
        &c,
        variant,
        &SystemOptions {
            structural_modes: count,
            solver: Some(solver),
            refine,
            ..Default::default()
        },
    )
    .expect("system builds")
}

/// `x^T A x` of a sparse matrix.
fn quadratic_form(a: &faer::sparse::SparseColMat<usize, f64>, x: &[f64]) -> f64 {
    let a = a.as_ref();
    let mut s = 0.0;
    for (j, xj) in x.iter().enumerate() {
        for (&i, &v) in a.row_idx_of_col_raw(j).iter().zip(a.val_of_col(j)) {
            s += x[i] * v * xj;
        }
    }
    s
}

/// `sum_parts eta_p phi^T K_p phi` element by element, `K_p` the material tangent at the
/// prestate (`at_prestate`) or the linear stiffness on the reference geometry (the old loss
/// matrix).
fn loss_energy(system: &TyreSystem, phi: &[f64], at_prestate: bool) -> f64 {
    let mut s = 0.0;
    for (pi, part) in system.structure.parts.iter().enumerate() {
        for (e, el) in part.assembly.elements().iter().enumerate() {
            let q = part.assembly.gather(e, phi);
            let k = if at_prestate {
                let n = el.nodes();
                let st = system.prestate.states[pi].element_state(&[n[0], n[1], n[2], n[3]]);
                el.material_tangent(&st)
            } else {
                el.stiffness()
            };
            s += part.loss_factor * (q.transpose() * k * q)[(0, 0)];
        }
    }
    s
}

/// Per mode below `f_max`: (label, complex-mode damping ratio, modal strain energy estimate
/// at the prestate, the same with the reference-geometry stiffness).
fn compare(extra: &[&str], f_max: f64) -> Vec<(String, f64, f64, f64)> {
    let system = system(extra, Variant::RingOnly, SolverChoice::Cyclic, 24);
    let undamped = system.undamped_modes().expect("modes");
    let complex = system.matched_complex_modes(&undamped).expect("complex");
    let tangent = system.prestate.full_tangent(&system.structure);
    let mut out = Vec::new();
    for (m, c) in undamped.iter().zip(&complex) {
        if m.frequency_hz > f_max {
            break;
        }
        let c = c
            .as_ref()
            .expect("every mode below f_max pairs with a complex mode");
        let phi = system.structural_shape(m.block, &m.q);
        let total = quadratic_form(&tangent, &phi);
        let zeta_mse = 0.5 * loss_energy(&system, &phi, true) / total;
        let zeta_ref = 0.5 * loss_energy(&system, &phi, false) / total;
        eprintln!(
            "{:>14} {:8.3} Hz  zeta complex {:.5}  MSE {:.5} (rel {:+.2e})  reference-geometry {:.5}",
            m.id.label,
            m.frequency_hz,
            c.damping_ratio,
            zeta_mse,
            zeta_mse / c.damping_ratio - 1.0,
            zeta_ref
        );
        out.push((m.id.label.clone(), c.damping_ratio, zeta_mse, zeta_ref));
    }
    out
}

/// The worst relative difference of the modal strain energy estimate from the complex-mode
/// damping ratio.
fn worst_mse(rows: &[(String, f64, f64, f64)]) -> f64 {
    rows.iter()
        .map(|(_, z, m, _)| (m / z - 1.0).abs())
        .fold(0.0, f64::max)
}

fn check(extra: &[&str], f_max: f64, tolerance: f64, min_modes: usize) -> f64 {
    let rows = compare(extra, f_max);
    assert!(rows.len() >= min_modes, "{} modes", rows.len());
    for (label, zeta, mse, _) in &rows {
        assert!(
            (mse / zeta - 1.0).abs() < tolerance,
            "{label}: complex-mode zeta {zeta:.5} against the modal strain energy {mse:.5}"
        );
    }
    // the test can fail: the old loss matrix (reference geometry) is far from the reported
    // damping on the rigid-belt modes of the stiff calibrated wall
    let worst_ref = rows
        .iter()
        .map(|(_, z, _, r)| (r / z - 1.0).abs())
        .fold(0.0, f64::max);
    eprintln!("worst reference-geometry estimate off by {worst_ref:.2}");
    worst_mse(&rows)
}

#[test]
fn damping_ratios_equal_the_modal_strain_energy_of_the_material_tangent_default_wall() {
    // the default (soft) wall, below its band of wall modes at 150 Hz. Measured: within 4.8 %
    // (axial, (1,0), (2,0)); the reference-geometry matrix was off by 3-9x here. The
    // difference does not fall with the loss factors (3.9 % with a tenth of them): it is not
    // the loss coupling the modes but the unsymmetric tangent of the open pressure surface
    // (the ring loaded on its inner surface, the walls on their mid-surface), whose left
    // and right eigenvectors differ, so `phi^T H phi / phi^T K phi` with the right
    // eigenvector alone is not the first-order eigenvalue change
    let inner = check(&[], 150.0, 0.15, 10);
    // the closed vessel (ring and walls on their mid-surface, beads clamped): a symmetric
    // tangent (tests/sidewall_membrane_pressure.rs), the first-order formula exact
    // (measured 1.03e-2)
    let closed = check(&["prestress.pressure_surface=mid"], 150.0, 3e-2, 10);
    eprintln!("worst MSE difference: open surface {inner:.2e}, closed vessel {closed:.2e}");
}

#[test]
fn damping_ratios_equal_the_modal_strain_energy_of_the_material_tangent_calibrated_wall() {
    // measured: within 7.4e-3 below 300 Hz; the reference-geometry matrix off by up to 100x
    check(CALIBRATED_WALL, 300.0, 3e-2, 10);
    // the reference-geometry loss matrix gave several times the damping here
    let rows = compare(CALIBRATED_WALL, 100.0);
    let worst = rows.iter().map(|(_, z, _, r)| r / z).fold(0.0, f64::max);
    assert!(worst > 2.0, "{worst}");
}

/// At the reference state the material tangent is the linear stiffness, and it is symmetric
/// at the inflated state (a quadratic form of the strain energy).
#[test]
fn material_tangent_is_the_linear_stiffness_at_reference_and_symmetric_inflated() {
    let system = system(CALIBRATED_WALL, Variant::RingOnly, SolverChoice::Cyclic, 4);
    let mut worst_ref = 0.0f64;
    let mut worst_sym = 0.0f64;
    let mut moved = 0.0f64;
    for (pi, part) in system.structure.parts.iter().enumerate() {
        for el in part.assembly.elements().iter().take(50) {
            let k0 = el.stiffness();
            let scale = k0.abs().max();
            let a = el.material_tangent(&ElementState::reference());
            worst_ref = worst_ref.max((a - k0).abs().max() / scale);
            let n = el.nodes();
            let st = system.prestate.states[pi].element_state(&[n[0], n[1], n[2], n[3]]);
            let k = el.material_tangent(&st);
            worst_sym = worst_sym.max((k - k.transpose()).abs().max() / scale);
            moved = moved.max((k - k0).abs().max() / scale);
        }
    }
    eprintln!("reference {worst_ref:.1e}, symmetry {worst_sym:.1e}, prestate change {moved:.2}");
    assert!(worst_ref < 1e-13, "{worst_ref:e}");
    assert!(worst_sym < 1e-13, "{worst_sym:e}");
    // the inflated walls' tangent is not the reference one
    assert!(moved > 1e-2, "{moved}");
}

/// The damped modes on the cyclic path equal those of the 3-D path (the loss matrix of the
/// sector model at the whole model's prestate states): both paths refine every mode to an
/// exact eigenpair of its block (the 3-D path's reduced basis differs from the cyclic path's
/// harmonic bases). Returns the worst relative differences (damped frequency, damping ratio).
fn damped_cyclic_against_3d(variant: Variant, modes: usize) -> (f64, f64) {
    const COARSE: &[&str] = &[
        "mesh.circumferential_elements=36",
        "mesh.axial_elements=4",
        "mesh.sidewall_elements=4",
        "wheel.mesh.circumferential_elements=36",
    ];
    let damped = |solver| {
        let s = system_refined(COARSE, variant, solver, modes + 4, Some(true));
        let u = s.undamped_modes().expect("modes");
        let c = s.matched_complex_modes(&u).expect("complex");
        u.iter()
            .zip(c)
            .take(modes)
            .map(|(m, c)| {
                let c = c.expect("paired");
                (m.id.label.clone(), c.damped_frequency_hz, c.damping_ratio)
            })
            .collect::<Vec<_>>()
    };
    let a = damped(SolverChoice::ThreeD);
    let b = damped(SolverChoice::Cyclic);
    let mut worst_f = 0.0f64;
    let mut worst_z = 0.0f64;
    for (x, y) in a.iter().zip(&b) {
        eprintln!(
            "  {:>10} {:10.5} {:.6}   {:>10} {:10.5} {:.6}",
            x.0, x.1, x.2, y.0, y.1, y.2
        );
        worst_f = worst_f.max((y.1 / x.1 - 1.0).abs());
        worst_z = worst_z.max((y.2 / x.2 - 1.0).abs());
    }
    eprintln!(
        "{}: {} damped modes up to {:.1} Hz, worst damped frequency {worst_f:.1e}, damping ratio {worst_z:.1e}",
        variant.name(),
        a.len(),
        a.last().map_or(0.0, |m| m.1)
    );
    assert_eq!(a.len(), modes);
    for (x, y) in a.iter().zip(&b).take(10) {
        assert_eq!(x.0, y.0);
    }
    (worst_f, worst_z)
}

#[test]
fn damped_membrane_modes_cyclic_equal_3d_ring_only() {
    // measured 3.3e-12 (damped frequency) and 2.3e-9 (damping ratio, relative: the
    // refinement's backward error on the heavily damped wall modes, zeta up to 0.35), 20
    // modes up to 129 Hz
    let (f, z) = damped_cyclic_against_3d(Variant::RingOnly, 20);
    assert!(f < 1e-10, "{f:e}");
    assert!(z < 1e-8, "{z:e}");
}

#[test]
fn damped_membrane_modes_cyclic_equal_3d_with_the_wheel() {
    // the lowest 4 modes (each refined on the 3-D path by sparse LUs of the whole wheel and
    // tyre); measured on 8: 4.6e-10 and 2.0e-8
    let (f, z) = damped_cyclic_against_3d(Variant::NoCavity, 4);
    assert!(f < 1e-7, "{f:e}");
    assert!(z < 1e-7, "{z:e}");
}
