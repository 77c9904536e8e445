//! One time-history chart, as in the paper's Fig. 1–2: a quantity against t, with the intervals
//! in which the coupling is engaged shaded, and optionally a second model's curve overlaid.

use plotters::prelude::*;

use super::{
    draw_mesh, failed, finite_runs, fitting, padded_range, shortened, simplify, Area, Axis,
    ChartError, PixelMap, Theme, ENGAGED, OVERLAY, PRIMARY, TOLERANCE,
};

/// The five quantities of the paper's Fig. 1–2 in its order a)–e): each chart's caption, which
/// says what the symbol means, and its y-axis label.
pub const QUANTITIES: [(&str, &str); 5] = [
    ("u1 — displacement of mass 1 (the vibrating mass)", "u1"),
    ("u2 — displacement of mass 2 (the translating mass)", "u2"),
    ("du1/dt — velocity of mass 1", "du1/dt"),
    ("du2/dt — velocity of mass 2", "du2/dt"),
    (
        "du1/dt − du2/dt — relative velocity (shaded: coupling engaged)",
        "du1/dt − du2/dt",
    ),
];

/// The same quantities of a real drive in SI (issue 12): the engine's times are seconds and
/// its lengths metres, unscaled, so only the labels change.
pub const QUANTITIES_SI: [(&str, &str); 5] = [
    (
        "u1 — displacement of mass 1, the vibrating mass (m)",
        "u1 (m)",
    ),
    ("u2 — displacement of mass 2, the driven body (m)", "u2 (m)"),
    ("du1/dt — velocity of mass 1 (m/s)", "du1/dt (m/s)"),
    ("du2/dt — velocity of mass 2 (m/s)", "du2/dt (m/s)"),
    (
        "du1/dt − du2/dt — relative velocity, m/s (shaded: coupling engaged)",
        "du1/dt − du2/dt (m/s)",
    ),
];

/// A series sampled at times `t`.
#[derive(Debug, Clone, Copy)]
pub struct Series<'a> {
    /// Sample times.
    pub t: &'a [f64],
    /// Values at those times.
    pub y: &'a [f64],
}

/// Everything one time-history chart shows.
#[derive(Debug, Clone, Copy)]
pub struct TimeChart<'a> {
    /// The caption, saying what the symbol means, e.g. "u1 — displacement of mass 1".
    pub title: &'a str,
    /// The short y-axis label, e.g. "u1".
    pub y_desc: &'a str,
    /// The x-axis label: "t", or "t (s)" for a real drive.
    pub x_desc: &'a str,
    /// The selected model's series.
    pub primary: Series<'a>,
    /// Whether the coupling is engaged at each sample of the primary series.
    pub engaged: &'a [bool],
    /// The overlaid model's series, when overlaying.
    pub overlay: Option<Series<'a>>,
    /// The time window shown, [from, to].
    pub window: (f64, f64),
}

/// Index range of the samples inside the window, with one sample either side so the line runs
/// to the frame.
fn window_indices(t: &[f64], from: f64, to: f64) -> std::ops::Range<usize> {
    let start = t.partition_point(|&x| x < from).saturating_sub(1);
    let end = (t.partition_point(|&x| x <= to) + 1).min(t.len());
    start..end.max(start)
}

/// Time intervals in which `engaged` holds, each from its first engaged sample to the next
/// sample (the coupling state is known only at the samples).
fn engaged_intervals(
    t: &[f64],
    engaged: &[bool],
    range: std::ops::Range<usize>,
) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::new();
    for i in range {
        if !engaged.get(i).copied().unwrap_or(false) {
            continue;
        }
        let a = t[i];
        let b = t.get(i + 1).copied().unwrap_or(a);
        match out.last_mut() {
            // Consecutive engaged samples merge into one interval, which keeps the number of
            // rectangles small.
            Some(last) if last.1 == a => last.1 = b,
            _ => out.push((a, b)),
        }
    }
    out
}

/// Draws one time-history chart on `root` (a canvas, or a panel of a handout's page); returns
/// the plotting area's horizontal extent in the backend's pixels, [left, right), where t runs
/// from the window's start to its end, so the page can place a playback cursor over the chart
/// without redrawing it.
pub fn draw<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    chart: &TimeChart,
) -> Result<(i32, i32), ChartError> {
    root.fill(&WHITE).map_err(failed)?;
    let (from, to) = chart.window;
    let (from, to) = if to > from {
        (from, to)
    } else {
        (from, from + 1.0)
    };
    let p = chart.primary;
    let pr = window_indices(p.t, from, to);
    let mut ys: Vec<f64> = p.y[pr.clone()].to_vec();
    let or = chart.overlay.map(|o| window_indices(o.t, from, to));
    if let (Some(o), Some(r)) = (chart.overlay, or.clone()) {
        ys.extend_from_slice(&o.y[r]);
    }
    let (y0, y1) = padded_range(ys);

    let margin = theme.px(6.0);
    let caption = fitting(root, &shortened(chart.title), &theme.font(17.0), margin);
    let mut cc = ChartBuilder::on(root)
        .margin(margin)
        .caption(caption, theme.font(17.0))
        .x_label_area_size(theme.px(40.0))
        .y_label_area_size(theme.px(64.0))
        .build_cartesian_2d(Axis::linear(from..to), y0..y1)
        .map_err(failed)?;

    // The shading goes first so the curves stay on top of it.
    let shade = ENGAGED.mix(0.22).filled();
    cc.draw_series(
        engaged_intervals(p.t, chart.engaged, pr.clone())
            .into_iter()
            .map(|(a, b)| Rectangle::new([(a.max(from), y0), (b.min(to), y1)], shade)),
    )
    .map_err(failed)?;

    draw_mesh(
        &mut cc,
        theme,
        (chart.x_desc, chart.y_desc),
        (8, 5),
        (to - from, y1 - y0),
    )?;

    // The overlay goes on top, thinner, so that where the models agree both stay visible;
    // the page's legend says which colour is which model.
    let (wide, narrow) = (theme.px(2.5), theme.px(1.5));
    let map = PixelMap::new(
        (from, to),
        (y0, y1),
        cc.plotting_area().get_pixel_range(),
        false,
    );
    for run in finite_runs(&p.t[pr.clone()], &p.y[pr]) {
        let run = simplify(run, |p| map.px(p), TOLERANCE);
        cc.draw_series(LineSeries::new(run, PRIMARY.stroke_width(wide)))
            .map_err(failed)?;
    }
    if let (Some(o), Some(r)) = (chart.overlay, or) {
        for run in finite_runs(&o.t[r.clone()], &o.y[r]) {
            let run = simplify(run, |p| map.px(p), TOLERANCE);
            cc.draw_series(LineSeries::new(run, OVERLAY.stroke_width(narrow)))
                .map_err(failed)?;
        }
    }
    let (x, _) = cc.plotting_area().get_pixel_range();
    Ok((x.start, x.end))
}
