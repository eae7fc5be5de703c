//! Mesh convergence of the default ring-only model (edge springs, nu = 0.45, N_yy from Eq. 28,
//! pressure on the inner surface, nonlinear prestate, 0.6 kg of sidewall mass on the ring edges
//! (`PINNED_SIDEWALL_MASS`), lumped shell mass) on the
//! meshes 45 x 6, 90 x 12 (the paper's, Section 3.2) and 180 x 24.
//!
//! Source: Richardson extrapolation and the observed order of convergence (Roache, "Verification
//! and Validation in Computational Science and Engineering", 1998, Sec. 5.4; the bilinear MITC4
//! shell converges at rate 2 in the frequencies: `shell_ring_frequencies`). With the refinement
//! ratio 2, `p = log2((f45 - f90) / (f90 - f180))` and the extrapolated value
//! `f_inf = f180 + (f180 - f90) / (2^p - 1)`, here with the theoretical `p = 2`.
//!
//! The discretization error is a sum of two terms of opposite sign: the bending of the bilinear
//! shell with lumped mass converges from above (`+ (pi n / N)^2 / 6` for the free ring), the
//! hoop tension and pressure stiffness with lumped mass from below (`- (pi n / N)^2 / 6`, the
//! lumped-mass string). Where they nearly cancel (n = 5-7 at p = 2.2e5 Pa) the h^4 term decides
//! on the coarsest mesh (7.5 elements per wavelength at n = 6 on 45 elements) and the observed
//! order is not 2 there; the rate is asserted on the modes the coarsest mesh resolves with at
//! least 11 elements per wavelength, the others must still converge (p > 1) and their 90 x 12
//! error vs the extrapolation is bounded.
//!
//! The reference is the Richardson extrapolation (p = 2) from the 90 x 12 and 180 x 24 meshes
//! this test solves itself. It is trusted where the three meshes show the asymptotic order:
//! for every mode whose 90 x 12 error is resolved (> 0.1 % of the extrapolation) the observed
//! order must lie in 1.6-2.6 (measured 1.98-2.45), and the extrapolation from the coarser pair
//! (45 x 6, 90 x 12) must agree with it (measured within 0.088 %, tolerance 0.3 %). With
//! `f = f_inf + a h^2 + b h^4` the coarser pair's extrapolation carries 16 times the `h^4`
//! error of the finer pair's, so their difference bounds the reference's own error by about
//! 1/15 of it (< 0.006 %). The other modes must still converge (p > 1, measured >= 1.10).
//! The table of this run is `docs/ring-verification.md`.
//!
//! `PINNED` is a regression pin, not a reference: the extrapolations of this very test as
//! run on the development machine, compared to 1e-6 so that a change of the model that moves
//! them shows up (and must then be re-pinned deliberately).

mod common_ring;

use std::collections::HashMap;

use common_ring::*;

/// Regression pin (the Richardson-extrapolated frequencies, Hz, of
/// `default_ring_only_frequencies_converge_at_rate_two` on the development machine): keyed by
/// label, family and occurrence as in that test; last regenerated for the MITC4+/EAS-4
/// membrane strains.
const PINNED: [(&str, f64); 21] = [
    ("axial lateral #1", 45.426789),
    ("(1,1) axial #1", 56.989234),
    ("torsion torsion #1", 70.741551),
    ("(1,0) radial #1", 81.499771),
    ("(2,0) radial #1", 99.418315),
    ("(2,1) axial #1", 105.035688),
    ("(3,0) radial #1", 123.092952),
    ("(4,0) radial #1", 153.046638),
    ("(3,1) radial #1", 160.357568),
    ("(5,0) radial #1", 189.172018),
    ("(4,1) radial #1", 202.238265),
    ("(6,0) radial #1", 231.356173),
    ("(5,1) radial #1", 240.046117),
    ("(6,1) radial #1", 280.433958),
    ("(7,0) radial #1", 279.495335),
    ("breathing breathing #1", 294.908851),
    ("(1,1) radial #1", 304.479748),
    ("(0,1) radial #1", 310.348509),
    ("(2,1) radial #1", 318.222592),
    ("(7,1) radial #1", 325.527989),
    ("(8,0) radial #1", 333.448470),
];

/// The sidewall mass the pins were made with: the paper's split of 1.2 kg, half (0.6 kg) on the
/// ring edges (before the construction estimate became the default, docs/sidewall.md).
const PINNED_SIDEWALL_MASS: [&str; 3] = [
    "sidewall.mass=1.2",
    "sidewall.bead_mass=0",
    "sidewall.ring_mass_fraction=0.5",
];

fn run(nc: usize, na: usize) -> RingRun {
    let c = format!("mesh.circumferential_elements={nc}");
    let a = format!("mesh.axial_elements={na}");
    let [m, b, f] = PINNED_SIDEWALL_MASS;
    RingRun::new(&[&c, &a, m, b, f], 40)
}

