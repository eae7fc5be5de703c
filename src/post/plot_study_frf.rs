//! Pictures of the FRF peaks of a design study (`tyrering sweep --frf SPEC --plot FILE`), SVG
//! or PNG by the file extension, drawn through [`Drawable`] like the other study pictures:
//!
//! - [`FrfPeakPicture::Sweep`] (a 1-D sweep): the peak level (dB) in the upper panel and the
//!   peak frequency (Hz) in the lower one, both against the varied parameter, one curve per
//!   spec in the same colour in both panels, the legend naming the spec and its dB reference;
//! - [`FrfPeakPicture::Scatter`] (a Monte Carlo study): one panel per spec, every run's peak
//!   as a point (frequency, level), the nominal design's peak as a red cross.
//!
//! A peak that lies on its band's first or last grid frequency (no resonance inside the band,
//! `FrfPeak::at_band_edge` of `analysis::study_frf`) is drawn as an open circle, the others as
//! filled ones; a run without a peak (a failed run or FRF) breaks the sweep's curve.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::plot::{centered, font, rgb, save_drawable, tick, DrawResult, Drawable, PALETTE};
use super::plot_study::range;
use crate::error::{Error, Result};

/// One run's FRF peak.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakPoint {
    /// Frequency of the peak (Hz).
    pub frequency_hz: f64,
    /// Its level (dB re the spec's reference).
    pub level_db: f64,
    /// The largest |H| lies on the band's edge (no resonance peak inside the band).
    pub at_band_edge: bool,
}

impl PeakPoint {
    fn is_finite(&self) -> bool {
        self.frequency_hz.is_finite() && self.level_db.is_finite()
    }
}

/// One spec's peaks over a 1-D sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakSeries {
    /// Legend text: the spec and its dB reference.
    pub label: String,
    /// Parameter value and the run's peak (`None`: no peak, the curve breaks).
    pub points: Vec<(f64, Option<PeakPoint>)>,
}

/// One spec's peaks over a Monte Carlo study.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakScatter {
    /// Panel title: the spec.
    pub label: String,
    /// Axis label of the level, e.g. `peak level (dB re 1 N/N)`.
    pub level_label: String,
    /// Every run's peak (runs without one left out).
    pub points: Vec<PeakPoint>,
    /// The nominal design's peak.
    pub nominal: Option<PeakPoint>,
}

/// An FRF-peak picture of a study.
#[derive(Debug, Clone, PartialEq)]
pub enum FrfPeakPicture {
    /// Peak level and peak frequency against the parameter of a 1-D sweep.
    Sweep {
        /// Title.
        title: String,
        /// Axis label of the parameter (the config key).
        x_label: String,
        /// One series per spec.
        series: Vec<PeakSeries>,
    },
    /// Peak level against peak frequency, one panel per spec (Monte Carlo).
    Scatter {
        /// Title.
        title: String,
        /// One panel per spec.
        panels: Vec<PeakScatter>,
    },
}

/// Scatter panels per row.
const SCATTER_COLUMNS: usize = 3;

impl FrfPeakPicture {
    /// A suitable size in pixels.
    pub fn size(&self) -> (u32, u32) {
        match self {
            FrfPeakPicture::Sweep { .. } => (1100, 900),
            FrfPeakPicture::Scatter { panels, .. } => {
                let cols = panels.len().clamp(1, SCATTER_COLUMNS) as u32;
                let rows = (panels.len() as u32).div_ceil(cols).max(1);
                (400 * cols + 40, 70 + 360 * rows)
            }
        }
    }

    fn check(&self) -> Result<()> {
        let empty = match self {
            FrfPeakPicture::Sweep { series, .. } => series.iter().all(|s| {
                s.points
                    .iter()
                    .all(|p| !p.1.is_some_and(|q| q.is_finite()) || !p.0.is_finite())
            }),
            FrfPeakPicture::Scatter { panels, .. } => panels
                .iter()
                .all(|p| p.points.iter().all(|q| !q.is_finite())),
        };
        if empty {
            return Err(Error::Input(
                "the FRF peak picture has no peaks (did every run or every FRF fail?)".into(),
            ));
        }
        Ok(())
    }

    /// Writes the picture to `path` (`.svg` or `.png`), atomically.
    pub fn save(&self, path: &Path) -> Result<()> {
        save_drawable(self, path, self.size())
    }

    /// The picture as an SVG document.
    pub fn svg(&self) -> Result<String> {
        super::plot::render_svg(self, self.size())
    }
}

impl Drawable for FrfPeakPicture {
    fn check_drawable(&self) -> Result<()> {
        self.check()
    }
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        match self {
            FrfPeakPicture::Sweep {
                title,
                x_label,
                series,
            } => draw_sweep(root, title, x_label, series),
            FrfPeakPicture::Scatter { title, panels } => draw_scatter(root, title, panels),
        }
    }
}

