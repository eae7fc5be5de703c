//! Spindle loads: the forces and moments the tyre–wheel sends into the suspension (Section 4.2,
//! "tyre vibrations are also transmitted through the spindle and suspension towards the
//! vehicle"), as linear outputs of the harmonic state (see [`crate::solve::frf::Observation`]).
//!
//! The spindle load is the force (and moment about the wheel centre, the origin of the global
//! frame: on the spin axis in the ring's mid-plane) that the tyre–wheel exerts on the spindle.
//! In the static limit it equals the resultant of the applied forces (whole-body equilibrium),
//! which the tests check.
//!
//! - Flexible wheel (`full`, `no-cavity`): the wheel is clamped at its hub face. With the
//!   clamped DOFs `c` held at zero, their rows of the dynamic stiffness give the support's
//!   reaction on the structure, `R_c = (K_cf + j H_cf + j w C_cf - w^2 M_cf) u_f`
//!   (Bathe, *Finite Element Procedures*, 2nd ed., Sec. 3.3.2, reactions from the rows of the
//!   constrained DOFs), and the load on the spindle is `-R_c`, summed over the hub nodes as
//!   force `F = -sum_n R_n` and moment `M = -sum_n (x_n x R_n + R_n^rot)`. `K` is the inflated
//!   tangent (material + initial stress + pressure load stiffness) of the hub elements at the
//!   prestate, `H = eta_wheel K_material`, `M` their mass; the sidewall dashpots do not touch
//!   the hub, so `C_cf = 0`.
//! - Rigid wheel (`rigid-wheel`, `ring-only`): the sidewall spring–dashpots are grounded on the
//!   rigid wheel; the load is the sum of their forces on the ground,
//!   `F = sum_links (K_link + j w C_link) u_a` (Section 3.3's fixed-direction links), moment
//!   `sum x_a x F_link`. The wheel half of the sidewall mass sits on the rigid wheel and does
//!   not move, so it adds nothing.
//! - Air cavity: the pressure also pushes on the cavity walls that are not coupled to a moving
//!   structure — the rigid rim (rigid-wheel variant) and the two flat sidewall faces (every
//!   cavity variant; the model carries their load into the bead, i.e. the wheel). Their force
//!   `F = sum_faces int p n dA` (`n` the outward normal of the air domain) and moment
//!   `int x x p n dA` are added; with them the air's forces on all its walls balance (a closed
//!   cavity), so nothing the air does is lost between tread and spindle.

use std::collections::BTreeMap;

use super::cavity::CavityModel;
use super::prestress::{Prestate, PrestressKind};
use super::structural::{ShellPart, StructuralModel, WHEEL_CLAMP};
use crate::assembly::coupling::{quad_map, quad_shape_functions};
use crate::element::shell::Matrix24;
use crate::element::Element;
use crate::geometry::{cross, Vec3};
use crate::solve::frf::{Observation, SparseVector};

/// Names of the six spindle components, in the order of [`StructuralModel::spindle_loads`].
pub const SPINDLE_COMPONENTS: [&str; 6] = [
    "spindle-fx",
    "spindle-fy",
    "spindle-fz",
    "spindle-mx",
    "spindle-my",
    "spindle-mz",
];

/// The reaction of one clamped DOF: `R = (o_K + j o_H + j w o_C - w^2 o_M)^T u` (the force of
/// the support on the structure).
#[derive(Debug, Clone, PartialEq)]
pub struct ReactionRow {
    /// Global structural node.
    pub node: usize,
    /// Component 0..6 (ux, uy, uz, rx, ry, rz).
    pub component: usize,
    /// Row of the tangent stiffness over the free equations.
    pub stiffness: SparseVector,
    /// Row of the hysteretic stiffness.
    pub hysteretic: SparseVector,
    /// Row of the mass.
    pub mass: SparseVector,
}

#[derive(Default)]
struct Accumulator {
    k: BTreeMap<usize, f64>,
    h: BTreeMap<usize, f64>,
    c: BTreeMap<usize, f64>,
    m: BTreeMap<usize, f64>,
}

impl Accumulator {
    fn into_observation(self, name: &str) -> Observation {
        let v = |m: BTreeMap<usize, f64>| -> SparseVector {
            m.into_iter().filter(|(_, a)| *a != 0.0).collect()
        };
        Observation {
            name: name.to_string(),
            stiffness: v(self.k),
            hysteretic: v(self.h),
            viscous: v(self.c),
            mass: v(self.m),
        }
    }
}

