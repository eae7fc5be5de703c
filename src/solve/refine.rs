//! Exact eigenpairs of the (damped or undamped) u-p equations of one block, refined from the
//! reduced model's estimates.
//!
//! The reduced model ([`crate::solve::reduced`]) gives each mode from a subspace: exact modes
//! of the structure plus static corrections, and the cavity's rigid-wall modes. Its
//! eigenvalues carry the subspace's truncation error (1e-4 relative on the coupled tyre).
//! Here each pair is driven to an eigenpair of the block's own quadratic eigenproblem
//!
//! ```text
//!   T(s) x = (K + j H + s C + s^2 M) x = 0,
//! ```
//!
//! over all the block's unknowns (`K = [K_T, -S; 0, K_f]`, `M = [M, 0; S^T, M_f]`,
//! `H = [H, 0; 0, eta_f K_f]`, `C = [C, 0; 0, 0]`, see [`crate::model::matrices`]), by the
//! residual inverse iteration of Neumaier (1985, "Residual inverse iteration for the
//! nonlinear eigenvalue problem", SIAM J. Numer. Anal. 22(5), 914-923): with a fixed shift
//! `sigma` (the reduced estimate) and its sparse complex LU,
//!
//! ```text
//!   s_{k+1}:  x_k^H T(s_{k+1}) x_k = 0      (the one-sided Rayleigh functional, the root of
//!                                           the scalar quadratic nearest s_k)
//!   x_{k+1} = x_k - T(sigma)^{-1} T(s_{k+1}) x_k,   normalized by w^H x_{k+1} = 1,
//! ```
//!
//! which converges linearly at a rate `O(|sigma - s*|)`; the shift is moved to the current
//! estimate every few steps (a new numeric LU on the same symbolic analysis), which makes the
//! rate faster still. On the cyclic path a block is one harmonic of one sector (about a
//! thousand unknowns), so this costs a few milliseconds per mode, and the result is the
//! eigenpair of the 3-D model on the same mesh (up to round-off), not of a subspace.
//!
//! Convergence is judged by the componentwise backward error (Oettli & Prager 1964, "Compatibility
//! of approximate solution of linear equations with given error bounds for coefficients and
//! right-hand sides", Numer. Math. 6): `|T(s) x| / | |K||x| + |H||x| + |s||C||x| + |s|^2|M||x| |`,
//! measured apart over the structural and the pressure rows (their units differ).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::{
    factorize_symbolic_lu, LuRef, LuSymbolicParams, NumericLu, SymbolicLu,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use std::sync::{Arc, OnceLock};

use faer::{c64, Conj, Mat};

use super::frf::{DynamicStiffnessPattern, PhysicalSystem};
use crate::error::{Error, Result};

/// How far to refine.
#[derive(Debug, Clone, Copy)]
pub struct RefineParams {
    /// Target componentwise backward error of both row groups.
    pub tolerance: f64,
    /// Iterations before giving up (the pair is then returned with its residual, unconverged).
    pub max_iterations: usize,
    /// Move the shift to the current estimate (a new numeric LU) every this many iterations.
    pub refactor_every: usize,
    /// A pair whose backward error stops falling (less than a factor 2 in three iterations) is
    /// accepted when it is below this (a nearly empty row group stalls at its round-off).
    pub stalled_tolerance: f64,
}

impl Default for RefineParams {
    fn default() -> Self {
        RefineParams {
            tolerance: 1e-12,
            max_iterations: 30,
            refactor_every: 6,
            stalled_tolerance: 1e-8,
        }
    }
}

/// A refined eigenpair.
#[derive(Debug, Clone)]
pub struct ExactPair {
    /// The eigenvalue `s` (1/s).
    pub eigenvalue: c64,
    /// The eigenvector over the block's unknowns (structural, then pressure).
    pub vector: Vec<c64>,
    /// Componentwise backward error of the structural and the pressure rows (0 without
    /// pressure rows).
    pub backward_error: [f64; 2],
    /// Iterations done.
    pub iterations: usize,
    /// Whether both backward errors reached [`RefineParams::tolerance`] (or stalled below
    /// [`RefineParams::stalled_tolerance`]).
    pub converged: bool,
}

/// The quadratic eigenproblem `T(s) x = 0` of a block, with its LU pattern analysed once;
/// [`Self::undamped`] gives the undamped problem (`H = C = 0`) on the same analysis.
#[derive(Clone)]
pub struct QuadraticEigenproblem {
    matrices: BlockMatrices,
    structural_rows: usize,
    /// The symbolic LU of the union pattern, analysed on first use (a block solved in its
    /// complex form, [`Self::with_complex_form`], may never need its real form's).
    symbolic: Arc<OnceLock<Arc<SymbolicLu<usize>>>>,
    /// 1 (damped) or 0 (undamped): the factor on `H` and `C`.
    damping: f64,
    /// The complex form of a harmonic block in real form ([`Self::with_complex_form`]).
    complex_form: Option<Arc<ComplexForm>>,
}

