//! `tyrering._native`: the Python extension module of tyrering (PyO3, abi3).
//!
//! A thin layer, like the `tyrering` binary: every function here reads its arguments as the
//! CLI reads its flags (same names, same defaults, same messages), calls the same library
//! function the CLI calls (`tyrering::analysis::*`, `tyrering::analytical::report::*`) with the
//! GIL released, and hands back the report serialized by the same `serde_json` the CLI's
//! `--json` uses. The pure-Python package (`python/tyrering/`) turns that into NumPy arrays:
//! `serde_json` writes every `f64` as its shortest round-trip decimal, which Python's `float`
//! parses back to the same bits, so the arrays hold the library's numbers exactly. Mode shapes
//! (large) travel as raw little-endian bytes instead.

use std::path::PathBuf;

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyFloat, PyInt, PyList, PyString, PyTuple};

use tyrering::analysis::{
    calibrate, calibrate_membrane, cavity, frf, modes, sensitivity, study, study_frf, visual, wheel,
};
use tyrering::analytical::report;
use tyrering::analytical::ring::PretensionModel;
use tyrering::config::{Config as TyreConfig, ConfigError as TyreConfigError, SolverChoice};
use tyrering::model::Variant;
use tyrering::post::field::CellShape;
use tyrering::solve::frf::ResponseKind;
use tyrering::Error;

create_exception!(
    tyrering,
    TyreringError,
    PyException,
    "Base class of the errors of tyrering."
);
create_exception!(
    tyrering,
    ConfigError,
    TyreringError,
    "The configuration is invalid (the CLI's exit code 2). `field` names the key when known."
);
create_exception!(
    tyrering,
    InputError,
    TyreringError,
    "A request is invalid: unknown variant, bad point spec, impossible frequency grid (the CLI's exit code 2)."
);
create_exception!(
    tyrering,
    SolveError,
    TyreringError,
    "The computation failed (singular matrix, no convergence, ...; the CLI's exit code 1)."
);

/// The Python exception of a library error, with the message the CLI prints after `error: `.
fn py_err(e: Error) -> PyErr {
    let message = e.to_string();
    match &e {
        Error::Config(c) => config_err(c, message),
        Error::Input(_) => InputError::new_err(message),
        Error::Solve(_) | Error::Output { .. } => SolveError::new_err(message),
    }
}

/// A [`ConfigError`] whose `field` attribute is the key the error names (or `None`).
fn config_err(e: &TyreConfigError, message: String) -> PyErr {
    let field = e.field().map(str::to_string);
    Python::attach(|py| {
        let err = ConfigError::new_err(message);
        // setting an attribute on a fresh exception object cannot fail in practice; if it did
        // the exception is still raised, only without `field`
        let _ = err.value(py).setattr("field", field);
        err
    })
}

fn config_py_err(e: TyreConfigError) -> PyErr {
    py_err(Error::Config(e))
}

fn json<T: serde::Serialize>(value: &T) -> PyResult<String> {
    serde_json::to_string(value)
        .map_err(|e| SolveError::new_err(format!("JSON serialization: {e}")))
}

/// The CLI's `--variant` parser and message.
fn parse_variant(s: &str) -> PyResult<Variant> {
    Variant::parse(s).ok_or_else(|| {
        InputError::new_err(format!(
            "`{s}` is not a variant; use full, no-cavity, rigid-wheel or ring-only"
        ))
    })
}

/// The CLI's `--solver` parser and message; `None` is the CLI's default, `auto`.
fn parse_solver(s: Option<&str>) -> PyResult<SolverChoice> {
    let s = s.unwrap_or("auto");
    SolverChoice::parse(s).ok_or_else(|| {
        InputError::new_err(format!("`{s}` is not a solver; use auto, cyclic or 3d"))
    })
}

/// The CLI's `--kind` parser and message.
fn parse_kind(s: &str) -> PyResult<ResponseKind> {
    frf::parse_kind(s).map_err(py_err)
}

