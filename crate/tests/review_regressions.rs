//! Regressions for what the independent numerics review found.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::paper;
use vibromotor::{characteristics, Model, Params, Settings};

#[test]
fn no_friction_on_mass_2_is_never_reported_steady() {
    // With h2 = 0, f2 > 0 accelerates a free mass 2 for ever: there is no steady state. A
    // Newton jump through the nearly singular Jacobian once landed on an absurd state that
    // repeated to within the tolerance and was reported converged.
    let p = Params { h2: 0.0, ..paper() };
    for model in [Model::Penalty, Model::Clutch] {
        for omega in [1.0, 3.0, 10.0] {
            let s = Settings {
                model,
                max_periods: 300,
                ..Settings::default()
            };
            let c = characteristics(&p, omega, &s).unwrap();
            assert!(
                !c.converged,
                "{model:?} ω = {omega}: v̄2 = {} reported steady",
                c.mean_v2
            );
        }
    }
}

#[test]
fn nearly_frictionless_mass_2_is_steady_only_with_a_balanced_energy() {
    for h2 in [1e-12, 1e-9, 1e-6] {
        let p = Params { h2, ..paper() };
        for model in [Model::Penalty, Model::Clutch] {
            let s = Settings {
                model,
                max_periods: 300,
                ..Settings::default()
            };
            let c = characteristics(&p, 10.0, &s).unwrap();
            if c.converged {
                assert!(c.energy_residual.abs() < 1e-3, "{model:?} h2 = {h2}: {c:?}");
                assert!(
                    c.mean_v2.abs() <= 1.01 * p.f2 / h2,
                    "{model:?} h2 = {h2}: {c:?}"
                );
            }
        }
    }
}

#[test]
fn tolerance_looser_than_a_thousandth_is_refused() {
    let s = Settings {
        tolerance: 1e6,
        ..Settings::default()
    };
    let e = characteristics(&paper(), 1.0, &s).unwrap_err();
    assert!(e.to_string().starts_with("tolerance"), "{e}");
}

#[test]
fn automatic_step_respects_the_damped_stability_limit() {
    // A light mass 2 with heavy friction: the damping adds to the decay rate the chatter bound
    // assumes, and the automatic step must stay under the sharper limit.
    let p = Params {
        mu: 0.1,
        h1: 1.0,
        h2: 1.0,
        n1: 0.1,
        lambda: 1.0,
        ..paper()
    };
    let c = characteristics(&p, 0.02, &Settings::default()).unwrap();
    assert!(
        c.dt <= 0.5 * p.stable_step() * (1.0 + 1e-12),
        "dt {} vs {}",
        c.dt,
        p.stable_step()
    );
    assert!(p.stable_step() < p.chatter_bound());
}

#[test]
fn a_clutch_jump_that_lands_outside_its_mode_does_not_stop_convergence() {
    // Found by the independent high-precision reference (tests/reference/exact_mpmath.py): the
    // clutch's Newton jump landed on free masses with mass 1 the faster; the next period began
    // with a lossy lock, and the jumps cycled without converging. The reference's values:
    let cases = [
        (
            Params {
                mu: 5.0,
                n1: 2.0,
                ..paper()
            },
            1.0,
            0.110_477_242_038_636_53,
            0.040_796_329_391_638_325,
        ),
        (
            Params {
                h1: 0.01,
                h2: 0.02,
                ..paper()
            },
            0.5,
            0.224_363_263_725_092_02,
            0.158_722_833_379_689_45,
        ),
    ];
    let s = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    for (p, omega, mean_v2, eta) in cases {
        let c = characteristics(&p, omega, &s).unwrap();
        assert!(c.converged, "ω = {omega}: {c:?}");
        assert!(
            (c.mean_v2 / mean_v2 - 1.0).abs() < 1e-4,
            "ω = {omega}: {c:?}"
        );
        assert!((c.eta / eta - 1.0).abs() < 1e-4, "ω = {omega}: {c:?}");
    }
}
