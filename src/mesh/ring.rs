//! Structured mesh of the treadband ring: a closed cylinder of 4-node shells at the mid-surface
//! radius `R = R_out - h/2` (Section 3.2 of the paper: 90 x 12 elements by default).
//!
//! ```text
//!   y = +b/2  ── edge_y_pos ──────────────
//!             |      |      |      |          node (i, j) = i * (n_axial + 1) + j
//!             |  e   |      |      |          i: circumferential station 0..n_circ (closed)
//!   y = -b/2  ── edge_y_neg ──────────────    j: axial station 0..=n_axial
//!             theta = 0 -> increasing theta
//! ```
//!
//! Element nodes run (i, j), (i+1, j), (i+1, j+1), (i, j+1), so the shell normal
//! `e_theta x e_y = e_r` points radially outwards.

use super::{ShellMaterial, ShellMesh, ShellQuad};
use crate::geometry;

/// Geometry and discretization of the ring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingMeshParams {
    /// Mid-surface radius R (m).
    pub radius: f64,
    /// Width b (m).
    pub width: f64,
    /// Thickness h (m).
    pub thickness: f64,
    /// Elements around the circumference.
    pub circumferential_elements: usize,
    /// Elements across the width.
    pub axial_elements: usize,
    /// Material.
    pub material: ShellMaterial,
}

/// Name of the node set of the edge at `y = -b/2`.
pub const EDGE_Y_NEG: &str = "edge_y_neg";
/// Name of the node set of the edge at `y = +b/2`.
pub const EDGE_Y_POS: &str = "edge_y_pos";

/// Node number of circumferential station `i` (taken modulo the count) and axial station `j`.
#[inline]
pub fn ring_node(p: &RingMeshParams, i: usize, j: usize) -> usize {
    (i % p.circumferential_elements) * (p.axial_elements + 1) + j
}

/// Builds the ring mesh.
pub fn ring_mesh(p: &RingMeshParams) -> ShellMesh {
    let nc = p.circumferential_elements;
    let na = p.axial_elements;
    let mut nodes = Vec::with_capacity(nc * (na + 1));
    for i in 0..nc {
        let theta = std::f64::consts::TAU * i as f64 / nc as f64;
        for j in 0..=na {
            let y = -0.5 * p.width + p.width * j as f64 / na as f64;
            nodes.push(geometry::point(p.radius, theta, y));
        }
    }
    let mut elements = Vec::with_capacity(nc * na);
    for i in 0..nc {
        for j in 0..na {
            elements.push(ShellQuad {
                nodes: [
                    ring_node(p, i, j),
                    ring_node(p, i + 1, j),
                    ring_node(p, i + 1, j + 1),
                    ring_node(p, i, j + 1),
                ],
                thickness: p.thickness,
                material: 0,
            });
        }
    }
    let mut mesh = ShellMesh {
        nodes,
        elements,
        materials: vec![p.material],
        ..Default::default()
    };
    mesh.node_sets.insert(
        EDGE_Y_NEG.to_string(),
        (0..nc).map(|i| ring_node(p, i, 0)).collect(),
    );
    mesh.node_sets.insert(
        EDGE_Y_POS.to_string(),
        (0..nc).map(|i| ring_node(p, i, na)).collect(),
    );
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> RingMeshParams {
        RingMeshParams {
            radius: 0.30895,
            width: 0.185,
            thickness: 0.0141,
            circumferential_elements: 90,
            axial_elements: 12,
            material: ShellMaterial {
                youngs_modulus: 4.5e8,
                poisson_ratio: 0.45,
                density: 1452.0,
            },
        }
    }

    #[test]
    fn ring_mesh_has_the_right_counts_and_outward_normals() {
        let p = params();
        let m = ring_mesh(&p);
        assert_eq!(m.nodes.len(), 90 * 13);
        assert_eq!(m.elements.len(), 90 * 12);
        assert_eq!(m.node_set(EDGE_Y_NEG).len(), 90);
        for e in &m.elements {
            let x: Vec<_> = e.nodes.iter().map(|&n| m.nodes[n]).collect();
            let n = crate::geometry::cross(
                crate::geometry::sub(x[1], x[0]),
                crate::geometry::sub(x[3], x[0]),
            );
            let c = [(x[0][0] + x[2][0]) / 2.0, 0.0, (x[0][2] + x[2][2]) / 2.0];
            assert!(
                n[0] * c[0] + n[2] * c[2] > 0.0,
                "normal must point outwards"
            );
        }
    }
}
