//! The reduced (subspace) damped model: projection of the linearized equations of motion onto
//! a basis of undamped modes (plus correction vectors), complex modes, and the modal
//! decomposition the subspace FRFs are evaluated from (Section 4.1–4.2: "the real eigenvectors
//! of the undamped eigenvalue analysis are used to define the projection subspace").
//!
//! The physical system, linearized about the inflated state, is
//!
//! ```text
//!   M u'' + C u' + (K + j H) u = f,
//! ```
//!
//! with `K` the tangent stiffness (unsymmetric: follower pressure; structural–acoustic u–p
//! coupling), `M` the mass (unsymmetric in the u–p form), `C` the viscous sidewall dashpots and
//! `H` the hysteretic part, `H = eta K_material` for a material with `E* = E'(1 + j eta)`
//! (Eqs. 23–24). With `u = T q` for an n x m basis `T` and Galerkin projection, the m x m
//! reduced matrices are `T^T A T`.
//!
//! Complex modes solve `(lambda^2 M_r + lambda C_r + K_r + j H_r) q = 0` through the first-order
//! form `z' = A z`, `A = [0 I; -M_r^-1 (K_r + j H_r), -M_r^-1 C_r]`. A mode is reported with
//! its damped natural frequency `Im(lambda) / 2 pi` and damping ratio `-Re(lambda) / |lambda|`
//! (fraction of critical, exact for a viscous single-DOF system, Eq. 25). Hysteretic damping
//! makes the roots come in pairs `lambda`, `-conj(lambda)`-like with one growing root; only
//! the physical roots with `Im(lambda) > 0` and `Re(lambda) <= 0` are modes. The full
//! eigendecomposition `A = V diag(lambda) V^-1` is kept for the FRFs: with a
//! frequency-independent `K + j H` it gives the exact steady-state response at any frequency,
//! `(j w I - A)^-1 = V diag(1 / (j w - lambda)) V^-1` (the partial-fraction form; the non-physical
//! roots are part of it).

use faer::linalg::solvers::DenseSolveCore;
use faer::prelude::*;
use faer::sparse::SparseColMatRef;
use faer::{c64, Mat, MatRef};

use crate::error::{Error, Result};

/// `L^T A R` for a sparse `A` (n x n) and dense bases `L`, `R` (n x m), visiting only the
/// rows of `A` that hold entries: O(nnz(A) m + rows(A) m^2).
pub fn sparse_gram(
    a: SparseColMatRef<'_, usize, f64>,
    left: MatRef<'_, f64>,
    right: MatRef<'_, f64>,
) -> Mat<f64> {
    let n = a.nrows();
    assert_eq!(left.nrows(), n);
    assert_eq!(right.nrows(), n);
    let (ml, mr) = (left.ncols(), right.ncols());
    // rows holding entries
    let mut row_slot = vec![usize::MAX; n];
    let mut rows = Vec::new();
    for j in 0..a.ncols() {
        for &i in a.row_idx_of_col_raw(j) {
            if row_slot[i] == usize::MAX {
                row_slot[i] = rows.len();
                rows.push(i);
            }
        }
    }
    // Y = (A R) restricted to those rows
    let mut y = Mat::<f64>::zeros(rows.len(), mr);
    for k in 0..mr {
        let rk = right.col(k);
        let mut yk = y.col_mut(k);
        for j in 0..a.ncols() {
            let rj = rk[j];
            if rj == 0.0 {
                continue;
            }
            for (&i, &v) in a.row_idx_of_col_raw(j).iter().zip(a.val_of_col(j)) {
                yk[row_slot[i]] += v * rj;
            }
        }
    }
    let mut l_rows = Mat::<f64>::zeros(rows.len(), ml);
    for k in 0..ml {
        for (s, &i) in rows.iter().enumerate() {
            l_rows[(s, k)] = left[(i, k)];
        }
    }
    l_rows.transpose() * &y
}

