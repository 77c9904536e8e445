//! WebAssembly bindings: a thin layer over the engine for the interactive page.
//!
//! # JavaScript API
//!
//! ```js
//! import init, { Simulator, sweep_packed, last_panic } from './pkg/vibromotor.js';
//! await init();                       // also installs the panic hook (panics → console.error;
//!                                     //   last_panic() returns the message, or undefined)
//! const sim = new Simulator();        // the paper's parameters (13)–(14), ω = 0.1
//! sim.set_params({ mu: 2, lambda: 100, initial: { v1: 0.05 } }); // missing fields: defaults
//! sim.set_settings({ model: 'penalty', dt: null });   // 'penalty' | 'clutch'; dt null = automatic
//! sim.set_omega(0.1);
//! sim.set_overlay(true);              // also compute the other model (ideal clutch) alongside
//! sim.params(); sim.settings(); sim.omega();          // the values in effect, as plain objects
//! const s = sim.run_history(628.3, 4000);  // t_end, max samples → { dt, stride, samples, t_end,
//!                                          //   chatter_bound, dt_exceeds_chatter_bound }
//! const h = sim.history_series();     // Float64Array, 6 blocks of n: t, u1, u2, v1, v2, engaged(1/0)
//! sim.overlay_series();               // the same for the overlaid model (empty when none)
//! const c = sim.characteristics();    // every Characteristics field at the current ω
//!                                     //   (+ dt_exceeds_chatter_bound)
//! sim.overlay_characteristics();      // the overlaid model's, or undefined
//! sim.sweep(Float64Array.of(0.1, 1, 3)); // Float64Array, 8 blocks of n (see `sweep_packed`)
//! sim.draw_history(cU1, cU2, cV1, cV2, cW, t_from, t_to); // five <canvas>, the time window
//! sim.draw_phase(canvas);
//! sim.draw_curve(canvas, 'eta', omegas, values, overlay_values, log_x); // kind: 'eta' |
//!                                     //   'mean_v2' | 'a_n' | 'a_v'; overlay may be empty
//! ```
//!
//! Every method that can fail throws a JavaScript `Error` whose message is the engine's
//! one-line description, e.g. "mu must be > 0, got -1"; the simulator then keeps its previous,
//! valid state. Series cross as one `Float64Array` per call; charts are drawn here, in Rust, on
//! the canvases the page passes, so no series has to cross at all to be drawn.

mod sweep;

pub use sweep::sweep_packed;

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::charts::curve::{self, Curve, Kind};
use crate::charts::history::{self as time_chart, Series, TimeChart};
use crate::charts::phase::{self, Orbit};
use crate::{characteristics_from, history, Characteristics, History, Initial, Model, WarmStart};
use crate::{Error, Params, Settings};

thread_local! {
    /// The message of the last panic, kept so the page can show it: JavaScript itself only
    /// sees an opaque "unreachable" trap.
    static LAST_PANIC: std::cell::RefCell<Option<String>> = const { std::cell::RefCell::new(None) };
}

/// Installs the panic hook: a panic in Rust reaches the console as a readable message (via
/// console_error_panic_hook) and is kept for [`last_panic`].
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error_panic_hook::hook(info);
        LAST_PANIC.with(|p| *p.borrow_mut() = Some(info.to_string()));
    }));
}

/// The message of the last panic in Rust, if any, so the page can show it instead of a dead
/// canvas.
#[wasm_bindgen]
pub fn last_panic() -> Option<String> {
    LAST_PANIC.with(|p| p.borrow().clone())
}

/// An engine error as a JavaScript `Error` carrying the engine's readable message.
fn js_error(e: Error) -> JsValue {
    js_sys::Error::new(&e.to_string()).into()
}

/// A JavaScript `Error` with the given message.
fn js_message(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// A Rust value as a plain JavaScript object.
fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let ser = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    value
        .serialize(&ser)
        .map_err(|e| js_message(&format!("could not convert the result: {e}")))
}

/// The legend name of a model.
fn model_name(model: Model) -> &'static str {
    match model {
        Model::Penalty => "penalty model (paper)",
        Model::Clutch => "ideal clutch (λ → ∞)",
    }
}

/// The characteristics as a plain object, with `dt_exceeds_chatter_bound` added so the page
/// need not compare the numbers itself.
fn characteristics_object(c: &Characteristics) -> Result<JsValue, JsValue> {
    let obj = to_js(c)?;
    js_sys::Reflect::set(
        &obj,
        &"dt_exceeds_chatter_bound".into(),
        &c.dt_exceeds_chatter_bound().into(),
    )?;
    Ok(obj)
}

