//! The design maps' rows for the workers (`map_packed`), and the grid's check and values for
//! the page (`map_axes`); the map chart is the simulator's (`draw.rs`), which knows the current
//! state to mark.

use wasm_bindgen::prelude::*;

use super::convert::{js_error, js_message, read_params, read_settings, to_js};
use crate::{map_row, DriveMapSpec, Input, MapSpec};

/// The fields of each map cell, in the order of [`map_packed`]'s blocks.
pub const MAP_BLOCKS: usize = 7;

/// A map's grid as loosely typed input, from a JavaScript object.
fn map_input(spec: JsValue) -> Result<Input, JsValue> {
    serde_wasm_bindgen::from_value(spec)
        .map_err(|e| js_message(&format!("the map must be a plain object: {e}")))
}

/// A map's grid from a JavaScript object, read strictly.
pub(super) fn read_spec(spec: JsValue) -> Result<MapSpec, JsValue> {
    MapSpec::from_input(&map_input(spec)?).map_err(js_error)
}

/// A real drive's map grid (SI axes) from a JavaScript object, read strictly.
pub(super) fn read_drive_spec(spec: JsValue) -> Result<DriveMapSpec, JsValue> {
    DriveMapSpec::from_input(&map_input(spec)?).map_err(js_error)
}

/// Rows `row_from..row_to` of the map `spec` (`{ x: { axis, min, max, points, log }, y: {…} }`,
/// axes "omega", "mu", "h1", "h2", "h", "n1", "a", "f2", "lambda") at the parameters, settings
/// and ω given (ω where neither axis is ω): seven blocks of (rows × x points) values —
/// mean_v2, a_n, a_v, eta, energy_residual, periods, converged (1/0) — row-major, then the work
/// done. A bad grid is refused with a message naming what is wrong.
#[wasm_bindgen]
pub fn map_packed(
    params: JsValue,
    settings: JsValue,
    omega: f64,
    spec: JsValue,
    row_from: usize,
    row_to: usize,
) -> Result<Vec<f64>, JsValue> {
    let (params, settings) = (read_params(params, true)?, read_settings(settings, true)?);
    let spec = read_spec(spec)?;
    spec.validate(&params, omega).map_err(js_error)?;
    if row_from >= row_to || row_to > spec.y.points {
        return Err(js_message(&format!(
            "rows must satisfy 0 ≤ row_from < row_to ≤ {}, got {row_from} … {row_to}",
            spec.y.points
        )));
    }
    let n = (row_to - row_from) * spec.x.points;
    let mut blocks: Vec<Vec<f64>> = (0..MAP_BLOCKS).map(|_| Vec::with_capacity(n)).collect();
    let mut steps = 0u64;
    for j in row_from..row_to {
        let row = map_row(&params, omega, &spec, &settings, j).map_err(js_error)?;
        blocks[0].extend_from_slice(&row.mean_v2);
        blocks[1].extend_from_slice(&row.a_n);
        blocks[2].extend_from_slice(&row.a_v);
        blocks[3].extend_from_slice(&row.eta);
        blocks[4].extend_from_slice(&row.energy_residual);
        blocks[5].extend(row.periods.iter().map(|&p| f64::from(p)));
        blocks[6].extend(row.converged.iter().map(|&c| if c { 1.0 } else { 0.0 }));
        steps += row.steps;
    }
    let mut out: Vec<f64> = blocks.concat();
    // Work counts stay far below 2⁵³, so the conversion is exact.
    out.push(steps as f64);
    Ok(out)
}

/// The values along the axes of the map `spec` at the parameters and ω given — x's `points`
/// values, then y's — after the checks [`map_packed`] makes. The page asks it before it sends
/// the workers any rows, so that a bad grid is refused at its field with the engine's message
/// and nothing is computed; and it reads the cells' coordinates from it, so that a click sets
/// exactly the values the engine computed the cell at (the log spacing's `exp` and `ln` are
/// the engine's own, `math.rs`, not the browser's).
#[wasm_bindgen]
pub fn map_axes(params: JsValue, omega: f64, spec: JsValue) -> Result<Vec<f64>, JsValue> {
    let params = read_params(params, true)?;
    let spec = read_spec(spec)?;
    spec.validate(&params, omega).map_err(js_error)?;
    let mut out = spec.x.values();
    out.extend(spec.y.values());
    Ok(out)
}

/// The paper's grid (`{ x: { axis, min, max, points, log }, y }`, as [`map_packed`] takes it)
/// of a real drive's map `spec` in SI — axes "freq" (Hz), "m2" (kg), "c1", "c2", "c",
/// "clambda" (N·s/m), "k" (N/m, logarithmic only), "F0", "F2" (N) — for the drive of
/// vibrating mass `m1` (kg) whose paper parameters are `params` at ω. Refused, with a message
/// in SI ("m2 must be > 0 kg, got 0"), whatever the paper's grid would refuse.
#[wasm_bindgen]
pub fn drive_map_spec(
    params: JsValue,
    omega: f64,
    spec: JsValue,
    m1: f64,
) -> Result<JsValue, JsValue> {
    let params = read_params(params, true)?;
    let spec = read_drive_spec(spec)?;
    to_js(&spec.to_paper(&params, omega, m1).map_err(js_error)?)
}

/// The SI values along the axes of a real drive's map `spec` — x's `points`, then y's — the
/// coordinates its cells are shown and set at.
#[wasm_bindgen]
pub fn drive_map_values(spec: JsValue) -> Result<Vec<f64>, JsValue> {
    let (mut out, y) = read_drive_spec(spec)?.values().map_err(js_error)?;
    out.extend(y);
    Ok(out)
}

/// The SI grid over the ranges of the paper's grid `spec` for a drive of vibrating mass `m1`
/// (kg): what a switch of unit systems makes of a map's settings (n1's axis becomes k's,
/// logarithmic).
#[wasm_bindgen]
pub fn drive_map_of(spec: JsValue, m1: f64) -> Result<JsValue, JsValue> {
    let spec = read_spec(spec)?;
    spec.x.validate("x").map_err(js_error)?;
    spec.y.validate("y").map_err(js_error)?;
    crate::Drive::from_params(&crate::Params::default(), m1)
        .validate()
        .map_err(js_error)?;
    to_js(&DriveMapSpec::of_paper(&spec, m1))
}
