//! Mesh of the two membrane sidewalls (`sidewall.model = "membrane"`): each a shell of
//! revolution of 4-node shells on the circular arc of Fig. 8 (Eqs. 26-27: radius `R_s`, angle
//! `theta_s`, [`SidewallArc`]) from the bead seat to the treadband ring's edge.
//!
//! ```text
//!   node (side, i, k) = side * n_c (m + 1) + i (m + 1) + k
//!   side 0: y < 0, side 1: y > 0;  i: circumferential station 0..n_c (closed, the ring's);
//!   k: meridional station 0 (bead) ..= m (ring edge), equal steps of the arc angle
//! ```
//!
//! The arc through the bead point `(|y_b|, r_b)` and the ring edge `(|y_r|, r_r)`, widest at
//! `|y| = W/2`, has the points `|y| = W/2 - R_s + R_s cos(phi)`, `r = r_c + R_s sin(phi)`
//! for `phi_bead <= phi <= phi_ring` ([`SidewallArc::through`]). The stations `i` are at
//! `theta = 2 pi i / n_c`, those of [`super::ring::ring_mesh`], so the ring-edge row coincides
//! with the ring's edge nodes and the model can share their DOFs.
//!
//! Element nodes run so that the normal `(x1 - x0) x (x3 - x0)` points away from the cavity
//! (outwards), as the ring's and the rim's do, and the element's first base vector `A_r` is
//! circumferential on both sides (the orthotropic wall law's axis 1).

use super::{ShellMaterial, ShellMesh, ShellQuad};
use crate::analytical::sidewall_mass::SidewallArc;
use crate::geometry::{self, Vec3};

/// Node set of the bead row (k = 0) of the `y < 0` sidewall.
pub const BEAD_Y_NEG: &str = "sidewall_bead_y_neg";
/// Node set of the bead row of the `y > 0` sidewall.
pub const BEAD_Y_POS: &str = "sidewall_bead_y_pos";
/// Node set of the ring-edge row (k = m) of the `y < 0` sidewall.
pub const RING_EDGE_Y_NEG: &str = "sidewall_ring_edge_y_neg";
/// Node set of the ring-edge row of the `y > 0` sidewall.
pub const RING_EDGE_Y_POS: &str = "sidewall_ring_edge_y_pos";

/// Geometry and discretization of the two sidewalls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SidewallMeshParams {
    /// Bead end `[|y|, r]` (m) of the `y < 0` and `y > 0` sidewall.
    pub bead: [[f64; 2]; 2],
    /// Ring-edge end `[|y|, r]` (m) of each sidewall.
    pub ring_edge: [[f64; 2]; 2],
    /// Half the section width W/2 (m): where the arcs are widest.
    pub half_width: f64,
    /// Elements around the circumference (the ring's).
    pub circumferential_elements: usize,
    /// Elements along each arc.
    pub meridional_elements: usize,
    /// Wall thickness (m).
    pub thickness: f64,
    /// Material (the isotropic bending law; the membrane law is the model's orthotropic one).
    pub material: ShellMaterial,
}

/// The two arcs of `p`, or which side has none.
pub fn sidewall_arcs(p: &SidewallMeshParams) -> Result<[SidewallArc; 2], String> {
    let arc = |side: usize| {
        SidewallArc::through(p.bead[side], p.ring_edge[side], p.half_width).ok_or_else(|| {
            format!(
                "no circular sidewall arc from the bead (|y| = {:.4} m, r = {:.4} m) to the ring edge (|y| = {:.4} m, r = {:.4} m) widest at |y| = W/2 = {:.4} m: the section width must exceed both ends' |y| and the ring edge must lie above the bead",
                p.bead[side][0], p.bead[side][1], p.ring_edge[side][0], p.ring_edge[side][1], p.half_width
            )
        })
    };
    Ok([arc(0)?, arc(1)?])
}

/// Node number of side `side`, station `i` (modulo the count), meridional station `k`.
#[inline]
pub fn sidewall_node(p: &SidewallMeshParams, side: usize, i: usize, k: usize) -> usize {
    let nc = p.circumferential_elements;
    let m = p.meridional_elements;
    side * nc * (m + 1) + (i % nc) * (m + 1) + k
}

