//! `vibromotor figures --out DIR`: the paper's Fig. 1–6 as SVG files for handouts, computed by
//! the engine and drawn by the page's own chart code through plotters' SVG backend; with
//! parameters given, the same figures for those.
//!
//! What each figure shows, read off the paper's captions and text, and what was chosen where
//! they say nothing:
//!
//! - **Fig. 1 and Fig. 2** are the time histories at ω = 0.1 and ω = 3, five panels each as in
//!   the paper: a) u1, b) u2, c) du1/dt, d) du2/dt, e) du1/dt − du2/dt, the coupling's engaged
//!   intervals shaded as on the page. The paper gives the initial conditions (14) for them, so
//!   they start at t = 0; it does not say for how long. They show a whole number of periods, so
//!   that the last one is a full steady period: enough for mass 1's free oscillation, which
//!   decays as e^(−h1·t/2), to fall to e^−3 ≈ 5 % (three decay times 2/h1), and at least five
//!   periods, so that the steady repetition shows; but at most 20, the page's default, beyond
//!   which the periods crowd a page's width. At the paper's values: 5 periods at ω = 0.1 (t ≤
//!   314), 20 at ω = 3 (t ≤ 42). `--history-periods N` chooses N instead.
//! - **Fig. 3–6** are the characteristics (8), (10), (11) and (12) against ω: the mean du2/dt,
//!   A_n, A_v and η, one curve each. The paper plots one curve per figure, at the parameters
//!   (13), and gives no ω range; the page's default range is taken, ω from 0.05 to 5 (which
//!   holds both histories' ω and the resonance at n1 = 1) at 120 points spaced evenly on a
//!   logarithmic axis, as the page draws them (`--omega-min`, `--omega-max`, `--points`,
//!   `--linear`). The characteristics are those of the steady period at each ω.
//!
//! The curves and histories are computed by the exact integrator by default (the page's
//! default: no time step, no chatter bound); `--method newmark` gives the
//! paper's own method. Every figure's header says the parameters and numerics it was drawn
//! with, so a handout stands on its own.

use std::path::{Path, PathBuf};

use clap::Args;
use vibromotor::charts::curve::{self as curve_chart, Curve, Kind};
use vibromotor::charts::figure::{self, Header};
use vibromotor::charts::history::{Series, TimeChart, QUANTITIES};
use vibromotor::charts::{svg, ChartError};
use vibromotor::{history, sweep_omegas, Grid, History, Method, Model, Params, Settings, Sweep};

use super::system::{Refusal, System, Units};

/// The ω of the paper's Fig. 1 and Fig. 2.
const HISTORY_OMEGAS: [f64; 2] = [0.1, 3.0];
/// A page of time histories, in SVG pixels (about A4's proportions).
const HISTORY_PAGE: (u32, u32) = (900, 1270);
/// A page of one curve.
const CURVE_PAGE: (u32, u32) = (900, 600);
/// Samples of a history: about two per pixel of a panel's plotting area.
const HISTORY_SAMPLES: usize = 1600;
/// The fewest and most periods a time history shows when chosen automatically.
const HISTORY_PERIODS: (f64, f64) = (5.0, 20.0);

/// The arguments of `figures`.
#[derive(Args)]
pub struct Figures {
    /// The folder to write fig1.svg … fig6.svg into (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// The lowest ω of Fig. 3–6.
    #[arg(long, default_value_t = 0.05, allow_negative_numbers = true)]
    omega_min: f64,
    /// The highest ω of Fig. 3–6.
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    omega_max: f64,
    /// The number of ω points of Fig. 3–6.
    #[arg(long, default_value_t = 120)]
    points: usize,
    /// Space the ω of Fig. 3–6 evenly on a linear axis (default: logarithmic, as the page).
    #[arg(long)]
    linear: bool,
    /// Periods shown in Fig. 1–2 (default: enough for the transient to die out, 5 to 20).
    #[arg(long)]
    history_periods: Option<u32>,
    #[command(flatten)]
    system: System,
}

/// The periods of a time history at ω (see the module comment).
fn periods_shown(params: &Params, omega: f64) -> u32 {
    let period = 2.0 * std::f64::consts::PI / omega;
    let transient = 3.0 * 2.0 / params.h1;
    let (fewest, most) = HISTORY_PERIODS;
    // With h1 = 0 the transient never dies: the most periods.
    (transient / period).ceil().clamp(fewest, most) as u32
}

