//! Mode shapes of a variant made viewable (issue "See the results"): the model's meshes as one
//! [`PostMesh`] (parts `ring`, `wheel` when flexible, `cavity` when modelled), every coupled
//! mode as a [`ModeShape`] on it (displacement of the shell nodes, pressure of the cavity
//! nodes), written as VTU/PVD for ParaView and meshio, and drawn as pictures (one sheet per
//! mode and an overview like the paper's Fig. 10).
//!
//! Numbering of the post mesh: the structural nodes of the model in their global order (ring
//! `0..n_ring`, then the wheel), then the cavity nodes (pressure equation `j` = cavity node `j`
//! at post node `n_structural + j`).
//!
//! Scaling: every undamped shape is scaled so that its largest nodal translation has modulus 1
//! (m) and its largest component is positive; the pressure (Pa) is the cavity's pressure for
//! that displacement. A damped (complex) mode `u_c` is scaled by the complex factor
//! `c = (u_c^H M u) / (u_c^H M u_c)` that fits it best, in the mass norm, to its undamped
//! partner `u` (the least-squares fit `min_c |u - c u_c|_M`; for a double mode the fit is over
//! both complex modes of the pair, see [`damped_shape`]): its real part is then the undamped
//! shape's look-alike and its imaginary part shows the non-proportional damping.

use std::path::{Path, PathBuf};

use faer::c64;
use serde::Serialize;

use super::modal::{spmv, ModeId};
use super::system::{CoupledMode, SystemOptions, TyreSystem};
use crate::config::Config;
use crate::error::{Error, Result};
use crate::geometry::Vec3;
use crate::model::Variant;
use crate::post::field::{CellShape, ModeShape, PostMesh};
use crate::post::plot::{ModeOverview, ModeShapeView, Picture};
use crate::post::vtu::{
    write_mesh_vtu, write_mode_animation, write_mode_series, write_modes_vtu, Animation,
    VtuEncoding,
};
use crate::solve::reduced::ComplexMode;

/// The modes of one variant on its post mesh.
#[derive(Debug, Clone)]
pub struct VariantModes {
    /// The variant.
    pub variant: Variant,
    /// Ring (+ wheel) shells and cavity bricks.
    pub mesh: PostMesh,
    /// The modes in ascending (undamped) frequency; complex (`--damped`) where matched.
    pub modes: Vec<ModeShape>,
    /// The identification of every mode (label, n, a, family, energy shares).
    pub ids: Vec<ModeId>,
    /// Undamped natural frequency of every mode (Hz).
    pub undamped_frequencies_hz: Vec<f64>,
    /// Number of ring nodes (post nodes `0..ring_nodes`, a grid of `circumferential` x
    /// `axial_nodes`, node `(i, j)` = `i * axial_nodes + j`).
    pub ring_nodes: usize,
    /// Circumferential stations of the ring grid.
    pub circumferential: usize,
    /// Axial stations of the ring grid.
    pub axial_nodes: usize,
}

/// The post mesh of a system: ring, wheel (flexible variants), cavity (variants with air).
pub fn post_mesh(system: &TyreSystem) -> PostMesh {
    let mut mesh = PostMesh::new();
    for part in &system.structure.parts {
        let (_, offset) = mesh.append_shell_mesh(part.name, &part.mesh);
        debug_assert_eq!(offset, part.offset);
    }
    if let Some(c) = &system.cavity {
        mesh.append_part(
            "cavity",
            &c.mesh.nodes,
            c.mesh.cells.iter().map(|&n| CellShape::Hexahedron(n)),
        );
    }
    mesh
}

/// Translations per structural node of an equation vector (complex: real and imaginary part).
fn nodal_translations(system: &TyreSystem, re: &[f64], im: Option<&[f64]>) -> Vec<[c64; 3]> {
    let n_nodes = system.structure.dofmap.structural_nodes();
    (0..n_nodes)
        .map(|node| {
            let a = system.structure.translation(re, node);
            let b = im.map_or([0.0; 3], |im| system.structure.translation(im, node));
            [0, 1, 2].map(|c| c64::new(a[c], b[c]))
        })
        .collect()
}

