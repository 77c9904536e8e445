//! Browser tests of the bindings and charts: a chart really draws on a real canvas, and bad
//! input comes back as an error with a readable message. Run with
//! `wasm-pack test --headless --chrome crate`.
#![cfg(target_arch = "wasm32")]

use vibromotor::wasm::Simulator;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

/// A canvas of the given size, attached to the document so it is laid out like the page's.
fn canvas(width: u32, height: u32) -> HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let c: HtmlCanvasElement = document
        .create_element("canvas")
        .unwrap()
        .dyn_into()
        .unwrap();
    c.set_width(width);
    c.set_height(height);
    document.body().unwrap().append_child(&c).unwrap();
    c
}

/// The RGBA bytes of a canvas.
fn pixels(c: &HtmlCanvasElement) -> Vec<u8> {
    let ctx: CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    ctx.get_image_data(0.0, 0.0, f64::from(c.width()), f64::from(c.height()))
        .unwrap()
        .data()
        .to_vec()
}

/// How many pixels are neither blank (transparent) nor white.
fn inked(bytes: &[u8]) -> usize {
    bytes
        .chunks(4)
        .filter(|p| p[3] != 0 && (p[0] < 200 || p[1] < 200 || p[2] < 200))
        .count()
}

/// The message of a JavaScript error (or the string itself).
fn message(e: JsValue) -> String {
    match e.dyn_into::<js_sys::Error>() {
        Ok(err) => String::from(err.message()),
        Err(v) => v.as_string().unwrap_or_else(|| format!("{v:?}")),
    }
}

/// A plain object `{ key: value }`.
fn object(key: &str, value: f64) -> JsValue {
    let o = js_sys::Object::new();
    js_sys::Reflect::set(&o, &key.into(), &value.into()).unwrap();
    o.into()
}

#[wasm_bindgen_test]
fn history_chart_draws_pixels_on_a_real_canvas() {
    let mut sim = Simulator::new();
    let t_end = 5.0 * 2.0 * std::f64::consts::PI / sim.omega();
    sim.run_history(t_end, 2000).unwrap();
    let canvases: Vec<HtmlCanvasElement> = (0..5).map(|_| canvas(600, 200)).collect();
    let before = pixels(&canvases[0]);
    assert_eq!(inked(&before), 0, "a new canvas starts blank");
    let extent = sim
        .draw_history(
            canvases[0].clone(),
            canvases[1].clone(),
            canvases[2].clone(),
            canvases[3].clone(),
            canvases[4].clone(),
            0.0,
            t_end,
        )
        .unwrap();
    // The plotting area lies inside the canvas, right of the y labels.
    assert!(extent[0] > 20.0 && extent[1] <= 600.0 && extent[0] < extent[1]);
    for c in &canvases {
        let after = pixels(c);
        let changed = before.iter().zip(&after).filter(|(a, b)| a != b).count();
        assert!(changed > 1000, "only {changed} bytes changed");
        // Axes, labels and the curve: a fair share of the canvas carries ink.
        assert!(inked(&after) > 2000, "only {} inked pixels", inked(&after));
    }
}

#[wasm_bindgen_test]
fn curve_and_phase_charts_draw() {
    let mut sim = Simulator::new();
    sim.run_history(200.0, 1000).unwrap();
    sim.characteristics().unwrap();
    let omegas = [0.05, 0.1, 0.3, 1.0, 3.0];
    let packed = sim.sweep(&omegas).unwrap();
    assert_eq!(packed.len(), 8 * omegas.len());
    let eta = &packed[4 * omegas.len()..5 * omegas.len()];
    let c = canvas(600, 300);
    sim.draw_curve(c.clone(), "eta", &omegas, eta, &[], true)
        .unwrap();
    assert!(inked(&pixels(&c)) > 2000);
    let p = canvas(400, 400);
    sim.draw_phase(p.clone()).unwrap();
    assert!(inked(&pixels(&p)) > 2000);
    let err = sim
        .draw_curve(c, "speed", &omegas, eta, &[], false)
        .unwrap_err();
    assert!(message(err).contains("unknown curve kind"));
}

