//! The command-line interface: records with the promised fields, one-line errors, exit code 2.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

mod common;
use common::run_cli as run;

#[test]
fn characteristics_json_has_the_promised_fields_and_matches_the_library() {
    let (code, out, _) = run(&[
        "characteristics",
        "--omega",
        "0.1,0.5,3",
        "--format",
        "json",
    ]);
    assert_eq!(code, 0);
    let records: serde_json::Value = serde_json::from_str(&out).unwrap();
    let records = records.as_array().unwrap();
    assert_eq!(records.len(), 3);
    for field in [
        "omega",
        "mean_v2",
        "a_n",
        "a_v",
        "eta",
        "periods",
        "steps",
        "converged",
        "energy_residual",
    ] {
        assert!(records[0].get(field).is_some(), "missing {field}");
    }
    let lib = vibromotor::characteristics(&vibromotor::Params::default(), 0.5, &Default::default())
        .unwrap();
    assert_eq!(records[1]["eta"].as_f64().unwrap(), lib.eta);
}

#[test]
fn csv_outputs_have_headers_and_rows() {
    let (code, out, _) = run(&[
        "sweep",
        "--omega-min",
        "0.5",
        "--omega-max",
        "2",
        "--points",
        "4",
    ]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "omega,mean_v2,a_n,a_v,eta,periods,steps,converged,energy_residual,dt_exceeds_chatter_bound"
    );
    assert_eq!(lines.len(), 5);
    let (code, out, _) = run(&[
        "history", "--omega", "3", "--t-end", "2", "--model", "clutch",
    ]);
    assert_eq!(code, 0);
    assert!(out.starts_with("t,u1,u2,v1,v2,v1_minus_v2,engaged\n0.0,0.0,0.0,0.05,0.15,"));
}

#[test]
fn invalid_arguments_give_one_line_naming_the_parameter_and_exit_2() {
    for (args, name) in [
        (vec!["characteristics", "--omega", "-1"], "omega"),
        (vec!["characteristics", "--omega", "1", "--mu", "0"], "mu"),
        (
            vec!["characteristics", "--omega", "1", "--lambda", "x"],
            "--lambda",
        ),
        (
            vec!["sweep", "--omega-min", "3", "--omega-max", "1"],
            "omega",
        ),
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(name), "{err}");
    }
}

#[test]
fn a_dt_over_the_chatter_bound_is_flagged_and_warned_about() {
    let (code, out, err) = run(&[
        "characteristics",
        "--omega",
        "1",
        "--dt",
        "0.05",
        "--format",
        "csv",
    ]);
    assert_eq!(code, 0);
    assert!(out.lines().nth(1).unwrap().ends_with(",true"), "{out}");
    assert!(err.contains("chatter bound"), "{err}");
    let (_, out, err) = run(&["characteristics", "--omega", "1", "--format", "csv"]);
    assert!(out.lines().nth(1).unwrap().ends_with(",false"));
    assert!(err.is_empty(), "{err}");
}

const DRIVE: [&str; 17] = [
    "--units",
    "si",
    "--m1",
    "0.05",
    "--m2",
    "0.2",
    "--k",
    "4935",
    "--c1",
    "1.57",
    "--c2",
    "2",
    "--clambda",
    "1570",
    "--F0",
    "5",
    "--F2=-0.05",
];

#[test]
fn si_characteristics_are_the_engines_at_the_converted_parameters() {
    let mut args = vec![
        "characteristics",
        "--freq",
        "20,50",
        "--method",
        "exact",
        "--format",
        "csv",
    ];
    args.extend(DRIVE);
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(
        lines[0],
        "freq_hz,speed_m_s,useful_work_j,power_w,input_power_w,eta,periods,steps,converged,energy_residual"
    );
    let drive = vibromotor::Drive {
        m1: 0.05,
        m2: 0.2,
        k: 4935.0,
        c1: 1.57,
        c2: 2.0,
        c_lambda: 1570.0,
        f0: 5.0,
        f2: -0.05,
        initial: vibromotor::Initial::default(),
    };
    let s = vibromotor::Settings {
        method: vibromotor::Method::Exact,
        ..Default::default()
    };
    for (line, f) in lines[1..].iter().zip([20.0, 50.0]) {
        let v: Vec<f64> = line
            .split(',')
            .take(6)
            .map(|x| x.parse().unwrap())
            .collect();
        let w = vibromotor::omega_of(f).unwrap();
        let c = vibromotor::characteristics(&drive.params().unwrap(), w, &s).unwrap();
        assert_eq!(v[0], f);
        assert_eq!(v[1], c.mean_v2);
        assert!((v[3] - 0.05 * c.a_n * f).abs() <= 1e-15 * v[3].abs());
        assert!((v[4] - 0.05 * c.a_v * f).abs() <= 1e-15 * v[4].abs());
        assert_eq!(v[5], c.eta);
    }
}

