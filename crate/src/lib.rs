//! The vibromotor engine: the paper's model of a vibrating mass driving a translating mass
//! through a one-way coupling, integrated by Newmark's constant-average-acceleration method.
//!
//! Entry points: [`characteristics`](fn@characteristics) at one ω, [`sweep`](fn@sweep) over a
//! grid of ω, [`history`](fn@history) for time histories. Every one validates its input and
//! returns [`Error`] rather than panic.
//! The physics modules know nothing of the web; the WebAssembly bindings live in `wasm`.

pub mod characteristics;
#[cfg(target_arch = "wasm32")]
pub mod charts;
pub mod clutch;
pub mod error;
pub mod history;
pub mod integrals;
pub mod known;
mod math;
pub mod model;
pub mod newmark;
mod root;
pub mod settings;
pub mod steady;
pub mod sweep;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use characteristics::Characteristics;
pub use error::Error;
pub use history::{history, History};
pub use model::{Initial, Params};
pub use settings::{Model, Settings, SwitchRule};
pub use steady::{characteristics, characteristics_from, WarmStart};
pub use sweep::{sweep, sweep_omegas, Grid, Sweep};
