//! The structural model of a variant: the treadband ring (and the wheel, when flexible) as
//! shell parts in one global numbering, the sidewall links, the sidewall's lumped mass, the
//! inflation loads, one sparsity pattern for everything, and the matrices assembled on it.
//!
//! Global structural node numbering: ring nodes first (`0..n_ring`), then wheel nodes. The
//! sparsity pattern holds the blocks of every shell element of every part and of every sidewall
//! link, in that order, so one [`ScatterPlan`] serves all matrices (stiffness, tangent, mass,
//! damping).

use faer::sparse::SparseColMat;

use super::sidewall::{self, SidewallAnchor, SidewallConstants};
use super::Variant;
use crate::assembly::{BlockDofs, DofMap, ScatterPlan, SparsityPattern};
use crate::config::{Config, PressureSurface as ConfigSurface};
use crate::element::shell::{
    MassKind, PressureSurface, ShellAssembly, ShellMeshState, ShellOptions, ShellResultants,
};
use crate::element::spring::{DirectionalConstants, SpringLink};
use crate::error::{Error, Result};
use crate::geometry::Vec3;
use crate::mesh::ring::{ring_mesh, RingMeshParams, EDGE_Y_NEG, EDGE_Y_POS};
use crate::mesh::wheel::wheel_mesh_from_config;
use crate::mesh::{ShellMaterial, ShellMesh};
use crate::post::identify::RingGrid;

/// A shell part of the model.
#[derive(Debug, Clone)]
pub struct ShellPart {
    /// `"ring"` or `"wheel"`.
    pub name: &'static str,
    /// The mesh (part-local node numbers).
    pub mesh: ShellMesh,
    /// Global number of the part's node 0.
    pub offset: usize,
    /// Elements with their global DOFs.
    pub assembly: ShellAssembly,
    /// Elements loaded by the inflation pressure.
    pub pressure_elements: Vec<usize>,
    /// Surface of those elements the pressure acts on.
    pub pressure_surface: PressureSurface,
    /// Hysteretic loss factor of the part's material (E* = E'(1 + j eta)).
    pub loss_factor: f64,
    /// First block of the part in the scatter plan.
    first_block: usize,
}

/// The assembled structural model of one variant (before prestress).
#[derive(Debug, Clone)]
pub struct StructuralModel {
    /// The variant.
    pub variant: Variant,
    /// Shell parts: the ring first, then the wheel when flexible.
    pub parts: Vec<ShellPart>,
    /// Ring grid for mode identification.
    pub ring_grid: RingGrid,
    /// Equation numbering.
    pub dofmap: DofMap,
    /// Sidewall spring-dashpot links.
    pub links: Vec<SpringLink>,
    link_dofs: Vec<Vec<Option<usize>>>,
    first_link_block: usize,
    /// Lumped translational masses (global node, kg): the sidewall's (Section 3.3).
    pub lumped_masses: Vec<(usize, f64)>,
    /// Dead nodal loads by equation: the axial edge tension N_yy (Eq. 28).
    pub edge_loads: Vec<f64>,
    /// Inflation pressure p (Pa).
    pub pressure: f64,
    /// Sparsity pattern of all structural matrices and its scatter plan, made on first use
    /// ([`Self::pattern`]): the cyclic path assembles only the sector model's matrices, so
    /// the whole model's pattern is built only where a 3-D matrix is asked for.
    assembly_pattern: std::sync::OnceLock<(SparsityPattern, ScatterPlan)>,
    /// Mass matrix kind of the shells.
    pub mass_kind: MassKind,
    /// The sidewall constants used (per unit ring area).
    pub sidewall: SidewallConstants,
    /// Spin speed Omega (rad/s) about the axle (`tyre.rotation_speed`): the centrifugal load
    /// of the prestate and the spin softening of its tangent ([`super::rotation`]).
    pub spin_speed: f64,
}

/// Node set of the wheel's clamped hub face.
pub const WHEEL_CLAMP: &str = "clamp";
/// Node set of the bead seat the `y < 0` ring edge attaches to.
pub const BEAD_SEAT_Y_NEG: &str = "bead_seat_y_neg";
/// Node set of the bead seat the `y > 0` ring edge attaches to.
pub const BEAD_SEAT_Y_POS: &str = "bead_seat_y_pos";

