//! Map from node degrees of freedom to equation numbers.
//!
//! Structural nodes carry six DOFs in the global Cartesian frame (ux, uy, uz, rx, ry, rz);
//! acoustic nodes carry one (the pressure). A DOF is either free (it has an equation number) or
//! constrained to zero (clamped spindle, a suppressed drilling DOF, ...).

/// What a raw DOF is, for output tables (`dofs.csv`) and for picking responses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DofKind {
    /// Structural node `node`, component 0..6 = ux, uy, uz, rx, ry, rz.
    Structural { node: usize, component: usize },
    /// Acoustic node `node` (numbered within the acoustic part), pressure.
    Pressure { node: usize },
}

impl DofKind {
    /// Short name of the component, as used in `dofs.csv`.
    pub fn component_name(&self) -> &'static str {
        match self {
            DofKind::Structural { component, .. } => {
                ["ux", "uy", "uz", "rx", "ry", "rz"][*component]
            }
            DofKind::Pressure { .. } => "p",
        }
    }
}

/// Structural DOFs per node.
pub const STRUCTURAL_DOFS_PER_NODE: usize = 6;

/// Equation numbering of all DOFs of a model.
#[derive(Debug, Clone)]
pub struct DofMap {
    structural_nodes: usize,
    pressure_nodes: usize,
    equation: Vec<Option<usize>>,
    kinds: Vec<DofKind>,
    n_free: usize,
    /// `shared[node]`: the node whose equations this node uses (shared DOFs), if any.
    shared: Vec<Option<usize>>,
}

impl DofMap {
    /// All DOFs of `structural_nodes` six-DOF nodes and `pressure_nodes` acoustic nodes,
    /// with the raw DOFs in `constrained` fixed to zero.
    pub fn new(
        structural_nodes: usize,
        pressure_nodes: usize,
        constrained: impl IntoIterator<Item = usize>,
    ) -> Self {
        Self::with_shared_nodes(structural_nodes, pressure_nodes, constrained, &[])
    }

    /// As [`DofMap::new`], and each structural node `a` of the pairs `(a, owner)` in `shared`
    /// uses the six equations of `owner` (shared DOFs: two parts meeting at coincident nodes,
    /// e.g. a membrane sidewall's edge on the treadband ring's edge). A shared node gets no
    /// equations of its own (its constraints are the owner's) and appears in no
    /// [`DofMap::kinds`]; an owner must not itself be shared.
    pub fn with_shared_nodes(
        structural_nodes: usize,
        pressure_nodes: usize,
        constrained: impl IntoIterator<Item = usize>,
        shared: &[(usize, usize)],
    ) -> Self {
        let n_raw = STRUCTURAL_DOFS_PER_NODE * structural_nodes + pressure_nodes;
        let mut free = vec![true; n_raw];
        for raw in constrained {
            if raw < n_raw {
                free[raw] = false;
            }
        }
        let mut owner_of = vec![None; structural_nodes];
        for &(a, owner) in shared {
            if a < structural_nodes && owner < structural_nodes && a != owner {
                owner_of[a] = Some(owner);
                for c in 0..STRUCTURAL_DOFS_PER_NODE {
                    free[Self::raw_structural(a, c)] = false;
                }
            }
        }
        let mut equation = vec![None; n_raw];
        let mut kinds = Vec::new();
        let mut n_free = 0;
        for (raw, eq) in equation.iter_mut().enumerate() {
            if free[raw] {
                *eq = Some(n_free);
                n_free += 1;
                kinds.push(Self::kind_of(structural_nodes, raw));
            }
        }
        for (a, owner) in owner_of.iter().enumerate() {
            if let Some(o) = owner {
                for c in 0..STRUCTURAL_DOFS_PER_NODE {
                    equation[Self::raw_structural(a, c)] = equation[Self::raw_structural(*o, c)];
                }
            }
        }
        DofMap {
            structural_nodes,
            pressure_nodes,
            equation,
            kinds,
            n_free,
            shared: owner_of,
        }
    }