/// Real eigenpairs `A x = lambda x` of a real square matrix whose wanted eigenvalues are real
/// (the reduced undamped problems: unsymmetric through the follower pressure and the u-p
/// coupling, but conservative in the range of interest). Returns the `count` eigenvalues of
/// smallest real part, ascending, and real unit eigenvectors. A dense eigen solver returns
/// arbitrary complex combinations within a degenerate eigenspace (the double modes of the
/// axisymmetric tyre); since for a real eigenvalue both the real and imaginary parts of an
/// eigenvector are eigenvectors, each cluster of equal eigenvalues gets the dominant real
/// basis of the span of those parts (SVD through the Gram matrix), which keeps the pair.
/// An eigenvalue with a relative imaginary part above `1e-6` is an error: it means flutter.
pub fn real_eigen(a: MatRef<'_, f64>, count: usize) -> Result<(Vec<f64>, Mat<f64>)> {
    let eig = real_eigen_skipping_flutter(a, count)?;
    if let Some(l) = eig.flutter.first() {
        return Err(Error::Solve(format!(
            "eigenvalue {:.6e}{:+.6e}j is complex: two modes flutter (non-conservative coupling)",
            l.re, l.im
        )));
    }
    Ok((eig.values, eig.vectors))
}

/// The real eigenpairs of [`real_eigen`] with the complex ones set aside instead of refused.
#[derive(Debug, Clone)]
pub struct RealEigenpairs {
    /// The `count` (or fewer) real eigenvalues of smallest real part, ascending.
    pub values: Vec<f64>,
    /// Their real unit eigenvectors, one column each.
    pub vectors: Mat<f64>,
    /// The complex eigenvalues met below the last returned real one (both members of each
    /// conjugate pair): flutter of two modes, left out of `values`.
    pub flutter: Vec<c64>,
    /// The real invariant subspace of each flutter pair: `(Re lambda, unit vector)` for the
    /// real and the imaginary part of its eigenvector (the second orthogonalized to the first),
    /// so that a caller that builds a basis from the eigenvectors loses no direction.
    pub flutter_subspace: Vec<(f64, Vec<f64>)>,
}

/// [`real_eigen`] that leaves complex eigenvalues (flutter pairs) out and lists them, so that the
/// caller can refuse them only where it reports modes: a reduced problem of the open band's
/// non-conservative follower pressure can have a flutter pair far above the band of interest.
pub fn real_eigen_skipping_flutter(a: MatRef<'_, f64>, count: usize) -> Result<RealEigenpairs> {
    let m = a.nrows();
    let evd = a
        .eigen()
        .map_err(|e| Error::Solve(format!("dense eigen solve failed: {e:?}")))?;
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&x, &y| evd.S()[x].re.total_cmp(&evd.S()[y].re));
    let scale = order
        .iter()
        .map(|&k| evd.S()[k].norm())
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let mut values = Vec::new();
    let mut vectors: Vec<Vec<f64>> = Vec::new();
    let mut flutter = Vec::new();
    let mut flutter_subspace = Vec::new();
    let mut k = 0;
    while k < m && values.len() < count {
        let l0 = evd.S()[order[k]];
        let tol = 1e-7 * l0.norm().max(1e-12 * scale);
        let mut j = k + 1;
        while j < m && (evd.S()[order[j]] - l0).norm() <= tol {
            j += 1;
        }
        let is_complex = |l: c64| l.im.abs() > 1e-6 * l.norm().max(1e-12 * scale);
        if order[k..j].iter().any(|&idx| is_complex(evd.S()[idx])) {
            // a conjugate pair sorts as two neighbours of equal real part (the cluster above
            // holds both when their imaginary parts are small; otherwise they come one by one)
            for &idx in &order[k..j] {
                let l = evd.S()[idx];
                flutter.push(l);
                if l.im > 0.0 {
                    let u = evd.U().col(idx);
                    let re: Vec<f64> = (0..m).map(|i| u[i].re).collect();
                    let im: Vec<f64> = (0..m).map(|i| u[i].im).collect();
                    let unit = |v: Vec<f64>| {
                        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                        (n > 0.0).then(|| v.iter().map(|x| x / n).collect::<Vec<f64>>())
                    };
                    if let Some(e1) = unit(re) {
                        let c: f64 = e1.iter().zip(&im).map(|(a, b)| a * b).sum();
                        let rest: Vec<f64> = im.iter().zip(&e1).map(|(b, a)| b - c * a).collect();
                        flutter_subspace.push((l.re, e1));
                        if let Some(e2) = unit(rest) {
                            flutter_subspace.push((l.re, e2));
                        }
                    }
                }
            }
            k = j;
            continue;
        }
        let g = j - k;
        // B = [Re U_g, Im U_g]; the g dominant directions of its column space
        let b = Mat::<f64>::from_fn(m, 2 * g, |i, c| {
            let z = evd.U()[(i, order[k + c % g])];
            if c < g {
                z.re
            } else {
                z.im
            }
        });
        let gram = b.transpose() * &b;
        let gram = Mat::<f64>::from_fn(2 * g, 2 * g, |i, j| 0.5 * (gram[(i, j)] + gram[(j, i)]));
        let sev = gram
            .self_adjoint_eigen(faer::Side::Lower)
            .map_err(|e| Error::Solve(format!("eigenspace basis: {e:?}")))?;
        for c in 0..g {
            // eigenvalues ascending: the largest g are the last
            let w = sev.U().col(2 * g - 1 - c);
            let v = &b * w;
            let norm = v.norm_l2().max(f64::MIN_POSITIVE);
            vectors.push((0..m).map(|i| v[i] / norm).collect());
            values.push(evd.S()[order[k + c]].re);
        }
        k = j;
    }
    let mut x = Mat::<f64>::zeros(m, vectors.len());
    for (c, v) in vectors.iter().enumerate() {
        for (i, vi) in v.iter().enumerate() {
            x[(i, c)] = *vi;
        }
    }
    Ok(RealEigenpairs {
        values,
        vectors: x,
        flutter,
        flutter_subspace,
    })
}

