//! FE-based update of the sidewall stiffness (Section 4.1): the analytical parameterization
//! (Section 3.3, Eqs. 19-22, 25) treats the treadband as a rigid ring on the wheel's rigid
//! hub; on the full FE model (flexible ring and wheel, cavity) the three measured modes come
//! out somewhat off. The paper updates "the axial, tangential and radial sidewall stiffness
//! ... such that the damped natural frequencies of the axial, the torsional and the (1,0)
//! mode agree with the measured values"; so does [`calibrate`].
//!
//! # Iteration
//!
//! Each of the three modes is governed mainly by one stiffness: the axial mode by the axial
//! stiffness `k_a` (Eq. 22: `rho h w^2 = k_a`), the torsion mode by the tangential stiffness
//! `k_theta` (Eq. 19), and the (1,0) mode by `(k_3 + k_theta) / 2` (Eq. 21), so by the
//! radial stiffness `k_3` once `k_theta` is fixed. The update is a Newton step on
//! `ln f_i(ln k_i)` with the diagonal sensitivities
//!
//! ```text
//!   s_i = d ln f_i / d ln k_i,     ln k_i <- ln k_i + (ln f_i* - ln f_i) / s_i,
//! ```
//!
//! starting from the rigid-ring values (`s = 1/2` for `k_a` and `k_theta`, `s = k_3 / (2
//! (k_3 + k_theta))` for `k_3`, from Eqs. 21-22) and replaced by secant estimates from the
//! previous iterate once one exists (the paper's "axial -> k_a, torsion -> k_theta, then (1,0)
//! -> k_3, iterated to convergence"; all three move each iteration). The damping constants
//! stay those of the parameterization (Eq. 25): the paper updates only the stiffness.

use serde::Serialize;

use super::system::{SystemOptions, TyreSystem};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::model::Variant;

/// How to calibrate.
#[derive(Debug, Clone)]
pub struct CalibrationParams {
    /// Model variant the frequencies are matched on (the paper: the full model).
    pub variant: Variant,
    /// Convergence: the largest relative frequency error of the three modes.
    pub tolerance: f64,
    /// Iteration limit (each iteration is one build and damped modal analysis).
    pub max_iterations: usize,
    /// Structural modes in the basis of each analysis (the three modes are below 100 Hz, but
    /// the damped (1,0) frequency of the full model needs about 40: with 30 it sits 0.07 %
    /// below its converged value, with 40 and 80 the same to 1e-5).
    pub structural_modes: usize,
    /// Report progress on stderr.
    pub progress: bool,
}

impl Default for CalibrationParams {
    fn default() -> Self {
        CalibrationParams {
            variant: Variant::Full,
            tolerance: 2e-4,
            max_iterations: 12,
            structural_modes: 40,
            progress: false,
        }
    }
}

/// The three sidewall stiffnesses per unit ring area (N/m3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SidewallStiffness {
    /// Axial stiffness k_a.
    pub axial: f64,
    /// Tangential stiffness k_theta.
    pub tangential: f64,
    /// Radial stiffness k_3.
    pub radial: f64,
}

impl SidewallStiffness {
    fn as_array(&self) -> [f64; 3] {
        [self.axial, self.tangential, self.radial]
    }

    fn from_array(a: [f64; 3]) -> Self {
        SidewallStiffness {
            axial: a[0],
            tangential: a[1],
            radial: a[2],
        }
    }
}

/// The damped frequency (Hz) and damping ratio of the three calibration modes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CalibrationModes {
    /// Axial mode (Hz).
    pub axial_hz: f64,
    /// Torsion mode (Hz).
    pub torsion_hz: f64,
    /// (1,0) mode (Hz).
    pub translation_hz: f64,
    /// Damping ratios (axial, torsion, (1,0)).
    pub damping_ratios: [f64; 3],
}

impl CalibrationModes {
    fn as_array(&self) -> [f64; 3] {
        [self.axial_hz, self.torsion_hz, self.translation_hz]
    }
}

