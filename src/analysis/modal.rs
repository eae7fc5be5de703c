//! The modal building blocks every solver path shares (no other analysis module is imported
//! here): the exact modes of an inflated tangent, sparse products, M-orthonormal bases, and the
//! identification of a mode shape. Used by [`super::system`] (both paths), [`super::modes`],
//! [`super::visual`] and the matrix export.
//!
//! Structural modes (Section 4.1: "an eigenvalue analysis is performed in which the first 80
//! undamped eigenvalues of the tyre model are calculated"): build the model, inflate it, split the tangent `K_T = K_s + A` into its symmetric
//! part and the antisymmetric part of the follower-pressure load stiffness, compute the lowest
//! modes `Phi` of `(K_s, M)` with the shift-invert block Lanczos solver (Sturm-checked), enrich
//! the basis with the static response to the antisymmetric coupling,
//! `Y1 = (K_s - sigma M)^-1 A Phi` (the first-order correction of every mode's shape, Rayleigh
//! perturbation theory) and its first dynamic term `Y2 = (K_s - sigma M)^-1 M Y1`, and solve the
//! exact unsymmetric `K_T x = lambda M x` in the M-orthonormal span of `[Phi, Y1, Y2]`. Because `A` is antisymmetric its first-order effect on an
//! eigenvalue vanishes (`phi^T A phi = 0`); the enrichment captures the second-order effect,
//! which is what keeps invariants such as the rigid axial translation (Eq. 22) exact.

use faer::linalg::solvers::DenseSolveCore;
use faer::sparse::SparseColMat;
use faer::Mat;
use serde::Serialize;

use crate::error::{Error, Result};
use crate::model::prestress::Prestate;
use crate::model::structural::StructuralModel;
use crate::post::identify::{identify_ring_mode, ModeFamily, RingModeId};
use crate::post::identify_wheel::{base_label, RimStations};
use crate::solve::eigen::{EigenParams, EigenRequest};
use crate::solve::reduced::{real_eigen_skipping_flutter, sparse_gram};

/// Modes of the full structural model with their physical shapes.
#[derive(Debug, Clone)]
pub struct StructuralModes {
    /// Natural frequencies (Hz), ascending.
    pub frequencies_hz: Vec<f64>,
    /// Eigenvalues omega^2 of the exact tangent.
    pub eigenvalues: Vec<f64>,
    /// Mode shapes (n x modes), M-normalized.
    pub shapes: Mat<f64>,
    /// Relative residuals on the full model.
    pub residuals: Vec<f64>,
    /// The M-orthonormal reduction basis `[Phi, Y]`.
    pub basis: Mat<f64>,
    /// Eigenvalues of the symmetric part (the Lanczos modes).
    pub symmetric_eigenvalues: Vec<f64>,
}

/// Sparse matrix-vector product `y = A x` (faer's sparse x dense kernel).
pub fn spmv(a: &SparseColMat<usize, f64>, x: &[f64]) -> Vec<f64> {
    let xm = faer::MatRef::from_column_major_slice(&x[..a.ncols()], a.ncols(), 1);
    let mut y = Mat::<f64>::zeros(a.nrows(), 1);
    faer::sparse::linalg::matmul::sparse_dense_matmul(
        y.as_mut(),
        faer::Accum::Replace,
        a.as_ref(),
        xm,
        1.0,
        faer::Par::Seq,
    );
    (0..a.nrows()).map(|i| y[(i, 0)]).collect()
}

/// Sparse times dense block `Y = A X` (faer's sparse x dense kernel).
pub fn spmm(a: &SparseColMat<usize, f64>, x: &Mat<f64>) -> Mat<f64> {
    let mut y = Mat::<f64>::zeros(a.nrows(), x.ncols());
    faer::sparse::linalg::matmul::sparse_dense_matmul(
        y.as_mut(),
        faer::Accum::Replace,
        a.as_ref(),
        x.as_ref(),
        1.0,
        faer::Par::Seq,
    );
    y
}

