//! The vibromotor engine: the paper's model of a vibrating mass driving a translating mass
//! through a one-way coupling, integrated by Newmark's constant-average-acceleration method.
//!
//! Entry points: [`characteristics`](fn@characteristics) at one ω, [`sweep`](fn@sweep) over a
//! grid of ω, [`map`](fn@map) over two parameters, [`history`](fn@history) for time
//! histories. Every one validates its input and
//! returns [`Error`] rather than panic. [`Params::from_input`] and [`Settings::from_input`]
//! read loosely typed input (JavaScript objects, JSON) strictly: an unknown field or a value of
//! the wrong type is refused, naming it.
//!
//! The layers: `model` (parameters, settings, errors), `integrators` (one interface, the
//! penalty model by Newmark's method, the ideal clutch), `analysis` (steady state,
//! characteristics, histories, sweeps). The physics knows nothing of the web or of drawing; the
//! WebAssembly bindings live in `wasm` (wasm32 only), the charts in `charts`, generic over
//! plotters' backends: the page's canvas on wasm32, SVG natively (the CLI's `figures`).

mod analysis;
pub mod charts;
mod integrators;
pub mod known;
mod math;
mod model;
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use analysis::characteristics::Characteristics;
pub use analysis::drive_map::{DriveAxis, DriveMapAxis, DriveMapSpec, DRIVE_AXIS_NAMES};
pub use analysis::history::{history, History, MAX_SAMPLES};
pub use analysis::map::{map, map_row, Axis, Map, MapAxis, MapSpec, AXIS_NAMES, MAX_MAP_POINTS};
pub use analysis::steady::{characteristics, characteristics_from, WarmStart};
pub use analysis::sweep::{sweep, sweep_omegas, Grid, Sweep, MAX_POINTS};
pub use model::error::Error;
pub use model::input::Input;
pub use model::params::{Initial, Params};
pub use model::settings::{
    check_omega, Method, Model, Settings, SwitchRule, AUTO_STEPS_PER_PERIOD, CHATTER_SAFETY,
    MAX_TOLERANCE,
};
pub use model::units::{freq_of, omega_of, Drive, Performance};
