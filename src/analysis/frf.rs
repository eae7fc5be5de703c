//! Steady-state harmonic response of a variant (Section 4.2): FRFs from tread or rim forces to
//! tread / rim motion, cavity pressure and the spindle loads, by the subspace method (the
//! default, as the paper) or a direct sparse complex solve of the full model.
//!
//! For a harmonic force `f e^{j w t}` the steady state of the u-p system (see
//! [`super::system`]) is `x(w) = D(w)^-1 f`, `D(w) = K_T + j H - w^2 M + j w C` (with the
//! cavity blocks, Section 4.1's hysteretic treadband `E* = E'(1 + j eta)` (Eqs. 23-24) and
//! viscous sidewall dashpots). An output is `y = (o_K + j o_H + j w o_C - w^2 o_M)^T x`
//! ([`crate::solve::frf::Observation`]):
//!
//! | response | output | units per N |
//! |---|---|---|
//! | `radial@0deg` (tread), `rim-axial@90deg` | `d^T u_node` times 1, `j w`, `-w^2` (receptance, mobility, inertance) | m, m/s, m/s^2 |
//! | `pressure@0deg` | the pressure of the cavity node nearest the tread point | Pa |
//! | `spindle-fx` ... `spindle-mz` | the load on the spindle ([`crate::model::reaction`]) | N, N m |
//!
//! The subspace FRF is `H(w) = o_r(w)^T (K_r + j H_r + j w C_r - w^2 M_r)^-1 f_r` on the
//! reduced system of [`super::system::TyreSystem`], whose basis holds the static response of
//! every drive force (exact in the static limit; [`super::system`]). The direct FRF solves
//! `D(w) x = f` with a sparse LU per frequency ([`crate::solve::frf::direct_frf`]).
//!
//! Point specifications (`--drive`, `--response`):
//!
//! ```text
//!   radial@0deg            tread node nearest to theta = 0, y = 0 (centre line), along e_r
//!   tangential@90deg,y=0.03  along e_theta, at y = 0.03 m from the centre line
//!   axial@0deg             along e_y
//!   rim-radial@0deg        rim (flexible wheel) node of the cavity-side surface nearest theta, y
//!   pressure@0deg          cavity node nearest the tread at theta, y (cavity variants)
//!   spindle-fx | fy | fz | mx | my | mz   spindle loads (responses only)
//! ```
//!
//! theta is about +y from +x (x forward, z up): `radial@0deg` pushes the tread outward along +x.

use std::path::{Path, PathBuf};
use std::time::Instant;

use faer::c64;
use serde::Serialize;

use super::rotation_frf::{fixed_frame_frf_by, periodicity_of, FixedFrameMethod, FrfFrame};
use super::system::{SystemOptions, TyreSystem};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::geometry::{self, Vec3};
use crate::model::reaction::SPINDLE_COMPONENTS;
use crate::model::structural::StructuralModel;
use crate::model::Variant;
use crate::post::csv_frf::{read_frf_csv, Frf};
use crate::post::plot::{FrfCurve, FrfPlot, LineStyle, MagnitudeScale, Picture};
use crate::post::table::Table;
use crate::post::uff::{self, AxisInfo, Dataset, DofId, FunctionAtDof};
use crate::solve::frf::{direct_frf_with_progress, Observation, ResponseKind, SparseVector};

/// Direction of a point force or response, in the fixed cylindrical frame of the point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    /// `e_r = (cos t, 0, -sin t)`.
    Radial,
    /// `e_theta = (-sin t, 0, -cos t)`.
    Tangential,
    /// `e_y = (0, 1, 0)`.
    Axial,
}

impl Direction {
    fn name(&self) -> &'static str {
        match self {
            Direction::Radial => "radial",
            Direction::Tangential => "tangential",
            Direction::Axial => "axial",
        }
    }

    fn vector(&self, theta: f64) -> Vec3 {
        match self {
            Direction::Radial => geometry::radial(theta),
            Direction::Tangential => geometry::circumferential(theta),
            Direction::Axial => geometry::AXIAL,
        }
    }
}

/// Which structural surface a point is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Surface {
    /// The treadband ring.
    Tread,
    /// The rim of the flexible wheel (cavity-side surface).
    Rim,
}

/// A structural point and direction: `radial@0deg`, `rim-axial@45deg,y=0.02`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PointSpec {
    /// Tread or rim.
    pub surface: Surface,
    /// Direction.
    pub direction: Direction,
    /// Angle (degrees).
    pub theta_deg: f64,
    /// Axial position (m from the ring centre line), `None` = 0.
    pub y: Option<f64>,
}

/// A response: a structural point, a cavity pressure, or a spindle load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum ResponseSpec {
    /// Motion of a point (of the requested [`ResponseKind`]).
    Point(PointSpec),
    /// Cavity pressure next to the tread at `theta_deg`, `y`.
    Pressure {
        /// Angle (degrees).
        theta_deg: f64,
        /// Axial position (m).
        y: Option<f64>,
    },
    /// Spindle load component 0..6 = Fx, Fy, Fz, Mx, My, Mz.
    Spindle(usize),
}

fn fmt_num(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.to_string()
    }
}

fn location_label(theta_deg: f64, y: Option<f64>) -> String {
    match y {
        Some(y) => format!("{}deg,y={}", fmt_num(theta_deg), fmt_num(y)),
        None => format!("{}deg", fmt_num(theta_deg)),
    }
}

