//! Test models with known answers, shared by the tests and the benchmarks.

use crate::model::params::Params;

/// The paper's parameters (13) and initial conditions (14).
pub fn paper() -> Params {
    Params::default()
}

/// Other sensible parameter sets for accuracy checks: a lighter and a heavier translating
/// mass, lighter damping near resonance, a stiffer coupling, a resisting load.
pub fn sensible() -> Vec<(&'static str, Params)> {
    let p = Params::default();
    vec![
        ("light mass 2", Params { mu: 0.5, ..p }),
        (
            "heavy mass 2, stiff spring",
            Params {
                mu: 5.0,
                n1: 2.0,
                ..p
            },
        ),
        (
            "light damping",
            Params {
                h1: 0.03,
                h2: 0.05,
                ..p
            },
        ),
        (
            "very light damping",
            Params {
                h1: 0.01,
                h2: 0.02,
                ..p
            },
        ),
        (
            "stiff coupling",
            Params {
                lambda: 1000.0,
                ..p
            },
        ),
        ("resisting load", Params { f2: -0.002, ..p }),
    ]
}

/// The paper's values with one parameter at an edge of its range, where a mode's exponents
/// meet each other or the load's ±iω (so that the exact modes take their robust way, or a
/// coupling vanishes or stiffens): what the exact method must survive besides [`sensible`].
pub fn degenerate() -> Vec<(&'static str, Params)> {
    let p = paper();
    vec![
        ("undamped resonance", Params { h1: 0.0, ..p }),
        ("no spring", Params { n1: 0.0, ..p }),
        ("no friction on mass 2", Params { h2: 0.0, ..p }),
        ("no coupling", Params { lambda: 0.0, ..p }),
        ("stiff coupling", Params { lambda: 1e9, ..p }),
        ("critical damping", Params { h1: 2.0, ..p }),
    ]
}

/// The steady response of mass 1 without coupling (λ = 0): u1 = X sin(ωt − φ) with
/// X = a / √((n1² − ω²)² + (h1ω)²) and tan φ = h1ω / (n1² − ω²). Returns (X, φ).
pub fn free_oscillator(params: &Params, omega: f64) -> (f64, f64) {
    let k = params.n1 * params.n1;
    let amplitude = params.a / ((k - omega * omega).powi(2) + (params.h1 * omega).powi(2)).sqrt();
    let phase = (params.h1 * omega).atan2(k - omega * omega);
    (amplitude, phase)
}

/// A_v of the decoupled oscillator over one period: π·a·X·sin φ.
pub fn free_oscillator_work(params: &Params, omega: f64) -> f64 {
    let (amplitude, phase) = free_oscillator(params, omega);
    std::f64::consts::PI * params.a * amplitude * phase.sin()
}

/// The steady velocity of a free mass 2 (λ = 0): f2 / h2.
pub fn free_drift(params: &Params) -> f64 {
    params.f2 / params.h2
}
