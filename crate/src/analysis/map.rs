//! Design maps: the characteristics over a grid of any two parameters (ω, μ, h1, h2, h for both
//! frictions, n1, a, f2, λ), each axis linear or logarithmic. Each row (one value of the y
//! parameter) is a line of steady states solved by continuation along x, so a cell costs the
//! Newton periods its own change needs; rows are independent, for threads or workers.

use serde::Serialize;

use crate::analysis::steady::characteristics_reusing;
use crate::analysis::sweep::{Continuation, Sweep};
use crate::integrators::Reuse;
use crate::model::error::Error;
use crate::model::input::{fields, Input};
use crate::model::params::{check, Params};
use crate::model::settings::{check_omega, Settings};

/// The most points along one axis of a map.
pub const MAX_MAP_POINTS: usize = 400;

/// A parameter a map can vary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// The excitation frequency ω.
    Omega,
    /// μ.
    Mu,
    /// h1.
    H1,
    /// h2.
    H2,
    /// h1 and h2 together.
    H,
    /// n1.
    N1,
    /// a.
    A,
    /// f2.
    F2,
    /// λ.
    Lambda,
}

/// The axes' names, as inputs, the CLI and CSV headers write them.
pub const AXIS_NAMES: [&str; 9] = ["omega", "mu", "h1", "h2", "h", "n1", "a", "f2", "lambda"];

const AXES: [Axis; 9] = [
    Axis::Omega,
    Axis::Mu,
    Axis::H1,
    Axis::H2,
    Axis::H,
    Axis::N1,
    Axis::A,
    Axis::F2,
    Axis::Lambda,
];

impl Axis {
    /// The axis of a name, if it is one.
    pub fn parse(name: &str) -> Option<Axis> {
        AXIS_NAMES.iter().position(|&n| n == name).map(|i| AXES[i])
    }

    /// The axis' name.
    pub fn name(self) -> &'static str {
        AXIS_NAMES[AXES.iter().position(|&a| a == self).unwrap_or(0)]
    }

    /// `params` and `omega` with this parameter set to `value`.
    pub fn apply(self, params: &Params, omega: f64, value: f64) -> (Params, f64) {
        let mut p = *params;
        let mut w = omega;
        match self {
            Axis::Omega => w = value,
            Axis::Mu => p.mu = value,
            Axis::H1 => p.h1 = value,
            Axis::H2 => p.h2 = value,
            Axis::H => (p.h1, p.h2) = (value, value),
            Axis::N1 => p.n1 = value,
            Axis::A => p.a = value,
            Axis::F2 => p.f2 = value,
            Axis::Lambda => p.lambda = value,
        }
        (p, w)
    }

    /// This parameter's value in `params` and `omega` (h reads h1).
    pub fn get(self, params: &Params, omega: f64) -> f64 {
        match self {
            Axis::Omega => omega,
            Axis::Mu => params.mu,
            Axis::H1 | Axis::H => params.h1,
            Axis::H2 => params.h2,
            Axis::N1 => params.n1,
            Axis::A => params.a,
            Axis::F2 => params.f2,
            Axis::Lambda => params.lambda,
        }
    }

    /// The parameter in words, for an axis caption.
    pub fn caption(self) -> &'static str {
        match self {
            Axis::Omega => "ω — excitation frequency",
            Axis::Mu => "μ — mass of mass 2",
            Axis::H1 => "h1 — friction of mass 1",
            Axis::H2 => "h2 — friction of mass 2",
            Axis::H => "h = h1 = h2 — frictions",
            Axis::N1 => "n1 — stiffness parameter",
            Axis::A => "a — excitation amplitude",
            Axis::F2 => "f2 — force on mass 2",
            Axis::Lambda => "λ — coupling's penalty coefficient",
        }
    }

    /// Whether two axes would set the same parameter (h sets h1 and h2).
    pub(crate) fn overlaps(self, other: Axis) -> bool {
        self == other
            || matches!(
                (self, other),
                (Axis::H, Axis::H1)
                    | (Axis::H, Axis::H2)
                    | (Axis::H1, Axis::H)
                    | (Axis::H2, Axis::H)
            )
    }
}

