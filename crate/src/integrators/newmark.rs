//! Newmark's constant-average-acceleration method (β = 1/4, γ = 1/2) for the penalty model.
//!
//! One step from tₙ to tₙ₊₁ = tₙ + dt solves
//! `(M + dt/2·Cₛ + dt²/4·K) aₙ₊₁ = Fₙ₊₁ − Cₛ v* − K u*`, with the predictors
//! `u* = uₙ + dt vₙ + dt²/4 aₙ` and `v* = vₙ + dt/2 aₙ`, then `uₙ₊₁ = u* + dt²/4 aₙ₊₁` and
//! `vₙ₊₁ = v* + dt/2 aₙ₊₁`. Here `Cₛ = C + s·Ĉ`.
//!
//! **Switch rule.** `s = 1` (coupling engaged) for the whole step exactly when
//! du1/dt > du2/dt at the *start* of the step, tₙ: the paper's reading of eq. (6) for a
//! fixed-step scheme. The rule makes the discrete scheme an affine map within each mode, which
//! the Newton jump of the penalty integrator exploits (`penalty.rs`).
//!
//! Both modes' system matrices are inverted once, when the stepper is built; the load
//! a·sin ωt is advanced by a rotation recurrence, so the step loop calls no `sin` and allocates
//! nothing.

use nalgebra::{Matrix2, SMatrix};

use super::integrals::{Integrals, Integrand, Trapezoid};
use crate::model::params::Params;

/// The dynamic state of the scheme: time, displacements, velocities and accelerations, and the
/// phase of the load as (sin ωt, cos ωt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct State {
    /// Time t.
    pub(crate) t: f64,
    /// Displacement of mass 1.
    pub(crate) u1: f64,
    /// Displacement of mass 2.
    pub(crate) u2: f64,
    /// Velocity of mass 1.
    pub(crate) v1: f64,
    /// Velocity of mass 2.
    pub(crate) v2: f64,
    /// Acceleration of mass 1.
    pub(crate) a1: f64,
    /// Acceleration of mass 2.
    pub(crate) a2: f64,
    /// sin ωt, carried by recurrence.
    pub(crate) sin: f64,
    /// cos ωt, carried by recurrence.
    pub(crate) cos: f64,
}

impl Integrand for State {
    #[inline(always)]
    fn v1(&self) -> f64 {
        self.v1
    }
    #[inline(always)]
    fn v2(&self) -> f64 {
        self.v2
    }
    #[inline(always)]
    fn sin(&self) -> f64 {
        self.sin
    }
}

/// Displacements, velocities and accelerations of both masses: what one Newmark step maps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Kinematics {
    pub(crate) u1: f64,
    pub(crate) u2: f64,
    pub(crate) v1: f64,
    pub(crate) v2: f64,
    pub(crate) a1: f64,
    pub(crate) a2: f64,
}

/// The predictors of one Newmark step of size h: `u* = u + h v + h²/4 a`, `v* = v + h/2 a`.
/// The step's new accelerations follow from the equations of motion at the predictors (each
/// model and mode has its own), and [`Predictors::correct`] completes the step.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Predictors {
    pub(crate) u1: f64,
    pub(crate) u2: f64,
    pub(crate) v1: f64,
    pub(crate) v2: f64,
    /// h/2.
    pub(crate) half: f64,
    /// h²/4.
    pub(crate) quarter: f64,
}

impl Kinematics {
    /// The predictors of a step of size `h` from here.
    #[inline(always)]
    pub(crate) fn predict(&self, h: f64) -> Predictors {
        let (half, quarter) = (0.5 * h, 0.25 * h * h);
        Predictors {
            u1: self.u1 + h * self.v1 + quarter * self.a1,
            u2: self.u2 + h * self.v2 + quarter * self.a2,
            v1: self.v1 + half * self.a1,
            v2: self.v2 + half * self.a2,
            half,
            quarter,
        }
    }
}

impl Predictors {
    /// The end of the step, given its new accelerations: `u = u* + h²/4 a`, `v = v* + h/2 a`.
    #[inline(always)]
    pub(crate) fn correct(&self, a1: f64, a2: f64) -> Kinematics {
        Kinematics {
            u1: self.u1 + self.quarter * a1,
            u2: self.u2 + self.quarter * a2,
            v1: self.v1 + self.half * a1,
            v2: self.v2 + self.half * a2,
            a1,
            a2,
        }
    }
}