/// M-orthonormal basis of the columns of `[phi, y]` (`phi` already M-orthonormal): each
/// column of `y` is scaled to unit M-norm, M-orthogonalized against `phi` twice and the set
/// orthonormalized through the eigendecomposition of its Gram matrix, dropping directions
/// whose new part is below 1e-6 of the column (numerically in the span already: kept, such
/// round-off directions carry arbitrary Rayleigh quotients, i.e. spurious modes).
pub fn m_orthonormal_extension(
    m: &SparseColMat<usize, f64>,
    phi: &Mat<f64>,
    y: &Mat<f64>,
) -> Mat<f64> {
    m_orthonormal_extension_deflated(m, phi, y, 1e-12)
}

/// [`m_orthonormal_extension`] keeping the directions whose new squared M-norm (of a unit
/// column) exceeds `deflation` (1e-12 there: a new part above 1e-6 of the column).
pub fn m_orthonormal_extension_deflated(
    m: &SparseColMat<usize, f64>,
    phi: &Mat<f64>,
    y: &Mat<f64>,
    deflation: f64,
) -> Mat<f64> {
    let mut y = y.clone();
    {
        let my = spmm(m, &y);
        for k in 0..y.ncols() {
            let nrm2: f64 = (0..y.nrows()).map(|i| y[(i, k)] * my[(i, k)]).sum();
            if nrm2 > 0.0 && nrm2.is_finite() {
                let scale = 1.0 / nrm2.sqrt();
                for i in 0..y.nrows() {
                    y[(i, k)] *= scale;
                }
            }
        }
    }
    for _ in 0..2 {
        let my = spmm(m, &y);
        let c = phi.transpose() * &my;
        y -= phi * &c;
    }
    let my = spmm(m, &y);
    let g = y.transpose() * &my;
    let g = Mat::<f64>::from_fn(g.nrows(), g.ncols(), |i, j| 0.5 * (g[(i, j)] + g[(j, i)]));
    let mut out = phi.clone();
    if g.nrows() == 0 {
        return out;
    }
    let evd = match g.self_adjoint_eigen(faer::Side::Lower) {
        Ok(e) => e,
        Err(_) => return out,
    };
    let s = evd.S();
    let u = evd.U();
    // unit columns: the Gram eigenvalues measure the new (squared) norm
    let keep: Vec<usize> = (0..g.nrows()).filter(|&i| s[i] > deflation).collect();
    let mut ext = Mat::<f64>::zeros(y.nrows(), keep.len());
    for (c, &i) in keep.iter().enumerate() {
        let scale = 1.0 / s[i].sqrt();
        let col = &y * u.col(i);
        for r in 0..y.nrows() {
            ext[(r, c)] = col[r] * scale;
        }
    }
    let cols = out.ncols() + ext.ncols();
    let mut v = Mat::<f64>::zeros(y.nrows(), cols);
    v.get_mut(.., 0..out.ncols()).copy_from(&out);
    v.get_mut(.., out.ncols()..).copy_from(&ext);
    out = v;
    out
}

/// The matrices of the undamped eigenproblem of a prestressed structural model, in the
/// model's equation numbering (constrained DOFs removed, both triangles stored): exactly what
/// [`structural_modes`] gives the symmetric eigen solver, and what `tyrering export-matrices`
/// writes.
#[derive(Debug, Clone)]
pub struct EigenMatrices {
    /// `K_s = (K_T + K_T^T) / 2`, the symmetric part of the inflated tangent (N/m, N, N m per
    /// rad by DOF pair); the pencil `(K_s, M)` gives the Lanczos modes.
    pub stiffness: SparseColMat<usize, f64>,
    /// `A = (K_T - K_T^T) / 2`, the antisymmetric part of the follower-pressure load stiffness;
    /// `K_T = K_s + A`.
    pub antisymmetric: SparseColMat<usize, f64>,
    /// Mass (kg, kg m^2 for rotations): shells (lumped or consistent) + the sidewall's lumped
    /// mass.
    pub mass: SparseColMat<usize, f64>,
    /// `max |A_ij|` (0 without inflation pressure).
    pub antisymmetric_max: f64,
}