/// The lines of a header that say the parameters and the numerics.
fn details(params: &Params, settings: &Settings, numerics: String) -> Vec<String> {
    let p = params;
    let i = &p.initial;
    let defaults = Params::default();
    let paper = Params {
        initial: defaults.initial,
        ..*p
    } == defaults;
    let mut lines = vec![
        format!(
            "μ = {}, h1 = {}, h2 = {}, n1 = {}, a = {}, f2 = {}, λ = {}{}",
            p.mu,
            p.h1,
            p.h2,
            p.n1,
            p.a,
            p.f2,
            p.lambda,
            if paper { " (the paper's (13))" } else { "" }
        ),
        format!(
            "u1(0) = {}, u2(0) = {}, du1/dt(0) = {}, du2/dt(0) = {}{}",
            i.u1,
            i.u2,
            i.v1,
            i.v2,
            if *i == defaults.initial { " (14)" } else { "" }
        ),
    ];
    let method = match (settings.method, settings.dt) {
        (Method::Exact, _) => "exact integrator (closed form, no time step)".to_string(),
        (Method::Newmark, Some(dt)) => format!("Newmark's average acceleration, dt ≤ {dt}"),
        (Method::Newmark, None) => "Newmark's average acceleration, automatic dt".to_string(),
    };
    let model = match settings.model {
        Model::Penalty => "penalty coupling",
        Model::Clutch => "ideal clutch (λ → ∞)",
    };
    lines.push(format!("{method}, {model}; {numerics}"));
    lines
}

/// Fig. 1 or Fig. 2 (`number`) at ω, as an SVG document.
fn history_figure(
    number: usize,
    omega: f64,
    h: &History,
    periods: u32,
    params: &Params,
    settings: &Settings,
) -> Result<String, ChartError> {
    let w: Vec<f64> = h.v1.iter().zip(&h.v2).map(|(a, b)| a - b).collect();
    let series: [&[f64]; 5] = [&h.u1, &h.u2, &h.v1, &h.v2, &w];
    let t_end = h.t.last().copied().unwrap_or(0.0);
    let titles: Vec<String> = QUANTITIES
        .iter()
        .zip('a'..)
        .map(|((title, _), letter)| format!("{letter}) {title}"))
        .collect();
    let panels: Vec<TimeChart> = series
        .iter()
        .zip(QUANTITIES.iter().zip(&titles))
        .map(|(y, ((_, y_desc), title))| TimeChart {
            title,
            y_desc,
            x_desc: "t",
            primary: Series { t: &h.t, y },
            engaged: &h.engaged,
            overlay: None,
            window: (0.0, t_end),
        })
        .collect();
    let caption = format!(
        "Fig. {number}. When ω = {omega}: a) u1, b) u2, c) du1/dt, d) du2/dt, e) du1/dt − du2/dt"
    );
    let short = format!("Fig. {number}. Time histories at ω = {omega}");
    let numerics = format!(
        "t from 0 to {} ({periods} periods of 2π/ω); shaded: coupling engaged",
        vibromotor::charts::value(t_end)
    );
    let lines = details(params, settings, numerics);
    let head = Header {
        caption: &[&caption, &short],
        details: &lines,
    };
    svg::document(HISTORY_PAGE, |root, theme| {
        figure::time_histories(root, theme, &head, &panels)
    })
}

/// Fig. 3–6: one characteristic of the sweep against ω, as an SVG document.
fn curve_figure(
    kind: Kind,
    sweep: &Sweep,
    grid: &Grid,
    params: &Params,
    settings: &Settings,
) -> Result<String, ChartError> {
    let (number, caption, values) = match kind {
        Kind::MeanV2 => (3, "Averaged du2/dt as a function of ω", &sweep.mean_v2),
        Kind::An => (4, "A_n as a function of ω", &sweep.a_n),
        Kind::Av => (5, "A_v as a function of ω", &sweep.a_v),
        Kind::Eta => (6, "η as a function of ω", &sweep.eta),
    };
    let caption = format!("Fig. {number}. {caption}");
    let numerics = format!(
        "the steady period at {} ω from {} to {}, spaced {}",
        grid.points,
        grid.omega_min,
        grid.omega_max,
        if grid.log {
            "logarithmically"
        } else {
            "evenly"
        }
    );
    let lines = details(params, settings, numerics);
    let head = Header {
        caption: &[&caption],
        details: &lines,
    };
    let chart = Curve {
        kind,
        omegas: &sweep.omega,
        values,
        overlay: None,
        log_x: grid.log,
        marker: None,
        units: curve_chart::Units::Paper,
        target: curve_chart::Target::default(),
    };
    svg::document(CURVE_PAGE, |root, theme| {
        figure::characteristic(root, theme, &head, &chart)
    })
}