/// Per-mode coefficients of one step: the damping entries and the inverse system matrix.
#[derive(Debug, Clone, Copy)]
struct Mode {
    c11: f64,
    c12: f64,
    c22: f64,
    i11: f64,
    i12: f64,
    i21: f64,
    i22: f64,
}

/// One whole step of one mode as the affine map it is: x' = A·x + load·sin ωt' + force, on
/// x = (u1, du1/dt, d²u1/dt², du2/dt, d²u2/dt²). Written this way each new component is one
/// short dot product of the old ones, so the step-to-step dependency chain is a multiply and
/// three levels of additions instead of the four dependent stages of the textbook form.
#[derive(Debug, Clone, Copy)]
struct Affine {
    a: [[f64; 5]; 5],
    load: [f64; 5],
    force: [f64; 5],
}

/// A piece of a run, as the Newton jump needs it to build the period map's Jacobian.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Segment {
    /// `steps` consecutive whole steps in one mode.
    Run {
        /// The mode.
        engaged: bool,
        /// How many steps.
        steps: u64,
    },
    /// One step split at θ·dt: the first part in mode `engaged`, the rest in the other.
    Split {
        /// The mode of the first part.
        engaged: bool,
        /// Where the step was split, as a fraction of dt.
        theta: f64,
    },
}

/// The step matrix of one mode on the state (u1, v1, a1, v2, a2), without the load.
pub(crate) type StepMatrix = SMatrix<f64, 5, 5>;

/// A fixed-step Newmark integrator of the penalty model for one parameter set, frequency and
/// step.
#[derive(Debug, Clone)]
pub(crate) struct Stepper {
    /// The time step.
    pub(crate) dt: f64,
    /// The excitation frequency ω.
    pub(crate) omega: f64,
    half_dt: f64,
    quarter_dt2: f64,
    k11: f64,
    mu: f64,
    amplitude: f64,
    f2: f64,
    rot_sin: f64,
    rot_cos: f64,
    modes: [Mode; 2],
    affine: [Affine; 2],
    /// Whether the free mode's affine map has exact zeros wherever the masses would interact
    /// (always, for valid parameters), so that [`Stepper::step_free`] may skip them.
    free_decoupled: bool,
}

impl Stepper {
    /// Builds the stepper, inverting M + dt/2·Cₛ + dt²/4·K for both modes once.
    ///
    /// The caller validates `params`, `omega` and `dt` first; with valid input both system
    /// matrices are positive definite (their determinant is at least μ) and so invertible.
    pub(crate) fn new(params: &Params, omega: f64, dt: f64) -> Self {
        let (m, c, k, c_hat) = (
            params.mass(),
            params.damping(),
            params.stiffness(),
            params.coupling(),
        );
        let mode = |cs: Matrix2<f64>| {
            let system = m + cs * (dt / 2.0) + k * (dt * dt / 4.0);
            let inv = system.try_inverse().unwrap_or_else(Matrix2::zeros);
            Mode {
                c11: cs[(0, 0)],
                c12: cs[(0, 1)],
                c22: cs[(1, 1)],
                i11: inv[(0, 0)],
                i12: inv[(0, 1)],
                i21: inv[(1, 0)],
                i22: inv[(1, 1)],
            }
        };
        let (rot_sin, rot_cos) = crate::math::sin_cos(omega * dt);
        let mut stepper = Self {
            dt,
            omega,
            half_dt: dt / 2.0,
            quarter_dt2: dt * dt / 4.0,
            k11: k[(0, 0)],
            mu: params.mu,
            amplitude: params.a,
            f2: params.f2,
            rot_sin,
            rot_cos,
            modes: [mode(c), mode(c + c_hat)],
            affine: [Affine {
                a: [[0.0; 5]; 5],
                load: [0.0; 5],
                force: [0.0; 5],
            }; 2],
            free_decoupled: false,
        };
        for engaged in [false, true] {
            let a = stepper.step_matrix(engaged, dt);
            let m = &stepper.modes[usize::from(engaged)];
            // The response of (u1, v1, a1, v2, a2) to the new load (amplitude·sin, f2).
            let (q, hd) = (stepper.quarter_dt2, stepper.half_dt);
            let per = |i1: f64, i2: f64| [q * i1, hd * i1, i1, hd * i2, i2];
            stepper.affine[usize::from(engaged)] = Affine {
                a: std::array::from_fn(|r| std::array::from_fn(|j| a[(r, j)])),
                load: per(m.i11 * params.a, m.i21 * params.a),
                force: per(m.i12 * params.f2, m.i22 * params.f2),
            };
        }
        let free = &stepper.affine[0];
        stepper.free_decoupled = (0..3)
            .all(|r| free.a[r][3] == 0.0 && free.a[r][4] == 0.0 && free.force[r] == 0.0)
            && (3..5).all(|r| free.a[r][..3].iter().all(|&v| v == 0.0) && free.load[r] == 0.0);
        stepper
    }