/// One time-history panel: canvas, caption, axis label, values, overlaid values.
type Panel<'a> = (
    HtmlCanvasElement,
    &'a str,
    &'a str,
    &'a [f64],
    Option<&'a [f64]>,
);

/// Samples of the steady orbit drawn in the phase portrait.
const ORBIT_SAMPLES: usize = 400;

/// One steady period, integrated by the engine from the period-boundary state `warm` that
/// `characteristics_from` reached (the load's phase is zero there, as at t = 0). u2 is reset to
/// zero: it drifts, and the phase portrait does not use it.
fn steady_orbit(
    params: &Params,
    omega: f64,
    settings: &Settings,
    warm: WarmStart,
) -> Result<History, Error> {
    let [u1, _, v1, v2] = warm;
    let p = Params {
        initial: Initial {
            u1,
            u2: 0.0,
            v1,
            v2,
        },
        ..*params
    };
    history(
        &p,
        omega,
        settings,
        2.0 * std::f64::consts::PI / omega,
        ORBIT_SAMPLES,
    )
}

/// Packs a history as six consecutive blocks of n: t, u1, u2, v1, v2, engaged (1/0).
fn pack_history(h: &History) -> Vec<f64> {
    let mut out = Vec::with_capacity(6 * h.len());
    for block in [&h.t, &h.u1, &h.u2, &h.v1, &h.v2] {
        out.extend_from_slice(block);
    }
    out.extend(h.engaged.iter().map(|&e| if e { 1.0 } else { 0.0 }));
    out
}

/// The long-lived simulator the page holds: parameters, settings, ω, and the latest results,
/// so redraws need no data from JavaScript.
#[wasm_bindgen]
pub struct Simulator {
    params: Params,
    settings: Settings,
    omega: f64,
    overlay: bool,
    history: Option<History>,
    overlay_history: Option<History>,
    characteristics: Option<Characteristics>,
    overlay_characteristics: Option<Characteristics>,
    orbit: Option<History>,
    overlay_orbit: Option<History>,
}

impl Default for Simulator {
    fn default() -> Self {
        Self::new()
    }
}

impl Simulator {
    /// The settings of the overlaid model: the same numerics, the other model.
    fn overlay_settings(&self) -> Settings {
        let model = match self.settings.model {
            Model::Penalty => Model::Clutch,
            Model::Clutch => Model::Penalty,
        };
        Settings {
            model,
            ..self.settings
        }
    }

    /// Forgets results computed with older inputs.
    fn invalidate(&mut self) {
        self.history = None;
        self.overlay_history = None;
        self.characteristics = None;
        self.overlay_characteristics = None;
        self.orbit = None;
        self.overlay_orbit = None;
    }
}

#[wasm_bindgen]
impl Simulator {
    /// A simulator with the paper's parameters (13), initial conditions (14), the default
    /// settings and ω = 0.1 (the paper's Fig. 1).
    #[wasm_bindgen(constructor)]
    pub fn new() -> Simulator {
        Simulator {
            params: Params::default(),
            settings: Settings::default(),
            omega: 0.1,
            overlay: false,
            history: None,
            overlay_history: None,
            characteristics: None,
            overlay_characteristics: None,
            orbit: None,
            overlay_orbit: None,
        }
    }

    /// Sets the parameters from a plain object (`{ mu, h1, h2, n1, a, f2, lambda, initial: {
    /// u1, u2, v1, v2 } }`, missing fields default to the paper's). Invalid values are refused
    /// with the engine's message and the previous parameters stay in effect.
    pub fn set_params(&mut self, params: JsValue) -> Result<(), JsValue> {
        let p: Params = serde_wasm_bindgen::from_value(params)
            .map_err(|e| js_message(&format!("invalid parameters: {e}")))?;
        p.validate().map_err(js_error)?;
        self.params = p;
        self.invalidate();
        Ok(())
    }

    /// The parameters in effect, as a plain object.
    pub fn params(&self) -> Result<JsValue, JsValue> {
        to_js(&self.params)
    }

    /// Sets the numerical settings from a plain object (`{ model, switch_rule, dt, periods,
    /// tolerance, max_periods, accelerate, max_steps, … }`, missing fields default). Invalid
    /// settings are refused and the previous ones stay in effect.
    pub fn set_settings(&mut self, settings: JsValue) -> Result<(), JsValue> {
        let s: Settings = serde_wasm_bindgen::from_value(settings)
            .map_err(|e| js_message(&format!("invalid settings: {e}")))?;
        s.validate().map_err(js_error)?;
        self.settings = s;
        self.invalidate();
        Ok(())
    }

