//! The exact eigenvectors the derivatives of [`super::sensitivity`] need: the right and left
//! eigenvectors of a mode of a block's undamped u-p pencil `A x = lambda B x` (inverse
//! iteration on a sparse LU of `A - sigma B` and its transpose) and of its damped equations
//! `T(s) x = (A + j H + s C + s^2 B) x = 0` (the same on a complex LU of `T(sigma)`), and the
//! products of the block matrices with block vectors.

use faer::linalg::solvers::{Solve, SolveCore};
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use faer::{c64, Conj, Mat};

use super::modal::spmm;
use super::system::TyreSystem;
use crate::error::{Error, Result};
use crate::model::matrices::SystemMatrices;

/// The exact complex eigenvalue `s` of a (possibly double) mode of a block's damped u-p
/// equations `T(s) x = (A + j H + s C + s^2 B) x = 0` ([`crate::solve::refine`]), with its
/// right and left eigenvectors `X`, `Y` (`T(s) X = 0`, `Y^T T(s) = 0`) and `Y^T T'(s) X`,
/// `T'(s) = 2 s B + C`.
pub(super) struct DampedPair {
    pub(super) s: c64,
    pub(super) x: Mat<c64>,
    pub(super) y: Mat<c64>,
    pub(super) slope: Mat<c64>,
}

/// Triplets of a sparse matrix placed at `(r0, c0)` with factor `scale`.
fn push_triplets(
    out: &mut Vec<Triplet<usize, usize, f64>>,
    a: &SparseColMat<usize, f64>,
    r0: usize,
    c0: usize,
    scale: f64,
    transpose: bool,
) {
    let sym = a.symbolic();
    for j in 0..a.ncols() {
        let start = sym.col_ptr()[j];
        let end = match sym.col_nnz() {
            Some(nnz) => start + nnz[j],
            None => sym.col_ptr()[j + 1],
        };
        for e in start..end {
            let i = sym.row_idx()[e];
            let v = scale * a.val()[e];
            if transpose {
                out.push(Triplet::new(r0 + j, c0 + i, v));
            } else {
                out.push(Triplet::new(r0 + i, c0 + j, v));
            }
        }
    }
}

/// `A - sigma B` of a block's u-p eigenproblem (module docs) as one sparse matrix.
fn shifted_pencil(m: &SystemMatrices, sigma: f64) -> Result<SparseColMat<usize, f64>> {
    let ns = m.mass.nrows();
    let nf = m.cavity.as_ref().map_or(0, |c| c.mass.nrows());
    let mut t = Vec::new();
    push_triplets(&mut t, &m.tangent, 0, 0, 1.0, false);
    push_triplets(&mut t, &m.mass, 0, 0, -sigma, false);
    if let Some(c) = &m.cavity {
        push_triplets(&mut t, &c.coupling, 0, ns, -1.0, false);
        push_triplets(&mut t, &c.stiffness, ns, ns, 1.0, false);
        push_triplets(&mut t, &c.mass, ns, ns, -sigma, false);
        push_triplets(&mut t, &c.coupling, ns, 0, -sigma, true);
    }
    SparseColMat::try_new_from_triplets(ns + nf, ns + nf, &t)
        .map_err(|e| Error::Solve(format!("shifted block matrix: {e:?}")))
}

/// `A X` and `B X` of a block's u-p eigenproblem for full block vectors `X` (columns).
pub(super) fn apply_pencil(m: &SystemMatrices, x: &Mat<f64>) -> (Mat<f64>, Mat<f64>) {
    let ns = m.mass.nrows();
    let xs = x.get(0..ns, ..).to_owned();
    let mut ax = Mat::<f64>::zeros(x.nrows(), x.ncols());
    let mut bx = Mat::<f64>::zeros(x.nrows(), x.ncols());
    ax.get_mut(0..ns, ..).copy_from(spmm(&m.tangent, &xs));
    bx.get_mut(0..ns, ..).copy_from(spmm(&m.mass, &xs));
    if let Some(c) = &m.cavity {
        let xp = x.get(ns.., ..).to_owned();
        let sp = spmm(&c.coupling, &xp);
        let mut a_s = ax.get(0..ns, ..).to_owned();
        a_s -= &sp;
        ax.get_mut(0..ns, ..).copy_from(&a_s);
        ax.get_mut(ns.., ..).copy_from(spmm(&c.stiffness, &xp));
        let mut b_p = spmm(&c.mass, &xp);
        b_p += transpose_times(&c.coupling, &xs);
        bx.get_mut(ns.., ..).copy_from(&b_p);
    }
    (ax, bx)
}

