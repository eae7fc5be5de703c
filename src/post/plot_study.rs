//! Pictures of design studies (SVG or PNG by the file extension):
//!
//! - [`StudyPicture::Curves`]: every tracked mode's frequency against the varied parameter of
//!   a 1-D sweep, one curve per mode, labelled at its right end;
//! - [`StudyPicture::Histograms`]: one small histogram per mode of a Monte Carlo study, the
//!   nominal frequency marked;
//! - [`StudyPicture::HeatMap`]: a modes x parameters map of signed values (the normalized
//!   sensitivities) on a diverging blue-white-red scale (Moreland 2009, "Diverging color maps
//!   for scientific visualization"), the value written in each cell.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::colormap::{luminance, Rgb};
use super::plot::{centered, font, rgb, save_drawable, tick, DrawResult, Drawable, PALETTE};
use crate::error::{Error, Result};

/// One curve of a sweep plot.
#[derive(Debug, Clone)]
pub struct Curve {
    /// Mode label.
    pub label: String,
    /// Parameter values and frequencies (Hz); a missing frequency breaks the curve.
    pub points: Vec<(f64, Option<f64>)>,
}

/// One panel of a Monte Carlo picture.
#[derive(Debug, Clone)]
pub struct Histogram {
    /// Mode label.
    pub label: String,
    /// Sampled frequencies (Hz).
    pub values: Vec<f64>,
    /// Nominal frequency (Hz).
    pub nominal: f64,
}

/// A study picture.
#[derive(Debug, Clone)]
pub enum StudyPicture {
    /// Frequencies against one parameter.
    Curves {
        /// Title.
        title: String,
        /// Axis label of the parameter.
        x_label: String,
        /// The curves.
        curves: Vec<Curve>,
    },
    /// One histogram per mode.
    Histograms {
        /// Title.
        title: String,
        /// The panels.
        panels: Vec<Histogram>,
    },
    /// Signed values of modes (rows) x parameters (columns).
    HeatMap {
        /// Title.
        title: String,
        /// Row labels.
        rows: Vec<String>,
        /// Column labels.
        columns: Vec<String>,
        /// Values, row-major (`None`: not computed).
        values: Vec<Option<f64>>,
    },
}

/// Diverging blue-white-red colour of `t` in [-1, 1].
fn diverging(t: f64) -> Rgb {
    let t = if t.is_nan() { 0.0 } else { t.clamp(-1.0, 1.0) };
    let (blue, red, white) = (
        (59.0, 76.0, 192.0),
        (180.0, 4.0, 38.0),
        (247.0, 247.0, 247.0),
    );
    let (c, s) = if t < 0.0 { (blue, -t) } else { (red, t) };
    let mix = |a: f64, b: f64| (a + (b - a) * s).round() as u8;
    (mix(white.0, c.0), mix(white.1, c.1), mix(white.2, c.2))
}

impl StudyPicture {
    /// A suitable size in pixels.
    pub fn size(&self) -> (u32, u32) {
        match self {
            StudyPicture::Curves { .. } => (1100, 800),
            StudyPicture::Histograms { panels, .. } => {
                let cols = 4u32;
                let rows = (panels.len() as u32).div_ceil(cols).max(1);
                (1200, 60 + 230 * rows)
            }
            StudyPicture::HeatMap { rows, columns, .. } => {
                let row_chars = rows.iter().map(|l| l.chars().count()).max().unwrap_or(1);
                let col_chars = columns.iter().map(|l| l.chars().count()).max().unwrap_or(1);
                (
                    (9 * row_chars as u32 + 120 + 56 * columns.len() as u32).clamp(700, 2400),
                    (90 + 8 * col_chars as u32 + 26 * rows.len() as u32).clamp(400, 2400),
                )
            }
        }
    }

