//! The MITC4 element: geometry, strains, B-matrices, stiffness, internal force, tangent,
//! geometric stiffness, mass and stress resultants. The formulation is documented in the parent
//! module ([`super`]); every expression below refers to it.

use nalgebra::{SMatrix, SVector};

use super::material::{covariant_to_lamina, Matrix5, PlaneStressMaterial};
use super::membrane::{
    mitc4plus_weights, Eas4, MembraneEnhancement, MembraneFormulation, MembraneWeights,
    MEMBRANE_TYING,
};
use super::rotation::rotation_from_vector;
use super::{skew, Matrix24, ShellError, ShellOptions, Vector24, M3, V3};
use crate::element::Element;

const G: f64 = 0.577_350_269_189_625_8; // 1/sqrt(3)

/// Natural coordinates of the 2 x 2 Gauss points (weights 1), in the order used by all
/// per-point outputs.
pub const GAUSS_POINTS: [(f64, f64); 4] = [(-G, -G), (G, -G), (G, G), (-G, G)];

/// Natural coordinates of the nodes.
const NODE_RS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// Tying points: `gamma_r` at B (0,-1), D (0,+1); `gamma_s` at A (-1,0), C (+1,0)
/// (Dvorkin & Bathe 1984).
const TYING: [(f64, f64); 4] = [(0.0, -1.0), (0.0, 1.0), (-1.0, 0.0), (1.0, 0.0)];

/// Weight of tying point `tp` in the assumed shear strain at `(r, s)` (Dvorkin & Bathe 1984): `gamma_r = (1-s)/2 gamma_r(B) + (1+s)/2 gamma_r(D)`, likewise `gamma_s` in `r`.
#[inline]
fn tying_weight(tp: usize, r: f64, s: f64) -> f64 {
    match tp {
        0 => 0.5 * (1.0 - s),
        1 => 0.5 * (1.0 + s),
        2 => 0.5 * (1.0 - r),
        _ => 0.5 * (1.0 + r),
    }
}

/// Bilinear shape functions and their natural derivatives at a point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Shape {
    pub(super) n: [f64; 4],
    pub(super) dr: [f64; 4],
    pub(super) ds: [f64; 4],
}

impl Shape {
    pub(super) fn at(r: f64, s: f64) -> Self {
        let mut sh = Shape {
            n: [0.0; 4],
            dr: [0.0; 4],
            ds: [0.0; 4],
        };
        for (k, &(rk, sk)) in NODE_RS.iter().enumerate() {
            sh.n[k] = 0.25 * (1.0 + rk * r) * (1.0 + sk * s);
            sh.dr[k] = 0.25 * rk * (1.0 + sk * s);
            sh.ds[k] = 0.25 * sk * (1.0 + rk * r);
        }
        sh
    }

    /// Derivative in natural direction `alpha` (0 = r, 1 = s).
    #[inline]
    fn d(&self, alpha: usize) -> &[f64; 4] {
        if alpha == 0 {
            &self.dr
        } else {
            &self.ds
        }
    }
}

#[inline]
pub(super) fn interp(w: &[f64; 4], v: &[V3; 4]) -> V3 {
    v[0] * w[0] + v[1] * w[1] + v[2] * w[2] + v[3] * w[3]
}

/// Reference data of one Gauss point.
#[derive(Debug, Clone, Copy)]
struct GaussData {
    shape: Shape,
    /// `|A_r x A_s|` (Gauss weight 1).
    area: f64,
    /// Covariant -> lamina strain transformation `T`.
    t: Matrix5,
    /// `h T^T C T`, acting on `e0 = [eps_rr, eps_ss, 2eps_rs, gamma_r, gamma_s]`.
    cm: Matrix5,
    /// `h^3/12 (T^T C T)[0..3, 0..3]`, acting on `kappa = [k_rr, k_ss, 2k_rs]`.
    cb: M3,
    /// Lamina frame `e1, e2, e3` (`e1` along `A_r`, `e3` the mid-surface normal).
    frame: [V3; 3],
    /// Frame of the drilling strain (the lamina frame).
    surface: [V3; 3],
    /// Derivatives of the shape functions w.r.t. the surface coordinates `x_1`, `x_2`.
    dx: [[f64; 4]; 2],
    /// `A_r.A_r, A_s.A_s, A_r.A_s`.
    metric: [f64; 3],
    /// `A_r.B_r, A_s.B_s, A_r.B_s + A_s.B_r`.
    curvature: [f64; 3],
}

/// Reference data of one tying point.
#[derive(Debug, Clone, Copy)]
struct TyingData {
    shape: Shape,
    /// `A_alpha . D` at the point.
    gamma: f64,
}

/// Reference data of one MITC4+ membrane tying point ([`MEMBRANE_TYING`]).
#[derive(Debug, Clone, Copy)]
struct MembraneTyingData {
    shape: Shape,
    /// Sampled component: 0 `e_rr`, 1 `e_ss`, 2 `2 e_rs`.
    component: usize,
    /// Its reference metric `A_r.A_r`, `A_s.A_s` or `A_r.A_s`.
    metric: f64,
}

/// Covariant strains at the tying points and their gradients: transverse shear
/// (`gamma_r` at B, D; `gamma_s` at A, C) and, for MITC4+, the membrane strains at the five
/// membrane tying points (Voigt: `e_rr`, `e_rr`, `e_ss`, `e_ss`, `2 e_rs`).
#[derive(Debug, Clone, Copy)]
struct TyingStrains {
    shear: [(f64, Vector24); 4],
    membrane: [(f64, Vector24); 5],
}

