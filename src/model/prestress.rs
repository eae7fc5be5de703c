//! Static inflation (Section 3.5): the pressure on the ring's inner surface (and the rim's outer
//! surface) as a follower load, plus the axial edge tension N_yy = p h_s / 2 (Eq. 28) as a dead
//! load; then the tangent stiffness at the inflated state, material + initial stress +
//! pressure load stiffness, about which the dynamic analyses are linearized.
//!
//! - `prestress.nonlinear = true`: total-Lagrangian Newton solve with load steps
//!   ([`crate::solve::newton`]); the tangent is the consistent one at the converged state.
//! - `prestress.nonlinear = false` (linearized prestate): one linear solve `K u0 = f(0)`, the
//!   resultants of `u0`, and the tangent `K + K_G(u0) + K_p(0)` on the reference geometry.
//! - `prestress.enabled = false`: the linear stiffness alone (no pressure effects at all).
//!
//! The follower-pressure load stiffness of the open band is unsymmetric (Schweizerhof & Ramm
//! 1984); the tangent returned here is the exact one, unsymmetric. The eigen analysis takes its
//! symmetric part for the modal basis and solves the exact tangent in the reduced space.

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::SparseColMat;
use faer::{Conj, Mat};

use super::structural::StructuralModel;
use crate::element::shell::ShellMeshState;
use crate::error::{Error, Result};
use crate::solve::newton::{self, NewtonParams, NewtonReport, NonlinearSystem};

/// How the prestate was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PrestressKind {
    /// No inflation effects.
    None,
    /// Linear static solve, geometric stiffness on the reference geometry.
    Linearized,
    /// Geometrically nonlinear Newton solve.
    Nonlinear,
}

/// The inflated state and the tangent stiffness at it.
#[derive(Debug, Clone)]
pub struct Prestate {
    /// How it was computed.
    pub kind: PrestressKind,
    /// Part states (displacements, rotations).
    pub states: Vec<ShellMeshState>,
    /// Total static displacement by equation (rotation components: the accumulated increments).
    pub displacement: Vec<f64>,
    /// Tangent stiffness (unsymmetric).
    pub tangent: SparseColMat<usize, f64>,
    /// Newton iterations (nonlinear only).
    pub newton: Option<NewtonReport>,
}

impl Prestate {
    /// The whole model's tangent at the prestate: `tangent` itself, or, where the cyclic path
    /// left it empty, assembled from the states (the same assembly as [`inflate`]'s).
    pub fn full_tangent(
        &self,
        model: &StructuralModel,
    ) -> std::borrow::Cow<'_, SparseColMat<usize, f64>> {
        if self.tangent.nrows() == model.n() {
            std::borrow::Cow::Borrowed(&self.tangent)
        } else {
            std::borrow::Cow::Owned(
                model
                    .residual_and_tangent(&self.states, &self.displacement, 1.0)
                    .1,
            )
        }
    }
}

impl Prestate {
    /// The part states the hysteretic stiffness is taken at
    /// ([`StructuralModel::hysteretic_stiffness`]): the inflated state of a nonlinear
    /// prestate; the reference state otherwise (the linearized prestate's tangent is on the
    /// reference geometry, and without prestress there is no other state).
    pub fn loss_states<'a>(
        &'a self,
        model: &StructuralModel,
    ) -> std::borrow::Cow<'a, [ShellMeshState]> {
        match self.kind {
            PrestressKind::Nonlinear => std::borrow::Cow::Borrowed(&self.states),
            PrestressKind::Linearized | PrestressKind::None => {
                std::borrow::Cow::Owned(model.reference_state())
            }
        }
    }

    /// The hysteretic stiffness of `model` (the whole model, or its sector model) at this
    /// prestate ([`StructuralModel::hysteretic_stiffness`]).
    pub fn hysteretic_stiffness(&self, model: &StructuralModel) -> SparseColMat<usize, f64> {
        model.hysteretic_stiffness(&self.loss_states(model))
    }
}

struct Inflation<'a> {
    model: &'a StructuralModel,
    states: Vec<ShellMeshState>,
    u: Vec<f64>,
    reference: f64,
}

