//! The reduced damped tyre system of a variant (Sections 4.1-4.2): the structure's modes of the
//! inflated tangent (plus static correction vectors for the excitations), the rigid-wall
//! cavity's modes, and the coupled, damped equations of motion projected onto them.
//!
//! With `u = V q_s`, `p = Phi_f q_f` (`V`: structural basis, `Phi_f`: M_f-orthonormal
//! acoustic modes, `K_f Phi_f = M_f Phi_f Lambda_f`), Galerkin projection of the u-p system
//! `[M 0; S^T M_f][u''; p''] + [C 0; 0 0][u'; p'] + [K_T + jH, -S; 0, K_f(1 + j eta_f)][u; p]
//! = [f; 0]` gives
//!
//! ```text
//!   M_r = [V^T M V, 0; Phi_f^T S^T V, I]       K_r = [V^T K_T V, -V^T S Phi_f; 0, Lambda_f]
//!   C_r = [V^T C V, 0; 0, 0]                   H_r = [V^T H V, 0; 0, eta_f Lambda_f]
//! ```
//!
//! This is the subspace projection of the paper (Section 4.1, "the real eigenvectors of the
//! undamped eigenvalue analysis are used to define the projection subspace"), with two additions
//! that keep it exact where it matters: the structural basis is the exact (unsymmetric) modes
//! of the inflated tangent ([`super::modal::structural_modes`]), and for each excitation the
//! static response `K_s^-1 f`, M-orthogonalized against the modes, is added (modal truncation
//! augmentation: the residual flexibility of the truncated modes, exact in the static limit).
//!
//! Two solver paths build the same reduced system ([`SolverPath`]): the whole 3-D model as one
//! block, or, for a rotationally periodic model, one block per circumferential harmonic
//! `n = 0 ..= N/2` ([`crate::model::sector`]): the 3-D matrices in the orthonormal basis of
//! the harmonics are block diagonal, so each harmonic is reduced and solved on its own and the
//! results are expanded around the tyre. Every analysis (modes, complex modes, FRFs,
//! calibration, pictures) goes through the blocks, whichever path built them.

use std::time::Instant;

use faer::linalg::solvers::DenseSolveCore;
use faer::sparse::SparseColMat;
use faer::{c64, Mat};
use serde::Serialize;

use super::modal::{
    basis_size, identify_with_part_energies, m_orthonormal_extension, part_energies, part_of_node,
    part_translation_equations, rim_stations, spmm, spmv, structural_modes_like,
    structural_modes_of_split, symmetric_split, wheel_dominated, ModeId, StructuralModes,
    SymmetricSplit,
};
use crate::config::{Config, SolverChoice};
use crate::error::{Error, Result};
use crate::model::cavity::CavityModel;
use crate::model::matrices::{AcousticMatrices, SystemMatrices};
use crate::model::prestress::{self, Prestate};
use crate::model::sector::{AcousticBlocks, CyclicOperators, CyclicSymmetry, Side};
use crate::model::structural::StructuralModel;
use crate::model::Variant;
use crate::post::identify::ModeFamily;
use crate::solve::eigen::{EigenParams, EigenRequest, GeneralizedEigenSolver};
use crate::solve::factor::{FactorParams, SymmetricFactorization};
use crate::solve::frf::{Observation, ReducedObservation, ResponseKind, SparseVector};
use crate::solve::reduced::{real_eigen_skipping_flutter, sparse_gram, ComplexMode, ReducedModel};
use crate::solve::refine::{ExactPair, QuadraticEigenproblem, RefineParams};

mod reuse;
pub use reuse::{ReusableParts, Reused};

/// What to build.
#[derive(Debug, Clone)]
pub struct SystemOptions {
    /// Structural modes to report (the basis holds about 25 % more).
    pub structural_modes: usize,
    /// Acoustic modes: all rigid-wall modes below this frequency (Hz) are kept.
    pub acoustic_cutoff_hz: f64,
    /// Excitations whose static responses augment the basis.
    pub static_corrections: Vec<SparseVector>,
    /// Add the quasi-static pressure fields of the structural basis to the acoustic basis.
    pub acoustic_static_correction: bool,
    /// The solver path; `None`: the config's (`--solver`, default auto).
    pub solver: Option<SolverChoice>,
    /// Refine every mode to an exact eigenpair of its block's u-p equations
    /// ([`crate::solve::refine`]); `None`: on the cyclic path only (a block is one harmonic of
    /// one sector there, a few milliseconds per mode; on the 3-D path each mode needs sparse
    /// LUs of the whole model).
    pub refine: Option<bool>,
}

impl Default for SystemOptions {
    fn default() -> Self {
        SystemOptions {
            structural_modes: 80,
            acoustic_cutoff_hz: 1500.0,
            static_corrections: Vec::new(),
            acoustic_static_correction: true,
            solver: None,
            refine: None,
        }
    }
}

/// The acoustic basis: the cavity's rigid-wall modes, then the quasi-static pressure fields
/// of the structural basis' wall motions (the residual flexibility of the truncated acoustic
/// modes), all M_f-orthonormal.
#[derive(Debug, Clone)]
pub struct AcousticModes {
    /// Eigenvalues omega^2 of the rigid-wall modes (the first is the uniform-pressure mode 0).
    pub eigenvalues: Vec<f64>,
    /// Basis vectors (pressure equations x (modes + corrections)).
    pub shapes: Mat<f64>,
    /// Circumferential order of each rigid-wall mode.
    pub orders: Vec<usize>,
    /// `shapes^T K_f shapes` (diagonal `eigenvalues` in the modal block).
    pub stiffness: Mat<f64>,
}

impl AcousticModes {
    /// Number of rigid-wall modes (the leading basis vectors).
    pub fn mode_count(&self) -> usize {
        self.eigenvalues.len()
    }

    /// Number of basis vectors.
    pub fn size(&self) -> usize {
        self.shapes.ncols()
    }
}

/// Seconds per stage.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SystemTiming {
    /// Mesh, elements, patterns (structure and cavity).
    pub build_s: f64,
    /// Static inflation.
    pub prestress_s: f64,
    /// Structural modes (Lanczos + exact unsymmetric reduced solve).
    pub structural_modes_s: f64,
    /// Rigid-wall acoustic modes.
    pub acoustic_modes_s: f64,
    /// Projection of the damped coupled system.
    pub projection_s: f64,
}

/// Which solver path built a system.
#[derive(Debug, Clone, Serialize)]
pub struct SolverPath {
    /// `"cyclic"` or `"3d"`.
    pub name: &'static str,
    /// Sectors of the cyclic path (`None` on the 3-D path).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sectors: Option<usize>,
    /// Harmonics reduced and solved (cyclic path).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub harmonics_solved: Option<usize>,
    /// Why the 3-D path ran where the cyclic one was asked for or possible.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl SolverPath {
    /// One line for the human header.
    pub fn describe(&self) -> String {
        match (self.sectors, &self.note) {
            (Some(n), _) => format!(
                "cyclic symmetry, {n} sectors, {} harmonics solved",
                self.harmonics_solved.unwrap_or(0)
            ),
            (None, Some(note)) => format!("3-D model ({note})"),
            (None, None) => "3-D model".to_string(),
        }
    }
}

/// One block of the reduced system: the whole 3-D model, or one circumferential harmonic.
pub struct SystemBlock {
    /// The harmonic `n` (cyclic path) or `None` (the whole 3-D model).
    pub harmonic: Option<usize>,
    /// Multiplicity of each eigenvalue in the 3-D model (2 for `0 < n < N/2`).
    pub multiplicity: usize,
    /// The block's matrices (3-D, or the harmonic's real form).
    pub matrices: SystemMatrices,
    /// The structure's exact modes (all Ritz pairs of the basis).
    pub structural: StructuralModes,
    /// The cavity's rigid-wall modes.
    pub acoustic: Option<AcousticModes>,
    /// Structural basis `V` (block structural unknowns x m_s).
    pub basis: Mat<f64>,
    /// The coupled damped reduced model (size m_s + m_f).
    pub reduced: ReducedModel,
    /// The part (ring 0, wheel 1) of each structural unknown of the block.
    pub part: Vec<usize>,
}

impl SystemBlock {
    /// Number of structural reduced coordinates.
    pub fn structural_size(&self) -> usize {
        self.basis.ncols()
    }

    /// Number of reduced coordinates.
    pub fn size(&self) -> usize {
        self.reduced.size()
    }
}

