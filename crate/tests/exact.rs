//! The exact integrator's promises beyond agreeing with the independent reference
//! (`exact_reference.rs`): Newmark converges to it at second order (each characteristic, both
//! models), the penalty model converges to the exact clutch as 1/λ, a stiff λ costs it no more
//! than λ = 100 at the same μ but for a Newton period, degenerate parameters that confluent
//! exponents make awkward are solved all the same, its histories follow the same motion as
//! Newmark's and are one motion at any sampling (a sparse one taking every switch of its long
//! steps, a start at rounding releasing where its force turns negative), and a sweep, which
//! rebuilds each ω's modes from the last ω's, gives each point's answer as it is computed
//! alone.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::{degenerate, paper, sensible};
use vibromotor::{
    characteristics, history, sweep, Characteristics, Grid, Method, Model, Params, Settings,
};

fn exact(p: &Params, omega: f64, model: Model) -> Characteristics {
    let s = Settings {
        model,
        method: Method::Exact,
        ..Settings::default()
    };
    characteristics(p, omega, &s).unwrap()
}

fn newmark(p: &Params, omega: f64, steps: u64, model: Model) -> Characteristics {
    let s = Settings {
        model,
        dt: Some(2.0 * std::f64::consts::PI / omega / steps as f64),
        tolerance: 1e-12,
        ..Settings::default()
    };
    characteristics(p, omega, &s).unwrap()
}

/// Newmark's error against the exact answer falls fourfold as the step halves, for each of
/// the characteristics and both models (measured 2 ± 0.035 at 500–4000 steps a period).
#[test]
fn newmark_converges_to_the_exact_answer_at_second_order() {
    type Read = fn(&Characteristics) -> f64;
    let reads: [(&str, Read); 3] = [
        ("A_v", |c| c.a_v),
        ("mean v2", |c| c.mean_v2),
        ("η", |c| c.eta),
    ];
    for model in [Model::Penalty, Model::Clutch] {
        for omega in [0.5, 1.0, 3.0] {
            let truth = exact(&paper(), omega, model);
            let runs: Vec<Characteristics> = [500u64, 1000, 2000, 4000]
                .iter()
                .map(|&n| newmark(&paper(), omega, n, model))
                .collect();
            for (name, read) in reads {
                let errors: Vec<f64> = runs
                    .iter()
                    .map(|c| (read(c) / read(&truth) - 1.0).abs())
                    .collect();
                for w in errors.windows(2) {
                    let order = (w[0] / w[1]).log2();
                    assert!(
                        (order - 2.0).abs() < 0.1,
                        "{model:?}, ω = {omega}, {name}: errors {errors:?}, order {order}"
                    );
                }
            }
            // The default step is within the accuracy target of the truth.
            let default = Settings {
                model,
                ..Settings::default()
            };
            let default = characteristics(&paper(), omega, &default).unwrap();
            assert!((default.eta / truth.eta - 1.0).abs() < 1e-4);
        }
    }
}

#[test]
fn the_penalty_model_tends_to_the_exact_clutch_as_one_over_lambda() {
    for omega in [0.5, 3.0] {
        let clutch = exact(&paper(), omega, Model::Clutch);
        let gap = |lambda: f64| {
            let p = Params { lambda, ..paper() };
            (exact(&p, omega, Model::Penalty).eta - clutch.eta).abs()
        };
        let gaps: Vec<f64> = [1e3, 1e4, 1e5, 1e6].into_iter().map(gap).collect();
        for w in gaps.windows(2) {
            let ratio = w[0] / w[1];
            assert!((ratio - 10.0).abs() < 1.5, "ω = {omega}: gaps {gaps:?}");
        }
    }
}

