//! Sparse symmetric (indefinite) `L D L^T` factorization with inertia, built on faer 0.24's
//! supernodal sparse Cholesky family.
//!
//! The symbolic analysis (AMD fill-reducing ordering, elimination tree, supernodes) is done once
//! per sparsity pattern; each numeric factorization (a new shift `sigma` of a pencil
//! `K - sigma M`, a new prestress stiffness) reuses it. Two numeric kernels are offered
//! ([`Pivoting`]):
//!
//! * [`Pivoting::None`]: supernodal `L D L^T` without pivoting
//!   (`SymbolicCholesky::factorize_numeric_ldlt`). Stable for definite matrices and the usual
//!   choice of FE codes for shifted stiffness matrices.
//! * [`Pivoting::IntranodeBunchKaufman`]: supernodal `L B L^T` with Bunch-Kaufman pivoting
//!   inside each supernode (`SymbolicCholesky::factorize_numeric_intranode_lblt`), `B` block
//!   diagonal with 1x1 and 2x2 blocks: more robust for shifts inside the spectrum.
//!
//! **Inertia.** By Sylvester's law of inertia, `A = P L B L^T P^T` has as many negative,
//! zero and positive eigenvalues as the block diagonal `B` (Parlett, "The Symmetric
//! Eigenvalue Problem", SIAM 1998, Sec. 3.3; Bunch & Kaufman, Math. Comp. 31 (1977)). For a
//! 2x2 block `[[a, b], [b, c]]` the signs of its two eigenvalues are read from its determinant
//! and trace. [`Inertia::negative`] of `K - sigma M` is the Sturm count used by the eigen solver.
//!
//! **Singularity.** A pivot is declared numerically zero when `|d_i| <= singular_pivot_ratio *
//! |a_ii|` (`a_ii` the diagonal of the input matrix at the pivot's row), when it is exactly zero,
//! or when the factor is not finite. This is the classical "factor diagonal ratio" diagnostic of
//! FE solvers: a ratio that small means the matrix is singular to working precision (a shift on
//! an eigenvalue, a free body in a static solve, a DOF with neither stiffness nor mass), or that
//! elimination without pivoting met a near-zero pivot; in both cases the factor is rejected with
//! [`FactorError::Singular`].
//!
//! faer reads only the lower triangle of the input. Matrices are given with both triangles
//! stored (project convention); the wrapper scatters their lower triangles into its own
//! lower-triangular value array with slot maps computed once.

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::{LdltError, LdltRegularization};
use faer::perm::PermRef;
use faer::prelude::ReborrowMut;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, supernodal, CholeskySymbolicParams, IntranodeLbltRef, LdltRef,
    SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// Which numeric kernel factors the matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Pivoting {
    /// Supernodal `L D L^T` without pivoting (fastest; stable for definite matrices).
    None,
    /// Supernodal `L B L^T` with Bunch-Kaufman pivoting within supernodes (robust for
    /// indefinite matrices, e.g. shifts inside the spectrum).
    #[default]
    IntranodeBunchKaufman,
}

/// Parameters of a [`SymmetricFactorization`].
#[derive(Debug, Clone, Copy)]
pub struct FactorParams {
    /// Numeric kernel.
    pub pivoting: Pivoting,
    /// A pivot `d_i` with `|d_i| <= singular_pivot_ratio * |a_ii|` is numerically zero.
    pub singular_pivot_ratio: f64,
    /// Parallelism of the dense kernels inside the factorization and the solves.
    pub par: Par,
    /// Factor the symmetrically equilibrated `S A S`, `S = diag(|a_ii|^{-1/2})` (a congruence:
    /// same inertia). FE matrices mix translational and rotational DOFs whose diagonals differ
    /// by orders of magnitude; without scaling the normwise-stable factorization leaves large
    /// relative errors in the small-scaled DOFs (van der Sluis, Numer. Math. 14 (1969): the
    /// diagonal scaling is near-optimal for symmetric positive definite matrices).
    pub equilibrate: bool,
}

impl Default for FactorParams {
    fn default() -> Self {
        FactorParams {
            pivoting: Pivoting::default(),
            singular_pivot_ratio: 1e-12,
            // faer's parallel supernodal kernels were slower than the sequential ones for
            // 7k-30k DOF ring models on 2 shared cores; callers parallelize above
            par: Par::Seq,
            equilibrate: true,
        }
    }
}

