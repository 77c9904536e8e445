//! The model layer: what the paper's equations are about and how a request is set up — the
//! parameters and initial conditions (eqs. 1–7, 13–14), the numerical settings, strict reading
//! of both from loosely typed input, the errors every entry point returns, and the one place
//! that knows about physical units.

pub(crate) mod error;
pub(crate) mod input;
pub(crate) mod params;
pub(crate) mod settings;
pub(crate) mod units;