/// Shell element options of the model.
pub fn shell_options() -> ShellOptions {
    ShellOptions::default()
}

fn ring_params(c: &Config) -> RingMeshParams {
    RingMeshParams {
        radius: c.mid_surface_radius(),
        width: c.treadband.width,
        thickness: c.treadband.thickness,
        circumferential_elements: c.mesh.circumferential_elements,
        axial_elements: c.mesh.axial_elements,
        material: ShellMaterial {
            youngs_modulus: c.treadband.storage_modulus,
            poisson_ratio: c.treadband.poisson_ratio,
            density: c.treadband.density,
        },
    }
}

impl StructuralModel {
    /// Builds the structural model of `variant` from a validated config.
    pub fn build(config: &Config, variant: Variant) -> Result<Self> {
        let rp = ring_params(config);
        let ring = ring_mesh(&rp);
        let n_ring = ring.nodes.len();
        let wheel = if variant.has_wheel() {
            Some(wheel_mesh_from_config(&config.wheel)?)
        } else {
            None
        };
        let n_wheel = wheel.as_ref().map_or(0, |w| w.shell.nodes.len());
        // the clamped hub face: all six DOFs of its nodes (Section 3.1)
        let clamped: Vec<usize> = wheel
            .as_ref()
            .map(|w| {
                w.shell
                    .node_set(WHEEL_CLAMP)
                    .iter()
                    .flat_map(|&n| (0..6).map(move |c| DofMap::raw_structural(n_ring + n, c)))
                    .collect()
            })
            .unwrap_or_default();
        if wheel.is_some() && clamped.is_empty() {
            return Err(Error::Input(
                "the wheel mesh has no `clamp` node set: the model would be free; define the clamped hub region".into(),
            ));
        }
        // the membrane sidewall (`sidewall.model = "membrane"`): its own part after the wheel,
        // its ring-edge nodes sharing the ring edge's DOFs, its bead nodes the wheel's bead
        // seats' (or clamped on the rigid wheel)
        let membrane = match config.sidewall.model {
            crate::config::SidewallModel::Springs => None,
            crate::config::SidewallModel::Membrane => {
                Some(super::membrane::MembraneSidewall::build(
                    config,
                    &ring,
                    wheel.as_ref().map(|w| (&w.shell, n_ring)),
                    n_ring + n_wheel,
                )?)
            }
        };
        let n_sidewall = membrane.as_ref().map_or(0, |m| m.mesh.nodes.len());
        let mut clamped = clamped;
        let mut shared = Vec::new();
        if let Some(m) = &membrane {
            clamped.extend(m.clamped_dofs());
            shared.extend(m.shared_nodes.iter().copied());
        }
        let dofmap = DofMap::with_shared_nodes(n_ring + n_wheel + n_sidewall, 0, clamped, &shared);
        let options = shell_options();
        let ring_options = match config.mesh.shell_formulation {
            crate::config::ShellFormulation::Mitc4PlusEas => options,
            crate::config::ShellFormulation::Mitc4 => ShellOptions {
                membrane: crate::element::shell::MembraneFormulation::Standard,
                membrane_enhancement: crate::element::shell::MembraneEnhancement::None,
                ..options
            },
        };
        let ring_assembly = ShellAssembly::new(&ring, &ring_options, &dofmap, 0)?;
        let surface = match config.prestress.pressure_surface {
            ConfigSurface::Inner => PressureSurface::Inner,
            ConfigSurface::Mid => PressureSurface::Mid,
        };
        let mut parts = vec![ShellPart {
            name: "ring",
            pressure_elements: (0..ring.elements.len()).collect(),
            pressure_surface: surface,
            loss_factor: config.treadband.loss_factor,
            mesh: ring,
            offset: 0,
            assembly: ring_assembly,
            first_block: 0,
        }];
        if let Some(w) = &wheel {
            let assembly = ShellAssembly::new(&w.shell, &options, &dofmap, n_ring)?;
            parts.push(ShellPart {
                name: "wheel",
                // the inflation pressure on the rim's outer (cavity-side) surface, Section 3.5;
                // the rim normals point away from the cavity, as the ring's do. With the
                // membrane sidewall and `prestress.pressure_surface = "mid"` on the rim's
                // mid-surface, so that ring, walls and rim close exactly
                pressure_elements: w.wetted_elements.clone(),
                pressure_surface: if membrane.is_some() && surface == PressureSurface::Mid {
                    PressureSurface::Mid
                } else {
                    PressureSurface::Inner
                },
                loss_factor: config.wheel.loss_factor,
                mesh: w.shell.clone(),
                offset: n_ring,
                assembly,
                first_block: parts[0].assembly.elements().len(),
            });
        }
        if let Some(m) = &membrane {
            let assembly = ShellAssembly::with_orthotropy(
                &m.mesh,
                &options,
                &dofmap,
                n_ring + n_wheel,
                &[Some(m.lamina)],
            )?;
            let first_block = parts.iter().map(|p| p.assembly.elements().len()).sum();
            parts.push(ShellPart {
                name: "sidewall",
                // the inflation pressure on the walls (their normals point away from the
                // cavity, as the ring's), Section 3.5, on their mid-surface: the membrane
                // theory's surface (Eq. 27), and the one on which ring, walls and rim close
                pressure_elements: (0..m.mesh.elements.len()).collect(),
                pressure_surface: PressureSurface::Mid,
                loss_factor: m.loss_factor,
                mesh: m.mesh.clone(),
                offset: n_ring + n_wheel,
                assembly,
                first_block,
            });
        }
        let ring_mesh_ref = &parts[0].mesh;
        // bead seats of the flexible wheel (global numbers and coordinates)
        let seats: Option<[(Vec<usize>, Vec<Vec3>); 2]> = wheel.as_ref().map(|w| {
            [BEAD_SEAT_Y_NEG, BEAD_SEAT_Y_POS].map(|name| {
                let local = w.shell.node_set(name);
                (
                    local.iter().map(|&n| n_ring + n).collect(),
                    local.iter().map(|&n| w.shell.nodes[n]).collect(),
                )
            })
        });
        if let Some(s) = &seats {
            if s.iter().any(|(n, _)| n.is_empty()) {
                return Err(Error::Input(
                    "the wheel mesh lacks the `bead_seat_y_neg` / `bead_seat_y_pos` node sets the sidewall attaches to".into(),
                ));
            }
        }

        let sp = config.sidewall_parameters()?;
        let constants = SidewallConstants {
            stiffness: DirectionalConstants {
                radial: sp.radial_stiffness,
                tangential: sp.tangential_stiffness,
                axial: sp.axial_stiffness,
            },
            damping: DirectionalConstants {
                radial: sp.radial_damping,
                tangential: sp.tangential_damping,
                axial: sp.axial_damping,
            },
        };
        let edges = [
            ring_mesh_ref.node_set(EDGE_Y_NEG),
            ring_mesh_ref.node_set(EDGE_Y_POS),
        ];
        let anchor = match &seats {
            None => SidewallAnchor::Ground,
            Some([neg, pos]) => SidewallAnchor::BeadSeats {
                y_neg: (&neg.0, &neg.1),
                y_pos: (&pos.0, &pos.1),
            },
        };
        // the membrane sidewall replaces the springs (no double counting)
        let links = if membrane.is_some() {
            Vec::new()
        } else {
            sidewall::sidewall_links(
                ring_mesh_ref,
                0,
                edges,
                config.sidewall.placement,
                &constants,
                &anchor,
            )
        };
        let seat_refs = seats
            .as_ref()
            .map(|[neg, pos]| [(&neg.0[..], &neg.1[..]), (&pos.0[..], &pos.1[..])]);
        let sidewall_mass = config.sidewall_mass();
        // with the membrane the walls are the sidewall part's distributed mass: only the
        // beads are lumped, on the rim
        let (on_ring, on_rim) = if membrane.is_some() {
            (0.0, sidewall_mass.beads)
        } else {
            (sidewall_mass.on_ring(), sidewall_mass.on_rim())
        };
        let lumped_masses =
            sidewall::sidewall_masses(ring_mesh_ref, 0, edges, seat_refs, on_ring, on_rim);

        // axial edge tension N_yy (Eq. 28), dead load pulling each edge outwards along y
        let mut edge_loads = vec![0.0; dofmap.n_free()];
        // (the membrane sidewall pulls on the edges itself: no N_yy dead load then)
        if config.prestress.enabled && membrane.is_none() {
            let nyy = config.axial_edge_tension();
            for (side, edge) in edges.iter().enumerate() {
                let pts: Vec<_> = edge.iter().map(|&n| ring_mesh_ref.nodes[n]).collect();
                let lengths = sidewall::closed_loop_tributary_lengths(&pts);
                let sign = if side == 0 { -1.0 } else { 1.0 };
                for (&n, l) in edge.iter().zip(&lengths) {
                    if let Some(eq) = dofmap.structural(n, 1) {
                        edge_loads[eq] += sign * nyy * l;
                    }
                }
            }
        }

        let link_dofs: Vec<Vec<Option<usize>>> = links
            .iter()
            .map(|l| {
                let mut d = Vec::new();
                dofmap.structural_element_dofs(&l.nodes(), &mut d);
                d
            })
            .collect();
        let first_link_block = parts.iter().map(|p| p.assembly.elements().len()).sum();
        Ok(StructuralModel {
            variant,
            ring_grid: RingGrid::new(0, rp.circumferential_elements, rp.axial_elements),
            parts,
            dofmap,
            links,
            link_dofs,
            first_link_block,
            lumped_masses,
            edge_loads,
            pressure: if config.prestress.enabled {
                config.tyre.inflation_pressure
            } else {
                0.0
            },
            assembly_pattern: std::sync::OnceLock::new(),
            mass_kind: match config.mesh.mass_matrix {
                crate::config::MassMatrix::Lumped => MassKind::Lumped,
                crate::config::MassMatrix::Consistent => MassKind::Consistent,
            },
            sidewall: constants,
            spin_speed: config.tyre.rotation_speed,
        })
    }

