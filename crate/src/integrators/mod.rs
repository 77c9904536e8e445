//! The integrators of the model, behind one interface ([`integrator::Integrator`]): the
//! paper's penalty model by Newmark's method (`penalty.rs` on `newmark.rs`), the ideal
//! clutch (`clutch.rs`), and both models solved exactly, without a time step (`exact.rs`). [`run`] is the one place that picks the integrator the settings ask
//! for; everything in `analysis` is written against the interface.

pub(crate) mod clutch;
pub(crate) mod exact;
pub(crate) mod integrals;
pub(crate) mod integrator;
pub(crate) mod newmark;
pub(crate) mod penalty;
pub(crate) mod root;

use crate::model::error::Error;
use crate::model::params::Params;
use crate::model::settings::{Method, Model, Settings};
use clutch::Clutch;
use exact::Exact;
use integrator::Task;
use penalty::Penalty;

/// Builds the integrator `settings` choose for `params` at `omega` (validating all three) and
/// runs `task` with it.
pub(crate) fn run<T: Task>(
    params: &Params,
    omega: f64,
    settings: &Settings,
    task: T,
) -> Result<T::Output, Error> {
    run_reusing(params, omega, settings, task, &mut Reuse::default())
}

/// What one ω's integrator leaves for the next ω's in a sweep or a map's row: the exact
/// integrator, whose modes the next rebuilds from it where the parameters and the model are
/// the same (see `exact::Exact::new`).
#[derive(Default)]
pub(crate) struct Reuse {
    exact: Option<Exact>,
}

/// As [`run`], the integrator built from what `reuse` holds and left there for the next call.
pub(crate) fn run_reusing<T: Task>(
    params: &Params,
    omega: f64,
    settings: &Settings,
    task: T,
    reuse: &mut Reuse,
) -> Result<T::Output, Error> {
    if settings.method == Method::Exact {
        let previous = reuse.exact.take();
        let exact = reuse
            .exact
            .insert(Exact::new(params, omega, settings, previous)?);
        return task.run(exact);
    }
    match settings.model {
        Model::Penalty => task.run(&Penalty::new(params, omega, settings)?),
        Model::Clutch => task.run(&Clutch::new(params, omega, settings)?),
    }
}

#[cfg(test)]
mod tests;
