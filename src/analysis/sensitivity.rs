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
//! The nominal design pins the sidewall constants to their values (derived from the measured
//! modes, Section 3.3, when the config leaves them out): otherwise a change of the ring's mass
//! `rho h` would also change the derived stiffnesses, and the sensitivity would mix two
//! things. The axial edge tension stays `N_yy = p h_s / 2` (Eq. 28) unless it is the varied
//! parameter, so the pressure's sensitivity includes the tension it causes.

use std::time::Instant;

use faer::linalg::solvers::{Solve, SolveCore};
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMat, Triplet};
use faer::{c64, Conj, Mat};
use serde::{Deserialize, Serialize};

use super::modal::spmm;
use super::study::family_name;
use super::system::{SystemBlock, SystemOptions, TyreSystem};
use super::tracking::{self, ModeSet};
use crate::config::{Config, SolverChoice};
use crate::error::{Error, Result};
use crate::model::cavity::CavityModel;
use crate::model::matrices::{AcousticMatrices, SystemMatrices};
use crate::model::sector::{CyclicOperators, Rows, Side};
use crate::model::structural::StructuralModel;
use crate::model::{prestress, Variant};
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

/// The block matrices of `config` on the nominal system's layout (the same harmonics, or the
/// 3-D block): the model rebuilt and re-inflated, no eigen solve.
pub fn block_matrices(config: &Config, nominal: &TyreSystem) -> Result<Vec<SystemMatrices>> {
    let variant = nominal.variant;
    let structure = StructuralModel::build(config, variant)?;
    let cavity = if variant.has_cavity() {
        Some(CavityModel::build(config, &structure)?)
    } else {
        None
    };
    let acoustic = |c: &CavityModel| AcousticMatrices {
        stiffness: c.stiffness.clone(),
        mass: c.mass.clone(),
        coupling: c.coupling.clone(),
        loss_factor: c.loss_factor,
    };
    let ps = &config.prestress;
    match &nominal.cyclic {
        None => {
            let prestate = prestress::inflate(&structure, ps.enabled, ps.nonlinear, ps.load_steps)?;
            let mass = structure.mass();
            Ok(vec![SystemMatrices::of_model(
                &structure,
                &prestate,
                &mass,
                cavity.as_ref(),
            )])
        }
        Some(nominal_sym) => {
            let pressure_nodes: &[crate::geometry::Vec3] =
                cavity.as_ref().map_or(&[], |c| &c.mesh.nodes);
            let sym =
                crate::solve::cyclic::detect(&structure, pressure_nodes, &[nominal_sym.sectors()])
                    .map_err(|why| Error::Solve(format!("perturbed model not periodic: {why}")))?;
            let sector = structure.sector_model(&sym);
            let cp = crate::solve::cyclic::inflate(
                &structure,
                &sector,
                &sym,
                ps.enabled,
                ps.nonlinear,
                ps.load_steps,
            )?;
            let matrices = SystemMatrices {
                tangent: cp.tangent,
                mass: sector.mass(),
                damping: sector.damping(),
                hysteretic: sector.hysteretic_stiffness(),
                cavity: cavity.as_ref().map(acoustic),
                gyroscopic: sector.gyroscopic(),
            };
            let ops = CyclicOperators::new(&sym, &matrices, cp.rows);
            use rayon::prelude::*;
            Ok(nominal
                .blocks
                .par_iter()
                .map(|b| ops.harmonic(b.harmonic.expect("cyclic blocks have a harmonic")))
                .collect())
        }
    }
}

/// The block matrices of `config` on the nominal system's layout for a parameter that leaves
/// the geometry and the air as they are ([`Enters::Prestate`]): the structure rebuilt and
/// re-inflated (the inflated state and its tangent do change), the nominal cyclic symmetry
/// (it depends on the meshes only) and the nominal blocks' cavity matrices (`K_f`, `M_f`, `S`
/// depend on the cavity mesh, the air and the wetted shells' geometry only) kept.
pub fn block_matrices_on_nominal_geometry(
    config: &Config,
    nominal: &TyreSystem,
) -> Result<Vec<SystemMatrices>> {
    let structure = StructuralModel::build(config, nominal.variant)?;
    let ps = &config.prestress;
    match &nominal.cyclic {
        None => {
            let prestate = prestress::inflate(&structure, ps.enabled, ps.nonlinear, ps.load_steps)?;
            let mass = structure.mass();
            Ok(vec![SystemMatrices::of_model(
                &structure,
                &prestate,
                &mass,
                nominal.cavity.as_ref(),
            )])
        }
        Some(sym) => {
            let sector = structure.sector_model(sym);
            let cp = crate::solve::cyclic::inflate(
                &structure,
                &sector,
                sym,
                ps.enabled,
                ps.nonlinear,
                ps.load_steps,
            )?;
            let matrices = SystemMatrices {
                tangent: cp.tangent,
                mass: sector.mass(),
                damping: sector.damping(),
                hysteretic: sector.hysteretic_stiffness(),
                cavity: None,
                gyroscopic: sector.gyroscopic(),
            };
            let ops = CyclicOperators::new(sym, &matrices, cp.rows);
            use rayon::prelude::*;
            Ok(nominal
                .blocks
                .par_iter()
                .map(|b| {
                    let mut m = ops.harmonic(b.harmonic.expect("cyclic blocks have a harmonic"));
                    m.cavity = b.matrices.cavity.clone();
                    m
                })
                .collect())
        }
    }
}

