//! Argument parsing and the commands of `vibromotor`.

use clap::{Parser, Subcommand};
use vibromotor::{
    characteristics, history, map_row, Characteristics, DriveMapSpec, Grid, Map, MapSpec,
};

use super::figures::{self, Figures};
use super::output::{self, Format};
use super::system::{AxisArg, GivenAxis, Refusal, System, Units};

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
    /// Characteristics (mean du2/dt, A_n, A_v, η) over the steady period at each ω (or each
    /// f in Hz with --units si: speed, powers, η).
    Characteristics {
        /// Comma-separated excitation frequencies ω (rad/s).
        #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
        omega: Vec<f64>,
        /// SI: comma-separated excitation frequencies f (Hz).
        #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
        freq: Vec<f64>,
        #[command(flatten)]
        system: System,
        #[arg(long, value_enum, default_value = "json")]
        format: Format,
    },
    /// A time history from the initial conditions: t,u1,u2,v1,v2,v1_minus_v2,engaged.
    History {
        /// Excitation frequency ω.
        #[arg(long, allow_negative_numbers = true)]
        omega: Option<f64>,
        /// SI: excitation frequency f (Hz).
        #[arg(long, allow_negative_numbers = true)]
        freq: Option<f64>,
        /// End of the simulated time (s in SI).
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
        /// The parameter along a row (SI: freq, m2, c1, c2, c, k, F0, F2, clambda).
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
        /// The excitation frequency ω where neither axis is the frequency (default 1).
        #[arg(long, allow_negative_numbers = true)]
        omega: Option<f64>,
        /// SI: the excitation frequency f (Hz) where neither axis is the frequency.
        #[arg(long, allow_negative_numbers = true)]
        freq: Option<f64>,
        #[command(flatten)]
        system: System,
        #[arg(long, value_enum, default_value = "csv")]
        format: Format,
    },
    /// The paper's Fig. 1–6 as SVG files (fig1.svg … fig6.svg) in --out, at the paper's
    /// parameters or those given; prints the files written.
    Figures(Figures),
    /// Characteristics over a grid of ω (or of f in Hz with --units si).
    Sweep {
        #[arg(long, allow_negative_numbers = true)]
        omega_min: Option<f64>,
        #[arg(long, allow_negative_numbers = true)]
        omega_max: Option<f64>,
        /// SI: the lowest frequency (Hz).
        #[arg(long, allow_negative_numbers = true)]
        freq_min: Option<f64>,
        /// SI: the highest frequency (Hz).
        #[arg(long, allow_negative_numbers = true)]
        freq_max: Option<f64>,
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

/// Why a command could not run: the engine's refusal or the command line's own.
enum Failure {
    Engine(vibromotor::Error),
    Usage(Refusal),
}

impl From<vibromotor::Error> for Failure {
    fn from(e: vibromotor::Error) -> Self {
        Failure::Engine(e)
    }
}

impl From<Refusal> for Failure {
    fn from(e: Refusal) -> Self {
        Failure::Usage(e)
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Failure::Engine(e) => write!(f, "{e}"),
            Failure::Usage(e) => f.write_str(e),
        }
    }
}

/// The characteristics at each ω, one record each.
fn records(system: &System, omegas: &[f64]) -> Result<Vec<Characteristics>, Failure> {
    let (params, settings) = (system.params()?, system.settings());
    Ok(omegas
        .iter()
        .map(|&w| characteristics(&params, w, &settings))
        .collect::<Result<_, _>>()?)
}

/// One ω, from `--omega` or (SI) `--freq`.
fn one_omega(system: &System, omega: Option<f64>, freq: Option<f64>) -> Result<f64, Failure> {
    let list = system.omegas(
        &omega.into_iter().collect::<Vec<_>>(),
        &freq.into_iter().collect::<Vec<_>>(),
    )?;
    Ok(list[0])
}

