//! Tests of the integrator interface, run on every integrator behind it, and of the Newton
//! jumps' Jacobians against finite differences of the period map they linearise.

use super::clutch::{Clutch, ClutchState};
use super::integrals::Integrals;
use super::integrator::{Integrator, Point, Task};
use super::newmark::State;
use super::penalty::Penalty;
use crate::known::{paper, sensible};
use crate::model::error::Error;
use crate::model::params::Params;
use crate::model::settings::{Model, Settings, SwitchRule};

/// The interface's promises, for one integrator: advancing in one call or step by step gives
/// the same state and the same counts; a period ends exactly at its end; the initial state is
/// the initial conditions; every step is counted.
fn check_interface<I: Integrator>(integrator: &I, what: &str) {
    let n = integrator.steps_per_period();
    let start = integrator.initial();
    let p0 = integrator.point(&start);
    let i = integrator.params().initial;
    assert_eq!(
        (p0.t, p0.u1, p0.u2),
        (0.0, i.u1, i.u2),
        "{what}: initial state"
    );

    let (mut grouped, mut single) = (start, start);
    let (mut a, mut b) = (Integrals::default(), Integrals::default());
    integrator.advance(&mut grouped, n, &mut a, None);
    for _ in 0..n {
        integrator.advance(&mut single, 1, &mut b, None);
    }
    assert_eq!(
        integrator.point(&grouped),
        integrator.point(&single),
        "{what}: grouping"
    );
    assert_eq!(
        (a.steps, a.switches),
        (b.steps, b.switches),
        "{what}: counts"
    );
    assert!(a.steps >= n, "{what}: {} steps counted for {n}", a.steps);

    let mut s = start;
    let mut sums = Integrals::default();
    integrator.period(&mut s, &mut sums, None);
    let period = 2.0 * std::f64::consts::PI / integrator.omega();
    assert_eq!(integrator.point(&s).t, period, "{what}: period end");
    assert!(sums.v1_sq > 0.0 && sums.steps >= n, "{what}: {sums:?}");
    assert!(
        (integrator.dt() * n as f64 - period).abs() <= 1e-12 * period,
        "{what}: the grid divides the period"
    );
}

#[test]
fn every_integrator_keeps_the_interface() {
    let clutch = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    for (name, p) in sensible() {
        for omega in [0.3, 1.0, 3.0] {
            let s = Settings::default();
            check_interface(
                &Penalty::new(&p, omega, &s).unwrap(),
                &format!("penalty, {name}, ω = {omega}"),
            );
            let step_start = Settings {
                switch_rule: SwitchRule::StepStart,
                ..s
            };
            check_interface(
                &Penalty::new(&p, omega, &step_start).unwrap(),
                &format!("penalty (step start), {name}, ω = {omega}"),
            );
            check_interface(
                &Clutch::new(&p, omega, &clutch).unwrap(),
                &format!("clutch, {name}, ω = {omega}"),
            );
        }
    }
}

/// The integrator's type name, to see which one `run` chose.
struct Which;

impl Task for Which {
    type Output = &'static str;
    fn run<I: Integrator>(self, _: &I) -> Result<&'static str, Error> {
        Ok(std::any::type_name::<I>())
    }
}

#[test]
fn run_picks_the_integrator_the_settings_name() {
    let p = paper();
    let pick = |model, switch_rule| {
        let s = Settings {
            model,
            switch_rule,
            ..Settings::default()
        };
        super::run(&p, 1.0, &s, Which).unwrap()
    };
    assert!(pick(Model::Penalty, SwitchRule::Located).ends_with("Penalty"));
    assert!(pick(Model::Penalty, SwitchRule::StepStart).ends_with("Penalty"));
    assert!(pick(Model::Clutch, SwitchRule::Located).ends_with("Clutch"));
    let exact = Settings {
        method: crate::model::settings::Method::Exact,
        ..Settings::default()
    };
    assert!(super::run(&p, 1.0, &exact, Which)
        .unwrap()
        .ends_with("Exact"));
    let bad = Params { mu: -1.0, ..p };
    assert!(super::run(&bad, 1.0, &Settings::default(), Which).is_err());
}

