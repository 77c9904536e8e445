//! Bad input gives typed errors carrying the numbers, and no input panics or hangs.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use proptest::prelude::*;
use vibromotor::known::paper;
use vibromotor::{
    characteristics, characteristics_from, history, sweep, sweep_omegas, Error, Grid, Initial,
    Method, Model, Params, Settings,
};

#[test]
fn each_bad_parameter_is_named_with_its_value() {
    let cases: Vec<(Params, &str)> = vec![
        (Params { mu: 0.0, ..paper() }, "mu"),
        (
            Params {
                mu: -2.0,
                ..paper()
            },
            "mu",
        ),
        (
            Params {
                h1: -0.1,
                ..paper()
            },
            "h1",
        ),
        (
            Params {
                h2: -0.1,
                ..paper()
            },
            "h2",
        ),
        (
            Params {
                n1: -1.0,
                ..paper()
            },
            "n1",
        ),
        (
            Params {
                lambda: -1.0,
                ..paper()
            },
            "lambda",
        ),
        (
            Params {
                a: f64::NAN,
                ..paper()
            },
            "a",
        ),
        (
            Params {
                f2: f64::INFINITY,
                ..paper()
            },
            "f2",
        ),
        (
            Params {
                initial: Initial {
                    v2: f64::NEG_INFINITY,
                    ..Initial::default()
                },
                ..paper()
            },
            "du2/dt(0)",
        ),
    ];
    for (p, name) in cases {
        let err = characteristics(&p, 1.0, &Settings::default()).unwrap_err();
        let text = err.to_string();
        assert!(text.starts_with(name), "{text}");
        match err {
            Error::OutOfRange { name: n, .. } | Error::NotFinite { name: n, .. } => {
                assert_eq!(n, name)
            }
            other => panic!("unexpected {other:?}"),
        }
    }
    assert_eq!(
        characteristics(&paper(), -1.0, &Settings::default()).unwrap_err(),
        Error::OutOfRange {
            name: "omega",
            value: -1.0,
            min: 0.0,
            strict: true
        }
    );
    let bad_dt = Settings {
        dt: Some(0.0),
        ..Settings::default()
    };
    assert!(characteristics(&paper(), 1.0, &bad_dt)
        .unwrap_err()
        .to_string()
        .contains("dt"));
}

#[test]
fn requests_over_the_step_budget_are_refused_before_running() {
    let s = Settings {
        periods: Some(1000),
        max_steps: 10_000,
        ..Settings::default()
    };
    match characteristics(&paper(), 1.0, &s) {
        Err(Error::StepBudget { needed, budget }) => {
            assert_eq!(budget, 10_000);
            assert!(needed >= 1e6);
        }
        other => panic!("expected a budget error, got {other:?}"),
    }
    let tiny = Settings {
        dt: Some(1e-300),
        ..Settings::default()
    };
    assert!(matches!(
        characteristics(&paper(), 1.0, &tiny),
        Err(Error::StepBudget { .. })
    ));
    assert!(matches!(
        history(&paper(), 1.0, &Settings::default(), 1e12, 100),
        Err(Error::StepBudget { .. })
    ));
}

/// The exact method takes no time step, but its switch search samples mass 1's oscillation
/// through each period: a stiff spring against a slow load (n1 = 3e4, ω = 0.003) is some 1.3e8
/// evaluations a period. The budget counts them, so such a request is refused before it runs,
/// as Newmark's is for its steps, rather than run for seconds (it took 7.5 s, and a history
/// 11 s, when only the grid's one step a period was counted).
#[test]
fn the_exact_method_is_held_to_the_budget_by_its_evaluations() {
    let stiff = Params { n1: 3e4, ..paper() };
    let exact = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    let refused = |r: Result<f64, Error>, budget: u64, at_least: f64| match r {
        Err(Error::StepBudget { needed, budget: b }) => {
            assert_eq!(b, budget);
            assert!(needed >= at_least, "needed {needed:e}");
        }
        other => panic!("expected a budget error, got {other:?}"),
    };
    let budget = exact.max_steps;
    for model in [Model::Penalty, Model::Clutch] {
        let s = Settings { model, ..exact };
        refused(
            characteristics(&stiff, 0.003, &s).map(|c| c.mean_v2),
            budget,
            1e8,
        );
        refused(
            sweep_omegas(&stiff, &[1.0, 0.003], &s).map(|w| w.mean_v2[0]),
            budget,
            1e8,
        );
        refused(
            history(&stiff, 0.003, &s, 2000.0, 500).map(|h| h.t[0]),
            budget,
            1e8,
        );
        // At ω = 0.1 a period is some 3.8e6 evaluations: within the default budget, over a
        // smaller one, and over it for a fixed number of periods that the default holds once.
        let small = Settings {
            max_steps: 3_000_000,
            ..s
        };
        refused(
            characteristics(&stiff, 0.1, &small).map(|c| c.mean_v2),
            3_000_000,
            3.7e6,
        );
        let periods = Settings {
            periods: Some(20),
            ..s
        };
        refused(
            characteristics(&stiff, 0.1, &periods).map(|c| c.mean_v2),
            budget,
            7e7,
        );
        let c = characteristics(&stiff, 0.1, &s).expect("one period is within the budget");
        assert!(c.steps <= budget + 4_000_000, "{} evaluations", c.steps);
        // The paper's drive is far inside it.
        assert!(characteristics(&paper(), 0.003, &s).is_ok());
    }
}

