//! The step loop sums its trapezoidal-rule integrals the cheap way (each step adds its end
//! values once, stretches of steps are corrected at their ends). These tests hold it to the
//! plain rule, written out here: h/2·(f(a) + f(b)) for every whole step, by
//! `Integrals::add_piece`, and for a split step the pieces the stepper integrates itself.
#![cfg(not(target_arch = "wasm32"))] // Native only: the wasm build is pinned by the golden test.

use vibromotor::integrals::Integrals;
use vibromotor::known::{paper, sensible};
use vibromotor::newmark::{Segment, Stepper};
use vibromotor::Params;

/// Runs `steps` steps from the initial state in one call of `advance`, and one step at a time
/// with the plain rule as reference; returns both sums and how many steps were split.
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
    stepper.advance::<LOCATED>(&mut s, steps, &mut whole, |_| {});

    let mut plain = Integrals::default();
    let mut splits = 0;
    let mut t = start;
    for _ in 0..steps {
        let before = t;
        let mut step = Integrals::default();
        let mut split = None;
        stepper.advance::<LOCATED>(&mut t, 1, &mut step, |seg| {
            if let Segment::Split { engaged, theta } = seg {
                split = Some((engaged, theta));
            }
        });
        if let Some((engaged, theta)) = split {
            // The two pieces of a split step, each by the plain rule, rebuilt from θ.
            splits += 1;
            let mid = stepper.substep(&before, theta * dt, engaged);
            plain.add_piece(&before, &mid, 0.5 * theta * dt, engaged);
            plain.add_piece(&mid, &t, 0.5 * (1.0 - theta) * dt, !engaged);
            plain.substeps += step.substeps;
        } else {
            plain.add_piece(&before, &t, 0.5 * dt, before.v1 > before.v2);
        }
    }
    assert_eq!(
        s, t,
        "the state must not depend on how the steps are grouped"
    );
    (whole, plain, splits)
}

fn assert_close(whole: &Integrals, plain: &Integrals, what: &str) {
    let pairs = [
        ("∫v1·sin", whole.v1_sin, plain.v1_sin),
        ("∫v1²", whole.v1_sq, plain.v1_sq),
        ("∫v2²", whole.v2_sq, plain.v2_sq),
        ("∫s·w²", whole.w_sq_engaged, plain.w_sq_engaged),
        ("engaged time", whole.engaged_time, plain.engaged_time),
    ];
    for (name, a, b) in pairs {
        let scale = a.abs().max(b.abs()).max(1e-300);
        assert!(
            (a - b).abs() <= 1e-11 * scale,
            "{what}: {name} grouped {a:e} vs the plain rule {b:e}"
        );
    }
    assert_eq!(whole.substeps, plain.substeps, "{what}: substeps");
}

#[test]
fn grouped_sums_equal_the_plain_rule_with_split_steps() {
    for omega in [0.3, 1.0, 3.0] {
        let (whole, plain, splits) = both_ways::<true>(&paper(), omega, 0.005, 20_000);
        assert!(
            splits >= 4,
            "ω = {omega}: the run should switch modes ({splits} splits)"
        );
        assert!(whole.engaged_time > 0.0 && whole.w_sq_engaged > 0.0);
        assert_close(&whole, &plain, &format!("located, ω = {omega}"));
    }
}

#[test]
fn grouped_sums_equal_the_plain_rule_when_modes_change_between_steps() {
    for (name, p) in sensible() {
        let (whole, plain, _) = both_ways::<false>(&p, 1.0, 0.01, 10_000);
        assert_close(&whole, &plain, &format!("step-start rule, {name}"));
    }
}
