//! The ideal one-way clutch: the λ → ∞ limit of the penalty model.
//!
//! The masses move freely while du2/dt > du1/dt. When the velocities meet with mass 1 catching
//! up, they lock and move as one body of mass 1 + μ; they stay locked while the contact force
//! that mass 1 exerts on mass 2, N = μ·d²u/dt² + h2·du/dt − f2, stays ≥ 0, and separate where it
//! would turn negative. Each mode is integrated by the same Newmark average-acceleration rule;
//! the switching instants are located inside the step by regula falsi on substeps, so the time
//! grid stays a whole number of steps per period and the scheme keeps second order.

use nalgebra::{DMatrix, DVector};

use super::integrals::{Integrals, Sample};
use super::integrator::{Integrator, Jump, Point};
use super::newmark::Kinematics;
use crate::model::error::Error;
use crate::model::params::Params;
use crate::model::settings::Settings;

/// The clutch model's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ClutchState {
    /// Time t.
    pub(crate) t: f64,
    /// Displacement of mass 1.
    pub(crate) u1: f64,
    /// Displacement of mass 2.
    pub(crate) u2: f64,
    /// Velocity of mass 1.
    pub(crate) v1: f64,
    /// Velocity of mass 2 (equal to v1 while locked).
    pub(crate) v2: f64,
    /// Acceleration of mass 1.
    pub(crate) a1: f64,
    /// Acceleration of mass 2 (equal to a1 while locked).
    pub(crate) a2: f64,
    /// Whether the masses are locked together.
    pub(crate) locked: bool,
}

/// The clutch integrator for one parameter set, frequency and step.
#[derive(Debug, Clone)]
pub(crate) struct Clutch {
    params: Params,
    omega: f64,
    dt: f64,
    steps: u64,
}

/// Most switching events handled inside one step; past that the step ends in its current mode
/// (only a grazing contact could ask for more).
const MAX_EVENTS_PER_STEP: usize = 8;

impl Clutch {
    /// Validates the input and builds the integrator for one ω.
    pub(crate) fn new(params: &Params, omega: f64, settings: &Settings) -> Result<Self, Error> {
        let (steps, dt) = settings.time_grid(params, omega)?;
        Ok(Self {
            params: *params,
            omega,
            dt,
            steps,
        })
    }

    /// The state at time `t` from displacements and velocities. Where mass 1 is faster the
    /// clutch engages at once as a perfectly plastic contact that conserves momentum.
    fn start_at(&self, t: f64, u1: f64, u2: f64, v1: f64, v2: f64) -> ClutchState {
        let mut s = ClutchState {
            t,
            u1,
            u2,
            v1,
            v2,
            a1: 0.0,
            a2: 0.0,
            locked: false,
        };
        self.set_accelerations(&mut s);
        if s.v1 > s.v2 {
            self.switch_mode(&mut s);
        }
        if s.locked && self.contact_force(&s) < 0.0 {
            self.switch_mode(&mut s);
        }
        s
    }

    /// Sets the accelerations from the equations of motion of the current mode.
    fn set_accelerations(&self, s: &mut ClutchState) {
        let p = &self.params;
        let drive = p.a * crate::math::sin(self.omega * s.t) - p.h1 * s.v1 - p.n1 * p.n1 * s.u1;
        if s.locked {
            let a = (drive + p.f2 - p.h2 * s.v2) / (1.0 + p.mu);
            (s.a1, s.a2) = (a, a);
        } else {
            s.a1 = drive;
            s.a2 = (p.f2 - p.h2 * s.v2) / p.mu;
        }
    }

    /// The force mass 1 exerts on mass 2 while locked.
    fn contact_force(&self, s: &ClutchState) -> f64 {
        self.params.mu * s.a2 + self.params.h2 * s.v2 - self.params.f2
    }

    /// The switching function of the current mode: it turns positive when the mode must change.
    fn switching(&self, s: &ClutchState) -> f64 {
        if s.locked {
            -self.contact_force(s)
        } else {
            s.v1 - s.v2
        }
    }

