//! Numerical settings: model choice, time step, steady-state detection and the step budget.

use serde::{Deserialize, Deserializer, Serialize};

use super::error::Error;
use super::input::{fields, Input};
use super::params::{check, Params};

/// Which model of the coupling to integrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The paper's model: the penalty damper Ĉ while du1/dt > du2/dt.
    #[default]
    Penalty,
    /// The λ → ∞ limit: an ideal one-way clutch that locks the masses together.
    Clutch,
}

/// How the model is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Newmark's constant average acceleration with a fixed step (the paper's method).
    #[default]
    Newmark,
    /// Exact, without a time step: each coupling mode solved in closed form, the switches
    /// located on the exact motion, Newton on the period map with its exact Jacobian.
    Exact,
}

/// How the fixed-step scheme decides whether the penalty coupling acts during a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SwitchRule {
    /// From the velocities at the start of the step, then, where du1/dt − du2/dt changes sign
    /// within the step, the step is split at that instant (second-order accurate; the default).
    #[default]
    Located,
    /// From the velocities at the start of the step only, for the whole step (the paper's
    /// reading of a fixed-step scheme; the switching instant is then only known to within a
    /// step, so the error falls irregularly, between first and second order).
    StepStart,
}

/// Numerical settings shared by every entry point. `Settings::default()` meets the accuracy
/// target (1e-4 relative on v̄2, A_v and η) for the paper's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Settings {
    /// The model of the coupling.
    pub model: Model,
    /// The integration method.
    pub method: Method,
    /// The switch rule of the penalty model.
    pub switch_rule: SwitchRule,
    /// Requested time step; `None` chooses one automatically. Either way a period is divided
    /// into a whole number of steps, so the step used is at most the one requested.
    pub dt: Option<f64>,
    /// A fixed number of periods to integrate, the last one reported (the paper's way); `None`
    /// detects the steady state instead.
    pub periods: Option<u32>,
    /// Steady-state tolerance: the largest relative change of (u1, du1/dt, du2/dt) between
    /// successive period boundaries accepted as steady.
    pub tolerance: f64,
    /// The most periods steady-state detection may integrate before it reports that it did
    /// not converge.
    pub max_periods: u32,
    /// Whether steady-state detection may jump to the fixed point of the period map (Newton's
    /// method on the discrete, piecewise-affine map) instead of waiting for transients to die.
    pub accelerate: bool,
    /// The most integration steps one request may take; larger requests are refused.
    pub max_steps: u64,
    /// In sweeps, start each ω from the previous ω's steady state instead of the initial
    /// conditions (fewer periods where neighbouring ω behave alike).
    pub warm_start: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            model: Model::Penalty,
            method: Method::Newmark,
            switch_rule: SwitchRule::Located,
            dt: None,
            periods: None,
            tolerance: 1e-9,
            max_periods: 5000,
            accelerate: true,
            max_steps: 50_000_000,
            warm_start: false,
        }
    }
}

/// The fields of [`Settings`] as input objects name them.
const SETTINGS_FIELDS: [&str; 10] = [
    "model",
    "method",
    "switch_rule",
    "dt",
    "periods",
    "tolerance",
    "max_periods",
    "accelerate",
    "max_steps",
    "warm_start",
];

impl Settings {
    /// Reads settings from a loosely typed object (`{ model: "penalty" | "clutch", method:
    /// "newmark" | "exact", switch_rule: "located" | "stepstart", dt: number | null, periods: whole | null,
    /// tolerance, max_periods, accelerate, max_steps, warm_start }`): missing fields take the
    /// defaults; an unknown field or a value of the wrong type is refused, naming it. Ranges are
    /// checked by [`validate`](Self::validate).
    pub fn from_input(input: &Input) -> Result<Self, Error> {
        let f = fields(input, "settings", "", &SETTINGS_FIELDS)?;
        let mut s = Settings::default();
        if let Some(i) = f.choice("model", &["penalty", "clutch"])? {
            s.model = [Model::Penalty, Model::Clutch][i];
        }
        if let Some(i) = f.choice("method", &["newmark", "exact"])? {
            s.method = [Method::Newmark, Method::Exact][i];
        }
        if let Some(i) = f.choice("switch_rule", &["located", "stepstart"])? {
            s.switch_rule = [SwitchRule::Located, SwitchRule::StepStart][i];
        }
        if let Some(dt) = f.number_or_null("dt")? {
            s.dt = dt;
        }
        if let Some(periods) = f.whole("periods", u64::from(u32::MAX), true)? {
            s.periods = periods.map(|p| p as u32);
        }
        if let Some(v) = f.number("tolerance")? {
            s.tolerance = v;
        }
        if let Some(Some(v)) = f.whole("max_periods", u64::from(u32::MAX), false)? {
            s.max_periods = v as u32;
        }
        if let Some(v) = f.boolean("accelerate")? {
            s.accelerate = v;
        }
        // JavaScript's numbers hold whole numbers exactly up to 2⁵³.
        if let Some(Some(v)) = f.whole("max_steps", 1 << 53, false)? {
            s.max_steps = v;
        }
        if let Some(v) = f.boolean("warm_start")? {
            s.warm_start = v;
        }
        Ok(s)
    }
}