/// How the matrix derivatives of parameter `def` are obtained on the nominal design `base`
/// ([`Enters`], [`MatrixDerivative`]). The exact scalings need the tyre at rest (the spin's
/// centrifugal load and gyroscopic matrix are proportional to the mass and change the inflated
/// state) and the spring sidewall (the membrane sidewall's own mass and loss come from the
/// sidewall keys too); otherwise the structure is rebuilt and re-inflated.
fn matrix_derivative(def: &ParameterDef, base: &Config, damped: bool) -> MatrixDerivative {
    let linear_parts = base.tyre.rotation_speed == 0.0
        && base.sidewall.model == crate::config::SidewallModel::Springs;
    let in_place = base.sidewall.model == crate::config::SidewallModel::Springs
        && base.prestress.enabled
        && base.prestress.nonlinear
        && base.solver != SolverChoice::ThreeD
        && in_place_change(def.key, base).is_some();
    match def.enters {
        Enters::Geometry => MatrixDerivative::Rebuilt,
        Enters::Prestate if in_place => MatrixDerivative::ReinflatedInPlace,
        Enters::Prestate => MatrixDerivative::Reinflated,
        // the beads' mass given apart: the lumped masses are no longer proportional to the total
        Enters::Mass(Part::SidewallLumped) if base.sidewall.bead_mass.is_some() => {
            MatrixDerivative::Reinflated
        }
        // without damping the loss factors and dashpots enter neither A nor B
        Enters::Dashpot(_) | Enters::Loss(_) | Enters::AirLoss if !damped => MatrixDerivative::Zero,
        Enters::Mass(_) | Enters::Loss(_) | Enters::Dashpot(_) if linear_parts => {
            MatrixDerivative::Scaled
        }
        Enters::Mass(_) | Enters::Loss(_) | Enters::Dashpot(_) => MatrixDerivative::Reinflated,
        Enters::AirBulkModulus | Enters::AirDensity | Enters::AirLoss => MatrixDerivative::Scaled,
    }
}

/// A prestate parameter that is a linear factor of some of the structural model's own data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum InPlace {
    /// One direction of every sidewall spring: `k_dir` times the link's tributary area
    /// (Section 3.3).
    Spring(usize),
    /// The follower pressure, and with it the edge loads of `N_yy = p h_s / 2` (Eq. 28) when
    /// the config does not give `N_yy`.
    Pressure { with_edge_tension: bool },
    /// The edge loads `N_yy` times each edge node's tributary length (Eq. 28).
    EdgeTension,
}

fn in_place_change(key: &str, base: &Config) -> Option<InPlace> {
    match key {
        "sidewall.radial_stiffness" => Some(InPlace::Spring(0)),
        "sidewall.tangential_stiffness" => Some(InPlace::Spring(1)),
        "sidewall.axial_stiffness" => Some(InPlace::Spring(2)),
        "tyre.inflation_pressure" => Some(InPlace::Pressure {
            with_edge_tension: base.prestress.axial_edge_tension.is_none(),
        }),
        "prestress.axial_edge_tension" => Some(InPlace::EdgeTension),
        _ => None,
    }
}