    /// One Newmark average-acceleration substep of size `h` in the current mode: the shared
    /// predictors and correctors, with the accelerations that satisfy this mode's equations of
    /// motion at the end of the substep.
    fn substep(&self, from: &ClutchState, h: f64) -> ClutchState {
        let p = &self.params;
        let k = p.n1 * p.n1;
        let t = from.t + h;
        let load = p.a * crate::math::sin(self.omega * t);
        let pr = Kinematics {
            u1: from.u1,
            u2: from.u2,
            v1: from.v1,
            v2: from.v2,
            a1: from.a1,
            a2: from.a2,
        }
        .predict(h);
        let (hd, q) = (pr.half, pr.quarter);
        let (a1, a2) = if from.locked {
            let a = (load + p.f2 - (p.h1 + p.h2) * pr.v1 - k * pr.u1)
                / (1.0 + p.mu + hd * (p.h1 + p.h2) + q * k);
            (a, a)
        } else {
            let a1 = (load - p.h1 * pr.v1 - k * pr.u1) / (1.0 + hd * p.h1 + q * k);
            let a2 = (p.f2 - p.h2 * pr.v2) / (p.mu + hd * p.h2);
            (a1, a2)
        };
        let end = pr.correct(a1, a2);
        ClutchState {
            t,
            u1: end.u1,
            u2: end.u2,
            v1: end.v1,
            v2: end.v2,
            a1,
            a2,
            locked: from.locked,
        }
    }

    /// Advances one step of dt, locating and crossing every switch inside it.
    fn step(&self, state: &mut ClutchState, sums: &mut Integrals) {
        let t_end = state.t + self.dt;
        let mut h = self.dt;
        for event in 0..=MAX_EVENTS_PER_STEP {
            let last = event == MAX_EVENTS_PER_STEP;
            if !last && self.switching(state) > 0.0 {
                // Already past the mode's limit (a grazing contact, or a state set from
                // outside, as by a Newton jump): switch before moving on.
                self.switch_mode(state);
                continue;
            }
            let trial = self.substep(state, h);
            let g1 = self.switching(&trial);
            if last || g1 <= 0.0 {
                self.add_piece(sums, state, &trial, h);
                *state = trial;
                break;
            }
            let (theta, iterations) = super::root::locate_crossing(
                |theta| {
                    let g = self.switching(&self.substep(state, theta * h));
                    (g, g > 0.0)
                },
                self.switching(state),
                g1,
            );
            sums.steps += iterations + 1;
            sums.switches += 1;
            let mut mid = self.substep(state, theta * h);
            self.add_piece(sums, state, &mid, theta * h);
            self.switch_mode(&mut mid);
            *state = mid;
            h *= 1.0 - theta;
        }
        state.t = t_end;
        sums.steps += 1;
    }

    /// Locks free masses or frees locked ones. Locking is a perfectly plastic contact that
    /// conserves momentum; at a located crossing the velocities are equal already.
    fn switch_mode(&self, s: &mut ClutchState) {
        if s.locked {
            s.locked = false;
        } else {
            let v = (s.v1 + self.params.mu * s.v2) / (1.0 + self.params.mu);
            (s.v1, s.v2, s.locked) = (v, v, true);
        }
        self.set_accelerations(s);
    }

    /// Adds the trapezoidal rule over the piece from `a` to `b`, `h` long, in `a`'s mode.
    fn add_piece(&self, sums: &mut Integrals, a: &ClutchState, b: &ClutchState, h: f64) {
        let sample = |s: &ClutchState| Sample {
            v1: s.v1,
            v2: s.v2,
            sin: crate::math::sin(self.omega * s.t),
        };
        sums.add_piece(&sample(a), &sample(b), 0.5 * h, a.locked);
    }
}

impl Clutch {
    /// The free coordinates of a boundary state: (u1, v) while locked, (u1, v1, v2) when free.
    fn coordinates(&self, s: &ClutchState) -> DVector<f64> {
        if s.locked {
            DVector::from_column_slice(&[s.u1, s.v1])
        } else {
            DVector::from_column_slice(&[s.u1, s.v1, s.v2])
        }
    }