impl PointSpec {
    /// Canonical text (parses back to the same spec).
    pub fn label(&self) -> String {
        let prefix = match self.surface {
            Surface::Tread => "",
            Surface::Rim => "rim-",
        };
        format!(
            "{prefix}{}@{}",
            self.direction.name(),
            location_label(self.theta_deg, self.y)
        )
    }
}

impl ResponseSpec {
    /// Canonical text.
    pub fn label(&self) -> String {
        match self {
            ResponseSpec::Point(p) => p.label(),
            ResponseSpec::Pressure { theta_deg, y } => {
                format!("pressure@{}", location_label(*theta_deg, *y))
            }
            ResponseSpec::Spindle(k) => SPINDLE_COMPONENTS[*k].to_string(),
        }
    }
}

const POINT_HELP: &str = "use DIRECTION@ANGLEdeg[,y=METRES] with DIRECTION radial, tangential \
or axial (rim-radial, ... for a rim point), e.g. `radial@0deg` or `axial@90deg,y=0.03`";

/// `@ANGLE[deg][,y=Y]`: angle in degrees and optional axial position.
fn parse_location(spec: &str, rest: &str) -> Result<(f64, Option<f64>)> {
    let (angle, y) = match rest.split_once(',') {
        Some((a, y)) => (a.trim(), Some(y.trim())),
        None => (rest.trim(), None),
    };
    let number = angle.strip_suffix("deg").unwrap_or(angle).trim();
    let theta: f64 = number.parse().map_err(|_| {
        Error::Input(format!(
            "`{spec}`: `{angle}` is not an angle in degrees; {POINT_HELP}"
        ))
    })?;
    if !theta.is_finite() {
        return Err(Error::Input(format!(
            "`{spec}`: the angle must be finite; {POINT_HELP}"
        )));
    }
    let y = match y {
        None => None,
        Some(y) => {
            let v = y
                .strip_prefix("y=")
                .and_then(|v| v.trim().strip_suffix('m').or(Some(v.trim())))
                .and_then(|v| v.trim().parse::<f64>().ok())
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    Error::Input(format!(
                        "`{spec}`: `{y}` is not an axial position `y=METRES`; {POINT_HELP}"
                    ))
                })?;
            Some(v)
        }
    };
    Ok((theta, y))
}

/// Parses a drive (or a structural response point): `radial@0deg`, `rim-axial@90deg,y=0.01`.
pub fn parse_point(spec: &str) -> Result<PointSpec> {
    let s = spec.trim().to_ascii_lowercase();
    let (head, rest) = s
        .split_once('@')
        .ok_or_else(|| Error::Input(format!("`{spec}` has no `@ANGLE`; {POINT_HELP}")))?;
    let (surface, dir) = match head.trim().strip_prefix("rim-") {
        Some(d) => (Surface::Rim, d),
        None => (Surface::Tread, head.trim()),
    };
    let direction = match dir {
        "radial" | "r" => Direction::Radial,
        "tangential" | "t" | "theta" => Direction::Tangential,
        "axial" | "a" | "y" | "lateral" => Direction::Axial,
        other => {
            return Err(Error::Input(format!(
                "`{spec}`: `{other}` is not a direction; {POINT_HELP}"
            )))
        }
    };
    let (theta_deg, y) = parse_location(spec, rest)?;
    Ok(PointSpec {
        surface,
        direction,
        theta_deg,
        y,
    })
}

/// Parses a response: a point (see [`parse_point`]), `pressure@ANGLEdeg[,y=Y]`, or
/// `spindle-fx|fy|fz|mx|my|mz`.
pub fn parse_response(spec: &str) -> Result<ResponseSpec> {
    let s = spec.trim().to_ascii_lowercase();
    if let Some(k) = SPINDLE_COMPONENTS.iter().position(|c| *c == s) {
        return Ok(ResponseSpec::Spindle(k));
    }
    if s.starts_with("spindle") {
        return Err(Error::Input(format!(
            "`{spec}` is not a spindle load; use one of {}",
            SPINDLE_COMPONENTS.join(", ")
        )));
    }
    if let Some(rest) = s.strip_prefix("pressure@") {
        let (theta_deg, y) = parse_location(spec, rest)?;
        return Ok(ResponseSpec::Pressure { theta_deg, y });
    }
    parse_point(spec)
        .map(ResponseSpec::Point)
        .map_err(|e| match e {
            Error::Input(m) => Error::Input(format!(
                "{m}; responses may also be `pressure@ANGLEdeg` or `spindle-fz` (fx, fy, fz, mx, my, mz)"
            )),
            other => other,
        })
}

/// Parses a response kind as `tyrering frf --kind` does: `receptance`, `mobility`,
/// `inertance` (or its synonym `accelerance`).
pub fn parse_kind(s: &str) -> Result<ResponseKind> {
    match s.trim() {
        "receptance" => Ok(ResponseKind::Receptance),
        "mobility" => Ok(ResponseKind::Mobility),
        "inertance" | "accelerance" => Ok(ResponseKind::Inertance),
        other => Err(Error::Input(format!(
            "`{other}` is not a response kind; use receptance, mobility or inertance"
        ))),
    }
}

/// Which solver computes the FRFs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum FrfMethod {
    /// Reduced (subspace) system, Section 4.2 (fast).
    #[default]
    Subspace,
    /// Sparse complex LU of the full model at every frequency (reference).
    Direct,
}

impl FrfMethod {
    /// Parses `subspace` / `direct`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "subspace" => Some(FrfMethod::Subspace),
            "direct" => Some(FrfMethod::Direct),
            _ => None,
        }
    }
}

