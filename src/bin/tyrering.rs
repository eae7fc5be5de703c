//! The `tyrering` command line: a thin layer over the library. Every subcommand reads the
//! config (`--config`, `--set`), runs one analysis of the library, prints a table for humans on
//! stdout and writes machine-readable JSON/CSV where asked (`-` = stdout).
//!
//! Exit codes: 0 success, 2 bad input (config, arguments, input files), 1 computation failure.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use serde::Serialize;

use tyrering::analysis::rotation_frf::FrfFrame;
use tyrering::analysis::study_frf_plot;
use tyrering::analysis::{
    calibrate, calibrate_membrane, campbell, campbell_reduced, cavity, export, frf, mac, modes,
    sensitivity, study, visual, wheel,
};
use tyrering::analytical::report;
use tyrering::analytical::ring::PretensionModel;
use tyrering::config::{Config, SolverChoice, DEFAULT_TOML};
use tyrering::model::Variant;
use tyrering::post::output::{self, Target};
use tyrering::post::table::Table;
use tyrering::solve::frf::ResponseKind;
use tyrering::{Error, Result};

#[derive(Parser)]
#[command(
    name = "tyrering",
    version,
    about = "Ring-based structural tyre model for NVH up to 300 Hz",
    long_about = "Builds a physical structural model of a tyre on a wheel (treadband shell ring on \
sidewall spring-dashpots, steel wheel, air cavity) after 'Development and validation of a \
three-dimensional ring-based structural tyre model', and computes its modes, damping and \
responses. Without --config every command runs on the paper's 205/55R16 tyre at 2.2 bar."
)]
struct Cli {
    /// No progress on stderr: neither bars nor progress lines (warnings and errors stay).
    /// Bars are drawn only when stderr is a terminal anyway.
    #[arg(long, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

/// Options every analysis accepts.
#[derive(Args, Clone, Debug)]
struct Common {
    /// Config file (TOML); default: the embedded 205/55R16 of the paper (`tyrering init` writes it).
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    /// Override one config value, e.g. `--set treadband.loss_factor=0.12` (repeatable).
    #[arg(long = "set", value_name = "SECTION.KEY=VALUE")]
    set: Vec<String>,
    /// Write the result as JSON to FILE (`-` = stdout).
    #[arg(long, value_name = "FILE")]
    json: Option<String>,
    /// Write the result table as CSV to FILE (`-` = stdout).
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
}

/// The tyre spinning at a road speed.
#[derive(Args, Clone, Debug)]
struct SpeedArg {
    /// Road speed (km/h): the tyre spins at `V / r` about its axle (r = `tyre.rolling_radius`,
    /// default `tyre.outer_radius`), in place of `tyre.rotation_speed` (rad/s). Modes are
    /// reported as forward and backward waves in the rotating and the ground-fixed frame
    /// (`docs/rotation.md`); the FRF is that of a drive and responses fixed in space (`frf
    /// --frame rotating`: turning with the tyre).
    #[arg(long = "speed-kmh", value_name = "V")]
    speed_kmh: Option<f64>,
}

impl SpeedArg {
    fn apply(&self, config: &mut Config) -> Result<()> {
        if let Some(v) = self.speed_kmh {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::Input(format!(
                    "--speed-kmh {v}: give a road speed of 0 km/h or more"
                )));
            }
            config.tyre.rotation_speed =
                tyrering::model::rotation::spin_of_speed(v, config.tyre.effective_rolling_radius());
        }
        Ok(())
    }
}

/// The solver path of the modal analyses.
#[derive(Args, Clone, Debug)]
struct SolverArg {
    /// Solver path: `cyclic` solves the rotationally periodic model one circumferential
    /// harmonic at a time (the 3-D model's answers, much faster), `3d` the whole 3-D model,
    /// `auto` cyclic wherever the model is periodic (every built-in variant) else 3d.
    #[arg(long, default_value = "auto", value_parser = parse_solver)]
    solver: SolverChoice,
    /// Exact modes: refine each mode of the reduced model to an eigenpair of the full u-p
    /// equations (`auto`: on the cyclic path, where it costs milliseconds per mode; `on`: on
    /// the 3-D path too, one sparse LU of the whole model per mode; `off`: the reduced model's
    /// values). FRFs are subspace FRFs either way.
    #[arg(long, default_value = "auto", value_parser = parse_exact)]
    exact: ExactChoice,
}

/// `--exact auto|on|off`: `None`, `Some(true)`, `Some(false)`.
#[derive(Clone, Copy, Debug)]
struct ExactChoice(Option<bool>);

fn parse_exact(s: &str) -> std::result::Result<ExactChoice, String> {
    match s {
        "auto" => Ok(ExactChoice(None)),
        "on" => Ok(ExactChoice(Some(true))),
        "off" => Ok(ExactChoice(Some(false))),
        _ => Err(format!(
            "`{s}` is not an --exact choice; use auto, on or off"
        )),
    }
}

fn parse_solver(s: &str) -> std::result::Result<SolverChoice, String> {
    SolverChoice::parse(s).ok_or_else(|| format!("`{s}` is not a solver; use auto, cyclic or 3d"))
}