impl NonlinearSystem for Inflation<'_> {
    fn size(&self) -> usize {
        self.model.n()
    }

    fn residual_and_tangent(
        &mut self,
        load_factor: f64,
    ) -> Result<(Vec<f64>, SparseColMat<usize, f64>)> {
        Ok(self
            .model
            .residual_and_tangent(&self.states, &self.u, load_factor))
    }

    fn update(&mut self, du: &[f64]) {
        self.model.update_states(&mut self.states, du);
        for (u, d) in self.u.iter_mut().zip(du) {
            *u += d;
        }
    }

    fn reference_force(&self) -> f64 {
        self.reference
    }
}

fn lu_solve(a: &SparseColMat<usize, f64>, b: &[f64]) -> Result<Vec<f64>> {
    let symbolic = SymbolicLu::try_new(a.symbolic())
        .map_err(|e| Error::Solve(format!("symbolic LU failed: {e:?}")))?;
    let lu = Lu::try_new_with_symbolic(symbolic, a.as_ref())
        .map_err(|e| Error::Solve(format!("the stiffness is singular: {e:?}")))?;
    let mut x = Mat::<f64>::from_fn(b.len(), 1, |i, _| b[i]);
    lu.solve_in_place_with_conj(Conj::No, x.as_mut());
    let x: Vec<f64> = (0..b.len()).map(|i| x[(i, 0)]).collect();
    if x.iter().any(|v| !v.is_finite()) {
        return Err(Error::Solve(
            "the stiffness is singular: the model is not constrained".into(),
        ));
    }
    Ok(x)
}

/// Inflates the model and returns the tangent at the inflated state.
pub fn inflate(
    model: &StructuralModel,
    enabled: bool,
    nonlinear: bool,
    load_steps: usize,
) -> Result<Prestate> {
    let _stage = crate::progress::stage("prestate (inflation)");
    let n = model.n();
    if !enabled {
        // no static load at all; a spinning model keeps its spin softening
        let mut tangent = model.linear_stiffness();
        model.add_spin_softening(&mut tangent);
        return Ok(Prestate {
            kind: PrestressKind::None,
            states: model.reference_state(),
            displacement: vec![0.0; n],
            tangent,
            newton: None,
        });
    }
    let states = model.reference_state();
    // the external load at the reference state, full pressure: its norm is the force scale
    let zero = vec![0.0; n];
    let (r0, k0) = model.residual_and_tangent(&states, &zero, 1.0);
    let reference: f64 = r0.iter().map(|x| x * x).sum::<f64>().sqrt();
    if reference <= NewtonParams::default().absolute_tolerance {
        // nothing loads the model (p = 0 and N_yy = 0): the prestate is the reference state
        return Ok(Prestate {
            kind: if nonlinear {
                PrestressKind::Nonlinear
            } else {
                PrestressKind::Linearized
            },
            states,
            displacement: zero,
            tangent: k0,
            newton: None,
        });
    }
    if nonlinear {
        let mut problem = Inflation {
            model,
            states,
            u: zero,
            reference,
        };
        let report = newton::solve(
            &mut problem,
            &NewtonParams {
                load_steps,
                ..NewtonParams::default()
            },
        )?;
        let (_, tangent) = model.residual_and_tangent(&problem.states, &problem.u, 1.0);
        Ok(Prestate {
            kind: PrestressKind::Nonlinear,
            states: problem.states,
            displacement: problem.u,
            tangent,
            newton: Some(report),
        })
    } else {
        // K u0 = f(0) with the linear stiffness; the tangent from the resultants of u0 on the
        // reference geometry plus the load stiffness at the reference state
        let k_lin = model.linear_stiffness();
        let u0 = lu_solve(&k_lin, &r0)?;
        let stress: Vec<_> = model
            .parts
            .iter()
            .map(|p| p.assembly.resultants_linear(&u0))
            .collect();
        // k0 = K_lin + K_p(0) (+ springs) at the reference state; add K_G(u0)
        let geometric = model.geometric_stiffness(&stress);
        let tangent = faer::sparse::ops::add(k0.as_ref(), geometric.as_ref())
            .map_err(|e| Error::Solve(format!("sparse add failed: {e:?}")))?;
        let mut st = model.reference_state();
        model.update_states(&mut st, &u0);
        Ok(Prestate {
            kind: PrestressKind::Linearized,
            states: st,
            displacement: u0,
            tangent,
            newton: None,
        })
    }
}
