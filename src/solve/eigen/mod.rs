//! Sparse generalized symmetric eigen solver: the lowest modes of `K x = lambda M x`.
//!
//! `K` is symmetric (it may be singular, e.g. free-free bodies, or indefinite, e.g. with
//! prestress), `M` symmetric positive semi-definite (consistent or lumped, possibly with zero
//! diagonal entries such as massless drilling DOFs). Eigenvalues are `lambda = omega^2`
//! (rad^2/s^2); [`hz_to_lambda`] and [`lambda_to_hz`] convert.
//!
//! # Algorithm
//!
//! **Shift-invert spectral transformation** (Ericsson & Ruhe, "The spectral transformation
//! Lanczos method for the numerical solution of large sparse generalized symmetric eigenvalue
//! problems", Math. Comp. 35 (1980) 1251-1268). With `A = K - sigma M` factored once as
//! `P L B L^T P^T` ([`SymmetricFactorization`]), the operator `W = A^{-1} M` is self-adjoint in
//! the (semi-)inner product `<x, y>_M = x^T M y` and has eigenvalues `theta = 1/(lambda -
//! sigma)`: the eigenvalues nearest the shift become the largest in modulus and converge first,
//! and the infinite eigenvalues of a singular `M` map to `theta = 0`.
//!
//! **Block Lanczos with full M-reorthogonalization** (Grimes, Lewis & Simon, "A shifted block
//! Lanczos algorithm for solving sparse symmetric generalized eigenproblems", SIAM J. Matrix
//! Anal. Appl. 15 (1994) 228-272). A block of `p` vectors ([`EigenParams::block_size`]) is
//! expanded at a time: one sparse triangular solve with `p` right-hand sides (BLAS-3 work in
//! faer's supernodes, cheaper per column than single solves because the factor is read once
//! per block) and one sparse `M` product per block. Larger blocks converge with more columns
//! in total. The default is `p = 8`; `block_size = 0` selects `p = 4` for small factors (up to
//! 3e6 values, 7k-DOF rings) and 8 beyond (measured on the frame rings, loaded machine:
//! 7020 DOF, 80 modes: p = 2 414 ms / 186 columns, p = 4 517 ms / 248, p = 8 643 ms / 288;
//! 25920 DOF: p = 8 3.7 s, p = 4 5.3 s, p = 2 6.2 s). Small blocks were less robust in our
//! tests on a pencil with a singular `M` (a Sturm repair far from the shift), hence the default. A block also finds the `p`-fold multiplicities of symmetric
//! structures (the double modes of an axisymmetric ring) together, which a single-vector
//! Lanczos only finds through rounding errors. Every new block is M-orthogonalized against the
//! whole basis and against previously converged eigenvectors by classical Gram-Schmidt applied
//! twice (CGS2, with dense matrix products; Parlett, "The Symmetric Eigenvalue Problem", SIAM
//! 1998, Ch. 13, on why full reorthogonalization keeps the Lanczos vectors orthogonal to working
//! precision), then M-orthonormalized within the block by modified Gram-Schmidt; `M Q` is stored
//! beside `Q`, so inner products cost no extra sparse products. Rank-deficient columns (an
//! exhausted Krylov space, a block larger than the number of remaining eigenvalues) are replaced
//! by random vectors of the range of `W`, or dropped when the space is exhausted.
//!
//! **Rayleigh-Ritz and thick restart.** The projected matrix `T = Q^T M W Q` is accumulated from
//! the Gram-Schmidt coefficients (block tridiagonal in exact arithmetic, arrowhead after a
//! restart); its lower triangle (the recurrence coefficients, without the reorthogonalization
//! corrections, as in ARPACK) is the symmetric projected matrix. Its eigenpairs `(theta, s)` give Ritz vectors `y = Q s`, with
//! Lanczos residual `W y - theta y = Q_{j+1} (B s)` whose M-norm is `||B s||_2`, where `B` is the
//! coupling of the basis to the residual block. A Ritz pair has converged when
//! `||B s|| <= tol |theta|` ([`EigenParams::tolerance`]). When the basis is full, the method
//! restarts in Krylov-Schur form (Stewart, SIAM J. Matrix Anal. Appl. 23 (2001); Wu & Simon,
//! SIAM J. Matrix Anal. Appl. 22 (2000), "thick restart"), keeping the wanted Ritz vectors
//! nearest the shift and the residual block.
//!
//! **Purification.** Converged vectors are refined by `x = W y / theta = y + Q_{j+1} B s /
//! theta` (Ericsson & Ruhe 1980; Nour-Omid, Parlett, Ericsson & Jensen, Math. Comp. 48 (1987)),
//! which removes the components along the infinite eigenvalues of a singular `M`, and
//! M-normalized (`x^T M x = 1`).
//!
//! **Spectrum slicing and the Sturm sequence check** (Grimes, Lewis & Simon 1994, Sec. 3-4).
//! By Sylvester's law of inertia, the number of negative pivots of `K - sigma M` equals the
//! number of eigenvalues below `sigma` (plus a constant for an `M` with a null space on which
//! `K` is indefinite, which cancels in differences). The solver starts at the lower boundary
//! `a` of the requested range and moves upwards: after each run it places a new shift `s` in a
//! large relative gap above the converged eigenvalues, factors there, and checks that the
//! number of converged eigenvalues in `[a, s)` equals `inertia(s) - inertia(a)`. If eigenvalues
//! are missing, a run at `s` looks for them below `s` (deflating everything already found);
//! otherwise `[a, s)` is certified and the next run starts at `s` (the factorization is
//! reused). The request is complete when the certified range covers it; every check is listed in
//! [`SolveReport::sturm_checks`]. Runs at later shifts M-orthogonalize against all converged
//! eigenvectors (deflation/locking), so no eigenpair is found twice (a pair that is not
//! M-orthogonal to the ones already found is discarded as a re-found deflated direction).
//!
//! **Final Rayleigh-Ritz.** The converged vectors `X` get a Rayleigh-Ritz projection of the
//! original pencil, `(X^T K X) c = lambda (X^T M X) c` (Parlett 1998, Ch. 11): the eigenvalues
//! become Rayleigh quotients (error quadratic in the vector error), vectors from several runs
//! become exactly M-orthonormal, and clusters (double modes) are resolved within the subspace.
//!
//! **Shifts.** The default initial shift is `sigma_0 = -min((2 pi 1 Hz)^2, 1e-4 min_i
//! K_ii/M_ii)`: slightly below zero, so that `K - sigma_0 M` is definite for free-free bodies
//! (rigid-body modes at `lambda = 0`) and the lowest modes are well separated after the
//! transformation; the second term keeps it small for models in scaled units. A shift that is
//! numerically singular (on an eigenvalue; factor pivot ratio below
//! [`FactorParams::singular_pivot_ratio`]) is perturbed automatically (outwards for a range
//! boundary) and the perturbation reported in [`ShiftRecord`].
//!
//! **Work and parallelism.** Per block: one block solve (columns split over the rayon threads,
//! each a sequential supernodal solve), one sparse `M` product (row-parallel gather kernel),
//! the CGS passes as tall-skinny dense products (rows split over the threads, faer's
//! sequential gemm per chunk). All `n`-sized workspaces of a run are allocated once; the
//! expansion loop does not allocate.
//!
//! **Accuracy.** Eigenvalues agree with dense references to ~1e-13 relative. The relative
//! residual of a mode degrades with its distance from the shift when `M` is ill-conditioned
//! (FE models with small rotary inertia): on the 7020-DOF frame ring, the 30 lowest of 80
//! modes have `||r|| / ||K x||` ~ 1e-12, the higher ones 1e-9..3e-7 (backward errors stay
//! below 1e-11); with more shifts (smaller [`EigenParams::max_modes_per_shift`]) every mode
//! is near a shift and residuals drop accordingly. Well-conditioned pencils give ~1e-12.
//!
//! Reported per mode: `lambda`, the frequency, and the relative residual
//! `||K x - lambda M x|| / ||K x||` computed from the final vectors (and the backward error
//! `||r|| / ((||K||_F + |lambda| ||M||_F) ||x||)`, meaningful also for rigid-body modes where
//! `K x ~ 0`).