/// The block matrices at `p (1 + relative)` of a [`MatrixDerivative::ReinflatedInPlace`]
/// parameter: the nominal sector model with the change, re-inflated on the `n = 0` harmonic,
/// the tangent's harmonic blocks; the mass, damping, hysteretic and cavity blocks are the
/// nominal ones (none of them depends on the springs' stiffness or on the loads).
fn reinflated_in_place(
    system: &TyreSystem,
    sector: &StructuralModel,
    change: InPlace,
    base: &Config,
    relative: f64,
) -> Result<Vec<SystemMatrices>> {
    let sym = system.cyclic.as_ref().ok_or_else(|| {
        Error::Solve("internal: an in-place re-inflation needs the cyclic path".into())
    })?;
    let factor = 1.0 + relative;
    let mut model = sector.clone();
    let scale_edge_loads = |m: &mut StructuralModel| {
        for f in &mut m.edge_loads {
            *f *= factor;
        }
    };
    match change {
        InPlace::Spring(direction) => {
            let scale = |c: &mut crate::element::spring::DirectionalConstants| match direction {
                0 => c.radial *= factor,
                1 => c.tangential *= factor,
                _ => c.axial *= factor,
            };
            for link in &mut model.links {
                scale(&mut link.stiffness);
            }
            scale(&mut model.sidewall.stiffness);
        }
        InPlace::Pressure { with_edge_tension } => {
            model.pressure *= factor;
            if with_edge_tension {
                scale_edge_loads(&mut model);
            }
        }
        InPlace::EdgeTension => scale_edge_loads(&mut model),
    }
    let ps = &base.prestress;
    let cp = crate::solve::cyclic::inflate(
        &system.structure,
        &model,
        sym,
        ps.enabled,
        ps.nonlinear,
        ps.load_steps,
    )?;
    let tangent = sym.circulant_blocks(&cp.tangent, Side::Structural, Side::Structural, cp.rows);
    use rayon::prelude::*;
    Ok(system
        .blocks
        .par_iter()
        .map(|b| {
            let mut m = b.matrices.clone();
            m.tangent = tangent.harmonic(b.harmonic.expect("cyclic blocks have a harmonic"));
            m
        })
        .collect())
}

/// A part's matrix: its mass or its hysteretic stiffness.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PartMatrix {
    Mass(Part),
    Loss(Part),
    /// One direction's share of the sidewall dashpots' damping matrix.
    Dashpot(usize),
}

/// The nominal parts' matrices in each nominal block (harmonic real forms on the cyclic path),
/// built on first use: the nominal structure's sector model with only that part's elements
/// (or only the lumped masses) assembled.
#[derive(Default)]
struct PartBlocks {
    model: Option<StructuralModel>,
    built: Vec<(PartMatrix, Vec<SparseColMat<usize, f64>>)>,
}

impl PartBlocks {
    /// The nominal structure's sector model (the cyclic path) or the structure (3-D).
    fn model(&mut self, system: &TyreSystem) -> &StructuralModel {
        self.model.get_or_insert_with(|| match &system.cyclic {
            Some(sym) => system.structure.sector_model(sym),
            None => system.structure.clone(),
        })
    }

    fn get(&mut self, system: &TyreSystem, which: PartMatrix) -> &[SparseColMat<usize, f64>] {
        if let Some(i) = self.built.iter().position(|(w, _)| *w == which) {
            return &self.built[i].1;
        }
        let mut model = self.model(system).clone();
        let part = match which {
            PartMatrix::Mass(part) | PartMatrix::Loss(part) => part,
            PartMatrix::Dashpot(_) => Part::SidewallLumped,
        };
        match part {
            Part::Ring => model.parts.retain(|p| p.name == "ring"),
            Part::Wheel => model.parts.retain(|p| p.name == "wheel"),
            Part::SidewallLumped => model.parts.clear(),
        }
        if part != Part::SidewallLumped {
            model.lumped_masses.clear();
        }
        let a = match which {
            PartMatrix::Mass(_) => model.mass(),
            PartMatrix::Loss(_) => model.hysteretic_stiffness(),
            PartMatrix::Dashpot(direction) => {
                // only this direction's dashpots (the damping matrix is linear in them)
                for link in &mut model.links {
                    let c = &mut link.damping;
                    for (k, v) in [&mut c.radial, &mut c.tangential, &mut c.axial]
                        .into_iter()
                        .enumerate()
                    {
                        if k != direction {
                            *v = 0.0;
                        }
                    }
                }
                model.damping()
            }
        };
        let blocks = match &system.cyclic {
            None => vec![a],
            Some(sym) => {
                let circulant =
                    sym.circulant_blocks(&a, Side::Structural, Side::Structural, Rows::Sector);
                system
                    .blocks
                    .iter()
                    .map(|b| circulant.harmonic(b.harmonic.expect("cyclic blocks have a harmonic")))
                    .collect()
            }
        };
        self.built.push((which, blocks));
        &self.built[self.built.len() - 1].1
    }
}

