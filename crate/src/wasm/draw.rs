//! The drawing methods of [`Simulator`]: they hand the latest results, which never leave
//! Rust, and the canvases the page passes to the chart modules, each wrapped in the canvas
//! backend with its theme; a chart's error comes back as a JavaScript error with its message.

use plotters::prelude::*;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use super::convert::{js_message, run_name};
use super::map::{read_drive_spec, read_spec};
use super::Simulator;
use crate::charts::curve::{self, Curve, Kind, Target, Units};
use crate::charts::history::{self as time_chart, Series, TimeChart, QUANTITIES, QUANTITIES_SI};
use crate::charts::map::{self, MapChart};
use crate::charts::phase::{self, Orbit};
use crate::charts::{backend, failed, value, Area, Canvas, ChartError, Theme};
use crate::{freq_of, Characteristics, History, Performance, Settings};

/// A chart's error as the JavaScript value the page shows: its message, as a string (as the
/// charts have always thrown).
fn js_chart(e: ChartError) -> JsValue {
    JsValue::from_str(&e.0)
}

/// Draws on `canvas` with `draw`, given the canvas as a drawing area and its theme, then
/// presents the drawing.
fn on_canvas<T>(
    canvas: HtmlCanvasElement,
    draw: impl FnOnce(&Area<Canvas>, &Theme) -> Result<T, ChartError>,
) -> Result<T, JsValue> {
    let (root, theme) = area_of(canvas)?;
    let out = draw(&root, &theme).map_err(js_chart)?;
    present(&root)?;
    Ok(out)
}

/// A canvas as a drawing area, and its theme. (Apart from [`on_canvas`], which is compiled
/// once per chart kind, so that this is compiled once.)
fn area_of(canvas: HtmlCanvasElement) -> Result<(Area<Canvas>, Theme), JsValue> {
    let theme = Theme::for_canvas(&canvas);
    Ok((backend(canvas)?.into_drawing_area(), theme))
}

/// Presents a drawing on a canvas.
fn present(root: &Area<Canvas>) -> Result<(), JsValue> {
    root.present().map_err(|e| js_chart(failed(e)))
}

/// One time-history panel: canvas, (caption, axis label), values, overlaid values.
type Panel<'a> = (
    HtmlCanvasElement,
    (&'static str, &'static str),
    &'a [f64],
    Option<&'a [f64]>,
);

#[wasm_bindgen]
impl Simulator {
    /// Labels the time histories in unit system `units`: "paper" (the paper's terms) or "si"
    /// (t in s, u₁ and u₂ in m, the velocities in m/s — the same numbers, for a real drive).
    pub fn set_chart_units(&mut self, units: &str) -> Result<(), JsValue> {
        self.si_labels = match units {
            "paper" => false,
            "si" => true,
            other => {
                return Err(js_message(&format!(
                    "units must be \"paper\" or \"si\", got \"{other}\""
                )))
            }
        };
        Ok(())
    }

