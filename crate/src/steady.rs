//! Steady state: detected by comparing the state at successive period boundaries, optionally
//! reached sooner by Newton's method on the period map.
//!
//! u2 grows without bound, but u1, du1/dt and du2/dt are periodic in steady motion, so the
//! solver integrates whole periods T = 2π/ω (a whole number of steps each) and stops when those
//! three change by less than the tolerance, relative to their scale over the period. A fixed
//! number of periods (the paper's way) is available too.
//!
//! **Acceleration.** With the coupling mode fixed, one Newmark step is an affine map of
//! x = (u1, du1/dt, d²u1/dt², du2/dt, d²u2/dt²), so a period is the affine map
//! x ↦ Φx + c, Φ the product of the step matrices of its mode runs (powers of two 5×5
//! matrices, cheap to form). After a period from x₀ to x₁ the fixed point is
//! x* = x₀ + (I − Φ)⁻¹(x₁ − x₀); the solver jumps there and integrates the next period to
//! *check*: convergence is still detected, never assumed. The coupling force vanishes where the
//! mode switches, so the split steps change Φ only slightly and Newton still converges fast.
//! Should a jump not reduce the change, the solver falls back to plain periods.
//!
//! The ideal clutch's period map has true kinks where the masses lock (the acceleration jumps
//! there), so its Jacobian is built by finite differences instead, two or three extra periods
//! per jump, counted in the reported work.

use nalgebra::SVector;

use crate::characteristics::Characteristics;
use crate::error::Error;
use crate::integrals::Integrals;
use crate::model::Params;
use crate::newmark::{Segment, StepMatrix, Stepper};
use crate::settings::{Settings, SwitchRule};

/// One period integrator: the penalty model or the ideal clutch.
pub(crate) trait Periodic {
    /// The integrator's full state.
    type State: Copy;
    /// Steps per period.
    fn steps_per_period(&self) -> u64;
    /// The time step.
    fn dt(&self) -> f64;
    /// The chatter bound reported with the results.
    fn chatter_bound(&self) -> f64;
    /// The state at t = 0 from the initial conditions.
    fn initial(&self) -> Self::State;
    /// Integrates one period, adding its integrals to `sums` and, when `runs` is given,
    /// recording its mode runs. The load phase is reset exactly at the boundary.
    fn period(
        &self,
        state: &mut Self::State,
        sums: &mut Integrals,
        runs: Option<&mut Vec<Segment>>,
    );
    /// (u1, du1/dt, du2/dt): the periodic part compared between boundaries.
    fn periodic_part(&self, state: &Self::State) -> [f64; 3];
    /// The displacement of mass 2.
    fn u2(&self, state: &Self::State) -> f64;
    /// Periods a jump integrates besides the one it follows (0 where the Jacobian comes free).
    fn jump_cost(&self) -> u32;
    /// Jumps from `after` (reached from `before` over one period with the given mode runs) to
    /// the fixed point of the period map, or says why not.
    fn jump(&self, before: &Self::State, after: &mut Self::State, runs: &[Segment]) -> Jump;
}

/// The outcome of a Newton jump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Jump {
    /// Jumped; `extra_periods` periods were integrated to build the Jacobian.
    Done { extra_periods: u32 },
    /// Not this time (the coupling mode at the boundary is still changing); try next period.
    Skipped { extra_periods: u32 },
    /// The map's Jacobian is singular or the jump not finite: continue with plain periods.
    Impossible,
}

/// The scales of (u1, du1/dt, du2/dt) over a period: rms(du1/dt)/ω, rms(du1/dt), rms(du2/dt).
fn component_scales(sums: &Integrals, period: f64, omega: f64) -> [f64; 3] {
    let rms_v1 = (sums.v1_sq / period).sqrt();
    let rms_v2 = (sums.v2_sq / period).sqrt();
    [rms_v1 / omega, rms_v1, rms_v2]
}

/// The relative change of the periodic part between two boundaries, each component against
/// its scale over the period (the rms of du1/dt and du2/dt, and rms(du1/dt)/ω for u1).
fn relative_change(a: [f64; 3], b: [f64; 3], sums: &Integrals, period: f64, omega: f64) -> f64 {
    let scale = component_scales(sums, period, omega);
    (0..3)
        .map(|i| {
            let d = (a[i] - b[i]).abs();
            if d == 0.0 {
                0.0
            } else {
                d / scale[i].max(f64::MIN_POSITIVE)
            }
        })
        .fold(0.0, f64::max)
}

