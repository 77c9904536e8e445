//! Regressions for what the independent numerics review found.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::clutch::{Clutch, ClutchState};
use vibromotor::integrals::Integrals;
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
fn a_locked_clutch_with_negative_contact_force_releases_at_once() {
    let p = paper();
    let clutch = Clutch::new(
        &p,
        1.0,
        &Settings {
            model: Model::Clutch,
            ..Settings::default()
        },
    )
    .unwrap();
    // Locked, moving together, with mass 1 pulled back hard by its spring: mass 1 would have to
    // pull mass 2, which a one-way clutch cannot.
    let mut s = ClutchState {
        t: 0.0,
        u1: 1.0,
        u2: 0.0,
        v1: 0.0,
        v2: 0.0,
        a1: 0.0,
        a2: 0.0,
        locked: true,
    };
    let mut sums = Integrals::default();
    clutch.step(&mut s, &mut sums);
    assert!(!s.locked, "still locked after a step: {s:?}");
    assert!(s.v1 < s.v2, "mass 1 should fall behind: {s:?}");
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
