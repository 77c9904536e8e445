//! Charts drawn with plotters on HTML canvases that the page hands over.
//!
//! One module per chart kind: [`history`] (the paper's Fig. 1–2, one quantity against t),
//! [`phase`] (u1 against du1/dt) and [`curve`] (a characteristic against ω, Fig. 3–6). They
//! only draw: every number they show comes from the engine through the bindings.
//!
//! The page sizes each canvas in device pixels (CSS size × devicePixelRatio), so the text and
//! line sizes here are scaled by that ratio to stay readable on a projector and sharp on a
//! high-density screen alike.

pub mod curve;
pub mod history;
pub mod phase;

use plotters::prelude::*;
use plotters::style::RGBColor;
use plotters_canvas::CanvasBackend;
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
    /// The theme for a canvas: its pixel width over its CSS width (1 when it is not laid out,
    /// as in tests that draw on a detached canvas).
    pub fn for_canvas(canvas: &HtmlCanvasElement) -> Self {
        let css = canvas.client_width();
        let scale = if css > 0 {
            f64::from(canvas.width()) / f64::from(css)
        } else {
            1.0
        };
        Self {
            scale: scale.clamp(0.5, 4.0),
            compact: css > 0 && css < 600,
        }
    }

    /// A length of `css` CSS pixels in device pixels.
    pub fn px(&self, css: f64) -> u32 {
        (css * self.scale).round().max(1.0) as u32
    }

    /// A font of `css` CSS pixels (15 % smaller on a narrow canvas).
    pub fn font(&self, css: f64) -> TextStyle<'static> {
        let css = if self.compact { css * 0.85 } else { css };
        ("sans-serif", css * self.scale).into_font().color(&INK)
    }
}

/// Turns any drawing error into a readable JavaScript error.
pub fn js_err<E: std::fmt::Display>(e: E) -> JsValue {
    JsValue::from_str(&format!("drawing failed: {e}"))
}

/// Wraps a canvas in a plotters backend.
pub fn backend(canvas: HtmlCanvasElement) -> Result<CanvasBackend, JsValue> {
    CanvasBackend::with_canvas_object(canvas)
        .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))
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

/// Splits the indices of a series into runs of consecutive finite points, so lines break at
/// gaps (NaN) instead of jumping across them.
pub fn finite_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut run = Vec::new();
    for (&a, &b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            run.push((a, b));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// Thins a run of points for drawing: a point is kept once it lies at least 10 device pixels
/// right of the last one kept, or 2 pixels above or below it (and the last point always).
///
/// Why: plotters rounds every point to whole pixels, so a dense, gently sloping curve becomes
/// a staircase of 1-pixel steps. Far-apart kept points are joined by long, antialiased
/// segments instead, while steep parts (peaks, switching) keep every point that moves.
pub fn thin<F: Fn(&(f64, f64)) -> (i32, i32)>(run: Vec<(f64, f64)>, to_px: F) -> Vec<(f64, f64)> {
    let n = run.len();
    let mut out = Vec::with_capacity(n);
    let mut last: Option<(i32, i32)> = None;
    for (i, p) in run.into_iter().enumerate() {
        let px = to_px(&p);
        let keep = match last {
            None => true,
            Some(l) => (px.0 - l.0).abs() >= 10 || (px.1 - l.1).abs() >= 2 || i + 1 == n,
        };
        if keep {
            out.push(p);
            last = Some(px);
        }
    }
    out
}