/// One iteration: the stiffness analysed and the damped frequencies it gave.
#[derive(Debug, Clone, Serialize)]
pub struct CalibrationStep {
    /// Iteration (0 = the analytical parameterization).
    pub iteration: usize,
    /// Stiffness analysed.
    pub stiffness: SidewallStiffness,
    /// Damped frequencies and damping ratios obtained.
    pub modes: CalibrationModes,
    /// Relative errors against the measured frequencies (axial, torsion, (1,0)).
    pub errors: [f64; 3],
    /// Seconds for this analysis.
    pub seconds: f64,
}

/// The outcome of [`calibrate`].
#[derive(Debug, Clone, Serialize)]
pub struct CalibrationReport {
    /// Variant the calibration ran on.
    pub variant: String,
    /// Measured damped frequencies (Hz): axial, torsion, (1,0) (Table 4).
    pub measured_hz: [f64; 3],
    /// The analytical parameterization (Eqs. 19-22, 25; Table 5).
    pub initial: SidewallStiffness,
    /// The calibrated stiffness.
    pub calibrated: SidewallStiffness,
    /// Change of each stiffness (percent of the initial value): axial, tangential, radial.
    pub change_percent: [f64; 3],
    /// Every iteration.
    pub steps: Vec<CalibrationStep>,
    /// Whether the tolerance was reached.
    pub converged: bool,
    /// Seconds in total.
    pub seconds: f64,
}

impl CalibrationReport {
    /// The final iterate.
    pub fn last(&self) -> &CalibrationStep {
        self.steps
            .last()
            .expect("a calibration has at least one step")
    }

    /// `config` with the calibrated stiffness and the parameterization's damping written
    /// explicitly into `[sidewall]` (a config that `--config` accepts).
    pub fn apply_to(&self, config: &Config) -> Result<Config> {
        let sp = config.sidewall_parameters().map_err(Error::Config)?;
        let mut c = config.clone();
        c.sidewall.axial_stiffness = Some(self.calibrated.axial);
        c.sidewall.tangential_stiffness = Some(self.calibrated.tangential);
        c.sidewall.radial_stiffness = Some(self.calibrated.radial);
        c.sidewall.axial_damping = Some(sp.axial_damping);
        c.sidewall.tangential_damping = Some(sp.tangential_damping);
        c.sidewall.radial_damping = Some(sp.radial_damping);
        c.validate().map_err(Error::Config)?;
        Ok(c)
    }
}

fn with_stiffness(config: &Config, k: &SidewallStiffness) -> Config {
    let mut c = config.clone();
    c.sidewall.axial_stiffness = Some(k.axial);
    c.sidewall.tangential_stiffness = Some(k.tangential);
    c.sidewall.radial_stiffness = Some(k.radial);
    c
}

/// The damped axial, torsion and (1,0) modes of `config` on `variant` (Section 4.1): complex
/// modes of the reduced damped system, paired with the identified undamped modes.
pub fn calibration_modes(
    config: &Config,
    variant: Variant,
    structural_modes: usize,
) -> Result<CalibrationModes> {
    Ok(calibration_modes_reusing(config, variant, structural_modes, None)?.0)
}