    /// The model restricted to sector 0 of `sym`: the shell elements whose centroid lies in
    /// `0 <= theta < alpha`, the sidewall links and lumped masses of the master nodes, and
    /// their nodal loads, on the same equation numbering. Its matrices and forces are one
    /// sector's share of the whole model's (their circulant blocks with
    /// [`crate::model::sector::Rows::Sector`]), at 1/N of the assembly cost.
    pub fn sector_model(&self, sym: &crate::model::sector::CyclicSymmetry) -> StructuralModel {
        let alpha = sym.sector_angle();
        let in_sector_0 = |theta: f64| {
            ((theta / alpha + 1e-6).floor() as i64).rem_euclid(sym.sectors() as i64) == 0
        };
        let mut first_block = 0;
        let parts = self
            .parts
            .iter()
            .map(|part| {
                let keep: Vec<bool> = part
                    .mesh
                    .elements
                    .iter()
                    .map(|q| {
                        let mut c = [0.0; 3];
                        for &n in &q.nodes {
                            for (k, ck) in c.iter_mut().enumerate() {
                                *ck += 0.25 * part.mesh.nodes[n][k];
                            }
                        }
                        in_sector_0(crate::geometry::theta_of(&c))
                    })
                    .collect();
                let (assembly, map) = part.assembly.subset(&keep);
                let sector_part = ShellPart {
                    name: part.name,
                    mesh: part.mesh.clone(),
                    offset: part.offset,
                    pressure_elements: part
                        .pressure_elements
                        .iter()
                        .filter_map(|&e| map.get(e).copied().flatten())
                        .collect(),
                    pressure_surface: part.pressure_surface,
                    loss_factor: part.loss_factor,
                    first_block,
                    assembly,
                };
                first_block += sector_part.assembly.elements().len();
                sector_part
            })
            .collect();
        let master = |node: usize| sym.structural_sector(node) == 0;
        let keep_links: Vec<bool> = self.links.iter().map(|l| master(l.node)).collect();
        let kept = |k: &usize| keep_links[*k];
        let mut out = StructuralModel {
            variant: self.variant,
            parts,
            ring_grid: self.ring_grid.clone(),
            dofmap: self.dofmap.clone(),
            links: (0..self.links.len())
                .filter(kept)
                .map(|k| self.links[k].clone())
                .collect(),
            link_dofs: (0..self.links.len())
                .filter(kept)
                .map(|k| self.link_dofs[k].clone())
                .collect(),
            first_link_block: first_block,
            lumped_masses: self
                .lumped_masses
                .iter()
                .copied()
                .filter(|&(node, _)| master(node))
                .collect(),
            edge_loads: self.edge_loads.clone(),
            pressure: self.pressure,
            // the sector's own pattern, made on first use
            assembly_pattern: std::sync::OnceLock::new(),
            mass_kind: self.mass_kind,
            sidewall: self.sidewall,
            spin_speed: self.spin_speed,
        };
        for (eq, f) in out.edge_loads.iter_mut().enumerate() {
            if let crate::assembly::DofKind::Structural { node, .. } = out.dofmap.kinds()[eq] {
                if !master(node) {
                    *f = 0.0;
                }
            }
        }
        out
    }

