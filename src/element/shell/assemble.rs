//! Assembly of a shell mesh part: element construction from a [`ShellMesh`], DOF lists through
//! a [`DofMap`] with a node offset, and accumulation of element matrices into the value array of
//! a shared [`SparsityPattern`] with a [`ScatterPlan`] (the full-model assembly combines the
//! blocks of several parts into one pattern; [`ShellAssembly::blocks`] gives this part's).
//!
//! The blocks of this part are numbered `first_block + e` in the plan, `e` the element index.

use faer::sparse::SparseColMat;

use super::{
    shell_directors, v3, ElementState, MassKind, Matrix24, Mitc4, PlaneStressMaterial,
    PressureSurface, ShellDirectors, ShellError, ShellOptions, ShellResultants, Vector24,
    DEFAULT_FOLD_ANGLE_DEG, M3, V3,
};
use crate::assembly::{BlockDofs, DofMap, ScatterPlan, SparsityPattern};
use crate::mesh::ShellMesh;

/// Displacements and rotation tensors of all nodes of a shell part (mesh-local numbering).
#[derive(Debug, Clone, PartialEq)]
pub struct ShellMeshState {
    /// Nodal displacements (m).
    pub displacements: Vec<V3>,
    /// Nodal rotation tensors.
    pub rotations: Vec<M3>,
}

impl ShellMeshState {
    /// The undeformed state of `nodes` nodes.
    pub fn reference(nodes: usize) -> Self {
        ShellMeshState {
            displacements: vec![V3::zeros(); nodes],
            rotations: vec![M3::identity(); nodes],
        }
    }

    /// The state of the nodes of one element.
    pub fn element_state(&self, nodes: &[usize; 4]) -> ElementState {
        let mut s = ElementState::reference();
        for k in 0..4 {
            s.displacements[k] = self.displacements[nodes[k]];
            s.rotations[k] = self.rotations[nodes[k]];
        }
        s
    }

    /// Applies a global increment `dx` (indexed by free equation; constrained DOFs stay):
    /// `u += du`, `R <- exp(dtheta) R` (the node `n` of this part is global node
    /// `node_offset + n`).
    pub fn update(&mut self, dofmap: &DofMap, node_offset: usize, dx: &[f64]) {
        for n in 0..self.displacements.len() {
            let mut du = [0.0; 6];
            for (c, v) in du.iter_mut().enumerate() {
                if let Some(eq) = dofmap.structural(node_offset + n, c) {
                    *v = dx[eq];
                }
            }
            self.displacements[n] += V3::new(du[0], du[1], du[2]);
            let w = V3::new(du[3], du[4], du[5]);
            self.rotations[n] = super::rotation::rotation_from_vector(&w) * self.rotations[n];
        }
    }
}

/// The elements of a shell mesh part with their global DOFs.
#[derive(Debug, Clone)]
pub struct ShellAssembly {
    elements: Vec<Mitc4>,
    dofs: Vec<[Option<usize>; 24]>,
    node_offset: usize,
    node_count: usize,
}

impl ShellAssembly {
    /// Builds the elements of `mesh` with the directors of [`shell_directors`] (fold angle
    /// [`DEFAULT_FOLD_ANGLE_DEG`]); the part's node `n` is global node `node_offset + n` in
    /// `dofmap`.
    pub fn new(
        mesh: &ShellMesh,
        options: &ShellOptions,
        dofmap: &DofMap,
        node_offset: usize,
    ) -> Result<Self, ShellError> {
        let directors = shell_directors(mesh, DEFAULT_FOLD_ANGLE_DEG)?;
        Self::with_directors(mesh, &directors, options, dofmap, node_offset)
    }

    /// As [`ShellAssembly::new`], the materials `k` with `orthotropy[k] = Some(law)` taking
    /// that orthotropic membrane law ([`super::material::OrthotropicLamina`]; their bending law
    /// stays the isotropic one of the mesh material).
    pub fn with_orthotropy(
        mesh: &ShellMesh,
        options: &ShellOptions,
        dofmap: &DofMap,
        node_offset: usize,
        orthotropy: &[Option<super::OrthotropicLamina>],
    ) -> Result<Self, ShellError> {
        let directors = shell_directors(mesh, DEFAULT_FOLD_ANGLE_DEG)?;
        Self::build(mesh, &directors, options, dofmap, node_offset, orthotropy)
    }

    /// As [`ShellAssembly::new`] with given directors.
    pub fn with_directors(
        mesh: &ShellMesh,
        directors: &ShellDirectors,
        options: &ShellOptions,
        dofmap: &DofMap,
        node_offset: usize,
    ) -> Result<Self, ShellError> {
        Self::build(mesh, directors, options, dofmap, node_offset, &[])
    }

