//! The model as the command line describes it: the paper's per-unit-mass parameters, or with
//! `--units si` a drive in kg, N/m, N·s/m, N and Hz (converted by the engine's `Drive`); the
//! numerics; the axes of maps in either system. Mixing the two systems' flags is refused.

use clap::{Args, ValueEnum};
use vibromotor::{
    omega_of, Axis, Drive, DriveAxis, DriveMapAxis, Initial, MapAxis, Method, Model, Params,
    Settings,
};

/// A refusal of the command line, in one line.
pub type Refusal = String;

/// Which system of units the flags are in.
#[derive(Clone, Copy, ValueEnum, PartialEq, Eq, Debug)]
pub enum Units {
    /// The paper's: per unit mass of the vibrating body, ω in rad/s.
    Paper,
    /// SI: kg, N/m, N·s/m, N, Hz; lengths in m and times in s either way.
    Si,
}

/// Parameters, initial conditions and numerical settings. In the paper's units every value
/// defaults to (13)–(14); in SI to the paper's values as a drive of m1 = 1 kg.
#[derive(Args)]
pub struct System {
    /// The system of units of the flags and the output.
    #[arg(long, value_enum, default_value = "paper")]
    pub units: Units,
    #[arg(long, allow_negative_numbers = true)]
    mu: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    h1: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    h2: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    n1: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    a: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    f2: Option<f64>,
    #[arg(long, allow_negative_numbers = true)]
    lambda: Option<f64>,
    /// SI: the vibrating mass (kg).
    #[arg(long, allow_negative_numbers = true)]
    m1: Option<f64>,
    /// SI: the driven body (kg).
    #[arg(long, allow_negative_numbers = true)]
    m2: Option<f64>,
    /// SI: the spring (N/m).
    #[arg(long, allow_negative_numbers = true)]
    k: Option<f64>,
    /// SI: the vibrating mass' viscous friction (N·s/m).
    #[arg(long, allow_negative_numbers = true)]
    c1: Option<f64>,
    /// SI: the driven body's viscous friction (N·s/m).
    #[arg(long, allow_negative_numbers = true)]
    c2: Option<f64>,
    /// SI: the coupling's penalty damping (N·s/m).
    #[arg(long, allow_negative_numbers = true)]
    clambda: Option<f64>,
    /// SI: the excitation force's amplitude (N).
    #[arg(long = "F0", allow_negative_numbers = true)]
    force_amplitude: Option<f64>,
    /// SI: the constant force on the driven body (N; negative: a load).
    #[arg(long = "F2", allow_negative_numbers = true)]
    load: Option<f64>,
    /// u1(0) (m in SI).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    u1: f64,
    /// u2(0).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    u2: f64,
    /// du1/dt(0) (m/s in SI).
    #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
    v1: f64,
    /// du2/dt(0).
    #[arg(long, default_value_t = 0.15, allow_negative_numbers = true)]
    v2: f64,
    /// Time step (s in SI; default: automatic).
    #[arg(long, allow_negative_numbers = true)]
    dt: Option<f64>,
    /// Integrate this many periods instead of detecting the steady state.
    #[arg(long)]
    periods: Option<u32>,
    /// Coupling model.
    #[arg(long, value_enum, default_value = "penalty")]
    model: ModelArg,
    /// Integration method: Newmark's (the paper's), or exact (dt-free, to machine precision)
    /// [default: newmark; for figures: exact, the page's default]
    #[arg(long, value_enum)]
    method: Option<MethodArg>,
}

#[derive(Clone, Copy, ValueEnum)]
enum MethodArg {
    Newmark,
    Exact,
}

#[derive(Clone, Copy, ValueEnum)]
enum ModelArg {
    Penalty,
    Clutch,
}

