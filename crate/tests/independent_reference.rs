//! The engine against an independent solver: scipy's DOP853 with event location
//! (tests/reference/scipy_reference.py, its results in tests/reference/scipy.json). The
//! accuracy tests compare the engine with itself at a finer step; this catches a bias of the
//! model or the quadratures that refinement cannot.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::paper;
use vibromotor::{characteristics, Model, Settings};

fn check(model: Model, key: &str, settings: Settings, tolerance: f64) {
    let data: serde_json::Value =
        serde_json::from_str(include_str!("reference/scipy.json")).unwrap();
    let records = data[key].as_array().unwrap();
    assert!(records.len() >= 4);
    for r in records {
        let omega = r["omega"].as_f64().unwrap();
        let c = characteristics(&paper(), omega, &Settings { model, ..settings }).unwrap();
        for (name, got) in [
            ("mean_v2", c.mean_v2),
            ("a_n", c.a_n),
            ("a_v", c.a_v),
            ("eta", c.eta),
        ] {
            let want = r[name].as_f64().unwrap();
            let err = (got / want - 1.0).abs();
            assert!(
                err < tolerance,
                "{key} ω = {omega}: {name} = {got} vs scipy {want} (rel {err:e})"
            );
        }
    }
}

#[test]
fn penalty_defaults_agree_with_scipy_to_the_accuracy_target() {
    check(Model::Penalty, "penalty", Settings::default(), 1e-4);
}

#[test]
fn clutch_defaults_agree_with_scipy_to_the_accuracy_target() {
    check(Model::Clutch, "clutch", Settings::default(), 1e-4);
}

#[test]
fn both_models_converge_to_scipy_as_dt_shrinks() {
    let fine = Settings {
        dt: Some(0.0005),
        tolerance: 1e-11,
        ..Settings::default()
    };
    check(Model::Penalty, "penalty", fine, 1e-6);
    check(Model::Clutch, "clutch", fine, 1e-6);
}
