//! FE-based calibration of the membrane sidewall (`sidewall.model = "membrane"`, issue 12
//! item 3): the wall's three directional moduli are updated so that the damped axial, torsion
//! and (1,0) frequencies match the measured ones (Table 4), as the springs' k_a, k_theta, k_3
//! are ([`super::calibrate`], Section 4.1). [`calibrate_sidewall`] is the one entry point the
//! commands use: it calibrates whichever sidewall model the config selects.
//!
//! # Which three parameters, and why
//!
//! The paper splits the measured sidewall stiffness into "a structural contribution and a
//! pressurized membrane contribution" (Section 3.3). The membrane wall has the second built in:
//! its inflation tension (`T_s`, Eq. 27) and the follower pressure come from the geometry and
//! the pressure, and are not parameters. The structural part is the wall's lamina
//! (`[sidewall.membrane]`), and one modulus per direction is calibrated, each against the mode
//! it governs, as each spring constant is:
//!
//! | mode | springs | membrane wall | why |
//! |---|---|---|---|
//! | axial | k_a | membrane (tensile) stiffness: the meridional modulus `E_m`, the hoop modulus `E_theta` kept in its configured ratio | the lateral stiffness of an inflated wall is its tension's (the pressurized arc: `K_nn = T cos(theta/2) / c`, [`crate::analytical::sidewall_membrane::PressurizedArc`]). A stretchable wall bulges beyond its Fig. 8 arc under inflation (61 to 87 deg with the default `E_m`) and loses tension towards the belt; the stiffer the lamina, the nearer the inflated wall stays to the inextensible circular membrane of ref. [35], whose lateral stiffness `p R_s cos(theta_s/2) / c` = 1.71e5 N/m2 a wall is the paper's `k_a b / 2` = 1.67e5 N/m2 |
//! | torsion | k_theta | in-plane shear modulus `G` | a rotation of the belt against the rim shears the wall in its plane, as it loads the tangential springs (Eq. 19) |
//! | (1,0) | k_3 | bending modulus `E_b` | a radial translation of the belt pushes the two ends of each wall's arc together on one side and pulls them apart on the other: the arc's curvature changes, which its flexural rigidity resists, while the lateral swing and the in-plane shear change it little. As in Eq. 21, `(k_3 + k_theta) / 2`, the (1,0) mode also depends on the shear, which the torsion fixes |
//!
//! The thickness is not calibrated: it moves all three modes together (and, with the mass
//! fixed, the density). The meridional and the hoop modulus are not calibrated separately:
//! both act on the axial and the (1,0) mode through the inflated shape in nearly the same
//! ratio (a near-singular Jacobian, seen when they were tried as two of the three), and the
//! hoop modulus may not exceed `E_m / nu^2`. The pairs above are not diagonally dominant
//! either, so unlike the springs' diagonal secant the update is a Newton step on the full
//! 3 x 3 system (the final sensitivities are in the report, `log_sensitivities`).
//!
//! # Undamped targets
//!
//! The springs match the damped frequencies, which their dashpots (Eq. 25, from the measured
//! damping ratios) keep within 0.2 % of the undamped ones. The membrane is calibrated on the
//! undamped natural frequencies that the measured damped frequencies and damping ratios give
//! by Eq. 25, `omega = Omega / sqrt(1 - xi^2)` (as the paper derives its springs from them,
//! Section 3.3); the report gives the damped modes of the calibrated model for information.
//! The choice was made when the wall's loss matrix was its stiffness on the *reference*
//! geometry, which gave the calibrated model damping ratios of 15-27 % and an unpaired
//! damped axial mode. The loss matrix is now the material tangent at the inflated state
//! ([`crate::model::structural::StructuralModel::hysteretic_stiffness`]): the calibrated
//! model's damping ratios are 1.4 / 4.1 / 2.8 % (axial / torsion / (1,0); measured 1.87 /
//! 6.39 / 4.49 %) and its damped frequencies lie 0.06-0.1 % above its undamped ones
//! (docs/sidewall.md). Calibrating on the damped frequencies, as the springs are, would now
//! work; it is left open.
//!
//! # Iteration
//!
//! For a fixed mode shape `u` the Rayleigh quotient makes the squared frequency linear in the
//! moduli: `omega^2 = (u^T K_0 u + sum_j E_j u^T K_j u) / (u^T M u)` (the elastic stiffness of
//! the orthotropic lamina is linear in its moduli; `K_0` holds the ring, the geometric and the
//! pressure stiffness; Rayleigh, *The Theory of Sound*, Vol. 1, Sec. 88). The update is
//! therefore Newton's method on `f_i^2` against `E_j` (scaled by the starting values):
//!
//! ```text
//!   J_ij = d f_i^2 / d (E_j / E_j0),    E <- E + E_0 J^{-1} (f*^2 - f^2),
//! ```
//!
//! with `J` from forward differences at the start (each modulus doubled, three analyses; the
//! defaults are far from the calibrated values, where no closed form of the sensitivities
//! holds), again (each modulus x 1.2) wherever a step has not halved the largest error, and
//! Broyden's rank-one secant update after every step (Broyden 1965, Math. Comp. 19,
//! 577-593; Dennis & Schnabel, *Numerical Methods for Unconstrained Optimization and
//! Nonlinear Equations*, 1983, Sec. 8.1) — the 3 x 3 form of the springs' secant
//! sensitivities. A step changes no modulus by more than a factor [`MAX_STEP_FACTOR`] and
//! keeps it within [`MODULUS_BOUNDS`]; a target for which the step asks three times running
//! ([`BOUND_PATIENCE`]), or at the iteration limit, for a modulus outside cannot be met by the wall and is refused as bad input (exit code 2),
//! naming the measured mode and the modulus. The
//! loss factor stays as configured: the paper updates only the stiffness.

