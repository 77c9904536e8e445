//! A design map: one characteristic over a grid of two parameters, as colour, with a colour bar,
//! optional contour lines, the current state and the best cell marked.
//!
//! The cells are painted as one image (a cell per block of pixels, put on the canvas at once by
//! the backend's `blit_bitmap`) and the axes, ticks and texts drawn with plotters' drawing
//! primitives over it. The axes are laid out here rather than by plotters' chart builder
//! because a chart with two run-time axes would compile all of plotters' chart code once more
//! into the .wasm.

use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

use super::colormap::Scale;
use super::{
    draw_note, failed, fitting, note_size, tick_in, Area, Axis, ChartError, Theme, INK, TARGET,
};

/// Everything a map shows.
#[derive(Debug, Clone)]
pub struct MapChart<'a> {
    /// The title (the characteristic, in words).
    pub title: &'a str,
    /// The x parameter's values (cell centres) and whether its axis is logarithmic.
    pub x: &'a [f64],
    pub x_log: bool,
    /// The y parameter's values and scale.
    pub y: &'a [f64],
    pub y_log: bool,
    /// The axes' captions.
    pub x_desc: &'a str,
    pub y_desc: &'a str,
    /// The values, row-major: cell (i, j) at j·x.len() + i; NaN where there is none.
    pub values: &'a [f64],
    /// The characteristic's symbol, for the colour bar.
    pub symbol: &'a str,
    /// Whether to draw contour lines at the colour bar's ticks.
    pub contours: bool,
    /// The current state's (x, y), marked with a ring.
    pub current: Option<(f64, f64)>,
    /// The best cell, marked with a diamond, and the words that say where it is.
    pub best: Option<(usize, String)>,
    /// A design target: each cell's speed (row-major, as `values`) and the speed required.
    /// Cells below it are washed out towards white and the line where the speed equals it is
    /// drawn, so that what meets the target stands out whatever the colour shows.
    pub target: Option<(&'a [f64], f64)>,
}

/// How far a cell that misses the design target is washed out towards white (0 … 1).
const MISSED: f64 = 0.7;

/// Where the cells were drawn, in device pixels: hover and clicks map back through it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placed {
    pub left: i32,
    pub top: i32,
    pub right: i32,
    pub bottom: i32,
}

/// The axis over the cells' edges (half a cell beyond the first and last centres).
fn edges(values: &[f64], log: bool) -> Axis {
    let s = |v: f64| if log { crate::math::ln(v) } else { v };
    let (a, b) = (s(values[0]), s(*values.last().unwrap_or(&values[0])));
    let half = if values.len() > 1 {
        0.5 * (b - a) / (values.len() - 1) as f64
    } else {
        0.5 * a.abs().max(1e-3)
    };
    let (lo, hi) = (a - half, b + half);
    if log {
        Axis::log(crate::math::exp(lo)..crate::math::exp(hi))
    } else {
        Axis::linear(lo..hi)
    }
}

/// An RGB image of `size` pixels with its top left at `at`: drawn by the backend in one piece
/// (`blit_bitmap`; on the page's canvas one `putImageData`).
struct Image {
    at: BackendCoord,
    size: (u32, u32),
    rgb: Vec<u8>,
}

impl<'a> PointCollection<'a, BackendCoord> for &'a Image {
    type Point = &'a BackendCoord;
    type IntoIter = std::iter::Once<&'a BackendCoord>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<DB: DrawingBackend> Drawable<DB> for Image {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        match points.next() {
            Some(at) => backend.blit_bitmap(at, self.size, &self.rgb),
            None => Ok(()),
        }
    }
}

