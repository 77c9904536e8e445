use super::*;
use crate::model::input::Input;

/// The in-pipe robot of the page's preset: 50 g on 3160 N/m, a 150 g body.
fn pipe() -> (Params, f64) {
    let d = Drive {
        m1: 0.05,
        m2: 0.15,
        k: 3160.0,
        c1: 1.26,
        c2: 2.0,
        c_lambda: 1260.0,
        f0: 0.3,
        f2: -0.05,
        initial: Default::default(),
    };
    (d.params().unwrap(), d.m1)
}

fn axis(axis: DriveAxis, min: f64, max: f64, points: usize, log: bool) -> DriveMapAxis {
    DriveMapAxis {
        axis,
        min,
        max,
        points,
        log,
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-13 * a.abs().max(b.abs())
}

#[test]
fn every_cell_of_the_paper_grid_is_the_si_cell_converted() {
    let (params, m1) = pipe();
    let omega = 2.0 * std::f64::consts::PI * 40.0;
    let spec = DriveMapSpec {
        x: axis(DriveAxis::Freq, 5.0, 200.0, 37, false),
        y: axis(DriveAxis::K, 100.0, 1e5, 23, true),
    };
    let paper = spec.to_paper(&params, omega, m1).unwrap();
    assert_eq!((paper.x.axis, paper.y.axis), (Axis::Omega, Axis::N1));
    for (f, w) in spec.x.values().iter().zip(paper.x.values()) {
        assert!(
            close(2.0 * std::f64::consts::PI * f, w),
            "f {f} against ω {w}"
        );
    }
    for (k, n1) in spec.y.values().iter().zip(paper.y.values()) {
        assert!(close((k / m1).sqrt(), n1), "k {k} against n1 {n1}");
    }
    for (a, p) in [
        (DriveAxis::M2, Axis::Mu),
        (DriveAxis::C1, Axis::H1),
        (DriveAxis::C2, Axis::H2),
        (DriveAxis::C, Axis::H),
        (DriveAxis::F0, Axis::A),
        (DriveAxis::F2, Axis::F2),
        (DriveAxis::Clambda, Axis::Lambda),
    ] {
        let spec = DriveMapSpec {
            x: axis(DriveAxis::Freq, 5.0, 200.0, 3, false),
            y: axis(a, 0.01, 0.4, 9, false),
        };
        let paper = spec.to_paper(&params, omega, m1).unwrap();
        assert_eq!(paper.y.axis, p);
        for (v, q) in spec.y.values().iter().zip(paper.y.values()) {
            assert!(close(v / m1, q), "{} {v} against {q}", a.name());
        }
    }
}

#[test]
fn a_paper_grid_and_back_is_the_same_grid() {
    let (params, m1) = pipe();
    let omega = 250.0;
    let paper = MapSpec {
        x: MapAxis {
            axis: Axis::N1,
            min: 100.0,
            max: 400.0,
            points: 30,
            log: true,
        },
        y: MapAxis {
            axis: Axis::H,
            min: 1.0,
            max: 80.0,
            points: 20,
            log: false,
        },
    };
    let si = DriveMapSpec::of_paper(&paper, m1);
    assert_eq!((si.x.axis, si.y.axis), (DriveAxis::K, DriveAxis::C));
    let back = si.to_paper(&params, omega, m1).unwrap();
    for (a, b) in [(paper.x, back.x), (paper.y, back.y)] {
        assert_eq!((a.axis, a.points, a.log), (b.axis, b.points, b.log));
        assert!(
            close(a.min, b.min) && close(a.max, b.max),
            "{a:?} against {b:?}"
        );
    }
    // A linear n1 axis shows as a logarithmic k axis over the same stiffnesses.
    let linear = MapSpec {
        x: MapAxis {
            log: false,
            ..paper.x
        },
        ..paper
    };
    let k = DriveMapSpec::of_paper(&linear, m1).x;
    assert!(k.log && close(k.min, 100.0 * 100.0 * m1));
}

#[test]
fn scaling_every_mass_damping_and_force_alike_changes_no_paper_cell() {
    let (params, m1) = pipe();
    let spec = DriveMapSpec {
        x: axis(DriveAxis::M2, 0.01, 0.5, 12, true),
        y: axis(DriveAxis::Clambda, 10.0, 5000.0, 7, true),
    };
    let s = 7.3;
    let scaled = DriveMapSpec {
        x: axis(DriveAxis::M2, 0.01 * s, 0.5 * s, 12, true),
        y: axis(DriveAxis::Clambda, 10.0 * s, 5000.0 * s, 7, true),
    };
    let a = spec.to_paper(&params, 250.0, m1).unwrap();
    let b = scaled.to_paper(&params, 250.0, m1 * s).unwrap();
    for (u, v) in
        a.x.values()
            .iter()
            .chain(&a.y.values())
            .zip(b.x.values().iter().chain(&b.y.values()))
    {
        assert!(close(*u, *v), "{u} against {v}");
    }
}

#[test]
fn an_unphysical_grid_is_refused_in_si() {
    let (params, m1) = pipe();
    let refused = |x: DriveMapAxis, y: DriveMapAxis| {
        DriveMapSpec { x, y }
            .to_paper(&params, 250.0, m1)
            .unwrap_err()
            .to_string()
    };
    let f = axis(DriveAxis::Freq, 5.0, 200.0, 10, false);
    assert_eq!(
        refused(f, axis(DriveAxis::M2, 0.0, 1.0, 10, false)),
        "m2 must be > 0 kg, got 0"
    );
    assert_eq!(
        refused(
            axis(DriveAxis::Freq, -5.0, 200.0, 10, false),
            axis(DriveAxis::C1, 0.0, 1.0, 10, false)
        ),
        "f must be > 0 Hz, got -5"
    );
    assert_eq!(
        refused(f, axis(DriveAxis::C, -1.0, 1.0, 10, false)),
        "c1 must be ≥ 0 N·s/m, got -1"
    );
    let linear_k = refused(f, axis(DriveAxis::K, 100.0, 1e4, 10, false));
    assert!(
        linear_k.contains("y axis of k must be logarithmic"),
        "{linear_k}"
    );
    let m2 = axis(DriveAxis::M2, 0.1, 1.0, 10, true);
    let reversed = refused(axis(DriveAxis::Freq, 200.0, 5.0, 10, false), m2);
    assert!(
        reversed.contains("x axis must run from a smaller value"),
        "{reversed}"
    );
    let same = refused(
        axis(DriveAxis::C, 0.1, 1.0, 10, false),
        axis(DriveAxis::C2, 0.1, 1.0, 10, false),
    );
    assert!(
        same.contains("two different quantities, got c and c2"),
        "{same}"
    );
    // Said in the drive's terms before the grid's: a same axis before a bad end, a bad end
    // with its unit before the logarithmic axis' "above 0".
    let twice = refused(
        axis(DriveAxis::Freq, -1.0, 1.0, 10, false),
        axis(DriveAxis::Freq, 1.0, 2.0, 10, false),
    );
    assert!(twice.contains("got freq and freq"), "{twice}");
    assert_eq!(
        refused(f, axis(DriveAxis::M2, 0.0, 1.0, 10, true)),
        "m2 must be > 0 kg, got 0"
    );
    assert_eq!(
        refused(f, axis(DriveAxis::M2, f64::NAN, 1.0, 10, true)),
        "m2 must be a finite number (kg), got NaN"
    );
    // A grid's values need a grid: no points, or a logarithmic axis through 0, has none.
    let none = DriveMapSpec {
        x: axis(DriveAxis::Freq, 1.0, 2.0, 0, false),
        y: m2,
    };
    assert!(none.values().is_err());
    let through_zero = DriveMapSpec {
        x: axis(DriveAxis::F2, -1.0, 2.0, 5, true),
        y: m2,
    };
    assert!(through_zero
        .values()
        .unwrap_err()
        .to_string()
        .contains("above 0"));
}

#[test]
fn a_grid_reads_strictly_by_the_quantities_names() {
    let read = |json: &str| {
        let input: Input = serde_json::from_str(json).unwrap();
        DriveMapSpec::from_input(&input)
    };
    let spec = read(r#"{"x":{"axis":"freq","min":5,"max":200,"points":40},"y":{"axis":"F2","min":-0.2,"max":0.2,"points":9,"log":false}}"#).unwrap();
    assert_eq!(
        (spec.x.axis, spec.y.axis, spec.x.points),
        (DriveAxis::Freq, DriveAxis::F2, 40)
    );
    let paper_name = read(r#"{"x":{"axis":"omega","min":5,"max":200,"points":40},"y":{"axis":"m2","min":1,"max":2,"points":2}}"#)
        .unwrap_err()
        .to_string();
    assert!(
        paper_name.contains("x.axis") && paper_name.contains("\"freq\""),
        "{paper_name}"
    );
    let unknown = read(r#"{"x":{"axis":"freq","min":5,"max":200,"points":40,"lg":true},"y":{"axis":"m2","min":1,"max":2,"points":2}}"#)
        .unwrap_err()
        .to_string();
    assert!(unknown.contains("x.lg"), "{unknown}");
}

#[test]
fn the_state_in_effect_reads_in_si() {
    let (params, m1) = pipe();
    let omega = 2.0 * std::f64::consts::PI * 40.0;
    assert!(close(DriveAxis::Freq.value(&params, omega, m1), 40.0));
    assert!(close(DriveAxis::K.value(&params, omega, m1), 3160.0));
    assert!(close(DriveAxis::C.value(&params, omega, m1), 1.26));
    assert!(close(DriveAxis::F2.value(&params, omega, m1), -0.05));
    for name in DRIVE_AXIS_NAMES {
        let a = DriveAxis::parse(name).unwrap();
        assert_eq!(a.name(), name);
        assert_eq!(DriveAxis::of_paper(a.paper()), a);
    }
}
