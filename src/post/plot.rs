//! Pictures an NVH engineer judges a tyre model by, as SVG or PNG (plotters, with the DejaVu
//! Sans font shipped in `assets/fonts/` so nothing depends on system fonts):
//!
//! - [`FrfPlot`]: magnitude (dB or decades) over frequency with the phase below, several
//!   curves, legend — like the paper's Figs. 11, 12, 14 and 15 (measured solid, calculated
//!   dashed; or the variants full / rigid wheel / no cavity);
//! - [`MacPlot`]: a MAC matrix as a colour map with the values written in the cells;
//! - [`ModeShapeView`]: one mode on one sheet: (a) an oblique 3-D view of the deformed shells
//!   (ring and rim) coloured by displacement magnitude, with the undeformed edges, (b) the
//!   cross-section (the (y, r) plane) at the angle of maximum radial displacement, (c) the
//!   radial displacement unwrapped over the circumference, one curve per axial station — n is
//!   the number of waves in (c), a shows as in-phase (a = 0) or opposite (a = 1) edges in (b)
//!   and (c);
//! - [`ModeOverview`]: a sheet of small 3-D views with label and frequency, like the paper's
//!   Fig. 10.
//!
//! [`Picture::save`] chooses the format by the file extension (`.svg`, `.png`).

use std::collections::HashMap;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::colormap::{luminance, shade, Colormap, Rgb};
use super::field::{CellShape, ModeShape, PostMesh};
use super::mac::MacMatrix;
use super::output::write_atomic;
use crate::error::{Error, Result};
use crate::geometry::{self, Vec3};

static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
pub(crate) const FONT: &str = "sans-serif";

/// Registers the shipped font as `sans-serif` (once per process).
pub(crate) fn ensure_font() -> Result<()> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, DEJAVU_SANS).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(Error::Solve(
            "the embedded DejaVu Sans font cannot be parsed".into(),
        ))
    }
}

pub(crate) type DrawResult<DB> =
    std::result::Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// Image file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics (text stays text).
    Svg,
    /// Portable network graphics (8-bit RGB).
    Png,
}

impl ImageFormat {
    /// The format of a path's extension (`svg`, `png`, case-insensitive).
    pub fn from_path(path: &Path) -> Result<Self> {
        match path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
            .as_deref()
        {
            Some("svg") => Ok(ImageFormat::Svg),
            Some("png") => Ok(ImageFormat::Png),
            _ => Err(Error::Input(format!(
                "`{}`: pictures are written as .svg or .png; choose one of these extensions",
                path.display()
            ))),
        }
    }
}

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