/// Draws the map on `root` and returns where its cells are.
pub fn draw<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    chart: &MapChart,
) -> Result<Placed, ChartError> {
    let (nx, ny) = (chart.x.len(), chart.y.len());
    if nx == 0 || ny == 0 || chart.values.len() != nx * ny {
        return Err(ChartError(format!(
            "a map of {nx} × {ny} cells needs {} values, got {}",
            nx * ny,
            chart.values.len()
        )));
    }
    if let Some((speed, _)) = chart.target.filter(|(s, _)| s.len() != nx * ny) {
        return Err(ChartError(format!(
            "a design target on a map of {} cells needs as many speeds, got {}",
            nx * ny,
            speed.len()
        )));
    }
    let (width, height) = root.dim_in_pixel();
    let (width, height) = (width as i32, height as i32);
    root.fill(&WHITE).map_err(failed)?;
    let px = |css: f64| theme.px(css) as i32;
    let place = Placed {
        left: px(72.0),
        top: px(40.0),
        right: width - px(110.0),
        bottom: height - px(52.0),
    };
    if place.right - place.left < 20 || place.bottom - place.top < 20 {
        return Err(ChartError("the canvas is too small for a map".into()));
    }
    let scale = Scale::for_values(chart.values);
    let (w, h) = (place.right - place.left, place.bottom - place.top);

    // The cells, as one image. Each cell's colour is found once and each pixel column's cell
    // once, then every row copied from them: a map is redrawn as its rows come in, and a
    // colour per pixel (half a million on a wide screen) cost the page's main thread several
    // times more.
    let missed = |k: usize| {
        chart
            .target
            .is_some_and(|(speed, v)| speed.get(k).is_some_and(|s| *s < v))
    };
    let colours: Vec<[u8; 3]> = chart
        .values
        .iter()
        .enumerate()
        .map(|(k, &v)| {
            let c = scale.colour(v);
            if !missed(k) {
                return c;
            }
            c.map(|u| (f64::from(u) + MISSED * (255.0 - f64::from(u))).round() as u8)
        })
        .collect();
    let columns: Vec<usize> = (0..w)
        .map(|qx| {
            ((qx as f64 + 0.5) / w as f64 * nx as f64)
                .floor()
                .min(nx as f64 - 1.0) as usize
        })
        .collect();
    let mut pixels = vec![0u8; (w * h * 3) as usize];
    for (py, line) in pixels.chunks_exact_mut((w * 3) as usize).enumerate() {
        let j = ny
            - 1
            - ((py as f64 + 0.5) / h as f64 * ny as f64)
                .floor()
                .min(ny as f64 - 1.0) as usize;
        let row = &colours[j * nx..(j + 1) * nx];
        for (px, &i) in line.chunks_exact_mut(3).zip(&columns) {
            px.copy_from_slice(&row[i]);
        }
    }
    root.draw(&Image {
        at: (place.left, place.top),
        size: (w as u32, h as u32),
        rgb: pixels,
    })
    .map_err(failed)?;

    // The colour bar, likewise.
    let bar = (place.right + px(14.0), place.right + px(30.0));
    let bar_w = bar.1 - bar.0;
    let mut strip = vec![0u8; (bar_w * h * 3) as usize];
    for py in 0..h {
        let v = scale.hi - (py as f64 + 0.5) / h as f64 * (scale.hi - scale.lo);
        let [r, g, b] = scale.colour(v);
        for qx in 0..bar_w {
            let at = ((py * bar_w + qx) * 3) as usize;
            strip[at..at + 3].copy_from_slice(&[r, g, b]);
        }
    }
    root.draw(&Image {
        at: (bar.0, place.top),
        size: (bar_w as u32, h as u32),
        rgb: strip,
    })
    .map_err(failed)?;

    let font = theme.font(13.0);
    let ink = ShapeStyle::from(&INK).stroke_width(theme.px(1.0));
    let frame = [(place.left, place.top), (place.right, place.bottom)];
    root.draw(&Rectangle::new(frame, ink)).map_err(failed)?;
    root.draw(&Rectangle::new(
        [(bar.0, place.top), (bar.1, place.bottom)],
        ink,
    ))
    .map_err(failed)?;

    // Ticks and labels of both axes and of the bar.
    let (x_axis, y_axis) = (edges(chart.x, chart.x_log), edges(chart.y, chart.y_log));
    let x_span = chart.x.last().copied().unwrap_or(0.0) - chart.x[0];
    let y_span = chart.y.last().copied().unwrap_or(0.0) - chart.y[0];
    let tick = px(5.0);
    for v in x_axis.key_points(6usize) {
        let x = x_axis.map(&v, (place.left, place.right));
        root.draw(&PathElement::new(
            [(x, place.bottom), (x, place.bottom + tick)],
            ink,
        ))
        .map_err(failed)?;
        let label = tick_in(v, x_span);
        let (tw, _) = root.estimate_text_size(&label, &font).map_err(failed)?;
        root.draw(&Text::new(
            label,
            (x - tw as i32 / 2, place.bottom + tick + px(3.0)),
            &font,
        ))
        .map_err(failed)?;
    }
    for v in y_axis.key_points(6usize) {
        let y = y_axis.map(&v, (place.bottom, place.top));
        root.draw(&PathElement::new(
            [(place.left - tick, y), (place.left, y)],
            ink,
        ))
        .map_err(failed)?;
        let label = tick_in(v, y_span);
        let (tw, th) = root.estimate_text_size(&label, &font).map_err(failed)?;
        let at = (place.left - tick - px(4.0) - tw as i32, y - th as i32 / 2);
        root.draw(&Text::new(label, at, &font)).map_err(failed)?;
    }
    let bar_axis = Axis::linear(scale.lo..scale.hi);
    let levels = bar_axis.key_points(6usize);
    for v in &levels {
        let y = bar_axis.map(v, (place.bottom, place.top));
        root.draw(&PathElement::new([(bar.1, y), (bar.1 + tick, y)], ink))
            .map_err(failed)?;
        let (_, th) = root.estimate_text_size("0", &font).map_err(failed)?;
        let label = tick_in(*v, scale.hi - scale.lo);
        root.draw(&Text::new(
            label,
            (bar.1 + tick + px(3.0), y - th as i32 / 2),
            &font,
        ))
        .map_err(failed)?;
    }
    let captions = theme.font(14.0);
    let (xw, _) = root
        .estimate_text_size(chart.x_desc, &captions)
        .map_err(failed)?;
    let x_caption = (
        (place.left + place.right - xw as i32) / 2,
        height - px(20.0),
    );
    root.draw(&Text::new(chart.x_desc, x_caption, &captions))
        .map_err(failed)?;
    root.draw(&Text::new(
        chart.y_desc,
        (px(6.0), place.top - px(18.0)),
        &captions,
    ))
    .map_err(failed)?;
    root.draw(&Text::new(
        chart.symbol,
        (bar.0 - px(4.0), place.top - px(18.0)),
        &captions,
    ))
    .map_err(failed)?;
    let title_font = theme.font(16.0);
    let title = fitting(root, &[chart.title], &title_font, theme.px(8.0));
    let (tw, _) = root
        .estimate_text_size(title, &title_font)
        .map_err(failed)?;
    root.draw(&Text::new(
        title,
        ((width - tw as i32) / 2, px(8.0)),
        &title_font,
    ))
    .map_err(failed)?;

    // Where a cell centre, or a point of the parameter plane, falls.
    let at_cell = |i: f64, j: f64| -> (i32, i32) {
        (
            place.left + ((i + 0.5) / nx as f64 * w as f64).round() as i32,
            place.bottom - ((j + 0.5) / ny as f64 * h as f64).round() as i32,
        )
    };
    if chart.contours && nx > 1 && ny > 1 {
        let line = ShapeStyle::from(&RGBColor(40, 40, 40)).stroke_width(theme.px(1.0));
        for level in levels.iter().filter(|l| **l > scale.lo && **l < scale.hi) {
            for ((a, b), (c, d)) in contour(chart.values, nx, ny, *level) {
                root.draw(&PathElement::new([at_cell(a, b), at_cell(c, d)], line))
                    .map_err(failed)?;
            }
        }
    }
    if let Some((speed, v)) = chart.target.filter(|_| nx > 1 && ny > 1) {
        // The target's line, in the curves' target colour on a white halo, over any colour.
        for (width, colour) in [(5.0, WHITE), (2.5, TARGET)] {
            let line = ShapeStyle::from(&colour).stroke_width(theme.px(width));
            for ((a, b), (c, d)) in contour(speed, nx, ny, v) {
                root.draw(&PathElement::new([at_cell(a, b), at_cell(c, d)], line))
                    .map_err(failed)?;
            }
        }
    }
    if let Some((x, y)) = chart.current {
        let point = (
            x_axis.map(&x, (place.left, place.right)),
            y_axis.map(&y, (place.bottom, place.top)),
        );
        let inside = point.0 >= place.left
            && point.0 <= place.right
            && point.1 >= place.top
            && point.1 <= place.bottom;
        if inside {
            root.draw(&Circle::new(
                point,
                px(7.0),
                ShapeStyle::from(&WHITE).stroke_width(theme.px(3.0)),
            ))
            .map_err(failed)?;
            root.draw(&Circle::new(
                point,
                px(7.0),
                ShapeStyle::from(&INK).stroke_width(theme.px(1.5)),
            ))
            .map_err(failed)?;
        }
    }
    if let Some((k, words)) = &chart.best {
        let (cx, cy) = at_cell((k % nx) as f64, (k / nx) as f64);
        let r = px(7.0);
        let diamond = vec![(cx, cy - r), (cx + r, cy), (cx, cy + r), (cx - r, cy)];
        root.draw(&Polygon::new(diamond.clone(), WHITE.filled()))
            .map_err(failed)?;
        let mut outline = diamond;
        outline.push((cx, cy - r));
        root.draw(&PathElement::new(
            outline,
            ShapeStyle::from(&INK).stroke_width(theme.px(1.5)),
        ))
        .map_err(failed)?;
        // On a narrow map (a phone) the words take two lines rather than run over the bar.
        let room = (place.right - place.left - px(20.0)).max(0) as u32;
        let wide = root
            .estimate_text_size(words, &font)
            .is_ok_and(|(w, _)| w > room);
        let lines = match words.split_once(" at ") {
            Some((what, at)) if wide => vec![what.to_string(), format!("at {at}")],
            _ => vec![words.clone()],
        };
        // The note goes to the bottom corner when the diamond would be under it at the top.
        let pad = px(4.0);
        let ((note_w, note_h), _) = note_size(root, &font, &lines, pad)?;
        let top = place.top + px(6.0);
        let covered = cx - r <= place.left + px(6.0) + note_w && cy - r <= top + note_h;
        let y = if covered {
            place.bottom - px(6.0) - note_h
        } else {
            top
        };
        draw_note(root, (place.left + px(6.0), y), &font, &lines, pad)?;
    }
    Ok(place)
}

