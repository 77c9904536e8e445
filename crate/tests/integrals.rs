//! The step loop sums its trapezoidal-rule integrals the cheap way (each step adds its end
//! values once, stretches of steps are corrected at their ends). These tests hold it to the
//! plain rule: one step per call, where every stretch is a single step and the rule is
//! h/2·(f(a) + f(b)) literally.
#![cfg(not(target_arch = "wasm32"))] // Native only: the wasm build is pinned by the golden test.

use vibromotor::known::{paper, sensible};
use vibromotor::newmark::{Integrals, Segment, Stepper};
use vibromotor::Params;

/// Runs `steps` steps from the initial state in one call of `advance` and one step per call,
/// and returns both sums and how many steps were split on the way.
fn both_ways<const LOCATED: bool>(
    p: &Params,
    omega: f64,
    dt: f64,
    steps: u64,
) -> (Integrals, Integrals, usize) {
    let stepper = Stepper::new(p, omega, dt);
    let i = p.initial;
    let start = stepper.start(0.0, i.u1, i.u2, i.v1, i.v2);

    let mut whole = Integrals::default();
    let mut s = start;
    let mut splits = 0;
    stepper.advance::<LOCATED>(&mut s, steps, &mut whole, |seg| {
        splits += usize::from(matches!(seg, Segment::Split { .. }))
    });

    let mut single = Integrals::default();
    let mut t = start;
    for _ in 0..steps {
        stepper.advance::<LOCATED>(&mut t, 1, &mut single, |_| {});
    }
    assert_eq!(
        s, t,
        "the state must not depend on how the steps are grouped"
    );
    (whole, single, splits)
}

fn assert_close(whole: &Integrals, single: &Integrals, what: &str) {
    let pairs = [
        ("∫v1·sin", whole.v1_sin, single.v1_sin),
        ("∫v1²", whole.v1_sq, single.v1_sq),
        ("∫v2²", whole.v2_sq, single.v2_sq),
        ("∫s·w²", whole.w_sq_engaged, single.w_sq_engaged),
        ("engaged time", whole.engaged_time, single.engaged_time),
    ];
    for (name, a, b) in pairs {
        let scale = a.abs().max(b.abs()).max(1e-300);
        assert!(
            (a - b).abs() <= 1e-11 * scale,
            "{what}: {name} grouped {a:e} vs step by step {b:e}"
        );
    }
    assert_eq!(whole.substeps, single.substeps, "{what}: substeps");
}

#[test]
fn grouped_sums_equal_the_plain_rule_with_split_steps() {
    for omega in [0.3, 1.0, 3.0] {
        let (whole, single, splits) = both_ways::<true>(&paper(), omega, 0.005, 20_000);
        assert!(
            splits >= 4,
            "ω = {omega}: the run should switch modes ({splits} splits)"
        );
        assert!(whole.engaged_time > 0.0 && whole.w_sq_engaged > 0.0);
        assert_close(&whole, &single, &format!("located, ω = {omega}"));
    }
}

#[test]
fn grouped_sums_equal_the_plain_rule_when_modes_change_between_steps() {
    for (name, p) in sensible() {
        let (whole, single, _) = both_ways::<false>(&p, 1.0, 0.01, 10_000);
        assert_close(&whole, &single, &format!("step-start rule, {name}"));
    }
}
