//! Argument parsing and output of the `vibromotor` command.

use std::fmt::Write as _;

use clap::{Args, Parser, Subcommand, ValueEnum};
use vibromotor::{
    characteristics, history, map_row, Axis, Characteristics, Grid, Initial, Map, MapAxis, MapSpec,
    Method, Model, Params, Settings,
};

/// Exit code for invalid arguments, as for clap's own usage errors.
const USAGE: i32 = 2;

#[derive(Parser)]
#[command(
    name = "vibromotor",
    version,
    about = "The vibromotor model of the paper, headless"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Characteristics (mean du2/dt, A_n, A_v, η) over the steady period at each ω.
    Characteristics {
        /// Comma-separated excitation frequencies.
        #[arg(
            long,
            value_delimiter = ',',
            required = true,
            allow_negative_numbers = true
        )]
        omega: Vec<f64>,
        #[command(flatten)]
        system: System,
        #[arg(long, value_enum, default_value = "json")]
        format: Format,
    },
    /// A time history from the initial conditions: t,u1,u2,v1,v2,v1_minus_v2,engaged.
    History {
        /// Excitation frequency.
        #[arg(long, allow_negative_numbers = true)]
        omega: f64,
        /// End of the simulated time.
        #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
        t_end: f64,
        /// Most rows printed (the run is sampled evenly).
        #[arg(long, default_value_t = 100_000)]
        max_samples: usize,
        #[command(flatten)]
        system: System,
        #[arg(long, value_enum, default_value = "csv")]
        format: Format,
    },
    /// Characteristics over a grid of two parameters (rows of y, each a line of x), on every
    /// core: CSV columns x, y, then the characteristics.
    Map {
        /// The parameter along a row.
        #[arg(long, value_enum)]
        x: AxisArg,
        #[arg(long, allow_negative_numbers = true)]
        x_min: f64,
        #[arg(long, allow_negative_numbers = true)]
        x_max: f64,
        #[arg(long, default_value_t = 50)]
        x_points: usize,
        /// Logarithmic spacing along x.
        #[arg(long)]
        x_log: bool,
        /// The parameter from row to row.
        #[arg(long, value_enum)]
        y: AxisArg,
        #[arg(long, allow_negative_numbers = true)]
        y_min: f64,
        #[arg(long, allow_negative_numbers = true)]
        y_max: f64,
        #[arg(long, default_value_t = 50)]
        y_points: usize,
        /// Logarithmic spacing along y.
        #[arg(long)]
        y_log: bool,
        /// The excitation frequency where neither axis is ω.
        #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
        omega: f64,
        #[command(flatten)]
        system: System,
        #[arg(long, value_enum, default_value = "csv")]
        format: Format,
    },
    /// Characteristics over a grid of ω.
    Sweep {
        #[arg(long, allow_negative_numbers = true)]
        omega_min: f64,
        #[arg(long, allow_negative_numbers = true)]
        omega_max: f64,
        #[arg(long, default_value_t = 120)]
        points: usize,
        /// Logarithmic spacing.
        #[arg(long)]
        log: bool,
        #[command(flatten)]
        system: System,
        #[arg(long, value_enum, default_value = "csv")]
        format: Format,
    },
}

/// Parameters (13), initial conditions (14) and numerical settings, all with the paper's defaults.
#[derive(Args)]
struct System {
    #[arg(long, default_value_t = 2.0, allow_negative_numbers = true)]
    mu: f64,
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    h1: f64,
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    h2: f64,
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    n1: f64,
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    a: f64,
    #[arg(long, default_value_t = 0.001, allow_negative_numbers = true)]
    f2: f64,
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    lambda: f64,
    /// u1(0).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    u1: f64,
    /// u2(0).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    u2: f64,
    /// du1/dt(0).
    #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
    v1: f64,
    /// du2/dt(0).
    #[arg(long, default_value_t = 0.15, allow_negative_numbers = true)]
    v2: f64,
    /// Time step (default: automatic).
    #[arg(long, allow_negative_numbers = true)]
    dt: Option<f64>,
    /// Integrate this many periods instead of detecting the steady state.
    #[arg(long)]
    periods: Option<u32>,
    /// Coupling model.
    #[arg(long, value_enum, default_value = "penalty")]
    model: ModelArg,
    /// Integration method: Newmark's (the paper's), or exact (dt-free, to machine precision).
    #[arg(long, value_enum, default_value = "newmark")]
    method: MethodArg,
}