    /// The sparsity pattern of all structural matrices of the model: the blocks of every shell
    /// element of every part, then of every sidewall link (module docs), made on first use.
    pub fn pattern(&self) -> &SparsityPattern {
        &self.pattern_and_plan().0
    }

    /// The scatter plan of [`Self::pattern`], in the order of its blocks.
    fn plan(&self) -> &ScatterPlan {
        &self.pattern_and_plan().1
    }

    fn pattern_and_plan(&self) -> &(SparsityPattern, ScatterPlan) {
        self.assembly_pattern.get_or_init(|| {
            let blocks = || {
                self.parts
                    .iter()
                    .flat_map(|p| p.assembly.blocks())
                    .chain(self.link_dofs.iter().map(|d| BlockDofs::square(d)))
            };
            let pattern = SparsityPattern::from_blocks(self.n(), blocks());
            let plan = ScatterPlan::new(&pattern, blocks());
            (pattern, plan)
        })
    }

    /// Number of free structural equations.
    pub fn n(&self) -> usize {
        self.dofmap.n_free()
    }

    /// The undeformed state of every part.
    pub fn reference_state(&self) -> Vec<ShellMeshState> {
        self.parts
            .iter()
            .map(|p| ShellMeshState::reference(p.mesh.nodes.len()))
            .collect()
    }