/// One axis of a map: its parameter and `points` values from `min` to `max`, evenly spaced on
/// a linear or logarithmic scale.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapAxis {
    /// The parameter.
    pub axis: Axis,
    /// The first value.
    pub min: f64,
    /// The last value.
    pub max: f64,
    /// How many values (1 to [`MAX_MAP_POINTS`]).
    pub points: usize,
    /// Logarithmic spacing.
    pub log: bool,
}

impl MapAxis {
    /// Checks the range: finite ends, min < max (or one point), positive for a log axis, and
    /// a size within [`MAX_MAP_POINTS`]. `which` names the axis in messages ("x", "y").
    pub(crate) fn validate(&self, which: &'static str) -> Result<(), Error> {
        let name = |end: &'static str| -> &'static str {
            match (which, end) {
                ("x", "min") => "x-min",
                ("x", _) => "x-max",
                (_, "min") => "y-min",
                _ => "y-max",
            }
        };
        if !self.min.is_finite() {
            return Err(Error::NotFinite {
                name: name("min"),
                value: self.min,
            });
        }
        if !self.max.is_finite() {
            return Err(Error::NotFinite {
                name: name("max"),
                value: self.max,
            });
        }
        let points = if which == "x" { "x-points" } else { "y-points" };
        if self.points == 0 {
            return Err(Error::OutOfRange {
                name: points,
                value: 0.0,
                min: 1.0,
                strict: false,
            });
        }
        if self.points > MAX_MAP_POINTS {
            return Err(Error::TooLarge {
                name: points,
                value: self.points as f64,
                max: MAX_MAP_POINTS as f64,
            });
        }
        if self.points > 1 && self.max <= self.min {
            return Err(Error::BadAxisRange {
                axis: which,
                min: self.min,
                max: self.max,
            });
        }
        if self.log {
            check(name("min"), self.min, 0.0, true).map_err(|_| Error::LogThroughZero {
                axis: which,
                min: self.min,
            })?;
        }
        Ok(())
    }

    /// The axis' values, the first and last exactly `min` and `max`.
    pub fn values(&self) -> Vec<f64> {
        let n = self.points;
        (0..n)
            .map(|i| {
                // The ends exactly as given, whatever the rounding of the spacing.
                if i == 0 {
                    return self.min;
                }
                if i == n - 1 {
                    return self.max;
                }
                let f = i as f64 / (n - 1) as f64;
                if self.log {
                    crate::math::exp(
                        crate::math::ln(self.min) + f * crate::math::ln(self.max / self.min),
                    )
                } else {
                    self.min + f * (self.max - self.min)
                }
            })
            .collect()
    }

    /// Reads an axis from a loosely typed object `{ axis, min, max, points, log }`.
    pub(crate) fn from_input(input: &Input, which: &'static str) -> Result<Self, Error> {
        let context = if which == "x" {
            "map's x axis"
        } else {
            "map's y axis"
        };
        let prefix = if which == "x" { "x." } else { "y." };
        let f = fields(
            input,
            context,
            prefix,
            &["axis", "min", "max", "points", "log"],
        )?;
        let missing = |field: &str| Error::WrongType {
            field: format!("{prefix}{field}"),
            expected: "given".into(),
            got: "nothing".into(),
        };
        let axis = f
            .choice("axis", &AXIS_NAMES)?
            .ok_or_else(|| missing("axis"))?;
        Ok(Self {
            axis: AXES[axis],
            min: f.number("min")?.ok_or_else(|| missing("min"))?,
            max: f.number("max")?.ok_or_else(|| missing("max"))?,
            points: f
                .whole("points", MAX_MAP_POINTS as u64 * 10, false)?
                .flatten()
                .ok_or_else(|| missing("points"))? as usize,
            log: f.boolean("log")?.unwrap_or(false),
        })
    }
}

/// The grid of a map: the x axis varies along a row, y from row to row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapSpec {
    /// The parameter along a row.
    pub x: MapAxis,
    /// The parameter from row to row.
    pub y: MapAxis,
}

