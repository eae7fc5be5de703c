//! The FRF figure: magnitude (dB or decades) over frequency with the phase below, several
//! curves and a legend — like the paper's Figs. 11, 12, 14 and 15 (measured solid, calculated
//! dashed; or the variants full / rigid wheel / no cavity).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::render::{font, rgb, tick, DrawResult, PALETTE};
use crate::error::{Error, Result};
use crate::post::colormap::Rgb;

/// Line style of an FRF curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LineStyle {
    /// Solid (the paper's measured curves).
    #[default]
    Solid,
    /// Dashed (the paper's calculated curves).
    Dashed,
}

/// One curve of an [`FrfPlot`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrfCurve {
    /// Legend text.
    pub label: String,
    /// Frequencies (Hz).
    pub frequency_hz: Vec<f64>,
    /// Complex values.
    pub values: Vec<faer::c64>,
    /// Line style.
    pub line: LineStyle,
    /// Colour, or `None` for the next colour of the palette.
    pub color: Option<Rgb>,
}

impl FrfCurve {
    /// A calculated curve (dashed, as in the paper's figures).
    pub fn calculated(label: &str, frequency_hz: &[f64], values: &[faer::c64]) -> Self {
        FrfCurve {
            label: label.into(),
            frequency_hz: frequency_hz.to_vec(),
            values: values.to_vec(),
            line: LineStyle::Dashed,
            color: None,
        }
    }

    /// A measured curve (solid).
    pub fn measured(label: &str, frequency_hz: &[f64], values: &[faer::c64]) -> Self {
        FrfCurve {
            line: LineStyle::Solid,
            ..FrfCurve::calculated(label, frequency_hz, values)
        }
    }
}

/// Magnitude axis of an [`FrfPlot`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MagnitudeScale {
    /// `20 log10 |H|` in dB re 1 unit.
    #[default]
    Decibel,
    /// `|H|` on a logarithmic axis (decades).
    Log10,
}

/// An FRF figure: magnitude above, phase below.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfPlot {
    /// Title.
    pub title: String,
    /// What the FRF is, for the axis label, e.g. `Point mobility`.
    pub quantity: String,
    /// Units of the FRF, e.g. `m/(N s)`.
    pub units: String,
    /// Magnitude axis.
    pub scale: MagnitudeScale,
    /// Frequency axis range (Hz), or `None` for the data's range.
    pub frequency_range: Option<(f64, f64)>,
    /// Curves.
    pub curves: Vec<FrfCurve>,
}

impl FrfPlot {
    /// Refuses a plot without curves, a frequency range that is not an interval, or a curve
    /// with non-finite frequencies or a value count other than its frequency count.
    pub(super) fn check(&self) -> Result<()> {
        let p = self;
        if p.curves.is_empty() {
            return Err(Error::Input(format!(
                "FRF plot `{}` has no curves",
                p.title
            )));
        }
        if let Some((a, b)) = p.frequency_range {
            if !(a.is_finite() && b.is_finite() && a < b) {
                return Err(Error::Input(format!(
                    "FRF plot `{}`: frequency range {a}..{b} Hz is not an interval",
                    p.title
                )));
            }
        }
        for c in &p.curves {
            if c.frequency_hz.iter().any(|f| !f.is_finite()) {
                return Err(Error::Input(format!(
                    "FRF curve `{}` has a non-finite frequency",
                    c.label
                )));
            }
            if c.frequency_hz.len() != c.values.len() || c.values.is_empty() {
                return Err(Error::Input(format!(
                    "FRF curve `{}`: {} frequencies, {} values",
                    c.label,
                    c.frequency_hz.len(),
                    c.values.len()
                )));
            }
        }
        Ok(())
    }
}

/// Splits `(x, y)` points into runs of finite values (a zero magnitude has no dB value).
fn finite_runs(
    points: impl Iterator<Item = (f64, f64)>,
    jump: Option<f64>,
) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for (x, y) in points {
        if !y.is_finite() {
            if !runs.last().unwrap().is_empty() {
                runs.push(Vec::new());
            }
            continue;
        }
        let last = runs.last_mut().unwrap();
        if let (Some(j), Some(&(_, py))) = (jump, last.last()) {
            if (y - py).abs() > j {
                runs.push(Vec::new());
            }
        }
        runs.last_mut().unwrap().push((x, y));
    }
    runs.retain(|r| !r.is_empty());
    runs
}

fn curve_color(p: &FrfPlot, k: usize) -> RGBColor {
    rgb(p.curves[k].color.unwrap_or(PALETTE[k % PALETTE.len()]))
}

