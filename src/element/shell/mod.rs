//! The 4-node MITC4 shell element (Dvorkin & Bathe 1984, "A continuum mechanics based four-node
//! shell element for general non-linear analysis", Eng. Comput. 1, 77-88; Bathe, "Finite Element
//! Procedures", 2nd ed. 2014, Sec. 5.4 and 6.5) for the treadband ring and the steel wheel, with
//! the MITC4+ assumed membrane strains (Ko, Lee & Bathe 2017) and the EAS-4 enhanced membrane
//! strains (Simo & Rifai 1990) against membrane locking ([`membrane`], [`ShellOptions`]).
//!
//! # Node numbering and natural coordinates
//!
//! ```text
//!           s
//!           ^
//!   3 ------D------ 2        nodes   0 (-1,-1)  1 (+1,-1)  2 (+1,+1)  3 (-1,+1)
//!   |       |       |        tying points of the transverse shear strains:
//!   A ------+------ C -> r     gamma_r at B (0,-1) and D (0,+1)
//!   |       |       |          gamma_s at A (-1,0) and C (+1,0)
//!   0 ------B------ 1        shell normal (x1 - x0) x (x3 - x0) (see `crate::mesh::ShellQuad`)
//! ```
//!
//! # Kinematics (degenerated continuum with nodal directors)
//!
//! Reference and current geometry, `z` the thickness coordinate along the director
//! (`-h/2 <= z <= h/2`), `N_k(r,s) = (1 + r_k r)(1 + s_k s)/4` the bilinear shape functions:
//!
//! ```text
//!   X(r,s,z) = sum_k N_k (X_k + z D_k),      x(r,s,z) = sum_k N_k (x_k + z d_k),
//!   x_k = X_k + u_k,                         d_k = R_k D_k   (R_k nodal rotation tensor)
//! ```
//!
//! `D_k` is the unit director of the element at node `k` ([`directors`]); the nodal rotation
//! tensor `R_k` is shared by all elements at the node, so elements meeting at a fold stay
//! compatible. The six nodal DOFs are the global displacement `u_k` and the global (spatial)
//! rotation-vector increment `theta_k`, `R_k <- exp(theta_k^) R_k` (Rodrigues, [`rotation`]).
//! A variation of the director is `delta d_k = delta theta_k x d_k`.
//!
//! With the mid-surface base vectors `a_alpha = sum N_k,alpha x_k`, `b_alpha = sum N_k,alpha d_k`,
//! `d = sum N_k d_k` (capitals: reference), the covariant Green-Lagrange strains w.r.t.
//! `(r, s, z)` are, dropping the `z^2` term (thin shell; Bathe Sec. 6.5):
//!
//! ```text
//!   E_ab(z)  = eps_ab + z kappa_ab
//!   eps_ab   = (a_a . a_b - A_a . A_b) / 2
//!   kappa_ab = (a_a . b_b + a_b . b_a - A_a . B_b - A_b . B_a) / 2
//!   2 E_a3   = gamma_a = a_a . d - A_a . D          (at z = 0)
//! ```
//!
//! MITC4 assumed transverse shear (Dvorkin & Bathe 1984, assumed covariant transverse shear strains; Bathe Sec. 5.4.2; the
//! covariant shear strains are evaluated at the mid-side tying points and interpolated):
//!
//! ```text
//!   gamma_r(r,s) = (1 - s)/2 gamma_r(B) + (1 + s)/2 gamma_r(D)
//!   gamma_s(r,s) = (1 - r)/2 gamma_s(A) + (1 + r)/2 gamma_s(C)
//! ```
//!
//! # Membrane strains (membrane locking)
//!
//! The covariant membrane strains `eps_ab` at the Gauss points are, by
//! [`ShellOptions::membrane`]:
//! - [`MembraneFormulation::Standard`]: those of the displacement field (the MITC4 element);
//! - [`MembraneFormulation::Mitc4Plus`] (default): the MITC4+ assumed strains, interpolated from
//!   `eps_rr` at `(0, +-1)`, `eps_ss` at `(+-1, 0)` and `eps_rs` at `(0, 0)` with coefficients of
//!   the element's distortion and warping (Ko, Lee & Bathe 2017, Eq. 27; see [`membrane`]; the
//!   paper's tying letters A-E there are not those of the shear above). They equal the
//!   displacement-based strains on flat elements and remove the membrane locking of warped ones
//!   (test `shell_pinched_hemisphere`, distorted mesh).
//!
//! and [`ShellOptions::membrane_enhancement`] adds [`MembraneEnhancement::Eas4`] (default): four
//! enhanced membrane strain modes `(j0/j) Q M(r,s) alpha` (Simo & Rifai 1990, Q1/E4) condensed
//! exactly on the element, which remove the parasitic in-plane shear of the bilinear membrane
//! field, the in-plane shear locking of bending-dominated curved shells meshed with flat
//! elements (test `shell_wheel_membrane_locking`: the wheel's rim bending modes, +8 % -> +1.9 %
//! at 72 elements around). Both act on the Green-Lagrange strains, so the force, tangent,
//! geometric stiffness and their finite-difference checks stay exact (`W` below with the
//! enhanced membrane strains; [`membrane`] gives the condensation).
//!
//! # Material and thickness integration
//!
//! The covariant strains are transformed to the local orthonormal lamina frame `(e1, e2, e3)`
//! (`e1 = A_r/|A_r|`, `e3` the mid-surface normal, `e2 = e3 x e1`) with the contravariant
//! surface base `A^a` (Bathe Sec. 5.4.2, restricted to the surface,
//! [`material::covariant_to_lamina`]): `eps_bar_ij = E_ab (A^a . e_i)(A^b . e_j)`,
//! `2 eps_bar_i3 = gamma_a (A^a . e_i) / (D . e3)`; `E_33` is not used (plane stress) and the
//! coupling through the tilt of the director against the normal (an artifact of flat facets on a
//! curved surface, of the order of the facet angle) is dropped. In Voigt form,
//! `eps_bar = T e` with `e = [E_rr, E_ss, 2E_rs, 2E_r3, 2E_s3]`; the plane-stress law with shear
//! correction factor `k = 5/6` is `sigma_bar = C eps_bar` ([`material`]). Integrating through the
//! thickness analytically (`int z dz = 0`, `int z^2 dz = h^3/12`; the metric is taken at the
//! mid-surface, an `O(h/R)` approximation of the same order as the thin-shell theory the
//! analytical ring of the paper uses) gives the strain energy per mid-surface area
//!
//! ```text
//!   W = 1/2 e0^T (h T^T C T) e0 + 1/2 kappa^T (h^3/12 (T^T C T)[0..3, 0..3]) kappa
//!   e0 = [eps_rr, eps_ss, 2 eps_rs, gamma_r, gamma_s],   kappa = [kappa_rr, kappa_ss, 2 kappa_rs]
//! ```
//!
//! integrated with 2 x 2 Gauss points over `dA = |A_r x A_s| dr ds`.
//!
//! # Drilling rotation
//!
//! The shell theory gives no stiffness to the rotation about the director. It is stabilised by a
//! Hughes-Brezzi-type penalty (Hughes & Brezzi 1989, "On drilling degrees of freedom", Comput.
//! Methods Appl. Mech. Engrg. 72, 105-121), written objectively for large rotations:
//!
//! ```text
//!   W_drill = 1/2 gamma_d eps_d^2,   eps_d = (r_2 . f_1 - r_1 . f_2) / 2,
//!   r_a = sum N_k R_k t_a,   f_a = dx/dx_a   (t_a, x_a: reference lamina axes and coordinates)
//! ```
//!
//! Linearized, `eps_d = (du_2/dx_1 - du_1/dx_2)/2 - theta . t_3`: the in-plane rotation of the
//! displacement field minus the normal rotation, which vanishes for every rigid-body motion.
//! `gamma_d = alpha G h` with [`ShellOptions::drilling_penalty`] `alpha = 1e-3` by default
//! (test `shell_drilling_penalty`: frequencies of a band and of a folded plate change by < 2e-5
//! relative when alpha varies over 1e-4..1e-2).
//!
//! # Mass
//!
//! Kinetic energy `T = 1/2 int rho |du/dt + z dd/dt|^2 dV` gives the consistent mass: translational
//! `rho h int N_i N_j dA` and rotary `rho h^3/12 int N_i N_j [D_i]x^T [D_j]x dA` (director
//! inertia, none about the director). [`MassKind::Lumped`] is the row sum. A small drilling inertia
//! (`ShellOptions::drilling_inertia`, relative to `rho h^3/12`) keeps `M` definite.
//!
//! # Geometric nonlinearity
//!
//! Total Lagrangian: [`Mitc4::internal_force_and_tangent`] returns `f = int B^T S dA` and the
//! tangent `K = int (B^T C B + sum_i S_i d2 e_i) dA` (with EAS-4 minus the condensation term
//! `L^T H^-1 L`, [`membrane`]; `S` then from the enhanced strains) at a state
//! ([`ElementState`]: nodal displacements and rotation tensors). The tangent is the exact directional derivative of the
//! global force vector under the update `u += du`, `R <- exp(dtheta) R`, i.e. what finite
//! differences of the force give (the second variation of the director uses
//! `Delta delta d = delta theta x (Delta theta x d)`); it is symmetric at the undeformed state and
//! differs from the symmetric energy Hessian by `-1/2 [m_k]x` (`m_k` the nodal moments), which vanishes at an
//! equilibrium without applied moments (see [`Mitc4::internal_force_and_tangent`]).
//! [`Mitc4::geometric_stiffness`] is the symmetric initial-stress matrix of a given stress state
//! on the reference geometry (the linearized prestate).
//!
//! # Pressure
//!
//! [`pressure`]: follower pressure on the inner (`t = -1`) or mid surface, load vector and its
//! exact, unsymmetric load stiffness (Schweizerhof & Ramm 1984).