/// Numbers of negative, (numerically) zero and positive eigenvalues of a symmetric matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Inertia {
    /// Negative eigenvalues.
    pub negative: usize,
    /// Numerically zero eigenvalues (pivots below the singularity threshold).
    pub zero: usize,
    /// Positive eigenvalues.
    pub positive: usize,
}

/// Errors of the sparse symmetric factorization.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FactorError {
    /// The matrix is not square.
    #[error("the matrix is {nrows} x {ncols}; a symmetric factorization needs a square matrix")]
    NotSquare {
        /// Rows.
        nrows: usize,
        /// Columns.
        ncols: usize,
    },
    /// The matrix is empty.
    #[error("the matrix has dimension 0")]
    Empty,
    /// Matrices of different sizes.
    #[error("dimension mismatch: expected {expected} x {expected}, got {found} x {found}")]
    DimensionMismatch {
        /// Dimension of the analysed pattern.
        expected: usize,
        /// Dimension given.
        found: usize,
    },
    /// The numeric matrix does not have the pattern given at the symbolic analysis.
    #[error(
        "the sparsity pattern of the {which} matrix differs from the one analysed; build a new \
         factorization for a new pattern"
    )]
    PatternChanged {
        /// "first"/"K"/"M".
        which: &'static str,
    },
    /// A value is NaN or infinite.
    #[error("the matrix has a non-finite entry at ({row}, {col})")]
    NonFinite {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
    },
    /// Numerically singular (or a breakdown of elimination without pivoting).
    #[error(
        "the matrix is numerically singular: pivot {pivot} (matrix row {row}) has \
         |d|/|a_ii| = {ratio:e} ({zero} numerically zero pivots)"
    )]
    Singular {
        /// Pivot position in the factor.
        pivot: usize,
        /// Row of the input matrix this pivot eliminates.
        row: usize,
        /// The smallest ratio `|d_i| / |a_ii|` found.
        ratio: f64,
        /// Number of numerically zero pivots.
        zero: usize,
    },
    /// faer's symbolic analysis failed (out of memory, index overflow).
    #[error("symbolic analysis failed: {0}")]
    Symbolic(String),
    /// `solve_in_place` before a successful numeric factorization.
    #[error("no valid numeric factorization: call refactor first (the last one failed?)")]
    NotFactorized,
    /// Right-hand side of the wrong height.
    #[error("right-hand side has {found} rows, the matrix has {expected}")]
    RhsMismatch {
        /// Matrix dimension.
        expected: usize,
        /// Rows of the rhs.
        found: usize,
    },
}

/// Slot map of one input pattern into the factorization's lower-triangular value array.
#[derive(Debug, Clone)]
struct InputMap {
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// For every stored entry of the input: slot in `values`, or `usize::MAX` (upper triangle).
    slots: Vec<usize>,
}

impl InputMap {
    fn matches(&self, a: SymbolicSparseColMatRef<'_, usize>) -> bool {
        a.col_ptr() == self.col_ptr.as_slice()
            && a.col_nnz().is_none()
            && a.row_idx() == self.row_idx.as_slice()
    }
}

/// A symmetric sparse matrix factorization `A = P L B L^T P^T` with a reusable symbolic
/// analysis; see the [module documentation](self).
pub struct SymmetricFactorization {
    n: usize,
    params: FactorParams,
    /// Lower-triangular pattern (diagonal included) of the analysed matrix.
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// Values of the matrix being factored (lower triangle, in `row_idx` order).
    values: Vec<f64>,
    /// Slot of the diagonal of each column in `values`.
    diag_slot: Vec<usize>,
    /// Equilibration `S` (ones when disabled).
    scale: Vec<f64>,
    inputs: Vec<InputMap>,
    symbolic: std::sync::Arc<SymbolicCholesky<usize>>,
    l_values: Vec<f64>,
    subdiag: Vec<f64>,
    perm_fwd: Vec<usize>,
    perm_inv: Vec<usize>,
    /// Matrix row eliminated by each pivot (fill-reducing and pivoting permutations composed).
    pivot_rows: Vec<usize>,
    mem: MemBuffer,
    /// Workspaces of the (possibly parallel) solves.
    solve_mem: Vec<(StackReq, MemBuffer)>,
    inertia: Option<Inertia>,
    min_pivot_ratio: f64,
}

