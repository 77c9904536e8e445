//! `vibromotor figures`: six well-formed SVG files whose texts say what they show and whose
//! curves are the engine's numbers; parameters change them; bad input is refused in one line.
#![cfg(not(target_arch = "wasm32"))] // Native only: runs the CLI as a process.

mod common;
use common::run_cli as run;

use std::path::{Path, PathBuf};

use vibromotor::{sweep_omegas, Grid, Method, Params, Settings, Sweep};

/// A fresh, empty folder for one test (removed first if a previous run left it).
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("figures-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The ω points the tests ask for: few, so the suite stays fast.
const POINTS: usize = 40;

/// Runs `figures` into `dir` with `extra` arguments; returns the six documents.
fn figures(dir: &Path, extra: &[&str]) -> Vec<String> {
    let points = POINTS.to_string();
    let mut args = vec![
        "figures",
        "--out",
        dir.to_str().unwrap(),
        "--points",
        &points,
    ];
    args.extend_from_slice(extra);
    let (code, out, err) = run(&args);
    assert_eq!(code, 0, "{err}");
    let written: Vec<&str> = out.lines().collect();
    let expected: Vec<String> = (1..=6)
        .map(|k| dir.join(format!("fig{k}.svg")).display().to_string())
        .collect();
    assert_eq!(written, expected, "the files written, one a line");
    expected
        .iter()
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

/// The value of attribute `name` in a tag's text.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let at = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    tag[at..].split('"').next()
}

/// Checks that `svg` is well-formed XML as far as SVG files need (every tag closed in order,
/// no stray `<` or `&` in text) with an `<svg>` root of a width and height; returns its tags.
fn parse(svg: &str) -> Vec<&str> {
    let mut tags = Vec::new();
    let mut open: Vec<&str> = Vec::new();
    let mut rest = svg.trim();
    assert!(
        rest.starts_with("<svg "),
        "not an <svg> root: {}",
        &rest[..40]
    );
    while let Some(start) = rest.find('<') {
        let text = &rest[..start];
        assert!(!text.contains('>'), "a stray > in {text:?}");
        for entity in text.split('&').skip(1) {
            let name = entity.split(';').next().unwrap();
            assert!(
                ["lt", "gt", "amp", "quot", "apos"].contains(&name),
                "an unknown entity &{name};"
            );
        }
        let end = rest[start..].find('>').expect("an unclosed tag") + start;
        let tag = &rest[start..=end];
        rest = &rest[end + 1..];
        if let Some(name) = tag.strip_prefix("</") {
            let name = name.trim_end_matches('>');
            assert_eq!(open.pop(), Some(name), "</{name}> closes another tag");
            continue;
        }
        let name = tag[1..]
            .split(|c: char| c.is_whitespace() || c == '>' || c == '/')
            .next()
            .unwrap();
        assert_eq!(
            tag.matches('"').count() % 2,
            0,
            "unbalanced quotes in {tag}"
        );
        if !tag.ends_with("/>") {
            open.push(name);
        }
        tags.push(tag);
    }
    assert!(open.is_empty(), "unclosed: {open:?}");
    assert!(rest.trim().is_empty(), "text after the root: {rest:?}");
    let root = tags[0];
    for size in ["width", "height"] {
        let v: f64 = attribute(root, size).unwrap().parse().unwrap();
        assert!(v > 100.0, "{size} = {v}");
    }
    tags
}

/// The texts of a document, unescaped.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()];
            body.trim()
                .replace("&apos;", "'")
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&")
        })
        .collect()
}