/// Frequencies `fmin, fmin + df, ..., <= fmax` (Hz), checked.
pub fn frequency_grid(fmin: f64, fmax: f64, df: f64) -> Result<Vec<f64>> {
    if !(fmin.is_finite() && fmax.is_finite() && df.is_finite()) {
        return Err(Error::Input(
            "--fmin, --fmax and --df must be finite numbers".into(),
        ));
    }
    if fmin < 0.0 || fmax < fmin {
        return Err(Error::Input(format!(
            "frequency range {fmin}..{fmax} Hz: give 0 <= --fmin <= --fmax"
        )));
    }
    if df <= 0.0 {
        return Err(Error::Input(format!(
            "--df {df}: the frequency step must be positive"
        )));
    }
    let count = ((fmax - fmin) / df + 1e-9).floor() + 1.0;
    if count > 1.0e6 {
        return Err(Error::Input(format!(
            "{count:.0} frequencies: more than a million; use a larger --df"
        )));
    }
    Ok((0..count as usize).map(|k| fmin + k as f64 * df).collect())
}

/// What to compute.
#[derive(Debug, Clone)]
pub struct FrfRequest {
    /// Model variant.
    pub variant: Variant,
    /// Drive points (unit forces).
    pub drives: Vec<PointSpec>,
    /// Responses.
    pub responses: Vec<ResponseSpec>,
    /// Receptance, mobility or inertance for point responses.
    pub kind: ResponseKind,
    /// Frequencies (Hz).
    pub frequencies_hz: Vec<f64>,
    /// Solver.
    pub method: FrfMethod,
    /// Structural modes of the subspace (the basis holds ~25 % more plus the drives' static
    /// responses).
    pub structural_modes: usize,
    /// Also compute these variants (with the same points, where they exist) for comparison.
    pub compare: Vec<Variant>,
    /// Progress messages on stderr.
    pub progress: bool,
    /// The frame of the drive and the responses of a spinning tyre
    /// ([`super::rotation_frf`]; at rest the two coincide).
    pub frame: FrfFrame,
}

impl FrfRequest {
    /// A subspace request with 80 modes, no comparison, no progress.
    pub fn new(
        variant: Variant,
        drives: Vec<PointSpec>,
        responses: Vec<ResponseSpec>,
        frequencies_hz: Vec<f64>,
    ) -> Self {
        FrfRequest {
            variant,
            drives,
            responses,
            kind: ResponseKind::Receptance,
            frequencies_hz,
            method: FrfMethod::Subspace,
            structural_modes: 80,
            compare: Vec::new(),
            progress: false,
            frame: FrfFrame::Fixed,
        }
    }
}

/// Where a specification landed in the mesh.
#[derive(Debug, Clone, Serialize)]
pub struct ResolvedPoint {
    /// Canonical specification.
    pub spec: String,
    /// `"ring"`, `"wheel"`, `"cavity"` or `"spindle"`.
    pub part: String,
    /// Node (global structural number, or cavity node); none for the spindle.
    pub node: Option<usize>,
    /// Node coordinates (m); the origin for the spindle.
    pub position: Vec3,
    /// Node angle (degrees).
    pub theta_deg: f64,
    #[serde(skip)]
    terms: SparseVector,
    #[serde(skip)]
    uff: (i64, i32),
}

/// One computed FRF.
#[derive(Debug, Clone, Serialize)]
pub struct FrfPair {
    /// `response / drive`.
    pub name: String,
    /// Response specification.
    pub response: String,
    /// Drive specification.
    pub drive: String,
    /// What it is (`Receptance`, `Cavity pressure`, `Spindle force`, ...).
    pub quantity: String,
    /// Units (per N of drive force).
    pub units: String,
    /// Response kind of a point response (receptance for pressure and spindle loads).
    pub kind: ResponseKind,
    /// Real parts.
    pub real: Vec<f64>,
    /// Imaginary parts.
    pub imag: Vec<f64>,
    /// Magnitudes `|H|`.
    pub magnitude: Vec<f64>,
    /// Phases (degrees, in (-180, 180]).
    pub phase_deg: Vec<f64>,
    #[serde(skip)]
    uff_response: (i64, i32),
    #[serde(skip)]
    uff_reference: (i64, i32),
}

impl FrfPair {
    /// Complex values.
    pub fn values(&self) -> Vec<c64> {
        self.real
            .iter()
            .zip(&self.imag)
            .map(|(&a, &b)| c64::new(a, b))
            .collect()
    }

    /// A name safe in CSV headers, file names and after [`crate::post::csv_frf`]'s header
    /// normalization: lower case, `[a-z0-9@.=]` kept, everything else `_`.
    pub fn slug(&self) -> String {
        slug(&self.name)
    }
}

