//! Sensitivities of every mode to every physical parameter (`tyrering sensitivity`): the
//! normalized derivative `S = (p / f) df/dp` of each mode's natural frequency (and with
//! `damped`, `(p / zeta) dzeta/dp` of its damping ratio): the percentage change of the
//! frequency per percent of the parameter.
//!
//! Two methods, named per parameter in the output ([`Method`]):
//!
//! - **eigenvalue derivative** (`eigen`): each block's undamped u-p eigenproblem
//!   `A x = lambda B x`, `A = [K_T, -S; 0, K_f]`, `B = [M, 0; S^T, M_f]` (non-symmetric:
//!   follower pressure, u-p coupling), with right eigenvectors `X` and left eigenvectors `Y`
//!   (`Y^T A = lambda Y^T B`) of an eigenvalue of multiplicity `d`, has the derivative
//!   `dlambda = trace((Y^T B X)^-1 Y^T (dA - lambda dB) X) / d` (Lancaster 1964, "On
//!   eigenvalues of matrices dependent on a parameter", Numer. Math. 6, 377-387; for a simple
//!   eigenvalue `dlambda = psi^T (dK - lambda dM) phi / psi^T M phi`, and Fox & Kapoor 1968 for
//!   the symmetric case; the perturbation keeps the cyclic symmetry, so a double mode stays
//!   double and its `d x d` matrix is a multiple of the identity). `X` and `Y` are the
//!   block's exact eigenvectors: the reduced model's mode, expanded, refined by inverse
//!   iteration with a sparse LU of `A - sigma B` at its Ritz value (and of its transpose for
//!   `Y`) until the relative residual is below 1e-10. A derivative in the fixed reduced basis
//!   would carry the basis' eigenvector error to first order (the eigenvalues only to second
//!   order): a few percent here. `df/dp = dlambda/dp / (8 pi^2 f)` since `lambda = (2 pi f)^2`.
//!   The matrix derivatives `dA = (A(p + dp) - A(p - dp)) / (2 dp)` are central differences
//!   of the block matrices at `p +- dp`; no eigenproblem is solved there. How those matrices
//!   are had depends on how the parameter enters them ([`Enters`]; [`MatrixDerivative`],
//!   named per parameter in the output):
//!   - `rebuilt` (a thickness or the width: the geometry changes): the whole model rebuilt,
//!     re-inflated, and the nominal harmonics assembled;
//!   - `reinflated` (a stiffness, the pressure, `N_yy`: the inflated state changes, and its
//!     tangent with it, so `dA` carries the prestate's change): the structure rebuilt and
//!     re-inflated at `p +- dp` on the nominal geometry, the nominal cavity blocks and cyclic
//!     symmetry kept;
//!   - `reinflated-in-place` (the sidewall springs' stiffnesses, the pressure, `N_yy`, on the
//!     cyclic path with the nonlinear prestate): each is a linear factor of the nominal sector
//!     model's own data (the links' constants, the follower pressure, the edge loads), so that
//!     model is changed in place and re-inflated, and only its tangent's harmonic blocks are
//!     new; no rebuild;
//!   - `scaled` (a density, the sidewall mass, a loss factor, a dashpot constant, the air's
//!     bulk modulus and density, at rest with the spring sidewall): the parameter is a linear
//!     factor of one part's matrix, which does not enter the inflated state, so the perturbed
//!     blocks are the nominal ones with that part's share scaled: `M(p (1 + s)) = M + s
//!     M_part`, `H + s H_part`, `C + s C_direction`, the air's `M_f / (1 + s)` or `K_f / (1 +
//!     s)`. Exact, no rebuild;
//!   - `zero` (a loss factor or dashpot constant without `damped`): `A` and `B` do not depend
//!     on it, `df/dp = 0` exactly.
//!
//!   With `damped` the damping ratio's derivative is the central difference of the complex
//!   modes of the reduced models projected at `p +- dp` on the nominal basis (the same
//!   perturbed block matrices).
//! - **whole analyses** (`whole`, `--method whole`): central differences of two complete
//!   analyses at `p +- dp`, the modes of each tracked onto the nominal ones
//!   ([`super::tracking`]): the reference the tests check the derivatives against.
//!
//! The perturbed matrices are [`super::sensitivity_matrices`]'s, the exact eigenvectors and the
//! block products [`super::sensitivity_exact`]'s.
//!
//! The nominal design pins the sidewall constants to their values (derived from the measured
//! modes, Section 3.3, when the config leaves them out): otherwise a change of the ring's mass
//! `rho h` would also change the derived stiffnesses, and the sensitivity would mix two
//! things. The axial edge tension stays `N_yy = p h_s / 2` (Eq. 28) unless it is the varied
//! parameter, so the pressure's sensitivity includes the tension it causes.

use std::time::Instant;

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};
use serde::{Deserialize, Serialize};