/// Settings read by serde go through [`Settings::from_input`], so every reader is strict.
impl<'de> Deserialize<'de> for Settings {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let input = Input::deserialize(deserializer)?;
        Settings::from_input(&input).map_err(serde::de::Error::custom)
    }
}

/// Steps per period of the automatic time step, for accuracy: measured errors of v̄2, A_v and
/// η are about 0.35·(ω·dt)² relative at the paper's parameters, so 1000 steps per period keep
/// them near 1.5e-5, with room for lighter damping (see `tests/accuracy.rs`). The same number of
/// steps per free period 2π/n1 of mass 1 bounds dt too, since every release of the coupling
/// sets mass 1 ringing at its own frequency, which matters where ω < n1.
pub const AUTO_STEPS_PER_PERIOD: u64 = 1000;

/// How much finer than [`AUTO_STEPS_PER_PERIOD`] the automatic step must be for a lightly
/// damped mass 1. Newmark's method lengthens the free period by (n1·dt)²/12 relative; near
/// resonance that shifts the amplitude by about the quality factor Q = n1/h1 times as much, so
/// the steps per period grow as √(Q/10) once Q exceeds the paper's 10 (capped at ten times).
fn resonance_factor(params: &Params) -> f64 {
    let q = if params.h1 > 0.0 {
        params.n1 / params.h1
    } else {
        f64::INFINITY
    };
    (q / 10.0).clamp(1.0, 100.0).sqrt()
}

/// Fraction of the chatter bound the automatic time step stays under.
pub const CHATTER_SAFETY: f64 = 0.5;

/// The loosest steady-state tolerance accepted: looser would call a transient steady.
pub const MAX_TOLERANCE: f64 = 1e-3;

/// The largest number of steps per period accepted (about 2³¹).
pub(crate) const MAX_STEPS_PER_PERIOD: f64 = 2.0e9;

impl Settings {
    /// Rejects settings that cannot run: non-positive or non-finite dt or tolerance, zero
    /// periods.
    pub fn validate(&self) -> Result<(), Error> {
        if let Some(dt) = self.dt {
            check("dt", dt, 0.0, true)?;
        }
        if self.periods == Some(0) {
            return Err(Error::OutOfRange {
                name: "periods",
                value: 0.0,
                min: 1.0,
                strict: false,
            });
        }
        if self.max_periods == 0 {
            return Err(Error::OutOfRange {
                name: "max_periods",
                value: 0.0,
                min: 1.0,
                strict: false,
            });
        }
        check("tolerance", self.tolerance, 0.0, true)?;
        if self.tolerance > MAX_TOLERANCE {
            return Err(Error::TooLarge {
                name: "tolerance",
                value: self.tolerance,
                max: MAX_TOLERANCE,
            });
        }
        Ok(())
    }

    /// The number of steps a period T = 2π/ω is divided into: from the requested dt, or
    /// automatically the most of [`AUTO_STEPS_PER_PERIOD`] per period of the load, as many per
    /// free period of mass 1, and what keeps dt under [`CHATTER_SAFETY`] times the chatter
    /// bound of the penalty model (its version with damping,
    /// [`Params::stable_step`]).
    pub fn steps_per_period(&self, params: &Params, omega: f64) -> Result<u64, Error> {
        let period = 2.0 * std::f64::consts::PI / omega;
        let steps = match self.dt {
            Some(dt) => whole_steps(period / dt),
            None => {
                let bound = match self.model {
                    Model::Penalty => params.stable_step(),
                    Model::Clutch => f64::INFINITY,
                };
                let per_period = AUTO_STEPS_PER_PERIOD as f64 * resonance_factor(params);
                let ringing = (per_period * params.n1 / omega).ceil();
                let chatter = (period / (CHATTER_SAFETY * bound)).ceil();
                per_period.max(ringing).max(chatter)
            }
        };
        if steps.is_nan() || steps > MAX_STEPS_PER_PERIOD {
            return Err(Error::StepBudget {
                needed: steps,
                budget: self.max_steps,
            });
        }
        Ok((steps as u64).max(1))
    }
}

impl Settings {
    /// Validates the parameters, ω and these settings, and returns the time grid of one period
    /// T = 2π/ω: the number of steps and the step dt = T / steps.
    pub fn time_grid(&self, params: &Params, omega: f64) -> Result<(u64, f64), Error> {
        params.validate()?;
        check_omega(omega)?;
        self.validate()?;
        let steps = self.steps_per_period(params, omega)?;
        Ok((steps, 2.0 * std::f64::consts::PI / omega / steps as f64))
    }
}

/// The number of steps of at most the requested size in a period that holds `ratio` of them:
/// `ratio` rounded up, except that a ratio within rounding of a whole number N is N, so that a
/// step given as T/N (which the division T/dt returns as N plus or minus an ulp or two) divides
/// the period into N steps, not N + 1.
fn whole_steps(ratio: f64) -> f64 {
    let nearest = ratio.round();
    if (ratio - nearest).abs() <= 4.0 * f64::EPSILON * nearest {
        nearest
    } else {
        ratio.ceil()
    }
}

/// Checks ω as every entry point does: finite and positive.
pub fn check_omega(omega: f64) -> Result<(), Error> {
    check("omega", omega, 0.0, true)
}