    fn check(&self) -> Result<()> {
        let empty = match self {
            StudyPicture::Curves { curves, .. } => curves
                .iter()
                .all(|c| c.points.iter().all(|p| p.1.is_none())),
            StudyPicture::Histograms { panels, .. } => panels.iter().all(|p| p.values.is_empty()),
            StudyPicture::HeatMap {
                rows,
                columns,
                values,
                ..
            } => {
                rows.is_empty() || columns.is_empty() || values.len() != rows.len() * columns.len()
            }
        };
        if empty {
            return Err(Error::Input(
                "the study picture has no data (did every run fail?)".into(),
            ));
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        match self {
            StudyPicture::Curves {
                title,
                x_label,
                curves,
            } => draw_curves(root, title, x_label, curves),
            StudyPicture::Histograms { title, panels } => draw_histograms(root, title, panels),
            StudyPicture::HeatMap {
                title,
                rows,
                columns,
                values,
            } => draw_heat_map(root, title, rows, columns, values),
        }
    }

    /// Writes the picture to `path` (`.svg` or `.png`), atomically.
    pub fn save(&self, path: &Path) -> Result<()> {
        save_drawable(self, path, self.size())
    }
}

impl Drawable for StudyPicture {
    fn check_drawable(&self) -> Result<()> {
        self.check()
    }
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        self.draw(root)
    }
}

/// The range of `values` for an axis: `(0, 1)` without finite values, widened around a single
/// value.
pub(crate) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0))
    }
}

