//! The paper's model, equations (1)–(7) and (13)–(14): the matrices M, C, K, Ĉ and the load F.
//!
//! Mass 1 (unit mass) vibrates on a spring n1² with viscous friction h1 under the harmonic load
//! a·sin ωt. Mass 2 (mass μ) translates with viscous friction h2 under a constant force f2. While
//! du1/dt > du2/dt the penalty damper Ĉ = λ[[1, −1], [−1, 1]] joins them, so mass 1 can push
//! mass 2 forward but never pull it back.

use nalgebra::{Matrix2, Vector2};
use serde::{Deserialize, Deserializer, Serialize};

use super::error::Error;
use super::input::{fields, Input};

/// Initial conditions of eq. (14): displacements and velocities of both masses at t = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Initial {
    /// u1(0).
    pub u1: f64,
    /// u2(0).
    pub u2: f64,
    /// du1/dt(0).
    pub v1: f64,
    /// du2/dt(0).
    pub v2: f64,
}

impl Default for Initial {
    /// The paper's initial conditions (14).
    fn default() -> Self {
        Self {
            u1: 0.0,
            u2: 0.0,
            v1: 0.05,
            v2: 0.15,
        }
    }
}

/// The physical parameters of eqs. (2)–(7); the excitation frequency ω is passed separately
/// because sweeps vary it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Params {
    /// μ, the mass of the second element (mass 1 is the unit of mass).
    pub mu: f64,
    /// h1, viscous friction of the first element.
    pub h1: f64,
    /// h2, viscous friction of the second element.
    pub h2: f64,
    /// n1, stiffness parameter of the first element (the spring is n1²).
    pub n1: f64,
    /// a, amplitude of the vibration excitation a·sin ωt.
    pub a: f64,
    /// f2, the constant force on the second element.
    pub f2: f64,
    /// λ, the penalty coefficient of viscous friction of the coupling.
    pub lambda: f64,
    /// Initial conditions.
    pub initial: Initial,
}

impl Default for Params {
    /// The paper's parameters (13) and initial conditions (14).
    fn default() -> Self {
        Self {
            mu: 2.0,
            h1: 0.1,
            h2: 0.1,
            n1: 1.0,
            a: 0.5,
            f2: 0.001,
            lambda: 100.0,
            initial: Initial::default(),
        }
    }
}

/// The fields of [`Params`] as input objects name them.
const PARAM_FIELDS: [&str; 8] = ["mu", "h1", "h2", "n1", "a", "f2", "lambda", "initial"];

/// The fields of [`Initial`].
const INITIAL_FIELDS: [&str; 4] = ["u1", "u2", "v1", "v2"];

impl Params {
    /// Reads parameters from a loosely typed object (`{ mu, h1, h2, n1, a, f2, lambda,
    /// initial: { u1, u2, v1, v2 } }`): missing fields take the paper's values; an unknown
    /// field or a value of the wrong type is refused, naming it. Ranges are not checked here
    /// ([`validate`](Self::validate) does).
    pub fn from_input(input: &Input) -> Result<Self, Error> {
        let f = fields(input, "parameters", "", &PARAM_FIELDS)?;
        let mut p = Params::default();
        let slots: [(&str, &mut f64); 7] = [
            ("mu", &mut p.mu),
            ("h1", &mut p.h1),
            ("h2", &mut p.h2),
            ("n1", &mut p.n1),
            ("a", &mut p.a),
            ("f2", &mut p.f2),
            ("lambda", &mut p.lambda),
        ];
        for (name, slot) in slots {
            if let Some(v) = f.number(name)? {
                *slot = v;
            }
        }
        if let Some(initial) = f.get("initial") {
            let g = fields(initial, "initial conditions", "initial.", &INITIAL_FIELDS)?;
            let i = &mut p.initial;
            for (name, slot) in [
                ("u1", &mut i.u1),
                ("u2", &mut i.u2),
                ("v1", &mut i.v1),
                ("v2", &mut i.v2),
            ] {
                if let Some(v) = g.number(name)? {
                    *slot = v;
                }
            }
        }
        Ok(p)
    }
}

