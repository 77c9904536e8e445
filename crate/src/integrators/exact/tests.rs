//! Tests of the exact integrator: the switching function taken from w's where it is ±w's, an
//! ω too small for one period refused, and the recorded Jacobian and gradients against finite
//! differences of the period map and of the period's integrals.

use super::*;
use crate::known::paper;

/// The state `x` moved by `d` in (u1, v1, v2), its mode worked out afresh, its time kept
/// as `x` keeps it (the same origin, so the load's phase is computed the same way).
fn shifted(exact: &Exact, x: &ExactState, d: [f64; 3]) -> ExactState {
    let mut y = exact.start(Point {
        t: x.t,
        u1: x.u1 + d[0],
        u2: x.u2,
        v1: x.v1 + d[1],
        v2: x.v2 + d[2],
    });
    y.origin = x.origin;
    y
}

/// The recorded Jacobian of the period map against central differences of the map itself.
fn jacobian_error(model: Model, omega: f64) -> f64 {
    let s = Settings {
        model,
        method: crate::model::settings::Method::Exact,
        ..Settings::default()
    };
    let exact = Exact::new(&paper(), omega, &s, None).unwrap();
    let mut x = exact.initial();
    for _ in 0..40 {
        exact.period(&mut x, &mut Integrals::default(), None);
    }
    let mut j = Jacobian::default();
    exact.period(&mut x.clone(), &mut Integrals::default(), Some(&mut j));
    let map = |d: [f64; 3]| {
        let mut y = shifted(&exact, &x, d);
        exact.period(&mut y, &mut Integrals::default(), None);
        [y.u1, y.v1, y.v2]
    };
    let mut worst = 0.0f64;
    for col in 0..3 {
        let eps = 1e-6;
        let mut d = [0.0; 3];
        d[col] = eps;
        let plus = map(d);
        d[col] = -eps;
        let minus = map(d);
        for row in 0..3 {
            let fd = (plus[row] - minus[row]) / (2.0 * eps);
            worst = worst.max((fd - j.map[(row, col)]).abs() / (1.0 + j.map[(row, col)].abs()));
        }
    }
    worst
}

/// The free mode's switching function is −w to the bit, the penalty's engaged mode's w,
/// so a piece takes its coefficients from w's (`Mode::switch_of_w`); the clutch's is its
/// contact force, computed on its own.
#[test]
fn the_switching_function_is_taken_from_w_where_it_is_w() {
    let s = |model| Settings {
        model,
        method: crate::model::settings::Method::Exact,
        ..Settings::default()
    };
    for omega in [0.1, 1.0, 3.0] {
        let penalty = Exact::new(&paper(), omega, &s(Model::Penalty), None).unwrap();
        assert_eq!(
            penalty.modes[0].switch_of_w,
            Some(-1.0),
            "free, ω = {omega}"
        );
        assert_eq!(
            penalty.modes[1].switch_of_w,
            Some(1.0),
            "engaged, ω = {omega}"
        );
        let clutch = Exact::new(&paper(), omega, &s(Model::Clutch), None).unwrap();
        assert_eq!(clutch.modes[1].switch_of_w, None, "locked, ω = {omega}");
    }
}

/// An ω whose period overflows (a property test found 5.6e-309) is refused, not scanned
/// forever.
#[test]
fn an_omega_too_small_for_one_period_is_refused() {
    let s = Settings {
        method: crate::model::settings::Method::Exact,
        ..Settings::default()
    };
    for omega in [5.6e-309, 1e-300] {
        assert!(matches!(
            Exact::new(&paper(), omega, &s, None),
            Err(Error::StepBudget { .. })
        ));
    }
}

#[test]
fn the_recorded_jacobian_is_the_period_maps_derivative() {
    for omega in [0.5, 1.0, 3.0] {
        // The penalty field is continuous at its switches: the product of the pieces'
        // transition matrices is the whole derivative.
        let e = jacobian_error(Model::Penalty, omega);
        assert!(e < 1e-6, "penalty, ω = {omega}: off by {e:e}");
    }
    // The clutch's boundary state is free at ω = 3: its locks add saltation matrices.
    let e = jacobian_error(Model::Clutch, 3.0);
    assert!(e < 1e-6, "clutch: off by {e:e}");
}

/// The recorded gradients of a period's integrals and of u2's drift (what
/// `Integrator::corrected` applies) against central differences of the period itself,
/// on the orbit and away from it, for the paper's values, a stiff coupling and a
/// resisting load; and none for the clutch, whose lock is a jump.
#[test]
fn the_recorded_gradients_are_the_periods_derivatives() {
    let s = Settings {
        method: crate::model::settings::Method::Exact,
        ..Settings::default()
    };
    let stiff = Params {
        lambda: 1e6,
        ..paper()
    };
    let resisting = Params {
        f2: -0.001,
        ..paper()
    };
    // The stiff coupling's relative velocity is some 1e-7 where it acts: a difference
    // step larger than that would straddle the switch at the period's start.
    let cases = [
        ("paper", paper(), 1e-6),
        ("λ = 1e6", stiff, 1e-8),
        ("f2 < 0", resisting, 1e-6),
    ];
    for (name, params, eps) in cases {
        for omega in [0.3, 1.0, 2.2] {
            let exact = Exact::new(&params, omega, &s, None).unwrap();
            let mut x = exact.initial();
            // After two periods the start is well off the orbit; after forty, on it.
            for periods in [2, 40] {
                for _ in 0..periods {
                    exact.period(&mut x, &mut Integrals::default(), None);
                }
                let mut j = Jacobian::default();
                j.want_gradients();
                exact.period(&mut x.clone(), &mut Integrals::default(), Some(&mut j));
                let period = |d: [f64; 3]| {
                    let mut y = shifted(&exact, &x, d);
                    let mut sums = Integrals::default();
                    exact.period(&mut y, &mut sums, None);
                    let i = [sums.v1_sin, sums.v1_sq, sums.v2_sq, sums.w_sq_engaged];
                    [i[0], i[1], i[2], i[3], sums.engaged_time, y.u2 - x.u2]
                };
                for col in 0..3 {
                    let mut d = [0.0; 3];
                    d[col] = eps;
                    let plus = period(d);
                    d[col] = -eps;
                    let minus = period(d);
                    let mut shift = [0.0; 3];
                    shift[col] = 1.0;
                    let (sums, drift) = exact.corrected(&j, shift).unwrap();
                    let recorded = [
                        sums.v1_sin,
                        sums.v1_sq,
                        sums.v2_sq,
                        sums.w_sq_engaged,
                        sums.engaged_time,
                        drift,
                    ];
                    for (k, r) in recorded.into_iter().enumerate() {
                        let fd = (plus[k] - minus[k]) / (2.0 * eps);
                        let e = (fd - r).abs() / (1.0 + r.abs());
                        assert!(
                            e < 1e-5,
                            "{name}, ω = {omega}, {periods} periods, output {k} along {col}: \
                             recorded {r:e}, differences {fd:e}"
                        );
                    }
                }
            }
        }
    }
    let clutch = Settings {
        model: Model::Clutch,
        ..s
    };
    let exact = Exact::new(&paper(), 1.0, &clutch, None).unwrap();
    let mut j = Jacobian::default();
    j.want_gradients();
    assert!(exact.corrected(&j, [1.0; 3]).is_none());
}