/// Reduced matrices of a damped second-order system.
#[derive(Debug, Clone)]
pub struct ReducedModel {
    /// `M_r` (m x m).
    pub mass: Mat<f64>,
    /// `K_r` (m x m).
    pub stiffness: Mat<f64>,
    /// `C_r` (m x m).
    pub viscous: Mat<f64>,
    /// `H_r` (m x m): the imaginary part of the complex stiffness.
    pub hysteretic: Mat<f64>,
}

/// One complex mode.
#[derive(Debug, Clone)]
pub struct ComplexMode {
    /// Eigenvalue lambda (1/s).
    pub eigenvalue: c64,
    /// Damped natural frequency Im(lambda) / 2 pi (Hz).
    pub damped_frequency_hz: f64,
    /// Undamped natural frequency |lambda| / 2 pi (Hz).
    pub natural_frequency_hz: f64,
    /// Damping ratio -Re(lambda) / |lambda| (fraction of critical).
    pub damping_ratio: f64,
    /// Reduced mode shape (displacement part, length m), normalized to unit max modulus.
    pub shape: Vec<c64>,
    /// The block of the reduced system the mode belongs to (0 for a single system; the
    /// harmonic's block on the cyclic path).
    pub block: usize,
    /// After refinement to an exact eigenpair of the block's u-p equations
    /// ([`crate::solve::refine`]): the larger componentwise backward error of its rows.
    pub backward_error: Option<f64>,
}

/// The eigendecomposition of the first-order form, kept for FRFs.
#[derive(Debug, Clone)]
pub struct StateSpaceDecomposition {
    /// All 2m eigenvalues.
    pub eigenvalues: Vec<c64>,
    /// Displacement rows of the right eigenvectors, `[I 0] V` (m x 2m).
    pub displacement_modes: Mat<c64>,
    /// `V^-1 [0; M_r^-1]` (2m x m): maps a reduced force to modal participations.
    pub participation: Mat<c64>,
    /// Condition estimate of the eigenvector matrix, `|V|_F |V^-1|_F / (2m)` (1 for a
    /// unitary V): large when roots nearly coincide with nearly parallel eigenvectors (a
    /// defective pair, e.g. the static uniform-pressure mode of a closed cavity, a double
    /// root at 0), where the partial fractions lose accuracy.
    pub condition: f64,
}

