//! The design maps' bindings: rows of a map for the workers (`map_packed`), and the map chart
//! on the simulator, which knows the current state to mark.

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use super::convert::{js_error, js_message, read_params, read_settings};
use super::Simulator;
use crate::charts::curve::Kind;
use crate::charts::map::{self, MapChart};
use crate::charts::value;
use crate::{map_row, Input, MapSpec};

/// The fields of each map cell, in the order of [`map_packed`]'s blocks.
pub const MAP_BLOCKS: usize = 7;

fn read_spec(spec: JsValue) -> Result<MapSpec, JsValue> {
    let input: Input = serde_wasm_bindgen::from_value(spec)
        .map_err(|e| js_message(&format!("the map must be a plain object: {e}")))?;
    MapSpec::from_input(&input).map_err(js_error)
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

#[wasm_bindgen]
impl Simulator {
    /// Draws a map of one characteristic (`quantity`: "eta", "mean_v2", "a_n" or "a_v") over
    /// the grid `spec`, its `values` row-major (NaN where a cell is not computed yet), with
    /// contour lines if asked, the current state ringed and the cell with the largest value
    /// marked. Returns `{ left, top, right, bottom }` of the cells in device pixels, and
    /// `best: { index, x, y, value }` (undefined when no cell has a value).
    pub fn draw_map(
        &self,
        canvas: HtmlCanvasElement,
        spec: JsValue,
        values: &[f64],
        quantity: &str,
        contours: bool,
    ) -> Result<JsValue, JsValue> {
        let spec = read_spec(spec)?;
        let kind = Kind::parse(quantity)?;
        let (x, y) = (spec.x.values(), spec.y.values());
        let best = values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, &v)| (k, x[k % x.len().max(1)], y[k / x.len().max(1)], v));
        let words = best.map(|(k, bx, by, v)| {
            let text = format!(
                "largest {} = {} at {} = {}, {} = {}",
                kind.symbol(),
                value(v),
                spec.x.axis.name(),
                value(bx),
                spec.y.axis.name(),
                value(by)
            );
            (k, text)
        });
        let title = format!(
            "{} over {} and {}",
            kind.symbol(),
            spec.x.axis.name(),
            spec.y.axis.name()
        );
        let chart = MapChart {
            title: &title,
            x: &x,
            x_log: spec.x.log,
            y: &y,
            y_log: spec.y.log,
            x_desc: spec.x.axis.caption(),
            y_desc: spec.y.axis.caption(),
            values,
            symbol: kind.symbol(),
            contours,
            current: Some((
                spec.x.axis.get(&self.params, self.omega),
                spec.y.axis.get(&self.params, self.omega),
            )),
            best: words,
        };
        let placed = map::draw(canvas, &chart)?;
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
}