impl System {
    /// The first SI parameter flag given, if any (without its dashes).
    pub fn si_flag(&self) -> Option<&'static str> {
        let si = [
            ("m1", self.m1),
            ("m2", self.m2),
            ("k", self.k),
            ("c1", self.c1),
            ("c2", self.c2),
            ("clambda", self.clambda),
            ("F0", self.force_amplitude),
            ("F2", self.load),
        ];
        si.iter().find(|(_, v)| v.is_some()).map(|(n, _)| *n)
    }

    /// Refuses flags of the other system than `--units` names.
    pub fn check_units(&self) -> Result<(), Refusal> {
        let paper = [
            ("mu", self.mu),
            ("h1", self.h1),
            ("h2", self.h2),
            ("n1", self.n1),
            ("a", self.a),
            ("f2", self.f2),
            ("lambda", self.lambda),
        ];
        let given = |flags: &[(&'static str, Option<f64>)]| {
            flags.iter().find(|(_, v)| v.is_some()).map(|(n, _)| *n)
        };
        match self.units {
            Units::Paper => match self.si_flag() {
                Some(flag) => Err(format!("--{flag} is an SI flag: add --units si (and give the drive in SI throughout)")),
                None => Ok(()),
            },
            Units::Si => match given(&paper) {
                Some(flag) => Err(format!(
                    "--{flag} is a paper-units flag, but --units si is given: use the SI flags --m1 --m2 --k --c1 --c2 --clambda --F0 --F2"
                )),
                None => Ok(()),
            },
        }
    }

    fn initial(&self) -> Initial {
        Initial {
            u1: self.u1,
            u2: self.u2,
            v1: self.v1,
            v2: self.v2,
        }
    }

    /// The drive the SI flags describe (defaults: the paper's values as a 1 kg drive).
    pub fn drive(&self) -> Drive {
        let paper = Drive::from_params(&Params::default(), self.m1.unwrap_or(1.0));
        let m1 = paper.m1;
        Drive {
            m1,
            m2: self.m2.unwrap_or(paper.m2),
            k: self.k.unwrap_or(paper.k),
            c1: self.c1.unwrap_or(paper.c1),
            c2: self.c2.unwrap_or(paper.c2),
            c_lambda: self.clambda.unwrap_or(paper.c_lambda),
            f0: self.force_amplitude.unwrap_or(paper.f0),
            f2: self.load.unwrap_or(paper.f2),
            initial: self.initial(),
        }
    }

    /// The vibrating mass the outputs scale the works by (1 in the paper's units).
    pub fn m1(&self) -> f64 {
        match self.units {
            Units::Paper => 1.0,
            Units::Si => self.drive().m1,
        }
    }

    /// The paper's parameters, from either system.
    pub fn params(&self) -> Result<Params, vibromotor::Error> {
        match self.units {
            Units::Si => self.drive().params(),
            Units::Paper => {
                let d = Params::default();
                Ok(Params {
                    mu: self.mu.unwrap_or(d.mu),
                    h1: self.h1.unwrap_or(d.h1),
                    h2: self.h2.unwrap_or(d.h2),
                    n1: self.n1.unwrap_or(d.n1),
                    a: self.a.unwrap_or(d.a),
                    f2: self.f2.unwrap_or(d.f2),
                    lambda: self.lambda.unwrap_or(d.lambda),
                    initial: self.initial(),
                })
            }
        }
    }

    /// The numerical settings, by Newmark's method unless `--method` says otherwise.
    pub fn settings(&self) -> Settings {
        self.settings_or(Method::Newmark)
    }

    /// The numerical settings, by `method` unless `--method` says otherwise.
    pub fn settings_or(&self, method: Method) -> Settings {
        let model = match self.model {
            ModelArg::Penalty => Model::Penalty,
            ModelArg::Clutch => Model::Clutch,
        };
        let method = match self.method {
            Some(MethodArg::Newmark) => Method::Newmark,
            Some(MethodArg::Exact) => Method::Exact,
            None => method,
        };
        Settings {
            model,
            method,
            dt: self.dt,
            periods: self.periods,
            ..Settings::default()
        }
    }

    /// The excitation frequencies ω (rad/s) from `--omega` (paper) or `--freq` (SI, Hz).
    pub fn omegas(&self, omega: &[f64], freq: &[f64]) -> Result<Vec<f64>, Refusal> {
        match (self.units, omega.is_empty(), freq.is_empty()) {
            (Units::Paper, false, true) => Ok(omega.to_vec()),
            (Units::Paper, _, false) => {
                Err("--freq is an SI flag: add --units si, or give --omega".into())
            }
            (Units::Si, true, false) => freq
                .iter()
                .map(|&f| omega_of(f).map_err(|e| e.to_string()))
                .collect(),
            (Units::Si, false, _) => {
                Err("--omega is a paper-units flag: with --units si give --freq in Hz".into())
            }
            (Units::Paper, true, true) => Err("give the excitation frequency: --omega".into()),
            (Units::Si, true, true) => Err("give the excitation frequency: --freq (Hz)".into()),
        }
    }
}