/// The palette of curves without an explicit colour (Tableau 10 / matplotlib "tab10").
pub const PALETTE: [Rgb; 8] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (255, 127, 14),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
];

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

    fn validate(&self) -> Result<()> {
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

    fn ring(&self) -> usize {
        self.ring_part
            .or_else(|| self.mesh.part("ring"))
            .unwrap_or(0)
    }

    fn title(&self) -> String {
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

/// Something to draw.
#[derive(Debug, Clone, Copy)]
pub enum Picture<'p, 'a> {
    /// An FRF figure.
    Frf(&'p FrfPlot),
    /// A MAC colour map.
    Mac(&'p MacPlot),
    /// One mode: 3-D view, cross-section, circumferential pattern.
    Mode(&'p ModeShapeView<'a>),
    /// Many modes.
    Overview(&'p ModeOverview<'a>),
}

impl Picture<'_, '_> {
    fn check(&self) -> Result<()> {
        match self {
            Picture::Frf(p) => {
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
            Picture::Mac(p) => {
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
            Picture::Mode(v) => v.validate(),
            Picture::Overview(o) => {
                if o.views.is_empty() || o.columns == 0 {
                    return Err(Error::Input(format!(
                        "mode overview `{}` has no modes or no columns",
                        o.title
                    )));
                }
                o.views.iter().try_for_each(ModeShapeView::validate)
            }
        }
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        root.fill(&WHITE)?;
        match self {
            Picture::Frf(p) => draw_frf(root, p),
            Picture::Mac(p) => draw_mac(root, p),
            Picture::Mode(v) => draw_mode_sheet(root, v),
            Picture::Overview(o) => draw_overview(root, o),
        }
    }

    /// The picture as an SVG document.
    pub fn svg(&self, size: (u32, u32)) -> Result<String> {
        render_svg(self, size)
    }

    /// The picture as 8-bit RGB pixels, row by row (`3 w h` bytes).
    pub fn rgb(&self, size: (u32, u32)) -> Result<Vec<u8>> {
        render_rgb(self, size)
    }

    /// The picture as a PNG file's bytes.
    pub fn png(&self, size: (u32, u32)) -> Result<Vec<u8>> {
        encode_png(&self.rgb(size)?, size)
    }

    /// Writes the picture to `path` (`.svg` or `.png`), atomically.
    pub fn save(&self, path: &Path, size: (u32, u32)) -> Result<()> {
        save_drawable(self, path, size)
    }
}

impl Drawable for Picture<'_, '_> {
    fn check_drawable(&self) -> Result<()> {
        self.check()
    }
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
        self.draw(root)
    }
}

/// A picture that checks its data and draws itself on any plotters backend: the one rendering
/// path of [`Picture`], the Campbell diagram and the study plots (SVG, RGB, PNG, files).
pub(crate) trait Drawable {
    /// Refuses data that cannot be drawn (empty, not finite), before any drawing.
    fn check_drawable(&self) -> Result<()>;
    /// Draws the whole picture on `root`.
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// `d` as an SVG document of `size` pixels.
pub(crate) fn render_svg(d: &impl Drawable, size: (u32, u32)) -> Result<String> {
    ensure_font()?;
    d.check_drawable()?;
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, size).into_drawing_area();
        d.draw_on(&root).map_err(|e| draw_error("<svg>", e))?;
        root.present().map_err(|e| draw_error("<svg>", e))?;
    }
    Ok(s)
}

/// `d` as 8-bit RGB pixels, row by row (`3 w h` bytes).
pub(crate) fn render_rgb(d: &impl Drawable, size: (u32, u32)) -> Result<Vec<u8>> {
    ensure_font()?;
    d.check_drawable()?;
    let mut buf = vec![255u8; 3 * size.0 as usize * size.1 as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
        d.draw_on(&root).map_err(|e| draw_error("<bitmap>", e))?;
        root.present().map_err(|e| draw_error("<bitmap>", e))?;
    }
    Ok(buf)
}

/// Writes `d` to `path` (`.svg` or `.png` by its extension), atomically.
pub(crate) fn save_drawable(d: &impl Drawable, path: &Path, size: (u32, u32)) -> Result<()> {
    let bytes = match ImageFormat::from_path(path)? {
        ImageFormat::Svg => render_svg(d, size)?.into_bytes(),
        ImageFormat::Png => encode_png(&render_rgb(d, size)?, size)?,
    };
    write_atomic(path, &bytes)
}

/// 8-bit RGB pixels (`3 w h` bytes, row by row) as a PNG file's bytes.
pub(crate) fn encode_png(rgb: &[u8], size: (u32, u32)) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, size.0, size.1);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_compression(png::Compression::Best);
        enc.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
        let mut w = enc.write_header().map_err(|e| draw_error("<png>", e))?;
        w.write_image_data(rgb)
            .map_err(|e| draw_error("<png>", e))?;
    }
    Ok(out)
}

pub(crate) fn draw_error(what: &str, e: impl std::fmt::Display) -> Error {
    Error::Output {
        path: what.into(),
        message: format!("drawing failed: {e}"),
    }
}

/// Tick label: the shortest decimal of the value rounded to 1e-6 (`300`, `0.5`, never `-0`).
pub(crate) fn tick(v: &f64) -> String {
    format!("{}", (v * 1e6).round() / 1e6 + 0.0)
}

pub(crate) fn rgb(c: Rgb) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

pub(crate) fn font(size: f64) -> TextStyle<'static> {
    TextStyle::from((FONT, size).into_font())
}