    /// The state at time `t` with the given displacements and velocities, its accelerations
    /// taken from the equations of motion with the coupling as the switch rule sets it there.
    pub(crate) fn start(&self, t: f64, u1: f64, u2: f64, v1: f64, v2: f64) -> State {
        let (sin, cos) = crate::math::sin_cos(self.omega * t);
        let cs = &self.modes[usize::from(v1 > v2)];
        // M a = F − Cₛ v − K u with M = diag(1, μ).
        let (f1, f2) = self.residual(cs, self.amplitude * sin, self.f2, u1, v1, v2);
        State {
            t,
            u1,
            u2,
            v1,
            v2,
            a1: f1,
            a2: f2 / self.mu,
            sin,
            cos,
        }
    }

    /// The equations of motion's right-hand side F − Cₛ v − K u of mode `m` for the loads
    /// (`load1`, `load2`) on the two masses, at displacement u1 and velocities v1, v2.
    #[inline(always)]
    fn residual(&self, m: &Mode, load1: f64, load2: f64, u1: f64, v1: f64, v2: f64) -> (f64, f64) {
        (
            load1 - m.c11 * v1 - m.c12 * v2 - self.k11 * u1,
            load2 - m.c12 * v1 - m.c22 * v2,
        )
    }

    /// Advances `state` by one step and returns whether the coupling was engaged in it.
    #[inline(always)]
    pub(crate) fn step(&self, state: &mut State) -> bool {
        let engaged = state.v1 > state.v2;
        // A branch rather than an index keeps the coefficient loads off the step-to-step
        // dependency chain: the mode holds for hundreds of steps, so the branch predicts well.
        if engaged {
            self.step_in(state, &self.affine[1]);
        } else if self.free_decoupled {
            self.step_free(state, &self.affine[0]);
        } else {
            self.step_in(state, &self.affine[0]);
        }
        engaged
    }

    /// The free mode's step, the masses apart: mass 1's rows of the affine map do not involve
    /// mass 2 nor f2, and mass 2's do not involve mass 1 nor the load, so their terms are exact
    /// zeros. Leaving them out halves the arithmetic and gives the same bits as
    /// [`step_in`](Self::step_in), whose sums it keeps in the same order.
    #[inline(always)]
    fn step_free(&self, state: &mut State, m: &Affine) {
        let sin = state.sin * self.rot_cos + state.cos * self.rot_sin;
        let cos = state.cos * self.rot_cos - state.sin * self.rot_sin;
        let (x0, x1, x2, x3, x4) = (state.u1, state.v1, state.a1, state.v2, state.a2);
        let mass1 = |r: usize| {
            let a = &m.a[r];
            ((a[0] * x0 + a[1] * x1) + a[2] * x2) + m.load[r] * sin
        };
        let mass2 = |r: usize| {
            let a = &m.a[r];
            a[3] * x3 + (a[4] * x4 + m.force[r])
        };
        self.commit(
            state,
            [mass1(0), mass1(1), mass1(2), mass2(3), mass2(4)],
            sin,
            cos,
        );
    }

