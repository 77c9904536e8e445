//! The exact, dt-free integrator: the paper's model (or the ideal clutch) solved without a
//! time step. Within each coupling mode the equations are linear with harmonic forcing, so the
//! motion from any state is an exponential polynomial known in closed form (`exact/modes.rs`);
//! the instants the mode changes are located on that exact motion to rounding
//! (`exact/piece.rs`), and the characteristics' integrals are taken in closed form over each
//! piece. The penalty coupling's vector field is continuous where it switches (its force
//! λ(du1/dt − du2/dt) vanishes there), so the period map's Jacobian is the product of the
//! pieces' transition matrices; the clutch adds a saltation matrix where it locks (the
//! accelerations jump there). Newton's method on the period map then converges quadratically.
//!
//! The grid of the [`Integrator`] interface is only where states are reported: a step may hold
//! any number of switches. The characteristics use one step per period; a history asks for as
//! many as it has samples. The work is counted in evaluations of the exact motion.

mod expoly;
mod linear;
mod mode;
mod modes;
mod piece;

use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};

use super::integrals::Integrals;
use super::integrator::{Integrator, Jump, Point, Record};
use crate::model::error::Error;
use crate::model::params::{check, Params};
use crate::model::settings::{check_omega, Model, Settings, MAX_STEPS_PER_PERIOD};
use mode::{Kind, Mode, G, U2};
use piece::Piece;

/// The steady-state tolerance the exact integrator iterates to at least. Newton converges
/// quadratically, so one more period takes the orbit from here to rounding: below it the
/// search goes on while the change still falls (to less than [`STALL`] of the period
/// before's) and is above [`FLOOR`], and stops where rounding stops it falling.
const TOLERANCE: f64 = 1e-12;

/// How far inside the tolerance a Newton step from the period's start must be for the period
/// to be steady: the characteristics and the energy balance of a lightly damped drive (whose
/// stored energy dwarfs the work per period) feel the start's distance from the orbit tenfold.
const STEP_FRACTION: f64 = 0.1;

/// A change below this is at rounding: done.
const FLOOR: f64 = 1e-14;

/// A change that falls by less than this factor in a period has reached rounding.
const STALL: f64 = 0.5;

/// The most switches handled within one step of the grid beyond two for each sample of its
/// scan; past that the step ends in its current mode (only a grazing or chattering contact
/// could ask for more). Why per sample: a step of a sparse history can span many of mass 1's
/// oscillations, each with its contact (a quarter period at ω = 0.023 and n1 = 3.6 holds some
/// 200), and a fixed 64 ended such a step in the wrong mode.
const MAX_SWITCHES_PER_STEP: usize = 64;

/// A state of the exact integrator: time, displacements, velocities and the coupling mode
/// (an index into the integrator's two modes: 0 free, 1 coupled).
///
/// The time is `origin + t`, `origin` a whole number of periods (where the load's phase is
/// zero) and `t` the time since: the load's phase is ω·`t`, to rounding of `t` alone, however
/// many periods have been done (see [`Integrator::period`] below). An absolute time would carry
/// its rounding into the phase, some 1e-12 of a radian after a thousand periods, and a search
/// that runs that long would stall there, above its tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ExactState {
    origin: f64,
    t: f64,
    u1: f64,
    u2: f64,
    v1: f64,
    v2: f64,
    coupled: bool,
}

/// The exact integrator of the penalty model or the ideal clutch at one ω.
#[derive(Debug, Clone)]
pub(crate) struct Exact {
    params: Params,
    omega: f64,
    steps: u64,
    dt: f64,
    /// The free mode and the coupled one (penalty engaged, or clutch locked).
    modes: [Mode; 2],
    /// The switch search's samples in a period: most of a period's work where mass 1's
    /// oscillation is fast against the load's (n1 ≫ ω), and what the step budget is held to.
    samples: f64,
}