// Node loops index several parallel per-node arrays at once, as the formulas do.
#![allow(clippy::needless_range_loop)]

pub mod assemble;
pub mod directors;
pub mod material;
pub mod membrane;
mod mitc4;
pub mod pressure;
pub mod rotation;

pub use assemble::{ShellAssembly, ShellMeshState};
pub use directors::{shell_directors, ShellDirectors, DEFAULT_FOLD_ANGLE_DEG};
pub use material::{OrthotropicLamina, PlaneStressMaterial};
pub use membrane::{MembraneEnhancement, MembraneFormulation};
pub use mitc4::{ElementState, MassKind, Mitc4, ShellResultants, GAUSS_POINTS};
pub use pressure::PressureSurface;

use nalgebra::{SMatrix, SVector};

/// A 24 x 24 element matrix (4 nodes x 6 DOFs, node by node: ux uy uz rx ry rz).
pub type Matrix24 = SMatrix<f64, 24, 24>;
/// A 24-vector of element DOFs or forces.
pub type Vector24 = SVector<f64, 24>;
/// A 3-vector.
pub type V3 = nalgebra::Vector3<f64>;
/// A 3 x 3 matrix.
pub type M3 = nalgebra::Matrix3<f64>;

/// Element options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShellOptions {
    /// Transverse shear correction factor (5/6 for a homogeneous plate, Reissner/Mindlin).
    pub shear_correction: f64,
    /// Drilling penalty `alpha`: `gamma_d = alpha G h` (N/m), Hughes & Brezzi 1989.
    pub drilling_penalty: f64,
    /// Inertia of the drilling rotation relative to the rotary inertia `rho h^3/12` (0 leaves
    /// the consistent mass semidefinite in the drilling directions).
    pub drilling_inertia: f64,
    /// Covariant membrane strains: displacement-based (MITC4) or MITC4+ assumed strains.
    pub membrane: MembraneFormulation,
    /// Enhanced assumed membrane strains (EAS-4) on top of `membrane`.
    pub membrane_enhancement: MembraneEnhancement,
}