use super::modal::spmm;
use super::sensitivity_exact::{
    apply_pencil, apply_quadratic, damping_ratio_derivative, left_product, refine, refine_damped,
    DampedPair,
};
pub use super::sensitivity_matrices::block_matrices;
use super::sensitivity_matrices::{
    block_matrices_on_nominal_geometry, in_place_change, matrix_derivative, reinflated_in_place,
    scaled_blocks, PartBlocks,
};
use super::study::family_name;
use super::system::{SystemBlock, SystemOptions, TyreSystem};
use super::tracking::{self, ModeSet};
use crate::config::{Config, SolverChoice};
use crate::error::{Error, Result};
use crate::model::matrices::SystemMatrices;
use crate::model::Variant;
use crate::post::identify::ModeFamily;
use crate::post::table::Table;
use crate::solve::reduced::{sparse_gram, ReducedModel};

/// How a parameter enters the block matrices of the undamped and damped eigenproblems, and
/// so what has to be redone to have them at `p +- dp` ([`MatrixDerivative`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Enters {
    /// It changes the meshes' geometry (a thickness or width: the ring's radii, the cavity's
    /// section and its coupling): the whole model rebuilt and re-inflated.
    Geometry,
    /// An element or spring stiffness, or a load of the inflated state (pressure, `N_yy`),
    /// on the nominal geometry: the structure rebuilt and re-inflated, the nominal cavity
    /// matrices and cyclic symmetry kept (they depend on the geometry and the air only).
    Prestate,
    /// A linear factor of one part's mass matrix (the density of an isotropic shell,
    /// `M_e = rho int N^T diag(h, h, h, h^3/12, ..) N dA`; the sidewall's lumped masses, all
    /// proportional to `sidewall.mass` when `sidewall.bead_mass` is not given, Section 3.3).
    /// At rest the inflated state does not depend on any mass.
    Mass(Part),
    /// A linear factor of one part's hysteretic stiffness `eta K_material` (Eqs. 23-24).
    Loss(Part),
    /// A sidewall dashpot constant (direction 0 radial, 1 tangential, 2 axial): a linear
    /// factor of that direction's share of the viscous damping matrix `C` (Section 3.3).
    Dashpot(usize),
    /// The air's bulk modulus `K`: `M_f = (1/K) int N^T N dV` (the Helmholtz equation
    /// `(1/K) p'' - div((1/rho) grad p) = 0`, `element::acoustic_hex8`).
    AirBulkModulus,
    /// The air's density `rho`: `K_f = (1/rho) int grad N^T grad N dV`.
    AirDensity,
    /// The air's loss factor: the hysteretic `eta_f K_f`.
    AirLoss,
}

/// A part whose mass or hysteretic stiffness a parameter scales.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Part {
    /// The treadband ring's shell elements.
    Ring,
    /// The wheel's shell elements.
    Wheel,
    /// The sidewall's lumped masses on the ring edges and the bead seats.
    SidewallLumped,
}

/// A physical parameter of the study.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ParameterDef {
    /// Config key (as `--set`).
    pub key: &'static str,
    /// Symbol in the paper.
    pub symbol: &'static str,
    /// Unit.
    pub unit: &'static str,
    /// How it enters the matrices.
    pub enters: Enters,
    /// Needs the wheel.
    pub wheel: bool,
    /// Needs the cavity.
    pub cavity: bool,
}

const fn p(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    enters: Enters,
) -> ParameterDef {
    ParameterDef {
        key,
        symbol,
        unit,
        enters,
        wheel: false,
        cavity: false,
    }
}

const fn wheel(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    enters: Enters,
) -> ParameterDef {
    ParameterDef {
        wheel: true,
        ..p(key, symbol, unit, enters)
    }
}

const fn air(
    key: &'static str,
    symbol: &'static str,
    unit: &'static str,
    enters: Enters,
) -> ParameterDef {
    ParameterDef {
        cavity: true,
        ..p(key, symbol, unit, enters)
    }
}

/// Every physical parameter (the default of `--params`).
pub const PARAMETERS: [ParameterDef; 23] = [
    p("treadband.storage_modulus", "E'", "Pa", Enters::Prestate),
    p(
        "treadband.loss_factor",
        "eta",
        "-",
        Enters::Loss(Part::Ring),
    ),
    p("treadband.poisson_ratio", "nu", "-", Enters::Prestate),
    p(
        "treadband.density",
        "rho",
        "kg/m3",
        Enters::Mass(Part::Ring),
    ),
    p("treadband.thickness", "h", "m", Enters::Geometry),
    p("treadband.width", "b", "m", Enters::Geometry),
    p("tyre.inflation_pressure", "p", "Pa", Enters::Prestate),
    p("sidewall.radial_stiffness", "k_3", "N/m3", Enters::Prestate),
    p(
        "sidewall.tangential_stiffness",
        "k_theta",
        "N/m3",
        Enters::Prestate,
    ),
    p("sidewall.axial_stiffness", "k_a", "N/m3", Enters::Prestate),
    p(
        "sidewall.radial_damping",
        "c_3",
        "N s/m3",
        Enters::Dashpot(0),
    ),
    p(
        "sidewall.tangential_damping",
        "c_theta",
        "N s/m3",
        Enters::Dashpot(1),
    ),
    p(
        "sidewall.axial_damping",
        "c_a",
        "N s/m3",
        Enters::Dashpot(2),
    ),
    p(
        "sidewall.mass",
        "m_sw",
        "kg",
        Enters::Mass(Part::SidewallLumped),
    ),
    p(
        "prestress.axial_edge_tension",
        "N_yy",
        "N/m",
        Enters::Prestate,
    ),
    wheel("wheel.rim.thickness", "t_rim", "m", Enters::Geometry),
    wheel("wheel.disk.thickness", "t_disk", "m", Enters::Geometry),
    wheel("wheel.youngs_modulus", "E_steel", "Pa", Enters::Prestate),
    wheel(
        "wheel.density",
        "rho_steel",
        "kg/m3",
        Enters::Mass(Part::Wheel),
    ),
    air("cavity.bulk_modulus", "K_air", "Pa", Enters::AirBulkModulus),
    air("cavity.density", "rho_air", "kg/m3", Enters::AirDensity),
    // damping of the rim steel and of the air: zero in the paper's model, so a relative
    // perturbation of them is none; listed for configs that give them
    wheel(
        "wheel.loss_factor",
        "eta_steel",
        "-",
        Enters::Loss(Part::Wheel),
    ),
    air("cavity.loss_factor", "eta_air", "-", Enters::AirLoss),
];