/// The reduced damped system of a variant.
pub struct TyreSystem {
    /// The variant.
    pub variant: Variant,
    /// The structure.
    pub structure: StructuralModel,
    /// The inflated state.
    pub prestate: Prestate,
    /// Number of structural modes to report.
    pub report_count: usize,
    /// The cavity, when modelled.
    pub cavity: Option<CavityModel>,
    /// The cyclic symmetry (cyclic path).
    pub cyclic: Option<CyclicSymmetry>,
    /// The reduced blocks: one (3-D) or one per harmonic solved (cyclic).
    pub blocks: Vec<SystemBlock>,
    /// The path that ran.
    pub path: SolverPath,
    /// Stage timings.
    pub timing: SystemTiming,
    /// The whole model's structural mass ([`Self::mass`]), made on first use: the cyclic path
    /// identifies and weighs its modes with each harmonic's own mass.
    full_mass: std::sync::OnceLock<SparseColMat<usize, f64>>,
    /// The rim stations of the wheel's mode identification (flexible wheel).
    pub rim: Option<crate::post::identify_wheel::RimStations>,
    /// Whether modes are refined to exact eigenpairs of their block
    /// ([`SystemOptions::refine`]).
    pub refine: bool,
    /// The keys of the parts a rebuild may take over ([`reuse`]).
    reuse_keys: reuse::ReuseKeys,
    /// Which parts this build took over.
    reused: reuse::Reused,
    /// The cavity's circulant blocks (cyclic path), kept for a rebuild.
    acoustic_blocks: Option<AcousticBlocks>,
    /// Each block's exact eigenproblem (u-p system and symbolic LU), built on first use.
    exact_problems: Vec<std::sync::OnceLock<QuadraticEigenproblem>>,
}

/// A mode of the coupled undamped system.
#[derive(Debug, Clone, Serialize)]
pub struct CoupledMode {
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Identification.
    pub id: ModeId,
    /// Reduced coordinates (real), structural then acoustic, of block `block`.
    #[serde(skip)]
    pub q: Vec<f64>,
    /// The block ([`TyreSystem::blocks`]) the mode belongs to.
    #[serde(skip)]
    pub block: usize,
    /// Modes of one group: the two members of an exact double mode of a harmonic
    /// `0 < n < N/2` share it (the cyclic path knows them; the 3-D path leaves `None`).
    #[serde(skip)]
    pub pair: Option<(usize, usize)>,
    /// After refinement ([`TyreSystem::refine_undamped_modes`]): the componentwise backward
    /// errors (structural, pressure rows) of the exact eigenpair on the block's u-p equations.
    #[serde(skip)]
    pub exact_residual: Option<[f64; 2]>,
}

/// Circumferential order of a pressure field on the cavity mesh (largest Fourier power over
/// all nodes).
pub fn pressure_order(mesh: &crate::mesh::HexMesh, p: &[f64], n_max: usize) -> usize {
    let theta: Vec<f64> = mesh.nodes.iter().map(crate::geometry::theta_of).collect();
    let mut best = (0usize, -1.0f64);
    for n in 0..=n_max {
        let (mut re, mut im) = (0.0, 0.0);
        for (t, v) in theta.iter().zip(p) {
            re += v * (n as f64 * t).cos();
            im += v * (n as f64 * t).sin();
        }
        let w = if n == 0 { 1.0 } else { 0.5 };
        let power = w * (re * re + im * im);
        if power > best.1 {
            best = (n, power);
        }
    }
    best.0
}

/// Rigid-wall cavity modes below `cutoff_hz` (the uniform-pressure mode included) of the
/// acoustic matrices of a block; `order` gives each mode's circumferential order.
pub fn acoustic_modes_of(
    stiffness: &SparseColMat<usize, f64>,
    mass: &SparseColMat<usize, f64>,
    cutoff_hz: f64,
    order: &dyn Fn(&[f64]) -> usize,
) -> Result<AcousticModes> {
    let params = EigenParams {
        // K_f is singular (uniform pressure): a shift below zero
        shift: Some(-(std::f64::consts::TAU * 10.0).powi(2)),
        ..EigenParams::default()
    };
    let mut solver = GeneralizedEigenSolver::new(stiffness.as_ref(), mass.as_ref(), params)
        .map_err(|e| Error::Solve(format!("acoustic eigen solver: {e}")))?;
    let sol = solver
        .solve(EigenRequest::below_hz(cutoff_hz))
        .map_err(|e| Error::Solve(format!("acoustic eigen solver: {e}")))?;
    let nf = mass.nrows();
    let orders = (0..sol.len())
        .map(|k| {
            let p: Vec<f64> = (0..nf).map(|i| sol.vectors[(i, k)]).collect();
            order(&p)
        })
        .collect();
    let eigenvalues: Vec<f64> = sol.eigenvalues.iter().map(|&l| l.max(0.0)).collect();
    let m = eigenvalues.len();
    let stiffness = Mat::<f64>::from_fn(m, m, |i, j| if i == j { eigenvalues[i] } else { 0.0 });
    Ok(AcousticModes {
        eigenvalues,
        shapes: sol.vectors,
        orders,
        stiffness,
    })
}

/// Rigid-wall cavity modes below `cutoff_hz` of the whole cavity.
pub fn acoustic_modes(cavity: &CavityModel, cutoff_hz: f64) -> Result<AcousticModes> {
    acoustic_modes_of(&cavity.stiffness, &cavity.mass, cutoff_hz, &|p| {
        pressure_order(&cavity.mesh, p, 24)
    })
}