use serde::Serialize;

use super::calibrate::{
    calibrate, calibration_modes, CalibrationModes, CalibrationParams, CalibrationReport,
};
use super::system::{SystemOptions, TyreSystem};
use crate::config::{Config, SidewallModel};
use crate::error::{Error, Result};
use crate::model::Variant;

/// Largest factor by which one Newton step may change a modulus (a trust region: the linear
/// model of `f^2` holds only while the mode shapes and the inflated shape change little).
pub const MAX_STEP_FACTOR: f64 = 8.0;

/// Factor of the first finite-difference probes (each modulus doubled: the starting moduli may
/// be far from the calibrated ones, and the frequency change must stand clear of the solver's
/// accuracy).
pub const FIRST_PROBE_FACTOR: f64 = 2.0;

/// Factor of the later probes, near the solution (a 20 % change: the frequencies move by
/// 0.1-5 %, far above the 1e-6 repeatability of the modal solution).
pub const PROBE_FACTOR: f64 = 1.2;

/// Consecutive Newton steps that may ask for a modulus beyond [`MODULUS_BOUNDS`] (the step is
/// clamped) before the target is refused: far from the solution the first steps of a good
/// calibration may ask for it once or twice (measured: twice, for the bending modulus, from
/// the defaults).
pub const BOUND_PATIENCE: usize = 3;

/// Range of each calibrated modulus (Pa): meridional, shear, bending. Below: a lightly
/// cross-linked gum rubber, the softest vulcanizate (shear modulus about 0.3-0.4 MPa, Treloar,
/// *The Physics of Rubber Elasticity*, 3rd ed. 1975, Ch. 4; Young's modulus three times it);
/// above: steel (210 GPa, shear 81 GPa), the stiffest material of a tyre. The iteration keeps
/// the moduli inside, and a target for which it asks [`BOUND_PATIENCE`] times running for a modulus outside
/// cannot be met by the wall: it is refused as bad input ([`BOUND_PATIENCE`]).
pub const MODULUS_BOUNDS: [(f64, f64); 3] = [(1.0e6, 2.1e11), (0.33e6, 8.1e10), (1.0e6, 2.1e11)];

