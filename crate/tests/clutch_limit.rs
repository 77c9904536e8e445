//! The ideal one-way clutch is the λ → ∞ limit of the penalty model, approached as 1/λ.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::paper;
use vibromotor::{characteristics, Model, Params, Settings};

#[test]
fn penalty_model_approaches_the_clutch_as_lambda_grows() {
    let clutch = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    for omega in [0.5, 3.0] {
        let limit = characteristics(&paper(), omega, &clutch).unwrap();
        let errors: Vec<f64> = [1e2, 1e3, 1e4]
            .iter()
            .map(|&lambda| {
                let p = Params { lambda, ..paper() };
                let c = characteristics(&p, omega, &Settings::default()).unwrap();
                assert!(c.converged);
                (c.eta / limit.eta - 1.0).abs()
            })
            .collect();
        println!("ω = {omega}: |η/η_clutch − 1| at λ = 1e2, 1e3, 1e4: {errors:?}");
        // First order in 1/λ: each tenfold λ cuts the gap about tenfold.
        for w in errors.windows(2) {
            let ratio = w[0] / w[1];
            assert!((5.0..20.0).contains(&ratio), "ω = {omega}: ratio {ratio}");
        }
        assert!(errors[2] < 1e-3);
    }
}

#[test]
fn clutch_never_lets_mass_1_overtake_mass_2() {
    let s = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    let h = vibromotor::history(&paper(), 3.0, &s, 40.0, 1_000_000).unwrap();
    for i in 0..h.len() {
        assert!(
            h.v1[i] - h.v2[i] <= 1e-9,
            "t = {}: du1/dt − du2/dt = {}",
            h.t[i],
            h.v1[i] - h.v2[i]
        );
    }
    assert!(h.engaged.iter().any(|&e| e) && h.engaged.iter().any(|&e| !e));
}

#[test]
fn clutch_dissipates_nothing_in_the_coupling_and_balances_energy() {
    let s = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    let c = characteristics(&paper(), 1.5, &s).unwrap();
    assert_eq!(c.dissipated_coupling, 0.0);
    assert!(c.energy_residual.abs() < 1e-4, "{}", c.energy_residual);
    assert!(c.engaged_fraction > 0.0 && c.engaged_fraction < 1.0);
}