impl std::fmt::Debug for SymmetricFactorization {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SymmetricFactorization")
            .field("n", &self.n)
            .field("nnz_lower", &self.row_idx.len())
            .field("nnz_factor", &self.l_values.len())
            .field("pivoting", &self.params.pivoting)
            .field("inertia", &self.inertia)
            .finish()
    }
}

fn check_square(a: SymbolicSparseColMatRef<'_, usize>) -> Result<usize, FactorError> {
    if a.nrows() != a.ncols() {
        return Err(FactorError::NotSquare {
            nrows: a.nrows(),
            ncols: a.ncols(),
        });
    }
    if a.nrows() == 0 {
        return Err(FactorError::Empty);
    }
    Ok(a.nrows())
}

/// Iterates the (row, col, entry index) of a CSC pattern.
fn for_each_entry(a: SymbolicSparseColMatRef<'_, usize>, mut f: impl FnMut(usize, usize, usize)) {
    let cp = a.col_ptr();
    let ri = a.row_idx();
    for j in 0..a.ncols() {
        let start = cp[j];
        let end = match a.col_nnz() {
            Some(nnz) => start + nnz[j],
            None => cp[j + 1],
        };
        for (e, &i) in ri.iter().enumerate().take(end).skip(start) {
            f(i, j, e);
        }
    }
}

impl SymmetricFactorization {
    /// Symbolic analysis of a symmetric matrix with the pattern of `a` (both triangles or only
    /// the lower one stored). Numeric factorizations then use [`Self::refactor`].
    pub fn new(
        a: SymbolicSparseColMatRef<'_, usize>,
        params: FactorParams,
    ) -> Result<Self, FactorError> {
        Self::from_patterns(&[a], params)
    }

    /// Symbolic analysis of the pencil `K - sigma M` on the union of the patterns of `k` and
    /// `m`; numeric factorizations then use [`Self::refactor_shifted`].
    pub fn for_pencil(
        k: SymbolicSparseColMatRef<'_, usize>,
        m: SymbolicSparseColMatRef<'_, usize>,
        params: FactorParams,
    ) -> Result<Self, FactorError> {
        Self::from_patterns(&[k, m], params)
    }

    fn from_patterns(
        patterns: &[SymbolicSparseColMatRef<'_, usize>],
        params: FactorParams,
    ) -> Result<Self, FactorError> {
        let n = check_square(patterns[0])?;
        for p in patterns {
            let found = check_square(*p)?;
            if found != n {
                return Err(FactorError::DimensionMismatch { expected: n, found });
            }
        }
        // Union of the lower triangles, diagonal always present.
        let mut cols: Vec<Vec<usize>> = (0..n).map(|j| vec![j]).collect();
        for p in patterns {
            for_each_entry(*p, |i, j, _| {
                if i > j {
                    cols[j].push(i);
                }
            });
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for c in &mut cols {
            c.sort_unstable();
            c.dedup();
            row_idx.extend_from_slice(c);
            col_ptr.push(row_idx.len());
        }
        drop(cols);
        let diag_slot: Vec<usize> = (0..n).map(|j| col_ptr[j]).collect();
        let slot = |i: usize, j: usize| -> usize {
            let s = col_ptr[j];
            s + row_idx[s..col_ptr[j + 1]]
                .binary_search(&i)
                .expect("entry of the union pattern")
        };
        let inputs = patterns
            .iter()
            .map(|p| {
                let mut slots = vec![usize::MAX; p.row_idx().len()];
                for_each_entry(*p, |i, j, e| {
                    if i >= j {
                        slots[e] = slot(i, j);
                    }
                });
                InputMap {
                    col_ptr: p.col_ptr().to_vec(),
                    row_idx: p.row_idx().to_vec(),
                    slots,
                }
            })
            .collect::<Vec<_>>();
        let lower = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        let symbolic = factorize_symbolic_cholesky(
            lower,
            Side::Lower,
            SymmetricOrdering::Amd,
            CholeskySymbolicParams {
                supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                ..Default::default()
            },
        )
        .map_err(|e| FactorError::Symbolic(format!("{e:?}")))?;
        let l_values = vec![0.0; symbolic.len_val()];
        let mem_req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(params.par, Default::default()),
            symbolic
                .factorize_numeric_intranode_lblt_scratch::<f64>(params.par, Default::default()),
        ]);
        let mem = MemBuffer::try_new(mem_req)
            .map_err(|_| FactorError::Symbolic("out of memory for the workspace".into()))?;
        let values = vec![0.0; row_idx.len()];
        Ok(SymmetricFactorization {
            n,
            params,
            col_ptr,
            row_idx,
            values,
            diag_slot,
            scale: vec![1.0; n],
            inputs,
            symbolic: std::sync::Arc::new(symbolic),
            l_values,
            subdiag: vec![0.0; n],
            perm_fwd: (0..n).collect(),
            perm_inv: (0..n).collect(),
            pivot_rows: (0..n).collect(),
            mem,
            solve_mem: Vec::new(),
            inertia: None,
            min_pivot_ratio: f64::NAN,
        })
    }

