//! Physical units: a real drive in kg, N/m, N·s/m, N and Hz, mapped exactly onto the paper's
//! model, which is written per unit mass of the vibrating body (eq. 2: M = diag(1, μ)).
//!
//! With m₁ẍ₁ + c₁ẋ₁ + k·x₁ + c_λ·s·(ẋ₁ − ẋ₂) = F₀ sin 2πft and m₂ẍ₂ + c₂ẋ₂ − c_λ·s·(ẋ₁ − ẋ₂) = F₂,
//! dividing by m₁ gives the paper's equations with
//!
//!   μ = m₂/m₁, h₁ = c₁/m₁, h₂ = c₂/m₁, n₁ = √(k/m₁), a = F₀/m₁, f₂ = F₂/m₁, λ = c_λ/m₁, ω = 2πf,
//!
//! time in seconds and lengths in metres as they are (no new time scale), so displacements
//! and velocities, the initial conditions and the mean speed v̄₂ need no conversion. The works
//! the paper defines per unit mass scale back by m₁: the useful work per period is m₁·A_n in
//! J, the mean useful power m₁·A_n·f and the input power m₁·A_v·f in W; η is a ratio.
//! The engine stays dimensionless: this is the only place that knows about units.

use serde::Serialize;

use super::error::Error;
use super::input::{fields, Input};
use super::params::{Initial, Params};

/// A drive in physical units. F₂ is the constant force on the driven body: negative resists
/// the drive (a load), as f₂ does in the paper's model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Drive {
    /// m₁, the vibrating mass (kg).
    pub m1: f64,
    /// m₂, the driven body (kg).
    pub m2: f64,
    /// k, the spring of the vibrating mass (N/m).
    pub k: f64,
    /// c₁, the viscous friction of the vibrating mass (N·s/m).
    pub c1: f64,
    /// c₂, the viscous friction of the driven body (N·s/m).
    pub c2: f64,
    /// c_λ, the penalty damping of the one-way coupling (N·s/m).
    #[serde(rename = "clambda")]
    pub c_lambda: f64,
    /// F₀, the amplitude of the excitation force (N).
    #[serde(rename = "F0")]
    pub f0: f64,
    /// F₂, the constant force on the driven body (N; negative: a load).
    #[serde(rename = "F2")]
    pub f2: f64,
    /// Initial displacements (m) and velocities (m/s), as in eq. (14).
    pub initial: Initial,
}

/// A quantity's name and unit, for messages.
fn quantity(
    name: &'static str,
    unit: &'static str,
    value: f64,
    min: f64,
    strict: bool,
) -> Result<(), Error> {
    if !value.is_finite() {
        return Err(Error::NotFiniteQuantity { name, unit, value });
    }
    if value < min || (strict && value == min) {
        return Err(Error::QuantityOutOfRange {
            name,
            unit,
            value,
            min,
            strict,
        });
    }
    Ok(())
}

impl Drive {
    /// Refuses a drive that is not physical: m₁ ≤ 0, m₂ ≤ 0, k < 0, a negative damping, and
    /// any value that is not a finite number; the message names the quantity and its unit.
    pub fn validate(&self) -> Result<(), Error> {
        quantity("m1", "kg", self.m1, 0.0, true)?;
        quantity("m2", "kg", self.m2, 0.0, true)?;
        quantity("k", "N/m", self.k, 0.0, false)?;
        quantity("c1", "N·s/m", self.c1, 0.0, false)?;
        quantity("c2", "N·s/m", self.c2, 0.0, false)?;
        quantity("clambda", "N·s/m", self.c_lambda, 0.0, false)?;
        quantity("F0", "N", self.f0, f64::NEG_INFINITY, false)?;
        quantity("F2", "N", self.f2, f64::NEG_INFINITY, false)?;
        let i = &self.initial;
        quantity("u1(0)", "m", i.u1, f64::NEG_INFINITY, false)?;
        quantity("u2(0)", "m", i.u2, f64::NEG_INFINITY, false)?;
        quantity("du1/dt(0)", "m/s", i.v1, f64::NEG_INFINITY, false)?;
        quantity("du2/dt(0)", "m/s", i.v2, f64::NEG_INFINITY, false)
    }

