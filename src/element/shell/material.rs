//! Plane-stress isotropic material in the lamina frame and the transformation of covariant
//! strains to that frame.
//!
//! Local engineering strains `eps_bar = [e11, e22, 2e12, 2e13, 2e23]`, stresses
//! `sigma_bar = [s11, s22, s12, s13, s23]`, `sigma_bar = C eps_bar` with (Bathe, "Finite Element
//! Procedures", 2nd ed., Sec. 5.4.2)
//!
//! ```text
//!   C = E/(1 - nu^2) [1 nu 0; nu 1 0; 0 0 (1 - nu)/2]  (+)  k G I_2,   G = E / (2 (1 + nu))
//! ```

use nalgebra::SMatrix;

use super::{ShellError, V3};
use crate::mesh::ShellMaterial;

/// 5 x 5 matrix on the (membrane, transverse shear) Voigt components.
pub type Matrix5 = SMatrix<f64, 5, 5>;

/// The plane-stress law of an isotropic material with shear correction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneStressMaterial {
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density (kg/m3).
    pub density: f64,
    /// Transverse shear correction factor.
    pub shear_correction: f64,
    /// An orthotropic membrane and transverse shear law replacing the isotropic one (the
    /// bending law stays isotropic with E, nu): the cord-rubber wall of the membrane sidewall.
    pub orthotropy: Option<OrthotropicLamina>,
}

/// An orthotropic plane-stress lamina in the element's lamina frame (`1` along the element's
/// first covariant base vector `A_r`, `2 = e3 x e1`), for the membrane and transverse shear
/// strains (Jones, *Mechanics of Composite Materials*, 2nd ed. 1999, Sec. 2.6, the reduced
/// stiffnesses `Q_ij`):
///
/// ```text
///   Q11 = E1 / (1 - nu12 nu21),  Q22 = E2 / (1 - nu12 nu21),  Q12 = nu21 E1 / (1 - nu12 nu21),
///   Q66 = G12,  nu12 = nu21 E1 / E2   (reciprocity),  transverse shear k G12 in both planes
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrthotropicLamina {
    /// E1 (Pa), along the lamina's 1 axis.
    pub modulus_1: f64,
    /// E2 (Pa), along the 2 axis.
    pub modulus_2: f64,
    /// G12 (Pa), also the transverse shear modulus.
    pub shear_modulus: f64,
    /// nu21 (-): the contraction along 1 under a stress along 2.
    pub poisson_21: f64,
}

impl OrthotropicLamina {
    /// Checks the law: positive moduli and a positive-definite `Q` (`nu12 nu21 < 1`).
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [
            ("E1", self.modulus_1),
            ("E2", self.modulus_2),
            ("G12", self.shear_modulus),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("orthotropic {name} = {v} Pa must be positive"));
            }
        }
        let nu12 = self.poisson_21 * self.modulus_1 / self.modulus_2;
        if !(self.poisson_21.is_finite() && self.poisson_21 >= 0.0 && nu12 * self.poisson_21 < 1.0)
        {
            return Err(format!(
                "orthotropic nu21 = {} gives nu12 nu21 = {} (must lie in [0, 1))",
                self.poisson_21,
                nu12 * self.poisson_21
            ));
        }
        Ok(())
    }
}