/// Adds to the acoustic basis the quasi-static pressure fields of the wall motions of the
/// structural basis `v`: `(K_f + sigma M_f)^-1 S^T v` (a small shift regularizes the
/// uniform-pressure null space), M_f-orthogonalized against the modes. Without them the
/// rigid-wall modes converge slowly to the pressure a moving wall induces below the first
/// cavity resonance.
pub fn add_static_acoustic_corrections(
    cavity: &AcousticMatrices,
    modes: &mut AcousticModes,
    v: &Mat<f64>,
) -> Result<()> {
    let sigma = (std::f64::consts::TAU * 10.0).powi(2);
    let shifted = faer::sparse::ops::add(
        cavity.stiffness.as_ref(),
        {
            let mut m = cavity.mass.clone();
            for x in m.val_mut() {
                *x *= sigma;
            }
            m
        }
        .as_ref(),
    )
    .map_err(|e| Error::Solve(format!("sparse add: {e:?}")))?;
    let mut f = SymmetricFactorization::new(shifted.symbolic(), FactorParams::default())
        .map_err(|e| Error::Solve(format!("acoustic static correction: {e}")))?;
    f.refactor(shifted.as_ref())
        .map_err(|e| Error::Solve(format!("acoustic static correction: {e}")))?;
    let st = cavity
        .coupling
        .as_ref()
        .transpose()
        .to_col_major()
        .map_err(|e| Error::Solve(format!("transpose: {e:?}")))?;
    let mut rhs = spmm(&st, v);
    f.solve_in_place(rhs.as_mut())
        .map_err(|e| Error::Solve(format!("acoustic static correction: {e}")))?;
    let basis = m_orthonormal_extension(&cavity.mass, &modes.shapes, &rhs);
    let kb = spmm(&cavity.stiffness, &basis);
    let k = basis.transpose() * &kb;
    modes.stiffness =
        Mat::<f64>::from_fn(k.nrows(), k.ncols(), |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    modes.shapes = basis;
    Ok(())
}

/// What [`reduce_block`] gives: the structural modes, the acoustic basis, the structural
/// basis, the reduced model and the block's matrices (moved through).
type BlockReduction = (
    StructuralModes,
    Option<AcousticModes>,
    Mat<f64>,
    ReducedModel,
    SystemMatrices,
);

/// A mode of one block before identification: frequency (Hz), block, exact pair, reduced
/// shape.
type BlockMode = (f64, usize, Option<(usize, usize)>, Vec<f64>);

/// Reduces one block: structural modes of `request`, acoustic modes, static corrections of
/// the `loads` (block structural unknowns x loads), projection.
#[allow(clippy::too_many_arguments)]
fn reduce_block(
    matrices: SystemMatrices,
    request: EigenRequest,
    options: &SystemOptions,
    loads: Mat<f64>,
    order: &dyn Fn(&[f64]) -> usize,
    timing: &mut SystemTiming,
    analysis: Option<&SymmetricFactorization>,
    split: Option<SymmetricSplit>,
) -> Result<BlockReduction> {
    let t2 = Instant::now();
    let structural = match split {
        // checked by the Sturm counts' solver already
        Some(split) => structural_modes_of_split(
            &matrices.tangent,
            &split,
            &matrices.mass,
            request,
            analysis,
            false,
        )?,
        None => structural_modes_like(&matrices.tangent, &matrices.mass, request, analysis)?,
    };
    timing.structural_modes_s += t2.elapsed().as_secs_f64();
    let t3 = Instant::now();
    let mut acoustic = match &matrices.cavity {
        Some(c) => Some(acoustic_modes_of(
            &c.stiffness,
            &c.mass,
            options.acoustic_cutoff_hz,
            order,
        )?),
        None => None,
    };
    timing.acoustic_modes_s += t3.elapsed().as_secs_f64();
    let t4 = Instant::now();
    // the static structural responses to the rigid-wall pressure fields: with them the
    // structure follows the cavity pressure of the acoustic modes (and the uniform-pressure
    // mode stays exactly static)
    let mut pressure_loads = match (&matrices.cavity, &acoustic) {
        (Some(c), Some(a)) => Some(spmm(&c.coupling, &a.shapes)),
        _ => None,
    };
    // spinning: the Coriolis forces of the modes, `2 Omega G Phi`, as further static loads (a
    // first Krylov step of the gyroscopic coupling to the truncated modes, which carries it
    // to second order in Omega; `crate::model::rotation`)
    if let Some(g) = &matrices.gyroscopic {
        let gp = spmm(g, &structural.shapes);
        pressure_loads = Some(match pressure_loads {
            None => gp,
            Some(p) => {
                let mut both = Mat::<f64>::zeros(p.nrows(), p.ncols() + gp.ncols());
                both.get_mut(.., 0..p.ncols()).copy_from(&p);
                both.get_mut(.., p.ncols()..).copy_from(&gp);
                both
            }
        });
    }
    let basis = structural_basis(&matrices, &structural, &loads, pressure_loads.as_ref())?;
    if let (Some(c), Some(a)) = (&matrices.cavity, acoustic.as_mut()) {
        if options.acoustic_static_correction {
            add_static_acoustic_corrections(c, a, &basis)?;
        }
    }
    let reduced = project(&matrices, acoustic.as_ref(), &basis)?;
    timing.projection_s += t4.elapsed().as_secs_f64();
    Ok((structural, acoustic, basis, reduced, matrices))
}

/// The full (3-D) loads of the static corrections as block columns.
fn sparse_loads(n: usize, loads: &[SparseVector]) -> Mat<f64> {
    let mut rhs = Mat::<f64>::zeros(n, loads.len());
    for (j, v) in loads.iter().enumerate() {
        for &(i, a) in v {
            rhs[(i, j)] += a;
        }
    }
    rhs
}

/// The circumferential divisions of a variant's parts (ring, wheel, cavity).
pub(crate) fn divisions(config: &Config, variant: Variant) -> Vec<usize> {
    let mut d = vec![config.mesh.circumferential_elements];
    if variant.has_wheel() {
        d.push(config.wheel.mesh.circumferential_elements);
    }
    if variant.has_cavity() {
        d.push(config.cavity.circumferential_elements);
    }
    d
}

/// The per-harmonic Lanczos request of the cyclic path: the eigenvalue below which the whole
/// model has `target` modes (Sturm counts summed over the harmonics; each harmonic's real form
/// already counts its double modes twice), and each harmonic's count below it.
fn harmonic_threshold(harmonics: &[SystemMatrices], target: usize) -> Result<HarmonicThreshold> {
    let _stage = crate::progress::stage("harmonics: Sturm counts");
    use rayon::prelude::*;
    let splits: Vec<SymmetricSplit> = harmonics
        .par_iter()
        .map(|h| symmetric_split(&h.tangent))
        .collect::<Result<_>>()?;
    let symmetric: Vec<&SparseColMat<usize, f64>> = splits.iter().map(|s| &s.0).collect();
    let params = EigenParams::default();
    // the doubled harmonics (n = 1 .. N/2 - 1) share one pattern: its symbolic analysis is
    // done once, on n = 1 (any other pattern is analysed on its own)
    let analysis = match (symmetric.get(1), harmonics.get(1)) {
        (Some(ks), Some(h)) => Some(
            SymmetricFactorization::for_pencil(
                ks.as_ref().symbolic(),
                h.mass.as_ref().symbolic(),
                params.factor,
            )
            .map_err(|e| Error::Solve(format!("eigen solver: {e}")))?,
        ),
        _ => None,
    };
    let solvers: Vec<std::sync::Mutex<GeneralizedEigenSolver<'_>>> = symmetric
        .par_iter()
        .zip(harmonics)
        .map(|(ks, h)| {
            GeneralizedEigenSolver::new_like(
                ks.as_ref(),
                h.mass.as_ref(),
                params,
                analysis.as_ref(),
            )
            .map(std::sync::Mutex::new)
            .map_err(|e| Error::Solve(format!("eigen solver: {e}")))
        })
        .collect::<Result<_>>()?;
    let count_one = |h: usize, lambda: f64| -> Result<usize> {
        solvers[h]
            .lock()
            .map_err(|_| Error::Solve("eigen solver lock poisoned".into()))?
            .count_eigenvalues_below(lambda)
            .map_err(|e| Error::Solve(format!("Sturm count: {e}")))
    };
    let all = |lambda: f64| -> Result<Vec<usize>> {
        (0..solvers.len())
            .into_par_iter()
            .map(|h| count_one(h, lambda))
            .collect()
    };
    // bracket, then narrow it; a harmonic whose counts at both ends of the bracket agree has
    // no eigenvalue inside it and is not factorized again. The lower end starts at lambda = 0
    // with counts 0 without a factorization: a lower bound is enough for that rule (counts
    // grow with lambda, so a harmonic with none below `hi` has none below any `mid`), and the
    // result is read at `hi` only.
    let mut lo = 0.0;
    let mut hi = crate::solve::eigen::hz_to_lambda(400.0);
    let mut c_lo = vec![0; solvers.len()];
    let mut c_hi = all(hi)?;
    let sum = |c: &[usize]| c.iter().sum::<usize>();
    let mut tries = 0;
    while sum(&c_hi) < target {
        lo = hi;
        c_lo = c_hi;
        hi *= 4.0;
        c_hi = all(hi)?;
        tries += 1;
        if tries > 20 {
            return Err(Error::Input(format!(
                "the model has fewer than {target} modes below {:.0} Hz",
                crate::solve::eigen::lambda_to_hz(hi)
            )));
        }
    }
    // safeguarded regula falsi on the total count (locally about linear in lambda), every
    // second step a bisection unless the step before halved the bracket
    let mut halved = true;
    for step in 0..60 {
        // exactly `target` below `hi`: no smaller bracket changes the counts; or the bracket
        // holds one (double) eigenvalue that no bracket splits
        if sum(&c_hi) == target || (lo > 0.0 && hi / lo < 1.0 + 1e-3) {
            break;
        }
        let width = hi - lo;
        let mid = if step % 2 == 0 || halved {
            let fraction = (target - sum(&c_lo)) as f64 / (sum(&c_hi) - sum(&c_lo)).max(1) as f64;
            lo + width * fraction.clamp(0.05, 0.95)
        } else if lo > 0.0 {
            (lo * hi).sqrt()
        } else {
            0.5 * hi
        };
        let c_mid: Vec<usize> = (0..solvers.len())
            .into_par_iter()
            .map(|h| {
                if c_lo[h] == c_hi[h] {
                    Ok(c_lo[h])
                } else {
                    count_one(h, mid)
                }
            })
            .collect::<Result<_>>()?;
        if sum(&c_mid) >= target {
            hi = mid;
            c_hi = c_mid;
        } else {
            lo = mid;
            c_lo = c_mid;
        }
        halved = hi - lo <= 0.5 * width;
    }
    drop(solvers);
    Ok(HarmonicThreshold {
        lambda: hi,
        counts: c_hi,
        analysis,
        splits,
    })
}

/// What [`harmonic_threshold`] found: the eigenvalue, each harmonic's count below it, the
/// shared symbolic analysis of the doubled harmonics, and each harmonic's symmetric split
/// (its mass and stiffness were checked there, so the Lanczos solve need not check them
/// again).
struct HarmonicThreshold {
    lambda: f64,
    counts: Vec<usize>,
    analysis: Option<SymmetricFactorization>,
    splits: Vec<SymmetricSplit>,
}

impl TyreSystem {
    /// Builds, inflates and reduces the model of `variant` on the solver path of
    /// `options.solver` (or the config's).
    pub fn build(config: &Config, variant: Variant, options: &SystemOptions) -> Result<Self> {
        Self::build_reusing(config, variant, options, None)
    }

    /// [`Self::build`], taking over from `previous` the parts that do not depend on the
    /// values that differ ([`Self::build_with_parts`]).
    pub fn build_reusing(
        config: &Config,
        variant: Variant,
        options: &SystemOptions,
        previous: Option<TyreSystem>,
    ) -> Result<Self> {
        Self::build_with_parts(
            config,
            variant,
            options,
            previous.map(TyreSystem::into_reusable_parts),
        )
    }

    /// [`Self::build`], taking over from `parts` (of an earlier build) what does not depend
    /// on the values that differ ([`reuse`]): with the same meshes (only materials, masses,
    /// springs, dashpots, pressure, prestress or spin differ) the cyclic symmetry and the
    /// wheel's rim stations, with the same gas too the cavity model and its circulant
    /// blocks. The same operations on the same values as [`Self::build`], so the results
    /// are bit-identical; parts of another variant, solver path or geometry are not used.
    pub fn build_with_parts(
        config: &Config,
        variant: Variant,
        options: &SystemOptions,
        parts: Option<ReusableParts>,
    ) -> Result<Self> {
        let t0 = Instant::now();
        let choice = options.solver.unwrap_or(config.solver);
        let keys = reuse::ReuseKeys::of(config, choice);
        let (taken, reused) = parts.map(|p| p.take(variant, &keys)).unwrap_or_default();
        let structure = StructuralModel::build(config, variant)?;
        let cavity = match taken.cavity {
            Some(c) => c,
            None if variant.has_cavity() => Some(CavityModel::build(config, &structure)?),
            None => None,
        };
        let (cyclic, note) = match taken.cyclic {
            Some(kept) => kept,
            None => match choice {
                SolverChoice::ThreeD => (None, None),
                SolverChoice::Auto | SolverChoice::Cyclic => {
                    let pressure_nodes: &[crate::geometry::Vec3] =
                        cavity.as_ref().map_or(&[], |c| &c.mesh.nodes);
                    match crate::solve::cyclic::detect(
                        &structure,
                        pressure_nodes,
                        &divisions(config, variant),
                    ) {
                        Ok(sym) => (Some(sym), None),
                        Err(why) if choice == SolverChoice::Cyclic => {
                            return Err(Error::Input(format!(
                                "--solver cyclic: the model is not rotationally periodic ({why}); use --solver 3d"
                            )))
                        }
                        Err(why) => (None, Some(format!("not rotationally periodic: {why}"))),
                    }
                }
            },
        };
        let kept_rim = taken.rim;
        let kept_acoustic = taken.acoustic_blocks;
        let mut timing = SystemTiming {
            build_s: t0.elapsed().as_secs_f64(),
            ..Default::default()
        };
        let t1 = Instant::now();
        let (prestate, sector_matrices) = match &cyclic {
            Some(sym) => {
                let sector = structure.sector_model(sym);
                let cp = crate::solve::cyclic::inflate(
                    &structure,
                    &sector,
                    sym,
                    config.prestress.enabled,
                    config.prestress.nonlinear,
                    config.prestress.load_steps,
                )?;
                // the acoustic matrices go in as their circulant blocks (`CyclicOperators`)
                let matrices = SystemMatrices {
                    tangent: cp.tangent,
                    mass: sector.mass(),
                    damping: sector.damping(),
                    hysteretic: cp.prestate.hysteretic_stiffness(&sector),
                    cavity: None,
                    gyroscopic: sector.gyroscopic(),
                };
                (cp.prestate, Some((matrices, cp.rows, cp.sector_plan)))
            }
            None => (
                prestress::inflate(
                    &structure,
                    config.prestress.enabled,
                    config.prestress.nonlinear,
                    config.prestress.load_steps,
                )?,
                None,
            ),
        };
        timing.prestress_s = t1.elapsed().as_secs_f64();
        let full_mass = std::sync::OnceLock::new();
        let n_total = structure.n();
        let count = options.structural_modes;
        if count == 0 || count >= n_total {
            return Err(Error::Input(format!(
                "--count {count}: the model has {n_total} DOFs; ask for between 1 and {} modes",
                n_total.saturating_sub(1)
            )));
        }
        let n_basis = basis_size(count, n_total);
        let part_of_equation = |eq: usize| match structure.dofmap.kinds()[eq] {
            crate::assembly::DofKind::Structural { node, .. } => part_of_node(&structure, node),
            crate::assembly::DofKind::Pressure { .. } => usize::MAX,
        };
        let full_parts: Vec<usize> = (0..n_total).map(part_of_equation).collect();
        let master_parts: Vec<usize> = cyclic.as_ref().map_or(Vec::new(), |sym| {
            sym.master_structural_equations()
                .iter()
                .map(|&eq| part_of_equation(eq))
                .collect()
        });
        let mut acoustic_blocks = None;
        let (blocks, path) = match (&cyclic, sector_matrices) {
            (None, _) | (_, None) => {
                let mass = full_mass.get_or_init(|| structure.mass());
                let full = SystemMatrices::of_model(&structure, &prestate, mass, cavity.as_ref());
                let loads = sparse_loads(n_total, &options.static_corrections);
                let order = |p: &[f64]| match &cavity {
                    Some(c) => pressure_order(&c.mesh, p, 24),
                    None => 0,
                };
                let (structural, acoustic, basis, reduced, matrices) = reduce_block(
                    full,
                    EigenRequest::lowest(n_basis),
                    options,
                    loads,
                    &order,
                    &mut timing,
                    None,
                    None,
                )?;
                (
                    vec![SystemBlock {
                        harmonic: None,
                        multiplicity: 1,
                        matrices,
                        structural,
                        acoustic,
                        basis,
                        reduced,
                        part: full_parts,
                    }],
                    SolverPath {
                        name: "3d",
                        sectors: None,
                        harmonics_solved: None,
                        note,
                    },
                )
            }
            (Some(sym), Some((sector, rows, sector_plan))) => {
                use rayon::prelude::*;
                let t2 = Instant::now();
                let acoustic = kept_acoustic.or_else(|| {
                    cavity.as_ref().map(|c| {
                        CyclicOperators::acoustic_blocks(
                            sym,
                            &c.stiffness,
                            &c.mass,
                            &c.coupling,
                            c.loss_factor,
                        )
                    })
                });
                let ops = CyclicOperators::with_acoustic(
                    sym,
                    &sector,
                    rows,
                    sector_plan.as_ref(),
                    acoustic,
                );
                acoustic_blocks = ops.acoustic().cloned();
                drop(sector);
                let harmonics: Vec<usize> = sym.harmonics().collect();
                let matrices: Vec<SystemMatrices> =
                    harmonics.par_iter().map(|&n| ops.harmonic(n)).collect();
                let HarmonicThreshold {
                    lambda,
                    counts,
                    analysis,
                    splits,
                } = harmonic_threshold(&matrices, n_basis)?;
                // the static corrections as full vectors, projected on each harmonic below
                let full_loads: Vec<(Vec<f64>, Vec<usize>)> = options
                    .static_corrections
                    .iter()
                    .map(|v| {
                        let mut f = vec![0.0; n_total];
                        for &(i, a) in v {
                            f[i] += a;
                        }
                        let mut support: Vec<usize> = v.iter().map(|e| e.0).collect();
                        support.sort_unstable();
                        support.dedup();
                        (f, support)
                    })
                    .collect();
                timing.structural_modes_s += t2.elapsed().as_secs_f64();
                let with_loads = !options.static_corrections.is_empty();
                let f_limit = crate::solve::eigen::lambda_to_hz(lambda) * (1.0 + 1e-9);
                let bar = crate::progress::stage_with_length("harmonics", harmonics.len() as u64);
                let results: Vec<Result<Option<(SystemBlock, SystemTiming)>>> = harmonics
                    .par_iter()
                    .zip(matrices)
                    .zip(splits)
                    .enumerate()
                    .map(|(idx, ((&n, m), split))| {
                        if counts[idx] == 0 && !with_loads {
                            return Ok(None);
                        }
                        // spinning: the loads' quarter turns too, so that the basis holds
                        // the static responses of both travelling harmonics `e^{+-j n theta}`
                        // of each load (the fixed-frame FRF drives them at different
                        // frequencies; `super::rotation_frf`)
                        let turned = structure.spin_speed != 0.0 && sym.multiplicity(n) == 2;
                        let n_loads = full_loads.len();
                        let mut loads = Mat::<f64>::zeros(
                            sym.harmonic_size(n, Side::Structural),
                            if turned { 2 * n_loads } else { n_loads },
                        );
                        for (j, (f, support)) in full_loads.iter().enumerate() {
                            let part = sym.project_supported(n, Side::Structural, f, support);
                            if turned {
                                let quarter = sym.quarter_turn(n, Side::Structural, &part);
                                for (i, v) in quarter.into_iter().enumerate() {
                                    loads[(i, n_loads + j)] = v;
                                }
                            }
                            for (i, v) in part.into_iter().enumerate() {
                                loads[(i, j)] = v;
                            }
                        }
                        let request = EigenRequest::below_hz(f_limit);
                        let mut t = SystemTiming::default();
                        let (structural, acoustic, basis, reduced, matrices) = reduce_block(
                            m,
                            request,
                            options,
                            loads,
                            &|_| n,
                            &mut t,
                            analysis.as_ref(),
                            Some(split),
                        )?;
                        Ok(Some((
                            SystemBlock {
                                harmonic: Some(n),
                                multiplicity: sym.multiplicity(n),
                                matrices,
                                structural,
                                acoustic,
                                basis,
                                reduced,
                                part: if sym.multiplicity(n) == 2 {
                                    [&master_parts[..], &master_parts[..]].concat()
                                } else {
                                    master_parts.clone()
                                },
                            },
                            t,
                        )))
                    })
                    .inspect(|_| bar.inc(1))
                    .collect();
                let mut blocks = Vec::new();
                for r in results {
                    if let Some((b, t)) = r? {
                        timing.structural_modes_s += t.structural_modes_s;
                        timing.acoustic_modes_s += t.acoustic_modes_s;
                        timing.projection_s += t.projection_s;
                        blocks.push(b);
                    }
                }
                let solved = blocks.len();
                (
                    blocks,
                    SolverPath {
                        name: "cyclic",
                        sectors: Some(sym.sectors()),
                        harmonics_solved: Some(solved),
                        note: None,
                    },
                )
            }
        };
        let refine = options
            .refine
            .or(config.exact_modes)
            .unwrap_or(path.sectors.is_some());
        let n_blocks = blocks.len();
        Ok(TyreSystem {
            variant,
            prestate,
            report_count: count,
            cavity,
            cyclic,
            blocks,
            path,
            timing,
            rim: kept_rim.unwrap_or_else(|| rim_stations(&structure)),
            full_mass,
            reuse_keys: keys,
            reused,
            acoustic_blocks,
            structure,
            refine,
            exact_problems: (0..n_blocks).map(|_| std::sync::OnceLock::new()).collect(),
        })
    }

    /// The whole model's structural mass (shells and the sidewall's lumped mass), assembled
    /// on first use.
    pub fn mass(&self) -> &SparseColMat<usize, f64> {
        self.full_mass.get_or_init(|| self.structure.mass())
    }

    /// Number of reduced coordinates over all blocks.
    pub fn reduced_size(&self) -> usize {
        self.blocks.iter().map(|b| b.size()).sum()
    }

    /// The eigenvalues of the symmetric part of the tangent found by the Lanczos solves, with
    /// the 3-D multiplicity, ascending.
    pub fn symmetric_eigenvalues(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self
            .blocks
            .iter()
            .flat_map(|b| b.structural.symmetric_eigenvalues.iter().copied())
            .collect();
        v.sort_by(|a, b| a.total_cmp(b));
        v
    }

    /// A block vector (structural side) of the 3-D structural equations.
    fn expand_structural(&self, block: usize, x: &[f64]) -> Vec<f64> {
        match (self.blocks[block].harmonic, &self.cyclic) {
            (Some(n), Some(sym)) => sym.expand(n, Side::Structural, x, self.structure.n()),
            _ => x.to_vec(),
        }
    }

    /// A block vector (pressure side) on the cavity's nodes.
    fn expand_pressure(&self, block: usize, p: &[f64]) -> Vec<f64> {
        match (self.blocks[block].harmonic, &self.cyclic, &self.cavity) {
            (Some(n), Some(sym), Some(c)) => sym.expand(n, Side::Pressure, p, c.n()),
            _ => p.to_vec(),
        }
    }

    /// The block part of a full vector over structural then pressure equations.
    pub(crate) fn project_full(&self, block: usize, v: &SparseVector) -> (Vec<f64>, Vec<f64>) {
        let ns = self.structure.n();
        let nf = self.cavity.as_ref().map_or(0, |c| c.n());
        let mut s = vec![0.0; ns];
        let mut p = vec![0.0; nf];
        for &(i, a) in v {
            if i < ns {
                s[i] += a;
            } else if i - ns < nf {
                p[i - ns] += a;
            }
        }
        match (self.blocks[block].harmonic, &self.cyclic) {
            (Some(n), Some(sym)) => {
                // the equations `v` touches, ascending: the projection visits only those
                let mut support_s: Vec<usize> =
                    v.iter().filter(|e| e.0 < ns).map(|e| e.0).collect();
                let mut support_p: Vec<usize> = v
                    .iter()
                    .filter(|e| e.0 >= ns && e.0 - ns < nf)
                    .map(|e| e.0 - ns)
                    .collect();
                for support in [&mut support_s, &mut support_p] {
                    support.sort_unstable();
                    support.dedup();
                }
                (
                    sym.project_supported(n, Side::Structural, &s, &support_s),
                    if nf > 0 {
                        sym.project_supported(n, Side::Pressure, &p, &support_p)
                    } else {
                        Vec::new()
                    },
                )
            }
            _ => (s, p),
        }
    }

    /// Physical structural displacement (by 3-D equation) of reduced coordinates of a block.
    pub fn structural_shape(&self, block: usize, q: &[f64]) -> Vec<f64> {
        let b = &self.blocks[block];
        let n = b.basis.nrows();
        let mut x = vec![0.0; n];
        for (j, &qj) in q.iter().enumerate().take(b.basis.ncols()) {
            if qj == 0.0 {
                continue;
            }
            for (i, xi) in x.iter_mut().enumerate() {
                *xi += b.basis[(i, j)] * qj;
            }
        }
        self.expand_structural(block, &x)
    }

    /// Complex structural displacement of complex reduced coordinates of a block.
    pub fn structural_shape_complex(&self, block: usize, q: &[c64]) -> Vec<c64> {
        let re: Vec<f64> = q.iter().map(|z| z.re).collect();
        let im: Vec<f64> = q.iter().map(|z| z.im).collect();
        self.structural_shape(block, &re)
            .into_iter()
            .zip(self.structural_shape(block, &im))
            .map(|(a, b)| c64::new(a, b))
            .collect()
    }

    /// Pressure (by cavity node) of acoustic reduced coordinates `q_f` of a block.
    pub fn pressure_shape(&self, block: usize, q_f: &[f64]) -> Vec<f64> {
        match &self.blocks[block].acoustic {
            None => Vec::new(),
            Some(a) => {
                let nf = a.shapes.nrows();
                let mut p = vec![0.0; nf];
                for (k, &qk) in q_f.iter().enumerate() {
                    for (i, pi) in p.iter_mut().enumerate() {
                        *pi += a.shapes[(i, k)] * qk;
                    }
                }
                self.expand_pressure(block, &p)
            }
        }
    }

    /// The 3-D structural and pressure fields of an undamped coupled mode.
    pub fn mode_fields(&self, mode: &CoupledMode) -> (Vec<f64>, Vec<f64>) {
        let ms = self.blocks[mode.block].structural_size();
        (
            self.structural_shape(mode.block, &mode.q[..ms]),
            self.pressure_shape(mode.block, &mode.q[ms..]),
        )
    }

    /// Identification of reduced coordinates `q` of a block at circular frequency `w`.
    pub fn identify(&self, block: usize, q: &[f64], w: f64) -> ModeId {
        let b = &self.blocks[block];
        let ms = b.structural_size();
        // the parts' kinetic energies in the block's own coordinates (the expansion is
        // orthonormal and the mass does not couple parts)
        let xb = block_combination(&b.basis, &q[..ms]);
        let mxb = spmv(&b.matrices.mass, &xb);
        let part_energy = part_energies(self.structure.parts.len(), &b.part, &xb, &mxb);
        let x = match (b.harmonic, &self.cyclic) {
            (Some(n), Some(sym)) => {
                // the shape on the equations the identification reads only (the ring's or the
                // wheel's translations), each the same sum as in the whole expansion
                let part = if wheel_dominated(&self.structure, self.rim.as_ref(), &part_energy) {
                    "wheel"
                } else {
                    "ring"
                };
                let equations = part_translation_equations(&self.structure, part);
                let mut x = vec![0.0; self.structure.n()];
                for (&e, v) in equations.iter().zip(sym.expand_at(n, &xb, &equations)) {
                    x[e] = v;
                }
                x
            }
            _ => xb.clone(),
        };
        let mut id =
            identify_with_part_energies(&self.structure, self.rim.as_ref(), &x, &part_energy);
        if let Some(a) = &b.acoustic {
            let qf = &q[ms..];
            // energies (J, up to the common factor 1/2): structural kinetic + strain = 2 w^2
            // x^T M x at resonance; acoustic potential q_f^T q_f + kinetic q_f^T L q_f / w^2
            let es: f64 = 2.0 * w * w * part_energy.iter().sum::<f64>();
            let kq = &a.stiffness * Mat::<f64>::from_fn(qf.len(), 1, |i, _| qf[i]);
            let ef: f64 = qf
                .iter()
                .enumerate()
                .map(|(i, q)| q * q + q * kq[(i, 0)] / (w * w).max(f64::MIN_POSITIVE))
                .sum();
            let total = (es + ef).max(f64::MIN_POSITIVE);
            let air = ef / total;
            id.energy_shares.ring *= 1.0 - air;
            id.energy_shares.wheel *= 1.0 - air;
            id.energy_shares.air = air;
            if air > 0.5 {
                let (k, _) =
                    qf[..a.mode_count()]
                        .iter()
                        .enumerate()
                        .fold(
                            (0, 0.0),
                            |acc, (k, v)| if v.abs() > acc.1 { (k, v.abs()) } else { acc },
                        );
                // a harmonic block without rigid-wall modes below the cutoff: its order
                let n = a.orders.get(k).copied().or(b.harmonic).unwrap_or(0);
                id.label = format!("acoustic {n}");
                id.family = ModeFamily::Acoustic;
                id.n = n;
                id.a = 0;
            }
        }
        id
    }

    /// Undamped modes of the coupled system (the uniform-pressure static mode of the u-p form
    /// removed), ascending, over all blocks: the lowest `report_count + report_count / 4 + 4`
    /// (the basis' margin; a double mode is never cut in two), identified. The two members of
    /// each exact double mode of the cyclic path share a `pair` number.
    pub fn undamped_modes(&self) -> Result<Vec<CoupledMode>> {
        use rayon::prelude::*;
        // (frequency, block, pair, reduced shape) of every block's modes
        // each block's modes and the flutter pairs its reduced problem has
        type BlockResult = Result<(Vec<BlockMode>, Vec<faer::c64>)>;
        let per_block: Vec<BlockResult> = self
            .blocks
            .par_iter()
            .enumerate()
            .map(|(bi, b)| {
                let r = &b.reduced;
                if r.size() == 0 {
                    return Ok((Vec::new(), Vec::new()));
                }
                let a = r.mass.partial_piv_lu().inverse() * &r.stiffness;
                let eig = real_eigen_skipping_flutter(a.as_ref(), a.nrows())?;
                let (values, q) = (eig.values, eig.vectors);
                let mut out = Vec::new();
                for (k, &l) in values.iter().enumerate() {
                    if l <= (std::f64::consts::TAU * 0.5).powi(2) {
                        continue; // the static uniform-pressure mode (and nothing else) sits at 0
                    }
                    let q: Vec<f64> = (0..q.nrows()).map(|i| q[(i, k)]).collect();
                    out.push((l.sqrt() / std::f64::consts::TAU, bi, None, q));
                }
                out.sort_by(|a, b| a.0.total_cmp(&b.0));
                if b.multiplicity == 2 {
                    // the real form repeats every eigenvalue exactly: consecutive pairs
                    for (k, m) in out.iter_mut().enumerate() {
                        m.2 = Some((bi, k / 2));
                    }
                }
                Ok((out, eig.flutter))
            })
            .collect();
        let mut all = Vec::new();
        let mut flutter = Vec::new();
        for r in per_block {
            let (modes, pairs) = r?;
            all.extend(modes);
            flutter.extend(pairs);
        }
        all.sort_by(|a, b| a.0.total_cmp(&b.0));
        // A flutter pair (complex eigenvalue) of a reduced problem is refused where modes are
        // reported, and left out of the basis' margin above them: the open band's
        // non-conservative follower pressure can couple two modes far above the band.
        let reported_top = all
            .get(self.report_count.min(all.len()).saturating_sub(1))
            .map_or(f64::INFINITY, |m| m.0);
        if let Some(l) = flutter
            .iter()
            .find(|l| l.re.max(0.0).sqrt() / std::f64::consts::TAU <= reported_top)
        {
            return Err(Error::Solve(format!(
                "eigenvalue {:.6e}{:+.6e}j ({:.1} Hz) is complex: two of the reported modes \
                 flutter (non-conservative coupling)",
                l.re,
                l.im,
                l.re.max(0.0).sqrt() / std::f64::consts::TAU
            )));
        }
        let mut keep = basis_size(self.report_count, usize::MAX).min(all.len());
        while keep < all.len()
            && keep > 0
            && all[keep - 1].2.is_some()
            && all[keep].2 == all[keep - 1].2
        {
            keep += 1;
        }
        all.truncate(keep);
        Ok(all
            .into_par_iter()
            .map(|(f, block, pair, q)| CoupledMode {
                frequency_hz: f,
                id: self.identify(block, &q, std::f64::consts::TAU * f),
                q,
                block,
                pair,
                exact_residual: None,
            })
            .collect())
    }

    /// The lowest `count` undamped coupled modes ([`Self::undamped_modes`]), refined to exact
    /// eigenpairs when the system refines ([`SystemOptions::refine`]).
    pub fn reported_modes(&self, count: usize) -> Result<Vec<CoupledMode>> {
        let mut modes = self.undamped_modes()?;
        modes.truncate(count);
        if self.refine {
            self.refine_undamped_modes(&mut modes, &RefineParams::default())?;
        }
        Ok(modes)
    }

    /// The complex mode matched to each undamped mode ([`Self::match_complex`]), refined to
    /// an exact eigenpair when the system refines (only the matched ones are refined).
    pub fn matched_complex_modes(
        &self,
        undamped: &[CoupledMode],
    ) -> Result<Vec<Option<ComplexMode>>> {
        let complex = self.complex_modes()?;
        let matched = self.match_complex(undamped, &complex);
        let mut picked: Vec<ComplexMode> = matched
            .iter()
            .flatten()
            .map(|&j| complex[j].clone())
            .collect();
        if self.refine {
            self.refine_complex_modes(&mut picked, &RefineParams::default(), false)?;
        }
        let mut picked = picked.into_iter();
        Ok(matched
            .iter()
            .map(|j| j.and_then(|_| picked.next()))
            .collect())
    }

    /// The block vector (structural then pressure unknowns of the block) of complex reduced
    /// coordinates.
    fn block_vector(&self, block: usize, q: &[c64]) -> Vec<c64> {
        let b = &self.blocks[block];
        let ms = b.structural_size();
        let combine = |v: &Mat<f64>, q: &[c64]| -> Vec<c64> {
            let re: Vec<f64> = q.iter().map(|z| z.re).collect();
            let im: Vec<f64> = q.iter().map(|z| z.im).collect();
            block_combination(v, &re)
                .into_iter()
                .zip(block_combination(v, &im))
                .map(|(a, b)| c64::new(a, b))
                .collect()
        };
        let mut x = combine(&b.basis, &q[..ms.min(q.len())]);
        if let Some(ac) = &b.acoustic {
            x.extend(combine(&ac.shapes, &q[ms.min(q.len())..]));
        }
        x
    }

    /// The 3-D vector (structural equations, then cavity nodes) of a block vector over the
    /// block's structural then pressure unknowns (the harmonic's expansion on the cyclic
    /// path, [`CyclicSymmetry::expand`]; the identity on the 3-D path).
    pub fn expand_block_vector(&self, block: usize, x: &[c64]) -> Vec<c64> {
        let ns = self.blocks[block].matrices.n_structural();
        let part = |v: &[c64], f: &dyn Fn(&[f64]) -> Vec<f64>| -> Vec<c64> {
            let re: Vec<f64> = v.iter().map(|z| z.re).collect();
            let im: Vec<f64> = v.iter().map(|z| z.im).collect();
            f(&re)
                .into_iter()
                .zip(f(&im))
                .map(|(a, b)| c64::new(a, b))
                .collect()
        };
        let mut out = part(&x[..ns], &|v| self.expand_structural(block, v));
        if x.len() > ns {
            out.extend(part(&x[ns..], &|v| self.expand_pressure(block, v)));
        }
        out
    }

    /// The reduced coordinates of a mode as a block vector: [`Self::refine_pairs`]' start.
    pub fn reduced_block_vector(&self, block: usize, q: &[c64]) -> Vec<c64> {
        self.block_vector(block, q)
    }

    /// Refines `(block, s0, reduced coordinates)` estimates to exact eigenpairs of their
    /// blocks' u-p equations (damped or undamped), in parallel; one symbolic LU per block.
    pub fn refine_pairs(
        &self,
        starts: &[(usize, c64, Vec<c64>)],
        damped: bool,
        params: &RefineParams,
    ) -> Result<Vec<ExactPair>> {
        use rayon::prelude::*;
        let _stage = crate::progress::stage("exact modes");
        let mut needed: Vec<usize> = starts.iter().map(|s| s.0).collect();
        needed.sort_unstable();
        needed.dedup();
        // one damped system and one symbolic LU per block, kept for later calls
        needed
            .par_iter()
            .filter(|&&b| self.exact_problems[b].get().is_none())
            .map(|&b| {
                let sys = self.block_system(b, true)?;
                let block = &self.blocks[b];
                let rows = sys.mass.nrows() - block.matrices.n_pressure();
                let mut problem = QuadraticEigenproblem::new(sys, rows)?;
                if block.multiplicity == 2 {
                    // a doubled harmonic's real form: refined on its half-size complex form
                    problem = problem.with_complex_form(rows / 2, block.matrices.n_pressure() / 2);
                }
                let _ = self.exact_problems[b].set(problem);
                Ok(())
            })
            .collect::<Result<Vec<()>>>()?;
        let problems: Vec<(usize, QuadraticEigenproblem)> = needed
            .iter()
            .map(|&b| {
                let p = self.exact_problems[b].get().expect("set above");
                (b, if damped { p.clone() } else { p.undamped() })
            })
            .collect();
        // clusters of one eigenvalue in one block (the members of a double mode) share an LU
        let mut clusters: Vec<Vec<usize>> = Vec::new();
        for (k, (b, s0, _)) in starts.iter().enumerate() {
            match clusters.iter_mut().find(|c| {
                let (b1, s1, _) = &starts[c[0]];
                b1 == b && (s1 - s0).norm() <= 1e-6 * s0.norm()
            }) {
                Some(c) => c.push(k),
                None => clusters.push(vec![k]),
            }
        }
        let solved: Vec<Vec<(usize, ExactPair)>> = clusters
            .par_iter()
            .map(|members| {
                let (b, s0, _) = &starts[members[0]];
                let problem = &problems
                    .iter()
                    .find(|(k, _)| k == b)
                    .expect("a problem per block")
                    .1;
                let x0: Vec<Vec<c64>> = members
                    .iter()
                    .map(|&k| self.block_vector(*b, &starts[k].2))
                    .collect();
                Ok(members
                    .iter()
                    .copied()
                    .zip(problem.refine_cluster(*s0, &x0, params)?)
                    .collect())
            })
            .collect::<Result<_>>()?;
        let mut out: Vec<Option<ExactPair>> = vec![None; starts.len()];
        for (k, p) in solved.into_iter().flatten() {
            out[k] = Some(p);
        }
        Ok(out
            .into_iter()
            .map(|p| p.expect("every start solved"))
            .collect())
    }

    /// Refines undamped coupled modes to exact eigenpairs of their block's undamped u-p
    /// equations ([`crate::solve::refine`]): frequencies and [`CoupledMode::exact_residual`]
    /// change, the reduced coordinates (identification, pictures) stay. Re-sorts by frequency.
    pub fn refine_undamped_modes(
        &self,
        modes: &mut [CoupledMode],
        params: &RefineParams,
    ) -> Result<()> {
        let starts: Vec<(usize, c64, Vec<c64>)> = modes
            .iter()
            .map(|m| {
                (
                    m.block,
                    c64::new(0.0, std::f64::consts::TAU * m.frequency_hz),
                    m.q.iter().map(|&v| c64::new(v, 0.0)).collect(),
                )
            })
            .collect();
        let exact = self.refine_pairs(&starts, false, params)?;
        for (m, e) in modes.iter_mut().zip(exact) {
            m.frequency_hz = e.eigenvalue.norm() / std::f64::consts::TAU;
            m.exact_residual = Some(e.backward_error);
        }
        modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        Ok(())
    }

    /// Refines complex modes to exact eigenpairs of their block's damped u-p equations:
    /// eigenvalue, frequencies, damping ratio and [`ComplexMode::backward_error`] change, the
    /// reduced shape stays. Re-sorts by damped frequency when `sort`.
    pub fn refine_complex_modes(
        &self,
        modes: &mut [ComplexMode],
        params: &RefineParams,
        sort: bool,
    ) -> Result<()> {
        let starts: Vec<(usize, c64, Vec<c64>)> = modes
            .iter()
            .map(|m| (m.block, m.eigenvalue, m.shape.clone()))
            .collect();
        let exact = self.refine_pairs(&starts, true, params)?;
        for (m, e) in modes.iter_mut().zip(exact) {
            let l = e.eigenvalue;
            m.eigenvalue = l;
            m.damped_frequency_hz = l.im / std::f64::consts::TAU;
            m.natural_frequency_hz = l.norm() / std::f64::consts::TAU;
            m.damping_ratio = -l.re / l.norm();
            m.backward_error = Some(e.backward_error[0].max(e.backward_error[1]));
        }
        if sort {
            modes.sort_by(|a, b| a.damped_frequency_hz.total_cmp(&b.damped_frequency_hz));
        }
        Ok(())
    }

    /// Complex modes of the damped coupled system, over all blocks (each tagged with its
    /// block), sorted by damped frequency.
    pub fn complex_modes(&self) -> Result<Vec<ComplexMode>> {
        let _stage = crate::progress::stage("complex modes");
        use rayon::prelude::*;
        let per_block: Vec<Result<Vec<ComplexMode>>> = self
            .blocks
            .par_iter()
            .enumerate()
            .map(|(bi, b)| {
                if b.reduced.size() == 0 {
                    return Ok(Vec::new());
                }
                let mut c = b.reduced.complex_modes()?;
                for m in &mut c {
                    m.block = bi;
                }
                Ok(c)
            })
            .collect();
        let mut out = Vec::new();
        for r in per_block {
            out.extend(r?);
        }
        out.sort_by(|a, b| a.damped_frequency_hz.total_cmp(&b.damped_frequency_hz));
        Ok(out)
    }

    /// Relative residuals of an undamped coupled mode on the full (physical) u-p system,
    /// `x = [V q_s; Phi_f q_f]`: the larger of the structural and the acoustic relative
    /// residual of [`Self::residual_parts`] (their units differ, so they are measured apart).
    ///
    /// The acoustic equation is left out for a mode whose air energy share is below 1e-6
    /// (torsion, axial modes): its terms are then all round-off.
    pub fn residual(&self, mode: &CoupledMode) -> f64 {
        let (s, a) = self.residual_parts(mode);
        if mode.id.energy_shares.air < 1e-6 {
            s
        } else {
            s.max(a)
        }
    }

    /// The structural and acoustic relative residuals of [`Self::residual`]: each equation's
    /// residual norm over the sum of its terms' norms, `|K_T u - S p - lambda M u| /
    /// (|K_T u| + |S p| + lambda |M u|)` and `|K_f p - lambda (M_f p + S^T u)| / (|K_f p| +
    /// lambda |M_f p| + lambda |S^T u|)` (0 without a cavity), so a mode with almost no
    /// pressure (or no motion) is not judged by the round-off of a vanishing term.
    pub fn residual_parts(&self, mode: &CoupledMode) -> (f64, f64) {
        if let Some([s, a]) = mode.exact_residual {
            return (s, a);
        }
        let b = &self.blocks[mode.block];
        let mats = &b.matrices;
        let ms = b.structural_size();
        let x = block_combination(&b.basis, &mode.q[..ms]);
        let lambda = (std::f64::consts::TAU * mode.frequency_hz).powi(2);
        let norm = |a: &[f64]| a.iter().map(|v| v * v).sum::<f64>().sqrt();
        // |a - b - c| / (|a| + |b| + |c|)
        let rel = |a: &[f64], b: &[f64], c: &[f64]| -> f64 {
            let num: f64 = a
                .iter()
                .zip(b)
                .zip(c)
                .map(|((a, b), c)| (a - b - c).powi(2))
                .sum::<f64>()
                .sqrt();
            num / (norm(a) + norm(b) + norm(c)).max(f64::MIN_POSITIVE)
        };
        let kx = spmv(&mats.tangent, &x);
        let lmx: Vec<f64> = spmv(&mats.mass, &x).iter().map(|v| lambda * v).collect();
        let (Some(cav), Some(ac)) = (&mats.cavity, &b.acoustic) else {
            let zero = vec![0.0; kx.len()];
            return (rel(&kx, &lmx, &zero), 0.0);
        };
        let p = block_combination(&ac.shapes, &mode.q[ms..]);
        let sp = spmv(&cav.coupling, &p);
        let structural = rel(&kx, &sp, &lmx);
        let stx = match cav.coupling.as_ref().transpose().to_col_major() {
            Ok(st) => spmv(&st, &x),
            Err(_) => return (structural, f64::NAN),
        };
        let kfp = spmv(&cav.stiffness, &p);
        let lmfp: Vec<f64> = spmv(&cav.mass, &p).iter().map(|v| lambda * v).collect();
        let lstx: Vec<f64> = stx.iter().map(|v| lambda * v).collect();
        (structural, rel(&kfp, &lmfp, &lstx))
    }

    /// Pairs each undamped mode with a complex mode, one-to-one.
    ///
    /// The undamped modes are grouped into their degenerate sets (the double modes of the
    /// axisymmetric tyre: frequencies within 1e-4), because a complex mode of a double pair
    /// is any combination of the two members (a standing wave at any angle, or a travelling
    /// one) and its MAC with a single member is arbitrary. Each complex mode within a 30 %
    /// frequency window is scored by its subspace MAC with a group, `|Q^H c|^2 / |c|^2`
    /// (`Q` an orthonormal basis of the group's reduced shapes), and assigned greedily, best
    /// score first, until every group holds as many complex modes as it has members; inside a
    /// group they follow in frequency order.
    pub fn match_complex(
        &self,
        undamped: &[CoupledMode],
        complex: &[ComplexMode],
    ) -> Vec<Option<usize>> {
        // degenerate groups (consecutive, as the modes are sorted): the members of one double
        // mode, same block, same label. Two modes of different orders that come within 1e-4
        // of each other (on the 3-D path, (1,0) and (2,1) cross as k_3 is calibrated) are
        // not one degenerate group: grouped, their damped modes could swap labels.
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for (i, u) in undamped.iter().enumerate() {
            match groups.last_mut() {
                Some(g)
                    if undamped[g[0]].block == u.block
                        && undamped[g[0]].id.label == u.id.label
                        && (u.frequency_hz / undamped[g[0]].frequency_hz - 1.0).abs() < 1e-4 =>
                {
                    g.push(i)
                }
                _ => groups.push(vec![i]),
            }
        }
        // orthonormal bases of the groups (modified Gram-Schmidt on the real shapes)
        let bases: Vec<Vec<Vec<f64>>> = groups
            .iter()
            .map(|g| {
                let mut basis: Vec<Vec<f64>> = Vec::new();
                for &i in g {
                    let mut v = undamped[i].q.clone();
                    for b in &basis {
                        let d: f64 = v.iter().zip(b).map(|(x, y)| x * y).sum();
                        v.iter_mut().zip(b).for_each(|(x, y)| *x -= d * y);
                    }
                    let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                    if n > 0.0 {
                        v.iter_mut().for_each(|x| *x /= n);
                        basis.push(v);
                    }
                }
                basis
            })
            .collect();
        let mut cand: Vec<(f64, usize, usize)> = Vec::new();
        for (gi, g) in groups.iter().enumerate() {
            let f0 = undamped[g[0]].frequency_hz;
            let block = undamped[g[0]].block;
            for (j, c) in complex.iter().enumerate() {
                if c.block != block || (c.damped_frequency_hz / f0 - 1.0).abs() > 0.3 {
                    continue;
                }
                let cc: f64 = c.shape.iter().map(|z| z.norm_sqr()).sum();
                let proj: f64 = bases[gi]
                    .iter()
                    .map(|b| {
                        b.iter()
                            .zip(&c.shape)
                            .map(|(a, z)| *z * *a)
                            .sum::<c64>()
                            .norm_sqr()
                    })
                    .sum();
                cand.push((proj / cc.max(f64::MIN_POSITIVE), gi, j));
            }
        }
        cand.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut assigned: Vec<Vec<usize>> = vec![Vec::new(); groups.len()];
        let mut used = vec![false; complex.len()];
        for (_, gi, j) in cand {
            if assigned[gi].len() < groups[gi].len() && !used[j] {
                assigned[gi].push(j);
                used[j] = true;
            }
        }
        let mut out = vec![None; undamped.len()];
        for (g, mut a) in groups.iter().zip(assigned) {
            a.sort_by(|x, y| {
                complex[*x]
                    .damped_frequency_hz
                    .total_cmp(&complex[*y].damped_frequency_hz)
            });
            for (&i, j) in g.iter().zip(a) {
                out[i] = Some(j);
            }
        }
        out
    }

    /// Reduces a structural force (by structural equation) to the reduced coordinates of a
    /// block.
    pub fn reduce_force(&self, block: usize, f: &SparseVector) -> Vec<f64> {
        let b = &self.blocks[block];
        let (s, _) = self.project_full(block, f);
        let mut out = vec![0.0; b.size()];
        for (k, o) in out.iter_mut().enumerate().take(b.basis.ncols()) {
            *o = (0..s.len()).map(|i| s[i] * b.basis[(i, k)]).sum();
        }
        out
    }

    /// Reduces an observation over the full equation space (structural equations, then the
    /// pressure equations numbered from `n_structural`) to a block.
    pub fn reduce_observation(&self, block: usize, o: &Observation) -> [Vec<f64>; 4] {
        let b = &self.blocks[block];
        let m = b.size();
        let ms = b.basis.ncols();
        let reduce = |v: &SparseVector| {
            let (s, p) = self.project_full(block, v);
            let mut out = vec![0.0; m];
            for (k, o) in out.iter_mut().enumerate().take(ms) {
                *o = (0..s.len()).map(|i| s[i] * b.basis[(i, k)]).sum();
            }
            if let Some(ac) = &b.acoustic {
                for k in 0..ac.size() {
                    out[ms + k] = (0..p.len()).map(|i| p[i] * ac.shapes[(i, k)]).sum();
                }
            }
            out
        };
        [
            reduce(&o.stiffness),
            reduce(&o.hysteretic),
            reduce(&o.viscous),
            reduce(&o.mass),
        ]
    }

    /// Subspace FRFs: `values[output][input][frequency]`, the sum of every block's response.
    pub fn frf_subspace(
        &self,
        inputs: &[(String, SparseVector)],
        outputs: &[(Observation, ResponseKind)],
        frequencies_hz: &[f64],
    ) -> Result<crate::solve::frf::FrfData> {
        let mut values =
            vec![vec![vec![c64::new(0.0, 0.0); frequencies_hz.len()]; inputs.len()]; outputs.len()];
        for (bi, b) in self.blocks.iter().enumerate() {
            if b.size() == 0 {
                continue;
            }
            let solver = b.reduced.response_solver()?;
            let f_r: Vec<Vec<c64>> = inputs
                .iter()
                .map(|(_, f)| {
                    self.reduce_force(bi, f)
                        .into_iter()
                        .map(|x| c64::new(x, 0.0))
                        .collect()
                })
                .collect();
            let obs: Vec<ReducedObservation> = outputs
                .iter()
                .map(|(o, _)| ReducedObservation::from_parts(self.reduce_observation(bi, o)))
                .collect();
            let per_freq =
                crate::solve::frf::reduced_sweep(&solver, &f_r, &obs, outputs, frequencies_hz)?;
            for (k, per_input) in per_freq.into_iter().enumerate() {
                for (i, per_output) in per_input.into_iter().enumerate() {
                    for (o, v) in per_output.into_iter().enumerate() {
                        values[o][i][k] += v;
                    }
                }
            }
        }
        Ok(crate::solve::frf::FrfData {
            frequencies_hz: frequencies_hz.to_vec(),
            outputs: outputs.iter().map(|(o, _)| o.name.clone()).collect(),
            inputs: inputs.iter().map(|(n, _)| n.clone()).collect(),
            values,
        })
    }

    /// The full (physical) damped system, for direct FRFs: the u-p matrices over structural
    /// then pressure equations.
    pub fn physical_system(&self) -> Result<crate::solve::frf::PhysicalSystem> {
        crate::solve::frf::PhysicalSystem::coupled(
            &self.prestate.full_tangent(&self.structure),
            self.mass(),
            &self.structure.damping(),
            self.structure.gyroscopic().as_ref(),
            &self.prestate.hysteretic_stiffness(&self.structure),
            self.cavity.as_ref().map(Into::into),
            true,
        )
    }

    /// The u-p system of one block (its own matrices: the 3-D model, or one harmonic), damped
    /// or not ([`crate::solve::frf::PhysicalSystem::coupled`]).
    pub fn block_system(
        &self,
        block: usize,
        damped: bool,
    ) -> Result<crate::solve::frf::PhysicalSystem> {
        let m = &self.blocks[block].matrices;
        crate::solve::frf::PhysicalSystem::coupled(
            &m.tangent,
            &m.mass,
            &m.damping,
            m.gyroscopic.as_ref(),
            &m.hysteretic,
            m.cavity.as_ref().map(Into::into),
            damped,
        )
    }
}

/// `V q`.
fn block_combination(v: &Mat<f64>, q: &[f64]) -> Vec<f64> {
    let mut x = vec![0.0; v.nrows()];
    for (j, &qj) in q.iter().enumerate().take(v.ncols()) {
        if qj == 0.0 {
            continue;
        }
        for (i, xi) in x.iter_mut().enumerate() {
            *xi += v[(i, j)] * qj;
        }
    }
    x
}

/// The structural basis: the exact modes of the inflated tangent plus, per load column, its
/// static response `K_s^-1 f` M-orthogonalized against them.
fn structural_basis(
    matrices: &SystemMatrices,
    modes: &StructuralModes,
    loads: &Mat<f64>,
    extra_loads: Option<&Mat<f64>>,
) -> Result<Mat<f64>> {
    let mass = &matrices.mass;
    // the Ritz vectors are nearly but not exactly M-orthonormal (unsymmetric K_T): make them so
    let empty = Mat::<f64>::zeros(modes.shapes.nrows(), 0);
    let phi = m_orthonormal_extension(mass, &empty, &modes.shapes);
    let n_extra = extra_loads.map_or(0, |l| l.ncols());
    if loads.ncols() == 0 && n_extra == 0 {
        return Ok(phi);
    }
    let n = mass.nrows();
    let (ks, _, _) = symmetric_split(&matrices.tangent)?;
    let mut f = SymmetricFactorization::new(ks.symbolic(), FactorParams::default())
        .map_err(|e| Error::Solve(format!("static correction: {e}")))?;
    f.refactor(ks.as_ref())
        .map_err(|e| Error::Solve(format!("static correction: {e}")))?;
    let n_exc = loads.ncols();
    let mut rhs = Mat::<f64>::zeros(n, n_exc + n_extra);
    rhs.get_mut(.., 0..n_exc).copy_from(loads);
    if let Some(l) = extra_loads {
        rhs.get_mut(.., n_exc..).copy_from(l);
    }
    f.solve_in_place(rhs.as_mut())
        .map_err(|e| Error::Solve(format!("static correction: {e}")))?;
    Ok(m_orthonormal_extension(mass, &phi, &rhs))
}

/// Projects the damped coupled system of a block onto the structural basis and the acoustic
/// modes.
pub(crate) fn project(
    matrices: &SystemMatrices,
    acoustic: Option<&AcousticModes>,
    v: &Mat<f64>,
) -> Result<ReducedModel> {
    let _stage = crate::progress::stage("projection");
    let ms = v.ncols();
    let mf = acoustic.map_or(0, |a| a.size());
    let m = ms + mf;
    let kss = sparse_gram(matrices.tangent.as_ref(), v.as_ref(), v.as_ref());
    let mss = sparse_gram(matrices.mass.as_ref(), v.as_ref(), v.as_ref());
    let css = sparse_gram(matrices.damping.as_ref(), v.as_ref(), v.as_ref());
    let hss = sparse_gram(matrices.hysteretic.as_ref(), v.as_ref(), v.as_ref());
    // the Coriolis forces act like a (skew) viscous matrix
    let css = match &matrices.gyroscopic {
        Some(g) => css + sparse_gram(g.as_ref(), v.as_ref(), v.as_ref()),
        None => css,
    };
    let mut mr = Mat::<f64>::zeros(m, m);
    let mut kr = Mat::<f64>::zeros(m, m);
    let mut cr = Mat::<f64>::zeros(m, m);
    let mut hr = Mat::<f64>::zeros(m, m);
    mr.get_mut(0..ms, 0..ms).copy_from(&mss);
    kr.get_mut(0..ms, 0..ms).copy_from(&kss);
    cr.get_mut(0..ms, 0..ms).copy_from(&css);
    hr.get_mut(0..ms, 0..ms).copy_from(&hss);
    if let (Some(cav), Some(ac)) = (&matrices.cavity, acoustic) {
        // S_r = V^T S Phi_f: S Phi_f is nonzero only on the wetted structural equations
        let s_phi = spmm(&cav.coupling, &ac.shapes);
        let s_r = v.transpose() * &s_phi;
        for i in 0..ms {
            for k in 0..mf {
                kr[(i, ms + k)] = -s_r[(i, k)];
                mr[(ms + k, i)] = s_r[(i, k)];
            }
        }
        for k in 0..mf {
            mr[(ms + k, ms + k)] = 1.0;
            for l in 0..mf {
                kr[(ms + k, ms + l)] = ac.stiffness[(k, l)];
                hr[(ms + k, ms + l)] = cav.loss_factor * ac.stiffness[(k, l)];
            }
        }
    }
    Ok(ReducedModel {
        mass: mr,
        stiffness: kr,
        viscous: cr,
        hysteretic: hr,
    })
}