/// How the matrix derivatives `dA`, `dB` (and the damping matrices' with `damped`) of an
/// eigenvalue-derivative column were obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MatrixDerivative {
    /// Central differences of the block matrices of the model rebuilt and re-inflated at
    /// `p +- dp` ([`Enters::Geometry`]).
    Rebuilt,
    /// Central differences of the block matrices of the structure rebuilt and re-inflated at
    /// `p +- dp` on the nominal geometry, the nominal cavity blocks kept ([`Enters::Prestate`];
    /// a mass, loss or dashpot parameter of a spinning tyre or of the membrane sidewall).
    Reinflated,
    /// The nominal sector model with the parameter changed in its own data (the sidewall
    /// springs' constants, the follower pressure, the edge loads of `N_yy`; each a linear
    /// factor of it), re-inflated at `p +- dp`; only the tangent changes. No rebuild (the
    /// cyclic path with the nonlinear prestate and the spring sidewall; else
    /// [`MatrixDerivative::Reinflated`]).
    ReinflatedInPlace,
    /// The nominal block matrices with the one part's contribution the parameter is a linear
    /// factor of scaled by `1 +- dp/p` (or the air's by `1/(1 +- dp/p)`): exact, no rebuild.
    Scaled,
    /// The undamped `A`, `B` do not depend on it (a dashpot without `damped`): `df/dp = 0`.
    Zero,
    /// Not an eigenvalue derivative (whole analyses).
    None,
}

/// How a derivative was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Eigenvalue derivatives with central differences of the assembled matrices.
    Eigen,
    /// Central differences of whole analyses.
    Whole,
}

/// Which methods to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MethodChoice {
    /// Eigenvalue derivatives, whole analyses for the prestate-only parameters.
    #[default]
    Auto,
    /// Whole analyses for every parameter.
    Whole,
}

/// Options of [`sensitivity_analysis`] (serde: every field optional, the defaults below).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default)]
pub struct SensitivityOptions {
    /// Variant.
    pub variant: Variant,
    /// Modes up to this frequency (Hz).
    pub f_max_hz: f64,
    /// Config keys; empty = every parameter of [`PARAMETERS`] the variant has.
    pub params: Vec<String>,
    /// Damping ratios too.
    pub damped: bool,
    /// Relative step `dp / p` of the central differences.
    pub relative_step: f64,
    /// Methods.
    pub method: MethodChoice,
    /// Solver path.
    pub solver: SolverChoice,
}

impl Default for SensitivityOptions {
    fn default() -> Self {
        SensitivityOptions {
            variant: Variant::Full,
            f_max_hz: 300.0,
            params: Vec::new(),
            damped: false,
            relative_step: 1e-3,
            method: MethodChoice::Auto,
            solver: SolverChoice::Auto,
        }
    }
}

/// A mode of the table.
#[derive(Debug, Clone, Serialize)]
pub struct SensitivityMode {
    /// Label.
    pub label: String,
    /// Family.
    pub family: ModeFamily,
    /// Circumferential order.
    pub n: usize,
    /// Cross-sectional index.
    pub a: usize,
    /// 1 or 2.
    pub multiplicity: usize,
    /// Natural frequency (Hz).
    pub frequency_hz: f64,
    /// Damping ratio (`damped`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
}

/// A parameter of the table.
#[derive(Debug, Clone, Serialize)]
pub struct SensitivityParameter {
    /// Config key.
    pub key: String,
    /// Symbol.
    pub symbol: String,
    /// Unit.
    pub unit: String,
    /// Nominal value.
    pub nominal: f64,
    /// Step of the central differences.
    pub step: f64,
    /// Method used.
    pub method: Method,
    /// How the matrix derivatives of an eigenvalue derivative were obtained (`none` for
    /// whole analyses).
    pub matrices: MatrixDerivative,
    /// Seconds spent on it.
    pub time_s: f64,
    /// Of them, the seconds spent rebuilding the two perturbed designs: their block matrices
    /// (meshes, cavity, prestate, harmonic assembly; eigenvalue derivatives) or their whole
    /// analyses.
    pub rebuild_s: f64,
}