/// Stress resultants at a point, in the lamina frame `(e1, e2, e3)` of that point
/// ([`Mitc4::lamina_frame`]): membrane forces `N11, N22, N12` (N/m), moments `M11, M22, M12`
/// (N m/m, `M_ab = int z sigma_ab dz`), transverse shear forces `Q1, Q2` (N/m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShellResultants {
    /// `[N11, N22, N12]` (N/m).
    pub membrane: [f64; 3],
    /// `[M11, M22, M12]` (N m / m).
    pub bending: [f64; 3],
    /// `[Q1, Q2]` (N/m).
    pub shear: [f64; 2],
}

impl ShellResultants {
    /// A pure membrane state.
    pub fn membrane(n11: f64, n22: f64, n12: f64) -> Self {
        ShellResultants {
            membrane: [n11, n22, n12],
            ..Default::default()
        }
    }
}

/// Mass matrix variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MassKind {
    /// Consistent with the kinematics (translational + director rotary inertia).
    #[default]
    Consistent,
    /// Diagonal translational row sums; nodal rotary inertia `rho h^3/12 int N_k dA` about the
    /// two axes normal to the director.
    Lumped,
}

/// Nodal state of an element: displacements and rotation tensors (`R = I` undeformed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementState {
    /// Nodal displacements (m).
    pub displacements: [V3; 4],
    /// Nodal rotation tensors.
    pub rotations: [M3; 4],
}

impl Default for ElementState {
    fn default() -> Self {
        Self::reference()
    }
}

impl ElementState {
    /// The undeformed state.
    pub fn reference() -> Self {
        ElementState {
            displacements: [V3::zeros(); 4],
            rotations: [M3::identity(); 4],
        }
    }

    /// The state reached from the reference by the element DOF vector `q`
    /// (displacements, rotation vectors through Rodrigues' formula).
    pub fn from_vector(q: &Vector24) -> Self {
        let mut s = Self::reference();
        s.update(q);
        s
    }

    /// Applies an increment `dq`: `u += du`, `R <- exp(dtheta) R`.
    pub fn update(&mut self, dq: &Vector24) {
        for k in 0..4 {
            self.displacements[k] += dq.fixed_rows::<3>(6 * k);
            let w: V3 = dq.fixed_rows::<3>(6 * k + 3).into_owned();
            self.rotations[k] = rotation_from_vector(&w) * self.rotations[k];
        }
    }
}

/// Generalized strains `[eps_rr, eps_ss, 2eps_rs, gamma_r, gamma_s, k_rr, k_ss, 2k_rs]`.
type Strain8 = SVector<f64, 8>;
/// Their derivatives w.r.t. the 24 DOFs.
type B8 = SMatrix<f64, 8, 24>;

/// A MITC4 shell element with its reference geometry and material.
#[derive(Debug, Clone)]
pub struct Mitc4 {
    nodes: [usize; 4],
    x0: [V3; 4],
    d0: [V3; 4],
    thickness: f64,
    material: PlaneStressMaterial,
    drilling_modulus: f64,
    drilling_inertia: f64,
    gauss: [GaussData; 4],
    tying: [TyingData; 4],
    /// MITC4+ interpolation of the membrane strains (`None`: displacement-based).
    membrane_weights: Option<MembraneWeights>,
    membrane_tying: [MembraneTyingData; 5],
    /// EAS-4 membrane enhancement.
    eas: Option<Eas4>,
}

impl Element for Mitc4 {
    const NODES: usize = 4;
    const DOFS_PER_NODE: usize = 6;
    fn nodes(&self) -> &[usize] {
        &self.nodes
    }
}

#[inline]
pub(super) fn add3(k: &mut Matrix24, row: usize, col: usize, m: &M3) {
    let mut v = k.fixed_view_mut::<3, 3>(row, col);
    v += m;
}

#[inline]
fn set_row3(b: &mut B8, row: usize, col: usize, v: &V3) {
    b[(row, col)] += v[0];
    b[(row, col + 1)] += v[1];
    b[(row, col + 2)] += v[2];
}

/// `d a^T - (a.d) I`, or its symmetric part: the second variation of `a . d` w.r.t. the
/// rotation of `d` (`Delta delta d = delta theta x (Delta theta x d)`).
#[inline]
fn rotation_hessian(d: &V3, a: &V3, symmetric: bool) -> M3 {
    let outer = if symmetric {
        (d * a.transpose() + a * d.transpose()) * 0.5
    } else {
        d * a.transpose()
    };
    outer - M3::identity() * a.dot(d)
}