/// Builds the two sidewall meshes as one part.
pub fn sidewall_mesh(p: &SidewallMeshParams) -> Result<ShellMesh, String> {
    let arcs = sidewall_arcs(p)?;
    let nc = p.circumferential_elements;
    let m = p.meridional_elements;
    let mut nodes: Vec<Vec3> = Vec::with_capacity(2 * nc * (m + 1));
    for (side, arc) in arcs.iter().enumerate() {
        let sign = if side == 0 { -1.0 } else { 1.0 };
        for i in 0..nc {
            let theta = std::f64::consts::TAU * i as f64 / nc as f64;
            for k in 0..=m {
                let (y_abs, r) = if k == 0 {
                    (p.bead[side][0], p.bead[side][1])
                } else if k == m {
                    (p.ring_edge[side][0], p.ring_edge[side][1])
                } else {
                    let phi = arc.phi_bead + arc.angle() * k as f64 / m as f64;
                    (
                        p.half_width - arc.radius + arc.radius * phi.cos(),
                        arc.r_at(phi),
                    )
                };
                nodes.push(geometry::point(r, theta, sign * y_abs));
            }
        }
    }
    let mut elements = Vec::with_capacity(2 * nc * m);
    for side in 0..2 {
        for i in 0..nc {
            for k in 0..m {
                let n = |di: usize, dk: usize| sidewall_node(p, side, i + di, k + dk);
                let q = if side == 0 {
                    [n(0, 0), n(1, 0), n(1, 1), n(0, 1)]
                } else {
                    [n(1, 0), n(0, 0), n(0, 1), n(1, 1)]
                };
                elements.push(ShellQuad {
                    nodes: q,
                    thickness: p.thickness,
                    material: 0,
                });
            }
        }
    }
    let mut mesh = ShellMesh {
        nodes,
        elements,
        materials: vec![p.material],
        ..Default::default()
    };
    for (name, side, k) in [
        (BEAD_Y_NEG, 0, 0),
        (BEAD_Y_POS, 1, 0),
        (RING_EDGE_Y_NEG, 0, m),
        (RING_EDGE_Y_POS, 1, m),
    ] {
        mesh.node_sets.insert(
            name.to_string(),
            (0..nc).map(|i| sidewall_node(p, side, i, k)).collect(),
        );
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> SidewallMeshParams {
        SidewallMeshParams {
            bead: [[0.08255, 0.2032]; 2],
            ring_edge: [[0.0925, 0.30895]; 2],
            half_width: 0.1025,
            circumferential_elements: 36,
            meridional_elements: 6,
            thickness: 0.005,
            material: ShellMaterial {
                youngs_modulus: 3e6,
                poisson_ratio: 0.45,
                density: 1150.0,
            },
        }
    }

    #[test]
    fn normals_point_away_from_the_cavity_and_nodes_lie_on_the_arc() {
        let p = params();
        let m = sidewall_mesh(&p).unwrap();
        assert_eq!(m.nodes.len(), 2 * 36 * 7);
        assert_eq!(m.elements.len(), 2 * 36 * 6);
        let arcs = sidewall_arcs(&p).unwrap();
        for e in &m.elements {
            let x: Vec<_> = e.nodes.iter().map(|&n| m.nodes[n]).collect();
            let a = geometry::sub(x[1], x[0]);
            let n = geometry::cross(a, geometry::sub(x[3], x[0]));
            // outwards: away from the arc's centre (|y| = W/2 - R_s, r = r_c)
            let c: Vec3 = [0, 1, 2].map(|k| x.iter().map(|p| p[k]).sum::<f64>() / 4.0);
            let side = usize::from(c[1] > 0.0);
            let sign = if side == 0 { -1.0 } else { 1.0 };
            let arc = arcs[side];
            let r = (c[0] * c[0] + c[2] * c[2]).sqrt();
            let theta = geometry::theta_of(&c);
            let centre =
                geometry::point(arc.centre_radius, theta, sign * (p.half_width - arc.radius));
            let out = [c[0] - centre[0], c[1] - centre[1], c[2] - centre[2]];
            assert!(geometry::dot(n, out) > 0.0, "inward normal at r = {r}");
            // A_r circumferential
            let et = geometry::circumferential(theta);
            assert!((geometry::dot(a, et) / geometry::norm(a)).abs() > 0.99);
        }
        for (k, x) in m.nodes.iter().enumerate() {
            let side = usize::from(x[1] > 0.0);
            let arc = arcs[side];
            let r = (x[0] * x[0] + x[2] * x[2]).sqrt();
            let dy = x[1].abs() - (p.half_width - arc.radius);
            let d = (dy * dy + (r - arc.centre_radius).powi(2)).sqrt();
            assert!((d - arc.radius).abs() < 1e-12, "node {k} off the arc");
        }
        assert_eq!(m.node_set(RING_EDGE_Y_POS).len(), 36);
    }
}