/// The matrices `K, H, C, M` of a block and the union pattern of `T(s)`.
#[derive(Clone)]
enum BlockMatrices {
    /// Real matrices (a 3-D model, or a harmonic's real form).
    Real {
        system: Arc<PhysicalSystem>,
        /// Made on first use (a block refined on its complex form needs none).
        pattern: Arc<OnceLock<DynamicStiffnessPattern>>,
    },
    /// Complex matrices (the complex form of a harmonic) with their entrywise magnitudes as
    /// the real form counts them (`|Re| + |Im|`).
    Complex(Arc<ComplexSystem>),
}

impl ComplexSystem {
    /// The sparsity pattern of one of the matrices.
    fn symbolic_of(&self, a: &SparseColMat<usize, c64>) -> SymbolicSparseColMat<usize> {
        let ar = a.as_ref();
        let n = a.ncols();
        SymbolicSparseColMat::new_checked(
            a.nrows(),
            n,
            ar.symbolic().col_ptr().to_vec(),
            None,
            (0..n)
                .flat_map(|j| ar.row_idx_of_col_raw(j).iter().copied())
                .collect(),
        )
    }
}

/// A numeric sparse LU of `T(s)` on its block's symbolic analysis.
pub struct BlockLu {
    symbolic: Arc<SymbolicLu<usize>>,
    numeric: NumericLu<usize, c64>,
}

impl BlockLu {
    /// `rhs <- T(s)^-1 rhs`.
    pub fn solve_in_place(&self, rhs: faer::MatMut<'_, c64>) {
        let par = faer::get_global_parallelism();
        let mut mem = MemBuffer::new(
            self.symbolic
                .solve_in_place_scratch::<c64>(rhs.ncols(), par),
        );
        LuRef::new_unchecked(&self.symbolic, &self.numeric).solve_in_place_with_conj(
            Conj::No,
            rhs,
            par,
            MemStack::new(&mut mem),
        );
    }
}

/// `K, H, C, M` (complex), `|K|, |H|, |C|, |M|` and the union pattern of `T(s)`.
struct ComplexSystem {
    matrices: [SparseColMat<usize, c64>; 4],
    magnitudes: [SparseColMat<usize, f64>; 4],
    symbolic: SymbolicSparseColMat<usize>,
    /// Position in the union pattern of each matrix's entries (CSC order).
    slots: [Vec<usize>; 4],
}

/// A harmonic block's complex form: `T^(s) = [P, Q; -Q, P]` over its cosine and sine halves
/// (module docs of [`crate::model::sector`]) commutes with the quarter-wave shift
/// `J [x_c; x_s] = [x_s; -x_c]`, so its eigenvectors split into those of `J`'s eigenvalue `+i`,
/// `[a; i a]` with `(P + i Q) a = 0`, and of `-i`, `[b; -i b]` with `(P - i Q) b = 0`: the
/// `+n` and `-n` travelling waves of the double mode. Each is half the size of the real form
/// (its LU costs about a third of the real form's).
struct ComplexForm {
    /// `P + i Q` (the `+i` eigenspace of `J`, eigenvectors `[a; i a]`).
    problem: QuadraticEigenproblem,
    /// `P - i Q` (the `-i` eigenspace, `[b; -i b]`): its matrices are the conjugates of
    /// `problem`'s (`P`, `Q` real). Its eigenvalues are `problem`'s for the undamped problem
    /// (`T_-n = conj T_n` there), but they split from them where the damped equations are
    /// not mirror-symmetric (the forward and backward waves of a spinning tyre).
    minus: QuadraticEigenproblem,
    /// Real-form index of each complex unknown's cosine part and of its sine part.
    cosine: Vec<usize>,
    sine: Vec<usize>,
}

/// `y += a A x` for a real sparse `A` and a complex `x`.
fn add_product(y: &mut [c64], a: &SparseColMat<usize, f64>, x: &[c64], scale: c64) {
    let ar = a.as_ref();
    for (j, &xj) in x.iter().enumerate().take(a.ncols()) {
        let v = scale * xj;
        for (&i, &aij) in ar.row_idx_of_col_raw(j).iter().zip(ar.val_of_col(j)) {
            y[i] += v * aij;
        }
    }
}

/// `y += a |A| |x|`.
fn add_magnitude(y: &mut [f64], a: &SparseColMat<usize, f64>, x: &[c64], scale: f64) {
    let ar = a.as_ref();
    for (j, xj) in x.iter().enumerate().take(a.ncols()) {
        // |x_j| without `hypot`'s overflow guard: the entries are far from f64's range
        let v = scale * xj.norm_sqr().sqrt();
        for (&i, &aij) in ar.row_idx_of_col_raw(j).iter().zip(ar.val_of_col(j)) {
            y[i] += v * aij.abs();
        }
    }
}

/// `y += a A x` for a complex sparse `A`.
fn add_product_complex(y: &mut [c64], a: &SparseColMat<usize, c64>, x: &[c64], scale: c64) {
    let ar = a.as_ref();
    for (j, &xj) in x.iter().enumerate().take(a.ncols()) {
        let v = scale * xj;
        for (&i, &aij) in ar.row_idx_of_col_raw(j).iter().zip(ar.val_of_col(j)) {
            y[i] += v * aij;
        }
    }
}

