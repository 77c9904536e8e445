//! A characteristic of motion against ω, as in the paper's Fig. 3–6, with a marker at the
//! current ω and its value printed.

use plotters::prelude::*;

use super::{
    draw_legend, draw_mesh, draw_note, failed, finite_runs, fitting, padded_range, shortened,
    simplify, value, Area, Axis, Chart, ChartError, Corner, PixelMap, Theme, MARKER, OVERLAY,
    PRIMARY, TOLERANCE,
};

/// The size of the marker's note (CSS pixels); the curves keep headroom for its lines.
const NOTE_FONT: f64 = 15.0;

/// Which characteristic a curve shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Mean du2/dt, eq. (8), Fig. 3.
    MeanV2,
    /// Useful work A_n, eq. (10), Fig. 4.
    An,
    /// Work of the driving force A_v, eq. (11), Fig. 5.
    Av,
    /// Coefficient of useful operation η, eq. (12), Fig. 6.
    Eta,
}

impl Kind {
    /// Parses the names the page uses: "mean_v2", "a_n", "a_v", "eta" (the Characteristics
    /// field names).
    pub fn parse(name: &str) -> Result<Self, ChartError> {
        match name {
            "mean_v2" => Ok(Self::MeanV2),
            "a_n" => Ok(Self::An),
            "a_v" => Ok(Self::Av),
            "eta" => Ok(Self::Eta),
            other => Err(ChartError(format!(
                "unknown curve kind {other:?}; expected mean_v2, a_n, a_v or eta"
            ))),
        }
    }

    /// The caption, saying what the symbol means.
    pub fn title(self) -> &'static str {
        match self {
            Self::MeanV2 => "Mean du2/dt — drift velocity of mass 2 (eq. 8)",
            Self::An => "A_n — useful work per period (eq. 10)",
            Self::Av => "A_v — work of the drive per period (eq. 11)",
            Self::Eta => "η = A_n / A_v — efficiency, coefficient of useful operation (eq. 12)",
        }
    }

    /// The symbol used on the axis and in the marker's read-out.
    pub fn symbol(self) -> &'static str {
        match self {
            Self::MeanV2 => "mean du2/dt",
            Self::An => "A_n",
            Self::Av => "A_v",
            Self::Eta => "η",
        }
    }
}

/// Everything one characteristic curve shows.
#[derive(Debug, Clone, Copy)]
pub struct Curve<'a> {
    /// The characteristic.
    pub kind: Kind,
    /// The ω of the sweep.
    pub omegas: &'a [f64],
    /// The selected model's values at those ω.
    pub values: &'a [f64],
    /// The overlaid model's values at the same ω, with the legend names of both.
    pub overlay: Option<(&'a [f64], &'a str, &'a str)>,
    /// Logarithmic ω axis.
    pub log_x: bool,
    /// The current ω with the characteristic's value there (and the overlay's, if any).
    pub marker: Option<(f64, f64, Option<f64>)>,
}

/// Draws one characteristic curve on `root` (a canvas, or a handout's page).
pub fn draw<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    curve: &Curve,
) -> Result<(), ChartError> {
    root.fill(&WHITE).map_err(failed)?;
    let finite = |v: &f64| v.is_finite() && *v > 0.0;
    let mut lo = curve
        .omegas
        .iter()
        .copied()
        .filter(finite)
        .fold(f64::INFINITY, f64::min);
    let mut hi = curve
        .omegas
        .iter()
        .copied()
        .filter(finite)
        .fold(0.0, f64::max);
    if !lo.is_finite() {
        // No sweep yet: centre the axis on the marker so it still shows.
        let w = curve.marker.map_or(1.0, |m| m.0);
        (lo, hi) = (w / 2.0, w * 2.0);
    }
    if hi <= lo {
        (lo, hi) = (lo * 0.9, hi * 1.1);
    }
    let mut ys: Vec<f64> = curve.values.to_vec();
    if let Some((o, _, _)) = curve.overlay {
        ys.extend_from_slice(o);
    }
    // A marker outside the ω range is not drawn, so its value must not stretch the y axis.
    if let Some((_, v, o)) = curve.marker.filter(|m| (lo..=hi).contains(&m.0)) {
        ys.push(v);
        ys.extend(o);
    }
    let (y0, mut y1) = padded_range(ys);
    // The chart's frame in CSS pixels: the headroom below and the builder share them.
    let (margin, title, x_labels) = (8.0, 17.0, 40.0);
    // Headroom for the marker's note in the top-left corner, so that no curve runs beneath
    // it (a resonance peak would otherwise hide behind the values it explains).
    if curve.marker.is_some() {
        let lines = if curve.overlay.is_some() { 2.0 } else { 1.0 };
        let note = f64::from(theme.px(4.0 + 1.2 * NOTE_FONT * lines));
        let frame = f64::from(theme.px(title + margin + x_labels + 2.0 * margin));
        let plot = f64::from(root.dim_in_pixel().1) - frame;
        if plot > 2.0 * note {
            y1 += (y1 - y0) * note / (plot - note);
        }
    }
    let mut builder = ChartBuilder::on(root);
    let caption = fitting(
        root,
        &shortened(curve.kind.title()),
        &theme.font(title),
        theme.px(margin),
    );
    builder
        .margin(theme.px(margin))
        .caption(caption, theme.font(title))
        .x_label_area_size(theme.px(x_labels))
        .y_label_area_size(theme.px(70.0));
    let axis = if curve.log_x {
        Axis::log(lo..hi)
    } else {
        Axis::linear(lo..hi)
    };
    let cc = builder.build_cartesian_2d(axis, y0..y1).map_err(failed)?;
    draw_on(cc, curve, *theme, (lo, hi))
}