    /// The paper's parameters of this drive, after [`validate`](Self::validate).
    pub fn params(&self) -> Result<Params, Error> {
        self.validate()?;
        Ok(self.per_unit_mass())
    }

    /// The paper's parameters of this drive as they are, unchecked (for a value already checked
    /// on its own, as a map's axis is).
    pub(crate) fn per_unit_mass(&self) -> Params {
        let m1 = self.m1;
        Params {
            mu: self.m2 / m1,
            h1: self.c1 / m1,
            h2: self.c2 / m1,
            n1: (self.k / m1).sqrt(),
            a: self.f0 / m1,
            f2: self.f2 / m1,
            lambda: self.c_lambda / m1,
            initial: self.initial,
        }
    }

    /// The drive of vibrating mass `m1` whose per-unit-mass parameters are `p`.
    pub fn from_params(p: &Params, m1: f64) -> Self {
        Self {
            m1,
            m2: p.mu * m1,
            k: p.n1 * p.n1 * m1,
            c1: p.h1 * m1,
            c2: p.h2 * m1,
            c_lambda: p.lambda * m1,
            f0: p.a * m1,
            f2: p.f2 * m1,
            initial: p.initial,
        }
    }
}

/// The fields of a [`Drive`] as input objects name them.
const DRIVE_FIELDS: [&str; 9] = [
    "m1", "m2", "k", "c1", "c2", "clambda", "F0", "F2", "initial",
];

impl Drive {
    /// Reads a drive from a loosely typed object (`{ m1, m2, k, c1, c2, clambda, F0, F2,
    /// initial: { u1, u2, v1, v2 } }`): missing fields take the paper's values as a drive of
    /// the given m1 (1 kg if none); an unknown field or a wrong type is refused, naming it.
    pub fn from_input(input: &Input) -> Result<Self, Error> {
        let f = fields(input, "drive", "", &DRIVE_FIELDS)?;
        let m1 = f.number("m1")?.unwrap_or(1.0);
        let mut d = Drive::from_params(&Params::default(), m1);
        for (name, slot) in [
            ("m2", &mut d.m2),
            ("k", &mut d.k),
            ("c1", &mut d.c1),
            ("c2", &mut d.c2),
            ("clambda", &mut d.c_lambda),
            ("F0", &mut d.f0),
            ("F2", &mut d.f2),
        ] {
            if let Some(v) = f.number(name)? {
                *slot = v;
            }
        }
        if let Some(initial) = f.get("initial") {
            // The initial conditions read as the parameters' do (m and m/s are the same numbers).
            let wrapped = Input::Object(vec![("initial".into(), initial.clone())]);
            d.initial = Params::from_input(&wrapped)?.initial;
        }
        Ok(d)
    }
}

/// ω = 2πf, after checking f (Hz) is a positive finite number.
pub fn omega_of(freq: f64) -> Result<f64, Error> {
    quantity("f", "Hz", freq, 0.0, true)?;
    Ok(2.0 * std::f64::consts::PI * freq)
}

/// f = ω/2π in Hz.
pub fn freq_of(omega: f64) -> f64 {
    omega / (2.0 * std::f64::consts::PI)
}

/// The characteristics of a drive in physical units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Performance {
    /// The excitation frequency f (Hz).
    pub freq_hz: f64,
    /// The mean speed of the driven body v̄₂ (m/s).
    pub speed_m_s: f64,
    /// The useful work per period m₁·A_n (J).
    pub useful_work_j: f64,
    /// The mean useful power m₁·A_n·f (W): the work of F₂ per second (negative against a load).
    pub power_w: f64,
    /// The mean input power m₁·A_v·f (W): the work of the excitation per second.
    pub input_power_w: f64,
    /// η = A_n/A_v, as eq. (12).
    pub eta: f64,
}

impl Performance {
    /// From the characteristics `mean_v2`, `a_n`, `a_v`, `eta` at ω of a drive of vibrating
    /// mass `m1`.
    pub fn new(omega: f64, mean_v2: f64, a_n: f64, a_v: f64, eta: f64, m1: f64) -> Self {
        let f = freq_of(omega);
        Self {
            freq_hz: f,
            speed_m_s: mean_v2,
            useful_work_j: m1 * a_n,
            power_w: m1 * a_n * f,
            input_power_w: m1 * a_v * f,
            eta,
        }
    }