    fn add_links(&self, values: &mut [f64], damping: bool) {
        for (k, l) in self.links.iter().enumerate() {
            let m = if damping {
                l.damping_matrix()
            } else {
                l.stiffness_matrix()
            };
            self.plan().add(values, self.first_link_block + k, &m);
        }
    }

    /// Linear stiffness on the reference geometry: shells + sidewall springs.
    pub fn linear_stiffness(&self) -> SparseColMat<usize, f64> {
        let mut v = self.pattern().zeros();
        for p in &self.parts {
            p.assembly.add_stiffness(self.plan(), p.first_block, &mut v);
        }
        self.add_links(&mut v, false);
        self.pattern().to_faer(v)
    }

    /// Hysteretic stiffness `H = sum_parts eta_part K_material,part(state)`: the imaginary
    /// part of the complex stiffness for `E* = E'(1 + j eta)` (Eqs. 23-24), on each part's
    /// *material* (elastic) tangent at the prestate `states` (one per part,
    /// [`crate::element::shell::Mitc4::material_tangent`]). A loss factor scales the
    /// material's elastic strain energy of a small motion (Ungar & Kerwin, "Loss factors of
    /// viscoelastic systems in terms of energy concepts", JASA 34, 1962; Nashif, Jones &
    /// Henderson, *Vibration Damping*, 1985, Sec. 3.5 and Ch. 5), so `H` carries neither the
    /// geometric (prestress) stiffness of the inflation tension nor the follower-pressure
    /// load stiffness, and is taken on the inflated configuration: the membrane sidewall
    /// bulges from 61 to 87 deg, and its reference-geometry stiffness would be a different
    /// matrix. On the reference state it is `sum eta K_linear`. See
    /// [`super::prestress::Prestate::loss_states`] for the states to pass.
    pub fn hysteretic_stiffness(&self, states: &[ShellMeshState]) -> SparseColMat<usize, f64> {
        let mut v = self.pattern().zeros();
        for (p, st) in self.parts.iter().zip(states) {
            if p.loss_factor > 0.0 {
                p.assembly.add_material_tangent(
                    st,
                    p.loss_factor,
                    self.plan(),
                    p.first_block,
                    &mut v,
                );
            }
        }
        self.pattern().to_faer(v)
    }

