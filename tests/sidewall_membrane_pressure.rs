//! The closed pressure vessel of the membrane sidewall (issue 12 item 3): with the inflation
//! pressure on the treadband ring, both membrane sidewalls (and the rim), the loaded surface is
//! closed or has a fixed boundary (the beads clamped on the rigid wheel), so the
//! follower-pressure load stiffness is the second variation of the potential `-p V` and
//! symmetric (Schweizerhof & Ramm 1984, "Displacement dependent pressure loads in nonlinear
//! finite element analyses", Comput. Struct. 18, 1099-1114). The open band of the spring model
//! is not. With every matrix symmetric the receptances are reciprocal (Maxwell-Betti; Ewins,
//! *Modal Testing*, 2nd ed., Sec. 2.3), which the open band's are not (`tests/frf_reciprocity.rs`).
//!
//! Measured (48 x 6 ring, 4 elements across each wall): `|K_p - K_p^T|_F / |K_p|_F` 5.6e-16
//! (ring-only: ring + walls, beads clamped) and 5.9e-16 (no-cavity: ring + walls + rim, a
//! closed surface), against 0.63 for the spring model's open band and 1.2e-2 for the membrane
//! with the ring's default inner pressure surface; receptances 10-285 Hz (ring-only, direct
//! solve) reciprocal to 6.5e-9 against 4.6 %, 106 % and 8.7 % for the open band's three pairs.
//!
//! The surfaces close exactly on their mid-surfaces (`prestress.pressure_surface = "mid"`):
//! the ring's inner surface lies h/2 = 7 mm inside the edge node the walls share.

#![allow(clippy::needless_range_loop)]

use faer::sparse::SparseColMat;
use tyrering::analysis::frf::{frf_analysis, parse_point, parse_response, FrfMethod, FrfRequest};
use tyrering::config::Config;
use tyrering::model::prestress;
use tyrering::model::structural::StructuralModel;
use tyrering::model::Variant;
use tyrering::solve::frf::ResponseKind;

const COARSE: [&str; 5] = [
    "mesh.circumferential_elements=48",
    "mesh.axial_elements=6",
    "mesh.sidewall_elements=4",
    "wheel.mesh.circumferential_elements=48",
    "wheel.mesh.meridional_element_size=0.012",
];

fn config(extra: &[&str]) -> Config {
    let sets: Vec<String> = COARSE.iter().chain(extra).map(|s| s.to_string()).collect();
    Config::load(None, &sets).unwrap()
}

/// `|K - K^T|_F / |K|_F`.
fn antisymmetry(k: &SparseColMat<usize, f64>) -> f64 {
    let n = k.ncols();
    let mut entries = std::collections::HashMap::new();
    let kr = k.as_ref();
    for j in 0..n {
        for (&i, &v) in kr.row_idx_of_col_raw(j).iter().zip(kr.val_of_col(j)) {
            *entries.entry((i, j)).or_insert(0.0) += v;
        }
    }
    let (mut num, mut den) = (0.0, 0.0);
    for (&(i, j), &v) in &entries {
        let t = entries.get(&(j, i)).copied().unwrap_or(0.0);
        num += (v - t) * (v - t);
        den += v * v;
    }
    (num / den).sqrt()
}

fn pressure_antisymmetry(extra: &[&str], variant: Variant) -> f64 {
    let c = config(extra);
    let model = StructuralModel::build(&c, variant).unwrap();
    let pre = prestress::inflate(&model, true, true, c.prestress.load_steps).unwrap();
    let a = antisymmetry(&model.pressure_stiffness(&pre.states, 1.0));
    println!("{variant:?} {extra:?}: |K_p - K_p^T| / |K_p| = {a:.2e}");
    a
}

#[test]
fn the_closed_vessel_has_a_symmetric_pressure_stiffness_the_open_band_not() {
    let membrane_mid = ["sidewall.model=membrane", "prestress.pressure_surface=mid"];
    for variant in [Variant::RingOnly, Variant::NoCavity] {
        let a = pressure_antisymmetry(&membrane_mid, variant);
        assert!(a < 5e-15, "{variant:?}: {a:e}");
    }
    let open = pressure_antisymmetry(&["prestress.pressure_surface=mid"], Variant::RingOnly);
    assert!(
        open > 1e-3,
        "the open band's K_p should be unsymmetric: {open:e}"
    );
    // the default inner surface of the ring does not close on the walls' mid-surfaces
    let inner = pressure_antisymmetry(&["sidewall.model=membrane"], Variant::RingOnly);
    assert!(inner > 1e-8);
}

const POINTS: [&str; 3] = [
    "radial@0deg",
    "tangential@120deg,y=0.04",
    "axial@200deg,y=0.06",
];

/// Worst `|H_ij - H_ji| / max(|H_ij|, |H_ji|)` over the point pairs and 10-285 Hz.
fn reciprocity_deviation(extra: &[&str]) -> f64 {
    let cfg = config(extra);
    let freqs: Vec<f64> = (0..12).map(|k| 10.0 + 25.0 * k as f64).collect();
    let mut req = FrfRequest::new(
        Variant::RingOnly,
        POINTS.iter().map(|s| parse_point(s).unwrap()).collect(),
        POINTS.iter().map(|s| parse_response(s).unwrap()).collect(),
        freqs.clone(),
    );
    req.kind = ResponseKind::Receptance;
    req.method = FrfMethod::Direct;
    let r = frf_analysis(&cfg, &req).unwrap();
    let v = r.primary();
    let n = POINTS.len();
    let mut worst = 0.0f64;
    for i in 0..n {
        for j in (i + 1)..n {
            let hij = v.pairs[i * n + j].values();
            let hji = v.pairs[j * n + i].values();
            let mut w = 0.0f64;
            for k in 0..freqs.len() {
                let e = (hij[k] - hji[k]).norm() / hij[k].norm().max(hji[k].norm());
                w = w.max(e);
            }
            println!(
                "  {extra:?} H({}, {}) vs H({}, {}): {w:.3e}",
                POINTS[i], POINTS[j], POINTS[j], POINTS[i]
            );
            worst = worst.max(w);
        }
    }
    worst
}

#[test]
fn the_inflated_membrane_tyre_is_reciprocal_the_open_band_not() {
    let closed =
        reciprocity_deviation(&["sidewall.model=membrane", "prestress.pressure_surface=mid"]);
    let open = reciprocity_deviation(&["prestress.pressure_surface=mid"]);
    println!("worst deviation: closed {closed:.2e}, open {open:.2e}");
    // measured 6.4e-8 (6.5e-9 while the wall's loss matrix was its reference-geometry
    // stiffness: the walls' damping ratios fell from about 5 % to 1 % with the material
    // tangent at the inflated state, the peaks are sharper and the direct solve's round-off
    // grows with them); the open band 1.1
    assert!(closed < 3e-7, "closed vessel: {closed:e}");
    assert!(open > 1e-2, "open band: {open:e}");
}