/// Splits the tangent of `prestate` into its symmetric and antisymmetric parts on the model's
/// pattern and assembles the mass: the matrices of [`EigenMatrices`].
pub fn eigen_matrices(model: &StructuralModel, prestate: &Prestate) -> Result<EigenMatrices> {
    let (sym, anti) = model
        .pattern()
        .symmetric_split(prestate.tangent.val())
        .ok_or_else(|| Error::Solve("tangent pattern is not structurally symmetric".into()))?;
    let antisymmetric_max = anti.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Ok(EigenMatrices {
        stiffness: model.pattern().to_faer(sym),
        antisymmetric: model.pattern().to_faer(anti),
        mass: model.mass(),
        antisymmetric_max,
    })
}

/// The exact modes of the tangent `K_T` of a prestressed structural model (see module docs):
/// the lowest `count` of them and a margin.
pub fn structural_modes(
    model: &StructuralModel,
    prestate: &Prestate,
    count: usize,
) -> Result<StructuralModes> {
    let n = model.n();
    if count == 0 || count >= n {
        return Err(Error::Input(format!(
            "--count {count}: the model has {n} DOFs; ask for between 1 and {} modes",
            n - 1
        )));
    }
    // a margin of modes beyond the requested count keeps the top of the table accurate
    let n_basis = basis_size(count, n);
    structural_modes_of(
        &prestate.tangent,
        &model.mass(),
        EigenRequest::lowest(n_basis),
    )
}

/// The number of Lanczos modes behind a table of `count` modes: a margin of a quarter (and 4)
/// beyond the requested count keeps the top of the table accurate.
pub fn basis_size(count: usize, n: usize) -> usize {
    (count + count / 4 + 4).min(n.saturating_sub(1))
}

/// `(K_s, A, max |A|)`: the symmetric and antisymmetric parts of a sparse matrix.
pub type SymmetricSplit = (SparseColMat<usize, f64>, SparseColMat<usize, f64>, f64);

/// `((A + A^T) / 2, (A - A^T) / 2, max |(A - A^T) / 2|)` of a sparse matrix.
pub fn symmetric_split(a: &SparseColMat<usize, f64>) -> Result<SymmetricSplit> {
    let at = a
        .as_ref()
        .transpose()
        .to_col_major()
        .map_err(|e| Error::Solve(format!("transpose: {e:?}")))?;
    let mut neg = at.clone();
    for v in neg.val_mut() {
        *v = -*v;
    }
    let add = |x: &SparseColMat<usize, f64>, y: &SparseColMat<usize, f64>| {
        faer::sparse::ops::add(x.as_ref(), y.as_ref())
            .map_err(|e| Error::Solve(format!("sparse add: {e:?}")))
    };
    let mut sym = add(a, &at)?;
    let mut anti = add(a, &neg)?;
    for v in sym.val_mut() {
        *v *= 0.5;
    }
    let mut max = 0.0f64;
    for v in anti.val_mut() {
        *v *= 0.5;
        max = max.max(v.abs());
    }
    Ok((sym, anti, max))
}

/// The exact modes of `tangent x = lambda mass x` for the Lanczos `request` on the symmetric
/// part, the basis enriched by the antisymmetric part's static and first dynamic responses
/// (module docs); every Ritz pair of the basis' lower part is returned. The matrices are those
/// of the whole model or of one circumferential harmonic ([`crate::model::sector`]).
pub fn structural_modes_of(
    tangent: &SparseColMat<usize, f64>,
    mass: &SparseColMat<usize, f64>,
    request: EigenRequest,
) -> Result<StructuralModes> {
    structural_modes_like(tangent, mass, request, None)
}