/// [`calibration_modes`] on a system built from the parts of `previous` (the system of the
/// previous iterate) that the spring stiffnesses do not change
/// ([`TyreSystem::build_reusing`], bit-identical), and that system for the next iterate.
pub fn calibration_modes_reusing(
    config: &Config,
    variant: Variant,
    structural_modes: usize,
    previous: Option<TyreSystem>,
) -> Result<(CalibrationModes, TyreSystem)> {
    let system = TyreSystem::build_reusing(
        config,
        variant,
        &SystemOptions {
            structural_modes,
            ..Default::default()
        },
        previous,
    )?;
    let undamped = system.undamped_modes()?;
    let complex = system.complex_modes()?;
    let matched = system.match_complex(&undamped, &complex);
    // the three calibration modes, refined to exact eigenpairs when the system refines
    let labels = ["axial", "torsion", "(1,0)"];
    let mut picked: Vec<Option<crate::solve::reduced::ComplexMode>> = labels
        .iter()
        .map(|label| {
            undamped
                .iter()
                .zip(&matched)
                .find(|(m, _)| m.id.label == *label)
                .and_then(|(_, j)| j.map(|j| complex[j].clone()))
        })
        .collect();
    if system.refine {
        let mut found: Vec<crate::solve::reduced::ComplexMode> =
            picked.iter().flatten().cloned().collect();
        system.refine_complex_modes(&mut found, &Default::default(), false)?;
        let mut found = found.into_iter();
        for p in &mut picked {
            if p.is_some() {
                *p = found.next();
            }
        }
    }
    let find = |label: &str| -> Result<(f64, f64)> {
        labels
            .iter()
            .zip(&picked)
            .find(|(l, _)| **l == label)
            .and_then(|(_, c)| c.as_ref().map(|c| (c.damped_frequency_hz, c.damping_ratio)))
            .ok_or_else(|| {
                Error::Solve(format!(
                    "calibration: no `{label}` mode among the {} lowest modes of the {} model; raise the mode count or check the sidewall values",
                    undamped.len(),
                    variant.name()
                ))
            })
    };
    let a = find("axial")?;
    let t = find("torsion")?;
    let r = find("(1,0)")?;
    Ok((
        CalibrationModes {
            axial_hz: a.0,
            torsion_hz: t.0,
            translation_hz: r.0,
            damping_ratios: [a.1, t.1, r.1],
        },
        system,
    ))
}

/// Updates the sidewall stiffness on the FE model so the damped axial, torsion and (1,0)
/// frequencies match `config.measured_modes` (Section 4.1; see the module doc).
pub fn calibrate(config: &Config, params: &CalibrationParams) -> Result<CalibrationReport> {
    if config.sidewall.model == crate::config::SidewallModel::Membrane {
        // the update acts on the spring constants, which the membrane sidewall does not use
        return Err(Error::Input(
            "calibrate updates the spring stiffnesses k_a, k_theta, k_3 (Section 4.1); with sidewall.model = \"membrane\" they are not used and nothing would change. The membrane wall's moduli calibrate with `calibrate_membrane::calibrate_membrane` (or `calibrate_sidewall`, which picks the model's)".into(),
        ));
    }
    let start = std::time::Instant::now();
    let sp = config.sidewall_parameters().map_err(Error::Config)?;
    let initial = SidewallStiffness {
        axial: sp.axial_stiffness,
        tangential: sp.tangential_stiffness,
        radial: sp.radial_stiffness,
    };
    let mm = &config.measured_modes;
    let target = [
        mm.axial_frequency,
        mm.torsion_frequency,
        mm.translation_frequency,
    ];
    let mut k = initial.as_array();
    // rigid-ring sensitivities d ln f / d ln k (Eqs. 21-22)
    let mut sens = [0.5, 0.5, 0.5 * k[2] / (k[2] + k[1])];
    let mut steps: Vec<CalibrationStep> = Vec::new();
    let mut converged = false;
    let bar = crate::progress::stage_with_length("calibration", params.max_iterations as u64 + 1);
    // the last iterate's system: its cavity, cyclic symmetry and rim stations serve the next
    let mut previous: Option<TyreSystem> = None;
    for iteration in 0..=params.max_iterations {
        let t0 = std::time::Instant::now();
        let stiffness = SidewallStiffness::from_array(k);
        let (modes, system) = calibration_modes_reusing(
            &with_stiffness(config, &stiffness),
            params.variant,
            params.structural_modes,
            previous.take(),
        )?;
        previous = Some(system);
        let f = modes.as_array();
        let errors = [0, 1, 2].map(|i| f[i] / target[i] - 1.0);
        bar.inc(1);
        if params.progress {
            crate::progress::println(&format!(
                "calibrate {iteration}: k_a {:.4e} k_theta {:.4e} k_3 {:.4e} N/m3 -> axial {:.3} torsion {:.3} (1,0) {:.3} Hz (max error {:.2e})",
                k[0],
                k[1],
                k[2],
                f[0],
                f[1],
                f[2],
                errors.iter().fold(0.0f64, |m, e| m.max(e.abs()))
            ));
        }
        if let Some(prev) = steps.last() {
            // secant sensitivities where the step was large enough to measure them
            let fp = prev.modes.as_array();
            let kp = prev.stiffness.as_array();
            for i in 0..3 {
                let dk = (k[i] / kp[i]).ln();
                let df = (f[i] / fp[i]).ln();
                if dk.abs() > 1e-6 && (df / dk).is_finite() && df / dk > 0.05 {
                    sens[i] = df / dk;
                }
            }
        }
        steps.push(CalibrationStep {
            iteration,
            stiffness,
            modes,
            errors,
            seconds: t0.elapsed().as_secs_f64(),
        });
        if errors.iter().all(|e| e.abs() <= params.tolerance) {
            converged = true;
            break;
        }
        if iteration == params.max_iterations {
            break;
        }
        for i in 0..3 {
            k[i] *= ((target[i] / f[i]).ln() / sens[i]).exp();
        }
        if k.iter().any(|v| !v.is_finite() || *v <= 0.0) {
            return Err(Error::Solve(format!(
                "calibration diverged (stiffness {k:?}); check the measured modes"
            )));
        }
    }
    let calibrated = steps.last().expect("one step").stiffness;
    let change = |a: f64, b: f64| 100.0 * (b / a - 1.0);
    Ok(CalibrationReport {
        variant: params.variant.name().to_string(),
        measured_hz: target,
        initial,
        calibrated,
        change_percent: [
            change(initial.axial, calibrated.axial),
            change(initial.tangential, calibrated.tangential),
            change(initial.radial, calibrated.radial),
        ],
        steps,
        converged,
        seconds: start.elapsed().as_secs_f64(),
    })
}