/// A map's axis: the parameter names of the engine's `Axis`.
#[derive(Clone, Copy, ValueEnum)]
enum AxisArg {
    Omega,
    Mu,
    H1,
    H2,
    H,
    N1,
    A,
    F2,
    Lambda,
}

impl AxisArg {
    fn axis(self) -> Axis {
        match self {
            AxisArg::Omega => Axis::Omega,
            AxisArg::Mu => Axis::Mu,
            AxisArg::H1 => Axis::H1,
            AxisArg::H2 => Axis::H2,
            AxisArg::H => Axis::H,
            AxisArg::N1 => Axis::N1,
            AxisArg::A => Axis::A,
            AxisArg::F2 => Axis::F2,
            AxisArg::Lambda => Axis::Lambda,
        }
    }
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

#[derive(Clone, Copy, ValueEnum, PartialEq)]
enum Format {
    Json,
    Csv,
}

impl System {
    fn params(&self) -> Params {
        Params {
            mu: self.mu,
            h1: self.h1,
            h2: self.h2,
            n1: self.n1,
            a: self.a,
            f2: self.f2,
            lambda: self.lambda,
            initial: Initial {
                u1: self.u1,
                u2: self.u2,
                v1: self.v1,
                v2: self.v2,
            },
        }
    }

    /// The characteristics at each ω, one record each.
    fn records(&self, omegas: &[f64]) -> Result<Vec<Characteristics>, vibromotor::Error> {
        let (params, settings) = (self.params(), self.settings());
        omegas
            .iter()
            .map(|&w| characteristics(&params, w, &settings))
            .collect()
    }

