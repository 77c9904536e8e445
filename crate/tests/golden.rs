//! Golden cross-target test, native half: the engine's characteristics at a few ω, computed
//! here, must equal those committed in `tests/golden/characteristics.json` to 1e-12 relative.
//! `tests/wasm_golden.rs` checks the same file under WebAssembly, so the native engine and the
//! wasm build are pinned to the same numbers.
//!
//! After an intended change of the numerics regenerate the file and review its diff:
//! `UPDATE_GOLDEN=1 cargo test -p vibromotor --test golden`.
#![cfg(not(target_arch = "wasm32"))]

#[path = "golden/common.rs"]
mod common;

use common::{compare, Golden, GOLDEN_JSON, GOLDEN_PATH};
use serde_json::{json, Value};
use vibromotor::{characteristics, history, Model, Params, Settings};

/// The cases pinned: the paper's parameters (13)–(14) at the ω of Fig. 1 and Fig. 2 and two in
/// between, for both models of the coupling, plus the paper's fixed-period way and a load that
/// resists the drift (f2 < 0).
fn cases() -> Vec<(String, Params, Settings, f64)> {
    let paper = Params::default();
    let penalty = Settings::default();
    let clutch = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    let fixed = Settings {
        periods: Some(20),
        ..Settings::default()
    };
    let resisting = Params {
        f2: -0.001,
        ..Params::default()
    };
    let mut out = Vec::new();
    for omega in [0.1, 0.5, 1.0, 3.0] {
        out.push((format!("penalty omega={omega}"), paper, penalty, omega));
    }
    for omega in [0.5, 3.0] {
        out.push((format!("clutch omega={omega}"), paper, clutch, omega));
    }
    out.push(("penalty 20 periods omega=1".into(), paper, fixed, 1.0));
    out.push(("penalty f2<0 omega=1".into(), resisting, penalty, 1.0));
    out
}

/// A short history at ω = 3 (Fig. 2's frequency): a few samples pin the integrator itself.
fn history_case() -> Value {
    let p = Params::default();
    let s = Settings::default();
    let h = history(&p, 3.0, &s, 20.0, 9).expect("history at the paper's values");
    json!({
        "params": p,
        "settings": s,
        "omega": 3.0,
        "t_end": 20.0,
        "max_samples": 9,
        "history": h,
    })
}

fn compute() -> Value {
    let cases: Vec<Value> = cases()
        .into_iter()
        .map(|(name, p, s, omega)| {
            let c = characteristics(&p, omega, &s)
                .unwrap_or_else(|e| panic!("{name}: the engine refused: {e}"));
            json!({ "name": name, "params": p, "settings": s, "omega": omega, "characteristics": c })
        })
        .collect();
    json!({
        "about": "Engine output pinned for the native and wasm golden tests (crate/tests/golden.rs, \
                  crate/tests/wasm_golden.rs). Regenerate: UPDATE_GOLDEN=1 cargo test -p vibromotor --test golden",
        "cases": cases,
        "history": history_case(),
    })
}

#[test]
fn native_matches_golden_file() {
    let computed = compute();
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v != "0" && !v.is_empty()) {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(GOLDEN_PATH);
        let text = serde_json::to_string_pretty(&computed).unwrap() + "\n";
        std::fs::write(&path, text).unwrap();
        eprintln!("golden: wrote {}", path.display());
        return;
    }
    let golden: Golden = serde_json::from_str(GOLDEN_JSON).expect("golden file parses");
    let names: Vec<&str> = golden.cases.iter().map(|c| c.name.as_str()).collect();
    let expected: Vec<String> = cases().into_iter().map(|c| c.0).collect();
    assert_eq!(
        names, expected,
        "the golden file's cases differ from the test's: regenerate with UPDATE_GOLDEN=1"
    );
    for (case, fresh) in golden
        .cases
        .iter()
        .zip(computed["cases"].as_array().unwrap())
    {
        compare(&case.name, &case.characteristics, &fresh["characteristics"]);
    }
    compare(
        "history",
        &golden.history["history"],
        &computed["history"]["history"],
    );
}

/// The pinned numbers are plausible, so a regenerated file cannot silently pin nonsense: every
/// steady-state case converged and its energy balance closes, and the paper's f2 > 0 gives positive A_n and η
/// while the resisting load gives negative ones.
#[test]
fn golden_file_is_plausible() {
    let golden: Golden = serde_json::from_str(GOLDEN_JSON).expect("golden file parses");
    assert!(golden.cases.len() >= 4);
    for case in &golden.cases {
        let c = &case.characteristics;
        let num = |k: &str| {
            c[k].as_f64()
                .unwrap_or_else(|| panic!("{}: {k}", case.name))
        };
        assert!(num("a_v") > 0.0, "{}: A_v = {}", case.name, num("a_v"));
        if case.settings["periods"].is_null() {
            // Steady-state detection: converged, and the balance closes to discretisation error.
            assert_eq!(c["converged"], Value::Bool(true), "{}", case.name);
            assert!(num("energy_residual").abs() < 1e-4, "{}", case.name);
        } else {
            // The paper's way: exactly the periods asked for, transient and all.
            assert_eq!(c["periods"], case.settings["periods"], "{}", case.name);
        }
        let f2 = case.params["f2"].as_f64().unwrap();
        assert_eq!(num("a_n").signum(), f2.signum() * num("mean_v2").signum());
        assert!((num("eta") - num("a_n") / num("a_v")).abs() <= 1e-15 * num("eta").abs());
    }
}