/// λ from 1e4 to 1e9 costs the exact method what λ = 100 does at the same μ, but for a
/// Newton period more at a few ω (measured: at most 1.24 times the evaluations).
#[test]
fn a_stiff_coupling_costs_the_exact_method_no_more() {
    for mu in [0.1, 2.0] {
        for omega in [0.3, 1.0, 3.0] {
            let soft = exact(&Params { mu, ..paper() }, omega, Model::Penalty);
            for lambda in [1e4, 1e6, 1e9] {
                let p = Params {
                    lambda,
                    mu,
                    ..paper()
                };
                let stiff = exact(&p, omega, Model::Penalty);
                assert!(
                    stiff.converged && stiff.energy_residual.abs() < 1e-12,
                    "λ = {lambda}: {stiff:?}"
                );
                assert!(
                    stiff.steps as f64 <= 1.3 * soft.steps as f64,
                    "μ = {mu}, λ = {lambda}, ω = {omega}: {} vs {} evaluations",
                    stiff.steps,
                    soft.steps
                );
            }
        }
    }
    // Newmark refuses the same request: its chatter bound asks for too many steps.
    let p = Params {
        lambda: 1e9,
        mu: 0.1,
        ..paper()
    };
    assert!(characteristics(&p, 0.3, &Settings::default()).is_err());
}

#[test]
fn degenerate_parameters_are_solved_to_the_same_standard() {
    let p = paper();
    let cases = [
        (
            "no friction on mass 2, a load",
            Params {
                h2: 0.0,
                f2: -0.001,
                ..p
            },
            1.0,
        ),
        ("undamped mass 1 at resonance", Params { h1: 0.0, ..p }, 1.0),
        ("critical damping", Params { h1: 2.0, ..p }, 0.7),
        ("no coupling", Params { lambda: 0.0, ..p }, 0.7),
    ];
    for (name, q, omega) in cases {
        for model in [Model::Penalty, Model::Clutch] {
            let c = exact(&q, omega, model);
            assert!(c.converged, "{name}, {model:?}: {c:?}");
            assert!(c.energy_residual.abs() < 1e-11, "{name}, {model:?}: {c:?}");
            // Newmark with a fine step agrees to its own accuracy.
            let s = Settings {
                model,
                dt: Some(2.0 * std::f64::consts::PI / omega / 8000.0),
                tolerance: 1e-11,
                ..Settings::default()
            };
            let n = characteristics(&q, omega, &s).unwrap();
            for (what, a, b) in [("v̄2", c.mean_v2, n.mean_v2), ("A_v", c.a_v, n.a_v)] {
                assert!(
                    (a - b).abs() <= 1e-5 * b.abs().max(1e-6),
                    "{name}, {model:?}: {what} {a} exact, {b} Newmark"
                );
            }
        }
    }
}

/// An exact history is one motion however finely it is sampled: the switches are located on
/// the motion itself, not on the samples' grid, so a history of 40 samples and one of 2,000
/// agree where their samples coincide, to rounding (where a grid-bound switch would be off by
/// a fraction of the coarse interval, some 1e-2 of the motion).
#[test]
fn an_exact_history_is_the_same_motion_at_any_sampling() {
    for model in [Model::Penalty, Model::Clutch] {
        for (name, p) in sensible().into_iter().take(3).chain([("paper", paper())]) {
            let s = Settings {
                model,
                method: Method::Exact,
                ..Settings::default()
            };
            let omega = 1.3;
            let t_end = 4.0 * std::f64::consts::TAU / omega;
            let coarse = history(&p, omega, &s, t_end, 40).unwrap();
            let fine = history(&p, omega, &s, t_end, 2000).unwrap();
            assert_eq!(coarse.len(), 41, "{name}");
            assert!(
                fine.len() > 20 * coarse.len(),
                "{name}: {} samples",
                fine.len()
            );
            let scale = |x: &[f64]| x.iter().fold(1e-300f64, |m, v| m.max(v.abs()));
            let mut engaged = 0;
            for i in 0..coarse.len() {
                // The fine sample at the coarse one's instant (the grids are nested).
                let j = fine
                    .t
                    .iter()
                    .position(|&t| (t - coarse.t[i]).abs() <= 1e-13 * t_end)
                    .unwrap_or_else(|| panic!("{name}: no fine sample at t = {}", coarse.t[i]));
                for (what, a, b) in [
                    ("u1", &coarse.u1, &fine.u1),
                    ("u2", &coarse.u2, &fine.u2),
                    ("v1", &coarse.v1, &fine.v1),
                    ("v2", &coarse.v2, &fine.v2),
                ] {
                    assert!(
                        (a[i] - b[j]).abs() <= 1e-12 * scale(b),
                        "{model:?}, {name}, t = {}: {what} {} at 40 samples, {} at 2000",
                        coarse.t[i],
                        a[i],
                        b[j]
                    );
                }
                engaged += usize::from(coarse.engaged[i]);
            }
            assert!(
                engaged > 0 && engaged < coarse.len(),
                "{name}: no switching"
            );
        }
    }
}