/// The points of the polylines drawn in `stroke` (the data's colour), in SVG units.
fn curves(tags: &[&str], stroke: &str) -> Vec<Vec<(f64, f64)>> {
    tags.iter()
        .filter(|t| t.starts_with("<polyline") && attribute(t, "stroke") == Some(stroke))
        .map(|t| {
            attribute(t, "points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect()
        })
        .collect()
}

/// The colour of the primary series (charts::PRIMARY) as plotters-svg writes it.
const PRIMARY: &str = "#1F61B4";

/// The engine's sweep behind Fig. 3–6 at `params`: the figures' defaults.
fn engine_sweep(params: &Params) -> Sweep {
    let grid = Grid {
        omega_min: 0.05,
        omega_max: 5.0,
        points: POINTS,
        log: true,
    };
    let settings = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    sweep_omegas(params, &grid.omegas().unwrap(), &settings).unwrap()
}

/// Checks that the one curve of a characteristic's figure is `values` at the sweep's ω: every
/// point drawn sits, to a unit's rounding, where the engine's value at the nearest ω maps to
/// (x logarithmic in ω, y linear between the curve's own extremes), and the curve's extremes
/// are drawn at the engine's extremes. Returns the ω where the curve is drawn highest and
/// where lowest.
fn check_curve(svg: &str, omegas: &[f64], values: &[f64]) -> (f64, f64) {
    let tags = parse(svg);
    let lines = curves(&tags, PRIMARY);
    assert_eq!(lines.len(), 1, "one curve");
    let line = &lines[0];
    assert!(line.len() > 10, "{} points drawn", line.len());
    let (x0, x1) = (line[0].0, line.last().unwrap().0);
    let (lo, hi) = (omegas[0].ln(), omegas.last().unwrap().ln());
    let x_of = |w: f64| x0 + (w.ln() - lo) / (hi - lo) * (x1 - x0);
    let (v_min, v_max) = values
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    let y_top = line.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    let y_bottom = line.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let y_of = |v: f64| y_bottom - (v - v_min) / (v_max - v_min) * (y_bottom - y_top);
    let nearest = |x: f64| {
        (0..omegas.len())
            .min_by(|&a, &b| {
                (x_of(omegas[a]) - x)
                    .abs()
                    .total_cmp(&(x_of(omegas[b]) - x).abs())
            })
            .unwrap()
    };
    for &(x, y) in line {
        let k = nearest(x);
        assert!(
            (x - x_of(omegas[k])).abs() <= 1.5,
            "x = {x} is no ω of the sweep"
        );
        assert!(
            (y - y_of(values[k])).abs() <= 2.0,
            "at ω = {}: drawn at y = {y}, the engine's value {} maps to {}",
            omegas[k],
            values[k],
            y_of(values[k])
        );
    }
    let highest = line.iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    let lowest = line.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    (omegas[nearest(highest.0)], omegas[nearest(lowest.0)])
}

/// The ω of the largest and of the smallest value.
fn arg_extremes(omegas: &[f64], values: &[f64]) -> (f64, f64) {
    let by = |f: fn(&f64, &f64) -> std::cmp::Ordering| {
        omegas[(0..values.len())
            .max_by(|&a, &b| f(&values[a], &values[b]))
            .unwrap()]
    };
    (by(|a, b| a.total_cmp(b)), by(|a, b| b.total_cmp(a)))
}

#[test]
fn six_well_formed_figures_that_say_what_they_show_and_draw_the_engines_numbers() {
    let dir = scratch("paper").join("handouts/nested");
    let docs = figures(&dir, &[]);
    for (k, svg) in docs.iter().enumerate() {
        let tags = parse(svg);
        assert!(
            !curves(&tags, PRIMARY).is_empty(),
            "fig{}: no data curve",
            k + 1
        );
    }

    let fig1 = texts(&docs[0]);
    for text in [
        "Fig. 1. When ω = 0.1: a) u1, b) u2, c) du1/dt, d) du2/dt, e) du1/dt − du2/dt",
        "a) u1 — displacement of mass 1 (the vibrating mass)",
        "e) du1/dt − du2/dt — relative velocity (shaded: coupling engaged)",
        "du2/dt",
        "t",
        "μ = 2, h1 = 0.1, h2 = 0.1, n1 = 1, a = 0.5, f2 = 0.001, λ = 100 (the paper's (13))",
        "u1(0) = 0, u2(0) = 0, du1/dt(0) = 0.05, du2/dt(0) = 0.15 (14)",
    ] {
        assert!(
            fig1.iter().any(|t| t == text),
            "fig1 lacks {text:?}: {fig1:?}"
        );
    }
    // Five panels, each a history of its own.
    assert_eq!(curves(&parse(&docs[0]), PRIMARY).len(), 5);
    assert!(texts(&docs[1])[0].starts_with("Fig. 2. When ω = 3: a) u1"));
    for (doc, caption, axis) in [
        (
            &docs[2],
            "Fig. 3. Averaged du2/dt as a function of ω",
            "mean du2/dt",
        ),
        (&docs[3], "Fig. 4. A_n as a function of ω", "A_n"),
        (&docs[4], "Fig. 5. A_v as a function of ω", "A_v"),
        (&docs[5], "Fig. 6. η as a function of ω", "η"),
    ] {
        let texts = texts(doc);
        for text in [caption, axis, "ω (excitation frequency)"] {
            assert!(texts.iter().any(|t| t == text), "lacks {text:?}: {texts:?}");
        }
        assert!(texts.iter().any(|t| t.starts_with("exact integrator")));
    }

    let s = engine_sweep(&Params::default());
    // The speed peaks at resonance, where η is smallest: both inside the range, so where the
    // curves are drawn highest and lowest is a property of the data, not of the axis' ends.
    let (v_peak, _) = arg_extremes(&s.omega, &s.mean_v2);
    let (eta_high, eta_low) = arg_extremes(&s.omega, &s.eta);
    assert!((0.8..1.2).contains(&v_peak) && (0.8..1.2).contains(&eta_low));
    assert_eq!(check_curve(&docs[2], &s.omega, &s.mean_v2).0, v_peak);
    check_curve(&docs[3], &s.omega, &s.a_n);
    check_curve(&docs[4], &s.omega, &s.a_v);
    assert_eq!(check_curve(&docs[5], &s.omega, &s.eta), (eta_high, eta_low));
    // Another characteristic's numbers do not pass for η's curve.
    let wrong = std::panic::catch_unwind(|| check_curve(&docs[5], &s.omega, &s.a_v));
    assert!(wrong.is_err(), "the check accepts another curve");
}

#[test]
fn the_parameters_and_method_given_change_the_figures() {
    let paper = figures(&scratch("paper-2"), &[]);
    let heavy = figures(&scratch("heavy"), &["--mu", "4", "--h1", "0.2"]);
    for k in 0..6 {
        assert_ne!(paper[k], heavy[k], "fig{} did not change", k + 1);
    }
    let texts6 = texts(&heavy[5]);
    assert!(
        texts6
            .iter()
            .any(|t| t == "μ = 4, h1 = 0.2, h2 = 0.1, n1 = 1, a = 0.5, f2 = 0.001, λ = 100"),
        "{texts6:?}"
    );
    let params = Params {
        mu: 4.0,
        h1: 0.2,
        ..Params::default()
    };
    let s = engine_sweep(&params);
    check_curve(&heavy[5], &s.omega, &s.eta);
    check_curve(&heavy[2], &s.omega, &s.mean_v2);

    let newmark = figures(&scratch("newmark"), &["--method", "newmark", "--linear"]);
    let texts1 = texts(&newmark[0]);
    assert!(
        texts1
            .iter()
            .any(|t| t.starts_with("Newmark's average acceleration, automatic dt")),
        "{texts1:?}"
    );
    assert!(texts(&newmark[5])
        .iter()
        .any(|t| t.ends_with("spaced evenly")));
    let (code, _, _) = run(&[
        "figures",
        "--out",
        scratch("periods").to_str().unwrap(),
        "--history-periods",
        "2",
        "--points",
        "5",
    ]);
    assert_eq!(code, 0);
    let fig2 = std::fs::read_to_string(scratch_path("periods", "fig2.svg")).unwrap();
    assert!(texts(&fig2)
        .iter()
        .any(|t| t.contains("(2 periods of 2π/ω)")));
}

/// A file in a scratch folder, without clearing the folder.
fn scratch_path(name: &str, file: &str) -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("figures-{name}"))
        .join(file)
}