/// `A^T X` for a sparse `A`.
fn transpose_times(a: &SparseColMat<usize, f64>, x: &Mat<f64>) -> Mat<f64> {
    let sym = a.symbolic();
    let mut out = Mat::<f64>::zeros(a.ncols(), x.ncols());
    for j in 0..a.ncols() {
        let start = sym.col_ptr()[j];
        let end = match sym.col_nnz() {
            Some(nnz) => start + nnz[j],
            None => sym.col_ptr()[j + 1],
        };
        for e in start..end {
            let i = sym.row_idx()[e];
            let v = a.val()[e];
            for k in 0..x.ncols() {
                out[(j, k)] += v * x[(i, k)];
            }
        }
    }
    out
}

/// `Y^T (A X)` for a block.
pub(super) fn left_product(y: &Mat<f64>, ax: &Mat<f64>) -> Mat<f64> {
    y.transpose() * ax
}

/// The exact right and left eigenvectors of one (possibly double) mode of a block, by
/// inverse iteration from the reduced model's shapes (module docs), and the exact eigenvalue.
pub(super) fn refine(
    system: &TyreSystem,
    block: usize,
    q: &Mat<f64>,
    lambda: f64,
) -> Result<(Mat<f64>, Mat<f64>, f64)> {
    let b = &system.blocks[block];
    let m = &b.matrices;
    let ns = m.mass.nrows();
    let nf = m.cavity.as_ref().map_or(0, |c| c.mass.nrows());
    let ms = b.structural_size();
    let d = q.ncols();
    // expand the reduced shapes: [V q_s; Phi_f q_f]
    let mut x = Mat::<f64>::zeros(ns + nf, d);
    x.get_mut(0..ns, ..).copy_from(&b.basis * q.get(0..ms, ..));
    if let Some(a) = &b.acoustic {
        x.get_mut(ns.., ..)
            .copy_from(&a.shapes * q.get(ms..ms + a.shapes.ncols(), ..));
    }
    let c = shifted_pencil(m, lambda)?;
    let symbolic = SymbolicLu::try_new(c.symbolic())
        .map_err(|e| Error::Solve(format!("symbolic LU: {e:?}")))?;
    let lu = Lu::try_new_with_symbolic(symbolic, c.as_ref())
        .map_err(|e| Error::Solve(format!("LU of the shifted block: {e:?}")))?;
    let orthonormalize = |v: &mut Mat<f64>| {
        for j in 0..v.ncols() {
            for k in 0..j {
                let dot: f64 = (0..v.nrows()).map(|i| v[(i, j)] * v[(i, k)]).sum();
                for i in 0..v.nrows() {
                    v[(i, j)] -= dot * v[(i, k)];
                }
            }
            let n = (0..v.nrows())
                .map(|i| v[(i, j)].powi(2))
                .sum::<f64>()
                .sqrt();
            if n > 0.0 {
                for i in 0..v.nrows() {
                    v[(i, j)] /= n;
                }
            }
        }
    };
    orthonormalize(&mut x);
    let mut y = x.clone();
    let mut lam = lambda;
    for _ in 0..6 {
        let (_, bx) = apply_pencil(m, &x);
        let mut nx = bx;
        lu.solve_in_place_with_conj(Conj::No, nx.as_mut());
        orthonormalize(&mut nx);
        x = nx;
        // left: (A - sigma B)^T y_new = B^T y
        let mut ny = transpose_b(m, &y);
        lu.solve_transpose_in_place_with_conj(Conj::No, ny.as_mut());
        orthonormalize(&mut ny);
        y = ny;
        let (ax, bx) = apply_pencil(m, &x);
        let ybx = left_product(&y, &bx);
        let yax = left_product(&y, &ax);
        let r = ybx.partial_piv_lu().solve(&yax);
        lam = (0..d).map(|i| r[(i, i)]).sum::<f64>() / d as f64;
        // right residual |A x - lam B x| / |A x|
        let res = &ax - &bx * lam;
        let rel = res.norm_l2() / ax.norm_l2().max(f64::MIN_POSITIVE);
        if rel < 1e-10 {
            break;
        }
    }
    if !(lam.is_finite() && (lam / lambda - 1.0).abs() < 1e-2) {
        return Err(Error::Solve(format!(
            "inverse iteration of the mode at {:.3} Hz left it ({:.3} Hz)",
            lambda.sqrt() / std::f64::consts::TAU,
            lam.max(0.0).sqrt() / std::f64::consts::TAU
        )));
    }
    Ok((x, y, lam))
}