impl Mitc4 {
    /// An element on nodes `nodes` (numbers within the mesh part, for [`Element::nodes`]) with
    /// reference coordinates `coords`, unit directors `directors` (pointing to the normal side,
    /// see [`super::directors`]), thickness (m) and material. `index` names the element in
    /// errors.
    pub fn new(
        index: usize,
        nodes: [usize; 4],
        coords: [V3; 4],
        directors: [V3; 4],
        thickness: f64,
        material: PlaneStressMaterial,
        options: &ShellOptions,
    ) -> Result<Self, ShellError> {
        let degenerate = |reason: String| ShellError::DegenerateElement {
            element: index,
            reason,
        };
        if !(thickness.is_finite() && thickness > 0.0) {
            return Err(ShellError::Thickness {
                element: index,
                thickness,
            });
        }
        if !(options.drilling_penalty.is_finite() && options.drilling_penalty > 0.0) {
            return Err(ShellError::Options(format!(
                "drilling penalty {} must be positive",
                options.drilling_penalty
            )));
        }
        if !(options.drilling_inertia.is_finite() && options.drilling_inertia >= 0.0) {
            return Err(ShellError::Options(format!(
                "drilling inertia {} must be >= 0",
                options.drilling_inertia
            )));
        }
        let mut d0 = directors;
        for (k, d) in d0.iter_mut().enumerate() {
            let n = d.norm();
            if !(n.is_finite() && n > 0.0) {
                return Err(degenerate(format!("director at node {k} is zero")));
            }
            *d /= n;
        }
        let size = (coords[2] - coords[0])
            .norm()
            .max((coords[3] - coords[1]).norm());
        if !(size.is_finite() && size > 0.0) {
            return Err(degenerate("zero size".into()));
        }
        // orientation: corner Jacobians against the centre normal, directors on the normal side
        let centre = Shape::at(0.0, 0.0);
        let nc = interp(&centre.dr, &coords).cross(&interp(&centre.ds, &coords));
        if nc.norm() <= 1e-12 * size * size {
            return Err(degenerate("zero area".into()));
        }
        let nc = nc.normalize();
        for (k, &(r, s)) in NODE_RS.iter().enumerate() {
            let sh = Shape::at(r, s);
            let j = interp(&sh.dr, &coords).cross(&interp(&sh.ds, &coords));
            if j.dot(&nc) <= 1e-8 * size * size {
                return Err(degenerate(format!(
                    "non-positive Jacobian at node {k} (bow-tie or re-entrant corner)"
                )));
            }
            if d0[k].dot(&nc) <= 0.05 {
                return Err(degenerate(format!(
                    "director at node {k} is not on the normal side of the element"
                )));
            }
        }
        let c = material.lamina_matrix();
        let c_bending = material.bending_lamina_matrix();
        let h = thickness;
        let mut gauss = [GaussData {
            shape: centre,
            area: 0.0,
            t: Matrix5::zeros(),
            cm: Matrix5::zeros(),
            cb: M3::zeros(),
            frame: [V3::zeros(); 3],
            surface: [V3::zeros(); 3],
            dx: [[0.0; 4]; 2],
            metric: [0.0; 3],
            curvature: [0.0; 3],
        }; 4];
        for (g, &(r, s)) in gauss.iter_mut().zip(GAUSS_POINTS.iter()) {
            let sh = Shape::at(r, s);
            let ar = interp(&sh.dr, &coords);
            let as_ = interp(&sh.ds, &coords);
            let br = interp(&sh.dr, &d0);
            let bs = interp(&sh.ds, &d0);
            let dg = interp(&sh.n, &d0);
            let nrm = ar.cross(&as_);
            let area = nrm.norm();
            // lamina frame: t1 along A_r, t3 the mid-surface normal
            let t3 = nrm / area;
            let t1 = ar.normalize();
            let frame = [t1, t3.cross(&t1), t3];
            let surface = frame;
            let t = covariant_to_lamina(&ar, &as_, &dg, &frame)
                .ok_or_else(|| degenerate("singular covariant base".into()))?;
            let ct = t.transpose() * c * t;
            let cm = ct * h;
            let cb = (t.transpose() * c_bending * t)
                .fixed_view::<3, 3>(0, 0)
                .into_owned()
                * (h * h * h / 12.0);
            // surface coordinates: J[a][alpha] = t_a . A_alpha
            let (t1, t2) = (surface[0], surface[1]);
            let j = nalgebra::Matrix2::new(t1.dot(&ar), t1.dot(&as_), t2.dot(&ar), t2.dot(&as_));
            let ji = j
                .try_inverse()
                .ok_or_else(|| degenerate("singular surface Jacobian".into()))?;
            let mut dx = [[0.0; 4]; 2];
            for k in 0..4 {
                for (a, row) in dx.iter_mut().enumerate() {
                    row[k] = sh.dr[k] * ji[(0, a)] + sh.ds[k] * ji[(1, a)];
                }
            }
            *g = GaussData {
                shape: sh,
                area,
                t,
                cm,
                cb,
                frame,
                surface,
                dx,
                metric: [ar.dot(&ar), as_.dot(&as_), ar.dot(&as_)],
                curvature: [ar.dot(&br), as_.dot(&bs), ar.dot(&bs) + as_.dot(&br)],
            };
        }
        let membrane_weights = match options.membrane {
            MembraneFormulation::Standard => None,
            MembraneFormulation::Mitc4Plus => {
                Some(mitc4plus_weights(&coords).ok_or_else(|| {
                    degenerate(
                        "MITC4+ distortion coefficient c_r^2 + c_s^2 - 1 is not negative".into(),
                    )
                })?)
            }
        };
        let membrane_tying = MEMBRANE_TYING.map(|(r, s, component)| {
            let shape = Shape::at(r, s);
            let ar = interp(&shape.dr, &coords);
            let as_ = interp(&shape.ds, &coords);
            let metric = match component {
                0 => ar.dot(&ar),
                1 => as_.dot(&as_),
                _ => ar.dot(&as_),
            };
            MembraneTyingData {
                shape,
                component,
                metric,
            }
        });
        let eas = match options.membrane_enhancement {
            MembraneEnhancement::None => None,
            MembraneEnhancement::Eas4 => {
                let area = gauss.map(|g| g.area);
                let law = gauss.map(|g| g.cm.fixed_view::<3, 3>(0, 0).into_owned());
                Some(
                    Eas4::new(&coords, &area, &law)
                        .ok_or_else(|| degenerate("singular EAS-4 membrane enhancement".into()))?,
                )
            }
        };
        let mut tying = [TyingData {
            shape: centre,
            gamma: 0.0,
        }; 4];
        for (tp, t) in tying.iter_mut().enumerate() {
            let (r, s) = TYING[tp];
            let sh = Shape::at(r, s);
            let a = interp(sh.d(tp / 2), &coords);
            *t = TyingData {
                shape: sh,
                gamma: a.dot(&interp(&sh.n, &d0)),
            };
        }
        Ok(Mitc4 {
            nodes,
            x0: coords,
            d0,
            thickness,
            drilling_modulus: options.drilling_penalty * material.shear_modulus() * thickness,
            drilling_inertia: options.drilling_inertia,
            material,
            gauss,
            tying,
            membrane_weights,
            membrane_tying,
            eas,
        })
    }