fn keyed(run: &RingRun) -> HashMap<String, f64> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    run.table
        .iter()
        .map(|m| {
            let base = format!("{} {:?}", m.label, m.family).to_lowercase();
            let k = seen.entry(base.clone()).or_insert(0);
            *k += 1;
            (format!("{base} #{k}"), m.frequency_hz)
        })
        .collect()
}

#[test]
fn default_ring_only_frequencies_converge_at_rate_two() {
    let coarse = run(45, 6);
    let medium = run(90, 12);
    let fine = run(180, 24);
    let (c, m, f) = (keyed(&coarse), keyed(&medium), keyed(&fine));
    let mut keys: Vec<(&String, f64)> = m
        .iter()
        .filter(|(k, v)| **v < 340.0 && c.contains_key(*k) && f.contains_key(*k))
        .map(|(k, v)| (k, *v))
        .collect();
    keys.sort_by(|a, b| a.1.total_cmp(&b.1));
    eprintln!(
        "{:>22} {:>10} {:>10} {:>10} {:>6} {:>11} {:>9}",
        "mode", "45x6", "90x12", "180x24", "p", "Richardson", "err90 %"
    );
    for (key, _) in &keys {
        let (f45, f90, f180) = (c[*key], m[*key], f[*key]);
        let p = ((f45 - f90) / (f90 - f180)).log2();
        let rich = f180 + (f180 - f90) / 3.0;
        eprintln!(
            "{key:>22} {f45:>10.4} {f90:>10.4} {f180:>10.4} {p:>6.2} {rich:>11.6} {:>9.4}",
            100.0 * rel(f90, rich)
        );
    }
    let pinned: HashMap<&str, f64> = PINNED.into_iter().collect();
    assert_eq!(keys.len(), PINNED.len(), "the same modes below 340 Hz");
    let (mut rate_two, mut worst_pair) = (0, 0.0f64);
    for (key, _) in &keys {
        let (f45, f90, f180) = (c[*key], m[*key], f[*key]);
        // the independent reference: Richardson from the two finer meshes
        let rich = f180 + (f180 - f90) / 3.0;
        let p = ((f45 - f90) / (f90 - f180)).log2();
        // the paper's mesh is "sufficiently dense" (Section 3.2): < 0.7 % below 340 Hz (a
        // requirement, not an accuracy: measured up to 0.52 %, the (n,1) modes, cross-section
        // bending on 12 elements, the largest, from below)
        assert!(
            rel(f90, rich).abs() < 7e-3,
            "{key}: 90 x 12 error {}",
            rel(f90, rich)
        );
        if rel(f90, rich).abs() > 1e-3 {
            // resolved error: the asymptotic order, and the coarser pair's extrapolation
            // agrees with the finer pair's
            assert!(p > 1.6 && p < 2.6, "{key}: observed order {p}");
            let rich_coarse = f90 + (f90 - f45) / 3.0;
            assert!(
                rel(rich_coarse, rich).abs() < 3e-3,
                "{key}: extrapolations {rich_coarse} (45/90) vs {rich} (90/180)"
            );
            worst_pair = worst_pair.max(rel(rich_coarse, rich).abs());
            rate_two += 1;
        } else if (f45 - f180).abs() > 1e-4 * f180 {
            // small errors, some where the two error terms nearly cancel: still converging
            assert!(p > 1.0, "{key}: observed order {p}");
        }
        // the regression pin
        let stored = pinned[key.as_str()];
        assert!(
            rel(rich, stored).abs() < 1e-6,
            "{key}: {rich} vs pinned {stored} (the model changed: re-pin deliberately)"
        );
    }
    eprintln!(
        "{rate_two} modes with a resolved error at rate 2; their extrapolations 45/90 vs 90/180 agree within {:.4} %",
        100.0 * worst_pair
    );
    assert!(rate_two >= 8, "{rate_two} modes with a resolved error");
}

/// The (n,0) frequencies n = 2..=8 (Hz) of the analytical-ring configuration on an
/// `nc x 4` mesh (springs distributed, nu = 0, no N_yy, no sidewall mass: the (n,0) modes are
/// uniform over the width, 4 elements across suffice), linearized prestate, and the FE's hoop
/// resultant.
fn analytical_configuration(nc: usize, extra: &[&str]) -> (Vec<f64>, RingRun) {
    let mut o = ANALYTICAL_RING.to_vec();
    let c = format!("mesh.circumferential_elements={nc}");
    o.extend(["mesh.axial_elements=4", "prestress.nonlinear=false", &c]);
    o.extend(extra);
    let run = RingRun::new(&o, 50);
    let f = (2..=8)
        .map(|n| {
            run.f(
                &format!("({n},0)"),
                Some(tyrering::post::identify::ModeFamily::Radial),
            )
        })
        .collect();
    (f, run)
}