/// The displacement and pressure of an undamped coupled mode, unscaled: structural equation
/// vector and pressure per cavity node.
fn undamped_fields(system: &TyreSystem, mode: &CoupledMode) -> (Vec<f64>, Vec<f64>) {
    system.mode_fields(mode)
}

/// The factor that scales a shape to a largest nodal translation of modulus 1 whose largest
/// component is real and positive.
fn unit_scale(u: &[[c64; 3]]) -> c64 {
    let norm = |v: &[c64; 3]| v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    let Some(v) = u.iter().max_by(|a, b| norm(a).total_cmp(&norm(b))) else {
        return c64::new(1.0, 0.0);
    };
    let n = norm(v);
    let z = v
        .iter()
        .copied()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap_or(c64::new(1.0, 0.0));
    if n == 0.0 || z.norm() == 0.0 {
        return c64::new(1.0, 0.0);
    }
    z.conj() / (z.norm() * n)
}

/// The [`ModeShape`] of an undamped coupled mode on [`post_mesh`] (see the module docs for the
/// scaling).
pub fn undamped_shape(system: &TyreSystem, mode: &CoupledMode) -> ModeShape {
    let (x, p) = undamped_fields(system, mode);
    let mut u = nodal_translations(system, &x, None);
    let s = unit_scale(&u).re;
    for z in u.iter_mut().flatten() {
        *z *= s;
    }
    finish(
        system,
        &mode.id,
        mode.frequency_hz,
        None,
        u,
        &p,
        c64::new(s, 0.0),
        &[],
    )
}

/// Appends the cavity nodes (zero displacement) and builds the pressure field.
#[allow(clippy::too_many_arguments)]
fn finish(
    system: &TyreSystem,
    id: &ModeId,
    frequency_hz: f64,
    damping_ratio: Option<f64>,
    mut u: Vec<[c64; 3]>,
    p_re: &[f64],
    scale: c64,
    p_im: &[f64],
) -> ModeShape {
    let ns = u.len();
    let pressure = system.cavity.as_ref().map(|c| {
        let mut p = vec![c64::new(0.0, 0.0); ns + c.n()];
        for (j, pj) in p[ns..].iter_mut().enumerate() {
            let z = c64::new(
                p_re.get(j).copied().unwrap_or(0.0),
                p_im.get(j).copied().unwrap_or(0.0),
            );
            *pj = z * scale;
        }
        p
    });
    if let Some(c) = &system.cavity {
        u.extend(std::iter::repeat_n([c64::new(0.0, 0.0); 3], c.n()));
    }
    ModeShape {
        label: id.label.clone(),
        frequency_hz,
        damping_ratio,
        displacement: u,
        pressure,
    }
}

/// A complex mode in physical coordinates: structural equations and cavity pressures.
struct PhysicalComplex {
    x: Vec<c64>,
    mx: Vec<c64>,
    p: Vec<c64>,
}

fn physical_complex(system: &TyreSystem, c: &ComplexMode) -> PhysicalComplex {
    let ms = system.blocks[c.block].structural_size();
    let re: Vec<f64> = c.shape.iter().map(|z| z.re).collect();
    let im: Vec<f64> = c.shape.iter().map(|z| z.im).collect();
    let (xr, xi) = (
        system.structural_shape(c.block, &re[..ms]),
        system.structural_shape(c.block, &im[..ms]),
    );
    let (pr, pi) = (
        system.pressure_shape(c.block, &re[ms..]),
        system.pressure_shape(c.block, &im[ms..]),
    );
    let zip = |a: &[f64], b: &[f64]| -> Vec<c64> {
        a.iter().zip(b).map(|(&a, &b)| c64::new(a, b)).collect()
    };
    PhysicalComplex {
        mx: zip(&spmv(system.mass(), &xr), &spmv(system.mass(), &xi)),
        x: zip(&xr, &xi),
        p: zip(&pr, &pi),
    }
}