/// Lower case, `[a-z0-9@.=]` kept, runs of anything else as one `_`, no `_` at the ends.
pub fn slug(name: &str) -> String {
    let mut s = String::new();
    for ch in name.to_lowercase().chars() {
        if ch.is_ascii_alphanumeric() || "@.=".contains(ch) {
            s.push(ch);
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    s.trim_matches('_').to_string()
}

/// The FRFs of one variant.
#[derive(Debug, Clone, Serialize)]
pub struct VariantFrf {
    /// Variant.
    pub variant: Variant,
    /// Free DOFs of the full model (structure + cavity).
    pub dof: usize,
    /// Size of the reduced system.
    pub reduced_size: usize,
    /// Drive points as resolved.
    pub drives: Vec<ResolvedPoint>,
    /// Response points as resolved.
    pub responses: Vec<ResolvedPoint>,
    /// FRFs, response-major (`responses x drives`).
    pub pairs: Vec<FrfPair>,
    /// Specifications that do not exist in this variant (skipped).
    pub skipped: Vec<String>,
    /// Seconds: model and reduced system.
    pub build_s: f64,
    /// Seconds: the frequency sweep.
    pub sweep_s: f64,
}

/// Result of [`frf_analysis`].
#[derive(Debug, Clone, Serialize)]
pub struct FrfReport {
    /// Solver used.
    pub method: FrfMethod,
    /// Frequencies (Hz).
    pub frequencies_hz: Vec<f64>,
    /// The frame the drives and responses are fixed in (`"fixed"`: the ground, `"rotating"`:
    /// the spinning tyre; [`super::rotation_frf`]).
    pub frame: FrfFrame,
    /// Spin speed Omega of the tyre (rad/s; 0 at rest, where the frames coincide).
    pub rotation_speed_rad_s: f64,
    /// The requested variant first, then the comparison variants.
    pub variants: Vec<VariantFrf>,
}

fn uff_direction(d: &Vec3) -> i32 {
    for (c, v) in d.iter().enumerate() {
        if (v.abs() - 1.0).abs() < 1e-9 {
            return if *v > 0.0 {
                c as i32 + 1
            } else {
                -(c as i32 + 1)
            };
        }
    }
    0
}

fn wrapped_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let x = a.rem_euclid(t);
    if x > 0.5 * t {
        x - t
    } else {
        x
    }
}

fn ring_y_range(model: &StructuralModel) -> (f64, f64) {
    let ys = model.ring().mesh.nodes.iter().map(|p| p[1]);
    ys.clone()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        })
}

fn check_y(spec: &str, y: f64, model: &StructuralModel) -> Result<()> {
    let (lo, hi) = ring_y_range(model);
    if y < lo - 1e-9 || y > hi + 1e-9 {
        return Err(Error::Input(format!(
            "`{spec}`: y = {y} m is off the treadband (y from {lo:.4} to {hi:.4} m)"
        )));
    }
    Ok(())
}

/// Resolves a structural point to its node and the force / displacement terms `d^T u`.
fn resolve_point(model: &StructuralModel, p: &PointSpec) -> Result<ResolvedPoint> {
    let spec = p.label();
    let theta = p.theta_deg.to_radians();
    let y = p.y.unwrap_or(0.0);
    let node = match p.surface {
        Surface::Tread => {
            check_y(&spec, y, model)?;
            let g = &model.ring_grid;
            let nc = g.circumferential;
            let i = (theta.rem_euclid(std::f64::consts::TAU) / std::f64::consts::TAU * nc as f64)
                .round() as usize
                % nc;
            let (lo, hi) = ring_y_range(model);
            let na = g.axial_nodes - 1;
            let j = (((y - lo) / (hi - lo)) * na as f64)
                .round()
                .clamp(0.0, na as f64) as usize;
            g.node(i, j)
        }
        Surface::Rim => {
            let wheel = model
                .parts
                .iter()
                .find(|q| q.name == "wheel")
                .ok_or_else(|| {
                    Error::Input(format!(
                        "`{spec}`: the {} variant has no flexible wheel; rim points need `full` or `no-cavity`",
                        model.variant.name()
                    ))
                })?;
            let mut nodes: Vec<usize> = wheel
                .pressure_elements
                .iter()
                .flat_map(|&e| wheel.mesh.elements[e].nodes)
                .collect();
            nodes.sort_unstable();
            nodes.dedup();
            let score = |n: usize| {
                let x = wheel.mesh.nodes[n];
                let r = geometry::radius_of(&x);
                let dt = wrapped_angle(geometry::theta_of(&x) - theta) * r;
                dt * dt + (x[1] - y).powi(2)
            };
            let best = nodes
                .into_iter()
                .min_by(|a, b| score(*a).total_cmp(&score(*b)))
                .ok_or_else(|| Error::Input(format!("`{spec}`: the rim has no wetted nodes")))?;
            wheel.offset + best
        }
    };
    let position = model
        .node_position(node)
        .ok_or_else(|| Error::Solve(format!("`{spec}`: node {node} has no coordinates")))?;
    let node_theta = geometry::theta_of(&position);
    let d = p.direction.vector(node_theta);
    let mut terms = Vec::new();
    for (c, dc) in d.iter().enumerate() {
        if dc.abs() > 1e-15 {
            let eq = model
                .dofmap
                .structural(node, c)
                .ok_or_else(|| Error::Input(format!("`{spec}`: node {node} is constrained")))?;
            terms.push((eq, *dc));
        }
    }
    Ok(ResolvedPoint {
        spec,
        part: match p.surface {
            Surface::Tread => "ring".into(),
            Surface::Rim => "wheel".into(),
        },
        node: Some(node),
        position,
        theta_deg: node_theta.to_degrees(),
        terms,
        uff: (node as i64 + 1, uff_direction(&d)),
    })
}

/// The unit force (and the displacement output) of a structural point: `(equation,
/// direction component)` terms ([`parse_point`]'s node and direction, as `frf` resolves it).
pub fn point_terms(model: &StructuralModel, p: &PointSpec) -> Result<SparseVector> {
    resolve_point(model, p).map(|r| r.terms)
}

/// A response's observation, quantity, units and kind.
struct ResolvedResponse {
    point: ResolvedPoint,
    observation: Observation,
    kind: ResponseKind,
    quantity: String,
    units: String,
}

