//! Sweeps of the characteristics over ω: each point independent, results as arrays.

use serde::{Deserialize, Serialize};

use crate::analysis::characteristics::Characteristics;
use crate::analysis::steady::{characteristics_reusing, WarmStart};
use crate::integrators::Reuse;
use crate::model::error::Error;
use crate::model::params::{check, Params};
use crate::model::settings::Settings;

/// A grid of ω values, evenly spaced on a linear or a logarithmic scale.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// The first ω.
    pub omega_min: f64,
    /// The last ω.
    pub omega_max: f64,
    /// The number of points (at least 1).
    pub points: usize,
    /// Logarithmic spacing instead of linear.
    #[serde(default)]
    pub log: bool,
}

/// The most ω points one sweep accepts.
pub const MAX_POINTS: usize = 100_000;

impl Grid {
    /// The ω values of the grid, after checking the range.
    pub fn omegas(&self) -> Result<Vec<f64>, Error> {
        check("omega_min", self.omega_min, 0.0, true)?;
        check("omega_max", self.omega_max, 0.0, true)?;
        if self.omega_max < self.omega_min {
            return Err(Error::BadRange {
                min: self.omega_min,
                max: self.omega_max,
            });
        }
        if self.points == 0 {
            return Err(Error::OutOfRange {
                name: "points",
                value: 0.0,
                min: 1.0,
                strict: false,
            });
        }
        if self.points > MAX_POINTS {
            return Err(Error::TooLarge {
                name: "points",
                value: self.points as f64,
                max: MAX_POINTS as f64,
            });
        }
        let n = self.points;
        let at = |i: usize| {
            let f = if n == 1 {
                0.0
            } else {
                i as f64 / (n - 1) as f64
            };
            if self.log {
                crate::math::exp(
                    crate::math::ln(self.omega_min)
                        + f * crate::math::ln(self.omega_max / self.omega_min),
                )
            } else {
                self.omega_min + f * (self.omega_max - self.omega_min)
            }
        };
        Ok((0..n).map(at).collect())
    }
}

/// The characteristics over a list of ω, as parallel arrays.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Sweep {
    /// The ω values.
    pub omega: Vec<f64>,
    /// Mean du2/dt at each ω (eq. 8).
    pub mean_v2: Vec<f64>,
    /// Useful work A_n (eq. 10).
    pub a_n: Vec<f64>,
    /// Driving work A_v (eq. 11).
    pub a_v: Vec<f64>,
    /// Efficiency η (eq. 12).
    pub eta: Vec<f64>,
    /// Relative energy-balance residual.
    pub energy_residual: Vec<f64>,
    /// Periods integrated.
    pub periods: Vec<u32>,
    /// Whether the steady state was reached.
    pub converged: Vec<bool>,
    /// Integration steps taken in all, substeps included.
    pub steps: u64,
}

impl Sweep {
    /// Appends one point.
    pub fn push(&mut self, c: &Characteristics) {
        self.omega.push(c.omega);
        self.mean_v2.push(c.mean_v2);
        self.a_n.push(c.a_n);
        self.a_v.push(c.a_v);
        self.eta.push(c.eta);
        self.energy_residual.push(c.energy_residual);
        self.periods.push(c.periods);
        self.converged.push(c.converged);
        self.steps += c.steps;
    }
}

/// Continuation along a line of steady states: the next start extrapolated from the last
/// orbits by a polynomial through the last few, so that a point costs the few Newton periods
/// its own change needs rather than those from the initial conditions.
///
/// The polynomial's degree is chosen by how well each degree would have predicted the last
/// orbit from those before it: a fine grid along a smooth line gains from a high degree (near
/// a resonance the orbit turns quickly with ω, and a parabola misses it by a few per cent), a
/// coarse one or a kink in the line does better with a low one.
#[derive(Debug, Clone, Default)]
pub(crate) struct Continuation {
    last: Vec<(f64, WarmStart)>,
}

/// The most orbits a continuation remembers: degrees up to four are tried.
const REMEMBERED: usize = 6;

