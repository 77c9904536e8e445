//! Golden cross-target test, wasm half: the engine compiled to WebAssembly reproduces the
//! characteristics committed in `tests/golden/characteristics.json` (written by the native
//! `tests/golden.rs`) to 1e-12 relative. Runs under `wasm-pack test --node crate`.
#![cfg(target_arch = "wasm32")]

#[path = "golden/common.rs"]
mod common;

use common::{compare, Golden, GOLDEN_JSON};
use vibromotor::{characteristics, history, Params, Settings};
use wasm_bindgen_test::wasm_bindgen_test;

fn params(v: &serde_json::Value) -> Params {
    serde_json::from_value(v.clone()).expect("params in the golden file")
}

fn settings(v: &serde_json::Value) -> Settings {
    serde_json::from_value(v.clone()).expect("settings in the golden file")
}

#[wasm_bindgen_test]
fn wasm_characteristics_match_native_golden() {
    let golden: Golden = serde_json::from_str(GOLDEN_JSON).expect("golden file parses");
    assert!(
        golden.cases.len() >= 4,
        "the golden file lists too few cases"
    );
    for case in &golden.cases {
        let c = characteristics(&params(&case.params), case.omega, &settings(&case.settings))
            .unwrap_or_else(|e| panic!("{}: the engine refused: {e}", case.name));
        let fresh = serde_json::to_value(c).unwrap();
        compare(&case.name, &case.characteristics, &fresh);
    }
}

#[wasm_bindgen_test]
fn wasm_history_matches_native_golden() {
    let golden: Golden = serde_json::from_str(GOLDEN_JSON).expect("golden file parses");
    let h = &golden.history;
    let fresh = history(
        &params(&h["params"]),
        h["omega"].as_f64().unwrap(),
        &settings(&h["settings"]),
        h["t_end"].as_f64().unwrap(),
        h["max_samples"].as_u64().unwrap() as usize,
    )
    .expect("history at the paper's values");
    compare(
        "history",
        &h["history"],
        &serde_json::to_value(fresh).unwrap(),
    );
}
