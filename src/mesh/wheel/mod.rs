//! The flexible steel wheel (Section 3.1 of the paper): a parametric 16 in steel wheel of
//! 4-node shells, built by revolving its meridian profile ([`profile`], [`revolve`]), or a
//! user's own shell mesh read from Gmsh ([`crate::mesh::gmsh`]).
//!
//! The rim is centred on `y = 0` (like the treadband ring, whose edges are at `y = +-b/2`), the
//! disk sits at the configured offset and is joined to the rim's well floor by shared nodes
//! along the junction (weld) line: a fold that the shell element's directors handle.
//!
//! Named node sets: [`CLAMP`] (the hub mounting face, fixed at the spindle),
//! [`BEAD_SEAT_Y_NEG`] and [`BEAD_SEAT_Y_POS`] (one ring of rim nodes each, where the sidewall
//! spring-dashpots attach), [`RIM`] (all rim nodes, for mode identification) and
//! [`JUNCTION`]. The rim elements between the bead seats, [`WheelMesh::wetted_elements`], carry
//! the inflation pressure and couple to the air cavity; their normals point away from the
//! cavity (see [`revolve`]).

pub mod profile;
pub mod revolve;

use std::f64::consts::TAU;

use serde::Serialize;

use crate::config::Wheel;
use crate::geometry::{cross, norm, sub, Vec3};
use crate::mesh::ShellMesh;
pub use profile::{Point2, Region, WheelGeometryError, WheelProfile};
pub use revolve::{MeridianElement, MeridianMesh};

/// Node set of the clamped hub mounting face.
pub const CLAMP: &str = "clamp";
/// Node set of the bead seat ring on the `-y` side.
pub const BEAD_SEAT_Y_NEG: &str = "bead_seat_y_neg";
/// Node set of the bead seat ring on the `+y` side.
pub const BEAD_SEAT_Y_POS: &str = "bead_seat_y_pos";
/// Node set of all rim nodes.
pub const RIM: &str = "rim";
/// Node set of the disk-rim junction (weld) ring.
pub const JUNCTION: &str = "junction";

/// The rim's outer profile between the bead seats, for the cavity mesh generator: stations
/// ordered by increasing `y`, from the `-y` bead seat centre to the `+y` one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RimCavityProfile {
    /// Mid-surface stations `(r, y)` (m): the wheel mesh's node stations, so a cavity mesh
    /// that uses them (and the wheel's circumferential count) is conforming with the rim.
    pub mid_surface: Vec<Point2>,
    /// The wetted (tyre-side) surface: each station moved half the local plate thickness
    /// against the shell normal, i.e. towards the cavity (m).
    pub wetted_surface: Vec<Point2>,
    /// Plate thickness at each station (m): the larger of the adjacent elements'.
    pub thickness: Vec<f64>,
}

/// The wheel mesh with its bookkeeping.
#[derive(Debug, Clone)]
pub struct WheelMesh {
    /// The shell mesh (nodes numbered from zero, with the named node sets).
    pub shell: ShellMesh,
    /// Region of each element.
    pub regions: Vec<Region>,
    /// Rim elements between the bead seats: the surface wetted by the air cavity. Their
    /// normals point away from the cavity.
    pub wetted_elements: Vec<usize>,
    /// The discretized profile (absent for an imported mesh).
    pub meridian: Option<MeridianMesh>,
    /// Circumferential stations (0 for an imported mesh).
    pub circumferential_elements: usize,
    /// The rim's profile for the cavity mesher (absent for an imported mesh).
    pub cavity_profile: Option<RimCavityProfile>,
}

/// Builds the parametric wheel of `w` (the built-in geometry of `[wheel]`).
pub fn build_wheel(w: &Wheel) -> Result<WheelMesh, WheelGeometryError> {
    let profile = WheelProfile::new(w)?;
    let mm = MeridianMesh::new(&profile, w.mesh.meridional_element_size);
    let n_c = w.mesh.circumferential_elements;
    let (mut shell, regions) = revolve::revolve(w, &mm, n_c);
    let np = mm.nodes.len();
    let ring = |k: usize| (0..n_c).map(move |i| i * np + k);
    shell.node_sets.insert(
        CLAMP.into(),
        (0..n_c)
            .flat_map(|i| mm.clamp.iter().map(move |&k| i * np + k))
            .collect(),
    );
    shell
        .node_sets
        .insert(BEAD_SEAT_Y_NEG.into(), ring(mm.bead_seat_neg).collect());
    shell
        .node_sets
        .insert(BEAD_SEAT_Y_POS.into(), ring(mm.bead_seat_pos).collect());
    shell
        .node_sets
        .insert(JUNCTION.into(), ring(mm.junction).collect());
    shell.node_sets.insert(
        RIM.into(),
        (0..n_c)
            .flat_map(|i| (0..mm.rim_nodes).map(move |k| i * np + k))
            .collect(),
    );
    // wetted: rim meridian elements between the bead seat stations
    let (k0, k1) = (mm.bead_seat_pos, mm.bead_seat_neg);
    let ne = mm.elements.len();
    let wetted_meridian: Vec<usize> = mm
        .elements
        .iter()
        .enumerate()
        .filter(|(_, e)| {
            e.region.is_rim()
                && e.nodes
                    .iter()
                    .all(|&k| k >= k0 && k <= k1 && k < mm.rim_nodes)
        })
        .map(|(j, _)| j)
        .collect();
    let wetted_elements = (0..n_c)
        .flat_map(|i| wetted_meridian.iter().map(move |&j| i * ne + j))
        .collect();
    let cavity_profile = Some(cavity_profile(w, &mm));
    Ok(WheelMesh {
        shell,
        regions,
        wetted_elements,
        meridian: Some(mm),
        circumferential_elements: n_c,
        cavity_profile,
    })
}

