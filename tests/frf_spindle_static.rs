//! Spindle loads in the static limit: whole-body equilibrium (Newton's first law; for the
//! reactions of constrained DOFs see Bathe, *Finite Element Procedures*, 2nd ed., Sec. 3.3.2).
//!
//! At 1 mHz (inertia and damping forces below 1e-9 of the elastic ones) the force the tyre
//! sends into the spindle must equal the applied unit force, direction resolved, and its moment
//! about the wheel centre the moment of the applied force, `x_load x f`:
//!
//! - without prestress exactly (to solver precision), for radial, tangential, axial and
//!   off-centre drives, on the ring-only (grounded springs) and the no-cavity (clamped flexible
//!   wheel: the reaction rows of the clamped hub) variants;
//! - with the inflation prestress, the forces still exactly (the open band's follower pressure
//!   changes its resultant as the edges deform; [`tyrering::model::reaction`] hands the change
//!   to the omitted sidewalls, i.e. the wheel). The moments then differ by the known defect of
//!   fixed-direction springs (Section 3.3: "the radial springs do not rotate together with the
//!   treadband ring"): a link whose ring end sits at the inflated position `x + u0` while its
//!   force `T (u0 + u)` keeps the directions of the reference violates moment balance by
//!   `u x T u0 + u0 x T u` per link. The test adds exactly this term: the moment error falls
//!   from 1.7e-2 to 1.6e-4 per m of |x| (tolerance 5e-4; the remainder is open), so the
//!   remaining bookkeeping (shell geometric stiffness, pressure stiffness, the `u x f0` of the
//!   inflation loads) is verified to that level. With the linearized prestate the moments keep
//!   a 7.0e-3 residual after the term (open: the linearized tangent K + K_G(u0) + K_p(0) is not
//!   the consistent linearization the moment identity assumes), bounded at 2e-2.
//! - with the flexible wheel, the links join the ring edge to the bead seat, points apart: the
//!   fixed-direction force `F = T (u_a - u_b)` then carries the moment `(x_a - x_b) x F` that
//!   neither end passes on (a tangential force at the ring radius arrives at the seat radius:
//!   the wheel sees about r_seat / R of the torque). Without prestress the clamp reaction's
//!   moment plus this term must be `x_load x f` to solver precision.
//! - the subspace solution (40 modes plus the static corrections) near the static value:
//!   forces within 8.3e-4 (tolerance 2.5e-3), moments with the defect term 4.6e-3 per m
//!   (tolerance 1.5e-2), against 1.6e-4 for the direct solve.
//!
//! "Solver precision" is measured 3e-10 to 9e-10 and asserted at 3e-9 (5e-9 for the wheel).

#![allow(clippy::needless_range_loop)] // index-heavy small-vector algebra

use faer::c64;
use tyrering::analysis::system::{SystemOptions, TyreSystem};
use tyrering::config::Config;
use tyrering::geometry;
use tyrering::model::prestress::PrestressKind;
use tyrering::model::Variant;
use tyrering::solve::frf::{direct_frf, Observation, ResponseKind, SparseVector};

const COARSE: [&str; 2] = ["mesh.circumferential_elements=48", "mesh.axial_elements=6"];

fn config(extra: &[&str]) -> Config {
    let sets: Vec<String> = COARSE.iter().chain(extra).map(|s| s.to_string()).collect();
    Config::load(None, &sets).unwrap()
}

/// Unit force along `dir` (0 radial, 1 tangential, 2 axial) at ring station (i, j): the
/// force vector over the equations, and the node's inflated position and the force direction.
fn tread_force(
    system: &TyreSystem,
    i: usize,
    j: usize,
    dir: usize,
) -> (SparseVector, [f64; 3], [f64; 3]) {
    let s = &system.structure;
    let node = s.ring_grid.node(i, j);
    let mut x = s.node_position(node).unwrap();
    let theta = geometry::theta_of(&x);
    let d = match dir {
        0 => geometry::radial(theta),
        1 => geometry::circumferential(theta),
        _ => geometry::AXIAL,
    };
    let mut f = Vec::new();
    for c in 0..3 {
        let eq = s.dofmap.structural(node, c).unwrap();
        if system.prestate.kind == PrestressKind::Nonlinear {
            // the loaded point in the configuration of the tangent
            x[c] += system.prestate.displacement[eq];
        }
        if d[c].abs() > 1e-15 {
            f.push((eq, d[c]));
        }
    }
    (f, x, d)
}

