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

#[cfg(test)]
mod tests {
    use super::*;

    /// The crossing of a smooth switching function is found to the bracket's width.
    #[test]
    fn finds_a_simple_crossing_to_rounding() {
        for root in [1e-9, 0.1, 0.5, 0.93, 1.0 - 1e-9] {
            let g = |theta: f64| (theta - root) * (1.0 + theta);
            let (theta, iterations) = locate_crossing(|t| (g(t), g(t) > 0.0), g(0.0), g(1.0));
            assert!((theta - root).abs() < 1e-12, "root {root}: found {theta}");
            assert!(theta >= root, "root {root}: {theta} is before the crossing");
            assert!(iterations < 20, "root {root}: {iterations} iterations");
        }
    }

    /// A switching function already zero at the start of the step switches at once.
    #[test]
    fn a_zero_at_the_start_switches_at_the_start() {
        let (theta, _) = locate_crossing(|t| (t, t > 0.0), 0.0, 1.0);
        assert!(theta > 0.0 && theta < 1e-12, "{theta}");
    }

    /// A switching function that reaches zero only at the end of the step switches there.
    #[test]
    fn a_zero_at_the_end_switches_at_the_end() {
        let (theta, _) = locate_crossing(|t| (t - 1.0, t >= 1.0), -1.0, 0.0);
        assert!((1.0 - theta) < 1e-12, "{theta}");
    }

    /// However badly the values and the crossing test agree, the search stops at its cap and
    /// returns a point of the step on the crossed side.
    #[test]
    fn the_iteration_cap_bounds_a_hostile_function() {
        let hostile = |t: f64| ((1000.0 * t).sin(), t > 0.7);
        let (theta, iterations) = locate_crossing(hostile, -1.0, 1.0);
        assert!(iterations <= MAX_ITERATIONS, "{iterations}");
        assert!(theta > 0.7 && theta <= 1.0, "{theta}");
        let nan = |t: f64| (f64::NAN, t > 0.25);
        let (theta, iterations) = locate_crossing(nan, f64::NAN, f64::NAN);
        assert!(iterations <= MAX_ITERATIONS);
        assert!((theta - 0.25).abs() < 1e-12, "{theta}");
    }
}