/// The CLI's `--pretension` parser and message.
fn parse_pretension(s: &str) -> PyResult<PretensionModel> {
    match s {
        "membrane" => Ok(PretensionModel::Membrane),
        "equilibrium" => Ok(PretensionModel::Equilibrium),
        _ => Err(InputError::new_err(format!(
            "`{s}` is not a pretension model; use `membrane` or `equilibrium`"
        ))),
    }
}

/// A tyre model description: the CLI's `--config FILE` plus its `--set` overrides.
///
/// Kept as the CLI keeps it: the TOML text (or the embedded default), its name, and the list
/// of `section.key=value` overrides, re-read and validated as a whole by the library's
/// `Config::from_toml_str` on every change, so that a `Config` built here and the same file and
/// `--set`s on the command line give the identical model.
#[pyclass(name = "Config", module = "tyrering", eq, from_py_object)]
#[derive(Clone)]
struct PyConfig {
    text: String,
    source: String,
    overrides: Vec<String>,
    config: TyreConfig,
}

/// Two configs are equal when they describe the same model (whatever text they came from).
impl PartialEq for PyConfig {
    fn eq(&self, other: &Self) -> bool {
        self.config == other.config
    }
}

impl PyConfig {
    fn build(text: String, source: String, overrides: Vec<String>) -> PyResult<Self> {
        let config =
            TyreConfig::from_toml_str(&text, &source, &overrides).map_err(config_py_err)?;
        Ok(PyConfig {
            text,
            source,
            overrides,
            config,
        })
    }

    /// A config from a library `Config` (e.g. a calibrated one): its TOML, no overrides.
    fn from_config(config: &TyreConfig, source: &str) -> PyResult<Self> {
        Self::build(config.to_toml_string(), source.to_string(), Vec::new())
    }
}

/// A Python value as the text after `=` of a `--set`: a `str` as typed on the command line
/// (the library parses it as TOML, else takes it as a string), anything else as its TOML
/// literal (so `2.0e5` stays a float and `True` is `true`).
fn override_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.cast::<PyString>().is_ok() {
        return value.extract::<String>();
    }
    Ok(toml_value(value)?.to_string())
}

fn toml_value(value: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if let Ok(b) = value.cast::<PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if value.cast::<PyInt>().is_ok() {
        return Ok(toml::Value::Integer(value.extract::<i64>()?));
    }
    if value.cast::<PyFloat>().is_ok() {
        return Ok(toml::Value::Float(value.extract::<f64>()?));
    }
    if value.cast::<PyString>().is_ok() {
        return Ok(toml::Value::String(value.extract::<String>()?));
    }
    if value.cast::<PyList>().is_ok() || value.cast::<PyTuple>().is_ok() {
        let items = value
            .try_iter()?
            .map(|v| toml_value(&v?))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(toml::Value::Array(items));
    }
    // NumPy scalars and other numbers: through float
    if let Ok(f) = value.extract::<f64>() {
        return Ok(toml::Value::Float(f));
    }
    Err(ConfigError::new_err(format!(
        "cannot use a value of type `{}` in a config; give a number, bool, string or list",
        value.get_type().name()?
    )))
}

