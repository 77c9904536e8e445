//! Criterion benchmarks of the engine at the paper's parameters: the raw step loop (steps/s),
//! one steady-state computation, and SWEEP-120 (ω = 0.1 … 3 in 120 points).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;
use vibromotor::integrals::Integrals;
use vibromotor::known::paper;
use vibromotor::newmark::Stepper;
use vibromotor::{characteristics, sweep, Grid, Settings};

const STEPS: u64 = 1_000_000;

fn step_loop(c: &mut Criterion) {
    let p = paper();
    let mut group = c.benchmark_group("newmark");
    group.throughput(Throughput::Elements(STEPS));
    for omega in [0.1, 3.0] {
        let stepper = Stepper::new(&p, omega, 0.005);
        group.bench_with_input(BenchmarkId::new("steps", omega), &omega, |b, _| {
            b.iter(|| {
                let i = p.initial;
                let mut s = stepper.start(0.0, i.u1, i.u2, i.v1, i.v2);
                let mut sums = Integrals::default();
                stepper.advance::<true>(&mut s, STEPS, &mut sums, |_| {});
                black_box((s, sums))
            })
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

criterion_group!(benches, step_loop, steady_state, sweep_120);
criterion_main!(benches);