/// Which coefficient set of an [`Observation`] a term goes to.
#[derive(Clone, Copy)]
enum Term {
    Stiffness,
    Hysteretic,
    Viscous,
    Mass,
}

/// The six spindle components being summed.
struct SpindleSum {
    parts: [Accumulator; 6],
}

impl SpindleSum {
    fn new() -> Self {
        SpindleSum {
            parts: Default::default(),
        }
    }

    fn slot(&mut self, k: usize, term: Term) -> &mut BTreeMap<usize, f64> {
        let a = &mut self.parts[k];
        match term {
            Term::Stiffness => &mut a.k,
            Term::Hysteretic => &mut a.h,
            Term::Viscous => &mut a.c,
            Term::Mass => &mut a.m,
        }
    }

    /// Adds a force `coef * q_eq * e_component` acting at `x` (or a moment when
    /// `component >= 3`) on the spindle.
    fn add(&mut self, x: &Vec3, component: usize, eq: usize, coef: f64, term: Term) {
        if coef == 0.0 {
            return;
        }
        if component >= 3 {
            *self.slot(component, term).entry(eq).or_insert(0.0) += coef;
            return;
        }
        *self.slot(component, term).entry(eq).or_insert(0.0) += coef;
        // moment x × (coef e_c)
        let mut e = [0.0; 3];
        e[component] = coef;
        let m = cross(*x, e);
        for (k, mk) in m.iter().enumerate() {
            if *mk != 0.0 {
                *self.slot(3 + k, term).entry(eq).or_insert(0.0) += mk;
            }
        }
    }

    fn finish(self) -> [Observation; 6] {
        let mut it = self.parts.into_iter();
        SPINDLE_COMPONENTS.map(|name| it.next().expect("six parts").into_observation(name))
    }
}

impl StructuralModel {
    /// Tangent stiffness of element `e` of part `part` at the prestate, exactly as the
    /// prestate's tangent was assembled ([`super::prestress::inflate`]).
    fn element_tangent(
        &self,
        part_index: usize,
        part: &ShellPart,
        e: usize,
        prestate: &Prestate,
    ) -> Matrix24 {
        let el = &part.assembly.elements()[e];
        let n = el.nodes();
        let nodes = [n[0], n[1], n[2], n[3]];
        let loaded = self.pressure != 0.0 && part.pressure_elements.contains(&e);
        match prestate.kind {
            PrestressKind::None => el.stiffness(),
            PrestressKind::Nonlinear => {
                let st = prestate.states[part_index].element_state(&nodes);
                let (_, mut k) = el.internal_force_and_tangent(&st);
                if loaded {
                    k += el
                        .pressure_load(&st, self.pressure, part.pressure_surface)
                        .1;
                }
                k
            }
            PrestressKind::Linearized => {
                let reference =
                    crate::element::shell::ShellMeshState::reference(part.mesh.nodes.len())
                        .element_state(&nodes);
                let (_, mut k) = el.internal_force_and_tangent(&reference);
                let q = part.assembly.gather(e, &prestate.displacement);
                k += el.geometric_stiffness(&el.resultants_linear(&q));
                if loaded {
                    k += el
                        .pressure_load(&reference, self.pressure, part.pressure_surface)
                        .1;
                }
                k
            }
        }
    }

    /// The reaction rows of the clamped hub DOFs of the flexible wheel (empty for a rigid
    /// wheel): each clamped DOF's row of the tangent, hysteretic and mass matrices over the
    /// free equations, assembled from the elements that touch the clamp.
    pub fn clamp_reaction_rows(&self, prestate: &Prestate) -> Vec<ReactionRow> {
        let mut rows: BTreeMap<(usize, usize), [BTreeMap<usize, f64>; 3]> = BTreeMap::new();
        // the hysteretic rows as `StructuralModel::hysteretic_stiffness` assembles them
        let loss_states = prestate.loss_states(self);
        for (pi, part) in self.parts.iter().enumerate() {
            if part.mesh.node_set(WHEEL_CLAMP).is_empty() {
                continue;
            }
            for e in 0..part.assembly.elements().len() {
                let dofs = part.assembly.element_dofs(e);
                if dofs.iter().all(Option::is_some) {
                    continue;
                }
                let el = &part.assembly.elements()[e];
                let k = self.element_tangent(pi, part, e, prestate);
                let nodes = el.nodes();
                let h = el.material_tangent(
                    &loss_states[pi].element_state(&[nodes[0], nodes[1], nodes[2], nodes[3]]),
                ) * part.loss_factor;
                let m = el.mass(self.mass_kind);
                for i in 0..24 {
                    if dofs[i].is_some() {
                        continue;
                    }
                    let node = part.offset + el.nodes()[i / 6];
                    let row = rows.entry((node, i % 6)).or_default();
                    for (j, dj) in dofs.iter().enumerate() {
                        let Some(eq) = dj else { continue };
                        for (mat, acc) in [&k, &h, &m].into_iter().zip(row.iter_mut()) {
                            let v = mat[(i, j)];
                            if v != 0.0 {
                                *acc.entry(*eq).or_insert(0.0) += v;
                            }
                        }
                    }
                }
            }
        }
        rows.into_iter()
            .map(|((node, component), [k, h, m])| ReactionRow {
                node,
                component,
                stiffness: k.into_iter().collect(),
                hysteretic: h.into_iter().collect(),
                mass: m.into_iter().collect(),
            })
            .collect()
    }

