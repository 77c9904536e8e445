//! The bindings read their input strictly: a misspelt or mistyped field is refused with a
//! message naming it (and the field meant, where one is close), never run with the default.
//! Runs under `wasm-pack test --node crate`.
#![cfg(target_arch = "wasm32")]

use vibromotor::wasm::{sweep_packed, Simulator};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

/// A JavaScript object from JSON text.
fn js(json: &str) -> JsValue {
    js_sys::JSON::parse(json).expect("valid JSON")
}

/// The message of a thrown JavaScript `Error`.
fn message(e: JsValue) -> String {
    js_sys::Error::from(e).message().into()
}

#[wasm_bindgen_test]
fn a_misspelt_parameter_is_refused_naming_it_and_the_one_meant() {
    let e = sweep_packed(js(r#"{"lamda": 1000}"#), js("{}"), &[1.0]).unwrap_err();
    assert_eq!(
        message(e),
        "unknown field \"lamda\" in the parameters (did you mean \"lambda\"?)"
    );
    let mut sim = Simulator::new();
    let e = sim.set_params(js(r#"{"Mu": 3}"#)).unwrap_err();
    assert_eq!(
        message(e),
        "unknown field \"Mu\" in the parameters (did you mean \"mu\"?)"
    );
    let e = sim
        .set_params(js(r#"{"initial": {"v3": 0.1}}"#))
        .unwrap_err();
    assert!(message(e).contains("\"initial.v3\""));
}

#[wasm_bindgen_test]
fn a_misspelt_setting_is_refused() {
    let e = sweep_packed(js("{}"), js(r#"{"modle": "clutch"}"#), &[1.0]).unwrap_err();
    assert_eq!(
        message(e),
        "unknown field \"modle\" in the settings (did you mean \"model\"?)"
    );
    let mut sim = Simulator::new();
    let e = sim.set_settings(js(r#"{"dtt": 0.01}"#)).unwrap_err();
    assert!(message(e).starts_with("unknown field \"dtt\" in the settings"));
    let e = sweep_packed(js("{}"), js(r#"{"methd": "exact"}"#), &[1.0]).unwrap_err();
    assert_eq!(
        message(e),
        "unknown field \"methd\" in the settings (did you mean \"method\"?)"
    );
    let e = sim.set_settings(js(r#"{"method": "exakt"}"#)).unwrap_err();
    assert_eq!(
        message(e),
        "method must be one of \"newmark\", \"exact\", got \"exakt\""
    );
}

#[wasm_bindgen_test]
fn a_mistyped_value_is_refused_naming_its_field() {
    let mut sim = Simulator::new();
    let e = sim.set_params(js(r#"{"mu": "abc"}"#)).unwrap_err();
    assert_eq!(message(e), "mu must be a number, got \"abc\"");
    let e = sim.set_settings(js(r#"{"model": "clutchh"}"#)).unwrap_err();
    assert_eq!(
        message(e),
        "model must be one of \"penalty\", \"clutch\", got \"clutchh\""
    );
    let e = sim.set_settings(js(r#"{"periods": 2.5}"#)).unwrap_err();
    assert_eq!(
        message(e),
        "periods must be a whole number or null, got 2.5"
    );
    let e = sweep_packed(js(r#"{"initial": 5}"#), JsValue::NULL, &[1.0]).unwrap_err();
    assert_eq!(
        message(e),
        "the initial conditions must be an object, got 5"
    );
}

#[wasm_bindgen_test]
fn a_refused_input_leaves_the_simulator_as_it_was() {
    let mut sim = Simulator::new();
    sim.set_params(js(r#"{"mu": 3}"#)).unwrap();
    let before = js_sys::JSON::stringify(&sim.params().unwrap()).unwrap();
    assert!(sim.set_params(js(r#"{"mu": 4, "lamda": 1}"#)).is_err());
    assert!(sim.set_params(JsValue::UNDEFINED).is_err());
    let after = js_sys::JSON::stringify(&sim.params().unwrap()).unwrap();
    assert_eq!(before, after);
}

#[wasm_bindgen_test]
fn well_formed_input_is_read_with_defaults_for_what_is_missing() {
    let omegas = [0.5, 3.0];
    let given = sweep_packed(
        js(r#"{"mu": 2, "initial": {"v1": 0.05}}"#),
        js("{}"),
        &omegas,
    );
    let defaults = sweep_packed(JsValue::UNDEFINED, JsValue::NULL, &omegas);
    assert_eq!(given.unwrap(), defaults.unwrap());
    let other = sweep_packed(js(r#"{"mu": 3}"#), js(r#"{"dt": null}"#), &omegas).unwrap();
    assert_ne!(
        other[2],
        sweep_packed(JsValue::NULL, JsValue::NULL, &omegas).unwrap()[2]
    );
}

#[wasm_bindgen_test]
fn the_exact_method_runs_through_the_bindings() {
    let omegas = [0.5, 3.0];
    let newmark = sweep_packed(JsValue::NULL, JsValue::NULL, &omegas).unwrap();
    let exact = sweep_packed(JsValue::NULL, js(r#"{"method": "exact"}"#), &omegas).unwrap();
    // η (block 4) agrees to Newmark's accuracy, and the exact energy residual (block 5) is at
    // rounding.
    for i in 0..2 {
        let (a, b) = (newmark[4 * 2 + i], exact[4 * 2 + i]);
        assert!((a / b - 1.0).abs() < 1e-4, "{a} vs {b}");
        assert!(exact[5 * 2 + i].abs() < 1e-12);
    }
}

#[wasm_bindgen_test]
fn the_simulator_compares_newmark_with_the_exact_motion() {
    let mut sim = Simulator::new();
    sim.set_omega(1.0).unwrap();
    assert!(sim.exact_characteristics().unwrap().is_undefined());
    sim.set_comparison("method").unwrap();
    let get = |v: &JsValue, k: &str| {
        js_sys::Reflect::get(v, &k.into())
            .unwrap()
            .as_f64()
            .unwrap()
    };
    let newmark = sim.characteristics().unwrap();
    let overlay = sim.overlay_characteristics().unwrap();
    let exact = sim.exact_characteristics().unwrap();
    // The overlay is the exact run, and Newmark is within its accuracy target of it.
    assert_eq!(get(&overlay, "eta"), get(&exact, "eta"));
    assert!(get(&exact, "dt").is_nan());
    let error = (get(&newmark, "eta") / get(&exact, "eta") - 1.0).abs();
    assert!(error > 0.0 && error < 1e-4, "{error}");
    sim.run_history(20.0, 400).unwrap();
    assert_eq!(
        sim.overlay_series().len(),
        sim.overlay_series().len() / 6 * 6
    );
    assert!(!sim.overlay_series().is_empty());
    let e = sim.set_comparison("methods").unwrap_err();
    assert!(message(e).contains("\"methods\""));
}

#[wasm_bindgen_test]
fn map_rows_come_from_the_workers_function_as_the_engine_computes_them() {
    let spec = r#"{"x": {"axis": "omega", "min": 0.5, "max": 3, "points": 4},
                   "y": {"axis": "mu", "min": 0.5, "max": 4, "points": 3, "log": true}}"#;
    let exact = js(r#"{"method": "exact"}"#);
    let all =
        vibromotor::wasm::map_packed(JsValue::NULL, exact.clone(), 1.0, js(spec), 0, 3).unwrap();
    assert_eq!(all.len(), 7 * 12 + 1);
    let tail = vibromotor::wasm::map_packed(JsValue::NULL, exact, 1.0, js(spec), 2, 3).unwrap();
    // The last row alone equals the last row of the whole: rows are independent.
    for b in 0..7 {
        assert_eq!(&tail[b * 4..b * 4 + 4], &all[b * 12 + 8..b * 12 + 12]);
    }
    let s = vibromotor::Settings {
        method: vibromotor::Method::Exact,
        ..Default::default()
    };
    let spec_rust: vibromotor::MapSpec =
        vibromotor::MapSpec::from_input(&serde_json::from_str(spec).unwrap()).unwrap();
    let native = vibromotor::map(&vibromotor::Params::default(), 1.0, &spec_rust, &s).unwrap();
    assert_eq!(&all[3 * 12..4 * 12], &native.eta[..]);
}

#[wasm_bindgen_test]
fn a_bad_map_is_refused_naming_what_is_wrong() {
    let bad = [
        (
            r#"{"x": {"axis": "mu", "min": 1, "max": 2, "points": 3}, "y": {"axis": "mu", "min": 1, "max": 2, "points": 3}}"#,
            "different parameters",
        ),
        (
            r#"{"x": {"axis": "omega", "min": 1, "max": 2, "points": 3}, "y": {"axis": "muu", "min": 1, "max": 2, "points": 3}}"#,
            "y.axis must be one of",
        ),
        (
            r#"{"x": {"axis": "omega", "min": 2, "max": 1, "points": 3}, "y": {"axis": "mu", "min": 1, "max": 2, "points": 3}}"#,
            "smaller value",
        ),
        (
            r#"{"x": {"axis": "omega", "min": 1, "max": 2, "points": 3}, "y": {"axis": "f2", "min": -1, "max": 2, "points": 3, "log": true}}"#,
            "logarithmic y axis",
        ),
        (
            r#"{"x": {"axis": "omega", "min": 1, "max": 2, "points": 3, "lgo": true}, "y": {"axis": "mu", "min": 1, "max": 2, "points": 3}}"#,
            "\"x.lgo\"",
        ),
    ];
    for (spec, words) in bad {
        let e = vibromotor::wasm::map_packed(JsValue::NULL, JsValue::NULL, 1.0, js(spec), 0, 1)
            .unwrap_err();
        assert!(message(e.clone()).contains(words), "{spec}: {}", message(e));
    }
}

#[wasm_bindgen_test]
fn the_page_checks_a_map_and_reads_its_cells_coordinates_from_the_engine() {
    use vibromotor::wasm::map_axes;
    let spec = r#"{"x": {"axis": "omega", "min": 0.1, "max": 3, "points": 5},
                   "y": {"axis": "mu", "min": 0.2, "max": 10, "points": 4, "log": true}}"#;
    let axes = map_axes(JsValue::NULL, 1.0, js(spec)).unwrap();
    let rust: vibromotor::MapSpec =
        vibromotor::MapSpec::from_input(&serde_json::from_str(spec).unwrap()).unwrap();
    // Exactly the engine's values, x's then y's: a click sets what the cell was computed at.
    let mut want = rust.x.values();
    want.extend(rust.y.values());
    assert_eq!(axes, want);
    assert_eq!((axes[0], axes[4], axes[5], axes[8]), (0.1, 3.0, 0.2, 10.0));
    // The corners are checked against the parameters: a μ axis through 0 is refused as μ is,
    // and so is a grid that map_packed refuses.
    let through_zero = r#"{"x": {"axis": "omega", "min": 0.1, "max": 3, "points": 5},
                           "y": {"axis": "mu", "min": -1, "max": 10, "points": 4}}"#;
    let e = map_axes(JsValue::NULL, 1.0, js(through_zero)).unwrap_err();
    assert!(
        message(e.clone()).contains("mu must be > 0"),
        "{}",
        message(e)
    );
    let same = r#"{"x": {"axis": "h", "min": 0.1, "max": 1, "points": 5},
                   "y": {"axis": "h1", "min": 0.1, "max": 1, "points": 4}}"#;
    let e = map_axes(JsValue::NULL, 1.0, js(same)).unwrap_err();
    assert!(
        message(e.clone()).contains("different parameters"),
        "{}",
        message(e)
    );
    // The parameters are read strictly, as everywhere.
    let e = map_axes(js(r#"{"lamda": 1}"#), 1.0, js(spec)).unwrap_err();
    assert!(message(e.clone()).contains("lamda"), "{}", message(e));
}

#[wasm_bindgen_test]
fn drives_convert_through_the_engine_with_units_in_the_messages() {
    use vibromotor::wasm::{drive_of, drive_params, performance};
    let p = drive_params(js(r#"{"m1": 0.05, "m2": 0.2, "k": 4935, "F2": -0.05}"#)).unwrap();
    let get = |v: &JsValue, k: &str| {
        js_sys::Reflect::get(v, &k.into())
            .unwrap()
            .as_f64()
            .unwrap()
    };
    assert!((get(&p, "mu") - 4.0).abs() < 1e-15);
    assert!((get(&p, "n1") - (4935.0f64 / 0.05).sqrt()).abs() < 1e-12);
    assert!((get(&p, "f2") + 1.0).abs() < 1e-15);
    let back = drive_of(p, 0.05).unwrap();
    assert!((get(&back, "k") - 4935.0).abs() < 1e-9);
    let e = drive_params(js(r#"{"m1": 0}"#)).unwrap_err();
    assert_eq!(message(e), "m1 must be > 0 kg, got 0");
    let e = drive_params(js(r#"{"c2": -1}"#)).unwrap_err();
    assert_eq!(message(e), "c2 must be ≥ 0 N·s/m, got -1");
    let e = drive_params(js(r#"{"mass": 1}"#)).unwrap_err();
    assert!(message(e).contains("\"mass\""));
    let perf = performance(
        2.0 * std::f64::consts::PI * 50.0,
        0.1,
        2e-3,
        4e-3,
        0.5,
        0.05,
    )
    .unwrap();
    assert!((get(&perf, "input_power_w") - 1e-2).abs() < 1e-15);
}

#[wasm_bindgen_test]
fn a_real_drives_map_is_the_engines_paper_grid_with_its_si_coordinates() {
    use vibromotor::wasm::{drive_map_of, drive_map_spec, drive_map_values};
    let spec = r#"{"x": {"axis": "freq", "min": 5, "max": 200, "points": 6},
                   "y": {"axis": "k", "min": 100, "max": 10000, "points": 3, "log": true}}"#;
    let (m1, omega) = (0.05, 250.0);
    let paper = drive_map_spec(JsValue::NULL, omega, js(spec), m1).unwrap();
    let rust = vibromotor::DriveMapSpec::from_input(&serde_json::from_str(spec).unwrap()).unwrap();
    let want = rust
        .to_paper(&vibromotor::Params::default(), omega, m1)
        .unwrap();
    // The binding's grid is the native one, to the bit, and reads back as a paper grid (read
    // from the JavaScript object itself: a trip through JSON text may round a last bit).
    let input: vibromotor::Input = serde_wasm_bindgen::from_value(paper.clone()).unwrap();
    assert_eq!(vibromotor::MapSpec::from_input(&input).unwrap(), want);
    let mut coordinates = rust.x.values();
    coordinates.extend(rust.y.values());
    assert_eq!(drive_map_values(js(spec)).unwrap(), coordinates);
    // And back to SI: the same grid (k logarithmic), named as the page names it.
    let si = drive_map_of(paper, m1).unwrap();
    let text: String = js_sys::JSON::stringify(&si).unwrap().into();
    assert!(
        text.contains(r#""axis":"freq""#) && text.contains(r#""axis":"k""#),
        "{text}"
    );
    // Refused in SI, naming the quantity and its unit.
    let light = r#"{"x": {"axis": "freq", "min": 5, "max": 200, "points": 6},
                    "y": {"axis": "m2", "min": 0, "max": 1, "points": 3}}"#;
    let e = drive_map_spec(JsValue::NULL, omega, js(light), m1).unwrap_err();
    assert_eq!(message(e), "m2 must be > 0 kg, got 0");
    let linear = spec.replace(r#", "log": true"#, "");
    let e = drive_map_spec(JsValue::NULL, omega, js(&linear), m1).unwrap_err();
    assert!(
        message(e.clone()).contains("must be logarithmic"),
        "{}",
        message(e)
    );
}
