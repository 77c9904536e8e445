//! SVG documents for the handouts (native only): plotters' SVG backend, with texts set at the
//! size the page's canvas sets them and measured by a table of advance widths.
//!
//! Why a table: an SVG file holds its texts as text, which the viewer sets in a font of its
//! own, so no measure made here can be exact. plotters' native fallback (without its `ttf` or
//! `ab_glyph` features, which need system fonts or a font file) counts UTF-8 bytes at 0.45 em
//! each, which makes "ω" or "—" two or three characters wide, and gives a line height of
//! 0.8 em, less than any font's. The table holds the advance widths of Helvetica (which Arial
//! and Liberation Sans share), the fonts the SVG asks for first, so the captions chosen to fit,
//! the notes' boxes and the legend's are laid out for the font the reader most likely sees.

use plotters::backend::SVGBackend;
use plotters::prelude::*;
use plotters_backend::text_anchor::Pos;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontFamily,
    FontStyle, FontTransform,
};

use super::{failed, Area, ChartError, Theme};

/// The fonts the SVG's texts ask for, in order: Helvetica's metrics, which the width table
/// holds, are also Arial's and Liberation Sans' (the usual "Arial" on Linux); a viewer with
/// none of them takes its own sans-serif.
pub const FONT_FAMILY: &str = "Helvetica, Arial, Liberation Sans, sans-serif";

/// SVG units per CSS pixel. plotters places every point on a whole unit, which on a printed
/// handout, a pixel being a quarter of a millimetre, shows as steps along a gentle slope; at two
/// units a pixel the curves are placed to half a pixel, and line widths stay whole.
pub const UNITS_PER_PIXEL: u32 = 2;

/// A line's height over the font size: ascent plus descent, as the canvas measures it.
const LINE_HEIGHT: f64 = 1.15;

/// plotters-svg writes `font-size` as the style's size over 1.24 (plotters' own convention),
/// while plotters-canvas sets the size itself; texts are scaled by this factor on the way in
/// so that a handout's text is as large, relative to its charts, as the page's.
const SVG_FONT_SHRINK: f64 = 1.24;

impl Theme {
    /// The theme of an SVG document: [`UNITS_PER_PIXEL`] SVG units per CSS pixel, text at full
    /// size (a handout is a page, not a narrow window).
    pub fn for_svg() -> Self {
        Self {
            scale: f64::from(UNITS_PER_PIXEL),
            compact: false,
        }
    }
}

/// plotters' SVG backend, with texts sized and measured as described in the module comment.
pub struct Svg<'a> {
    inner: SVGBackend<'a>,
}

impl<'a> Svg<'a> {
    /// An SVG document of `size` pixels written into `buffer` when presented.
    pub fn new(buffer: &'a mut String, size: (u32, u32)) -> Self {
        Self {
            inner: SVGBackend::with_string(buffer, size),
        }
    }
}

/// Draws an SVG document of `size` CSS pixels with `draw` (on an area of [`UNITS_PER_PIXEL`]
/// units a pixel, with the theme for it) and returns its text.
pub fn document(
    size: (u32, u32),
    draw: impl FnOnce(&Area<Svg>, &Theme) -> Result<(), ChartError>,
) -> Result<String, ChartError> {
    let units = (size.0 * UNITS_PER_PIXEL, size.1 * UNITS_PER_PIXEL);
    let mut text = String::new();
    {
        let root = Svg::new(&mut text, units).into_drawing_area();
        draw(&root, &Theme::for_svg())?;
        root.present().map_err(failed)?;
    }
    // plotters-svg makes the document as large as its drawing; it is `size` large, the
    // viewBox keeps the finer units.
    let drawn = format!("<svg width=\"{}\" height=\"{}\"", units.0, units.1);
    let shown = format!("<svg width=\"{}\" height=\"{}\"", size.0, size.1);
    Ok(text.replacen(&drawn, &shown, 1))
}