/// The moment defect `sum_links (u x T u0 + u0 x T u)` of the grounded fixed-direction links,
/// as three outputs linear in `u`.
fn fixed_direction_defect(system: &TyreSystem) -> [Observation; 3] {
    let s = &system.structure;
    let mut out: [Vec<(usize, f64)>; 3] = Default::default();
    for link in s.links.iter().filter(|l| l.target.is_empty()) {
        let t = link.stiffness.tensor(&link.directions);
        let eqs: Vec<Option<usize>> = (0..3).map(|c| s.dofmap.structural(link.node, c)).collect();
        let u0: [f64; 3] =
            std::array::from_fn(|c| eqs[c].map_or(0.0, |e| system.prestate.displacement[e]));
        let tu0: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| t[i][j] * u0[j]).sum());
        for l in 0..3 {
            let Some(eq) = eqs[l] else { continue };
            let mut e = [0.0; 3];
            e[l] = 1.0;
            // u x T u0: coefficient of u_l is e_l x T u0; u0 x T u: u0 x (T e_l)
            let te: [f64; 3] = std::array::from_fn(|i| t[i][l]);
            let a = geometry::cross(e, tu0);
            let b = geometry::cross(u0, te);
            for k in 0..3 {
                out[k].push((eq, a[k] + b[k]));
            }
        }
    }
    // links to the bead seats: their ends sit apart (ring edge at x_a, seat point
    // x_b = sum w_j x_j), so the force T (u_a - u_b) carries the moment (x_a - x_b) x F
    // that neither end passes on
    for link in s.links.iter().filter(|l| !l.target.is_empty()) {
        let t = link.stiffness.tensor(&link.directions);
        let xa = s.node_position(link.node).unwrap();
        let mut xb = [0.0; 3];
        for &(n, w) in &link.target {
            let p = s.node_position(n).unwrap();
            for c in 0..3 {
                xb[c] += w * p[c];
            }
        }
        let r: [f64; 3] = std::array::from_fn(|c| xa[c] - xb[c]);
        let ends =
            std::iter::once((link.node, 1.0)).chain(link.target.iter().map(|&(n, w)| (n, -w)));
        for (node, coef) in ends {
            for l in 0..3 {
                let Some(eq) = s.dofmap.structural(node, l) else {
                    continue;
                };
                let te: [f64; 3] = std::array::from_fn(|i| t[i][l]);
                let m = geometry::cross(r, te);
                for k in 0..3 {
                    out[k].push((eq, coef * m[k]));
                }
            }
        }
    }
    let mut it = out.into_iter();
    ["defect-mx", "defect-my", "defect-mz"].map(|n| Observation::combination(n, it.next().unwrap()))
}

struct Case {
    name: &'static str,
    station: (usize, usize),
    dir: usize,
}

const CASES: [Case; 4] = [
    Case {
        name: "radial@0deg",
        station: (0, 3),
        dir: 0,
    },
    Case {
        name: "tangential@0deg",
        station: (0, 3),
        dir: 1,
    },
    Case {
        name: "axial@0deg",
        station: (0, 3),
        dir: 2,
    },
    Case {
        name: "radial@30deg,y=0.06",
        station: (4, 5),
        dir: 0,
    },
];

