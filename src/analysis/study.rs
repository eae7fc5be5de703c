//! Design studies (`tyrering sweep`): many analyses of one design with some config keys varied,
//! every run's modes tracked onto the nominal design's ([`super::tracking`]).
//!
//! Two designs of experiments:
//!
//! - a **full-factorial grid**: each factor `KEY=START:STOP:N` takes `N` equally spaced values
//!   from `START` to `STOP` (both included), and every combination is run (the last factor
//!   varies fastest);
//! - a **Latin hypercube** of `samples` runs (McKay, Beckman & Conover, Technometrics 21 (1979)
//!   239-245): each factor's probability range is cut into `samples` equal strata, each stratum
//!   is sampled once at a uniformly random point inside it, and the strata of the factors are
//!   paired by independent random permutations. A value is the factor's quantile at the point:
//!   `normal(MEAN,SD)` through the inverse normal CDF ([`normal_quantile`]), `uniform(A,B)`
//!   linearly. The generator is ChaCha8 seeded by `seed`, so a seed reproduces the samples.
//!
//! Each factor key is a config key exactly as `--set` takes it, and every run's config is
//! the base config with `KEY=value` overrides applied and validated as `--set` does it
//! ([`Config::from_toml_str`]): the runs are the `--set` runs one by one. All run configs are
//! validated before the first run, so a bad key or a value outside the validated bounds stops
//! the study with a clear error (bad input) and nothing is computed.
//!
//! Runs go in parallel on rayon's pool; the analyses' own parallel loops (the harmonics) nest in
//! the same pool, so the cores are never oversubscribed. A run that fails (a non-convergent
//! prestate, an invalid combination the per-key checks cannot see) is reported with its reason
//! and the study goes on.

use std::sync::Arc;
use std::time::Instant;

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};

use super::study_frf::{self, FrfPeak, FrfPeakSpec};
use super::system::{ReusableParts, Reused, SolverPath, SystemOptions, TyreSystem};
use super::tracking::{self, ModeSet};
use crate::config::{Config, SolverChoice};
use crate::error::{Error, Result};
use crate::model::Variant;
use crate::post::identify::ModeFamily;

/// Most runs a study may ask for (a grid of 10 x 10 x 10 x 10, or 10 000 samples): beyond it a
/// typo (`0:1:1000` twice) would run for hours.
pub const MAX_RUNS: usize = 10_000;

/// How one factor varies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Variation {
    /// `count` equally spaced values from `start` to `stop` (grid).
    Range {
        /// First value.
        start: f64,
        /// Last value.
        stop: f64,
        /// Number of values (1 = `start` alone).
        count: usize,
    },
    /// Normal distribution (Monte Carlo).
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        sd: f64,
    },
    /// Uniform distribution on `[low, high]` (Monte Carlo).
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
}

/// One varied config key.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Factor {
    /// The config key, as `--set` takes it (`tyre.inflation_pressure`).
    pub key: String,
    /// Its variation.
    pub variation: Variation,
}

