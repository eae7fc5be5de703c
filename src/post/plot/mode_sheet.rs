//! The mode sheets: one mode on one sheet — (a) the oblique 3-D view, (b) the cross-section
//! (the (y, r) plane) at the angle of maximum radial displacement, (c) the radial displacement
//! unwrapped over the circumference, one curve per axial station (n is the number of waves in
//! (c), a shows as in-phase (a = 0) or opposite (a = 1) edges in (b) and (c)) — and the
//! overview of many modes in small 3-D views, like the paper's Fig. 10.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::mode_view::{dot, draw_3d, norm, quads, ModeShapeView};
use super::render::{centered, font, rgb, tick, DrawResult, PALETTE};
use crate::error::{Error, Result};
use crate::geometry;
use crate::post::colormap::Colormap;

/// A sheet of small 3-D mode views (the paper's Fig. 10).
#[derive(Debug, Clone)]
pub struct ModeOverview<'a> {
    /// Title.
    pub title: String,
    /// The modes.
    pub views: Vec<ModeShapeView<'a>>,
    /// Views per row.
    pub columns: usize,
}

impl ModeOverview<'_> {
    /// Refuses an overview without modes or columns, or with a view that cannot be drawn.
    pub(super) fn validate(&self) -> Result<()> {
        let o = self;
        if o.views.is_empty() || o.columns == 0 {
            return Err(Error::Input(format!(
                "mode overview `{}` has no modes or no columns",
                o.title
            )));
        }
        o.views.iter().try_for_each(ModeShapeView::validate)
    }
}

/// The angle (rad) of the node of the ring part with the largest radial displacement (or, if
/// the mode has no radial motion, the largest displacement).
pub(super) fn angle_of_extreme(v: &ModeShapeView) -> f64 {
    let nodes = v.mesh.part_nodes(v.ring());
    let radial = |n: usize| {
        let p = v.mesh.points[n];
        dot(v.displacement[n], geometry::radial(geometry::theta_of(&p))).abs()
    };
    let rmax = nodes.iter().map(|&n| radial(n)).fold(0.0, f64::max);
    let umax = nodes
        .iter()
        .map(|&n| norm(v.displacement[n]))
        .fold(0.0, f64::max);
    let key = |n: usize| {
        if rmax > 1e-6 * umax {
            radial(n)
        } else {
            norm(v.displacement[n])
        }
    };
    nodes
        .iter()
        .copied()
        .max_by(|&a, &b| key(a).total_cmp(&key(b)))
        .map(|n| geometry::theta_of(&v.mesh.points[n]))
        .unwrap_or(0.0)
}

fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// The cross-section at angle `theta` (rad): per part the nodes at the angle closest to
/// `theta` (nodes on the spin axis belong to every section), and the quad edges joining two
/// of them; returned as segments of (y, r, u_y, u_r) end points.
pub(super) fn cross_section(v: &ModeShapeView, theta: f64) -> Vec<[(f64, f64, f64, f64); 2]> {
    let mesh = v.mesh;
    let mut selected = vec![false; mesh.points.len()];
    for part in 0..mesh.part_names.len() {
        let nodes = mesh.part_nodes(part);
        let off_axis = |n: &usize| geometry::radius_of(&mesh.points[*n]) > 1e-9;
        let best = nodes
            .iter()
            .filter(|n| off_axis(n))
            .map(|&n| angle_gap(geometry::theta_of(&mesh.points[n]), theta))
            .fold(f64::INFINITY, f64::min);
        for &n in &nodes {
            let p = mesh.points[n];
            if !off_axis(&n) || angle_gap(geometry::theta_of(&p), theta) <= best + 1e-9 {
                selected[n] = true;
            }
        }
    }
    let er = geometry::radial(theta);
    let at = |n: usize| {
        let p = mesh.points[n];
        let u = v.displacement[n];
        (p[1], dot(p, er), u[1], dot(u, er))
    };
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    for q in quads(mesh) {
        for k in 0..4 {
            let (a, b) = (q[k], q[(k + 1) % 4]);
            if selected[a] && selected[b] && seen.insert((a.min(b), a.max(b))) {
                out.push([at(a), at(b)]);
            }
        }
    }
    out
}