/// The contour segments at `level` of a grid of values (row-major, nx × ny) by marching
/// squares, in cell coordinates (cell centres at whole numbers).
pub fn contour(values: &[f64], nx: usize, ny: usize, level: f64) -> Vec<((f64, f64), (f64, f64))> {
    let v = |i: usize, j: usize| values[j * nx + i];
    let mut out = Vec::new();
    for j in 0..ny.saturating_sub(1) {
        for i in 0..nx.saturating_sub(1) {
            // Corners counter-clockwise from the lower left.
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let z = c.map(|(a, b)| v(a, b));
            if z.iter().any(|x| !x.is_finite()) {
                continue;
            }
            // Where the level crosses each edge, by linear interpolation.
            let mut crossings = Vec::with_capacity(4);
            for e in 0..4 {
                let (p, q) = (e, (e + 1) % 4);
                if (z[p] < level) != (z[q] < level) {
                    let f = (level - z[p]) / (z[q] - z[p]);
                    let (a, b) = (c[p], c[q]);
                    crossings.push((
                        a.0 as f64 + f * (b.0 as f64 - a.0 as f64),
                        a.1 as f64 + f * (b.1 as f64 - a.1 as f64),
                    ));
                }
            }
            // Two crossings make one segment; four (a saddle) two, paired along the edges.
            for pair in crossings.chunks_exact(2) {
                out.push((pair[0], pair[1]));
            }
        }
    }
    out
}