    /// The fields in their one order, that of the CLI's SI columns and of the bindings'
    /// packed arrays: f, v̄₂, the useful work per period, the useful and the input power, η.
    pub fn values(&self) -> [f64; 6] {
        [
            self.freq_hz,
            self.speed_m_s,
            self.useful_work_j,
            self.power_w,
            self.input_power_w,
            self.eta,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn drive() -> Drive {
        Drive {
            m1: 0.05,
            m2: 0.2,
            k: 4935.0,
            c1: 1.57,
            c2: 2.0,
            c_lambda: 1570.0,
            f0: 5.0,
            f2: -0.05,
            initial: Initial::default(),
        }
    }

    #[test]
    fn the_papers_values_are_a_drive_of_one_kilogram() {
        let p = Params::default();
        let d = Drive::from_params(&p, 1.0);
        assert_eq!(
            (d.m2, d.k, d.c1, d.c2, d.c_lambda, d.f0, d.f2),
            (2.0, 1.0, 0.1, 0.1, 100.0, 0.5, 0.001)
        );
        assert_eq!(d.params().unwrap(), p);
        assert!((omega_of(freq_of(0.1)).unwrap() - 0.1).abs() < 1e-16);
    }

    #[test]
    fn conversions_round_trip() {
        let d = drive();
        let back = Drive::from_params(&d.params().unwrap(), d.m1);
        for (a, b) in [
            (d.m2, back.m2),
            (d.k, back.k),
            (d.c1, back.c1),
            (d.c2, back.c2),
            (d.c_lambda, back.c_lambda),
            (d.f0, back.f0),
            (d.f2, back.f2),
        ] {
            assert!((a - b).abs() <= 1e-14 * a.abs(), "{a} vs {b}");
        }
    }

    #[test]
    fn powers_are_works_per_period_times_frequency() {
        let p = Performance::new(
            2.0 * std::f64::consts::PI * 50.0,
            0.1,
            2e-3,
            4e-3,
            0.5,
            0.05,
        );
        assert!((p.freq_hz - 50.0).abs() < 1e-12);
        assert!((p.useful_work_j - 1e-4).abs() < 1e-18);
        assert!((p.power_w - 5e-3).abs() < 1e-15 && (p.input_power_w - 1e-2).abs() < 1e-15);
    }

    #[test]
    fn a_drive_reads_strictly_from_loose_input() {
        let input: Input =
            serde_json::from_str(r#"{"m1": 0.05, "k": 4935, "F2": -0.05, "initial": {"v1": 0.1}}"#)
                .unwrap();
        let d = Drive::from_input(&input).unwrap();
        assert_eq!((d.m1, d.k, d.f2, d.initial.v1), (0.05, 4935.0, -0.05, 0.1));
        // The rest: the paper's values for this m1 (μ = 2 → m2 = 0.1 kg).
        assert!((d.m2 - 0.1).abs() < 1e-15);
        let bad: Input = serde_json::from_str(r#"{"m3": 1}"#).unwrap();
        assert!(Drive::from_input(&bad)
            .unwrap_err()
            .to_string()
            .contains("\"m3\""));
        let round: Input = serde_json::from_str(&serde_json::to_string(&d).unwrap()).unwrap();
        assert_eq!(Drive::from_input(&round).unwrap(), d);
    }

    #[test]
    fn an_unphysical_drive_is_refused_naming_the_quantity_and_its_unit() {
        let d = drive();
        let cases = [
            (Drive { m1: 0.0, ..d }, "m1 must be > 0 kg, got 0"),
            (Drive { m2: -1.0, ..d }, "m2 must be > 0 kg, got -1"),
            (Drive { k: -5.0, ..d }, "k must be ≥ 0 N/m, got -5"),
            (Drive { c2: -0.1, ..d }, "c2 must be ≥ 0 N·s/m, got -0.1"),
            (
                Drive { f0: f64::NAN, ..d },
                "F0 must be a finite number (N), got NaN",
            ),
        ];
        for (bad, message) in cases {
            assert_eq!(bad.params().unwrap_err().to_string(), message);
        }
        assert_eq!(
            omega_of(0.0).unwrap_err().to_string(),
            "f must be > 0 Hz, got 0"
        );
    }
}