impl Factor {
    /// Parses `KEY=START:STOP:N`, `KEY=normal(MEAN,SD)` or `KEY=uniform(A,B)`.
    pub fn parse(arg: &str) -> Result<Factor> {
        let bad = |why: &str| {
            Error::Input(format!(
                "--vary `{arg}`: {why}; use KEY=START:STOP:N, KEY=normal(MEAN,SD) or KEY=uniform(A,B)"
            ))
        };
        let (key, spec) = arg.split_once('=').ok_or_else(|| bad("no `=`"))?;
        let key = key.trim();
        if key.split('.').count() < 2 || key.split('.').any(str::is_empty) {
            return Err(bad("the key must be section.key as for --set"));
        }
        let spec = spec.trim();
        let number = |s: &str, what: &str| -> Result<f64> {
            let v: f64 = s
                .trim()
                .parse()
                .map_err(|_| bad(&format!("{what} `{}` is not a number", s.trim())))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(bad(&format!("{what} is not finite")))
            }
        };
        let args2 = |inner: &str, a: &str, b: &str| -> Result<(f64, f64)> {
            let (x, y) = inner
                .split_once(',')
                .ok_or_else(|| bad("two numbers separated by a comma are needed"))?;
            Ok((number(x, a)?, number(y, b)?))
        };
        let variation = if let Some(inner) = spec
            .strip_prefix("normal(")
            .and_then(|s| s.strip_suffix(')'))
        {
            let (mean, sd) = args2(inner, "MEAN", "SD")?;
            if sd <= 0.0 {
                return Err(bad("SD must be positive"));
            }
            Variation::Normal { mean, sd }
        } else if let Some(inner) = spec
            .strip_prefix("uniform(")
            .and_then(|s| s.strip_suffix(')'))
        {
            let (low, high) = args2(inner, "A", "B")?;
            if low >= high {
                return Err(bad("A must be below B"));
            }
            Variation::Uniform { low, high }
        } else {
            let parts: Vec<&str> = spec.split(':').collect();
            if parts.len() != 3 {
                return Err(bad("expected START:STOP:N"));
            }
            let start = number(parts[0], "START")?;
            let stop = number(parts[1], "STOP")?;
            let count: usize = parts[2]
                .trim()
                .parse()
                .map_err(|_| bad(&format!("N `{}` is not a whole number", parts[2].trim())))?;
            if count == 0 {
                return Err(bad("N = 0 gives no runs; N must be at least 1"));
            }
            if count > MAX_RUNS {
                return Err(bad(&format!(
                    "N = {count} is above the limit of {MAX_RUNS} runs"
                )));
            }
            if count > 1 && start == stop {
                return Err(bad(
                    "START equals STOP with N > 1: the runs would all be the same",
                ));
            }
            Variation::Range { start, stop, count }
        };
        Ok(Factor {
            key: key.to_string(),
            variation,
        })
    }
}

/// What a study runs (serde: every field optional with the defaults below; [`StudySpec::check`]
/// refuses an empty `factors`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StudySpec {
    /// The varied keys.
    pub factors: Vec<Factor>,
    /// Monte Carlo: the number of Latin-hypercube samples; `None`: the full-factorial grid.
    pub samples: Option<usize>,
    /// Seed of the sampling.
    pub seed: u64,
    /// Model variant.
    pub variant: Variant,
    /// Damped modes too (damping ratios).
    pub damped: bool,
    /// Modes computed per run (as `tyrering modes --count`).
    pub count: usize,
    /// Modes of the nominal design up to this frequency (Hz) are tracked.
    pub f_max_hz: f64,
    /// Solver path.
    pub solver: SolverChoice,
    /// Smallest MAC with which a run's mode is taken for a nominal mode.
    pub min_mac: f64,
    /// FRF peak levels per run (`--frf`, [`super::study_frf`]).
    pub frf: Vec<FrfPeakSpec>,
    /// Exact modes (`--exact`, as `tyrering modes --exact`): `None` on the cyclic path only,
    /// `Some(true)` on both paths, `Some(false)` the reduced model's values. Applied to the
    /// nominal design and every run ([`Config::exact_modes`]).
    pub exact: Option<bool>,
    /// Each run takes over from the nominal design or the worker's previous run the parts
    /// that do not depend on the values that differ
    /// ([`TyreSystem::build_with_parts`]; bit-identical results). `false`: every run built
    /// from scratch (the old path, for comparisons). Not written to the output.
    #[serde(skip_serializing)]
    pub reuse_parts: bool,
}

impl Default for StudySpec {
    fn default() -> Self {
        StudySpec {
            factors: Vec::new(),
            samples: None,
            seed: 1,
            variant: Variant::Full,
            damped: false,
            count: 40,
            f_max_hz: 300.0,
            solver: SolverChoice::Auto,
            min_mac: 0.5,
            frf: Vec::new(),
            exact: None,
            reuse_parts: true,
        }
    }
}