fn norm(u: Vec3) -> f64 {
    (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt()
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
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
    (0..3)
        .map(|c| hi[c] - lo[c])
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE)
}

// ---------------------------------------------------------------------------------------------
// FRF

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

fn draw_frf<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, p: &FrfPlot) -> DrawResult<DB> {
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

// ---------------------------------------------------------------------------------------------
// MAC

pub(crate) fn centered(size: f64) -> TextStyle<'static> {
    font(size).pos(Pos::new(HPos::Center, VPos::Center))
}

fn draw_mac<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, p: &MacPlot) -> DrawResult<DB> {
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

// ---------------------------------------------------------------------------------------------
// mode shapes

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

fn quads(mesh: &PostMesh) -> impl Iterator<Item = [usize; 4]> + '_ {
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
fn draw_3d<DB: DrawingBackend>(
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

/// The angle (rad) of the node of the ring part with the largest radial displacement (or, if
/// the mode has no radial motion, the largest displacement).
fn angle_of_extreme(v: &ModeShapeView) -> f64 {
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
fn cross_section(v: &ModeShapeView, theta: f64) -> Vec<[(f64, f64, f64, f64); 2]> {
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

fn draw_mode_sheet<DB: DrawingBackend>(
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

fn draw_overview<DB: DrawingBackend>(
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

#[cfg(test)]
mod tests {
    //! Pictures of synthetic data whose appearance is known: ring modes with the analytical
    //! radial field `u_r = cos(n theta) * (a = 0: 1, a = 1: 2y/b)` and the 2-DOF receptance.
    use super::*;
    use crate::mesh::ring::{ring_mesh, RingMeshParams};
    use crate::mesh::ShellMaterial;
    use faer::c64;

    pub(crate) fn test_ring() -> PostMesh {
        let p = RingMeshParams {
            radius: 0.30895,
            width: 0.185,
            thickness: 0.0141,
            circumferential_elements: 72,
            axial_elements: 8,
            material: ShellMaterial {
                youngs_modulus: 4.5e8,
                poisson_ratio: 0.45,
                density: 1452.0,
            },
        };
        PostMesh::from_shell_mesh("ring", &ring_mesh(&p))
    }

    pub(crate) fn ring_mode(mesh: &PostMesh, n: usize, a: usize) -> Vec<Vec3> {
        mesh.points
            .iter()
            .map(|p| {
                let t = geometry::theta_of(p);
                let across = if a == 0 { 1.0 } else { 2.0 * p[1] / 0.185 };
                let ur = (n as f64 * t).cos() * across;
                let e = geometry::radial(t);
                [ur * e[0], ur * e[1], ur * e[2]]
            })
            .collect()
    }

    fn view(mesh: &PostMesh, n: usize, a: usize) -> ModeShapeView<'_> {
        ModeShapeView {
            mesh,
            displacement: ring_mode(mesh, n, a),
            label: format!("({n},{a})"),
            frequency_hz: 100.0 + 10.0 * n as f64,
            scale: None,
            ring_part: None,
        }
    }

    #[test]
    fn circumferential_pattern_shows_n_waves_and_a_as_edge_phase() {
        let mesh = test_ring();
        for (n, a) in [(2, 0), (3, 0), (4, 1)] {
            let v = view(&mesh, n, a);
            let st = circumferential_pattern(&v);
            assert_eq!(st.len(), 9);
            let first = &st[0];
            // 2n sign changes around the closed circumference
            let vals: Vec<f64> = first.points.iter().map(|p| p.1).collect();
            let changes = (0..vals.len())
                .filter(|&k| vals[k] * vals[(k + 1) % vals.len()] < 0.0)
                .count();
            assert_eq!(changes, 2 * n, "({n},{a})");
            let last = &st[8];
            let same_sign = first
                .points
                .iter()
                .zip(&last.points)
                .all(|(p, q)| p.1 * q.1 >= 0.0);
            assert_eq!(same_sign, a == 0, "edges in phase iff a = 0");
        }
    }

    #[test]
    fn cross_section_is_at_an_extreme_and_spans_the_width() {
        let mesh = test_ring();
        let v = view(&mesh, 3, 1);
        let theta = angle_of_extreme(&v);
        // extremes of cos(3 theta) at multiples of 60 deg
        let k = theta.to_degrees() / 60.0;
        assert!(
            (k - k.round()).abs() < 1e-9,
            "theta = {}",
            theta.to_degrees()
        );
        let segs = cross_section(&v, theta);
        assert_eq!(segs.len(), 8, "one segment per axial element");
        let ymin = segs
            .iter()
            .flatten()
            .map(|s| s.0)
            .fold(f64::INFINITY, f64::min);
        assert!((ymin + 0.0925).abs() < 1e-12);
        // (3,1): the edges move in opposite radial directions
        let edge = |y: f64| {
            segs.iter()
                .flatten()
                .find(|s| (s.0 - y).abs() < 1e-12)
                .unwrap()
                .3
        };
        assert!(edge(-0.0925) * edge(0.0925) < 0.0);
    }

    fn frf_plot() -> FrfPlot {
        let f: Vec<f64> = (0..=600).map(|k| 0.5 * k as f64).collect();
        let h: Vec<c64> = f
            .iter()
            .map(|&x| crate::post::uff::tests::two_dof_receptance(x))
            .collect();
        let measured: Vec<c64> = h.iter().map(|z| z * 1.1).collect();
        FrfPlot {
            title: "Point receptance, 2-DOF chain".into(),
            quantity: "Receptance".into(),
            units: "m/N".into(),
            scale: MagnitudeScale::Decibel,
            frequency_range: Some((0.0, 300.0)),
            curves: vec![
                FrfCurve::measured("measured", &f, &measured),
                FrfCurve::calculated("calculated", &f, &h),
            ],
        }
    }

    fn count_near(rgb: &[u8], c: Rgb, tol: i32) -> usize {
        rgb.chunks(3)
            .filter(|p| {
                (i32::from(p[0]) - i32::from(c.0)).abs() <= tol
                    && (i32::from(p[1]) - i32::from(c.1)).abs() <= tol
                    && (i32::from(p[2]) - i32::from(c.2)).abs() <= tol
            })
            .count()
    }

    fn decode_png(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
        let dec = png::Decoder::new(bytes);
        let mut reader = dec.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!(info.color_type, png::ColorType::Rgb);
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    #[test]
    fn frf_plot_is_valid_svg_and_png_with_both_curve_colours() {
        let p = frf_plot();
        let svg = Picture::Frf(&p).svg((900, 650)).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<String> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .collect();
        for t in [
            "Frequency (Hz)",
            "Phase (deg)",
            "measured",
            "calculated",
            "Receptance (dB re 1 m/N)",
        ] {
            assert!(
                texts.iter().any(|x| x == t),
                "SVG text `{t}` missing: {texts:?}"
            );
        }
        let png_bytes = Picture::Frf(&p).png((900, 650)).unwrap();
        let (w, h, rgb) = decode_png(&png_bytes);
        assert_eq!((w, h), (900, 650));
        // both curves are drawn in their palette colours, in magnitude and phase
        assert!(
            count_near(&rgb, PALETTE[0], 40) > 2000,
            "measured (blue) curve"
        );
        assert!(
            count_near(&rgb, PALETTE[1], 40) > 1000,
            "calculated (red, dashed) curve"
        );
        // the resonance peaks of the 2-DOF chain sit in the upper half of the magnitude plot:
        // the blue curve reaches the top 20 % of the figure
        let top_blue = (0..h as usize / 5)
            .flat_map(|y| (0..w as usize).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let k = 3 * (y * w as usize + x);
                count_near(&rgb[k..k + 3], PALETTE[0], 40) == 1
            })
            .count();
        assert!(top_blue > 10, "peaks reach the top of the magnitude axis");
    }

    #[test]
    fn mac_plot_shows_the_diagonal_of_an_identity() {
        let set: Vec<Vec<f64>> = (2..6)
            .map(|n| {
                (0..72)
                    .map(|k| (n as f64 * k as f64 * 0.0872664626).cos())
                    .collect()
            })
            .collect();
        let m = crate::post::mac::mac_matrix_real(&set, &set).unwrap();
        let labels: Vec<String> = (2..6).map(|n| format!("({n},0)")).collect();
        let p = MacPlot {
            title: "auto-MAC".into(),
            matrix: m,
            row_labels: labels.clone(),
            col_labels: labels,
            row_title: "calculated".into(),
            col_title: "calculated".into(),
        };
        let svg = Picture::Mac(&p).svg((600, 520)).unwrap();
        roxmltree::Document::parse(&svg).unwrap();
        assert!(svg.contains("(4,0)") && svg.contains("1.00") && svg.contains("0.00"));
        let (_, _, rgb) = decode_png(&Picture::Mac(&p).png((600, 520)).unwrap());
        let yellow = Colormap::Viridis.at(1.0);
        let violet = Colormap::Viridis.at(0.0);
        let (ny, nv) = (count_near(&rgb, yellow, 6), count_near(&rgb, violet, 6));
        assert!(
            ny > 1000 && nv > 3 * ny / 2,
            "4 diagonal cells yellow ({ny}), 12 off-diagonal violet ({nv})"
        );
    }

    #[test]
    fn mode_sheet_and_overview_render() {
        let mesh = test_ring();
        let v = view(&mesh, 2, 0);
        let svg = Picture::Mode(&v).svg((1000, 760)).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        assert!(doc
            .descendants()
            .any(|n| n.text().map(str::trim) == Some("Mode (2,0)   120.0 Hz")));
        let (w, h, rgb) = decode_png(&Picture::Mode(&v).png((1000, 760)).unwrap());
        assert_eq!((w, h), (1000, 760));
        // the 3-D view shows both ends of the magnitude colour map: antinodes (red) and the
        // nodal lines of cos(2 theta) (blue)
        let count = |pred: &dyn Fn(i32, i32, i32) -> bool| {
            rgb.chunks(3)
                .filter(|p| pred(i32::from(p[0]), i32::from(p[1]), i32::from(p[2])))
                .count()
        };
        let red = count(&|r, g, b| r > 110 && g < 60 && b < 60);
        let blue = count(&|r, g, b| b > 110 && r < 60 && g < 110);
        assert!(red > 2000 && blue > 500, "red {red}, blue {blue}");
        let views: Vec<_> = [(2, 0), (3, 0), (2, 1), (3, 1)]
            .iter()
            .map(|&(n, a)| view(&mesh, n, a))
            .collect();
        let o = ModeOverview {
            title: "ring modes".into(),
            views,
            columns: 2,
        };
        let (w, h, _) = decode_png(&Picture::Overview(&o).png((800, 700)).unwrap());
        assert_eq!((w, h), (800, 700));
    }

    #[test]
    fn bad_requests_are_input_errors() {
        let mesh = test_ring();
        let mut v = view(&mesh, 2, 0);
        v.displacement.pop();
        assert!(Picture::Mode(&v)
            .svg((400, 300))
            .unwrap_err()
            .is_bad_input());
        assert!(ImageFormat::from_path(Path::new("x.jpg"))
            .unwrap_err()
            .is_bad_input());
        let mut p = frf_plot();
        p.curves.clear();
        assert!(Picture::Frf(&p).png((400, 300)).unwrap_err().is_bad_input());
    }
}