impl Default for ShellOptions {
    fn default() -> Self {
        ShellOptions {
            shear_correction: 5.0 / 6.0,
            drilling_penalty: 1e-3,
            drilling_inertia: 1e-3,
            membrane: MembraneFormulation::default(),
            membrane_enhancement: MembraneEnhancement::default(),
        }
    }
}

/// Bad input to the shell element.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShellError {
    /// The element's geometry is degenerate.
    #[error("shell element {element}: {reason}; check the node coordinates and node order")]
    DegenerateElement {
        /// Element index in its mesh.
        element: usize,
        /// What is wrong.
        reason: String,
    },
    /// A thickness is not positive and finite.
    #[error("shell element {element}: thickness {thickness} m must be positive and finite")]
    Thickness {
        /// Element index.
        element: usize,
        /// The thickness.
        thickness: f64,
    },
    /// A material is not physical.
    #[error("shell material {material}: {reason}")]
    Material {
        /// Material index.
        material: usize,
        /// What is wrong.
        reason: String,
    },
    /// An element refers to something that does not exist.
    #[error("shell element {element}: {reason}")]
    Reference {
        /// Element index.
        element: usize,
        /// What is missing.
        reason: String,
    },
    /// Options out of range.
    #[error("shell options: {0}")]
    Options(String),
}

impl From<ShellError> for crate::Error {
    fn from(e: ShellError) -> Self {
        crate::Error::Input(e.to_string())
    }
}

/// `[v]x`, the matrix of the cross product: `skew(v) w = v x w`.
#[inline]
pub fn skew(v: &V3) -> M3 {
    M3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

/// Converts a [`crate::geometry::Vec3`] to a nalgebra vector.
#[inline]
pub fn v3(p: &crate::geometry::Vec3) -> V3 {
    V3::new(p[0], p[1], p[2])
}