    /// The settings in effect, as a plain object.
    pub fn settings(&self) -> Result<JsValue, JsValue> {
        to_js(&self.settings)
    }

    /// Sets the excitation frequency ω; it must be finite and positive.
    pub fn set_omega(&mut self, omega: f64) -> Result<(), JsValue> {
        if !omega.is_finite() {
            return Err(js_error(Error::NotFinite {
                name: "omega",
                value: omega,
            }));
        }
        if omega <= 0.0 {
            return Err(js_error(Error::OutOfRange {
                name: "omega",
                value: omega,
                min: 0.0,
                strict: true,
            }));
        }
        self.omega = omega;
        self.invalidate();
        Ok(())
    }

    /// The excitation frequency ω in effect.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// Whether to compute the other model (the ideal clutch beside the penalty model, or the
    /// reverse) alongside, for overlaid charts.
    pub fn set_overlay(&mut self, on: bool) {
        self.overlay = on;
        self.invalidate();
    }

    /// Integrates from the initial conditions to `t_end`, keeping about `max_samples` samples,
    /// and returns a summary `{ dt, stride, samples, t_end, chatter_bound,
    /// dt_exceeds_chatter_bound }`. On an error the previous history stays.
    pub fn run_history(&mut self, t_end: f64, max_samples: usize) -> Result<JsValue, JsValue> {
        let h = history(&self.params, self.omega, &self.settings, t_end, max_samples)
            .map_err(js_error)?;
        let o = if self.overlay {
            let s = self.overlay_settings();
            Some(history(&self.params, self.omega, &s, t_end, max_samples).map_err(js_error)?)
        } else {
            None
        };
        let summary = js_sys::Object::new();
        let set = |k: &str, v: JsValue| js_sys::Reflect::set(&summary, &k.into(), &v);
        set("dt", h.dt.into())?;
        set("stride", (h.stride as f64).into())?;
        set("samples", (h.len() as f64).into())?;
        set("t_end", h.t.last().copied().unwrap_or(0.0).into())?;
        set("chatter_bound", h.chatter_bound.into())?;
        set("dt_exceeds_chatter_bound", (h.dt > h.chatter_bound).into())?;
        self.history = Some(h);
        self.overlay_history = o;
        Ok(summary.into())
    }

    /// The latest history as one `Float64Array` of six blocks of n samples: t, u1, u2, du1/dt,
    /// du2/dt, engaged (1 or 0). Empty before the first `run_history`.
    pub fn history_series(&self) -> Vec<f64> {
        self.history.as_ref().map(pack_history).unwrap_or_default()
    }

    /// The overlaid model's latest history, packed like `history_series`; empty without one.
    pub fn overlay_series(&self) -> Vec<f64> {
        self.overlay_history
            .as_ref()
            .map(pack_history)
            .unwrap_or_default()
    }

    /// The steady-state characteristics at the current ω (every field of the engine's
    /// `Characteristics`), computed now and kept for the curve markers.
    pub fn characteristics(&mut self) -> Result<JsValue, JsValue> {
        let (c, warm) = characteristics_from(&self.params, self.omega, &self.settings, None)
            .map_err(js_error)?;
        let o = if self.overlay {
            let s = self.overlay_settings();
            Some(characteristics_from(&self.params, self.omega, &s, None).map_err(js_error)?)
        } else {
            None
        };
        // The steady orbit is only decoration for the phase portrait: should it fail (a step
        // budget), the portrait falls back to the run's last period.
        self.orbit = steady_orbit(&self.params, self.omega, &self.settings, warm).ok();
        self.overlay_orbit = o.and_then(|(_, w)| {
            steady_orbit(&self.params, self.omega, &self.overlay_settings(), w).ok()
        });
        self.characteristics = Some(c);
        self.overlay_characteristics = o.map(|(c, _)| c);
        characteristics_object(&c)
    }

    /// The overlaid model's characteristics from the last `characteristics()` call, or
    /// `undefined` when not overlaying.
    pub fn overlay_characteristics(&self) -> Result<JsValue, JsValue> {
        match &self.overlay_characteristics {
            Some(c) => characteristics_object(c),
            None => Ok(JsValue::UNDEFINED),
        }
    }

