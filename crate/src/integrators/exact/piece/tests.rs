//! Tests of the modes as pieces evaluate them: the fast construction (eigen-decomposition)
//! and the robust one (divided differences) give the same motion, every mode solves its
//! equations of motion, the power integrals ∫σᵏe^{zσ} agree across their three ways, and the
//! switch search finds a grazing contact far shorter than its step.

use super::super::modes::{engaged, engaged_robust, free, free_robust, locked, locked_robust};
use super::*;
use crate::known::paper;
use crate::model::params::Params;

/// The basis σᵏe^{νσ} and its derivative at one σ.
struct Values {
    value: [C64; MAX_TERMS],
    slope: [C64; MAX_TERMS],
}

impl Piece<'_> {
    fn values(&self, sigma: f64) -> Values {
        self.values_from(sigma, &self.mode.exps(sigma))
    }

    fn values_from(&self, sigma: f64, exps: &[C64; MAX_NODES]) -> Values {
        let nodes = &self.mode.nodes;
        let mut v = Values {
            value: [ZERO; MAX_TERMS],
            slope: [ZERO; MAX_TERMS],
        };
        for (t, &(node, k)) in self.mode.basis.iter().enumerate() {
            let e = exps[node];
            let nu = nodes.get(node);
            let (p, dp) = match k {
                0 => (1.0, 0.0),
                1 => (sigma, 1.0),
                2 => (sigma * sigma, 2.0 * sigma),
                _ => (sigma.powi(k as i32), k as f64 * sigma.powi(k as i32 - 1)),
            };
            v.value[t] = e * p;
            v.slope[t] = e * (nu * p + dp);
        }
        v
    }

    /// (u1, u2, v1, v2) at σ.
    fn state(&self, sigma: f64) -> [f64; 4] {
        self.state_from(&self.basis_at(sigma, &self.mode.exps(sigma)))
    }

    /// d/dσ of (u1, u2, v1, v2) at σ, from the basis' exact derivative.
    fn rates(&self, sigma: f64) -> [f64; 4] {
        let v = self.values(sigma);
        [U1, U2, V1, V2].map(|o| self.dot(self.out(o), &v.slope))
    }

    /// The relative velocity w at σ, as the mode computes it (directly, not as v1 − v2).
    fn relative(&self, sigma: f64) -> f64 {
        self.dot(self.out(W), &self.values(sigma).value)
    }
}

/// The right-hand side of the mode's equations of motion at (t, u1, u2, v1, v2).
/// `w` is du1/dt − du2/dt, given apart: with λ = 1e9 the difference of v1 and v2 would
/// lose the digits λ multiplies.
fn equations(p: &Params, omega: f64, kind: Kind, t: f64, x: [f64; 4], w: f64) -> [f64; 4] {
    let [u1, _, v1, v2] = x;
    let (k, load) = (p.n1 * p.n1, p.a * (omega * t).sin());
    match kind {
        Kind::Free | Kind::Engaged => {
            let coupling = if kind == Kind::Engaged {
                p.lambda * w
            } else {
                0.0
            };
            [
                v1,
                v2,
                load - p.h1 * v1 - k * u1 - coupling,
                (p.f2 - p.h2 * v2 + coupling) / p.mu,
            ]
        }
        Kind::Locked => {
            let a = (load + p.f2 - (p.h1 + p.h2) * v1 - k * u1) / (1.0 + p.mu);
            [v1, v1, a, a]
        }
    }
}

/// Parameter sets with every confluence the modes must survive.
fn hard_cases() -> Vec<(&'static str, Params, f64)> {
    let p = paper();
    vec![
        ("paper", p, 0.7),
        ("no friction on mass 2", Params { h2: 0.0, ..p }, 0.7),
        ("no spring", Params { n1: 0.0, ..p }, 0.7),
        (
            "no spring, no friction on mass 1",
            Params {
                n1: 0.0,
                h1: 0.0,
                ..p
            },
            0.7,
        ),
        ("undamped resonance", Params { h1: 0.0, ..p }, 1.0),
        ("critical damping", Params { h1: 2.0, ..p }, 0.7),
        ("no coupling", Params { lambda: 0.0, ..p }, 0.7),
        ("stiff coupling", Params { lambda: 1e9, ..p }, 0.7),
        (
            "locked resonance, frictionless",
            Params {
                h1: 0.0,
                h2: 0.0,
                ..p
            },
            1.0 / 3f64.sqrt(),
        ),
        (
            "nearly critical",
            Params {
                h1: 2.0 + 1e-9,
                ..p
            },
            0.7,
        ),
        (
            "nearly critical from below, slow spring",
            Params {
                mu: 1.0,
                h1: 0.0999999,
                h2: 0.1,
                n1: 0.05,
                ..p
            },
            1.0,
        ),
    ]
}

