//! Design maps of a real drive in SI (issue 12): the axes are physical quantities — f (Hz),
//! m₂ (kg), c₁, c₂, c, c_λ (N·s/m), k (N/m), F₀, F₂ (N) — and each is the paper's map axis of
//! the same parameter per unit of the vibrating mass m₁ (μ = m₂/m₁, h = c/m₁, n₁ = √(k/m₁),
//! a = F₀/m₁, f₂ = F₂/m₁, λ = c_λ/m₁, ω = 2πf). The map itself is computed in the paper's
//! terms (`analysis::map`): this module only turns one grid into the other, checks an SI grid
//! with messages in SI, and gives the SI value of a parameter for the chart's marks.
//!
//! A grid evenly spaced in a quantity stays evenly spaced in its paper parameter when the two
//! are proportional. k is not proportional to n₁; a logarithmic grid of k is a logarithmic grid
//! of n₁ (ln n₁ = ½ ln(k/m₁)), so a k axis must be logarithmic.

use serde::Serialize;

use crate::analysis::map::{Axis, MapAxis, MapSpec};
use crate::model::error::Error;
use crate::model::input::{fields, Input};
use crate::model::params::Params;
use crate::model::units::{freq_of, omega_of, Drive};

/// A physical quantity a map of a real drive can vary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum DriveAxis {
    /// The excitation frequency f (Hz).
    #[serde(rename = "freq")]
    Freq,
    /// The driven body m₂ (kg).
    #[serde(rename = "m2")]
    M2,
    /// The vibrating mass' damping c₁ (N·s/m).
    #[serde(rename = "c1")]
    C1,
    /// The driven body's damping c₂ (N·s/m).
    #[serde(rename = "c2")]
    C2,
    /// Both dampings together, c₁ = c₂ (N·s/m).
    #[serde(rename = "c")]
    C,
    /// The spring stiffness k (N/m).
    #[serde(rename = "k")]
    K,
    /// The excitation force's amplitude F₀ (N).
    #[serde(rename = "F0")]
    F0,
    /// The constant force on the driven body F₂ (N; negative: a load).
    #[serde(rename = "F2")]
    F2,
    /// The coupling's damping c_λ (N·s/m).
    #[serde(rename = "clambda")]
    Clambda,
}

/// The SI axes' names, as inputs, the CLI and CSV headers write them.
pub const DRIVE_AXIS_NAMES: [&str; 9] = ["freq", "m2", "c1", "c2", "c", "k", "F0", "F2", "clambda"];

const DRIVE_AXES: [DriveAxis; 9] = [
    DriveAxis::Freq,
    DriveAxis::M2,
    DriveAxis::C1,
    DriveAxis::C2,
    DriveAxis::C,
    DriveAxis::K,
    DriveAxis::F0,
    DriveAxis::F2,
    DriveAxis::Clambda,
];

impl DriveAxis {
    /// The axis of a name, if it is one.
    pub fn parse(name: &str) -> Option<DriveAxis> {
        DRIVE_AXIS_NAMES
            .iter()
            .position(|&n| n == name)
            .map(|i| DRIVE_AXES[i])
    }