    /// Draws the five time histories of the paper's Fig. 1–2 (u1, u2, du1/dt, du2/dt and
    /// du1/dt − du2/dt) on five canvases over the window [t_from, t_to], the coupling's engaged
    /// intervals shaded and the overlaid model, if any, in a second colour. Returns the plotting
    /// area's [left, right) in device pixels, the same on all five charts when they have the
    /// same width: where t_from and t_to fall, for a playback cursor drawn by the page.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_history(
        &self,
        u1: HtmlCanvasElement,
        u2: HtmlCanvasElement,
        v1: HtmlCanvasElement,
        v2: HtmlCanvasElement,
        w: HtmlCanvasElement,
        t_from: f64,
        t_to: f64,
    ) -> Result<Vec<f64>, JsValue> {
        let h = self
            .history
            .as_ref()
            .ok_or_else(|| js_message("no history yet: call run_history first"))?;
        let o = self.overlay_history.as_ref();
        let rel =
            |h: &History| -> Vec<f64> { h.v1.iter().zip(&h.v2).map(|(a, b)| a - b).collect() };
        let (hw, ow) = (rel(h), o.map(rel));
        let (quantities, x_desc) = if self.si_labels {
            (QUANTITIES_SI, "t (s)")
        } else {
            (QUANTITIES, "t")
        };
        let [u1_q, u2_q, v1_q, v2_q, w_q] = quantities;
        let charts: [Panel; 5] = [
            (u1, u1_q, &h.u1, o.map(|o| &o.u1[..])),
            (u2, u2_q, &h.u2, o.map(|o| &o.u2[..])),
            (v1, v1_q, &h.v1, o.map(|o| &o.v1[..])),
            (v2, v2_q, &h.v2, o.map(|o| &o.v2[..])),
            (w, w_q, &hw, ow.as_deref()),
        ];
        let mut extent = (0, 0);
        for (canvas, (title, y_desc), y, oy) in charts {
            let overlay = match (o, oy) {
                (Some(o), Some(oy)) => Some(Series { t: &o.t, y: oy }),
                _ => None,
            };
            let chart = TimeChart {
                title,
                y_desc,
                x_desc,
                primary: Series { t: &h.t, y },
                engaged: &h.engaged,
                overlay,
                window: (t_from, t_to),
            };
            extent = on_canvas(canvas, |root, theme| time_chart::draw(root, theme, &chart))?;
        }
        Ok(vec![f64::from(extent.0), f64::from(extent.1)])
    }

    /// Draws the phase portrait of mass 1 (du1/dt against u1): the latest history pale and the
    /// steady orbit found by the last `characteristics()` call bold (the history's last period
    /// when there is none).
    pub fn draw_phase(&self, canvas: HtmlCanvasElement) -> Result<(), JsValue> {
        let h = self
            .history
            .as_ref()
            .ok_or_else(|| js_message("no history yet: call run_history first"))?;
        fn orbit<'a>(h: &'a History, steady: Option<&'a History>, s: &Settings) -> Orbit<'a> {
            Orbit {
                t: &h.t,
                u1: &h.u1,
                v1: &h.v1,
                steady: steady.map(|s| (&s.u1[..], &s.v1[..])),
                name: run_name(s),
            }
        }
        let primary = orbit(h, self.orbit.as_ref(), &self.settings);
        let overlay = self
            .overlay_history
            .as_ref()
            .map(|o| orbit(o, self.overlay_orbit.as_ref(), &self.overlay_settings()));
        let period = 2.0 * std::f64::consts::PI / self.omega;
        on_canvas(canvas, |root, theme| {
            phase::draw(root, theme, primary, overlay, period)
        })
    }

    /// Draws one characteristic against ω: `kind` is "eta", "mean_v2", "a_n" or "a_v";
    /// `values` (and `overlay`, empty for none) are given at `omegas`, typically from the
    /// worker pool. The marker sits at the current ω with the value from the last
    /// `characteristics()` call.
    pub fn draw_curve(
        &self,
        canvas: HtmlCanvasElement,
        kind: &str,
        omegas: &[f64],
        values: &[f64],
        overlay: &[f64],
        log_x: bool,
    ) -> Result<(), JsValue> {
        let kind = Kind::parse(kind).map_err(js_chart)?;
        let pick = |c: &Characteristics| match kind {
            Kind::MeanV2 => c.mean_v2,
            Kind::An => c.a_n,
            Kind::Av => c.a_v,
            Kind::Eta => c.eta,
        };
        let (marker, overlay) = self.marker_and_overlay(self.omega, overlay, pick);
        let curve = Curve {
            kind,
            omegas,
            values,
            overlay,
            log_x,
            marker,
            units: Units::Paper,
            target: Target::default(),
        };
        on_canvas(canvas, |root, theme| curve::draw(root, theme, &curve))
    }

    /// Draws one characteristic of a real drive of vibrating mass `m1` (kg) against f in Hz:
    /// `kind` as for [`draw_curve`](Self::draw_curve), its values in SI — "mean_v2" the speed
    /// (m/s), "a_n" the useful power and "a_v" the input power (W), "eta" — at `freqs`, as
    /// `performance_packed` gives them. The marker is the last `characteristics()` converted
    /// by the engine's `Performance`. A design target shades `bands` (pairs of frequencies
    /// where it is met) and marks `best`, the frequency chosen for it.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_curve_si(
        &self,
        canvas: HtmlCanvasElement,
        kind: &str,
        freqs: &[f64],
        values: &[f64],
        overlay: &[f64],
        log_x: bool,
        m1: f64,
        bands: &[f64],
        best: Option<f64>,
    ) -> Result<(), JsValue> {
        let kind = Kind::parse(kind).map_err(js_chart)?;
        let pick = |c: &Characteristics| {
            let p = Performance::new(self.omega, c.mean_v2, c.a_n, c.a_v, c.eta, m1);
            match kind {
                Kind::MeanV2 => p.speed_m_s,
                Kind::An => p.power_w,
                Kind::Av => p.input_power_w,
                Kind::Eta => p.eta,
            }
        };
        let (marker, overlay) = self.marker_and_overlay(freq_of(self.omega), overlay, pick);
        let curve = Curve {
            kind,
            omegas: freqs,
            values,
            overlay,
            log_x,
            marker,
            units: Units::Si,
            target: Target { bands, best },
        };
        on_canvas(canvas, |root, theme| curve::draw(root, theme, &curve))
    }

    /// Draws a map of one characteristic (`quantity`: "eta", "mean_v2", "a_n" or "a_v") over
    /// the grid `spec`, its `values` row-major (NaN where a cell is not computed yet), with
    /// contour lines if asked, the current state ringed and a best cell marked: cell `best` if
    /// given (the page's choice: under a load f2 < 0, η and A_n are negative and the most
    /// useful cell is the most negative, a rule of the page's that the chart need not know),
    /// else the one with the largest value. Returns `{ left, top, right, bottom }` of the
    /// cells in device pixels, and `best: { index, x, y, value }` (undefined when no cell has
    /// a value).
    pub fn draw_map(
        &self,
        canvas: HtmlCanvasElement,
        spec: JsValue,
        values: &[f64],
        quantity: &str,
        contours: bool,
        best: Option<usize>,
    ) -> Result<JsValue, JsValue> {
        let spec = read_spec(spec)?;
        let kind = Kind::parse(quantity).map_err(js_chart)?;
        // The parameters by their symbols, as the axis captions name them ("ω — …").
        let grid = |a: &crate::MapAxis| MapGrid {
            values: a.values(),
            log: a.log,
            caption: a.axis.caption(),
            current: a.axis.get(&self.params, self.omega),
        };
        let axes = (grid(&spec.x), grid(&spec.y));
        draw_map_chart(canvas, axes, values, kind.symbol(), contours, best, None)
    }

    /// Draws a map of a real drive of vibrating mass `m1` (kg) over the SI grid `spec` (axes
    /// "freq", "m2", "c1", "c2", "c", "k", "F0", "F2", "clambda"), its `values` in SI as
    /// `performance_packed` gives them per cell — `quantity` "mean_v2" the speed (m/s), "a_n"
    /// the useful and "a_v" the input power (W), "eta" — with the marks of
    /// [`draw_map`](Self::draw_map), the state in effect at its SI values. A design target
    /// washes out the cells whose `speeds` (m/s, one per cell; empty for no target) fall short
    /// of `target_speed` and draws the line where they equal it.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_map_si(
        &self,
        canvas: HtmlCanvasElement,
        spec: JsValue,
        m1: f64,
        values: &[f64],
        quantity: &str,
        contours: bool,
        best: Option<usize>,
        speeds: &[f64],
        target_speed: f64,
    ) -> Result<JsValue, JsValue> {
        let spec = read_drive_spec(spec)?;
        let kind = Kind::parse(quantity).map_err(js_chart)?;
        let grid = |a: &crate::DriveMapAxis| MapGrid {
            values: a.values(),
            log: a.log,
            caption: a.axis.caption(),
            current: a.axis.value(&self.params, self.omega, m1),
        };
        let axes = (grid(&spec.x), grid(&spec.y));
        let target = (!speeds.is_empty()).then_some((speeds, target_speed));
        let symbol = kind.symbol_in(Units::Si);
        draw_map_chart(canvas, axes, values, symbol, contours, best, target)
    }
}