    #[inline(always)]
    fn step_in(&self, state: &mut State, m: &Affine) {
        let sin = state.sin * self.rot_cos + state.cos * self.rot_sin;
        let cos = state.cos * self.rot_cos - state.sin * self.rot_sin;
        let x = [state.u1, state.v1, state.a1, state.v2, state.a2];
        let row = |r: usize| {
            let a = &m.a[r];
            // Paired sums keep the additions in a shallow tree.
            ((a[0] * x[0] + a[1] * x[1]) + (a[2] * x[2] + a[3] * x[3]))
                + (a[4] * x[4] + (m.load[r] * sin + m.force[r]))
        };
        self.commit(state, [row(0), row(1), row(2), row(3), row(4)], sin, cos);
    }

    /// Stores a step's new (u1, v1, a1, v2, a2) and load phase, and advances u2 and t.
    #[inline(always)]
    fn commit(&self, state: &mut State, x: [f64; 5], sin: f64, cos: f64) {
        // u2 feeds nothing back, so it is advanced from the trapezoidal rule off the chain.
        state.u2 += self.half_dt * (state.v2 + x[3]);
        (state.u1, state.v1, state.a1, state.v2, state.a2) = (x[0], x[1], x[2], x[3], x[4]);
        state.sin = sin;
        state.cos = cos;
        state.t += self.dt;
    }

    /// Takes `steps` steps, adding the trapezoidal-rule integrals of each step, the steps and
    /// the substeps of split steps, and the switches crossed, to `sums`.
    ///
    /// With `LOCATED`, a step across which du1/dt − du2/dt changes sign against its mode is
    /// split at the instant the relative velocity vanishes (found by regula falsi on Newmark
    /// substeps), and the rest of the step is taken in the other mode. The coupling force
    /// λ(du1/dt − du2/dt) is zero at that instant, so the accelerations stay consistent.
    ///
    /// Calls `segment` for each run of whole steps in one mode and for each split step, in
    /// order, so that the steady-state solver can build the period map's Jacobian.
    ///
    /// Never inlined: `Penalty::advance` instantiates it four ways (two rules, with and
    /// without a record), and inlined into that one function the step loop compiled about 50 %
    /// slower natively (SWEEP-120 14.3 ms against 9.0 ms); on its own it is the tight loop it
    /// was when the rule was a type parameter. The .wasm's speed is the same either way.
    #[inline(never)]
    pub(crate) fn advance<const LOCATED: bool>(
        &self,
        state: &mut State,
        steps: u64,
        sums: &mut Integrals,
        mut segment: impl FnMut(Segment),
    ) {
        let mut run_mode = state.v1 > state.v2;
        let mut run_len = 0u64;
        let mut rule = Trapezoid::open(state);
        for _ in 0..steps {
            let before = *state;
            let engaged = self.step(state);
            if LOCATED && (state.v1 > state.v2) != engaged {
                rule.close(&before, run_len > 0 && run_mode);
                let theta = self.split_step(&before, state, engaged, sums);
                rule.reopen(state);
                if run_len > 0 {
                    segment(Segment::Run {
                        engaged: run_mode,
                        steps: run_len,
                    });
                    run_len = 0;
                }
                segment(Segment::Split { engaged, theta });
                continue;
            }
            let engaged_run = run_len > 0 && run_mode;
            if engaged != run_mode && run_len > 0 {
                segment(Segment::Run {
                    engaged: run_mode,
                    steps: run_len,
                });
                run_len = 0;
            }
            rule.add_step(&before, state, engaged, engaged_run);
            run_mode = engaged;
            run_len += 1;
        }
        rule.close(state, run_len > 0 && run_mode);
        rule.finish(sums, self.dt);
        sums.steps += steps;
        if run_len > 0 {
            segment(Segment::Run {
                engaged: run_mode,
                steps: run_len,
            });
        }
    }