    /// Reference node coordinates.
    pub fn coordinates(&self) -> &[V3; 4] {
        &self.x0
    }

    /// Reference unit directors at the nodes.
    pub fn directors(&self) -> &[V3; 4] {
        &self.d0
    }

    /// Thickness (m).
    pub fn thickness(&self) -> f64 {
        self.thickness
    }

    /// Material.
    pub fn material(&self) -> &PlaneStressMaterial {
        &self.material
    }

    /// Drilling penalty modulus `gamma_d` (N/m).
    pub fn drilling_modulus(&self) -> f64 {
        self.drilling_modulus
    }

    /// Mid-surface area (m2).
    pub fn area(&self) -> f64 {
        self.gauss.iter().map(|g| g.area).sum()
    }

    /// Lamina frame `[e1, e2, e3]` at Gauss point `g` (`e1` along `dX/dr`, `e3` the mid-surface
    /// normal), the frame of [`ShellResultants`].
    pub fn lamina_frame(&self, g: usize) -> [V3; 3] {
        self.gauss[g].frame
    }

    /// Current nodal positions and directors.
    pub(super) fn current(&self, st: &ElementState) -> ([V3; 4], [V3; 4]) {
        let mut x = self.x0;
        let mut d = self.d0;
        for k in 0..4 {
            x[k] += st.displacements[k];
            d[k] = st.rotations[k] * self.d0[k];
        }
        (x, d)
    }

    /// Covariant strains at the tying points and their gradients: transverse shear
    /// `gamma = a_alpha . d - A_alpha . D`, `delta gamma = delta a_alpha . d + a_alpha . delta d`;
    /// MITC4+ membrane `e_rr = (a_r . a_r - A_r . A_r)/2`, `delta e_rr = a_r . delta a_r`,
    /// `2 e_rs = a_r . a_s - A_r . A_s`, `delta 2e_rs = a_r . delta a_s + a_s . delta a_r`.
    fn tying_strains(&self, x: &[V3; 4], d: &[V3; 4]) -> TyingStrains {
        let mut out = TyingStrains {
            shear: [(0.0, Vector24::zeros()); 4],
            membrane: [(0.0, Vector24::zeros()); 5],
        };
        if self.membrane_weights.is_some() {
            for (t, o) in self.membrane_tying.iter().zip(out.membrane.iter_mut()) {
                let sh = &t.shape;
                let ar = interp(&sh.dr, x);
                let as_ = interp(&sh.ds, x);
                match t.component {
                    0 => {
                        o.0 = 0.5 * (ar.dot(&ar) - t.metric);
                        for k in 0..4 {
                            o.1.fixed_rows_mut::<3>(6 * k).copy_from(&(ar * sh.dr[k]));
                        }
                    }
                    1 => {
                        o.0 = 0.5 * (as_.dot(&as_) - t.metric);
                        for k in 0..4 {
                            o.1.fixed_rows_mut::<3>(6 * k).copy_from(&(as_ * sh.ds[k]));
                        }
                    }
                    _ => {
                        o.0 = ar.dot(&as_) - t.metric;
                        for k in 0..4 {
                            let g = ar * sh.ds[k] + as_ * sh.dr[k];
                            o.1.fixed_rows_mut::<3>(6 * k).copy_from(&g);
                        }
                    }
                }
            }
        }
        for (tp, o) in out.shear.iter_mut().enumerate() {
            let t = &self.tying[tp];
            let da = t.shape.d(tp / 2);
            let a = interp(da, x);
            let dm = interp(&t.shape.n, d);
            o.0 = a.dot(&dm) - t.gamma;
            for k in 0..4 {
                let gu = dm * da[k];
                let gt = d[k].cross(&a) * t.shape.n[k];
                o.1.fixed_rows_mut::<3>(6 * k).copy_from(&gu);
                o.1.fixed_rows_mut::<3>(6 * k + 3).copy_from(&gt);
            }
        }
        out
    }