/// Runs `integrator` to steady state (or for a fixed number of periods) and returns the
/// characteristics of the last period.
pub(crate) fn solve<P: Periodic>(
    integrator: &P,
    params: &Params,
    omega: f64,
    settings: &Settings,
    start: Option<P::State>,
) -> Result<(Characteristics, P::State), Error> {
    let n = integrator.steps_per_period();
    let budget_periods = (settings.max_steps / n.max(1)).min(u64::from(u32::MAX)) as u32;
    let max_periods = match settings.periods {
        Some(p) => {
            if u64::from(p) * n > settings.max_steps {
                return Err(Error::StepBudget {
                    needed: p as f64 * n as f64,
                    budget: settings.max_steps,
                });
            }
            p
        }
        None => settings.max_periods.min(budget_periods),
    };
    if max_periods == 0 {
        return Err(Error::StepBudget {
            needed: n as f64,
            budget: settings.max_steps,
        });
    }
    let period = 2.0 * std::f64::consts::PI / omega;
    let mut state = start.unwrap_or_else(|| integrator.initial());
    let mut accelerate = settings.accelerate && settings.periods.is_none();
    let mut runs = Vec::new();
    let mut last_change = f64::INFINITY;
    // The state a jump started from, kept until the period after it confirms the jump.
    let mut pre_jump: Option<P::State> = None;
    // Periods integrated only to build a Jacobian count as work done, and so do the substeps
    // of split steps: the budget bounds the work, not only the whole steps.
    let mut extra = 0u32;
    let mut work = 0u64;
    for k in 1..=max_periods {
        let before = state;
        let mut sums = Integrals::default();
        runs.clear();
        integrator.period(&mut state, &mut sums, accelerate.then_some(&mut runs));
        work += n + sums.substeps;
        let change = relative_change(
            integrator.periodic_part(&before),
            integrator.periodic_part(&state),
            &sums,
            period,
            omega,
        );
        let converged = change <= settings.tolerance;
        let out_of_work = work >= settings.max_steps && settings.periods.is_none();
        if converged || k == max_periods || out_of_work || !change.is_finite() {
            let drift = integrator.u2(&state) - integrator.u2(&before);
            let mut c = Characteristics::from_period(
                params,
                omega,
                &sums,
                drift,
                integrator.dt(),
                n,
                integrator.chatter_bound(),
            );
            // A jump through a nearly singular Jacobian can land on a state that repeats only
            // because it is absurdly large; the energy balance gives it away. Go back to where
            // the jump started and continue with plain periods.
            if let Some(origin) = pre_jump.filter(|_| converged && !out_of_work && k < max_periods)
            {
                if c.energy_residual.is_nan() || c.energy_residual.abs() > JUMP_RESIDUAL_LIMIT {
                    state = origin;
                    accelerate = false;
                    pre_jump = None;
                    continue;
                }
            }
            c.periods = k + extra;
            c.steps = u64::from(k + extra) * n;
            c.converged = converged;
            c.change = change;
            return Ok((c, state));
        }
        pre_jump = None;
        if accelerate {
            // Plain periods shrink the change by about change/last_change each; where they
            // would reach the tolerance in no more periods than a jump costs, jumping is waste.
            let ratio = change / last_change;
            let plain_periods =
                crate::math::ln(settings.tolerance / change) / crate::math::ln(ratio);
            let cost = integrator.jump_cost();
            let worth_it = cost == 0 || (ratio < 1.0 && plain_periods > f64::from(cost + 1));
            if worth_it {
                let origin = state;
                match integrator.jump(&before, &mut state, &runs) {
                    Jump::Done { extra_periods } => {
                        extra += extra_periods;
                        work += u64::from(extra_periods) * n;
                        if plausible_jump(
                            &integrator.periodic_part(&origin),
                            &integrator.periodic_part(&state),
                            &sums,
                            period,
                            omega,
                        ) {
                            pre_jump = Some(origin);
                        } else {
                            state = origin;
                            accelerate = false;
                        }
                    }
                    Jump::Skipped { extra_periods } => {
                        extra += extra_periods;
                        work += u64::from(extra_periods) * n;
                    }
                    Jump::Impossible => accelerate = false,
                }
            }
        }
        last_change = change;
    }
    unreachable!("the loop returns at its last period")
}

/// The largest relative energy-balance residual accepted on the period that confirms a jump.
const JUMP_RESIDUAL_LIMIT: f64 = 1e-3;

/// How many times its scale over the period a jump may move any component of the state.
const JUMP_LIMIT: f64 = 100.0;

/// Whether a Newton jump from `from` to `to` stays within [`JUMP_LIMIT`] times the scale of
/// each component (its rms over the period just integrated, or its own size if larger). Far
/// larger jumps come from a nearly singular Jacobian, as when h2 ≈ 0 leaves mass 2 almost
/// without relaxation.
fn plausible_jump(
    from: &[f64; 3],
    to: &[f64; 3],
    sums: &Integrals,
    period: f64,
    omega: f64,
) -> bool {
    let scale = component_scales(sums, period, omega);
    (0..3).all(|i| (to[i] - from[i]).abs() <= JUMP_LIMIT * scale[i].max(from[i].abs()))
}

/// The penalty model as a period integrator.
pub(crate) struct Penalty {
    pub(crate) stepper: Stepper,
    pub(crate) params: Params,
    pub(crate) steps: u64,
    pub(crate) rule: SwitchRule,
}