/// The period map's Jacobian on (u1, v1, v2), accumulated over a period, and for the penalty
/// model the gradients of the period's integrals and of u2's drift with respect to the
/// period's starting (u1, v1, v2) (see [`Integrator::corrected`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Jacobian {
    map: Matrix3<f64>,
    /// ∂(∫v1·sin ωt, ∫v1², ∫v2², ∫w² engaged, engaged time)/∂(u1, v1, v2)(0).
    integrals: [[f64; 3]; 5],
    /// ∂(u2(T) − u2(0))/∂(u1, v1, v2)(0).
    drift: [f64; 3],
    /// Whether the gradients are recorded (see [`Record::want_gradients`]).
    gradients: bool,
    /// Whether the integrals are left out (see [`Record::skip_integrals`]).
    skip_integrals: bool,
}

impl Default for Jacobian {
    fn default() -> Self {
        Jacobian {
            map: Matrix3::identity(),
            integrals: [[0.0; 3]; 5],
            drift: [0.0; 3],
            gradients: false,
            skip_integrals: false,
        }
    }
}

impl Record for Jacobian {
    fn clear(&mut self) {
        *self = Self::default();
    }

    fn want_gradients(&mut self) {
        self.gradients = true;
    }

    fn skip_integrals(&mut self) -> bool {
        // Some 20 % of a period: the pairs of terms' integrals and the load's.
        self.skip_integrals = true;
        true
    }
}

/// `row`·`matrix`: a gradient with respect to a piece's start carried back to the period's.
fn through(row: [f64; 3], matrix: &Matrix3<f64>) -> [f64; 3] {
    std::array::from_fn(|c| (0..3).map(|r| row[r] * matrix[(r, c)]).sum())
}

/// Adds `row` to `acc`, component by component.
fn accumulate(acc: &mut [f64; 3], row: [f64; 3]) {
    for (a, r) in acc.iter_mut().zip(row) {
        *a += r;
    }
}

impl Exact {
    /// Validates the input and solves both modes for this ω. The grid has `steps` per period
    /// from the settings' dt when one is given (T/dt rounded up), else one step per period.
    /// The modes are rebuilt from `previous`'s (an exact integrator at another ω) where they
    /// can be (`linear::rebuild`: the same numbers to the bit, in a fraction of the time); a
    /// sweep or a map's row hands each ω's integrator to the next.
    pub(crate) fn new(
        params: &Params,
        omega: f64,
        settings: &Settings,
        previous: Option<Exact>,
    ) -> Result<Self, Error> {
        params.validate()?;
        check_omega(omega)?;
        settings.validate()?;
        let period = 2.0 * std::f64::consts::PI / omega;
        let steps = match settings.dt {
            Some(dt) => {
                check("dt", dt, 0.0, true)?;
                settings.steps_per_period(params, omega)?
            }
            None => 1,
        };
        let [old_free, old_coupled] = match previous {
            Some(exact) => exact.modes.map(Some),
            None => [None, None],
        };
        let coupled = match settings.model {
            Model::Penalty => modes::engaged(params, omega, old_coupled)?,
            Model::Clutch => modes::locked(params, omega, old_coupled)?,
        };
        let free = modes::free(params, omega, old_free)?;
        // The switch search samples every `scan` of a period: at an ω so small that a period
        // needs more samples than Newmark may take steps (2π/ω overflows at ω ≈ 1e-308), one
        // period would never end. (The step budget, checked between periods, is held to the
        // samples by `work_per_period`.)
        let samples = (period / free.scan.min(coupled.scan)).ceil();
        if samples.is_nan() || samples > MAX_STEPS_PER_PERIOD {
            return Err(Error::StepBudget {
                needed: samples,
                budget: settings.max_steps,
            });
        }
        Ok(Self {
            params: *params,
            omega,
            steps,
            dt: period / steps as f64,
            modes: [free, coupled],
            samples,
        })
    }

    fn mode(&self, s: &ExactState) -> &Mode {
        &self.modes[usize::from(s.coupled)]
    }

    fn clutch(&self) -> bool {
        self.modes[1].kind == Kind::Locked
    }

    /// The contact force mass 1 would exert on mass 2 if the masses moved together at `s`:
    /// μ(a1 − a2)/(1 + μ) from the free accelerations (see `modes::locked`).
    fn contact_force(&self, s: &ExactState) -> f64 {
        let p = &self.params;
        let (a1, a2) = self.free_accelerations(s);
        p.mu * (a1 - a2) / (1.0 + p.mu)
    }