    /// The axis' name.
    pub fn name(self) -> &'static str {
        DRIVE_AXIS_NAMES[DRIVE_AXES.iter().position(|&a| a == self).unwrap_or(0)]
    }

    /// The paper's parameter this quantity sets.
    pub fn paper(self) -> Axis {
        match self {
            DriveAxis::Freq => Axis::Omega,
            DriveAxis::M2 => Axis::Mu,
            DriveAxis::C1 => Axis::H1,
            DriveAxis::C2 => Axis::H2,
            DriveAxis::C => Axis::H,
            DriveAxis::K => Axis::N1,
            DriveAxis::F0 => Axis::A,
            DriveAxis::F2 => Axis::F2,
            DriveAxis::Clambda => Axis::Lambda,
        }
    }

    /// The quantity of a paper parameter (ω's is f, n₁'s is k, …).
    pub fn of_paper(axis: Axis) -> DriveAxis {
        DRIVE_AXES
            .into_iter()
            .find(|a| a.paper() == axis)
            .unwrap_or(DriveAxis::Freq)
    }

    /// The quantity in words with its unit, for an axis caption.
    pub fn caption(self) -> &'static str {
        match self {
            DriveAxis::Freq => "f — excitation frequency (Hz)",
            DriveAxis::M2 => "m2 — driven body (kg)",
            DriveAxis::C1 => "c1 — damping of the vibrating mass (N·s/m)",
            DriveAxis::C2 => "c2 — damping of the driven body (N·s/m)",
            DriveAxis::C => "c = c1 = c2 — dampings (N·s/m)",
            DriveAxis::K => "k — spring stiffness (N/m)",
            DriveAxis::F0 => "F0 — excitation force amplitude (N)",
            DriveAxis::F2 => "F2 — force on the driven body (N)",
            DriveAxis::Clambda => "c_λ — coupling's damping (N·s/m)",
        }
    }

    /// The paper parameter's value for this quantity's `value`, for a drive of vibrating mass
    /// `m1` (kg), by the drive's one conversion (`model::units`); the value is checked already.
    fn to_paper_value(self, value: f64, m1: f64) -> Result<f64, Error> {
        if self == DriveAxis::Freq {
            return omega_of(value);
        }
        let p = self
            .drive_with(&Params::default(), m1, value)
            .per_unit_mass();
        Ok(self.paper().get(&p, 0.0))
    }

    /// This quantity's value at the paper's parameters `params` and ω, for a drive of
    /// vibrating mass `m1` (kg): where the chart's ring marks the state in effect.
    pub fn value(self, params: &Params, omega: f64, m1: f64) -> f64 {
        let d = Drive::from_params(params, m1);
        match self {
            DriveAxis::Freq => freq_of(omega),
            DriveAxis::M2 => d.m2,
            DriveAxis::C1 | DriveAxis::C => d.c1,
            DriveAxis::C2 => d.c2,
            DriveAxis::K => d.k,
            DriveAxis::F0 => d.f0,
            DriveAxis::F2 => d.f2,
            DriveAxis::Clambda => d.c_lambda,
        }
    }

    /// Checks `value` of this quantity as a drive's own fields are checked, for the message
    /// in SI ("m2 must be > 0 kg, got 0", "f must be > 0 Hz, got -5").
    fn check(self, value: f64, params: &Params, m1: f64) -> Result<(), Error> {
        match self {
            DriveAxis::Freq => omega_of(value).map(|_| ()),
            _ => self.drive_with(params, m1, value).validate(),
        }
    }

    /// The drive of vibrating mass `m1` (kg) and paper parameters `params` with this quantity
    /// set to `value` (f is no part of a drive: it leaves the drive as it is).
    fn drive_with(self, params: &Params, m1: f64, value: f64) -> Drive {
        let mut d = Drive::from_params(params, m1);
        match self {
            DriveAxis::Freq => {}
            DriveAxis::M2 => d.m2 = value,
            DriveAxis::C1 => d.c1 = value,
            DriveAxis::C2 => d.c2 = value,
            DriveAxis::C => (d.c1, d.c2) = (value, value),
            DriveAxis::K => d.k = value,
            DriveAxis::F0 => d.f0 = value,
            DriveAxis::F2 => d.f2 = value,
            DriveAxis::Clambda => d.c_lambda = value,
        }
        d
    }
}

/// One axis of a real drive's map: its quantity and `points` values from `min` to `max` (SI),
/// evenly spaced on a linear or logarithmic scale.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveMapAxis {
    /// The quantity.
    pub axis: DriveAxis,
    /// The first value.
    pub min: f64,
    /// The last value.
    pub max: f64,
    /// How many values.
    pub points: usize,
    /// Logarithmic spacing.
    pub log: bool,
}

impl DriveMapAxis {
    /// The same range as a paper axis (for the grid's own checks and values).
    fn as_grid(&self) -> MapAxis {
        MapAxis {
            axis: self.axis.paper(),
            min: self.min,
            max: self.max,
            points: self.points,
            log: self.log,
        }
    }

    /// The axis' values in SI, the first and last exactly `min` and `max`.
    pub fn values(&self) -> Vec<f64> {
        self.as_grid().values()
    }

    /// Checks the range as a grid: a paper axis' checks, and a k axis logarithmic; `which`
    /// names the axis in messages ("x", "y").
    fn check_range(&self, which: &'static str) -> Result<(), Error> {
        self.as_grid().validate(which)?;
        if self.axis == DriveAxis::K && !self.log && self.points > 1 {
            return Err(Error::LinearStiffnessAxis { axis: which });
        }
        Ok(())
    }

    /// The paper's axis of the same grid for a drive of vibrating mass `m1` (kg), after the
    /// checks of the range; the ends must have been checked as the drive's values.
    fn to_paper(self, m1: f64, which: &'static str) -> Result<MapAxis, Error> {
        self.check_range(which)?;
        Ok(MapAxis {
            axis: self.axis.paper(),
            min: self.axis.to_paper_value(self.min, m1)?,
            max: self.axis.to_paper_value(self.max, m1)?,
            points: self.points,
            log: self.log,
        })
    }