/// `B^T Y` of a block's u-p pencil: `[M^T, S; 0, M_f^T] Y` (M and M_f symmetric).
fn transpose_b(m: &SystemMatrices, y: &Mat<f64>) -> Mat<f64> {
    let ns = m.mass.nrows();
    let ys = y.get(0..ns, ..).to_owned();
    let mut out = Mat::<f64>::zeros(y.nrows(), y.ncols());
    let mut top = spmm(&m.mass, &ys);
    if let Some(c) = &m.cavity {
        let yp = y.get(ns.., ..).to_owned();
        top += spmm(&c.coupling, &yp);
        out.get_mut(ns.., ..).copy_from(spmm(&c.mass, &yp));
    }
    out.get_mut(0..ns, ..).copy_from(&top);
    out
}

/// `d zeta` of `zeta = -Re s / |s|` for an eigenvalue change `ds`:
/// `d zeta = -Im s (Im s dRe s - Re s dIm s) / |s|^3`.
pub(super) fn damping_ratio_derivative(s: c64, ds: c64) -> f64 {
    let n = s.norm();
    -s.im * (s.im * ds.re - s.re * ds.im) / (n * n * n)
}

/// `(C + G) x_s` and `H x` (`[H x_s; eta_f K_f x_p]`) of a block for real block vectors.
fn damping_products(m: &SystemMatrices, x: &Mat<f64>) -> (Mat<f64>, Mat<f64>) {
    let ns = m.mass.nrows();
    let xs = x.get(0..ns, ..).to_owned();
    let mut cx = Mat::<f64>::zeros(x.nrows(), x.ncols());
    let mut hx = Mat::<f64>::zeros(x.nrows(), x.ncols());
    let mut top = spmm(&m.damping, &xs);
    if let Some(g) = &m.gyroscopic {
        top += spmm(g, &xs);
    }
    cx.get_mut(0..ns, ..).copy_from(&top);
    hx.get_mut(0..ns, ..).copy_from(spmm(&m.hysteretic, &xs));
    if let Some(c) = &m.cavity {
        let xp = x.get(ns.., ..).to_owned();
        hx.get_mut(ns.., ..)
            .copy_from(spmm(&c.stiffness, &xp) * c.loss_factor);
    }
    (cx, hx)
}

/// `T(s) X` and `T'(s) X = (2 s B + C) X` of a block's damped u-p equations for complex
/// block vectors `X` (module docs of [`crate::solve::refine`]).
fn apply_quadratic_and_slope(m: &SystemMatrices, s: c64, x: &Mat<c64>) -> (Mat<c64>, Mat<c64>) {
    let re = Mat::<f64>::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)].re);
    let im = Mat::<f64>::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)].im);
    let (ar, br) = apply_pencil(m, &re);
    let (ai, bi) = apply_pencil(m, &im);
    let (cr, hr) = damping_products(m, &re);
    let (ci, hi) = damping_products(m, &im);
    let j = c64::new(0.0, 1.0);
    let two_s = s * c64::new(2.0, 0.0);
    let mut t = Mat::<c64>::zeros(x.nrows(), x.ncols());
    let mut slope = Mat::<c64>::zeros(x.nrows(), x.ncols());
    for c in 0..x.ncols() {
        for i in 0..x.nrows() {
            let a = c64::new(ar[(i, c)], ai[(i, c)]);
            let b = c64::new(br[(i, c)], bi[(i, c)]);
            let cc = c64::new(cr[(i, c)], ci[(i, c)]);
            let h = c64::new(hr[(i, c)], hi[(i, c)]);
            t[(i, c)] = a + j * h + s * cc + s * s * b;
            slope[(i, c)] = two_s * b + cc;
        }
    }
    (t, slope)
}

/// `T(s) X`.
pub(super) fn apply_quadratic(m: &SystemMatrices, s: c64, x: &Mat<c64>) -> Mat<c64> {
    apply_quadratic_and_slope(m, s, x).0
}

/// Complex triplets of a real sparse matrix placed at `(r0, c0)` with factor `scale`.
fn push_complex(
    out: &mut Vec<Triplet<usize, usize, c64>>,
    a: &SparseColMat<usize, f64>,
    r0: usize,
    c0: usize,
    scale: c64,
    transpose: bool,
) {
    let mut real = Vec::new();
    push_triplets(&mut real, a, r0, c0, 1.0, transpose);
    out.extend(
        real.into_iter()
            .map(|t| Triplet::new(t.row, t.col, scale * c64::new(t.val, 0.0))),
    );
}