    /// The accelerations of the free masses at `s`.
    fn free_accelerations(&self, s: &ExactState) -> (f64, f64) {
        let p = &self.params;
        let load = p.a * crate::math::sin(self.omega * s.t);
        (
            load - p.h1 * s.v1 - p.n1 * p.n1 * s.u1,
            (p.f2 - p.h2 * s.v2) / p.mu,
        )
    }

    /// Puts the masses together as a perfectly plastic contact that conserves momentum.
    fn lock(&self, s: &mut ExactState) {
        let v = (s.v1 + self.params.mu * s.v2) / (1.0 + self.params.mu);
        (s.v1, s.v2, s.coupled) = (v, v, true);
    }

    /// Whether a state is consistent with its mode: for the clutch, free masses are not
    /// approaching (v1 ≤ v2) and locked ones push (contact force ≥ 0).
    fn consistent(&self, s: &ExactState) -> bool {
        if !self.clutch() {
            return true;
        }
        if s.coupled {
            s.v1 == s.v2 && self.contact_force(s) >= 0.0
        } else {
            s.v1 <= s.v2
        }
    }

    /// Crosses the switch at `s`: the other mode, with the clutch's locking projection; and
    /// the saltation matrix the switch contributes to the period map's Jacobian.
    fn switch(&self, s: &mut ExactState) -> Matrix3<f64> {
        if !self.clutch() || s.coupled {
            // The penalty field is continuous at w = 0, and so is the clutch's at release
            // (the contact force is zero there): the perturbations pass unchanged.
            s.coupled = !s.coupled;
            return Matrix3::identity();
        }
        // Locking where w = v1 − v2 reaches zero: S = I + (f₊ − f₋)nᵀ/(n·f₋), n = ∇w.
        let (a1, a2) = self.free_accelerations(s);
        self.lock(s);
        let p = &self.params;
        let a = (p.mu * a2 + a1) / (1.0 + p.mu);
        let before = Vector3::new(s.v1, a1, a2);
        let after = Vector3::new(s.v1, a, a);
        let n = Vector3::new(0.0, 1.0, -1.0);
        let rate = a1 - a2;
        if rate > 0.0 {
            Matrix3::identity() + (after - before) * n.transpose() / rate
        } else {
            Matrix3::identity()
        }
    }

