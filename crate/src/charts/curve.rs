//! A characteristic of motion against ω, as in the paper's Fig. 3–6, with a marker at the
//! current ω and its value printed; or, for a real drive, against f in Hz with SI values
//! ([`Units::Si`]), with a design target's frequency band and best frequency marked.

use plotters::prelude::*;

use super::{
    draw_legend, draw_mesh, draw_note, failed, finite_runs, fitting, padded_range, shortened,
    simplify, value, Area, Axis, Chart, ChartError, Corner, PixelMap, Theme, MARKER, OVERLAY,
    PRIMARY, TARGET, TOLERANCE,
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

/// The unit system of a curve's axes. The chart draws the numbers it is given: in SI the page
/// passes frequencies in Hz and SI values (the engine's `Performance`), and only the captions
/// and symbols change here, so both systems share one chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Units {
    /// The paper's per-unit-mass quantities against ω.
    #[default]
    Paper,
    /// A real drive: against f in Hz; v̄₂ in m/s, the useful and input powers in W (in the
    /// places of A_n and A_v), η as it is.
    Si,
}

impl Kind {
    /// The caption in a unit system.
    pub fn title_in(self, units: Units) -> &'static str {
        match (units, self) {
            (Units::Paper, k) => k.title(),
            (Units::Si, Self::MeanV2) => "v̄₂ — mean speed of the driven body (m/s)",
            (Units::Si, Self::An) => "P — useful power m₁·A_n·f (W; < 0 against a load)",
            (Units::Si, Self::Av) => "P_in — input power m₁·A_v·f (W)",
            (Units::Si, Self::Eta) => "η = P / P_in — efficiency, the paper's A_n / A_v (eq. 12)",
        }
    }

    /// The symbol in a unit system, with its unit.
    pub fn symbol_in(self, units: Units) -> &'static str {
        match (units, self) {
            (Units::Paper, k) => k.symbol(),
            (Units::Si, Self::MeanV2) => "v̄₂ (m/s)",
            (Units::Si, Self::An) => "P (W)",
            (Units::Si, Self::Av) => "P_in (W)",
            (Units::Si, Self::Eta) => "η",
        }
    }
}

impl Units {
    /// The x axis' caption.
    pub fn x_desc(self) -> &'static str {
        match self {
            Self::Paper => "ω (excitation frequency)",
            Self::Si => "f (excitation frequency, Hz)",
        }
    }

    /// The x variable in the marker's note.
    fn x_symbol(self) -> &'static str {
        match self {
            Self::Paper => "ω",
            Self::Si => "f",
        }
    }
}

/// A design target on a curve: where the drive meets it and the frequency chosen for it.
#[derive(Debug, Clone, Copy, Default)]
pub struct Target<'a> {
    /// Intervals of x where the target is met, as pairs [from₀, to₀, from₁, to₁, …].
    pub bands: &'a [f64],
    /// The best frequency for the target, if any meets it.
    pub best: Option<f64>,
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
    /// The unit system of the captions (the x values and the values are given in it).
    pub units: Units,
    /// A design target's marks (none: nothing drawn).
    pub target: Target<'a>,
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
        &shortened(curve.kind.title_in(curve.units)),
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
        (curve.units.x_desc(), curve.kind.symbol_in(curve.units)),
        (8, 6),
        (hi - lo, y1 - y0),
    )?;
    draw_target(&mut cc, &curve.target, theme, (lo, hi), (y0, y1))?;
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
            "{} = {}: {} = {}",
            curve.units.x_symbol(),
            value(w),
            curve.kind.symbol_in(curve.units),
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

/// Shades the target's bands (clipped to the x range) under the curves and draws the best
/// frequency as a dashed vertical line, so the curves stay readable on top.
fn draw_target<DB: DrawingBackend>(
    cc: &mut Chart<'_, DB>,
    target: &Target,
    theme: Theme,
    (lo, hi): (f64, f64),
    (y0, y1): (f64, f64),
) -> Result<(), ChartError> {
    let bands = target
        .bands
        .chunks_exact(2)
        .map(|b| (b[0].max(lo), b[1].min(hi)))
        .filter(|(a, b)| a.is_finite() && b.is_finite() && a <= b);
    cc.draw_series(
        bands.map(|(a, b)| Rectangle::new([(a, y0), (b, y1)], TARGET.mix(0.14).filled())),
    )
    .map_err(failed)?;
    if let Some(f) = target.best.filter(|f| (lo..=hi).contains(f)) {
        // Dashes drawn as short segments: plotters' line styles have no dash pattern.
        let n = 24;
        let step = (y1 - y0) / f64::from(2 * n);
        cc.draw_series((0..n).map(|i| {
            let a = y0 + f64::from(2 * i) * step;
            PathElement::new([(f, a), (f, a + step)], TARGET.stroke_width(theme.px(2.0)))
        }))
        .map_err(failed)?;
    }
    Ok(())
}