#[doc(hidden)]
pub mod kernels;
mod lanczos;
pub mod synthetic;

use faer::sparse::SparseColMatRef;
use faer::{Accum, Mat, Par, Side};

use crate::solve::factor::{FactorError, FactorParams, SymmetricFactorization};
use kernels::{find_asymmetry, sym_matmul};
pub use lanczos::LanczosTimings;
use lanczos::{Deflation, Operator, RunSpec, MAX_BLOCK};

/// `lambda = (2 pi f)^2` for a frequency `f` in Hz.
pub fn hz_to_lambda(f: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * f;
    w * w
}

/// Frequency in Hz of an eigenvalue, `sqrt(lambda) / (2 pi)`; negative for a negative
/// `lambda` (`-sqrt(-lambda) / (2 pi)`, an unstable mode).
pub fn lambda_to_hz(lambda: f64) -> f64 {
    lambda.signum() * lambda.abs().sqrt() / (2.0 * std::f64::consts::PI)
}

/// Which eigenpairs to compute.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EigenRequest {
    /// The `n` algebraically smallest eigenvalues.
    Lowest(usize),
    /// All eigenvalues `lambda < upper`.
    Below {
        /// Upper bound (rad^2/s^2).
        upper: f64,
    },
    /// All eigenvalues in `[lower, upper)`.
    Interval {
        /// Lower bound (rad^2/s^2).
        lower: f64,
        /// Upper bound (rad^2/s^2).
        upper: f64,
    },
}

impl EigenRequest {
    /// The `n` lowest modes.
    pub fn lowest(n: usize) -> Self {
        EigenRequest::Lowest(n)
    }

    /// All modes below `f_max` Hz.
    pub fn below_hz(f_max: f64) -> Self {
        EigenRequest::Below {
            upper: hz_to_lambda(f_max),
        }
    }

    /// All modes in `[f1, f2)` Hz (`f1 >= 0`).
    pub fn between_hz(f1: f64, f2: f64) -> Self {
        EigenRequest::Interval {
            lower: hz_to_lambda(f1),
            upper: hz_to_lambda(f2),
        }
    }
}

/// Parameters of the eigen solver.
#[derive(Debug, Clone, Copy)]
pub struct EigenParams {
    /// Lanczos block size `p` (1..=32, default 8), or 0 for the automatic choice described in
    /// the [module documentation](self). Use at least the largest expected multiplicity.
    pub block_size: usize,
    /// Convergence tolerance on `||B s|| / |theta|` (relative Lanczos residual of the
    /// shift-inverted problem). Default `1e-10`.
    pub tolerance: f64,
    /// Restarts allowed per run (one run per shift). Default 50.
    pub max_iterations: usize,
    /// Largest number of eigenpairs a single run (shift) is asked for; larger requests use
    /// several shifts. Default 200.
    pub max_modes_per_shift: usize,
    /// Basis size of a run as a multiple of the modes it seeks (>= 1.5). Default 2.5.
    pub basis_factor: f64,
    /// Initial shift; `None` = the default described in the [module documentation](self).
    pub shift: Option<f64>,
    /// Largest number of shifts (numeric factorizations) for one request. Default 40.
    pub max_shifts: usize,
    /// Relative tolerance of the symmetry check of `K` and `M`. Default `1e-10`.
    pub symmetry_tolerance: f64,
    /// Check `K` and `M` for symmetry (default `true`). `false` only for a pencil whose
    /// symmetry is already known: one checked by an earlier solver, or a symmetric part
    /// `(A + A^T) / 2`, which is symmetric to the bit because floating-point addition
    /// commutes. The square, finite and semi-definite checks stay.
    pub check_symmetry: bool,
    /// Seed of the random start blocks.
    pub seed: u64,
    /// Parallelism of the dense kernels and sparse products.
    pub par: Par,
    /// Parameters of the factorization of `K - sigma M`.
    pub factor: FactorParams,
}

impl Default for EigenParams {
    fn default() -> Self {
        EigenParams {
            block_size: 8,
            tolerance: 1e-10,
            max_iterations: 50,
            max_modes_per_shift: 200,
            basis_factor: 2.5,
            shift: None,
            max_shifts: 40,
            symmetry_tolerance: 1e-10,
            check_symmetry: true,
            seed: 0x5eed_1234_abcd_0001,
            par: Par::rayon(0),
            factor: FactorParams::default(),
        }
    }
}

