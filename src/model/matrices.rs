//! The matrices of the damped u-p equations of one block of a model: the whole 3-D model, or
//! one circumferential harmonic of a rotationally periodic one ([`super::sector`]).
//!
//! `[M 0; S^T M_f] [u''; p''] + [C 0; 0 0] [u'; p'] + [K_T + jH, -S; 0, K_f (1 + j eta_f)] [u; p]
//! = [f; 0]` (Sections 3.4, 4.1-4.2; the coupling convention of [`crate::assembly::coupling`]).

use faer::sparse::SparseColMat;

use super::cavity::CavityModel;
use super::prestress::Prestate;
use super::structural::StructuralModel;

/// The acoustic part: `K_f`, `M_f`, the coupling `S` (structural x pressure) and the air's
/// loss factor.
#[derive(Debug, Clone)]
pub struct AcousticMatrices {
    /// `K_f`.
    pub stiffness: SparseColMat<usize, f64>,
    /// `M_f`.
    pub mass: SparseColMat<usize, f64>,
    /// `S`.
    pub coupling: SparseColMat<usize, f64>,
    /// Hysteretic loss factor of the air.
    pub loss_factor: f64,
}

/// The structural matrices (and the acoustic ones, with a cavity).
#[derive(Debug, Clone)]
pub struct SystemMatrices {
    /// The inflated tangent `K_T` (unsymmetric: follower pressure).
    pub tangent: SparseColMat<usize, f64>,
    /// Mass.
    pub mass: SparseColMat<usize, f64>,
    /// Viscous damping (sidewall dashpots).
    pub damping: SparseColMat<usize, f64>,
    /// Hysteretic stiffness `H` (Eq. 24).
    pub hysteretic: SparseColMat<usize, f64>,
    /// The cavity, when modelled.
    pub cavity: Option<AcousticMatrices>,
    /// The gyroscopic (Coriolis) matrix `2 Omega G` of a spinning model (skew-symmetric; it
    /// enters like a viscous damping matrix; [`super::rotation`]); `None` without spin.
    pub gyroscopic: Option<SparseColMat<usize, f64>>,
}

impl SystemMatrices {
    /// The matrices of the whole 3-D model.
    pub fn of_model(
        structure: &StructuralModel,
        prestate: &Prestate,
        mass: &SparseColMat<usize, f64>,
        cavity: Option<&CavityModel>,
    ) -> Self {
        SystemMatrices {
            tangent: prestate.tangent.clone(),
            mass: mass.clone(),
            damping: structure.damping(),
            hysteretic: prestate.hysteretic_stiffness(structure),
            cavity: cavity.map(|c| AcousticMatrices {
                stiffness: c.stiffness.clone(),
                mass: c.mass.clone(),
                coupling: c.coupling.clone(),
                loss_factor: c.loss_factor,
            }),
            gyroscopic: structure.gyroscopic(),
        }
    }

    /// Structural unknowns.
    pub fn n_structural(&self) -> usize {
        self.mass.nrows()
    }

    /// Pressure unknowns (0 without a cavity).
    pub fn n_pressure(&self) -> usize {
        self.cavity.as_ref().map_or(0, |c| c.mass.nrows())
    }
}