#[wasm_bindgen_test]
fn bad_parameter_is_refused_with_a_readable_message_and_the_old_value_stays() {
    let mut sim = Simulator::new();
    let err = sim.set_params(object("mu", -1.0)).unwrap_err();
    let text = message(err);
    assert_eq!(text, "mu must be > 0, got -1");
    // The paper's μ = 2 is still in effect.
    let mu = js_sys::Reflect::get(&sim.params().unwrap(), &"mu".into()).unwrap();
    assert_eq!(mu.as_f64(), Some(2.0));

    let err = sim.set_omega(f64::NAN).unwrap_err();
    assert!(message(err).contains("omega must be a finite number"));
    let err = sim.set_settings(object("dt", -0.1)).unwrap_err();
    assert!(message(err).contains("dt must be > 0"));
    let err = sim.run_history(-1.0, 100).unwrap_err();
    assert!(message(err).contains("t_end"));

    // A step budget's refusal carries its numbers for the page's own advice.
    sim.set_settings(object("max_steps", 1000.0)).unwrap();
    let err = sim.characteristics().unwrap_err();
    let error = err.clone().dyn_into::<js_sys::Error>().unwrap();
    assert_eq!(String::from(error.name()), "StepBudget");
    let number = |k: &str| {
        js_sys::Reflect::get(&err, &k.into())
            .unwrap()
            .as_f64()
            .unwrap()
    };
    assert_eq!(number("budget"), 1000.0);
    assert!(number("needed") > 1000.0, "needed {}", number("needed"));
    assert!(message(err).contains("over the budget of 1000"));
}

#[wasm_bindgen_test]
fn history_series_is_one_packed_array() {
    let mut sim = Simulator::new();
    sim.run_history(100.0, 500).unwrap();
    let h = sim.history_series();
    assert_eq!(h.len() % 6, 0);
    let n = h.len() / 6;
    assert!(n > 100);
    // The first sample is the paper's initial condition (14).
    assert_eq!(h[0], 0.0);
    assert_eq!(h[3 * n], 0.05);
    assert_eq!(h[4 * n], 0.15);
    assert!(sim.overlay_series().is_empty());
}

#[wasm_bindgen_test]
fn characteristics_object_has_every_field_and_the_overlay_runs_the_other_model() {
    let mut sim = Simulator::new();
    sim.set_overlay(true);
    let c = sim.characteristics().unwrap();
    for key in [
        "omega",
        "mean_v2",
        "a_n",
        "a_v",
        "eta",
        "energy_residual",
        "periods",
        "converged",
        "dt",
        "chatter_bound",
        "engaged_fraction",
        "dt_exceeds_chatter_bound",
    ] {
        let v = js_sys::Reflect::get(&c, &key.into()).unwrap();
        assert!(!v.is_undefined(), "{key} is missing");
    }
    let o = sim.overlay_characteristics().unwrap();
    // The ideal clutch has no chatter bound.
    let bound = js_sys::Reflect::get(&o, &"chatter_bound".into()).unwrap();
    assert_eq!(bound.as_f64(), Some(f64::INFINITY));
    sim.run_history(100.0, 500).unwrap();
    let o = sim.overlay_series();
    assert!(!o.is_empty() && o.len().is_multiple_of(6));
}

#[wasm_bindgen_test]
fn a_title_too_wide_for_its_canvas_gives_way_to_a_shorter_form() {
    use plotters::prelude::*;
    use vibromotor::charts::{backend, fitting, shortened};
    let title = "u1 — displacement of mass 1 (the vibrating mass)";
    assert_eq!(
        shortened(title),
        [title, "u1 — displacement of mass 1", "u1"]
    );
    assert_eq!(shortened("u1"), ["u1", "u1", "u1"]);
    let font = TextStyle::from((FontFamily::SansSerif, 17.0).into_font());
    let fits = |width: u32| {
        let root = backend(canvas(width, 100)).unwrap().into_drawing_area();
        fitting(&root, &shortened(title), &font, 6).to_string()
    };
    // Measured on one line, however narrow the window: about 0.5 em a character.
    let probe = backend(canvas(300, 100)).unwrap().into_drawing_area();
    let (w, h) = probe.estimate_text_size(title, &font).unwrap();
    assert!(
        (300..600).contains(&w) && (15..30).contains(&h),
        "{w} × {h}"
    );
    assert_eq!(fits(1200), title);
    assert_eq!(fits(260), "u1 — displacement of mass 1");
    assert_eq!(fits(60), "u1");
    // Nothing fits: the shortest form, rather than nothing.
    assert_eq!(fits(10), "u1");
}