/// `tyrering sensitivity` output.
#[derive(Debug, Clone, Serialize)]
pub struct SensitivityReport {
    /// Variant.
    pub variant: String,
    /// The modes (rows).
    pub modes: Vec<SensitivityMode>,
    /// The parameters (columns).
    pub parameters: Vec<SensitivityParameter>,
    /// `(p / f) df/dp`, `[mode][parameter]`; `None` where a whole analysis lost the mode.
    pub frequency: Vec<Vec<Option<f64>>>,
    /// `(p / zeta) dzeta/dp` (`damped`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping: Option<Vec<Vec<Option<f64>>>>,
    /// Wall-clock seconds.
    pub timing_s: f64,
    /// Of them, the nominal design's: its system, modes and exact eigenvectors.
    pub nominal_s: f64,
}

/// A parameter's nominal value in a (pinned) config: the value of the TOML key.
pub fn nominal_value(config: &Config, key: &str) -> Result<f64> {
    let v = toml::Value::try_from(config)
        .map_err(|e| Error::Solve(format!("config serialization: {e}")))?;
    let mut cur = &v;
    for k in key.split('.') {
        cur = cur.get(k).ok_or_else(|| {
            Error::Input(format!(
                "--params {key}: no such config key; use keys as `--set` takes them, e.g. treadband.storage_modulus"
            ))
        })?;
    }
    match cur {
        toml::Value::Float(x) => Ok(*x),
        toml::Value::Integer(i) => Ok(*i as f64),
        _ => Err(Error::Input(format!(
            "--params {key}: the key is not a number"
        ))),
    }
}

/// The nominal design with the sidewall constants pinned (module docs).
pub fn pinned(config: &Config) -> Result<Config> {
    let s = config.sidewall_parameters()?;
    let mut c = config.clone();
    // the mass outside the treadband at its value (given, from `tyre.mass`, or the
    // construction estimate): `sidewall.mass` is then a key to perturb; the beads' share and
    // the ring-edge fraction follow the same estimate as before, so the design is unchanged
    c.sidewall.mass = Some(config.sidewall_mass_total().0);
    c.sidewall.radial_stiffness = Some(s.radial_stiffness);
    c.sidewall.tangential_stiffness = Some(s.tangential_stiffness);
    c.sidewall.axial_stiffness = Some(s.axial_stiffness);
    c.sidewall.radial_damping = Some(s.radial_damping);
    c.sidewall.tangential_damping = Some(s.tangential_damping);
    c.sidewall.axial_damping = Some(s.axial_damping);
    Ok(c)
}

/// The pinned config with `key` at `value` (validated as `--set`).
fn config_at(base: &Config, key: &str, value: f64) -> Result<Config> {
    let mut b = base.clone();
    if key == "prestress.axial_edge_tension" {
        b.prestress.axial_edge_tension = Some(base.axial_edge_tension());
    }
    let mut c = Config::from_toml_str(
        &b.to_toml_string(),
        "<sensitivity base>",
        &[format!("{key}={value:?}")],
    )?;
    c.solver = base.solver;
    Ok(c)
}

/// Projects block matrices on a nominal block's structural basis `V` and acoustic modes
/// `Phi_f` (the projection of `analysis::system`, with the acoustic mass and stiffness
/// projected in full since `Phi_f` is M_f-orthonormal only for the nominal design).
pub fn project_on(block: &SystemBlock, m: &SystemMatrices) -> ReducedModel {
    let v = &block.basis;
    let ms = v.ncols();
    let mf = block.acoustic.as_ref().map_or(0, |a| a.size());
    let n = ms + mf;
    let mut mr = Mat::<f64>::zeros(n, n);
    let mut kr = Mat::<f64>::zeros(n, n);
    let mut cr = Mat::<f64>::zeros(n, n);
    let mut hr = Mat::<f64>::zeros(n, n);
    mr.get_mut(0..ms, 0..ms)
        .copy_from(sparse_gram(m.mass.as_ref(), v.as_ref(), v.as_ref()));
    kr.get_mut(0..ms, 0..ms)
        .copy_from(sparse_gram(m.tangent.as_ref(), v.as_ref(), v.as_ref()));
    cr.get_mut(0..ms, 0..ms)
        .copy_from(sparse_gram(m.damping.as_ref(), v.as_ref(), v.as_ref()));
    hr.get_mut(0..ms, 0..ms)
        .copy_from(sparse_gram(m.hysteretic.as_ref(), v.as_ref(), v.as_ref()));
    if let (Some(cav), Some(ac)) = (&m.cavity, &block.acoustic) {
        let phi = &ac.shapes;
        let s_r = v.transpose() * spmm(&cav.coupling, phi);
        let kf = sparse_gram(cav.stiffness.as_ref(), phi.as_ref(), phi.as_ref());
        let mf_r = sparse_gram(cav.mass.as_ref(), phi.as_ref(), phi.as_ref());
        for i in 0..ms {
            for k in 0..mf {
                kr[(i, ms + k)] = -s_r[(i, k)];
                mr[(ms + k, i)] = s_r[(i, k)];
            }
        }
        for k in 0..mf {
            for l in 0..mf {
                mr[(ms + k, ms + l)] = mf_r[(k, l)];
                kr[(ms + k, ms + l)] = kf[(k, l)];
                hr[(ms + k, ms + l)] = cav.loss_factor * kf[(k, l)];
            }
        }
    }
    ReducedModel {
        mass: mr,
        stiffness: kr,
        viscous: cr,
        hysteretic: hr,
    }
}