/// The complex form `P + i Q` of a real-form matrix `[P, Q; -Q, P]` whose unknown `k` is the
/// cosine part of complex unknown `cosine.binary_search(k)` or the sine part of
/// `sine.binary_search(k)` (both lists ascending), with the matrix of `|P| + |Q|`; `None` when
/// the matrix is not of that form (its sine rows do not repeat its cosine rows to round-off).
#[allow(clippy::type_complexity)]
fn complex_form_of(
    a: &SparseColMat<usize, f64>,
    half_of: &[(usize, bool)],
    cosine: &[usize],
    sine: &[usize],
) -> Option<(SparseColMat<usize, c64>, SparseColMat<usize, f64>)> {
    let ar = a.as_ref();
    let n = cosine.len();
    let largest = ar.val().iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let tolerance = 1e-13 * largest;
    // the entries of real column `col` in the rows of one kind (`sine`), by complex row
    // (ascending: the cosine and the sine unknowns are numbered in the real form's order)
    let part = |col: usize, sine_rows: bool| {
        ar.row_idx_of_col_raw(col)
            .iter()
            .zip(ar.val_of_col(col))
            .filter(move |(&i, _)| half_of[i].1 == sine_rows)
            .map(|(&i, &v)| (half_of[i].0, v))
    };
    // merges the real part `re` and the imaginary part `im` (`sign` times its values)
    let merge = |re: &mut dyn Iterator<Item = (usize, f64)>,
                 im: &mut dyn Iterator<Item = (usize, f64)>,
                 sign: f64,
                 out: &mut Vec<(usize, c64)>| {
        out.clear();
        let (mut x, mut y) = (re.next(), im.next());
        loop {
            match (x, y) {
                (Some((i, v)), Some((k, w))) if i == k => {
                    out.push((i, c64::new(v, sign * w)));
                    x = re.next();
                    y = im.next();
                }
                (Some((i, v)), Some((k, _))) if i < k => {
                    out.push((i, c64::new(v, 0.0)));
                    x = re.next();
                }
                (Some(_), Some((k, w))) | (None, Some((k, w))) => {
                    out.push((k, c64::new(0.0, sign * w)));
                    y = im.next();
                }
                (Some((i, v)), None) => {
                    out.push((i, c64::new(v, 0.0)));
                    x = re.next();
                }
                (None, None) => break,
            }
        }
    };
    let mut col_ptr = vec![0usize];
    let (mut row_idx, mut values, mut magnitudes) = (Vec::new(), Vec::new(), Vec::new());
    let (mut upper, mut lower) = (Vec::new(), Vec::new());
    for j in 0..n {
        // cosine rows [P, Q]: P + i Q; sine rows [-Q, P]: the same
        merge(
            &mut part(cosine[j], false),
            &mut part(sine[j], false),
            1.0,
            &mut upper,
        );
        merge(
            &mut part(sine[j], true),
            &mut part(cosine[j], true),
            -1.0,
            &mut lower,
        );
        if upper.len() != lower.len()
            || upper
                .iter()
                .zip(&lower)
                .any(|(u, l)| u.0 != l.0 || (u.1 - l.1).norm() > tolerance)
        {
            return None;
        }
        for (i, z) in &upper {
            row_idx.push(*i);
            values.push(*z);
            magnitudes.push(z.re.abs() + z.im.abs());
        }
        col_ptr.push(row_idx.len());
    }
    let symbolic = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
    Some((
        SparseColMat::new(symbolic.clone(), values),
        SparseColMat::new(symbolic, magnitudes),
    ))
}

/// The union pattern of `mats` and the diagonal, with each matrix's slots in it.
fn union_pattern(
    mats: [&SparseColMat<usize, c64>; 4],
) -> (SymbolicSparseColMat<usize>, [Vec<usize>; 4]) {
    let n = mats[0].ncols();
    let mut col_ptr = vec![0usize];
    let mut row_idx = Vec::new();
    for j in 0..n {
        let mut col: Vec<usize> = mats
            .iter()
            .flat_map(|m| m.as_ref().row_idx_of_col_raw(j).iter().copied())
            .collect();
        col.push(j);
        col.sort_unstable();
        col.dedup();
        row_idx.extend_from_slice(&col);
        col_ptr.push(row_idx.len());
    }
    let slots = mats.map(|m| {
        let mut v = Vec::new();
        for j in 0..n {
            let (lo, hi) = (col_ptr[j], col_ptr[j + 1]);
            for &i in m.as_ref().row_idx_of_col_raw(j) {
                v.push(lo + row_idx[lo..hi].binary_search(&i).expect("in union"));
            }
        }
        v
    });
    (
        SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx),
        slots,
    )
}

/// The componentwise backward errors of `(s, x)` on `T(s) x = 0` (module docs), over the
/// first `structural_rows` rows and over the rest (0 for an empty group): `|T(s) x| /
/// | |K||x| + |H||x| + |s||C||x| + |s|^2|M||x| |` per group.
pub fn backward_error(
    system: &PhysicalSystem,
    structural_rows: usize,
    s: c64,
    x: &[c64],
) -> [f64; 2] {
    backward_error_with(system, structural_rows, s, x, 1.0)
}