fn cavity_profile(w: &Wheel, mm: &MeridianMesh) -> RimCavityProfile {
    let (k0, k1) = (mm.bead_seat_pos, mm.bead_seat_neg);
    let mut mid = Vec::new();
    let mut wet = Vec::new();
    let mut thick = Vec::new();
    for k in (k0..=k1).rev() {
        // adjacent rim elements: k-1 -> k and k -> k+1 (rim chain elements are numbered
        // like their start station)
        let mut n = [0.0, 0.0];
        let mut t: f64 = 0.0;
        for (j, e) in mm.elements.iter().enumerate() {
            if e.region.is_rim() && e.nodes.contains(&k) {
                let (tan, _) = mm.tangent(j);
                n[0] += tan[1];
                n[1] -= tan[0];
                t = t.max(revolve::region_section(w, e.region).0);
            }
        }
        let l = n[0].hypot(n[1]);
        let n = [n[0] / l, n[1] / l];
        let p = mm.nodes[k];
        mid.push(p);
        wet.push([p[0] - 0.5 * t * n[0], p[1] - 0.5 * t * n[1]]);
        thick.push(t);
    }
    RimCavityProfile {
        mid_surface: mid,
        wetted_surface: wet,
        thickness: thick,
    }
}

/// Area of a bilinear quad (2 x 2 Gauss rule on `|x_xi x x_eta|`).
pub fn quad_area(x: &[Vec3; 4]) -> f64 {
    let g = 1.0 / 3f64.sqrt();
    let mut a = 0.0;
    for xi in [-g, g] {
        for eta in [-g, g] {
            let mut dxi = [0.0; 3];
            let mut deta = [0.0; 3];
            let dn_dxi = [-(1.0 - eta), 1.0 - eta, 1.0 + eta, -(1.0 + eta)];
            let dn_deta = [-(1.0 - xi), -(1.0 + xi), 1.0 + xi, 1.0 - xi];
            for k in 0..4 {
                for c in 0..3 {
                    dxi[c] += 0.25 * dn_dxi[k] * x[k][c];
                    deta[c] += 0.25 * dn_deta[k] * x[k][c];
                }
            }
            a += norm(cross(dxi, deta));
        }
    }
    a
}

/// Total mass `sum rho t A` of a shell mesh (kg).
pub fn shell_mass(mesh: &ShellMesh) -> f64 {
    mesh.elements
        .iter()
        .map(|e| {
            let x = e.nodes.map(|n| mesh.nodes[n]);
            mesh.materials[e.material].density * e.thickness * quad_area(&x)
        })
        .sum()
}

/// Exact mass of the wheel described by a profile (kg): Pappus' theorem on every piece,
/// `m = rho t 2 pi integral r ds`, with arcs integrated exactly (the limit the mesh mass
/// converges to).
pub fn profile_mass(w: &Wheel, profile: &WheelProfile) -> f64 {
    let materials = revolve::wheel_materials(w);
    let mut m = 0.0;
    for t in profile.rim.iter().chain(profile.disk.iter()) {
        let (thk, mat) = revolve::region_section(w, t.region);
        let rho = materials[mat].density;
        // integral of r ds
        let ir = match t.piece {
            profile::Piece::Line { a, b } => 0.5 * (a[0] + b[0]) * t.piece.length(),
            profile::Piece::Arc {
                centre,
                radius,
                start,
                sweep,
            } => {
                // r = c_r + R cos(phi), ds = R |dphi|
                radius
                    * (centre[0] * sweep + radius * ((start + sweep).sin() - start.sin()))
                    * sweep.signum()
            }
        };
        m += rho * thk * TAU * ir;
    }
    m
}

/// Element quality of a quad shell mesh.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeshQuality {
    /// Smallest element area (m2).
    pub min_area: f64,
    /// Largest ratio of the longest to the shortest edge.
    pub max_aspect_ratio: f64,
    /// Largest warp: distance of node 3 from the plane of nodes 0, 1, 2, over the mean edge.
    pub max_warp: f64,
    /// Smallest ratio of the smallest to the largest corner cross product (1 for a
    /// parallelogram; <= 0 for a folded or degenerate quad).
    pub min_corner_ratio: f64,
}