    /// A factorization with this one's symbolic analysis (union pattern, fill-reducing
    /// ordering, supernodes, the inputs' slot maps; they depend on the patterns only) and no
    /// values, with `params`: what [`Self::for_pencil`] returns for the same patterns, without
    /// analysing them again. For
    /// matrices of one pattern with other values (the harmonics of a cyclic model); a matrix
    /// of another pattern is refused by the numeric factorization
    /// ([`FactorError::PatternChanged`]), see [`Self::analysed_for`].
    pub fn with_same_analysis(&self, params: FactorParams) -> Result<Self, FactorError> {
        let n = self.n;
        let symbolic = self.symbolic.clone();
        let mem_req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(params.par, Default::default()),
            symbolic
                .factorize_numeric_intranode_lblt_scratch::<f64>(params.par, Default::default()),
        ]);
        let mem = MemBuffer::try_new(mem_req)
            .map_err(|_| FactorError::Symbolic("out of memory for the workspace".into()))?;
        Ok(SymmetricFactorization {
            n,
            params,
            col_ptr: self.col_ptr.clone(),
            row_idx: self.row_idx.clone(),
            values: vec![0.0; self.row_idx.len()],
            diag_slot: self.diag_slot.clone(),
            scale: vec![1.0; n],
            inputs: self.inputs.clone(),
            l_values: vec![0.0; symbolic.len_val()],
            symbolic,
            subdiag: vec![0.0; n],
            perm_fwd: (0..n).collect(),
            perm_inv: (0..n).collect(),
            pivot_rows: (0..n).collect(),
            mem,
            solve_mem: Vec::new(),
            inertia: None,
            min_pivot_ratio: f64::NAN,
        })
    }

    /// Whether the factorization was analysed for exactly these input patterns (in order).
    pub fn analysed_for(&self, patterns: &[SymbolicSparseColMatRef<'_, usize>]) -> bool {
        patterns.len() == self.inputs.len()
            && patterns
                .iter()
                .zip(&self.inputs)
                .all(|(p, m)| m.matches(*p))
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored values of the factor `L` (fill-in included).
    pub fn factor_len(&self) -> usize {
        self.l_values.len()
    }

    /// The parameters.
    pub fn params(&self) -> &FactorParams {
        &self.params
    }

    /// Inertia of the last successful numeric factorization.
    pub fn inertia(&self) -> Option<Inertia> {
        self.inertia
    }

    /// Smallest `|d_i| / |a_ii|` over the pivots of the last numeric factorization (a
    /// conditioning diagnostic).
    pub fn min_pivot_ratio(&self) -> f64 {
        self.min_pivot_ratio
    }

    fn scatter(
        &mut self,
        input: usize,
        a: SparseColMatRef<'_, usize, f64>,
        scale: f64,
        which: &'static str,
    ) -> Result<(), FactorError> {
        if a.nrows() != self.n || a.ncols() != self.n {
            return Err(FactorError::DimensionMismatch {
                expected: self.n,
                found: a.nrows(),
            });
        }
        let map = &self.inputs[input];
        if !map.matches(a.symbolic()) {
            return Err(FactorError::PatternChanged { which });
        }
        let vals = a.val();
        for (e, (&s, &v)) in map.slots.iter().zip(vals).enumerate() {
            if !v.is_finite() {
                let col = map.col_ptr.partition_point(|&p| p <= e) - 1;
                return Err(FactorError::NonFinite {
                    row: map.row_idx[e],
                    col,
                });
            }
            if s != usize::MAX {
                self.values[s] += scale * v;
            }
        }
        Ok(())
    }

    /// Numeric factorization of `a` (same pattern as given to [`Self::new`]).
    pub fn refactor(&mut self, a: SparseColMatRef<'_, usize, f64>) -> Result<Inertia, FactorError> {
        self.inertia = None;
        self.values.fill(0.0);
        self.scatter(0, a, 1.0, "first")?;
        self.factor_values()
    }

    /// Numeric factorization of `K - sigma M` (patterns as given to [`Self::for_pencil`]).
    pub fn refactor_shifted(
        &mut self,
        k: SparseColMatRef<'_, usize, f64>,
        m: SparseColMatRef<'_, usize, f64>,
        sigma: f64,
    ) -> Result<Inertia, FactorError> {
        self.inertia = None;
        if self.inputs.len() != 2 {
            return Err(FactorError::PatternChanged { which: "M" });
        }
        self.values.fill(0.0);
        self.scatter(0, k, 1.0, "K")?;
        self.scatter(1, m, -sigma, "M")?;
        self.factor_values()
    }

    fn factor_values(&mut self) -> Result<Inertia, FactorError> {
        let n = self.n;
        // symmetric diagonal equilibration S A S, S = diag(|a_ii|^-1/2)
        if self.params.equilibrate {
            for j in 0..n {
                let d = self.values[self.diag_slot[j]].abs();
                self.scale[j] = if d > 0.0 && d.is_finite() {
                    1.0 / d.sqrt()
                } else {
                    1.0
                };
            }
            for j in 0..n {
                let sj = self.scale[j];
                for e in self.col_ptr[j]..self.col_ptr[j + 1] {
                    self.values[e] *= sj * self.scale[self.row_idx[e]];
                }
            }
        }
        let a = SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx),
            &self.values,
        );
        let par = self.params.par;
        let stack = MemStack::new(&mut self.mem);
        match self.params.pivoting {
            Pivoting::None => {
                let r = self.symbolic.factorize_numeric_ldlt(
                    &mut self.l_values,
                    a,
                    Side::Lower,
                    LdltRegularization::default(),
                    par,
                    stack,
                    Default::default(),
                );
                self.subdiag.fill(0.0);
                match self.symbolic.perm() {
                    Some(p) => self.pivot_rows.copy_from_slice(p.arrays().0),
                    None => self
                        .pivot_rows
                        .iter_mut()
                        .enumerate()
                        .for_each(|(i, r)| *r = i),
                }
                if let Err(LdltError::ZeroPivot { index }) = r {
                    let row = self.pivot_rows[index];
                    self.min_pivot_ratio = 0.0;
                    return Err(FactorError::Singular {
                        pivot: index,
                        row,
                        ratio: 0.0,
                        zero: 1,
                    });
                }
            }
            Pivoting::IntranodeBunchKaufman => {
                let _ = self.symbolic.factorize_numeric_intranode_lblt(
                    &mut self.l_values,
                    &mut self.subdiag,
                    &mut self.perm_fwd,
                    &mut self.perm_inv,
                    a,
                    Side::Lower,
                    par,
                    stack,
                    Default::default(),
                );
                // Compose the fill-reducing permutation with the intranodal pivoting: pivot i
                // eliminates matrix row fwd[dyn_fwd[i]].
                match self.symbolic.perm() {
                    Some(p) => {
                        let fwd = p.arrays().0;
                        for i in 0..n {
                            self.pivot_rows[i] = fwd[self.perm_fwd[i]];
                        }
                    }
                    None => self.pivot_rows.copy_from_slice(&self.perm_fwd),
                }
            }
        }
        let (inertia, worst) = self.compute_inertia();
        self.min_pivot_ratio = worst.1;
        if inertia.zero > 0 {
            return Err(FactorError::Singular {
                pivot: worst.0,
                row: worst.2,
                ratio: worst.1,
                zero: inertia.zero,
            });
        }
        self.inertia = Some(inertia);
        Ok(inertia)
    }

    /// Inertia of the block diagonal factor and the worst pivot (position, ratio, row).
    fn compute_inertia(&self) -> (Inertia, (usize, f64, usize)) {
        let mut inertia = Inertia::default();
        let mut worst = (0usize, f64::INFINITY, 0usize);
        let tol = self.params.singular_pivot_ratio;
        let diag_a = |i: usize| self.values[self.diag_slot[self.pivot_rows[i]]].abs();
        let mut classify = |d: f64, scale: f64, pos: usize, inertia: &mut Inertia| {
            let ratio = if scale > 0.0 {
                d.abs() / scale
            } else if d == 0.0 {
                0.0
            } else {
                f64::INFINITY
            };
            if ratio < worst.1 || !d.is_finite() {
                worst = (
                    pos,
                    if d.is_finite() { ratio } else { 0.0 },
                    self.pivot_rows[pos],
                );
            }
            if !d.is_finite() || ratio <= tol {
                inertia.zero += 1;
            } else if d < 0.0 {
                inertia.negative += 1;
            } else {
                inertia.positive += 1;
            }
        };
        let sym = match self.symbolic.raw() {
            SymbolicCholeskyRaw::Supernodal(sym) => sym,
            SymbolicCholeskyRaw::Simplicial(simplicial) => {
                // faer keeps tiny problems simplicial even when supernodal is forced: a plain
                // LDL^T whose D is the first (diagonal) entry of every column of L
                let col_ptr = simplicial.col_ptr();
                for (j, &p) in col_ptr.iter().enumerate().take(self.n) {
                    classify(self.l_values[p], diag_a(j), j, &mut inertia);
                }
                return (inertia, worst);
            }
        };
        let lref = supernodal::SupernodalLdltRef::new(sym, &self.l_values);
        for s in 0..sym.n_supernodes() {
            let node = lref.supernode(s);
            let start = node.start();
            let val = node.val();
            let size = val.ncols();
            let mut j = 0;
            while j < size {
                let g = start + j;
                let sub = self.subdiag[g];
                if sub == 0.0 || j + 1 >= size {
                    classify(val[(j, j)], diag_a(g), g, &mut inertia);
                    j += 1;
                } else {
                    // 2x2 block [[a, b], [b, c]]: eigenvalues mean +- radius.
                    let a = val[(j, j)];
                    let c = val[(j + 1, j + 1)];
                    let mean = 0.5 * (a + c);
                    let radius = (0.25 * (a - c) * (a - c) + sub * sub).sqrt();
                    let scale = diag_a(g).max(diag_a(g + 1));
                    let (e1, e2) = (mean - radius, mean + radius);
                    // the smaller eigenvalue in modulus computed stably from the determinant
                    let det = a * c - sub * sub;
                    let big = if e1.abs() > e2.abs() { e1 } else { e2 };
                    let small = if big != 0.0 { det / big } else { 0.0 };
                    classify(big, scale, g, &mut inertia);
                    classify(small, scale, g + 1, &mut inertia);
                    j += 2;
                }
            }
        }
        (inertia, worst)
    }

    /// Solves `A X = B` in place for a block of right-hand sides (`rhs` is `n x k`).
    pub fn solve_in_place(&mut self, rhs: MatMut<'_, f64>) -> Result<(), FactorError> {
        self.solve_in_place_threads(rhs, 1)
    }

    /// [`Self::solve_in_place`] with the columns split over up to `threads` rayon tasks (each
    /// a sequential supernodal solve with its own workspace): the triangular solves of a block
    /// are independent per column, and splitting them scales better on few cores than
    /// parallelizing inside the supernodes.
    pub fn solve_in_place_threads(
        &mut self,
        rhs: MatMut<'_, f64>,
        threads: usize,
    ) -> Result<(), FactorError> {
        if self.inertia.is_none() {
            return Err(FactorError::NotFactorized);
        }
        if rhs.nrows() != self.n {
            return Err(FactorError::RhsMismatch {
                expected: self.n,
                found: rhs.nrows(),
            });
        }
        let k = rhs.ncols();
        let parts = threads.clamp(1, k.max(1));
        let par = if parts > 1 { Par::Seq } else { self.params.par };
        let per = k.div_ceil(parts);
        let need = self.symbolic.solve_in_place_scratch::<f64>(per, par);
        while self.solve_mem.len() < parts {
            self.solve_mem
                .push((StackReq::empty(), MemBuffer::new(StackReq::empty())));
        }
        for (req, mem) in self.solve_mem.iter_mut().take(parts) {
            if need.size_bytes() > req.size_bytes() || need.align_bytes() > req.align_bytes() {
                *req = req.or(need);
                *mem = MemBuffer::new(*req);
            }
        }
        let mut rhs = rhs;
        if self.params.equilibrate {
            scale_rows(rhs.rb_mut(), &self.scale);
        }
        let mut mems = std::mem::take(&mut self.solve_mem);
        let this = &*self;
        let solve_part = |rhs: MatMut<'_, f64>, mem: &mut MemBuffer| {
            let stack = MemStack::new(mem);
            match this.params.pivoting {
                Pivoting::None => {
                    LdltRef::new(&this.symbolic, &this.l_values).solve_in_place_with_conj(
                        Conj::No,
                        rhs,
                        par,
                        stack,
                    );
                }
                Pivoting::IntranodeBunchKaufman => {
                    let perm = PermRef::new_checked(&this.perm_fwd, &this.perm_inv, this.n);
                    IntranodeLbltRef::new(&this.symbolic, &this.l_values, &this.subdiag, perm)
                        .solve_in_place_with_conj(Conj::No, rhs, par, stack);
                }
            }
        };
        // split the columns recursively into `parts` tasks
        fn split<F: Fn(MatMut<'_, f64>, &mut MemBuffer) + Sync>(
            rhs: MatMut<'_, f64>,
            mems: &mut [(StackReq, MemBuffer)],
            per: usize,
            f: &F,
        ) {
            if mems.len() <= 1 || rhs.ncols() <= per {
                f(rhs, &mut mems[0].1);
                return;
            }
            let half = mems.len() / 2;
            let cols = (per * half).min(rhs.ncols());
            let (left, right) = rhs.split_at_col_mut(cols);
            let (m0, m1) = mems.split_at_mut(half);
            rayon::join(|| split(left, m0, per, f), || split(right, m1, per, f));
        }
        split(rhs.rb_mut(), &mut mems[..parts], per, &solve_part);
        self.solve_mem = mems;
        if self.params.equilibrate {
            scale_rows(rhs, &self.scale);
        }
        Ok(())
    }
}

