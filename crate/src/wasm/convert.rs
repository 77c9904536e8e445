//! Conversions between the engine's types and JavaScript values, and the small computations
//! the bindings compose from engine calls (packing, the steady orbit).

use wasm_bindgen::prelude::*;

use crate::{
    history, Characteristics, Error, History, Initial, Input, Method, Model, Params, Settings,
    WarmStart,
};

/// An engine error as a JavaScript `Error` carrying the engine's readable message. A step
/// budget's also carries its numbers (`name` "StepBudget", `needed`, `budget`), so the page can
/// give advice that fits its own controls.
pub(super) fn js_error(e: Error) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    if let Error::StepBudget { needed, budget } = e {
        error.set_name("StepBudget");
        let set = |k: &str, v: f64| js_sys::Reflect::set(&error, &k.into(), &v.into());
        // Setting a property of a fresh Error cannot fail; were it to, the message still holds.
        let _ = set("needed", needed).and(set("budget", budget as f64));
    }
    error.into()
}

/// A JavaScript value as the engine's loosely typed [`Input`]. Only values JSON cannot hold
/// (functions, symbols) fail here; `what` names the argument in the message.
fn input(value: JsValue, what: &str) -> Result<Input, JsValue> {
    serde_wasm_bindgen::from_value(value).map_err(|e| {
        let text = e.to_string();
        let text = text.strip_prefix("Error: ").unwrap_or(&text);
        js_message(&format!("the {what} must be a plain object: {text}"))
    })
}

/// The parameters from a JavaScript object, read strictly ([`Params::from_input`]): an
/// unknown field or a wrong type is refused with a message naming it. With `defaults_if_absent`
/// `undefined` and `null` mean the paper's parameters; otherwise they are refused.
pub(super) fn read_params(value: JsValue, defaults_if_absent: bool) -> Result<Params, JsValue> {
    let v = input(value, "parameters")?;
    if v == Input::Null && !defaults_if_absent {
        return Err(js_message(
            "the parameters must be an object, got undefined",
        ));
    }
    Params::from_input(&v).map_err(js_error)
}

/// The settings from a JavaScript object, read strictly as [`read_params`] reads parameters.
pub(super) fn read_settings(value: JsValue, defaults_if_absent: bool) -> Result<Settings, JsValue> {
    let v = input(value, "settings")?;
    if v == Input::Null && !defaults_if_absent {
        return Err(js_message("the settings must be an object, got undefined"));
    }
    Settings::from_input(&v).map_err(js_error)
}

/// A JavaScript `Error` with the given message.
pub(super) fn js_message(message: &str) -> JsValue {
    js_sys::Error::new(message).into()
}

/// A Rust value as a plain JavaScript object.
pub(super) fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let ser = serde_wasm_bindgen::Serializer::new().serialize_maps_as_objects(true);
    value
        .serialize(&ser)
        .map_err(|e| js_message(&format!("could not convert the result: {e}")))
}

/// The legend name of a run: its model, and its method where it is the exact one.
pub(super) fn run_name(settings: &Settings) -> &'static str {
    match (settings.model, settings.method) {
        (Model::Penalty, Method::Newmark) => "penalty model (paper)",
        (Model::Clutch, Method::Newmark) => "ideal clutch (λ → ∞)",
        (Model::Penalty, Method::Exact) => "penalty model, exact",
        (Model::Clutch, Method::Exact) => "ideal clutch, exact",
    }
}

/// The characteristics as a plain object, with `dt_exceeds_chatter_bound` added so the page
/// need not compare the numbers itself.
pub(super) fn characteristics_object(c: &Characteristics) -> Result<JsValue, JsValue> {
    let obj = to_js(c)?;
    js_sys::Reflect::set(
        &obj,
        &"dt_exceeds_chatter_bound".into(),
        &c.dt_exceeds_chatter_bound().into(),
    )?;
    Ok(obj)
}

/// Samples of the steady orbit drawn in the phase portrait.
const ORBIT_SAMPLES: usize = 400;

/// One steady period, integrated by the engine from the period-boundary state `warm` that
/// `characteristics_from` reached (the load's phase is zero there, as at t = 0). u2 is reset to
/// zero: it drifts, and the phase portrait does not use it.
pub(super) fn steady_orbit(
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
pub(super) fn pack_history(h: &History) -> Vec<f64> {
    let mut out = Vec::with_capacity(6 * h.len());
    for block in [&h.t, &h.u1, &h.u2, &h.v1, &h.v2] {
        out.extend_from_slice(block);
    }
    out.extend(h.engaged.iter().map(|&e| if e { 1.0 } else { 0.0 }));
    out
}