/// The periodic part of a warm start, (u1, du1/dt, du2/dt); u2 does not matter.
const PERIODIC: [usize; 3] = [0, 2, 3];

/// The polynomial through `points` at `x` (the periodic part; the rest from the last point),
/// or `None` where its weights are not finite.
fn extrapolate(points: &[(f64, WarmStart)], x: f64) -> Option<WarmStart> {
    let (_, last) = *points.last()?;
    let weights: Vec<f64> = (0..points.len())
        .map(|i| {
            (0..points.len())
                .filter(|&j| j != i)
                .map(|j| (x - points[j].0) / (points[i].0 - points[j].0))
                .product()
        })
        .collect();
    if weights.iter().any(|w| !w.is_finite()) {
        return None;
    }
    let mut out = last;
    for c in PERIODIC {
        out[c] = points
            .iter()
            .zip(&weights)
            .map(|((_, s), w)| w * s[c])
            .sum();
    }
    Some(out)
}

impl Continuation {
    /// The start for the point at `x` along the line, if any orbit is known.
    pub(crate) fn predict(&self, x: f64) -> Option<WarmStart> {
        let (&(x_last, last), known) = self.last.split_last()?;
        // Only nearby extrapolation is trusted.
        let spacing = (x_last - known.last().map_or(x_last, |k| k.0)).abs();
        let near = (x - x_last).abs() <= 2.0 * spacing;
        if known.is_empty() || !near {
            return Some(last);
        }
        let n = self.last.len();
        // Up to three orbits, the polynomial through all; with more, the degree that best
        // predicted the last orbit from the ones before it.
        let degree = if n <= 3 {
            n - 1
        } else {
            let miss = |m: usize| -> f64 {
                extrapolate(&known[known.len() - 1 - m..], x_last).map_or(f64::INFINITY, |p| {
                    PERIODIC.iter().map(|&c| (p[c] - last[c]).abs()).sum()
                })
            };
            // Each degree's miss once (the fold compares the best so far again and again).
            let misses: Vec<f64> = (1..=n - 2).map(miss).collect();
            (1..=n - 2).fold(1, |best, m| {
                if misses[m - 1] < misses[best - 1] {
                    m
                } else {
                    best
                }
            })
        };
        Some(extrapolate(&self.last[n - 1 - degree..], x).unwrap_or(last))
    }

    /// Records the converged orbit at `x`; a point that did not converge breaks the line.
    pub(crate) fn record(&mut self, x: f64, converged: bool, end: WarmStart) {
        if !converged {
            self.last.clear();
            return;
        }
        if self.last.len() == REMEMBERED {
            self.last.remove(0);
        }
        self.last.push((x, end));
    }
}

/// The characteristics at each of `omegas`, each from the initial conditions, or with
/// `settings.warm_start` by continuation from the previous points' steady states. The step
/// budget applies to the whole sweep.
pub fn sweep_omegas(params: &Params, omegas: &[f64], settings: &Settings) -> Result<Sweep, Error> {
    let mut out = Sweep::default();
    let mut left = settings.max_steps;
    let mut line = Continuation::default();
    let mut reuse = Reuse::default();
    for &omega in omegas {
        let point = Settings {
            max_steps: left,
            ..*settings
        };
        let warm = if settings.warm_start {
            line.predict(omega)
        } else {
            None
        };
        let (c, end) = characteristics_reusing(params, omega, &point, warm, &mut reuse).map_err(
            |e| match e {
                // The point saw only what was left of the budget; name the sweep's whole budget.
                Error::StepBudget { needed, .. } => Error::StepBudget {
                    needed: needed + (settings.max_steps - left) as f64,
                    budget: settings.max_steps,
                },
                other => other,
            },
        )?;
        line.record(omega, c.converged, end);
        left -= c.steps.min(left);
        out.push(&c);
    }
    Ok(out)
}

/// The characteristics over a grid of ω.
pub fn sweep(params: &Params, grid: &Grid, settings: &Settings) -> Result<Sweep, Error> {
    sweep_omegas(params, &grid.omegas()?, settings)
}
