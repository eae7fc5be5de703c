//! The membrane sidewall's own wall modes against the taut-string closed form of the inflation
//! tension (issue 12; `analytical::sidewall_membrane::meridional_string_frequency`).
//!
//! **The closed form.** A string of tension `T` and mass per length `mu` held at both ends
//! vibrates at `f_k = k / (2 L) sqrt(T / mu)` (Rao, *Mechanical Vibrations*, 5th ed., Sec.
//! 8.2). A strip of the inflated wall, one metre wide around the circumference, is such a
//! string: its meridional tension is Eq. 27 of the paper, `T_s = p h_s / (2 sin(theta_s / 2))
//! = p R_s` (the plane pressurized membrane arc of ref. [35]), its mass per length the wall's
//! mass per area `mu = rho t` (issue 12 item 1: `WALL_DENSITY x WALL_GAUGE` = 5.75 kg/m2).
//!
//! **Where it is the right limit**, and how the model is put there:
//! - *Plane strain* (Eq. 27 is a plane membrane): the wall's radius `r` large against its
//!   meridian, `L / r` = 0.1 (a 1 m tyre with a 0.1 m radial chord), so the hoop curvature
//!   and the variation of `r N_phi` along the wall (membrane of revolution, Timoshenko &
//!   Woinowsky-Krieger Sec. 103) are small; the hoop is rubber (`N_theta ~ 0`).
//! - *Ends held*: the beads are clamped (`ring-only`), the ring is 1e4 times denser than the
//!   treadband and 100 times stiffer (its own modes lie below 100 Hz, it does not move at the
//!   wall-mode frequencies).
//! - *Extensibility negligible*: `E_m t / T_s` = 1.3e3. Then the single half-wave `k = 1`,
//!   which changes the curved arc's length, is pushed far up (the inextensible arch,
//!   Timoshenko, Young & Weaver, Sec. 5.13), and the lowest normal wall mode is the
//!   two-half-wave one, `k = 2`, whose normal displacement `sin(2 pi s / L)` leaves the
//!   length unchanged. For an inextensible circular arc of angle `theta_s` under the follower
//!   pressure its frequency is `f_2 sqrt(1 - (theta_s / 2 pi)^2)` (the second variation
//!   `T int w'^2 - p int w^2 / R_s` of `T L - p A` with `T = p R_s`: 0.5 % below `f_2` at
//!   `theta_s` = 0.6 rad), so the string's `f_2` is the limit as `theta_s / (2 pi)` -> 0; the
//!   correction is within the tolerance here and is reported.
//! - *Bending negligible*: `D (2 pi / L)^2 / T_s` = 4e-3 with the default rubber `E_b` (a
//!   0.2 % rise of the frequency).
//! - `n = 0`: the `n = 0` harmonic of the cyclic model (one sector, the wall's meridian).
//!
//! The tension is taken, as Eq. 27 says, on the *inflated* arc: the circle through the
//! inflated bead, mid-meridian and ring-edge nodes (the ring expands, the meridian stretches
//! by `T / (E_m t)`, and an inextensible shallow arc's tension is sensitive to its chord).

mod common;

use faer::Mat;
use tyrering::analytical::sidewall_mass::{WALL_DENSITY, WALL_GAUGE};
use tyrering::analytical::sidewall_membrane::meridional_string_frequency;
use tyrering::assembly::DofKind;
use tyrering::config::Config;
use tyrering::model::matrices::SystemMatrices;
use tyrering::model::sector::CyclicOperators;
use tyrering::model::structural::StructuralModel;
use tyrering::model::Variant;