/// [`backward_error`] with `H` and `C` scaled by `damping` (0: the undamped equations).
fn backward_error_with(
    system: &PhysicalSystem,
    structural_rows: usize,
    s: c64,
    x: &[c64],
    damping: f64,
) -> [f64; 2] {
    let mut r = vec![c64::new(0.0, 0.0); x.len()];
    add_product(&mut r, &system.stiffness, x, c64::new(1.0, 0.0));
    add_product(&mut r, &system.mass, x, s * s);
    let mut scale = vec![0.0; x.len()];
    add_magnitude(&mut scale, &system.stiffness, x, 1.0);
    add_magnitude(&mut scale, &system.mass, x, s.norm_sqr());
    if damping != 0.0 {
        add_product(&mut r, &system.hysteretic, x, c64::new(0.0, damping));
        add_product(&mut r, &system.viscous, x, s * damping);
        add_magnitude(&mut scale, &system.hysteretic, x, damping.abs());
        add_magnitude(&mut scale, &system.viscous, x, s.norm() * damping.abs());
    }
    let split = structural_rows.min(x.len());
    let part = |range: std::ops::Range<usize>| -> f64 {
        let num: f64 = r[range.clone()].iter().map(|v| v.norm_sqr()).sum::<f64>();
        let den: f64 = scale[range].iter().map(|v| v * v).sum::<f64>();
        if den == 0.0 {
            0.0
        } else {
            (num / den).sqrt()
        }
    };
    [part(0..split), part(split..x.len())]
}

/// `a^H b`.
fn dot(a: &[c64], b: &[c64]) -> c64 {
    a.iter().zip(b).map(|(x, y)| x.conj() * y).sum()
}

/// The root of `a s^2 + b s + c = 0` nearest `near` (the stable form of the quadratic
/// formula: `q = -(b + sign sqrt(b^2 - 4 a c)) / 2`, roots `q / a` and `c / q`).
fn nearest_root(a: c64, b: c64, c: c64, near: c64) -> c64 {
    let zero = c64::new(0.0, 0.0);
    if a == zero {
        return if b == zero { near } else { -c / b };
    }
    let root = (b * b - c * a * 4.0).sqrt();
    // choose the sign that avoids cancellation in b + root
    let q = if (b.conj() * root).re >= 0.0 {
        -(b + root) * 0.5
    } else {
        -(b - root) * 0.5
    };
    let r1 = q / a;
    let r2 = if q == zero { r1 } else { c / q };
    if (r1 - near).norm() <= (r2 - near).norm() {
        r1
    } else {
        r2
    }
}

impl QuadraticEigenproblem {
    /// The (damped) eigenproblem of `system`, whose first `structural_rows` unknowns are
    /// structural (the rest pressure).
    pub fn new(system: impl Into<Arc<PhysicalSystem>>, structural_rows: usize) -> Result<Self> {
        let system = system.into();
        let n = system.mass.nrows();
        let mats = [
            &system.stiffness,
            &system.hysteretic,
            &system.viscous,
            &system.mass,
        ];
        if mats.iter().any(|m| m.nrows() != n || m.ncols() != n) {
            return Err(Error::Solve("system matrices differ in size".into()));
        }
        Ok(QuadraticEigenproblem {
            structural_rows: structural_rows.min(n),
            matrices: BlockMatrices::Real {
                system,
                pattern: Arc::new(OnceLock::new()),
            },
            symbolic: Arc::new(OnceLock::new()),
            damping: 1.0,
            complex_form: None,
        })
    }

    /// The eigenproblem of a harmonic block in real form, `[structural cosine (m_s), structural
    /// sine (m_s), pressure cosine (m_p), pressure sine (m_p)]` with `structural_half = m_s`
    /// and `pressure_half = m_p`, also in its complex form ([`ComplexForm`]): estimates are
    /// then refined on `P + i Q`, half the size. Unchanged (the real form only) when the
    /// matrices are not of the real form `[P, Q; -Q, P]`.
    pub fn with_complex_form(mut self, structural_half: usize, pressure_half: usize) -> Self {
        let BlockMatrices::Real { system, .. } = &self.matrices else {
            return self;
        };
        let (ms, mp) = (structural_half, pressure_half);
        let n = ms + mp;
        if 2 * n != system.mass.nrows() || 2 * ms != self.structural_rows {
            return self;
        }
        let cosine: Vec<usize> = (0..ms).chain(2 * ms..2 * ms + mp).collect();
        let sine: Vec<usize> = (ms..2 * ms).chain(2 * ms + mp..2 * n).collect();
        let mut half_of = vec![(0, false); 2 * n];
        for (k, (&c, &s)) in cosine.iter().zip(&sine).enumerate() {
            half_of[c] = (k, false);
            half_of[s] = (k, true);
        }
        let parts = [
            &system.stiffness,
            &system.hysteretic,
            &system.viscous,
            &system.mass,
        ]
        .map(|a| complex_form_of(a, &half_of, &cosine, &sine));
        let [Some(k), Some(h), Some(c), Some(m)] = parts else {
            return self;
        };
        let matrices = [k.0, h.0, c.0, m.0];
        let magnitudes = [k.1, h.1, c.1, m.1];
        let (symbolic, slots) =
            union_pattern([&matrices[0], &matrices[1], &matrices[2], &matrices[3]]);
        let problem = QuadraticEigenproblem {
            matrices: BlockMatrices::Complex(Arc::new(ComplexSystem {
                matrices,
                magnitudes,
                symbolic,
                slots,
            })),
            structural_rows: ms,
            symbolic: Arc::new(OnceLock::new()),
            damping: self.damping,
            complex_form: None,
        };
        let BlockMatrices::Complex(plus) = &problem.matrices else {
            unreachable!("made complex above")
        };
        let conjugate = |a: &SparseColMat<usize, c64>| {
            SparseColMat::new(
                plus.symbolic_of(a),
                a.val().iter().map(|z| z.conj()).collect(),
            )
        };
        let minus = QuadraticEigenproblem {
            matrices: BlockMatrices::Complex(Arc::new(ComplexSystem {
                matrices: plus.matrices.each_ref().map(conjugate),
                magnitudes: plus.magnitudes.clone(),
                symbolic: plus.symbolic.clone(),
                slots: plus.slots.clone(),
            })),
            // the same pattern: one symbolic analysis for both
            symbolic: problem.symbolic.clone(),
            ..problem.clone()
        };
        self.complex_form = Some(Arc::new(ComplexForm {
            problem,
            minus,
            cosine,
            sine,
        }));
        self
    }

