//! Charts drawn with plotters on HTML canvases that the page hands over.
//!
//! One module per chart kind: [`history`] (the paper's Fig. 1–2, one quantity against t),
//! [`phase`] (u1 against du1/dt) and [`curve`] (a characteristic against ω, Fig. 3–6). They
//! only draw: every number they show comes from the engine through the bindings.
//!
//! The page sizes each canvas in device pixels (CSS size × devicePixelRatio), so the text and
//! line sizes here are scaled by that ratio to stay readable on a projector and sharp on a
//! high-density screen alike.

mod axis;
mod backend;
pub mod colormap;
pub mod curve;
pub mod history;
pub mod map;
pub mod phase;
mod simplify;

pub use axis::Axis;
pub use backend::{backend, Canvas};
pub use simplify::{finite_runs, simplify, PixelMap, TOLERANCE};

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::RGBColor;
use plotters_backend::BackendCoord;
use wasm_bindgen::JsValue;
use web_sys::HtmlCanvasElement;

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

/// Sizes derived from the canvas' pixel density, so fonts keep their CSS size.
#[derive(Debug, Clone, Copy)]
pub struct Theme {
    /// Device pixels per CSS pixel.
    pub scale: f64,
    /// Whether the canvas is narrow (under 600 CSS pixels), so text is set a little smaller.
    pub compact: bool,
}

impl Theme {
    /// The theme for a canvas: the window's devicePixelRatio, which the page multiplies the CSS
    /// size by to size the pixel buffer (1 for a canvas not in a document, as in tests that draw
    /// on a detached canvas).
    ///
    /// Why not the pixel width over `clientWidth`: reading the layout in the middle of a frame
    /// forces the browser to recompute the styles and layout of the whole page then and there,
    /// after every change the frame made so far.
    pub fn for_canvas(canvas: &HtmlCanvasElement) -> Self {
        let ratio = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
        let scale = if canvas.is_connected() && ratio > 0.0 {
            ratio
        } else {
            1.0
        };
        let css = f64::from(canvas.width()) / scale;
        Self {
            scale: scale.clamp(0.5, 4.0),
            compact: canvas.is_connected() && css < 600.0,
        }
    }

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

/// A chart of every kind here: x on an [`Axis`], y linear.
pub type Chart<'a> = ChartContext<'a, Canvas, Cartesian2d<Axis, RangedCoordf64>>;

/// Draws the mesh every chart here shares: the axis captions, `labels` ticks per axis, tick
/// labels with as many digits as the axis spans need, and light grid lines.
pub fn draw_mesh(
    cc: &mut Chart<'_>,
    theme: &Theme,
    (x_desc, y_desc): (&str, &str),
    (x_labels, y_labels): (usize, usize),
    (x_span, y_span): (f64, f64),
) -> Result<(), JsValue> {
    cc.configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(theme.font(14.0))
        .axis_desc_style(theme.font(15.0))
        .x_labels(x_labels)
        .y_labels(y_labels)
        .x_label_formatter(&|v| tick_in(*v, x_span))
        .y_label_formatter(&|v| tick_in(*v, y_span))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(js_err)
}

/// Where a legend sits in the plotting area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Corner {
    /// The upper right corner.
    UpperRight,
    /// The lower right corner.
    LowerRight,
}

/// Draws a legend box in a corner of `area` (a chart's plotting area): one line of `font` per
/// entry, each after a short line of its colour, on a translucent white box with a grey border.
///
/// The layout is plotters' own series-label layout (`configure_series_labels` with a 10-pixel
/// margin and a 30-pixel legend area, the box 5 pixels from the edges), so the legend looks the
/// same. It is drawn here because plotters' version builds a default font from the name
/// "sans-serif" on every call, which pulls in `str::to_lowercase` and its Unicode tables (16 KB)
/// into the .wasm, and is compiled once per coordinate type.
pub fn draw_legend(
    area: &DrawingArea<Canvas, plotters::coord::Shift>,
    corner: Corner,
    font: &TextStyle,
    entries: &[(&str, RGBColor)],
) -> Result<(), JsValue> {
    const MARGIN: i32 = 10;
    const LEGEND_AREA: i32 = 30;
    let mut text = MultiLineText::<BackendCoord, &str>::new((0, 0), font);
    for (label, _) in entries {
        text.push_line(*label);
    }
    let (w, h) = text.estimate_dimension().map_err(js_err)?;
    let (w, h) = (w + LEGEND_AREA + 2 * MARGIN, h + 2 * MARGIN);
    let (area_w, area_h) = area.dim_in_pixel();
    let x = area_w as i32 - w - 5;
    let y = match corner {
        Corner::UpperRight => 5,
        Corner::LowerRight => area_h as i32 - h - 5,
    };
    text.relocate((x + LEGEND_AREA + MARGIN, y + MARGIN));
    let corners = [(x, y), (x + w, y + h)];
    area.draw(&Rectangle::new(corners, WHITE.mix(0.85).filled()))
        .map_err(js_err)?;
    area.draw(&Rectangle::new(corners, RGBColor(180, 180, 180)))
        .map_err(js_err)?;
    area.draw(&text).map_err(js_err)?;
    let lines = text.compute_line_layout().map_err(js_err)?;
    for (((_, y0), (_, y1)), (_, colour)) in lines.into_iter().zip(entries) {
        let (lx, ly) = (x + MARGIN, (y0 + y1) / 2);
        area.draw(&PathElement::new(
            [(lx, ly), (lx + 20, ly)],
            Color::stroke_width(colour, 3),
        ))
        .map_err(js_err)?;
    }
    Ok(())
}

