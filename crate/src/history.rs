//! Time histories like the paper's Fig. 1–2: u1, u2, du1/dt, du2/dt and the coupling state.

use serde::{Deserialize, Serialize};

use crate::clutch::Clutch;
use crate::error::Error;
use crate::integrals::Integrals;
use crate::model::{check, Params};
use crate::settings::{Model, Settings, SwitchRule};
use crate::steady::Penalty;

/// A time history sampled every `stride` steps from t = 0, as parallel arrays.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct History {
    /// The integration time step.
    pub dt: f64,
    /// Integration steps between samples.
    pub stride: u64,
    /// The chatter bound on dt of the penalty model (infinite for the clutch).
    pub chatter_bound: f64,
    /// Sample times.
    pub t: Vec<f64>,
    /// u1(t).
    pub u1: Vec<f64>,
    /// u2(t).
    pub u2: Vec<f64>,
    /// du1/dt(t).
    pub v1: Vec<f64>,
    /// du2/dt(t).
    pub v2: Vec<f64>,
    /// Whether the coupling acts at each sample (du1/dt > du2/dt, or locked for the clutch).
    pub engaged: Vec<bool>,
}

impl History {
    fn push(&mut self, t: f64, u1: f64, u2: f64, v1: f64, v2: f64, engaged: bool) {
        self.t.push(t);
        self.u1.push(u1);
        self.u2.push(u2);
        self.v1.push(v1);
        self.v2.push(v2);
        self.engaged.push(engaged);
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// The most samples a history keeps, whatever is asked: 10⁶ samples are 48 MB of series.
pub const MAX_SAMPLES: usize = 1_000_000;

/// Integrates from the initial conditions to `t_end` and keeps at most about `max_samples`
/// samples (every step when the run is short enough). The time step is chosen as for
/// [`crate::characteristics`](fn@crate::characteristics) at this ω, so histories and characteristics agree.
pub fn history(
    params: &Params,
    omega: f64,
    settings: &Settings,
    t_end: f64,
    max_samples: usize,
) -> Result<History, Error> {
    let (_, dt) = settings.time_grid(params, omega)?;
    check("t_end", t_end, 0.0, true)?;
    let steps = (t_end / dt).ceil();
    if steps.is_nan() || steps > settings.max_steps as f64 {
        return Err(Error::StepBudget {
            needed: steps,
            budget: settings.max_steps,
        });
    }
    let steps = steps as u64;
    let stride = steps
        .div_ceil(max_samples.clamp(1, MAX_SAMPLES) as u64)
        .max(1);
    let mut out = History {
        dt,
        stride,
        chatter_bound: params.chatter_bound(),
        ..History::default()
    };
    let i = params.initial;
    let mut sums = Integrals::default();
    match settings.model {
        Model::Penalty => {
            let p = Penalty::new(params, omega, settings)?;
            let mut s = p.stepper.start(0.0, i.u1, i.u2, i.v1, i.v2);
            out.push(s.t, s.u1, s.u2, s.v1, s.v2, s.v1 > s.v2);
            let mut done = 0;
            while done < steps {
                let n = stride.min(steps - done);
                match settings.switch_rule {
                    SwitchRule::Located => p.stepper.advance::<true>(&mut s, n, &mut sums, |_| {}),
                    SwitchRule::StepStart => {
                        p.stepper.advance::<false>(&mut s, n, &mut sums, |_| {})
                    }
                }
                done += n;
                out.push(done as f64 * dt, s.u1, s.u2, s.v1, s.v2, s.v1 > s.v2);
            }
        }
        Model::Clutch => {
            out.chatter_bound = f64::INFINITY;
            let c = Clutch::new(params, omega, settings)?;
            let mut s = c.start(0.0, i.u1, i.u2, i.v1, i.v2);
            out.push(s.t, s.u1, s.u2, s.v1, s.v2, s.locked);
            for k in 1..=steps {
                c.step(&mut s, &mut sums);
                if k % stride == 0 || k == steps {
                    out.push(k as f64 * dt, s.u1, s.u2, s.v1, s.v2, s.locked);
                }
            }
        }
    }
    Ok(out)
}
