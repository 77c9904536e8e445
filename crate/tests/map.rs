//! Design maps: every cell equals a lone steady-state computation at its parameters (the
//! continuation along a row only speeds it), any two parameters can be the axes, and a bad
//! grid is refused naming what is wrong. The CLI's map: shape, columns, errors.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

mod common;
use common::run_cli as cli;

use vibromotor::known::paper;
use vibromotor::{characteristics, map, Axis, Error, MapAxis, MapSpec, Method, Settings};

fn axis(axis: Axis, min: f64, max: f64, points: usize, log: bool) -> MapAxis {
    MapAxis {
        axis,
        min,
        max,
        points,
        log,
    }
}

#[test]
fn every_cell_equals_a_lone_call_to_1e_9() {
    let exact = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    let specs = [
        MapSpec {
            x: axis(Axis::Omega, 0.1, 3.0, 9, false),
            y: axis(Axis::Mu, 0.2, 10.0, 5, true),
        },
        MapSpec {
            x: axis(Axis::H, 0.02, 1.0, 6, true),
            y: axis(Axis::Lambda, 10.0, 1e5, 4, true),
        },
        MapSpec {
            x: axis(Axis::F2, -0.004, 0.004, 5, false),
            y: axis(Axis::N1, 0.5, 2.0, 3, false),
        },
    ];
    for spec in specs {
        let m = map(&paper(), 1.3, &spec, &exact).unwrap();
        assert_eq!(
            (m.x.len(), m.y.len(), m.eta.len()),
            (spec.x.points, spec.y.points, spec.cells())
        );
        for (j, &y) in m.y.iter().enumerate() {
            for (i, &x) in m.x.iter().enumerate() {
                let (p, w) = spec.x.axis.apply(&paper(), 1.3, x);
                let (p, w) = spec.y.axis.apply(&p, w, y);
                let lone = characteristics(&p, w, &exact).unwrap();
                let k = j * m.x.len() + i;
                assert!(m.converged[k]);
                for (what, a, b) in [
                    ("v̄2", m.mean_v2[k], lone.mean_v2),
                    ("A_v", m.a_v[k], lone.a_v),
                    ("η", m.eta[k], lone.eta),
                ] {
                    assert!(
                        (a - b).abs() <= 1e-9 * b.abs(),
                        "{spec:?} cell ({i}, {j}): {what} {a} in the map, {b} alone"
                    );
                }
            }
        }
    }
}

#[test]
fn continuation_makes_a_map_cheaper_than_cold_starts() {
    let exact = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    let spec = MapSpec {
        x: axis(Axis::Omega, 0.1, 3.0, 40, false),
        y: axis(Axis::Mu, 0.5, 5.0, 3, true),
    };
    let m = map(&paper(), 1.0, &spec, &exact).unwrap();
    let mut cold = 0;
    for &y in &m.y {
        for &x in &m.x {
            let (p, w) = spec.y.axis.apply(&paper(), x, y);
            cold += characteristics(&p, w, &exact).unwrap().periods;
        }
    }
    // Newton from a neighbour's orbit needs three to five periods (measure, jump, confirm at
    // rounding), from the initial conditions five or six.
    let warm: u32 = m.periods.iter().sum();
    assert!(
        warm * 4 < cold * 3,
        "{warm} periods in the map, {cold} cold"
    );
}