/// The fast construction by eigen-decomposition and the robust one by divided differences
/// give the same motion wherever the fast one applies.
#[test]
fn the_fast_and_the_robust_modes_agree() {
    let mut sets = crate::known::sensible();
    sets.push(("paper", paper()));
    for (name, p) in sets {
        for omega in [0.2, 0.9, 2.7] {
            let pairs = [
                (
                    free(&p, omega, None).unwrap(),
                    free_robust(&p, omega).unwrap(),
                ),
                (
                    engaged(&p, omega, None).unwrap(),
                    engaged_robust(&p, omega).unwrap(),
                ),
                (
                    locked(&p, omega, None).unwrap(),
                    locked_robust(&p, omega).unwrap(),
                ),
            ];
            for (fast, robust) in &pairs {
                assert!(
                    fast.basis.len() < robust.basis.len() + 4,
                    "{name}: the fast way was not taken"
                );
                let start = [
                    0.2,
                    0.5,
                    -0.1,
                    if fast.kind == Kind::Locked { -0.1 } else { 0.3 },
                ];
                let (a, b) = (
                    Piece::new(fast, 0.7, start, omega),
                    Piece::new(robust, 0.7, start, omega),
                );
                for sigma in [0.0, 0.3, 2.0, 7.0] {
                    let (x, y) = (a.state(sigma), b.state(sigma));
                    for i in 0..4 {
                        assert!(
                            (x[i] - y[i]).abs() <= 1e-12 * (1.0 + y[i].abs()),
                            "{name}, ω = {omega}, {:?}, σ = {sigma}: {x:?} vs {y:?}",
                            fast.kind
                        );
                    }
                    let (ga, gb) = (a.switching(sigma), b.switching(sigma));
                    assert!((ga.0 - gb.0).abs() <= 1e-12 * (1.0 + gb.0.abs()));
                    let (ia, ib) = (
                        a.integrals(sigma, omega, &a.mode.exps(sigma), None),
                        b.integrals(sigma, omega, &b.mode.exps(sigma), None),
                    );
                    for i in 0..4 {
                        assert!(
                            (ia[i] - ib[i]).abs() <= 1e-12 * (1.0 + ib[i].abs()),
                            "{name}: integral {i}: {ia:?} vs {ib:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn every_mode_solves_its_equations_of_motion() {
    for (name, p, omega) in hard_cases() {
        let modes = [
            free(&p, omega, None).unwrap(),
            engaged(&p, omega, None).unwrap(),
            locked(&p, omega, None).unwrap(),
        ];
        for mode in &modes {
            let t0 = 1.3;
            let start = if mode.kind == Kind::Locked {
                [0.2, 0.5, -0.1, -0.1]
            } else {
                [0.2, 0.5, -0.1, 0.3]
            };
            let piece = Piece::new(mode, t0, start, omega);
            let at0 = piece.state(0.0);
            for (a, b) in at0.iter().zip(&start) {
                assert!(
                    (a - b).abs() < 1e-13,
                    "{name}, {:?}: starts at {at0:?}, not {start:?}",
                    mode.kind
                );
            }
            for sigma in [0.01, 0.9, 4.0, 8.9] {
                let x = piece.state(sigma);
                let w = piece.relative(sigma);
                if mode.kind != Kind::Locked {
                    assert!(
                        (w - (x[2] - x[3])).abs() < 1e-14,
                        "{name}: w = {w} vs {:?}",
                        x
                    );
                }
                let want = equations(&p, omega, mode.kind, t0 + sigma, x, w);
                let got = piece.rates(sigma);
                for i in 0..4 {
                    let scale = 1.0 + want[i].abs();
                    assert!(
                        (got[i] - want[i]).abs() <= 1e-10 * scale,
                        "{name}, {:?}, σ = {sigma}: rate {i} is {} by the solution, {} by the equations",
                        mode.kind, got[i], want[i]
                    );
                }
            }
        }
    }
}

#[test]
fn power_integrals_agree_across_their_three_ways() {
    for (k, z) in [
        (1, C64::new(-0.3, 2.0)),
        (2, C64::new(0.0, 0.0)),
        (3, C64::new(-1.0, 0.5)),
        (5, C64::new(-40.0, 3.0)),
    ] {
        for tau in [0.5, 3.0] {
            let e = cexp(z * tau);
            let got = power_integral(k, z, tau, e);
            let quad = gauss_legendre(k, z, tau);
            assert!(
                (got - quad).norm() <= 1e-13 * quad.norm().max(1e-300),
                "k = {k}, z = {z}, τ = {tau}: {got} vs {quad}"
            );
        }
    }
    // σ² over [0, 3]: 9.
    assert!((gauss_legendre(2, C64::new(0.0, 0.0), 3.0).re - 9.0).abs() < 1e-13);
}

/// By brute force, the first σ in (0, `until`] where the switching function turns negative:
/// sampled a thousand times as often as the scan, a sign change bisected to rounding, and a
/// dip between two samples taken from its minimum (the slope's sign change, bisected).
fn dense_first_crossing(piece: &Piece, until: f64) -> Option<f64> {
    let bisect = |mut a: f64, mut b: f64, past: &dyn Fn(f64) -> bool| loop {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            return b;
        }
        if past(m) {
            b = m;
        } else {
            a = m;
        }
    };
    let negative = |s: f64| piece.switching(s).0 < 0.0;
    let n = (1000.0 * until / piece.mode.scan).ceil() as usize;
    let h = until / n as f64;
    let (mut a, mut slope_a) = (0.0, piece.switching(0.0).1);
    for i in 1..=n {
        let b = i as f64 * h;
        let (g_b, slope_b) = piece.switching(b);
        if g_b < 0.0 {
            return Some(bisect(a, b, &negative));
        }
        if slope_a < 0.0 && slope_b > 0.0 {
            let low = bisect(a, b, &|s| piece.switching(s).1 > 0.0);
            if negative(low) {
                return Some(bisect(a, low, &negative));
            }
        }
        (a, slope_a) = (b, slope_b);
    }
    None
}

/// The warning: a relative velocity that leaves zero and comes back within one
/// sampling interval. Mass 2 starts free at v2 = c with mass 1 at rest; mass 1's oscillation
/// nears v2 and, at one c*, just touches it (found from g(σ; c) = g(σ; 0) + c·e^{−h2σ/μ},
/// v2's own decay). Just below c* the relative velocity rises above zero for a moment (at the
/// shallowest, for less than a thousandth of the scan's step): the search must find the dip
/// where the dense search does, and just above c* find nothing. Without the scan's look at the
/// minimum between two samples, the dips of depth 1e-6 and less are missed.
#[test]
fn a_dip_far_shorter_than_the_scan_step_is_found_where_a_dense_search_finds_it() {
    let mut sets = vec![("paper", paper())];
    sets.extend(crate::known::sensible().into_iter().take(2));
    let mut dips = 0;
    for (name, p) in sets {
        for omega in [0.3, 1.0, 2.0] {
            let mode = free(&p, omega, None).unwrap();
            let rate = p.h2 / p.mu;
            let until = 3.0 * std::f64::consts::TAU / p.n1.max(omega);
            let at_rest = Piece::new(&mode, 0.0, [0.0, 0.0, 0.0, 0.0], omega);
            // c* = max over σ of −g(σ; 0)·e^{kσ}: on a fine grid, then golden-section search.
            let need = |s: f64| -at_rest.switching(s).0 * (rate * s).exp();
            let n = 20_000;
            let best = (1..=n)
                .map(|i| until * i as f64 / n as f64)
                .max_by(|x, y| need(*x).total_cmp(&need(*y)))
                .unwrap();
            if best > until * (1.0 - 1e-3) {
                // Mass 2's decay outpaces the swing: v2 is outrun first past the stretch.
                continue;
            }
            let (mut lo, mut hi) = (best - until / n as f64, best + until / n as f64);
            let phi = 0.5 * (5f64.sqrt() - 1.0);
            for _ in 0..80 {
                let (x1, x2) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
                if need(x1) > need(x2) {
                    hi = x2;
                } else {
                    lo = x1;
                }
            }
            let c_star = need(0.5 * (lo + hi));
            assert!(c_star > 0.0, "{name}: mass 1 never outruns v2 = 0");
            for depth in [1e-3, 1e-6, 1e-9] {
                let c = c_star * (1.0 - depth);
                let piece = Piece::new(&mode, 0.0, [0.0, 0.0, 0.0, c], omega);
                let reference = dense_first_crossing(&piece, until)
                    .unwrap_or_else(|| panic!("{name}, ω = {omega}: no dip at depth {depth}"));
                let mut work = 0;
                let found = piece.first_crossing(until, &mut work).map(|r| r.sigma);
                let found = found.unwrap_or_else(|| {
                    panic!(
                        "{name}, ω = {omega}, depth {depth}: the dip at σ = {reference} was missed"
                    )
                });
                // Where the dip is deep enough for its slope to fix the root, to rounding;
                // where it is shallowest, within the dip (its width is some 1e-4).
                let tolerance = if depth >= 1e-6 { 1e-12 } else { 1e-8 };
                assert!(
                    (found - reference).abs() <= tolerance * reference,
                    "{name}, ω = {omega}, depth {depth}: found {found}, dense {reference}"
                );
                // At the root to rounding: the relative velocity there is zero but for the
                // rounding of velocities of size c.
                let g = piece.switching(found).0;
                assert!(
                    g.abs() <= 1e-14 * c,
                    "{name}, ω = {omega}, depth {depth}: g = {g:e}"
                );
                if depth == 1e-9 {
                    // The shallowest dip is over a thousandth of a scan step after it began.
                    assert!(
                        piece.switching(found + 1e-3 * mode.scan).0 > 0.0,
                        "{name}: a long dip"
                    );
                }
                dips += 1;
                let above = Piece::new(&mode, 0.0, [0.0, 0.0, 0.0, c_star * (1.0 + depth)], omega);
                assert_eq!(
                    dense_first_crossing(&above, until),
                    None,
                    "{name}: c* too low"
                );
                assert!(
                    above.first_crossing(until, &mut work).is_none(),
                    "{name}, ω = {omega}, depth {depth}: a dip that stays positive was taken"
                );
            }
        }
    }
    assert!(dips >= 18, "only {dips} dips were tried");
}

/// A fresh piece's fast decay: from a state far from its resting value (the case of
/// `Piece::transient`'s doc, engaged with v1 − v2 = 0.9, over forty phases of the load), and
/// from random states of every kind of mode over the page's ranges, the search finds the
/// first crossing the dense search finds. (Before the scan looked at the fast decays it
/// missed the documented case and some 2 in 1,000 of the random ones.)
#[test]
fn a_fresh_start_is_searched_through_its_fast_decays() {
    let mut tried = 0;
    let mut check = |piece: &Piece, until: f64, what: &dyn Fn() -> String| {
        let reference = dense_first_crossing(piece, until);
        let found = piece.first_crossing(until, &mut 0).map(|c| c.sigma);
        match (reference, found) {
            (Some(r), Some(f)) => assert!(
                (r - f).abs() <= 1e-9 * (1.0 + r),
                "{}: dense {r}, found {f}",
                what()
            ),
            (r, f) => assert_eq!(
                r.is_some(),
                f.is_some(),
                "{}: dense {r:?}, found {f:?}",
                what()
            ),
        }
        tried += 1;
        reference
    };
    let p = Params {
        mu: 0.253,
        h1: 1.47,
        h2: 0.0164,
        n1: 0.496,
        lambda: 53.7,
        ..paper()
    };
    let omega = 0.469;
    let mode = engaged(&p, omega, None).unwrap();
    let until = 2.0 * std::f64::consts::TAU / omega.max(p.n1);
    let mut early = 0;
    for i in 0..40 {
        let t0 = i as f64 * std::f64::consts::TAU / omega / 40.0;
        let piece = Piece::new(&mode, t0, [0.145, 0.0, 0.451, -0.451], omega);
        let what = || format!("the documented case, t0 = {t0}");
        if check(&piece, until, &what).is_some_and(|r| r < mode.scan) {
            early += 1;
        }
    }
    assert!(early > 0, "no start dipped within the scan's first step");
    // Random starts (a fixed sequence), log-uniform over the page's ranges.
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..300 {
        let mut log_uniform = |lo: f64, decades: f64| lo * 10f64.powf(decades * uniform());
        let p = Params {
            h1: log_uniform(0.1, 2.3),
            h2: log_uniform(0.01, 3.0),
            mu: log_uniform(0.1, 2.0),
            n1: log_uniform(0.1, 1.5),
            lambda: log_uniform(10.0, 8.0),
            ..paper()
        };
        let omega = log_uniform(0.05, 2.0);
        let kind = ((3.0 * uniform()) as usize).min(2);
        let mode = [free, engaged, locked][kind](&p, omega, None).unwrap();
        let mut centred = || uniform() - 0.5;
        let (u1, v1, v2) = (centred(), centred(), centred());
        let start = [u1, 0.0, v1, if kind == 2 { v1 } else { v2 }];
        let piece = Piece::new(&mode, 10.0 * uniform(), start, omega);
        if piece.switching(0.0).0 <= 1e-6 {
            continue;
        }
        let until = 2.0 * std::f64::consts::TAU / omega.max(p.n1);
        let what = || format!("{:?}, {p:?}, ω = {omega}, from {start:?}", mode.kind);
        check(&piece, until, &what);
    }
    assert!(tried > 190, "only {tried} starts were tried");
}