    /// Generalized strains and their B-matrix at Gauss point `g`: bending from the displacement
    /// field, transverse shear from its tying points, membrane from the displacement field
    /// ([`MembraneFormulation::Standard`]) or from the MITC4+ tying points (without the EAS
    /// enhancement, which [`Mitc4::enhance`] adds).
    fn gauss_strains(
        &self,
        g: usize,
        x: &[V3; 4],
        d: &[V3; 4],
        tying: &TyingStrains,
    ) -> (Strain8, B8) {
        let gd = &self.gauss[g];
        let sh = &gd.shape;
        let ar = interp(&sh.dr, x);
        let as_ = interp(&sh.ds, x);
        let br = interp(&sh.dr, d);
        let bs = interp(&sh.ds, d);
        let mut e = Strain8::zeros();
        let mut b = B8::zeros();
        if let Some(w) = &self.membrane_weights {
            for row in 0..3 {
                for (tp, (val, grad)) in tying.membrane.iter().enumerate() {
                    let c = w[g][row][tp];
                    e[row] += c * val;
                    for k in 0..4 {
                        for j in 0..3 {
                            b[(row, 6 * k + j)] += c * grad[6 * k + j];
                        }
                    }
                }
            }
        } else {
            e[0] = 0.5 * (ar.dot(&ar) - gd.metric[0]);
            e[1] = 0.5 * (as_.dot(&as_) - gd.metric[1]);
            e[2] = ar.dot(&as_) - gd.metric[2];
            for k in 0..4 {
                let (nr, ns) = (sh.dr[k], sh.ds[k]);
                set_row3(&mut b, 0, 6 * k, &(ar * nr));
                set_row3(&mut b, 1, 6 * k, &(as_ * ns));
                set_row3(&mut b, 2, 6 * k, &(ar * ns + as_ * nr));
            }
        }
        e[5] = ar.dot(&br) - gd.curvature[0];
        e[6] = as_.dot(&bs) - gd.curvature[1];
        e[7] = ar.dot(&bs) + as_.dot(&br) - gd.curvature[2];
        for k in 0..4 {
            let (nr, ns) = (sh.dr[k], sh.ds[k]);
            let cu = 6 * k;
            let ct = cu + 3;
            set_row3(&mut b, 5, cu, &(br * nr));
            set_row3(&mut b, 6, cu, &(bs * ns));
            set_row3(&mut b, 7, cu, &(bs * nr + br * ns));
            let dxr = d[k].cross(&ar);
            let dxs = d[k].cross(&as_);
            set_row3(&mut b, 5, ct, &(dxr * nr));
            set_row3(&mut b, 6, ct, &(dxs * ns));
            set_row3(&mut b, 7, ct, &(dxr * ns + dxs * nr));
        }
        let (r, s) = GAUSS_POINTS[g];
        for (tp, (val, grad)) in tying.shear.iter().enumerate() {
            let w = tying_weight(tp, r, s);
            let row = 3 + tp / 2;
            e[row] += w * val;
            for c in 0..24 {
                b[(row, c)] += w * grad[c];
            }
        }
        (e, b)
    }

    /// Generalized strains and B-matrices at the four Gauss points (before the EAS
    /// enhancement).
    fn strains(&self, x: &[V3; 4], d: &[V3; 4]) -> ([Strain8; 4], [B8; 4]) {
        let tying = self.tying_strains(x, d);
        let mut e = [Strain8::zeros(); 4];
        let mut b = [B8::zeros(); 4];
        for g in 0..4 {
            (e[g], b[g]) = self.gauss_strains(g, x, d, &tying);
        }
        (e, b)
    }

    /// Adds the condensed EAS-4 membrane strains `G_g alpha`, `alpha = -sum_g H^-1 P_g e_g`
    /// ([`super::membrane`]), to the membrane strains `e[g][0..3]`.
    fn enhance(&self, e: &mut [Strain8; 4]) {
        if let Some(eas) = &self.eas {
            let mut alpha = nalgebra::Vector4::zeros();
            for g in 0..4 {
                alpha -= eas.hp[g] * e[g].fixed_rows::<3>(0);
            }
            for g in 0..4 {
                let de = eas.g[g] * alpha;
                let mut m = e[g].fixed_rows_mut::<3>(0);
                m += de;
            }
        }
    }

    /// Conjugate resultants `S = C e` of the generalized strains.
    #[inline]
    fn conjugate(&self, g: usize, e: &Strain8) -> Strain8 {
        let gd = &self.gauss[g];
        let e0 = e.fixed_rows::<5>(0);
        let k = e.fixed_rows::<3>(5);
        let mut s = Strain8::zeros();
        s.fixed_rows_mut::<5>(0).copy_from(&(gd.cm * e0));
        s.fixed_rows_mut::<3>(5).copy_from(&(gd.cb * k));
        s
    }