fn parse_frame(s: &str) -> std::result::Result<FrfFrame, String> {
    FrfFrame::parse(s).ok_or_else(|| format!("`{s}` is not a frame; use fixed or rotating"))
}

/// Outputs of `modes` for viewing.
#[derive(Args, Clone, Debug)]
struct ModeViewArgs {
    /// Write VTU/PVD files (ParaView, meshio) into DIR: the undeformed mesh, all modes as
    /// named fields, one file per mode with a .pvd collection (created if absent).
    #[arg(long, value_name = "DIR")]
    vtu: Option<PathBuf>,
    /// With --vtu: also an animation (.pvd time series over one period) of mode MODE
    /// (1-based, as numbered in the table).
    #[arg(long, value_name = "MODE", requires = "vtu")]
    animate: Option<usize>,
    /// Frames per period of the animation.
    #[arg(long, default_value_t = 24, requires = "animate")]
    frames: usize,
    /// Draw a sheet per mode (3-D view, cross-section, circumferential pattern) and an
    /// overview of all modes below --f-max into DIR (created if absent).
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
    /// Picture format of --plot: png or svg.
    #[arg(long, default_value = "png", value_parser = parse_picture_format)]
    format: visual::PictureFormat,
    /// Pictures of the modes up to this frequency (Hz).
    #[arg(long, default_value_t = 300.0)]
    f_max: f64,
    /// Write the ring's mode shapes as a universal file (datasets 15 and 55) to FILE.
    #[arg(long, value_name = "FILE")]
    uff: Option<PathBuf>,
}

impl ModeViewArgs {
    fn wanted(&self) -> bool {
        self.vtu.is_some() || self.plot.is_some() || self.uff.is_some()
    }

    /// Checks the output locations before the computation.
    fn check(&self) -> Result<()> {
        for d in [&self.vtu, &self.plot].into_iter().flatten() {
            if d.exists() && !d.is_dir() {
                return Err(Error::Input(format!(
                    "`{}` exists and is not a directory",
                    d.display()
                )));
            }
            output::check_writable(&d.join("x")).or_else(|_| output::check_writable(d))?;
        }
        if let Some(f) = &self.uff {
            output::check_writable(f)?;
        }
        Ok(())
    }

    fn write(&self, set: &visual::VariantModes) -> Result<()> {
        let mut files = Vec::new();
        if let Some(dir) = &self.vtu {
            let opts = visual::VtuOptions {
                animate: self.animate,
                frames: self.frames,
                ..Default::default()
            };
            files.extend(visual::write_vtu(set, dir, &opts)?);
        }
        if let Some(dir) = &self.plot {
            let opts = visual::PlotOptions {
                f_max_hz: self.f_max,
                format: self.format,
                ..Default::default()
            };
            files.extend(visual::write_pictures(set, dir, &opts)?);
        }
        if let Some(f) = &self.uff {
            let ds = visual::ring_modes_uff(set, 1);
            tyrering::post::uff::write_uff(f, &ds)?;
            files.push(visual::WrittenFile {
                path: f.clone(),
                content: format!("ring shapes of {} modes (UFF 15 + 55)", set.modes.len()),
            });
        }
        for f in files {
            eprintln!("wrote {}: {}", f.path.display(), f.content);
        }
        Ok(())
    }
}

fn parse_picture_format(s: &str) -> std::result::Result<visual::PictureFormat, String> {
    visual::PictureFormat::parse(s).ok_or_else(|| format!("`{s}` is not png or svg"))
}