/// `T(sigma)` of a block's damped u-p equations as one complex sparse matrix:
/// `[K_T + j H + sigma (C + G) + sigma^2 M, -S; sigma^2 S^T, (1 + j eta_f) K_f + sigma^2 M_f]`.
fn damped_pencil(m: &SystemMatrices, sigma: c64) -> Result<SparseColMat<usize, c64>> {
    let ns = m.mass.nrows();
    let nf = m.cavity.as_ref().map_or(0, |c| c.mass.nrows());
    let one = c64::new(1.0, 0.0);
    let mut t = Vec::new();
    push_complex(&mut t, &m.tangent, 0, 0, one, false);
    push_complex(&mut t, &m.hysteretic, 0, 0, c64::new(0.0, 1.0), false);
    push_complex(&mut t, &m.damping, 0, 0, sigma, false);
    if let Some(g) = &m.gyroscopic {
        push_complex(&mut t, g, 0, 0, sigma, false);
    }
    push_complex(&mut t, &m.mass, 0, 0, sigma * sigma, false);
    if let Some(c) = &m.cavity {
        push_complex(&mut t, &c.coupling, 0, ns, -one, false);
        push_complex(
            &mut t,
            &c.stiffness,
            ns,
            ns,
            c64::new(1.0, c.loss_factor),
            false,
        );
        push_complex(&mut t, &c.mass, ns, ns, sigma * sigma, false);
        push_complex(&mut t, &c.coupling, ns, 0, sigma * sigma, true);
    }
    SparseColMat::try_new_from_triplets(ns + nf, ns + nf, &t)
        .map_err(|e| Error::Solve(format!("damped block matrix: {e:?}")))
}

/// Orthonormalizes the columns of a complex matrix (Gram-Schmidt, Hermitian products).
fn orthonormalize_complex(v: &mut Mat<c64>) {
    for j in 0..v.ncols() {
        for k in 0..j {
            let mut dot = c64::new(0.0, 0.0);
            for i in 0..v.nrows() {
                dot += v[(i, k)].conj() * v[(i, j)];
            }
            for i in 0..v.nrows() {
                let vik = v[(i, k)];
                v[(i, j)] -= dot * vik;
            }
        }
        let n = (0..v.nrows())
            .map(|i| v[(i, j)].norm_sqr())
            .sum::<f64>()
            .sqrt();
        if n > 0.0 {
            for i in 0..v.nrows() {
                v[(i, j)] /= c64::new(n, 0.0);
            }
        }
    }
}