/// The [`ModeShape`] of the damped counterpart of the undamped mode `mode`: the combination
/// `sum_i a_i c_i` of the complex modes `group` (the one matched to `mode`, first, and for a
/// double mode the one matched to its partner) closest to the undamped shape in the mass norm,
/// `min_a |u - sum_i a_i c_i|_M` (normal equations `G a = b`, `G_ij = c_i^H M c_j`,
/// `b_i = c_i^H M u`). For a single mode this is the complex scale factor of the module docs;
/// for a double mode it undoes the arbitrary (possibly travelling-wave) combination the
/// degenerate complex eigenvectors come in. Frequency and damping ratio are the first
/// complex mode's.
pub fn damped_shape(system: &TyreSystem, mode: &CoupledMode, group: &[&ComplexMode]) -> ModeShape {
    let Some(first) = group.first() else {
        return undamped_shape(system, mode);
    };
    let (x_u, _) = undamped_fields(system, mode);
    let s_u = unit_scale(&nodal_translations(system, &x_u, None)).re;
    let cs: Vec<PhysicalComplex> = group.iter().map(|c| physical_complex(system, c)).collect();
    let k = cs.len();
    let herm = |a: &[c64], b: &[c64]| -> c64 { a.iter().zip(b).map(|(a, b)| a.conj() * b).sum() };
    // G_ij = c_i^H M c_j = (M c_i)^H c_j (M symmetric, real)
    let mut g = vec![c64::new(0.0, 0.0); k * k];
    let mut rhs = vec![c64::new(0.0, 0.0); k];
    for i in 0..k {
        for j in 0..k {
            g[i * k + j] = herm(&cs[i].mx, &cs[j].x);
        }
        rhs[i] = cs[i]
            .mx
            .iter()
            .zip(&x_u)
            .map(|(a, &b)| a.conj() * (b * s_u))
            .sum();
    }
    let coef = solve_small(&mut g, &mut rhs, k);
    let n = x_u.len();
    let mut x = vec![c64::new(0.0, 0.0); n];
    let np = cs[0].p.len();
    let mut p = vec![c64::new(0.0, 0.0); np];
    for (c, a) in cs.iter().zip(&coef) {
        for (xi, ci) in x.iter_mut().zip(&c.x) {
            *xi += *a * ci;
        }
        for (pi, ci) in p.iter_mut().zip(&c.p) {
            *pi += *a * ci;
        }
    }
    let xr: Vec<f64> = x.iter().map(|z| z.re).collect();
    let xi: Vec<f64> = x.iter().map(|z| z.im).collect();
    let u = nodal_translations(system, &xr, Some(&xi));
    let pr: Vec<f64> = p.iter().map(|z| z.re).collect();
    let pi: Vec<f64> = p.iter().map(|z| z.im).collect();
    finish(
        system,
        &mode.id,
        first.damped_frequency_hz,
        Some(first.damping_ratio),
        u,
        &pr,
        c64::new(1.0, 0.0),
        &pi,
    )
}

/// Solves the small complex system `g a = rhs` (`k x k`, row-major) by Gaussian elimination
/// with partial pivoting; a (numerically) singular pivot drops that unknown (coefficient 0).
fn solve_small(g: &mut [c64], rhs: &mut [c64], k: usize) -> Vec<c64> {
    let scale = (0..k).map(|i| g[i * k + i].norm()).fold(0.0, f64::max);
    let mut pivots_ok = vec![true; k];
    for col in 0..k {
        let piv = (col..k)
            .max_by(|&a, &b| g[a * k + col].norm().total_cmp(&g[b * k + col].norm()))
            .unwrap_or(col);
        for j in 0..k {
            g.swap(col * k + j, piv * k + j);
        }
        rhs.swap(col, piv);
        let d = g[col * k + col];
        if d.norm() <= 1e-12 * scale {
            pivots_ok[col] = false;
            continue;
        }
        for r in col + 1..k {
            let f = g[r * k + col] / d;
            for j in col..k {
                let v = g[col * k + j];
                g[r * k + j] -= f * v;
            }
            let v = rhs[col];
            rhs[r] -= f * v;
        }
    }
    let mut a = vec![c64::new(0.0, 0.0); k];
    for r in (0..k).rev() {
        if !pivots_ok[r] {
            continue;
        }
        let mut v = rhs[r];
        for j in r + 1..k {
            v -= g[r * k + j] * a[j];
        }
        a[r] = v / g[r * k + r];
    }
    a
}