#[test]
fn mixing_the_two_systems_of_units_is_refused_in_one_line() {
    for args in [
        vec![
            "characteristics",
            "--units",
            "si",
            "--mu",
            "2",
            "--freq",
            "3",
        ],
        vec!["characteristics", "--m1", "1", "--omega", "3"],
        vec!["characteristics", "--units", "si", "--omega", "3"],
        vec!["sweep", "--freq-min", "1", "--freq-max", "2"],
        vec![
            "map", "--units", "si", "--x", "mu", "--x-min", "1", "--x-max", "2", "--y", "freq",
            "--y-min", "1", "--y-max", "2",
        ],
        vec![
            "map", "--x", "freq", "--x-min", "1", "--x-max", "2", "--y", "mu", "--y-min", "1",
            "--y-max", "2",
        ],
        vec![
            "characteristics",
            "--units",
            "si",
            "--m1",
            "-1",
            "--freq",
            "3",
        ],
        vec!["characteristics", "--units", "si", "--freq", "0"],
    ] {
        let (code, out, err) = run(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    }
    let (_, _, err) = run(&[
        "characteristics",
        "--units",
        "si",
        "--m1",
        "-1",
        "--freq",
        "3",
    ]);
    assert!(err.contains("m1 must be > 0 kg, got -1"), "{err}");
    let (_, _, err) = run(&[
        "characteristics",
        "--units",
        "si",
        "--mu",
        "2",
        "--freq",
        "3",
    ]);
    assert!(err.contains("--mu") && err.contains("--m2"), "{err}");
}

#[test]
fn si_sweeps_and_maps_run_in_hertz_and_si_axes() {
    let mut sweep = vec![
        "sweep",
        "--freq-min",
        "10",
        "--freq-max",
        "100",
        "--points",
        "3",
        "--method",
        "exact",
    ];
    sweep.extend(DRIVE);
    let (code, out, err) = run(&sweep);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[0].starts_with("freq_hz,speed_m_s"));
    assert!(
        lines[1].starts_with("10.0,") && lines[3].starts_with("100.0,"),
        "{out}"
    );
    let mut map = vec![
        "map",
        "--x",
        "freq",
        "--x-min",
        "10",
        "--x-max",
        "100",
        "--x-points",
        "3",
        "--y",
        "k",
        "--y-min",
        "1000",
        "--y-max",
        "10000",
        "--y-points",
        "2",
        "--y-log",
        "--method",
        "exact",
    ];
    map.extend(DRIVE);
    let (code, out, err) = run(&map);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "freq,k,speed_m_s,useful_work_j,power_w,input_power_w,eta,energy_residual,periods,converged");
    assert_eq!(lines.len(), 7);
    assert!(lines[6].starts_with("100.0,10000.0,"), "{}", lines[6]);
    // A linear k axis would not map onto an evenly spaced n1 axis: refused, with the remedy.
    let linear: Vec<&str> = map.iter().copied().filter(|a| *a != "--y-log").collect();
    let (code, _, err) = run(&linear);
    assert_eq!(code, 2);
    assert!(err.contains("logarithmic"), "{err}");
}

#[test]
fn a_reader_that_closes_the_pipe_early_ends_the_run_quietly() {
    use std::process::{Command, Stdio};
    // Far more output than a pipe buffers, and the reading end closed before any of it is
    // written: the write fails with a broken pipe, which must not be a panic.
    let mut child = Command::new(env!("CARGO_BIN_EXE_vibromotor"))
        .args([
            "history", "--omega", "1", "--t-end", "2000", "--format", "csv",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked"), "stderr: {stderr}");
    assert_eq!(out.status.code(), Some(0), "stderr: {stderr}");
}