/// The exact damped eigenpair of a mode: inverse iteration on `T(sigma)` (and its transpose
/// for the left vectors), `X <- T(sigma)^-1 T'(sigma) X`, from the exact undamped right and
/// left vectors, at the shift `sigma` of the matched complex mode; the eigenvalue is the root
/// nearest `sigma` of `trace(Y^T T(s) X) = 0`, a scalar quadratic in `s` (the two-sided
/// Rayleigh functional, Lancaster 1966 "Lambda-matrices and vibrating systems", Sec. 7.5).
/// The derivative of the eigenvalue is then `ds = -trace((Y^T T'(s) X)^-1 Y^T dT(s) X) / d`
/// (Lancaster 1964 for a simple eigenvalue of a lambda-matrix; Adhikari 2000, "Calculation of
/// derivative of complex modes using classical normal modes", Comput. Struct. 77, for the
/// non-proportionally damped structure).
pub(super) fn refine_damped(
    m: &SystemMatrices,
    sigma: c64,
    x0: &Mat<f64>,
    y0: &Mat<f64>,
) -> Result<DampedPair> {
    let t = damped_pencil(m, sigma)?;
    let symbolic = SymbolicLu::try_new(t.symbolic())
        .map_err(|e| Error::Solve(format!("symbolic LU: {e:?}")))?;
    let lu = Lu::try_new_with_symbolic(symbolic, t.as_ref())
        .map_err(|e| Error::Solve(format!("LU of the damped block: {e:?}")))?;
    let complex =
        |a: &Mat<f64>| Mat::<c64>::from_fn(a.nrows(), a.ncols(), |i, j| c64::new(a[(i, j)], 0.0));
    let mut x = complex(x0);
    let mut y = complex(y0);
    orthonormalize_complex(&mut x);
    orthonormalize_complex(&mut y);
    let transposed = |m: &SystemMatrices| -> SystemMatrices {
        let tr = |a: &SparseColMat<usize, f64>| {
            a.as_ref().transpose().to_col_major().expect("transpose")
        };
        SystemMatrices {
            tangent: tr(&m.tangent),
            mass: tr(&m.mass),
            damping: tr(&m.damping),
            hysteretic: tr(&m.hysteretic),
            cavity: None,
            gyroscopic: m.gyroscopic.as_ref().map(tr),
        }
    };
    // the left vectors' slope T'(sigma)^T Y: the transposed structural matrices, and the
    // u-p coupling's transposed pattern by hand below
    let mt = transposed(m);
    let ns = m.mass.nrows();
    let slope_transposed = |y: &Mat<c64>| -> Mat<c64> {
        // T'(s)^T = [2 s M^T + (C + G)^T, 2 s S; 0, 2 s M_f^T]
        let mut structural = SystemMatrices {
            cavity: None,
            ..mt.clone()
        };
        structural.cavity = None;
        let ys = y.get(0..ns, ..).to_owned();
        let (_, mut out_s) = apply_quadratic_and_slope(&structural, sigma, &ys);
        let mut out = Mat::<c64>::zeros(y.nrows(), y.ncols());
        if let Some(c) = &m.cavity {
            let yp = y.get(ns.., ..).to_owned();
            let re = Mat::<f64>::from_fn(yp.nrows(), yp.ncols(), |i, j| yp[(i, j)].re);
            let im = Mat::<f64>::from_fn(yp.nrows(), yp.ncols(), |i, j| yp[(i, j)].im);
            let (sr, si) = (spmm(&c.coupling, &re), spmm(&c.coupling, &im));
            let (fr, fi) = (spmm(&c.mass, &re), spmm(&c.mass, &im));
            let two_s = sigma * c64::new(2.0, 0.0);
            for k in 0..y.ncols() {
                for i in 0..ns {
                    out_s[(i, k)] += two_s * c64::new(sr[(i, k)], si[(i, k)]);
                }
                for i in 0..yp.nrows() {
                    out[(ns + i, k)] = two_s * c64::new(fr[(i, k)], fi[(i, k)]);
                }
            }
        }
        out.get_mut(0..ns, ..).copy_from(&out_s);
        out
    };
    let mut s = sigma;
    for _ in 0..8 {
        let (_, sx) = apply_quadratic_and_slope(m, sigma, &x);
        let mut nx = sx;
        lu.solve_in_place_with_conj(Conj::No, nx.as_mut());
        orthonormalize_complex(&mut nx);
        x = nx;
        let mut ny = slope_transposed(&y);
        lu.solve_transpose_in_place_with_conj(Conj::No, ny.as_mut());
        orthonormalize_complex(&mut ny);
        y = ny;
        // trace(Y^T T(s) X) = a s^2 + b s + c
        let re = Mat::<f64>::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)].re);
        let im = Mat::<f64>::from_fn(x.nrows(), x.ncols(), |i, j| x[(i, j)].im);
        let (ar, br) = apply_pencil(m, &re);
        let (ai, bi) = apply_pencil(m, &im);
        let (cr, hr) = damping_products(m, &re);
        let (ci, hi) = damping_products(m, &im);
        let jm = c64::new(0.0, 1.0);
        let mut coef = [c64::new(0.0, 0.0); 3];
        for k in 0..x.ncols() {
            for i in 0..x.nrows() {
                let yk = y[(i, k)];
                coef[0] += yk * c64::new(br[(i, k)], bi[(i, k)]);
                coef[1] += yk * c64::new(cr[(i, k)], ci[(i, k)]);
                coef[2] +=
                    yk * (c64::new(ar[(i, k)], ai[(i, k)]) + jm * c64::new(hr[(i, k)], hi[(i, k)]));
            }
        }
        let [a, b, c] = coef;
        let root = (b * b - c64::new(4.0, 0.0) * a * c).sqrt();
        let two_a = a * c64::new(2.0, 0.0);
        let r1 = (-b + root) / two_a;
        let r2 = (-b - root) / two_a;
        let next = if (r1 - sigma).norm() <= (r2 - sigma).norm() {
            r1
        } else {
            r2
        };
        let done = (next - s).norm() <= 1e-13 * s.norm();
        s = next;
        if done {
            break;
        }
    }
    if !(s.re.is_finite() && s.im.is_finite() && (s - sigma).norm() < 1e-2 * sigma.norm()) {
        return Err(Error::Solve(format!(
            "inverse iteration of the damped mode at {:.3} Hz left it",
            sigma.norm() / std::f64::consts::TAU
        )));
    }
    let (_, tx) = apply_quadratic_and_slope(m, s, &x);
    let slope = y.transpose() * &tx;
    Ok(DampedPair { s, x, y, slope })
}