    /// The `(node, owner)` pairs of shared DOFs ([`DofMap::with_shared_nodes`]).
    pub fn shared_pairs(&self) -> Vec<(usize, usize)> {
        self.shared
            .iter()
            .enumerate()
            .filter_map(|(a, o)| o.map(|o| (a, o)))
            .collect()
    }

    /// The node whose equations structural node `node` shares, if it shares any
    /// ([`DofMap::with_shared_nodes`]).
    pub fn shared_owner(&self, node: usize) -> Option<usize> {
        self.shared.get(node).copied().flatten()
    }

    fn kind_of(structural_nodes: usize, raw: usize) -> DofKind {
        let s = STRUCTURAL_DOFS_PER_NODE * structural_nodes;
        if raw < s {
            DofKind::Structural {
                node: raw / STRUCTURAL_DOFS_PER_NODE,
                component: raw % STRUCTURAL_DOFS_PER_NODE,
            }
        } else {
            DofKind::Pressure { node: raw - s }
        }
    }

    /// Raw index of structural node `node`, component `c` (0..6).
    #[inline]
    pub fn raw_structural(node: usize, c: usize) -> usize {
        STRUCTURAL_DOFS_PER_NODE * node + c
    }

    /// Raw index of acoustic node `node`.
    #[inline]
    pub fn raw_pressure(&self, node: usize) -> usize {
        STRUCTURAL_DOFS_PER_NODE * self.structural_nodes + node
    }

    /// Number of free equations.
    pub fn n_free(&self) -> usize {
        self.n_free
    }

    /// Number of structural nodes.
    pub fn structural_nodes(&self) -> usize {
        self.structural_nodes
    }

    /// Number of acoustic nodes.
    pub fn pressure_nodes(&self) -> usize {
        self.pressure_nodes
    }

    /// Equation of a raw DOF, `None` when constrained.
    #[inline]
    pub fn equation(&self, raw: usize) -> Option<usize> {
        self.equation[raw]
    }

    /// Equation of structural node `node`, component `c`.
    #[inline]
    pub fn structural(&self, node: usize, c: usize) -> Option<usize> {
        self.equation[Self::raw_structural(node, c)]
    }

    /// Equation of the pressure at acoustic node `node`.
    #[inline]
    pub fn pressure(&self, node: usize) -> Option<usize> {
        self.equation[self.raw_pressure(node)]
    }

    /// Equations of the six DOFs of each node in `nodes`, in element order.
    pub fn structural_element_dofs(&self, nodes: &[usize], out: &mut Vec<Option<usize>>) {
        out.clear();
        for &n in nodes {
            for c in 0..STRUCTURAL_DOFS_PER_NODE {
                out.push(self.structural(n, c));
            }
        }
    }

    /// What each free equation is.
    pub fn kinds(&self) -> &[DofKind] {
        &self.kinds
    }

    /// Number of free structural equations (they are numbered before the pressures).
    pub fn n_free_structural(&self) -> usize {
        self.kinds
            .iter()
            .filter(|k| matches!(k, DofKind::Structural { .. }))
            .count()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constrained_dofs_get_no_equation_and_the_rest_are_dense() {
        let map = DofMap::new(2, 3, [0, 5, 13]);
        assert_eq!(map.n_free(), 12 + 3 - 3);
        assert_eq!(map.structural(0, 0), None);
        assert_eq!(map.structural(0, 1), Some(0));
        assert_eq!(map.structural(0, 5), None);
        assert_eq!(map.structural(1, 0), Some(4));
        assert_eq!(map.pressure(1), None);
        assert_eq!(map.pressure(2), Some(11));
        assert_eq!(map.kinds()[11], DofKind::Pressure { node: 2 });
        assert_eq!(map.n_free_structural(), 10);
    }
}
