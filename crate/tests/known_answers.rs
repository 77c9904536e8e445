//! Known answers: with λ = 0 the masses decouple and both have closed-form steady states.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::{free_drift, free_oscillator_work, paper};
use vibromotor::{characteristics, Params, Settings};

fn decoupled() -> Params {
    Params {
        lambda: 0.0,
        ..paper()
    }
}

#[test]
fn decoupled_driving_work_matches_closed_form() {
    let p = decoupled();
    for omega in [0.05, 0.3, 0.9, 1.0, 1.2, 3.0, 5.0] {
        let c = characteristics(&p, omega, &Settings::default()).unwrap();
        let exact = free_oscillator_work(&p, omega);
        let err = (c.a_v / exact - 1.0).abs();
        assert!(c.converged, "ω = {omega}: not converged");
        assert!(
            err < 1e-4,
            "ω = {omega}: A_v = {} vs closed form {exact} (rel {err:e})",
            c.a_v
        );
    }
}

#[test]
fn decoupled_mass_2_relaxes_to_f2_over_h2() {
    let p = decoupled();
    for omega in [0.1, 1.0, 3.0] {
        let c = characteristics(&p, omega, &Settings::default()).unwrap();
        let err = (c.mean_v2 / free_drift(&p) - 1.0).abs();
        assert!(
            err < 1e-9,
            "ω = {omega}: mean du2/dt = {} vs f2/h2 = {}",
            c.mean_v2,
            free_drift(&p)
        );
        assert_eq!(c.dissipated_coupling, 0.0);
    }
}

#[test]
fn decoupled_driving_work_is_what_h1_dissipates() {
    // In steady state the driving force's work goes entirely into h1.
    let p = decoupled();
    let c = characteristics(&p, 0.8, &Settings::default()).unwrap();
    assert!(
        (c.dissipated_h1 / c.a_v - 1.0).abs() < 1e-5,
        "{} vs {}",
        c.dissipated_h1,
        c.a_v
    );
}

#[test]
fn chatter_bound_is_the_papers_number() {
    assert!((paper().chatter_bound() - 0.013_333_333_333_333_334).abs() < 1e-15);
    assert!(Params {
        lambda: 0.0,
        ..paper()
    }
    .chatter_bound()
    .is_infinite());
}