impl StudySpec {
    /// Checks the request (not the config values: [`run_configs`] does) and returns the
    /// number of runs.
    pub fn check(&self) -> Result<usize> {
        if self.factors.is_empty() {
            return Err(Error::Input(
                "a study needs at least one --vary KEY=...".into(),
            ));
        }
        for (i, f) in self.factors.iter().enumerate() {
            if self.factors[..i].iter().any(|g| g.key == f.key) {
                return Err(Error::Input(format!(
                    "--vary {}: the key is varied twice; give each key once",
                    f.key
                )));
            }
        }
        if self.count == 0 {
            return Err(Error::Input("--count 0: ask for at least one mode".into()));
        }
        if !(self.f_max_hz.is_finite() && self.f_max_hz > 0.0) {
            return Err(Error::Input(format!(
                "--f-max {}: give a positive frequency in Hz",
                self.f_max_hz
            )));
        }
        if !(self.min_mac > 0.0 && self.min_mac <= 1.0) {
            return Err(Error::Input(format!(
                "--min-mac {}: a MAC threshold is in (0, 1]",
                self.min_mac
            )));
        }
        match self.samples {
            None => {
                let mut runs: usize = 1;
                for f in &self.factors {
                    match f.variation {
                        Variation::Range { count, .. } => {
                            runs = runs.saturating_mul(count);
                        }
                        _ => {
                            return Err(Error::Input(format!(
                                "--vary {}: a distribution needs --samples N (Monte Carlo); a grid takes START:STOP:N",
                                f.key
                            )))
                        }
                    }
                }
                if runs > MAX_RUNS {
                    return Err(Error::Input(format!(
                        "the grid has {runs} runs, above the limit of {MAX_RUNS}; use fewer values per key"
                    )));
                }
                Ok(runs)
            }
            Some(n) => {
                if n == 0 {
                    return Err(Error::Input(
                        "--samples 0 gives no runs; ask for at least 1".into(),
                    ));
                }
                if n > MAX_RUNS {
                    return Err(Error::Input(format!(
                        "--samples {n} is above the limit of {MAX_RUNS} runs"
                    )));
                }
                if let Some(f) = self
                    .factors
                    .iter()
                    .find(|f| matches!(f.variation, Variation::Range { .. }))
                {
                    return Err(Error::Input(format!(
                        "--vary {}: with --samples each key takes a distribution, normal(MEAN,SD) or uniform(A,B)",
                        f.key
                    )));
                }
                Ok(n)
            }
        }
    }

    /// The factor values of every run (run-major).
    pub fn design_points(&self) -> Result<Vec<Vec<f64>>> {
        let runs = self.check()?;
        match self.samples {
            None => {
                let axes: Vec<Vec<f64>> = self
                    .factors
                    .iter()
                    .map(|f| match f.variation {
                        Variation::Range { start, stop, count } => grid_values(start, stop, count),
                        _ => unreachable!("checked"),
                    })
                    .collect();
                let mut points = Vec::with_capacity(runs);
                for r in 0..runs {
                    let mut rest = r;
                    let mut p = vec![0.0; axes.len()];
                    for (k, axis) in axes.iter().enumerate().rev() {
                        p[k] = axis[rest % axis.len()];
                        rest /= axis.len();
                    }
                    points.push(p);
                }
                Ok(points)
            }
            Some(n) => Ok(latin_hypercube(&self.factors, n, self.seed)),
        }
    }
}

/// `count` equally spaced values from `start` to `stop`, both ends exact.
pub fn grid_values(start: f64, stop: f64, count: usize) -> Vec<f64> {
    if count == 1 {
        return vec![start];
    }
    (0..count)
        .map(|i| {
            if i == count - 1 {
                stop
            } else {
                start + (stop - start) * i as f64 / (count - 1) as f64
            }
        })
        .collect()
}