/// Errors of the eigen solver (bad input or a failed computation).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EigenError {
    /// A matrix is not square.
    #[error("{which} is {nrows} x {ncols}; K and M must be square")]
    NotSquare {
        /// "K" or "M".
        which: &'static str,
        /// Rows.
        nrows: usize,
        /// Columns.
        ncols: usize,
    },
    /// K and M differ in size.
    #[error("K is {k} x {k} but M is {m} x {m}; they must have the same dimension")]
    DimensionMismatch {
        /// Dimension of K.
        k: usize,
        /// Dimension of M.
        m: usize,
    },
    /// A matrix is empty.
    #[error("the matrices have dimension 0")]
    Empty,
    /// A matrix is not symmetric.
    #[error(
        "{which} is not symmetric: entry ({row}, {col}) = {value:e} but ({col}, {row}) = \
         {transposed:e}; store both triangles of a symmetric matrix"
    )]
    NotSymmetric {
        /// "K" or "M".
        which: &'static str,
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// `a[row, col]`.
        value: f64,
        /// `a[col, row]`.
        transposed: f64,
    },
    /// A NaN or infinite entry.
    #[error("{which} has a non-finite entry in column {col}")]
    NonFinite {
        /// "K" or "M".
        which: &'static str,
        /// Column.
        col: usize,
    },
    /// M has a negative diagonal entry (it cannot be positive semi-definite).
    #[error("M[{index}, {index}] = {value:e} < 0: the mass matrix must be positive semi-definite")]
    MassNotSemiDefinite {
        /// Row.
        index: usize,
        /// Diagonal value.
        value: f64,
    },
    /// An invalid request or parameter.
    #[error("invalid request: {0}")]
    InvalidRequest(String),
    /// More modes than the pencil has finite eigenvalues.
    #[error(
        "{requested} modes requested but the pencil has at most {available} finite eigenvalues \
         (dimension, or rank of M)"
    )]
    BeyondSpectrum {
        /// Requested.
        requested: usize,
        /// Upper bound on the number of finite eigenvalues.
        available: usize,
    },
    /// Every tried shift was numerically singular.
    #[error(
        "K - sigma M is numerically singular at sigma = {sigma:e} and at {attempts} perturbed \
         shifts: K and M probably share a null vector (a DOF with neither stiffness nor mass?)"
    )]
    SingularPencil {
        /// The requested shift.
        sigma: f64,
        /// Perturbations tried.
        attempts: usize,
    },
    /// `count_eigenvalues_below` at a shift that is numerically an eigenvalue.
    #[error("sigma = {sigma:e} is numerically an eigenvalue (K - sigma M is singular)")]
    SingularShift {
        /// The shift.
        sigma: f64,
    },
    /// There are eigenvalues below every tried lower bound.
    #[error(
        "K - sigma M still has {count} negative pivots at sigma = {sigma:e}: the pencil has \
         eigenvalues far below zero (unstable prestress?); request an interval instead"
    )]
    UnboundedBelow {
        /// Lowest shift tried.
        sigma: f64,
        /// Eigenvalues below it.
        count: usize,
    },
    /// The iteration did not converge.
    #[error(
        "no convergence at shift {sigma:e}: {converged} of {wanted} wanted eigenpairs after \
         {restarts} restarts; raise max_iterations or the tolerance"
    )]
    NoConvergence {
        /// Shift.
        sigma: f64,
        /// Converged pairs.
        converged: usize,
        /// Wanted pairs.
        wanted: usize,
        /// Restarts.
        restarts: usize,
    },
    /// The Sturm check failed and could not be repaired.
    #[error(
        "Sturm sequence check failed in [{lower:e}, {upper:e}): the inertia counts {expected} \
         eigenvalues, {found} were found"
    )]
    MissedModes {
        /// Lower bound.
        lower: f64,
        /// Upper bound.
        upper: f64,
        /// Inertia difference.
        expected: usize,
        /// Found.
        found: usize,
    },
    /// Too many shifts were needed.
    #[error("the request needed more than {max_shifts} shifts; raise EigenParams::max_shifts")]
    TooManyShifts {
        /// Limit.
        max_shifts: usize,
    },
    /// Factorization failure other than singularity.
    #[error("factorization failed: {0}")]
    Factor(#[from] FactorError),
}

impl From<EigenError> for crate::Error {
    fn from(e: EigenError) -> Self {
        match e {
            EigenError::NoConvergence { .. }
            | EigenError::MissedModes { .. }
            | EigenError::TooManyShifts { .. }
            | EigenError::Factor(_)
            | EigenError::SingularPencil { .. }
            | EigenError::UnboundedBelow { .. } => crate::Error::Solve(e.to_string()),
            _ => crate::Error::Input(e.to_string()),
        }
    }
}

/// One shift used by a solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftRecord {
    /// The shift the solver wanted.
    pub requested: f64,
    /// The shift factored (differs when `requested` was numerically singular).
    pub used: f64,
    /// Eigenvalues below `used` (negative pivots).
    pub below: usize,
    /// Eigenpairs converged by the Lanczos run at this shift (0 if only used for a count).
    pub converged: usize,
}

/// One Sturm sequence check: `inertia(upper) - inertia(lower) == found`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SturmCheck {
    /// Lower shift.
    pub lower: f64,
    /// Upper shift.
    pub upper: f64,
    /// Number of eigenvalues in `[lower, upper)` by inertia.
    pub expected: usize,
    /// Converged eigenvalues found in `[lower, upper)`.
    pub found: usize,
}

impl SturmCheck {
    /// True when no eigenvalue was missed.
    pub fn passed(&self) -> bool {
        self.expected == self.found
    }
}

/// What a solve did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SolveReport {
    /// Shifts in the order factored.
    pub shifts: Vec<ShiftRecord>,
    /// Sturm checks, covering the certified range `[certified.0, certified.1)`.
    pub sturm_checks: Vec<SturmCheck>,
    /// The range in which all eigenvalues were found and counted.
    pub certified: (f64, f64),
    /// Numeric factorizations.
    pub factorizations: usize,
    /// Right-hand-side columns solved.
    pub solved_columns: usize,
    /// Lanczos restarts, all runs.
    pub restarts: usize,
    /// Largest Lanczos basis.
    pub max_basis_size: usize,
    /// Wall-clock time of the Lanczos parts, all runs.
    pub timings: LanczosTimings,
    /// Wall-clock seconds of the numeric factorizations.
    pub factor_seconds: f64,
    /// Wall-clock seconds of the final projection and residuals.
    pub residual_seconds: f64,
    /// Eigenvalues a first Sturm check found missing and an extra run at the new shift then
    /// found (the check is listed once, after the repair).
    pub recovered_modes: usize,
    /// Converged Ritz pairs rejected by the check with the original matrices or as duplicates.
    pub rejected_pairs: usize,
}

impl SolveReport {
    /// True when every Sturm check passed (always the case for a returned solution).
    pub fn all_modes_found(&self) -> bool {
        !self.sturm_checks.is_empty() && self.sturm_checks.iter().all(SturmCheck::passed)
    }
}