/// The moduli of the membrane wall (Pa). Three are calibrated, each paired with its mode
/// (module docs): the membrane (tensile) stiffness, meridional with the hoop modulus in the
/// configured ratio, ~ axial; the shear modulus ~ torsion; the bending modulus ~ (1,0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MembraneWallModuli {
    /// Meridional (cord) membrane modulus `E_m` (Pa), against the axial mode.
    pub meridional_modulus: f64,
    /// Circumferential (hoop) membrane modulus `E_theta` (Pa): `E_m` times the configured
    /// ratio `E_theta / E_m` (the lamina's orthotropy is kept, and with it the positive
    /// definiteness `nu^2 E_theta / E_m < 1`).
    pub circumferential_modulus: f64,
    /// In-plane shear modulus `G` (Pa), against the torsion mode.
    pub shear_modulus: f64,
    /// Bending modulus `E_b` (Pa), against the (1,0) mode.
    pub bending_modulus: f64,
}

/// The config keys of the three calibrated moduli, in the order of the iteration (the hoop
/// modulus follows the meridional one).
pub const MODULUS_KEYS: [&str; 3] = [
    "sidewall.membrane.meridional_modulus",
    "sidewall.membrane.shear_modulus",
    "sidewall.membrane.bending_modulus",
];

impl MembraneWallModuli {
    /// The moduli of `config`'s `[sidewall.membrane]`.
    pub fn of(config: &Config) -> Self {
        let m = &config.sidewall.membrane;
        MembraneWallModuli {
            meridional_modulus: m.meridional_modulus,
            circumferential_modulus: m.circumferential_modulus,
            shear_modulus: m.shear_modulus,
            bending_modulus: m.bending_modulus,
        }
    }

    /// The three calibrated ones: meridional, shear, bending.
    fn as_array(&self) -> [f64; 3] {
        [
            self.meridional_modulus,
            self.shear_modulus,
            self.bending_modulus,
        ]
    }

    /// These moduli with the calibrated three `a` (meridional, shear, bending), the hoop
    /// modulus scaled with the meridional one.
    fn with_calibrated(&self, a: [f64; 3]) -> Self {
        MembraneWallModuli {
            meridional_modulus: a[0],
            circumferential_modulus: self.circumferential_modulus * a[0] / self.meridional_modulus,
            shear_modulus: a[1],
            bending_modulus: a[2],
        }
    }

    /// `config` with these moduli in `[sidewall.membrane]`.
    pub fn applied_to(&self, config: &Config) -> Config {
        let mut c = config.clone();
        c.sidewall.membrane.meridional_modulus = self.meridional_modulus;
        c.sidewall.membrane.circumferential_modulus = self.circumferential_modulus;
        c.sidewall.membrane.shear_modulus = self.shear_modulus;
        c.sidewall.membrane.bending_modulus = self.bending_modulus;
        c
    }
}

/// What an analysis of the iteration was for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MembraneStepKind {
    /// The starting moduli or a Newton iterate.
    Iterate,
    /// A finite-difference probe of the starting Jacobian (one modulus doubled).
    Probe,
}

/// One analysis of the membrane calibration.
#[derive(Debug, Clone, Serialize)]
pub struct MembraneCalibrationStep {
    /// Newton iteration (0 = the starting moduli; the probes carry 0).
    pub iteration: usize,
    /// Iterate or Jacobian probe.
    pub kind: MembraneStepKind,
    /// Moduli analysed.
    pub moduli: MembraneWallModuli,
    /// Undamped natural frequencies obtained (Hz): axial, torsion, (1,0).
    pub frequencies_hz: [f64; 3],
    /// Relative errors against the undamped targets (axial, torsion, (1,0)).
    pub errors: [f64; 3],
    /// Seconds for this analysis.
    pub seconds: f64,
}

