//! Series made ready to draw: split at gaps, and thinned to what the pixels can show.

/// Splits the indices of a series into runs of consecutive finite points, so lines break at
/// gaps (NaN) instead of jumping across them.
pub fn finite_runs(x: &[f64], y: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = Vec::new();
    let mut run = Vec::new();
    for (&a, &b) in x.iter().zip(y) {
        if a.is_finite() && b.is_finite() {
            run.push((a, b));
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// How far, in device pixels, a simplified line may stray from the points it stands for: under
/// the width of the thinnest line drawn.
pub const TOLERANCE: f64 = 0.5;

/// Maps data to fractional device pixels over a chart's plotting area, linearly (the x axis
/// logarithmically when asked), for [`simplify`]. plotters itself rounds to whole pixels,
/// which would turn a gentle slope into a staircase before the simplification could see it.
#[derive(Debug, Clone, Copy)]
pub struct PixelMap {
    x: (f64, f64, f64),
    y: (f64, f64, f64),
    log_x: bool,
}

impl PixelMap {
    /// The map of the data ranges `x` and `y` onto the plotting area `area` (device pixels, as
    /// plotters' `get_pixel_range`): x grows to the right, y upwards.
    pub fn new(
        x: (f64, f64),
        y: (f64, f64),
        area: (std::ops::Range<i32>, std::ops::Range<i32>),
        log_x: bool,
    ) -> Self {
        let x = if log_x { (x.0.ln(), x.1.ln()) } else { x };
        let (xr, yr) = area;
        let scale = |(a, b): (f64, f64), from: i32, to: i32| {
            let span = if b != a { b - a } else { 1.0 };
            (a, f64::from(from), f64::from(to - from) / span)
        };
        Self {
            x: scale(x, xr.start, xr.end),
            // Pixel rows grow downwards: the range's low end is at the area's bottom.
            y: scale(y, yr.end, yr.start),
            log_x,
        }
    }

    /// A point in fractional device pixels.
    pub fn px(&self, &(x, y): &(f64, f64)) -> (f64, f64) {
        let x = if self.log_x { x.ln() } else { x };
        (
            self.x.1 + (x - self.x.0) * self.x.2,
            self.y.1 + (y - self.y.0) * self.y.2,
        )
    }
}

/// Simplifies a run of points for drawing, to within `tolerance` device pixels of the line
/// through all of them: first at most one entry and one exit plus the lowest and highest point
/// of each pixel column (in the order they come), then Ramer–Douglas–Peucker.
///
/// Why: a history has about two samples per pixel, and a thick antialiased line costs the
/// browser's rasteriser per segment. Nearly all of those segments lie on a straight line to
/// within a fraction of a pixel, so the simplified run draws the same picture (every peak,
/// every switching kink kept) with a fifth of the segments. Working in fractional pixels
/// (`to_px`, a [`PixelMap`]), it also joins the points of gently sloping parts by long
/// segments, so plotters' rounding to whole pixels does not turn them into 1-pixel staircases.
pub fn simplify<F: Fn(&(f64, f64)) -> (f64, f64)>(
    run: Vec<(f64, f64)>,
    to_px: F,
    tolerance: f64,
) -> Vec<(f64, f64)> {
    if run.len() <= 2 {
        return run;
    }
    let px: Vec<(f64, f64)> = run.iter().map(&to_px).collect();
    let columns = by_column(&px);
    let keep = douglas_peucker(
        &columns.iter().map(|&i| px[i]).collect::<Vec<_>>(),
        tolerance,
    );
    columns
        .iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(&i, _)| run[i])
        .collect()
}

/// Indices of the points to keep of each run of points in one pixel column: the first, the
/// lowest, the highest and the last, in their order (fewer when they coincide).
fn by_column(px: &[(f64, f64)]) -> Vec<usize> {
    let column = |p: &(f64, f64)| p.0.floor();
    let mut out = Vec::with_capacity(px.len().min(4096));
    let mut start = 0;
    while start < px.len() {
        let col = column(&px[start]);
        let mut end = start + 1;
        let (mut lo, mut hi) = (start, start);
        while end < px.len() && column(&px[end]) == col {
            if px[end].1 < px[lo].1 {
                lo = end;
            }
            if px[end].1 > px[hi].1 {
                hi = end;
            }
            end += 1;
        }
        let mut picks = [start, lo, hi, end - 1];
        picks.sort_unstable();
        for (k, &i) in picks.iter().enumerate() {
            if k == 0 || i != picks[k - 1] {
                out.push(i);
            }
        }
        start = end;
    }
    out
}

/// Ramer–Douglas–Peucker: which points to keep so that no dropped point lies farther than
/// `tolerance` from the segment between its kept neighbours. The ends are always kept.
fn douglas_peucker(px: &[(f64, f64)], tolerance: f64) -> Vec<bool> {
    let n = px.len();
    let mut keep = vec![false; n];
    if n == 0 {
        return keep;
    }
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0, n - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (x1, y1) = px[a];
        let (dx, dy) = (px[b].0 - x1, px[b].1 - y1);
        let length = dx.hypot(dy);
        let (mut worst, mut at) = (0.0, a);
        for (i, p) in px.iter().enumerate().take(b).skip(a + 1) {
            let (ex, ey) = (p.0 - x1, p.1 - y1);
            let d = if length > 0.0 {
                (dy * ex - dx * ey).abs() / length
            } else {
                ex.hypot(ey)
            };
            if d > worst {
                worst = d;
                at = i;
            }
        }
        if worst > tolerance {
            keep[at] = true;
            stack.push((a, at));
            stack.push((at, b));
        }
    }
    keep
}