/// Eigenpairs, sorted by increasing eigenvalue.
#[derive(Debug, Clone)]
pub struct EigenSolution {
    /// Eigenvalues `lambda = omega^2`.
    pub eigenvalues: Vec<f64>,
    /// M-orthonormal eigenvectors, one per column (`n x eigenvalues.len()`).
    pub vectors: Mat<f64>,
    /// `||K x - lambda M x||_2 / ||K x||_2` per mode.
    pub relative_residuals: Vec<f64>,
    /// `||K x - lambda M x|| / ((||K||_F + |lambda| ||M||_F) ||x||)` per mode.
    pub backward_errors: Vec<f64>,
    /// What the solver did (shifts, Sturm checks).
    pub report: SolveReport,
}

impl EigenSolution {
    /// Number of modes.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }

    /// True when no mode was found (an empty interval).
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }

    /// Frequencies in Hz.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues.iter().map(|&l| lambda_to_hz(l)).collect()
    }
}

/// The solver for one pencil `(K, M)`: validates the input, builds the union pattern and the
/// symbolic factorization once; each [`Self::solve`] or [`Self::count_eigenvalues_below`]
/// only refactors numerically.
pub struct GeneralizedEigenSolver<'a> {
    k: SparseColMatRef<'a, usize, f64>,
    m: SparseColMatRef<'a, usize, f64>,
    params: EigenParams,
    factor: SymmetricFactorization,
    factored_at: Option<f64>,
    default_shift: f64,
    /// Upper bound on the number of finite eigenvalues.
    finite_bound: usize,
    k_norm: f64,
    m_norm: f64,
    factorizations: usize,
    factor_seconds: f64,
}

impl std::fmt::Debug for GeneralizedEigenSolver<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GeneralizedEigenSolver")
            .field("n", &self.k.nrows())
            .field("default_shift", &self.default_shift)
            .field("factor", &self.factor)
            .finish()
    }
}

fn frobenius(a: SparseColMatRef<'_, usize, f64>) -> f64 {
    a.val().iter().map(|v| v * v).sum::<f64>().sqrt()
}

fn check_matrix(
    a: SparseColMatRef<'_, usize, f64>,
    which: &'static str,
    tol: Option<f64>,
) -> Result<(), EigenError> {
    if a.nrows() != a.ncols() {
        return Err(EigenError::NotSquare {
            which,
            nrows: a.nrows(),
            ncols: a.ncols(),
        });
    }
    if a.nrows() == 0 {
        return Err(EigenError::Empty);
    }
    let cp = a.symbolic().col_ptr();
    for j in 0..a.ncols() {
        let end = match a.symbolic().col_nnz() {
            Some(nnz) => cp[j] + nnz[j],
            None => cp[j + 1],
        };
        if a.val()[cp[j]..end].iter().any(|v| !v.is_finite()) {
            return Err(EigenError::NonFinite { which, col: j });
        }
    }
    if let Some((row, col, value, transposed)) = tol.and_then(|tol| find_asymmetry(a, tol)) {
        return Err(EigenError::NotSymmetric {
            which,
            row,
            col,
            value,
            transposed,
        });
    }
    Ok(())
}

fn diagonal(a: SparseColMatRef<'_, usize, f64>) -> Vec<f64> {
    let n = a.ncols();
    let mut d = vec![0.0; n];
    let cp = a.symbolic().col_ptr();
    let ri = a.symbolic().row_idx();
    for j in 0..n {
        let end = match a.symbolic().col_nnz() {
            Some(nnz) => cp[j] + nnz[j],
            None => cp[j + 1],
        };
        for (&i, &v) in ri[cp[j]..end].iter().zip(&a.val()[cp[j]..end]) {
            if i == j {
                d[j] += v;
            }
        }
    }
    d
}

/// Eigenpairs found so far (M-orthonormal columns) with `M x` beside them.
struct Found {
    values: Vec<f64>,
    x: Mat<f64>,
    mx: Mat<f64>,
    kx: Mat<f64>,
    runs: usize,
    rejected: usize,
}

/// What [`Found::push`] needs to verify pairs with the original matrices.
struct PairCheck<'a> {
    k: SparseColMatRef<'a, usize, f64>,
    k_norm: f64,
    m_norm: f64,
    par: Par,
}

impl Found {
    fn count_in(&self, lo: f64, hi: f64) -> usize {
        self.values.iter().filter(|&&l| l >= lo && l < hi).count()
    }

    /// Adds the pairs of a run, except (a) those that are not M-orthogonal to the pairs already
    /// found (a deflated direction found again through rounding), so that no eigenpair is
    /// counted twice in a Sturm check, and (b) those that fail the check with the original
    /// matrices, backward error `||K x - lambda M x|| / ((||K||_F + |lambda| ||M||_F) ||x||)`
    /// above `1e-6` (a spurious Ritz pair, e.g. from the null space of a singular M).
    fn push(&mut self, values: &[f64], x: &Mat<f64>, mx: &Mat<f64>, check: &PairCheck<'_>) {
        let old = self.values.len();
        let n = x.nrows();
        let c = values.len();
        let mut kx = Mat::<f64>::zeros(n, c);
        sym_matmul(check.k, x.as_ref(), kx.as_mut(), check.par);
        let g = if old > 0 && c > 0 {
            Some(self.x.as_ref().subcols(0, old).transpose() * mx.as_ref())
        } else {
            None
        };
        let keep: Vec<usize> = (0..c)
            .filter(|&j| {
                if let Some(g) = &g {
                    if (0..old).any(|i| g[(i, j)].abs() >= 1e-4) {
                        return false;
                    }
                }
                let lam = values[j];
                let (mut r2, mut x2) = (0.0f64, 0.0f64);
                for i in 0..n {
                    let r = kx[(i, j)] - lam * mx[(i, j)];
                    r2 += r * r;
                    x2 += x[(i, j)] * x[(i, j)];
                }
                let denom = (check.k_norm + lam.abs() * check.m_norm) * x2.sqrt();
                lam.is_finite() && r2.sqrt() <= 1e-6 * denom
            })
            .collect();
        self.rejected += c - keep.len();
        let pick = |a: &Mat<f64>| Mat::<f64>::from_fn(n, keep.len(), |i, k| a[(i, keep[k])]);
        let vals: Vec<f64> = keep.iter().map(|&j| values[j]).collect();
        self.append(&vals, &pick(x), &pick(mx), &pick(&kx));
    }