#[derive(Subcommand)]
enum Command {
    /// Write the default configuration (the paper's tyre), commented, to PATH or stdout.
    Init {
        /// Where to write; stdout when absent or `-` (as `--json -`).
        path: Option<PathBuf>,
        /// Overwrite an existing file.
        #[arg(long)]
        force: bool,
    },
    /// Analytical ring on an elastic foundation (Section 2): natural frequencies of every
    /// circumferential order n (Eqs. 13-17, both roots), the amplitude ratio A/B (Eq. 18), the
    /// rigid-ring modes (Eqs. 19-22) and the pretension (Eq. 5 / A.4).
    Ring {
        #[command(flatten)]
        common: Common,
        /// Highest circumferential order.
        #[arg(long, default_value_t = 10)]
        n_max: u32,
        /// Pretension in the equations of motion: `membrane` (N = pR, as Eqs. 9-22 are printed)
        /// or `equilibrium` (N from Eq. 5 / A.4, the springs carrying part of the pressure).
        #[arg(long, default_value = "membrane", value_parser = parse_pretension)]
        pretension: PretensionModel,
    },
    /// Natural frequencies and mode shapes of the inflated tyre model (Sections 3-4.1): the
    /// treadband shell ring on the sidewall springs (and, by variant, the wheel and the
    /// cavity), identified by the (n, a) convention; double modes grouped.
    Modes {
        #[command(flatten)]
        common: Common,
        /// Model variant: full, no-cavity, rigid-wheel or ring-only (Section 4.3).
        #[arg(long, default_value = "full", value_parser = parse_variant)]
        variant: Variant,
        /// Number of modes to compute (the paper extracts 80).
        #[arg(long, default_value_t = 80)]
        count: usize,
        /// Complex modes too: the damped natural frequency and damping ratio of every mode
        /// (hysteretic treadband, sidewall dashpots; Section 4.1).
        #[arg(long)]
        damped: bool,
        /// Calibrate the sidewall stiffness on the full model first (as `tyrering calibrate`)
        /// and use it for this variant (Section 4.3: variants then differ only in the
        /// assumption they change).
        #[arg(long)]
        calibrated: bool,
        #[command(flatten)]
        solver: SolverArg,
        #[command(flatten)]
        speed: SpeedArg,
        #[command(flatten)]
        view: ModeViewArgs,
    },
    /// Updates the axial, tangential and radial sidewall stiffness on the FE model (Section
    /// 4.1) from the analytical parameterization until the damped axial, torsion and (1,0)
    /// frequencies match `[measured_modes]` within 0.02 %; reports each stiffness and its
    /// change, and with --write-config writes a config with the calibrated values.
    Calibrate {
        #[command(flatten)]
        common: Common,
        /// Variant to calibrate on (the paper: full).
        #[arg(long, default_value = "full", value_parser = parse_variant)]
        variant: Variant,
        /// Write the input config with the calibrated `[sidewall]` values (TOML) here.
        #[arg(long)]
        write_config: Option<PathBuf>,
        #[command(flatten)]
        solver: SolverArg,
    },
    /// Modal Assurance Criterion between two mode sets A and B: each a variant (its computed
    /// modes, compared at the ring's nodes) or a file of measured shapes (UFF dataset 55 with
    /// dataset 15/2411 node coordinates, or CSV `mode,frequency_hz,theta_deg,y_m,direction,
    /// real[,imag][,label]`; compared at the measured points, nearest ring node). Prints the
    /// best match of every mode of A; --csv writes the full matrix.
    Mac {
        /// First set (rows): a variant name or a file.
        a: String,
        /// Second set (columns): a variant name or a file.
        b: String,
        #[command(flatten)]
        common: Common,
        /// Modes to compute per variant.
        #[arg(long, default_value_t = 40)]
        count: usize,
        /// Compare the computed modes up to this frequency (Hz).
        #[arg(long, default_value_t = 300.0)]
        f_max: f64,
        /// Draw the MAC matrix as a colour map into FILE (.png or .svg).
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
    },
    /// The steel wheel alone, clamped at the spindle (Section 3.1): its lowest modes, labelled
    /// `rim bending K`, `rim pitch`, `rim axial`, ..., and its mass; for the default wheel
    /// geometry the paper's Table 2 (FEM and measured) and 8.34 kg beside ours.
    Wheel {
        #[command(flatten)]
        common: Common,
        /// Number of modes to compute (double modes count twice; 12 cover Table 2).
        #[arg(long, default_value_t = 12)]
        count: usize,
    },
    /// Modes of the air cavity with rigid walls (Section 3.4), labelled `acoustic K` by their
    /// circumferential order K; the first, `acoustic 0`, is the constant pressure at 0 Hz. The
    /// rim boundary is the built-in wheel's rim (or `[cavity].rim_profile`).
    Cavity {
        #[command(flatten)]
        common: Common,
        /// Number of modes to compute, the 0 Hz mode included (double modes count twice).
        #[arg(long, default_value_t = 10)]
        count: usize,
    },
    /// Writes the matrices of a variant's undamped eigenproblem to DIR: K.mtx (symmetric part
    /// of the inflated tangent), M.mtx (mass), K_antisymmetric.mtx, dofs.csv, nodes.csv and a
    /// README.txt (Matrix Market, constraints removed: exactly what `modes` solves). --json
    /// and --csv describe the files written.
    ExportMatrices {
        /// Directory to write into (created if absent; its parent must exist).
        dir: PathBuf,
        #[command(flatten)]
        common: Common,
        /// Model variant: ring-only, no-cavity, or rigid-wheel / full (their structural part:
        /// the cavity is not included).
        #[arg(long, default_value = "ring-only", value_parser = parse_variant)]
        variant: Variant,
    },
    /// Steady-state harmonic response (Section 4.2): FRFs from unit tread or rim forces to
    /// tread / rim motion, cavity pressure and spindle loads, magnitude and phase; CSV, JSON,
    /// UFF 58 and plots like the paper's Figs. 11-15. Points: `radial@0deg`,
    /// `tangential@90deg`, `axial@0deg,y=0.03` (m from the centre line), `rim-radial@0deg`;
    /// responses also `pressure@0deg` and `spindle-fx|fy|fz|mx|my|mz`.
    Frf {
        #[command(flatten)]
        common: Common,
        /// Drive point (unit harmonic force), e.g. `radial@0deg` (repeatable).
        #[arg(long, required = true)]
        drive: Vec<String>,
        /// Response, e.g. `radial@180deg`, `pressure@0deg`, `spindle-fz` (repeatable).
        #[arg(long, required = true)]
        response: Vec<String>,
        /// Model variant: full, no-cavity, rigid-wheel or ring-only (Section 4.3).
        #[arg(long, default_value = "full", value_parser = parse_variant)]
        variant: Variant,
        /// Point responses as receptance (m/N), mobility (m/(N s)) or inertance (m/(N s^2)).
        #[arg(long, default_value = "mobility", value_parser = parse_kind)]
        kind: ResponseKind,
        /// Lowest frequency (Hz); default: --df.
        #[arg(long)]
        fmin: Option<f64>,
        /// Highest frequency (Hz).
        #[arg(long, default_value_t = 300.0)]
        fmax: f64,
        /// Frequency step (Hz).
        #[arg(long, default_value_t = 0.5)]
        df: f64,
        /// `subspace` (reduced system, fast) or `direct` (sparse LU of the full model at every
        /// frequency, the reference).
        #[arg(long, default_value = "subspace", value_parser = parse_method)]
        method: frf::FrfMethod,
        /// Structural modes in the subspace.
        #[arg(long, default_value_t = 80)]
        modes: usize,
        /// Plot FILE.svg or FILE.png (one file per FRF, `FILE_<name>.svg`, when several).
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
        /// Write the FRFs as UFF dataset 58 records to FILE.
        #[arg(long, value_name = "FILE")]
        uff: Option<PathBuf>,
        /// Measured FRFs (CSV or UFF 58) to overlay on the plot (repeatable).
        #[arg(long, value_name = "FILE")]
        measured: Vec<PathBuf>,
        /// Also compute the full, rigid-wheel and no-cavity variants and put them in the plot
        /// (Figs. 14, 15).
        #[arg(long)]
        compare_variants: bool,
        #[command(flatten)]
        solver: SolverArg,
        #[command(flatten)]
        speed: SpeedArg,
        /// Frame of the drive and the responses of a spinning tyre: `fixed` (in space, the
        /// ground: a road input and the spindle) or `rotating` (turning with the tyre).
        #[arg(long, default_value = "fixed", value_parser = parse_frame)]
        frame: FrfFrame,
    },
    /// Campbell diagram of the spinning tyre (`docs/rotation.md`): every mode below --f-max
    /// at every speed as forward and backward waves, tracked across the speeds by harmonic and
    /// MAC, in the rotating and the ground-fixed frame; the critical (standing-wave) speed of
    /// every order. Table, CSV, JSON and --plot FILE.png|svg.
    Campbell {
        #[command(flatten)]
        common: Common,
        /// Model variant: full, no-cavity, rigid-wheel or ring-only.
        #[arg(long, default_value = "full", value_parser = parse_variant)]
        variant: Variant,
        /// Road speeds (km/h): START:STOP:STEP or a comma list (default 0:200:10).
        #[arg(long = "speed-kmh", value_name = "LIST", conflicts_with = "omega")]
        speed_kmh: Option<String>,
        /// Spin speeds (rad/s) instead: START:STOP:STEP or a comma list.
        #[arg(long, value_name = "LIST")]
        omega: Option<String>,
        /// Modes below this rotating-frame frequency (Hz).
        #[arg(long, default_value_t = 300.0)]
        f_max: f64,
        /// Structural modes of the basis per speed.
        #[arg(long, default_value_t = 80)]
        count: usize,
        /// Draw the Campbell diagram into FILE (.png or .svg).
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
        /// A whole analysis per speed (build, prestate, Lanczos: the exact reference) instead
        /// of the reduced model in the spin (docs/rotation.md, "Cost").
        #[arg(long)]
        per_speed: bool,
        /// Sample speeds of the reduced model in the spin (exact builds, equally spaced in
        /// Omega^2 from 0 to the highest speed).
        #[arg(long, default_value_t = campbell_reduced::DEFAULT_SAMPLES)]
        spin_samples: usize,
        #[command(flatten)]
        solver: SolverArg,
    },
    /// Design study: runs the modal analysis over a full-factorial grid of config keys
    /// (`--vary KEY=START:STOP:N`, repeatable) or a Latin-hypercube Monte Carlo (`--samples N
    /// --vary KEY=normal(MEAN,SD)` or `KEY=uniform(A,B)`), in parallel, and tracks every
    /// mode of the nominal design across the runs by harmonic, family and MAC (never by sort
    /// order). Keys are config keys as `--set` takes them. Output in long form (one row per
    /// run and mode: run, the keys, label, n, a, frequency_hz, damping_ratio, status); exit
    /// code 1 when some runs failed (they are in the output with their reason).
    Sweep {
        #[command(flatten)]
        common: Common,
        /// A varied key: `KEY=START:STOP:N` (grid) or, with --samples, `KEY=normal(MEAN,SD)`
        /// or `KEY=uniform(A,B)` (repeatable).
        #[arg(long, required = true, value_name = "KEY=SPEC")]
        vary: Vec<String>,
        /// Monte Carlo: number of Latin-hypercube samples.
        #[arg(long)]
        samples: Option<usize>,
        /// Seed of the sampling (the same seed gives the same samples).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Damping ratios too (complex modes).
        #[arg(long)]
        damped: bool,
        /// Model variant: full, no-cavity, rigid-wheel or ring-only.
        #[arg(long, default_value = "full", value_parser = parse_variant)]
        variant: Variant,
        /// Modes computed per run.
        #[arg(long, default_value_t = 40)]
        count: usize,
        /// Track the nominal design's modes up to this frequency (Hz).
        #[arg(long, default_value_t = 300.0)]
        f_max: f64,
        /// Smallest MAC with which a run's mode is taken for a nominal mode.
        #[arg(long, default_value_t = 0.5)]
        min_mac: f64,
        /// FRF peak level per run (repeatable): `drive=radial@0deg,response=spindle-fz,
        /// band=180:260[,kind=inertance][,df=0.5][,modes=80][,ref=1]`, the `frf` command's
        /// points, kind and defaults; adds one row per run and spec (the peak's frequency,
        /// |H| and dB re `ref`; docs/studies.md).
        #[arg(long, value_name = "SPEC")]
        frf: Vec<String>,
        /// Write the long-form result to FILE.csv or FILE.json.
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// Picture (FILE.png or FILE.svg): frequency against the parameter (1-D sweep), a
        /// histogram per mode (Monte Carlo); with --frf also FILE-frf.png, the peaks' level
        /// and frequency against the parameter (a scatter per spec for Monte Carlo).
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
        #[command(flatten)]
        solver: SolverArg,
    },
    /// Normalized sensitivities (p/f) df/dp of every mode below --f-max to every physical
    /// parameter (treadband E', eta, nu, rho, h, b; pressure; sidewall stiffnesses, dampings,
    /// mass; N_yy; wheel rim/disk thickness, steel E and rho; air bulk modulus and density):
    /// eigenvalue derivatives with central differences of the assembled matrices, central
    /// differences of whole analyses for the prestate-only parameters (pressure, N_yy); the
    /// method of each is in the output. Table sorted by influence, CSV, JSON, heat map.
    Sensitivity {
        #[command(flatten)]
        common: Common,
        /// Model variant: full, no-cavity, rigid-wheel or ring-only.
        #[arg(long, default_value = "full", value_parser = parse_variant)]
        variant: Variant,
        /// Modes up to this frequency (Hz).
        #[arg(long, default_value_t = 300.0)]
        f_max: f64,
        /// Comma-separated config keys (default: every physical parameter of the variant).
        #[arg(long, value_delimiter = ',', value_name = "LIST")]
        params: Vec<String>,
        /// Damping ratios' sensitivities too.
        #[arg(long)]
        damped: bool,
        /// `auto` (eigenvalue derivatives; whole analyses for pressure and N_yy) or `whole`
        /// (central differences of whole analyses for every parameter).
        #[arg(long, default_value = "auto", value_parser = parse_sensitivity_method)]
        method: sensitivity::MethodChoice,
        /// Relative step dp/p of the central differences.
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// Rows of the printed table (the CSV/JSON have all).
        #[arg(long, default_value_t = 40)]
        top: usize,
        /// Heat map (modes x parameters) to FILE.png or FILE.svg.
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
        #[command(flatten)]
        solver: SolverArg,
    },
    /// Sidewall stiffness and damping per unit ring area from the three measured modes
    /// (Section 3.3: Eqs. 19, 21 (or 20), 22 and 25; Table 4 -> Table 5).
    Params {
        #[command(flatten)]
        common: Common,
        /// Use the exact Eq. 20 (solved numerically) for the radial stiffness instead of Eq. 21.
        #[arg(long)]
        exact: bool,
    },
}