#[test]
fn reversed_sweep_range_is_refused() {
    let g = Grid {
        omega_min: 3.0,
        omega_max: 1.0,
        points: 10,
        log: false,
    };
    assert_eq!(
        sweep(&paper(), &g, &Settings::default()).unwrap_err(),
        Error::BadRange { min: 3.0, max: 1.0 }
    );
}

fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE / 4.0),
        Just(f64::MAX),
        Just(-f64::MAX),
        -10.0..10.0f64,
        0.01..1e4f64,
        any::<f64>(),
    ]
}

fn any_params() -> impl Strategy<Value = Params> {
    (
        proptest::array::uniform7(any_f64()),
        proptest::array::uniform4(any_f64()),
    )
        .prop_map(|(p, i)| Params {
            mu: p[0],
            h1: p[1],
            h2: p[2],
            n1: p[3],
            a: p[4],
            f2: p[5],
            lambda: p[6],
            initial: Initial {
                u1: i[0],
                u2: i[1],
                v1: i[2],
                v2: i[3],
            },
        })
}

fn any_settings() -> impl Strategy<Value = Settings> {
    (
        any_f64(),
        any_f64(),
        prop::option::of(0u32..50),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
    )
        .prop_map(|(dt, tolerance, periods, clutch, use_dt, exact)| Settings {
            model: if clutch {
                Model::Clutch
            } else {
                Model::Penalty
            },
            method: if exact {
                Method::Exact
            } else {
                Method::Newmark
            },
            dt: use_dt.then_some(dt),
            periods,
            tolerance,
            max_periods: 40,
            // A small budget keeps each case quick; refusal past it is part of what is tested.
            max_steps: 300_000,
            ..Settings::default()
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn characteristics_never_panics(p in any_params(), omega in any_f64(), s in any_settings()) {
        let _ = characteristics(&p, omega, &s);
    }

    #[test]
    fn history_never_panics(p in any_params(), omega in any_f64(), s in any_settings(), t_end in any_f64(), n in 0usize..5000) {
        let _ = history(&p, omega, &s, t_end, n);
    }

    #[test]
    fn sweep_never_panics(p in any_params(), lo in any_f64(), hi in any_f64(), points in 0usize..4, log in any::<bool>(), s in any_settings()) {
        let _ = sweep(&p, &Grid { omega_min: lo, omega_max: hi, points, log }, &s);
    }

    #[test]
    fn sweep_of_any_omegas_never_panics(p in any_params(), omegas in prop::collection::vec(any_f64(), 0..4), s in any_settings()) {
        let _ = sweep_omegas(&p, &omegas, &s);
    }

    #[test]
    fn warm_start_from_any_state_never_panics(p in any_params(), omega in any_f64(), s in any_settings(), warm in proptest::array::uniform4(any_f64())) {
        let _ = characteristics_from(&p, omega, &s, Some(warm));
    }
}

#[test]
fn a_sweep_over_budget_names_the_whole_budget() {
    let s = Settings {
        max_steps: 30_000,
        periods: Some(6),
        ..Settings::default()
    };
    let omegas = [3.0, 3.0, 3.0, 3.0, 3.0, 3.0];
    match sweep_omegas(&paper(), &omegas, &s) {
        Err(Error::StepBudget { needed, budget }) => {
            assert_eq!(budget, 30_000);
            assert!(needed > 30_000.0, "{needed}");
        }
        other => panic!("expected a budget error, got {other:?}"),
    }
}
