//! The cyclic-symmetry solver's own steps: which rotationally periodic structure a model is
//! ([`detect`]), and its inflated prestate as the `n = 0` harmonic problem ([`inflate`]).
//!
//! The prestate of a rotationally periodic model under a rotationally symmetric load (the
//! inflation pressure, the axial edge tension N_yy of Eq. 28) is itself periodic, i.e. it lies
//! in the harmonic `n = 0` subspace `u = E_0 q` ([`crate::model::sector`]). Newton's method on
//! the full equations `r(u) = 0` restricted to it solves `E^_0^T K_T E^_0 dq = E^_0^T r`, of the
//! size of one sector: the same iterates as the 3-D Newton solve in exact arithmetic (the
//! residual norms agree, `|E^_0^T r| = |r|` for a periodic `r`), at a fraction of the cost of
//! its factorizations.

use faer::sparse::SparseColMat;

use crate::error::Result;
use crate::geometry::Vec3;
use crate::model::prestress::{self, Prestate, PrestressKind};
use crate::model::sector::{CirculantPlan, CyclicSymmetry, Rows, Side};
use crate::model::structural::StructuralModel;
use crate::solve::newton::{self, NewtonParams, NonlinearSystem};

/// The cyclic symmetry of a model with the given circumferential divisions of its parts (ring,
/// wheel, cavity): the sector spans their least common period, `N = gcd` of the divisions.
pub fn detect(
    structure: &StructuralModel,
    pressure_nodes: &[Vec3],
    divisions: &[usize],
) -> std::result::Result<CyclicSymmetry, String> {
    let sectors = divisions
        .iter()
        .fold(0, |g, &d| crate::model::sector::gcd(g, d));
    let mut nodes = vec![[0.0; 3]; structure.dofmap.structural_nodes()];
    for p in &structure.parts {
        for (k, x) in p.mesh.nodes.iter().enumerate() {
            nodes[p.offset + k] = *x;
        }
    }
    CyclicSymmetry::detect(&structure.dofmap, &nodes, pressure_nodes, sectors)
}

struct HarmonicZeroInflation<'a> {
    /// The sector model: residual and tangent are one sector's share.
    model: &'a StructuralModel,
    sym: &'a CyclicSymmetry,
    states: Vec<crate::element::shell::ShellMeshState>,
    u: Vec<f64>,
    reference: f64,
    /// The circulant map of the sector tangent's pattern (the same at every iterate).
    plan: Option<CirculantPlan>,
}

impl NonlinearSystem for HarmonicZeroInflation<'_> {
    fn size(&self) -> usize {
        self.sym.harmonic_size(0, Side::Structural)
    }

    fn residual_and_tangent(
        &mut self,
        load_factor: f64,
    ) -> Result<(Vec<f64>, SparseColMat<usize, f64>)> {
        let (r, k) = self
            .model
            .residual_and_tangent(&self.states, &self.u, load_factor);
        let force = self.harmonic_zero_force(&r);
        Ok((force, self.harmonic_zero(&k)))
    }

    fn update(&mut self, dq: &[f64]) {
        let du = self.sym.expand(0, Side::Structural, dq, self.model.n());
        self.model.update_states(&mut self.states, &du);
        for (u, d) in self.u.iter_mut().zip(&du) {
            *u += d;
        }
    }

    fn reference_force(&self) -> f64 {
        self.reference
    }
}

impl HarmonicZeroInflation<'_> {
    /// `E^_0^T K E^_0` of the whole model from one sector's tangent (its circulant map made
    /// once: the sector tangent keeps its pattern from one iterate to the next).
    fn harmonic_zero(&mut self, k: &SparseColMat<usize, f64>) -> SparseColMat<usize, f64> {
        if !self.plan.as_ref().is_some_and(|p| p.fits(k)) {
            self.plan =
                Some(
                    self.sym
                        .circulant_plan(k, Side::Structural, Side::Structural, Rows::Sector),
                );
        }
        self.plan
            .as_ref()
            .expect("made above")
            .blocks(k)
            .harmonic(0)
    }

    /// `E^_0^T r` of the whole model's force from one sector's: the `N` sectors contribute
    /// equally to the `n = 0` harmonic.
    fn harmonic_zero_force(&self, r: &[f64]) -> Vec<f64> {
        let n = self.sym.sectors() as f64;
        let mut p = self.sym.project(0, Side::Structural, r);
        for v in &mut p {
            *v *= n;
        }
        p
    }
}