/// [`structural_modes_of`] with the symbolic analysis of `template` where it fits the
/// pencil's patterns ([`crate::solve::eigen::GeneralizedEigenSolver::new_like`]; the same
/// modes).
pub fn structural_modes_like(
    tangent: &SparseColMat<usize, f64>,
    mass: &SparseColMat<usize, f64>,
    request: EigenRequest,
    template: Option<&crate::solve::factor::SymmetricFactorization>,
) -> Result<StructuralModes> {
    let split = symmetric_split(tangent)?;
    structural_modes_of_split(tangent, &split, mass, request, template, true)
}

/// [`structural_modes_like`] on the symmetric `split` of `tangent` made beforehand
/// ([`symmetric_split`]); `check_symmetry: false` when an earlier solver has checked this
/// mass already (the split's symmetric part is symmetric by construction).
pub fn structural_modes_of_split(
    tangent: &SparseColMat<usize, f64>,
    split: &SymmetricSplit,
    mass: &SparseColMat<usize, f64>,
    request: EigenRequest,
    template: Option<&crate::solve::factor::SymmetricFactorization>,
    check_symmetry: bool,
) -> Result<StructuralModes> {
    let _stage = crate::progress::stage(format!(
        "structural modes ({} DOFs, block Lanczos)",
        mass.nrows()
    ));
    let n = mass.nrows();
    let kt = tangent;
    let (ks, a, anti_norm) = (&split.0, &split.1, split.2);
    let params = EigenParams {
        check_symmetry,
        ..EigenParams::default()
    };
    let mut solver = crate::solve::eigen::GeneralizedEigenSolver::new_like(
        ks.as_ref(),
        mass.as_ref(),
        params,
        template,
    )
    .map_err(|e| Error::Solve(format!("eigen solver: {e}")))?;
    let sol = solver
        .solve(request)
        .map_err(|e| Error::Solve(format!("eigen solver: {e}")))?;
    let n_basis = sol.len();
    let phi = sol.vectors.clone();
    let basis = if anti_norm > 0.0 && n_basis > 0 {
        // Y1 = F^-1 A Phi and Y2 = F^-1 M Y1 with F = K_s - sigma M at the solver's default
        // shift: the static and the first dynamic term of the correction of every mode
        let sigma = solver.default_shift();
        let f = solver.factorization();
        f.refactor_shifted(ks.as_ref(), mass.as_ref(), sigma)
            .map_err(|e| Error::Solve(format!("enrichment factorization: {e}")))?;
        let mut y1 = spmm(a, &phi);
        f.solve_in_place(y1.as_mut())
            .map_err(|e| Error::Solve(format!("enrichment solve: {e}")))?;
        let mut y2 = spmm(mass, &y1);
        f.solve_in_place(y2.as_mut())
            .map_err(|e| Error::Solve(format!("enrichment solve: {e}")))?;
        let v1 = m_orthonormal_extension(mass, &phi, &y1);
        m_orthonormal_extension(mass, &v1, &y2)
    } else {
        phi.clone()
    };
    let k_r = sparse_gram(kt.as_ref(), basis.as_ref(), basis.as_ref());
    let m_r = sparse_gram(mass.as_ref(), basis.as_ref(), basis.as_ref());
    let (values, q) = if n_basis == 0 {
        (Vec::new(), Mat::<f64>::zeros(0, 0))
    } else {
        let minv_k = m_r.partial_piv_lu().inverse() * &k_r;
        // every Ritz pair of the basis' lower part: the caller reports its count, the reduced
        // damped model uses them all as its structural basis
        // a flutter pair of the reduced problem (the open band's follower pressure can couple
        // two modes far above the band) keeps its real invariant subspace in the basis; the
        // coupled problem built on it refuses the pair only where modes are reported
        // (`TyreSystem::undamped_modes`)
        let eig = real_eigen_skipping_flutter(minv_k.as_ref(), n_basis)?;
        let mut columns: Vec<(f64, Vec<f64>)> = eig
            .values
            .iter()
            .enumerate()
            .map(|(c, &l)| (l, eig.vectors.col(c).iter().copied().collect()))
            .collect();
        columns.extend(eig.flutter_subspace);
        columns.sort_by(|a, b| a.0.total_cmp(&b.0));
        columns.truncate(n_basis);
        let q = Mat::<f64>::from_fn(minv_k.nrows(), columns.len(), |i, c| columns[c].1[i]);
        (columns.iter().map(|c| c.0).collect(), q)
    };
    let mut shapes = &basis * &q;
    let mut eigenvalues = Vec::with_capacity(values.len());
    let mut residuals = Vec::with_capacity(values.len());
    let mx_all = spmm(mass, &shapes);
    let kx_all = spmm(kt, &shapes);
    for (c, &l) in values.iter().enumerate() {
        let xmx: f64 = (0..n).map(|i| shapes[(i, c)] * mx_all[(i, c)]).sum();
        let scale = 1.0 / xmx.abs().sqrt().max(f64::MIN_POSITIVE);
        let mut r = 0.0;
        let mut kn = 0.0;
        for i in 0..n {
            let kx = kx_all[(i, c)] * scale;
            r += (kx - l * mx_all[(i, c)] * scale).powi(2);
            kn += kx * kx;
            shapes[(i, c)] *= scale;
        }
        residuals.push(r.sqrt() / kn.sqrt().max(f64::MIN_POSITIVE));
        eigenvalues.push(l);
    }
    Ok(StructuralModes {
        frequencies_hz: eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt() / std::f64::consts::TAU)
            .collect(),
        eigenvalues,
        shapes,
        residuals,
        basis,
        symmetric_eigenvalues: sol.eigenvalues,
    })
}