/// Above this [`StateSpaceDecomposition::condition`] the partial fractions are not trusted
/// and [`ResponseSolver`] solves the reduced dynamic stiffness per frequency instead.
pub const PARTIAL_FRACTION_CONDITION_LIMIT: f64 = 1e6;

/// How reduced responses are evaluated: partial fractions of the first-order form (O(m) per
/// frequency and force after one O(m^3) decomposition) when its eigenvectors are well
/// conditioned, else a dense LU solve of `K + jH - w^2 M + j w C` per frequency (exact for any
/// spectrum).
#[derive(Debug, Clone)]
pub enum ResponseSolver<'a> {
    /// Partial fractions.
    PartialFractions(StateSpaceDecomposition),
    /// Dense solve per frequency.
    Dense(&'a ReducedModel),
}

impl ResponseSolver<'_> {
    /// Reduced response `q(w)` to the reduced force `f_r`.
    pub fn response(&self, w: f64, f_r: &[c64]) -> Result<Vec<c64>> {
        match self {
            ResponseSolver::PartialFractions(d) => Ok(d.response(w, f_r)),
            ResponseSolver::Dense(m) => m.solve_at(w, f_r),
        }
    }
}

impl ReducedModel {
    /// Number of reduced coordinates.
    pub fn size(&self) -> usize {
        self.mass.nrows()
    }

    fn check(&self) -> Result<()> {
        let m = self.size();
        for (name, a) in [
            ("stiffness", &self.stiffness),
            ("viscous", &self.viscous),
            ("hysteretic", &self.hysteretic),
        ] {
            if a.nrows() != m || a.ncols() != m {
                return Err(Error::Solve(format!(
                    "reduced {name} matrix is {}x{}, the mass is {m}x{m}",
                    a.nrows(),
                    a.ncols()
                )));
            }
        }
        Ok(())
    }

    /// The first-order system matrix `A = [0 I; -M^-1 (K + jH), -M^-1 C]` and `M^-1`.
    fn state_matrix(&self) -> Result<(Mat<c64>, Mat<c64>)> {
        self.check()?;
        let m = self.size();
        let lu = self.mass.partial_piv_lu();
        let minv = lu.inverse();
        if !minv.norm_max().is_finite() {
            return Err(Error::Solve("the reduced mass matrix is singular".into()));
        }
        let mk = &minv * &self.stiffness;
        let mh = &minv * &self.hysteretic;
        let mc = &minv * &self.viscous;
        let mut a = Mat::<c64>::zeros(2 * m, 2 * m);
        for i in 0..m {
            a[(i, m + i)] = c64::new(1.0, 0.0);
        }
        for j in 0..m {
            for i in 0..m {
                a[(m + i, j)] = c64::new(-mk[(i, j)], -mh[(i, j)]);
                a[(m + i, m + j)] = c64::new(-mc[(i, j)], 0.0);
            }
        }
        let minv_c = Mat::<c64>::from_fn(m, m, |i, j| c64::new(minv[(i, j)], 0.0));
        Ok((a, minv_c))
    }

    /// Eigendecomposition of the first-order form (all 2m roots) for FRFs.
    pub fn decompose(&self) -> Result<StateSpaceDecomposition> {
        let m = self.size();
        let (a, minv) = self.state_matrix()?;
        let evd = a
            .eigen()
            .map_err(|e| Error::Solve(format!("complex eigen solve failed: {e:?}")))?;
        let v = evd.U().to_owned();
        let lambdas: Vec<c64> = (0..2 * m).map(|k| evd.S()[k]).collect();
        let vinv = v.partial_piv_lu().inverse();
        if !vinv.norm_max().is_finite() {
            return Err(Error::Solve(
                "the reduced model is defective (eigenvectors not independent)".into(),
            ));
        }
        // V^-1 [0; M^-1]
        let participation = vinv.get(.., m..2 * m) * &minv;
        let displacement_modes = v.get(0..m, ..).to_owned();
        let condition = v.norm_l2() * vinv.norm_l2() / (2 * m) as f64;
        Ok(StateSpaceDecomposition {
            eigenvalues: lambdas,
            displacement_modes,
            participation,
            condition,
        })
    }