/// The CIELAB lightness L* of an 8-bit sRGB colour, to check the maps' uniformity.
fn lightness(rgb: [u8; 3]) -> f64 {
    let lin = rgb.map(|c| {
        let c = f64::from(c) / 255.0;
        if c <= 0.040_45 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    });
    let y = 0.212_672_9 * lin[0] + 0.715_152_2 * lin[1] + 0.072_175 * lin[2];
    if y > (6.0f64 / 29.0).powi(3) {
        116.0 * y.cbrt() - 16.0
    } else {
        y * (29.0f64 / 3.0).powi(3)
    }
}

/// The colour at a device pixel.
fn at(bytes: &[u8], width: u32, (x, y): (i32, i32)) -> [u8; 3] {
    let k = ((y as u32 * width + x as u32) * 4) as usize;
    [bytes[k], bytes[k + 1], bytes[k + 2]]
}

#[wasm_bindgen_test]
fn a_map_paints_its_cells_in_order_and_marks_the_best() {
    let c = canvas(800, 500);
    let mut sim = Simulator::new();
    sim.set_omega(1.0).unwrap();
    let spec = js_sys::JSON::parse(
        r#"{"x": {"axis": "omega", "min": 0.5, "max": 3, "points": 5},
            "y": {"axis": "mu", "min": 0.5, "max": 4, "points": 4, "log": true}}"#,
    )
    .unwrap();
    // Values rising along x: the left of the map must look like viridis' dark end, the right
    // like its light end, and the largest cell (the last) is the best.
    let values: Vec<f64> = (0..20)
        .map(|k| (k % 5) as f64 + 0.1 * (k / 5) as f64)
        .collect();
    let placed = sim
        .draw_map(c.clone(), spec.clone(), &values, "eta", true, None)
        .unwrap();
    let get = |k: &str| {
        js_sys::Reflect::get(&placed, &k.into())
            .unwrap()
            .as_f64()
            .unwrap() as i32
    };
    let (left, top, right, bottom) = (get("left"), get("top"), get("right"), get("bottom"));
    assert!(left > 0 && right < 800 && top > 0 && bottom < 500 && right - left > 300);
    let bytes = pixels(&c);
    let middle = (top + bottom) / 2;
    let dark = at(&bytes, 800, (left + 5, middle));
    let light = at(&bytes, 800, (right - 5, middle));
    let l = lightness;
    assert!(l(dark) < 40.0 && l(light) > 80.0, "{dark:?} {light:?}");
    let best = js_sys::Reflect::get(&placed, &"best".into()).unwrap();
    let index = js_sys::Reflect::get(&best, &"index".into())
        .unwrap()
        .as_f64()
        .unwrap();
    assert_eq!(index, 19.0);
    // Values of both signs take the diverging map: light in the middle, darker at both ends.
    let signed: Vec<f64> = (0..20).map(|k| (k % 5) as f64 - 2.0).collect();
    sim.draw_map(c.clone(), spec.clone(), &signed, "eta", false, None)
        .unwrap();
    let bytes = pixels(&c);
    let (a, m, b) = (
        at(&bytes, 800, (left + 5, middle)),
        at(&bytes, 800, ((left + right) / 2, middle)),
        at(&bytes, 800, (right - 5, middle)),
    );
    assert!(
        l(m) > l(a) + 30.0 && l(m) > l(b) + 30.0,
        "{a:?} {m:?} {b:?}"
    );
    assert!(
        a[2] > a[0] && b[0] > b[2],
        "blue for negative, red for positive: {a:?} {b:?}"
    );
    // A mismatched size is refused with a message.
    let e = sim
        .draw_map(c.clone(), spec.clone(), &values[..19], "eta", false, None)
        .unwrap_err();
    assert!(message(e).contains("needs 20 values"));
    // The page may choose the best cell (the most negative η under a load): that one is
    // marked and returned; a choice out of range or without a value falls back to the largest.
    let index_of = |placed: JsValue| {
        let best = js_sys::Reflect::get(&placed, &"best".into()).unwrap();
        js_sys::Reflect::get(&best, &"index".into())
            .unwrap()
            .as_f64()
            .unwrap()
    };
    let chosen = sim
        .draw_map(c.clone(), spec.clone(), &signed, "eta", false, Some(5))
        .unwrap();
    assert_eq!(index_of(chosen), 5.0);
    let mut holes = values.clone();
    holes[3] = f64::NAN;
    for bad in [Some(3), Some(99)] {
        let placed = sim
            .draw_map(c.clone(), spec.clone(), &holes, "eta", false, bad)
            .unwrap();
        assert_eq!(index_of(placed), 19.0, "{bad:?}");
    }
}