    /// Initial-stress stiffness of the resultants `stress[part][element][gauss point]` on the
    /// reference geometry (the linearized prestate).
    pub fn geometric_stiffness(
        &self,
        stress: &[Vec<[ShellResultants; 4]>],
    ) -> SparseColMat<usize, f64> {
        let mut v = self.pattern().zeros();
        for (p, s) in self.parts.iter().zip(stress) {
            p.assembly
                .add_geometric_stiffness(s, self.plan(), p.first_block, &mut v);
        }
        self.pattern().to_faer(v)
    }

    /// Viscous damping of the sidewall dashpots.
    pub fn damping(&self) -> SparseColMat<usize, f64> {
        let mut v = self.pattern().zeros();
        self.add_links(&mut v, true);
        self.pattern().to_faer(v)
    }

    /// Reference coordinates of every structural node (global numbering).
    pub fn node_positions(&self) -> Vec<Vec3> {
        let mut nodes = vec![[0.0; 3]; self.dofmap.structural_nodes()];
        for p in &self.parts {
            for (k, x) in p.mesh.nodes.iter().enumerate() {
                nodes[p.offset + k] = *x;
            }
        }
        nodes
    }

    /// The gyroscopic (Coriolis) matrix `2 Omega G` of the spin ([`super::rotation`]), on the
    /// mass pattern; `None` without spin.
    pub fn gyroscopic(&self) -> Option<SparseColMat<usize, f64>> {
        if self.spin_speed == 0.0 {
            return None;
        }
        let mut g = super::rotation::gyroscopic(&self.dofmap, &self.mass());
        for v in g.val_mut() {
            *v *= 2.0 * self.spin_speed;
        }
        Some(g)
    }

    /// The spin softening `-Omega^2 M_c` ([`super::rotation`]) added to a stiffness on the
    /// structural pattern (the tangent of the model without prestate).
    pub fn add_spin_softening(&self, k: &mut SparseColMat<usize, f64>) {
        if self.spin_speed == 0.0 {
            return;
        }
        let mc = super::rotation::centrifugal_mass(&self.dofmap, &self.mass());
        let w2 = self.spin_speed * self.spin_speed;
        for (a, b) in k.val_mut().iter_mut().zip(mc.val()) {
            *a -= w2 * b;
        }
    }

    /// Mass: shells (consistent or lumped) + the sidewall's lumped mass.
    pub fn mass(&self) -> SparseColMat<usize, f64> {
        let mut v = self.pattern().zeros();
        for p in &self.parts {
            p.assembly
                .add_mass(self.mass_kind, self.plan(), p.first_block, &mut v);
        }
        for &(node, m) in &self.lumped_masses {
            for c in 0..3 {
                if let Some(eq) = self.dofmap.structural(node, c) {
                    let s = self.pattern().slot(eq, eq).expect("diagonal in pattern");
                    v[s] += m;
                }
            }
        }
        self.pattern().to_faer(v)
    }

