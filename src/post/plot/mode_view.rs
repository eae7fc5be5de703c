//! A mode shape to draw ([`ModeShapeView`]) and its oblique 3-D view: the deformed shells
//! (ring and rim) coloured by displacement magnitude and shaded, with the undeformed edges —
//! an orthographic camera, painter's order.

use std::collections::HashMap;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::render::{centered, font, rgb, DrawResult};
use crate::error::{Error, Result};
use crate::geometry::Vec3;
pub(super) use crate::geometry::{cross, dot, norm};
use crate::post::colormap::{shade, Colormap};
use crate::post::field::{CellShape, ModeShape, PostMesh};

/// A real mode shape to draw: the mesh's shell quads displaced by `displacement` (hexahedra,
/// i.e. the cavity, are not drawn, as in the paper's Fig. 10).
#[derive(Debug, Clone)]
pub struct ModeShapeView<'a> {
    /// Mesh.
    pub mesh: &'a PostMesh,
    /// Real displacement per mesh node (e.g. [`ModeShape::displacement_at_phase`]).
    pub displacement: Vec<Vec3>,
    /// Label, e.g. `(2,0)`.
    pub label: String,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Displacement scale factor, or `None`: the largest displacement is drawn as 10 % of the
    /// mesh's largest dimension.
    pub scale: Option<f64>,
    /// The part of the cross-section angle and of the circumferential pattern: `None` = the
    /// part named `ring`, else part 0.
    pub ring_part: Option<usize>,
}

impl<'a> ModeShapeView<'a> {
    /// The view of `mode` on `mesh`: for a complex mode the real part after
    /// [`ModeShape::phase_normalized`] (the shape at its extreme).
    pub fn of_mode(mesh: &'a PostMesh, mode: &ModeShape) -> Self {
        ModeShapeView {
            mesh,
            displacement: mode.phase_normalized().displacement_at_phase(0.0),
            label: mode.label.clone(),
            frequency_hz: mode.frequency_hz,
            scale: None,
            ring_part: None,
        }
    }

    pub(super) fn validate(&self) -> Result<()> {
        self.mesh.validate()?;
        if self.displacement.len() != self.mesh.points.len() {
            return Err(Error::Input(format!(
                "mode {}: {} displacement vectors for {} mesh nodes",
                self.label,
                self.displacement.len(),
                self.mesh.points.len()
            )));
        }
        if quads(self.mesh).next().is_none() {
            return Err(Error::Input(format!(
                "mode {}: the mesh has no shell quads to draw",
                self.label
            )));
        }
        if self.scale.is_some_and(|s| !s.is_finite()) {
            return Err(Error::Input(format!(
                "mode {}: non-finite scale",
                self.label
            )));
        }
        if self.displacement.iter().flatten().any(|x| !x.is_finite()) {
            return Err(Error::Input(format!(
                "mode {}: non-finite displacement",
                self.label
            )));
        }
        Ok(())
    }

    pub(super) fn ring(&self) -> usize {
        self.ring_part
            .or_else(|| self.mesh.part("ring"))
            .unwrap_or(0)
    }

    pub(super) fn title(&self) -> String {
        format!("{}   {:.1} Hz", self.label, self.frequency_hz)
    }

    /// The scale factor used for drawing.
    pub fn drawing_scale(&self) -> f64 {
        if let Some(s) = self.scale {
            return s;
        }
        let umax = self
            .displacement
            .iter()
            .map(|u| norm(*u))
            .fold(0.0, f64::max);
        if umax == 0.0 {
            return 0.0;
        }
        0.10 * extent(&self.mesh.points) / umax
    }
}

pub(super) fn extent(points: &[Vec3]) -> f64 {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for c in 0..3 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    (0..3)
        .map(|c| hi[c] - lo[c])
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE)
}

/// An orthographic camera: screen right, screen up, and the direction towards the viewer.
struct Camera {
    right: Vec3,
    up: Vec3,
    toward: Vec3,
}

impl Camera {
    /// Viewer at `azimuth` from the spin axis `+y` towards `+x`, `elevation` above the
    /// horizontal plane (degrees); `z` stays up on screen.
    fn oblique(azimuth_deg: f64, elevation_deg: f64) -> Self {
        let (a, e) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
        let toward = [e.cos() * a.sin(), e.cos() * a.cos(), e.sin()];
        let r = cross([0.0, 0.0, 1.0], toward);
        let n = norm(r);
        let right = [r[0] / n, r[1] / n, r[2] / n];
        let up = cross(toward, right);
        Camera { right, up, toward }
    }

    fn project(&self, p: Vec3) -> (f64, f64) {
        (dot(p, self.right), dot(p, self.up))
    }
}

/// Maps model-plane coordinates into a pixel box with equal scales, centred.
struct Fit {
    scale: f64,
    cx: f64,
    cy: f64,
    px: f64,
    py: f64,
}

