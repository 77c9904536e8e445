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

use std::cell::RefCell;
use std::collections::HashMap;

use plotters::coord::combinators::LogCoord;
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::RGBColor;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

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

/// The x axis of every chart here: linear, or logarithmic for the ω axis of a curve when asked.
///
/// Why one type for both: plotters' chart code is generic over the coordinate types, and each
/// x-axis type compiled all of it (the chart builder, the mesh, the series drawing) once more
/// into the .wasm. This delegates every method to plotters' own linear or logarithmic axis, so
/// ticks, labels and pixels are the same as with those.
pub enum Axis {
    /// plotters' linear axis, as for a range `a..b`.
    Linear(RangedCoordf64),
    /// plotters' logarithmic axis, as for `(a..b).log_scale()`.
    Log(LogCoord<f64>),
}

impl Axis {
    /// A linear axis over `range`.
    pub fn linear(range: std::ops::Range<f64>) -> Self {
        Self::Linear(range.into())
    }

    /// A logarithmic axis over `range` (both ends positive).
    pub fn log(range: std::ops::Range<f64>) -> Self {
        Self::Log(range.log_scale().into())
    }
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        match self {
            Self::Linear(a) => a.map(value, limit),
            Self::Log(a) => a.map(value, limit),
        }
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        match self {
            Self::Linear(a) => a.key_points(hint),
            Self::Log(a) => a.key_points(hint),
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        match self {
            Self::Linear(a) => a.range(),
            Self::Log(a) => a.range(),
        }
    }

    fn axis_pixel_range(&self, limit: (i32, i32)) -> std::ops::Range<i32> {
        match self {
            Self::Linear(a) => a.axis_pixel_range(limit),
            Self::Log(a) => a.axis_pixel_range(limit),
        }
    }
}

