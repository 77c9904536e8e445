//! The command-line interface: records with the promised fields, one-line errors, exit code 2.
#![cfg(not(target_arch = "wasm32"))] // Native only: uses threads, processes or proptest.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_vibromotor"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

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
