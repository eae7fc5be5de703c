//! What one build of a [`TyreSystem`] may hand to the next ([`TyreSystem::build_reusing`],
//! [`TyreSystem::build_with_parts`]): the parts that do not depend on the values that differ,
//! each kept with the key of the config values it does depend on.
//!
//! | part | depends on | key |
//! |---|---|---|
//! | cyclic symmetry (node maps, harmonics), the "not periodic" note | the meshes: node coordinates, the DOF numbering, the cavity's nodes, the divisions | [`ReuseKeys::meshes`] |
//! | the wheel's rim stations (mode identification) | the wheel mesh | [`ReuseKeys::meshes`] |
//! | the cavity model `K_f`, `M_f`, `S` (Section 3.4) | the meshes and the gas (`K`, `rho`, `eta_f`) | [`ReuseKeys::meshes`] + [`ReuseKeys::air`] |
//! | the cavity's circulant blocks | the cavity model and the symmetry | both |
//!
//! The mesh key is the config with every value cleared that no mesh reads (checked against
//! the mesh builders: `model::structural::ring_params` takes the ring's radius, width,
//! thickness and divisions, `mesh::wheel` the wheel's geometry and divisions,
//! `mesh::cavity::section_for_model` the tyre's, the wheel's and the cavity's geometry and
//! divisions): the materials' moduli, Poisson's ratios, densities and loss factors, the
//! masses, the sidewall springs and dashpots and the measured modes they are derived from,
//! the pressure and the whole prestress section, the spin, and the gas (which only the
//! cavity's matrices read). Everything else (every length, every division, the variant's
//! choices such as `sidewall.model`, the membrane sidewall's section, a wheel import) stays
//! in the key, so a change of any of it builds the parts anew. A reused part is the same
//! value the build would compute (the same operations on the same inputs), so a reusing
//! build is bit-identical to a fresh one (`tests/study_reuse.rs`).

use super::TyreSystem;
use crate::config::{Config, SolverChoice};
use crate::model::cavity::CavityModel;
use crate::model::sector::{AcousticBlocks, CyclicSymmetry};
use crate::model::Variant;
use crate::post::identify_wheel::RimStations;

/// The keys of the reusable parts (module docs).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ReuseKeys {
    /// The config with every value no mesh reads cleared, on the solver path chosen.
    pub(super) meshes: Config,
    /// The gas: bulk modulus, density, acoustic loss factor, as bits (exact comparison).
    pub(super) air: [u64; 3],
}

impl ReuseKeys {
    /// The keys of `config` built on `choice`.
    pub(super) fn of(config: &Config, choice: SolverChoice) -> Self {
        let mut k = config.clone();
        k.solver = choice;
        k.exact_modes = None;
        // operating point and prestate: no mesh reads them
        k.tyre.inflation_pressure = 0.0;
        k.tyre.rotation_speed = 0.0;
        k.tyre.rolling_radius = None;
        k.tyre.mass = None;
        k.prestress = crate::config::Prestress::default();
        // the treadband's material (its section, width and thickness, stays)
        k.treadband.storage_modulus = 0.0;
        k.treadband.loss_factor = 0.0;
        k.treadband.poisson_ratio = 0.0;
        k.treadband.density = 0.0;
        // the spring sidewall's constants and masses (the membrane sidewall stays whole)
        let s = &mut k.sidewall;
        s.radial_stiffness = None;
        s.tangential_stiffness = None;
        s.axial_stiffness = None;
        s.radial_damping = None;
        s.tangential_damping = None;
        s.axial_damping = None;
        s.exact_translation_equation = false;
        s.mass = None;
        s.bead_mass = None;
        s.ring_mass_fraction = None;
        let m = &mut k.measured_modes;
        m.axial_frequency = 0.0;
        m.axial_damping_ratio = 0.0;
        m.torsion_frequency = 0.0;
        m.torsion_damping_ratio = 0.0;
        m.translation_frequency = 0.0;
        m.translation_damping_ratio = 0.0;
        // the wheel's steel (its geometry stays)
        k.wheel.youngs_modulus = 0.0;
        k.wheel.poisson_ratio = 0.0;
        k.wheel.density = 0.0;
        k.wheel.loss_factor = 0.0;
        // the gas: its own key
        let air = [
            config.cavity.bulk_modulus.to_bits(),
            config.cavity.density.to_bits(),
            config.cavity.loss_factor.to_bits(),
        ];
        k.cavity.bulk_modulus = 0.0;
        k.cavity.density = 0.0;
        k.cavity.loss_factor = 0.0;
        ReuseKeys { meshes: k, air }
    }
}