/// The identification of one mode of the model.
#[derive(Debug, Clone, Serialize)]
pub struct ModeId {
    /// Label: `(n,a)`, `axial`, `torsion`, `breathing`, `rim bending K`, `rim pitch`, ...
    pub label: String,
    /// Family.
    pub family: ModeFamily,
    /// Circumferential order.
    pub n: usize,
    /// Cross-sectional index (ring modes).
    pub a: usize,
    /// Share of the kinetic energy (`x^T M x`) in the ring, the wheel (and the cavity's
    /// acoustic energy, when coupled), summing to 1.
    pub energy_shares: EnergyShares,
}

/// Where a mode's energy is.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct EnergyShares {
    /// Treadband ring (kinetic).
    pub ring: f64,
    /// Wheel (kinetic).
    pub wheel: f64,
    /// Air cavity (acoustic).
    pub air: f64,
}

/// Identifies a structural mode shape `x` (by equation): on the ring by the (n, a) convention,
/// or on the wheel when it carries most of the kinetic energy.
pub fn identify_shape(
    model: &StructuralModel,
    mass: &SparseColMat<usize, f64>,
    rim: Option<&RimStations>,
    x: &[f64],
) -> ModeId {
    let mx = spmv(mass, x);
    let parts: Vec<usize> = model
        .dofmap
        .kinds()
        .iter()
        .map(|k| match k {
            crate::assembly::DofKind::Structural { node, .. } => part_of_node(model, *node),
            crate::assembly::DofKind::Pressure { .. } => usize::MAX,
        })
        .collect();
    let part_energy = part_energies(model.parts.len(), &parts, x, &mx);
    identify_with_part_energies(model, rim, x, &part_energy)
}

/// The part (index into `model.parts`) of global structural node `node`.
pub fn part_of_node(model: &StructuralModel, node: usize) -> usize {
    model
        .parts
        .iter()
        .rposition(|p| node >= p.offset)
        .unwrap_or(0)
}

/// `x_p^T (M x)_p` of each part `p` (`part[i]` the part of unknown `i`; the mass has no
/// coupling between parts, so these sum to `x^T M x`).
pub fn part_energies(parts: usize, part: &[usize], x: &[f64], mx: &[f64]) -> Vec<f64> {
    let mut e = vec![0.0; parts];
    for ((&p, xi), mi) in part.iter().zip(x).zip(mx) {
        if let Some(ep) = e.get_mut(p) {
            *ep += xi * mi;
        }
    }
    e
}

