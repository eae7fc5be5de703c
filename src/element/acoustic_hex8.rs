//! 8-node linear brick acoustic element (pressure formulation) for the tyre air cavity
//! (Section 3.4 of the paper: "8-node linear brick acoustic elements").
//!
//! # Formulation
//!
//! The acoustic pressure `p` of an inviscid, compressible gas at rest (bulk modulus `K`,
//! density `rho`) obeys the Helmholtz / wave equation `(1/K) p'' - div((1/rho) grad p) = 0`.
//! Multiplying by a test function `w`, integrating over the element and integrating by parts
//! gives the weak form (Zienkiewicz & Taylor, "The Finite Element Method", vol. 1, ch. 19,
//! coupled fluid-structure problems; Everstine 1981, "A symmetric potential formulation for
//! fluid-structure interaction", J. Sound Vib. 79):
//!
//! ```text
//!   int (1/K) w p'' dV + int (1/rho) grad w . grad p dV = int_Gamma (1/rho) w dp/dn dGamma
//! ```
//!
//! With `p = N p_e` (trilinear shape functions `N`) this gives the element matrices
//!
//! ```text
//!   K_f = (1/rho) int grad N^T grad N dV     ("stiffness" from the gradient, m^4/kg)
//!   M_f = (1/K)   int N^T N dV               ("mass" from the compressibility 1/K, m^3/Pa)
//! ```
//!
//! so that `M_f p'' + K_f p = q`, with `q` the boundary term (the structural coupling
//! `-S^T u''`, see [`crate::assembly::coupling`]). Both are integrated with 2 x 2 x 2 Gauss
//! points: exact for `M_f` and for `K_f` on parallelepipeds, and full rank (no hourglass
//! modes) on any undistorted or moderately distorted brick. The only zero-energy mode of
//! `K_f` is the constant pressure.
//!
//! # Node numbering
//!
//! ```text
//!            7 ------------ 6            natural coordinates (xi, eta, zeta) in [-1, 1]^3
//!           /|             /|
//!          / |            / |            node  xi  eta zeta
//!         4 ------------ 5  |             0    -1  -1  -1
//!         |  |           |  |             1    +1  -1  -1
//!         |  3 ----------|- 2             2    +1  +1  -1
//!         | /            | /              3    -1  +1  -1
//!         |/             |/               4    -1  -1  +1
//!         0 ------------ 1                5    +1  -1  +1
//!                                         6    +1  +1  +1
//!      zeta                               7    -1  +1  +1
//!       |  eta
//!       | /          The physical element must have a positive Jacobian
//!       |/           det(d x / d(xi, eta, zeta)) > 0 at every Gauss point, i.e. nodes 0-1-2-3
//!       +---- xi     run anticlockwise seen from the side of nodes 4-5-6-7.
//! ```
//!
//! Local matrices are 8 x 8, column-major (nalgebra), one pressure DOF per node in node order.

use nalgebra::{Matrix3, SMatrix, Vector3};

use super::Element;
use crate::geometry::Vec3;

/// An 8 x 8 local acoustic matrix (column-major).
pub type Hex8Matrix = SMatrix<f64, 8, 8>;

/// Natural coordinates of the eight nodes (see the drawing in the module documentation).
pub const HEX8_NODE_COORDS: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// The six faces as local node lists, ordered so that `(x1 - x0) x (x3 - x0)` points out of a
/// positive-Jacobian element (the same convention as [`crate::mesh::ShellQuad`]):
/// `zeta = -1, zeta = +1, eta = -1, eta = +1, xi = -1, xi = +1`.
pub const HEX8_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [3, 7, 6, 2],
    [0, 4, 7, 3],
    [1, 2, 6, 5],
];

/// Gauss abscissa of the 2-point rule, `1/sqrt(3)` (weights 1).
const GAUSS_2: f64 = 0.577_350_269_189_625_8;

/// An acoustic medium: the gas in the tyre (Section 3.4: K = 450 kPa, rho = 3.818 kg/m3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AcousticMaterial {
    /// Adiabatic bulk modulus K (Pa).
    pub bulk_modulus: f64,
    /// Density rho (kg/m3).
    pub density: f64,
}