/// A map's axis on the command line: the engine's parameter names, and with `--units si` the
/// physical quantities (the engine's `DriveAxis`; k only logarithmically).
#[derive(Clone, Copy, ValueEnum, PartialEq, Eq, Debug)]
pub enum AxisArg {
    Omega,
    Mu,
    H1,
    H2,
    H,
    N1,
    A,
    #[value(name = "f2")]
    F2,
    Lambda,
    Freq,
    M2,
    C1,
    C2,
    C,
    K,
    #[value(name = "F0")]
    ForceAmplitude,
    #[value(name = "F2")]
    Load,
    Clambda,
}

impl AxisArg {
    /// The name the CSV header gives the axis.
    pub fn name(self) -> &'static str {
        match self {
            AxisArg::Freq => "freq",
            AxisArg::M2 => "m2",
            AxisArg::C1 => "c1",
            AxisArg::C2 => "c2",
            AxisArg::C => "c",
            AxisArg::K => "k",
            AxisArg::ForceAmplitude => "F0",
            AxisArg::Load => "F2",
            AxisArg::Clambda => "clambda",
            paper => paper.paper().map_or("?", Axis::name),
        }
    }

    fn paper(self) -> Option<Axis> {
        Some(match self {
            AxisArg::Omega => Axis::Omega,
            AxisArg::Mu => Axis::Mu,
            AxisArg::H1 => Axis::H1,
            AxisArg::H2 => Axis::H2,
            AxisArg::H => Axis::H,
            AxisArg::N1 => Axis::N1,
            AxisArg::A => Axis::A,
            AxisArg::F2 => Axis::F2,
            AxisArg::Lambda => Axis::Lambda,
            _ => return None,
        })
    }

    /// The paper's parameter of a paper-units axis, the quantity of an SI one.
    fn kind(self) -> Result<Axis, DriveAxis> {
        self.paper()
            .ok_or_else(|| DriveAxis::parse(self.name()).unwrap_or(DriveAxis::Freq))
    }
}

/// A map's axis as the command line gives it: the axis and its range, in `--units`.
pub struct GivenAxis(pub AxisArg, pub f64, pub f64, pub usize, pub bool);

impl GivenAxis {
    /// The paper's axis of a paper-units axis; an SI one is refused.
    pub fn paper(&self) -> Result<MapAxis, Refusal> {
        let GivenAxis(a, min, max, points, log) = *self;
        match a.kind() {
            Ok(axis) => Ok(MapAxis {
                axis,
                min,
                max,
                points,
                log,
            }),
            Err(_) => Err(format!("{} is an SI axis: add --units si", a.name())),
        }
    }

    /// The real drive's axis of an SI axis; a paper-units one is refused.
    pub fn drive(&self) -> Result<DriveMapAxis, Refusal> {
        let GivenAxis(a, min, max, points, log) = *self;
        match a.kind() {
            Err(axis) => Ok(DriveMapAxis { axis, min, max, points, log }),
            Ok(_) => Err(format!(
                "{} is a paper-units axis, but --units si is given: use freq, m2, c1, c2, c, k, F0, F2 or clambda",
                a.name()
            )),
        }
    }
}