/// A map of the axes `x` and `y` (in `--units`), its rows spread over every core.
#[allow(clippy::too_many_arguments)]
fn run_map(
    (x, x_min, x_max, x_points, x_log): (AxisArg, f64, f64, usize, bool),
    (y, y_min, y_max, y_points, y_log): (AxisArg, f64, f64, usize, bool),
    omega: Option<f64>,
    freq: Option<f64>,
    system: &System,
    format: Format,
) -> Result<String, Failure> {
    use rayon::prelude::*;
    let (units, m1) = (system.units, system.m1());
    let omega = match (omega, freq) {
        (None, None) => 1.0,
        (w, f) => one_omega(system, w, f)?,
    };
    let (params, settings) = (system.params()?, system.settings());
    let (x, y) = (
        GivenAxis(x, x_min, x_max, x_points, x_log),
        GivenAxis(y, y_min, y_max, y_points, y_log),
    );
    // The coordinates as given (SI where asked: the same spacing over the given range, so no
    // round trip through the conversion blurs them); the cells on the engine's paper grid.
    let (spec, xs, ys) = if units == Units::Si {
        let given = DriveMapSpec {
            x: x.drive()?,
            y: y.drive()?,
        };
        let spec = given.to_paper(&params, omega, m1)?;
        (spec, given.x.values(), given.y.values())
    } else {
        let spec = MapSpec {
            x: x.paper()?,
            y: y.paper()?,
        };
        spec.validate(&params, omega)?;
        (spec, spec.x.values(), spec.y.values())
    };
    let rows: Vec<vibromotor::Sweep> = (0..spec.y.points)
        .into_par_iter()
        .map(|j| map_row(&params, omega, &spec, &settings, j))
        .collect::<Result<_, _>>()?;
    let mut map = Map {
        x: spec.x.values(),
        y: spec.y.values(),
        ..Map::default()
    };
    for row in &rows {
        map.push_row(row);
    }
    let nx = map.x.len();
    let cell_omega = |k: usize| {
        let (_, w) = spec.x.axis.apply(&params, omega, map.x[k % nx]);
        spec.y.axis.apply(&params, w, map.y[k / nx]).1
    };
    Ok(output::map(
        &map,
        (x.0.name(), y.0.name()),
        (&xs, &ys),
        units,
        m1,
        &cell_omega,
        format,
    ))
}

fn run(cli: Cli) -> Result<String, Failure> {
    match cli.command {
        Command::Figures(args) => Ok(figures::run(&args)?),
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
            freq,
            system,
            format,
        } => {
            system.check_units()?;
            run_map(
                (x, x_min, x_max, x_points, x_log),
                (y, y_min, y_max, y_points, y_log),
                omega,
                freq,
                &system,
                format,
            )
        }
        Command::Characteristics {
            omega,
            freq,
            system,
            format,
        } => {
            system.check_units()?;
            let omegas = system.omegas(&omega, &freq)?;
            let list = records(&system, &omegas)?;
            Ok(output::records(&list, system.units, system.m1(), format))
        }
        Command::Sweep {
            omega_min,
            omega_max,
            freq_min,
            freq_max,
            points,
            log,
            system,
            format,
        } => {
            system.check_units()?;
            let scale = match system.units {
                Units::Paper if freq_min.is_some() || freq_max.is_some() => {
                    return Err(Failure::Usage("--freq-min and --freq-max are SI flags: add --units si, or give --omega-min and --omega-max".into()));
                }
                Units::Si if omega_min.is_some() || omega_max.is_some() => {
                    return Err(Failure::Usage("--omega-min and --omega-max are paper-units flags: with --units si give --freq-min and --freq-max in Hz".into()));
                }
                Units::Paper => 1.0,
                Units::Si => 2.0 * std::f64::consts::PI,
            };
            let (lo, hi) = match system.units {
                Units::Paper => (omega_min, omega_max),
                Units::Si => (freq_min, freq_max),
            };
            let (Some(lo), Some(hi)) = (lo, hi) else {
                let which = if system.units == Units::Si {
                    "--freq-min and --freq-max (Hz)"
                } else {
                    "--omega-min and --omega-max"
                };
                return Err(Failure::Usage(format!("give the range: {which}")));
            };
            let grid = Grid {
                omega_min: lo * scale,
                omega_max: hi * scale,
                points,
                log,
            };
            let list = records(&system, &grid.omegas()?)?;
            Ok(output::records(&list, system.units, system.m1(), format))
        }
        Command::History {
            omega,
            freq,
            t_end,
            max_samples,
            system,
            format,
        } => {
            system.check_units()?;
            let w = one_omega(&system, omega, freq)?;
            let h = history(&system.params()?, w, &system.settings(), t_end, max_samples)?;
            Ok(output::history(&h, format))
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
            // One line naming the offending argument, without clap's usage footer; where
            // clap lists the arguments on the lines after (a missing required argument), they
            // are joined to it.
            let text = e.render().to_string();
            let mut lines = text.lines();
            let mut first = lines.next().unwrap_or("invalid arguments").to_string();
            if first.ends_with(':') {
                let named: Vec<&str> = lines
                    .take_while(|l| !l.trim().is_empty())
                    .map(str::trim)
                    .collect();
                first = format!("{first} {}", named.join(", "));
            }
            eprintln!("vibromotor: {}", first.trim_start_matches("error: "));
            return USAGE;
        }
    };
    match run(cli) {
        Ok(text) => write_out(&text),
        Err(e) => {
            eprintln!("vibromotor: {e}");
            USAGE
        }
    }
}

/// Writes the command's output. A reader that closes the pipe early (`vibromotor sweep … | head`)
/// has all it wanted, so a broken pipe ends the run quietly with success, as Unix tools do;
/// `println!` would panic there instead. Any other write error is reported.
fn write_out(text: &str) -> i32 {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|()| out.flush()) {
        Ok(()) => 0,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => 0,
        Err(e) => {
            eprintln!("vibromotor: cannot write the output: {e}");
            1
        }
    }
}