/// The outcome of [`calibrate_membrane`].
#[derive(Debug, Clone, Serialize)]
pub struct MembraneCalibrationReport {
    /// Variant the calibration ran on.
    pub variant: String,
    /// Measured damped frequencies (Hz): axial, torsion, (1,0) (Table 4).
    pub measured_hz: [f64; 3],
    /// The undamped natural frequencies matched (Hz): the measured ones with the measured
    /// damping ratios, `omega = Omega / sqrt(1 - xi^2)` (Eq. 25).
    pub target_undamped_hz: [f64; 3],
    /// The damped modes of the calibrated model (complex modes with the wall's loss factor),
    /// for information; `None` if one of the three is not identified among them.
    pub damped: Option<CalibrationModes>,
    /// The starting moduli (the config's `[sidewall.membrane]`).
    pub initial: MembraneWallModuli,
    /// The calibrated moduli.
    pub calibrated: MembraneWallModuli,
    /// Change of each calibrated modulus (percent of the initial value): meridional (and
    /// hoop), shear, bending.
    pub change_percent: [f64; 3],
    /// Every analysis (iterates and probes) in order.
    pub steps: Vec<MembraneCalibrationStep>,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Finite-difference Jacobians probed (3 analyses each).
    pub jacobian_probes: usize,
    /// The final secant Jacobian `d ln f_i / d ln E_j` (rows axial, torsion, (1,0); columns
    /// membrane (meridional with hoop), shear, bending) at the calibrated moduli.
    pub log_sensitivities: [[f64; 3]; 3],
    /// Whether the tolerance was reached.
    pub converged: bool,
    /// Seconds in total.
    pub seconds: f64,
}

fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    // Cramer's rule (3 x 3)
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    let scale = a
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .powi(3);
    if d.is_nan() || d.abs() <= 1e-12 * scale {
        return None;
    }
    let mut x = [0.0; 3];
    for (j, xj) in x.iter_mut().enumerate() {
        let mut m = a;
        for i in 0..3 {
            m[i][j] = b[i];
        }
        *xj = det(m) / d;
    }
    Some(x)
}

/// The undamped natural frequencies (Hz) of the axial, torsion and (1,0) modes of `config` on
/// `variant` (the identified modes of [`TyreSystem::undamped_modes`], refined to exact
/// eigenpairs when the system refines).
pub fn undamped_calibration_frequencies(
    config: &Config,
    variant: Variant,
    structural_modes: usize,
) -> Result<[f64; 3]> {
    let system = TyreSystem::build(
        config,
        variant,
        &SystemOptions {
            structural_modes,
            ..Default::default()
        },
    )?;
    let undamped = system.undamped_modes()?;
    let labels = ["axial", "torsion", "(1,0)"];
    let mut picked = Vec::with_capacity(3);
    for label in labels {
        let m = undamped.iter().find(|m| m.id.label == label).ok_or_else(|| {
            Error::Solve(format!(
                "membrane calibration: no `{label}` mode among the {} lowest modes of the {} model; raise the mode count or check [sidewall.membrane]",
                undamped.len(),
                variant.name()
            ))
        })?;
        picked.push(m.clone());
    }
    if system.refine {
        system.refine_undamped_modes(&mut picked, &Default::default())?;
    }
    Ok([0, 1, 2].map(|i| picked[i].frequency_hz))
}

