//! The accuracy target: with the default (automatic) settings, v̄2, A_v and η lie within 1e-4
//! relative of the converged answer (dt → 0, tight steady state) at every ω in [0.05, 5], for
//! the paper's parameters and for other sensible ones.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::{paper, sensible};
use vibromotor::{characteristics, Params, Settings};

/// The converged answer: a step eight times finer than the default one, so its own error is
/// about 1/64 of the default's, and a tighter steady-state tolerance.
fn reference(p: &Params, omega: f64, default: &Settings) -> vibromotor::Characteristics {
    let n = default.steps_per_period(p, omega).unwrap();
    let dt = 2.0 * std::f64::consts::PI / omega / (8 * n) as f64;
    let fine = Settings {
        dt: Some(dt * (1.0 + 1e-12)),
        tolerance: 1e-11,
        ..*default
    };
    characteristics(p, omega, &fine).unwrap()
}

fn worst_error(p: &Params, settings: &Settings) -> (f64, f64) {
    let mut worst = (0.0, 0.0);
    for i in 0..=24 {
        // Log-spaced ω over [0.05, 5].
        let omega = 0.05 * 100f64.powf(i as f64 / 24.0);
        let c = characteristics(p, omega, settings).unwrap();
        let r = reference(p, omega, settings);
        assert!(
            c.converged && r.converged,
            "ω = {omega}: steady state not reached"
        );
        for (got, want) in [(c.mean_v2, r.mean_v2), (c.a_v, r.a_v), (c.eta, r.eta)] {
            let err = (got / want - 1.0).abs();
            if err > worst.0 {
                worst = (err, omega);
            }
        }
    }
    worst
}

#[test]
fn defaults_meet_the_target_at_the_papers_parameters() {
    let (err, omega) = worst_error(&paper(), &Settings::default());
    println!("paper: worst relative error {err:.2e} at ω = {omega:.3}");
    assert!(err < 1e-4, "worst relative error {err:e} at ω = {omega}");
}

#[test]
fn defaults_meet_the_target_for_other_sensible_parameters() {
    for (name, p) in sensible() {
        let (err, omega) = worst_error(&p, &Settings::default());
        println!("{name}: worst relative error {err:.2e} at ω = {omega:.3}");
        assert!(
            err < 1e-4,
            "{name}: worst relative error {err:e} at ω = {omega}"
        );
    }
}

#[test]
fn defaults_meet_the_target_for_the_clutch() {
    let settings = Settings {
        model: vibromotor::Model::Clutch,
        ..Settings::default()
    };
    let (err, omega) = worst_error(&paper(), &settings);
    println!("clutch: worst relative error {err:.2e} at ω = {omega:.3}");
    assert!(err < 1e-4, "worst relative error {err:e} at ω = {omega}");
}