/// A config key's value as a Python object.
fn toml_to_py<'py>(py: Python<'py>, v: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        toml::Value::String(s) => s.into_pyobject(py)?.into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => f.into_pyobject(py)?.into_any(),
        toml::Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any(),
        toml::Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        toml::Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| toml_to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        toml::Value::Table(t) => {
            let d = pyo3::types::PyDict::new(py);
            for (k, x) in t {
                d.set_item(k, toml_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

#[pymethods]
impl PyConfig {
    /// The embedded default: the paper's 205/55R16 at 2.2e5 Pa (`tyrering init` writes it).
    #[staticmethod]
    fn default() -> PyResult<Self> {
        Self::build(
            tyrering::config::DEFAULT_TOML.to_string(),
            "<embedded default>".to_string(),
            Vec::new(),
        )
    }

    /// Reads a config: `source` is a path (str or os.PathLike) of a TOML file, or TOML text
    /// (a str with a newline or an `=`, that is not an existing file). Validated as
    /// `--config` is; raises ConfigError naming the field.
    #[staticmethod]
    fn from_toml(source: &Bound<'_, PyAny>) -> PyResult<Self> {
        let text_given = match source.cast::<PyString>() {
            Ok(_) => {
                let s: String = source.extract()?;
                let looks_like_toml = s.contains('\n') || s.contains('=');
                if looks_like_toml && !std::path::Path::new(&s).is_file() {
                    Some(s)
                } else {
                    None
                }
            }
            Err(_) => None,
        };
        if let Some(text) = text_given {
            return Self::build(text, "<string>".to_string(), Vec::new());
        }
        let path: PathBuf = source.extract()?;
        let text = std::fs::read_to_string(&path).map_err(|e| {
            config_py_err(TyreConfigError::Read {
                path: path.display().to_string(),
                message: e.to_string(),
            })
        })?;
        Self::build(text, path.display().to_string(), Vec::new())
    }

    /// Sets one value, as `--set key=value` does (validated at once; on error the config is
    /// unchanged and ConfigError names the field).
    fn set(&mut self, key: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut overrides = self.overrides.clone();
        overrides.push(format!("{key}={}", override_text(value)?));
        *self = Self::build(self.text.clone(), self.source.clone(), overrides)?;
        Ok(())
    }

    /// The value of a key of the validated config (`"tyre.inflation_pressure"`, or a section
    /// name for a dict), or None when the key is absent (an optional value not set).
    fn get<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
        let table: toml::Table = self
            .config
            .to_toml_string()
            .parse()
            .map_err(|e| SolveError::new_err(format!("config TOML: {e}")))?;
        let mut cur = toml::Value::Table(table);
        for k in key.split('.') {
            match cur {
                toml::Value::Table(mut t) => match t.remove(k) {
                    Some(v) => cur = v,
                    None => return Ok(None),
                },
                _ => return Ok(None),
            }
        }
        Ok(Some(toml_to_py(py, &cur)?))
    }

    /// A copy (changing it leaves this one as it is).
    fn copy(&self) -> Self {
        self.clone()
    }

    /// The config as TOML (without comments), readable again by `Config.from_toml`.
    fn to_toml(&self) -> String {
        self.config.to_toml_string()
    }

    /// The `section.key=value` overrides applied so far, in order.
    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.overrides.clone()
    }

    /// Where the base text came from: a path, `<string>` or `<embedded default>`.
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }

    /// Values far outside a real tyre's range (the CLI's `warning:` lines); empty for the
    /// paper's tyre.
    fn plausibility_warnings(&self) -> Vec<String> {
        self.config
            .plausibility_warnings()
            .iter()
            .map(|w| w.to_string())
            .collect()
    }

    fn __repr__(&self) -> String {
        if self.overrides.is_empty() {
            format!("Config({})", self.source)
        } else {
            format!("Config({}, set={:?})", self.source, self.overrides)
        }
    }

    /// Pickling (Dask ships configs to its workers): text, source and overrides.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let this = slf.borrow();
        let ctor = slf.get_type().getattr("_restore")?;
        let args = (
            this.text.clone(),
            this.source.clone(),
            this.overrides.clone(),
        )
            .into_pyobject(py)?
            .into_any();
        Ok((ctor, args))
    }

    #[staticmethod]
    fn _restore(text: String, source: String, overrides: Vec<String>) -> PyResult<Self> {
        Self::build(text, source, overrides)
    }
}

/// The config with the CLI's `--solver` applied.
fn with_solver(cfg: &PyConfig, solver: Option<&str>) -> PyResult<TyreConfig> {
    let mut c = cfg.config.clone();
    c.solver = parse_solver(solver)?;
    Ok(c)
}