#[wasm_bindgen_test]
fn a_drives_map_washes_out_the_cells_short_of_its_target_speed() {
    let c = canvas(800, 500);
    let sim = Simulator::new();
    let spec = js_sys::JSON::parse(
        r#"{"x": {"axis": "freq", "min": 5, "max": 200, "points": 5},
            "y": {"axis": "m2", "min": 0.01, "max": 1, "points": 4, "log": true}}"#,
    )
    .unwrap();
    // Every cell the same value; the speed rises along x, and the target lies mid-way.
    let values = vec![0.5; 20];
    let speeds: Vec<f64> = (0..20).map(|k| (k % 5) as f64).collect();
    let draw = |best: Option<usize>, speeds: &[f64], target: f64| {
        sim.draw_map_si(
            c.clone(),
            spec.clone(),
            0.05,
            &values,
            "a_v",
            false,
            best,
            speeds,
            target,
        )
    };
    let plain = draw(None, &[], 0.0).unwrap();
    let get = |k: &str| {
        js_sys::Reflect::get(&plain, &k.into())
            .unwrap()
            .as_f64()
            .unwrap() as i32
    };
    let (left, right, middle) = (get("left"), get("right"), (get("top") + get("bottom")) / 2);
    let before = pixels(&c);
    let (l0, r0) = (
        at(&before, 800, (left + 5, middle)),
        at(&before, 800, (right - 5, middle)),
    );
    assert_eq!(l0, r0, "one value, one colour");
    draw(Some(19), &speeds, 2.5).unwrap();
    let after = pixels(&c);
    let (l1, r1) = (
        at(&after, 800, (left + 5, middle)),
        at(&after, 800, (right - 5, middle)),
    );
    assert!(
        lightness(l1) > lightness(l0) + 20.0,
        "short of the target: washed out, {l0:?} → {l1:?}"
    );
    assert_eq!(r1, r0, "meeting it: as it was");
    // The speeds must be one per cell.
    let e = draw(None, &speeds[..7], 2.5).unwrap_err();
    assert!(message(e).contains("as many speeds"));
}

#[wasm_bindgen_test]
fn the_colour_maps_are_perceptually_ordered() {
    use vibromotor::charts::colormap::{diverging, viridis};
    let mut last = -1.0;
    for i in 0..=50 {
        let l = lightness(viridis(i as f64 / 50.0));
        assert!(l > last, "viridis lightness must rise: {l} after {last}");
        last = l;
    }
    for i in 1..=50 {
        let t = i as f64 / 50.0;
        let (neg, pos) = (lightness(diverging(-t)), lightness(diverging(t)));
        assert!(
            (neg - pos).abs() < 2.0,
            "symmetric lightness at ±{t}: {neg} {pos}"
        );
        assert!(
            lightness(diverging(t - 0.02)) > pos - 1e-9,
            "darker away from zero at {t}"
        );
    }
    let marching = vibromotor::charts::map::contour(&[0.0, 1.0, 0.0, 1.0], 2, 2, 0.5);
    assert_eq!(marching.len(), 1);
}