/// A sparse history's step may hold hundreds of contacts: at ω = 0.023 with n1 = 3.6, a
/// quarter period (16 samples over four periods) spans some 70 time units of mass 1's ringing.
/// Every switch in it is taken (a fixed cap of 64 a step ended such steps in the wrong mode:
/// u2 at 4T was 224.745 at 16 samples against 224.616 at 400).
#[test]
fn a_sparse_history_takes_every_switch_in_its_long_steps() {
    let p = Params {
        mu: 1.3986631295838927,
        h1: 0.0013699824993166584,
        h2: 0.014488413085294922,
        n1: 3.556604706772059,
        lambda: 20.786115250339147,
        initial: vibromotor::Initial {
            u1: 0.43319145779785306,
            u2: 0.0,
            v1: -0.6574149679204457,
            v2: 0.06854724139217772,
        },
        ..paper()
    };
    let omega = 0.022566528804024474;
    let s = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    let t_end = 4.0 * std::f64::consts::TAU / omega;
    let last = |samples| {
        let h = history(&p, omega, &s, t_end, samples).unwrap();
        (h.u2[h.len() - 1], h.v1[h.len() - 1])
    };
    let (sparse, dense) = (last(16), last(400));
    assert!(
        (sparse.0 - dense.0).abs() <= 1e-12 * dense.0.abs(),
        "u2(4T): {} at 16 samples, {} at 400",
        sparse.0,
        dense.0
    );
    assert!(
        (sparse.1 - dense.1).abs() <= 1e-12,
        "v1(4T): {sparse:?} vs {dense:?}"
    );
}

/// A start that locks the clutch at once (v1 > v2: one body, momentum kept) begins its locked
/// stretch with a contact force at rounding; here the force rises and then turns negative
/// within the scan's first step. The release is where it turns negative (σ = 0.49), not at the
/// start's rounding: the root finder, bracketed from the start, took σ = 1e-15 and the clutch
/// then stayed locked, pulling, for 30 time units (u2 at T 0.08144 in one sample against
/// 0.0829557 in 4,000 and Newmark's).
#[test]
fn a_start_at_rounding_releases_where_the_force_turns_negative() {
    let p = Params {
        mu: 35.50224546855156,
        h1: 0.28696607747190905,
        h2: 7.954827162111485,
        n1: 0.5695684688441388,
        lambda: 2922.3141132201295,
        initial: vibromotor::Initial {
            u1: 0.2521586471292643,
            u2: 0.0,
            v1: 0.5793036335166708,
            v2: -0.5259116587828174,
        },
        ..paper()
    };
    let omega = 0.10263131009587316;
    let s = Settings {
        model: Model::Clutch,
        method: Method::Exact,
        ..Settings::default()
    };
    let t_end = std::f64::consts::TAU / omega;
    let u2 = |samples| {
        let h = history(&p, omega, &s, t_end, samples).unwrap();
        h.u2[h.len() - 1]
    };
    let (one, many) = (u2(1), u2(4000));
    assert!(
        (one - many).abs() <= 1e-10 * many.abs(),
        "u2(T): {one} in one sample, {many} in 4000"
    );
}

