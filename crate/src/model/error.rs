//! Errors of the engine, each carrying the numbers that explain it.

use thiserror::Error;

/// Why a computation was refused. Every entry point validates its input before it integrates,
/// so bad input ends here and never in a panic or an endless loop.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Error {
    /// A value that must be a finite number is NaN or infinite.
    #[error("{name} must be a finite number, got {value}")]
    NotFinite {
        /// The parameter's name, as in the paper.
        name: &'static str,
        /// The value received.
        value: f64,
    },
    /// A value lies outside the range the model is defined on.
    #[error("{name} must be {} {min}, got {value}", if *strict { ">" } else { "≥" })]
    OutOfRange {
        /// The parameter's name, as in the paper.
        name: &'static str,
        /// The value received.
        value: f64,
        /// The bound it must respect.
        min: f64,
        /// Whether the bound itself is excluded.
        strict: bool,
    },
    /// A physical quantity (see `units`) is not a finite number.
    #[error("{name} must be a finite number ({unit}), got {value}")]
    NotFiniteQuantity {
        /// The quantity's name.
        name: &'static str,
        /// Its unit.
        unit: &'static str,
        /// The value received.
        value: f64,
    },
    /// A physical quantity lies outside its physical range.
    #[error("{name} must be {} {min} {unit}, got {value}", if *strict { ">" } else { "≥" })]
    QuantityOutOfRange {
        /// The quantity's name.
        name: &'static str,
        /// Its unit.
        unit: &'static str,
        /// The value received.
        value: f64,
        /// The bound.
        min: f64,
        /// Whether the bound itself is excluded.
        strict: bool,
    },
    /// A value lies above the largest the engine accepts.
    #[error("{name} must be at most {max}, got {value}")]
    TooLarge {
        /// The parameter's name.
        name: &'static str,
        /// The value received.
        value: f64,
        /// The largest value accepted.
        max: f64,
    },
    /// The request needs more integration steps than the budget allows.
    #[error(
        "the request needs about {needed} integration steps, over the budget of {budget}; \
         use a larger time step, fewer periods or fewer ω points (with the exact method, whose \
         steps are evaluations of the motion: a higher ω or a smaller n1)"
    )]
    StepBudget {
        /// Steps the request would take (an estimate where the run was not started).
        needed: f64,
        /// The budget in force.
        budget: u64,
    },
    /// An input object names a field the engine does not know: a misspelt field would
    /// otherwise be ignored and the computation run with the default, a plausible wrong answer.
    #[error(
        "unknown field \"{field}\" in the {context}{}",
        suggestion.map(|s| format!(" (did you mean \"{s}\"?)")).unwrap_or_default()
    )]
    UnknownField {
        /// The field as written, with its path (e.g. `initial.v3`).
        field: String,
        /// What was being read: "parameters", "initial conditions", "settings".
        context: &'static str,
        /// The known field closest to it, where one is close.
        suggestion: Option<&'static str>,
    },
    /// An input field holds a value of the wrong type.
    #[error("{field} must be {expected}, got {got}")]
    WrongType {
        /// The field, with its path (e.g. `initial.v1`).
        field: String,
        /// What it must be, in words ("a number", "one of \"penalty\", \"clutch\"").
        expected: String,
        /// What it was, as written (strings quoted).
        got: String,
    },
    /// The exact integrator cannot solve this parameter set (its coupled modes nearly
    /// coincide, or too many exponents coincide: cases of measure zero); Newmark can.
    #[error("the exact integrator cannot solve this case ({what}); use method \"newmark\"")]
    ExactUnsupported {
        /// Why, in words.
        what: &'static str,
    },
    /// A map's axis runs backwards or nowhere.
    #[error(
        "the map's {axis} axis must run from a smaller value to a larger one, got {min} … {max}"
    )]
    BadAxisRange {
        /// "x" or "y".
        axis: &'static str,
        /// Its first value.
        min: f64,
        /// Its last value.
        max: f64,
    },
    /// A logarithmic map axis reaches zero or below.
    #[error("a logarithmic {axis} axis must stay above 0, got {axis}-min = {min}")]
    LogThroughZero {
        /// "x" or "y".
        axis: &'static str,
        /// Its first value.
        min: f64,
    },
    /// A real drive's map has a linear k axis, which no paper grid of n1 = √(k/m1) is.
    #[error(
        "the map's {axis} axis of k must be logarithmic: n1 = √(k/m1) keeps only a logarithmic grid of k evenly spaced"
    )]
    LinearStiffnessAxis {
        /// "x" or "y".
        axis: &'static str,
    },
    /// A map's two axes set the same parameter.
    #[error(
        "the map's axes must set two different parameters, got {x} and {y} (h sets both h1 and h2)"
    )]
    SameAxis {
        /// The x parameter.
        x: &'static str,
        /// The y parameter.
        y: &'static str,
    },
    /// A real drive's map has two axes of one quantity.
    #[error(
        "the map's axes must set two different quantities, got {x} and {y} (c sets both c1 and c2)"
    )]
    SameQuantity {
        /// The x quantity.
        x: &'static str,
        /// The y quantity.
        y: &'static str,
    },
    /// A sweep's range is empty or reversed.
    #[error("the ω range must satisfy 0 < omega_min ≤ omega_max, got {min} … {max}")]
    BadRange {
        /// Lower end of the range.
        min: f64,
        /// Upper end of the range.
        max: f64,
    },
}