    /// The state at `like`'s time, mode and u2 with the given coordinates, its accelerations
    /// from the equations of motion.
    fn state_at(&self, like: &ClutchState, x: &DVector<f64>) -> ClutchState {
        let v2 = if like.locked { x[1] } else { x[2] };
        let mut s = ClutchState {
            u1: x[0],
            v1: x[1],
            v2,
            ..*like
        };
        self.set_accelerations(&mut s);
        s
    }
}

impl Integrator for Clutch {
    type State = ClutchState;
    type Record = ();

    fn params(&self) -> &Params {
        &self.params
    }

    fn omega(&self) -> f64 {
        self.omega
    }

    fn steps_per_period(&self) -> u64 {
        self.steps
    }

    fn dt(&self) -> f64 {
        self.dt
    }

    fn chatter_bound(&self) -> f64 {
        f64::INFINITY
    }

    fn start(&self, p: Point) -> ClutchState {
        self.start_at(p.t, p.u1, p.u2, p.v1, p.v2)
    }

    fn point(&self, s: &ClutchState) -> Point {
        Point {
            t: s.t,
            u1: s.u1,
            u2: s.u2,
            v1: s.v1,
            v2: s.v2,
        }
    }

    fn engaged(&self, s: &ClutchState) -> bool {
        s.locked
    }

    fn advance(
        &self,
        state: &mut ClutchState,
        steps: u64,
        sums: &mut Integrals,
        _record: Option<&mut ()>,
    ) {
        for _ in 0..steps {
            self.step(state, sums);
        }
    }

    fn end_period(&self, state: &mut ClutchState, t_end: f64) {
        state.t = t_end;
    }

    fn jump_cost(&self) -> u32 {
        3
    }

    fn jump(&self, before: &ClutchState, after: &mut ClutchState, _record: &()) -> Jump {
        // The boundary must be in the same mode at both ends, else the coordinates differ.
        if before.locked != after.locked {
            return Jump::Skipped {
                extra_periods: 0,
                extra_steps: 0,
            };
        }
        let x0 = self.coordinates(before);
        let p0 = self.coordinates(after);
        let d = x0.len();
        let scale = x0
            .iter()
            .chain(p0.iter())
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-12);
        let mut jacobian = DMatrix::<f64>::zeros(d, d);
        // The Jacobian's periods are work like any other: their steps are counted.
        let mut scratch = Integrals::default();
        for j in 0..d {
            let h = 1e-7 * scale;
            let mut x = x0.clone();
            x[j] += h;
            let mut s = self.state_at(before, &x);
            self.period(&mut s, &mut scratch, None);
            if s.locked != after.locked {
                return Jump::Skipped {
                    extra_periods: j as u32 + 1,
                    extra_steps: scratch.steps,
                };
            }
            jacobian.set_column(j, &((self.coordinates(&s) - &p0) / h));
        }
        let (extra_periods, extra_steps) = (d as u32, scratch.steps);
        // Newton on F(x) = P(x) − x: x* = x₀ − (J − I)⁻¹ F(x₀).
        let Some(step) = (jacobian - DMatrix::identity(d, d))
            .lu()
            .solve(&(&p0 - &x0))
        else {
            return Jump::Impossible;
        };
        let x = &x0 - step;
        if !x.iter().all(|v| v.is_finite()) {
            return Jump::Impossible;
        }
        let jumped = self.state_at(after, &x);
        // The fixed point of the map linearised in this mode must be a state of this mode: free
        // masses with mass 1 the faster would lock at once, a plastic impact that loses energy
        // (and had the jumps cycle, never converging, in a review's examples); a locked pair
        // with a negative contact force would separate. Plain periods are the safe way on.
        if self.switching(&jumped) > 0.0 {
            return Jump::Impossible;
        }
        *after = jumped;
        Jump::Done {
            extra_periods,
            extra_steps,
        }
    }
}
