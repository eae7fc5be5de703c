//! The air cavity of a variant (Section 3.4): the acoustic mesh, its matrices and the
//! structural–acoustic coupling to the ring (always) and to the rim (when the wheel is
//! flexible; a rigid rim is an acoustically rigid wall).
//!
//! Pressure equation `j` is cavity node `j`. The coupling `S` (structural equations x pressure
//! equations) enters the u–p system
//! `[M 0; S^T M_f] [u''; p''] + [K -S; 0 K_f] [u; p] = [f; 0]`
//! (see [`crate::assembly::coupling`] for the derivation and signs).

use faer::sparse::SparseColMat;

use super::structural::StructuralModel;
use crate::assembly::acoustic::assemble_acoustic;
use crate::assembly::coupling::{coupling_matrix, CouplingOptions};
use crate::assembly::DofMap;
use crate::config::Config;
use crate::element::acoustic_hex8::AcousticMaterial;
use crate::error::{Error, Result};
use crate::mesh::cavity::{cavity_mesh, section_for_model, ModelCavitySection};
use crate::mesh::HexMesh;

/// The cavity with its matrices.
#[derive(Debug, Clone)]
pub struct CavityModel {
    /// The acoustic mesh.
    pub mesh: HexMesh,
    /// Gas properties.
    pub material: AcousticMaterial,
    /// `K_f` (pressure equations).
    pub stiffness: SparseColMat<usize, f64>,
    /// `M_f`.
    pub mass: SparseColMat<usize, f64>,
    /// `S` (structural equations x pressure equations).
    pub coupling: SparseColMat<usize, f64>,
    /// Acoustic loss factor (hysteretic, on `K_f`).
    pub loss_factor: f64,
}

impl CavityModel {
    /// Number of pressure equations.
    pub fn n(&self) -> usize {
        self.mesh.nodes.len()
    }

    /// Builds the cavity of `config` coupled to the structural model's ring and, if the
    /// wheel is flexible, its rim.
    pub fn build(config: &Config, structure: &StructuralModel) -> Result<Self> {
        // the same cavity for every variant (Section 4.3: variants differ only in the
        // assumption they change): bounded by the built-in wheel's rim when there is one
        let ModelCavitySection {
            section,
            discretization,
            ..
        } = section_for_model(config)?;
        let mesh =
            cavity_mesh(&section, &discretization).map_err(|e| Error::Input(e.to_string()))?;
        let material = AcousticMaterial {
            bulk_modulus: config.cavity.bulk_modulus,
            density: config.cavity.density,
        };
        let nf = mesh.nodes.len();
        let fluid_dofs = DofMap::new(0, nf, std::iter::empty());
        let acoustic = assemble_acoustic(&mesh, &material, &fluid_dofs)
            .map_err(|e| Error::Input(e.to_string()))?;
        // one map with the structural equations first (identical to the structural model's,
        // pressures numbered after all structural raw DOFs) for the coupling
        let ns_nodes = structure.dofmap.structural_nodes();
        let constrained: Vec<usize> = (0..6 * ns_nodes)
            .filter(|&raw| structure.dofmap.equation(raw).is_none())
            .collect();
        let combined =
            DofMap::with_shared_nodes(ns_nodes, nf, constrained, &structure.dofmap.shared_pairs());
        let options = CouplingOptions::default();
        let mut wetted = vec![(
            "ring",
            mesh.face_set("ring").to_vec(),
            &structure.ring().mesh,
            structure.ring().offset,
        )];
        if let Some(w) = structure.parts.iter().find(|p| p.name == "wheel") {
            wetted.push(("rim", mesh.face_set("rim").to_vec(), &w.mesh, w.offset));
        }
        let ns = structure.n();
        let mut coupling: Option<SparseColMat<usize, f64>> = None;
        for (name, faces, shell, offset) in wetted {
            if faces.is_empty() {
                return Err(Error::Input(format!(
                    "the cavity mesh has no `{name}` faces to couple"
                )));
            }
            let c = coupling_matrix(&mesh, &faces, shell, offset, &combined, &options)
                .map_err(|e| Error::Input(format!("cavity coupling to the {name}: {e}")))?
                .to_sparse();
            if c.nrows() != ns || c.ncols() != nf {
                return Err(Error::Solve(format!(
                    "coupling to the {name} is {}x{}, expected {ns}x{nf}",
                    c.nrows(),
                    c.ncols()
                )));
            }
            coupling = Some(match coupling {
                None => c,
                Some(prev) => faer::sparse::ops::add(prev.as_ref(), c.as_ref())
                    .map_err(|e| Error::Solve(format!("sparse add: {e:?}")))?,
            });
        }
        Ok(CavityModel {
            mesh,
            material,
            stiffness: acoustic.stiffness,
            mass: acoustic.mass,
            coupling: coupling.expect("the ring is always wetted"),
            loss_factor: config.cavity.loss_factor,
        })
    }
}