    fn append(&mut self, values: &[f64], x: &Mat<f64>, mx: &Mat<f64>, kx: &Mat<f64>) {
        let old = self.values.len();
        let new = old + values.len();
        let n = x.nrows();
        if self.x.ncols() < new {
            let cap = new.max(2 * self.x.ncols());
            self.x.resize_with(n, cap, |_, _| 0.0);
            self.mx.resize_with(n, cap, |_, _| 0.0);
            self.kx.resize_with(n, cap, |_, _| 0.0);
        }
        let c = values.len();
        self.x.as_mut().subcols_mut(old, c).copy_from(x);
        self.mx.as_mut().subcols_mut(old, c).copy_from(mx);
        self.kx.as_mut().subcols_mut(old, c).copy_from(kx);
        self.values.extend_from_slice(values);
        self.runs += 1;
    }
}

impl<'a> GeneralizedEigenSolver<'a> {
    /// Validates `k` and `m` (square, same size, finite, symmetric within
    /// `params.symmetry_tolerance`, `M` with a non-negative diagonal) and performs the symbolic
    /// analysis of `K - sigma M` on the union of their patterns.
    pub fn new(
        k: SparseColMatRef<'a, usize, f64>,
        m: SparseColMatRef<'a, usize, f64>,
        params: EigenParams,
    ) -> Result<Self, EigenError> {
        Self::new_like(k, m, params, None)
    }

    /// [`Self::new`], taking the symbolic analysis of `template` where `template` was
    /// analysed for the same patterns of `K` and `M`
    /// ([`SymmetricFactorization::with_same_analysis`]): the same solver, without analysing
    /// the pattern again (the harmonics of a cyclic model share one pattern).
    pub fn new_like(
        k: SparseColMatRef<'a, usize, f64>,
        m: SparseColMatRef<'a, usize, f64>,
        params: EigenParams,
        template: Option<&SymmetricFactorization>,
    ) -> Result<Self, EigenError> {
        if params.block_size > MAX_BLOCK {
            return Err(EigenError::InvalidRequest(format!(
                "block_size = {} must be 0 (automatic) or in 1..={MAX_BLOCK}",
                params.block_size
            )));
        }
        if !(params.tolerance > 0.0 && params.tolerance < 1.0) {
            return Err(EigenError::InvalidRequest(format!(
                "tolerance = {} must be in (0, 1)",
                params.tolerance
            )));
        }
        if params.basis_factor.is_nan()
            || params.basis_factor < 1.5
            || params.max_modes_per_shift == 0
        {
            return Err(EigenError::InvalidRequest(
                "basis_factor must be >= 1.5 and max_modes_per_shift >= 1".into(),
            ));
        }
        if let Some(s) = params.shift {
            if !s.is_finite() {
                return Err(EigenError::InvalidRequest(format!("shift = {s}")));
            }
        }
        let tol = params.check_symmetry.then_some(params.symmetry_tolerance);
        check_matrix(k, "K", tol)?;
        check_matrix(m, "M", tol)?;
        if k.nrows() != m.nrows() {
            return Err(EigenError::DimensionMismatch {
                k: k.nrows(),
                m: m.nrows(),
            });
        }
        let n = k.nrows();
        let dm = diagonal(m);
        let dk = diagonal(k);
        if let Some((index, &value)) = dm.iter().enumerate().find(|(_, &v)| v < 0.0) {
            return Err(EigenError::MassNotSemiDefinite { index, value });
        }
        // A diagonal M has rank = number of nonzero diagonal entries.
        let m_is_diagonal = {
            let ri = m.symbolic().row_idx();
            let cp = m.symbolic().col_ptr();
            (0..n).all(|j| (cp[j]..cp[j + 1]).all(|e| ri[e] == j || m.val()[e] == 0.0))
        };
        let finite_bound = if m_is_diagonal {
            dm.iter().filter(|&&v| v > 0.0).count()
        } else {
            // a zero diagonal entry of a PSD matrix implies a zero row and column
            dm.iter().filter(|&&v| v > 0.0).count()
        };
        let ratio = dk
            .iter()
            .zip(&dm)
            .filter(|(&kd, &md)| kd > 0.0 && md > 0.0)
            .map(|(&kd, &md)| kd / md)
            .fold(f64::INFINITY, f64::min);
        let one_hz = hz_to_lambda(1.0);
        let default_shift = -(one_hz.min(1e-4 * ratio));
        let factor = match template {
            Some(t) if t.analysed_for(&[k.symbolic(), m.symbolic()]) => {
                t.with_same_analysis(params.factor)?
            }
            _ => SymmetricFactorization::for_pencil(k.symbolic(), m.symbolic(), params.factor)?,
        };
        Ok(GeneralizedEigenSolver {
            k,
            m,
            params,
            factor,
            factored_at: None,
            default_shift,
            finite_bound,
            k_norm: frobenius(k),
            m_norm: frobenius(m),
            factorizations: 0,
            factor_seconds: 0.0,
        })
    }

    /// Dimension.
    pub fn n(&self) -> usize {
        self.k.nrows()
    }

    /// The block size used: [`EigenParams::block_size`], or the automatic choice from the
    /// size of the factor.
    pub fn block_size(&self) -> usize {
        match self.params.block_size {
            0 => {
                let len = self.factor.factor_len();
                if len <= 3_000_000 {
                    4
                } else {
                    8
                }
            }
            p => p,
        }
    }

    /// The default initial shift (see the [module documentation](self)).
    pub fn default_shift(&self) -> f64 {
        self.default_shift
    }

    /// The factorization (its symbolic analysis, for [`Self::new_like`]).
    pub fn analysis(&self) -> &SymmetricFactorization {
        &self.factor
    }

    /// The factorization of `K - sigma M` at the last shift (for reuse, e.g. static solves at
    /// `sigma = 0`).
    pub fn factorization(&mut self) -> &mut SymmetricFactorization {
        &mut self.factor
    }

    /// Number of eigenvalues below `sigma` (Sturm count: negative pivots of the `L B L^T`
    /// factor of `K - sigma M`). Errors if `sigma` is numerically an eigenvalue.
    pub fn count_eigenvalues_below(&mut self, sigma: f64) -> Result<usize, EigenError> {
        if !sigma.is_finite() {
            return Err(EigenError::InvalidRequest(format!("sigma = {sigma}")));
        }
        match self.factor_at(sigma) {
            Ok(c) => Ok(c),
            Err(EigenError::Factor(FactorError::Singular { .. })) => {
                Err(EigenError::SingularShift { sigma })
            }
            Err(e) => Err(e),
        }
    }

    fn factor_at(&mut self, sigma: f64) -> Result<usize, EigenError> {
        self.factored_at = None;
        self.factorizations += 1;
        let t = std::time::Instant::now();
        let r = self.factor.refactor_shifted(self.k, self.m, sigma);
        self.factor_seconds += t.elapsed().as_secs_f64();
        let inertia = r?;
        self.factored_at = Some(sigma);
        Ok(inertia.negative)
    }