    /// Advances `s` by `span` exactly, adding the integrals to `sums` and the Jacobian of the
    /// motion to `jacobian` when given.
    fn advance_by(
        &self,
        s: &mut ExactState,
        span: f64,
        sums: &mut Integrals,
        mut jacobian: Option<&mut Jacobian>,
    ) {
        // The gradients are the penalty model's: its field is continuous at the switches,
        // so moving a switch moves no integral to first order (the clutch's lock is a jump).
        // What the record asks holds for the whole stretch.
        let wanted = !self.clutch() && jacobian.as_ref().is_some_and(|j| j.gradients);
        let skip_integrals = jacobian.as_ref().is_some_and(|j| j.skip_integrals);
        let end = s.t + span;
        // One piece, restarted at each switch (see `Piece::restart`), built in place here
        // rather than moved (it holds a few kilobytes).
        let mut piece = Piece::new(self.mode(s), s.t, [s.u1, s.u2, s.v1, s.v2], self.omega);
        let scan = self.modes[0].scan.min(self.modes[1].scan);
        let max_switches = MAX_SWITCHES_PER_STEP + 2 * (span / scan).ceil().min(1e9) as usize;
        for switches in 0..=max_switches {
            let left = end - s.t;
            if left <= 0.0 {
                break;
            }
            let mode = self.mode(s);
            if switches > 0 {
                piece.restart(mode, s.t, [s.u1, s.u2, s.v1, s.v2], self.omega);
            }
            sums.steps += 1;
            let root = if switches < max_switches {
                piece.first_crossing(left, &mut sums.steps)
            } else {
                None
            };
            let tau = root.as_ref().map_or(left, |r| r.sigma);
            // The root finder's own exponentials at τ where it has them: the same numbers.
            let exps = match root.as_ref().and_then(|r| r.exps) {
                Some(exps) => exps,
                None => mode.exps(tau),
            };
            let mut gradient = [[0.0; 3]; 4];
            if !skip_integrals {
                let [v1_sin, v1_sq, v2_sq, w_sq] =
                    piece.integrals(tau, self.omega, &exps, wanted.then_some(&mut gradient));
                sums.v1_sin += v1_sin;
                sums.v1_sq += v1_sq;
                sums.v2_sq += v2_sq;
                if mode.kind == Kind::Engaged {
                    sums.w_sq_engaged += w_sq;
                }
                if mode.kind != Kind::Free {
                    sums.engaged_time += tau;
                }
            }
            let basis = piece.basis_at(tau, &exps);
            if let Some(j) = jacobian.as_deref_mut() {
                if wanted {
                    // This piece's gradients, taken back to the period's start through the
                    // Jacobian of the pieces before it.
                    let engaged = mode.kind == Kind::Engaged;
                    for (i, g) in gradient.into_iter().enumerate() {
                        if i < 3 || engaged {
                            accumulate(&mut j.integrals[i], through(g, &j.map));
                        }
                    }
                    accumulate(&mut j.drift, through(piece.sensitivity(U2, &basis), &j.map));
                    if root.is_some() {
                        // The switch moves by −δg/ġ: the engaged time gains that where an
                        // engaged piece ends, and loses it where a free one does.
                        let slope = piece.switching_slope(tau, &exps);
                        let g = through(piece.sensitivity(G, &basis), &j.map);
                        let sign = if engaged { -1.0 } else { 1.0 };
                        accumulate(&mut j.integrals[4], g.map(|x| sign * x / slope));
                    }
                }
                j.map = piece.jacobian_from(&basis) * j.map;
            }
            let [u1, u2, v1, v2] = piece.state_from(&basis);
            (s.u1, s.u2, s.v1, s.v2) = (u1, u2, v1, v2);
            s.t = if root.is_some() { s.t + tau } else { end };
            if root.is_some() {
                sums.switches += 1;
                let saltation = self.switch(s);
                if let Some(j) = jacobian.as_deref_mut() {
                    j.map = saltation * j.map;
                }
            }
        }
        s.t = end;
    }
}

impl Integrator for Exact {
    type State = ExactState;
    type Record = Jacobian;

    fn params(&self) -> &Params {
        &self.params
    }

    fn omega(&self) -> f64 {
        self.omega
    }

    fn steps_per_period(&self) -> u64 {
        self.steps
    }

    fn work_per_period(&self) -> f64 {
        // Each step of the grid is at least one evaluation, each sample of the scan one more.
        self.samples + self.steps as f64
    }

    fn dt(&self) -> f64 {
        self.dt
    }

    fn time_step(&self) -> Option<f64> {
        None
    }

    fn chatter_bound(&self) -> f64 {
        f64::INFINITY
    }

    fn settled(&self, change: f64, last: f64, tolerance: f64, step: Option<f64>) -> bool {
        let tolerance = tolerance.min(TOLERANCE);
        change <= tolerance
            && (step.is_some_and(|s| s <= STEP_FRACTION * tolerance)
                || change <= FLOOR
                || change > STALL * last)
    }

    fn settles_by_newton_step(&self) -> bool {
        true
    }

    fn start(&self, p: Point) -> ExactState {
        let mut s = ExactState {
            origin: 0.0,
            t: p.t,
            u1: p.u1,
            u2: p.u2,
            v1: p.v1,
            v2: p.v2,
            coupled: p.v1 > p.v2,
        };
        if self.clutch() && s.coupled {
            self.lock(&mut s);
            if self.contact_force(&s) < 0.0 {
                s.coupled = false;
            }
        }
        s
    }

    fn point(&self, s: &ExactState) -> Point {
        Point {
            t: s.origin + s.t,
            u1: s.u1,
            u2: s.u2,
            v1: s.v1,
            v2: s.v2,
        }
    }

    fn engaged(&self, s: &ExactState) -> bool {
        s.coupled
    }

