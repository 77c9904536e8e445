//! Steady state: detected by comparing the state at successive period boundaries, optionally
//! reached sooner by Newton's method on the period map.
//!
//! u2 grows without bound, but u1, du1/dt and du2/dt are periodic in steady motion, so the
//! solver integrates whole periods T = 2π/ω (a whole number of steps each) and stops when those
//! three change by less than the tolerance, relative to their scale over the period. A fixed
//! number of periods (the paper's way) is available too.
//!
//! **Acceleration.** After a period the integrator may jump to the fixed point of its period
//! map (Newton's method; each integrator knows its own Jacobian: the product of the step
//! matrices for the penalty model, finite differences for the clutch's kinked map), and the
//! solver integrates the next period to *check*: convergence is still detected, never assumed.
//! A jump is refused when it is implausibly large, undone when the period that checks it does
//! not balance its energy, and where the period after a jump changes no less than the one
//! before it, the solver goes back and continues with plain periods, jumping again a little
//! later. After three such failures, or a refused jump, it waits until plain periods have
//! shrunk the change a hundredfold, nearer the orbit where Newton's linear model holds, and
//! tries again (three times at most).
//!
//! **Sparing the confirming period.** Where the integrator records the gradients of a period's
//! integrals with respect to its start (the exact one, for the penalty model), the period a
//! Newton step ends on gives the orbit's characteristics itself once Newton's quadratic
//! convergence puts the step's landing at rounding: corrected along the step to first order
//! and checked by their energy balance (see [`orbit_from`]).
//!
//! The work is counted in integration steps, substeps and the Jacobian's periods included, and
//! bounded by the step budget.

use crate::analysis::characteristics::Characteristics;
use crate::integrators::integrals::Integrals;
use crate::integrators::integrator::{Integrator, Jump, Point, Record, Task};
use crate::integrators::Reuse;
use crate::model::error::Error;
use crate::model::params::Params;
use crate::model::settings::Settings;

/// The scales of (u1, du1/dt, du2/dt) over a period: rms(du1/dt)/ω, rms(du1/dt), rms(du2/dt).
fn component_scales(sums: &Integrals, period: f64, omega: f64) -> [f64; 3] {
    let rms_v1 = (sums.v1_sq / period).sqrt();
    let rms_v2 = (sums.v2_sq / period).sqrt();
    [rms_v1 / omega, rms_v1, rms_v2]
}

/// The relative change of the periodic part between two boundaries, each component against
/// its scale over the period (the rms of du1/dt and du2/dt, and rms(du1/dt)/ω for u1), less
/// the [`RESOLUTION`] of the values compared.
fn relative_change(a: [f64; 3], b: [f64; 3], sums: &Integrals, period: f64, omega: f64) -> f64 {
    let scale = component_scales(sums, period, omega);
    (0..3)
        .map(|i| {
            let d = ((a[i] - b[i]).abs() - RESOLUTION * a[i].abs().max(b[i].abs())).max(0.0);
            if d == 0.0 {
                0.0
            } else {
                d / scale[i].max(f64::MIN_POSITIVE)
            }
        })
        .fold(0.0, f64::max)
}

/// The part of a difference that rounding alone can make, relative to the values compared:
/// 64 units in their last place. Where a component sits far off its own motion (u1 some
/// 2,300 off its spring's rest against an oscillation of 0.02, n1 = 0.002), the rounding of
/// its value alone is 2.6e-11 of its scale, and a search measured to 1e-12 against that scale
/// could never settle; a difference of a few ulps says nothing of the motion either way.
const RESOLUTION: f64 = 64.0 * f64::EPSILON;

/// The periodic part compared between boundaries: (u1, du1/dt, du2/dt).
fn periodic_part(p: Point) -> [f64; 3] {
    [p.u1, p.v1, p.v2]
}

