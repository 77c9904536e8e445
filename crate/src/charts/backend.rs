//! The drawing backend of the page (wasm32 only, the one chart file that knows of the web):
//! plotters-canvas, with texts measured by the canvas (and cached), lines batched and bitmaps
//! put as one image; and the [`Theme`] of a canvas.

use std::cell::RefCell;
use std::collections::HashMap;

use plotters::prelude::*;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};
use plotters_canvas::CanvasBackend;
use wasm_bindgen::{Clamped, JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, ImageData};

use super::Theme;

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
/// Why the text sizes: plotters measures a text (a caption, a legend) by adding a `<span>` to
/// the page and reading its size, which forces the browser to lay out the whole document, and
/// wraps the text where it is wider than the window allows (so a long caption measured small
/// and was then cut off at both ends). Here the canvas measures it (`measureText`), in the font
/// it is drawn in; and as a chart's captions and labels repeat from one redraw to the next,
/// each is measured once and then taken from a cache.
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

type InnerError = <CanvasBackend as DrawingBackend>::ErrorType;

/// A failure of the canvas: plotters-canvas's, or of an image put on it, in words.
#[derive(Debug)]
pub struct CanvasError(String);

impl std::fmt::Display for CanvasError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CanvasError {}

/// plotters-canvas's error as this backend's: its own type cannot be made outside its crate,
/// and [`Canvas::blit_bitmap`] needs to report the canvas' refusals too. (Not inlined: it
/// follows every drawing call.)
#[inline(never)]
fn relabel(e: DrawingErrorKind<InnerError>) -> DrawingErrorKind<CanvasError> {
    match e {
        DrawingErrorKind::DrawingError(e) => {
            DrawingErrorKind::DrawingError(CanvasError(e.to_string()))
        }
        DrawingErrorKind::FontError(e) => DrawingErrorKind::FontError(e),
    }
}

/// A refusal of the canvas (a JavaScript exception) as this backend's error.
fn refused(e: JsValue) -> DrawingErrorKind<CanvasError> {
    let text = e.as_string().unwrap_or_else(|| format!("{e:?}"));
    DrawingErrorKind::DrawingError(CanvasError(text))
}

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

    /// The size of `text` in device pixels as the canvas draws it: its advance width, and the
    /// font's ascent plus descent (the line box of a "normal" line height, as plotters' own
    /// measure gives).
    fn measure<S: BackendTextStyle>(&self, text: &str, style: &S) -> (u32, u32) {
        let font = format!(
            "{} {}px {}",
            style.style().as_str(),
            style.size(),
            style.family().as_str()
        );
        let before = self.context.font();
        self.context.set_font(&font);
        let metrics = self.context.measure_text(text).ok();
        self.context.set_font(&before);
        match metrics {
            Some(m) => (
                m.width().ceil() as u32,
                (m.font_bounding_box_ascent() + m.font_bounding_box_descent()).ceil() as u32,
            ),
            // measureText fails only on a detached context; a rough size still lays out.
            None => (
                (0.6 * style.size() * text.chars().count() as f64) as u32,
                (1.2 * style.size()) as u32,
            ),
        }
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
        self.inner.ensure_prepared().map_err(relabel)
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.present().map_err(relabel)
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.draw_pixel(point, color).map_err(relabel)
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
        self.inner.draw_line(from, to, style).map_err(relabel)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner
            .draw_rect(upper_left, bottom_right, style, fill)
            .map_err(relabel)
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
            .map_err(relabel)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner
            .draw_circle(center, radius, style, fill)
            .map_err(relabel)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.fill_polygon(vert, style).map_err(relabel)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        self.inner.draw_text(text, style, pos).map_err(relabel)
    }

    /// Puts an RGB bitmap (plotters' format) on the canvas as one image, where plotters would
    /// draw it pixel by pixel: a design map's cells are a few hundred thousand pixels.
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (w, h): (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.stroke();
        let pixels = (w as usize) * (h as usize);
        if pixels == 0 {
            return Ok(());
        }
        let mut rgba = Vec::with_capacity(pixels * 4);
        for p in src.chunks_exact(3).take(pixels) {
            rgba.extend_from_slice(&[p[0], p[1], p[2], 255]);
        }
        let image =
            ImageData::new_with_u8_clamped_array_and_sh(Clamped(&rgba), w, h).map_err(refused)?;
        self.context
            .put_image_data(&image, f64::from(pos.0), f64::from(pos.1))
            .map_err(refused)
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
        let size = self.measure(text, style);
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
