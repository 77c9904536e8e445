//! Tests of the modes as pieces evaluate them: the fast construction (eigen-decomposition)
//! and the robust one (divided differences) give the same motion, every mode solves its
//! equations of motion, and the power integrals ∫σᵏe^{zσ} agree across their three ways.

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