fn resolve_response(
    system: &TyreSystem,
    spindle: &[Observation; 6],
    r: &ResponseSpec,
    kind: ResponseKind,
) -> Result<ResolvedResponse> {
    let model = &system.structure;
    match r {
        ResponseSpec::Point(p) => {
            let point = resolve_point(model, p)?;
            let (quantity, units) = match kind {
                ResponseKind::Receptance => ("Receptance", "m/N"),
                ResponseKind::Mobility => ("Mobility", "m/(N s)"),
                ResponseKind::Inertance => ("Inertance", "m/(N s^2)"),
            };
            Ok(ResolvedResponse {
                observation: Observation::combination(point.spec.clone(), point.terms.clone()),
                point,
                kind,
                quantity: quantity.into(),
                units: units.into(),
            })
        }
        ResponseSpec::Pressure { theta_deg, y } => {
            let spec = r.label();
            let cav = system.cavity.as_ref().ok_or_else(|| {
                Error::Input(format!(
                    "`{spec}`: the {} variant has no air cavity; pressure responses need `full` or `rigid-wheel`",
                    model.variant.name()
                ))
            })?;
            let yv = y.unwrap_or(0.0);
            check_y(&spec, yv, model)?;
            let r_max = cav
                .mesh
                .nodes
                .iter()
                .map(geometry::radius_of)
                .fold(0.0, f64::max);
            let target = geometry::point(r_max, theta_deg.to_radians(), yv);
            let dist = |p: &Vec3| (0..3).map(|c| (p[c] - target[c]).powi(2)).sum::<f64>();
            let node = (0..cav.n())
                .min_by(|a, b| dist(&cav.mesh.nodes[*a]).total_cmp(&dist(&cav.mesh.nodes[*b])))
                .ok_or_else(|| Error::Input(format!("`{spec}`: the cavity mesh is empty")))?;
            let position = cav.mesh.nodes[node];
            let eq = model.n() + node;
            let n_struct = model.dofmap.structural_nodes() as i64;
            Ok(ResolvedResponse {
                point: ResolvedPoint {
                    spec: spec.clone(),
                    part: "cavity".into(),
                    node: Some(node),
                    position,
                    theta_deg: geometry::theta_of(&position).to_degrees(),
                    terms: vec![(eq, 1.0)],
                    uff: (n_struct + node as i64 + 1, 0),
                },
                observation: Observation::dof(spec, eq),
                kind: ResponseKind::Receptance,
                quantity: "Cavity pressure".into(),
                units: "Pa/N".into(),
            })
        }
        ResponseSpec::Spindle(k) => {
            let spec = r.label();
            let n_all =
                model.dofmap.structural_nodes() + system.cavity.as_ref().map_or(0, |c| c.n());
            Ok(ResolvedResponse {
                point: ResolvedPoint {
                    spec,
                    part: "spindle".into(),
                    node: None,
                    position: [0.0; 3],
                    theta_deg: 0.0,
                    terms: Vec::new(),
                    uff: (n_all as i64 + 1, *k as i32 + 1),
                },
                observation: spindle[*k].clone(),
                kind: ResponseKind::Receptance,
                quantity: if *k < 3 {
                    "Spindle force".into()
                } else {
                    "Spindle moment".into()
                },
                units: if *k < 3 { "N/N".into() } else { "N m/N".into() },
            })
        }
    }
}

fn note(progress: bool, msg: &str) {
    if progress {
        crate::progress::println(&format!("frf: {msg}"));
    }
}