/// The partner of mode `k` in a double mode among `modes` (ascending frequency): the
/// neighbour with the same label, order n > 0 and a frequency within 0.1 %.
pub fn double_mode_partner(modes: &[CoupledMode], k: usize) -> Option<usize> {
    let same = |a: usize, b: usize| {
        let (x, y) = (&modes[a], &modes[b]);
        x.id.label == y.id.label
            && x.id.n > 0
            && (x.frequency_hz - y.frequency_hz).abs() <= 1e-3 * x.frequency_hz.abs()
    };
    if k + 1 < modes.len() && same(k, k + 1) {
        Some(k + 1)
    } else if k > 0 && same(k - 1, k) {
        Some(k - 1)
    } else {
        None
    }
}

/// Computes the lowest `count` modes of `variant` (with `damped`, the matching complex modes)
/// as a [`VariantModes`].
pub fn variant_modes(
    config: &Config,
    variant: Variant,
    count: usize,
    damped: bool,
) -> Result<VariantModes> {
    let system = TyreSystem::build(
        config,
        variant,
        &SystemOptions {
            structural_modes: count,
            ..Default::default()
        },
    )?;
    let modes = system.reported_modes(count)?;
    let matched = if damped {
        system.matched_complex_modes(&modes)?
    } else {
        vec![None; modes.len()]
    };
    Ok(modes_of_system(&system, &modes, &matched))
}

/// The [`VariantModes`] of already computed modes of `system` (`complex[k]`: the complex mode
/// matched to `modes[k]`, if any).
pub fn modes_of_system(
    system: &TyreSystem,
    modes: &[CoupledMode],
    complex: &[Option<ComplexMode>],
) -> VariantModes {
    let shapes = modes
        .iter()
        .enumerate()
        .map(|(k, m)| match complex.get(k).and_then(Option::as_ref) {
            Some(c) => {
                let mut group = vec![c];
                if let Some(partner) = double_mode_partner(modes, k)
                    .and_then(|j| complex.get(j).and_then(Option::as_ref))
                {
                    group.push(partner);
                }
                damped_shape(system, m, &group)
            }
            None => undamped_shape(system, m),
        })
        .collect();
    let grid = &system.structure.ring_grid;
    VariantModes {
        variant: system.variant,
        mesh: post_mesh(system),
        modes: shapes,
        ids: modes.iter().map(|m| m.id.clone()).collect(),
        undamped_frequencies_hz: modes.iter().map(|m| m.frequency_hz).collect(),
        ring_nodes: system.structure.ring().mesh.nodes.len(),
        circumferential: grid.circumferential,
        axial_nodes: grid.axial_nodes,
    }
}

impl VariantModes {
    /// The undeformed mesh without the cavity bricks' interior fields: the same mesh.
    pub fn stem(&self) -> &'static str {
        self.variant.name()
    }

    /// Indices of the modes whose (undamped) frequency is at most `f_max_hz`.
    pub fn below(&self, f_max_hz: f64) -> Vec<usize> {
        (0..self.modes.len())
            .filter(|&k| self.undamped_frequencies_hz[k] <= f_max_hz)
            .collect()
    }

    /// One representative per double mode: of two consecutive modes with the same label,
    /// order n > 0 and frequencies within 0.1 %, the first.
    pub fn distinct(&self, indices: &[usize]) -> Vec<usize> {
        let mut out: Vec<usize> = Vec::new();
        for &k in indices {
            if let Some(&last) = out.last() {
                let (a, b) = (&self.ids[last], &self.ids[k]);
                let (fa, fb) = (
                    self.undamped_frequencies_hz[last],
                    self.undamped_frequencies_hz[k],
                );
                if last + 1 == k
                    && a.label == b.label
                    && a.n > 0
                    && (fb - fa).abs() <= 1e-3 * fa.abs()
                {
                    continue;
                }
            }
            out.push(k);
        }
        out
    }

    /// The ring translations of mode `k` (3 per ring node, node order of the ring grid).
    pub fn ring_shape(&self, k: usize) -> Vec<c64> {
        self.modes[k].displacement[..self.ring_nodes]
            .iter()
            .flatten()
            .copied()
            .collect()
    }

    /// The ring's node coordinates (post nodes `0..ring_nodes`).
    pub fn ring_points(&self) -> &[Vec3] {
        &self.mesh.points[..self.ring_nodes]
    }
}