/// [`identify_shape`] with the parts' kinetic energies `x_p^T M_p x_p` given (e.g. computed
/// in a harmonic's coordinates).
pub fn identify_with_part_energies(
    model: &StructuralModel,
    rim: Option<&RimStations>,
    x: &[f64],
    part_energy: &[f64],
) -> ModeId {
    let total: f64 = part_energy.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    // the membrane sidewall (`sidewall.model = "membrane"`) counts with the ring: the tyre
    let of = |name: &str| -> f64 {
        model
            .parts
            .iter()
            .zip(part_energy)
            .filter(|(p, _)| p.name == name)
            .map(|(_, e)| *e)
            .sum()
    };
    let shares = EnergyShares {
        ring: (part_energy[0] + of("sidewall")) / total,
        wheel: of("wheel") / total,
        air: 0.0,
    };
    let wheel_part = model.parts.iter().find(|p| p.name == "wheel");
    if let (Some(rim), Some(wheel), true) =
        (rim, wheel_part, wheel_dominated(model, rim, part_energy))
    {
        let u: Vec<[f64; 3]> = (0..wheel.mesh.nodes.len())
            .map(|n| model.translation(x, wheel.offset + n))
            .collect();
        let motion = rim.analyse(&u, 12);
        return ModeId {
            label: base_label(&motion),
            family: ModeFamily::Wheel,
            n: motion.order,
            a: 0,
            energy_shares: shares,
        };
    }
    let r: RingModeId = identify_ring_mode(&model.ring_grid, &|node| model.translation(x, node));
    ModeId {
        label: r.label,
        family: r.family,
        n: r.n,
        a: r.a,
        energy_shares: shares,
    }
}

/// Whether [`identify_with_part_energies`] names a mode of these part energies by its wheel
/// motion (the wheel holds most of the energy and has rim stations): it then reads the
/// translations of the wheel's nodes only, else those of the ring's.
pub fn wheel_dominated(
    model: &StructuralModel,
    rim: Option<&RimStations>,
    part_energy: &[f64],
) -> bool {
    let total: f64 = part_energy.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let wheel: f64 = model
        .parts
        .iter()
        .zip(part_energy)
        .filter(|(p, _)| p.name == "wheel")
        .map(|(_, e)| *e)
        .sum();
    rim.is_some() && wheel / total > 0.5
}

/// The equations of the translations of the nodes of part `name` (constrained ones left
/// out), node by node: what [`identify_with_part_energies`] reads of a shape.
pub fn part_translation_equations(model: &StructuralModel, name: &str) -> Vec<usize> {
    model
        .parts
        .iter()
        .filter(|p| p.name == name)
        .flat_map(|p| {
            (0..p.mesh.nodes.len()).flat_map(move |node| {
                (0..3).filter_map(move |c| model.dofmap.structural(p.offset + node, c))
            })
        })
        .collect()
}

/// The rim stations of the model's wheel, if it has one.
pub fn rim_stations(model: &StructuralModel) -> Option<RimStations> {
    let wheel = model.parts.iter().find(|p| p.name == "wheel")?;
    let rim = wheel.mesh.node_set("rim");
    let nodes: Vec<usize> = if rim.is_empty() {
        (0..wheel.mesh.nodes.len()).collect()
    } else {
        rim.to_vec()
    };
    let st = RimStations::new(&wheel.mesh.nodes, &nodes, 1e-6);
    (!st.is_empty()).then_some(st)
}

/// Identifies the first `count` modes.
pub fn identify(model: &StructuralModel, modes: &StructuralModes, count: usize) -> Vec<ModeId> {
    let mass = model.mass();
    let rim = rim_stations(model);
    (0..modes.shapes.ncols().min(count))
        .map(|k| {
            let x: Vec<f64> = (0..modes.shapes.nrows())
                .map(|i| modes.shapes[(i, k)])
                .collect();
            identify_shape(model, &mass, rim.as_ref(), &x)
        })
        .collect()
}
