//! Properties of the engine on *valid* input, generated over ranges a user of the page can
//! reach: every request is answered, with finite characteristics of a converged steady state
//! whose energy balances, and bookkeeping that agrees with itself. (`bad_input.rs` covers
//! invalid and hostile input; here nothing generated is refused.)
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use proptest::prelude::*;
use vibromotor::{
    characteristics, history, sweep_omegas, Initial, Method, Model, Params, Settings,
};

/// Parameters a user can set on the page, kept where the default step budget suffices: λ up to
/// 500 at μ ≥ 0.2 needs at most about 2·10⁵ steps per period at ω ≥ 0.1.
fn valid_params() -> impl Strategy<Value = Params> {
    (
        (0.2..10.0f64, 0.02..1.0f64, 0.02..1.0f64, 0.2..3.0f64),
        (0.05..2.0f64, -0.01..0.01f64, 0.0..500.0f64),
        proptest::array::uniform4(-0.5..0.5f64),
    )
        .prop_map(|((mu, h1, h2, n1), (a, f2, lambda), i)| Params {
            mu,
            h1,
            h2,
            n1,
            a,
            f2,
            lambda,
            initial: Initial {
                u1: i[0],
                u2: i[1],
                v1: i[2],
                v2: i[3],
            },
        })
}

fn model() -> impl Strategy<Value = Model> {
    prop_oneof![Just(Model::Penalty), Just(Model::Clutch)]
}