/// What `modes --vtu` writes.
#[derive(Debug, Clone, Copy)]
pub struct VtuOptions {
    /// Encoding of the arrays.
    pub encoding: VtuEncoding,
    /// Mode (1-based) to animate, if any.
    pub animate: Option<usize>,
    /// Frames per period of the animation.
    pub frames: usize,
}

impl Default for VtuOptions {
    fn default() -> Self {
        VtuOptions {
            encoding: VtuEncoding::Base64,
            animate: None,
            frames: 24,
        }
    }
}

/// A file written, with what it holds.
#[derive(Debug, Clone, Serialize)]
pub struct WrittenFile {
    /// Path.
    pub path: PathBuf,
    /// What it holds.
    pub content: String,
}

fn check_dir(dir: &Path) -> Result<()> {
    if dir.is_dir() {
        return Ok(());
    }
    match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() && !p.is_dir() => Err(Error::Input(format!(
            "cannot write into `{}`: its parent directory does not exist; create it first",
            dir.display()
        ))),
        _ => std::fs::create_dir(dir).map_err(|e| Error::Output {
            path: dir.display().to_string(),
            message: e.to_string(),
        }),
    }
}

/// Writes the VTU/PVD files of `set` into `dir` (created if absent; its parent must exist):
///
/// - `{variant}_mesh.vtu`: the undeformed mesh, cell data `part` (0 ring, 1 wheel, 2 cavity;
///   the part names in order);
/// - `{variant}_modes.vtu`: every mode as point fields `mode_03_(2,0)_99.5Hz_real` (and
///   `_imag`, `_pressure_real`, `_pressure_imag`);
/// - `{variant}_mode_NN_....vtu` + `{variant}_modes.pvd`: one file per mode with the fields
///   `displacement_real`, ... (ParaView steps through the modes as time steps);
/// - with `animate`: `{variant}_mode_NN_..._f000.vtu`... and `..._anim.pvd`, the frames of
///   `Re(u e^{j phi})` over one period, points warped so that the largest displacement is 5 %
///   of the mesh size.
pub fn write_vtu(set: &VariantModes, dir: &Path, options: &VtuOptions) -> Result<Vec<WrittenFile>> {
    if let Some(k) = options.animate {
        if k == 0 || k > set.modes.len() {
            return Err(Error::Input(format!(
                "--animate {k}: there are modes 1 to {}; choose one of them",
                set.modes.len()
            )));
        }
        if options.frames == 0 || options.frames > 1000 {
            return Err(Error::Input(format!(
                "--frames {}: give between 1 and 1000 frames per period",
                options.frames
            )));
        }
    }
    check_dir(dir)?;
    let stem = set.stem();
    let mut out = Vec::new();
    let mesh_path = dir.join(format!("{stem}_mesh.vtu"));
    write_mesh_vtu(&mesh_path, &set.mesh, options.encoding)?;
    out.push(WrittenFile {
        path: mesh_path,
        content: format!(
            "undeformed mesh, parts {} (cell data `part`)",
            set.mesh.part_names.join(", ")
        ),
    });
    let all = dir.join(format!("{stem}_modes.vtu"));
    write_modes_vtu(&all, &set.mesh, &set.modes, options.encoding)?;
    out.push(WrittenFile {
        path: all,
        content: format!("{} modes as named point fields", set.modes.len()),
    });
    let pvd = write_mode_series(dir, stem, &set.mesh, &set.modes, options.encoding)?;
    out.push(WrittenFile {
        path: pvd,
        content: "one file per mode (time step = mode number)".into(),
    });
    if let Some(k) = options.animate {
        let extent = extent(&set.mesh.points);
        let mode = set.modes[k - 1].phase_normalized();
        let umax = mode
            .displacement
            .iter()
            .map(|u| u.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        let warp_scale = if umax > 0.0 {
            0.05 * extent / umax
        } else {
            0.0
        };
        let pvd = write_mode_animation(
            dir,
            stem,
            &set.mesh,
            k,
            &mode,
            Animation {
                frames: options.frames,
                warp_scale,
            },
            options.encoding,
        )?;
        out.push(WrittenFile {
            path: pvd,
            content: format!(
                "animation of mode {k} ({}), {} frames",
                mode.label, options.frames
            ),
        });
    }
    Ok(out)
}

fn extent(points: &[Vec3]) -> f64 {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for c in 0..3 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    (0..3).map(|c| hi[c] - lo[c]).fold(0.0, f64::max)
}

/// Picture file format of `modes --plot`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PictureFormat {
    /// PNG (raster).
    #[default]
    Png,
    /// SVG (vector).
    Svg,
}