    /// Factors at `sigma` or, if singular, at `sigma + direction * delta` for growing `delta`
    /// (`direction = 0` alternates). Returns `(shift used, count below)`.
    fn factor_near(
        &mut self,
        sigma: f64,
        direction: f64,
        max_delta: f64,
        report: &mut SolveReport,
    ) -> Result<(f64, usize), EigenError> {
        let scale = sigma.abs().max(self.default_shift.abs());
        let mut delta = 1e-4 * scale;
        let attempts = 8;
        for attempt in 0..=attempts {
            let s = if attempt == 0 {
                sigma
            } else {
                let d = delta.min(max_delta * (attempt as f64) / (attempts as f64));
                delta *= 4.0;
                let dir = if direction != 0.0 {
                    direction
                } else if attempt % 2 == 1 {
                    1.0
                } else {
                    -1.0
                };
                sigma + dir * d
            };
            match self.factor_at(s) {
                Ok(c) => {
                    report.shifts.push(ShiftRecord {
                        requested: sigma,
                        used: s,
                        below: c,
                        converged: 0,
                    });
                    return Ok((s, c));
                }
                Err(EigenError::Factor(FactorError::Singular { .. })) => continue,
                Err(e) => return Err(e),
            }
        }
        Err(EigenError::SingularPencil { sigma, attempts })
    }

