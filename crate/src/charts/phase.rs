//! The phase portrait of mass 1: du1/dt against u1. The run from the initial conditions is
//! drawn thin and pale, the steady orbit bold, so the orbit the motion settles on stands out
//! from the transient. Where the engine gives no steady orbit, the run's last period stands in.

use plotters::prelude::*;

use super::{
    draw_legend, draw_mesh, failed, finite_runs, fitting, padded_range, simplify, Area, Axis,
    ChartError, Corner, PixelMap, Theme, OVERLAY, PRIMARY, TOLERANCE,
};

/// One model's trajectory in the phase plane.
#[derive(Debug, Clone, Copy)]
pub struct Orbit<'a> {
    /// Sample times of the run.
    pub t: &'a [f64],
    /// u1 at the samples.
    pub u1: &'a [f64],
    /// du1/dt at the samples.
    pub v1: &'a [f64],
    /// One steady period (u1, du1/dt), when known.
    pub steady: Option<(&'a [f64], &'a [f64])>,
    /// Legend name of the model.
    pub name: &'a str,
}

impl<'a> Orbit<'a> {
    /// The bold part: the steady period, or else the run's last period of length `period`.
    fn bold(&self, period: f64) -> (&'a [f64], &'a [f64]) {
        if let Some(s) = self.steady {
            return s;
        }
        let n = self.t.len().min(self.u1.len()).min(self.v1.len());
        let t_end = self.t.get(n.wrapping_sub(1)).copied().unwrap_or(0.0);
        let last = self.t[..n].partition_point(|&t| t < t_end - period);
        (&self.u1[last..n], &self.v1[last..n])
    }
}

/// Draws the phase portrait of `primary` (and `overlay`, when given) on `root`; `period` is
/// the excitation period 2π/ω, used when an orbit has no steady period to show.
pub fn draw<DB: DrawingBackend>(
    root: &Area<DB>,
    theme: &Theme,
    primary: Orbit,
    overlay: Option<Orbit>,
    period: f64,
) -> Result<(), ChartError> {
    root.fill(&WHITE).map_err(failed)?;
    let orbits: Vec<(Orbit, RGBColor)> = std::iter::once((primary, PRIMARY))
        .chain(overlay.map(|o| (o, OVERLAY)))
        .collect();
    let xs = orbits.iter().flat_map(|(o, _)| {
        let (u, _) = o.bold(period);
        o.u1.iter().chain(u).copied()
    });
    let (x0, x1) = padded_range(xs);
    let ys = orbits.iter().flat_map(|(o, _)| {
        let (_, v) = o.bold(period);
        o.v1.iter().chain(v).copied()
    });
    let (y0, y1) = padded_range(ys);
    let captions: &[&str] = if primary.steady.is_some() {
        &[
            "Phase portrait of mass 1 (bold: the steady orbit; pale: the run)",
            "Phase portrait of mass 1 (bold: steady orbit)",
            "Phase portrait of mass 1",
        ]
    } else {
        &[
            "Phase portrait of mass 1 (bold: the last period)",
            "Phase portrait of mass 1",
        ]
    };
    let caption = fitting(root, captions, &theme.font(16.0), theme.px(6.0));

    let mut cc = ChartBuilder::on(root)
        .margin(theme.px(6.0))
        .caption(caption, theme.font(16.0))
        .x_label_area_size(theme.px(40.0))
        .y_label_area_size(theme.px(64.0))
        .build_cartesian_2d(Axis::linear(x0..x1), y0..y1)
        .map_err(failed)?;
    draw_mesh(
        &mut cc,
        theme,
        ("u1 (displacement of mass 1)", "du1/dt (velocity of mass 1)"),
        (6, 6),
        (x1 - x0, y1 - y0),
    )?;

    let map = PixelMap::new(
        (x0, x1),
        (y0, y1),
        cc.plotting_area().get_pixel_range(),
        false,
    );
    // The pale runs first, then the bold orbits, so no transient covers an orbit.
    for (orbit, colour) in &orbits {
        for run in finite_runs(orbit.u1, orbit.v1) {
            let run = simplify(run, |p| map.px(p), TOLERANCE);
            cc.draw_series(LineSeries::new(
                run,
                colour.mix(0.3).stroke_width(theme.px(1.0)),
            ))
            .map_err(failed)?;
        }
    }
    // The legend names each model that has a bold line drawn, as plotters' series labels did.
    let mut legend: Vec<(&str, RGBColor)> = Vec::new();
    for (k, (orbit, colour)) in orbits.iter().enumerate() {
        let colour = *colour;
        // The overlay goes on top, thinner, so that where the models agree both stay visible.
        let bold = theme.px(if k == 0 { 3.5 } else { 1.8 });
        let (u, v) = orbit.bold(period);
        let mut first = true;
        for run in finite_runs(u, v) {
            let run = simplify(run, |p| map.px(p), TOLERANCE);
            cc.draw_series(LineSeries::new(run, colour.stroke_width(bold)))
                .map_err(failed)?;
            if first {
                legend.push((orbit.name, colour));
            }
            first = false;
        }
    }
    if overlay.is_some() {
        draw_legend(
            &cc.plotting_area().strip_coord_spec(),
            Corner::UpperRight,
            &theme.font(13.0),
            &legend,
        )?;
    }
    Ok(())
}
