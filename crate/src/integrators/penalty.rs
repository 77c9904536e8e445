//! The paper's penalty model integrated by Newmark's method (`newmark.rs`), as an
//! [`Integrator`]: the switch rule chosen at compile time, and Newton's jump on the period map
//! from the product of the step matrices.
//!
//! **The jump.** With the coupling mode fixed, one Newmark step is an affine map of
//! x = (u1, du1/dt, d²u1/dt², du2/dt, d²u2/dt²), so a period is the affine map x ↦ Φx + c, Φ the
//! product of the step matrices of its mode runs (powers of two 5×5 matrices, cheap to form).
//! After a period from x₀ to x₁ the fixed point is x* = x₀ + (I − Φ)⁻¹(x₁ − x₀). The coupling
//! force vanishes where the mode switches, so a split step is the product of its two substeps
//! with θ held fixed: moving θ changes the end state only to second order, and Newton still
//! converges fast.

use nalgebra::SVector;

use super::integrals::Integrals;
use super::integrator::{Integrator, Jump, Point, Record};
use super::newmark::{Segment, State, StepMatrix, Stepper};
use crate::model::error::Error;
use crate::model::params::Params;
use crate::model::settings::{Settings, SwitchRule};

/// The penalty model on Newmark's fixed grid, with its switch rule: a step that the relative
/// velocity crosses is split at the crossing (`located`, the default), or the mode holds for
/// the whole step as decided at its start.
///
/// The rule is a field rather than a type parameter: the step loop is compiled for each rule
/// either way (`Stepper::advance` takes it as a constant), but the steady-state solver and the
/// history, which are generic over the integrator, are then compiled once for both (the .wasm
/// is the smaller for it).
pub(crate) struct Penalty {
    stepper: Stepper,
    params: Params,
    steps: u64,
    located: bool,
}

impl Penalty {
    /// Validates the input and builds the integrator for one ω.
    pub(crate) fn new(params: &Params, omega: f64, settings: &Settings) -> Result<Self, Error> {
        let (steps, dt) = settings.time_grid(params, omega)?;
        Ok(Self {
            stepper: Stepper::new(params, omega, dt),
            params: *params,
            steps,
            located: settings.switch_rule == SwitchRule::Located,
        })
    }
}

/// The mode runs of a period, in order.
impl Record for Vec<Segment> {
    fn clear(&mut self) {
        Vec::clear(self);
    }
}

type Vector5 = SVector<f64, 5>;

fn dynamic_part(s: &State) -> Vector5 {
    Vector5::new(s.u1, s.v1, s.a1, s.v2, s.a2)
}

/// `m` to the power `k` by repeated squaring.
fn power(m: &StepMatrix, mut k: u64) -> StepMatrix {
    let mut result = StepMatrix::identity();
    let mut base = *m;
    while k > 0 {
        if k & 1 == 1 {
            result = base * result;
        }
        base = base * base;
        k >>= 1;
    }
    result
}

impl Penalty {
    /// The period map's Jacobian Φ: the product of the step matrices of the recorded runs.
    pub(super) fn jacobian(&self, runs: &[Segment]) -> StepMatrix {
        let dt = self.stepper.dt;
        let whole = [
            self.stepper.step_matrix(false, dt),
            self.stepper.step_matrix(true, dt),
        ];
        runs.iter()
            .fold(StepMatrix::identity(), |acc, seg| match *seg {
                Segment::Run { engaged, steps } => power(&whole[usize::from(engaged)], steps) * acc,
                Segment::Split { engaged, theta } => {
                    self.stepper.step_matrix(!engaged, (1.0 - theta) * dt)
                        * self.stepper.step_matrix(engaged, theta * dt)
                        * acc
                }
            })
    }
}

impl Integrator for Penalty {
    type State = State;
    type Record = Vec<Segment>;

    fn params(&self) -> &Params {
        &self.params
    }

    fn omega(&self) -> f64 {
        self.stepper.omega
    }

    fn steps_per_period(&self) -> u64 {
        self.steps
    }

    fn dt(&self) -> f64 {
        self.stepper.dt
    }

    fn chatter_bound(&self) -> f64 {
        // The bound the automatic step keeps under (half of it), so that the flag and the
        // automatic step agree.
        self.params.stable_step()
    }

    fn start(&self, p: Point) -> State {
        self.stepper.start(p.t, p.u1, p.u2, p.v1, p.v2)
    }

    fn point(&self, s: &State) -> Point {
        Point {
            t: s.t,
            u1: s.u1,
            u2: s.u2,
            v1: s.v1,
            v2: s.v2,
        }
    }

    fn engaged(&self, s: &State) -> bool {
        s.v1 > s.v2
    }

    fn advance(
        &self,
        s: &mut State,
        steps: u64,
        sums: &mut Integrals,
        record: Option<&mut Vec<Segment>>,
    ) {
        match (record, self.located) {
            (Some(r), true) => self
                .stepper
                .advance::<true>(s, steps, sums, |seg| r.push(seg)),
            (Some(r), false) => self
                .stepper
                .advance::<false>(s, steps, sums, |seg| r.push(seg)),
            (None, true) => self.stepper.advance::<true>(s, steps, sums, |_| {}),
            (None, false) => self.stepper.advance::<false>(s, steps, sums, |_| {}),
        }
    }

    fn end_period(&self, s: &mut State, t_end: f64) {
        // Whole periods keep the load phase at zero; resetting it removes the recurrence's drift.
        s.t = t_end;
        s.sin = 0.0;
        s.cos = 1.0;
    }

    fn jump_cost(&self) -> u32 {
        0
    }

    fn jump(&self, before: &State, after: &mut State, runs: &Vec<Segment>) -> Jump {
        let phi = self.jacobian(runs);
        let x0 = dynamic_part(before);
        let x1 = dynamic_part(after);
        let Some(d) = (StepMatrix::identity() - phi).lu().solve(&(x1 - x0)) else {
            return Jump::Impossible;
        };
        let x = x0 + d;
        if !x.iter().all(|v| v.is_finite()) {
            return Jump::Impossible;
        }
        (after.u1, after.v1, after.a1, after.v2, after.a2) = (x[0], x[1], x[2], x[3], x[4]);
        Jump::Done {
            extra_periods: 0,
            extra_steps: 0,
        }
    }
}
