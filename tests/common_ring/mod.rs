//! Shared helpers of the ring-only verification tests (`tests/ring_*.rs`): build the
//! `ring-only` variant from the embedded paper config plus `--set`-style overrides, inflate it,
//! compute and identify its modes, and read the FE prestate (hoop resultant, radial
//! displacement) that the analytical references need.
#![allow(dead_code)]

use tyrering::analysis::modes::{
    group_modes, identify, structural_modes, ModeEntry, ModeId, ModeRow, StructuralModes,
};
use tyrering::analytical::report::ring_model;
use tyrering::analytical::ring::{PretensionModel, RingModel};
use tyrering::config::Config;
use tyrering::geometry;
use tyrering::model::prestress::{self, Prestate, PrestressKind};
use tyrering::model::structural::StructuralModel;
use tyrering::model::Variant;
use tyrering::post::identify::ModeFamily;

pub const HZ: f64 = 1.0 / std::f64::consts::TAU;

/// The analytical ring's assumptions (Section 2.1) on the FE model: springs distributed over
/// the ring area, nu = 0, no axial edge tension, no sidewall mass.
pub const ANALYTICAL_RING: [&str; 4] = [
    "sidewall.placement=distributed",
    "treadband.poisson_ratio=0",
    "prestress.axial_edge_tension=0",
    "sidewall.mass=0",
];

/// A solved ring-only model.
pub struct RingRun {
    pub config: Config,
    pub model: StructuralModel,
    pub prestate: Prestate,
    pub modes: StructuralModes,
    pub ids: Vec<ModeId>,
    pub table: Vec<ModeEntry>,
}

/// The embedded paper config with `overrides` (`section.key=value`).
pub fn config(overrides: &[&str]) -> Config {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Config::load(None, &o).expect("valid overrides")
}

impl RingRun {
    /// Builds, inflates (as configured) and solves `count` modes of the ring-only variant.
    pub fn new(overrides: &[&str], count: usize) -> Self {
        let config = config(overrides);
        let model = StructuralModel::build(&config, Variant::RingOnly).expect("model builds");
        let prestate = prestress::inflate(
            &model,
            config.prestress.enabled,
            config.prestress.nonlinear,
            config.prestress.load_steps,
        )
        .expect("inflation converges");
        let modes = structural_modes(&model, &prestate, count).expect("modes");
        let ids = identify(&model, &modes, count);
        let rows: Vec<ModeRow> = ids
            .iter()
            .zip(&modes.frequencies_hz)
            .zip(&modes.residuals)
            .map(|((id, &frequency_hz), &residual)| ModeRow {
                frequency_hz,
                id: id.clone(),
                residual,
                damped: None,
                pair: None,
            })
            .collect();
        let table = group_modes(&rows, 1e-4);
        RingRun {
            config,
            model,
            prestate,
            modes,
            ids,
            table,
        }
    }

    /// Mean of a membrane resultant component (0 = N11 hoop, 1 = N22 axial) over all Gauss
    /// points of the ring at the prestate (N/m).
    ///
    /// The resultants the tangent was built from: of the Green-Lagrange strains at the Newton
    /// state (nonlinear prestate), of the linear strains `B0 u0` (linearized prestate).
    fn mean_membrane(&self, component: usize) -> f64 {
        let assembly = &self.model.parts[0].assembly;
        let res = match self.prestate.kind {
            PrestressKind::Linearized => assembly.resultants_linear(&self.prestate.displacement),
            _ => assembly.resultants(&self.prestate.states[0]),
        };
        let sum: f64 = res
            .iter()
            .map(|r| r.iter().map(|g| g.membrane[component]).sum::<f64>())
            .sum();
        sum / (4 * res.len()) as f64
    }

    /// Mean hoop resultant N_theta of the inflated ring (N/m).
    pub fn hoop_resultant(&self) -> f64 {
        self.mean_membrane(0)
    }

    /// Mean axial resultant N_yy of the inflated ring (N/m).
    pub fn axial_resultant(&self) -> f64 {
        self.mean_membrane(1)
    }

    /// Radial static displacement u_0 of every ring node (m).
    pub fn radial_displacements(&self) -> Vec<f64> {
        let mesh = &self.model.parts[0].mesh;
        (0..mesh.nodes.len())
            .map(|n| {
                let u = self.model.translation(&self.prestate.displacement, n);
                let er = geometry::radial(geometry::theta_of(&mesh.nodes[n]));
                u[0] * er[0] + u[1] * er[1] + u[2] * er[2]
            })
            .collect()
    }

    /// Mean radial static displacement (m).
    pub fn mean_radial_displacement(&self) -> f64 {
        let u = self.radial_displacements();
        u.iter().sum::<f64>() / u.len() as f64
    }

    /// Entries with this label (and family, when given), in ascending frequency.
    pub fn entries(&self, label: &str, family: Option<ModeFamily>) -> Vec<&ModeEntry> {
        self.table
            .iter()
            .filter(|m| m.label == label && family.is_none_or(|f| m.family == f))
            .collect()
    }

    /// The lowest entry with this label (and family), panicking with the table when missing.
    pub fn entry(&self, label: &str, family: Option<ModeFamily>) -> &ModeEntry {
        self.entries(label, family)
            .into_iter()
            .next()
            .unwrap_or_else(|| {
                panic!(
                    "no mode {label} ({family:?}) in the table:\n{}",
                    self.table_text()
                )
            })
    }