#[test]
fn exact_histories_follow_newmarks_motion_and_are_sampled_as_asked() {
    for model in [Model::Penalty, Model::Clutch] {
        let s = Settings {
            model,
            method: Method::Exact,
            ..Settings::default()
        };
        let h = history(&paper(), 3.0, &s, 20.0, 400).unwrap();
        assert!(h.len() >= 360 && h.len() <= 402, "{} samples", h.len());
        assert!(h.dt.is_finite() && h.dt > 0.0);
        // Newmark a hundred times finer on the same grid, every step kept: sample i of the
        // exact history is step 100·i of Newmark's.
        let per_period = (2.0 * std::f64::consts::PI / 3.0 / h.dt).round();
        let fine = Settings {
            model,
            dt: Some(h.dt / 100.0),
            ..Settings::default()
        };
        assert_eq!(
            fine.steps_per_period(&paper(), 3.0).unwrap(),
            100 * per_period as u64
        );
        let n = history(&paper(), 3.0, &fine, 20.0, 1_000_000).unwrap();
        assert_eq!(n.stride, 1);
        for i in (0..h.len()).step_by(7) {
            let j = 100 * i;
            if j >= n.len() {
                break;
            }
            assert!((h.t[i] - n.t[j]).abs() < 1e-9);
            for (what, a, b) in [
                ("u1", h.u1[i], n.u1[j]),
                ("u2", h.u2[i], n.u2[j]),
                ("v2", h.v2[i], n.v2[j]),
            ] {
                assert!(
                    (a - b).abs() < 1e-5,
                    "{model:?} t = {}: {what} {a} exact, {b} Newmark",
                    h.t[i]
                );
            }
        }
    }
}

/// The orbit's characteristics taken from the period a Newton step ends on, corrected along
/// the step to first order (`analysis::steady`), are those the plain periods reach without
/// Newton, where each period only contracts towards the orbit: every characteristic and
/// dissipation within 1e-11, the energy balance within 1e-12, in fewer periods.
#[test]
fn the_corrected_period_is_the_orbit_plain_periods_reach() {
    let plain = Settings {
        method: Method::Exact,
        accelerate: false,
        ..Settings::default()
    };
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-11 * a.abs().max(b.abs());
    // The lightly damped sets take plain periods by the thousand: these three suffice.
    let sets = std::iter::once(("paper", paper())).chain(
        vibromotor::known::sensible()
            .into_iter()
            .filter(|(name, _)| ["stiff coupling", "resisting load"].contains(name)),
    );
    for (name, p) in sets {
        for omega in [0.3, 1.0, 2.2] {
            let fast = exact(&p, omega, Model::Penalty);
            let slow = characteristics(&p, omega, &plain).unwrap();
            assert!(fast.converged && slow.converged, "{name}, ω = {omega}");
            for (what, a, b) in [
                ("mean v2", fast.mean_v2, slow.mean_v2),
                ("A_n", fast.a_n, slow.a_n),
                ("A_v", fast.a_v, slow.a_v),
                ("η", fast.eta, slow.eta),
                ("h1's dissipation", fast.dissipated_h1, slow.dissipated_h1),
                ("h2's dissipation", fast.dissipated_h2, slow.dissipated_h2),
                (
                    "λ's dissipation",
                    fast.dissipated_coupling,
                    slow.dissipated_coupling,
                ),
                (
                    "engaged fraction",
                    fast.engaged_fraction,
                    slow.engaged_fraction,
                ),
            ] {
                assert!(
                    close(a, b),
                    "{name}, ω = {omega}: {what} {a:e} against {b:e}"
                );
            }
            assert!(
                fast.energy_residual.abs() <= 1e-12,
                "{name}, ω = {omega}: {fast:?}"
            );
            assert!(
                fast.periods < slow.periods,
                "{name}, ω = {omega}: {} periods against {}",
                fast.periods,
                slow.periods
            );
        }
    }
}

