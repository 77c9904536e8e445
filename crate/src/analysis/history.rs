//! Time histories like the paper's Fig. 1–2: u1, u2, du1/dt, du2/dt and the coupling state.

use serde::{Deserialize, Serialize};

use crate::integrators::integrals::Integrals;
use crate::integrators::integrator::{Integrator, Point, Task};
use crate::model::error::Error;
use crate::model::params::{check, Params};
use crate::model::settings::{Method, Settings};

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
    /// Appends the sample `p`, its time given as `t` (a whole number of steps times dt, so
    /// that the times carry no accumulated rounding).
    fn push(&mut self, t: f64, p: Point, engaged: bool) {
        self.t.push(t);
        self.u1.push(p.u1);
        self.u2.push(p.u2);
        self.v1.push(p.v1);
        self.v2.push(p.v2);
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
/// [`crate::characteristics`](fn@crate::characteristics) at this ω, so histories and
/// characteristics agree; the exact method samples every t_end/max_samples (rounded to divide
/// the period), its switches exact in between.
pub fn history(
    params: &Params,
    omega: f64,
    settings: &Settings,
    t_end: f64,
    max_samples: usize,
) -> Result<History, Error> {
    // The exact integrator takes no step: its grid is where the history is sampled, so unless
    // a dt is given it is set to the sampling interval (switch instants stay exact within).
    // The most whole steps per period that keep the run within the samples asked for.
    let period = 2.0 * std::f64::consts::PI / omega;
    let per_period = (max_samples.clamp(1, MAX_SAMPLES) as f64 * period / t_end)
        .floor()
        .max(1.0);
    let resolution = Settings {
        dt: Some(period / per_period),
        ..*settings
    };
    let usable = t_end > 0.0 && per_period.is_finite();
    let settings = if settings.method == Method::Exact && settings.dt.is_none() && usable {
        &resolution
    } else {
        settings
    };
    let task = Sampling {
        t_end,
        max_samples,
        max_steps: settings.max_steps,
    };
    crate::integrators::run(params, omega, settings, task)
}

/// A time history as a computation any integrator can run.
struct Sampling {
    t_end: f64,
    max_samples: usize,
    max_steps: u64,
}

impl Task for Sampling {
    type Output = History;

    fn run<I: Integrator>(self, integrator: &I) -> Result<History, Error> {
        check("t_end", self.t_end, 0.0, true)?;
        let dt = integrator.dt();
        let steps = (self.t_end / dt).ceil();
        // The work: a step of the grid is one (Newmark's) or more (the exact method's scan).
        let per_step = integrator.work_per_period() / integrator.steps_per_period() as f64;
        let work = steps * per_step.max(1.0);
        if work.is_nan() || work > self.max_steps as f64 {
            return Err(Error::StepBudget {
                needed: work,
                budget: self.max_steps,
            });
        }
        let steps = steps as u64;
        let stride = steps
            .div_ceil(self.max_samples.clamp(1, MAX_SAMPLES) as u64)
            .max(1);
        let mut out = History {
            dt,
            stride,
            chatter_bound: integrator.chatter_bound(),
            ..History::default()
        };
        let mut s = integrator.initial();
        out.push(0.0, integrator.point(&s), integrator.engaged(&s));
        let mut sums = Integrals::default();
        let mut done = 0;
        while done < steps {
            let n = stride.min(steps - done);
            integrator.advance(&mut s, n, &mut sums, None);
            done += n;
            out.push(
                done as f64 * dt,
                integrator.point(&s),
                integrator.engaged(&s),
            );
        }
        Ok(out)
    }
}
