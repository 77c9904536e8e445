//! Physical units for the page: a drive in kg, N/m, N·s/m, N to the paper's parameters and
//! back, and characteristics to the drive's speed and powers — the engine's `Drive` and
//! `Performance`, so the page converts nothing itself.

use wasm_bindgen::prelude::*;

use super::convert::{js_error, js_message, to_js};
use crate::{freq_of, omega_of, Drive, Input, Params, Performance};

fn input(value: JsValue, what: &str) -> Result<Input, JsValue> {
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| js_message(&format!("the {what} must be a plain object: {e}")))
}

/// The paper's parameters of a drive `{ m1, m2, k, c1, c2, clambda, F0, F2, initial }` (SI;
/// missing fields: the paper's values for that m1). An unphysical drive is refused with a
/// message naming the quantity and its unit (e.g. "m1 must be > 0 kg, got 0").
#[wasm_bindgen]
pub fn drive_params(drive: JsValue) -> Result<JsValue, JsValue> {
    let d = Drive::from_input(&input(drive, "drive")?).map_err(js_error)?;
    to_js(&d.params().map_err(js_error)?)
}

/// The drive of vibrating mass `m1` (kg) whose per-unit-mass parameters are `params`.
#[wasm_bindgen]
pub fn drive_of(params: JsValue, m1: f64) -> Result<JsValue, JsValue> {
    let p = Params::from_input(&input(params, "parameters")?).map_err(js_error)?;
    to_js(&Drive::from_params(&p, m1))
}

/// A drive's performance `{ freq_hz, speed_m_s, useful_work_j, power_w, input_power_w, eta }`
/// at ω from characteristics (`mean_v2`, `a_n`, `a_v`, `eta`), its vibrating mass `m1` (kg).
#[wasm_bindgen]
pub fn performance(
    omega: f64,
    mean_v2: f64,
    a_n: f64,
    a_v: f64,
    eta: f64,
    m1: f64,
) -> Result<JsValue, JsValue> {
    to_js(&Performance::new(omega, mean_v2, a_n, a_v, eta, m1))
}

/// ω = 2πf of a frequency `freq` in Hz; f ≤ 0 or not a number is refused naming f and its
/// unit ("f must be > 0 Hz, got 0").
#[wasm_bindgen]
pub fn omega_of_freq(freq: f64) -> Result<f64, JsValue> {
    omega_of(freq).map_err(js_error)
}

/// f = ω/2π in Hz of an angular frequency `omega`.
#[wasm_bindgen]
pub fn freq_of_omega(omega: f64) -> f64 {
    freq_of(omega)
}

/// A whole curve's performance at once, for a drive of vibrating mass `m1` (kg): from the
/// characteristics at `omegas` (the blocks of a sweep) to one `Float64Array` of 6 blocks of n —
/// freq_hz, speed_m_s, useful_work_j, power_w, input_power_w, eta — each point by
/// [`Performance::new`], so the page converts no number itself.
#[wasm_bindgen]
pub fn performance_packed(
    omegas: &[f64],
    mean_v2: &[f64],
    a_n: &[f64],
    a_v: &[f64],
    eta: &[f64],
    m1: f64,
) -> Result<Vec<f64>, JsValue> {
    let n = omegas.len();
    if [mean_v2.len(), a_n.len(), a_v.len(), eta.len()] != [n; 4] {
        return Err(js_message(&format!(
            "performance_packed needs {n} values of each characteristic, one per ω"
        )));
    }
    let mut out = vec![0.0; 6 * n];
    for i in 0..n {
        let p = Performance::new(omegas[i], mean_v2[i], a_n[i], a_v[i], eta[i], m1);
        for (b, v) in p.values().into_iter().enumerate() {
            out[b * n + i] = v;
        }
    }
    Ok(out)
}
