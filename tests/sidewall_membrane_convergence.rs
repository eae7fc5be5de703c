//! Mesh convergence of the membrane sidewall (issue 12 item 3) across its arc
//! (`mesh.sidewall_elements` = 4, 8, 16 on the default ring, ring-only, cyclic path): the
//! rigid-belt axial and torsion modes and the (1,0) mode converge monotonically at the rate
//! of the bilinear shell, O(h^2) (measured observed orders 2.3-2.7 from the three meshes,
//! Richardson; the default 8 elements lie within 0.21 % of the extrapolated limit).

use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::{Config, SolverChoice};
use tyrering::model::Variant;

fn frequencies(elements: usize) -> Vec<f64> {
    let o = vec![
        "sidewall.model=membrane".to_string(),
        format!("mesh.sidewall_elements={elements}"),
    ];
    let c = Config::load(None, &o).expect("valid overrides");
    let system = TyreSystem::build(
        &c,
        Variant::RingOnly,
        &SystemOptions {
            structural_modes: 12,
            solver: Some(SolverChoice::Cyclic),
            ..Default::default()
        },
    )
    .expect("system builds");
    let modes = system.undamped_modes().expect("modes");
    ["axial", "torsion", "(1,0)"]
        .iter()
        .map(|l| {
            modes
                .iter()
                .find(|m| m.id.label == *l)
                .unwrap_or_else(|| panic!("no {l} mode"))
                .frequency_hz
        })
        .collect()
}

#[test]
fn the_membrane_sidewall_converges_at_second_order_across_its_arc() {
    let f: Vec<Vec<f64>> = [4, 8, 16].iter().map(|&m| frequencies(m)).collect();
    for (k, name) in ["axial", "torsion", "(1,0)"].iter().enumerate() {
        let (a, b, c) = (f[0][k], f[1][k], f[2][k]);
        let (d1, d2) = (b - a, c - b);
        // monotone, and the observed order of the halving sequence (Richardson)
        assert!(d1 * d2 > 0.0, "{name}: not monotone {a} {b} {c}");
        let order = (d1 / d2).log2();
        let limit = c + d2 / (2f64.powf(order) - 1.0);
        let error_at_8 = (b / limit - 1.0).abs();
        println!(
            "{name}: {a:.4} {b:.4} {c:.4} Hz, observed order {order:.2}, limit {limit:.4}, error at 8: {:.2e}",
            error_at_8
        );
        assert!((1.5..3.5).contains(&order), "{name}: order {order}");
        assert!(error_at_8 < 6e-3, "{name}: {error_at_8}");
    }
}
