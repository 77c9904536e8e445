//! The Newmark stepper's own tests. The step loop sums its trapezoidal-rule integrals the
//! cheap way (each step adds its end values once, stretches of steps are corrected at their
//! ends): these hold it to the plain rule, written out here, h/2·(f(a) + f(b)) for every whole
//! step by `Integrals::add_piece`, and for a split step the pieces the stepper integrates
//! itself. The step matrices are held to finite differences of the step they linearise.

use super::{Kinematics, Segment, State, Stepper};
use crate::integrators::integrals::Integrals;
use crate::known::{paper, sensible};
use crate::model::params::Params;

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
            plain.steps += step.steps - 1;
            plain.switches += step.switches;
        } else {
            plain.add_piece(&before, &t, 0.5 * dt, before.v1 > before.v2);
        }
        plain.steps += 1;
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
    assert_eq!(whole.steps, plain.steps, "{what}: steps");
    assert_eq!(whole.switches, plain.switches, "{what}: switches");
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

/// The step from `from` by the fast affine path (`step`) and by the general substep agree: the
/// two ways of writing one Newmark step.
#[test]
fn the_affine_step_equals_the_general_substep() {
    for (name, p) in sensible() {
        let stepper = Stepper::new(&p, 1.3, 0.004);
        let mut s = stepper.start(0.0, 0.2, 0.0, 0.3, 0.1);
        for k in 0..2000 {
            let before = s;
            let engaged = stepper.step(&mut s);
            let general = stepper.substep(&before, stepper.dt, engaged);
            for (a, b) in [
                (s.u1, general.u1),
                (s.v1, general.v1),
                (s.v2, general.v2),
                (s.a1, general.a1),
            ] {
                // The state's scale is order one: the two paths differ only by rounding.
                assert!((a - b).abs() <= 1e-12, "{name}, step {k}: {a} vs {b}");
            }
        }
    }
}

/// Each step matrix is the derivative of the step it describes: a column against central
/// differences of the general substep (exact for an affine map, up to rounding).
#[test]
fn step_matrices_equal_finite_differences_of_the_step() {
    let p = paper();
    let stepper = Stepper::new(&p, 0.8, 0.01);
    let base = stepper.start(0.3, 0.1, 0.0, 0.2, 0.05);
    let vector = |s: &State| [s.u1, s.v1, s.a1, s.v2, s.a2];
    for engaged in [false, true] {
        for h in [0.01, 0.0037] {
            let m = stepper.step_matrix(engaged, h);
            for j in 0..5 {
                let eps = 1e-6;
                let shifted = |sign: f64| {
                    let mut x = vector(&base);
                    x[j] += sign * eps;
                    let k = Kinematics {
                        u1: x[0],
                        u2: base.u2,
                        v1: x[1],
                        a1: x[2],
                        v2: x[3],
                        a2: x[4],
                    };
                    let s = State {
                        u1: k.u1,
                        v1: k.v1,
                        a1: k.a1,
                        v2: k.v2,
                        a2: k.a2,
                        ..base
                    };
                    vector(&stepper.substep(&s, h, engaged))
                };
                let (plus, minus) = (shifted(1.0), shifted(-1.0));
                for r in 0..5 {
                    let fd = (plus[r] - minus[r]) / (2.0 * eps);
                    assert!(
                        (fd - m[(r, j)]).abs() <= 1e-7 * (1.0 + m[(r, j)].abs()),
                        "engaged {engaged}, h {h}: entry ({r}, {j}) {} vs finite difference {fd}",
                        m[(r, j)]
                    );
                }
            }
        }
    }
}
