//! The search for a piece's switch: the first instant its switching function turns negative,
//! sampled with its exact slope so that a short excursion between samples is found too, and
//! refined to rounding.

use super::super::mode::{G, MAX_NODES};
use super::{Crossing, Piece, SwitchTerm, C64};

/// The most bisection or Newton iterations spent on one root.
const MAX_ROOT_ITERATIONS: u64 = 100;

/// The switching function's rounding, relative to the sum of its coefficients' magnitudes.
const NOISE: f64 = 1e-13;

impl Piece<'_> {
    /// The first σ in (0, `until`] where the switching function turns negative (with the
    /// exponentials there, see [`Crossing`]), or `None`.
    /// The function is sampled every `mode.scan` or closer, with its exact slope; a sign
    /// change brackets a root, and so does a minimum between two samples (found from the
    /// slope) that dips below zero, so that a short excursion is not missed. A fresh piece is
    /// also looked at through its fast decays ([`Piece::transient`]). `work` counts the
    /// evaluations.
    pub(crate) fn first_crossing(&self, until: f64, work: &mut u64) -> Option<Crossing> {
        let steps = (until / self.mode.scan).ceil().max(1.0);
        let h = until / steps;
        let nodes = self.mode.nodes.len();
        let factors = self.mode.exps(h);
        let mut exps = [C64::new(1.0, 0.0); MAX_NODES];
        let (g_0, slope_0) = self.switching_at(0.0, &exps);
        // Just after a switch the function is zero to rounding, and so may read negative: a
        // crossing counts once the function has been clearly positive, or where it is clearly
        // negative. Otherwise a release, where the relative velocity leaves zero with zero
        // slope, would be taken for a new contact, and the modes would chatter.
        let noise = NOISE
            * self.out(G)[..self.mode.basis.len()]
                .iter()
                .map(|c| c.l1_norm())
                .sum::<f64>();
        let mut armed = g_0 > noise;
        let counts = |g: f64, armed: bool| g < 0.0 && (armed || g < -noise);
        let (mut a, mut g_a, mut slope_a) = (0.0, g_0.max(0.0), slope_0);
        // A fresh piece's fast decays are looked at first, at instants of their own inside the
        // first step (evaluated directly); then the samples every h (marched).
        let (transient, first) = if self.fresh {
            self.transient(h, noise)
        } else {
            ([0.0; 2 * MAX_NODES], 0)
        };
        for i in 0..first as u64 + steps as u64 {
            *work += 1;
            let (b, (g_b, slope_b)) = match transient[..first].get(i as usize) {
                Some(&b) => (b, self.switching(b)),
                None => {
                    // Marching the exponentials keeps the scan cheap; roots are refined by
                    // direct evaluation, so the marching's rounding never reaches the answer.
                    for (e, f) in exps[..nodes].iter_mut().zip(&factors) {
                        *e *= f;
                    }
                    let k = i + 1 - first as u64;
                    let b = if k == steps as u64 {
                        until
                    } else {
                        k as f64 * h
                    };
                    (b, self.switching_at(b, &exps))
                }
            };
            if counts(g_b, armed) {
                if g_a <= noise && slope_a > 0.0 && slope_b < 0.0 {
                    // From rounding at a (just after a switch, or a start at v1 = v2) the
                    // function rose and fell below zero before b: its crossing follows the
                    // rise, not a's rounding, where the root finder would land.
                    if let Some((x, g_x)) = self.clearly_positive(a, b, noise, work) {
                        return Some(self.refine(x, b, g_x, (g_b, slope_b), work));
                    }
                }
                return Some(self.refine(a, b, (g_a, slope_a), (g_b, slope_b), work));
            }
            if slope_a < 0.0 && slope_b > 0.0 {
                // A minimum inside: where the slope vanishes, is the function negative?
                let low = self.slope_root(a, b, work);
                let g_low = self.switching(low).0;
                if counts(g_low, armed || g_low.abs() > noise) {
                    return Some(self.refine(a, low, (g_a, slope_a), (g_low, 0.0), work));
                }
            }
            armed |= g_b > noise;
            (a, g_a, slope_a) = (b, g_b, slope_b);
        }
        None
    }

    /// The instants inside the scan's first step `h` where a fresh piece's fast decays must be
    /// looked at: for each real exponent ν with |ν|·h > 4 whose terms carry weight (over a
    /// thousand times the function's rounding `noise`), 4/|ν| and 40/|ν|, where it has fallen
    /// to 2 % and to nothing; in increasing order, with their count.
    ///
    /// Why: the scan's step follows the fastest oscillation, not the fastest decay, and a
    /// stiff coupling's decay (|ν| = λ(1 + 1/μ)), or a heavily damped mass's, started far from
    /// its resting value can take the function below zero and back within that step, with a
    /// slower turn in the same step hiding the minimum from the slopes at its ends (n1 = 0.5,
    /// h1 = 1.5, λ = 54 and v1 − v2 = 0.9 at the start, engaged: negative over (0.038, 0.15),
    /// the first sample at 0.84). Between these instants the decay and the slow motion make
    /// one turn at most. A piece that starts at a switch has no such decay to speak of (it
    /// starts where the slow motion is), and periods start on the orbit, so the search sees
    /// these instants almost only where a run starts from its initial conditions.
    fn transient(&self, h: f64, noise: f64) -> ([f64; 2 * MAX_NODES], usize) {
        let mut points = [0.0; 2 * MAX_NODES];
        let mut n = 0;
        for node in 0..self.mode.nodes.len() {
            let nu = self.mode.nodes.get(node);
            if nu.im != 0.0 || nu.re * h >= -4.0 {
                continue;
            }
            let weight: f64 = self
                .switch_terms
                .iter()
                .filter(|t| t.node == node)
                .map(|t| t.c.l1_norm())
                .sum();
            if weight <= 1e3 * noise {
                continue;
            }
            for p in [4.0 / -nu.re, 40.0 / -nu.re] {
                if p < h {
                    // Kept in order as they come (a handful; a library sort costs the .wasm
                    // 7.5 KB).
                    let mut at = n;
                    while at > 0 && points[at - 1] > p {
                        points[at] = points[at - 1];
                        at -= 1;
                    }
                    points[at] = p;
                    n += 1;
                }
            }
        }
        (points, n)
    }

    /// The root of the switching function in [a, b], where it is `g_a` ≥ 0 at a and `g_b` < 0
    /// at b (each given with its slope): from the estimate of the cubic through both values
    /// and slopes, Newton's method kept inside the bracket (bisection where it would leave
    /// it), until the step is at rounding. Returns a point on the negative side where one is
    /// that close, else the root as found.
    fn refine(
        &self,
        mut a: f64,
        mut b: f64,
        (g_a, slope_a): (f64, f64),
        (g_b, slope_b): (f64, f64),
        work: &mut u64,
    ) -> Crossing {
        let mut x = hermite_root(a, b, (g_a, slope_a), (g_b, slope_b));
        if !(x > a && x < b) {
            x = 0.5 * (a + b);
        }
        // The exponentials at b once b is a point evaluated here (the scan's are marched).
        let mut exps_b = None;
        for _ in 0..MAX_ROOT_ITERATIONS {
            *work += 1;
            let exps = self.mode.exps(x);
            let (g, slope) = self.switching_at(x, &exps);
            if g < 0.0 {
                b = x;
                exps_b = Some(exps);
            } else {
                a = x;
            }
            let step = if slope != 0.0 {
                g / slope
            } else {
                f64::INFINITY
            };
            let resolution = 4.0 * f64::EPSILON * b.abs();
            if b - a <= resolution || step.abs() <= resolution {
                return if b - x <= 2.0 * resolution {
                    Crossing {
                        sigma: b,
                        exps: exps_b,
                    }
                } else {
                    Crossing {
                        sigma: x,
                        exps: Some(exps),
                    }
                };
            }
            let newton = x - step;
            x = if newton > a && newton < b {
                newton
            } else {
                0.5 * (a + b)
            };
        }
        Crossing {
            sigma: b,
            exps: exps_b,
        }
    }

    /// A point of (a, b) where the switching function is clearly positive (over `noise`),
    /// with its value and slope, found on the way to its peak, where the slope turns from
    /// positive at a to negative at b (bisection on the slope's sign); `None` if even the peak
    /// is at rounding. A rare path: a start at rounding whose function rises and falls within
    /// one step of the scan.
    fn clearly_positive(
        &self,
        mut a: f64,
        mut b: f64,
        noise: f64,
        work: &mut u64,
    ) -> Option<(f64, (f64, f64))> {
        for _ in 0..MAX_ROOT_ITERATIONS {
            *work += 1;
            let x = 0.5 * (a + b);
            if x <= a || x >= b {
                break;
            }
            let (g, slope) = self.switching(x);
            if g > noise {
                return Some((x, (g, slope)));
            }
            if slope > 0.0 {
                a = x;
            } else {
                b = x;
            }
        }
        None
    }

    /// The switching function's slope and curvature at σ.
    fn slope_and_curvature(&self, sigma: f64) -> (f64, f64) {
        let exps = self.mode.exps(sigma);
        let (mut slope, mut curvature) = (0.0, 0.0);
        // A term c·σᵏe^{νσ} has the slope (r·σᵏ + k·c·σᵏ⁻¹)e^{νσ} with r = c·ν, and the
        // curvature (r·ν·σᵏ + 2k·r·σᵏ⁻¹ + k(k − 1)·c·σᵏ⁻²)e^{νσ}.
        // The terms as the scan reads them, weighted (see `SwitchTerm`).
        for &SwitchTerm {
            c,
            rate: r,
            node,
            k,
        } in &self.switch_terms
        {
            let e = exps[node];
            let rr = r * self.mode.nodes.get(node);
            let (ce, re, rre) = ((c * e).re, (r * e).re, (rr * e).re);
            let kf = k as f64;
            let p = |j: i32| if j < 0 { 0.0 } else { sigma.powi(j) };
            let k = k as i32;
            slope += re * p(k) + kf * ce * p(k - 1);
            curvature += rre * p(k) + 2.0 * kf * re * p(k - 1) + kf * (kf - 1.0) * ce * p(k - 2);
        }
        (slope, curvature)
    }

    /// Where the switching function's slope vanishes in [a, b] (negative at a, positive at b):
    /// Newton's method on the slope, kept inside the bracket (bisection where it would leave
    /// it), until the step is at rounding.
    ///
    /// Why Newton and not plain bisection: this runs at every minimum between two samples,
    /// several a period, and bisection took some fifty evaluations of the motion to reach
    /// rounding where Newton takes four or five.
    fn slope_root(&self, mut a: f64, mut b: f64, work: &mut u64) -> f64 {
        let mut x = 0.5 * (a + b);
        for _ in 0..MAX_ROOT_ITERATIONS {
            *work += 1;
            let (slope, curvature) = self.slope_and_curvature(x);
            if slope < 0.0 {
                a = x;
            } else {
                b = x;
            }
            let step = if curvature > 0.0 {
                slope / curvature
            } else {
                f64::INFINITY
            };
            let resolution = 4.0 * f64::EPSILON * b.abs();
            if b - a <= resolution || step.abs() <= resolution {
                return x;
            }
            let newton = x - step;
            x = if newton > a && newton < b {
                newton
            } else {
                0.5 * (a + b)
            };
        }
        x
    }
}