    /// The response evaluator for FRFs: partial fractions when the decomposition is well
    /// conditioned ([`PARTIAL_FRACTION_CONDITION_LIMIT`]), dense solves otherwise.
    /// A failed decomposition (a defective root) also falls back to the dense solves.
    pub fn response_solver(&self) -> Result<ResponseSolver<'_>> {
        self.check()?;
        Ok(match self.decompose() {
            Ok(d) if d.condition.is_finite() && d.condition <= PARTIAL_FRACTION_CONDITION_LIMIT => {
                ResponseSolver::PartialFractions(d)
            }
            _ => ResponseSolver::Dense(self),
        })
    }

    /// Complex modes (physical roots: Im > 0, Re <= 0), sorted by damped frequency.
    pub fn complex_modes(&self) -> Result<Vec<ComplexMode>> {
        let m = self.size();
        let (a, _) = self.state_matrix()?;
        let evd = a
            .eigen()
            .map_err(|e| Error::Solve(format!("complex eigen solve failed: {e:?}")))?;
        let mut modes = Vec::new();
        for k in 0..2 * m {
            let l = evd.S()[k];
            let scale = l.norm();
            if l.im <= 1e-9 * scale.max(1.0) || l.re > 1e-9 * scale {
                continue;
            }
            let mut shape: Vec<c64> = (0..m).map(|i| evd.U()[(i, k)]).collect();
            let (imax, _) = shape
                .iter()
                .enumerate()
                .map(|(i, z)| (i, z.norm()))
                .fold((0, 0.0), |acc, x| if x.1 > acc.1 { x } else { acc });
            let pivot = shape[imax];
            if pivot.norm() > 0.0 {
                for z in &mut shape {
                    *z /= pivot;
                }
            }
            modes.push(ComplexMode {
                eigenvalue: l,
                damped_frequency_hz: l.im / std::f64::consts::TAU,
                natural_frequency_hz: scale / std::f64::consts::TAU,
                damping_ratio: -l.re / scale,
                shape,
                block: 0,
                backward_error: None,
            });
        }
        modes.sort_by(|a, b| a.damped_frequency_hz.total_cmp(&b.damped_frequency_hz));
        Ok(modes)
    }

    /// Reduced response `q` to the reduced force `f_r` at circular frequency `w`, by a dense
    /// solve of `(K + jH - w^2 M + j w C) q = f_r` (for frequency-dependent properties).
    pub fn solve_at(&self, w: f64, f_r: &[c64]) -> Result<Vec<c64>> {
        self.check()?;
        let m = self.size();
        let d = Mat::<c64>::from_fn(m, m, |i, j| {
            c64::new(
                self.stiffness[(i, j)] - w * w * self.mass[(i, j)],
                self.hysteretic[(i, j)] + w * self.viscous[(i, j)],
            )
        });
        let rhs = Mat::<c64>::from_fn(m, 1, |i, _| f_r[i]);
        let q = d.partial_piv_lu().solve(&rhs);
        let out: Vec<c64> = (0..m).map(|i| q[(i, 0)]).collect();
        if out.iter().any(|z| !z.re.is_finite() || !z.im.is_finite()) {
            return Err(Error::Solve(format!(
                "the reduced dynamic stiffness is singular at {:.3} Hz",
                w / std::f64::consts::TAU
            )));
        }
        Ok(out)
    }
}

