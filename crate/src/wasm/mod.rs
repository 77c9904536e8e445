//! WebAssembly bindings: a thin layer over the engine for the interactive page.
//!
//! # JavaScript API
//!
//! ```js
//! import init, { Simulator, sweep_packed, last_panic } from './pkg/vibromotor.js';
//! await init();                       // also installs the panic hook (panics → console.error;
//!                                     //   last_panic() returns the message, or undefined)
//! const sim = new Simulator();        // the paper's parameters (13)–(14), ω = 0.1
//! sim.set_params({ mu: 2, lambda: 100, initial: { v1: 0.05 } }); // missing fields: defaults;
//!                                     //   unknown fields and wrong types are refused by name
//! sim.set_settings({ model: 'penalty', method: 'newmark', dt: null }); // model 'penalty' |
//!                                     //   'clutch'; method 'newmark' | 'exact'; dt null = automatic
//! sim.set_omega(0.1);
//! sim.set_overlay(true);              // also compute the other model (ideal clutch) alongside
//! sim.set_comparison('method');       // or the other method: 'none' | 'model' | 'method'
//! sim.exact_characteristics();        // the exact method's at the current state (for
//!                                     //   Newmark's error), after characteristics()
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
//!                                     //   → [left, right] of the plot area in device pixels
//! sim.draw_phase(canvas);
//! sim.draw_curve(canvas, 'eta', omegas, values, overlay_values, log_x); // kind: 'eta' |
//!                                     //   'mean_v2' | 'a_n' | 'a_v'; overlay may be empty
//! ```
//!
//! Every method that can fail throws a JavaScript `Error` whose message is the engine's
//! one-line description, e.g. "mu must be > 0, got -1", `unknown field "lamda" in the
//! parameters (did you mean "lambda"?)` or `mu must be a number, got "abc"`; the simulator then
//! keeps its previous, valid state. Series cross as one `Float64Array` per call; charts are drawn here, in Rust, on
//! the canvases the page passes, so no series has to cross at all to be drawn.

mod convert;
mod draw;
mod map;
mod sweep;
mod units;

pub use map::{drive_map_of, drive_map_spec, drive_map_values, map_axes, map_packed};
pub use sweep::sweep_packed;
pub use units::{drive_of, drive_params, performance};

use wasm_bindgen::prelude::*;

use crate::{characteristics_from, check_omega, history, Characteristics, History, Method, Model};
use crate::{Params, Settings};
use convert::{
    characteristics_object, js_error, js_message, pack_history, read_params, read_settings,
    steady_orbit, to_js,
};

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

/// The long-lived simulator the page holds: parameters, settings, ω, and the latest results,
/// so redraws need no data from JavaScript.
#[wasm_bindgen]
pub struct Simulator {
    params: Params,
    settings: Settings,
    omega: f64,
    comparison: Comparison,
    history: Option<History>,
    overlay_history: Option<History>,
    characteristics: Option<Characteristics>,
    overlay_characteristics: Option<Characteristics>,
    /// The exact method's characteristics at the current state, once asked for.
    exact: Option<Characteristics>,
    orbit: Option<History>,
    overlay_orbit: Option<History>,
    /// Whether the time histories are labelled in SI (s, m, m/s) rather than the paper's terms.
    si_labels: bool,
}

/// What is computed beside the run itself, for overlaid charts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Comparison {
    /// Nothing.
    None,
    /// The other model (the ideal clutch beside the penalty model, or the reverse).
    Model,
    /// The other method (exact beside Newmark, or the reverse).
    Method,
}

impl Default for Simulator {
    fn default() -> Self {
        Self::new()
    }
}

impl Simulator {
    /// The settings of the overlaid run: the other model, or the other method.
    fn overlay_settings(&self) -> Settings {
        let mut s = self.settings;
        match self.comparison {
            Comparison::Method => {
                s.method = match s.method {
                    Method::Newmark => Method::Exact,
                    Method::Exact => Method::Newmark,
                };
            }
            _ => {
                s.model = match s.model {
                    Model::Penalty => Model::Clutch,
                    Model::Clutch => Model::Penalty,
                };
            }
        }
        s
    }

    /// Settings for characteristics: the exact method takes no time step, so a dt set for
    /// Newmark is dropped rather than made the exact method's reporting grid (which would
    /// cost it a piece per grid step and gain nothing).
    fn for_characteristics(mut s: Settings) -> Settings {
        if s.method == Method::Exact {
            s.dt = None;
        }
        s
    }

    fn overlay(&self) -> bool {
        self.comparison != Comparison::None
    }