impl MapSpec {
    /// Checks both axes, that they are different parameters, and that the parameters at the
    /// grid's corners are valid (so that no cell is refused halfway through a map).
    pub fn validate(&self, params: &Params, omega: f64) -> Result<(), Error> {
        self.x.validate("x")?;
        self.y.validate("y")?;
        if self.x.axis.overlaps(self.y.axis) {
            return Err(Error::SameAxis {
                x: self.x.axis.name(),
                y: self.y.axis.name(),
            });
        }
        for xv in [self.x.min, self.x.max] {
            for yv in [self.y.min, self.y.max] {
                let (p, w) = self.x.axis.apply(params, omega, xv);
                let (p, w) = self.y.axis.apply(&p, w, yv);
                p.validate()?;
                check_omega(w)?;
            }
        }
        Ok(())
    }

    /// The number of cells.
    pub fn cells(&self) -> usize {
        self.x.points * self.y.points
    }

    /// Reads a grid from a loosely typed object `{ x: {…}, y: {…} }` (see [`MapAxis`]).
    pub fn from_input(input: &Input) -> Result<Self, Error> {
        let f = fields(input, "map", "", &["x", "y"])?;
        let axis =
            |name: &'static str| MapAxis::from_input(f.get(name).unwrap_or(&Input::Null), name);
        Ok(Self {
            x: axis("x")?,
            y: axis("y")?,
        })
    }
}

/// A map's characteristics, row-major: cell (i, j) at index j·x.len() + i for x value i and
/// y value j.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Map {
    /// The x values.
    pub x: Vec<f64>,
    /// The y values.
    pub y: Vec<f64>,
    /// Mean du2/dt (eq. 8).
    pub mean_v2: Vec<f64>,
    /// A_n (eq. 10).
    pub a_n: Vec<f64>,
    /// A_v (eq. 11).
    pub a_v: Vec<f64>,
    /// η (eq. 12).
    pub eta: Vec<f64>,
    /// The energy-balance residual.
    pub energy_residual: Vec<f64>,
    /// Periods integrated.
    pub periods: Vec<u32>,
    /// Whether the steady state was reached.
    pub converged: Vec<bool>,
    /// Work in all (integration steps, or evaluations of the exact motion).
    pub steps: u64,
}

impl Map {
    /// Appends a row.
    pub fn push_row(&mut self, row: &Sweep) {
        self.mean_v2.extend_from_slice(&row.mean_v2);
        self.a_n.extend_from_slice(&row.a_n);
        self.a_v.extend_from_slice(&row.a_v);
        self.eta.extend_from_slice(&row.eta);
        self.energy_residual.extend_from_slice(&row.energy_residual);
        self.periods.extend_from_slice(&row.periods);
        self.converged.extend_from_slice(&row.converged);
        self.steps += row.steps;
    }
}

/// Row `j` of a map: the characteristics at each x with y at its j-th value, by continuation
/// along the row. The step budget (`settings.max_steps`) applies to each cell.
pub fn map_row(
    params: &Params,
    omega: f64,
    spec: &MapSpec,
    settings: &Settings,
    j: usize,
) -> Result<Sweep, Error> {
    spec.validate(params, omega)?;
    let y = spec.y.values().get(j).copied().ok_or(Error::TooLarge {
        name: "row",
        value: j as f64,
        max: (spec.y.points - 1) as f64,
    })?;
    let (row_params, row_omega) = spec.y.axis.apply(params, omega, y);
    let mut out = Sweep::default();
    let mut line = Continuation::default();
    let mut reuse = Reuse::default();
    for x in spec.x.values() {
        let (p, w) = spec.x.axis.apply(&row_params, row_omega, x);
        let (c, end) = characteristics_reusing(&p, w, settings, line.predict(x), &mut reuse)?;
        line.record(x, c.converged, end);
        out.push(&c);
    }
    Ok(out)
}

/// The whole map, row by row on this thread (the CLI spreads rows over its cores, the page
/// over its workers).
pub fn map(params: &Params, omega: f64, spec: &MapSpec, settings: &Settings) -> Result<Map, Error> {
    spec.validate(params, omega)?;
    let mut out = Map {
        x: spec.x.values(),
        y: spec.y.values(),
        ..Map::default()
    };
    for j in 0..spec.y.points {
        out.push_row(&map_row(params, omega, spec, settings, j)?);
    }
    Ok(out)
}