/// Draws the mesh, the curves and the marker into a chart whose ω axis is linear or
/// logarithmic.
fn draw_on<DB: DrawingBackend>(
    mut cc: Chart<'_, DB>,
    curve: &Curve,
    theme: Theme,
    (lo, hi): (f64, f64),
) -> Result<(), ChartError> {
    let (y0, y1) = (cc.y_range().start, cc.y_range().end);
    draw_mesh(
        &mut cc,
        &theme,
        ("ω (excitation frequency)", curve.kind.symbol()),
        (8, 6),
        (hi - lo, y1 - y0),
    )?;
    let map = PixelMap::new(
        (lo, hi),
        (y0, y1),
        cc.plotting_area().get_pixel_range(),
        curve.log_x,
    );
    // The overlay goes on top, thinner, so that where the models agree both stay visible.
    for run in finite_runs(curve.omegas, curve.values) {
        let run = simplify(run, |p| map.px(p), TOLERANCE);
        cc.draw_series(LineSeries::new(run, PRIMARY.stroke_width(theme.px(2.5))))
            .map_err(failed)?;
    }
    if let Some((o, _, _)) = curve.overlay {
        for run in finite_runs(curve.omegas, o) {
            let run = simplify(run, |p| map.px(p), TOLERANCE);
            cc.draw_series(LineSeries::new(run, OVERLAY.stroke_width(theme.px(1.5))))
                .map_err(failed)?;
        }
    }
    if let Some((w, v, o)) = curve.marker {
        if (lo..=hi).contains(&w) {
            cc.draw_series(std::iter::once(PathElement::new(
                [(w, y0), (w, y1)],
                MARKER.mix(0.6).stroke_width(theme.px(1.5)),
            )))
            .map_err(failed)?;
            let dot = theme.px(5.0);
            let points = std::iter::once((v, PRIMARY)).chain(o.map(|o| (o, OVERLAY)));
            cc.draw_series(
                points
                    .filter(|(y, _)| y.is_finite())
                    .map(|(y, c)| Circle::new((w, y), dot, c.filled())),
            )
            .map_err(failed)?;
        }
        // The current values, in the top-left corner of the plot area; the overlaid model's
        // on a line of its own, so that the small charts need not cut it off.
        let mut lines = vec![format!(
            "ω = {}: {} = {}",
            value(w),
            curve.kind.symbol(),
            value(v)
        )];
        if let (Some(o), Some((_, primary, name))) = (o, curve.overlay) {
            // One word says what the overlay differs in: the method where the two runs differ
            // in it ("penalty model, exact" over "penalty model (paper)" → "exact"), else
            // the model ("ideal clutch …" → "clutch").
            let exact = |n: &str| n.contains("exact");
            let short = if exact(name) != exact(primary) {
                if exact(name) {
                    "exact"
                } else {
                    "Newmark"
                }
            } else if name.contains("clutch") {
                "clutch"
            } else {
                "penalty"
            };
            lines.push(format!("{short}: {}", value(o)));
        }
        let at = (theme.px(4.0) as i32, theme.px(2.0) as i32);
        let font = theme.font(NOTE_FONT).color(&MARKER);
        let area = cc.plotting_area().strip_coord_spec();
        draw_note(&area, at, &font, &lines, theme.px(2.0) as i32)?;
    }
    // Only the large efficiency chart carries a legend: on the small ones it would hide the
    // curves, and the page shows the colours' meaning above the charts.
    if let (Some((_, primary_name, overlay_name)), Kind::Eta) = (curve.overlay, curve.kind) {
        draw_legend(
            &cc.plotting_area().strip_coord_spec(),
            Corner::LowerRight,
            &theme.font(13.0),
            &[(primary_name, PRIMARY), (overlay_name, OVERLAY)],
        )?;
    }
    Ok(())
}
