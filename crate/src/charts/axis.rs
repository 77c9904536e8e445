//! The x axis all chart kinds share, linear or logarithmic at run time.

use plotters::coord::combinators::LogCoord;
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// The x axis of every chart here: linear, or logarithmic for the ω axis of a curve when asked.
///
/// Why one type for both: plotters' chart code is generic over the coordinate types, and each
/// x-axis type compiled all of it (the chart builder, the mesh, the series drawing) once more
/// into the .wasm. This delegates every method to plotters' own linear or logarithmic axis, so
/// ticks, labels and pixels are the same as with those.
pub enum Axis {
    /// plotters' linear axis, as for a range `a..b`.
    Linear(RangedCoordf64),
    /// plotters' logarithmic axis, as for `(a..b).log_scale()`.
    Log(LogCoord<f64>),
}

impl Axis {
    /// A linear axis over `range`.
    pub fn linear(range: std::ops::Range<f64>) -> Self {
        Self::Linear(range.into())
    }

    /// A logarithmic axis over `range` (both ends positive).
    pub fn log(range: std::ops::Range<f64>) -> Self {
        Self::Log(range.log_scale().into())
    }
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        match self {
            Self::Linear(a) => a.map(value, limit),
            Self::Log(a) => a.map(value, limit),
        }
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        match self {
            Self::Linear(a) => a.key_points(hint),
            Self::Log(a) => {
                let most = hint.max_num_points();
                let decades = a.key_points(hint);
                if decades.len() >= 3 {
                    return decades;
                }
                // Over a decade or two plotters labels only the powers of ten (5–200 Hz: 10
                // and 100); 1-2-5 in each decade, or 1-3 where they would crowd, read better.
                let r = a.range();
                let (lo, hi) = (r.start.min(r.end), r.start.max(r.end));
                for steps in [&[1.0, 2.0, 5.0][..], &[1.0, 3.0][..]] {
                    let mut out = Vec::new();
                    let mut e = lo.log10().floor() as i32;
                    loop {
                        let decade = 10f64.powi(e);
                        if decade > hi {
                            break;
                        }
                        out.extend(
                            steps
                                .iter()
                                .map(|m| m * decade)
                                .filter(|v| (lo..=hi).contains(v)),
                        );
                        e += 1;
                    }
                    if out.len() > decades.len() && out.len() <= most {
                        return out;
                    }
                }
                decades
            }
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        match self {
            Self::Linear(a) => a.range(),
            Self::Log(a) => a.range(),
        }
    }

    fn axis_pixel_range(&self, limit: (i32, i32)) -> std::ops::Range<i32> {
        match self {
            Self::Linear(a) => a.axis_pixel_range(limit),
            Self::Log(a) => a.axis_pixel_range(limit),
        }
    }
}

impl ValueFormatter<f64> for Axis {
    fn format_ext(&self, value: &f64) -> String {
        match self {
            Self::Linear(a) => a.format_ext(value),
            Self::Log(a) => a.format_ext(value),
        }
    }
}