    /// The characteristics at each of `omegas` with the current parameters and settings, on
    /// this thread (the page uses Web Workers instead), packed as `sweep_packed` does.
    pub fn sweep(&self, omegas: &[f64]) -> Result<Vec<f64>, JsValue> {
        // The same packing as the workers' `sweep_packed`, so the two never disagree.
        sweep_packed(to_js(&self.params)?, to_js(&self.settings)?, omegas)
            .map_err(|e| js_message(&e.as_string().unwrap_or_else(|| format!("{e:?}"))))
    }

    /// Draws the five time histories of the paper's Fig. 1–2 (u1, u2, du1/dt, du2/dt and
    /// du1/dt − du2/dt) on five canvases over the window [t_from, t_to], the coupling's engaged
    /// intervals shaded and the overlaid model, if any, in a second colour.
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
    ) -> Result<(), JsValue> {
        let h = self
            .history
            .as_ref()
            .ok_or_else(|| js_message("no history yet: call run_history first"))?;
        let o = self.overlay_history.as_ref();
        let rel =
            |h: &History| -> Vec<f64> { h.v1.iter().zip(&h.v2).map(|(a, b)| a - b).collect() };
        let (hw, ow) = (rel(h), o.map(rel));
        let charts: [Panel; 5] = [
            (
                u1,
                "u1 — displacement of mass 1 (the vibrating mass)",
                "u1",
                &h.u1,
                o.map(|o| &o.u1[..]),
            ),
            (
                u2,
                "u2 — displacement of mass 2 (the translating mass)",
                "u2",
                &h.u2,
                o.map(|o| &o.u2[..]),
            ),
            (
                v1,
                "du1/dt — velocity of mass 1",
                "du1/dt",
                &h.v1,
                o.map(|o| &o.v1[..]),
            ),
            (
                v2,
                "du2/dt — velocity of mass 2",
                "du2/dt",
                &h.v2,
                o.map(|o| &o.v2[..]),
            ),
            (
                w,
                "du1/dt − du2/dt — relative velocity (shaded: coupling engaged)",
                "du1/dt − du2/dt",
                &hw,
                ow.as_deref(),
            ),
        ];
        for (canvas, title, y_desc, y, oy) in charts {
            let overlay = match (o, oy) {
                (Some(o), Some(oy)) => Some(Series { t: &o.t, y: oy }),
                _ => None,
            };
            time_chart::draw(
                canvas,
                &TimeChart {
                    title,
                    y_desc,
                    primary: Series { t: &h.t, y },
                    engaged: &h.engaged,
                    overlay,
                    window: (t_from, t_to),
                },
            )?;
        }
        Ok(())
    }

    /// Draws the phase portrait of mass 1 (du1/dt against u1): the latest history pale and the
    /// steady orbit found by the last `characteristics()` call bold (the history's last period
    /// when there is none).
    pub fn draw_phase(&self, canvas: HtmlCanvasElement) -> Result<(), JsValue> {
        let h = self
            .history
            .as_ref()
            .ok_or_else(|| js_message("no history yet: call run_history first"))?;
        fn orbit<'a>(h: &'a History, steady: Option<&'a History>, m: Model) -> Orbit<'a> {
            Orbit {
                t: &h.t,
                u1: &h.u1,
                v1: &h.v1,
                steady: steady.map(|s| (&s.u1[..], &s.v1[..])),
                name: model_name(m),
            }
        }
        let primary = orbit(h, self.orbit.as_ref(), self.settings.model);
        let overlay = self.overlay_history.as_ref().map(|o| {
            orbit(
                o,
                self.overlay_orbit.as_ref(),
                self.overlay_settings().model,
            )
        });
        let period = 2.0 * std::f64::consts::PI / self.omega;
        phase::draw(canvas, primary, overlay, period)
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
        let kind = Kind::parse(kind)?;
        let pick = |c: &Characteristics| match kind {
            Kind::MeanV2 => c.mean_v2,
            Kind::An => c.a_n,
            Kind::Av => c.a_v,
            Kind::Eta => c.eta,
        };
        let marker = self.characteristics.as_ref().map(|c| {
            (
                self.omega,
                pick(c),
                self.overlay_characteristics.as_ref().map(pick),
            )
        });
        let overlay = (!overlay.is_empty()).then(|| {
            (
                overlay,
                model_name(self.settings.model),
                model_name(self.overlay_settings().model),
            )
        });
        curve::draw(
            canvas,
            &Curve {
                kind,
                omegas,
                values,
                overlay,
                log_x,
                marker,
            },
        )
    }
}