/// The CLI's `--exact auto|on|off` parser and message: `None` (auto), `Some(true)`,
/// `Some(false)`.
fn parse_exact(s: &str) -> PyResult<Option<bool>> {
    match s {
        "auto" => Ok(None),
        "on" => Ok(Some(true)),
        "off" => Ok(Some(false)),
        _ => Err(InputError::new_err(format!(
            "`{s}` is not an --exact choice; use auto, on or off"
        ))),
    }
}

/// The config with the CLI's `--solver` and `--exact` applied.
fn with_solver_exact(cfg: &PyConfig, solver: Option<&str>, exact: &str) -> PyResult<TyreConfig> {
    let mut c = with_solver(cfg, solver)?;
    c.exact_modes = parse_exact(exact)?;
    Ok(c)
}

/// Mode shapes as raw arrays: (points f64 [N,3], node part u32 [N], part names,
/// displacement complex128 [M,N,3], pressure complex128 [M,N] or None, labels,
/// frequencies [M], damping ratios [M] (NaN = undamped), undamped frequencies [M],
/// (ring nodes, circumferential, axial nodes)).
type ShapesRaw = (
    Vec<u8>,
    Vec<u8>,
    Vec<String>,
    Vec<u8>,
    Option<Vec<u8>>,
    Vec<String>,
    Vec<f64>,
    Vec<f64>,
    Vec<f64>,
    (usize, usize, usize),
);

fn f64_bytes(values: impl IntoIterator<Item = f64>) -> Vec<u8> {
    values.into_iter().flat_map(f64::to_le_bytes).collect()
}

fn shapes_raw(set: &visual::VariantModes) -> ShapesRaw {
    let points = f64_bytes(set.mesh.points.iter().flat_map(|p| *p));
    let mut part = vec![u32::MAX; set.mesh.points.len()];
    for cell in &set.mesh.cells {
        let nodes: &[usize] = match &cell.shape {
            CellShape::Quad(n) => n,
            CellShape::Hexahedron(n) => n,
        };
        for &n in nodes {
            part[n] = cell.part as u32;
        }
    }
    let part: Vec<u8> = part.into_iter().flat_map(u32::to_le_bytes).collect();
    let displacement = f64_bytes(
        set.modes
            .iter()
            .flat_map(|m| m.displacement.iter().flatten().flat_map(|z| [z.re, z.im])),
    );
    let pressure = set.modes.iter().all(|m| m.pressure.is_some()).then(|| {
        f64_bytes(set.modes.iter().flat_map(|m| {
            m.pressure
                .iter()
                .flatten()
                .flat_map(|z| [z.re, z.im])
                .collect::<Vec<_>>()
        }))
    });
    (
        points,
        part,
        set.mesh.part_names.clone(),
        displacement,
        pressure,
        set.modes.iter().map(|m| m.label.clone()).collect(),
        set.modes.iter().map(|m| m.frequency_hz).collect(),
        set.modes
            .iter()
            .map(|m| m.damping_ratio.unwrap_or(f64::NAN))
            .collect(),
        set.undamped_frequencies_hz.clone(),
        (set.ring_nodes, set.circumferential, set.axial_nodes),
    )
}