/// `a + factor b`.
fn add_scaled(
    a: &SparseColMat<usize, f64>,
    b: &SparseColMat<usize, f64>,
    factor: f64,
) -> Result<SparseColMat<usize, f64>> {
    let mut b = b.clone();
    for v in b.val_mut() {
        *v *= factor;
    }
    faer::sparse::ops::add(a.as_ref(), b.as_ref())
        .map_err(|e| Error::Solve(format!("sparse add: {e:?}")))
}

/// The nominal block matrices at `p (1 + relative)` for a parameter that is a linear factor of
/// one part's matrix ([`MatrixDerivative::Scaled`]): `M + relative M_part`, `H + relative
/// H_part`, the air's `M_f / (1 + relative)` (bulk modulus), `K_f / (1 + relative)` (density)
/// or `eta_f (1 + relative)`. Exact, so their central differences are the exact derivatives
/// (up to `O(dp^2)` for the air's `1/p`).
fn scaled_blocks(
    nominal: &Nominal,
    parts: &mut PartBlocks,
    enters: Enters,
    relative: f64,
) -> Result<Vec<SystemMatrices>> {
    let system = &nominal.system;
    let blocks = &system.blocks;
    let scale_air = |f: &dyn Fn(&mut AcousticMatrices)| -> Result<Vec<SystemMatrices>> {
        blocks
            .iter()
            .map(|b| {
                let mut m = b.matrices.clone();
                let cavity = m.cavity.as_mut().ok_or_else(|| {
                    Error::Solve("an air parameter on a block without the cavity".into())
                })?;
                f(cavity);
                Ok(m)
            })
            .collect()
    };
    let inverse = 1.0 / (1.0 + relative);
    match enters {
        Enters::Mass(part) => {
            let pm = parts.get(system, PartMatrix::Mass(part));
            blocks
                .iter()
                .zip(pm)
                .map(|(b, m_part)| {
                    let mut m = b.matrices.clone();
                    m.mass = add_scaled(&b.matrices.mass, m_part, relative)?;
                    Ok(m)
                })
                .collect()
        }
        Enters::Loss(part) => {
            let hm = parts.get(system, PartMatrix::Loss(part));
            blocks
                .iter()
                .zip(hm)
                .map(|(b, h_part)| {
                    let mut m = b.matrices.clone();
                    m.hysteretic = add_scaled(&b.matrices.hysteretic, h_part, relative)?;
                    Ok(m)
                })
                .collect()
        }
        Enters::Dashpot(direction) => {
            let cm = parts.get(system, PartMatrix::Dashpot(direction));
            blocks
                .iter()
                .zip(cm)
                .map(|(b, c_part)| {
                    let mut m = b.matrices.clone();
                    m.damping = add_scaled(&b.matrices.damping, c_part, relative)?;
                    Ok(m)
                })
                .collect()
        }
        Enters::AirBulkModulus => scale_air(&|c| {
            for v in c.mass.val_mut() {
                *v *= inverse;
            }
        }),
        Enters::AirDensity => scale_air(&|c| {
            for v in c.stiffness.val_mut() {
                *v *= inverse;
            }
        }),
        Enters::AirLoss => scale_air(&|c| c.loss_factor *= 1.0 + relative),
        Enters::Geometry | Enters::Prestate => Err(Error::Solve(
            "internal: the matrices of this parameter are rebuilt, not scaled".into(),
        )),
    }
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

/// The exact complex eigenvalue `s` of a (possibly double) mode of a block's damped u-p
/// equations `T(s) x = (A + j H + s C + s^2 B) x = 0` ([`crate::solve::refine`]), with its
/// right and left eigenvectors `X`, `Y` (`T(s) X = 0`, `Y^T T(s) = 0`) and `Y^T T'(s) X`,
/// `T'(s) = 2 s B + C`.
struct DampedPair {
    s: c64,
    x: Mat<c64>,
    y: Mat<c64>,
    slope: Mat<c64>,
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
fn apply_pencil(m: &SystemMatrices, x: &Mat<f64>) -> (Mat<f64>, Mat<f64>) {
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
fn left_product(y: &Mat<f64>, ax: &Mat<f64>) -> Mat<f64> {
    y.transpose() * ax
}

/// The exact right and left eigenvectors of one (possibly double) mode of a block, by
/// inverse iteration from the reduced model's shapes (module docs), and the exact eigenvalue.
fn refine(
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
fn damping_ratio_derivative(s: c64, ds: c64) -> f64 {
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
fn apply_quadratic(m: &SystemMatrices, s: c64, x: &Mat<c64>) -> Mat<c64> {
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
fn refine_damped(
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
                        scaled_blocks(&nominal, &mut parts, d.enters, relative)?,
                        scaled_blocks(&nominal, &mut parts, d.enters, -relative)?,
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
