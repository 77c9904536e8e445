//! Physical units against the engine: a drive and its per-unit-mass model give the same motion,
//! and the dimensional consistency the mapping implies holds for the computed answers.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::{characteristics, omega_of, Drive, Initial, Method, Performance, Settings};

fn drive() -> Drive {
    Drive {
        m1: 0.05,
        m2: 0.2,
        k: 4935.0,
        c1: 1.57,
        c2: 2.0,
        c_lambda: 1570.0,
        f0: 5.0,
        f2: -0.05,
        initial: Initial::default(),
    }
}

fn performance(d: &Drive, freq: f64) -> Performance {
    let s = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    let w = omega_of(freq).unwrap();
    let c = characteristics(&d.params().unwrap(), w, &s).unwrap();
    Performance::new(w, c.mean_v2, c.a_n, c.a_v, c.eta, d.m1)
}

#[test]
fn scaling_every_mass_damping_and_force_alike_changes_no_speed() {
    // Ten times as heavy, stiff, damped and pushed: the same motion, ten times the powers.
    let d = drive();
    let big = Drive {
        m1: 10.0 * d.m1,
        m2: 10.0 * d.m2,
        k: 10.0 * d.k,
        c1: 10.0 * d.c1,
        c2: 10.0 * d.c2,
        c_lambda: 10.0 * d.c_lambda,
        f0: 10.0 * d.f0,
        f2: 10.0 * d.f2,
        ..d
    };
    for freq in [10.0, 40.0, 120.0] {
        let (a, b) = (performance(&d, freq), performance(&big, freq));
        assert!(
            (a.speed_m_s - b.speed_m_s).abs() <= 1e-12 * a.speed_m_s.abs(),
            "{freq} Hz: {a:?} {b:?}"
        );
        assert!((b.input_power_w / a.input_power_w - 10.0).abs() < 1e-10);
        assert!((b.power_w / a.power_w - 10.0).abs() < 1e-10);
        assert!((a.eta - b.eta).abs() <= 1e-12 * a.eta.abs());
    }
}

#[test]
fn a_stronger_drive_of_the_same_body_is_faster_and_the_power_balance_holds() {
    let d = drive();
    let strong = Drive {
        f0: 2.0 * d.f0,
        ..d
    };
    let (a, b) = (performance(&d, 40.0), performance(&strong, 40.0));
    assert!(b.speed_m_s > a.speed_m_s, "{a:?} {b:?}");
    // Against a load (F2 < 0) the useful power is negative work of the load... and η = A_n/A_v.
    assert!(a.power_w < 0.0 && a.input_power_w > 0.0);
    assert!((a.eta - a.power_w / a.input_power_w).abs() <= 1e-12 * a.eta.abs());
}