/// `tyrering modes`: returns (report JSON, calibration report JSON or None, shapes or None).
#[pyfunction]
#[pyo3(name = "modes", signature = (cfg, variant="full", count=80, damped=true, calibrated=false, solver=None, shapes=false, exact="auto"))]
#[allow(clippy::too_many_arguments)]
fn py_modes<'py>(
    py: Python<'py>,
    cfg: &PyConfig,
    variant: &str,
    count: usize,
    damped: bool,
    calibrated: bool,
    solver: Option<&str>,
    shapes: bool,
    exact: &str,
) -> PyResult<(String, Option<String>, Option<Bound<'py, PyTuple>>)> {
    let variant = parse_variant(variant)?;
    let config = with_solver_exact(cfg, solver, exact)?;
    let (report, calibration, shapes) = py
        .detach(move || -> tyrering::Result<_> {
            let mut config = config;
            let mut calibration = None;
            if calibrated {
                let c = calibrate_membrane::calibrate_sidewall(
                    &config,
                    &calibrate::CalibrationParams::default(),
                )?;
                config = c.apply_to(&config)?;
                calibration = Some(c);
            }
            let (r, set) = modes::modes_analysis(&config, variant, count, damped, shapes)?;
            Ok((r, calibration, set.as_ref().map(shapes_raw)))
        })
        .map_err(py_err)?;
    let shapes = match shapes {
        None => None,
        Some(s) => Some(shapes_tuple(py, s)?),
    };
    Ok((
        json(&report)?,
        calibration.as_ref().map(json).transpose()?,
        shapes,
    ))
}

fn shapes_tuple(py: Python<'_>, s: ShapesRaw) -> PyResult<Bound<'_, PyTuple>> {
    let items: Vec<Bound<'_, PyAny>> = vec![
        PyBytes::new(py, &s.0).into_any(),
        PyBytes::new(py, &s.1).into_any(),
        s.2.into_pyobject(py)?.into_any(),
        PyBytes::new(py, &s.3).into_any(),
        match s.4 {
            Some(p) => PyBytes::new(py, &p).into_any(),
            None => py.None().into_bound(py),
        },
        s.5.into_pyobject(py)?.into_any(),
        s.6.into_pyobject(py)?.into_any(),
        s.7.into_pyobject(py)?.into_any(),
        s.8.into_pyobject(py)?.into_any(),
        s.9.into_pyobject(py)?.into_any(),
    ];
    PyTuple::new(py, items)
}

/// `tyrering frf`: the report JSON.
#[pyfunction]
#[pyo3(name = "frf", signature = (cfg, drives, responses, variant="full", kind="mobility", fmin=None, fmax=300.0, df=0.5, method="subspace", modes=80, compare_variants=false, solver=None, exact="auto"))]
#[allow(clippy::too_many_arguments)]
fn py_frf(
    py: Python<'_>,
    cfg: &PyConfig,
    drives: Vec<String>,
    responses: Vec<String>,
    variant: &str,
    kind: &str,
    fmin: Option<f64>,
    fmax: f64,
    df: f64,
    method: &str,
    modes: usize,
    compare_variants: bool,
    solver: Option<&str>,
    exact: &str,
) -> PyResult<String> {
    let variant = parse_variant(variant)?;
    let kind = parse_kind(kind)?;
    let method = frf::FrfMethod::parse(method).ok_or_else(|| {
        InputError::new_err(format!(
            "`{method}` is not a method; use subspace or direct"
        ))
    })?;
    let drives = drives
        .iter()
        .map(|s| frf::parse_point(s))
        .collect::<tyrering::Result<Vec<_>>>()
        .map_err(py_err)?;
    let responses = responses
        .iter()
        .map(|s| frf::parse_response(s))
        .collect::<tyrering::Result<Vec<_>>>()
        .map_err(py_err)?;
    let frequencies = frf::frequency_grid(fmin.unwrap_or(df), fmax, df).map_err(py_err)?;
    let config = with_solver_exact(cfg, solver, exact)?;
    let mut request = frf::FrfRequest::new(variant, drives, responses, frequencies);
    request.kind = kind;
    request.method = method;
    request.structural_modes = modes;
    request.progress = false;
    if compare_variants {
        request.compare = vec![Variant::Full, Variant::RigidWheel, Variant::NoCavity];
    }
    let report = py
        .detach(move || frf::frf_analysis(&config, &request))
        .map_err(py_err)?;
    json(&report)
}