impl StateSpaceDecomposition {
    /// Reduced response `q(w)` to the reduced force `f_r` by the partial-fraction form.
    pub fn response(&self, w: f64, f_r: &[c64]) -> Vec<c64> {
        let two_m = self.eigenvalues.len();
        let m = self.displacement_modes.nrows();
        let jw = c64::new(0.0, w);
        let mut q = vec![c64::new(0.0, 0.0); m];
        for k in 0..two_m {
            let mut g = c64::new(0.0, 0.0);
            for (i, f) in f_r.iter().enumerate() {
                g += self.participation[(k, i)] * f;
            }
            let g = g / (jw - self.eigenvalues[k]);
            for (i, qi) in q.iter_mut().enumerate() {
                *qi += self.displacement_modes[(i, k)] * g;
            }
        }
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_defective_root_falls_back_to_dense_solves() {
        // a free mass (K = C = H = 0): the first-order form [0 1; 0 0] is a Jordan block
        let free = one_dof(2.0, 0.0, 0.0, 0.0);
        let solver = free.response_solver().unwrap();
        assert!(matches!(solver, ResponseSolver::Dense(_)));
        let w = 3.0;
        let q = solver.response(w, &[c64::new(1.0, 0.0)]).unwrap()[0];
        assert!((q - c64::new(-1.0 / (2.0 * w * w), 0.0)).norm() < 1e-14);
        // a well-separated damped oscillator keeps the partial fractions
        let sdof = one_dof(2.0, 0.3, 50.0, 0.05);
        let solver = sdof.response_solver().unwrap();
        match &solver {
            ResponseSolver::PartialFractions(d) => assert!(d.condition < 10.0, "{}", d.condition),
            ResponseSolver::Dense(_) => panic!("a simple oscillator is well conditioned"),
        }
        let a = solver.response(w, &[c64::new(1.0, 0.0)]).unwrap()[0];
        let b = sdof.solve_at(w, &[c64::new(1.0, 0.0)]).unwrap()[0];
        assert!((a - b).norm() < 1e-12 * b.norm());
    }

    fn one_dof(m: f64, c: f64, k: f64, eta: f64) -> ReducedModel {
        ReducedModel {
            mass: Mat::from_fn(1, 1, |_, _| m),
            stiffness: Mat::from_fn(1, 1, |_, _| k),
            viscous: Mat::from_fn(1, 1, |_, _| c),
            hysteretic: Mat::from_fn(1, 1, |_, _| eta * k),
        }
    }

    #[test]
    fn sparse_gram_matches_dense_product() {
        use faer::sparse::{SparseColMat, Triplet};
        let a = SparseColMat::<usize, f64>::try_new_from_triplets(
            4,
            4,
            &[
                Triplet::new(0, 0, 2.0),
                Triplet::new(2, 1, -1.0),
                Triplet::new(1, 3, 0.5),
                Triplet::new(3, 3, 4.0),
            ],
        )
        .unwrap();
        let l = Mat::from_fn(4, 2, |i, j| (i + 2 * j) as f64 * 0.3 - 0.4);
        let r = Mat::from_fn(4, 3, |i, j| ((i * j) as f64).sin() + 0.1);
        let dense = a.to_dense();
        let reference = l.transpose() * &dense * &r;
        let g = sparse_gram(a.as_ref(), l.as_ref(), r.as_ref());
        assert!((&g - &reference).norm_max() < 1e-14);
    }

    #[test]
    fn real_eigen_keeps_both_members_of_a_double_eigenvalue() {
        // A = P diag(1, 4, 4, 9) P^-1 with a non-orthogonal P: a double eigenvalue 4
        let p = Mat::<f64>::from_fn(4, 4, |i, j| {
            if i == j {
                1.0
            } else {
                0.1 * (i + 2 * j) as f64
            }
        });
        let d = Mat::<f64>::from_fn(
            4,
            4,
            |i, j| if i == j { [1.0, 4.0, 4.0, 9.0][i] } else { 0.0 },
        );
        let a = &p * &d * p.partial_piv_lu().inverse();
        let (l, x) = real_eigen(a.as_ref(), 4).unwrap();
        for (k, want) in [1.0, 4.0, 4.0, 9.0].iter().enumerate() {
            assert!((l[k] - want).abs() < 1e-10, "{l:?}");
            let r = &a * x.col(k) - x.col(k) * l[k];
            assert!(r.norm_l2() < 1e-10);
        }
        // the two vectors of the double eigenvalue are independent
        let g = x.get(.., 1..3).transpose() * x.get(.., 1..3);
        let det = g[(0, 0)] * g[(1, 1)] - g[(0, 1)] * g[(1, 0)];
        assert!(det > 1e-3, "det {det}");
        // a rotation (complex pair) is an error, not a wrong answer
        let rot = Mat::<f64>::from_fn(2, 2, |i, j| [[0.0, -1.0], [1.0, 0.0]][i][j]);
        assert!(real_eigen(rot.as_ref(), 2).is_err());
    }

    /// Block diagonal `diag(1, 4, [[9, -2], [2, 9]], 16)`: eigenvalues 1, 4, 9 +- 2j, 16. The
    /// flutter pair 9 +- 2j is set aside with its invariant subspace (the plane of the 2 x 2
    /// block), and the real eigenvalues above it are still found.
    #[test]
    fn real_eigen_skipping_flutter_sets_a_complex_pair_aside_with_its_plane() {
        let mut a = Mat::<f64>::zeros(5, 5);
        a[(0, 0)] = 1.0;
        a[(1, 1)] = 4.0;
        a[(2, 2)] = 9.0;
        a[(3, 3)] = 9.0;
        a[(2, 3)] = -2.0;
        a[(3, 2)] = 2.0;
        a[(4, 4)] = 16.0;
        let eig = real_eigen_skipping_flutter(a.as_ref(), 5).unwrap();
        assert_eq!(eig.values.len(), 3);
        for (l, want) in eig.values.iter().zip([1.0, 4.0, 16.0]) {
            assert!((l - want).abs() < 1e-12, "{:?}", eig.values);
        }
        assert_eq!(eig.flutter.len(), 2);
        for l in &eig.flutter {
            assert!((l.re - 9.0).abs() < 1e-12 && (l.im.abs() - 2.0).abs() < 1e-12);
        }
        // two orthonormal vectors spanning the plane of coordinates 2 and 3
        assert_eq!(eig.flutter_subspace.len(), 2);
        let (v1, v2) = (&eig.flutter_subspace[0].1, &eig.flutter_subspace[1].1);
        let dot: f64 = v1.iter().zip(v2).map(|(a, b)| a * b).sum();
        assert!(dot.abs() < 1e-12);
        for v in [v1, v2] {
            let out_of_plane = v[0].abs() + v[1].abs() + v[4].abs();
            assert!(out_of_plane < 1e-12, "{v:?}");
            assert!(((v[2] * v[2] + v[3] * v[3]).sqrt() - 1.0).abs() < 1e-12);
        }
        // real_eigen refuses the same matrix
        assert!(real_eigen(a.as_ref(), 5).is_err());
        // but not when the pair lies above the eigenvalues asked for
        assert_eq!(real_eigen(a.as_ref(), 2).unwrap().0.len(), 2);
    }

    #[test]
    fn viscous_sdof_complex_mode_is_closed_form() {
        // lambda = -xi w +- j w sqrt(1 - xi^2)
        let (m, k) = (2.0f64, 800.0f64);
        let w = (k / m).sqrt();
        let xi = 0.05;
        let modes = one_dof(m, 2.0 * xi * m * w, k, 0.0)
            .complex_modes()
            .unwrap();
        assert_eq!(modes.len(), 1);
        assert!((modes[0].damping_ratio - xi).abs() < 1e-12);
        assert!((modes[0].natural_frequency_hz - w / std::f64::consts::TAU).abs() < 1e-10);
        let wd = w * (1.0f64 - xi * xi).sqrt();
        assert!((modes[0].damped_frequency_hz - wd / std::f64::consts::TAU).abs() < 1e-10);
    }

    #[test]
    fn hysteretic_sdof_complex_mode_is_closed_form() {
        // m l^2 + k (1 + j eta) = 0: l = j w sqrt(1 + j eta), the root with Im > 0, Re < 0
        let (m, k, eta) = (1.5, 1200.0, 0.15);
        let modes = one_dof(m, 0.0, k, eta).complex_modes().unwrap();
        assert_eq!(modes.len(), 1);
        let w = (k / m).sqrt();
        let s = c64::new(1.0, eta).sqrt();
        let l = c64::new(0.0, w) * s;
        assert!((modes[0].eigenvalue - l).norm() < 1e-9 * w);
        // xi = sin(arg(sqrt(1 + j eta))) ~ eta / 2
        assert!((modes[0].damping_ratio - 0.5 * eta).abs() < 0.01 * eta);
    }

    #[test]
    fn two_dof_with_both_dampings_matches_the_characteristic_polynomial() {
        // det(l^2 M + l C + K + jH) = 0 expanded by hand into a quartic; roots by the
        // companion matrix of the polynomial (an independent path from the state matrix).
        let mm = [[1.0, 0.0], [0.0, 2.0]];
        let kk = [[3000.0, -1000.0], [-1000.0, 1000.0]];
        let cc = [[4.0, -1.0], [-1.0, 1.0]];
        let eta = 0.1;
        let model = ReducedModel {
            mass: Mat::from_fn(2, 2, |i, j| mm[i][j]),
            stiffness: Mat::from_fn(2, 2, |i, j| kk[i][j]),
            viscous: Mat::from_fn(2, 2, |i, j| cc[i][j]),
            hysteretic: Mat::from_fn(2, 2, |i, j| eta * kk[i][j]),
        };
        let modes = model.complex_modes().unwrap();
        assert_eq!(modes.len(), 2);
        // polynomial p(l) = det([a11 a12; a21 a22]), a_ij = m_ij l^2 + c_ij l + k_ij (1 + j eta)
        let poly = |l: c64| -> c64 {
            let a = |i: usize, j: usize| {
                c64::new(mm[i][j], 0.0) * l * l
                    + c64::new(cc[i][j], 0.0) * l
                    + c64::new(kk[i][j], eta * kk[i][j])
            };
            a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0)
        };
        for md in &modes {
            let l = md.eigenvalue;
            let scale = (l.norm().powi(4) * 2.0).max(1.0);
            assert!(poly(l).norm() < 1e-9 * scale, "residual {}", poly(l).norm());
        }
    }