impl ValueFormatter<f64> for Axis {
    fn format_ext(&self, value: &f64) -> String {
        match self {
            Self::Linear(a) => a.format_ext(value),
            Self::Log(a) => a.format_ext(value),
        }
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

/// Turns any drawing error into a readable JavaScript error.
pub fn js_err<E: std::fmt::Display>(e: E) -> JsValue {
    JsValue::from_str(&format!("drawing failed: {e}"))
}

/// Wraps a canvas in a plotters backend.
pub fn backend(canvas: HtmlCanvasElement) -> Result<Canvas, JsValue> {
    let none = || JsValue::from_str("the canvas has no 2D context");
    let context: CanvasRenderingContext2d = canvas
        .get_context("2d")?
        .ok_or_else(none)?
        .dyn_into()
        .map_err(|_| none())?;
    let inner = CanvasBackend::with_canvas_object(canvas).ok_or_else(none)?;
    Ok(Canvas {
        inner,
        context,
        strokes: None,
    })
}

/// The most text sizes kept by [`Canvas`] before the cache starts afresh.
const TEXT_CACHE_LIMIT: usize = 1024;

/// A measured text: (text, font family, font style, font size's bits).
type TextKey = (String, String, String, u64);

thread_local! {
    /// Sizes of texts already measured, (width, height) in device pixels.
    static TEXT_SIZES: RefCell<HashMap<TextKey, (u32, u32)>> = RefCell::new(HashMap::new());
}

/// The canvas backend of plotters-canvas, with the sizes of texts cached and opaque lines of
/// one style stroked together.
///
/// Why the cache: plotters measures a text (a caption, a legend) by adding a `<span>` to the page and
/// reading its size, which forces the browser to lay out the whole document, and once more on
/// the next change. A chart's captions and labels repeat from one redraw to the next, so each
/// is measured once and then taken from the cache: the same numbers, no layout.
///
/// Why the batching: plotters strokes every grid line, tick and axis on its own (a hundred
/// per chart, each setting the colour and width again), and the browser pays per stroke, both
/// to record it and to rasterise it. Consecutive opaque lines of one colour and width are
/// collected and stroked as one path of several sub-paths, which paints the same pixels
/// (opaque, so overlaps do not darken), in the same order relative to everything else: any
/// other drawing strokes the collected lines first. The rest is the plotters-canvas backend's.
pub struct Canvas {
    inner: CanvasBackend,
    context: CanvasRenderingContext2d,
    /// Lines waiting to be stroked: their colour and width, and the sub-paths.
    strokes: Option<Strokes>,
}

/// Opaque lines of one style, collected to be stroked as one path.
struct Strokes {
    rgb: (u8, u8, u8),
    width: u32,
    paths: Vec<Vec<(f64, f64)>>,
}

type CanvasError = <CanvasBackend as DrawingBackend>::ErrorType;

impl Canvas {
    /// Collects a line of `style` (`false` when it is translucent, which is drawn at once).
    fn collect<S: BackendStyle>(&mut self, style: &S, path: Vec<(f64, f64)>) -> bool {
        let color = style.color();
        if color.alpha < 1.0 || path.len() < 2 {
            return false;
        }
        let (rgb, width) = (color.rgb, style.stroke_width());
        match &mut self.strokes {
            Some(s) if s.rgb == rgb && s.width == width => s.paths.push(path),
            _ => {
                self.stroke();
                self.strokes = Some(Strokes {
                    rgb,
                    width,
                    paths: vec![path],
                });
            }
        }
        true
    }

    /// Strokes the collected lines, as plotters-canvas would have stroked each.
    fn stroke(&mut self) {
        let Some(s) = self.strokes.take() else {
            return;
        };
        let (r, g, b) = s.rgb;
        self.context
            .set_stroke_style_str(&format!("rgba({r},{g},{b},1)"));
        self.context.set_line_width(f64::from(s.width));
        self.context.begin_path();
        for path in &s.paths {
            self.context.move_to(path[0].0, path[0].1);
            for p in &path[1..] {
                self.context.line_to(p.0, p.1);
            }
        }
        self.context.stroke();
    }
}

impl Drop for Canvas {
    fn drop(&mut self) {
        self.stroke();
    }
}

/// A vertical or horizontal line moved by half a pixel, so it covers whole pixels (as
/// plotters-canvas does for its lines).
fn crisp(from: BackendCoord, to: BackendCoord) -> Vec<(f64, f64)> {
    let (mut a, mut b) = (
        (f64::from(from.0), f64::from(from.1)),
        (f64::from(to.0), f64::from(to.1)),
    );
    if a.0 == b.0 {
        a.0 -= 0.5;
        b.0 -= 0.5;
    }
    if a.1 == b.1 {
        a.1 -= 0.5;
        b.1 -= 0.5;
    }
    vec![a, b]
}

impl DrawingBackend for Canvas {
    type ErrorType = CanvasError;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 || self.collect(style, crisp(from, to)) {
            return Ok(());
        }
        self.stroke();
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let path: Vec<(f64, f64)> = path
            .into_iter()
            .map(|(x, y)| (f64::from(x), f64::from(y)))
            .collect();
        if self.collect(style, path.clone()) {
            return Ok(());
        }
        self.stroke();
        self.inner
            .draw_path(path.into_iter().map(|(x, y)| (x as i32, y as i32)), style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.fill_polygon(vert, style)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.draw_text(text, style, pos)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<CanvasError>> {
        let key = (
            text.to_string(),
            style.family().as_str().to_string(),
            style.style().as_str().to_string(),
            style.size().to_bits(),
        );
        if let Some(size) = TEXT_SIZES.with(|c| c.borrow().get(&key).copied()) {
            return Ok(size);
        }
        let size = self.inner.estimate_text_size(text, style)?;
        TEXT_SIZES.with(|c| {
            let mut c = c.borrow_mut();
            if c.len() >= TEXT_CACHE_LIMIT {
                c.clear();
            }
            c.insert(key, size);
        });
        Ok(size)
    }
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

/// How far, in device pixels, a simplified line may stray from the points it stands for: under
/// the width of the thinnest line drawn.
pub const TOLERANCE: f64 = 0.5;

/// Maps data to fractional device pixels over a chart's plotting area, linearly (the x axis
/// logarithmically when asked), for [`simplify`]. plotters itself rounds to whole pixels,
/// which would turn a gentle slope into a staircase before the simplification could see it.
#[derive(Debug, Clone, Copy)]
pub struct PixelMap {
    x: (f64, f64, f64),
    y: (f64, f64, f64),
    log_x: bool,
}

impl PixelMap {
    /// The map of the data ranges `x` and `y` onto the plotting area `area` (device pixels, as
    /// plotters' `get_pixel_range`): x grows to the right, y upwards.
    pub fn new(
        x: (f64, f64),
        y: (f64, f64),
        area: (std::ops::Range<i32>, std::ops::Range<i32>),
        log_x: bool,
    ) -> Self {
        let x = if log_x { (x.0.ln(), x.1.ln()) } else { x };
        let (xr, yr) = area;
        let scale = |(a, b): (f64, f64), from: i32, to: i32| {
            let span = if b != a { b - a } else { 1.0 };
            (a, f64::from(from), f64::from(to - from) / span)
        };
        Self {
            x: scale(x, xr.start, xr.end),
            // Pixel rows grow downwards: the range's low end is at the area's bottom.
            y: scale(y, yr.end, yr.start),
            log_x,
        }
    }

    /// A point in fractional device pixels.
    pub fn px(&self, &(x, y): &(f64, f64)) -> (f64, f64) {
        let x = if self.log_x { x.ln() } else { x };
        (
            self.x.1 + (x - self.x.0) * self.x.2,
            self.y.1 + (y - self.y.0) * self.y.2,
        )
    }
}

/// Simplifies a run of points for drawing, to within `tolerance` device pixels of the line
/// through all of them: first at most one entry and one exit plus the lowest and highest point
/// of each pixel column (in the order they come), then Ramer–Douglas–Peucker.
///
/// Why: a history has about two samples per pixel, and a thick antialiased line costs the
/// browser's rasteriser per segment. Nearly all of those segments lie on a straight line to
/// within a fraction of a pixel, so the simplified run draws the same picture (every peak,
/// every switching kink kept) with a fifth of the segments. Working in fractional pixels
/// (`to_px`, a [`PixelMap`]), it also joins the points of gently sloping parts by long
/// segments, so plotters' rounding to whole pixels does not turn them into 1-pixel staircases.
pub fn simplify<F: Fn(&(f64, f64)) -> (f64, f64)>(
    run: Vec<(f64, f64)>,
    to_px: F,
    tolerance: f64,
) -> Vec<(f64, f64)> {
    if run.len() <= 2 {
        return run;
    }
    let px: Vec<(f64, f64)> = run.iter().map(&to_px).collect();
    let columns = by_column(&px);
    let keep = douglas_peucker(
        &columns.iter().map(|&i| px[i]).collect::<Vec<_>>(),
        tolerance,
    );
    columns
        .iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(&i, _)| run[i])
        .collect()
}

/// Indices of the points to keep of each run of points in one pixel column: the first, the
/// lowest, the highest and the last, in their order (fewer when they coincide).
fn by_column(px: &[(f64, f64)]) -> Vec<usize> {
    let column = |p: &(f64, f64)| p.0.floor();
    let mut out = Vec::with_capacity(px.len().min(4096));
    let mut start = 0;
    while start < px.len() {
        let col = column(&px[start]);
        let mut end = start + 1;
        let (mut lo, mut hi) = (start, start);
        while end < px.len() && column(&px[end]) == col {
            if px[end].1 < px[lo].1 {
                lo = end;
            }
            if px[end].1 > px[hi].1 {
                hi = end;
            }
            end += 1;
        }
        let mut picks = [start, lo, hi, end - 1];
        picks.sort_unstable();
        for (k, &i) in picks.iter().enumerate() {
            if k == 0 || i != picks[k - 1] {
                out.push(i);
            }
        }
        start = end;
    }
    out
}

/// Ramer–Douglas–Peucker: which points to keep so that no dropped point lies farther than
/// `tolerance` from the segment between its kept neighbours. The ends are always kept.
fn douglas_peucker(px: &[(f64, f64)], tolerance: f64) -> Vec<bool> {
    let n = px.len();
    let mut keep = vec![false; n];
    if n == 0 {
        return keep;
    }
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0, n - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (x1, y1) = px[a];
        let (dx, dy) = (px[b].0 - x1, px[b].1 - y1);
        let length = dx.hypot(dy);
        let (mut worst, mut at) = (0.0, a);
        for (i, p) in px.iter().enumerate().take(b).skip(a + 1) {
            let (ex, ey) = (p.0 - x1, p.1 - y1);
            let d = if length > 0.0 {
                (dy * ex - dx * ey).abs() / length
            } else {
                ex.hypot(ey)
            };
            if d > worst {
                worst = d;
                at = i;
            }
        }
        if worst > tolerance {
            keep[at] = true;
            stack.push((a, at));
            stack.push((at, b));
        }
    }
    keep
}
