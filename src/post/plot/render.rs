//! What every picture shares: the embedded font, the [`Drawable`] trait and its one rendering
//! path (SVG, RGB pixels, PNG, files by extension), the curve palette and the small text and
//! tick helpers of the axes.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::{Error, Result};
use crate::post::colormap::Rgb;
use crate::post::output::write_atomic;

static DEJAVU_SANS: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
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

pub(crate) fn centered(size: f64) -> TextStyle<'static> {
    font(size).pos(Pos::new(HPos::Center, VPos::Center))
}
