//! Newmark's second order, the energy balance, and steady-state detection.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::paper;
use vibromotor::{characteristics, Characteristics, Params, Settings, SwitchRule};

fn with_steps(p: &Params, omega: f64, steps: u64, rule: SwitchRule) -> Characteristics {
    let dt = 2.0 * std::f64::consts::PI / omega / steps as f64;
    let s = Settings {
        dt: Some(dt * (1.0 + 1e-12)),
        switch_rule: rule,
        tolerance: 1e-12,
        ..Settings::default()
    };
    let c = characteristics(p, omega, &s).unwrap();
    assert_eq!(c.steps_per_period, steps);
    c
}

/// Observed orders log2(e(dt)/e(dt/2)) of A_v from runs at n, 2n, 4n, 8n steps per period,
/// the error of each measured against the finest run.
fn observed_orders(p: &Params, omega: f64, n: u64, rule: SwitchRule) -> Vec<f64> {
    let runs: Vec<f64> = (0..5)
        .map(|k| with_steps(p, omega, n << k, rule).a_v)
        .collect();
    let finest = runs[4];
    let errs: Vec<f64> = runs[..3].iter().map(|a| (a - finest).abs()).collect();
    errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn newmark_is_second_order_on_the_smooth_decoupled_case() {
    let p = Params {
        lambda: 0.0,
        ..paper()
    };
    for order in observed_orders(&p, 0.8, 50, SwitchRule::Located) {
        // Halving dt quarters the error: order 2 (the finest run's own error shifts it a little).
        assert!((order - 2.0).abs() < 0.15, "observed order {order}");
    }
}

#[test]
fn located_switching_keeps_second_order_with_the_coupling() {
    for omega in [0.5, 3.0] {
        let orders = observed_orders(&paper(), omega, 400, SwitchRule::Located);
        for order in orders {
            assert!(
                (order - 2.0).abs() < 0.3,
                "ω = {omega}: observed order {order}"
            );
        }
    }
}

#[test]
fn energy_balance_closes_as_dt_shrinks() {
    for omega in [0.1, 1.0, 3.0] {
        let coarse = with_steps(&paper(), omega, 2000, SwitchRule::Located);
        let fine = with_steps(&paper(), omega, 8000, SwitchRule::Located);
        assert!(coarse.converged && fine.converged);
        assert!(
            coarse.energy_residual.abs() < 1e-4,
            "ω = {omega}: {}",
            coarse.energy_residual
        );
        // The residual is a discretisation error of the quadratures: it must fall with dt.
        assert!(
            fine.energy_residual.abs() < 0.2 * coarse.energy_residual.abs(),
            "ω = {omega}: residual {} at dt, {} at dt/4",
            coarse.energy_residual,
            fine.energy_residual
        );
    }
}

#[test]
fn default_settings_report_a_small_energy_residual() {
    for omega in [0.05, 0.2, 0.7, 1.0, 2.0, 5.0] {
        let c = characteristics(&paper(), omega, &Settings::default()).unwrap();
        assert!(
            c.energy_residual.abs() < 2e-5,
            "ω = {omega}: {}",
            c.energy_residual
        );
    }
}

#[test]
fn steady_state_detection_agrees_with_long_fixed_runs() {
    for omega in [0.1, 0.7, 3.0] {
        let detected = characteristics(&paper(), omega, &Settings::default()).unwrap();
        let plain = Settings {
            accelerate: false,
            ..Settings::default()
        };
        let waited = characteristics(&paper(), omega, &plain).unwrap();
        let periods = (3000.0 * omega / (2.0 * std::f64::consts::PI)).ceil() as u32 + 20;
        let fixed = Settings {
            periods: Some(periods),
            ..Settings::default()
        };
        let long = characteristics(&paper(), omega, &fixed).unwrap();
        assert!(detected.converged && waited.converged && long.converged);
        assert!(
            detected.periods < waited.periods,
            "ω = {omega}: Newton took {} periods",
            detected.periods
        );
        for c in [&detected, &waited] {
            for (x, y) in [
                (c.mean_v2, long.mean_v2),
                (c.a_v, long.a_v),
                (c.eta, long.eta),
            ] {
                assert!(
                    (x / y - 1.0).abs() < 1e-7,
                    "ω = {omega}: {x} vs {y} after {periods} periods"
                );
            }
        }
    }
}

#[test]
fn newton_reaches_steady_state_in_a_few_periods() {
    for omega in [0.05, 0.5, 1.0, 3.0, 10.0] {
        let c = characteristics(&paper(), omega, &Settings::default()).unwrap();
        assert!(
            c.converged && c.periods <= 12,
            "ω = {omega}: {} periods",
            c.periods
        );
        assert!(c.change <= 1e-9);
    }
}

#[test]
fn non_convergence_is_reported_not_hidden() {
    // Without friction on mass 2 and with the constant force pushing it, du2/dt grows without
    // bound whenever the masses are apart: there is no steady state.
    let p = Params {
        h2: 0.0,
        lambda: 0.0,
        f2: 0.01,
        ..paper()
    };
    let s = Settings {
        max_periods: 30,
        ..Settings::default()
    };
    let c = characteristics(&p, 1.0, &s).unwrap();
    assert!(!c.converged);
    assert_eq!(c.periods, 30);
}

#[test]
fn start_of_step_rule_is_available_and_close() {
    let located = characteristics(&paper(), 3.0, &Settings::default()).unwrap();
    let s = Settings {
        switch_rule: SwitchRule::StepStart,
        dt: Some(0.001),
        ..Settings::default()
    };
    let start = characteristics(&paper(), 3.0, &s).unwrap();
    assert!(
        (start.eta / located.eta - 1.0).abs() < 1e-4,
        "{} vs {}",
        start.eta,
        located.eta
    );
}

#[test]
fn warm_start_sweep_agrees_with_cold_sweep() {
    let omegas: Vec<f64> = (1..=12).map(|i| 0.25 * i as f64).collect();
    let cold = vibromotor::sweep_omegas(&paper(), &omegas, &Settings::default()).unwrap();
    let warm_settings = Settings {
        warm_start: true,
        ..Settings::default()
    };
    let warm = vibromotor::sweep_omegas(&paper(), &omegas, &warm_settings).unwrap();
    for (i, omega) in omegas.iter().enumerate() {
        assert!(
            (warm.eta[i] / cold.eta[i] - 1.0).abs() < 1e-7,
            "ω = {omega}"
        );
    }
}

#[test]
fn clutch_newton_by_finite_differences_agrees_with_plain_periods_and_saves_work() {
    let clutch = Settings {
        model: vibromotor::Model::Clutch,
        ..Settings::default()
    };
    for omega in [0.5, 1.0, 3.0, 5.0] {
        let newton = characteristics(&paper(), omega, &clutch).unwrap();
        let plain = characteristics(
            &paper(),
            omega,
            &Settings {
                accelerate: false,
                ..clutch
            },
        )
        .unwrap();
        assert!(newton.converged && plain.converged);
        // The periods integrated for the Jacobian are counted too.
        assert!(
            newton.steps < plain.steps,
            "ω = {omega}: {} vs {}",
            newton.steps,
            plain.steps
        );
        assert!((newton.eta / plain.eta - 1.0).abs() < 1e-8, "ω = {omega}");
    }
}