/// The nominal state the derivatives need: the system, its modes, and per block the left
/// eigenvectors.
struct Nominal {
    system: TyreSystem,
    set: ModeSet,
    /// Members of each table entry: (block, reduced right vectors, eigenvalue, complex
    /// eigenvalue of the matched complex mode).
    members: Vec<EntryModes>,
}

struct EntryModes {
    block: usize,
    /// Exact right eigenvectors (block u-p vectors).
    x: Mat<f64>,
    /// Exact left eigenvectors.
    y: Mat<f64>,
    /// `Y^T B X`.
    ybx: Mat<f64>,
    /// Exact eigenvalue.
    lambda: f64,
    /// The exact damped eigenpair (`damped`).
    damped: Option<DampedPair>,
}

fn entry_modes(system: &TyreSystem, solved: &super::modes::SolvedModes) -> Result<Vec<EntryModes>> {
    let entries = super::modes::group_modes(&solved.rows, 1e-4);
    use rayon::prelude::*;
    entries
        .par_iter()
        .map(|e| {
            let r = e.index - 1..e.index - 1 + e.multiplicity;
            let members = &solved.modes[r.clone()];
            let len = members[0].q.len();
            let q = Mat::<f64>::from_fn(len, members.len(), |i, j| members[j].q[i]);
            let w = std::f64::consts::TAU * e.frequency_hz;
            let block = members[0].block;
            let (x, y, lambda) = refine(system, block, &q, w * w)?;
            let (_, bx) = apply_pencil(&system.blocks[block].matrices, &x);
            let damped = match solved.complex[r].iter().flatten().next() {
                Some(c) => Some(refine_damped(
                    &system.blocks[block].matrices,
                    c.eigenvalue,
                    &x,
                    &y,
                )?),
                None => None,
            };
            Ok(EntryModes {
                block,
                ybx: left_product(&y, &bx),
                x,
                y,
                lambda,
                damped,
            })
        })
        .collect()
}