/// The penalty integrator's Jacobian of the period map, from the recorded runs, against
/// central differences of the period map itself: the largest error of an entry relative to
/// its row's scale.
fn jacobian_error(p: &Params, omega: f64) -> f64 {
    let penalty = Penalty::new(p, omega, &Settings::default()).unwrap();
    // Near the steady orbit, where Newton works.
    let mut s = penalty.initial();
    for _ in 0..30 {
        penalty.period(&mut s, &mut Integrals::default(), None);
    }
    let mut runs = Vec::new();
    penalty.period(&mut s.clone(), &mut Integrals::default(), Some(&mut runs));
    let phi = penalty.jacobian(&runs);
    let vector = |s: &State| [s.u1, s.v1, s.a1, s.v2, s.a2];
    let mut worst = 0.0f64;
    for j in 0..5 {
        // The map is affine between switches: a larger step only lowers the rounding error.
        let eps = 1e-5;
        let after = |sign: f64| {
            let mut x = vector(&s);
            x[j] += sign * eps;
            let mut t = State {
                u1: x[0],
                v1: x[1],
                a1: x[2],
                v2: x[3],
                a2: x[4],
                ..s
            };
            penalty.period(&mut t, &mut Integrals::default(), None);
            vector(&t)
        };
        let (plus, minus) = (after(1.0), after(-1.0));
        for r in 0..5 {
            let fd = (plus[r] - minus[r]) / (2.0 * eps);
            let scale = (0..5).map(|c| phi[(r, c)].abs()).fold(1.0, f64::max);
            worst = worst.max((fd - phi[(r, j)]).abs() / scale);
        }
    }
    worst
}

/// Where the coupling switches, the Jacobian holds each split's θ fixed although θ moves with
/// the state; the coupling force vanishes there, so that costs only a small error (about 1e-3
/// at the paper's values), which Newton's method absorbs as a slightly slower convergence.
/// Where mass 2 runs away from mass 1 (a strong f2, no coupling), no step splits and the
/// Jacobian is the period map's exactly.
#[test]
fn the_penalty_jacobian_matches_finite_differences_of_the_period_map() {
    for omega in [0.5, 1.0, 3.0] {
        let e = jacobian_error(&paper(), omega);
        assert!(
            e < 5e-3,
            "ω = {omega}: Jacobian off by {e:e} of its row scale"
        );
        let apart = Params {
            lambda: 0.0,
            f2: 5.0,
            ..paper()
        };
        let e = jacobian_error(&apart, omega);
        assert!(e < 1e-6, "masses apart, ω = {omega}: Jacobian off by {e:e}");
    }
}

#[test]
fn a_locked_clutch_with_negative_contact_force_releases_at_once() {
    let p = paper();
    let settings = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    let clutch = Clutch::new(&p, 1.0, &settings).unwrap();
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
    clutch.advance(&mut s, 1, &mut Integrals::default(), None);
    assert!(!s.locked, "still locked after a step: {s:?}");
    assert!(s.v1 < s.v2, "mass 1 should fall behind: {s:?}");
}

#[test]
fn a_clutch_started_with_mass_1_faster_locks_with_momentum_conserved() {
    let p = paper();
    let settings = Settings {
        model: Model::Clutch,
        ..Settings::default()
    };
    let clutch = Clutch::new(&p, 1.0, &settings).unwrap();
    // At the load's crest, so that mass 1 keeps pushing once the two move together.
    let s = clutch.start(Point {
        t: std::f64::consts::FRAC_PI_2,
        u1: 0.0,
        u2: 0.0,
        v1: 0.3,
        v2: 0.0,
    });
    assert!(clutch.engaged(&s));
    let v = clutch.point(&s).v1;
    assert!((v - 0.3 / (1.0 + p.mu)).abs() < 1e-15, "{v}");
}