    /// Adds `sum_i S_i Delta delta e_i` (the geometric part) for the (weighted) conjugate
    /// resultants `s[g]` at the Gauss points, on the configuration `x, d`.
    ///
    /// Second variations (variations of `u` and `theta` at nodes `k` (row) and `j` (column)):
    /// ```text
    ///   membrane  Delta delta (a_a . a_b)  = delta a_a . Delta a_b + Delta a_a . delta a_b
    ///   bending   Delta delta (a_a . b_b)  = delta a_a . Delta b_b + Delta a_a . delta b_b
    ///                                        + a_a . Delta delta b_b
    ///   shear     Delta delta (a_a . d)    = delta a_a . Delta d + Delta a_a . delta d
    ///                                        + a_a . Delta delta d            (tying points)
    ///   delta d_k = delta theta_k x d_k,  Delta delta d_k = delta theta_k x (Delta theta_k x d_k)
    ///   a . Delta delta d_k = delta theta_k^T (d_k a^T - (a . d_k) I) Delta theta_k
    /// ```
    fn add_geometric(
        &self,
        k: &mut Matrix24,
        x: &[V3; 4],
        d: &[V3; 4],
        s: &[Strain8; 4],
        symmetric: bool,
    ) {
        let eye = M3::identity();
        let skews: [M3; 4] = [skew(&d[0]), skew(&d[1]), skew(&d[2]), skew(&d[3])];
        if let Some(w) = &self.membrane_weights {
            // MITC4+: membrane at the tying points with the effective resultants
            for (tp, t) in self.membrane_tying.iter().enumerate() {
                let n: f64 = (0..4)
                    .map(|g| (0..3).map(|row| w[g][row][tp] * s[g][row]).sum::<f64>())
                    .sum();
                if n == 0.0 {
                    continue;
                }
                let sh = &t.shape;
                for i in 0..4 {
                    for j in 0..4 {
                        let c = match t.component {
                            0 => sh.dr[i] * sh.dr[j],
                            1 => sh.ds[i] * sh.ds[j],
                            _ => sh.dr[i] * sh.ds[j] + sh.ds[i] * sh.dr[j],
                        };
                        add3(k, 6 * i, 6 * j, &(eye * (n * c)));
                    }
                }
            }
        }
        for (g, sg) in s.iter().enumerate() {
            let sh = &self.gauss[g].shape;
            // membrane at the Gauss points (displacement-based membrane strains)
            let membrane =
                self.membrane_weights.is_none() && (sg[0] != 0.0 || sg[1] != 0.0 || sg[2] != 0.0);
            for i in (0..4).filter(|_| membrane) {
                for j in 0..4 {
                    let c = sg[0] * sh.dr[i] * sh.dr[j]
                        + sg[1] * sh.ds[i] * sh.ds[j]
                        + sg[2] * (sh.dr[i] * sh.ds[j] + sh.ds[i] * sh.dr[j]);
                    add3(k, 6 * i, 6 * j, &(eye * c));
                }
            }
            // bending: terms c * a_alpha . b_beta
            let a = [interp(&sh.dr, x), interp(&sh.ds, x)];
            let combos = [(0, 0, sg[5]), (1, 1, sg[6]), (0, 1, sg[7]), (1, 0, sg[7])];
            for &(al, be, c) in &combos {
                if c == 0.0 {
                    continue;
                }
                let da = sh.d(al);
                let db = sh.d(be);
                for i in 0..4 {
                    for j in 0..4 {
                        // delta a_alpha(i) . Delta b_beta(j)
                        add3(k, 6 * i, 6 * j + 3, &(skews[j] * (-c * da[i] * db[j])));
                        // Delta a_alpha(j) . delta b_beta(i)
                        add3(k, 6 * i + 3, 6 * j, &(skews[i] * (c * db[i] * da[j])));
                    }
                    let h = rotation_hessian(&d[i], &a[al], symmetric);
                    add3(k, 6 * i + 3, 6 * i + 3, &(h * (c * db[i])));
                }
            }
        }
        // transverse shear at the tying points with the effective resultants
        for tp in 0..4 {
            let row = 3 + tp / 2;
            let q: f64 = (0..4)
                .map(|g| {
                    let (r, s_) = GAUSS_POINTS[g];
                    tying_weight(tp, r, s_) * s[g][row]
                })
                .sum();
            if q == 0.0 {
                continue;
            }
            let sh = &self.tying[tp].shape;
            let da = sh.d(tp / 2);
            let a = interp(da, x);
            for i in 0..4 {
                for j in 0..4 {
                    add3(k, 6 * i, 6 * j + 3, &(skews[j] * (-q * da[i] * sh.n[j])));
                    add3(k, 6 * i + 3, 6 * j, &(skews[i] * (q * sh.n[i] * da[j])));
                }
                let h = rotation_hessian(&d[i], &a, symmetric);
                add3(k, 6 * i + 3, 6 * i + 3, &(h * (q * sh.n[i])));
            }
        }
    }

    /// Drilling strain, its gradient and (optionally) its second variation at Gauss point `g`.
    ///
    /// ```text
    ///   eps_d = (r_2 . f_1 - r_1 . f_2)/2,  r_a = sum N_k R_k t_a,  f_a = sum N_k,x_a x_k
    ///   delta eps_d = (delta r_2 . f_1 + r_2 . delta f_1 - delta r_1 . f_2 - r_1 . delta f_2)/2
    ///   delta r_a = sum N_k delta theta_k x (R_k t_a)
    /// ```
    fn drilling(
        &self,
        g: usize,
        x: &[V3; 4],
        st: &ElementState,
        hessian: Option<(&mut Matrix24, f64, bool)>,
    ) -> (f64, Vector24) {
        let gd = &self.gauss[g];
        let n = &gd.shape.n;
        let mut v1 = [V3::zeros(); 4];
        let mut v2 = [V3::zeros(); 4];
        for k in 0..4 {
            v1[k] = st.rotations[k] * gd.surface[0];
            v2[k] = st.rotations[k] * gd.surface[1];
        }
        let r1 = interp(n, &v1);
        let r2 = interp(n, &v2);
        let f1 = interp(&gd.dx[0], x);
        let f2 = interp(&gd.dx[1], x);
        let eps = 0.5 * (r2.dot(&f1) - r1.dot(&f2));
        let mut grad = Vector24::zeros();
        for k in 0..4 {
            let gu = (r2 * gd.dx[0][k] - r1 * gd.dx[1][k]) * 0.5;
            let gt = (v2[k].cross(&f1) - v1[k].cross(&f2)) * (0.5 * n[k]);
            grad.fixed_rows_mut::<3>(6 * k).copy_from(&gu);
            grad.fixed_rows_mut::<3>(6 * k + 3).copy_from(&gt);
        }
        if let Some((km, wg, symmetric)) = hessian {
            // wg = weight * gamma_d; the second-variation term carries wg * eps_d
            let c = wg * eps;
            if c != 0.0 {
                for i in 0..4 {
                    let s1 = skew(&v1[i]);
                    let s2 = skew(&v2[i]);
                    for j in 0..4 {
                        // delta r(i) . Delta f(j)
                        let m = (s2 * gd.dx[0][j] - s1 * gd.dx[1][j]) * (0.5 * c * n[i]);
                        add3(km, 6 * i + 3, 6 * j, &m);
                        // Delta r(j) . delta f(i)
                        let sj1 = skew(&v1[j]);
                        let sj2 = skew(&v2[j]);
                        let m = (sj2 * (-gd.dx[0][i]) + sj1 * gd.dx[1][i]) * (0.5 * c * n[j]);
                        add3(km, 6 * i, 6 * j + 3, &m);
                    }
                    let h = rotation_hessian(&v2[i], &f1, symmetric)
                        - rotation_hessian(&v1[i], &f2, symmetric);
                    add3(km, 6 * i + 3, 6 * i + 3, &(h * (0.5 * c * n[i])));
                }
            }
        }
        (eps, grad)
    }

