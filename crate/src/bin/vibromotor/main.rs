//! `vibromotor`: the engine on the command line, for headless design exploration.
//!
//! ```text
//! vibromotor characteristics --omega 0.1,0.5,3 [--mu 2 …] [--format json|csv]
//! vibromotor history --omega 3 --t-end 60 [--format csv|json]
//! vibromotor sweep --omega-min 0.1 --omega-max 3 --points 120 [--log] [--format csv|json]
//! vibromotor map --x omega --x-min 0.1 --x-max 3 --x-points 200 --y mu --y-min 0.2 --y-max 10
//!     --y-points 200 --y-log [--method exact] [--format csv|json]
//! vibromotor figures --out DIR [--mu 2 …] [--method newmark] [--omega-min 0.05 --omega-max 5]
//! ```
//! Invalid arguments print one line naming the parameter and exit with code 2.

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod figures;
#[cfg(not(target_arch = "wasm32"))]
mod output;
#[cfg(not(target_arch = "wasm32"))]
mod system;

fn main() {
    #[cfg(not(target_arch = "wasm32"))]
    std::process::exit(cli::main());
}
