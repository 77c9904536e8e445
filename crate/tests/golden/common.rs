//! What the native (`golden.rs`) and wasm (`wasm_golden.rs`) golden tests share: the golden
//! file, its shape, and the comparison to 1e-12 relative.

use serde::Deserialize;
use serde_json::Value;

/// The golden file, relative to the crate's manifest directory.
#[allow(dead_code)]
pub const GOLDEN_PATH: &str = "tests/golden/characteristics.json";

/// The golden file's text, compiled into the test so the wasm build needs no file system.
pub const GOLDEN_JSON: &str = include_str!("characteristics.json");

/// Relative tolerance of every floating-point field.
pub const REL_TOL: f64 = 1e-12;

/// One pinned engine call and its output.
#[derive(Deserialize)]
#[allow(dead_code)]
pub struct Case {
    pub name: String,
    pub params: Value,
    pub settings: Value,
    pub omega: f64,
    pub characteristics: Value,
}

#[derive(Deserialize)]
#[allow(dead_code)]
pub struct Golden {
    pub cases: Vec<Case>,
    pub history: Value,
}

/// Asserts that `fresh` equals `golden` field by field: the same keys, integers and booleans
/// exactly, floats to [`REL_TOL`] relative, and non-finite floats (JSON null) on both sides.
/// Fields that are themselves relative residuals or changes (already near zero, so relative
/// comparison of them is meaningless) are compared to [`REL_TOL`] absolute.
pub fn compare(context: &str, golden: &Value, fresh: &Value) {
    let mut failures = Vec::new();
    walk(context, golden, fresh, &mut failures);
    assert!(
        failures.is_empty(),
        "{} field(s) differ from the golden file (after an intended change of the numerics \
         regenerate it: UPDATE_GOLDEN=1 cargo test -p vibromotor --test golden):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn walk(path: &str, golden: &Value, fresh: &Value, failures: &mut Vec<String>) {
    match (golden, fresh) {
        (Value::Object(g), Value::Object(f)) => {
            let mut gk: Vec<&String> = g.keys().collect();
            let mut fk: Vec<&String> = f.keys().collect();
            gk.sort();
            fk.sort();
            if gk != fk {
                failures.push(format!("{path}: keys {gk:?} in the file, {fk:?} computed"));
                return;
            }
            for (k, gv) in g {
                walk(&format!("{path}.{k}"), gv, &f[k], failures);
            }
        }
        (Value::Array(g), Value::Array(f)) => {
            if g.len() != f.len() {
                failures.push(format!(
                    "{path}: {} items in the file, {} computed",
                    g.len(),
                    f.len()
                ));
                return;
            }
            for (i, (gv, fv)) in g.iter().zip(f).enumerate() {
                walk(&format!("{path}[{i}]"), gv, fv, failures);
            }
        }
        (Value::Number(g), Value::Number(f)) => {
            if g.is_f64() || f.is_f64() {
                let (g, f) = (g.as_f64().unwrap(), f.as_f64().unwrap());
                let absolute = path.ends_with("energy_residual") || path.ends_with(".change");
                let scale = if absolute { 1.0 } else { g.abs().max(f.abs()) };
                if (g - f).abs() > REL_TOL * scale {
                    let rel = (g - f).abs() / g.abs().max(f.abs());
                    failures.push(format!(
                        "{path}: {g:e} in the file, {f:e} computed (rel. {rel:.2e})"
                    ));
                }
            } else if g != f {
                failures.push(format!("{path}: {g} in the file, {f} computed"));
            }
        }
        (g, f) if g == f => {}
        (g, f) => failures.push(format!("{path}: {g} in the file, {f} computed")),
    }
}