/// Parameters read by serde go through [`Params::from_input`], so every reader is strict.
impl<'de> Deserialize<'de> for Params {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let input = Input::deserialize(deserializer)?;
        Params::from_input(&input).map_err(serde::de::Error::custom)
    }
}

/// Checks one named value: finite, and at least `min` (strictly above it when `strict`).
pub(crate) fn check(name: &'static str, value: f64, min: f64, strict: bool) -> Result<(), Error> {
    if !value.is_finite() {
        return Err(Error::NotFinite { name, value });
    }
    if value < min || (strict && value == min) {
        return Err(Error::OutOfRange {
            name,
            value,
            min,
            strict,
        });
    }
    Ok(())
}

/// Checks that a value is finite, whatever its sign.
pub(crate) fn check_finite(name: &'static str, value: f64) -> Result<(), Error> {
    check(name, value, f64::NEG_INFINITY, false)
}

impl Params {
    /// Rejects parameters the model cannot run with: μ ≤ 0, negative h1, h2, n1 or λ, and any
    /// non-finite value. The error names the parameter and carries its value.
    pub fn validate(&self) -> Result<(), Error> {
        check("mu", self.mu, 0.0, true)?;
        check("h1", self.h1, 0.0, false)?;
        check("h2", self.h2, 0.0, false)?;
        check("n1", self.n1, 0.0, false)?;
        check("lambda", self.lambda, 0.0, false)?;
        check_finite("a", self.a)?;
        check_finite("f2", self.f2)?;
        check_finite("u1(0)", self.initial.u1)?;
        check_finite("u2(0)", self.initial.u2)?;
        check_finite("du1/dt(0)", self.initial.v1)?;
        check_finite("du2/dt(0)", self.initial.v2)
    }

    /// The mass matrix M of eq. (2).
    pub fn mass(&self) -> Matrix2<f64> {
        Matrix2::new(1.0, 0.0, 0.0, self.mu)
    }

    /// The damping matrix C of eq. (3).
    pub fn damping(&self) -> Matrix2<f64> {
        Matrix2::new(self.h1, 0.0, 0.0, self.h2)
    }

    /// The coupling matrix Ĉ of eq. (7), added to C while du1/dt > du2/dt (eq. 6).
    pub fn coupling(&self) -> Matrix2<f64> {
        Matrix2::new(self.lambda, -self.lambda, -self.lambda, self.lambda)
    }

    /// The stiffness matrix K of eq. (4).
    pub fn stiffness(&self) -> Matrix2<f64> {
        Matrix2::new(self.n1 * self.n1, 0.0, 0.0, 0.0)
    }

    /// The load vector F of eq. (5) at time t.
    pub fn load(&self, omega: f64, t: f64) -> Vector2<f64> {
        Vector2::new(self.a * crate::math::sin(omega * t), self.f2)
    }

    /// The chatter bound 2μ/(λ(1+μ)) on the time step.
    ///
    /// While the coupling is engaged the relative velocity du1/dt − du2/dt decays at the rate
    /// λ(1+μ)/μ; the trapezoidal rule of Newmark's average-acceleration method multiplies it by
    /// (1 − r)/(1 + r), r = dt·λ(1+μ)/(2μ), each step, which changes sign once dt exceeds this
    /// bound: the coupling then switches on and off every step. Infinite when λ = 0.
    pub fn chatter_bound(&self) -> f64 {
        if self.lambda == 0.0 {
            f64::INFINITY
        } else {
            2.0 * self.mu / (self.lambda * (1.0 + self.mu))
        }
    }

    /// The largest time step for which the trapezoidal rule keeps the sign of every decaying
    /// mode of the engaged system: 2/k, with k = λ(1 + 1/μ) + h1 + h2/μ, the trace of
    /// M⁻¹(C + Ĉ), which bounds the fastest decay rate from above. It is at most the
    /// [`chatter_bound`](Self::chatter_bound), which ignores h1 and h2, and it is what the
    /// automatic time step respects.
    pub fn stable_step(&self) -> f64 {
        let rate = self.lambda * (1.0 + 1.0 / self.mu) + self.h1 + self.h2 / self.mu;
        if rate > 0.0 {
            2.0 / rate
        } else {
            f64::INFINITY
        }
    }
}