    fn build(
        mesh: &ShellMesh,
        directors: &ShellDirectors,
        options: &ShellOptions,
        dofmap: &DofMap,
        node_offset: usize,
        orthotropy: &[Option<super::OrthotropicLamina>],
    ) -> Result<Self, ShellError> {
        if directors.per_element.len() != mesh.elements.len() {
            return Err(ShellError::Options(format!(
                "{} director sets for {} elements",
                directors.per_element.len(),
                mesh.elements.len()
            )));
        }
        let materials = mesh
            .materials
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let law = PlaneStressMaterial::new(m, options.shear_correction, i)?;
                match orthotropy.get(i).copied().flatten() {
                    Some(o) => law.with_orthotropy(o).map_err(|e| match e {
                        ShellError::Material { reason, .. } => ShellError::Material {
                            material: i,
                            reason,
                        },
                        other => other,
                    }),
                    None => Ok(law),
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        let nn = mesh.nodes.len();
        if node_offset + nn > dofmap.structural_nodes() {
            return Err(ShellError::Options(format!(
                "the DOF map has {} structural nodes, the part needs {} from offset {}",
                dofmap.structural_nodes(),
                nn,
                node_offset
            )));
        }
        let mut elements = Vec::with_capacity(mesh.elements.len());
        let mut dofs = Vec::with_capacity(mesh.elements.len());
        for (e, q) in mesh.elements.iter().enumerate() {
            let mut coords = [V3::zeros(); 4];
            for k in 0..4 {
                if q.nodes[k] >= nn {
                    return Err(ShellError::Reference {
                        element: e,
                        reason: format!("node {} does not exist", q.nodes[k]),
                    });
                }
                coords[k] = v3(&mesh.nodes[q.nodes[k]]);
            }
            let mat = *materials.get(q.material).ok_or(ShellError::Reference {
                element: e,
                reason: format!("material {} does not exist", q.material),
            })?;
            let dirs = directors.per_element[e].map(|d| v3(&d));
            elements.push(Mitc4::new(
                e,
                q.nodes,
                coords,
                dirs,
                q.thickness,
                mat,
                options,
            )?);
            let mut d = [None; 24];
            for k in 0..4 {
                for c in 0..6 {
                    d[6 * k + c] = dofmap.structural(node_offset + q.nodes[k], c);
                }
            }
            dofs.push(d);
        }
        Ok(ShellAssembly {
            elements,
            dofs,
            node_offset,
            node_count: nn,
        })
    }

    /// Keeps only the elements `e` with `keep[e]` (a sector of a rotationally periodic part);
    /// returns each old element's new index.
    pub fn retain_elements(&mut self, keep: &[bool]) -> Vec<Option<usize>> {
        let mut map = Vec::with_capacity(self.elements.len());
        let mut next = 0;
        for &k in keep.iter().take(self.elements.len()) {
            map.push(k.then(|| {
                next += 1;
                next - 1
            }));
        }
        let mut it = keep.iter();
        self.elements.retain(|_| *it.next().unwrap_or(&false));
        let mut it = keep.iter();
        self.dofs.retain(|_| *it.next().unwrap_or(&false));
        map
    }

    /// The assembly of the elements `e` with `keep[e]` (in their order) and the map from old
    /// to new element numbers: [`Self::retain_elements`] on a copy, without copying the
    /// elements dropped (a sector of a cyclic model keeps 1/N of them).
    pub fn subset(&self, keep: &[bool]) -> (Self, Vec<Option<usize>>) {
        let kept = |e: &usize| keep.get(*e).copied().unwrap_or(false);
        let elements = (0..self.elements.len())
            .filter(kept)
            .map(|e| self.elements[e].clone())
            .collect();
        let dofs = (0..self.dofs.len())
            .filter(kept)
            .map(|e| self.dofs[e])
            .collect();
        let mut next = 0;
        let map = (0..self.elements.len())
            .map(|e| {
                kept(&e).then(|| {
                    next += 1;
                    next - 1
                })
            })
            .collect();
        (
            ShellAssembly {
                elements,
                dofs,
                node_offset: self.node_offset,
                node_count: self.node_count,
            },
            map,
        )
    }

    /// The elements.
    pub fn elements(&self) -> &[Mitc4] {
        &self.elements
    }

    /// Global equations of the 24 DOFs of element `e`.
    pub fn element_dofs(&self, e: usize) -> &[Option<usize>; 24] {
        &self.dofs[e]
    }

    /// Global node number of this part's node 0.
    pub fn node_offset(&self) -> usize {
        self.node_offset
    }

    /// Number of nodes of the part.
    pub fn node_count(&self) -> usize {
        self.node_count
    }

    /// The square blocks of this part, in element order (for
    /// [`SparsityPattern::from_blocks`] and [`ScatterPlan::new`]).
    pub fn blocks(&self) -> impl Iterator<Item = BlockDofs<'_>> {
        self.dofs.iter().map(|d| BlockDofs::square(d))
    }

    /// A pattern and plan of this part alone on `n` equations.
    pub fn pattern(&self, n: usize) -> (SparsityPattern, ScatterPlan) {
        let p = SparsityPattern::from_blocks(n, self.blocks());
        let plan = ScatterPlan::new(&p, self.blocks());
        (p, plan)
    }

