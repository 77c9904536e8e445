//! SWEEP-120 with the exact method, once, for instruction counts under callgrind:
//! `cargo build --release --example exact_sweep`, then
//! `valgrind --tool=callgrind target/release/examples/exact_sweep [warm] [repeats] [dump]`.
//! It prints the periods and switches the sweep took, so that a change in cost can be told
//! from a change in work.

use vibromotor::known::paper;
use vibromotor::{sweep, Grid, Method, Settings};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let warm_start = args.iter().any(|a| a == "warm");
    let repeats: usize = args
        .iter()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(1);
    let grid = Grid {
        omega_min: 0.1,
        omega_max: 3.0,
        points: 120,
        log: false,
    };
    let settings = Settings {
        method: Method::Exact,
        warm_start,
        ..Settings::default()
    };
    let mut periods = 0u64;
    let mut steps = 0u64;
    let mut mean = 0.0;
    for _ in 0..repeats {
        let s = sweep(&paper(), &grid, &settings).expect("the paper's sweep runs");
        periods += s.periods.iter().map(|&p| u64::from(p)).sum::<u64>();
        steps += s.steps;
        mean += s.mean_v2.iter().sum::<f64>();
        if args.iter().any(|a| a == "dump") {
            // Every point in full, to compare two builds' answers.
            for i in 0..s.omega.len() {
                println!(
                    "{:e} {:e} {:e} {:e}",
                    s.omega[i], s.mean_v2[i], s.a_v[i], s.eta[i]
                );
            }
        }
    }
    println!(
        "{} steady states ({}): {periods} periods, {steps} evaluations, Σ mean v2 {mean:.17e}",
        repeats * grid.points,
        if warm_start { "warm" } else { "cold" },
    );
}