/// The plane-strain wall: a 1 m ring (mid-surface), beads at r = 0.9 m straight below the
/// ring edges (`|y|` = 82.5 mm), widest at `|y|` = 90.055 mm (an arc of 0.600 rad).
const PLANE_WALL: &[&str] = &[
    "sidewall.model=membrane",
    "tyre.outer_radius=1.00705",
    "treadband.width=0.165",
    "cavity.rim_profile=[[-0.0825,0.9],[0.0825,0.9]]",
    // the ring held: 1e4 x the density, 100 x the modulus of the treadband
    "treadband.density=1.452e7",
    "treadband.storage_modulus=4.5e10",
    // an inextensible meridian
    "sidewall.membrane.meridional_modulus=1e10",
    // the whole sidewall mass on the walls (no beads): about 5.75 kg/m2 (set below exactly)
    "sidewall.bead_mass=0",
    "mesh.circumferential_elements=90",
];

struct WallModes {
    /// Normal (in the meridian plane) wall modes of `n = 0` near `f_2` (Hz).
    normal: Vec<f64>,
    /// Eq. 27 on the inflated arc, p R_s (N/m).
    tension: f64,
    /// The wall's mass per area (kg/m2).
    mass_per_area: f64,
    /// The inflated arc's length (m) and angle (rad).
    length: f64,
    angle: f64,
}

fn circumradius(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    let d = |p: [f64; 2], q: [f64; 2]| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)).sqrt();
    let (ab, bc, ca) = (d(a, b), d(b, c), d(c, a));
    let cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    ab * bc * ca / (2.0 * cross.abs())
}