impl PlaneStressMaterial {
    /// Checks and wraps a mesh material (`index` names it in errors).
    pub fn new(m: &ShellMaterial, shear_correction: f64, index: usize) -> Result<Self, ShellError> {
        let bad = |reason: String| ShellError::Material {
            material: index,
            reason,
        };
        if !(m.youngs_modulus.is_finite() && m.youngs_modulus > 0.0) {
            return Err(bad(format!(
                "Young's modulus {} Pa must be positive",
                m.youngs_modulus
            )));
        }
        if !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5) {
            return Err(bad(format!(
                "Poisson's ratio {} must lie in (-1, 0.5)",
                m.poisson_ratio
            )));
        }
        if !(m.density.is_finite() && m.density >= 0.0) {
            return Err(bad(format!("density {} kg/m3 must be >= 0", m.density)));
        }
        if !(shear_correction.is_finite() && shear_correction > 0.0) {
            return Err(bad(format!(
                "shear correction {shear_correction} must be positive"
            )));
        }
        Ok(PlaneStressMaterial {
            youngs_modulus: m.youngs_modulus,
            poisson_ratio: m.poisson_ratio,
            density: m.density,
            shear_correction,
            orthotropy: None,
        })
    }

    /// With the orthotropic membrane and transverse shear law `o` (checked).
    pub fn with_orthotropy(mut self, o: OrthotropicLamina) -> Result<Self, ShellError> {
        o.check().map_err(|reason| ShellError::Material {
            material: 0,
            reason,
        })?;
        self.orthotropy = Some(o);
        Ok(self)
    }

    /// In-plane shear modulus: G12 of the orthotropic law, else G = E / (2 (1 + nu)).
    pub fn shear_modulus(&self) -> f64 {
        match self.orthotropy {
            Some(o) => o.shear_modulus,
            None => self.isotropic_shear_modulus(),
        }
    }

    fn isotropic_shear_modulus(&self) -> f64 {
        0.5 * self.youngs_modulus / (1.0 + self.poisson_ratio)
    }

    /// The 5 x 5 plane-stress matrix `C` of the membrane and transverse shear strains in the
    /// lamina frame: the orthotropic law when there is one, else the isotropic.
    pub fn lamina_matrix(&self) -> Matrix5 {
        let Some(o) = self.orthotropy else {
            return self.bending_lamina_matrix();
        };
        let nu21 = o.poisson_21;
        let nu12 = nu21 * o.modulus_1 / o.modulus_2;
        let d = 1.0 - nu12 * nu21;
        let mut c = Matrix5::zeros();
        c[(0, 0)] = o.modulus_1 / d;
        c[(1, 1)] = o.modulus_2 / d;
        c[(0, 1)] = nu21 * o.modulus_1 / d;
        c[(1, 0)] = c[(0, 1)];
        c[(2, 2)] = o.shear_modulus;
        c[(3, 3)] = self.shear_correction * o.shear_modulus;
        c[(4, 4)] = self.shear_correction * o.shear_modulus;
        c
    }

    /// The isotropic 5 x 5 plane-stress matrix of E, nu (module docs): the bending law (its
    /// upper 3 x 3 block), and the whole law of an isotropic material.
    pub fn bending_lamina_matrix(&self) -> Matrix5 {
        let e = self.youngs_modulus;
        let nu = self.poisson_ratio;
        let f = e / (1.0 - nu * nu);
        let g = self.isotropic_shear_modulus();
        let mut c = Matrix5::zeros();
        c[(0, 0)] = f;
        c[(1, 1)] = f;
        c[(0, 1)] = f * nu;
        c[(1, 0)] = f * nu;
        c[(2, 2)] = g;
        c[(3, 3)] = self.shear_correction * g;
        c[(4, 4)] = self.shear_correction * g;
        c
    }
}