    /// The undamped problem `(K + s^2 M) x = 0` on the same symbolic analysis.
    pub fn undamped(&self) -> Self {
        QuadraticEigenproblem {
            damping: 0.0,
            complex_form: self.complex_form.as_ref().map(|f| {
                Arc::new(ComplexForm {
                    problem: f.problem.undamped(),
                    minus: f.minus.undamped(),
                    cosine: f.cosine.clone(),
                    sine: f.sine.clone(),
                })
            }),
            ..self.clone()
        }
    }

    /// Unknowns of the block.
    pub fn size(&self) -> usize {
        match &self.matrices {
            BlockMatrices::Real { system, .. } => system.mass.nrows(),
            BlockMatrices::Complex(c) => c.matrices[3].nrows(),
        }
    }

    /// The sparse LU of `T(s)` (numeric, on the shared symbolic analysis).
    pub fn factor(&self, s: c64) -> Result<BlockLu> {
        let d = self.damping;
        let coef = [c64::new(1.0, 0.0), c64::new(0.0, d), s * d, s * s];
        let (symbolic, values) = match &self.matrices {
            BlockMatrices::Real { system, pattern } => {
                if pattern.get().is_none() {
                    let _ = pattern.set(DynamicStiffnessPattern::new(system)?);
                }
                let pattern = pattern.get().expect("set above");
                (&pattern.symbolic, pattern.values_with(system, coef))
            }
            BlockMatrices::Complex(c) => {
                let mut v = vec![c64::new(0.0, 0.0); c.symbolic.row_idx().len()];
                for ((m, slots), a) in c.matrices.iter().zip(&c.slots).zip(coef) {
                    let mut k = 0;
                    for j in 0..m.ncols() {
                        for &x in m.as_ref().val_of_col(j) {
                            v[slots[k]] += a * x;
                            k += 1;
                        }
                    }
                }
                (&c.symbolic, v)
            }
        };
        let analysed = match self.symbolic.get() {
            Some(a) => a.clone(),
            None => {
                // faer's automatic choice takes its simplicial LU for the complex form (about
                // 600 unknowns), whose column-by-column reach searches cost more than the
                // supernodal kernels on these dense-ish harmonic patterns
                let threshold = match self.matrices {
                    BlockMatrices::Real { .. } => SupernodalThreshold::AUTO,
                    BlockMatrices::Complex(_) => SupernodalThreshold::FORCE_SUPERNODAL,
                };
                let a = factorize_symbolic_lu(
                    symbolic.as_ref(),
                    LuSymbolicParams {
                        supernodal_flop_ratio_threshold: threshold,
                        ..Default::default()
                    },
                )
                .map_err(|e| Error::Solve(format!("symbolic LU of the block failed: {e:?}")))?;
                let a = Arc::new(a);
                let _ = self.symbolic.set(a.clone());
                a
            }
        };
        let t = SparseColMat::new(symbolic.clone(), values);
        let par = faer::get_global_parallelism();
        let mut numeric = NumericLu::new();
        let mut mem = MemBuffer::try_new(
            analysed.factorize_numeric_lu_scratch::<c64>(par, Default::default()),
        )
        .map_err(|_| Error::Solve("out of memory for the LU workspace".into()))?;
        analysed
            .factorize_numeric_lu(
                &mut numeric,
                t.as_ref(),
                par,
                MemStack::new(&mut mem),
                Default::default(),
            )
            .map_err(|e| Error::Solve(format!("T(s) singular at s = {s}: {e:?}")))?;
        Ok(BlockLu {
            symbolic: analysed,
            numeric,
        })
    }

    /// `T(s) x`.
    pub fn apply(&self, s: c64, x: &[c64]) -> Vec<c64> {
        let p = self.products(x);
        let (j, sd, s2) = (c64::new(0.0, self.damping), s * self.damping, s * s);
        (0..x.len())
            .map(|i| p[0][i] + p[1][i] * j + p[2][i] * sd + p[3][i] * s2)
            .collect()
    }