/// Runs `integrator` to steady state (or for a fixed number of periods) from `start`, or from
/// the initial conditions, and returns the characteristics of the last period and the state
/// it ended in.
pub(crate) fn solve<I: Integrator>(
    integrator: &I,
    settings: &Settings,
    start: Option<I::State>,
) -> Result<(Characteristics, I::State), Error> {
    let (params, omega) = (integrator.params(), integrator.omega());
    let n = integrator.steps_per_period();
    // The budget counts work: Newmark's steps, the exact method's evaluations (whose scan a
    // stiff spring against a slow load makes millions a period, on one step of its grid).
    let work = (integrator.work_per_period().ceil() as u64).max(1);
    let budget_periods = (settings.max_steps / work).min(u64::from(u32::MAX)) as u32;
    let max_periods = match settings.periods {
        Some(p) => {
            if u64::from(p).saturating_mul(work) > settings.max_steps {
                return Err(Error::StepBudget {
                    needed: p as f64 * work as f64,
                    budget: settings.max_steps,
                });
            }
            p
        }
        None => settings.max_periods.min(budget_periods),
    };
    if max_periods == 0 {
        return Err(Error::StepBudget {
            needed: work as f64,
            budget: settings.max_steps,
        });
    }
    let period = 2.0 * std::f64::consts::PI / omega;
    let mut state = start.unwrap_or_else(|| integrator.initial());
    let mut accelerate = settings.accelerate && settings.periods.is_none();
    let mut record = I::Record::default();
    let mut last_change = f64::INFINITY;
    // The size of the Newton step the period before jumped by, the one before it, and this
    // period's: Newton's history, forgotten where a jump is undone.
    let (mut last_step, mut step_before, mut jumped_by) = (None, None, None);
    // The state a jump started from, kept until the period after it confirms the jump.
    let mut pre_jump: Option<I::State> = None;
    // The integrals of the last period that computed them (see `skip_integrals` below).
    let mut scale: Option<Integrals> = None;
    // Periods integrated only to build a Jacobian count as periods done, and every step taken
    // (substeps included) as work: the budget bounds the work, not only the whole steps.
    let mut extra = 0u32;
    let mut work = 0u64;
    // Jumps that failed to bring the boundaries closer, and periods to wait before the next.
    let (mut failed_jumps, mut wait) = (0u32, 0u32);
    // Where plain periods took over (after MAX_FAILED_JUMPS failures, or an implausible
    // jump), the change below which jumping is tried again, and how many such rounds are left.
    let (mut retry_below, mut retries) = (None::<f64>, MAX_RETRIES);
    for k in 1..=max_periods {
        let before = state;
        let mut sums = Integrals::default();
        record.clear();
        let candidate = may_settle_by_correction(last_step, step_before);
        if candidate {
            record.want_gradients();
        }
        // A period the search cannot end on by its correction needs its integrals only as the
        // scale of its change, and the last period's serve; where the integrator can leave
        // them out, it does (should the period end the search all the same, it is integrated
        // again with them, below).
        let skipped = accelerate && !candidate && scale.is_some() && record.skip_integrals();
        integrator.period(&mut state, &mut sums, accelerate.then_some(&mut record));
        work += sums.steps;
        if !skipped {
            scale = Some(sums);
        }
        let scale_sums = scale.unwrap_or(sums);
        let (from, to) = (integrator.point(&before), integrator.point(&state));
        let change = relative_change(
            periodic_part(from),
            periodic_part(to),
            &scale_sums,
            period,
            omega,
        );
        // The Newton step from the period's start, where it may decide convergence: only
        // from a record of the period, and where the jump is made (same mode at both ends).
        // The probe is kept: the jump below, from the same state and record, is this one.
        let probe = (accelerate && integrator.settles_by_newton_step()).then(|| {
            let mut probe = state;
            (integrator.jump(&before, &mut probe, &record), probe)
        });
        let step = match probe {
            Some((Jump::Done { .. }, probe)) => Some(relative_change(
                periodic_part(from),
                periodic_part(integrator.point(&probe)),
                &scale_sums,
                period,
                omega,
            )),
            _ => None,
        };
        if let (Some((Jump::Done { .. }, probe)), Some(step), false) = (&probe, step, skipped) {
            let steps = (step, last_step);
            if let Some(mut c) = orbit_from(integrator, &record, &sums, (from, to), probe, steps) {
                c.periods = k + extra;
                c.steps = work;
                return Ok((c, *probe));
            }
        }
        let converged = integrator.settled(change, last_change, settings.tolerance, step);
        let out_of_work = work >= settings.max_steps && settings.periods.is_none();
        // A fixed number of periods (the paper's way) is integrated in full, converged or not.
        let done = converged && settings.periods.is_none();
        if done || k == max_periods || out_of_work || !change.is_finite() {
            if skipped {
                // The period left its integrals out: integrate it again, as it was, with
                // them (its motion is the same to the bit without a record).
                (state, sums) = (before, Integrals::default());
                integrator.period(&mut state, &mut sums, None);
                work += sums.steps;
            }
            // A dt-free integrator reports no time step (NaN) and no steps per period.
            let (dt, per_period) = match integrator.time_step() {
                Some(dt) => (dt, n),
                None => (f64::NAN, 0),
            };
            let mut c = Characteristics::from_period(
                params,
                omega,
                &sums,
                to.u2 - from.u2,
                dt,
                per_period,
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
            c.steps = work;
            c.converged = converged;
            c.change = change;
            return Ok((c, state));
        }
        if let Some(origin) = pre_jump.take() {
            if change >= last_change {
                // The jump did not bring the boundaries closer (the switches moved, or the map
                // is not as linear here as Newton assumes): go back to where it started, let
                // plain periods bring the state nearer, then try again, a little later each
                // time; after MAX_FAILED_JUMPS failures, plain periods until they have
                // shrunk the change by RETRY_FACTOR (see below).
                state = origin;
                failed_jumps += 1;
                wait = failed_jumps;
                if failed_jumps >= MAX_FAILED_JUMPS {
                    accelerate = false;
                    retry_below = set_aside(last_change, &mut retries);
                }
                // The steps before no longer tell how near the orbit this start is.
                (last_step, step_before, jumped_by) = (None, None, None);
                continue;
            }
        }
        if accelerate && wait > 0 {
            wait -= 1;
        } else if accelerate {
            // Plain periods shrink the change by about change/last_change each; where they
            // would reach the tolerance in no more periods than a jump costs, jumping is waste.
            let ratio = change / last_change;
            let plain_periods =
                crate::math::ln(settings.tolerance / change) / crate::math::ln(ratio);
            let cost = integrator.jump_cost();
            let worth_it = cost == 0 || (ratio < 1.0 && plain_periods > f64::from(cost + 1));
            if worth_it {
                let origin = state;
                let jumped = match probe {
                    Some((jumped, probe)) => {
                        state = probe;
                        jumped
                    }
                    None => integrator.jump(&before, &mut state, &record),
                };
                jumped_by = step;
                match jumped {
                    Jump::Done {
                        extra_periods,
                        extra_steps,
                    } => {
                        extra += extra_periods;
                        work += extra_steps;
                        if plausible_jump(
                            params,
                            &periodic_part(integrator.point(&origin)),
                            &periodic_part(integrator.point(&state)),
                            &scale_sums,
                            period,
                            omega,
                        ) {
                            pre_jump = Some(origin);
                        } else {
                            // Nearer the orbit the step is smaller: try again there.
                            state = origin;
                            accelerate = false;
                            retry_below = set_aside(change, &mut retries);
                        }
                    }
                    Jump::Skipped {
                        extra_periods,
                        extra_steps,
                    } => {
                        extra += extra_periods;
                        work += extra_steps;
                    }
                    Jump::Impossible => accelerate = false,
                }
            }
        }
        last_change = change;
        step_before = last_step;
        last_step = jumped_by.take();
        // Jumps failed far from the orbit, where the switches move with the start (or one
        // would have gone implausibly far); plain periods have brought the state much nearer
        // since, where Newton's linear model holds: one more round, ended by its first failure.
        if retry_below.is_some_and(|r| change < r) {
            retry_below = None;
            accelerate = true;
            failed_jumps = MAX_FAILED_JUMPS - 1;
            wait = 0;
        }
    }
    unreachable!("the loop returns at its last period")
}

/// Whether the coming period may end the search by [`orbit_from`], so that its gradients are
/// worth recording: where the period before jumped by `last` (the one before it by `before`),
/// Newton's quadratic convergence puts the coming step near C·`last`², C = `last`/`before`²
/// (1 before there are two), and its prediction C·step³/`last`² within a hundred times
/// [`CORRECTED_LIMIT`].
fn may_settle_by_correction(last: Option<f64>, before: Option<f64>) -> bool {
    let Some(last) = last else {
        return false;
    };
    let c = before.map_or(1.0, |b| last / (b * b));
    let step = c * last * last;
    step * step * step / (last * last) <= 100.0 * CORRECTED_LIMIT
}

/// How near the periodic orbit, relative to each component's scale, a Newton step must land
/// (as its quadratic convergence predicts it) for the period's first-order correction to stand
/// for the orbit's characteristics. Measured on SWEEP-120 and in the tests below: 1e-14 would
/// spare 2.4 % of the periods but leave a dissipation 2e-13 from the period it spares.
const CORRECTED_LIMIT: f64 = 1e-15;

/// The largest relative energy-balance residual a corrected period may keep: the balance
/// holds on the orbit, so the correction of each integral is checked against the others'.
const CORRECTED_RESIDUAL: f64 = 1e-12;

/// The characteristics of the periodic orbit from the period just integrated, where a Newton
/// step of relative size `step` from its start lands on the orbit to within [`CORRECTED_LIMIT`]
/// and the integrator can correct the period's integrals to first order for that step.
///
/// Why: Newton's method converges quadratically, so once the period before jumped by
/// `last_step`, this period's start is some C·`last_step`² from the orbit and the step from
/// it lands some C·`step`² away, C = `step`/`last_step`². Where that is at rounding, the orbit
/// is known as well as one more period would show it, and its characteristics differ from
/// this period's by their gradient along the step, which the exact integrator records: the
/// period that would only confirm the orbit is spared. The energy balance of the corrected
/// integrals checks the correction; where it fails, the search goes on as before.
fn orbit_from<I: Integrator>(
    integrator: &I,
    record: &I::Record,
    sums: &Integrals,
    (from, to): (Point, Point),
    probe: &I::State,
    (step, last_step): (f64, Option<f64>),
) -> Option<Characteristics> {
    let last = last_step.filter(|&l| l > step)?;
    let predicted = step / (last * last) * step * step;
    // (NaN fails both tests.)
    if predicted.is_nan() || predicted > CORRECTED_LIMIT {
        return None;
    }
    let jumped = integrator.point(probe);
    let shift = [
        jumped.u1 - from.u1,
        jumped.v1 - from.v1,
        jumped.v2 - from.v2,
    ];
    let (delta, drift) = integrator.corrected(record, shift)?;
    let corrected = Integrals {
        v1_sin: sums.v1_sin + delta.v1_sin,
        v1_sq: sums.v1_sq + delta.v1_sq,
        v2_sq: sums.v2_sq + delta.v2_sq,
        w_sq_engaged: sums.w_sq_engaged + delta.w_sq_engaged,
        engaged_time: sums.engaged_time + delta.engaged_time,
        ..*sums
    };
    let (params, omega) = (integrator.params(), integrator.omega());
    let mut c = Characteristics::from_period(
        params,
        omega,
        &corrected,
        to.u2 - from.u2 + drift,
        f64::NAN,
        0,
        integrator.chatter_bound(),
    );
    if c.energy_residual.is_nan() || c.energy_residual.abs() > CORRECTED_RESIDUAL {
        return None;
    }
    c.converged = true;
    c.change = predicted;
    Some(c)
}

/// Jumps that may fail to bring the boundaries closer before the solver stops jumping.
const MAX_FAILED_JUMPS: u32 = 3;

/// How many times jumping is taken up again after [`MAX_FAILED_JUMPS`] failures or a refused
/// jump, each time once plain periods have shrunk the change by [`RETRY_FACTOR`] since; each
/// round costs at most one failed jump. (On 3,000 random parameter sets over the page's ranges
/// ten rounds took no fewer periods than three.)
const MAX_RETRIES: u32 = 3;

/// Jumping set aside until plain periods have shrunk the change from `change` by
/// [`RETRY_FACTOR`], where rounds are left (else for good): the change to retry below.
fn set_aside(change: f64, retries: &mut u32) -> Option<f64> {
    (*retries > 0).then(|| {
        *retries -= 1;
        change * RETRY_FACTOR
    })
}

/// The factor by which plain periods must shrink the change before jumping is tried again.
/// Measured on 3,000 random parameter sets over the page's ranges, the exact penalty model's
/// periods in all: 16,870 at 0.3 (too near the failure, it fails again), 15,824 at 0.1,
/// 15,941 at 1e-2 (kept, for the margin), 16,166 at 1e-3, 18,688 without retries (up to 936
/// periods for one set against 299, whose energy residual, converged by contraction alone to
/// the tolerance, read 3e-11 against 2e-13 at worst with retries).
const RETRY_FACTOR: f64 = 1e-2;

/// The largest relative energy-balance residual accepted on the period that confirms a jump.
const JUMP_RESIDUAL_LIMIT: f64 = 1e-3;

/// How many times its scale over the period a jump may move any component of the state.
const JUMP_LIMIT: f64 = 100.0;

/// Whether a Newton jump from `from` to `to` stays within [`JUMP_LIMIT`] times the scale of
/// each component (its rms over the period just integrated, or its own size if larger). Far
/// larger jumps come from a nearly singular Jacobian, as when h2 ≈ 0 leaves mass 2 almost
/// without relaxation.
///
/// The orbit's offsets have physical scales of their own, which one period's motion need not
/// show, and the jump there is far but true: du2/dt's scale is at least |f2|/h2, the speed at
/// which the constant force alone balances mass 2's friction (where h2 is small the orbit's
/// du2/dt lies near it: h2·mean du2/dt is f2 plus the coupling's mean push), and u1's at least
/// |f2|/n1², the spring's deflection under that force (where n1 is small the coupling's mean
/// push, f2's order, sets mass 1 far off its spring's rest). Measured on 3,000 random sets over
/// the page's whole ranges, exact method, penalty and clutch: with both and the retry after a
/// refused jump, 13 of the 6,000 searches end unconverged at the period limit instead of 47,
/// in 130,069 periods instead of 317,841; nothing changes over the ranges the property tests
/// draw from.
fn plausible_jump(
    params: &Params,
    from: &[f64; 3],
    to: &[f64; 3],
    sums: &Integrals,
    period: f64,
    omega: f64,
) -> bool {
    let mut scale = component_scales(sums, period, omega);
    if params.n1 > 0.0 {
        scale[0] = scale[0].max((params.f2 / (params.n1 * params.n1)).abs());
    }
    if params.h2 > 0.0 {
        scale[2] = scale[2].max((params.f2 / params.h2).abs());
    }
    (0..3).all(|i| (to[i] - from[i]).abs() <= JUMP_LIMIT * scale[i].max(from[i].abs()))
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
    characteristics_reusing(params, omega, settings, warm, &mut Reuse::default())
}

/// As [`characteristics_from`], the integrator built from what the previous point of a sweep
/// or a map's row left in `reuse` (see `integrators::Reuse`).
pub(crate) fn characteristics_reusing(
    params: &Params,
    omega: f64,
    settings: &Settings,
    warm: Option<WarmStart>,
    reuse: &mut Reuse,
) -> Result<(Characteristics, WarmStart), Error> {
    let task = Steady { settings, warm };
    crate::integrators::run_reusing(params, omega, settings, task, reuse)
}

/// Steady state as a computation any integrator can run.
struct Steady<'a> {
    settings: &'a Settings,
    warm: Option<WarmStart>,
}

impl Task for Steady<'_> {
    type Output = (Characteristics, WarmStart);

    fn run<I: Integrator>(self, integrator: &I) -> Result<Self::Output, Error> {
        let start = self.warm.map(|[u1, u2, v1, v2]| {
            integrator.start(Point {
                t: 0.0,
                u1,
                u2,
                v1,
                v2,
            })
        });
        let (c, end) = solve(integrator, self.settings, start)?;
        let p = integrator.point(&end);
        Ok((c, [p.u1, p.u2, p.v1, p.v2]))
    }
}

#[cfg(test)]
mod tests;