impl AcousticMaterial {
    /// The paper's inflation gas (Section 3.4): air at 20 C and 2.2e5 Pa gauge.
    pub const PAPER_TYRE_AIR: AcousticMaterial = AcousticMaterial {
        bulk_modulus: 450e3,
        density: 3.818,
    };

    /// Speed of sound c = sqrt(K / rho) (m/s) (Kinsler et al., "Fundamentals of Acoustics",
    /// 4th ed., ch. 5).
    pub fn sound_speed(&self) -> f64 {
        (self.bulk_modulus / self.density).sqrt()
    }
}

/// A degenerate or inverted brick.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum AcousticElementError {
    /// The Jacobian determinant is not positive at a Gauss point.
    #[error("acoustic brick has a non-positive Jacobian determinant {det:.3e} m3 at natural point {point:?}: the element is inverted or degenerate; order nodes 0-1-2-3 anticlockwise seen from nodes 4-5-6-7")]
    NonPositiveJacobian {
        /// det J (m3).
        det: f64,
        /// Natural coordinates of the Gauss point.
        point: [f64; 3],
    },
    /// A material value that is not positive and finite.
    #[error("acoustic material {field} = {value} must be positive and finite")]
    BadMaterial {
        /// Which value.
        field: &'static str,
        /// The value.
        value: f64,
    },
}

/// The two local matrices of one brick.
#[derive(Debug, Clone, PartialEq)]
pub struct AcousticHex8Matrices {
    /// `K_f = (1/rho) int grad N^T grad N dV` (m^4/kg).
    pub stiffness: Hex8Matrix,
    /// `M_f = (1/K) int N^T N dV` (m^3 / Pa).
    pub mass: Hex8Matrix,
}

/// An 8-node brick of an acoustic mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AcousticHex8 {
    /// Node numbers within the acoustic part, in the order of the module drawing.
    pub nodes: [usize; 8],
}

impl Element for AcousticHex8 {
    const NODES: usize = 8;
    const DOFS_PER_NODE: usize = 1;

    fn nodes(&self) -> &[usize] {
        &self.nodes
    }
}

/// Trilinear shape functions `N_a = (1 + xi xi_a)(1 + eta eta_a)(1 + zeta zeta_a) / 8`.
#[inline]
pub fn shape_functions(xi: [f64; 3]) -> [f64; 8] {
    let mut n = [0.0; 8];
    for (a, c) in HEX8_NODE_COORDS.iter().enumerate() {
        n[a] = 0.125 * (1.0 + xi[0] * c[0]) * (1.0 + xi[1] * c[1]) * (1.0 + xi[2] * c[2]);
    }
    n
}

/// Derivatives `dN_a / d(xi, eta, zeta)`.
#[inline]
pub fn shape_derivatives(xi: [f64; 3]) -> [[f64; 3]; 8] {
    let mut d = [[0.0; 3]; 8];
    for (a, c) in HEX8_NODE_COORDS.iter().enumerate() {
        let f = [1.0 + xi[0] * c[0], 1.0 + xi[1] * c[1], 1.0 + xi[2] * c[2]];
        d[a] = [
            0.125 * c[0] * f[1] * f[2],
            0.125 * f[0] * c[1] * f[2],
            0.125 * f[0] * f[1] * c[2],
        ];
    }
    d
}

/// Jacobian `J_ij = d x_j / d xi_i` at natural point `xi` (rows: xi, eta, zeta).
#[inline]
pub fn jacobian(coords: &[Vec3; 8], xi: [f64; 3]) -> Matrix3<f64> {
    let d = shape_derivatives(xi);
    let mut j = Matrix3::zeros();
    for a in 0..8 {
        for r in 0..3 {
            for c in 0..3 {
                j[(r, c)] += d[a][r] * coords[a][c];
            }
        }
    }
    j
}

/// Physical point of natural coordinates `xi`.
#[inline]
pub fn map_point(coords: &[Vec3; 8], xi: [f64; 3]) -> Vec3 {
    let n = shape_functions(xi);
    let mut x = [0.0; 3];
    for a in 0..8 {
        for c in 0..3 {
            x[c] += n[a] * coords[a][c];
        }
    }
    x
}