    /// The componentwise backward errors (structural rows, pressure rows) of `(s, x)`
    /// ([`backward_error`]).
    pub fn backward_error(&self, s: c64, x: &[c64]) -> [f64; 2] {
        match &self.matrices {
            BlockMatrices::Real { system, .. } => {
                backward_error_with(system, self.structural_rows, s, x, self.damping)
            }
            BlockMatrices::Complex(_) => {
                self.grouped_ratio(&self.apply(s, x), &self.magnitudes(x), s)
            }
        }
    }

    /// Refines the estimate `(s0, x0)` (module docs).
    pub fn refine(&self, s0: c64, x0: &[c64], params: &RefineParams) -> Result<ExactPair> {
        Ok(self
            .refine_cluster(s0, &[x0.to_vec()], params)?
            .pop()
            .expect("one pair per start"))
    }

    /// Refines several estimates of (nearly) one eigenvalue `s0`, e.g. the two members of a
    /// double mode, sharing the first LU at `s0` (each vector then goes on alone).
    pub fn refine_cluster(
        &self,
        s0: c64,
        starts: &[Vec<c64>],
        params: &RefineParams,
    ) -> Result<Vec<ExactPair>> {
        if !s0.re.is_finite() || !s0.im.is_finite() {
            return Err(Error::Solve("refinement: non-finite start".into()));
        }
        if let Some(form) = &self.complex_form {
            if let Some(pairs) = self.refine_in_complex_form(form, s0, starts, params)? {
                return Ok(pairs);
            }
        }
        let lu = self.factor(s0)?;
        starts
            .iter()
            .map(|x0| self.iterate(&lu, x0, s0, params))
            .collect()
    }

    /// [`Self::refine_cluster`] on the complex form ([`ComplexForm`]): one or the two members
    /// of one double mode. A start `x` splits into its `+i` part `a = (x_c - i x_s) / 2` and
    /// its `-i` part `b = (x_c + i x_s) / 2`; each member goes to the eigenspace that holds
    /// most of it (where the real-form iteration from `x` converges; the undamped problem's
    /// two halves have the same eigenvalues, so there every member takes `+i`), refined once
    /// per eigenspace from the member with the largest share of it. The refined `[a; i a]` or
    /// `[b; -i b]` (real-form layout) comes with its backward error on the real form (the
    /// same as on the half with `|P| + |Q|`: every real-form row repeats a complex row).
    /// `None` (refine on the real form) for larger clusters.
    fn refine_in_complex_form(
        &self,
        form: &ComplexForm,
        s0: c64,
        starts: &[Vec<c64>],
        params: &RefineParams,
    ) -> Result<Option<Vec<ExactPair>>> {
        if starts.is_empty() || starts.len() > 2 || starts.iter().any(|x| x.len() != self.size()) {
            return Ok(None);
        }
        let i = c64::new(0.0, 1.0);
        // (share of the +i part, +i part, share of the -i part, -i part)
        let norm = |x: &[c64]| x.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        let parts: Vec<(f64, Vec<c64>, f64, Vec<c64>)> = starts
            .iter()
            .map(|x| {
                let (mut a, mut b) = (Vec::new(), Vec::new());
                for (&c, &s) in form.cosine.iter().zip(&form.sine) {
                    a.push((x[c] - i * x[s]) * 0.5);
                    b.push((x[c] + i * x[s]) * 0.5);
                }
                let n = norm(x).max(f64::MIN_POSITIVE);
                (norm(&a) / n, a, norm(&b) / n, b)
            })
            .collect();
        let undamped = self.damping == 0.0;
        // true: the member goes to the -i eigenspace
        let to_minus: Vec<bool> = parts.iter().map(|p| !undamped && p.2 > p.0).collect();
        let mut solved: [Option<ExactPair>; 2] = [None, None];
        for (space, slot) in solved.iter_mut().enumerate() {
            let minus = space == 1;
            let Some((k, _)) = parts
                .iter()
                .enumerate()
                .filter(|(k, _)| to_minus[*k] == minus)
                .max_by(|p, q| {
                    let share = |x: &(f64, Vec<c64>, f64, Vec<c64>)| if minus { x.2 } else { x.0 };
                    share(p.1).total_cmp(&share(q.1))
                })
            else {
                continue;
            };
            let (problem, start, sign) = if minus {
                (&form.minus, parts[k].3.clone(), -i)
            } else {
                (&form.problem, parts[k].1.clone(), i)
            };
            let pair = problem
                .refine_cluster(s0, &[start], params)?
                .pop()
                .expect("one pair per start");
            let mut x = vec![c64::new(0.0, 0.0); self.size()];
            for ((&c, &s), v) in form.cosine.iter().zip(&form.sine).zip(&pair.vector) {
                x[c] = *v;
                x[s] = sign * v;
            }
            *slot = Some(ExactPair {
                backward_error: self.backward_error(pair.eigenvalue, &x),
                vector: x,
                ..pair
            });
        }
        Ok(Some(
            to_minus
                .iter()
                .map(|&m| solved[usize::from(m)].clone().expect("refined above"))
                .collect(),
        ))
    }

