//! The MAC figure: a MAC matrix as a colour map (viridis) with the values written in the cells
//! and a colour bar.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::render::{centered, font, rgb, DrawResult};
use crate::error::{Error, Result};
use crate::post::colormap::{luminance, Colormap};
use crate::post::mac::MacMatrix;

/// A MAC matrix figure.
#[derive(Debug, Clone, PartialEq)]
pub struct MacPlot {
    /// Title.
    pub title: String,
    /// The matrix (`rows` = first set, drawn top to bottom).
    pub matrix: MacMatrix,
    /// Labels of the rows (first set), e.g. `(2,0) 110.6`.
    pub row_labels: Vec<String>,
    /// Labels of the columns (second set).
    pub col_labels: Vec<String>,
    /// Name of the first set (vertical axis), e.g. `calculated`.
    pub row_title: String,
    /// Name of the second set (horizontal axis), e.g. `measured`.
    pub col_title: String,
}

impl MacPlot {
    /// Refuses an empty or inconsistent matrix, or label counts other than its dimensions.
    pub(super) fn check(&self) -> Result<()> {
        let p = self;
        let m = &p.matrix;
        if m.rows == 0 || m.cols == 0 || m.values.len() != m.rows * m.cols {
            return Err(Error::Input(format!(
                "MAC plot `{}`: empty or inconsistent matrix",
                p.title
            )));
        }
        if p.row_labels.len() != m.rows || p.col_labels.len() != m.cols {
            return Err(Error::Input(format!(
                "MAC plot `{}`: {} x {} matrix with {} row and {} column labels",
                p.title,
                m.rows,
                m.cols,
                p.row_labels.len(),
                p.col_labels.len()
            )));
        }
        Ok(())
    }
}

pub(super) fn draw_mac<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    p: &MacPlot,
) -> DrawResult<DB> {
    let (w, h) = root.dim_in_pixel();
    let (w, h) = (f64::from(w), f64::from(h));
    let m = &p.matrix;
    let fs = (h.min(w) / 45.0).clamp(10.0, 20.0);
    let label_chars = p
        .row_labels
        .iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(1) as f64;
    let left = (fs * 0.62 * label_chars + 3.0 * fs).min(0.35 * w);
    let (top, bottom, right) = (2.6 * fs, 4.2 * fs, 6.0 * fs);
    let cell = ((w - left - right) / m.cols as f64)
        .min((h - top - bottom) / m.rows as f64)
        .max(1.0);
    let gx = left + 0.5 * (w - left - right - cell * m.cols as f64);
    let gy = top;
    root.draw(&Text::new(
        p.title.clone(),
        ((w / 2.0) as i32, (fs * 1.2) as i32),
        centered(fs * 1.3),
    ))?;
    let cmap = Colormap::Viridis;
    for i in 0..m.rows {
        for j in 0..m.cols {
            let v = m.value(i, j);
            let c = cmap.at(v);
            let (x0, y0) = (gx + j as f64 * cell, gy + i as f64 * cell);
            root.draw(&Rectangle::new(
                [
                    (x0 as i32, y0 as i32),
                    ((x0 + cell) as i32, (y0 + cell) as i32),
                ],
                rgb(c).filled(),
            ))?;
            if cell >= 2.2 * fs {
                let tc = if luminance(c) > 0.5 { BLACK } else { WHITE };
                let t = if v >= 0.995 {
                    "1.00".to_string()
                } else {
                    format!("{v:.2}")
                };
                root.draw(&Text::new(
                    t,
                    ((x0 + cell / 2.0) as i32, (y0 + cell / 2.0) as i32),
                    centered((cell / 3.2).min(fs)).color(&tc),
                ))?;
            }
        }
    }
    let grid_bottom = gy + cell * m.rows as f64;
    let grid_right = gx + cell * m.cols as f64;
    root.draw(&Rectangle::new(
        [
            (gx as i32, gy as i32),
            (grid_right as i32, grid_bottom as i32),
        ],
        BLACK.stroke_width(1),
    ))?;
    let lfs = fs.min(cell * 0.8);
    for (i, l) in p.row_labels.iter().enumerate() {
        root.draw(&Text::new(
            l.clone(),
            (
                (gx - 0.4 * fs) as i32,
                (gy + (i as f64 + 0.5) * cell) as i32,
            ),
            font(lfs).pos(Pos::new(HPos::Right, VPos::Center)),
        ))?;
    }
    let col_chars = p
        .col_labels
        .iter()
        .map(|l| l.chars().count())
        .max()
        .unwrap_or(1) as f64;
    let cfs = lfs.min(cell / (0.62 * col_chars).max(1.0) * 1.6).max(7.0);
    for (j, l) in p.col_labels.iter().enumerate() {
        let y = grid_bottom
            + if j % 2 == 1 && cfs * 0.62 * col_chars > cell {
                2.0 * cfs
            } else {
                0.9 * cfs
            };
        root.draw(&Text::new(
            l.clone(),
            ((gx + (j as f64 + 0.5) * cell) as i32, y as i32),
            centered(cfs),
        ))?;
    }
    root.draw(&Text::new(
        p.col_title.clone(),
        (
            ((gx + grid_right) / 2.0) as i32,
            (grid_bottom + 3.3 * fs) as i32,
        ),
        centered(fs),
    ))?;
    root.draw(&Text::new(
        p.row_title.clone(),
        ((0.9 * fs) as i32, ((gy + grid_bottom) / 2.0) as i32),
        centered(fs).transform(FontTransform::Rotate270),
    ))?;
    // colour bar
    let (bx0, bx1) = (grid_right + 1.2 * fs, grid_right + 2.4 * fs);
    let steps = 64;
    let bh = grid_bottom - gy;
    for k in 0..steps {
        let t0 = k as f64 / steps as f64;
        let y1 = grid_bottom - t0 * bh;
        let y0 = grid_bottom - (k + 1) as f64 / steps as f64 * bh;
        root.draw(&Rectangle::new(
            [
                (bx0 as i32, y0.floor() as i32),
                (bx1 as i32, y1.ceil() as i32),
            ],
            rgb(cmap.at(t0 + 0.5 / steps as f64)).filled(),
        ))?;
    }
    root.draw(&Rectangle::new(
        [(bx0 as i32, gy as i32), (bx1 as i32, grid_bottom as i32)],
        BLACK.stroke_width(1),
    ))?;
    for t in [0.0, 0.5, 1.0] {
        let y = grid_bottom - t * bh;
        root.draw(&Text::new(
            format!("{t:.1}"),
            ((bx1 + 0.4 * fs) as i32, y as i32),
            font(fs * 0.9).pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    root.draw(&Text::new(
        "MAC",
        (((bx0 + bx1) / 2.0) as i32, (gy - 0.8 * fs) as i32),
        centered(fs * 0.9),
    ))?;
    Ok(())
}