/// A period the search leaves its integrals out of (it could not end the search by its
/// correction) that ends it all the same, at the period limit, is integrated again with them:
/// its characteristics are those of a period, not zeros. (Here the third period from the
/// initial conditions, between two Newton steps far from the orbit.)
#[test]
fn a_period_that_skipped_its_integrals_is_integrated_again_where_it_ends_the_search() {
    for max_periods in [2, 3] {
        let s = Settings {
            method: Method::Exact,
            max_periods,
            ..Settings::default()
        };
        let c = characteristics(&paper(), 1.0, &s).unwrap();
        assert!(!c.converged && c.periods == max_periods, "{c:?}");
        for (what, x) in [
            ("A_v", c.a_v),
            ("h1's dissipation", c.dissipated_h1),
            ("h2's dissipation", c.dissipated_h2),
            ("λ's dissipation", c.dissipated_coupling),
            ("engaged fraction", c.engaged_fraction),
        ] {
            assert!(
                x.is_finite() && x > 0.0,
                "{max_periods} periods: {what} {x:e}"
            );
        }
    }
}

/// Where Newton's first jumps fail far from the orbit (here from rest, mass 2 heavy and the
/// coupling's switches moving with every start), the search takes jumping up again once plain
/// periods have brought the state nearer, instead of contracting to the tolerance alone: it
/// reaches the orbit plain periods reach, in a fraction of their periods, and balances its
/// energy to rounding, not to the tolerance. (A property test found it: without the retry
/// it took 143 periods and left a residual of 2.3e-12.)
#[test]
fn jumps_that_failed_far_from_the_orbit_are_tried_again_nearer_it() {
    let p = Params {
        mu: 7.60932620157632,
        h1: 0.17222084472422963,
        h2: 0.12402234829351708,
        n1: 2.4301514622437357,
        a: 0.05,
        f2: -0.006500295591652556,
        lambda: 455.17696831829494,
        initial: vibromotor::Initial {
            u1: 0.0,
            u2: 0.0,
            v1: 0.0,
            v2: 0.0,
        },
    };
    let omega = 2.0766840015811137;
    let plain = Settings {
        method: Method::Exact,
        accelerate: false,
        ..Settings::default()
    };
    let fast = exact(&p, omega, Model::Penalty);
    let slow = characteristics(&p, omega, &plain).unwrap();
    assert!(fast.converged && slow.converged);
    for (what, a, b) in [
        ("mean v2", fast.mean_v2, slow.mean_v2),
        ("A_v", fast.a_v, slow.a_v),
        ("h1's dissipation", fast.dissipated_h1, slow.dissipated_h1),
    ] {
        assert!(
            (a - b).abs() <= 1e-10 * b.abs(),
            "{what} {a:e} against {b:e}"
        );
    }
    assert!(
        4 * fast.periods < slow.periods,
        "{} periods against plain periods' {}",
        fast.periods,
        slow.periods
    );
    assert!(fast.energy_residual.abs() <= 1e-13, "{fast:?}");
}