/// `x[i, :] *= s[i]`.
fn scale_rows(mut x: MatMut<'_, f64>, s: &[f64]) {
    for j in 0..x.ncols() {
        for (i, &si) in s.iter().enumerate() {
            x[(i, j)] *= si;
        }
    }
}

#[cfg(test)]
mod tiny_tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};

    fn mat(n: usize, t: &[(usize, usize, f64)]) -> SparseColMat<usize, f64> {
        let t: Vec<_> = t.iter().map(|&(i, j, v)| Triplet::new(i, j, v)).collect();
        SparseColMat::try_new_from_triplets(n, n, &t).unwrap()
    }

    #[test]
    fn tiny_matrices_factor_solve_and_count_inertia() {
        // 1 x 1 negative
        let a = mat(1, &[(0, 0, -2.0)]);
        let mut f = SymmetricFactorization::new(a.symbolic(), FactorParams::default()).unwrap();
        let inertia = f.refactor(a.as_ref()).unwrap();
        assert_eq!(
            (inertia.negative, inertia.zero, inertia.positive),
            (1, 0, 0)
        );
        let mut x = faer::Mat::<f64>::from_fn(1, 1, |_, _| 4.0);
        f.solve_in_place(x.as_mut()).unwrap();
        assert!((x[(0, 0)] + 2.0).abs() < 1e-14);
        // 2 x 2 SPD
        let a = mat(2, &[(0, 0, 4.0), (1, 0, 1.0), (0, 1, 1.0), (1, 1, 3.0)]);
        let mut f = SymmetricFactorization::new(a.symbolic(), FactorParams::default()).unwrap();
        let inertia = f.refactor(a.as_ref()).unwrap();
        assert_eq!(inertia.positive, 2);
        let mut x = faer::Mat::<f64>::from_fn(2, 1, |i, _| [5.0, 4.0][i]);
        f.solve_in_place(x.as_mut()).unwrap();
        assert!((x[(0, 0)] - 1.0).abs() < 1e-14 && (x[(1, 0)] - 1.0).abs() < 1e-14);
        // 2 x 2 singular
        let a = mat(2, &[(0, 0, 1.0), (1, 0, -1.0), (0, 1, -1.0), (1, 1, 1.0)]);
        let mut f = SymmetricFactorization::new(a.symbolic(), FactorParams::default()).unwrap();
        assert!(matches!(
            f.refactor(a.as_ref()),
            Err(FactorError::Singular { .. })
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::sparse::{SparseColMat, Triplet};
    use faer::Mat;

    /// Tridiagonal `[-1, 2 - s, -1]` (1-D Laplacian shifted by s): eigenvalues
    /// `2 - s - 2 cos(k pi / (n + 1))`.
    fn laplacian(n: usize, s: f64) -> SparseColMat<usize, f64> {
        let mut t = Vec::new();
        for i in 0..n {
            t.push(Triplet::new(i, i, 2.0 - s));
            if i + 1 < n {
                t.push(Triplet::new(i + 1, i, -1.0));
                t.push(Triplet::new(i, i + 1, -1.0));
            }
        }
        SparseColMat::try_new_from_triplets(n, n, &t).unwrap()
    }

    #[test]
    fn inertia_of_shifted_laplacian_counts_eigenvalues_below_shift() {
        let n = 50;
        for pivoting in [Pivoting::None, Pivoting::IntranodeBunchKaufman] {
            for &s in &[0.3, 1.05, 2.7, 3.9] {
                let a = laplacian(n, s);
                let mut f = SymmetricFactorization::new(
                    a.symbolic(),
                    FactorParams {
                        pivoting,
                        ..Default::default()
                    },
                )
                .unwrap();
                let inertia = f
                    .refactor(a.as_ref())
                    .map_err(|e| format!("{pivoting:?} {s} {e}"))
                    .unwrap();
                let expected = (1..=n)
                    .filter(|&k| {
                        2.0 - 2.0 * (k as f64 * std::f64::consts::PI / (n as f64 + 1.0)).cos() < s
                    })
                    .count();
                assert_eq!(inertia.negative, expected, "{pivoting:?} s={s}");
                assert_eq!(inertia.negative + inertia.positive, n);
                // solve check
                let b = Mat::<f64>::from_fn(n, 3, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
                let mut x = b.clone();
                f.solve_in_place(x.as_mut()).unwrap();
                let r = a.as_ref() * x.as_ref() - b.as_ref();
                assert!(r.norm_l2() < 1e-9 * b.norm_l2(), "{pivoting:?} s={s}");
            }
        }
    }

    #[test]
    fn shift_on_an_eigenvalue_is_singular() {
        // 2 - 1 - 2 cos(17 pi / 51) = 0: the shifted Laplacian is exactly singular
        let a = laplacian(50, 1.0);
        for pivoting in [Pivoting::None, Pivoting::IntranodeBunchKaufman] {
            let mut f = SymmetricFactorization::new(
                a.symbolic(),
                FactorParams {
                    pivoting,
                    ..Default::default()
                },
            )
            .unwrap();
            let e = f.refactor(a.as_ref()).unwrap_err();
            assert!(matches!(e, FactorError::Singular { .. }), "{e:?}");
        }
    }

    #[test]
    fn singular_matrix_is_reported() {
        // free-free chain: singular Laplacian with zero row sums
        let n = 10;
        let mut t = Vec::new();
        for i in 0..n {
            let d = if i == 0 || i == n - 1 { 1.0 } else { 2.0 };
            t.push(Triplet::new(i, i, d));
            if i + 1 < n {
                t.push(Triplet::new(i + 1, i, -1.0));
                t.push(Triplet::new(i, i + 1, -1.0));
            }
        }
        let a = SparseColMat::try_new_from_triplets(n, n, &t).unwrap();
        for pivoting in [Pivoting::None, Pivoting::IntranodeBunchKaufman] {
            let mut f = SymmetricFactorization::new(
                a.symbolic(),
                FactorParams {
                    pivoting,
                    ..Default::default()
                },
            )
            .unwrap();
            let e = f.refactor(a.as_ref()).unwrap_err();
            assert!(matches!(e, FactorError::Singular { .. }), "{e:?}");
            assert!(f.solve_in_place(Mat::zeros(n, 1).as_mut()).is_err());
        }
    }
}