    fn advance(
        &self,
        s: &mut ExactState,
        steps: u64,
        sums: &mut Integrals,
        record: Option<&mut Jacobian>,
    ) {
        let start = s.t;
        let mut jacobian = record;
        for k in 1..=steps {
            // Each step ends on the grid, so the times carry no accumulated rounding.
            let end = start + k as f64 * self.dt;
            let span = end - s.t;
            self.advance_by(s, span, sums, jacobian.as_deref_mut());
            s.t = end;
        }
    }

    fn end_period(&self, s: &mut ExactState, t_end: f64) {
        s.t = t_end - s.origin;
    }

    /// One whole period, after which the time since the origin is what it was at the start
    /// and the origin a period later: the load's phase comes back to the bit.
    fn period(&self, s: &mut ExactState, sums: &mut Integrals, record: Option<&mut Jacobian>) {
        let (origin, t) = (s.origin, s.t);
        self.advance(s, self.steps_per_period(), sums, record);
        (s.origin, s.t) = (origin + 2.0 * std::f64::consts::PI / self.omega, t);
    }

    fn jump_cost(&self) -> u32 {
        0
    }

    fn corrected(&self, record: &Jacobian, shift: [f64; 3]) -> Option<(Integrals, f64)> {
        if self.clutch() || !record.gradients {
            return None;
        }
        let along = |g: &[f64; 3]| g.iter().zip(&shift).map(|(g, s)| g * s).sum::<f64>();
        let [v1_sin, v1_sq, v2_sq, w_sq_engaged, engaged_time] =
            record.integrals.each_ref().map(along);
        let sums = Integrals {
            v1_sin,
            v1_sq,
            v2_sq,
            w_sq_engaged,
            engaged_time,
            ..Integrals::default()
        };
        Some((sums, along(&record.drift)))
    }

    fn jump(&self, before: &ExactState, after: &mut ExactState, record: &Jacobian) -> Jump {
        let done = Jump::Done {
            extra_periods: 0,
            extra_steps: 0,
        };
        // The clutch's map is kinked where the boundary state changes mode (its saltation
        // matrices change with the mode sequence), so wait for a period that keeps the mode.
        // The penalty field is continuous across its switches and its period map smooth
        // enough for Newton there: a jump from the initial conditions, which often start in
        // the other mode, saves a period.
        if before.coupled != after.coupled && self.clutch() {
            return Jump::Skipped {
                extra_periods: 0,
                extra_steps: 0,
            };
        }
        let j = record.map;
        let mut next = *after;
        if self.clutch() && after.coupled {
            // On the locked manifold the coordinates are (u1, v): v1 = v2 = v.
            let mu = self.params.mu;
            let embed = nalgebra::Matrix3x2::new(1.0, 0.0, 0.0, 1.0, 0.0, 1.0);
            let project =
                nalgebra::Matrix2x3::new(1.0, 0.0, 0.0, 0.0, 1.0 / (1.0 + mu), mu / (1.0 + mu));
            let j2 = project * j * embed;
            let x0 = Vector2::new(before.u1, before.v1);
            let x1 = Vector2::new(after.u1, after.v1);
            let Some(d) = (j2 - Matrix2::identity()).lu().solve(&(x1 - x0)) else {
                return Jump::Impossible;
            };
            let x = x0 - d;
            (next.u1, next.v1, next.v2) = (x[0], x[1], x[1]);
        } else {
            let x0 = Vector3::new(before.u1, before.v1, before.v2);
            let x1 = Vector3::new(after.u1, after.v1, after.v2);
            let Some(d) = (j - Matrix3::identity()).lu().solve(&(x1 - x0)) else {
                return Jump::Impossible;
            };
            let x = x0 - d;
            (next.u1, next.v1, next.v2) = (x[0], x[1], x[2]);
            if !self.clutch() {
                next.coupled = next.v1 > next.v2;
            }
        }
        if ![next.u1, next.v1, next.v2].iter().all(|v| v.is_finite()) {
            return Jump::Impossible;
        }
        if !self.consistent(&next) {
            // Outside its mode (the fixed point of this mode sequence lies past a switch): the
            // jump costs nothing, so try again after the next period rather than give up.
            return Jump::Skipped {
                extra_periods: 0,
                extra_steps: 0,
            };
        }
        *after = next;
        done
    }
}

#[cfg(test)]
mod tests;
