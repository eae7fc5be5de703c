//! The fixed-frame FRF of the spinning tyre (`frf --speed-kmh V`, `analysis::rotation_frf`)
//! on every solver path and method, through the `frf` command's analysis (`frf_analysis`):
//! the cyclic path's harmonic blocks against the 3-D path's one block split into harmonics by
//! the 3-D mesh's sector map, and the reduced model (subspace) against the unreduced sparse
//! LU (direct). Ring-only variant, a coarse 16 x 4 mesh (16 sectors) at 100 km/h, a radial
//! drive at the contact point, the point and a transfer mobility and the spindle force.
//!
//! - Direct, cyclic vs 3-D: both solve the same sum `sum_k H(w + k Omega) Pi_k f` without
//!   reduction, per harmonic block or by the whole model; they differ by the assembly path
//!   only (sector matrices and circulant blocks vs the 3-D matrices) and agree to round-off
//!   of the prestate's Newton solve.
//! - Subspace vs direct on each path: the error of the reduced model (40 modes, the drive's
//!   and the response points' static responses; their quarter turns on the cyclic path).
//! - Subspace, cyclic vs 3-D: the two reduced models differ (per-harmonic bases with the
//!   static parts of every harmonic vs one basis with the static response of the whole
//!   drive), so this is bounded by the two subspace errors.
//!
//! The metric of a pair is `max_f |H_a - H_b| / max_f |H_b|` over the band.

use faer::c64;
use tyrering::analysis::frf::{
    frf_analysis, parse_point, parse_response, FrfMethod, FrfReport, FrfRequest,
};
use tyrering::config::{Config, SolverChoice};
use tyrering::model::rotation::spin_of_speed;
use tyrering::model::Variant;
use tyrering::solve::frf::ResponseKind;

const SPEED_KMH: f64 = 100.0;

fn config(solver: SolverChoice) -> Config {
    let base = Config::load(
        None,
        &[
            "mesh.circumferential_elements=16".to_string(),
            "mesh.axial_elements=4".to_string(),
        ],
    )
    .unwrap();
    let spin = spin_of_speed(SPEED_KMH, base.tyre.effective_rolling_radius());
    let mut c = Config::load(
        None,
        &[
            "mesh.circumferential_elements=16".to_string(),
            "mesh.axial_elements=4".to_string(),
            format!("tyre.rotation_speed={spin}"),
        ],
    )
    .unwrap();
    c.solver = solver;
    c
}

fn run(solver: SolverChoice, method: FrfMethod) -> FrfReport {
    let mut req = FrfRequest::new(
        Variant::RingOnly,
        vec![parse_point("radial@0deg").unwrap()],
        ["radial@0deg", "radial@90deg", "spindle-fz"]
            .iter()
            .map(|r| parse_response(r).unwrap())
            .collect(),
        (30..=200).step_by(4).map(f64::from).collect(),
    );
    req.kind = ResponseKind::Mobility;
    req.method = method;
    req.structural_modes = 40;
    let t = std::time::Instant::now();
    let r = frf_analysis(&config(solver), &req).unwrap_or_else(|e| {
        panic!("{solver:?} {method:?}: {e}");
    });
    eprintln!("{solver:?} {method:?}: {:.2} s", t.elapsed().as_secs_f64());
    r
}

/// The worst relative difference of the pairs of `a` and `b` (module docs), and its pair.
fn difference(a: &FrfReport, b: &FrfReport) -> (f64, String) {
    let (pa, pb) = (&a.variants[0].pairs, &b.variants[0].pairs);
    assert_eq!(pa.len(), pb.len());
    let mut worst = (0.0, String::new());
    for (x, y) in pa.iter().zip(pb) {
        assert_eq!(x.name, y.name);
        let (hx, hy): (Vec<c64>, Vec<c64>) = (x.values(), y.values());
        let scale = hy.iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!(scale > 0.0 && scale.is_finite(), "{}", y.name);
        let d = hx
            .iter()
            .zip(&hy)
            .map(|(p, q)| (p - q).norm())
            .fold(0.0, f64::max)
            / scale;
        if d > worst.0 {
            worst = (d, x.name.clone());
        }
    }
    worst
}

#[test]
fn the_fixed_frame_frf_agrees_across_solver_paths_and_methods() {
    let cyclic_direct = run(SolverChoice::Cyclic, FrfMethod::Direct);
    let three_d_direct = run(SolverChoice::ThreeD, FrfMethod::Direct);
    let cyclic_subspace = run(SolverChoice::Cyclic, FrfMethod::Subspace);
    let three_d_subspace = run(SolverChoice::ThreeD, FrfMethod::Subspace);

    let paths_direct = difference(&three_d_direct, &cyclic_direct);
    let cyclic_method = difference(&cyclic_subspace, &cyclic_direct);
    let three_d_method = difference(&three_d_subspace, &three_d_direct);
    let paths_subspace = difference(&three_d_subspace, &cyclic_subspace);
    eprintln!("direct, 3-D vs cyclic: {paths_direct:?}");
    eprintln!("cyclic, subspace vs direct: {cyclic_method:?}");
    eprintln!("3-D, subspace vs direct: {three_d_method:?}");
    eprintln!("subspace, 3-D vs cyclic: {paths_subspace:?}");
    // measured 3.1e-12, 9.9e-4, 2.4e-3, 1.6e-3 (the radial@90deg transfer mobility for the
    // last three)
    assert!(paths_direct.0 < 3e-11, "{paths_direct:?}");
    assert!(cyclic_method.0 < 5e-3, "{cyclic_method:?}");
    assert!(three_d_method.0 < 1e-2, "{three_d_method:?}");
    assert!(paths_subspace.0 < 8e-3, "{paths_subspace:?}");
}