    /// `[|K||x|, |H||x|, |C||x|, |M||x|]`.
    fn magnitudes(&self, x: &[c64]) -> [Vec<f64>; 4] {
        let m = |a: &SparseColMat<usize, f64>| {
            let mut y = vec![0.0; x.len()];
            add_magnitude(&mut y, a, x, 1.0);
            y
        };
        match &self.matrices {
            BlockMatrices::Real { system: sys, .. } => [
                m(&sys.stiffness),
                m(&sys.hysteretic),
                m(&sys.viscous),
                m(&sys.mass),
            ],
            BlockMatrices::Complex(c) => c.magnitudes.each_ref().map(m),
        }
    }

    /// The row groups' `|r| / | |K||x| + d|H||x| + d|s||C||x| + |s|^2|M||x| |` from stored
    /// magnitudes (`d` the damping factor).
    fn grouped_ratio(&self, r: &[c64], m: &[Vec<f64>; 4], s: c64) -> [f64; 2] {
        let d = self.damping.abs();
        let (a1, a2, a3) = (d, d * s.norm(), s.norm_sqr());
        let split = self.structural_rows.min(r.len());
        let part = |range: std::ops::Range<usize>| -> f64 {
            let (mut num, mut den) = (0.0, 0.0);
            for i in range {
                num += r[i].norm_sqr();
                den += (m[0][i] + a1 * m[1][i] + a2 * m[2][i] + a3 * m[3][i]).powi(2);
            }
            if den == 0.0 {
                0.0
            } else {
                (num / den).sqrt()
            }
        };
        [part(0..split), part(split..r.len())]
    }

    /// `[K x, H x, C x, M x]` (H and C empty when undamped).
    fn products(&self, x: &[c64]) -> [Vec<c64>; 4] {
        let one = c64::new(1.0, 0.0);
        let empty = || vec![c64::new(0.0, 0.0); x.len()];
        let damped = self.damping != 0.0;
        let product = |k: usize| {
            let mut y = empty();
            match &self.matrices {
                BlockMatrices::Real { system: sys, .. } => {
                    let a = [&sys.stiffness, &sys.hysteretic, &sys.viscous, &sys.mass][k];
                    add_product(&mut y, a, x, one);
                }
                BlockMatrices::Complex(c) => add_product_complex(&mut y, &c.matrices[k], x, one),
            }
            y
        };
        [
            product(0),
            if damped { product(1) } else { empty() },
            if damped { product(2) } else { empty() },
            product(3),
        ]
    }

    /// The Rayleigh functional's root nearest `near` and the residual `T(s) x` there, from the
    /// products of [`Self::products`].
    fn step_values(&self, x: &[c64], p: &[Vec<c64>; 4], near: c64) -> (c64, Vec<c64>) {
        let d = self.damping;
        let j = c64::new(0.0, d);
        let a = dot(x, &p[3]);
        let b = dot(x, &p[2]) * d;
        let c = dot(x, &p[0]) + dot(x, &p[1]) * j;
        let s = nearest_root(a, b, c, near);
        let (sd, s2) = (s * d, s * s);
        let r = (0..x.len())
            .map(|i| p[0][i] + p[1][i] * j + p[2][i] * sd + p[3][i] * s2)
            .collect();
        (s, r)
    }