    /// Frequency (Hz) of the lowest entry with this label (and family).
    pub fn f(&self, label: &str, family: Option<ModeFamily>) -> f64 {
        self.entry(label, family).frequency_hz
    }

    /// The mode table as text (for failure messages).
    pub fn table_text(&self) -> String {
        self.table
            .iter()
            .map(|m| {
                format!(
                    "{:>4} {:>10} {:>10} n={:<2} a={} {:>9.3} Hz x{} res {:.1e}",
                    m.index,
                    m.label,
                    format!("{:?}", m.family),
                    m.n,
                    m.a,
                    m.frequency_hz,
                    m.multiplicity,
                    m.residual
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// The analytical ring of this config (Section 2) with the given pretension model.
    pub fn analytical(&self, pretension: PretensionModel) -> RingModel {
        ring_model(&self.config, pretension).expect("analytical ring")
    }

    /// The analytical ring with the FE's own hoop resultant as the pretension N.
    pub fn analytical_with_fe_pretension(&self) -> RingModel {
        let mut r = self.analytical(PretensionModel::Equilibrium);
        r.pretension = self.hoop_resultant();
        r
    }
}

/// Radial-dominant frequency (Hz) of order n of an analytical ring (Eqs. 16-17; for n = 1 the
/// lower root, Eq. 20).
pub fn radial_hz(r: &RingModel, n: u32) -> f64 {
    if n == 1 {
        r.translation_rad_s() * HZ
    } else {
        r.order(n).radial_tangential_hz().0
    }
}

/// Lowest in-plane frequency (Hz) of order n of the shear-deformable ring (shear correction
/// 5/6, rotary inertia, G = E / (2 (1 + nu)) with the config's nu).
pub fn shear_deformable_hz(r: &RingModel, n: u32, poisson_ratio: f64) -> f64 {
    let g = r.youngs_modulus / (2.0 * (1.0 + poisson_ratio));
    r.shear_deformable_order(n, g, 5.0 / 6.0, true)[0] * HZ
}

/// Relative difference `a / b - 1`.
pub fn rel(a: f64, b: f64) -> f64 {
    a / b - 1.0
}

/// Analytical frequency (Hz) of a rigid-belt mode by its label: `torsion` (Eq. 19 with the
/// Eq. 1 pretension term), `axial` (Eq. 22), `(1,0)` (Eq. 20), `breathing` (omega_{0,2}).
pub fn rigid_mode_hz(r: &RingModel, label: &str) -> f64 {
    HZ * match label {
        "torsion" => r.torsion_rad_s(),
        "axial" => r.axial_rad_s(),
        "(1,0)" => r.translation_rad_s(),
        "breathing" => r.breathing_rad_s(),
        _ => panic!("not a rigid-belt mode: {label}"),
    }
}

/// Labels of the rigid-belt modes of Section 2.4 (and the breathing mode).
pub const RIGID_MODES: [&str; 4] = ["torsion", "axial", "(1,0)", "breathing"];

/// The `count` lowest modes of the symmetric pencil `(K, M)` of a run's model with their
/// identification: frequencies (Hz) and ids, ascending.
pub fn symmetric_pencil_modes(
    run: &RingRun,
    k: &faer::sparse::SparseColMat<usize, f64>,
    count: usize,
) -> Vec<(f64, ModeId)> {
    use tyrering::analysis::modes::identify_shape;
    use tyrering::solve::eigen::{solve_generalized, EigenParams, EigenRequest};
    let m = run.model.mass();
    let sol = solve_generalized(
        k.as_ref(),
        m.as_ref(),
        EigenRequest::lowest(count),
        EigenParams::default(),
    )
    .expect("symmetric eigen solve");
    (0..sol.eigenvalues.len())
        .map(|c| {
            let x: Vec<f64> = (0..sol.vectors.nrows())
                .map(|i| sol.vectors[(i, c)])
                .collect();
            (
                sol.eigenvalues[c].max(0.0).sqrt() * HZ,
                identify_shape(&run.model, &m, None, &x),
            )
        })
        .collect()
}

/// The symmetric part `(K_T + K_T^T)/2` of a run's tangent (what a solver that symmetrizes the
/// follower-pressure stiffness, like CalculiX, uses).
pub fn symmetric_part(run: &RingRun) -> faer::sparse::SparseColMat<usize, f64> {
    let (sym, _) = run
        .model
        .pattern()
        .symmetric_split(run.prestate.tangent.val())
        .expect("structurally symmetric pattern");
    run.model.pattern().to_faer(sym)
}

/// The tangent without the pressure's load stiffness (the pressure as a dead load): material
/// + initial stress at the prestate + springs.
pub fn dead_load_tangent(run: &RingRun) -> faer::sparse::SparseColMat<usize, f64> {
    assert_eq!(run.prestate.kind, PrestressKind::Nonlinear);
    run.model
        .residual_and_tangent(&run.prestate.states, &run.prestate.displacement, 0.0)
        .1
}

/// Lowest frequency (Hz) with this label in a list of identified modes.
pub fn find_label(modes: &[(f64, ModeId)], label: &str) -> f64 {
    modes
        .iter()
        .find(|(_, id)| id.label == label)
        .unwrap_or_else(|| {
            panic!(
                "no {label} among {:?}",
                modes.iter().map(|m| (m.0, &m.1.label)).collect::<Vec<_>>()
            )
        })
        .0
}