fn draw_curves<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    curves: &[Curve],
) -> DrawResult<DB> {
    let (xl, xh) = range(curves.iter().flat_map(|c| c.points.iter().map(|p| p.0)));
    let (yl, yh) = range(
        curves
            .iter()
            .flat_map(|c| c.points.iter().filter_map(|p| p.1)),
    );
    let pad = 0.03 * (yh - yl);
    let mut chart = ChartBuilder::on(root)
        .caption(title, font(22.0))
        .margin(15)
        .margin_right(120)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(xl..xh, (yl - pad)..(yh + pad))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc("frequency (Hz)")
        .label_style(font(14.0))
        .axis_desc_style(font(16.0))
        .x_label_formatter(&|v| tick(v))
        .y_label_formatter(&|v| tick(v))
        .draw()?;
    let mut ends: Vec<(i32, i32, usize)> = Vec::new();
    for (k, c) in curves.iter().enumerate() {
        let color = rgb(PALETTE[k % PALETTE.len()]);
        // split at missing points
        let mut run: Vec<(f64, f64)> = Vec::new();
        let mut segments = Vec::new();
        for &(x, y) in &c.points {
            match y {
                Some(y) => run.push((x, y)),
                None if !run.is_empty() => segments.push(std::mem::take(&mut run)),
                None => {}
            }
        }
        if !run.is_empty() {
            segments.push(run);
        }
        for s in &segments {
            chart.draw_series(LineSeries::new(s.iter().copied(), color.stroke_width(2)))?;
            chart.draw_series(s.iter().map(|&p| Circle::new(p, 2, color.filled())))?;
        }
        if let Some(&(x, y)) = segments.last().and_then(|s| s.last()) {
            let (px, py) = chart.backend_coord(&(x, y));
            ends.push((py, px, k));
        }
    }
    // end labels pushed apart to one line height, in the curves' order
    ends.sort();
    let line = 13;
    for i in 1..ends.len() {
        if ends[i].0 < ends[i - 1].0 + line {
            ends[i].0 = ends[i - 1].0 + line;
        }
    }
    for (py, px, k) in ends {
        root.draw(&Text::new(
            curves[k].label.clone(),
            (px + 6, py),
            font(12.0)
                .color(&rgb(PALETTE[k % PALETTE.len()]))
                .pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(())
}

fn draw_histograms<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Histogram],
) -> DrawResult<DB> {
    let (w, _) = root.dim_in_pixel();
    root.draw(&Text::new(
        title.to_string(),
        ((w / 2) as i32, 25),
        centered(22.0),
    ))?;
    let body = root.margin(50, 5, 5, 5);
    let cols = 4usize;
    let rows = panels.len().div_ceil(cols).max(1);
    let areas = body.split_evenly((rows, cols));
    for (p, area) in panels.iter().zip(areas) {
        if p.values.is_empty() {
            continue;
        }
        let (lo, hi) = range(p.values.iter().copied().chain([p.nominal]));
        let bins = ((p.values.len() as f64).sqrt().ceil() as usize).clamp(5, 30);
        let width = (hi - lo) / bins as f64;
        let mut counts = vec![0usize; bins];
        for &v in &p.values {
            let k = (((v - lo) / width) as usize).min(bins - 1);
            counts[k] += 1;
        }
        let top = *counts.iter().max().unwrap_or(&1) as f64;
        let mut chart = ChartBuilder::on(&area)
            .caption(&p.label, font(14.0))
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(36)
            .build_cartesian_2d(lo..hi, 0.0..top * 1.1)?;
        chart
            .configure_mesh()
            .x_labels(4)
            .y_labels(4)
            .label_style(font(11.0))
            .x_label_formatter(&|v| format!("{v:.1}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .draw()?;
        let color = rgb(PALETTE[0]);
        chart.draw_series(counts.iter().enumerate().map(|(k, &c)| {
            let x0 = lo + k as f64 * width;
            Rectangle::new([(x0, 0.0), (x0 + width, c as f64)], color.mix(0.7).filled())
        }))?;
        chart.draw_series(LineSeries::new(
            [(p.nominal, 0.0), (p.nominal, top * 1.1)],
            RED.stroke_width(2),
        ))?;
    }
    Ok(())
}

fn draw_heat_map<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    rows: &[String],
    columns: &[String],
    values: &[Option<f64>],
) -> DrawResult<DB> {
    let (w, h) = root.dim_in_pixel();
    let (w, h) = (f64::from(w), f64::from(h));
    let fs = 13.0;
    let row_chars = rows.iter().map(|l| l.chars().count()).max().unwrap_or(1) as f64;
    let col_chars = columns.iter().map(|l| l.chars().count()).max().unwrap_or(1) as f64;
    let left = fs * 0.62 * row_chars + 2.0 * fs;
    let top = 3.0 * fs;
    let bottom = fs * 0.62 * col_chars + 3.0 * fs;
    let right = 7.0 * fs;
    let cell_w = ((w - left - right) / columns.len() as f64).max(1.0);
    let cell_h = ((h - top - bottom) / rows.len() as f64).max(1.0);
    let scale = values
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(1e-12);
    root.draw(&Text::new(
        title.to_string(),
        ((w / 2.0) as i32, (fs * 1.3) as i32),
        centered(fs * 1.4),
    ))?;
    for (i, r) in rows.iter().enumerate() {
        let y0 = top + i as f64 * cell_h;
        root.draw(&Text::new(
            r.clone(),
            ((left - 0.5 * fs) as i32, (y0 + cell_h / 2.0) as i32),
            font(fs.min(cell_h * 0.8)).pos(Pos::new(HPos::Right, VPos::Center)),
        ))?;
        for j in 0..columns.len() {
            let x0 = left + j as f64 * cell_w;
            let v = values[i * columns.len() + j];
            let c = v.map_or((200, 200, 200), |v| diverging(v / scale));
            root.draw(&Rectangle::new(
                [
                    (x0 as i32, y0 as i32),
                    ((x0 + cell_w) as i32, (y0 + cell_h) as i32),
                ],
                rgb(c).filled(),
            ))?;
            if let Some(v) = v {
                if cell_w >= 3.2 * fs && cell_h >= 1.1 * fs && v.abs() >= 0.005 {
                    let tc = if luminance(c) > 0.5 { BLACK } else { WHITE };
                    root.draw(&Text::new(
                        format!("{v:.2}"),
                        ((x0 + cell_w / 2.0) as i32, (y0 + cell_h / 2.0) as i32),
                        centered((cell_h * 0.6).min(fs * 0.85)).color(&tc),
                    ))?;
                }
            }
        }
    }
    let grid_bottom = top + cell_h * rows.len() as f64;
    for (j, c) in columns.iter().enumerate() {
        let x = left + (j as f64 + 0.5) * cell_w;
        root.draw(&Text::new(
            c.clone(),
            (x as i32, (grid_bottom + 0.5 * fs) as i32),
            font(fs.min(cell_w * 0.8))
                .transform(FontTransform::Rotate270)
                .pos(Pos::new(HPos::Right, VPos::Center)),
        ))?;
    }
    // colour bar
    let bx = w - right + 1.5 * fs;
    let steps = 50;
    let bh = (grid_bottom - top) / steps as f64;
    for k in 0..steps {
        let t = 1.0 - 2.0 * (k as f64 + 0.5) / steps as f64;
        let y0 = top + k as f64 * bh;
        root.draw(&Rectangle::new(
            [
                (bx as i32, y0 as i32),
                ((bx + fs) as i32, (y0 + bh + 1.0) as i32),
            ],
            rgb(diverging(t)).filled(),
        ))?;
    }
    for (t, y) in [
        (scale, top),
        (0.0, 0.5 * (top + grid_bottom)),
        (-scale, grid_bottom),
    ] {
        root.draw(&Text::new(
            format!("{t:+.2}"),
            ((bx + 1.4 * fs) as i32, y as i32),
            font(fs * 0.9).pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    Ok(())
}
