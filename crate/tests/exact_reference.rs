//! The exact integrator against an independent solution of the same model: closed-form modal
//! solutions in 40-digit arithmetic by mpmath (tests/reference/exact_mpmath.py, its results in
//! exact_mpmath.json), for the paper's parameters and the six other sets of `known::sensible`,
//! penalty and clutch, ω from 0.05 to 5, and λ up to 1e6.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use serde_json::Value;
use vibromotor::{characteristics, Initial, Method, Model, Params, Settings};

fn cases() -> Vec<Value> {
    let data: Value = serde_json::from_str(include_str!("reference/exact_mpmath.json")).unwrap();
    data["cases"].as_array().unwrap().clone()
}

fn params(c: &Value) -> Params {
    let p = &c["params"];
    let f = |k: &str| p[k].as_f64().unwrap();
    Params {
        mu: f("mu"),
        h1: f("h1"),
        h2: f("h2"),
        n1: f("n1"),
        a: f("a"),
        f2: f("f2"),
        lambda: f("lambda"),
        initial: Initial::default(),
    }
}

fn model(c: &Value) -> Model {
    match c["model"].as_str().unwrap() {
        "clutch" => Model::Clutch,
        _ => Model::Penalty,
    }
}

#[test]
fn exact_characteristics_match_the_independent_reference_to_1e_10() {
    let mut worst = (0.0f64, String::new());
    let mut worst_residual = 0.0f64;
    let all = cases();
    assert!(all.len() >= 200, "{} cases", all.len());
    for case in &all {
        let s = Settings {
            model: model(case),
            method: Method::Exact,
            ..Settings::default()
        };
        let omega = case["omega"].as_f64().unwrap();
        let name = format!("{} {} ω = {omega}", case["set"], case["model"]);
        let c = characteristics(&params(case), omega, &s).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(c.converged, "{name}: {c:?}");
        for (field, got) in [
            ("mean_v2", c.mean_v2),
            ("a_v", c.a_v),
            ("eta", c.eta),
            ("a_n", c.a_n),
        ] {
            let want = case[field].as_f64().unwrap();
            let err = (got / want - 1.0).abs();
            if err > worst.0 {
                worst = (err, format!("{name}: {field} {got} vs {want}"));
            }
        }
        if c.energy_residual.abs() > 1e-13 || c.periods > 12 {
            println!(
                "{name}: residual {:e} change {:e} periods {}",
                c.energy_residual, c.change, c.periods
            );
        }
        worst_residual = worst_residual.max(c.energy_residual.abs());
    }
    println!(
        "worst relative error {:.2e} ({}), worst energy residual {worst_residual:.2e}",
        worst.0, worst.1
    );
    assert!(
        worst.0 <= 1e-10,
        "worst relative error {:e}: {}",
        worst.0,
        worst.1
    );
    assert!(
        worst_residual <= 1e-12,
        "worst energy residual {worst_residual:e}"
    );
}