/// Latin-hypercube samples (module docs): `n` points of the factors' distributions.
pub fn latin_hypercube(factors: &[Factor], n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut points = vec![vec![0.0; factors.len()]; n];
    for (k, f) in factors.iter().enumerate() {
        let mut strata: Vec<usize> = (0..n).collect();
        strata.shuffle(&mut rng);
        for (i, &s) in strata.iter().enumerate() {
            // a point strictly inside the stratum (0 and 1 have no normal quantile)
            let u = ((s as f64 + rng.random::<f64>()) / n as f64).clamp(1e-12, 1.0 - 1e-12);
            points[i][k] = match f.variation {
                Variation::Normal { mean, sd } => mean + sd * normal_quantile(u),
                Variation::Uniform { low, high } => low + (high - low) * u,
                Variation::Range { start, stop, .. } => start + (stop - start) * u,
            };
        }
    }
    points
}

/// The standard normal quantile `Phi^-1(p)`, `0 < p < 1`: P. J. Acklam's rational
/// approximation (2003, relative error 1.15e-9), refined by one step of Halley's method on
/// `Phi(x) - p` with `Phi(x) = erfc(-x / sqrt 2) / 2`, which gives full double precision.
pub fn normal_quantile(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969_683_028_665_376e1,
        2.209_460_984_245_205e2,
        -2.759_285_104_469_687e2,
        1.383_577_518_672_69e2,
        -3.066_479_806_614_716e1,
        2.506_628_277_459_239,
    ];
    const B: [f64; 5] = [
        -5.447_609_879_822_406e1,
        1.615_858_368_580_409e2,
        -1.556_989_798_598_866e2,
        6.680_131_188_771_972e1,
        -1.328_068_155_288_572e1,
    ];
    const C: [f64; 6] = [
        -7.784_894_002_430_293e-3,
        -3.223_964_580_411_365e-1,
        -2.400_758_277_161_838,
        -2.549_732_539_343_734,
        4.374_664_141_464_968,
        2.938_163_982_698_783,
    ];
    const D: [f64; 4] = [
        7.784_695_709_041_462e-3,
        3.224_671_290_700_398e-1,
        2.445_134_137_142_996,
        3.754_408_661_907_416,
    ];
    let p_low = 0.02425;
    let x = if p < p_low {
        let q = (-2.0 * p.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    } else if p <= 1.0 - p_low {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        let q = (-2.0 * (1.0 - p).ln()).sqrt();
        -(((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    let e = 0.5 * libm::erfc(-x / std::f64::consts::SQRT_2) - p;
    let u = e * (2.0 * std::f64::consts::PI).sqrt() * (0.5 * x * x).exp();
    x - u / (1.0 + 0.5 * x * u)
}

/// The `--set` text of a factor value: a whole number without a decimal point (so integer
/// keys such as mesh divisions take it), anything else in Rust's shortest round-trip form.
pub fn format_value(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:?}")
    }
}

/// The overrides of one run: `KEY=value` for each factor.
pub fn run_overrides(spec: &StudySpec, point: &[f64]) -> Vec<String> {
    spec.factors
        .iter()
        .zip(point)
        .map(|(f, &v)| format!("{}={}", f.key, format_value(v)))
        .collect()
}

/// The base config with `overrides` applied and validated exactly as `--set` applies them,
/// and the solver path set.
pub fn config_with(base: &Config, overrides: &[String], solver: SolverChoice) -> Result<Config> {
    let mut c = Config::from_toml_str(&base.to_toml_string(), "<study base>", overrides)?;
    c.solver = solver;
    Ok(c)
}

/// The validated config of every run, or the first invalid run's error (naming the run and
/// the values).
pub fn run_configs(base: &Config, spec: &StudySpec, points: &[Vec<f64>]) -> Result<Vec<Config>> {
    points
        .iter()
        .enumerate()
        .map(|(r, p)| {
            let o = run_overrides(spec, p);
            let mut c = config_with(base, &o, spec.solver).map_err(|e| {
                Error::Input(format!(
                    "run {} ({}): {e}; choose values inside the key's valid range",
                    r + 1,
                    o.join(", ")
                ))
            })?;
            // not a file key: the TOML round trip of `config_with` drops it
            c.exact_modes = spec.exact;
            Ok(c)
        })
        .collect()
}

/// A mode of the nominal design.
#[derive(Debug, Clone, Serialize)]
pub struct NominalMode {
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
    /// Nominal frequency (Hz).
    pub frequency_hz: f64,
    /// Nominal damping ratio (`damped`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
}

/// A nominal mode in one run.
#[derive(Debug, Clone, Serialize)]
pub struct RunMode {
    /// Natural frequency (Hz); `None` when the mode was not found.
    pub frequency_hz: Option<f64>,
    /// Damping ratio (`damped`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damping_ratio: Option<f64>,
    /// MAC with the nominal mode.
    pub mac: Option<f64>,
    /// The run's own label of the mode (it may differ from the nominal one).
    pub run_label: Option<String>,
    /// 0-based index of the mode in the run's own table.
    pub run_entry: Option<usize>,
}

/// One `--frf` spec in one run.
#[derive(Debug, Clone, Serialize)]
pub struct RunFrf {
    /// The peak; `None` when the FRF failed.
    pub peak: Option<FrfPeak>,
    /// Why it failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RunStatus {
    /// The analysis ran.
    Ok,
    /// The analysis failed (`message` says why).
    Failed,
}

/// One run of a study.
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    /// 1-based run number.
    pub run: usize,
    /// The factor values.
    pub values: Vec<f64>,
    /// Status.
    pub status: RunStatus,
    /// The reason of a failure.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
    /// The nominal modes, in the nominal table's order.
    pub modes: Vec<RunMode>,
    /// The FRF peaks, one per `--frf` spec (empty when the modes failed).
    pub frf: Vec<RunFrf>,
    /// Nominal modes not found in this run.
    pub untracked: usize,
    /// Wall-clock seconds of the run.
    pub time_s: f64,
    /// The parts the run's system took over ([`StudySpec::reuse_parts`]); not written.
    #[serde(skip)]
    pub reused: Reused,
}

/// The result of a study.
#[derive(Debug, Clone, Serialize)]
pub struct SweepResult {
    /// The request.
    pub spec: StudySpec,
    /// The varied keys.
    pub keys: Vec<String>,
    /// The nominal design's modes (up to `f_max_hz`).
    pub nominal: Vec<NominalMode>,
    /// The nominal design's solver path.
    pub solver: SolverPath,
    /// The nominal design's FRF peaks, one per `--frf` spec.
    pub nominal_frf: Vec<FrfPeak>,
    /// Every run.
    pub runs: Vec<RunResult>,
    /// Wall-clock seconds of the whole study (the nominal analysis included).
    pub wall_s: f64,
}

/// Silences the analyses' own progress while the runs go (restores the reporter when
/// dropped): stages of parallel runs would fight over the terminal.
struct SilenceInner(Option<Option<Arc<dyn crate::progress::Reporter>>>);

impl Drop for SilenceInner {
    fn drop(&mut self) {
        if let Some(prev) = self.0.take() {
            crate::progress::set_reporter(prev);
        }
    }
}

/// The options of every analysis of a study.
fn system_options(spec: &StudySpec) -> SystemOptions {
    SystemOptions {
        structural_modes: spec.count,
        solver: Some(spec.solver),
        ..Default::default()
    }
}

/// Builds the system of one design and its modes.
pub fn analyse(config: &Config, spec: &StudySpec) -> Result<ModeSet> {
    analyse_with_parts(config, spec, None).map(|(set, _)| set)
}

/// [`analyse`], the system built taking over `parts` where they fit
/// ([`TyreSystem::build_with_parts`]: bit-identical); the system is returned for the next run.
pub fn analyse_with_parts(
    config: &Config,
    spec: &StudySpec,
    parts: Option<ReusableParts>,
) -> Result<(ModeSet, TyreSystem)> {
    let system = TyreSystem::build_with_parts(config, spec.variant, &system_options(spec), parts)?;
    let set = tracking::mode_set(&system, spec.count, spec.damped)?;
    Ok((set, system))
}

/// The parts the runs of a study hand on ([`StudySpec::reuse_parts`]): the nominal design's,
/// kept for the whole study and copied to every run they fit, and the most recent runs'
/// (at most [`PartsCache::RECENT`]), each moved to one run that fits it and replaced by that
/// run's own. Any run may take any entry, whichever worker ran it: the reuse is exact, so
/// the scheduling cannot change a result.
struct PartsCache {
    nominal: Option<ReusableParts>,
    recent: std::sync::Mutex<std::collections::VecDeque<ReusableParts>>,
}

impl PartsCache {
    /// Recent runs' parts kept (a 2-D grid's runs of one geometry share them; more would
    /// only hold memory).
    const RECENT: usize = 4;

    /// The best-fitting parts for a run of `config`: the symmetry and the cavity over the
    /// symmetry alone, a recent run's (moved) over the nominal design's (copied) on a tie.
    fn take(&self, config: &Config, spec: &StudySpec) -> Option<ReusableParts> {
        let options = system_options(spec);
        let score = |p: &ReusableParts| {
            let r = p.fits(config, spec.variant, &options);
            usize::from(r.meshes) + usize::from(r.cavity)
        };
        let nominal_score = self.nominal.as_ref().map_or(0, score);
        let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
        let best = (0..recent.len())
            .map(|i| (score(&recent[i]), i))
            .max_by_key(|&(s, i)| (s, std::cmp::Reverse(i)));
        match best {
            Some((s, i)) if s > 0 && s >= nominal_score => recent.remove(i),
            _ if nominal_score > 0 => {
                drop(recent);
                self.nominal.clone()
            }
            _ => None,
        }
    }

    /// Keeps a finished run's parts for the next runs.
    fn put(&self, parts: ReusableParts) {
        let mut recent = self.recent.lock().unwrap_or_else(|e| e.into_inner());
        recent.push_front(parts);
        recent.truncate(Self::RECENT);
    }
}

/// The nominal modes (below `f_max_hz`) of a mode set.
fn nominal_subset(set: &ModeSet, f_max_hz: f64) -> ModeSet {
    let keep: Vec<usize> = (0..set.entries.len())
        .filter(|&i| set.entries[i].frequency_hz <= f_max_hz)
        .collect();
    ModeSet {
        entries: keep.iter().map(|&i| set.entries[i].clone()).collect(),
        shapes: keep.iter().map(|&i| set.shapes[i].clone()).collect(),
        blocks: keep.iter().map(|&i| set.blocks[i]).collect(),
    }
}

/// Runs a study on `base` (the nominal design): validates every run's config first, analyses
/// the nominal design, then every run in parallel, and tracks each run's modes onto the
/// nominal ones. A failing run is recorded, not returned as an error.
pub fn run_study(base: &Config, spec: &StudySpec) -> Result<SweepResult> {
    let t0 = Instant::now();
    let points = spec.design_points()?;
    let configs = run_configs(base, spec, &points)?;
    let mut nominal_config = base.clone();
    nominal_config.solver = spec.solver;
    nominal_config.exact_modes = spec.exact;
    let nominal_system = TyreSystem::build(&nominal_config, spec.variant, &system_options(spec))?;
    let solver = nominal_system.path.clone();
    let nominal_all = tracking::mode_set(&nominal_system, spec.count, spec.damped)?;
    let cache = PartsCache {
        nominal: spec
            .reuse_parts
            .then(|| nominal_system.into_reusable_parts()),
        recent: Default::default(),
    };
    let nominal = nominal_subset(&nominal_all, spec.f_max_hz);
    if nominal.entries.is_empty() {
        return Err(Error::Input(format!(
            "the nominal design has no mode below --f-max {} Hz",
            spec.f_max_hz
        )));
    }
    // the nominal FRFs: a point the variant does not have stops the study here, before any run
    let nominal_frf = spec
        .frf
        .iter()
        .map(|f| {
            study_frf::frf_peak(&nominal_config, spec.variant, f).map_err(|e| match e {
                Error::Input(m) => Error::Input(format!("--frf `{}`: {m}", f.name())),
                other => other,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let bar =
        crate::progress::stage_with_length(format!("{} runs", configs.len()), configs.len() as u64);
    let silence = SilenceInner(Some(crate::progress::set_reporter(Some(Arc::new(
        crate::progress::Silent,
    )))));
    use rayon::prelude::*;
    let runs: Vec<RunResult> = configs
        .par_iter()
        .zip(&points)
        .enumerate()
        .map(|(r, (config, point))| {
            let t = Instant::now();
            let mut reused = Reused::default();
            let parts = if spec.reuse_parts {
                cache.take(config, spec)
            } else {
                None
            };
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                analyse_with_parts(config, spec, parts)
            }))
            .unwrap_or_else(|_| {
                Err(Error::Solve(
                    "the analysis panicked (an internal error; please report it)".into(),
                ))
            })
            .map(|(set, system)| {
                reused = system.reused();
                if spec.reuse_parts {
                    cache.put(system.into_reusable_parts());
                }
                set
            });
            let result = match outcome {
                Ok(set) => {
                    let matches = tracking::track(&nominal, &set, spec.min_mac);
                    let modes: Vec<RunMode> = matches
                        .iter()
                        .map(|m| match m {
                            Some(m) => {
                                let e = &set.entries[m.entry];
                                RunMode {
                                    frequency_hz: Some(e.frequency_hz),
                                    damping_ratio: e.damping_ratio,
                                    mac: Some(m.mac),
                                    run_label: Some(e.label.clone()),
                                    run_entry: Some(m.entry),
                                }
                            }
                            None => RunMode {
                                frequency_hz: None,
                                damping_ratio: None,
                                mac: None,
                                run_label: None,
                                run_entry: None,
                            },
                        })
                        .collect();
                    let frf: Vec<RunFrf> = spec
                        .frf
                        .iter()
                        .map(|f| {
                            match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                                study_frf::frf_peak(config, spec.variant, f)
                            })) {
                                Ok(Ok(peak)) => RunFrf {
                                    peak: Some(peak),
                                    message: None,
                                },
                                Ok(Err(e)) => RunFrf {
                                    peak: None,
                                    message: Some(e.to_string()),
                                },
                                Err(_) => RunFrf {
                                    peak: None,
                                    message: Some(
                                        "the FRF panicked (an internal error; please report it)"
                                            .into(),
                                    ),
                                },
                            }
                        })
                        .collect();
                    let failed_frf: Vec<String> = spec
                        .frf
                        .iter()
                        .zip(&frf)
                        .filter_map(|(f, x)| {
                            x.message
                                .as_ref()
                                .map(|m| format!("FRF `{}` failed: {m}", f.name()))
                        })
                        .collect();
                    RunResult {
                        run: r + 1,
                        values: point.clone(),
                        status: if failed_frf.is_empty() {
                            RunStatus::Ok
                        } else {
                            RunStatus::Failed
                        },
                        message: (!failed_frf.is_empty()).then(|| failed_frf.join("; ")),
                        untracked: modes.iter().filter(|m| m.frequency_hz.is_none()).count(),
                        modes,
                        frf,
                        time_s: t.elapsed().as_secs_f64(),
                        reused,
                    }
                }
                Err(e) => RunResult {
                    run: r + 1,
                    values: point.clone(),
                    status: RunStatus::Failed,
                    message: Some(e.to_string()),
                    modes: Vec::new(),
                    frf: Vec::new(),
                    untracked: 0,
                    time_s: t.elapsed().as_secs_f64(),
                    reused,
                },
            };
            bar.inc(1);
            result
        })
        .collect();
    drop(silence);
    drop(bar);
    Ok(SweepResult {
        keys: spec.factors.iter().map(|f| f.key.clone()).collect(),
        nominal: nominal
            .entries
            .iter()
            .map(|e| NominalMode {
                label: e.label.clone(),
                family: e.family,
                n: e.n,
                a: e.a,
                multiplicity: e.multiplicity,
                frequency_hz: e.frequency_hz,
                damping_ratio: e.damping_ratio,
            })
            .collect(),
        solver,
        nominal_frf,
        spec: spec.clone(),
        runs,
        wall_s: t0.elapsed().as_secs_f64(),
    })
}