    /// The SI axis over the paper axis `a`'s range for a drive of vibrating mass `m1` (kg):
    /// what a switch of unit systems shows of a map (n₁'s axis becomes k's, logarithmic).
    pub fn of_paper(a: &MapAxis, m1: f64) -> Self {
        let axis = DriveAxis::of_paper(a.axis);
        // By the drive's one conversion: the paper's value set, the drive's quantity read.
        let si = |v: f64| {
            let (p, w) = a.axis.apply(&Params::default(), 1.0, v);
            axis.value(&p, w, m1)
        };
        Self {
            axis,
            min: si(a.min),
            max: si(a.max),
            points: a.points,
            log: a.log || (axis == DriveAxis::K && a.points > 1),
        }
    }

    /// Reads an axis from a loosely typed object `{ axis, min, max, points, log }`: the range
    /// as a paper axis' (the same fields, the same messages), the quantity by its name.
    fn from_input(input: &Input, which: &'static str) -> Result<Self, Error> {
        let as_paper = match input {
            Input::Object(entries) => Input::Object(
                entries
                    .iter()
                    .map(|(n, v)| {
                        let v = if n == "axis" {
                            Input::Text("omega".into())
                        } else {
                            v.clone()
                        };
                        (n.clone(), v)
                    })
                    .collect(),
            ),
            other => other.clone(),
        };
        let grid = MapAxis::from_input(&as_paper, which)?;
        let prefix = if which == "x" { "x." } else { "y." };
        let f = fields(
            input,
            "map's axis",
            prefix,
            &["axis", "min", "max", "points", "log"],
        )?;
        let axis = f.choice("axis", &DRIVE_AXIS_NAMES)?.unwrap_or(0);
        Ok(Self {
            axis: DRIVE_AXES[axis],
            min: grid.min,
            max: grid.max,
            points: grid.points,
            log: grid.log,
        })
    }
}

/// The grid of a real drive's map: the x quantity varies along a row, y from row to row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveMapSpec {
    /// The quantity along a row.
    pub x: DriveMapAxis,
    /// The quantity from row to row.
    pub y: DriveMapAxis,
}

impl DriveMapSpec {
    /// The paper's grid of this one for the drive of vibrating mass `m1` (kg) whose paper
    /// parameters are `params` at ω, after every check of the paper's grid, each said in the
    /// drive's terms where it can be: two axes of one quantity, then each axis' ends as the
    /// drive's own values (the quantity and its unit named), then the ranges, then the paper's.
    pub fn to_paper(&self, params: &Params, omega: f64, m1: f64) -> Result<MapSpec, Error> {
        // m1 itself is no axis: an unphysical one is refused before any corner is looked at.
        Drive::from_params(params, m1).validate()?;
        if self.x.axis.paper().overlaps(self.y.axis.paper()) {
            return Err(Error::SameQuantity {
                x: self.x.axis.name(),
                y: self.y.axis.name(),
            });
        }
        for (a, end) in [self.x, self.y]
            .iter()
            .flat_map(|a| [(a.axis, a.min), (a.axis, a.max)])
        {
            a.check(end, params, m1)?;
        }
        let spec = MapSpec {
            x: self.x.to_paper(m1, "x")?,
            y: self.y.to_paper(m1, "y")?,
        };
        spec.validate(params, omega)?;
        Ok(spec)
    }

    /// The SI values along both axes, after the checks of their ranges (a grid, not a drive:
    /// what a range needs to have values at all).
    pub fn values(&self) -> Result<(Vec<f64>, Vec<f64>), Error> {
        self.x.check_range("x")?;
        self.y.check_range("y")?;
        Ok((self.x.values(), self.y.values()))
    }

    /// The SI grid over the paper grid `spec`'s ranges for a drive of vibrating mass `m1`.
    pub fn of_paper(spec: &MapSpec, m1: f64) -> Self {
        Self {
            x: DriveMapAxis::of_paper(&spec.x, m1),
            y: DriveMapAxis::of_paper(&spec.y, m1),
        }
    }

    /// Reads a grid from a loosely typed object `{ x: {…}, y: {…} }` (see [`DriveMapAxis`]).
    pub fn from_input(input: &Input) -> Result<Self, Error> {
        let f = fields(input, "map", "", &["x", "y"])?;
        let axis = |name: &'static str| {
            DriveMapAxis::from_input(f.get(name).unwrap_or(&Input::Null), name)
        };
        Ok(Self {
            x: axis("x")?,
            y: axis("y")?,
        })
    }
}

#[cfg(test)]
mod tests;