/// One axis of a map as the chart shows it: its values, scale, caption and where the state in
/// effect lies on it.
struct MapGrid {
    values: Vec<f64>,
    log: bool,
    caption: &'static str,
    current: f64,
}

/// Draws a map (see [`Simulator::draw_map`]) of `values` over the axes `(x, y)`, `symbol`
/// the quantity's, and returns where its cells are and which is marked best.
fn draw_map_chart(
    canvas: HtmlCanvasElement,
    (x, y): (MapGrid, MapGrid),
    values: &[f64],
    symbol: &str,
    contours: bool,
    best: Option<usize>,
    target: Option<(&[f64], f64)>,
) -> Result<JsValue, JsValue> {
    let nx = x.values.len();
    if nx == 0 || y.values.is_empty() || values.len() != nx * y.values.len() {
        return Err(js_message(&format!(
            "a map of {nx} × {} cells needs {} values, got {}",
            y.values.len(),
            nx * y.values.len(),
            values.len()
        )));
    }
    let chosen = best.filter(|&k| values.get(k).is_some_and(|v| v.is_finite()));
    // Under a design target the best cell is the page's choice, or none reaches it: the
    // largest value would then mark a cell the target rules out.
    let fallback = target.is_none();
    let best = chosen
        .map(|k| (k, values[k]))
        .or_else(|| {
            if !fallback {
                return None;
            }
            values
                .iter()
                .copied()
                .enumerate()
                .filter(|(_, v)| v.is_finite())
                .max_by(|a, b| a.1.total_cmp(&b.1))
        })
        .map(|(k, v)| (k, x.values[k % nx], y.values[k / nx], v));
    let which = match (chosen.is_some(), fallback) {
        (true, false) => "best for v*:",
        (true, true) => "best",
        _ => "largest",
    };
    // The parameters by their symbols, as the axis captions name them ("ω — …").
    let sym = |g: &MapGrid| g.caption.split(" — ").next().unwrap_or(g.caption);
    let (sx, sy) = (sym(&x), sym(&y));
    // The value's symbol without its unit, in the words; the colour bar keeps the unit.
    let short = symbol.split(" (").next().unwrap_or(symbol);
    let words = best.map(|(k, bx, by, v)| {
        let text = format!(
            "{which} {short} = {} at {sx} = {}, {sy} = {}",
            value(v),
            value(bx),
            value(by)
        );
        (k, text)
    });
    let title = format!("{short} over {sx} and {sy}");
    let chart = MapChart {
        title: &title,
        x: &x.values,
        x_log: x.log,
        y: &y.values,
        y_log: y.log,
        x_desc: x.caption,
        y_desc: y.caption,
        values,
        symbol,
        contours,
        current: Some((x.current, y.current)),
        best: words,
        target,
    };
    let placed = on_canvas(canvas, |root, theme| map::draw(root, theme, &chart))?;
    let out = js_sys::Object::new();
    let set = |o: &js_sys::Object, k: &str, v: JsValue| js_sys::Reflect::set(o, &k.into(), &v);
    set(&out, "left", placed.left.into())?;
    set(&out, "top", placed.top.into())?;
    set(&out, "right", placed.right.into())?;
    set(&out, "bottom", placed.bottom.into())?;
    if let Some((k, bx, by, v)) = best {
        let b = js_sys::Object::new();
        set(&b, "index", (k as f64).into())?;
        set(&b, "x", bx.into())?;
        set(&b, "y", by.into())?;
        set(&b, "value", v.into())?;
        set(&out, "best", b.into())?;
    }
    Ok(out.into())
}

/// A curve's marker: x, the current value there, and the overlaid model's value.
type CurveMarker = Option<(f64, f64, Option<f64>)>;
/// A curve's overlay: its values, and the names of the primary and the overlaid run.
type CurveOverlay<'a> = Option<(&'a [f64], &'static str, &'static str)>;

impl Simulator {
    /// A curve's marker at `x` — the current state's value picked from its characteristics,
    /// and the overlaid model's — and the overlay's values (none when empty) with the names
    /// of the two runs: what the curves of both unit systems show alike.
    fn marker_and_overlay<'a>(
        &self,
        x: f64,
        overlay: &'a [f64],
        pick: impl Fn(&Characteristics) -> f64,
    ) -> (CurveMarker, CurveOverlay<'a>) {
        let marker = self
            .characteristics
            .as_ref()
            .map(|c| (x, pick(c), self.overlay_characteristics.as_ref().map(&pick)));
        let overlay = (!overlay.is_empty()).then(|| {
            (
                overlay,
                run_name(&self.settings),
                run_name(&self.overlay_settings()),
            )
        });
        (marker, overlay)
    }
}