/// A family's name as in the mode tables.
pub fn family_name(f: ModeFamily) -> String {
    format!("{f:?}").to_lowercase()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_quantile_inverts_the_cdf() {
        for &p in &[1e-10, 1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.975, 0.999_9] {
            let x = normal_quantile(p);
            let back = 0.5 * libm::erfc(-x / std::f64::consts::SQRT_2);
            assert!((back / p - 1.0).abs() < 1e-13, "{p}: {back}");
        }
        // textbook values (Abramowitz & Stegun Table 26.5)
        assert!((normal_quantile(0.975) - 1.959_963_984_540_054).abs() < 1e-13);
        assert!(normal_quantile(0.5).abs() < 1e-15);
    }

    #[test]
    fn latin_hypercube_puts_one_sample_in_every_stratum_and_repeats_with_its_seed() {
        let f = vec![
            Factor::parse("a.b=uniform(0,1)").unwrap(),
            Factor::parse("a.c=normal(10,2)").unwrap(),
        ];
        let n = 50;
        let p = latin_hypercube(&f, n, 7);
        let mut strata: Vec<usize> = p.iter().map(|x| (x[0] * n as f64) as usize).collect();
        strata.sort();
        assert_eq!(strata, (0..n).collect::<Vec<_>>());
        assert_eq!(p, latin_hypercube(&f, n, 7));
        assert_ne!(p, latin_hypercube(&f, n, 8));
        let mean = p.iter().map(|x| x[1]).sum::<f64>() / n as f64;
        assert!((mean - 10.0).abs() < 0.2, "{mean}");
    }

    #[test]
    fn vary_arguments_are_parsed_and_bad_ones_named() {
        let f = Factor::parse("tyre.inflation_pressure=1.8e5:2.6e5:9").unwrap();
        assert_eq!(
            f.variation,
            Variation::Range {
                start: 1.8e5,
                stop: 2.6e5,
                count: 9
            }
        );
        assert_eq!(grid_values(1.8e5, 2.6e5, 9)[8], 2.6e5);
        for bad in [
            "tyre.inflation_pressure=1:2:0",
            "tyre.inflation_pressure=1:2",
            "inflation_pressure=1:2:3",
            "tyre.inflation_pressure=normal(1,-1)",
            "tyre.inflation_pressure=uniform(2,1)",
            "tyre.inflation_pressure=a:2:3",
        ] {
            let e = Factor::parse(bad).unwrap_err();
            assert!(
                e.is_bad_input() && e.to_string().contains("--vary"),
                "{bad}: {e}"
            );
        }
        assert_eq!(format_value(90.0), "90");
        assert_eq!(format_value(0.0141), "0.0141");
    }
}