/// The marker of a peak: filled inside the band, open on its edge.
fn marker((x, y): (f64, f64), edge: bool, color: RGBColor) -> Circle<(f64, f64), i32> {
    if edge {
        Circle::new((x, y), 4, color.stroke_width(2))
    } else {
        Circle::new((x, y), 4, color.filled())
    }
}

/// The runs of consecutive finite values of `points` mapped by `value`.
fn segments(
    points: &[(f64, Option<PeakPoint>)],
    value: impl Fn(&PeakPoint) -> f64,
) -> Vec<Vec<(f64, f64, bool)>> {
    let mut out = Vec::new();
    let mut run = Vec::new();
    for (x, p) in points {
        match p.filter(|q| q.is_finite() && x.is_finite()) {
            Some(q) => run.push((*x, value(&q), q.at_band_edge)),
            None if !run.is_empty() => out.push(std::mem::take(&mut run)),
            None => {}
        }
    }
    if !run.is_empty() {
        out.push(run);
    }
    out
}

fn draw_sweep<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    series: &[PeakSeries],
) -> DrawResult<DB> {
    let area = root.titled(title, font(22.0))?;
    let (_, h) = area.dim_in_pixel();
    let (upper, lower) = area.split_vertically((f64::from(h) * 0.5) as i32);
    let finite = |s: &PeakSeries| -> Vec<(f64, PeakPoint)> {
        s.points
            .iter()
            .filter_map(|(x, p)| {
                p.filter(|q| q.is_finite() && x.is_finite())
                    .map(|q| (*x, q))
            })
            .collect()
    };
    let all: Vec<(f64, PeakPoint)> = series.iter().flat_map(finite).collect();
    let (xl, xh) = range(all.iter().map(|p| p.0));
    type Value = fn(&PeakPoint) -> f64;
    let panels: [(&DrawingArea<DB, Shift>, &str, Value); 2] = [
        (&upper, "peak level (dB)", |p| p.level_db),
        (&lower, "peak frequency (Hz)", |p| p.frequency_hz),
    ];
    for (panel, (area, y_label, value)) in panels.into_iter().enumerate() {
        let (yl, yh) = range(all.iter().map(|p| value(&p.1)));
        let pad = 0.06 * (yh - yl);
        let mut chart = ChartBuilder::on(area)
            .margin(12)
            .margin_right(30)
            .x_label_area_size(if panel == 1 { 50 } else { 30 })
            .y_label_area_size(80)
            .build_cartesian_2d(xl..xh, (yl - pad)..(yh + pad))?;
        let mut mesh = chart.configure_mesh();
        mesh.y_desc(y_label)
            .label_style(font(14.0))
            .axis_desc_style(font(16.0))
            .x_label_formatter(&|v| tick(v))
            .y_label_formatter(&|v| tick(v));
        if panel == 1 {
            mesh.x_desc(x_label);
        }
        mesh.draw()?;
        for (k, s) in series.iter().enumerate() {
            let color = rgb(PALETTE[k % PALETTE.len()]);
            for (r, seg) in segments(&s.points, value).into_iter().enumerate() {
                let line = chart.draw_series(LineSeries::new(
                    seg.iter().map(|&(x, y, _)| (x, y)),
                    color.stroke_width(2),
                ))?;
                if panel == 0 && r == 0 {
                    line.label(s.label.clone()).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                    });
                }
                chart.draw_series(seg.iter().map(|&(x, y, edge)| marker((x, y), edge, color)))?;
            }
        }
        if panel == 0 {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.9))
                .border_style(RGBColor(160, 160, 160))
                .label_font(font(13.0))
                .draw()?;
        }
    }
    Ok(())
}

