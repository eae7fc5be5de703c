//! The Campbell plot of the spinning tyre (`tyrering campbell --plot FILE`): frequency over road
//! speed, the ground-fixed frame on the left and the rotating frame on the right; forward waves
//! solid, backward waves dashed, standing (n = 0) modes dotted, one colour per order n; the
//! lines `f = n Omega / 2 pi` (grey) where a backward wave of order n, seen from the ground,
//! would have fallen by its whole rotating-frame frequency, and the zero line its critical
//! speed crosses.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::plot::{font, rgb, save_drawable, tick, DrawResult, Drawable, PALETTE};
use crate::error::{Error, Result};

/// One tracked mode.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellCurve {
    /// Legend label (`(2,0) bwd`).
    pub label: String,
    /// Circumferential order (the colour).
    pub n: usize,
    /// A backward wave (dashed).
    pub backward: bool,
    /// A standing mode (dotted).
    pub standing: bool,
    /// (speed km/h, Hz) in the rotating frame.
    pub rotating: Vec<(f64, f64)>,
    /// (speed km/h, Hz) in the ground-fixed frame.
    pub fixed: Vec<(f64, f64)>,
}

/// The Campbell plot.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellPlot {
    /// Title.
    pub title: String,
    /// The tracks.
    pub curves: Vec<CampbellCurve>,
    /// Speed axis (km/h).
    pub speed_range_kmh: (f64, f64),
    /// Upper frequency (Hz) of the rotating frame's modes.
    pub f_max_hz: f64,
    /// Rolling radius (m) of the speed scale (for the n Omega lines).
    pub rolling_radius_m: f64,
}

fn dashed_segments(
    points: &[(f64, f64)],
    dash: f64,
    gap: f64,
    span: (f64, f64),
) -> Vec<Vec<(f64, f64)>> {
    // dashes of `dash` and gaps of `gap` in units of the x span (speed)
    let mut out = Vec::new();
    let scale = (span.1 - span.0).max(1e-9);
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        let len = (b.0 - a.0).abs() / scale;
        let period = dash + gap;
        let mut t = 0.0;
        while t < len {
            let t1 = (t + dash).min(len);
            let p = |s: f64| (a.0 + (b.0 - a.0) * s / len, a.1 + (b.1 - a.1) * s / len);
            out.push(vec![p(t), p(t1)]);
            t += period;
        }
    }
    out
}

impl CampbellPlot {
    fn check(&self) -> Result<()> {
        let (a, b) = self.speed_range_kmh;
        if !(a.is_finite() && b.is_finite()) {
            return Err(Error::Input(
                "Campbell plot: the speed range is not finite".into(),
            ));
        }
        if self.curves.is_empty() {
            return Err(Error::Input(
                "Campbell plot: no mode below --f-max at any speed".into(),
            ));
        }
        Ok(())
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        let (title, body) = root.split_vertically(50);
        title.draw_text(&self.title, &font(26.0), (20, 12))?;
        let (left, right) = body.split_horizontally(body.dim_in_pixel().0 / 2);
        let (s0, mut s1) = self.speed_range_kmh;
        if s1 <= s0 {
            s1 = s0 + 1.0;
        }
        let f_min_fixed = self
            .curves
            .iter()
            .flat_map(|c| c.fixed.iter().map(|p| p.1))
            .fold(0.0f64, f64::min);
        let f_max_fixed = self
            .curves
            .iter()
            .flat_map(|c| c.fixed.iter().map(|p| p.1))
            .fold(self.f_max_hz, f64::max);
        for (area, fixed) in [(left, true), (right, false)] {
            let (y0, y1) = if fixed {
                (f_min_fixed.min(0.0), f_max_fixed * 1.02)
            } else {
                (0.0, self.f_max_hz * 1.02)
            };
            let mut chart = ChartBuilder::on(&area)
                .margin(15)
                .caption(
                    if fixed {
                        "ground-fixed frame"
                    } else {
                        "rotating frame"
                    },
                    font(20.0),
                )
                .x_label_area_size(45)
                .y_label_area_size(60)
                .build_cartesian_2d(s0..s1, y0..y1)?;
            chart
                .configure_mesh()
                .x_desc("speed (km/h)")
                .y_desc("frequency (Hz)")
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .label_style(font(15.0))
                .axis_desc_style(font(17.0))
                .light_line_style(RGBColor(235, 235, 235))
                .draw()?;
            if fixed {
                // n Omega / 2 pi lines and the zero line
                let hz_per_kmh = 1.0 / 3.6 / self.rolling_radius_m / std::f64::consts::TAU;
                for n in 1..=12 {
                    let f = |v: f64| n as f64 * v * hz_per_kmh;
                    if f(s1) < 1.0 {
                        continue;
                    }
                    chart.draw_series(LineSeries::new(
                        [(s0, f(s0)), (s1, f(s1))],
                        RGBColor(170, 170, 170).stroke_width(1),
                    ))?;
                    if f(s1) < y1 {
                        chart.draw_series(std::iter::once(Text::new(
                            format!("{n}Ω"),
                            (s1, f(s1)),
                            font(12.0),
                        )))?;
                    }
                }
                chart.draw_series(LineSeries::new(
                    [(s0, 0.0), (s1, 0.0)],
                    BLACK.stroke_width(1),
                ))?;
            }
            for c in &self.curves {
                let color = rgb(PALETTE[c.n % PALETTE.len()]);
                let pts = if fixed { &c.fixed } else { &c.rotating };
                if pts.len() == 1 {
                    chart.draw_series(std::iter::once(Circle::new(pts[0], 3, color.filled())))?;
                    continue;
                }
                if c.backward || c.standing {
                    let (d, g) = if c.standing {
                        (0.004, 0.008)
                    } else {
                        (0.02, 0.012)
                    };
                    for seg in dashed_segments(pts, d, g, (s0, s1)) {
                        chart.draw_series(LineSeries::new(seg, color.stroke_width(2)))?;
                    }
                } else {
                    chart
                        .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))?;
                }
            }
            // legend: one entry per order, and the line styles
            let mut orders: Vec<usize> = self.curves.iter().map(|c| c.n).collect();
            orders.sort_unstable();
            orders.dedup();
            if !fixed {
                let mut y = 20;
                for text in [
                    "solid: forward",
                    "dashed: backward",
                    "dotted: n = 0 (standing)",
                ] {
                    area.draw_text(text, &font(14.0), (100, y + 30))?;
                    y += 18;
                }
                let mut x = 100;
                for n in orders.iter().take(14) {
                    area.draw_text(
                        &format!("n={n}"),
                        &font(14.0).color(&rgb(PALETTE[n % PALETTE.len()])),
                        (x, y + 34),
                    )?;
                    x += 42;
                }
            }
        }
        Ok(())
    }

    /// Writes the plot to `path` (`.svg` or `.png`), atomically.
    pub fn save(&self, path: &Path, size: (u32, u32)) -> Result<()> {
        save_drawable(self, path, size)
    }
}

impl Drawable for CampbellPlot {
    fn check_drawable(&self) -> Result<()> {
        self.check()
    }
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        self.draw(root)
    }
}