pub(super) fn draw_frf<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    p: &FrfPlot,
) -> DrawResult<DB> {
    let (w, h) = root.dim_in_pixel();
    let fs = (f64::from(h) / 45.0).clamp(11.0, 22.0);
    let area = root.titled(&p.title, font(fs * 1.35))?;
    let (_, ah) = area.dim_in_pixel();
    let (upper, lower) = area.split_vertically((f64::from(ah) * 0.62) as i32);
    let (f0, f1) = p.frequency_range.unwrap_or_else(|| {
        let lo = p
            .curves
            .iter()
            .flat_map(|c| c.frequency_hz.iter().copied())
            .fold(f64::INFINITY, f64::min);
        let hi = p
            .curves
            .iter()
            .flat_map(|c| c.frequency_hz.iter().copied())
            .fold(f64::NEG_INFINITY, f64::max);
        (lo, if hi > lo { hi } else { lo + 1.0 })
    });
    let to_y = |z: faer::c64| -> f64 {
        let m = z.norm();
        match p.scale {
            MagnitudeScale::Decibel => 20.0 * m.log10(),
            MagnitudeScale::Log10 => m.log10(),
        }
    };
    let ys: Vec<f64> = p
        .curves
        .iter()
        .flat_map(|c| {
            c.frequency_hz
                .iter()
                .zip(&c.values)
                .filter(|(f, _)| **f >= f0 && **f <= f1)
                .map(|(_, &z)| to_y(z))
        })
        .filter(|y| y.is_finite())
        .collect();
    let (ylo, yhi) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &y| {
            (a.min(y), b.max(y))
        });
    let (ylo, yhi) = if ylo.is_finite() {
        (ylo, yhi)
    } else {
        (-1.0, 1.0)
    };
    // a little headroom so peaks do not touch the frame
    let (ylo, yhi) = (ylo - 0.02 * (yhi - ylo), yhi + 0.04 * (yhi - ylo));
    let step = match p.scale {
        MagnitudeScale::Decibel => 10.0,
        MagnitudeScale::Log10 => 1.0,
    };
    let (ylo, yhi) = (
        (ylo / step).floor() * step,
        ((yhi / step).ceil() * step).max((ylo / step).floor() * step + step),
    );
    let line_w = ((f64::from(w) / 500.0).round() as u32).max(1) + 1;
    let ylabel = match p.scale {
        MagnitudeScale::Decibel => format!("{} (dB re 1 {})", p.quantity, p.units),
        MagnitudeScale::Log10 => format!("{} ({})", p.quantity, p.units),
    };
    let label_area = (fs * 4.8) as u32;
    {
        let mut chart = ChartBuilder::on(&upper)
            .margin_left(8)
            .margin_right((fs * 2.0) as u32)
            .margin_top(4)
            .x_label_area_size((fs * 1.6) as u32)
            .y_label_area_size(label_area)
            .build_cartesian_2d(f0..f1, ylo..yhi)?;
        let fmt_y = |v: &f64| match p.scale {
            MagnitudeScale::Decibel => format!("{v:.0}"),
            // decades only: an in-between tick would print as a repeated `1eN`
            MagnitudeScale::Log10 if (v - v.round()).abs() < 1e-6 => format!("1e{}", v.round()),
            MagnitudeScale::Log10 => String::new(),
        };
        chart
            .configure_mesh()
            .y_desc(ylabel)
            .x_label_formatter(&tick)
            .y_label_formatter(&fmt_y)
            .label_style(font(fs))
            .axis_desc_style(font(fs))
            .light_line_style(RGBColor(238, 238, 238))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()?;
        for (k, c) in p.curves.iter().enumerate() {
            let color = curve_color(p, k);
            let style = color.stroke_width(line_w);
            let runs = finite_runs(
                c.frequency_hz
                    .iter()
                    .zip(&c.values)
                    .map(|(&f, &z)| (f, to_y(z))),
                None,
            );
            for (r, run) in runs.into_iter().enumerate() {
                let run: Vec<_> = run
                    .into_iter()
                    .filter(|(f, _)| *f >= f0 && *f <= f1)
                    .collect();
                let anno = match c.line {
                    LineStyle::Solid => chart.draw_series(LineSeries::new(run, style))?,
                    LineStyle::Dashed => chart.draw_series(DashedLineSeries::new(
                        run,
                        3 * line_w + 6,
                        2 * line_w + 3,
                        style,
                    ))?,
                };
                if r == 0 {
                    let dashed = c.line == LineStyle::Dashed;
                    anno.label(c.label.clone()).legend(move |(x, y)| {
                        let seg =
                            |a: i32, b: i32| PathElement::new(vec![(x + a, y), (x + b, y)], style);
                        if dashed {
                            EmptyElement::at((0, 0)) + seg(0, 7) + seg(11, 18)
                        } else {
                            EmptyElement::at((0, 0)) + seg(0, 9) + seg(9, 18)
                        }
                    });
                }
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(RGBColor(160, 160, 160))
            .label_font(font(fs))
            .draw()?;
    }
    let mut chart = ChartBuilder::on(&lower)
        .margin_left(8)
        .margin_right((fs * 2.0) as u32)
        .margin_bottom(4)
        .x_label_area_size((fs * 3.2) as u32)
        .y_label_area_size(label_area)
        .build_cartesian_2d(f0..f1, -180.0..180.0)?;
    chart
        .configure_mesh()
        .x_desc("Frequency (Hz)")
        .y_desc("Phase (deg)")
        .y_labels(5)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .label_style(font(fs))
        .axis_desc_style(font(fs))
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    for (k, c) in p.curves.iter().enumerate() {
        let style = curve_color(p, k).stroke_width(line_w);
        let pts = c
            .frequency_hz
            .iter()
            .zip(&c.values)
            .filter(|(f, z)| **f >= f0 && **f <= f1 && z.norm() > 0.0)
            .map(|(&f, z)| (f, z.arg().to_degrees()));
        for run in finite_runs(pts, Some(180.0)) {
            match c.line {
                LineStyle::Solid => chart.draw_series(LineSeries::new(run, style))?,
                LineStyle::Dashed => chart.draw_series(DashedLineSeries::new(
                    run,
                    3 * line_w + 6,
                    2 * line_w + 3,
                    style,
                ))?,
            };
        }
    }
    Ok(())
}