/// Updates the membrane wall's hoop, shear and meridional moduli on the FE model so that the
/// damped axial, torsion and (1,0) frequencies match `config.measured_modes` (module docs).
/// `params` are the springs' ([`CalibrationParams`]): variant, tolerance, iteration limit,
/// basis size, progress.
pub fn calibrate_membrane(
    config: &Config,
    params: &CalibrationParams,
) -> Result<MembraneCalibrationReport> {
    if config.sidewall.model != SidewallModel::Membrane {
        return Err(Error::Input(
            "calibrate_membrane calibrates the membrane wall: set sidewall.model = \"membrane\" (the springs calibrate with `calibrate`)".into(),
        ));
    }
    let start = std::time::Instant::now();
    let mm = &config.measured_modes;
    let measured = [
        mm.axial_frequency,
        mm.torsion_frequency,
        mm.translation_frequency,
    ];
    let measured_damping = [
        mm.axial_damping_ratio,
        mm.torsion_damping_ratio,
        mm.translation_damping_ratio,
    ];
    // Eq. 25: the undamped natural frequency of the measured damped one
    let target = [0, 1, 2].map(|i| measured[i] / (1.0 - measured_damping[i].powi(2)).sqrt());
    let target_names = [
        "measured_modes.axial_frequency",
        "measured_modes.torsion_frequency",
        "measured_modes.translation_frequency",
    ];
    let initial = MembraneWallModuli::of(config);
    let scale = initial.as_array();
    let bar = crate::progress::stage_with_length(
        "membrane calibration",
        params.max_iterations as u64 + 4,
    );
    let mut steps: Vec<MembraneCalibrationStep> = Vec::new();
    let mut analyse = |e: [f64; 3], iteration: usize, kind: MembraneStepKind| -> Result<[f64; 3]> {
        let t0 = std::time::Instant::now();
        let moduli = initial.with_calibrated(e);
        let f = undamped_calibration_frequencies(
            &moduli.applied_to(config),
            params.variant,
            params.structural_modes,
        )?;
        let errors = [0, 1, 2].map(|i| f[i] / target[i] - 1.0);
        bar.inc(1);
        if params.progress {
            crate::progress::println(&format!(
                "calibrate membrane {iteration}{}: E_m {:.4e} G {:.4e} E_b {:.4e} Pa -> axial {:.3} torsion {:.3} (1,0) {:.3} Hz (max error {:.2e})",
                if kind == MembraneStepKind::Probe { " (probe)" } else { "" },
                e[0],
                e[1],
                e[2],
                f[0],
                f[1],
                f[2],
                errors.iter().fold(0.0f64, |m, v| m.max(v.abs()))
            ));
        }
        steps.push(MembraneCalibrationStep {
            iteration,
            kind,
            moduli,
            frequencies_hz: f,
            errors,
            seconds: t0.elapsed().as_secs_f64(),
        });
        Ok(f)
    };
    let converged_at =
        |f: &[f64; 3]| (0..3).all(|i| (f[i] / target[i] - 1.0).abs() <= params.tolerance);

    let max_error =
        |f: &[f64; 3]| (0..3).fold(0.0f64, |m, i| m.max((f[i] / target[i] - 1.0).abs()));
    let mut e = scale;
    let mut f = analyse(e, 0, MembraneStepKind::Iterate)?;
    // J_ij = d f_i^2 / d (E_j / E_j0), by forward differences at the start and again where a
    // Newton step has not halved the error (the secant update then lags the curvature)
    let mut jac = [[0.0; 3]; 3];
    let mut converged = converged_at(&f);
    let mut iterations = 0;
    let mut probes = 0;
    let mut reprobe = !converged;
    let mut at_bound = [0usize; 3];
    while !converged && iterations < params.max_iterations {
        if reprobe {
            let factor = if probes == 0 {
                FIRST_PROBE_FACTOR
            } else {
                PROBE_FACTOR
            };
            for j in 0..3 {
                let mut ep = e;
                ep[j] *= factor;
                let fp = analyse(ep, iterations, MembraneStepKind::Probe)?;
                for i in 0..3 {
                    jac[i][j] = (fp[i] * fp[i] - f[i] * f[i]) / ((ep[j] - e[j]) / scale[j]);
                }
            }
            probes += 1;
        }
        let residual = [0, 1, 2].map(|i| target[i] * target[i] - f[i] * f[i]);
        let dq = solve3(jac, residual).ok_or_else(|| {
            Error::Solve(format!(
                "membrane calibration: the sensitivities of the axial, torsion and (1,0) modes to {} are singular ({jac:?}); the three moduli do not control the three modes independently on the {} model",
                MODULUS_KEYS.join(", "),
                params.variant.name()
            ))
        })?;
        // the Newton step in the moduli, each limited to a factor MAX_STEP_FACTOR
        // the Newton step in the moduli, each limited to a factor MAX_STEP_FACTOR and kept
        // within the range of a wall's moduli
        let mut next = e;
        for j in 0..3 {
            let proposed = e[j] + scale[j] * dq[j];
            let lo = (e[j] / MAX_STEP_FACTOR).max(MODULUS_BOUNDS[j].0);
            let hi = (e[j] * MAX_STEP_FACTOR).min(MODULUS_BOUNDS[j].1);
            let wanted = if proposed.is_finite() {
                proposed
            } else {
                f64::INFINITY
            };
            next[j] = wanted.clamp(lo, hi);
            let beyond = wanted < MODULUS_BOUNDS[j].0 || wanted > MODULUS_BOUNDS[j].1;
            at_bound[j] = if beyond { at_bound[j] + 1 } else { 0 };
            if at_bound[j] >= BOUND_PATIENCE {
                let errs = [0, 1, 2].map(|i| f[i] / target[i] - 1.0);
                return Err(Error::Input(format!(
                    "the membrane wall cannot reach the measured modes: after {iterations} iterations at axial {:.2} / torsion {:.2} / (1,0) {:.2} Hz undamped (targets {:.2} / {:.2} / {:.2} Hz from measured_modes by Eq. 25, errors {:+.1} / {:+.1} / {:+.1} %), the Newton step asks {} times running for {} = {:.3e} Pa, outside [{:.1e}, {:.1e}] Pa (softer than any vulcanized rubber or stiffer than steel). Check measured_modes ({} pairs with that modulus), or calibrate with sidewall.model = \"springs\"",
                    f[0], f[1], f[2], target[0], target[1], target[2],
                    100.0 * errs[0], 100.0 * errs[1], 100.0 * errs[2],
                    BOUND_PATIENCE, MODULUS_KEYS[j], wanted, MODULUS_BOUNDS[j].0, MODULUS_BOUNDS[j].1,
                    target_names[j]
                )));
            }
        }
        iterations += 1;
        // where the three modes are not all identified at the new moduli (a mode lost in a
        // crossing), halve the step in ln E, at most three times
        let mut attempt = 0;
        let f_next = loop {
            match analyse(next, iterations, MembraneStepKind::Iterate) {
                Ok(v) => break v,
                Err(err) if attempt < 3 && !err.is_bad_input() => {
                    attempt += 1;
                    next = [0, 1, 2].map(|j| (e[j] * next[j]).sqrt());
                }
                Err(err) => return Err(err),
            }
        };
        // Broyden's update on the scaled moduli
        let dqs = [0, 1, 2].map(|j| (next[j] - e[j]) / scale[j]);
        let norm2: f64 = dqs.iter().map(|v| v * v).sum();
        if norm2 > 0.0 {
            for i in 0..3 {
                let dy = f_next[i] * f_next[i] - f[i] * f[i];
                let predicted: f64 = (0..3).map(|j| jac[i][j] * dqs[j]).sum();
                for j in 0..3 {
                    jac[i][j] += (dy - predicted) * dqs[j] / norm2;
                }
            }
        }
        reprobe = max_error(&f_next) > 0.5 * max_error(&f);
        e = next;
        f = f_next;
        converged = converged_at(&f);
    }
    if !converged {
        if let Some(j) = (0..3).find(|&j| at_bound[j] > 0) {
            return Err(Error::Input(format!(
                "the membrane wall cannot reach the measured modes: not converged in {iterations} iterations (errors {:+.2} / {:+.2} / {:+.2} %) with {} held at its bound [{:.1e}, {:.1e}] Pa. Check measured_modes ({} pairs with that modulus), or calibrate with sidewall.model = \"springs\"",
                100.0 * (f[0] / target[0] - 1.0),
                100.0 * (f[1] / target[1] - 1.0),
                100.0 * (f[2] / target[2] - 1.0),
                MODULUS_KEYS[j],
                MODULUS_BOUNDS[j].0,
                MODULUS_BOUNDS[j].1,
                target_names[j]
            )));
        }
    }
    // d ln f_i / d ln E_j = J_ij (E_j / E_j0) / (2 f_i^2)
    let log_sensitivities =
        [0, 1, 2].map(|i| [0, 1, 2].map(|j| jac[i][j] * (e[j] / scale[j]) / (2.0 * f[i] * f[i])));
    let calibrated = initial.with_calibrated(e);
    let damped = calibration_modes(
        &calibrated.applied_to(config),
        params.variant,
        params.structural_modes,
    )
    .ok();
    let change = |a: f64, b: f64| 100.0 * (b / a - 1.0);
    let (a0, a1) = (initial.as_array(), calibrated.as_array());
    Ok(MembraneCalibrationReport {
        variant: params.variant.name().to_string(),
        measured_hz: measured,
        target_undamped_hz: target,
        damped,
        initial,
        calibrated,
        change_percent: [0, 1, 2].map(|j| change(a0[j], a1[j])),
        steps,
        iterations,
        jacobian_probes: probes,
        log_sensitivities,
        converged,
        seconds: start.elapsed().as_secs_f64(),
    })
}