    /// Linear stiffness matrix (the tangent at the undeformed, stress-free state).
    pub fn stiffness(&self) -> Matrix24 {
        self.internal_force_and_tangent(&ElementState::reference())
            .1
    }

    /// Strain energy (J) at a state, including the drilling penalty.
    pub fn strain_energy(&self, st: &ElementState) -> f64 {
        let (x, d) = self.current(st);
        let (mut es, _) = self.strains(&x, &d);
        self.enhance(&mut es);
        let mut w = 0.0;
        for (g, e) in es.iter().enumerate() {
            let s = self.conjugate(g, e);
            let (ed, _) = self.drilling(g, &x, st, None);
            w += 0.5 * self.gauss[g].area * (e.dot(&s) + self.drilling_modulus * ed * ed);
        }
        w
    }

    /// Internal force vector `f = dW/dq` at a state (global components; moments about the
    /// global axes).
    pub fn internal_force(&self, st: &ElementState) -> Vector24 {
        let (x, d) = self.current(st);
        let (mut es, bs) = self.strains(&x, &d);
        self.enhance(&mut es);
        let mut f = Vector24::zeros();
        for (g, (e, b)) in es.iter().zip(bs.iter()).enumerate() {
            let s = self.conjugate(g, e);
            let (ed, gd) = self.drilling(g, &x, st, None);
            let w = self.gauss[g].area;
            f += b.transpose() * (s * w) + gd * (w * self.drilling_modulus * ed);
        }
        f
    }

    /// Internal force and consistent tangent at a state (total Lagrangian).
    ///
    /// `K = sum_g w_g [B^T C B + sum_i S_i Delta delta e_i] - L^T H^-1 L + drilling` (the last
    /// term the EAS-4 condensation, [`super::membrane`]), the exact derivative of
    /// the returned force under `u += du`, `R <- exp(dtheta^) R`. It equals the linear stiffness
    /// at the undeformed state. Its unsymmetric part is `-1/2 [m_k]x` per node (`m_k` the nodal
    /// moment of the returned force); use it as is for Newton iterations (quadratic
    /// convergence) and symmetrize it for an eigenvalue analysis about an equilibrium.
    pub fn internal_force_and_tangent(&self, st: &ElementState) -> (Vector24, Matrix24) {
        self.force_and_tangent(st, true)
    }

    /// The material (elastic) part of the tangent at a state: `sum_g w_g B(q)^T C B(q)` with
    /// the strain gradients `B(q)` of the current configuration, the EAS-4 condensation and
    /// the drilling penalty's `gamma_d w_g g g^T`; without the initial-stress (geometric)
    /// terms `sum_i S_i Delta delta e_i` of [`Mitc4::internal_force_and_tangent`]. It is the
    /// second variation of the strain energy `1/2 e^T C e` with the strains frozen at their
    /// first variation, i.e. the stiffness of the elastic strain energy of a small motion
    /// about the state (Bathe, *Finite Element Procedures*, 2nd ed., Sec. 6.2.3:
    /// the incremental `K_L` against the initial-stress `K_NL`). Symmetric; equals [`Mitc4::stiffness`] at the reference state.
    pub fn material_tangent(&self, st: &ElementState) -> Matrix24 {
        self.force_and_tangent(st, false).1
    }

    /// Internal force and the tangent, with (`geometric`) or without its initial-stress part.
    fn force_and_tangent(&self, st: &ElementState, geometric: bool) -> (Vector24, Matrix24) {
        let (x, d) = self.current(st);
        let (mut es, bs) = self.strains(&x, &d);
        self.enhance(&mut es);
        let mut f = Vector24::zeros();
        let mut k = Matrix24::zeros();
        let mut s_w = [Strain8::zeros(); 4];
        for (g, sw) in s_w.iter_mut().enumerate() {
            let gd = &self.gauss[g];
            let b = &bs[g];
            let s = self.conjugate(g, &es[g]);
            let w = gd.area;
            f += b.transpose() * (s * w);
            // B^T C B with the block structure of C
            let b0 = b.fixed_rows::<5>(0);
            let bk = b.fixed_rows::<3>(5);
            let cb0 = gd.cm * b0 * w;
            let cbk = gd.cb * bk * w;
            k += b0.transpose() * cb0 + bk.transpose() * cbk;
            *sw = s * w;
            let c = w * self.drilling_modulus;
            let hessian = if geometric {
                Some((&mut k, c, false))
            } else {
                None
            };
            let (ed, gdr) = self.drilling(g, &x, st, hessian);
            f += gdr * (c * ed);
            k += gdr * gdr.transpose() * c;
        }
        if let Some(eas) = &self.eas {
            // condensation of the enhanced strains: K -= L^T H^-1 L, L = sum_g P_g B_g
            let mut l = SMatrix::<f64, 4, 24>::zeros();
            let mut hl = SMatrix::<f64, 4, 24>::zeros();
            for (g, b) in bs.iter().enumerate() {
                let bm = b.fixed_rows::<3>(0);
                l += eas.p[g] * bm;
                hl += eas.hp[g] * bm;
            }
            k -= l.transpose() * hl;
        }
        if geometric {
            self.add_geometric(&mut k, &x, &d, &s_w, false);
        }
        (f, k)
    }