/// The advance width of `c` in thousandths of an em: Helvetica's for ASCII (its AFM file), the
/// Greek letters and symbols the charts use as Arial sets them, and 0.6 em (1 em for East
/// Asian scripts) for anything else.
pub fn advance(c: char) -> u32 {
    const ASCII: [u16; 95] = [
        278, 278, 355, 556, 556, 889, 667, 191, 333, 333, 389, 584, 278, 333, 278,
        278, // ' '../
        556, 556, 556, 556, 556, 556, 556, 556, 556, 556, 278, 278, 584, 584, 584,
        556, // 0..?
        1015, 667, 667, 722, 722, 667, 611, 778, 722, 278, 500, 667, 556, 833, 722,
        778, // @..O
        667, 778, 722, 667, 611, 722, 667, 944, 667, 667, 611, 278, 278, 278, 469,
        556, // P.._
        333, 556, 556, 500, 556, 556, 278, 556, 556, 222, 222, 500, 222, 833, 556,
        556, // `..o
        556, 556, 333, 500, 278, 556, 500, 722, 500, 500, 500, 334, 260, 334, 584, // p..~
    ];
    match c {
        ' '..='~' => u32::from(ASCII[c as usize - 32]),
        'η' | 'μ' | '–' => 556,
        'ω' => 781,
        'λ' | 'ν' => 500,
        'π' | 'σ' | 'τ' => 600,
        '—' | '…' => 1000,
        '−' | '×' | '≈' | '≤' | '≥' | '±' => 584,
        '·' | '’' | '‘' => 278,
        '°' => 400,
        c if c >= '\u{2E80}' => 1000,
        _ => 600,
    }
}

/// The size of `text` in pixels, set at `size` pixels: its advance width and a line's height.
pub fn text_size(text: &str, size: f64) -> (u32, u32) {
    let em: u32 = text.chars().map(advance).sum();
    (
        (f64::from(em) * size / 1000.0).ceil() as u32,
        (LINE_HEIGHT * size).ceil() as u32,
    )
}

/// A text style as plotters-svg should write it: the size scaled so that the SVG's
/// `font-size` is the style's size, the family the list of [`FONT_FAMILY`].
struct AsOnCanvas<'s, S>(&'s S);

impl<S: BackendTextStyle> BackendTextStyle for AsOnCanvas<'_, S> {
    type FontError = S::FontError;

    fn color(&self) -> BackendColor {
        self.0.color()
    }

    fn size(&self) -> f64 {
        // Divided back by plotters-svg, some sizes come out with a last-digit residue
        // (font-size="15.000000000000002"), which every viewer reads as 15.
        self.0.size() * SVG_FONT_SHRINK
    }

    fn transform(&self) -> FontTransform {
        self.0.transform()
    }

    fn style(&self) -> FontStyle {
        self.0.style()
    }

    fn anchor(&self) -> Pos {
        self.0.anchor()
    }

    fn family(&self) -> FontFamily<'_> {
        FontFamily::Name(FONT_FAMILY)
    }

    fn layout_box(&self, text: &str) -> Result<((i32, i32), (i32, i32)), Self::FontError> {
        self.0.layout_box(text)
    }

    fn draw<E, F: FnMut(i32, i32, BackendColor) -> Result<(), E>>(
        &self,
        text: &str,
        pos: BackendCoord,
        draw: F,
    ) -> Result<Result<(), E>, Self::FontError> {
        self.0.draw(text, pos, draw)
    }
}

type SvgError = <SVGBackend<'static> as DrawingBackend>::ErrorType;

impl DrawingBackend for Svg<'_> {
    type ErrorType = SvgError;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.fill_polygon(vert, style)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<SvgError>> {
        self.inner.draw_text(text, &AsOnCanvas(style), pos)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<SvgError>> {
        Ok(text_size(text, style.size()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_follow_the_table_and_count_characters_not_bytes() {
        assert_eq!(advance('0'), 556);
        assert_eq!(advance('W'), 944);
        assert_eq!(advance('~'), 584);
        // "ω" is one character (two UTF-8 bytes): one advance.
        assert_eq!(text_size("ω", 10.0).0, 8);
        assert_eq!(text_size("u1 — x", 20.0), (64, 23));
    }

    #[test]
    fn a_document_is_an_svg_with_its_size_and_texts_at_the_canvas_size() {
        let svg = document((300, 200), |root, theme| {
            root.fill(&WHITE).map_err(failed)?;
            root.draw(&Text::new("η < 1", (10, 10), theme.font(20.0)))
                .map_err(failed)
        })
        .unwrap();
        assert!(
            svg.starts_with("<svg width=\"300\" height=\"200\" viewBox=\"0 0 600 400\""),
            "{svg}"
        );
        // 20 CSS pixels, in units of half a pixel.
        assert!(svg.contains("font-size=\"40\""), "{svg}");
        assert!(svg.contains("η &lt; 1"), "{svg}");
        assert!(svg.contains("Helvetica, Arial"), "{svg}");
        assert!(svg.trim_end().ends_with("</svg>"));
    }
}