/// `tyrering calibrate`: (report JSON, the calibrated Config).
#[pyfunction]
#[pyo3(name = "calibrate", signature = (cfg, variant="full", solver=None, exact="auto"))]
fn py_calibrate(
    py: Python<'_>,
    cfg: &PyConfig,
    variant: &str,
    solver: Option<&str>,
    exact: &str,
) -> PyResult<(String, PyConfig)> {
    let variant = parse_variant(variant)?;
    let config = with_solver_exact(cfg, solver, exact)?;
    let (report, calibrated) = py
        .detach(move || -> tyrering::Result<_> {
            let r = calibrate_membrane::calibrate_sidewall(
                &config,
                &calibrate::CalibrationParams {
                    variant,
                    ..Default::default()
                },
            )?;
            let c = r.apply_to(&config)?;
            Ok((r, c))
        })
        .map_err(py_err)?;
    let source = format!("<calibrated on {}>", report.variant());
    Ok((json(&report)?, PyConfig::from_config(&calibrated, &source)?))
}

/// `tyrering ring`: the report JSON.
#[pyfunction]
#[pyo3(name = "ring", signature = (cfg, n_max=10, pretension="membrane"))]
fn py_ring(py: Python<'_>, cfg: &PyConfig, n_max: u32, pretension: &str) -> PyResult<String> {
    let pretension = parse_pretension(pretension)?;
    if n_max > 1000 {
        return Err(InputError::new_err(format!(
            "--n-max {n_max} is beyond any meaningful ring order; use at most 1000"
        )));
    }
    let config = cfg.config.clone();
    let r = py
        .detach(move || report::ring_report(&config, n_max, pretension))
        .map_err(config_py_err)?;
    json(&r)
}

/// `tyrering params`: the report JSON.
#[pyfunction]
#[pyo3(name = "params", signature = (cfg, exact=false))]
fn py_params(py: Python<'_>, cfg: &PyConfig, exact: bool) -> PyResult<String> {
    let config = cfg.config.clone();
    let r = py
        .detach(move || report::params_report(&config, exact))
        .map_err(config_py_err)?;
    json(&r)
}

/// `tyrering wheel`: the report JSON.
#[pyfunction]
#[pyo3(name = "wheel", signature = (cfg, count=12))]
fn py_wheel(py: Python<'_>, cfg: &PyConfig, count: usize) -> PyResult<String> {
    let config = cfg.config.clone();
    let r = py
        .detach(move || wheel::wheel_analysis(&config, count))
        .map_err(py_err)?;
    json(&r)
}

/// `tyrering cavity`: the report JSON.
#[pyfunction]
#[pyo3(name = "cavity", signature = (cfg, count=10))]
fn py_cavity(py: Python<'_>, cfg: &PyConfig, count: usize) -> PyResult<String> {
    let config = cfg.config.clone();
    let r = py
        .detach(move || cavity::cavity_report(&config, count))
        .map_err(py_err)?;
    json(&r)
}