/// One axial station of the circumferential pattern.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    /// Axial position (m).
    pub y: f64,
    /// `(theta in degrees, u_r / max |u|)` in increasing theta.
    pub points: Vec<(f64, f64)>,
}

/// The radial displacement of the ring part unwrapped over the circumference, per axial
/// station (nodes grouped by y to 1e-6 of the part's width), normalised by the part's largest
/// displacement magnitude.
pub fn circumferential_pattern(v: &ModeShapeView) -> Vec<Station> {
    let mesh = v.mesh;
    let nodes = mesh.part_nodes(v.ring());
    let umax = nodes
        .iter()
        .map(|&n| norm(v.displacement[n]))
        .fold(0.0, f64::max);
    let ys: Vec<f64> = nodes.iter().map(|&n| mesh.points[n][1]).collect();
    let width = ys.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
        - ys.iter().fold(f64::INFINITY, |a, &b| a.min(b));
    let tol = 1e-6 * width.max(1e-9);
    let mut stations: Vec<Station> = Vec::new();
    for &n in &nodes {
        let p = mesh.points[n];
        if geometry::radius_of(&p) <= 1e-9 {
            continue;
        }
        let t = geometry::theta_of(&p);
        let ur = dot(v.displacement[n], geometry::radial(t));
        let val = if umax > 0.0 { ur / umax } else { 0.0 };
        match stations.iter_mut().find(|s| (s.y - p[1]).abs() <= tol) {
            Some(s) => s.points.push((t.to_degrees(), val)),
            None => stations.push(Station {
                y: p[1],
                points: vec![(t.to_degrees(), val)],
            }),
        }
    }
    for s in &mut stations {
        s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    stations.sort_by(|a, b| a.y.total_cmp(&b.y));
    stations
}

pub(super) fn draw_mode_sheet<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    v: &ModeShapeView,
) -> DrawResult<DB> {
    let (w, h) = root.dim_in_pixel();
    let fs = (f64::from(h) / 50.0).clamp(10.0, 20.0);
    let area = root.titled(&format!("Mode {}", v.title()), font(fs * 1.5))?;
    let (aw, ah) = area.dim_in_pixel();
    let (top, bottom) = area.split_vertically((f64::from(ah) * 0.6) as i32);
    let (left, right) = top.split_horizontally((f64::from(aw) * 0.58) as i32);
    let (lw, lh) = left.dim_in_pixel();
    left.draw(&Text::new(
        "(a) deformed shape, oblique view",
        (8, (fs * 0.8) as i32),
        font(fs),
    ))?;
    draw_3d(
        &left,
        v,
        (0.0, 1.6 * fs, f64::from(lw), f64::from(lh) - 1.6 * fs),
        true,
    )?;
    // (b) cross-section
    let theta = angle_of_extreme(v);
    let segs = cross_section(v, theta);
    let s = v.drawing_scale();
    let mm = 1000.0;
    {
        let all = segs
            .iter()
            .flatten()
            .flat_map(|&(y, r, uy, ur)| [(y * mm, r * mm), ((y + s * uy) * mm, (r + s * ur) * mm)]);
        let (mut lo, mut hi) = (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for (x, y) in all {
            lo = (lo.0.min(x), lo.1.min(y));
            hi = (hi.0.max(x), hi.1.max(y));
        }
        if !lo.0.is_finite() {
            lo = (-1.0, -1.0);
            hi = (1.0, 1.0);
        }
        let (rw, rh) = right.dim_in_pixel();
        let plot_w = f64::from(rw) - fs * 6.0;
        let plot_h = f64::from(rh) - fs * 6.0;
        let (mut dx, mut dy) = ((hi.0 - lo.0).max(1.0) * 1.15, (hi.1 - lo.1).max(1.0) * 1.15);
        // equal scales on both axes
        if dx / plot_w > dy / plot_h {
            dy = dx * plot_h / plot_w;
        } else {
            dx = dy * plot_w / plot_h;
        }
        let (cx, cy) = (0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1));
        let mut chart = ChartBuilder::on(&right)
            .caption(
                format!("(b) cross-section at theta = {:.0} deg", theta.to_degrees()),
                font(fs),
            )
            .margin(6)
            .x_label_area_size((fs * 2.6) as u32)
            .y_label_area_size((fs * 3.6) as u32)
            .build_cartesian_2d(cx - dx / 2.0..cx + dx / 2.0, cy - dy / 2.0..cy + dy / 2.0)?;
        chart
            .configure_mesh()
            .x_desc("y (mm)")
            .y_desc("r (mm)")
            .x_label_formatter(&tick)
            .y_label_formatter(&tick)
            .x_labels(5)
            .y_labels(5)
            .label_style(font(fs * 0.85))
            .axis_desc_style(font(fs * 0.9))
            .light_line_style(RGBColor(240, 240, 240))
            .bold_line_style(RGBColor(220, 220, 220))
            .draw()?;
        let grey = RGBColor(150, 150, 150).stroke_width(2);
        let blue = rgb(PALETTE[0]).stroke_width(3);
        chart.draw_series(segs.iter().map(|[a, b]| {
            PathElement::new(vec![(a.0 * mm, a.1 * mm), (b.0 * mm, b.1 * mm)], grey)
        }))?;
        chart.draw_series(segs.iter().map(|[a, b]| {
            PathElement::new(
                vec![
                    ((a.0 + s * a.2) * mm, (a.1 + s * a.3) * mm),
                    ((b.0 + s * b.2) * mm, (b.1 + s * b.3) * mm),
                ],
                blue,
            )
        }))?;
    }
    // (c) circumferential pattern
    let stations = circumferential_pattern(v);
    let mut chart = ChartBuilder::on(&bottom)
        .caption(
            "(c) radial displacement around the circumference, per axial station",
            font(fs),
        )
        .margin(8)
        .margin_right((fs * 1.5) as u32)
        .x_label_area_size((fs * 2.8) as u32)
        .y_label_area_size((fs * 4.0) as u32)
        .build_cartesian_2d(0.0..360.0, -1.1..1.1)?;
    chart
        .configure_mesh()
        .x_desc("theta (deg)")
        .y_desc("u_r / max|u|")
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_labels(9)
        .y_labels(5)
        .label_style(font(fs * 0.85))
        .axis_desc_style(font(fs * 0.9))
        .light_line_style(RGBColor(240, 240, 240))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    let ns = stations.len();
    let cmap = Colormap::Rainbow;
    for (k, st) in stations.iter().enumerate() {
        let t = if ns > 1 {
            k as f64 / (ns - 1) as f64
        } else {
            0.0
        };
        let edge = k == 0 || k + 1 == ns;
        let style = rgb(cmap.at(t)).stroke_width(if edge { 3 } else { 1 });
        let mut pts = st.points.clone();
        if let Some(&(t0, u0)) = pts.first() {
            pts.push((t0 + 360.0, u0));
        }
        let anno = chart.draw_series(LineSeries::new(pts, style))?;
        if edge || (ns > 2 && k == ns / 2) {
            anno.label(format!(
                "y = {:+.1} mm",
                (st.y * mm * 10.0).round() / 10.0 + 0.0
            ))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], style));
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(RGBColor(160, 160, 160))
        .label_font(font(fs * 0.85))
        .draw()?;
    let _ = w;
    Ok(())
}

pub(super) fn draw_overview<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    o: &ModeOverview,
) -> DrawResult<DB> {
    let (_, h) = root.dim_in_pixel();
    let fs = (f64::from(h) / 45.0).clamp(10.0, 22.0);
    let area = root.titled(&o.title, font(fs * 1.4))?;
    let rows = o.views.len().div_ceil(o.columns);
    let cells = area.split_evenly((rows, o.columns));
    for (v, cell) in o.views.iter().zip(&cells) {
        let (cw, ch) = cell.dim_in_pixel();
        let (cw, ch) = (f64::from(cw), f64::from(ch));
        let lfs = (ch / 12.0).clamp(9.0, fs);
        draw_3d(cell, v, (0.0, 0.0, cw, ch - 1.8 * lfs), false)?;
        cell.draw(&Text::new(
            v.title(),
            ((cw / 2.0) as i32, (ch - 0.9 * lfs) as i32),
            centered(lfs),
        ))?;
        cell.draw(&Rectangle::new(
            [(0, 0), (cw as i32 - 1, ch as i32 - 1)],
            RGBColor(220, 220, 220).stroke_width(1),
        ))?;
    }
    Ok(())
}