    fn settings(&self) -> Settings {
        let model = match self.model {
            ModelArg::Penalty => Model::Penalty,
            ModelArg::Clutch => Model::Clutch,
        };
        let method = match self.method {
            MethodArg::Newmark => Method::Newmark,
            MethodArg::Exact => Method::Exact,
        };
        Settings {
            model,
            method,
            dt: self.dt,
            periods: self.periods,
            ..Settings::default()
        }
    }
}

const FIELDS: [&str; 10] = [
    "omega",
    "mean_v2",
    "a_n",
    "a_v",
    "eta",
    "periods",
    "steps",
    "converged",
    "energy_residual",
    "dt_exceeds_chatter_bound",
];

/// One record per ω: the JSON carries every field of [`Characteristics`] (NaN as null).
/// Records whose dt exceeded the chatter bound, or that did not reach steady state, are also
/// named on stderr, since a number that looks fine on its own may not be.
fn print_records(records: &[Characteristics], format: Format) -> String {
    for c in records {
        if c.dt_exceeds_chatter_bound {
            eprintln!(
                "vibromotor: warning: at omega = {}, dt = {} exceeds the chatter bound 2/(lambda(1+1/mu)+h1+h2/mu) = {}; \
                 the coupling may chatter (omit --dt for an automatic step)",
                c.omega, c.dt, c.chatter_bound
            );
        }
        if !c.converged {
            eprintln!(
                "vibromotor: warning: at omega = {}, no steady state after {} periods (change {:e})",
                c.omega, c.periods, c.change
            );
        }
    }
    if format == Format::Json {
        return serde_json::to_string_pretty(records).unwrap_or_default();
    }
    let mut out = FIELDS.join(",");
    for c in records {
        let _ = write!(
            out,
            "\n{:?},{:?},{:?},{:?},{:?},{},{},{},{:?},{}",
            c.omega,
            c.mean_v2,
            c.a_n,
            c.a_v,
            c.eta,
            c.periods,
            c.steps,
            c.converged,
            c.energy_residual,
            c.dt_exceeds_chatter_bound
        );
    }
    out
}

/// A map computed with its rows spread over every core.
fn run_map(
    spec: &MapSpec,
    omega: f64,
    system: &System,
    format: Format,
) -> Result<String, vibromotor::Error> {
    use rayon::prelude::*;
    let (params, settings) = (system.params(), system.settings());
    spec.validate(&params, omega)?;
    let rows: Vec<vibromotor::Sweep> = (0..spec.y.points)
        .into_par_iter()
        .map(|j| map_row(&params, omega, spec, &settings, j))
        .collect::<Result<_, _>>()?;
    let mut map = Map {
        x: spec.x.values(),
        y: spec.y.values(),
        ..Map::default()
    };
    for row in &rows {
        map.push_row(row);
    }
    let unsteady = map.converged.iter().filter(|&&c| !c).count();
    if unsteady > 0 {
        eprintln!(
            "vibromotor: warning: {unsteady} of {} cells reached no steady state",
            map.converged.len()
        );
    }
    if format == Format::Json {
        let doc = serde_json::json!({ "spec": spec, "omega": omega, "map": map });
        return Ok(serde_json::to_string(&doc).unwrap_or_default());
    }
    let mut out = format!(
        "{},{},mean_v2,a_n,a_v,eta,energy_residual,periods,converged",
        spec.x.axis.name(),
        spec.y.axis.name()
    );
    let nx = map.x.len();
    for (j, y) in map.y.iter().enumerate() {
        for (i, x) in map.x.iter().enumerate() {
            let k = j * nx + i;
            let _ = write!(
                out,
                "\n{x:?},{y:?},{:?},{:?},{:?},{:?},{:?},{},{}",
                map.mean_v2[k],
                map.a_n[k],
                map.a_v[k],
                map.eta[k],
                map.energy_residual[k],
                map.periods[k],
                map.converged[k]
            );
        }
    }
    Ok(out)
}

fn run(cli: Cli) -> Result<String, vibromotor::Error> {
    match cli.command {
        Command::Map {
            x,
            x_min,
            x_max,
            x_points,
            x_log,
            y,
            y_min,
            y_max,
            y_points,
            y_log,
            omega,
            system,
            format,
        } => {
            let spec = MapSpec {
                x: MapAxis {
                    axis: x.axis(),
                    min: x_min,
                    max: x_max,
                    points: x_points,
                    log: x_log,
                },
                y: MapAxis {
                    axis: y.axis(),
                    min: y_min,
                    max: y_max,
                    points: y_points,
                    log: y_log,
                },
            };
            run_map(&spec, omega, &system, format)
        }
        Command::Characteristics {
            omega,
            system,
            format,
        } => Ok(print_records(&system.records(&omega)?, format)),
        Command::Sweep {
            omega_min,
            omega_max,
            points,
            log,
            system,
            format,
        } => {
            let grid = Grid {
                omega_min,
                omega_max,
                points,
                log,
            };
            Ok(print_records(&system.records(&grid.omegas()?)?, format))
        }
        Command::History {
            omega,
            t_end,
            max_samples,
            system,
            format,
        } => {
            let h = history(
                &system.params(),
                omega,
                &system.settings(),
                t_end,
                max_samples,
            )?;
            if format == Format::Json {
                return Ok(serde_json::to_string(&h).unwrap_or_default());
            }
            let mut out = String::from("t,u1,u2,v1,v2,v1_minus_v2,engaged");
            for i in 0..h.len() {
                let _ = write!(
                    out,
                    "\n{:?},{:?},{:?},{:?},{:?},{:?},{}",
                    h.t[i],
                    h.u1[i],
                    h.u2[i],
                    h.v1[i],
                    h.v2[i],
                    h.v1[i] - h.v2[i],
                    u8::from(h.engaged[i])
                );
            }
            Ok(out)
        }
    }
}

/// Parses the arguments, runs the command, prints its output; returns the exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            if !e.use_stderr() {
                // --help and --version print in full.
                let _ = e.print();
                return 0;
            }
            // One line naming the offending argument, without clap's usage footer.
            let text = e.render().to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            eprintln!("vibromotor: {}", first.trim_start_matches("error: "));
            return USAGE;
        }
    };
    match run(cli) {
        Ok(text) => {
            println!("{text}");
            0
        }
        Err(e) => {
            eprintln!("vibromotor: {e}");
            USAGE
        }
    }
}
