//! The charts' theme: their colours, and their sizes in CSS pixels scaled to the target's
//! pixels (`Theme::for_canvas` on wasm32, `Theme::for_svg` natively).

use plotters::prelude::*;
use plotters::style::RGBColor;

/// Colour of the primary series (the penalty model, or whichever model is selected).
pub const PRIMARY: RGBColor = RGBColor(31, 97, 180);
/// Colour of the overlaid ideal-clutch series.
pub const OVERLAY: RGBColor = RGBColor(214, 96, 20);
/// Colour of the shading that marks the intervals in which the coupling is engaged.
pub const ENGAGED: RGBColor = RGBColor(60, 170, 90);
/// Colour of the marker at the current ω and of highlighted parts of a series.
pub const MARKER: RGBColor = RGBColor(200, 30, 60);
/// Colour of axis labels and text.
pub const INK: RGBColor = RGBColor(30, 30, 30);

/// Sizes derived from the target's pixel density, so fonts keep their CSS size: for a canvas
/// `Theme::for_canvas` (wasm32), for an SVG document `Theme::for_svg` (native).
#[derive(Debug, Clone, Copy)]
pub struct Theme {
    /// Device pixels per CSS pixel.
    pub scale: f64,
    /// Whether the canvas is narrow (under 600 CSS pixels), so text is set a little smaller.
    pub compact: bool,
}

impl Theme {
    /// A length of `css` CSS pixels in device pixels.
    pub fn px(&self, css: f64) -> u32 {
        (css * self.scale).round().max(1.0) as u32
    }

    /// A font of `css` CSS pixels (15 % smaller on a narrow canvas).
    ///
    /// The family is given as `FontFamily::SansSerif`, not as the name "sans-serif": plotters
    /// parses a name with `str::to_lowercase`, whose Unicode tables and code add 16 KB to the .wasm.
    pub fn font(&self, css: f64) -> TextStyle<'static> {
        let css = if self.compact { css * 0.85 } else { css };
        (FontFamily::SansSerif, css * self.scale)
            .into_font()
            .color(&INK)
    }
}

/// The colour of a design target: its band on the curves (where the drive meets it), its best
/// frequency, and its line on a map.
pub const TARGET: RGBColor = RGBColor(40, 150, 80);