#[test]
fn a_bad_grid_is_refused_naming_what_is_wrong() {
    let s = Settings::default();
    let good = axis(Axis::Omega, 0.1, 3.0, 10, false);
    let cases: [(MapSpec, &str); 6] = [
        (MapSpec { x: good, y: good }, "two different parameters"),
        (
            MapSpec {
                x: axis(Axis::H, 0.1, 1.0, 5, false),
                y: axis(Axis::H1, 0.1, 1.0, 5, false),
            },
            "two different parameters",
        ),
        (
            MapSpec {
                x: axis(Axis::Omega, 3.0, 0.1, 10, false),
                y: axis(Axis::Mu, 1.0, 2.0, 5, false),
            },
            "smaller value to a larger",
        ),
        (
            MapSpec {
                x: good,
                y: axis(Axis::F2, -0.01, 0.01, 5, true),
            },
            "logarithmic y axis must stay above 0",
        ),
        (
            MapSpec {
                x: axis(Axis::Omega, 0.1, 3.0, 401, false),
                y: axis(Axis::Mu, 1.0, 2.0, 5, false),
            },
            "x-points must be at most 400",
        ),
        (
            MapSpec {
                x: good,
                y: axis(Axis::Mu, -1.0, 2.0, 5, false),
            },
            "mu must be > 0",
        ),
    ];
    for (spec, words) in cases {
        let e = map(&paper(), 1.0, &spec, &s).unwrap_err();
        assert!(e.to_string().contains(words), "{spec:?}: {e}");
    }
    assert!(matches!(
        map(&paper(), 1.0, &MapSpec { x: axis(Axis::Omega, 0.1, 0.1, 1, false), y: axis(Axis::Mu, 2.0, 2.0, 1, false) }, &s),
        Ok(m) if m.eta.len() == 1
    ));
    let _ = Error::SameAxis { x: "mu", y: "mu" };
}

#[test]
fn the_cli_map_has_its_axes_as_columns_and_one_row_per_cell() {
    let (code, out, err) = cli(&[
        "map",
        "--x",
        "omega",
        "--x-min",
        "0.5",
        "--x-max",
        "3",
        "--x-points",
        "6",
        "--y",
        "mu",
        "--y-min",
        "0.5",
        "--y-max",
        "4",
        "--y-points",
        "4",
        "--y-log",
        "--method",
        "exact",
    ]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "omega,mu,mean_v2,a_n,a_v,eta,energy_residual,periods,converged"
    );
    assert_eq!(lines.len(), 1 + 24);
    // Row-major: the second line is the first cell, ω = 0.5 and μ = 0.5; the last ω = 3, μ = 4.
    let cell = |line: &str| -> Vec<f64> {
        line.split(',')
            .take(2)
            .map(|v| v.parse().unwrap())
            .collect()
    };
    assert_eq!(cell(lines[1]), vec![0.5, 0.5]);
    let last = cell(lines[24]);
    assert!(
        last[0] == 3.0 && (last[1] - 4.0).abs() < 1e-12,
        "{}",
        lines[24]
    );
    let eta: f64 = lines[1].split(',').nth(5).unwrap().parse().unwrap();
    let p = vibromotor::Params { mu: 0.5, ..paper() };
    let lone = characteristics(
        &p,
        0.5,
        &Settings {
            method: Method::Exact,
            ..Settings::default()
        },
    )
    .unwrap();
    assert!((eta - lone.eta).abs() <= 1e-9 * lone.eta.abs());
    let (code, out, _) = cli(&[
        "map",
        "--x",
        "h",
        "--x-min",
        "0.05",
        "--x-max",
        "0.5",
        "--x-points",
        "2",
        "--y",
        "lambda",
        "--y-min",
        "10",
        "--y-max",
        "1000",
        "--y-points",
        "2",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let doc: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(doc["map"]["eta"].as_array().unwrap().len(), 4);
}

#[test]
fn the_cli_map_refuses_bad_axes_in_one_line_with_exit_code_2() {
    for (args, words) in [
        (
            vec![
                "--x", "muu", "--x-min", "1", "--x-max", "2", "--y", "mu", "--y-min", "1",
                "--y-max", "2",
            ],
            "muu",
        ),
        (
            vec![
                "--x", "mu", "--x-min", "1", "--x-max", "2", "--y", "mu", "--y-min", "1",
                "--y-max", "2",
            ],
            "different",
        ),
        (
            vec![
                "--x", "omega", "--x-min", "2", "--x-max", "1", "--y", "mu", "--y-min", "1",
                "--y-max", "2",
            ],
            "smaller",
        ),
        (
            vec![
                "--x",
                "omega",
                "--x-min",
                "1",
                "--x-max",
                "2",
                "--x-points",
                "1000",
                "--y",
                "mu",
                "--y-min",
                "1",
                "--y-max",
                "2",
            ],
            "at most 400",
        ),
    ] {
        let mut all = vec!["map"];
        all.extend(args);
        let (code, out, err) = cli(&all);
        assert_eq!(code, 2, "{all:?}: {err}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(words), "{all:?}: {err}");
    }
}