/// The sensitivity table of `config` (module docs).
pub fn sensitivity_analysis(
    config: &Config,
    options: &SensitivityOptions,
) -> Result<SensitivityReport> {
    let t0 = Instant::now();
    if !(options.f_max_hz.is_finite() && options.f_max_hz > 0.0) {
        return Err(Error::Input(format!(
            "--f-max {}: give a positive frequency in Hz",
            options.f_max_hz
        )));
    }
    if !(options.relative_step > 0.0 && options.relative_step < 0.1) {
        return Err(Error::Input(format!(
            "--step {}: the relative step of the central differences is in (0, 0.1)",
            options.relative_step
        )));
    }
    let mut base = pinned(config)?;
    base.solver = options.solver;
    let variant = options.variant;
    // the parameters, checked before any analysis
    let defs: Vec<ParameterDef> = if options.params.is_empty() {
        PARAMETERS
            .iter()
            .filter(|d| (!d.wheel || variant.has_wheel()) && (!d.cavity || variant.has_cavity()))
            .copied()
            .collect()
    } else {
        options
            .params
            .iter()
            .map(|k| {
                let known = PARAMETERS.iter().find(|d| d.key == k.as_str());
                match known {
                    Some(d) if d.wheel && !variant.has_wheel() => Err(Error::Input(format!(
                        "--params {k}: the {} variant has no flexible wheel",
                        variant.name()
                    ))),
                    Some(d) if d.cavity && !variant.has_cavity() => Err(Error::Input(format!(
                        "--params {k}: the {} variant has no cavity",
                        variant.name()
                    ))),
                    Some(d) => Ok(*d),
                    None => Err(Error::Input(format!(
                        "--params {k}: not a physical parameter of the table; use one of {}",
                        PARAMETERS
                            .iter()
                            .map(|d| d.key)
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))),
                }
            })
            .collect::<Result<_>>()?
    };
    let mut plan = Vec::new();
    for d in &defs {
        let nominal = if d.key == "prestress.axial_edge_tension" {
            base.axial_edge_tension()
        } else {
            nominal_value(&base, d.key)?
        };
        let step = options.relative_step * nominal.abs();
        if step == 0.0 {
            // a parameter at zero (an undamped part): no relative perturbation
            continue;
        }
        // both perturbed designs must be valid
        config_at(&base, d.key, nominal + step)?;
        config_at(&base, d.key, nominal - step)?;
        let (method, matrices) = if options.method == MethodChoice::Whole {
            (Method::Whole, MatrixDerivative::None)
        } else {
            (Method::Eigen, matrix_derivative(d, &base, options.damped))
        };
        plan.push((*d, nominal, step, method, matrices));
    }
    // the nominal design: enough modes to pass f_max
    let mut count = 40;
    let (system, set, solved) = loop {
        let system = TyreSystem::build(
            &base,
            variant,
            &SystemOptions {
                structural_modes: count,
                solver: Some(options.solver),
                ..Default::default()
            },
        )?;
        // one solve of the nominal modes serves the tracking set and the exact vectors
        let solved = super::modes::solve_modes(&system, count, options.damped)?;
        let set = tracking::mode_set_of(&system, &solved);
        let top = set.entries.last().map_or(0.0, |e| e.frequency_hz);
        if top > options.f_max_hz || count >= 320 {
            break (system, set, solved);
        }
        count *= 2;
    };
    let members = entry_modes(&system, &solved)?;
    drop(solved);
    let nominal_s = t0.elapsed().as_secs_f64();
    let keep: Vec<usize> = (0..set.entries.len())
        .filter(|&i| set.entries[i].frequency_hz <= options.f_max_hz)
        .collect();
    let nominal = Nominal {
        set: ModeSet {
            entries: keep.iter().map(|&i| set.entries[i].clone()).collect(),
            shapes: keep.iter().map(|&i| set.shapes[i].clone()).collect(),
            blocks: keep.iter().map(|&i| set.blocks[i]).collect(),
        },
        members: members
            .into_iter()
            .enumerate()
            .filter(|(i, _)| keep.contains(i))
            .map(|(_, m)| m)
            .collect(),
        system,
    };
    let bar = crate::progress::stage_with_length("parameters", plan.len() as u64);
    let mut columns = Vec::new();
    let mut params = Vec::new();
    // the nominal parts' block matrices the scaled derivatives need, built on first use
    let mut parts = PartBlocks::default();
    for (d, value, step, method, matrices) in &plan {
        // `--solver auto` on a model that is not periodic took the 3-D path
        let matrices = &match (*matrices, nominal.system.cyclic.is_some()) {
            (MatrixDerivative::ReinflatedInPlace, false) => MatrixDerivative::Reinflated,
            (m, _) => m,
        };
        let t = Instant::now();
        let plus = config_at(&base, d.key, value + step)?;
        let minus = config_at(&base, d.key, value - step)?;
        let ((freq, damp), rebuild_s) = match method {
            Method::Eigen => {
                let t_rebuild = Instant::now();
                let relative = step / value;
                let perturbed = match matrices {
                    MatrixDerivative::Zero => None,
                    MatrixDerivative::Scaled => Some((
                        scaled_blocks(&nominal.system, &mut parts, d.enters, relative)?,
                        scaled_blocks(&nominal.system, &mut parts, d.enters, -relative)?,
                    )),
                    MatrixDerivative::Rebuilt | MatrixDerivative::None => {
                        let (mp, mm) = rayon::join(
                            || block_matrices(&plus, &nominal.system),
                            || block_matrices(&minus, &nominal.system),
                        );
                        Some((mp?, mm?))
                    }
                    MatrixDerivative::ReinflatedInPlace => {
                        let change = in_place_change(d.key, &base).ok_or_else(|| {
                            Error::Solve(format!("internal: {} has no in-place change", d.key))
                        })?;
                        let sector = parts.model(&nominal.system);
                        let (mp, mm) = rayon::join(
                            || {
                                reinflated_in_place(
                                    &nominal.system,
                                    sector,
                                    change,
                                    &base,
                                    relative,
                                )
                            },
                            || {
                                reinflated_in_place(
                                    &nominal.system,
                                    sector,
                                    change,
                                    &base,
                                    -relative,
                                )
                            },
                        );
                        Some((mp?, mm?))
                    }
                    MatrixDerivative::Reinflated => {
                        let (mp, mm) = rayon::join(
                            || block_matrices_on_nominal_geometry(&plus, &nominal.system),
                            || block_matrices_on_nominal_geometry(&minus, &nominal.system),
                        );
                        Some((mp?, mm?))
                    }
                };
                let rebuild_s = t_rebuild.elapsed().as_secs_f64();
                match perturbed {
                    None => (
                        (
                            vec![Some(0.0); nominal.members.len()],
                            vec![None; nominal.members.len()],
                        ),
                        rebuild_s,
                    ),
                    Some((mp, mm)) => (
                        eigen_column(&nominal, &mp, &mm, *step, options.damped)?,
                        rebuild_s,
                    ),
                }
            }
            Method::Whole => whole_column(&nominal, &plus, &minus, *step, count, options)?,
        };
        // normalize: (p / f) df/dp and (p / zeta) dzeta/dp
        let freq: Vec<Option<f64>> = freq
            .iter()
            .zip(&nominal.set.entries)
            .map(|(df, e)| df.map(|df| value * df / e.frequency_hz))
            .collect();
        let damp: Vec<Option<f64>> = damp
            .iter()
            .zip(&nominal.set.entries)
            .map(|(dz, e)| match (dz, e.damping_ratio) {
                (Some(dz), Some(z)) if z != 0.0 => Some(value * dz / z),
                _ => None,
            })
            .collect();
        columns.push((freq, damp));
        params.push(SensitivityParameter {
            key: d.key.to_string(),
            symbol: d.symbol.to_string(),
            unit: d.unit.to_string(),
            nominal: *value,
            step: *step,
            method: *method,
            matrices: *matrices,
            time_s: t.elapsed().as_secs_f64(),
            rebuild_s,
        });
        bar.inc(1);
    }
    drop(bar);
    let rows = nominal.set.entries.len();
    let frequency: Vec<Vec<Option<f64>>> = (0..rows)
        .map(|i| columns.iter().map(|c| c.0[i]).collect())
        .collect();
    let damping = options.damped.then(|| {
        (0..rows)
            .map(|i| columns.iter().map(|c| c.1[i]).collect())
            .collect()
    });
    Ok(SensitivityReport {
        variant: variant.name().to_string(),
        modes: nominal
            .set
            .entries
            .iter()
            .map(|e| SensitivityMode {
                label: e.label.clone(),
                family: e.family,
                n: e.n,
                a: e.a,
                multiplicity: e.multiplicity,
                frequency_hz: e.frequency_hz,
                damping_ratio: e.damping_ratio,
            })
            .collect(),
        parameters: params,
        frequency,
        damping,
        timing_s: t0.elapsed().as_secs_f64(),
        nominal_s,
    })
}