/// Computes the FRFs of one variant.
fn variant_frf(
    config: &Config,
    req: &FrfRequest,
    variant: Variant,
    primary: bool,
) -> Result<VariantFrf> {
    let t0 = Instant::now();
    let mut skipped = Vec::new();
    // the drive forces are needed before the reduced system (their static responses augment
    // the basis); the structural model is deterministic, so its equation numbers are those of
    // the system built next
    let pre = StructuralModel::build(config, variant)?;
    let mut drives = Vec::new();
    for d in &req.drives {
        match resolve_point(&pre, d) {
            Ok(p) => drives.push(p),
            Err(e) if !primary && e.is_bad_input() => {
                return Err(Error::Input(format!(
                    "drive `{}` does not exist in the {} variant: {e}",
                    d.label(),
                    variant.name()
                )))
            }
            Err(e) => return Err(e),
        }
    }
    // the static responses to unit loads at the structural response points too: with them
    // the basis holds the adjoint (dual) solutions of those outputs, which makes the outputs'
    // error second order in the basis error (the weak cross-couplings need it)
    let mut corrections: Vec<SparseVector> = drives.iter().map(|d| d.terms.clone()).collect();
    for r in &req.responses {
        if let ResponseSpec::Point(p) = r {
            if let Ok(q) = resolve_point(&pre, p) {
                if !corrections.contains(&q.terms) {
                    corrections.push(q.terms);
                }
            }
        }
    }
    drop(pre);
    note(
        req.progress,
        &format!("{}: building and reducing the model", variant.name()),
    );
    let options = SystemOptions {
        structural_modes: req.structural_modes,
        static_corrections: corrections,
        ..SystemOptions::default()
    };
    let system = TyreSystem::build(config, variant, &options)?;
    let spindle = system
        .structure
        .spindle_loads(&system.prestate, system.cavity.as_ref());
    let mut responses = Vec::new();
    for r in &req.responses {
        match resolve_response(&system, &spindle, r, req.kind) {
            Ok(x) => responses.push(x),
            Err(e) if !primary && e.is_bad_input() => skipped.push(r.label()),
            Err(e) => return Err(e),
        }
    }
    let build_s = t0.elapsed().as_secs_f64();
    let inputs: Vec<(String, SparseVector)> = drives
        .iter()
        .map(|d| (d.spec.clone(), d.terms.clone()))
        .collect();
    let outputs: Vec<(Observation, ResponseKind)> = responses
        .iter()
        .map(|r| (r.observation.clone(), r.kind))
        .collect();
    let nf = req.frequencies_hz.len();
    let t1 = Instant::now();
    note(
        req.progress,
        &format!(
            "{}: {} frequencies x {} drives x {} responses ({})",
            variant.name(),
            nf,
            inputs.len(),
            outputs.len(),
            match req.method {
                FrfMethod::Subspace => "subspace",
                FrfMethod::Direct => "direct sparse LU",
            }
        ),
    );
    let sweep = crate::progress::stage(format!("{}: FRF sweep, {nf} frequencies", variant.name()));
    let fixed_frame = req.frame == FrfFrame::Fixed && system.structure.spin_speed != 0.0;
    let data = match req.method {
        _ if fixed_frame => {
            let periodicity = periodicity_of(config, &system)?;
            let method = match req.method {
                FrfMethod::Subspace => FixedFrameMethod::Subspace,
                FrfMethod::Direct => FixedFrameMethod::Direct,
            };
            fixed_frame_frf_by(
                &system,
                periodicity.as_ref(),
                method,
                &inputs,
                &outputs,
                &req.frequencies_hz,
            )?
        }
        FrfMethod::Subspace => system.frf_subspace(&inputs, &outputs, &req.frequencies_hz)?,
        FrfMethod::Direct => {
            let sys = system.physical_system()?;
            let step = (nf / 10).max(1);
            let show = req.progress;
            sweep.set_length(nf as u64);
            direct_frf_with_progress(
                &sys,
                &inputs,
                &outputs,
                &req.frequencies_hz,
                &|done, total| {
                    sweep.inc(1);
                    if show && (done % step == 0 || done == total) {
                        crate::progress::println(&format!("frf: {done}/{total} frequencies"));
                    }
                },
            )?
        }
    };
    sweep.finish();
    let sweep_s = t1.elapsed().as_secs_f64();
    let mut pairs = Vec::new();
    for (o, r) in responses.iter().enumerate() {
        for (i, d) in drives.iter().enumerate() {
            let v = &data.values[o][i];
            pairs.push(FrfPair {
                name: format!("{} / {}", r.point.spec, d.spec),
                response: r.point.spec.clone(),
                drive: d.spec.clone(),
                quantity: r.quantity.clone(),
                units: r.units.clone(),
                kind: r.kind,
                real: v.iter().map(|z| z.re).collect(),
                imag: v.iter().map(|z| z.im).collect(),
                magnitude: v.iter().map(|z| z.norm()).collect(),
                phase_deg: v.iter().map(|z| z.arg().to_degrees()).collect(),
                uff_response: r.point.uff,
                uff_reference: d.uff,
            });
        }
    }
    Ok(VariantFrf {
        variant,
        dof: system.structure.n() + system.cavity.as_ref().map_or(0, |c| c.n()),
        reduced_size: system.reduced_size(),
        drives,
        responses: responses.into_iter().map(|r| r.point).collect(),
        pairs,
        skipped,
        build_s,
        sweep_s,
    })
}

/// Computes the FRFs of a request (the requested variant, then the comparison variants).
pub fn frf_analysis(config: &Config, req: &FrfRequest) -> Result<FrfReport> {
    if req.drives.is_empty() {
        return Err(Error::Input(
            "no drive: give at least one --drive, e.g. `radial@0deg`".into(),
        ));
    }
    if req.responses.is_empty() {
        return Err(Error::Input(
            "no response: give at least one --response, e.g. `radial@180deg` or `spindle-fz`"
                .into(),
        ));
    }
    if req.frequencies_hz.is_empty() {
        return Err(Error::Input("no frequencies to compute".into()));
    }
    if req.structural_modes == 0 {
        return Err(Error::Input(
            "the subspace needs at least one structural mode".into(),
        ));
    }
    let mut variants = vec![variant_frf(config, req, req.variant, true)?];
    for &v in &req.compare {
        if v == req.variant {
            continue;
        }
        match variant_frf(config, req, v, false) {
            Ok(r) => {
                if !r.skipped.is_empty() {
                    note(
                        true,
                        &format!(
                            "{}: skipped {} (not in this variant)",
                            v.name(),
                            r.skipped.join(", ")
                        ),
                    );
                }
                variants.push(r)
            }
            Err(e) if e.is_bad_input() => note(true, &format!("{}: skipped: {e}", v.name())),
            Err(e) => return Err(e),
        }
    }
    Ok(FrfReport {
        method: req.method,
        frequencies_hz: req.frequencies_hz.clone(),
        frame: req.frame,
        rotation_speed_rad_s: config.tyre.rotation_speed,
        variants,
    })
}

/// Local maxima of `|H|` (the resonance peaks), the `count` largest, by frequency.
pub fn peaks(frequencies_hz: &[f64], values: &[c64], count: usize) -> Vec<(f64, f64)> {
    let m: Vec<f64> = values.iter().map(|z| z.norm()).collect();
    let mut p: Vec<(f64, f64)> = (1..m.len().saturating_sub(1))
        .filter(|&k| m[k] > m[k - 1] && m[k] >= m[k + 1])
        .map(|k| (frequencies_hz[k], m[k]))
        .collect();
    p.sort_by(|a, b| b.1.total_cmp(&a.1));
    p.truncate(count);
    p.sort_by(|a, b| a.0.total_cmp(&b.0));
    p
}

impl FrfReport {
    /// The requested variant's result.
    pub fn primary(&self) -> &VariantFrf {
        &self.variants[0]
    }