/// Under the analytical ring's assumptions the FE converges at rate 2 to the shear-deformable
/// ring (with and without pressure), and the FE difference between the inner- and the
/// mid-surface pressure converges to the analytical ring with the offset loaded surface
/// (`RingModel::with_loaded_surface_offset`): 90, 180, 360 elements around.
#[test]
fn analytical_configuration_converges_to_the_shear_deformable_ring() {
    let meshes = [90, 180, 360];
    let unpressurized: Vec<_> = meshes
        .iter()
        .map(|&nc| analytical_configuration(nc, &["tyre.inflation_pressure=0"]))
        .collect();
    let mid: Vec<_> = meshes
        .iter()
        .map(|&nc| analytical_configuration(nc, &["prestress.pressure_surface=mid"]))
        .collect();
    let inner: Vec<_> = meshes
        .iter()
        .map(|&nc| analytical_configuration(nc, &["prestress.pressure_surface=inner"]))
        .collect();
    let nu = 0.0;
    let h = mid[0].1.config.treadband.thickness;
    eprintln!(
        "{:>6} {:>28} {:>6} {:>28} {:>6} {:>28} {:>8}",
        "mode",
        "p = 0: err % 90/180/360",
        "rate",
        "mid: err % 90/180/360",
        "rate",
        "inner-mid d % 90/180/360",
        "exact"
    );
    for (k, n) in (2..=8u32).enumerate() {
        let timo0 = shear_deformable_hz(&unpressurized[0].1.analytical_with_fe_pretension(), n, nu);
        let e0: Vec<f64> = unpressurized
            .iter()
            .map(|(f, _)| rel(f[k], timo0))
            .collect();
        // each mesh against the shear-deformable ring with its own hoop resultant (the
        // faceting changes it by < 1e-4)
        let em: Vec<f64> = mid
            .iter()
            .map(|(f, r)| {
                rel(
                    f[k],
                    shear_deformable_hz(&r.analytical_with_fe_pretension(), n, nu),
                )
            })
            .collect();
        let a_mid = mid[0]
            .1
            .analytical(tyrering::analytical::ring::PretensionModel::Equilibrium);
        let a_inner = a_mid.with_loaded_surface_offset(
            h / 2.0,
            tyrering::analytical::ring::PretensionModel::Equilibrium,
            0.0,
        );
        let exact = rel(radial_hz(&a_inner, n), radial_hz(&a_mid, n));
        let d: Vec<f64> = (0..3).map(|m| rel(inner[m].0[k], mid[m].0[k])).collect();
        let rate = |e: &[f64]| ((e[0] - e[1]) / (e[1] - e[2])).log2();
        let richardson = |e: &[f64]| e[2] + (e[2] - e[1]) / 3.0;
        eprintln!(
            "{:>6} {:>8.4} {:>8.4} {:>8.4} {:>6.2} {:>8.4} {:>8.4} {:>8.4} {:>6.2} {:>8.4} {:>8.4} {:>8.4} {:>8.4}",
            format!("({n},0)"),
            100.0 * e0[0], 100.0 * e0[1], 100.0 * e0[2], rate(&e0),
            100.0 * em[0], 100.0 * em[1], 100.0 * em[2], rate(&em),
            100.0 * d[0], 100.0 * d[1], 100.0 * d[2], 100.0 * exact
        );
        eprintln!(
            "{:>6} Richardson: p = 0 {:+.4} %, mid {:+.4} %, inner - mid {:.5} % (exact {:.5} %)",
            "",
            100.0 * richardson(&e0),
            100.0 * richardson(&em),
            100.0 * richardson(&d),
            100.0 * exact
        );
        // p = 0: clean rate 2 (three-point, independent of the reference)
        assert!(
            (rate(&e0) - 2.0).abs() < 0.3,
            "({n},0) p = 0: rate {}",
            rate(&e0)
        );
        // the limit is the shear-deformable ring up to the ring theories' own O(h^2/R^2)
        // ambiguity: `RingModel::shear_deformable_order` takes the curvature psi'/R, the
        // degenerated shell has psi'/R + eps/R (the ring of `shell_ring_frequencies`),
        // 0.5e-4 (n = 2) to 3.6e-4 (n = 8) lower
        assert!(
            richardson(&e0) < 0.0 && richardson(&e0) > -5e-4,
            "({n},0) p = 0"
        );
        assert!(richardson(&em).abs() < 5e-4, "({n},0) mid");
        // the inner-surface load model: the FE difference converges to the analytical one
        // (the effective-pressure model is 0.2-0.55 % away)
        assert!(
            (richardson(&d) - exact).abs() < 1e-5,
            "({n},0) inner - mid {} vs {exact}",
            richardson(&d)
        );
        assert!((d[2] - exact).abs() < 3e-5);
    }
}
