//! The paper's two time histories (Fig. 1, ω = 0.1, and Fig. 2, ω = 3): facts that can be
//! checked without the figures' pixels.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use vibromotor::known::paper;
use vibromotor::{history, History, Settings};

fn run(omega: f64, periods: f64) -> History {
    let t_end = periods * 2.0 * std::f64::consts::PI / omega;
    history(&paper(), omega, &Settings::default(), t_end, 1_000_000).unwrap()
}

/// The engaged intervals (start, end) of a history.
fn engaged_intervals(h: &History) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start = None;
    for i in 0..h.len() {
        match (h.engaged[i], start) {
            (true, None) => start = Some(h.t[i]),
            (false, Some(s)) => {
                out.push((s, h.t[i]));
                start = None;
            }
            _ => {}
        }
    }
    out
}

fn check_common(h: &History, omega: f64) {
    let period = 2.0 * std::f64::consts::PI / omega;
    // Starts as eq. (14) says.
    assert_eq!((h.u1[0], h.u2[0], h.v1[0], h.v2[0]), (0.0, 0.0, 0.05, 0.15));
    // Mass 2 only ever gets pushed forward and f2 > 0 pulls it forward too: it never reverses.
    assert!(h.v2.iter().all(|&v| v > 0.0), "du2/dt turned negative");
    assert!(h.u2.windows(2).all(|w| w[1] >= w[0]));
    // The penalty lets mass 1 run ahead of mass 2 only by a small slip while engaged.
    let slip =
        h.v1.iter()
            .zip(&h.v2)
            .map(|(a, b)| a - b)
            .fold(f64::MIN, f64::max);
    assert!(
        slip > 0.0 && slip < 0.02,
        "largest du1/dt − du2/dt = {slip}"
    );
    // One engagement per period in steady motion: count those in the last five periods.
    let t_end = *h.t.last().unwrap();
    let late = engaged_intervals(h)
        .into_iter()
        .filter(|&(s, _)| s > t_end - 5.0 * period)
        .count();
    assert!(
        (4..=6).contains(&late),
        "ω = {omega}: {late} engagements in the last five periods"
    );
}

#[test]
fn fig1_slow_excitation() {
    let h = run(0.1, 6.0);
    check_common(&h, 0.1);
    // Far below resonance mass 1 follows the load quasi-statically: |u1| ≈ a/n1² = 0.5 at most.
    let max_u1 = h.u1.iter().fold(0.0f64, |m, &u| m.max(u.abs()));
    assert!(max_u1 > 0.3 && max_u1 < 0.6, "max |u1| = {max_u1}");
    // While engaged the masses move together for a large part of the period.
    let last = engaged_intervals(&h).pop().unwrap();
    assert!(
        last.1 - last.0 > 5.0,
        "engaged for only {} time units",
        last.1 - last.0
    );
}

#[test]
fn fig2_fast_excitation() {
    let h = run(3.0, 60.0);
    check_common(&h, 3.0);
    // Far above resonance mass 1 barely moves: |u1| ≈ a/(ω² − n1²) = 0.0625 in steady state.
    let n = h.len();
    let max_u1 = h.u1[n / 2..].iter().fold(0.0f64, |m, &u| m.max(u.abs()));
    assert!(max_u1 > 0.04 && max_u1 < 0.08, "max |u1| = {max_u1}");
    // Mass 2 drifts forward at a nearly steady speed: v̄2 over the second half is positive and
    // du2/dt varies by less than its mean.
    let drift = (h.u2[n - 1] - h.u2[n / 2]) / (h.t[n - 1] - h.t[n / 2]);
    let (lo, hi) = h.v2[n / 2..]
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, u), &v| (l.min(v), u.max(v)));
    assert!(
        drift > 0.1 && hi - lo < drift,
        "drift {drift}, du2/dt in [{lo}, {hi}]"
    );
}
