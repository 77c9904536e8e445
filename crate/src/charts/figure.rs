//! Handout pages (native only): a figure's caption and the values it was computed at across
//! the top, as under a figure of the paper, and below them the charts, drawn by the very chart
//! kinds the page draws on its canvases.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::curve::{self, Curve};
use super::history::{self, TimeChart};
use super::{failed, fitting, Area, ChartError, Theme};

/// The size of a figure's caption (CSS pixels), larger than the charts' titles.
const CAPTION: f64 = 20.0;
/// The size of the lines under the caption.
const DETAILS: f64 = 14.0;
/// How much wider than the layout assumes a viewer's font may set a text: the widths are
/// Helvetica's, and DejaVu Sans, the usual sans-serif where Helvetica, Arial and Liberation
/// Sans are all missing, is about a tenth wider.
const WIDER_FONT: f64 = 1.12;

/// What a handout page says above its charts.
#[derive(Debug, Clone, Copy)]
pub struct Header<'a> {
    /// The figure's caption, the paper's wording, e.g. "Fig. 6. η as a function of ω"; with
    /// shorter forms after it, taken when it does not fit across the page.
    pub caption: &'a [&'a str],
    /// The lines under it: the parameters, the initial conditions, the numerics.
    pub details: &'a [String],
}

/// Draws `header` centred across the top of `root` (filled white) and returns the area below
/// it, where the charts go.
pub fn header<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    header: &Header,
) -> Result<Area<DB>, ChartError> {
    root.fill(&WHITE).map_err(failed)?;
    let centre = Pos::new(HPos::Center, VPos::Top);
    let caption_font = theme.font(CAPTION).pos(centre);
    let details_font = theme.font(DETAILS).color(&RGBColor(70, 70, 70)).pos(centre);
    let (width, _) = root.dim_in_pixel();
    let middle = width as i32 / 2;
    let pad = theme.px(10.0) as i32;
    let caption = fitting(root, header.caption, &caption_font, pad as u32);
    let mut y = pad;
    root.draw(&Text::new(caption, (middle, y), caption_font.clone()))
        .map_err(failed)?;
    y += root
        .estimate_text_size(caption, &caption_font)
        .map_err(failed)?
        .1 as i32
        + theme.px(4.0) as i32;
    let room = f64::from(width.saturating_sub(2 * pad as u32)) / WIDER_FONT;
    let fits = |text: &str| {
        root.estimate_text_size(text, &details_font)
            .is_ok_and(|(w, _)| f64::from(w) <= room)
    };
    for line in header.details.iter().flat_map(|l| wrap(l, &fits)) {
        root.draw(&Text::new(line.as_str(), (middle, y), details_font.clone()))
            .map_err(failed)?;
        y += root
            .estimate_text_size(&line, &details_font)
            .map_err(failed)?
            .1 as i32;
    }
    Ok(root.split_vertically(y + pad).1)
}

/// `line` broken into lines that `fits`: after its semicolons, and where a part between them
/// is still too long, after its commas (a part that cannot be broken stays whole).
fn wrap(line: &str, fits: &dyn Fn(&str) -> bool) -> Vec<String> {
    fn join(parts: &[&str], sep: &str, fits: &dyn Fn(&str) -> bool) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for part in parts {
            match out.last_mut() {
                Some(last) if fits(&format!("{last}{sep}{part}")) => {
                    last.push_str(sep);
                    last.push_str(part);
                }
                _ => out.push(part.to_string()),
            }
        }
        out
    }
    if fits(line) {
        return vec![line.to_string()];
    }
    let clauses: Vec<&str> = line.split("; ").collect();
    let mut out = Vec::new();
    for clause in join(&clauses, "; ", fits) {
        if fits(&clause) {
            out.push(clause);
        } else {
            let items: Vec<&str> = clause.split(", ").collect();
            out.extend(join(&items, ", ", fits));
        }
    }
    out
}

/// A page of time histories, as the paper's Fig. 1–2: the header, then the panels stacked in
/// their order (a, b, …), each a time-history chart of the page.
pub fn time_histories<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    head: &Header,
    panels: &[TimeChart],
) -> Result<(), ChartError> {
    let below = header(root, theme, head)?;
    for (area, panel) in below.split_evenly((panels.len(), 1)).iter().zip(panels) {
        history::draw(area, theme, panel)?;
    }
    Ok(())
}

/// A page of one characteristic against ω, as the paper's Fig. 3–6: the header, then the
/// page's curve chart.
pub fn characteristic<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    head: &Header,
    chart: &Curve,
) -> Result<(), ChartError> {
    let below = header(root, theme, head)?;
    curve::draw(&below, theme, chart)
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn long_lines_break_after_semicolons_then_commas() {
        let fits = |t: &str| t.chars().count() <= 12;
        assert_eq!(wrap("short", &fits), ["short"]);
        assert_eq!(wrap("aaaa; bbbb; cccccc", &fits), ["aaaa; bbbb", "cccccc"]);
        assert_eq!(wrap("a1, a2, a3, a4; b", &fits), ["a1, a2, a3", "a4", "b"]);
        // What cannot be broken stays whole rather than being lost.
        assert_eq!(wrap("unbreakable-word", &fits), ["unbreakable-word"]);
    }
}