fn parse_variant(s: &str) -> std::result::Result<Variant, String> {
    Variant::parse(s).ok_or_else(|| {
        format!("`{s}` is not a variant; use full, no-cavity, rigid-wheel or ring-only")
    })
}

fn parse_sensitivity_method(s: &str) -> std::result::Result<sensitivity::MethodChoice, String> {
    match s {
        "auto" => Ok(sensitivity::MethodChoice::Auto),
        "whole" => Ok(sensitivity::MethodChoice::Whole),
        _ => Err(format!("`{s}` is not a method; use auto or whole")),
    }
}

fn parse_kind(s: &str) -> std::result::Result<ResponseKind, String> {
    frf::parse_kind(s).map_err(|e| e.to_string())
}

fn parse_method(s: &str) -> std::result::Result<frf::FrfMethod, String> {
    frf::FrfMethod::parse(s).ok_or_else(|| format!("`{s}` is not a method; use subspace or direct"))
}

fn parse_pretension(s: &str) -> std::result::Result<PretensionModel, String> {
    match s {
        "membrane" => Ok(PretensionModel::Membrane),
        "equilibrium" => Ok(PretensionModel::Equilibrium),
        _ => Err(format!(
            "`{s}` is not a pretension model; use `membrane` or `equilibrium`"
        )),
    }
}