impl MembraneCalibrationReport {
    /// The final iterate (the last analysis that was not a probe).
    pub fn last(&self) -> &MembraneCalibrationStep {
        self.steps
            .iter()
            .rev()
            .find(|s| s.kind == MembraneStepKind::Iterate)
            .expect("a calibration has at least one iterate")
    }

    /// `config` with the calibrated moduli in `[sidewall.membrane]` (a config that `--config`
    /// accepts).
    pub fn apply_to(&self, config: &Config) -> Result<Config> {
        let c = self.calibrated.applied_to(config);
        c.validate().map_err(Error::Config)?;
        Ok(c)
    }

    /// One row per modulus: initial, calibrated, change; the mode it is paired with, its
    /// measured damped frequency, the undamped target (Eq. 25) and the model's undamped
    /// frequency; the model's damped frequency and damping ratio with the wall's loss factor.
    pub fn table(&self) -> crate::post::table::Table {
        let mut t = crate::post::table::Table::new([
            "modulus",
            "initial_pa",
            "calibrated_pa",
            "change_percent",
            "mode",
            "measured_hz",
            "target_undamped_hz",
            "model_undamped_hz",
            "error_percent",
            "model_damped_hz",
            "model_damping_ratio",
        ]);
        let last = self.last();
        let modes = ["axial", "torsion", "(1,0)"];
        let (init, cal) = (self.initial.as_array(), self.calibrated.as_array());
        let damped = self.damped.map(|d| {
            (
                [d.axial_hz, d.torsion_hz, d.translation_hz],
                d.damping_ratios,
            )
        });
        for i in 0..3 {
            t.push([
                MODULUS_KEYS[i]
                    .trim_start_matches("sidewall.membrane.")
                    .to_string(),
                format!("{:.5e}", init[i]),
                format!("{:.5e}", cal[i]),
                format!("{:+.2}", self.change_percent[i]),
                modes[i].to_string(),
                format!("{:.2}", self.measured_hz[i]),
                format!("{:.3}", self.target_undamped_hz[i]),
                format!("{:.3}", last.frequencies_hz[i]),
                format!("{:+.3}", 100.0 * last.errors[i]),
                damped.map_or("-".into(), |d| format!("{:.3}", d.0[i])),
                damped.map_or("-".into(), |d| format!("{:.4}", d.1[i])),
            ]);
        }
        t
    }