    #[test]
    fn partial_fraction_response_equals_the_direct_dense_solve() {
        let model = ReducedModel {
            mass: Mat::from_fn(2, 2, |i, j| if i == j { 1.0 + i as f64 } else { 0.1 }),
            stiffness: Mat::from_fn(2, 2, |i, j| [[3000.0, -1000.0], [-900.0, 1000.0]][i][j]),
            viscous: Mat::from_fn(2, 2, |i, j| [[2.0, -0.5], [-0.5, 1.0]][i][j]),
            hysteretic: Mat::from_fn(2, 2, |i, j| {
                0.12 * [[3000.0, -1000.0], [-1000.0, 1000.0]][i][j]
            }),
        };
        let dec = model.decompose().unwrap();
        let f = [c64::new(1.0, 0.0), c64::new(0.0, -0.5)];
        for w in [1.0, 20.0, 35.0, 60.0, 200.0] {
            let a = dec.response(w, &f);
            let b = model.solve_at(w, &f).unwrap();
            for i in 0..2 {
                assert!(
                    (a[i] - b[i]).norm() < 1e-10 * b[i].norm().max(1e-12),
                    "w={w}"
                );
            }
        }
    }

    #[test]
    fn sdof_receptance_is_closed_form() {
        let (m, c, k, eta) = (2.0, 3.0, 5000.0, 0.15);
        let model = one_dof(m, c, k, eta);
        let dec = model.decompose().unwrap();
        for w in [5.0, 49.0, 50.0, 51.0, 300.0] {
            let h = dec.response(w, &[c64::new(1.0, 0.0)])[0];
            let exact = c64::new(1.0, 0.0) / c64::new(k - w * w * m, eta * k + w * c);
            assert!((h - exact).norm() < 1e-12 * exact.norm());
        }
    }
}