/// Quality measures of every quad of `mesh`.
pub fn mesh_quality(mesh: &ShellMesh) -> MeshQuality {
    let mut q = MeshQuality {
        min_area: f64::INFINITY,
        max_aspect_ratio: 0.0,
        max_warp: 0.0,
        min_corner_ratio: f64::INFINITY,
    };
    for e in &mesh.elements {
        let x = e.nodes.map(|n| mesh.nodes[n]);
        q.min_area = q.min_area.min(quad_area(&x));
        let edges: Vec<f64> = (0..4).map(|k| norm(sub(x[(k + 1) % 4], x[k]))).collect();
        let lmax = edges.iter().cloned().fold(0.0, f64::max);
        let lmin = edges.iter().cloned().fold(f64::INFINITY, f64::min);
        q.max_aspect_ratio = q.max_aspect_ratio.max(lmax / lmin);
        let n = cross(sub(x[1], x[0]), sub(x[3], x[0]));
        // corner cross products projected on the element normal
        let nn = {
            let d1 = sub(x[2], x[0]);
            let d2 = sub(x[3], x[1]);
            let c = cross(d1, d2);
            let l = norm(c);
            [c[0] / l, c[1] / l, c[2] / l]
        };
        let mut cmin = f64::INFINITY;
        let mut cmax: f64 = 0.0;
        for k in 0..4 {
            let a = sub(x[(k + 1) % 4], x[k]);
            let b = sub(x[(k + 3) % 4], x[k]);
            let c = cross(a, b);
            let v = c[0] * nn[0] + c[1] * nn[1] + c[2] * nn[2];
            cmin = cmin.min(v);
            cmax = cmax.max(v.abs());
        }
        q.min_corner_ratio = q.min_corner_ratio.min(cmin / cmax);
        let ln = norm(n);
        let d = sub(x[2], x[0]);
        let warp = (d[0] * n[0] + d[1] * n[1] + d[2] * n[2]).abs() / ln;
        q.max_warp = q.max_warp.max(warp / (0.25 * edges.iter().sum::<f64>()));
    }
    q
}

impl From<WheelGeometryError> for crate::Error {
    fn from(e: WheelGeometryError) -> Self {
        crate::Error::Input(e.to_string())
    }
}

/// The axisymmetric (Fourier harmonic) model of the same profile, for the independent
/// semi-analytical solution ([`crate::analytical::shell_of_revolution`]), clamped at the
/// mounting face.
pub fn revolution_shell(
    w: &Wheel,
    mm: &MeridianMesh,
) -> crate::analytical::shell_of_revolution::RevolutionShell {
    crate::analytical::shell_of_revolution::RevolutionShell {
        nodes: mm.nodes.clone(),
        elements: mm
            .elements
            .iter()
            .map(|e| {
                let (t, mat) = revolve::region_section(w, e.region);
                (e.nodes, t, mat)
            })
            .collect(),
        materials: revolve::wheel_materials(w),
        clamped: mm.clamp.clone(),
        fixed_dofs: vec![],
    }
}

/// The clamped wheel's four modes of Table 2 by the harmonic model (Hz) and its mesh mass
/// (kg): `[1st bending (lowest n = 2), pitch (lowest n = 1), axial (lowest n = 0 whose rim
/// motion is mainly axial), 2nd bending (lowest n = 3)]`.
pub fn harmonic_table2(w: &Wheel) -> Result<([f64; 4], f64), crate::Error> {
    let mesh = build_wheel(w)?;
    let mm = mesh.meridian.as_ref().expect("built-in mesh");
    let rs = revolution_shell(w, mm);
    let lowest = |n: usize| -> Result<f64, crate::Error> {
        let modes = rs.modes(n, 4, 0.0).map_err(crate::Error::Solve)?;
        let pick = modes.iter().find(|m| {
            if n != 0 {
                return true;
            }
            // rim axial dominates: U_y vs U_theta on rim stations
            let (mut ax, mut tor) = (0.0, 0.0);
            for k in 0..mm.rim_nodes {
                ax += m.shape[k][1].powi(2);
                tor += m.shape[k][3].powi(2);
            }
            ax > tor
        });
        pick.map(|m| m.frequency_hz)
            .ok_or_else(|| crate::Error::Solve(format!("no mode found at n = {n}")))
    };
    Ok((
        [lowest(2)?, lowest(1)?, lowest(0)?, lowest(3)?],
        shell_mass(&mesh.shell),
    ))
}

/// The wheel mesh of `[wheel]`: the built-in parametric wheel, or the imported Gmsh mesh when
/// `[wheel.import]` is given.
pub fn wheel_mesh_from_config(w: &Wheel) -> Result<WheelMesh, crate::Error> {
    match &w.import {
        None => Ok(build_wheel(w)?),
        Some(imp) => Ok(crate::mesh::gmsh::import_wheel(w, imp)?),
    }
}
