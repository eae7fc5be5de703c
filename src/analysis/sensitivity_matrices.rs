//! The perturbed block matrices of [`super::sensitivity`]'s eigenvalue derivatives: for each
//! parameter the block matrices at `p +- dp`, had as cheaply as the way the parameter enters
//! them allows ([`Enters`], [`MatrixDerivative`]): the model rebuilt, the structure rebuilt
//! and re-inflated on the nominal geometry, the nominal sector model changed in place and
//! re-inflated, or the nominal blocks with one part's matrix scaled.

use faer::sparse::SparseColMat;

use super::sensitivity::{Enters, MatrixDerivative, ParameterDef, Part};
use super::system::TyreSystem;
use crate::config::{Config, SolverChoice};
use crate::error::{Error, Result};
use crate::model::cavity::CavityModel;
use crate::model::matrices::{AcousticMatrices, SystemMatrices};
use crate::model::prestress;
use crate::model::sector::{CyclicOperators, Rows, Side};
use crate::model::structural::StructuralModel;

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
                hysteretic: cp.prestate.hysteretic_stiffness(&sector),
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
                hysteretic: cp.prestate.hysteretic_stiffness(&sector),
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
pub(super) fn matrix_derivative(
    def: &ParameterDef,
    base: &Config,
    damped: bool,
) -> MatrixDerivative {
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
pub(super) enum InPlace {
    /// One direction of every sidewall spring: `k_dir` times the link's tributary area
    /// (Section 3.3).
    Spring(usize),
    /// The follower pressure, and with it the edge loads of `N_yy = p h_s / 2` (Eq. 28) when
    /// the config does not give `N_yy`.
    Pressure { with_edge_tension: bool },
    /// The edge loads `N_yy` times each edge node's tributary length (Eq. 28).
    EdgeTension,
}

pub(super) fn in_place_change(key: &str, base: &Config) -> Option<InPlace> {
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
pub(super) fn reinflated_in_place(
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
pub(super) struct PartBlocks {
    model: Option<StructuralModel>,
    built: Vec<(PartMatrix, Vec<SparseColMat<usize, f64>>)>,
}

impl PartBlocks {
    /// The nominal structure's sector model (the cyclic path) or the structure (3-D).
    pub(super) fn model(&mut self, system: &TyreSystem) -> &StructuralModel {
        self.model.get_or_insert_with(|| match &system.cyclic {
            Some(sym) => system.structure.sector_model(sym),
            None => system.structure.clone(),
        })
    }

    fn get(&mut self, system: &TyreSystem, which: PartMatrix) -> &[SparseColMat<usize, f64>] {
        if let Some(i) = self.built.iter().position(|(w, _)| *w == which) {
            return &self.built[i].1;
        }
        let original = self.model(system);
        // the pattern and scatter plan are made on first use, from the parts present then:
        // make them on the whole model, so that the clone keeps its block numbering after
        // the other parts are dropped below
        let _ = original.pattern();
        let mut model = original.clone();
        // the part states of the prestate, kept with their parts below (the loss matrix is
        // taken at the prestate, `Prestate::hysteretic_stiffness`)
        let mut states = system.prestate.loss_states(&model).into_owned();
        let part = match which {
            PartMatrix::Mass(part) | PartMatrix::Loss(part) => part,
            PartMatrix::Dashpot(_) => Part::SidewallLumped,
        };
        let keep: Vec<bool> = model
            .parts
            .iter()
            .map(|p| match part {
                Part::Ring => p.name == "ring",
                Part::Wheel => p.name == "wheel",
                Part::SidewallLumped => false,
            })
            .collect();
        let mut kept = keep.iter().copied();
        model.parts.retain(|_| kept.next().unwrap_or(false));
        let mut kept = keep.iter().copied();
        states.retain(|_| kept.next().unwrap_or(false));
        if part != Part::SidewallLumped {
            model.lumped_masses.clear();
        }
        let a = match which {
            PartMatrix::Mass(_) => model.mass(),
            PartMatrix::Loss(_) => model.hysteretic_stiffness(&states),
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
pub(super) fn scaled_blocks(
    system: &TyreSystem,
    parts: &mut PartBlocks,
    enters: Enters,
    relative: f64,
) -> Result<Vec<SystemMatrices>> {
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
    // the nominal blocks with `relative` times one part's matrix added to the field `field`
    let add_part = |part: &[SparseColMat<usize, f64>],
                    field: fn(&mut SystemMatrices) -> &mut SparseColMat<usize, f64>|
     -> Result<Vec<SystemMatrices>> {
        blocks
            .iter()
            .zip(part)
            .map(|(b, p)| {
                let mut m = b.matrices.clone();
                let f = field(&mut m);
                *f = add_scaled(f, p, relative)?;
                Ok(m)
            })
            .collect()
    };
    let inverse = 1.0 / (1.0 + relative);
    match enters {
        Enters::Mass(part) => add_part(parts.get(system, PartMatrix::Mass(part)), |m| &mut m.mass),
        Enters::Loss(part) => add_part(parts.get(system, PartMatrix::Loss(part)), |m| {
            &mut m.hysteretic
        }),
        Enters::Dashpot(direction) => {
            add_part(parts.get(system, PartMatrix::Dashpot(direction)), |m| {
                &mut m.damping
            })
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