fn wall_modes(meridional_elements: usize, section_width: f64) -> WallModes {
    let mut o: Vec<String> = PLANE_WALL.iter().map(|s| s.to_string()).collect();
    o.push(format!("mesh.sidewall_elements={meridional_elements}"));
    o.push(format!("cavity.section_width={section_width}"));
    // mu = WALL_DENSITY x WALL_GAUGE on the arc's surface of revolution (Pappus: the arc is
    // symmetric about r = 0.95 m), 2 walls: m = mu 2 (2 pi 0.95) L
    let (c, s) = (0.1f64, section_width / 2.0 - 0.0825);
    let rs = (c * c / 4.0 + s * s) / (2.0 * s);
    let arc = rs * 2.0 * (c / (2.0 * rs)).asin();
    let mass = WALL_DENSITY * WALL_GAUGE * 2.0 * std::f64::consts::TAU * 0.95 * arc;
    o.push(format!("sidewall.mass={mass}"));
    let config = Config::load(None, &o).expect("valid overrides");
    let structure = StructuralModel::build(&config, Variant::RingOnly).expect("model");
    let sym = tyrering::solve::cyclic::detect(&structure, &[], &[90]).expect("periodic");
    let sector = structure.sector_model(&sym);
    let cp = tyrering::solve::cyclic::inflate(&structure, &sector, &sym, true, true, 2)
        .expect("inflated");
    let matrices = SystemMatrices {
        tangent: cp.tangent.clone(),
        mass: sector.mass(),
        damping: sector.damping(),
        hysteretic: cp.prestate.hysteretic_stiffness(&sector),
        cavity: None,
        gyroscopic: None,
    };
    let h0 = CyclicOperators::new(&sym, &matrices, cp.rows).harmonic(0);
    let k = h0.tangent.to_dense();
    let k = Mat::from_fn(k.nrows(), k.ncols(), |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let m = h0.mass.to_dense();
    let rows = sym.master_structural_equations();
    assert_eq!(rows.len(), k.nrows());

    // the wall part, its mass per area, its master meridian (y < 0) inflated
    let wall = structure
        .parts
        .iter()
        .find(|p| p.name == "sidewall")
        .expect("membrane part");
    let mass_per_area = wall.mesh.materials[0].density * wall.mesh.elements[0].thickness;
    let is_wall = |node: usize| node >= wall.offset && node < wall.offset + wall.mesh.nodes.len();
    let x0 = structure.node_positions();
    // the master meridian's interior nodes (its ring-edge row shares the ring edge node's
    // equations, its bead row is clamped at (-0.0825, 0.9))
    let mut meridian: Vec<(f64, [f64; 2])> = Vec::new();
    let mut edge = None;
    let mut seen = std::collections::BTreeSet::new();
    for &eq in rows {
        if let DofKind::Structural { node, .. } = structure.dofmap.kinds()[eq] {
            let ring_edge = !is_wall(node) && (x0[node][1] + 0.0825).abs() < 1e-9;
            if ((is_wall(node) && x0[node][1] < 0.0) || ring_edge) && seen.insert(node) {
                let u = structure.translation(&cp.prestate.displacement, node);
                let x = [x0[node][0] + u[0], x0[node][1] + u[1], x0[node][2] + u[2]];
                let inflated = [x[1], (x[0] * x[0] + x[2] * x[2]).sqrt()];
                if ring_edge {
                    edge = Some(inflated);
                } else {
                    let r0 = (x0[node][0].powi(2) + x0[node][2].powi(2)).sqrt();
                    meridian.push((r0, inflated));
                }
            }
        }
    }
    meridian.sort_by(|a, b| a.0.total_cmp(&b.0));
    assert_eq!(meridian.len(), meridional_elements - 1);
    let bead = [-0.0825, 0.9];
    let edge = edge.expect("the ring edge node of the master sector");
    let middle = meridian[meridional_elements / 2 - 1].1;
    let radius = circumradius(bead, middle, edge);
    let chord = ((edge[0] - bead[0]).powi(2) + (edge[1] - bead[1]).powi(2)).sqrt();
    let angle = 2.0 * (chord / (2.0 * radius)).asin();
    let tension = config.tyre.inflation_pressure * radius;
    let length = radius * angle;
    let f2 = meridional_string_frequency(tension, mass_per_area, length, 2);

    let (values, vectors) = common::dense_eigen(&k, &m, -1e3, k.nrows());
    let mut normal = Vec::new();
    for (c, &lambda) in values.iter().enumerate() {
        let f = lambda.max(0.0).sqrt() / std::f64::consts::TAU;
        if !(0.85 * f2..1.15 * f2).contains(&f) {
            continue;
        }
        // displacement of the wall nodes: in the meridian plane (y, r) against around
        let (mut plane, mut around, mut ring) = (0.0, 0.0, 0.0);
        for (i, &eq) in rows.iter().enumerate() {
            let DofKind::Structural { node, component } = structure.dofmap.kinds()[eq] else {
                continue;
            };
            if component > 2 {
                continue;
            }
            let x = x0[node];
            let r = (x[0] * x[0] + x[2] * x[2]).sqrt();
            let v = vectors[(i, c)];
            let (e_r, e_t) = match component {
                0 => (x[0] / r, -x[2] / r),
                1 => (0.0, 0.0),
                _ => (x[2] / r, x[0] / r),
            };
            if is_wall(node) {
                let yy = if component == 1 { v * v } else { 0.0 };
                plane += yy + (v * e_r).powi(2);
                around += (v * e_t).powi(2);
            } else {
                ring += v * v;
            }
        }
        let total = plane + around + ring;
        eprintln!(
            "  n = 0 mode {f:9.3} Hz: wall in-plane {:.4}, around {:.4}, ring {:.1e}",
            plane / total,
            around / total,
            ring / total
        );
        // a wall mode: in the meridian plane, the (1e4 times heavier) ring at rest
        if plane / total > 0.9 && ring / total < 1e-5 {
            normal.push(f);
        }
    }
    eprintln!(
        "{meridional_elements} elements: inflated arc R_s = {radius:.5} m, theta_s = {angle:.5} rad, L = {length:.5} m; T_s = {tension:.1} N/m, mu = {mass_per_area:.4} kg/m2, f_2 = {f2:.3} Hz; normal wall modes {normal:?}"
    );
    WallModes {
        normal,
        tension,
        mass_per_area,
        length,
        angle,
    }
}

/// The inextensible circular arc's `k = 2` frequency against the string's `f_2`: the Rayleigh
/// quotient of `w = sin(2 pi s / L)` with the tangential motion `v' = -w / R_s` it drags
/// along (local inextensibility, `v(0) = v(L) = 0`) and the follower pressure's
/// `-p int w^2 / R_s` (module docs): `sqrt((1 - a^2) / (1 + 3 a^2))`, `a = theta_s / (2 pi)`.
/// 1 as `theta_s -> 0`, the string.
fn arch_factor(angle: f64) -> f64 {
    let a2 = (angle / std::f64::consts::TAU).powi(2);
    ((1.0 - a2) / (1.0 + 3.0 * a2)).sqrt()
}

/// (string error of the Richardson limit, angle) of one wall, with the convergence checks.
fn converge(section_width: f64) -> (f64, f64) {
    let meshes = [4, 8, 16];
    let runs: Vec<WallModes> = meshes
        .iter()
        .map(|&n| wall_modes(n, section_width))
        .collect();
    for w in &runs {
        // item 1's wall: 1150 kg/m3 x 5 mm, within the faceting of the mesh (measured 1.7e-3
        // on 4 elements, 8.5e-4 on 16)
        assert!(
            (w.mass_per_area / (WALL_DENSITY * WALL_GAUGE) - 1.0).abs() < 3e-3,
            "{}",
            w.mass_per_area
        );
        // two walls, each with its k = 2 mode (in phase and out of phase through the ring)
        assert_eq!(w.normal.len(), 2, "{:?}", w.normal);
    }
    let fine = &runs[2];
    let f2 = meridional_string_frequency(fine.tension, fine.mass_per_area, fine.length, 2);
    let arch = f2 * arch_factor(fine.angle);
    let f: Vec<f64> = runs.iter().map(|w| w.normal[0]).collect();
    let order = ((f[0] - f[1]) / (f[1] - f[2])).abs().log2();
    let limit = f[2] + (f[2] - f[1]) / (2f64.powf(order) - 1.0);
    eprintln!(
        "W = {section_width}: k = 2 {f:?} Hz on 4/8/16 elements, observed order {order:.2}, Richardson limit {limit:.3} Hz; string f_2 = {f2:.3} Hz ({:+.3} %), inextensible arch {arch:.3} Hz ({:+.3} %), theta_s = {:.4}",
        100.0 * (limit / f2 - 1.0),
        100.0 * (limit / arch - 1.0),
        fine.angle
    );
    // monotone convergence at a rate near the bilinear element's 2 (from below here: the
    // geometric and pressure stiffness are not positive)
    assert!((f[1] - f[0]) * (f[2] - f[1]) > 0.0, "{f:?}");
    assert!((1.5..3.5).contains(&order), "{order}");
    // the limit against the arch's closed form, closer to it than to the bare string
    assert!((limit / arch - 1.0).abs() < 1.5e-2, "{limit} vs {arch}");
    assert!((limit / arch - 1.0).abs() < (limit / f2 - 1.0).abs());
    (limit / f2 - 1.0, fine.angle)
}

#[test]
fn normal_wall_modes_converge_to_the_string_of_the_inflation_tension() {
    // two walls, the arc of 0.60 and of 0.30 rad on the reference geometry (0.683 and 0.512
    // rad inflated: the walls pull the ring edges in). Measured: Richardson limits 729.15 and
    // 852.19 Hz (order 2.07, 2.08, from below), +0.54 % and +0.17 % from the arch's closed
    // form, -1.78 % and -1.14 % from the string's f_2 (the arch factor says -2.31 % and
    // -1.31 %)
    let (deep, deep_angle) = converge(0.18011);
    let (flat, flat_angle) = converge(0.172506);
    eprintln!(
        "string error {:+.3} % at theta_s = {deep_angle:.3}, {:+.3} % at {flat_angle:.3}",
        100.0 * deep,
        100.0 * flat
    );
    // towards the string as the arc flattens: the error falls with theta_s^2
    let expected = (deep_angle / flat_angle).powi(2);
    assert!(
        deep.abs() / flat.abs() > 0.5 * expected,
        "{deep} vs {flat} (theta^2 ratio {expected})"
    );
    assert!(flat.abs() < 2e-2, "{flat}");
}