    /// Redoes the step from `before` as two substeps split where the relative velocity
    /// vanishes, the first in mode `engaged`, the second in the other; `after` holds the plain
    /// step on entry (its load phase is kept, so the time grid stays exact) and the split
    /// result on return. Returns θ, the split point as a fraction of dt.
    #[cold]
    fn split_step(
        &self,
        before: &State,
        after: &mut State,
        engaged: bool,
        acc: &mut Integrals,
    ) -> f64 {
        // The switching function is the relative velocity, signed to turn positive where the
        // mode must change.
        let sign = if engaged { -1.0 } else { 1.0 };
        let g = |s: &State| sign * (s.v1 - s.v2);
        let (theta, iterations) = super::root::locate_crossing(
            |theta| {
                let s = self.substep(before, theta * self.dt, engaged);
                (g(&s), (s.v1 > s.v2) != engaged)
            },
            g(before),
            g(after),
        );
        // The plain step that found the crossing is counted with the whole steps; the search's
        // substeps and the two that replace it are counted here.
        acc.steps += iterations + 2;
        acc.switches += 1;
        let mid = self.substep(before, theta * self.dt, engaged);
        let mut end = self.substep(&mid, (1.0 - theta) * self.dt, !engaged);
        end.t = after.t;
        end.sin = after.sin;
        end.cos = after.cos;
        acc.add_piece(before, &mid, 0.5 * theta * self.dt, engaged);
        acc.add_piece(&mid, &end, 0.5 * (1.0 - theta) * self.dt, !engaged);
        *after = end;
        theta
    }

    /// The inverse of the system matrix M + h/2·Cₛ + h²/4·K of a step of size `h`, row-major.
    fn system_inverse(&self, m: &Mode, h: f64) -> [f64; 4] {
        let s11 = 1.0 + 0.5 * h * m.c11 + 0.25 * h * h * self.k11;
        let s12 = 0.5 * h * m.c12;
        let s22 = self.mu + 0.5 * h * m.c22;
        let det = s11 * s22 - s12 * s12;
        [s22 / det, -s12 / det, -s12 / det, s11 / det]
    }

    /// One Newmark step of arbitrary size `h` in the given mode, its system matrix inverted on
    /// the spot: used only to split the few steps in which the coupling switches.
    pub(crate) fn substep(&self, from: &State, h: f64, engaged: bool) -> State {
        let m = &self.modes[usize::from(engaged)];
        let t = from.t + h;
        let (sin, cos) = crate::math::sin_cos(self.omega * t);
        let k = self.newmark_step(m, &kinematics(from), h, self.amplitude * sin, self.f2);
        State {
            t,
            u1: k.u1,
            u2: k.u2,
            v1: k.v1,
            v2: k.v2,
            a1: k.a1,
            a2: k.a2,
            sin,
            cos,
        }
    }

    /// Newmark's step of size `h` in mode `m` under the loads (`load1`, `load2`) at its end:
    /// the predictors, the accelerations that satisfy the equations of motion there, the
    /// correctors.
    #[inline(always)]
    fn newmark_step(
        &self,
        m: &Mode,
        from: &Kinematics,
        h: f64,
        load1: f64,
        load2: f64,
    ) -> Kinematics {
        let p = from.predict(h);
        let (r1, r2) = self.residual(m, load1, load2, p.u1, p.v1, p.v2);
        let [i11, i12, i21, i22] = self.system_inverse(m, h);
        p.correct(i11 * r1 + i12 * r2, i21 * r1 + i22 * r2)
    }

    /// The matrix that maps (u1, v1, a1, v2, a2) before a step of size `h` in the given mode to
    /// the same quantities after it, the load left out: the linear part of the affine step,
    /// column by column the step of a unit state.
    pub(crate) fn step_matrix(&self, engaged: bool, h: f64) -> StepMatrix {
        let m = &self.modes[usize::from(engaged)];
        let mut out = StepMatrix::zeros();
        for j in 0..5 {
            let mut x = [0.0; 5];
            x[j] = 1.0;
            let unit = Kinematics {
                u1: x[0],
                u2: 0.0,
                v1: x[1],
                a1: x[2],
                v2: x[3],
                a2: x[4],
            };
            let k = self.newmark_step(m, &unit, h, 0.0, 0.0);
            for (r, v) in [k.u1, k.v1, k.a1, k.v2, k.a2].into_iter().enumerate() {
                out[(r, j)] = v;
            }
        }
        out
    }
}

/// The displacements, velocities and accelerations of a state.
#[inline(always)]
fn kinematics(s: &State) -> Kinematics {
    Kinematics {
        u1: s.u1,
        u2: s.u2,
        v1: s.v1,
        v2: s.v2,
        a1: s.a1,
        a2: s.a2,
    }
}

#[cfg(test)]
mod tests;