impl Common {
    /// Loads and validates the config; prints a `warning:` line on stderr for every value far
    /// outside a real tyre's range (they are used as given).
    fn load(&self) -> Result<Config> {
        let config = Config::load(self.config.as_deref(), &self.set)?;
        for w in config.plausibility_warnings() {
            eprintln!("warning: {w}");
        }
        Ok(config)
    }

    fn targets(&self) -> Result<(Option<Target>, Option<Target>)> {
        let json = self.json.as_deref().map(Target::parse);
        let csv = self.csv.as_deref().map(Target::parse);
        for t in [&json, &csv].into_iter().flatten() {
            if let Target::File(p) = t {
                output::check_writable(p)?;
            }
        }
        if matches!((&json, &csv), (Some(Target::Stdout), Some(Target::Stdout))) {
            return Err(Error::Input(
                "--json - and --csv - both want stdout; send one of them to a file".into(),
            ));
        }
        Ok((json, csv))
    }

    /// Prints the human text (to stderr when a machine output owns stdout) and writes the
    /// machine outputs.
    fn emit<T: Serialize>(&self, text: &str, value: &T, table: &Table) -> Result<()> {
        let (json, csv) = self.targets()?;
        let stdout_taken = json.as_ref().is_some_and(Target::is_stdout)
            || csv.as_ref().is_some_and(Target::is_stdout);
        if stdout_taken {
            eprint!("{text}");
        } else {
            print!("{text}");
        }
        if let Some(t) = json {
            let mut s = serde_json::to_string_pretty(value)
                .map_err(|e| Error::Solve(format!("JSON serialization: {e}")))?;
            s.push('\n');
            t.write(s.as_bytes())?;
        }
        if let Some(t) = csv {
            t.write(table.to_csv().as_bytes())?;
        }
        Ok(())
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Init { path, force } => match path.filter(|p| p.as_os_str() != "-") {
            None => Target::Stdout.write(DEFAULT_TOML.as_bytes()),
            Some(p) => {
                if p.exists() && !force {
                    return Err(Error::Input(format!(
                        "`{}` exists; use --force to overwrite it",
                        p.display()
                    )));
                }
                output::write_atomic(&p, DEFAULT_TOML.as_bytes())?;
                eprintln!("wrote the default configuration to {}", p.display());
                Ok(())
            }
        },
        Command::Ring {
            common,
            n_max,
            pretension,
        } => {
            common.targets()?;
            let config = common.load()?;
            if n_max > 1000 {
                return Err(Error::Input(format!(
                    "--n-max {n_max} is beyond any meaningful ring order; use at most 1000"
                )));
            }
            let r = report::ring_report(&config, n_max, pretension)?;
            common.emit(&r.to_text(), &r, &r.table())
        }
        Command::Modes {
            common,
            variant,
            count,
            damped,
            calibrated,
            solver,
            speed,
            view,
        } => {
            common.targets()?;
            view.check()?;
            let mut config = common.load()?;
            config.solver = solver.solver;
            config.exact_modes = solver.exact.0;
            speed.apply(&mut config)?;
            let spinning = config.tyre.rotation_speed != 0.0;
            if spinning && view.wanted() {
                return Err(Error::Input(
                    "a spinning tyre's modes are travelling waves and are not written as mode shapes (--vtu, --plot, --uff, --animate); drop those outputs or the speed".into(),
                ));
            }
            if calibrated {
                // the modal test that calibration matches is of the tyre at rest
                let mut at_rest = config.clone();
                at_rest.tyre.rotation_speed = 0.0;
                let c = calibrate_membrane::calibrate_sidewall(
                    &at_rest,
                    &calibrate::CalibrationParams {
                        progress: true,
                        ..Default::default()
                    },
                )?;
                eprintln!("{}", c.to_text());
                config = c.apply_to(&config)?;
            }
            if spinning {
                if damped {
                    let r = tyrering::analysis::rotation_damped::damped_rotating_modes_report(
                        &config, variant, count,
                    )?;
                    return common.emit(&r.to_text(), &r, &r.table());
                }
                let r =
                    tyrering::analysis::rotation::rotating_modes_report(&config, variant, count)?;
                return common.emit(&r.to_text(), &r, &r.table());
            }
            let (r, shapes) =
                modes::modes_analysis(&config, variant, count, damped, view.wanted())?;
            if let Some(set) = &shapes {
                view.write(set)?;
            }
            let table = r.table();
            let text = format!(
                "{} model, {} DOFs, {} modes in {:.3} s ({})\n\n{}",
                r.variant,
                r.dof,
                r.modes.iter().map(|m| m.multiplicity).sum::<usize>(),
                r.timing_s,
                r.solver.describe(),
                table.to_text()
            );
            common.emit(&text, &r, &table)
        }
        Command::Calibrate {
            common,
            variant,
            write_config,
            solver,
        } => {
            common.targets()?;
            if let Some(p) = &write_config {
                output::check_writable(p)?;
            }
            let mut config = common.load()?;
            config.solver = solver.solver;
            config.exact_modes = solver.exact.0;
            let r = calibrate_membrane::calibrate_sidewall(
                &config,
                &calibrate::CalibrationParams {
                    variant,
                    progress: true,
                    ..Default::default()
                },
            )?;
            if let Some(p) = &write_config {
                let c = r.apply_to(&config)?;
                let text = format!("{}\n{}", r.config_header(), c.to_toml_string());
                output::write_atomic(p, text.as_bytes())?;
                eprintln!("wrote the calibrated configuration to {}", p.display());
            }
            common.emit(&r.to_text(), &r, &r.table())
        }
        Command::Mac {
            a,
            b,
            common,
            count,
            f_max,
            plot,
        } => {
            common.targets()?;
            if let Some(p) = &plot {
                output::check_writable(p)?;
            }
            let (sa, sb) = (mac::ShapeSource::parse(&a)?, mac::ShapeSource::parse(&b)?);
            let config = common.load()?;
            let r = mac::mac_report(
                &config,
                &sa,
                &sb,
                &mac::MacOptions {
                    count,
                    f_max_hz: f_max,
                },
            )?;
            if let Some(p) = &plot {
                r.save_picture(p)?;
                eprintln!("wrote {}", p.display());
            }
            common.emit(&r.to_text(), &r, &r.matrix_table())
        }
        Command::Wheel { common, count } => {
            common.targets()?;
            let config = common.load()?;
            let r = wheel::wheel_analysis(&config, count)?;
            common.emit(&r.to_text(), &r, &r.table())
        }
        Command::Cavity { common, count } => {
            common.targets()?;
            let config = common.load()?;
            let r = cavity::cavity_report(&config, count)?;
            common.emit(&r.to_text(), &r, &r.table())
        }
        Command::ExportMatrices {
            dir,
            common,
            variant,
        } => {
            common.targets()?;
            let config = common.load()?;
            let r = export::export_matrices(&config, variant, &dir)?;
            common.emit(&r.to_text(), &r, &r.table())
        }
        Command::Frf {
            common,
            drive,
            response,
            variant,
            kind,
            fmin,
            fmax,
            df,
            method,
            modes,
            plot,
            uff,
            measured,
            compare_variants,
            solver,
            speed,
            frame,
        } => {
            common.targets()?;
            for p in plot.iter().chain(uff.iter()) {
                output::check_writable(p)?;
            }
            if let Some(p) = &plot {
                tyrering::post::plot::ImageFormat::from_path(p)?;
            }
            if !measured.is_empty() && plot.is_none() {
                return Err(Error::Input(
                    "--measured FRFs are overlaid on the plot: add --plot FILE.svg".into(),
                ));
            }
            let drives = drive
                .iter()
                .map(|s| frf::parse_point(s))
                .collect::<Result<Vec<_>>>()?;
            let responses = response
                .iter()
                .map(|s| frf::parse_response(s))
                .collect::<Result<Vec<_>>>()?;
            let frequencies = frf::frequency_grid(fmin.unwrap_or(df), fmax, df)?;
            let measured = measured
                .iter()
                .map(|p| frf::read_measured(p))
                .collect::<Result<Vec<_>>>()?
                .concat();
            let mut config = common.load()?;
            config.solver = solver.solver;
            config.exact_modes = solver.exact.0;
            speed.apply(&mut config)?;
            let mut request = frf::FrfRequest::new(variant, drives, responses, frequencies);
            request.kind = kind;
            request.method = method;
            request.structural_modes = modes;
            request.progress = true;
            request.frame = frame;
            if compare_variants {
                request.compare = vec![Variant::Full, Variant::RigidWheel, Variant::NoCavity];
            }
            let r = frf::frf_analysis(&config, &request)?;
            let mut text = r.to_text();
            if let Some(p) = &plot {
                for f in r.write_plots(p, &measured)? {
                    text.push_str(&format!("wrote {}\n", f.display()));
                }
            }
            if let Some(p) = &uff {
                r.write_uff(p)?;
                text.push_str(&format!("wrote {}\n", p.display()));
            }
            common.emit(&text, &r, &r.table())
        }
        Command::Sweep {
            common,
            vary,
            samples,
            seed,
            damped,
            variant,
            count,
            f_max,
            min_mac,
            frf: frf_specs,
            out,
            plot,
            solver,
        } => {
            common.targets()?;
            let out_kind = match &out {
                None => None,
                Some(p) => {
                    output::check_writable(p)?;
                    match p.extension().and_then(|e| e.to_str()) {
                        Some("csv") => Some(false),
                        Some("json") => Some(true),
                        _ => {
                            return Err(Error::Input(format!(
                                "--out `{}`: the result is written as .csv or .json; choose one of these extensions",
                                p.display()
                            )))
                        }
                    }
                }
            };
            if let Some(p) = &plot {
                output::check_writable(p)?;
                tyrering::post::plot::ImageFormat::from_path(p)?;
                if !frf_specs.is_empty() {
                    output::check_writable(&study_frf_plot::frf_plot_path(p))?;
                }
            }
            let factors = vary
                .iter()
                .map(|v| study::Factor::parse(v))
                .collect::<Result<Vec<_>>>()?;
            let spec = study::StudySpec {
                factors,
                samples,
                seed,
                variant,
                damped,
                count,
                f_max_hz: f_max,
                solver: solver.solver,
                min_mac,
                frf: frf_specs
                    .iter()
                    .map(|s| tyrering::analysis::study_frf::FrfPeakSpec::parse(s))
                    .collect::<Result<Vec<_>>>()?,
                exact: solver.exact.0,
                ..Default::default()
            };
            spec.check()?;
            if plot.is_some() {
                study::SweepResult::check_plot(&spec)?;
            }
            let config = common.load()?;
            let r = study::run_study(&config, &spec)?;
            let table = r.table();
            if let (Some(p), Some(json)) = (&out, out_kind) {
                let bytes = if json {
                    let mut s = serde_json::to_string_pretty(&r.to_json())
                        .map_err(|e| Error::Solve(format!("JSON serialization: {e}")))?;
                    s.push('\n');
                    s.into_bytes()
                } else {
                    table.to_csv().into_bytes()
                };
                output::write_atomic(p, &bytes)?;
                eprintln!("wrote {}", p.display());
            }
            if let Some(p) = &plot {
                let (modes, peaks) = (r.picture()?, r.frf_picture()?);
                modes.save(p)?;
                eprintln!("wrote {}", p.display());
                if let Some(peaks) = peaks {
                    let q = study_frf_plot::frf_plot_path(p);
                    peaks.save(&q)?;
                    eprintln!("wrote {}", q.display());
                }
            }
            common.emit(&r.to_text(), &r.to_json(), &table)?;
            match r.failed() {
                0 => Ok(()),
                k => Err(Error::Solve(format!(
                    "{k} of {} runs failed (listed above and in the output with their reason)",
                    r.runs.len()
                ))),
            }
        }
        Command::Sensitivity {
            common,
            variant,
            f_max,
            params,
            damped,
            method,
            step,
            top,
            plot,
            solver,
        } => {
            common.targets()?;
            if let Some(p) = &plot {
                output::check_writable(p)?;
                tyrering::post::plot::ImageFormat::from_path(p)?;
            }
            let config = common.load()?;
            let r = sensitivity::sensitivity_analysis(
                &config,
                &sensitivity::SensitivityOptions {
                    variant,
                    f_max_hz: f_max,
                    params,
                    damped,
                    relative_step: step,
                    method,
                    solver: solver.solver,
                },
            )?;
            if let Some(p) = &plot {
                r.picture().save(p)?;
                eprintln!("wrote {}", p.display());
            }
            common.emit(&r.to_text(top), &r, &r.table())
        }
        Command::Campbell {
            common,
            variant,
            speed_kmh,
            omega,
            f_max,
            count,
            plot,
            per_speed,
            spin_samples,
            solver,
        } => {
            common.targets()?;
            if let Some(p) = &plot {
                tyrering::post::plot::ImageFormat::from_path(p)?;
                output::check_writable(p)?;
            }
            let mut config = common.load()?;
            config.solver = solver.solver;
            let spins = match (&speed_kmh, &omega) {
                (_, Some(w)) => campbell::parse_list(w, "--omega")?,
                (s, None) => {
                    let v =
                        campbell::parse_list(s.as_deref().unwrap_or("0:200:10"), "--speed-kmh")?;
                    campbell::spins_of_speeds(&config, &v)
                }
            };
            let request = campbell::CampbellRequest {
                variant,
                spins,
                f_max_hz: f_max,
                count,
                solver: Some(solver.solver),
            };
            let r = if per_speed {
                campbell::campbell_analysis(&config, &request)?
            } else {
                campbell_reduced::campbell_reduced_analysis(&config, &request, spin_samples)?
            };
            let mut text = r.to_text();
            if let Some(p) = &plot {
                r.write_plot(p)?;
                text.push_str(&format!("wrote {}\n", p.display()));
            }
            common.emit(&text, &r, &r.table())
        }
        Command::Params { common, exact } => {
            common.targets()?;
            let config = common.load()?;
            let r = report::params_report(&config, exact)?;
            let text = format!(
                "sidewall parameterization (Section 3.3) from the measured modes:\n\
                 axial {:.2} Hz / {:.2} %, torsion {:.2} Hz / {:.2} %, (1,0) {:.2} Hz / {:.2} %, ring mass {:.4} kg/m2\n\n{}\n\
                 k_3 from the other (1,0) equation: {:.5e} N/m3 ({:+.2} %)\n{}",
                r.inputs.axial.frequency_hz,
                100.0 * r.inputs.axial.damping_ratio,
                r.inputs.torsion.frequency_hz,
                100.0 * r.inputs.torsion.damping_ratio,
                r.inputs.translation.frequency_hz,
                100.0 * r.inputs.translation.damping_ratio,
                r.inputs.density * r.inputs.thickness,
                r.table().to_text(),
                r.radial_stiffness_other_equation,
                100.0 * (r.radial_stiffness_other_equation / r.radial_stiffness - 1.0),
                r.mass_text(),
            );
            common.emit(&text, &r, &r.table())
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    use std::io::IsTerminal;
    if cli.quiet {
        tyrering::progress::set_reporter(Some(std::sync::Arc::new(tyrering::progress::Silent)));
    } else if std::io::stderr().is_terminal() {
        tyrering::progress::set_reporter(Some(std::sync::Arc::new(
            tyrering::progress::Bars::stderr(),
        )));
    }
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            if e.is_bad_input() {
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
