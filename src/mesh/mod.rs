//! Mesh parts: the treadband ring, the wheel and the air cavity, each numbering its own nodes
//! from zero. The model assembly offsets them into one global structural numbering (ring first,
//! then wheel) and one acoustic numbering.

use std::collections::BTreeMap;

use crate::geometry::Vec3;

pub mod cavity;
pub mod gmsh;
pub mod hex;
pub mod ring;
pub mod sidewall;
pub mod wheel;

pub use hex::{HexFace, HexMesh};

/// A 4-node shell element of a [`ShellMesh`].
///
/// ```text
///   3 ---- 2      local r runs 0 -> 1, s runs 0 -> 3;
///   |      |      the shell normal is (x1 - x0) x (x3 - x0), so nodes
///   0 ---- 1      are ordered anticlockwise seen from the normal's side.
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellQuad {
    /// Node numbers (within the part).
    pub nodes: [usize; 4],
    /// Shell thickness (m).
    pub thickness: f64,
    /// Index into the part's material list.
    pub material: usize,
}

/// An isotropic linear-elastic shell material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellMaterial {
    /// Young's (storage) modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density (kg/m3).
    pub density: f64,
}

/// A mesh of 4-node shell elements with named node sets.
#[derive(Debug, Clone, Default)]
pub struct ShellMesh {
    /// Node coordinates (m), global frame.
    pub nodes: Vec<Vec3>,
    /// Elements.
    pub elements: Vec<ShellQuad>,
    /// Materials referenced by `ShellQuad::material`.
    pub materials: Vec<ShellMaterial>,
    /// Named node sets (e.g. `"edge_left"`, `"clamp"`, `"bead_seat_right"`).
    pub node_sets: BTreeMap<String, Vec<usize>>,
}

impl ShellMesh {
    /// Nodes of the named set, or an empty slice.
    pub fn node_set(&self, name: &str) -> &[usize] {
        self.node_sets.get(name).map(Vec::as_slice).unwrap_or(&[])
    }
}
