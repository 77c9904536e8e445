//! Honest bookkeeping: one step count (substeps included) for the budget, the read-outs and the
//! sweeps; a user's dt = T/N divides the period into N steps; the chatter flag uses the bound the
//! automatic step keeps under; limits say which limit was passed.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::paper;
use vibromotor::{
    characteristics, sweep, sweep_omegas, Error, Grid, Model, Params, Settings, MAX_POINTS,
};

#[test]
fn a_dt_that_divides_the_period_gives_exactly_that_many_steps() {
    for omega in [0.1, 0.7, 1.0, 3.0, 7.3] {
        for n in [3u64, 1000, 4096, 12_345] {
            let dt = 2.0 * std::f64::consts::PI / omega / n as f64;
            let s = Settings {
                dt: Some(dt),
                ..Settings::default()
            };
            assert_eq!(
                s.steps_per_period(&paper(), omega).unwrap(),
                n,
                "ω = {omega}, N = {n}"
            );
            // A step a little under T/N does not fit N times: one more step, never a larger one.
            let finer = Settings {
                dt: Some(dt * (1.0 - 1e-9)),
                ..s
            };
            assert_eq!(finer.steps_per_period(&paper(), omega).unwrap(), n + 1);
        }
    }
}

#[test]
fn the_step_count_includes_the_substeps_of_split_steps() {
    let p = paper();
    let fixed = Settings {
        periods: Some(10),
        ..Settings::default()
    };
    let c = characteristics(&p, 1.0, &fixed).unwrap();
    let whole = u64::from(c.periods) * c.steps_per_period;
    // The coupling engages and releases every period, so every period has split steps.
    assert!(c.steps > whole, "{} steps for {whole} whole steps", c.steps);
    assert!(c.steps < whole + 10 * 2 * 60, "{} steps", c.steps);
    // Without coupling nothing is split.
    let free = Params {
        lambda: 0.0,
        f2: 5.0,
        ..p
    };
    let c = characteristics(&free, 1.0, &fixed).unwrap();
    assert_eq!(c.steps, u64::from(c.periods) * c.steps_per_period);
}

#[test]
fn the_budget_counts_the_same_steps_the_read_out_reports() {
    let p = paper();
    let s = Settings::default();
    let c = characteristics(&p, 1.0, &s).unwrap();
    // Exactly the steps it takes: enough.
    let exact = Settings {
        max_steps: c.steps,
        ..s
    };
    let again = characteristics(&p, 1.0, &exact).unwrap();
    assert!(again.converged);
    assert_eq!(again.steps, c.steps);
    // Fewer than that cannot converge: the budget stops the run first.
    let short = Settings {
        max_steps: c.steps - c.steps_per_period,
        ..s
    };
    let cut = characteristics(&p, 1.0, &short).unwrap();
    assert!(!cut.converged, "{cut:?}");
}

#[test]
fn a_sweep_reports_and_budgets_the_sum_of_its_points() {
    let p = paper();
    let omegas = [0.5, 1.0, 3.0];
    for model in [Model::Penalty, Model::Clutch] {
        let s = Settings {
            model,
            ..Settings::default()
        };
        let total: u64 = omegas
            .iter()
            .map(|&w| characteristics(&p, w, &s).unwrap().steps)
            .sum();
        let sw = sweep_omegas(&p, &omegas, &s).unwrap();
        assert_eq!(sw.steps, total, "{model:?}");
        // A budget of exactly the sum lets the whole sweep through with every point converged.
        let tight = Settings {
            max_steps: total,
            ..s
        };
        let sw = sweep_omegas(&p, &omegas, &tight).unwrap();
        assert!(
            sw.converged.iter().all(|&c| c),
            "{model:?}: {:?}",
            sw.converged
        );
    }
}

#[test]
fn the_chatter_flag_uses_the_bound_the_automatic_step_keeps_under() {
    let p = paper();
    let bound = p.stable_step();
    assert!(bound < p.chatter_bound());
    let auto = characteristics(&p, 1.0, &Settings::default()).unwrap();
    assert_eq!(auto.chatter_bound, bound);
    assert!(auto.dt <= 0.5 * bound * (1.0 + 1e-12));
    // A step between the sharpened bound and the frictionless 2μ/(λ(1+μ)) is flagged. At
    // ω = 0.1 a whole number of steps per period fits between the two.
    let omega = 0.1;
    let period = 2.0 * std::f64::consts::PI / omega;
    let between = period / (period / bound).floor();
    assert!(between > bound && between < p.chatter_bound());
    let s = Settings {
        dt: Some(between),
        ..Settings::default()
    };
    let c = characteristics(&p, omega, &s).unwrap();
    assert_eq!(c.dt, between);
    assert!(c.dt_exceeds_chatter_bound, "{c:?}");
    let under = Settings {
        dt: Some(0.99 * bound),
        ..s
    };
    assert!(
        !characteristics(&p, omega, &under)
            .unwrap()
            .dt_exceeds_chatter_bound
    );
}

#[test]
fn too_many_points_are_refused_as_too_many() {
    let g = Grid {
        omega_min: 0.1,
        omega_max: 3.0,
        points: MAX_POINTS + 1,
        log: false,
    };
    let e = sweep(&paper(), &g, &Settings::default()).unwrap_err();
    assert_eq!(
        e,
        Error::TooLarge {
            name: "points",
            value: (MAX_POINTS + 1) as f64,
            max: MAX_POINTS as f64
        }
    );
    assert_eq!(e.to_string(), "points must be at most 100000, got 100001");
    let none = Grid { points: 0, ..g };
    assert_eq!(
        sweep(&paper(), &none, &Settings::default())
            .unwrap_err()
            .to_string(),
        "points must be ≥ 1, got 0"
    );
}

#[test]
fn a_fixed_number_of_periods_is_integrated_in_full_even_once_steady() {
    // At ω = 0.1 plain periods settle within ten; the paper's way integrates all it is asked.
    let s = Settings {
        periods: Some(40),
        accelerate: false,
        ..Settings::default()
    };
    let c = characteristics(&paper(), 0.1, &s).unwrap();
    assert_eq!(c.periods, 40);
    assert!(c.converged, "{c:?}");
    assert!(c.steps >= 40 * c.steps_per_period);
}
