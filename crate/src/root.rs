//! Locating the instant inside a step where the coupling must switch.

/// The most regula-falsi iterations spent on one crossing.
const MAX_ITERATIONS: u64 = 50;

/// Finds the fraction θ ∈ (0, 1] of a step at which the mode must switch, by regula falsi with
/// the Illinois modification. `g(θ)` returns the switching function after a substep θ·dt and
/// whether it has crossed; it has not crossed at θ = 0 (value `g0`) and has at θ = 1 (`g1`).
///
/// Returns the smallest θ found on the crossed side, so that the mode change is certain to be
/// due there, and the number of substeps spent.
pub(crate) fn locate_crossing(
    mut g: impl FnMut(f64) -> (f64, bool),
    g0: f64,
    g1: f64,
) -> (f64, u64) {
    let (mut lo, mut hi, mut g_lo, mut g_hi) = (0.0_f64, 1.0_f64, g0, g1);
    let mut side = 0i8;
    let mut iterations = 0;
    while iterations < MAX_ITERATIONS {
        let mut theta = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        if !(theta > lo && theta < hi) {
            theta = 0.5 * (lo + hi);
        }
        iterations += 1;
        let (value, crossed) = g(theta);
        if crossed {
            (hi, g_hi) = (theta, value);
            if side == 1 {
                g_lo *= 0.5;
            }
            side = 1;
        } else {
            (lo, g_lo) = (theta, value);
            if side == -1 {
                g_hi *= 0.5;
            }
            side = -1;
        }
        // Stop once the bracket is as narrow as rounding allows. The Illinois halving moves
        // both ends, so the bracket itself shrinks: the end returned is within it of the root.
        if value == 0.0 {
            // Exactly on the root: the mode changes here.
            return (theta, iterations);
        }
        if hi - lo < 1e-13 {
            break;
        }
    }
    (hi, iterations)
}