    /// The human summary.
    pub fn to_text(&self) -> String {
        let first = &self.steps[0];
        let s = &self.log_sensitivities;
        format!(
            "membrane sidewall calibrated on the {} model (Section 4.1 applied to the wall's moduli; undamped frequencies, Eq. 25) in {} Newton iterations, {} analyses ({} Jacobian probes), {:.1} s{}\n\
             hoop modulus (with the meridional): {:.4e} -> {:.4e} Pa\n\
             starting moduli gave axial {:.3} / torsion {:.3} / (1,0) {:.3} Hz undamped (targets {:.3} / {:.3} / {:.3} Hz)\n\
             d ln f / d ln E at the end (rows axial, torsion, (1,0); columns membrane, shear, bending): [{:.3} {:.3} {:.3}; {:.3} {:.3} {:.3}; {:.3} {:.3} {:.3}]\n\n{}",
            self.variant,
            self.iterations,
            self.steps.len(),
            self.jacobian_probes,
            self.seconds,
            if self.converged { "" } else { " -- NOT CONVERGED" },
            self.initial.circumferential_modulus,
            self.calibrated.circumferential_modulus,
            first.frequencies_hz[0],
            first.frequencies_hz[1],
            first.frequencies_hz[2],
            self.target_undamped_hz[0],
            self.target_undamped_hz[1],
            self.target_undamped_hz[2],
            s[0][0], s[0][1], s[0][2], s[1][0], s[1][1], s[1][2], s[2][0], s[2][1], s[2][2],
            self.table().to_text()
        )
    }
}

