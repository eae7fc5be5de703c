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
//!
//! One file per plot kind: `frf.rs` ([`FrfPlot`]), `mac_map.rs` ([`MacPlot`]), `mode_view.rs`
//! ([`ModeShapeView`] and the 3-D view), `mode_sheet.rs` (the one-mode sheet and
//! [`ModeOverview`]); `render.rs` holds what they share (the font, the [`Drawable`] rendering
//! path, the palette, the axis helpers). The study plots and the Campbell diagram draw through
//! the same path from `post::plot_study` and `post::plot_campbell`.

mod frf;
mod mac_map;
mod mode_sheet;
mod mode_view;
mod render;
#[cfg(test)]
mod tests;

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

pub use frf::{FrfCurve, FrfPlot, LineStyle, MagnitudeScale};
pub use mac_map::MacPlot;
pub use mode_sheet::{circumferential_pattern, ModeOverview, Station};
pub use mode_view::ModeShapeView;
pub(crate) use render::{
    centered, font, render_svg, rgb, save_drawable, tick, DrawResult, Drawable,
};
pub use render::{ImageFormat, PALETTE};

use crate::error::Result;
use frf::draw_frf;
use mac_map::draw_mac;
use mode_sheet::{draw_mode_sheet, draw_overview};
use render::{encode_png, render_rgb};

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
            Picture::Frf(p) => p.check(),
            Picture::Mac(p) => p.check(),
            Picture::Mode(v) => v.validate(),
            Picture::Overview(o) => o.validate(),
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
