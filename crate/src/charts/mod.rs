//! Charts drawn with plotters, on whatever backend the caller hands over: the page's canvases
//! (wasm32, [`backend`]) or an SVG document (native, [`svg`], for the CLI's `figures`).
//!
//! One module per chart kind: [`history`] (the paper's Fig. 1–2, one quantity against t),
//! [`phase`] (u1 against du1/dt), [`curve`] (a characteristic against ω, Fig. 3–6) and [`map`]
//! (a characteristic over two parameters). Each draws on a `DrawingArea` of any plotters
//! `DrawingBackend`, so the browser's charts and the handouts are the same code; none of them
//! knows of the web. They only draw: every number they show comes from the engine.
//!
//! The page sizes each canvas in device pixels (CSS size × devicePixelRatio), so the text and
//! line sizes here are given in CSS pixels and scaled by the [`Theme`] to stay readable on a
//! projector and sharp on a high-density screen alike.

mod axis;
#[cfg(target_arch = "wasm32")]
mod backend;
pub mod colormap;
pub mod curve;
#[cfg(not(target_arch = "wasm32"))]
pub mod figure;
pub mod history;
pub mod map;
pub mod phase;
mod simplify;
#[cfg(not(target_arch = "wasm32"))]
pub mod svg;
mod theme;

pub use axis::Axis;
#[cfg(target_arch = "wasm32")]
pub use backend::{backend, Canvas};
pub use simplify::{finite_runs, simplify, PixelMap, TOLERANCE};
pub use theme::{Theme, ENGAGED, INK, MARKER, OVERLAY, PRIMARY, TARGET};

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::RGBColor;
use plotters_backend::BackendCoord;

/// Why a chart could not be drawn, in words: the backend's failure or input that cannot be
/// drawn (the bindings turn it into a JavaScript error, the CLI into its one-line message).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ChartError(pub String);

/// A drawing area of a backend, in the backend's own pixels.
pub type Area<DB> = DrawingArea<DB, Shift>;

/// A chart of every kind here: x on an [`Axis`], y linear.
pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<Axis, RangedCoordf64>>;

/// Draws the mesh every chart here shares: the axis captions, `labels` ticks per axis, tick
/// labels with as many digits as the axis spans need, and light grid lines.
pub fn draw_mesh<DB: DrawingBackend>(
    cc: &mut Chart<'_, DB>,
    theme: &Theme,
    (x_desc, y_desc): (&str, &str),
    (x_labels, y_labels): (usize, usize),
    (x_span, y_span): (f64, f64),
) -> Result<(), ChartError> {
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
        .map_err(failed)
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
pub fn draw_legend<DB: DrawingBackend>(
    area: &Area<DB>,
    corner: Corner,
    font: &TextStyle,
    entries: &[(&str, RGBColor)],
) -> Result<(), ChartError> {
    const MARGIN: i32 = 10;
    const LEGEND_AREA: i32 = 30;
    let mut text = MultiLineText::<BackendCoord, &str>::new((0, 0), font);
    for (label, _) in entries {
        text.push_line(*label);
    }
    let (w, h) = text.estimate_dimension().map_err(failed)?;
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
        .map_err(failed)?;
    area.draw(&Rectangle::new(corners, RGBColor(180, 180, 180)))
        .map_err(failed)?;
    area.draw(&text).map_err(failed)?;
    let lines = text.compute_line_layout().map_err(failed)?;
    for (((_, y0), (_, y1)), (_, colour)) in lines.into_iter().zip(entries) {
        let (lx, ly) = (x + MARGIN, (y0 + y1) / 2);
        area.draw(&PathElement::new(
            [(lx, ly), (lx + 20, ly)],
            Color::stroke_width(colour, 3),
        ))
        .map_err(failed)?;
    }
    Ok(())
}

/// The size of the box [`draw_note`] draws `lines` on, and the height of one line, in pixels.
pub fn note_size<DB: DrawingBackend>(
    area: &Area<DB>,
    font: &TextStyle,
    lines: &[String],
    pad: i32,
) -> Result<((i32, i32), i32), ChartError> {
    // Measured by the backend (the canvas, or the SVG's width table), in the font the lines
    // are drawn in.
    let (mut w, mut line_h) = (0, 0);
    for line in lines {
        let (lw, lh) = area.estimate_text_size(line, font).map_err(failed)?;
        (w, line_h) = (w.max(lw as i32), line_h.max(lh as i32));
    }
    let size = (w + 2 * pad, line_h * lines.len() as i32 + 2 * pad);
    Ok((size, line_h))
}

/// Draws `lines` of text with their top left at `(x, y)` of `area`, on a translucent white box
/// `pad` pixels larger, so that a marker line or a curve beneath does not strike through them.
pub fn draw_note<DB: DrawingBackend>(
    area: &Area<DB>,
    (x, y): (i32, i32),
    font: &TextStyle,
    lines: &[String],
    pad: i32,
) -> Result<(), ChartError> {
    let ((w, h), line_h) = note_size(area, font, lines, pad)?;
    let corners = [(x, y), (x + w, y + h)];
    area.draw(&Rectangle::new(corners, WHITE.mix(0.8).filled()))
        .map_err(failed)?;
    for (i, line) in lines.iter().enumerate() {
        let at = (x + pad, y + pad + i as i32 * line_h);
        area.draw(&Text::new(line.as_str(), at, font))
            .map_err(failed)?;
    }
    Ok(())
}

/// The first of `captions` (longest first) that fits across `root` with `margin` pixels each
/// side, else the last: a narrow canvas (a small window, a zoomed page) gets a shorter title
/// rather than one cut off at both ends.
pub fn fitting<'t, DB: DrawingBackend>(
    root: &Area<DB>,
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

/// Turns any drawing error into a readable [`ChartError`]. (Not inlined: it is called after
/// every drawing call, and its formatting would be copied to each.)
#[inline(never)]
pub fn failed<E: std::fmt::Display>(e: E) -> ChartError {
    ChartError(format!("drawing failed: {e}"))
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