/// A nearly free mass 2 (h2 small, μ large) pushed by its constant force runs far ahead of a
/// heavily damped mass 1, the coupling never engages, and the orbit is known: du2/dt = f2/h2
/// throughout, and mass 1 a forced damped oscillator whose input a∫du1/dt·sin ωt over a period
/// is π·h1·V²/ω, V = aω/√((n1² − ω²)² + (h1·ω)²). The Newton step from rest to it is some 150
/// times du2/dt's rms over the first period, but within 100 times f2/h2, the speed it is
/// heading for: taken, it settles in a few periods. (A random set over the page's ranges
/// found it: the step was refused and 5,000 plain periods, contracting by 0.4 % each, ended
/// unconverged.)
#[test]
fn a_far_but_true_newton_step_to_a_nearly_free_mass_2_is_taken() {
    let p = Params {
        mu: 56.842122913188334,
        h1: 4.509912259598331,
        h2: 0.0014571205084612361,
        n1: 0.61467445963787,
        a: 0.20106690140200478,
        f2: 0.02676225643418205,
        lambda: 11048.736445655168,
        initial: vibromotor::Initial {
            u1: -0.262029633189637,
            u2: -0.4329927027397056,
            v1: -0.34720400324990386,
            v2: -0.24198254735926295,
        },
    };
    let omega = 0.04350284952789239;
    let amplitude =
        p.a * omega / ((p.n1 * p.n1 - omega * omega).powi(2) + (p.h1 * omega).powi(2)).sqrt();
    let a_v = std::f64::consts::PI * p.h1 * amplitude * amplitude / omega;
    for model in [Model::Penalty, Model::Clutch] {
        let c = exact(&p, omega, model);
        assert!(c.converged && c.periods <= 10, "{model:?}: {c:?}");
        assert_eq!(c.engaged_fraction, 0.0, "{model:?}");
        let mean_v2 = p.f2 / p.h2;
        assert!(
            (c.mean_v2 - mean_v2).abs() <= 1e-12 * mean_v2,
            "{model:?}: mean v2 {:e} against {mean_v2:e}",
            c.mean_v2
        );
        assert!(
            (c.a_v - a_v).abs() <= 1e-12 * a_v,
            "{model:?}: A_v {:e} against {a_v:e}",
            c.a_v
        );
    }
}

/// A jump refused as implausibly far (here mass 1 almost without spring or friction, so u1's
/// step dwarfs its motion over the first period) is tried again once plain periods have
/// brought the state nearer, as a failed one is: the search settles in some 120 periods
/// where, refused once for good, it ended unconverged after 5,000.
#[test]
fn a_jump_refused_as_implausible_is_tried_again_nearer_the_orbit() {
    let p = Params {
        mu: 1.418672890809908,
        h1: 0.010552123637592442,
        h2: 0.003202826406884061,
        n1: 0.006290895576694933,
        a: 0.8222134768514272,
        f2: 0.007454262994260705,
        lambda: 151199.85415231978,
        initial: vibromotor::Initial {
            u1: -0.018797151655547184,
            u2: 0.3259746489901505,
            v1: -0.14314576920395505,
            v2: 0.0674799990238324,
        },
    };
    for model in [Model::Penalty, Model::Clutch] {
        let c = exact(&p, 4.290005100197232, model);
        assert!(c.converged && c.periods <= 500, "{model:?}: {c:?}");
        assert!(c.energy_residual.abs() <= 1e-10, "{model:?}: {c:?}");
    }
}

/// A mass 1 almost without spring (n1 = 0.011) is pushed by the coupling's mean force some
/// 1,900 off its spring's rest, against an oscillation of some 0.2: the Newton step from the
/// start is some 1,800 times u1's scale over the first period, but within 100 times |f2|/n1²,
/// the spring's deflection under the constant force. Taken, the search settles in tens of
/// periods at most where, refused, it waited for some 3,300 plain periods to bring it nearer.
#[test]
fn a_far_but_true_newton_step_to_a_spring_far_from_rest_is_taken() {
    let p = Params {
        mu: 6.597903688846919,
        h1: 0.0020642686421113825,
        h2: 4.248208722499093,
        n1: 0.010812769072913175,
        a: 0.3680018834883627,
        f2: 0.041823279061716914,
        lambda: 47.47206652202901,
        initial: vibromotor::Initial {
            u1: 0.21605032418030146,
            u2: -0.06421916112104353,
            v1: -0.235082507677277,
            v2: 0.29189103085092627,
        },
    };
    for model in [Model::Penalty, Model::Clutch] {
        let c = exact(&p, 0.5927893245637057, model);
        // (6 and 54 periods: the clutch's first jumps, far from the orbit, may fail.)
        assert!(c.converged && c.periods <= 100, "{model:?}: {c:?}");
        assert!(c.energy_residual.abs() <= 1e-12, "{model:?}: {c:?}");
    }
}