/// Computes and draws the six figures, then writes them into `--out`; returns the paths
/// written, one a line.
pub fn run(args: &Figures) -> Result<String, Refusal> {
    let system = &args.system;
    // The figures' axes are the paper's quantities (ω in rad/s, works per unit mass of m1).
    let paper_units = "figures are drawn in the paper's units, as in the paper: give its parameters (--mu --h1 --h2 --n1 --a --f2 --lambda)";
    if system.units == Units::Si {
        return Err(format!("{paper_units} instead of --units si"));
    }
    if let Some(flag) = system.si_flag() {
        return Err(format!("{paper_units}, not the SI flag --{flag}"));
    }
    let engine = |e: vibromotor::Error| e.to_string();
    let drawing = |e: ChartError| e.to_string();
    let params = system.params().map_err(engine)?;
    let settings = system.settings_or(Method::Exact);
    let grid = Grid {
        omega_min: args.omega_min,
        omega_max: args.omega_max,
        points: args.points,
        log: !args.linear,
    };
    let omegas = grid.omegas().map_err(engine)?;
    if args.points < 2 {
        return Err(format!(
            "--points must be at least 2 for a curve, got {}",
            args.points
        ));
    }
    if args.history_periods == Some(0) {
        return Err("--history-periods must be at least 1, got 0".into());
    }

    // Everything is computed and drawn before anything is written, so bad input leaves no
    // half set of files behind.
    let mut documents = Vec::with_capacity(6);
    for (k, &omega) in HISTORY_OMEGAS.iter().enumerate() {
        let periods = args
            .history_periods
            .unwrap_or_else(|| periods_shown(&params, omega));
        let t_end = f64::from(periods) * 2.0 * std::f64::consts::PI / omega;
        let h = history(&params, omega, &settings, t_end, HISTORY_SAMPLES).map_err(engine)?;
        // Newmark's step over the chatter bound makes the penalty coupling switch every step;
        // the figures are still drawn (they show it), with the warning the other commands give.
        if settings.method == Method::Newmark && h.dt > h.chatter_bound {
            eprintln!(
                "vibromotor: warning: at omega = {omega}, dt = {} exceeds the chatter bound 2/(lambda(1+1/mu)+h1+h2/mu) = {}; \
                 the coupling may chatter (omit --dt for an automatic step)",
                h.dt, h.chatter_bound
            );
        }
        let svg = history_figure(k + 1, omega, &h, periods, &params, &settings).map_err(drawing)?;
        documents.push((format!("fig{}.svg", k + 1), svg));
    }
    let sweep = sweep_omegas(&params, &omegas, &settings).map_err(engine)?;
    let unsteady = sweep.converged.iter().filter(|&&c| !c).count();
    if unsteady > 0 {
        eprintln!(
            "vibromotor: warning: {unsteady} of {} ω reached no steady state; their points are the last period integrated",
            sweep.converged.len()
        );
    }
    for kind in [Kind::MeanV2, Kind::An, Kind::Av, Kind::Eta] {
        let svg = curve_figure(kind, &sweep, &grid, &params, &settings).map_err(drawing)?;
        documents.push((format!("fig{}.svg", documents.len() + 1), svg));
    }
    write_all(&args.out, &documents)
}

/// Writes each (file name, text) into `dir`, created if missing; returns the paths written.
fn write_all(dir: &Path, documents: &[(String, String)]) -> Result<String, Refusal> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("cannot create the folder {}: {e}", dir.display()))?;
    let mut written = Vec::with_capacity(documents.len());
    for (name, text) in documents {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        written.push(path.display().to_string());
    }
    Ok(written.join("\n"))
}