    /// Computes the requested eigenpairs; see the [module documentation](self).
    pub fn solve(&mut self, request: EigenRequest) -> Result<EigenSolution, EigenError> {
        let n = self.n();
        let mut report = SolveReport::default();
        let start_factorizations = self.factorizations;
        let start_factor_seconds = self.factor_seconds;
        let p = self.block_size().min(n);
        // ---- validate the request and find the lower boundary
        let (want_lowest, upper) = match request {
            EigenRequest::Lowest(c) => {
                if c == 0 {
                    return Err(EigenError::InvalidRequest("zero modes requested".into()));
                }
                if c > self.finite_bound {
                    return Err(EigenError::BeyondSpectrum {
                        requested: c,
                        available: self.finite_bound,
                    });
                }
                (Some(c), f64::INFINITY)
            }
            EigenRequest::Below { upper } => {
                if !upper.is_finite() {
                    return Err(EigenError::InvalidRequest(format!("upper = {upper}")));
                }
                (None, upper)
            }
            EigenRequest::Interval { lower, upper } => {
                if !(lower.is_finite() && upper.is_finite() && lower < upper) {
                    return Err(EigenError::InvalidRequest(format!(
                        "interval [{lower}, {upper}) must be finite and non-empty"
                    )));
                }
                (None, upper)
            }
        };
        // upper boundary first (Below/Interval), so that the lower boundary's factorization is
        // the current one when the first run starts
        let mut upper_count = None;
        let mut upper_used = upper;
        if upper.is_finite() {
            let (s, c) = self.factor_near(upper, 1.0, f64::INFINITY, &mut report)?;
            upper_used = s;
            upper_count = Some(c);
        }
        let (lower_used, lower_count) = match request {
            EigenRequest::Interval { lower, .. } => {
                let max_delta = f64::INFINITY;
                self.factor_near(lower, -1.0, max_delta, &mut report)?
            }
            _ => {
                let mut s = self.params.shift.unwrap_or(self.default_shift);
                if s >= upper_used {
                    s = upper_used - (upper_used.abs().max(self.default_shift.abs()));
                }
                let mut found = None;
                for _ in 0..14 {
                    let (su, c) = self.factor_near(s, -1.0, f64::INFINITY, &mut report)?;
                    if c == 0 {
                        found = Some((su, c));
                        break;
                    }
                    s = su - 10.0 * su.abs().max(self.default_shift.abs());
                }
                match found {
                    Some(f) => f,
                    None => {
                        return Err(EigenError::UnboundedBelow {
                            sigma: s,
                            count: report.shifts.last().map_or(0, |r| r.below),
                        })
                    }
                }
            }
        };
        if let Some(uc) = upper_count {
            if uc <= lower_count {
                // empty range
                report.sturm_checks.push(SturmCheck {
                    lower: lower_used,
                    upper: upper_used,
                    expected: 0,
                    found: 0,
                });
                report.certified = (lower_used, upper_used);
                report.factorizations = self.factorizations - start_factorizations;
                return Ok(EigenSolution {
                    eigenvalues: Vec::new(),
                    vectors: Mat::zeros(n, 0),
                    relative_residuals: Vec::new(),
                    backward_errors: Vec::new(),
                    report,
                });
            }
            let total = uc - lower_count;
            if total > self.finite_bound {
                return Err(EigenError::BeyondSpectrum {
                    requested: total,
                    available: self.finite_bound,
                });
            }
        }

        // ---- slicing loop
        let mut found = Found {
            values: Vec::new(),
            x: Mat::zeros(n, 0),
            mx: Mat::zeros(n, 0),
            kx: Mat::zeros(n, 0),
            runs: 0,
            rejected: 0,
        };
        let check = PairCheck {
            k: self.k,
            k_norm: self.k_norm,
            m_norm: self.m_norm,
            par: self.params.par,
        };
        let mut cur = lower_used;
        let mut cur_count = lower_count;
        // the current factorization is at `cur`
        let mut shifts_used = 0usize;
        let mut seed = self.params.seed;
        let scale = self.default_shift.abs();
        loop {
            // done?
            if let Some(c) = want_lowest {
                if found.count_in(lower_used, cur) >= c {
                    break;
                }
            }
            shifts_used += 1;
            if shifts_used > self.params.max_shifts {
                return Err(EigenError::TooManyShifts {
                    max_shifts: self.params.max_shifts,
                });
            }
            // the run at `cur` looks upwards
            let region_hi = upper_used;
            let remaining = match (want_lowest, upper_count) {
                (Some(c), _) => (c - found.count_in(lower_used, cur)) + p,
                (None, Some(uc)) => (uc - cur_count).saturating_sub(found.count_in(cur, region_hi)),
                (None, None) => unreachable!("a range without an upper bound is a Lowest request"),
            };
            let already_above = found.count_in(cur, region_hi);
            let nev = remaining
                .min(self.params.max_modes_per_shift)
                .min(self.finite_bound.saturating_sub(found.values.len()))
                .max(1);
            let run = self.run_lanczos(cur, cur, region_hi, nev, &found, seed, &mut report)?;
            seed = seed.wrapping_add(0x9E37_79B9);
            let run_next = run.next_estimate;
            let exhausted = run.exhausted;
            if run.values.is_empty() && !exhausted {
                return Err(EigenError::NoConvergence {
                    sigma: cur,
                    converged: 0,
                    wanted: nev,
                    restarts: run.restarts,
                });
            }
            found.push(&run.values, &run.vectors, &run.m_vectors, &check);
            // ---- place the next boundary
            let in_range_total = upper_count.map(|uc| uc - cur_count);
            let have_to_upper = found.count_in(cur, region_hi);
            if let Some(t) = in_range_total {
                if have_to_upper >= t || exhausted {
                    // certified by the counts at both ends
                    report.sturm_checks.push(SturmCheck {
                        lower: cur,
                        upper: upper_used,
                        expected: t,
                        found: have_to_upper,
                    });
                    if have_to_upper != t {
                        return Err(EigenError::MissedModes {
                            lower: cur,
                            upper: upper_used,
                            expected: t,
                            found: have_to_upper,
                        });
                    }
                    cur = upper_used;
                    break;
                }
            }
            let mut above: Vec<f64> = found
                .values
                .iter()
                .copied()
                .filter(|&l| l >= cur && l < region_hi)
                .collect();
            above.sort_by(f64::total_cmp);
            if above.is_empty() {
                return Err(EigenError::NoConvergence {
                    sigma: cur,
                    converged: 0,
                    wanted: nev,
                    restarts: run.restarts,
                });
            }
            // the gaps after index `first_gap` are candidates
            let below_cur = found.count_in(lower_used, cur);
            let first_gap = match want_lowest {
                Some(c) => c.saturating_sub(below_cur).max(1).min(above.len()),
                None => (above.len() / 2).max(1),
            };
            let top_next = run_next.filter(|&r| r > *above.last().unwrap_or(&cur));
            let pick = |g0: usize| -> Option<(f64, f64)> {
                let mut best: Option<(f64, f64)> = None; // (relative gap, point)
                for i in g0..above.len() {
                    let lo = above[i];
                    // the gap above the last converged eigenvalue reaches the nearest
                    // unconverged Ritz value, an upper estimate only: stay close to `lo`
                    let (hi, top) = if i + 1 < above.len() {
                        (above[i + 1], false)
                    } else if let Some(r) = top_next {
                        (lo + (r - lo).min(0.02 * lo.abs().max(scale)), true)
                    } else if exhausted {
                        // everything of the deflated operator found: any point above
                        (lo + (lo - cur).abs().max(scale), true)
                    } else {
                        continue;
                    };
                    let rel = (hi - lo) / (hi.abs().max(lo.abs()).max(scale));
                    // a gap between converged eigenvalues is preferred to the top one
                    let score = if top { 0.25 * rel } else { rel };
                    if rel > 1e-8 && best.is_none_or(|b| score > b.0) {
                        best = Some((score, 0.5 * (lo + hi)));
                    }
                }
                best
            };
            // prefer gaps that certify the whole request, then any in the upper half, then any
            let best = pick(first_gap - 1)
                .or_else(|| pick(above.len() / 2))
                .or_else(|| pick(0));
            let Some((_, mut point)) = best else {
                return Err(EigenError::NoConvergence {
                    sigma: cur,
                    converged: above.len(),
                    wanted: nev,
                    restarts: run.restarts,
                });
            };
            if point >= upper_used {
                point = upper_used;
            }
            // ---- factor at the new boundary and check the count
            let (u, u_count) = if point == upper_used {
                // refactor at the (already perturbed) upper boundary
                let c = self.factor_at(upper_used)?;
                (upper_used, c)
            } else {
                let gap_room = 0.25 * (point - cur).abs();
                self.factor_near(point, 0.0, gap_room, &mut report)?
            };
            let mut attempts = 0;
            loop {
                let expected = u_count.saturating_sub(cur_count);
                let have = found.count_in(cur, u);
                if have == expected {
                    report.sturm_checks.push(SturmCheck {
                        lower: cur,
                        upper: u,
                        expected,
                        found: have,
                    });
                    break;
                }
                if attempts == 0 {
                    report.recovered_modes += expected.saturating_sub(have);
                }
                let max_attempts =
                    3 + expected.saturating_sub(have) / self.params.max_modes_per_shift;
                if have > expected || attempts >= max_attempts {
                    return Err(EigenError::MissedModes {
                        lower: cur,
                        upper: u,
                        expected,
                        found: have,
                    });
                }
                // modes missed in [cur, u): look for them below u, deflating the found ones
                attempts += 1;
                shifts_used += 1;
                let missing = (expected - have).min(self.params.max_modes_per_shift);
                let run = self.run_lanczos(u, cur, u, missing, &found, seed, &mut report)?;
                seed = seed.wrapping_add(0x9E37_79B9);
                found.push(&run.values, &run.vectors, &run.m_vectors, &check);
            }
            cur = u;
            cur_count = u_count;
            let _ = already_above;
            if upper_count.is_some() && cur >= upper_used {
                break;
            }
        }
        report.certified = (lower_used, cur);

        // ---- select, sort, (project), residuals
        let mut idx: Vec<usize> = (0..found.values.len())
            .filter(|&j| found.values[j] >= lower_used && found.values[j] < cur)
            .collect();
        idx.sort_by(|&a, &b| found.values[a].total_cmp(&found.values[b]));
        if let Some(c) = want_lowest {
            idx.truncate(c);
        }
        let c = idx.len();
        let mut x = Mat::<f64>::zeros(n, c);
        let mut mx = Mat::<f64>::zeros(n, c);
        let mut kx = Mat::<f64>::zeros(n, c);
        let mut values = Vec::with_capacity(c);
        for (k, &j) in idx.iter().enumerate() {
            x.col_mut(k).copy_from(found.x.col(j));
            mx.col_mut(k).copy_from(found.mx.col(j));
            kx.col_mut(k).copy_from(found.kx.col(j));
            values.push(found.values[j]);
        }
        let par = self.params.par;
        let t_res = std::time::Instant::now();
        if c > 0 {
            // final Rayleigh-Ritz of (K, M) over the converged vectors: removes the errors of
            // the shift-inverted operator in directions the M-norm does not see (rotational
            // DOFs with little inertia), makes vectors from several runs M-orthonormal
            let (v2, x2, kx2, mx2) = rayleigh_ritz_final(&x, &kx, &mx, par);
            values = v2;
            x = x2;
            kx = kx2;
            mx = mx2;
        }
        let mut relative_residuals = Vec::with_capacity(c);
        let mut backward_errors = Vec::with_capacity(c);
        for (k, &lam) in values.iter().enumerate() {
            let mut r2 = 0.0;
            let mut kx2 = 0.0;
            let mut x2 = 0.0;
            for i in 0..n {
                let r = kx[(i, k)] - lam * mx[(i, k)];
                r2 += r * r;
                kx2 += kx[(i, k)] * kx[(i, k)];
                x2 += x[(i, k)] * x[(i, k)];
            }
            let rn = r2.sqrt();
            relative_residuals.push(if kx2 > 0.0 { rn / kx2.sqrt() } else { rn });
            let denom = (self.k_norm + lam.abs() * self.m_norm) * x2.sqrt();
            backward_errors.push(if denom > 0.0 { rn / denom } else { rn });
        }
        report.factorizations = self.factorizations - start_factorizations;
        report.rejected_pairs = found.rejected;
        report.factor_seconds = self.factor_seconds - start_factor_seconds;
        report.residual_seconds = t_res.elapsed().as_secs_f64();
        Ok(EigenSolution {
            eigenvalues: values,
            vectors: x,
            relative_residuals,
            backward_errors,
            report,
        })
    }

