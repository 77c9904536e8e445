//! Criterion benchmarks of the engine at the paper's parameters, through the public API only:
//! the step loop (steps/s over a fixed number of periods, the paper's way), one steady-state
//! computation, and SWEEP-120 (ω = 0.1 … 3 in 120 points). Every throughput is the engine's
//! own step count, substeps of split steps included, the count the step budget bounds; the
//! exact integrator's, in steady states per second.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;
use vibromotor::known::paper;
use vibromotor::{characteristics, sweep, Grid, Method, Settings};

/// About this many steps per measurement of the step loop.
const STEPS: u64 = 1_000_000;

fn step_loop(c: &mut Criterion) {
    let p = paper();
    let mut group = c.benchmark_group("newmark");
    for omega in [0.1, 3.0] {
        let dt = 0.005;
        let per_period = (2.0 * std::f64::consts::PI / omega / dt).ceil() as u64;
        // A fixed number of whole periods, no steady-state detection: nearly all the time is
        // spent in the step loop.
        let settings = Settings {
            dt: Some(dt),
            periods: Some(STEPS.div_ceil(per_period) as u32),
            accelerate: false,
            ..Settings::default()
        };
        let steps = characteristics(&p, omega, &settings).unwrap().steps;
        group.throughput(Throughput::Elements(steps));
        group.bench_with_input(BenchmarkId::new("steps", omega), &omega, |b, &w| {
            b.iter(|| black_box(characteristics(&p, w, &settings).unwrap()))
        });
    }
    group.finish();
}

fn steady_state(c: &mut Criterion) {
    let p = paper();
    let settings = Settings::default();
    let mut group = c.benchmark_group("characteristics");
    for omega in [0.1, 1.0, 3.0] {
        let steps = characteristics(&p, omega, &settings).unwrap().steps;
        group.throughput(Throughput::Elements(steps));
        group.bench_with_input(BenchmarkId::new("steady", omega), &omega, |b, &w| {
            b.iter(|| black_box(characteristics(&p, w, &settings).unwrap()))
        });
    }
    group.finish();
}

fn sweep_120(c: &mut Criterion) {
    let p = paper();
    let settings = Settings::default();
    let grid = Grid {
        omega_min: 0.1,
        omega_max: 3.0,
        points: 120,
        log: false,
    };
    let steps = sweep(&p, &grid, &settings).unwrap().steps;
    let mut group = c.benchmark_group("sweep");
    group.throughput(Throughput::Elements(steps));
    group.sample_size(20);
    group.bench_function("SWEEP-120", |b| {
        b.iter(|| black_box(sweep(&p, &grid, &settings).unwrap()))
    });
    group.finish();
    println!("SWEEP-120: {steps} Newmark steps in all");
}

/// The exact integrator: steady states per second over SWEEP-120's grid, each solved from the
/// initial conditions (cold) and, as a sweep can, from the previous ω's orbit (warm).
fn exact_steady_states(c: &mut Criterion) {
    let p = paper();
    let grid = Grid {
        omega_min: 0.1,
        omega_max: 3.0,
        points: 120,
        log: false,
    };
    let mut group = c.benchmark_group("exact");
    group.throughput(Throughput::Elements(grid.points as u64));
    group.sample_size(20);
    for warm_start in [false, true] {
        let settings = Settings {
            method: Method::Exact,
            warm_start,
            ..Settings::default()
        };
        let name = if warm_start {
            "steady-states-warm"
        } else {
            "steady-states-cold"
        };
        group.bench_function(name, |b| {
            b.iter(|| black_box(sweep(&p, &grid, &settings).unwrap()))
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    step_loop,
    steady_state,
    sweep_120,
    exact_steady_states
);
criterion_main!(benches);