    /// Reference coordinates of global structural node `node`.
    pub fn node_position(&self, node: usize) -> Option<Vec3> {
        self.parts.iter().find_map(|p| {
            node.checked_sub(p.offset)
                .and_then(|local| p.mesh.nodes.get(local).copied())
        })
    }

    /// The six spindle loads `[Fx, Fy, Fz, Mx, My, Mz]` (N, N m; moments about the origin) the
    /// tyre–wheel exerts on the spindle, as outputs over the structural equations followed by
    /// the pressure equations of `cavity` (numbered from [`StructuralModel::n`]); see the
    /// module documentation for the three contributions.
    pub fn spindle_loads(
        &self,
        prestate: &Prestate,
        cavity: Option<&CavityModel>,
    ) -> [Observation; 6] {
        let mut sum = SpindleSum::new();
        // flexible wheel: minus the support reactions of the clamped hub
        for r in self.clamp_reaction_rows(prestate) {
            let x = self.inflated_position(prestate, r.node);
            for (terms, kind) in [
                (&r.stiffness, Term::Stiffness),
                (&r.hysteretic, Term::Hysteretic),
                (&r.mass, Term::Mass),
            ] {
                for &(eq, a) in terms {
                    sum.add(&x, r.component, eq, -a, kind);
                }
            }
        }
        // rigid wheel: the grounded spring-dashpots' forces on the ground
        for link in self.links.iter().filter(|l| l.target.is_empty()) {
            // the force acts on the ground at the link's anchor: the node's reference position
            let x = self.node_position(link.node).unwrap_or([0.0; 3]);
            for (constants, kind) in [
                (&link.stiffness, Term::Stiffness),
                (&link.damping, Term::Viscous),
            ] {
                let t = constants.tensor(&link.directions);
                for (i, ti) in t.iter().enumerate() {
                    for (j, tij) in ti.iter().enumerate() {
                        if let Some(eq) = self.dofmap.structural(link.node, j) {
                            sum.add(&x, i, eq, *tij, kind);
                        }
                    }
                }
            }
        }
        // the rest of the closed pressure vessel (sidewalls; bead region): minus the change of
        // the resultant of the model's inflation loads (follower pressure on the open band and
        // rim, dead edge tension), which the omitted sidewalls balance and carry to the wheel
        self.add_pressure_closure(prestate, &mut sum);
        // the air on the walls that are not coupled to a moving structure
        if let Some(cav) = cavity {
            let mut walls = vec![crate::mesh::cavity::SIDEWALL];
            if !self.variant.has_wheel() {
                walls.push(crate::mesh::cavity::RIM);
            }
            let ns = self.n();
            for wall in walls {
                for face in cav.mesh.face_set(wall) {
                    let x = cav.mesh.face_coords(face);
                    for (a, point, area_vector) in face_quadrature(&x) {
                        for (k, &node) in face.nodes.iter().enumerate() {
                            for (c, ac) in area_vector.iter().enumerate() {
                                sum.add(&point, c, ns + node, a[k] * ac, Term::Stiffness);
                            }
                        }
                    }
                }
            }
        }
        sum.finish()
    }

    /// Position of global node `node` in the configuration the tangent is taken at: the
    /// inflated one (reference + static displacement) for the nonlinear prestate, the
    /// reference for the linearized one (whose tangent lives on the reference geometry).
    fn inflated_position(&self, prestate: &Prestate, node: usize) -> Vec3 {
        let mut x = self.node_position(node).unwrap_or([0.0; 3]);
        if prestate.kind != PrestressKind::Nonlinear {
            return x;
        }
        for (c, xc) in x.iter_mut().enumerate() {
            if let Some(eq) = self.dofmap.structural(node, c) {
                *xc += prestate.displacement.get(eq).copied().unwrap_or(0.0);
            }
        }
        x
    }