impl CalibrationReport {
    /// One row per stiffness: initial, calibrated, change; the mode it is tuned to with its
    /// measured and final damped frequency.
    pub fn table(&self) -> crate::post::table::Table {
        let mut t = crate::post::table::Table::new([
            "stiffness",
            "initial_n_per_m3",
            "calibrated_n_per_m3",
            "change_percent",
            "mode",
            "measured_hz",
            "model_hz",
            "error_percent",
            "damping_ratio",
        ]);
        let last = self.last();
        let f = last.modes.as_array();
        let names = [
            ("axial k_a", "axial"),
            ("tangential k_theta", "torsion"),
            ("radial k_3", "(1,0)"),
        ];
        let init = self.initial.as_array();
        let cal = self.calibrated.as_array();
        for i in 0..3 {
            t.push([
                names[i].0.to_string(),
                format!("{:.5e}", init[i]),
                format!("{:.5e}", cal[i]),
                format!("{:+.2}", self.change_percent[i]),
                names[i].1.to_string(),
                format!("{:.2}", self.measured_hz[i]),
                format!("{:.3}", f[i]),
                format!("{:+.3}", 100.0 * last.errors[i]),
                format!("{:.4}", last.modes.damping_ratios[i]),
            ]);
        }
        t
    }

    /// The human summary.
    pub fn to_text(&self) -> String {
        let first = &self.steps[0];
        format!(
            "sidewall stiffness calibrated on the {} model (Section 4.1) in {} analyses, {:.1} s{}\n\
             analytical parameterization gave axial {:.3} / torsion {:.3} / (1,0) {:.3} Hz (measured {:.2} / {:.2} / {:.2} Hz)\n\n{}",
            self.variant,
            self.steps.len(),
            self.seconds,
            if self.converged { "" } else { " -- NOT CONVERGED" },
            first.modes.axial_hz,
            first.modes.torsion_hz,
            first.modes.translation_hz,
            self.measured_hz[0],
            self.measured_hz[1],
            self.measured_hz[2],
            self.table().to_text()
        )
    }
}