fn draw_scatter<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    panels: &[PeakScatter],
) -> DrawResult<DB> {
    let (w, _) = root.dim_in_pixel();
    root.draw(&Text::new(
        title.to_string(),
        ((w / 2) as i32, 25),
        centered(20.0),
    ))?;
    let body = root.margin(55, 5, 5, 5);
    let cols = panels.len().clamp(1, SCATTER_COLUMNS);
    let rows = panels.len().div_ceil(cols).max(1);
    let areas = body.split_evenly((rows, cols));
    for (k, (p, area)) in panels.iter().zip(areas).enumerate() {
        let points: Vec<PeakPoint> = p
            .points
            .iter()
            .copied()
            .filter(PeakPoint::is_finite)
            .collect();
        if points.is_empty() {
            continue;
        }
        let with_nominal = || {
            points
                .iter()
                .chain(p.nominal.iter().filter(|q| q.is_finite()))
        };
        let (xl, xh) = range(with_nominal().map(|q| q.frequency_hz));
        let (yl, yh) = range(with_nominal().map(|q| q.level_db));
        let (px, py) = (0.06 * (xh - xl), 0.06 * (yh - yl));
        let mut chart = ChartBuilder::on(&area)
            .caption(&p.label, font(13.0))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d((xl - px)..(xh + px), (yl - py)..(yh + py))?;
        chart
            .configure_mesh()
            .x_labels(5)
            .y_labels(5)
            .x_desc("peak frequency (Hz)")
            .y_desc(p.level_label.as_str())
            .label_style(font(11.0))
            .axis_desc_style(font(12.0))
            .x_label_formatter(&|v| tick(v))
            .y_label_formatter(&|v| tick(v))
            .draw()?;
        let color = rgb(PALETTE[k % PALETTE.len()]);
        chart.draw_series(
            points
                .iter()
                .map(|q| marker((q.frequency_hz, q.level_db), q.at_band_edge, color)),
        )?;
        if let Some(n) = p.nominal.filter(PeakPoint::is_finite) {
            chart.draw_series(std::iter::once(Cross::new(
                (n.frequency_hz, n.level_db),
                7,
                RED.stroke_width(3),
            )))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    //! Synthetic peaks whose picture is known: the SVG must hold one marker per run and spec
    //! in each panel, in the spec's palette colour, and the texts of the axes and legend.
    use super::*;

    fn point(f: f64, l: f64, edge: bool) -> Option<PeakPoint> {
        Some(PeakPoint {
            frequency_hz: f,
            level_db: l,
            at_band_edge: edge,
        })
    }

    /// Markers (`<circle>`) of a palette colour, filled or stroked.
    fn circles_of(svg: &str, k: usize) -> usize {
        let (r, g, b) = PALETTE[k];
        let hex = format!("#{r:02X}{g:02X}{b:02X}");
        let doc = roxmltree::Document::parse(svg).unwrap();
        doc.descendants()
            .filter(|n| n.has_tag_name("circle"))
            .filter(|n| {
                [n.attribute("fill"), n.attribute("stroke")]
                    .iter()
                    .flatten()
                    .any(|c| c.eq_ignore_ascii_case(&hex))
            })
            .count()
    }

    #[test]
    fn sweep_picture_has_one_marker_per_run_and_spec_in_both_panels() {
        let xs = [1.8e5, 2.0e5, 2.2e5, 2.4e5, 2.6e5];
        let a = PeakSeries {
            label: "spindle-fz / radial@90deg mobility 60-120 Hz (dB re 1 N/N)".into(),
            points: xs
                .iter()
                .enumerate()
                .map(|(k, &x)| (x, point(80.0 + k as f64, -3.0 + 0.5 * k as f64, false)))
                .collect(),
        };
        // a failed run in the middle and a peak on the band edge
        let b = PeakSeries {
            label: "radial@0deg / radial@0deg inertance 200-260 Hz (dB re 1 m/(N s^2))".into(),
            points: xs
                .iter()
                .enumerate()
                .map(|(k, &x)| match k {
                    2 => (x, None),
                    4 => (x, point(260.0, 12.0, true)),
                    _ => (x, point(230.0 + k as f64, 10.0 - k as f64, false)),
                })
                .collect(),
        };
        let pic = FrfPeakPicture::Sweep {
            title: "FRF peaks".into(),
            x_label: "tyre.inflation_pressure".into(),
            series: vec![a, b],
        };
        let svg = pic.svg().unwrap();
        assert_eq!(circles_of(&svg, 0), 2 * 5, "spec 1: 5 runs x 2 panels");
        assert_eq!(circles_of(&svg, 1), 2 * 4, "spec 2: 4 peaks x 2 panels");
        for t in [
            "peak level (dB)",
            "peak frequency (Hz)",
            "tyre.inflation_pressure",
            "spindle-fz / radial@90deg mobility 60-120 Hz (dB re 1 N/N)",
        ] {
            assert!(svg.contains(t), "`{t}` missing");
        }
    }

    #[test]
    fn scatter_picture_has_one_panel_per_spec_and_the_nominal_cross() {
        let panels: Vec<PeakScatter> = (0..2)
            .map(|s| PeakScatter {
                label: format!("spec {s}"),
                level_label: "peak level (dB re 1 N/N)".into(),
                points: (0..7)
                    .map(|k| point(100.0 + k as f64, s as f64 + 0.1 * k as f64, k == 6).unwrap())
                    .collect(),
                nominal: point(103.0, s as f64 + 0.3, false),
            })
            .collect();
        let pic = FrfPeakPicture::Scatter {
            title: "Monte Carlo".into(),
            panels,
        };
        let svg = pic.svg().unwrap();
        assert_eq!(circles_of(&svg, 0), 7);
        assert_eq!(circles_of(&svg, 1), 7);
        assert!(svg.contains("spec 0") && svg.contains("spec 1"));
        assert!(svg.contains("peak frequency (Hz)"));
    }

    #[test]
    fn a_picture_without_peaks_is_an_input_error() {
        let pic = FrfPeakPicture::Sweep {
            title: "t".into(),
            x_label: "x".into(),
            series: vec![PeakSeries {
                label: "s".into(),
                points: vec![(1.0, None), (2.0, point(f64::NAN, 1.0, false))],
            }],
        };
        assert!(pic.svg().unwrap_err().is_bad_input());
    }
}