type Column = (Vec<Option<f64>>, Vec<Option<f64>>);

/// A column and the seconds spent rebuilding the perturbed designs (their block matrices, or
/// their whole analyses).
type TimedColumn = (Column, f64);

/// `df/dp` and `dzeta/dp` of every nominal mode by eigenvalue derivatives (module docs), from
/// the block matrices at `p + dp` (`mp`) and `p - dp` (`mm`).
fn eigen_column(
    nominal: &Nominal,
    mp: &[SystemMatrices],
    mm: &[SystemMatrices],
    step: f64,
    damped: bool,
) -> Result<Column> {
    use rayon::prelude::*;
    let scale = 1.0 / (2.0 * step);
    let columns: Vec<Result<(Option<f64>, Option<f64>)>> = nominal
        .members
        .par_iter()
        .map(|m| {
            let (ap, bp) = apply_pencil(&mp[m.block], &m.x);
            let (am, bm) = apply_pencil(&mm[m.block], &m.x);
            let g = (&ap - &am) * scale - (&bp - &bm) * (scale * m.lambda);
            let d = m.x.ncols();
            let r = m.ybx.partial_piv_lu().solve(left_product(&m.y, &g));
            let dl = (0..d).map(|i| r[(i, i)]).sum::<f64>() / d as f64;
            let f = m.lambda.sqrt() / std::f64::consts::TAU;
            let df = dl / (8.0 * std::f64::consts::PI.powi(2) * f);
            let dz = match (&m.damped, damped) {
                (Some(pair), true) => {
                    // ds = -trace((Y^T T'(s) X)^-1 Y^T dT(s) X) / d (module docs)
                    let tp = apply_quadratic(&mp[m.block], pair.s, &pair.x);
                    let tm = apply_quadratic(&mm[m.block], pair.s, &pair.x);
                    let dt = (&tp - &tm) * faer::Scale(c64::new(scale, 0.0));
                    let g = pair.y.transpose() * &dt;
                    let r = pair.slope.partial_piv_lu().solve(&g);
                    let mut trace = c64::new(0.0, 0.0);
                    for i in 0..d {
                        trace += r[(i, i)];
                    }
                    let ds = -trace / c64::new(d as f64, 0.0);
                    Some(damping_ratio_derivative(pair.s, ds))
                }
                _ => None,
            };
            Ok((Some(df), dz))
        })
        .collect();
    let mut freq = Vec::new();
    let mut damp = Vec::new();
    for c in columns {
        let (f, z) = c?;
        freq.push(f);
        damp.push(z);
    }
    Ok((freq, damp))
}