#[test]
fn bad_input_and_an_unwritable_folder_are_refused_in_one_line_with_nothing_written() {
    let dir = scratch("refused");
    std::fs::create_dir_all(&dir).unwrap();
    // A folder cannot be made inside a file (whoever runs the test, root included).
    let file = dir.join("a-file");
    std::fs::write(&file, "not a folder").unwrap();
    let inside = file.join("figures");
    let good = dir.join("out");
    let good = good.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--out", inside.to_str().unwrap()],
            "cannot create the folder",
        ),
        (vec!["--out", good, "--mu", "-1"], "mu"),
        (vec!["--out", good, "--omega-min", "0"], "omega"),
        (
            vec!["--out", good, "--omega-min", "3", "--omega-max", "1"],
            "omega",
        ),
        (vec!["--out", good, "--points", "1"], "points"),
        (
            vec!["--out", good, "--history-periods", "0"],
            "history-periods",
        ),
        (vec!["--out", good, "--units", "si"], "paper's units"),
        (vec!["--out", good, "--m2", "3"], "--m2"),
        (vec!["--out", good, "--method", "euler"], "euler"),
        (vec!["--mu", "2"], "--out"),
    ] {
        let mut all = vec!["figures"];
        all.extend(args.iter().copied());
        let (code, out, err) = run(&all);
        assert_eq!(code, 2, "{all:?}: {err}");
        assert!(out.is_empty(), "{all:?} printed {out}");
        assert_eq!(err.lines().count(), 1, "{all:?}: {err}");
        assert!(
            err.starts_with("vibromotor: ") && err.contains(says),
            "{all:?}: {err}"
        );
    }
    assert!(!Path::new(good).exists(), "a refused run wrote files");
}
