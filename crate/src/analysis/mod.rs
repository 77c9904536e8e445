//! The analysis layer: what is computed from the integrators — the steady state and its
//! characteristics (eqs. 8–12), time histories, sweeps over ω and maps over two parameters —
//! each written once against the integrator interface.

pub(crate) mod characteristics;
pub(crate) mod drive_map;
pub(crate) mod history;
pub(crate) mod map;
pub(crate) mod steady;
pub(crate) mod sweep;