    /// Human summary: the points as resolved and the largest peaks of every FRF.
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        let f = &self.frequencies_hz;
        if self.rotation_speed_rad_s != 0.0 {
            s.push_str(&match self.frame {
                FrfFrame::Fixed => format!(
                    "fixed frame: drives and responses fixed in space, the tyre spinning at {:.3} rad/s (each harmonic n solved at f +/- n Omega / 2 pi in the rotating frame)\n",
                    self.rotation_speed_rad_s
                ),
                FrfFrame::Rotating => format!(
                    "rotating frame: drives and responses turning with the tyre, spinning at {:.3} rad/s\n",
                    self.rotation_speed_rad_s
                ),
            });
        }
        for v in &self.variants {
            s.push_str(&format!(
                "{} model, {} DOFs (reduced {}), {} frequencies {:.2}..{:.2} Hz, {:?}: model {:.2} s, sweep {:.3} s\n",
                v.variant.name(),
                v.dof,
                v.reduced_size,
                f.len(),
                f[0],
                f[f.len() - 1],
                self.method,
                v.build_s,
                v.sweep_s
            ));
            let role = std::iter::repeat_n("drive", v.drives.len())
                .chain(std::iter::repeat_n("response", v.responses.len()));
            for (p, role) in v.drives.iter().chain(&v.responses).zip(role) {
                if let Some(n) = p.node {
                    // (+ 0.0 turns a rounded -0 into 0)
                    let y = (p.position[1] * 1e4).round() / 1e4 + 0.0;
                    s.push_str(&format!(
                        "  {role:<8} {:<28} {} node {n} at theta {:.2} deg, y {y:.4} m\n",
                        p.spec, p.part, p.theta_deg
                    ));
                }
            }
            let mut t = Table::new(["FRF", "units", "peaks: frequency (Hz) |H|"]);
            for p in &v.pairs {
                let pk = peaks(f, &p.values(), 5)
                    .iter()
                    .map(|(fr, m)| format!("{fr:.1} {m:.3e}"))
                    .collect::<Vec<_>>()
                    .join(", ");
                t.push([p.name.clone(), p.units.clone(), pk]);
            }
            s.push_str(&t.to_text());
            s.push('\n');
        }
        s
    }

    /// Table of the requested variant: frequency, then magnitude and phase (degrees) of every
    /// FRF (`NAME_mag`, `NAME_phase_deg`: what [`crate::post::csv_frf`] reads back), full
    /// precision.
    pub fn table(&self) -> Table {
        let v = self.primary();
        let mut header = vec!["frequency_hz".to_string()];
        for p in &v.pairs {
            header.push(format!("{}_mag", p.slug()));
            header.push(format!("{}_phase_deg", p.slug()));
        }
        let mut t = Table::new(header);
        let values: Vec<Vec<c64>> = v.pairs.iter().map(FrfPair::values).collect();
        for (k, f) in self.frequencies_hz.iter().enumerate() {
            let mut row = vec![format!("{f:.17e}")];
            for vals in &values {
                let z = vals[k];
                row.push(format!("{:.17e}", z.norm()));
                row.push(format!("{:.17e}", z.arg().to_degrees()));
            }
            t.push(row);
        }
        t
    }

    /// UFF dataset 58 records, one per FRF of the requested variant: function type 4, complex
    /// double precision, abscissa frequency in Hz (even spacing when the grid is even); the
    /// response and reference DOFs are node labels (structural node + 1; cavity nodes after
    /// the structural nodes; the spindle after all) with the global direction code when the
    /// direction is a global axis, else 0 (ID line 1 names the FRF).
    pub fn uff_datasets(&self) -> Result<Vec<Dataset>> {
        let v = self.primary();
        v.pairs
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let mut d = FunctionAtDof::frf(
                    &p.name,
                    p.kind,
                    &self.frequencies_hz,
                    &p.values(),
                    DofId::new(p.uff_response.0, p.uff_response.1),
                    DofId::new(p.uff_reference.0, p.uff_reference.1),
                )?;
                d.function_id = k as i64 + 1;
                d.id_lines[1] = format!("tyrering {} {} {}", v.variant.name(), p.quantity, p.units);
                let axis = |t: i32, label: &str, units: &str, length: i32| AxisInfo {
                    specific_data_type: t,
                    length_exponent: length,
                    force_exponent: 1,
                    temperature_exponent: 0,
                    label: label.into(),
                    units: units.into(),
                };
                match p.quantity.as_str() {
                    "Cavity pressure" => {
                        d.ordinate_numerator = axis(uff::data_type::PRESSURE, "Pressure", "Pa", -2)
                    }
                    "Spindle force" => d.ordinate_numerator = axis(9, "Reaction force", "N", 0),
                    "Spindle moment" => d.ordinate_numerator = axis(9, "Reaction moment", "N m", 1),
                    _ => {}
                }
                Ok(Dataset::from(d))
            })
            .collect()
    }

    /// Writes the UFF file (atomically).
    pub fn write_uff(&self, path: &Path) -> Result<()> {
        uff::write_uff(path, &self.uff_datasets()?)
    }

    /// Pictures, one per FRF of the requested variant: log magnitude and phase over frequency
    /// (Figs. 11-15), with the comparison variants and the measured FRFs `measured` overlaid.
    /// A measured FRF goes onto the FRF of the same name (compared by [`slug`]); with a single
    /// FRF all measured ones go onto it. Returns the files written: `path` itself for a single
    /// FRF, else `STEM_<slug>.EXT` beside it.
    pub fn write_plots(&self, path: &Path, measured: &[Frf]) -> Result<Vec<PathBuf>> {
        let v = self.primary();
        let single = v.pairs.len() == 1;
        let mut unused: Vec<&Frf> = measured.iter().collect();
        let mut plots = Vec::new();
        for p in &v.pairs {
            let mut curves = Vec::new();
            let mine: Vec<&Frf> = if single {
                std::mem::take(&mut unused)
            } else {
                let (a, b): (Vec<&Frf>, Vec<&Frf>) =
                    unused.into_iter().partition(|m| slug(&m.name) == p.slug());
                unused = b;
                a
            };
            for m in &mine {
                curves.push(FrfCurve {
                    color: Some((0, 0, 0)),
                    ..FrfCurve::measured(
                        &format!("measured {}", m.name),
                        &m.frequency_hz,
                        &m.values,
                    )
                });
            }
            for (k, var) in self.variants.iter().enumerate() {
                let Some(q) = var.pairs.iter().find(|q| q.name == p.name) else {
                    continue;
                };
                let mut c = FrfCurve::calculated(
                    &format!("calculated, {}", var.variant.name()),
                    &self.frequencies_hz,
                    &q.values(),
                );
                if k == 0 && mine.is_empty() && self.variants.len() > 1 {
                    c.line = LineStyle::Solid;
                }
                curves.push(c);
            }
            plots.push((p, curves));
        }
        if !unused.is_empty() {
            return Err(Error::Input(format!(
                "measured FRF(s) {} match no computed FRF; name them after one of: {}",
                unused
                    .iter()
                    .map(|m| format!("`{}`", m.name))
                    .collect::<Vec<_>>()
                    .join(", "),
                v.pairs
                    .iter()
                    .map(|p| format!("`{}`", p.slug()))
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        let mut written = Vec::new();
        for (p, curves) in plots {
            let file = if single {
                path.to_path_buf()
            } else {
                let stem = path
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let ext = path
                    .extension()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                path.with_file_name(format!("{stem}_{}.{ext}", p.slug()))
            };
            let fig = FrfPlot {
                title: p.name.clone(),
                quantity: p.quantity.clone(),
                units: p.units.clone(),
                scale: MagnitudeScale::Log10,
                frequency_range: None,
                curves,
            };
            Picture::Frf(&fig).save(&file, (900, 700))?;
            written.push(file);
        }
        Ok(written)
    }
}

/// Reads measured FRFs: UFF (`.uff`, `.unv`: every dataset 58, named by ID line 1) or CSV
/// (see [`crate::post::csv_frf`]).
pub fn read_measured(path: &Path) -> Result<Vec<Frf>> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("uff") | Some("unv") => {
            let f = uff::read_uff(path)?;
            let frfs: Vec<Frf> = f.functions().map(FunctionAtDof::to_frf).collect();
            if frfs.is_empty() {
                return Err(Error::Input(format!(
                    "`{}` holds no dataset 58 (function at nodal DOF)",
                    path.display()
                )));
            }
            Ok(frfs)
        }
        _ => read_frf_csv(path),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_specs_parse_and_print_back() {
        for s in [
            "radial@0deg",
            "tangential@90deg",
            "axial@0deg",
            "radial@0deg,y=0.03",
            "rim-radial@45.5deg",
            "rim-axial@180deg,y=-0.01",
        ] {
            let p = parse_point(s).unwrap();
            assert_eq!(p.label(), s);
            assert_eq!(parse_point(&p.label()).unwrap(), p);
        }
        let p = parse_point(" Radial@ 30 ").unwrap();
        assert_eq!(p.theta_deg, 30.0);
        assert_eq!(p.direction, Direction::Radial);
        assert_eq!(
            parse_response("spindle-fz").unwrap(),
            ResponseSpec::Spindle(2)
        );
        assert_eq!(
            parse_response("pressure@90deg").unwrap(),
            ResponseSpec::Pressure {
                theta_deg: 90.0,
                y: None
            }
        );
    }

    #[test]
    fn bad_specs_are_input_errors_that_name_the_fix() {
        for s in [
            "radial",
            "up@0deg",
            "radial@north",
            "radial@0deg,z=1",
            "radial@nan",
            "rim-@0deg",
        ] {
            let e = parse_point(s).unwrap_err();
            assert!(e.is_bad_input(), "{s}");
            assert!(e.to_string().contains("DIRECTION@ANGLE"), "{s}: {e}");
        }
        let e = parse_response("spindle-fw").unwrap_err();
        assert!(e.to_string().contains("spindle-fx"), "{e}");
        let e = parse_response("pressure@x").unwrap_err();
        assert!(e.is_bad_input());
    }

    #[test]
    fn frequency_grid_is_inclusive_and_checked() {
        let f = frequency_grid(0.5, 300.0, 0.5).unwrap();
        assert_eq!(f.len(), 600);
        assert_eq!(f[599], 300.0);
        assert!(frequency_grid(10.0, 5.0, 1.0).unwrap_err().is_bad_input());
        assert!(frequency_grid(0.0, 5.0, 0.0).unwrap_err().is_bad_input());
        assert!(frequency_grid(-1.0, 5.0, 1.0).unwrap_err().is_bad_input());
        assert!(frequency_grid(0.0, 1e9, 1e-3).unwrap_err().is_bad_input());
    }

    #[test]
    fn slugs_survive_the_csv_header_normalization() {
        assert_eq!(
            slug("radial@180deg / radial@0deg,y=0.03"),
            "radial@180deg_radial@0deg_y=0.03"
        );
        assert_eq!(slug("spindle-fz / radial@0deg"), "spindle_fz_radial@0deg");
    }
}