    /// Forgets results computed with older inputs.
    fn invalidate(&mut self) {
        self.history = None;
        self.overlay_history = None;
        self.characteristics = None;
        self.overlay_characteristics = None;
        self.exact = None;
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
            comparison: Comparison::None,
            history: None,
            overlay_history: None,
            characteristics: None,
            overlay_characteristics: None,
            exact: None,
            orbit: None,
            overlay_orbit: None,
            si_labels: false,
        }
    }

    /// Sets the parameters from a plain object (`{ mu, h1, h2, n1, a, f2, lambda, initial: {
    /// u1, u2, v1, v2 } }`, missing fields default to the paper's). Invalid values, unknown
    /// fields (`lamda`) and values of the wrong type are refused with a message naming the
    /// field, and the previous parameters stay in effect.
    pub fn set_params(&mut self, params: JsValue) -> Result<(), JsValue> {
        let p = read_params(params, false)?;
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
    /// tolerance, max_periods, accelerate, max_steps, warm_start }`, missing fields default).
    /// Invalid settings, unknown fields and wrong types are refused naming the field, and the
    /// previous settings stay in effect.
    pub fn set_settings(&mut self, settings: JsValue) -> Result<(), JsValue> {
        let s = read_settings(settings, false)?;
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
        check_omega(omega).map_err(js_error)?;
        self.omega = omega;
        self.invalidate();
        Ok(())
    }

    /// The excitation frequency ω in effect.
    pub fn omega(&self) -> f64 {
        self.omega
    }

    /// Whether to compute the other model (the ideal clutch beside the penalty model, or the
    /// reverse) alongside, for overlaid charts; `set_comparison('model')` by another name.
    pub fn set_overlay(&mut self, on: bool) {
        self.comparison = if on {
            Comparison::Model
        } else {
            Comparison::None
        };
        self.invalidate();
    }

    /// What to compute alongside the run for overlaid charts: "none", "model" (the other
    /// model) or "method" (the other method: the exact motion beside Newmark's, or the
    /// reverse).
    pub fn set_comparison(&mut self, kind: &str) -> Result<(), JsValue> {
        self.comparison = match kind {
            "none" => Comparison::None,
            "model" => Comparison::Model,
            "method" => Comparison::Method,
            other => {
                return Err(js_message(&format!(
                    "comparison must be one of \"none\", \"model\", \"method\", got {other:?}"
                )))
            }
        };
        self.invalidate();
        Ok(())
    }

    /// The characteristics at the current state computed exactly (the exact method, the same
    /// model), to measure Newmark's error against: `undefined` before `characteristics()`.
    /// Computed on the first call after each `characteristics()` and kept.
    pub fn exact_characteristics(&mut self) -> Result<JsValue, JsValue> {
        if self.characteristics.is_none() {
            return Ok(JsValue::UNDEFINED);
        }
        if self.exact.is_none() {
            let s = Self::for_characteristics(Settings {
                method: Method::Exact,
                ..self.settings
            });
            let (c, _) =
                characteristics_from(&self.params, self.omega, &s, None).map_err(js_error)?;
            self.exact = Some(c);
        }
        self.exact
            .as_ref()
            .map_or(Ok(JsValue::UNDEFINED), characteristics_object)
    }

    /// Integrates from the initial conditions to `t_end`, keeping about `max_samples` samples,
    /// and returns a summary `{ dt, stride, samples, t_end, chatter_bound,
    /// dt_exceeds_chatter_bound }`. On an error the previous history stays.
    pub fn run_history(&mut self, t_end: f64, max_samples: usize) -> Result<JsValue, JsValue> {
        let h = history(&self.params, self.omega, &self.settings, t_end, max_samples)
            .map_err(js_error)?;
        let o = if self.overlay() {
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
        let overlay_settings = Self::for_characteristics(self.overlay_settings());
        let o = if self.overlay() {
            let s = overlay_settings;
            Some(characteristics_from(&self.params, self.omega, &s, None).map_err(js_error)?)
        } else {
            None
        };
        // The steady orbit is only decoration for the phase portrait: should it fail (a step
        // budget), the portrait falls back to the run's last period.
        self.orbit = steady_orbit(&self.params, self.omega, &self.settings, warm).ok();
        self.overlay_orbit =
            o.and_then(|(_, w)| steady_orbit(&self.params, self.omega, &overlay_settings, w).ok());
        self.characteristics = Some(c);
        self.overlay_characteristics = o.map(|(c, _)| c);
        self.exact = (self.settings.method == Method::Exact).then_some(c);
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
        sweep::packed(&self.params, &self.settings, omegas)
    }
}