    /// Adds `-delta` of the resultant force and moment of the inflation loads: with the
    /// follower pressure load `f_p(u)` (stiffness `K_p = -df_p/du`) and the dead edge loads
    /// `f_e`, the perturbation of their resultant is `dF = -sum_n (K_p u)_n` and
    /// `dM = sum_n [x_n x (-(K_p u)_n) - (K_p u)_n^rot + u_n x (f_p0 + f_e)_n]`. On a closed
    /// vessel both vanish for every `u`; on the model's open band they do not, and the
    /// omitted remainder (the sidewalls, which in the real tyre carry the load into the bead)
    /// takes `-dF`, `-dM` to the wheel.
    fn add_pressure_closure(&self, prestate: &Prestate, sum: &mut SpindleSum) {
        let mut static_load = self.edge_loads.clone();
        if self.pressure != 0.0 {
            for (pi, part) in self.parts.iter().enumerate() {
                for &e in &part.pressure_elements {
                    let el = &part.assembly.elements()[e];
                    let n = el.nodes();
                    let nodes = [n[0], n[1], n[2], n[3]];
                    let st = match prestate.kind {
                        PrestressKind::Nonlinear => prestate.states[pi].element_state(&nodes),
                        _ => {
                            crate::element::shell::ShellMeshState::reference(part.mesh.nodes.len())
                                .element_state(&nodes)
                        }
                    };
                    let (f0, kp) = el.pressure_load(&st, self.pressure, part.pressure_surface);
                    let dofs = part.assembly.element_dofs(e);
                    for i in 0..24 {
                        let node = part.offset + nodes[i / 6];
                        let x = self.inflated_position(prestate, node);
                        if let Some(eq) = dofs[i] {
                            static_load[eq] += f0[i];
                        }
                        for (j, dj) in dofs.iter().enumerate() {
                            if let Some(eq) = dj {
                                sum.add(&x, i % 6, *eq, kp[(i, j)], Term::Stiffness);
                            }
                        }
                    }
                }
            }
        }
        // -u_n x f0_n: the moment of the static loads carried along by the displacement
        for node in 0..self.dofmap.structural_nodes() {
            if self.dofmap.shared_owner(node).is_some() {
                // its equations are its owner's: counted there
                continue;
            }
            let mut f = [0.0; 3];
            let mut any = false;
            for (c, fc) in f.iter_mut().enumerate() {
                if let Some(eq) = self.dofmap.structural(node, c) {
                    *fc = static_load[eq];
                    any |= *fc != 0.0;
                }
            }
            if !any {
                continue;
            }
            for i in 0..3 {
                let Some(eq) = self.dofmap.structural(node, i) else {
                    continue;
                };
                let mut e = [0.0; 3];
                e[i] = 1.0;
                let m = cross(e, f);
                for (k, mk) in m.iter().enumerate() {
                    sum.add(&[0.0; 3], 3 + k, eq, -mk, Term::Stiffness);
                }
            }
        }
    }
}

/// 2 x 2 Gauss points of a bilinear quad face: shape function values, point, and the area
/// vector `(dx/dr x dx/ds) w` (along `(x1 - x0) x (x3 - x0)`, the outward normal).
fn face_quadrature(x: &[Vec3; 4]) -> Vec<([f64; 4], Vec3, Vec3)> {
    let g = 1.0 / 3f64.sqrt();
    let mut out = Vec::with_capacity(4);
    for (r, s) in [(-g, -g), (g, -g), (g, g), (-g, g)] {
        let n = quad_shape_functions(r, s);
        let (p, xr, xs) = quad_map(x, r, s);
        out.push((n, p, cross(xr, xs)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_quadrature_integrates_the_area_vector_of_a_flat_quad() {
        // unit square in the x-y plane, counter-clockwise seen from +z: area vector +z
        let x = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let q = face_quadrature(&x);
        let area: Vec3 = q.iter().fold([0.0; 3], |acc, (_, _, a)| {
            [acc[0] + a[0], acc[1] + a[1], acc[2] + a[2]]
        });
        assert!((area[2] - 2.0).abs() < 1e-14 && area[0].abs() < 1e-14);
        // shape functions sum to one; the centroid
        let c: Vec3 = q.iter().fold([0.0; 3], |acc, (n, p, a)| {
            assert!((n.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            [acc[0] + p[0] * a[2], acc[1] + p[1] * a[2], acc[2]]
        });
        assert!((c[0] / 2.0 - 1.0).abs() < 1e-14 && (c[1] / 2.0 - 0.5).abs() < 1e-14);
    }
}