impl PictureFormat {
    fn ext(self) -> &'static str {
        match self {
            PictureFormat::Png => "png",
            PictureFormat::Svg => "svg",
        }
    }

    /// Parses `png` or `svg`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "png" => Some(PictureFormat::Png),
            "svg" => Some(PictureFormat::Svg),
            _ => None,
        }
    }
}

/// What `modes --plot` draws.
#[derive(Debug, Clone, Copy)]
pub struct PlotOptions {
    /// Modes up to this (undamped) frequency (Hz).
    pub f_max_hz: f64,
    /// File format.
    pub format: PictureFormat,
    /// Size of a mode sheet (pixels).
    pub size: (u32, u32),
    /// Draw only one member of each double mode (the second is the first rotated by a quarter
    /// wavelength).
    pub distinct_only: bool,
}

impl Default for PlotOptions {
    fn default() -> Self {
        PlotOptions {
            f_max_hz: 300.0,
            format: PictureFormat::Png,
            size: (1200, 900),
            distinct_only: true,
        }
    }
}

/// The mesh the pictures draw: the shells only (the cavity is not drawn, as in Fig. 10).
fn shell_mesh(set: &VariantModes) -> (PostMesh, usize) {
    let mut m = set.mesh.clone();
    let cavity = m.part("cavity");
    if let Some(c) = cavity {
        m.cells.retain(|cell| cell.part != c);
        let used = m
            .cells
            .iter()
            .flat_map(|c| c.shape.nodes())
            .max()
            .map_or(0, |&n| n + 1);
        m.points.truncate(used);
        m.part_names.truncate(c);
        (m, used)
    } else {
        let n = m.points.len();
        (m, n)
    }
}