/// The prestate of the cyclic path and the tangent its harmonic matrices come from.
pub struct CyclicPrestate {
    /// The inflated state (whole model: states and displacements of every node). Its
    /// `tangent` is empty (0 x 0) after the nonlinear `n = 0` solve: the whole model's tangent
    /// is assembled only where a 3-D matrix is asked for ([`Prestate::full_tangent`]).
    pub prestate: Prestate,
    /// The tangent at the prestate: the sector model's, or the whole model's.
    pub tangent: SparseColMat<usize, f64>,
    /// Which rows of `tangent` hold its circulant blocks.
    pub rows: Rows,
    /// The circulant plan of the sector model's pattern, when the Newton solve made one
    /// (every sector matrix has that pattern: [`crate::model::sector::CyclicOperators::with_acoustic`]).
    pub sector_plan: Option<CirculantPlan>,
}

/// The inflated prestate of a rotationally periodic model by Newton's method on the `n = 0`
/// harmonic of the sector model `sector` (module docs). The linearized prestate and the
/// uninflated model take the 3-D path's [`prestress::inflate`] on `model` (no nonlinear solve
/// to reduce).
pub fn inflate(
    model: &StructuralModel,
    sector: &StructuralModel,
    sym: &CyclicSymmetry,
    enabled: bool,
    nonlinear: bool,
    load_steps: usize,
) -> Result<CyclicPrestate> {
    if !(enabled && nonlinear) {
        let prestate = prestress::inflate(model, enabled, nonlinear, load_steps)?;
        return Ok(CyclicPrestate {
            tangent: prestate.tangent.clone(),
            prestate,
            rows: Rows::MasterRowsOfFullModel,
            sector_plan: None,
        });
    }
    let _stage = crate::progress::stage("prestate (inflation, n = 0 harmonic)");
    let n = model.n();
    let states = model.reference_state();
    let zero = vec![0.0; n];
    let mut problem = HarmonicZeroInflation {
        model: sector,
        sym,
        states,
        u: zero,
        reference: 0.0,
        plan: None,
    };
    let (r0, k0) = sector.residual_and_tangent(&problem.states, &problem.u, 1.0);
    let reference: f64 = problem
        .harmonic_zero_force(&r0)
        .iter()
        .map(|x| x * x)
        .sum::<f64>()
        .sqrt();
    let empty = || SparseColMat::<usize, f64>::try_new_from_triplets(0, 0, &[]).expect("empty");
    if reference <= NewtonParams::default().absolute_tolerance {
        return Ok(CyclicPrestate {
            prestate: Prestate {
                kind: PrestressKind::Nonlinear,
                states: problem.states,
                displacement: problem.u,
                tangent: empty(),
                newton: None,
            },
            tangent: k0,
            rows: Rows::Sector,
            sector_plan: None,
        });
    }
    problem.reference = reference;
    let report = newton::solve(
        &mut problem,
        &NewtonParams {
            load_steps,
            ..NewtonParams::default()
        },
    )?;
    let (_, tangent) = sector.residual_and_tangent(&problem.states, &problem.u, 1.0);
    Ok(CyclicPrestate {
        prestate: Prestate {
            kind: PrestressKind::Nonlinear,
            states: problem.states,
            displacement: problem.u,
            tangent: empty(),
            newton: Some(report),
        },
        tangent,
        rows: Rows::Sector,
        sector_plan: problem.plan,
    })
}