/// Direct static-limit spindle loads of every case; returns the largest force error and the
/// largest moment error (after adding the fixed-direction defect when `defect`).
fn check(variant: Variant, extra: &[&str], defect: bool, subspace: bool) -> (f64, f64) {
    let cfg = config(extra);
    let pre = TyreSystem::build(
        &cfg,
        variant,
        &SystemOptions {
            structural_modes: 40,
            ..Default::default()
        },
    )
    .unwrap();
    let drives: Vec<(String, SparseVector)> = CASES
        .iter()
        .map(|c| {
            (
                c.name.to_string(),
                tread_force(&pre, c.station.0, c.station.1, c.dir).0,
            )
        })
        .collect();
    let system = TyreSystem::build(
        &cfg,
        variant,
        &SystemOptions {
            structural_modes: 40,
            static_corrections: drives.iter().map(|d| d.1.clone()).collect(),
            ..Default::default()
        },
    )
    .unwrap();
    let loads = system
        .structure
        .spindle_loads(&system.prestate, system.cavity.as_ref());
    let mut outputs: Vec<(Observation, ResponseKind)> = loads
        .iter()
        .map(|o| (o.clone(), ResponseKind::Receptance))
        .collect();
    let d = fixed_direction_defect(&system);
    outputs.extend(d.iter().map(|o| (o.clone(), ResponseKind::Receptance)));
    let f = [1e-3];
    let data = if subspace {
        system.frf_subspace(&drives, &outputs, &f).unwrap()
    } else {
        direct_frf(&system.physical_system().unwrap(), &drives, &outputs, &f).unwrap()
    };
    let (mut ef, mut em, mut emi) = (0.0f64, 0.0f64, 0.0f64);
    for (k, c) in CASES.iter().enumerate() {
        let (_, x, dirv) = tread_force(&system, c.station.0, c.station.1, c.dir);
        let m_expected = geometry::cross(x, dirv);
        let v = |o: usize| -> c64 { data.values[o][k][0] };
        let mut line = format!("  {:>11} {:<20}", variant.name(), c.name);
        for i in 0..3 {
            let e = (v(i) - c64::new(dirv[i], 0.0)).norm();
            ef = ef.max(e);
            line.push_str(&format!(" F{i} {:+.9}", v(i).re));
        }
        for i in 0..3 {
            let defect = if defect { v(6 + i) } else { c64::new(0.0, 0.0) };
            let m = v(3 + i) + defect;
            // real part: the imaginary part carries the hysteretic stiffness of the reference
            // geometry, whose moment about the inflated positions is O(eta u0 / R) (printed)
            let e = (m.re - m_expected[i]).abs() / x.iter().map(|a| a * a).sum::<f64>().sqrt();
            emi = emi.max(m.im.abs() / x.iter().map(|a| a * a).sum::<f64>().sqrt());
            em = em.max(e);
            line.push_str(&format!(
                " M{i} {:+.6} (expected {:+.6}, defect {:+.2e})",
                v(3 + i).re,
                m_expected[i],
                v(6 + i).re
            ));
        }
        println!("{line}");
    }
    println!(
        "  {} {extra:?} {}: max force error {ef:.2e} N/N, max moment error {em:.2e} (real part; imaginary {emi:.2e}) per m of |x|",
        variant.name(),
        if subspace { "subspace" } else { "direct" }
    );
    (ef, em)
}

#[test]
fn ring_only_without_prestress_balances_force_and_moment_exactly() {
    let (ef, em) = check(
        Variant::RingOnly,
        &["prestress.enabled=false"],
        false,
        false,
    );
    assert!(ef < 3e-9, "force error {ef}");
    assert!(em < 3e-9, "moment error {em}");
}

#[test]
fn ring_only_inflated_balances_force_exactly_and_moment_up_to_the_fixed_direction_defect() {
    let (ef, em) = check(Variant::RingOnly, &[], true, false);
    assert!(ef < 3e-9, "force error {ef}");
    assert!(em < 5e-4, "moment error {em}");
    // without the defect term the moments are off by percents: the term is the explanation
    let (_, em_raw) = check(Variant::RingOnly, &[], false, false);
    assert!(
        em_raw > 10.0 * em,
        "defect term explains nothing: {em_raw} vs {em}"
    );
    // the linearized prestate: forces exactly; its moments keep a 0.7 % residual after the
    // defect term (open: the linearized tangent K + K_G(u0) + K_p(0) is not the consistent
    // linearization the moment identity assumes), bounded at 3 times the measured 7.0e-3
    let (ef, em_lin) = check(
        Variant::RingOnly,
        &["prestress.nonlinear=false"],
        true,
        false,
    );
    assert!(ef < 3e-9, "force error {ef}");
    assert!(em_lin < 2e-2, "linearized prestate: moment error {em_lin}");
}

#[test]
fn ring_only_subspace_static_limit_near_the_direct_one() {
    let (ef, em) = check(Variant::RingOnly, &[], true, true);
    assert!(ef < 2.5e-3, "force error {ef}");
    assert!(em < 1.5e-2, "moment error {em}");
}

#[test]
fn clamped_wheel_reaction_rows_balance_the_applied_force() {
    let wheel = [
        "wheel.mesh.circumferential_elements=48",
        "wheel.mesh.meridional_element_size=0.012",
    ];
    let mut extra: Vec<&str> = wheel.to_vec();
    extra.push("prestress.enabled=false");
    let (ef, em) = check(Variant::NoCavity, &extra, true, false);
    assert!(ef < 5e-9, "force error {ef}");
    assert!(em < 5e-9, "moment error {em}");
    let mut extra: Vec<&str> = wheel.to_vec();
    extra.push("prestress.nonlinear=false");
    let (ef, _) = check(Variant::NoCavity, &extra, false, false);
    assert!(ef < 5e-9, "force error {ef}");
}