/// `tyrering sweep`: (the JSON of `--out FILE.json`, the CSV's column names). Every run's
/// config is validated before the first run, as the CLI does; a bad key or value raises
/// ConfigError naming the field, with the CLI's message.
#[pyfunction]
#[pyo3(name = "sweep", signature = (cfg, vary, samples=None, seed=1, damped=false, variant="full", count=40, f_max=300.0, min_mac=0.5, frf=Vec::new(), solver=None, exact="auto"))]
#[allow(clippy::too_many_arguments)]
fn py_sweep(
    py: Python<'_>,
    cfg: &PyConfig,
    vary: Vec<String>,
    samples: Option<usize>,
    seed: u64,
    damped: bool,
    variant: &str,
    count: usize,
    f_max: f64,
    min_mac: f64,
    frf: Vec<String>,
    solver: Option<&str>,
    exact: &str,
) -> PyResult<(String, Vec<String>)> {
    let variant = parse_variant(variant)?;
    let exact = parse_exact(exact)?;
    let solver = parse_solver(solver)?;
    let factors = vary
        .iter()
        .map(|v| study::Factor::parse(v))
        .collect::<tyrering::Result<Vec<_>>>()
        .map_err(py_err)?;
    let frf = frf
        .iter()
        .map(|s| study_frf::FrfPeakSpec::parse(s))
        .collect::<tyrering::Result<Vec<_>>>()
        .map_err(py_err)?;
    let spec = study::StudySpec {
        factors,
        samples,
        seed,
        variant,
        damped,
        count,
        f_max_hz: f_max,
        solver,
        min_mac,
        frf,
        exact,
        ..Default::default()
    };
    spec.check().map_err(py_err)?;
    let base = cfg.config.clone();
    // the runs' configs, validated as the CLI validates them (`run_configs`); a config error
    // is raised as ConfigError with its field (the CLI's message, exit code 2 there)
    let points = spec.design_points().map_err(py_err)?;
    if let Err(e) = study::run_configs(&base, &spec, &points) {
        for p in &points {
            let o = study::run_overrides(&spec, p);
            if let Err(Error::Config(c)) = study::config_with(&base, &o, spec.solver) {
                return Err(config_err(&c, e.to_string()));
            }
        }
        return Err(py_err(e));
    }
    let r = py
        .detach(move || study::run_study(&base, &spec))
        .map_err(py_err)?;
    let columns = r.columns();
    let text = serde_json::to_string(&r.to_json())
        .map_err(|e| SolveError::new_err(format!("JSON serialization: {e}")))?;
    Ok((text, columns))
}

/// `tyrering sensitivity`: (report JSON, the (mode, parameter) pairs of the CSV's rows in
/// their order, 0-based).
#[pyfunction]
#[pyo3(name = "sensitivity", signature = (cfg, variant="full", f_max=300.0, params=None, damped=false, method="auto", step=1e-3, solver=None))]
#[allow(clippy::too_many_arguments)]
fn py_sensitivity(
    py: Python<'_>,
    cfg: &PyConfig,
    variant: &str,
    f_max: f64,
    params: Option<Vec<String>>,
    damped: bool,
    method: &str,
    step: f64,
    solver: Option<&str>,
) -> PyResult<(String, Vec<(usize, usize)>)> {
    let variant = parse_variant(variant)?;
    let solver = parse_solver(solver)?;
    let method = match method {
        "auto" => sensitivity::MethodChoice::Auto,
        "whole" => sensitivity::MethodChoice::Whole,
        _ => {
            return Err(InputError::new_err(format!(
                "`{method}` is not a method; use auto or whole"
            )))
        }
    };
    let options = sensitivity::SensitivityOptions {
        variant,
        f_max_hz: f_max,
        params: params.unwrap_or_default(),
        damped,
        relative_step: step,
        method,
        solver,
    };
    let config = cfg.config.clone();
    let r = py
        .detach(move || sensitivity::sensitivity_analysis(&config, &options))
        .map_err(py_err)?;
    let order = r.ranked().iter().map(|&(i, j, _)| (i, j)).collect();
    Ok((json(&r)?, order))
}

#[pymodule]
#[pyo3(name = "_native")]
fn native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("TyreringError", py.get_type::<TyreringError>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("SolveError", py.get_type::<SolveError>())?;
    m.add("DEFAULT_TOML", tyrering::config::DEFAULT_TOML)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<PyConfig>()?;
    m.add_function(wrap_pyfunction!(py_modes, m)?)?;
    m.add_function(wrap_pyfunction!(py_frf, m)?)?;
    m.add_function(wrap_pyfunction!(py_calibrate, m)?)?;
    m.add_function(wrap_pyfunction!(py_ring, m)?)?;
    m.add_function(wrap_pyfunction!(py_params, m)?)?;
    m.add_function(wrap_pyfunction!(py_wheel, m)?)?;
    m.add_function(wrap_pyfunction!(py_cavity, m)?)?;
    m.add_function(wrap_pyfunction!(py_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(py_sensitivity, m)?)?;
    Ok(())
}