impl Fit {
    fn new(points: impl Iterator<Item = (f64, f64)>, (x0, y0, w, h): (f64, f64, f64, f64)) -> Self {
        let (mut lo, mut hi) = (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for (x, y) in points {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
        let (dx, dy) = ((hi.0 - lo.0).max(1e-12), (hi.1 - lo.1).max(1e-12));
        let scale = (w / dx).min(h / dy);
        Fit {
            scale,
            cx: 0.5 * (lo.0 + hi.0),
            cy: 0.5 * (lo.1 + hi.1),
            px: x0 + 0.5 * w,
            py: y0 + 0.5 * h,
        }
    }

    fn px(&self, (x, y): (f64, f64)) -> (i32, i32) {
        (
            (self.px + self.scale * (x - self.cx)).round() as i32,
            (self.py - self.scale * (y - self.cy)).round() as i32,
        )
    }
}

pub(super) fn quads(mesh: &PostMesh) -> impl Iterator<Item = [usize; 4]> + '_ {
    mesh.cells.iter().filter_map(|c| match c.shape {
        CellShape::Quad(n) => Some(n),
        CellShape::Hexahedron(_) => None,
    })
}

/// Edges used by exactly one quad (the rims of the open shells).
fn boundary_edges(mesh: &PostMesh) -> Vec<(usize, usize)> {
    let mut count: HashMap<(usize, usize), usize> = HashMap::new();
    for q in quads(mesh) {
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut e: Vec<_> = count
        .into_iter()
        .filter(|&(_, c)| c == 1)
        .map(|(e, _)| e)
        .collect();
    e.sort_unstable();
    e
}

/// Draws the oblique 3-D view of `v` into the pixel box `bx` of `area`, with a colour bar if
/// `legend`.
pub(super) fn draw_3d<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    v: &ModeShapeView,
    bx: (f64, f64, f64, f64),
    legend: bool,
) -> DrawResult<DB> {
    let cam = Camera::oblique(35.0, 22.0);
    let s = v.drawing_scale();
    let mesh = v.mesh;
    let deformed: Vec<Vec3> = mesh
        .points
        .iter()
        .zip(&v.displacement)
        .map(|(p, u)| [p[0] + s * u[0], p[1] + s * u[1], p[2] + s * u[2]])
        .collect();
    let quads: Vec<[usize; 4]> = quads(mesh).collect();
    let used: Vec<usize> = {
        let mut u: Vec<usize> = quads.iter().flatten().copied().collect();
        u.sort_unstable();
        u.dedup();
        u
    };
    let (x0, y0, w, h) = bx;
    let (bar_w, pad) = if legend {
        (0.16 * w, 0.04 * w.min(h))
    } else {
        (0.0, 0.04 * w.min(h))
    };
    let fit = Fit::new(
        used.iter()
            .flat_map(|&n| [cam.project(mesh.points[n]), cam.project(deformed[n])]),
        (x0 + pad, y0 + pad, w - bar_w - 2.0 * pad, h - 2.0 * pad),
    );
    let umax = used
        .iter()
        .map(|&n| norm(v.displacement[n]))
        .fold(0.0, f64::max);
    let cmap = Colormap::Rainbow;
    let mut order: Vec<(f64, usize)> = quads
        .iter()
        .enumerate()
        .map(|(k, q)| {
            (
                q.iter().map(|&n| dot(deformed[n], cam.toward)).sum::<f64>(),
                k,
            )
        })
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    let thin = (w.min(h) / 300.0).max(1.0) as u32;
    for (_, k) in order {
        let q = quads[k];
        let t = if umax > 0.0 {
            q.iter().map(|&n| norm(v.displacement[n])).sum::<f64>() / (4.0 * umax)
        } else {
            0.0
        };
        let a = deformed[q[1]];
        let b = deformed[q[3]];
        let o = deformed[q[0]];
        let c = deformed[q[2]];
        let nrm = cross(
            [c[0] - o[0], c[1] - o[1], c[2] - o[2]],
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
        );
        let lit = if norm(nrm) > 0.0 {
            dot(nrm, cam.toward).abs() / norm(nrm)
        } else {
            1.0
        };
        let fill = shade(cmap.at(t), 0.55 + 0.45 * lit);
        let pts: Vec<(i32, i32)> = q
            .iter()
            .map(|&n| fit.px(cam.project(deformed[n])))
            .collect();
        area.draw(&Polygon::new(pts.clone(), rgb(fill).filled()))?;
        let mut closed = pts;
        closed.push(closed[0]);
        area.draw(&PathElement::new(
            closed,
            rgb(shade(fill, 0.8)).stroke_width(1),
        ))?;
    }
    // undeformed rims on top, thin grey
    for (a, b) in boundary_edges(mesh) {
        area.draw(&PathElement::new(
            vec![
                fit.px(cam.project(mesh.points[a])),
                fit.px(cam.project(mesh.points[b])),
            ],
            RGBColor(90, 90, 90).mix(0.7).stroke_width(thin),
        ))?;
    }
    if legend {
        let fs = (h / 28.0).clamp(9.0, 16.0);
        let (bx0, bx1) = (x0 + w - 0.75 * bar_w, x0 + w - 0.55 * bar_w);
        let (by0, by1) = (y0 + 0.2 * h, y0 + 0.8 * h);
        let steps = 48;
        for k in 0..steps {
            let ya = by1 - (k + 1) as f64 / steps as f64 * (by1 - by0);
            let yb = by1 - k as f64 / steps as f64 * (by1 - by0);
            area.draw(&Rectangle::new(
                [
                    (bx0 as i32, ya.floor() as i32),
                    (bx1 as i32, yb.ceil() as i32),
                ],
                rgb(cmap.at((k as f64 + 0.5) / steps as f64)).filled(),
            ))?;
        }
        area.draw(&Rectangle::new(
            [(bx0 as i32, by0 as i32), (bx1 as i32, by1 as i32)],
            BLACK.stroke_width(1),
        ))?;
        for (t, l) in [(0.0, "0"), (1.0, "max")] {
            area.draw(&Text::new(
                l,
                ((bx1 + 0.3 * fs) as i32, (by1 - t * (by1 - by0)) as i32),
                font(fs).pos(Pos::new(HPos::Left, VPos::Center)),
            ))?;
        }
        area.draw(&Text::new(
            "|u|",
            (((bx0 + bx1) / 2.0) as i32, (by0 - fs) as i32),
            centered(fs),
        ))?;
    }
    Ok(())
}