impl Penalty {
    /// Validates the input and builds the integrator for one ω.
    pub(crate) fn new(params: &Params, omega: f64, settings: &Settings) -> Result<Self, Error> {
        let (steps, dt) = settings.time_grid(params, omega)?;
        Ok(Self {
            stepper: Stepper::new(params, omega, dt),
            params: *params,
            steps,
            rule: settings.switch_rule,
        })
    }
}

type Vector5 = SVector<f64, 5>;

fn dynamic_part(s: &crate::newmark::State) -> Vector5 {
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

impl Periodic for Penalty {
    type State = crate::newmark::State;

    fn jump_cost(&self) -> u32 {
        0
    }

    fn steps_per_period(&self) -> u64 {
        self.steps
    }

    fn dt(&self) -> f64 {
        self.stepper.dt
    }

    fn chatter_bound(&self) -> f64 {
        self.params.chatter_bound()
    }

    fn initial(&self) -> Self::State {
        let i = self.params.initial;
        self.stepper.start(0.0, i.u1, i.u2, i.v1, i.v2)
    }

    fn period(
        &self,
        state: &mut Self::State,
        sums: &mut Integrals,
        runs: Option<&mut Vec<Segment>>,
    ) {
        let t_end = state.t + 2.0 * std::f64::consts::PI / self.stepper.omega;
        match (runs, self.rule) {
            (Some(r), SwitchRule::Located) => {
                self.stepper
                    .advance::<true>(state, self.steps, sums, |seg| r.push(seg))
            }
            (Some(r), SwitchRule::StepStart) => {
                self.stepper
                    .advance::<false>(state, self.steps, sums, |seg| r.push(seg))
            }
            (None, SwitchRule::Located) => {
                self.stepper
                    .advance::<true>(state, self.steps, sums, |_| {})
            }
            (None, SwitchRule::StepStart) => {
                self.stepper
                    .advance::<false>(state, self.steps, sums, |_| {})
            }
        }
        // Whole periods keep the load phase at zero; resetting it removes the recurrence's drift.
        state.t = t_end;
        state.sin = 0.0;
        state.cos = 1.0;
    }

    fn periodic_part(&self, s: &Self::State) -> [f64; 3] {
        [s.u1, s.v1, s.v2]
    }

    fn u2(&self, s: &Self::State) -> f64 {
        s.u2
    }

    fn jump(&self, before: &Self::State, after: &mut Self::State, runs: &[Segment]) -> Jump {
        let dt = self.stepper.dt;
        let whole = [
            self.stepper.step_matrix(false, dt),
            self.stepper.step_matrix(true, dt),
        ];
        // A split step is the product of its two substeps, θ held fixed: the coupling force is
        // zero at the split, so moving θ changes the end state only to second order.
        let phi = runs
            .iter()
            .fold(StepMatrix::identity(), |acc, seg| match *seg {
                Segment::Run { engaged, steps } => power(&whole[usize::from(engaged)], steps) * acc,
                Segment::Split { engaged, theta } => {
                    self.stepper.step_matrix(!engaged, (1.0 - theta) * dt)
                        * self.stepper.step_matrix(engaged, theta * dt)
                        * acc
                }
            });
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
        Jump::Done { extra_periods: 0 }
    }
}

/// A steady state carried from one ω of a sweep to the next: (u1, u2, du1/dt, du2/dt) at a
/// period boundary, where the load's phase is zero whatever ω.
pub type WarmStart = [f64; 4];

/// The characteristics of the penalty or clutch model at one ω over its steady period.
pub fn characteristics(
    params: &Params,
    omega: f64,
    settings: &Settings,
) -> Result<Characteristics, Error> {
    characteristics_from(params, omega, settings, None).map(|(c, _)| c)
}

/// As [`characteristics`], starting from `warm` instead of the initial conditions when given;
/// also returns the final period-boundary state, to warm-start a neighbouring ω.
pub fn characteristics_from(
    params: &Params,
    omega: f64,
    settings: &Settings,
    warm: Option<WarmStart>,
) -> Result<(Characteristics, WarmStart), Error> {
    match settings.model {
        crate::settings::Model::Penalty => {
            let p = Penalty::new(params, omega, settings)?;
            let start = warm.map(|[u1, u2, v1, v2]| p.stepper.start(0.0, u1, u2, v1, v2));
            let (c, s) = solve(&p, params, omega, settings, start)?;
            Ok((c, [s.u1, s.u2, s.v1, s.v2]))
        }
        crate::settings::Model::Clutch => {
            let cl = crate::clutch::Clutch::new(params, omega, settings)?;
            let start = warm.map(|[u1, u2, v1, v2]| cl.start(0.0, u1, u2, v1, v2));
            let (c, s) = solve(&cl, params, omega, settings, start)?;
            Ok((c, [s.u1, s.u2, s.v1, s.v2]))
        }
    }
}