fn method() -> impl Strategy<Value = Method> {
    prop_oneof![Just(Method::Newmark), Just(Method::Exact)]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn valid_input_reaches_a_steady_state_that_balances(
        p in valid_params(), omega in 0.1..5.0f64, model in model(), method in method(),
    ) {
        let s = Settings { model, method, ..Settings::default() };
        let c = characteristics(&p, omega, &s).unwrap();
        prop_assert!(c.converged, "no steady state: {c:?}");
        prop_assert!(c.change <= s.tolerance, "converged with change {}", c.change);
        for (name, v) in [("mean_v2", c.mean_v2), ("a_n", c.a_n), ("a_v", c.a_v), ("energy_residual", c.energy_residual)] {
            prop_assert!(v.is_finite(), "{name} = {v}");
        }
        prop_assert!(c.eta.is_finite() || c.a_v == 0.0);
        // The discretisation error of the automatic step is about 1e-5 of the work put in.
        prop_assert!(c.energy_residual.abs() < 1e-3, "energy residual {:e}: {c:?}", c.energy_residual);
        let a_n = p.f2 * c.mean_v2 * 2.0 * std::f64::consts::PI / omega;
        prop_assert!((c.a_n - a_n).abs() <= 1e-14 * a_n.abs(), "A_n {} vs f2·v̄2·T {a_n}", c.a_n);
        prop_assert!(c.periods >= 1 && c.periods <= s.max_periods);
        prop_assert!(c.steps >= u64::from(c.periods) * c.steps_per_period);
        prop_assert!(c.steps <= s.max_steps);
        // The exact method reports no time step; Newmark's divides the period.
        prop_assert_eq!(c.dt.is_nan(), method == Method::Exact);
        prop_assert!((0.0..=1.0).contains(&c.engaged_fraction), "{}", c.engaged_fraction);
    }

    /// The exact method's Newton search, which takes the orbit's characteristics from the
    /// period its last step starts (corrected along the step, `analysis::steady`), reaches the
    /// orbit that plain periods reach by contraction alone (taken to rounding).
    #[test]
    fn the_exact_newton_search_reaches_the_orbit_plain_periods_reach(
        p in valid_params().prop_filter("damped enough for plain periods", |p| p.h1 >= 0.05 && p.h2 >= 0.05),
        omega in 0.1..3.0f64,
    ) {
        let fast = Settings { method: Method::Exact, ..Settings::default() };
        let plain = Settings { accelerate: false, ..fast };
        let (a, b) = (characteristics(&p, omega, &fast).unwrap(), characteristics(&p, omega, &plain).unwrap());
        prop_assert!(a.converged && b.converged);
        // Where plain periods contract slowly, their last change (below 1e-12) understates
        // their distance from the orbit, change/(1 − ratio): as many periods again take them
        // to rounding (one set stopped 1e-10 off after 1,245 periods, at a ratio of 0.992).
        let b = characteristics(&p, omega, &Settings { periods: Some(2 * b.periods), ..plain }).unwrap();
        let period = 2.0 * std::f64::consts::PI / omega;
        // mean du2/dt may cross zero: its error against du2/dt's rms over the period.
        let rms_v2 = (b.dissipated_h2 / (p.h2 * period)).sqrt();
        prop_assert!((a.mean_v2 - b.mean_v2).abs() <= 1e-10 * rms_v2, "mean v2 {:e} vs {:e}", a.mean_v2, b.mean_v2);
        for (what, x, y) in [
            ("A_v", a.a_v, b.a_v),
            ("h1's dissipation", a.dissipated_h1, b.dissipated_h1),
            ("h2's dissipation", a.dissipated_h2, b.dissipated_h2),
        ] {
            prop_assert!((x - y).abs() <= 1e-10 * x.abs().max(y.abs()), "{what} {x:e} vs {y:e}");
        }
        // A search ending at the orbit to rounding (on Newton's step) balances its energy to
        // rounding; one ending by contraction to the tolerance, where jumps kept failing,
        // keeps the residual of a period periodic only to the tolerance, of the order plain
        // periods leave (the stored energy's change over the period).
        let bound = if a.change <= 1e-14 { 1e-12 } else { 1e-12f64.max(10.0 * b.energy_residual.abs()) };
        prop_assert!(a.energy_residual.abs() <= bound, "energy residual {:e} vs plain periods' {:e}", a.energy_residual, b.energy_residual);
    }

    #[test]
    fn a_fixed_number_of_periods_is_exactly_what_is_integrated(
        p in valid_params(), omega in 0.3..5.0f64, periods in 1u32..6, model in model(), method in method(),
    ) {
        let s = Settings { model, method, periods: Some(periods), ..Settings::default() };
        let c = characteristics(&p, omega, &s).unwrap();
        prop_assert_eq!(c.periods, periods);
        prop_assert!(c.steps >= u64::from(periods) * c.steps_per_period);
        // `converged` says whether the last two boundaries agree, whatever the periods.
        if method == Method::Newmark {
            prop_assert_eq!(c.converged, c.change <= s.tolerance);
        }
    }

    #[test]
    fn histories_are_finite_and_sampled_as_asked(
        p in valid_params(), omega in 0.3..5.0f64, model in model(), method in method(), t_end in 1.0..60.0f64, n in 2usize..3000,
    ) {
        let s = Settings { model, method, ..Settings::default() };
        let h = history(&p, omega, &s, t_end, n).unwrap();
        prop_assert!(h.len() >= 2 && h.len() <= n + 2, "{} samples for {n}", h.len());
        prop_assert_eq!(h.t[0], 0.0);
        prop_assert!(*h.t.last().unwrap() >= t_end - 1e-9);
        prop_assert!(h.t.windows(2).all(|w| w[1] > w[0]));
        for series in [&h.u1, &h.u2, &h.v1, &h.v2] {
            prop_assert!(series.iter().all(|v| v.is_finite()));
        }
        prop_assert_eq!((h.u1[0], h.v1[0]), (p.initial.u1, if model == Model::Clutch { h.v1[0] } else { p.initial.v1 }));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// An exact sweep, which rebuilds each ω's modes from the last ω's (`linear::rebuild`),
    /// gives every point as it is computed alone, to the bit: over the page's parameters, a
    /// stiff coupling too, and ω in any order (each rebuild starts from whatever ω came before).
    #[test]
    fn an_exact_sweep_gives_each_point_as_computed_alone(
        p in valid_params(),
        stiff in prop_oneof![Just(None), (2.0..9.0f64).prop_map(|e| Some(10f64.powf(e)))],
        omegas in proptest::collection::vec(0.1..5.0f64, 2..7),
        model in model(),
    ) {
        let p = Params { lambda: stiff.unwrap_or(p.lambda), ..p };
        let s = Settings { model, method: Method::Exact, ..Settings::default() };
        let swept = sweep_omegas(&p, &omegas, &s).unwrap();
        for (i, &omega) in omegas.iter().enumerate() {
            let alone = characteristics(&p, omega, &s).unwrap();
            for (what, a, b) in [
                ("mean_v2", swept.mean_v2[i], alone.mean_v2),
                ("a_v", swept.a_v[i], alone.a_v),
                ("eta", swept.eta[i], alone.eta),
                ("energy_residual", swept.energy_residual[i], alone.energy_residual),
            ] {
                prop_assert_eq!(a.to_bits(), b.to_bits(), "{} at ω = {}: {:e} against {:e}", what, omega, a, b);
            }
            prop_assert_eq!(swept.periods[i], alone.periods);
        }
    }
}