/// A calibration of either sidewall model: what [`calibrate_sidewall`] returns.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum SidewallCalibration {
    /// The springs' k_a, k_theta, k_3 ([`calibrate`]).
    Springs(CalibrationReport),
    /// The membrane wall's moduli ([`calibrate_membrane`]).
    Membrane(MembraneCalibrationReport),
}

/// Calibrates the sidewall model `config` selects against the three measured modes: the
/// springs ([`calibrate`]) or the membrane wall ([`calibrate_membrane`]).
pub fn calibrate_sidewall(
    config: &Config,
    params: &CalibrationParams,
) -> Result<SidewallCalibration> {
    match config.sidewall.model {
        SidewallModel::Membrane => {
            calibrate_membrane(config, params).map(SidewallCalibration::Membrane)
        }
        _ => calibrate(config, params).map(SidewallCalibration::Springs),
    }
}

impl SidewallCalibration {
    /// The variant it ran on.
    pub fn variant(&self) -> &str {
        match self {
            SidewallCalibration::Springs(r) => &r.variant,
            SidewallCalibration::Membrane(r) => &r.variant,
        }
    }

    /// Whether the tolerance was reached.
    pub fn converged(&self) -> bool {
        match self {
            SidewallCalibration::Springs(r) => r.converged,
            SidewallCalibration::Membrane(r) => r.converged,
        }
    }

    /// `config` with the calibrated values written explicitly.
    pub fn apply_to(&self, config: &Config) -> Result<Config> {
        match self {
            SidewallCalibration::Springs(r) => r.apply_to(config),
            SidewallCalibration::Membrane(r) => r.apply_to(config),
        }
    }

    /// The result table.
    pub fn table(&self) -> crate::post::table::Table {
        match self {
            SidewallCalibration::Springs(r) => r.table(),
            SidewallCalibration::Membrane(r) => r.table(),
        }
    }

    /// The human summary.
    pub fn to_text(&self) -> String {
        match self {
            SidewallCalibration::Springs(r) => r.to_text(),
            SidewallCalibration::Membrane(r) => r.to_text(),
        }
    }

    /// The comment line of a written calibrated config.
    pub fn config_header(&self) -> String {
        match self {
            SidewallCalibration::Springs(r) => format!(
                "# tyrering calibrate: sidewall stiffness updated on the {} model (Section 4.1)",
                r.variant
            ),
            SidewallCalibration::Membrane(r) => format!(
                "# tyrering calibrate: membrane wall moduli (E_m with E_theta, G, E_b) updated on the {} model (Section 4.1)",
                r.variant
            ),
        }
    }
}