/// Draws into `dir` (created if absent) one sheet per mode below `f_max_hz`
/// (`{variant}_mode_NN_....png`: 3-D view, cross-section, circumferential pattern) and the
/// overview `{variant}_overview.png` of all of them (one per double mode), like Fig. 10.
pub fn write_pictures(
    set: &VariantModes,
    dir: &Path,
    options: &PlotOptions,
) -> Result<Vec<WrittenFile>> {
    if !(options.f_max_hz.is_finite() && options.f_max_hz > 0.0) {
        return Err(Error::Input(format!(
            "--f-max {}: give a positive frequency in Hz",
            options.f_max_hz
        )));
    }
    let mut chosen = set.below(options.f_max_hz);
    if options.distinct_only {
        chosen = set.distinct(&chosen);
    }
    if chosen.is_empty() {
        return Err(Error::Input(format!(
            "no mode of the {} variant is below {} Hz (the lowest is at {:.1} Hz); raise --f-max \
             or --count",
            set.variant.name(),
            options.f_max_hz,
            set.undamped_frequencies_hz
                .first()
                .copied()
                .unwrap_or(f64::NAN)
        )));
    }
    check_dir(dir)?;
    let (mesh, n) = shell_mesh(set);
    let views: Vec<ModeShapeView> = chosen
        .iter()
        .map(|&k| {
            let mut m = set.modes[k].clone();
            m.displacement.truncate(n);
            m.pressure = None;
            ModeShapeView::of_mode(&mesh, &m)
        })
        .collect();
    let mut out = Vec::new();
    for (v, &k) in views.iter().zip(&chosen) {
        let path = dir.join(format!(
            "{}_{}.{}",
            set.stem(),
            set.modes[k].file_stem(k + 1),
            options.format.ext()
        ));
        Picture::Mode(v).save(&path, options.size)?;
        out.push(WrittenFile {
            path,
            content: format!(
                "mode {} {} {:.1} Hz",
                k + 1,
                set.modes[k].label,
                set.modes[k].frequency_hz
            ),
        });
    }
    let columns = match views.len() {
        0..=4 => views.len().max(1),
        5..=9 => 3,
        10..=16 => 4,
        17..=30 => 5,
        _ => 6,
    };
    let rows = views.len().div_ceil(columns);
    let cell = 300u32;
    let overview = ModeOverview {
        title: format!(
            "{} variant: modes up to {:.0} Hz",
            set.variant.name(),
            options.f_max_hz
        ),
        views,
        columns,
    };
    let path = dir.join(format!("{}_overview.{}", set.stem(), options.format.ext()));
    Picture::Overview(&overview).save(&path, (cell * columns as u32, cell * rows as u32 + 40))?;
    out.push(WrittenFile {
        path,
        content: format!("overview of {} modes", chosen.len()),
    });
    Ok(out)
}

/// The ring shapes of `set` as a universal file: dataset 15 with the ring nodes `(i, j)` for
/// every `stride`-th circumferential station and all axial stations (labels `1 + node`), and
/// per mode a dataset 55 (normal mode, 3 translations per node; complex mode, analysis type 3,
/// for damped shapes) — what modal-test software exchanges, and what `tyrering mac` reads as
/// measured shapes.
pub fn ring_modes_uff(set: &VariantModes, stride: usize) -> Vec<crate::post::uff::Dataset> {
    use crate::post::uff::{DataAtNodes, Dataset, UffNode};
    let stride = stride.max(1);
    let nodes: Vec<usize> = (0..set.circumferential)
        .step_by(stride)
        .flat_map(|i| (0..set.axial_nodes).map(move |j| i * set.axial_nodes + j))
        .collect();
    let labels: Vec<i64> = nodes.iter().map(|&n| n as i64 + 1).collect();
    let mut out = vec![Dataset::Nodes(
        nodes
            .iter()
            .zip(&labels)
            .map(|(&n, &l)| UffNode::new(l, set.mesh.points[n]))
            .collect(),
    )];
    for (k, m) in set.modes.iter().enumerate() {
        let description = format!("{} {}", set.variant.name(), m.label);
        let d = match m.damping_ratio {
            Some(z) => {
                let w = std::f64::consts::TAU * m.frequency_hz / (1.0 - z * z).max(1e-12).sqrt();
                let lambda = c64::new(-z * w, m.frequency_hz * std::f64::consts::TAU);
                let shape: Vec<[c64; 3]> = nodes.iter().map(|&n| m.displacement[n]).collect();
                DataAtNodes::complex_mode(&description, k as i64 + 1, lambda, &labels, &shape)
            }
            None => {
                let shape: Vec<Vec3> = nodes
                    .iter()
                    .map(|&n| m.displacement[n].map(|z| z.re))
                    .collect();
                DataAtNodes::normal_mode(
                    &description,
                    k as i64 + 1,
                    m.frequency_hz,
                    1.0,
                    0.0,
                    &labels,
                    &shape,
                )
            }
        };
        out.push(Dataset::from(d));
    }
    out
}