/// The parts of a built system another build may take over (module docs). Made by
/// [`TyreSystem::reusable_parts`] (a copy, to share) or [`TyreSystem::into_reusable_parts`].
#[derive(Debug, Clone)]
pub struct ReusableParts {
    pub(super) variant: Variant,
    pub(super) keys: ReuseKeys,
    pub(super) cavity: Option<CavityModel>,
    pub(super) cyclic: Option<CyclicSymmetry>,
    pub(super) note: Option<String>,
    pub(super) rim: Option<RimStations>,
    pub(super) acoustic_blocks: Option<AcousticBlocks>,
}

/// What a build takes over from [`ReusableParts`]: `None` = build it.
#[derive(Default)]
pub(super) struct Taken {
    /// The cavity (`Some(None)`: the variant has none).
    pub(super) cavity: Option<Option<CavityModel>>,
    /// The symmetry and the note of the path.
    pub(super) cyclic: Option<(Option<CyclicSymmetry>, Option<String>)>,
    /// The rim stations.
    pub(super) rim: Option<Option<RimStations>>,
    /// The cavity's circulant blocks (only with the cavity and the symmetry).
    pub(super) acoustic_blocks: Option<AcousticBlocks>,
}

/// Which parts were taken over (for tests and timings).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct Reused {
    /// The symmetry, the path's note and the rim stations (same meshes).
    pub meshes: bool,
    /// The cavity model (same meshes and gas).
    pub cavity: bool,
}

impl ReusableParts {
    /// What a build of `config` and `variant` on `options`' solver path would take over.
    pub fn fits(
        &self,
        config: &Config,
        variant: Variant,
        options: &super::SystemOptions,
    ) -> Reused {
        let keys = ReuseKeys::of(config, options.solver.unwrap_or(config.solver));
        let same_meshes = self.variant == variant && self.keys.meshes == keys.meshes;
        Reused {
            meshes: same_meshes,
            cavity: same_meshes && self.keys.air == keys.air,
        }
    }

    /// The parts a build of `variant` with `keys` may take over.
    pub(super) fn take(self, variant: Variant, keys: &ReuseKeys) -> (Taken, Reused) {
        if self.variant != variant || self.keys.meshes != keys.meshes {
            return (Taken::default(), Reused::default());
        }
        let same_air = self.keys.air == keys.air;
        let taken = Taken {
            cavity: same_air.then_some(self.cavity),
            cyclic: Some((self.cyclic, self.note)),
            rim: Some(self.rim),
            acoustic_blocks: if same_air { self.acoustic_blocks } else { None },
        };
        (
            taken,
            Reused {
                meshes: true,
                cavity: same_air,
            },
        )
    }
}

impl TyreSystem {
    /// A copy of the parts another build may take over ([`Self::build_with_parts`]).
    pub fn reusable_parts(&self) -> ReusableParts {
        ReusableParts {
            variant: self.variant,
            keys: self.reuse_keys.clone(),
            cavity: self.cavity.clone(),
            cyclic: self.cyclic.clone(),
            note: self.path.note.clone(),
            rim: self.rim.clone(),
            acoustic_blocks: self.acoustic_blocks.clone(),
        }
    }

    /// The parts another build may take over, without copying them.
    pub fn into_reusable_parts(self) -> ReusableParts {
        ReusableParts {
            variant: self.variant,
            keys: self.reuse_keys,
            cavity: self.cavity,
            cyclic: self.cyclic,
            note: self.path.note,
            rim: self.rim,
            acoustic_blocks: self.acoustic_blocks,
        }
    }

    /// Which parts this build took over from the parts it was given.
    pub fn reused(&self) -> Reused {
        self.reused
    }
}