/// The load's phase comes back to the bit at every period boundary, however many periods
/// are done: after 3,000 plain periods at the paper's values the boundaries agree to
/// rounding. (With the absolute time in the phase, ω·t's rounding left them 1e-12 to 7e-12
/// apart there, above the exact method's tolerance of 1e-12: a search that ran that long
/// could not settle.)
#[test]
fn thousands_of_periods_keep_the_load_in_phase() {
    for model in [Model::Penalty, Model::Clutch] {
        for omega in [0.5, 3.0] {
            let s = Settings {
                model,
                method: Method::Exact,
                accelerate: false,
                periods: Some(3000),
                ..Settings::default()
            };
            let c = characteristics(&paper(), omega, &s).unwrap();
            assert!(
                c.change <= 1e-14,
                "{model:?}, ω = {omega}: change {:e}",
                c.change
            );
        }
    }
}

/// A component far off its own motion (u1 some 2,350 off the spring's rest, n1 = 0.002,
/// against an oscillation of 0.02) carries a rounding of 2.6e-11 of its scale in its value
/// alone: the change between boundaries is measured less the values' own resolution, so the
/// search settles instead of running to the period limit at a change of 2.6e-11 (as the
/// clutch did, 5,000 periods, before).
#[test]
fn a_component_far_off_its_motion_settles_at_its_resolution() {
    let p = Params {
        mu: 0.013979782119649974,
        h1: 1.2331228976536466,
        h2: 0.010420983515114435,
        n1: 0.0019060773786017116,
        a: 0.6170401799842721,
        f2: -0.008531982146844738,
        lambda: 787865.2107958384,
        initial: vibromotor::Initial {
            u1: 0.129546822034041,
            u2: -0.4703505256633941,
            v1: 0.023669340139168438,
            v2: -0.3820474139232518,
        },
    };
    for model in [Model::Penalty, Model::Clutch] {
        let c = exact(&p, 4.856153127130987, model);
        assert!(c.converged && c.periods <= 20, "{model:?}: {c:?}");
        assert!(c.energy_residual.abs() <= 1e-12, "{model:?}: {c:?}");
    }
}

/// A sweep hands each ω's modes to the next ω, which rebuilds them from what does not depend on
/// ω: every point is the one computed alone, to the bit, for both models, over the sensible
/// and the degenerate sets (through the resonance of mass 1 at ω = 1 undamped, where the
/// robust construction takes over and gives the mode back).
#[test]
fn a_sweep_gives_each_point_as_it_is_computed_alone() {
    let mut sets = sensible();
    sets.push(("paper", paper()));
    // A steady state needs the spring and mass 2's friction (without them the search runs
    // to its period limit at every ω).
    sets.extend(
        degenerate()
            .into_iter()
            .filter(|(_, p)| p.n1 > 0.0 && p.h2 > 0.0),
    );
    let grid = Grid {
        omega_min: 0.05,
        omega_max: 5.0,
        points: 41,
        log: true,
    };
    for (name, p) in &sets {
        for model in [Model::Penalty, Model::Clutch] {
            let s = Settings {
                model,
                method: Method::Exact,
                ..Settings::default()
            };
            let swept = sweep(p, &grid, &s).unwrap();
            for (i, &omega) in swept.omega.iter().enumerate() {
                let alone = characteristics(p, omega, &s).unwrap();
                let what = format!("{name}, {model:?}, ω = {omega}");
                let pairs = [
                    (swept.mean_v2[i], alone.mean_v2),
                    (swept.a_n[i], alone.a_n),
                    (swept.a_v[i], alone.a_v),
                    (swept.eta[i], alone.eta),
                    (swept.energy_residual[i], alone.energy_residual),
                ];
                for (a, b) in pairs {
                    assert_eq!(a.to_bits(), b.to_bits(), "{what}: {a:e} against {b:e}");
                }
                assert_eq!(swept.periods[i], alone.periods, "{what}");
            }
        }
    }
}