/// Physical gradients `dN_a / dx` and `det J` at natural point `xi`.
pub fn shape_gradients(
    coords: &[Vec3; 8],
    xi: [f64; 3],
) -> Result<([[f64; 3]; 8], f64), AcousticElementError> {
    let j = jacobian(coords, xi);
    let det = j.determinant();
    if det.is_nan() || det <= 0.0 {
        return Err(AcousticElementError::NonPositiveJacobian { det, point: xi });
    }
    let jinv = j
        .try_inverse()
        .ok_or(AcousticElementError::NonPositiveJacobian { det, point: xi })?;
    let d = shape_derivatives(xi);
    let mut g = [[0.0; 3]; 8];
    for a in 0..8 {
        // dN/dx = J^-1 dN/dxi
        let v = jinv * Vector3::new(d[a][0], d[a][1], d[a][2]);
        g[a] = [v[0], v[1], v[2]];
    }
    Ok((g, det))
}

/// The 2 x 2 x 2 Gauss points (weights all 1).
fn gauss_points() -> impl Iterator<Item = [f64; 3]> {
    let g = [-GAUSS_2, GAUSS_2];
    (0..8).map(move |k| [g[k & 1], g[(k >> 1) & 1], g[(k >> 2) & 1]])
}

impl AcousticHex8 {
    /// Stiffness and mass of the brick with node coordinates `coords` (2 x 2 x 2 Gauss).
    pub fn matrices(
        coords: &[Vec3; 8],
        material: &AcousticMaterial,
    ) -> Result<AcousticHex8Matrices, AcousticElementError> {
        for (field, value) in [
            ("bulk_modulus", material.bulk_modulus),
            ("density", material.density),
        ] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(AcousticElementError::BadMaterial { field, value });
            }
        }
        let mut stiffness = Hex8Matrix::zeros();
        let mut mass = Hex8Matrix::zeros();
        let inv_rho = 1.0 / material.density;
        let inv_k = 1.0 / material.bulk_modulus;
        for xi in gauss_points() {
            let (g, det) = shape_gradients(coords, xi)?;
            let n = shape_functions(xi);
            for b in 0..8 {
                for a in 0..8 {
                    let gg = g[a][0] * g[b][0] + g[a][1] * g[b][1] + g[a][2] * g[b][2];
                    stiffness[(a, b)] += inv_rho * gg * det;
                    mass[(a, b)] += inv_k * n[a] * n[b] * det;
                }
            }
        }
        Ok(AcousticHex8Matrices { stiffness, mass })
    }

    /// Volume of the brick (2 x 2 x 2 Gauss, exact for the trilinear map).
    pub fn volume(coords: &[Vec3; 8]) -> Result<f64, AcousticElementError> {
        let mut v = 0.0;
        for xi in gauss_points() {
            let (_, det) = shape_gradients(coords, xi)?;
            v += det;
        }
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const AIR: AcousticMaterial = AcousticMaterial::PAPER_TYRE_AIR;

    /// A strongly distorted but valid brick.
    fn distorted() -> [Vec3; 8] {
        [
            [0.0, 0.0, 0.0],
            [1.1, 0.1, -0.05],
            [1.3, 0.9, 0.1],
            [-0.1, 1.0, 0.05],
            [0.1, -0.1, 0.8],
            [0.9, 0.05, 1.2],
            [1.2, 1.1, 0.9],
            [0.05, 0.8, 1.05],
        ]
    }

    fn unit_cube() -> [Vec3; 8] {
        let mut c = [[0.0; 3]; 8];
        for (a, n) in HEX8_NODE_COORDS.iter().enumerate() {
            c[a] = [0.5 * (n[0] + 1.0), 0.5 * (n[1] + 1.0), 0.5 * (n[2] + 1.0)];
        }
        c
    }

    #[test]
    fn constant_pressure_is_the_only_zero_energy_mode() {
        for coords in [unit_cube(), distorted()] {
            let m = AcousticHex8::matrices(&coords, &AIR).unwrap();
            let k = m.stiffness;
            assert!((k - k.transpose()).abs().max() < 1e-14 * k.abs().max());
            let ones = SMatrix::<f64, 8, 1>::repeat(1.0);
            assert!((k * ones).abs().max() < 1e-13 * k.abs().max());
            let mut ev: Vec<f64> = k.symmetric_eigenvalues().iter().copied().collect();
            ev.sort_by(f64::total_cmp);
            let scale = ev[7];
            assert!(ev[0].abs() < 1e-12 * scale, "{ev:?}");
            // the second eigenvalue is clearly positive: no hourglass mode
            assert!(ev[1] > 1e-3 * scale, "{ev:?}");
        }
    }

    #[test]
    fn mass_sums_to_volume_over_bulk_modulus() {
        let coords = distorted();
        let m = AcousticHex8::matrices(&coords, &AIR).unwrap();
        let v = AcousticHex8::volume(&coords).unwrap();
        // independent volume: the brick split into 6 tetrahedra is exact only for planar faces,
        // so check against the unit cube and a parallelepiped; here: sum = V/K
        assert!((m.mass.sum() - v / AIR.bulk_modulus).abs() < 1e-14 * v / AIR.bulk_modulus);
        let cube = unit_cube();
        let mc = AcousticHex8::matrices(&cube, &AIR).unwrap();
        assert!((mc.mass.sum() - 1.0 / AIR.bulk_modulus).abs() < 1e-15);
        // consistent mass of the unit cube: M_00 = V/(27 K) (8/216 of V, tensor product of
        // the 1-D consistent mass h/3)
        assert!((mc.mass[(0, 0)] - 1.0 / (27.0 * AIR.bulk_modulus)).abs() < 1e-18);
        assert!(mc.mass.symmetric_eigenvalues().min() > 0.0);
    }

    #[test]
    fn linear_pressure_energy_is_exact_on_a_distorted_brick() {
        let coords = distorted();
        let m = AcousticHex8::matrices(&coords, &AIR).unwrap();
        let v = AcousticHex8::volume(&coords).unwrap();
        let g = [3.0, -2.0, 0.5];
        let p = SMatrix::<f64, 8, 1>::from_fn(|a, _| {
            7.0 + g[0] * coords[a][0] + g[1] * coords[a][1] + g[2] * coords[a][2]
        });
        let energy = (p.transpose() * m.stiffness * p)[0];
        let exact = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) * v / AIR.density;
        assert!(
            (energy - exact).abs() < 1e-12 * exact,
            "{energy} vs {exact}"
        );
    }

    /// Irons' patch test: a 2 x 2 x 2 patch of distorted bricks (interior node moved off
    /// centre, boundary mid-nodes perturbed), the linear field prescribed on the boundary nodes;
    /// the solved interior pressure must reproduce the linear field (Zienkiewicz & Taylor,
    /// vol. 1, ch. 10 "The patch test").
    #[test]
    fn irons_patch_test_with_distorted_bricks() {
        let idx = |i: usize, j: usize, k: usize| i + 3 * j + 9 * k;
        let mut x = vec![[0.0; 3]; 27];
        for k in 0..3 {
            for j in 0..3 {
                for i in 0..3 {
                    let mut p = [0.5 * i as f64, 0.6 * j as f64, 0.4 * k as f64];
                    // deterministic perturbation of all but the corner nodes
                    let corner = (i == 0 || i == 2) && (j == 0 || j == 2) && (k == 0 || k == 2);
                    if !corner {
                        let s = (i * 7 + j * 3 + k * 5) as f64;
                        p[0] += 0.06 * (s * 1.3).sin();
                        p[1] += 0.05 * (s * 0.7).cos();
                        p[2] += 0.04 * (s * 2.1).sin();
                    }
                    x[idx(i, j, k)] = p;
                }
            }
        }
        let mut k_global = nalgebra::DMatrix::<f64>::zeros(27, 27);
        for k in 0..2 {
            for j in 0..2 {
                for i in 0..2 {
                    let nodes = [
                        idx(i, j, k),
                        idx(i + 1, j, k),
                        idx(i + 1, j + 1, k),
                        idx(i, j + 1, k),
                        idx(i, j, k + 1),
                        idx(i + 1, j, k + 1),
                        idx(i + 1, j + 1, k + 1),
                        idx(i, j + 1, k + 1),
                    ];
                    let coords = nodes.map(|n| x[n]);
                    let m = AcousticHex8::matrices(&coords, &AIR).unwrap();
                    for b in 0..8 {
                        for a in 0..8 {
                            k_global[(nodes[a], nodes[b])] += m.stiffness[(a, b)];
                        }
                    }
                }
            }
        }
        let field = |p: &Vec3| 1.5 - 2.0 * p[0] + 0.7 * p[1] + 3.0 * p[2];
        let centre = idx(1, 1, 1);
        // K_cc p_c = - sum_b K_cb p_b over the prescribed boundary nodes
        let rhs: f64 = (0..27)
            .filter(|&b| b != centre)
            .map(|b| -k_global[(centre, b)] * field(&x[b]))
            .sum();
        let p_centre = rhs / k_global[(centre, centre)];
        assert!(
            (p_centre - field(&x[centre])).abs() < 1e-12,
            "{p_centre} vs {}",
            field(&x[centre])
        );
    }

    /// The element gradient `grad N p` against central finite differences of the interpolated
    /// field in physical space (point located by Newton on the trilinear map).
    #[test]
    fn gradient_matches_finite_differences_of_the_interpolated_field() {
        let coords = distorted();
        let p: [f64; 8] = [1.0, -2.0, 0.5, 3.0, 0.0, 1.5, -1.0, 2.5];
        let interp_at_x = |x: Vec3| -> f64 {
            // invert x(xi) by Newton
            let mut xi = [0.0; 3];
            for _ in 0..50 {
                let r = map_point(&coords, xi);
                let j = jacobian(&coords, xi);
                let d = Vector3::new(x[0] - r[0], x[1] - r[1], x[2] - r[2]);
                // x = J^T dxi  (J_ij = dx_j/dxi_i)
                let dxi = j.transpose().try_inverse().unwrap() * d;
                for c in 0..3 {
                    xi[c] += dxi[c];
                }
                if dxi.norm() < 1e-15 {
                    break;
                }
            }
            let n = shape_functions(xi);
            (0..8).map(|a| n[a] * p[a]).sum()
        };
        let xi0 = [0.3, -0.2, 0.45];
        let x0 = map_point(&coords, xi0);
        let (g, _) = shape_gradients(&coords, xi0).unwrap();
        let h = 1e-6;
        for c in 0..3 {
            let mut xp = x0;
            let mut xm = x0;
            xp[c] += h;
            xm[c] -= h;
            let fd = (interp_at_x(xp) - interp_at_x(xm)) / (2.0 * h);
            let an: f64 = (0..8).map(|a| g[a][c] * p[a]).sum();
            assert!(
                (fd - an).abs() < 1e-6 * an.abs().max(1.0),
                "{c}: {fd} vs {an}"
            );
        }
    }

    #[test]
    fn inverted_brick_and_bad_material_are_errors() {
        let mut c = unit_cube();
        c.swap(0, 4);
        c.swap(1, 5);
        c.swap(2, 6);
        c.swap(3, 7);
        assert!(matches!(
            AcousticHex8::matrices(&c, &AIR),
            Err(AcousticElementError::NonPositiveJacobian { .. })
        ));
        let bad = AcousticMaterial {
            bulk_modulus: -1.0,
            density: 1.0,
        };
        assert!(matches!(
            AcousticHex8::matrices(&unit_cube(), &bad),
            Err(AcousticElementError::BadMaterial { .. })
        ));
    }

    #[test]
    fn face_orientation_is_outward() {
        let c = unit_cube();
        let centre = [0.5, 0.5, 0.5];
        for f in HEX8_FACES {
            let x: Vec<Vec3> = f.iter().map(|&a| c[a]).collect();
            let n = crate::geometry::cross(
                crate::geometry::sub(x[1], x[0]),
                crate::geometry::sub(x[3], x[0]),
            );
            let out: f64 = (0..3).map(|k| n[k] * (x[0][k] - centre[k])).sum();
            assert!(out > 0.0, "{f:?}");
        }
    }
}