    fn iterate(
        &self,
        shared: &BlockLu,
        x0: &[c64],
        s0: c64,
        params: &RefineParams,
    ) -> Result<ExactPair> {
        let n = self.size();
        if x0.len() != n {
            return Err(Error::Solve(format!(
                "refinement: start vector has {} entries, the block {n}",
                x0.len()
            )));
        }
        let norm0 = x0.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        if !(norm0 > 0.0 && norm0.is_finite()) {
            return Err(Error::Solve("refinement: empty or non-finite start".into()));
        }
        // normalization vector w = x0 / |x0|^2, so that w^H x0 = 1
        let w: Vec<c64> = x0.iter().map(|v| v / (norm0 * norm0)).collect();
        let mut x = x0.to_vec();
        let (mut s, mut r) = self.step_values(&x, &self.products(&x), s0);
        let mut own: Option<BlockLu> = None;
        // `r` is `T(s) x` at the start's own `s`: its backward error from the magnitudes of `x`
        let mut magnitudes = self.magnitudes(&x);
        let mut error = self.grouped_ratio(&r, &magnitudes, s);
        // whether `error` is the exact backward error of the current `(s, x)`
        let mut exact_error = true;
        let mut history = vec![error[0].max(error[1])];
        let mut iterations = 0;
        let mut stalled = false;
        let converged = |e: &[f64; 2]| e[0] <= params.tolerance && e[1] <= params.tolerance;
        while !converged(&error) && iterations < params.max_iterations {
            iterations += 1;
            if iterations % params.refactor_every.max(1) == 0 {
                own = Some(self.factor(s)?);
            }
            let lu = own.as_ref().unwrap_or(shared);
            let mut d = Mat::<c64>::from_fn(n, 1, |i, _| r[i]);
            lu.solve_in_place(d.as_mut());
            for (i, xi) in x.iter_mut().enumerate() {
                *xi -= d[(i, 0)];
            }
            let scale = dot(&w, &x);
            if scale.norm() == 0.0 || !scale.re.is_finite() || !scale.im.is_finite() {
                return Err(Error::Solve(format!(
                    "refinement near s = {s0} lost its vector"
                )));
            }
            for xi in &mut x {
                *xi /= scale;
            }
            (s, r) = self.step_values(&x, &self.products(&x), s);
            // the denominators of the start vector (x changes little after the first step:
            // w^H x = 1), the exact backward error once this estimate says converged
            error = self.grouped_ratio(&r, &magnitudes, s);
            exact_error = false;
            if converged(&error) {
                magnitudes = self.magnitudes(&x);
                error = self.grouped_ratio(&r, &magnitudes, s);
                exact_error = true;
            }
            let worst = error[0].max(error[1]);
            // a row group that carries almost nothing (the pressure rows of a mode without
            // air, say) stalls at its round-off: stop when three iterations gained less than
            // a factor 2 below the stall tolerance
            let k = history.len();
            if k >= 3 && worst <= params.stalled_tolerance && worst > 0.5 * history[k - 3] {
                stalled = true;
                break;
            }
            history.push(worst);
        }
        let error = if exact_error {
            error
        } else {
            self.grouped_ratio(&r, &self.magnitudes(&x), s)
        };
        Ok(ExactPair {
            eigenvalue: s,
            vector: x,
            backward_error: error,
            iterations,
            converged: converged(&error) || stalled,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::Triplet;

    fn sparse(n: usize, t: &[(usize, usize, f64)]) -> SparseColMat<usize, f64> {
        let t: Vec<_> = t.iter().map(|&(i, j, v)| Triplet::new(i, j, v)).collect();
        SparseColMat::try_new_from_triplets(n, n, &t).unwrap()
    }

    /// A 2-DOF chain with viscous and hysteretic damping: the exact roots are those of
    /// `det T(s) = 0`, a quartic solved here by the companion matrix's dense eigenvalues
    /// (faer), an independent path.
    #[test]
    fn refines_a_perturbed_root_of_a_damped_chain_to_the_dense_companion_root() {
        let k = [[3000.0, -1000.0], [-1000.0, 1000.0]];
        let m = [2.0, 1.0];
        let c = [[1.2, -0.4], [-0.4, 0.4]];
        let eta = 0.05;
        let sys = PhysicalSystem {
            mass: sparse(2, &[(0, 0, m[0]), (1, 1, m[1])]),
            stiffness: sparse(
                2,
                &[
                    (0, 0, k[0][0]),
                    (0, 1, k[0][1]),
                    (1, 0, k[1][0]),
                    (1, 1, k[1][1]),
                ],
            ),
            viscous: sparse(
                2,
                &[
                    (0, 0, c[0][0]),
                    (0, 1, c[0][1]),
                    (1, 0, c[1][0]),
                    (1, 1, c[1][1]),
                ],
            ),
            hysteretic: sparse(
                2,
                &[
                    (0, 0, eta * k[0][0]),
                    (0, 1, eta * k[0][1]),
                    (1, 0, eta * k[1][0]),
                    (1, 1, eta * k[1][1]),
                ],
            ),
        };
        // first-order form A = [0 I; -M^-1 (K + jH), -M^-1 C]
        let a = Mat::<c64>::from_fn(4, 4, |i, j| {
            let z = c64::new(0.0, 0.0);
            match (i < 2, j < 2) {
                (true, true) => z,
                (true, false) => c64::new(if j - 2 == i { 1.0 } else { 0.0 }, 0.0),
                (false, true) => -c64::new(k[i - 2][j], eta * k[i - 2][j]) / m[i - 2],
                (false, false) => c64::new(-c[i - 2][j - 2] / m[i - 2], 0.0),
            }
        });
        let evd = a.eigen().unwrap();
        let q = QuadraticEigenproblem::new(sys, 2).unwrap();
        let mut checked = 0;
        for r in 0..4 {
            let exact = evd.S()[r];
            if exact.im <= 0.0 {
                continue;
            }
            let x0: Vec<c64> = (0..2)
                .map(|i| evd.U()[(i, r)] + c64::new(0.01 * (i as f64 + 1.0), -0.02))
                .collect();
            let s0 = exact * c64::new(1.01, 0.003);
            let p = q.refine(s0, &x0, &RefineParams::default()).unwrap();
            assert!(p.converged, "{p:?}");
            assert!(
                (p.eigenvalue - exact).norm() < 1e-11 * exact.norm(),
                "{} vs {exact}",
                p.eigenvalue
            );
            checked += 1;
        }
        assert_eq!(checked, 2);
    }

    #[test]
    fn nearest_root_solves_the_quadratic() {
        let (a, b, c) = (c64::new(2.0, 0.5), c64::new(-1.0, 3.0), c64::new(4.0, -2.0));
        for near in [c64::new(10.0, 10.0), c64::new(-10.0, -10.0)] {
            let r = nearest_root(a, b, c, near);
            assert!((a * r * r + b * r + c).norm() < 1e-12);
        }
    }
}
