//! The sweep binding used by the Web Worker pool (`www/sweep-pool.js`): one flat `Float64Array`
//! per call, so that a worker can hand its result to the page as a transferable buffer instead
//! of a structure that would be cloned field by field.

use wasm_bindgen::prelude::*;

use super::convert::{js_error, read_params, read_settings};
use crate::{sweep_omegas, Params, Settings, Sweep};

/// The number of blocks [`sweep_packed`] returns, each `omegas.len()` long, in this order:
/// omega, mean_v2, a_n, a_v, eta, energy_residual, periods, converged (1 or 0).
pub const BLOCKS: usize = 8;

/// Lays a sweep out as [`BLOCKS`] consecutive blocks of `n` values, with `extra` more slots at
/// the end left zero for the caller.
fn pack(sweep: &Sweep, extra: usize) -> Vec<f64> {
    let n = sweep.omega.len();
    let mut out = Vec::with_capacity(BLOCKS * n + extra);
    out.extend_from_slice(&sweep.omega);
    out.extend_from_slice(&sweep.mean_v2);
    out.extend_from_slice(&sweep.a_n);
    out.extend_from_slice(&sweep.a_v);
    out.extend_from_slice(&sweep.eta);
    out.extend_from_slice(&sweep.energy_residual);
    out.extend(sweep.periods.iter().map(|&p| f64::from(p)));
    out.extend(sweep.converged.iter().map(|&c| if c { 1.0 } else { 0.0 }));
    out.resize(BLOCKS * n + extra, 0.0);
    out
}

/// Runs the engine's sweep, turning its error into the JavaScript `Error` the page shows.
fn run(params: JsValue, settings: JsValue, omegas: &[f64]) -> Result<Sweep, JsValue> {
    let (params, settings) = (read_params(params, true)?, read_settings(settings, true)?);
    sweep_omegas(&params, omegas, &settings).map_err(js_error)
}

/// The packed sweep of the simulator's own parameters and settings, as [`sweep_packed`] packs it.
pub(super) fn packed(
    params: &Params,
    settings: &Settings,
    omegas: &[f64],
) -> Result<Vec<f64>, JsValue> {
    Ok(pack(
        &sweep_omegas(params, omegas, settings).map_err(js_error)?,
        0,
    ))
}

/// The characteristics at each of `omegas`, as `8·n` numbers: eight consecutive blocks of `n`
/// (omega, mean_v2, a_n, a_v, eta, energy_residual, periods, converged as 1/0).
///
/// `params` and `settings` are plain objects (missing fields default to the paper's values;
/// `undefined` or `null` for either means all defaults); an invalid value is refused with the
/// engine's one-line message, e.g. "mu must be > 0, got -1", and an unknown field or a wrong
/// type with one naming the field.
#[wasm_bindgen]
pub fn sweep_packed(
    params: JsValue,
    settings: JsValue,
    omegas: &[f64],
) -> Result<Vec<f64>, JsValue> {
    Ok(pack(&run(params, settings, omegas)?, 0))
}

/// As [`sweep_packed`], with one more number at the end: the integration steps taken in all,
/// substeps included. The worker pool uses it to report steps per second without repeating the
/// engine's step rule.
#[wasm_bindgen]
pub fn sweep_packed_steps(
    params: JsValue,
    settings: JsValue,
    omegas: &[f64],
) -> Result<Vec<f64>, JsValue> {
    let sweep = run(params, settings, omegas)?;
    let mut out = pack(&sweep, 1);
    let last = out.len() - 1;
    // Step counts stay far below 2⁵³, so the conversion is exact.
    out[last] = sweep.steps as f64;
    Ok(out)
}
