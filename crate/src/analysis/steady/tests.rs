//! The steady-state search's own tests: a corrected period against the period it spares (the
//! search as a whole is tested through its callers in `crate/tests/`: known answers, goldens,
//! properties).

use super::*;
use crate::integrators::exact::{Exact, Jacobian};
use crate::known::paper;
use crate::model::settings::Method;

/// The period a Newton step ends on, corrected along the step ([`orbit_from`]), against
/// the period it spares: the one integrated from where the step lands. The correction
/// must take the characteristics from the first to the second, not merely pass.
#[test]
fn a_corrected_period_is_the_period_it_spares() {
    let settings = Settings {
        method: Method::Exact,
        ..Settings::default()
    };
    let stiff = Params {
        lambda: 1e6,
        ..paper()
    };
    // Whether some correction took a characteristic a thousand times nearer.
    let mut mattered = false;
    for (name, params) in [("paper", paper()), ("λ = 1e6", stiff)] {
        for omega in [0.3, 1.0, 2.2] {
            let exact = Exact::new(&params, omega, &settings, None).unwrap();
            let period = 2.0 * std::f64::consts::PI / omega;
            let of = |sums: &Integrals, drift: f64| {
                Characteristics::from_period(&params, omega, sums, drift, f64::NAN, 0, 0.0)
            };
            let (mut state, mut last_step) = (exact.initial(), None);
            let mut accepted = false;
            for _ in 0..12 {
                let before = state;
                let (mut sums, mut record) = (Integrals::default(), Jacobian::default());
                record.want_gradients();
                exact.period(&mut state, &mut sums, Some(&mut record));
                let (from, to) = (exact.point(&before), exact.point(&state));
                let mut probe = state;
                let jumped = exact.jump(&before, &mut probe, &record);
                assert!(matches!(jumped, Jump::Done { .. }), "{name}, ω = {omega}");
                let landed = periodic_part(exact.point(&probe));
                let step = relative_change(periodic_part(from), landed, &sums, period, omega);
                let steps = (step, last_step);
                let corrected = orbit_from(&exact, &record, &sums, (from, to), &probe, steps);
                if let Some(c) = corrected {
                    let (mut next, mut spared) = (probe, Integrals::default());
                    exact.period(&mut next, &mut spared, None);
                    let confirm = of(&spared, exact.point(&next).u2 - exact.point(&probe).u2);
                    let plain = of(&sums, to.u2 - from.u2);
                    for (what, x, y, z) in [
                        ("A_v", c.a_v, plain.a_v, confirm.a_v),
                        ("mean v2", c.mean_v2, plain.mean_v2, confirm.mean_v2),
                        (
                            "h1",
                            c.dissipated_h1,
                            plain.dissipated_h1,
                            confirm.dissipated_h1,
                        ),
                        (
                            "h2",
                            c.dissipated_h2,
                            plain.dissipated_h2,
                            confirm.dissipated_h2,
                        ),
                        (
                            "λ",
                            c.dissipated_coupling,
                            plain.dissipated_coupling,
                            confirm.dissipated_coupling,
                        ),
                    ] {
                        let (error, uncorrected) = ((x - z).abs(), (y - z).abs());
                        let rounding = 1e-14 * z.abs();
                        assert!(
                            error <= 1e-13 * z.abs() && (error <= uncorrected || uncorrected <= rounding),
                            "{name}, ω = {omega}, {what}: corrected {x:e}, uncorrected {y:e}, spared {z:e}"
                        );
                        mattered |= uncorrected > 1e3 * error.max(rounding);
                    }
                    accepted = true;
                    break;
                }
                (state, last_step) = (probe, Some(step));
            }
            assert!(accepted, "{name}, ω = {omega}: no period was corrected");
        }
    }
    assert!(mattered, "no correction changed anything");
}