    /// Accumulates `element_matrix(e, element)` of every element.
    pub fn add_matrices(
        &self,
        plan: &ScatterPlan,
        first_block: usize,
        values: &mut [f64],
        mut element_matrix: impl FnMut(usize, &Mitc4) -> Matrix24,
    ) {
        for (e, el) in self.elements.iter().enumerate() {
            let m = element_matrix(e, el);
            plan.add(values, first_block + e, m.as_slice());
        }
    }

    /// Adds an element vector into a global vector indexed by free equation.
    pub fn scatter_vector(&self, e: usize, v: &Vector24, out: &mut [f64]) {
        for (i, d) in self.dofs[e].iter().enumerate() {
            if let Some(eq) = d {
                out[*eq] += v[i];
            }
        }
    }

    /// Gathers the element DOF vector of `e` from a global vector (zero for constrained DOFs).
    pub fn gather(&self, e: usize, x: &[f64]) -> Vector24 {
        let mut v = Vector24::zeros();
        for (i, d) in self.dofs[e].iter().enumerate() {
            if let Some(eq) = d {
                v[i] = x[*eq];
            }
        }
        v
    }

    /// Linear stiffness.
    pub fn add_stiffness(&self, plan: &ScatterPlan, first_block: usize, values: &mut [f64]) {
        self.add_matrices(plan, first_block, values, |_, el| el.stiffness());
    }

    /// Mass.
    pub fn add_mass(
        &self,
        kind: MassKind,
        plan: &ScatterPlan,
        first_block: usize,
        values: &mut [f64],
    ) {
        self.add_matrices(plan, first_block, values, |_, el| el.mass(kind));
    }

    /// Geometric stiffness of the resultants `stress[e][g]` on the reference geometry.
    pub fn add_geometric_stiffness(
        &self,
        stress: &[[ShellResultants; 4]],
        plan: &ScatterPlan,
        first_block: usize,
        values: &mut [f64],
    ) {
        self.add_matrices(plan, first_block, values, |e, el| {
            el.geometric_stiffness(&stress[e])
        });
    }

    /// Adds the material (elastic) tangent of every element at `state`, times `scale`
    /// ([`Mitc4::material_tangent`]).
    pub fn add_material_tangent(
        &self,
        state: &ShellMeshState,
        scale: f64,
        plan: &ScatterPlan,
        first_block: usize,
        values: &mut [f64],
    ) {
        self.add_matrices(plan, first_block, values, |_, el| {
            el.material_tangent(&state.element_state(&el_nodes(el))) * scale
        });
    }

    /// Adds the internal force (into `force`, by free equation) and the tangent at `state`.
    pub fn add_internal_force_and_tangent(
        &self,
        state: &ShellMeshState,
        plan: &ScatterPlan,
        first_block: usize,
        values: &mut [f64],
        force: &mut [f64],
    ) {
        for (e, el) in self.elements.iter().enumerate() {
            let st = state.element_state(&el_nodes(el));
            let (f, k) = el.internal_force_and_tangent(&st);
            plan.add(values, first_block + e, k.as_slice());
            self.scatter_vector(e, &f, force);
        }
    }

    /// Adds the pressure load (into `force`) and its load stiffness `K_p = -df/dq` of the
    /// elements `elements` (all when `None`).
    #[allow(clippy::too_many_arguments)]
    pub fn add_pressure(
        &self,
        state: &ShellMeshState,
        pressure: f64,
        surface: PressureSurface,
        elements: Option<&[usize]>,
        plan: &ScatterPlan,
        first_block: usize,
        values: &mut [f64],
        force: &mut [f64],
    ) {
        let all: Vec<usize>;
        let list = match elements {
            Some(l) => l,
            None => {
                all = (0..self.elements.len()).collect();
                &all
            }
        };
        for &e in list {
            let el = &self.elements[e];
            let st = state.element_state(&el_nodes(el));
            let (f, k) = el.pressure_load(&st, pressure, surface);
            plan.add(values, first_block + e, k.as_slice());
            self.scatter_vector(e, &f, force);
        }
    }

    /// Resultants at the Gauss points of every element for a linear solution `x` (by free
    /// equation).
    pub fn resultants_linear(&self, x: &[f64]) -> Vec<[ShellResultants; 4]> {
        (0..self.elements.len())
            .map(|e| self.elements[e].resultants_linear(&self.gather(e, x)))
            .collect()
    }

    /// Resultants at the Gauss points of every element at a state.
    pub fn resultants(&self, state: &ShellMeshState) -> Vec<[ShellResultants; 4]> {
        self.elements
            .iter()
            .map(|el| el.resultants(&state.element_state(&el_nodes(el))))
            .collect()
    }

    /// Assembles a matrix of this part alone (own pattern) on `n` equations.
    pub fn assemble(
        &self,
        n: usize,
        element_matrix: impl FnMut(usize, &Mitc4) -> Matrix24,
    ) -> SparseColMat<usize, f64> {
        let (p, plan) = self.pattern(n);
        let mut v = p.zeros();
        self.add_matrices(&plan, 0, &mut v, element_matrix);
        p.to_faer(v)
    }
}

fn el_nodes(el: &Mitc4) -> [usize; 4] {
    use crate::element::Element;
    let n = el.nodes();
    [n[0], n[1], n[2], n[3]]
}
