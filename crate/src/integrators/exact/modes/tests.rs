//! Tests of the modes' construction: the cubic's and the quadratic's roots keep their digits,
//! and a mode rebuilt at another ω is the mode built afresh.

use super::*;
use crate::known::{degenerate, paper, sensible};

type Build = fn(&Params, f64, Option<Mode>) -> Result<Mode, Error>;

/// Each mode, at one ω after another and from the one before where it can be, is the mode
/// built afresh at that ω, to the bit (Debug's shortest round-trip digits of every field);
/// across resonances (where the robust way takes over and gives the mode back) and the
/// degenerate parameters. The rebuilt ones are told by their basis's buffer, which a
/// rebuilt mode keeps: nearly every mode the eigen-decomposition builds after one it built
/// must be rebuilt, or the test would test nothing (and the sweeps gain nothing).
#[test]
fn a_rebuilt_mode_is_the_mode_built_afresh() {
    let mut sets = sensible();
    sets.push(("paper", paper()));
    sets.extend(degenerate());
    // A geometric grid, then back through the resonances of mass 1 (ω = 1) and of the
    // locked masses (1/√3 at the paper's μ).
    let mut omegas: Vec<f64> = (0..70).map(|i| 0.05 * 1.07f64.powi(i)).collect();
    omegas.extend([
        1.2,
        1.0 + 1e-3,
        1.0,
        1.0 - 1e-3,
        0.7,
        1.0 / 3f64.sqrt(),
        0.5,
    ]);
    let kinds: [(&str, Build); 3] = [("free", free), ("engaged", engaged), ("locked", locked)];
    let (mut rebuilt, mut not_rebuilt) = (0, 0);
    for (name, p) in &sets {
        for (kind, build) in kinds {
            let mut previous: Option<Mode> = None;
            for &omega in &omegas {
                // A mode the linear way after one the linear way: rebuilt, unless the
                // harmonic responses' pattern of zeros moved (not on this grid).
                let kept = previous
                    .as_ref()
                    .filter(|m| m.eigen.is_some())
                    .map(|m| m.basis.as_ptr());
                let fresh = build(p, omega, None);
                let again = build(p, omega, previous.take());
                let what = format!("{name}, {kind} mode, ω = {omega}");
                match (fresh, again) {
                    (Ok(fresh), Ok(again)) => {
                        assert_eq!(format!("{fresh:?}"), format!("{again:?}"), "{what}");
                        if kept == Some(again.basis.as_ptr()) {
                            rebuilt += 1;
                        } else if kept.is_some() && again.eigen.is_some() {
                            not_rebuilt += 1;
                        }
                        previous = Some(again);
                    }
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{what}"),
                    (a, b) => panic!("{what}: {a:?} against {b:?}"),
                }
            }
        }
    }
    assert!(
        rebuilt > 2000 && not_rebuilt * 100 <= rebuilt,
        "{rebuilt} rebuilt, {not_rebuilt} built afresh after a mode that could be"
    );
}

#[test]
fn cubic_roots_are_accurate_for_a_stiff_coupling() {
    // λ = 1e9: the slow roots must keep their digits beside a root of about −1.5e9.
    for lambda in [1e2, 1e5, 1e9] {
        let (h1, h2, mu, k) = (0.1, 0.1, 2.0, 1.0);
        let c2 = h1 + lambda + (h2 + lambda) / mu;
        let c1 = (h1 * h2 + lambda * (h1 + h2)) / mu + k;
        let c0 = k * (h2 + lambda) / mu;
        let roots = cubic_roots(c2, c1, c0);
        for r in roots {
            let residual = ((r + c2) * r + c1) * r + c0;
            let scale = r.norm().powi(3) + c2 * r.norm_sqr() + c1 * r.norm() + c0;
            assert!(
                residual.norm() <= 1e-14 * scale,
                "λ = {lambda}: root {r}, residual {residual}"
            );
        }
        // Vieta: the product of the roots is −c0, the sum −c2.
        let product = roots[0] * roots[1] * roots[2];
        assert!(
            (product.re + c0).abs() <= 1e-13 * c0,
            "λ = {lambda}: {product}"
        );
    }
}

#[test]
fn quadratic_roots_keep_a_tiny_root_beside_a_large_one() {
    let [a, b] = quadratic_roots(-1e8, 1.0);
    assert!(
        (a.re + 1e8).abs() < 1e-6 && (b.re + 1e-8).abs() < 1e-22,
        "{a} {b}"
    );
    let [c, d] = quadratic_roots(-0.1, 1.0);
    assert_eq!(c, d.conj());
    assert!((c * d - 1.0).norm() < 1e-15);
}