/// Transformation `eps_bar = T e` from covariant strains `e = [E_rr, E_ss, 2E_rs, 2E_r3, 2E_s3]`
/// to local engineering strains in the orthonormal surface frame `frame = [t1, t2, t3]`
/// (`t1, t2` spanning the tangent plane of `A_r, A_s`, `t3` the normal), given the director
/// `d` (the covariant base vector `G_3`).
///
/// With the contravariant surface vectors `A^a` (`A^a . A_b = delta_ab`, in the tangent plane)
/// and `c_aj = A^a . t_j` (the tensor transformation of Bathe, "Finite Element Procedures",
/// 2nd ed., Sec. 5.4.2, restricted to the shell surface):
///
/// ```text
///   eps_bar_ij = E_ab c_ai c_bj                       (i, j = 1, 2)
///   2 eps_bar_i3 = 2 E_a3 c_ai / (d . t3)
/// ```
///
/// The coupling of the director's tilt against the normal (zero on the exact surface, of the
/// order of the element's angle on a faceted curved mesh) is dropped: a membrane strain gives
/// no transverse shear strain and vice versa, and the membrane strain is measured in the
/// surface. Returns `None` when the base is singular.
pub fn covariant_to_lamina(ar: &V3, as_: &V3, d: &V3, frame: &[V3; 3]) -> Option<Matrix5> {
    // 2x2 metric and its inverse
    let g = nalgebra::Matrix2::new(ar.dot(ar), ar.dot(as_), as_.dot(ar), as_.dot(as_));
    let gi = g.try_inverse()?;
    let up = [
        ar * gi[(0, 0)] + as_ * gi[(0, 1)],
        ar * gi[(1, 0)] + as_ * gi[(1, 1)],
    ];
    let c = |a: usize, i: usize| up[a].dot(&frame[i]);
    let dn = d.dot(&frame[2]);
    if dn <= 0.0 {
        return None;
    }
    const PAIRS: [(usize, usize, f64); 3] = [(0, 0, 1.0), (1, 1, 1.0), (0, 1, 2.0)];
    let mut t = Matrix5::zeros();
    for (row, &(i, j, f)) in PAIRS.iter().enumerate() {
        t[(row, 0)] = f * c(0, i) * c(0, j);
        t[(row, 1)] = f * c(1, i) * c(1, j);
        t[(row, 2)] = f * 0.5 * (c(0, i) * c(1, j) + c(1, i) * c(0, j));
    }
    for i in 0..2 {
        t[(3 + i, 3)] = c(0, i) / dn;
        t[(3 + i, 4)] = c(1, i) / dn;
    }
    Some(t)
}

#[cfg(test)]
mod tests {
    use super::super::M3;
    use super::*;

    #[test]
    fn transformation_reproduces_a_surface_strain_tensor() {
        // sheared, stretched tangent base in a rotated plane; E_ab = A_a . eps A_b for an
        // in-plane strain tensor eps must map back to t_i . eps t_j
        let rot = super::super::rotation::rotation_from_vector(&V3::new(0.3, -0.5, 0.2));
        let ar = rot * V3::new(2.0, 0.3, 0.0);
        let as_ = rot * V3::new(-0.4, 1.5, 0.0);
        let t1 = ar.normalize();
        let t3 = ar.cross(&as_).normalize();
        let frame = [t1, t3.cross(&t1), t3];
        let eps = rot * M3::new(1.0, 0.2, 0.0, 0.2, -0.5, 0.0, 0.0, 0.0, 0.0) * rot.transpose();
        let cov = |a: &V3, b: &V3| a.dot(&(eps * b));
        let e = nalgebra::SVector::<f64, 5>::new(
            cov(&ar, &ar),
            cov(&as_, &as_),
            2.0 * cov(&ar, &as_),
            0.0,
            0.0,
        );
        let t = covariant_to_lamina(&ar, &as_, &t3, &frame).unwrap();
        let local = t * e;
        let (f1, f2) = (frame[0], frame[1]);
        let want = [cov(&f1, &f1), cov(&f2, &f2), 2.0 * cov(&f1, &f2), 0.0, 0.0];
        for k in 0..5 {
            assert!(
                (local[k] - want[k]).abs() < 1e-12,
                "{k}: {} {}",
                local[k],
                want[k]
            );
        }
        // transverse shear: gamma_a = A_a . g, local 2 e_i3 = t_i . g for a shear vector g
        let gv = frame[0] * 0.3 - frame[1] * 0.7;
        let e = nalgebra::SVector::<f64, 5>::new(0.0, 0.0, 0.0, ar.dot(&gv), as_.dot(&gv));
        let local = t * e;
        assert!((local[3] - 0.3).abs() < 1e-12 && (local[4] + 0.7).abs() < 1e-12);
    }
}
