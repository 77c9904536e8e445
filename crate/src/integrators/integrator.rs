//! The one interface every integrator of the model implements, so that steady state, time
//! histories and sweeps are written once (in `analysis`) for all of them.
//!
//! An integrator advances a state over a time grid of a whole number of steps per period
//! T = 2π/ω, adds the integrals of the characteristics to an [`Integrals`], counts its steps,
//! records what Newton's method on the period map needs, and makes the Newton jump itself,
//! since only it knows its period map's Jacobian.

use super::integrals::Integrals;
use crate::model::error::Error;
use crate::model::params::Params;

/// Displacements and velocities of both masses at time `t`: what every integrator's state
/// holds, whatever else it carries (accelerations, the load's phase, the coupling mode).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Point {
    pub(crate) t: f64,
    pub(crate) u1: f64,
    pub(crate) u2: f64,
    pub(crate) v1: f64,
    pub(crate) v2: f64,
}

/// What a period records for the Newton jump that may follow it.
pub(crate) trait Record: Default {
    /// Forgets the previous period's record.
    fn clear(&mut self);

    /// Asks the next period to record what [`Integrator::corrected`] needs, where the
    /// integrator can: it costs a good part of a period, so only for a period that may end
    /// the search.
    fn want_gradients(&mut self) {}

    /// Asks the next period to leave its integrals out (a period the search will not end on
    /// needs them only as the scale of its change, which an earlier period's serve), and says
    /// whether it will: only an integrator whose integrals are a good part of a period's cost
    /// and cost nothing of its motion does.
    fn skip_integrals(&mut self) -> bool {
        false
    }
}

/// Integrators whose Newton jump needs no record of the period.
impl Record for () {
    fn clear(&mut self) {}
}

/// The outcome of a Newton jump.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Jump {
    /// Jumped; `extra_periods` periods were integrated to build the Jacobian, taking
    /// `extra_steps` steps.
    Done {
        extra_periods: u32,
        extra_steps: u64,
    },
    /// Not this time (the coupling mode at the boundary is still changing); try next period.
    Skipped {
        extra_periods: u32,
        extra_steps: u64,
    },
    /// The map's Jacobian is singular or the jump not finite: continue with plain periods.
    Impossible,
}

/// An integrator of the model for one parameter set and frequency ω.
pub(crate) trait Integrator {
    /// The integrator's full state.
    type State: Copy;
    /// What a period records for the Newton jump.
    type Record: Record;

    /// The parameters integrated.
    fn params(&self) -> &Params;
    /// The excitation frequency ω.
    fn omega(&self) -> f64;
    /// Steps per period T = 2π/ω.
    fn steps_per_period(&self) -> u64;
    /// The time step, T divided by the steps per period.
    fn dt(&self) -> f64;
    /// The largest time step at which the coupling does not chatter (infinite where it cannot).
    fn chatter_bound(&self) -> f64;

    /// The work one period takes, in the units the step budget counts (`Integrals::steps`):
    /// its steps for a time-stepping integrator, an estimate of its evaluations of the motion
    /// for the exact one. A request is refused where this alone is over the budget.
    fn work_per_period(&self) -> f64 {
        self.steps_per_period() as f64
    }

    /// The integration time step, or `None` for an integrator that takes none (the exact one,
    /// whose grid only says where states are reported).
    fn time_step(&self) -> Option<f64> {
        Some(self.dt())
    }

    /// Whether a period whose boundary states changed by `change` (the period before by
    /// `last`) ends the search for the steady state with tolerance `tolerance`; `step` is the
    /// size of the Newton step from the period's start, on the same scale as `change`, where
    /// [`Integrator::settles_by_newton_step`] asks for it.
    fn settled(&self, change: f64, _last: f64, tolerance: f64, _step: Option<f64>) -> bool {
        change <= tolerance
    }

    /// Whether the size of the Newton step from a period's start may decide that the period
    /// is steady. Where the Jacobian is exact, that step is the distance from the period's
    /// start to the periodic orbit, to second order: a period that starts within the
    /// tolerance of the orbit is steady, and a further period only to see the change fall to
    /// rounding is not needed.
    fn settles_by_newton_step(&self) -> bool {
        false
    }

    /// The state at `p.t` with the given displacements and velocities, the rest (mode,
    /// accelerations) worked out from the equations of motion.
    fn start(&self, p: Point) -> Self::State;
    /// The displacements and velocities of a state.
    fn point(&self, s: &Self::State) -> Point;
    /// Whether the coupling acts at a state.
    fn engaged(&self, s: &Self::State) -> bool;

    /// Advances `steps` steps of the grid, adding their integrals, steps and switches to
    /// `sums` and, where `record` is given, what the Newton jump needs.
    fn advance(
        &self,
        s: &mut Self::State,
        steps: u64,
        sums: &mut Integrals,
        record: Option<&mut Self::Record>,
    );
    /// Puts a state that has just advanced one period exactly at the period's end `t_end`
    /// (removing the drift of the time and of the load's phase that the steps accumulate).
    fn end_period(&self, s: &mut Self::State, t_end: f64);

    /// Periods a jump integrates besides the one it follows (0 where the Jacobian comes free).
    fn jump_cost(&self) -> u32;
    /// Jumps from `after` (reached from `before` over one period, recorded in `record`) to the
    /// fixed point of the period map, or says why not.
    fn jump(&self, before: &Self::State, after: &mut Self::State, record: &Self::Record) -> Jump;

    /// How the period recorded in `record` would change, to first order, had it started
    /// `shift` away in (u1, v1, v2): the change of its integrals (steps, switches and all
    /// else that is not an integral left zero) and of u2's drift over it, or `None` where the
    /// record holds no gradients (see `analysis::steady`, which takes the periodic orbit's
    /// characteristics so from the period a Newton step ends on, sparing the period that
    /// would otherwise confirm it).
    fn corrected(&self, _record: &Self::Record, _shift: [f64; 3]) -> Option<(Integrals, f64)> {
        None
    }

    /// The state at t = 0 from the parameters' initial conditions (eq. 14).
    fn initial(&self) -> Self::State {
        let i = self.params().initial;
        self.start(Point {
            t: 0.0,
            u1: i.u1,
            u2: i.u2,
            v1: i.v1,
            v2: i.v2,
        })
    }

    /// Advances one whole period, ending exactly at its end.
    fn period(&self, s: &mut Self::State, sums: &mut Integrals, record: Option<&mut Self::Record>) {
        let t_end = self.point(s).t + 2.0 * std::f64::consts::PI / self.omega();
        self.advance(s, self.steps_per_period(), sums, record);
        self.end_period(s, t_end);
    }
}

/// A computation written once against [`Integrator`]; `integrators::run` runs it on the
/// integrator the settings choose.
pub(crate) trait Task {
    /// What the computation returns.
    type Output;
    /// Runs the computation with `integrator`.
    fn run<I: Integrator>(self, integrator: &I) -> Result<Self::Output, Error>;
}