    /// Symmetric geometric (initial-stress) stiffness of the resultants `stress[g]` at the Gauss
    /// points, on the reference geometry: the linearized-prestate matrix `K_sigma` with
    /// `K_sigma = d2/dq2 sum_g w_g S_g . e_g(q)` at `q = 0`. The resultants are in the lamina
    /// frames of the Gauss points; they are converted to the covariant conjugates by
    /// `S0 = T^T [N11 N22 N12 Q1 Q2]`, `S_kappa = T[0..3,0..3]^T [M11 M22 M12]`.
    pub fn geometric_stiffness(&self, stress: &[ShellResultants; 4]) -> Matrix24 {
        let s_w = self.prestress_conjugates(stress);
        let mut k = Matrix24::zeros();
        self.add_geometric(&mut k, &self.x0, &self.d0, &s_w, true);
        k
    }

    /// Work `sum_g w_g S_g . e_g` of the fixed resultants `stress` on the Green-Lagrange strains
    /// of state `st`: its Hessian at the reference state (rotations `exp(theta^)`) is
    /// [`Mitc4::geometric_stiffness`], its gradient the nodal forces equivalent to the stress.
    pub fn prestress_work(&self, stress: &[ShellResultants; 4], st: &ElementState) -> f64 {
        let s_w = self.prestress_conjugates(stress);
        let (x, d) = self.current(st);
        let (es, _) = self.strains(&x, &d);
        es.iter().zip(s_w.iter()).map(|(e, s)| e.dot(s)).sum()
    }

    /// Area-weighted covariant conjugates of lamina resultants.
    fn prestress_conjugates(&self, stress: &[ShellResultants; 4]) -> [Strain8; 4] {
        let mut s_w = [Strain8::zeros(); 4];
        for (g, sw) in s_w.iter_mut().enumerate() {
            let gd = &self.gauss[g];
            let r = &stress[g];
            let local = SVector::<f64, 5>::new(
                r.membrane[0],
                r.membrane[1],
                r.membrane[2],
                r.shear[0],
                r.shear[1],
            );
            let s0 = gd.t.transpose() * local;
            let m = V3::new(r.bending[0], r.bending[1], r.bending[2]);
            let sk = gd.t.fixed_view::<3, 3>(0, 0).transpose() * m;
            for i in 0..5 {
                sw[i] = s0[i] * gd.area;
            }
            for i in 0..3 {
                sw[5 + i] = sk[i] * gd.area;
            }
        }
        s_w
    }

    /// Stress resultants at the Gauss points at a state (Green-Lagrange strains times the
    /// linear law, in the reference lamina frames; at small strains the Cauchy resultants).
    pub fn resultants(&self, st: &ElementState) -> [ShellResultants; 4] {
        let (x, d) = self.current(st);
        let (mut es, _) = self.strains(&x, &d);
        self.enhance(&mut es);
        self.resultants_of(&es)
    }

    /// Lamina resultants of the generalized strains at the Gauss points.
    fn resultants_of(&self, es: &[Strain8; 4]) -> [ShellResultants; 4] {
        let c = self.material.lamina_matrix();
        let c_bending = self.material.bending_lamina_matrix();
        let h = self.thickness;
        let mut out = [ShellResultants::default(); 4];
        for (g, o) in out.iter_mut().enumerate() {
            let gd = &self.gauss[g];
            let e = &es[g];
            let sm = c * (gd.t * e.fixed_rows::<5>(0)) * h;
            let kb = gd.t.fixed_view::<5, 3>(0, 0) * e.fixed_rows::<3>(5);
            let sb = c_bending * kb * (h * h * h / 12.0);
            *o = ShellResultants {
                membrane: [sm[0], sm[1], sm[2]],
                bending: [sb[0], sb[1], sb[2]],
                shear: [sm[3], sm[4]],
            };
        }
        out
    }

    /// Resultants of a small displacement `q` (linear analysis).
    pub fn resultants_linear(&self, q: &Vector24) -> [ShellResultants; 4] {
        // The Green-Lagrange strains of a scaled state are linear in the scale to first
        // order: evaluate the linear strains B0 q directly.
        let (_, bs) = self.strains(&self.x0, &self.d0);
        let mut es = bs.map(|b| b * q);
        self.enhance(&mut es);
        self.resultants_of(&es)
    }

    /// Mass matrix (see the parent module for the consistent and lumped forms).
    pub fn mass(&self, kind: MassKind) -> Matrix24 {
        let rho = self.material.density;
        let h = self.thickness;
        let mt = rho * h;
        let mr = rho * h * h * h / 12.0;
        let eye = M3::identity();
        let mut m = Matrix24::zeros();
        for gd in &self.gauss {
            let n = &gd.shape.n;
            let w = gd.area;
            for i in 0..4 {
                for j in 0..4 {
                    let nn = w * n[i] * n[j];
                    let (di, dj) = (&self.d0[i], &self.d0[j]);
                    match kind {
                        MassKind::Consistent => {
                            add3(&mut m, 6 * i, 6 * j, &(eye * (mt * nn)));
                            let rot = eye * di.dot(dj) - dj * di.transpose()
                                + di * dj.transpose() * self.drilling_inertia;
                            add3(&mut m, 6 * i + 3, 6 * j + 3, &(rot * (mr * nn)));
                        }
                        MassKind::Lumped => {
                            add3(&mut m, 6 * i, 6 * i, &(eye * (mt * nn)));
                            let rot = eye - di * di.transpose() * (1.0 - self.drilling_inertia);
                            add3(&mut m, 6 * i + 3, 6 * i + 3, &(rot * (mr * nn)));
                        }
                    }
                }
            }
        }
        m
    }
}