/// Where the cubic with values `g_a`, `g_b` and slopes `slope_a`, `slope_b` at a and b
/// crosses zero, starting from the secant's estimate (a few Newton steps on the cubic, kept in
/// [a, b]); the secant's estimate where the cubic's steps leave the interval.
///
/// Why: the scan has both slopes at hand, and the cubic's root is some h⁴ from the true one
/// where the secant's is h², so the Newton steps on the motion itself, each a set of
/// exponentials, start two steps nearer and take two fewer.
fn hermite_root(a: f64, b: f64, (g_a, slope_a): (f64, f64), (g_b, slope_b): (f64, f64)) -> f64 {
    let h = b - a;
    let secant = if g_a - g_b > 0.0 {
        g_a / (g_a - g_b)
    } else {
        0.5
    };
    // The cubic in θ = (σ − a)/h ∈ [0, 1]: c₀ + c₁θ + c₂θ² + c₃θ³.
    let (d_a, d_b) = (slope_a * h, slope_b * h);
    let (c0, c1) = (g_a, d_a);
    let c2 = 3.0 * (g_b - g_a) - 2.0 * d_a - d_b;
    let c3 = 2.0 * (g_a - g_b) + d_a + d_b;
    let mut theta = secant;
    for _ in 0..4 {
        let value = ((c3 * theta + c2) * theta + c1) * theta + c0;
        let slope = (3.0 * c3 * theta + 2.0 * c2) * theta + c1;
        let next = theta - value / slope;
        if !(next > 0.0 && next < 1.0) {
            return a + h * secant;
        }
        theta = next;
    }
    a + h * theta
}