    /// One Lanczos run with the current factorization at `sigma`, seeking `nev` eigenvalues in
    /// `[lo, hi)` nearest `sigma`, deflating `found`.
    #[allow(clippy::too_many_arguments)]
    fn run_lanczos(
        &mut self,
        sigma: f64,
        lo: f64,
        hi: f64,
        nev: usize,
        found: &Found,
        seed: u64,
        report: &mut SolveReport,
    ) -> Result<lanczos::RunResult, EigenError> {
        if self.factored_at != Some(sigma) {
            self.factor_at(sigma)?;
        }
        let n = self.n();
        let p = self.block_size().min(n);
        let max_basis = ((nev as f64 * self.params.basis_factor).ceil() as usize)
            .max(nev + 3 * p)
            .min(n);
        let spec = RunSpec {
            sigma,
            lo,
            hi,
            nev,
            block: p,
            max_basis,
            tol: self.params.tolerance,
            max_restarts: self.params.max_iterations,
            seed,
        };
        let ne = found.values.len();
        let deflation = Deflation {
            e: found.x.as_ref().subcols(0, ne),
            me: found.mx.as_ref().subcols(0, ne),
        };
        let mut op = Operator {
            factor: &mut self.factor,
            m: self.m,
            par: self.params.par,
            solved_columns: 0,
            timings: Default::default(),
            mass_scratch: Vec::new(),
        };
        let run = lanczos::run(&mut op, &deflation, &spec);
        report.solved_columns += run.solved_columns;
        report.restarts += run.restarts;
        let t = &mut report.timings;
        t.solve += run.timings.solve;
        t.orthogonalize += run.timings.orthogonalize;
        t.mass_products += run.timings.mass_products;
        t.rayleigh_ritz += run.timings.rayleigh_ritz;
        t.restart += run.timings.restart;
        t.finish += run.timings.finish;
        report.max_basis_size = report.max_basis_size.max(run.basis_size);
        if let Some(rec) = report.shifts.iter_mut().rev().find(|r| r.used == sigma) {
            rec.converged += run.values.len();
        } else {
            report.shifts.push(ShiftRecord {
                requested: sigma,
                used: sigma,
                below: self.factor.inertia().map_or(0, |i| i.negative),
                converged: run.values.len(),
            });
        }
        if !run.complete && run.values.is_empty() {
            return Err(EigenError::NoConvergence {
                sigma,
                converged: 0,
                wanted: nev,
                restarts: run.restarts,
            });
        }
        Ok(run)
    }
}

/// Rayleigh-Ritz of `(K, M)` on the span of `x`: `x' = x C` with `C^T (x^T M x) C = I`,
/// `C^T (x^T K x) C = diag(lambda)`.
#[allow(clippy::type_complexity)]
fn rayleigh_ritz_final(
    x: &Mat<f64>,
    kx: &Mat<f64>,
    mx: &Mat<f64>,
    par: Par,
) -> (Vec<f64>, Mat<f64>, Mat<f64>, Mat<f64>) {
    let c = x.ncols();
    let mut gk = Mat::<f64>::zeros(c, c);
    let mut gm = Mat::<f64>::zeros(c, c);
    let mut scratch = Mat::<f64>::zeros(0, 0);
    kernels::gemm_tn(gk.as_mut(), x.as_ref(), kx.as_ref(), par, &mut scratch);
    kernels::gemm_tn(gm.as_mut(), x.as_ref(), mx.as_ref(), par, &mut scratch);
    let gk = Mat::<f64>::from_fn(c, c, |i, j| 0.5 * (gk[(i, j)] + gk[(j, i)]));
    let gm = Mat::<f64>::from_fn(c, c, |i, j| 0.5 * (gm[(i, j)] + gm[(j, i)]));
    // gm ~ I: its Cholesky factor L, then eig of L^-1 gk L^-T
    let Ok(llt) = gm.llt(Side::Lower) else {
        let vals = (0..c).map(|j| gk[(j, j)]).collect();
        return (vals, x.clone(), kx.clone(), mx.clone());
    };
    let l = llt.L().to_owned();
    let mut a = gk.clone();
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), a.as_mut(), par);
    let mut at = a.transpose().to_owned();
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), at.as_mut(), par);
    let a = Mat::<f64>::from_fn(c, c, |i, j| 0.5 * (at[(i, j)] + at[(j, i)]));
    let Ok(evd) = a.self_adjoint_eigen(Side::Lower) else {
        let vals = (0..c).map(|j| gk[(j, j)]).collect();
        return (vals, x.clone(), kx.clone(), mx.clone());
    };
    let vals: Vec<f64> = (0..c).map(|j| evd.S()[j]).collect();
    // C = L^-T U
    let mut cm = evd.U().to_owned();
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(
        l.transpose(),
        cm.as_mut(),
        par,
    );
    let apply = |a: &Mat<f64>| {
        let mut out = Mat::<f64>::zeros(a.nrows(), c);
        kernels::gemm_nn(
            out.as_mut(),
            Accum::Replace,
            a.as_ref(),
            cm.as_ref(),
            1.0,
            par,
        );
        out
    };
    (vals, apply(x), apply(kx), apply(mx))
}

/// Convenience: the requested eigenpairs of `(K, M)` with a one-off solver.
pub fn solve_generalized(
    k: SparseColMatRef<'_, usize, f64>,
    m: SparseColMatRef<'_, usize, f64>,
    request: EigenRequest,
    params: EigenParams,
) -> Result<EigenSolution, EigenError> {
    GeneralizedEigenSolver::new(k, m, params)?.solve(request)
}