/// `df/dp` and `dzeta/dp` of every nominal mode by central differences of whole analyses.
fn whole_column(
    nominal: &Nominal,
    plus: &Config,
    minus: &Config,
    step: f64,
    count: usize,
    options: &SensitivityOptions,
) -> Result<TimedColumn> {
    let run = |c: &Config| -> Result<ModeSet> {
        let system = TyreSystem::build(
            c,
            options.variant,
            &SystemOptions {
                structural_modes: count,
                solver: Some(options.solver),
                ..Default::default()
            },
        )?;
        tracking::mode_set(&system, count, options.damped)
    };
    let t_rebuild = Instant::now();
    let (sp, sm) = rayon::join(|| run(plus), || run(minus));
    let (sp, sm) = (sp?, sm?);
    let rebuild_s = t_rebuild.elapsed().as_secs_f64();
    let tp = tracking::track(&nominal.set, &sp, 0.5);
    let tm = tracking::track(&nominal.set, &sm, 0.5);
    let mut freq = Vec::new();
    let mut damp = Vec::new();
    for (a, b) in tp.iter().zip(&tm) {
        match (a, b) {
            (Some(a), Some(b)) => {
                let (ea, eb) = (&sp.entries[a.entry], &sm.entries[b.entry]);
                freq.push(Some((ea.frequency_hz - eb.frequency_hz) / (2.0 * step)));
                damp.push(match (ea.damping_ratio, eb.damping_ratio) {
                    (Some(x), Some(y)) => Some((x - y) / (2.0 * step)),
                    _ => None,
                });
            }
            _ => {
                freq.push(None);
                damp.push(None);
            }
        }
    }
    Ok(((freq, damp), rebuild_s))
}

impl SensitivityReport {
    /// Every (mode, parameter) pair sorted by `|S|` of the frequency, largest first.
    pub fn ranked(&self) -> Vec<(usize, usize, f64)> {
        let mut v: Vec<(usize, usize, f64)> = self
            .frequency
            .iter()
            .enumerate()
            .flat_map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .filter_map(move |(j, s)| s.map(|s| (i, j, s)))
            })
            .collect();
        v.sort_by(|a, b| b.2.abs().total_cmp(&a.2.abs()));
        v
    }

    /// Long table sorted by influence: one row per mode and parameter.
    pub fn table(&self) -> Table {
        let damped = self.damping.is_some();
        let mut h = vec![
            "mode",
            "label",
            "family",
            "n",
            "a",
            "frequency_hz",
            "parameter",
            "symbol",
            "nominal",
            "method",
            "sensitivity_frequency",
        ];
        if damped {
            h.extend(["damping_ratio", "sensitivity_damping"]);
        }
        let mut t = Table::new(h);
        for (i, j, s) in self.ranked() {
            let m = &self.modes[i];
            let p = &self.parameters[j];
            let mut row = vec![
                (i + 1).to_string(),
                m.label.clone(),
                family_name(m.family),
                m.n.to_string(),
                m.a.to_string(),
                format!("{:.3}", m.frequency_hz),
                p.key.clone(),
                p.symbol.clone(),
                format!("{:e}", p.nominal),
                format!("{:?}", p.method).to_lowercase(),
                format!("{s:.6}"),
            ];
            if let Some(d) = &self.damping {
                row.push(m.damping_ratio.map_or(String::new(), |z| format!("{z:.5}")));
                row.push(d[i][j].map_or(String::new(), |x| format!("{x:.6}")));
            }
            t.push(row);
        }
        t
    }

    /// The heat map: modes (rows) x parameters (columns) of `(p/f) df/dp`.
    pub fn picture(&self) -> crate::post::plot_study::StudyPicture {
        crate::post::plot_study::StudyPicture::HeatMap {
            title: format!(
                "{} model: normalized frequency sensitivities (p/f) df/dp",
                self.variant
            ),
            rows: self
                .modes
                .iter()
                .map(|m| format!("{} {:.1} Hz", m.label, m.frequency_hz))
                .collect(),
            columns: self
                .parameters
                .iter()
                .map(|p| format!("{} ({})", p.symbol, p.key))
                .collect(),
            values: self.frequency.iter().flatten().copied().collect(),
        }
    }

    /// Text for humans: the largest influences and the methods.
    pub fn to_text(&self, top: usize) -> String {
        let mut s = format!(
            "normalized sensitivities (p/f) df/dp of {} modes of the {} model to {} parameters ({:.1} s, nominal design {:.1} s)\n",
            self.modes.len(),
            self.variant,
            self.parameters.len(),
            self.timing_s,
            self.nominal_s
        );
        for p in &self.parameters {
            s.push_str(&format!(
                "  {:<32} {:>10} = {:<12.5e} {}  step {:.3e}  {:.2} s (rebuilds {:.2} s)\n",
                p.key,
                p.symbol,
                p.nominal,
                match (p.method, p.matrices) {
                    (Method::Whole, _) | (_, MatrixDerivative::None) =>
                        "central differences of whole analyses",
                    (_, MatrixDerivative::Rebuilt) =>
                        "eigenvalue derivative, matrices of the rebuilt model",
                    (_, MatrixDerivative::Reinflated) =>
                        "eigenvalue derivative, matrices of the re-inflated structure",
                    (_, MatrixDerivative::ReinflatedInPlace) =>
                        "eigenvalue derivative, tangent of the re-inflated nominal sector",
                    (_, MatrixDerivative::Scaled) =>
                        "eigenvalue derivative, exact scaling of one part's matrix",
                    (_, MatrixDerivative::Zero) =>
                        "eigenvalue derivative, A and B independent of it (zero)",
                },
                p.step,
                p.time_s,
                p.rebuild_s
            ));
        }
        s.push('\n');
        let mut t = self.table();
        t.rows.truncate(top);
        s.push_str(&t.to_text());
        s
    }
}
