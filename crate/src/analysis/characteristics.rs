//! The characteristics of motion over one steady period, eqs. (8)–(12), and the energy balance.

use serde::{Deserialize, Serialize};

use crate::integrators::integrals::Integrals;
use crate::model::params::Params;

/// What the engine reports for one frequency ω: the paper's characteristics (8)–(12) over one
/// steady period T = 2π/ω, the work each damper dissipates in it, and how it was computed.
///
/// Sign convention: A_n = f2·∫du2/dt dt is the work of the constant force f2 on mass 2, so with
/// the paper's f2 > 0 (acting along the drift) it is positive; a load that resists the drift
/// has f2 < 0 and makes A_n and η negative. η = A_n / A_v exactly as eq. (12).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Characteristics {
    /// The excitation frequency ω.
    pub omega: f64,
    /// Mean velocity of mass 2 over the period, eq. (8).
    pub mean_v2: f64,
    /// Useful work A_n = f2 ∫_T du2/dt dt, eq. (10).
    pub a_n: f64,
    /// Work of the driving force A_v = a ∫_T du1/dt sin ωt dt, eq. (11).
    pub a_v: f64,
    /// Coefficient of useful operation η = A_n / A_v, eq. (12); NaN where A_v = 0.
    pub eta: f64,
    /// Work dissipated by h1 over the period, h1 ∫(du1/dt)² dt.
    pub dissipated_h1: f64,
    /// Work dissipated by h2 over the period, h2 ∫(du2/dt)² dt.
    pub dissipated_h2: f64,
    /// Work dissipated by the coupling over the period, λ ∫s(du1/dt − du2/dt)² dt (zero for the
    /// ideal clutch, which does not slip).
    pub dissipated_coupling: f64,
    /// Energy-balance residual over the period, relative to the work put in:
    /// (A_v + A_n − dissipated) / (|A_v| + |A_n|). It vanishes in an exact steady state, so it
    /// measures discretisation error and any remaining transient.
    pub energy_residual: f64,
    /// Periods integrated, the reported one included.
    pub periods: u32,
    /// Integration steps taken in all: whole steps and the substeps spent locating and crossing
    /// switches alike, the Jacobian's periods included (the count the step budget bounds).
    pub steps: u64,
    /// Whether the state at successive period boundaries agreed within the tolerance.
    pub converged: bool,
    /// The relative change of the period-boundary state over the reported period.
    pub change: f64,
    /// The time step used (T divided by a whole number of steps).
    pub dt: f64,
    /// Steps per period.
    pub steps_per_period: u64,
    /// The chatter bound on dt, 2/(λ(1 + 1/μ) + h1 + h2/μ): the paper's 2μ/(λ(1+μ)) sharpened
    /// by the frictions, the bound the automatic step keeps half under (infinite for λ = 0 or
    /// the ideal clutch).
    pub chatter_bound: f64,
    /// Fraction of the reported period during which the coupling was engaged.
    pub engaged_fraction: f64,
    /// Whether dt exceeded the chatter bound, so the coupling may have switched on and off
    /// every step instead of holding the masses together.
    pub dt_exceeds_chatter_bound: bool,
}

impl Characteristics {
    /// Builds the characteristics from one period's integrals and the drift of mass 2 over it.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_period(
        params: &Params,
        omega: f64,
        sums: &Integrals,
        u2_drift: f64,
        dt: f64,
        steps_per_period: u64,
        chatter_bound: f64,
    ) -> Self {
        let period = 2.0 * std::f64::consts::PI / omega;
        let a_n = params.f2 * u2_drift;
        let a_v = params.a * sums.v1_sin;
        let dissipated_h1 = params.h1 * sums.v1_sq;
        let dissipated_h2 = params.h2 * sums.v2_sq;
        let dissipated_coupling = params.lambda * sums.w_sq_engaged;
        let input = a_v.abs() + a_n.abs();
        let imbalance = a_v + a_n - dissipated_h1 - dissipated_h2 - dissipated_coupling;
        Self {
            omega,
            mean_v2: u2_drift / period,
            a_n,
            a_v,
            eta: if a_v == 0.0 { f64::NAN } else { a_n / a_v },
            dissipated_h1,
            dissipated_h2,
            dissipated_coupling,
            energy_residual: if input > 0.0 {
                imbalance / input
            } else {
                imbalance
            },
            periods: 0,
            steps: 0,
            converged: false,
            change: f64::NAN,
            dt,
            steps_per_period,
            chatter_bound,
            // The engaged time is a sum of pieces (steps, substeps, the stretches between
            // switches), which a coupling engaged all period long brings to the period only to
            // rounding: 1 + 5e-13 for one locked clutch (proptest). A fraction it is.
            engaged_fraction: (sums.engaged_time / period).clamp(0.0, 1.0),
            dt_exceeds_chatter_bound: dt > chatter_bound,
        }
    }

    /// Whether the time step exceeded the chatter bound, so the coupling may have switched on
    /// and off every step instead of holding the masses together.
    pub fn dt_exceeds_chatter_bound(&self) -> bool {
        self.dt_exceeds_chatter_bound
    }
}