/// Draws `lines` of text with their top left at `(x, y)` of `area`, on a translucent white box
/// `pad` pixels larger, so that a marker line or a curve beneath does not strike through them.
pub fn draw_note(
    area: &DrawingArea<Canvas, plotters::coord::Shift>,
    (x, y): (i32, i32),
    font: &TextStyle,
    lines: &[String],
    pad: i32,
) -> Result<(), JsValue> {
    // Measured by the backend (the canvas), in the font the lines are drawn in.
    let mut sizes = Vec::with_capacity(lines.len());
    for line in lines {
        sizes.push(area.estimate_text_size(line, font).map_err(js_err)?);
    }
    let w = sizes.iter().map(|s| s.0).max().unwrap_or(0) as i32;
    let line_h = sizes.iter().map(|s| s.1).max().unwrap_or(0) as i32;
    let corners = [
        (x, y),
        (x + w + 2 * pad, y + line_h * lines.len() as i32 + 2 * pad),
    ];
    area.draw(&Rectangle::new(corners, WHITE.mix(0.8).filled()))
        .map_err(js_err)?;
    for (i, line) in lines.iter().enumerate() {
        let at = (x + pad, y + pad + i as i32 * line_h);
        area.draw(&Text::new(line.as_str(), at, font))
            .map_err(js_err)?;
    }
    Ok(())
}

/// The first of `captions` (longest first) that fits across `root` with `margin` pixels each
/// side, else the last: a narrow canvas (a small window, a zoomed page) gets a shorter title
/// rather than one cut off at both ends.
pub fn fitting<'t>(
    root: &DrawingArea<Canvas, plotters::coord::Shift>,
    captions: &[&'t str],
    font: &TextStyle,
    margin: u32,
) -> &'t str {
    let room = root.dim_in_pixel().0.saturating_sub(2 * margin);
    let fits = |c: &str| {
        root.estimate_text_size(c, font)
            .is_ok_and(|(w, _)| w <= room)
    };
    captions
        .iter()
        .copied()
        .find(|c| fits(c))
        .or(captions.last().copied())
        .unwrap_or_default()
}

/// A title and its shorter forms: without the parenthesis at its end, then without the
/// description after " — " ("u1 — displacement of mass 1 (the vibrating mass)" → "u1").
pub fn shortened(title: &str) -> [&str; 3] {
    let plain = title.rsplit_once(" (").map_or(title, |(head, _)| head);
    let symbol = plain.split_once(" — ").map_or(plain, |(head, _)| head);
    [title, plain, symbol]
}

/// Turns any drawing error into a readable JavaScript error.
pub fn js_err<E: std::fmt::Display>(e: E) -> JsValue {
    JsValue::from_str(&format!("drawing failed: {e}"))
}

/// The finite (min, max) of values, widened so a flat or empty series still gets an axis, and
/// padded by 6 % so lines do not touch the frame.
pub fn padded_range<I: IntoIterator<Item = f64>>(values: I) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    // A flat series gets a span proportional to its magnitude (or 1 around zero).
    let span = if span > 1e-12 * lo.abs().max(hi.abs()) && span > 0.0 {
        span
    } else {
        lo.abs().max(1e-9)
    };
    (lo - 0.06 * span, hi + 0.06 * span)
}

/// Formats a tick label with about three significant digits and no trailing noise.
pub fn tick(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        format!("{v:.1e}")
    } else {
        let digits = (2 - a.log10().floor() as i32).clamp(0, 6) as usize;
        let s = format!("{v:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    }
}

/// Formats a tick label of an axis spanning `span`: values within rounding noise of zero
/// (such as 5.6e-17 where the ticks step through 0) are shown as 0.
pub fn tick_in(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() {
        "0".into()
    } else {
        tick(v)
    }
}

/// Formats a read-out value with four significant digits.
pub fn value(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{v:.3e}")
    } else {
        let digits = if a == 0.0 {
            0
        } else {
            (3 - a.log10().floor() as i32).clamp(0, 8) as usize
        };
        format!("{v:.digits$}")
    }
}