    /// Out-of-balance force `lambda (f_pressure(u) + f_edge) - f_int(u) - K_spring u` and the
    /// consistent tangent `K_int(u) + lambda K_p(u) + K_spring` at the state `states` (one per
    /// part) and total displacement `u` (by equation) for load factor `lambda`.
    pub fn residual_and_tangent(
        &self,
        states: &[ShellMeshState],
        u: &[f64],
        load_factor: f64,
    ) -> (Vec<f64>, SparseColMat<usize, f64>) {
        let n = self.n();
        let mut v = self.pattern().zeros();
        let mut f_int = vec![0.0; n];
        let mut f_ext: Vec<f64> = self.edge_loads.iter().map(|f| load_factor * f).collect();
        for (p, st) in self.parts.iter().zip(states) {
            p.assembly.add_internal_force_and_tangent(
                st,
                self.plan(),
                p.first_block,
                &mut v,
                &mut f_int,
            );
            self.add_inflation_pressure(p, st, load_factor, &mut v, &mut f_ext);
        }
        // linear springs: f = K_s u
        for (k, l) in self.links.iter().enumerate() {
            let m = l.stiffness_matrix();
            self.plan().add(&mut v, self.first_link_block + k, &m);
            let d = &self.link_dofs[k];
            let nd = d.len();
            for (i, di) in d.iter().enumerate() {
                let Some(ei) = di else { continue };
                let mut s = 0.0;
                for (j, dj) in d.iter().enumerate() {
                    if let Some(ej) = dj {
                        s += m[i + nd * j] * u[*ej];
                    }
                }
                f_int[*ei] += s;
            }
        }
        // the centrifugal body force on the deformed position and its load stiffness, the spin
        // softening (`super::rotation`)
        if self.spin_speed != 0.0 {
            let mc = super::rotation::centrifugal_mass(&self.dofmap, &self.mass());
            let w2 = load_factor * self.spin_speed * self.spin_speed;
            let x0 = super::rotation::reference_positions(&self.dofmap, &self.node_positions());
            let kinds = self.dofmap.kinds();
            let position: Vec<f64> = x0
                .iter()
                .enumerate()
                .map(|(eq, x)| match kinds[eq] {
                    crate::assembly::DofKind::Structural {
                        component: 0 | 2, ..
                    } => x + u[eq],
                    _ => 0.0,
                })
                .collect();
            let mr = mc.as_ref();
            for (j, xj) in position.iter().enumerate() {
                for (&i, &m) in mr.row_idx_of_col_raw(j).iter().zip(mr.val_of_col(j)) {
                    f_ext[i] += w2 * m * xj;
                }
            }
            for (a, b) in v.iter_mut().zip(mc.val()) {
                *a -= w2 * b;
            }
        }
        let r = f_ext.iter().zip(&f_int).map(|(a, b)| a - b).collect();
        (r, self.pattern().to_faer(v))
    }

    /// Adds part `p`'s follower-pressure load `lambda p` on its loaded elements (at the state
    /// `st`): its stiffness `K_p` into `v` (pattern values) and its force into `f`
    /// (Schweizerhof & Ramm 1984, [`crate::element::shell::PressureSurface`]).
    fn add_inflation_pressure(
        &self,
        p: &ShellPart,
        st: &ShellMeshState,
        load_factor: f64,
        v: &mut [f64],
        f: &mut [f64],
    ) {
        if self.pressure != 0.0 && !p.pressure_elements.is_empty() {
            p.assembly.add_pressure(
                st,
                load_factor * self.pressure,
                p.pressure_surface,
                Some(&p.pressure_elements),
                self.plan(),
                p.first_block,
                v,
                f,
            );
        }
    }

    /// The follower-pressure load stiffness `K_p = -df_p/du` alone (Schweizerhof & Ramm 1984,
    /// [`crate::element::shell::PressureSurface`]) of the inflation pressure on every loaded
    /// element at the states `states` (one per part), for load factor `lambda`. Symmetric when
    /// the loaded surface is closed or its boundary fixed (the potential `-p V`), not for the
    /// open band.
    pub fn pressure_stiffness(
        &self,
        states: &[ShellMeshState],
        load_factor: f64,
    ) -> SparseColMat<usize, f64> {
        let mut v = self.pattern().zeros();
        let mut f = vec![0.0; self.n()];
        for (p, st) in self.parts.iter().zip(states) {
            self.add_inflation_pressure(p, st, load_factor, &mut v, &mut f);
        }
        self.pattern().to_faer(v)
    }

    /// Applies an increment (by equation) to the part states.
    pub fn update_states(&self, states: &mut [ShellMeshState], du: &[f64]) {
        for (p, st) in self.parts.iter().zip(states.iter_mut()) {
            st.update(&self.dofmap, p.offset, du);
        }
    }

    /// Translation of global structural node `node` in a real equation vector.
    pub fn translation(&self, x: &[f64], node: usize) -> [f64; 3] {
        let mut t = [0.0; 3];
        for (c, tc) in t.iter_mut().enumerate() {
            if let Some(eq) = self.dofmap.structural(node, c) {
                *tc = x[eq];
            }
        }
        t
    }

    /// The ring part.
    pub fn ring(&self) -> &ShellPart {
        &self.parts[0]
    }
}
