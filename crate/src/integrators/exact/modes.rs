//! The exact solution of each coupling mode, built once per mode and frequency.
//!
//! Within a mode the equations are linear with the harmonic load a·sin ωt and the constant f2,
//! so the motion from any state at any instant t₀ is a fixed exponential polynomial in
//! σ = t − t₀ whose coefficients are linear in that state and in Z = e^{iωt₀}. Each mode is
//! split into blocks of one or two coordinates, each solved by divided differences
//! (`expoly.rs`): mass 1's oscillator and mass 2's relaxation while free, the pair moving as one
//! body while locked, and while the penalty coupling acts, its fast relative motion taken out
//! exactly as one exponential (the left eigenvector of the mode's matrix, in the coordinates
//! u1, V = (v1 + μv2)/(1 + μ), w = v1 − v2, where λ appears only in w's own rate) and the slow
//! remainder as a two-coordinate block. So a stiff λ (1e9) costs nothing and loses nothing: its
//! exponential is exact and never mixed into the slow part's arithmetic.
//!
//! A mode is stored as, for each output (u1, u2, v1, v2, w and the switching function g), its
//! response to each of the mode's coordinates, to the harmonic input (times Z, real part) and to
//! the constant input, all as coefficient vectors over one basis of terms σᵏe^{νσ}.

mod signal;

use super::expoly::C64;
use super::linear::{self, quadratic_roots, Linear};
use super::mode::{Kind, Mode, G, OUTPUTS, U1, V1, V2, W};
use crate::model::error::Error;
use crate::model::params::Params;
use signal::{block2, re, source, Builder, Signal, ZERO};

/// The real roots of x³ + c2x² + c1x + c0 (all coefficients ≥ 0, so every real root is ≤ 0)
/// and the complex ones, each polished by Newton's method on the cubic itself, whose
/// coefficients are sums of positive terms and so accurate even when λ is huge.
fn cubic_roots(c2: f64, c1: f64, c0: f64) -> [C64; 3] {
    let p = |x: C64| ((x + c2) * x + c1) * x + c0;
    let dp = |x: C64| (3.0 * x + 2.0 * c2) * x + c1;
    // A real root by bisection on [−(1 + max cᵢ), 0]: p(0) = c0 ≥ 0 and p is negative there.
    let (mut lo, mut hi) = (-(1.0 + c2.max(c1).max(c0)), 0.0f64);
    let pr = |x: f64| ((x + c2) * x + c1) * x + c0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if pr(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let r = if pr(hi) == 0.0 { hi } else { 0.5 * (lo + hi) };
    // Deflate: (x − r)(x² + bx + c); b and c from whichever relations avoid cancellation.
    let (b, c) = if r == 0.0 {
        (c2, c1)
    } else if r.abs() > 0.5 * c2 {
        let c = -c0 / r;
        ((c - c1) / r, c)
    } else {
        let b = c2 + r;
        (b, -c0 / r)
    };
    let [q1, q2] = quadratic_roots(-b, c);
    let mut roots = [re(r), q1, q2];
    for x in &mut roots {
        for _ in 0..3 {
            let d = dp(*x);
            if d.norm() == 0.0 {
                break;
            }
            let next = *x - p(*x) / d;
            if !(next.re.is_finite() && next.im.is_finite()) {
                break;
            }
            *x = next;
        }
    }
    // Conjugate pairs stay exactly conjugate after polishing.
    if roots[1].im != 0.0 {
        roots[2] = roots[1].conj();
    }
    roots
}

/// The refusal where the penalty coupling's fast motion cannot be split off.
const NOT_SEPARABLE: Error = Error::ExactUnsupported {
    what: "the coupled modes nearly coincide",
};

/// Coordinate rows picking u1, u2, v1, v2 from a state.
const PICK: [[f64; 4]; 4] = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

fn plain(row: [f64; 4]) -> ([f64; 4], C64, f64) {
    (row, ZERO, 0.0)
}

/// The free mode: mass 1 an oscillator under a·sin ωt, mass 2 relaxing under f2; coordinates
/// (u1, u2, v1, v2); left where v1 − v2 turns positive. Rebuilt from `previous` (the free
/// mode at another ω) where it can be (see [`linear_or_robust`]).
pub(crate) fn free(p: &Params, omega: f64, previous: Option<Mode>) -> Result<Mode, Error> {
    let k = p.n1 * p.n1;
    let coordinates = [
        plain(PICK[0]),
        plain(PICK[1]),
        plain(PICK[2]),
        plain(PICK[3]),
    ];
    let mut rows = [[0.0; 3]; OUTPUTS];
    rows[U1] = [1.0, 0.0, 0.0];
    rows[V1] = [0.0, 1.0, 0.0];
    rows[V2] = [0.0, 0.0, 1.0];
    rows[W] = [0.0, 1.0, -1.0];
    rows[G] = [0.0, -1.0, 1.0];
    let lin = Linear {
        d: 3,
        slots: [0, 2, 3],
        a: [[0.0, 1.0, 0.0], [-k, -p.h1, 0.0], [0.0, 0.0, -p.h2 / p.mu]],
        harmonic: [ZERO, C64::new(0.0, -p.a), ZERO],
        constant: [0.0, 0.0, p.f2 / p.mu],
        rows,
        direct_harmonic: [ZERO; OUTPUTS],
        direct_constant: [0.0; OUTPUTS],
    };
    linear_or_robust(&lin, Kind::Free, coordinates, (p, omega), previous, || {
        free_robust(p, omega)
    })
}

/// The mode by `linear.rs`: rebuilt from `previous` (the same mode at another ω) where
/// `linear::rebuild` can, else built afresh; and where the exponents are too close for the
/// eigen-decomposition, by `robust`.
fn linear_or_robust(
    lin: &Linear,
    kind: Kind,
    coordinates: [([f64; 4], C64, f64); 4],
    (p, omega): (&Params, f64),
    previous: Option<Mode>,
    robust: impl FnOnce() -> Result<Mode, Error>,
) -> Result<Mode, Error> {
    if let Some(mut mode) = previous {
        if linear::rebuild(&mut mode, lin, kind, coordinates, p, omega) {
            return Ok(mode);
        }
    }
    match linear::build(lin, kind, coordinates, p, omega) {
        Some(mode) => Ok(mode),
        None => robust(),
    }
}

/// The free mode by divided differences, whatever its exponents.
pub(crate) fn free_robust(p: &Params, omega: f64) -> Result<Mode, Error> {
    let mut b = Builder::new(omega);
    let k = p.n1 * p.n1;
    let [r1, r2] = quadratic_roots(-p.h1, k);
    let roots = [b.node(r1), b.node(r2)];
    let force = b.harmonic(C64::new(0.0, -p.a));
    let none = Signal::default();
    let y0 = [source(0, re(1.0)), source(2, re(1.0))];
    let [u1, v1] = block2([[0.0, 1.0], [-k, -p.h1]], roots, r1, y0, [&none, &force]);
    let x2 = b.node(re(-p.h2 / p.mu));
    let v2 =
        Signal::part(source(3, re(1.0)), &[x2]).plus(&b.constant(p.f2 / p.mu).through(x2), re(1.0));
    let u2 = b.held(1).plus(&v2.integral(b.zero), re(1.0));
    let w = v1.clone().plus(&v2, re(-1.0));
    b.outputs = [
        u1,
        u2,
        v1,
        v2,
        w.clone(),
        Signal::default().plus(&w, re(-1.0)),
    ];
    let coordinates = [
        plain(PICK[0]),
        plain(PICK[1]),
        plain(PICK[2]),
        plain(PICK[3]),
    ];
    b.finish(Kind::Free, coordinates, p, omega)
}

/// The locked mode of the ideal clutch: one body of mass 1 + μ with velocity v; coordinates
/// (u1, u2, v, —); left where the contact force N = μ·dv/dt + h2·v − f2 turns negative.
/// Rebuilt from `previous` (the locked mode at another ω) where it can be.
pub(crate) fn locked(p: &Params, omega: f64, previous: Option<Mode>) -> Result<Mode, Error> {
    let (k, m) = (p.n1 * p.n1, 1.0 + p.mu);
    let mut rows = [[0.0; 3]; OUTPUTS];
    rows[U1] = [1.0, 0.0, 0.0];
    rows[V1] = [0.0, 1.0, 0.0];
    rows[V2] = [0.0, 1.0, 0.0];
    rows[G] = [-p.mu * k / m, -(p.mu * p.h1 - p.h2) / m, 0.0];
    let mut direct_harmonic = [ZERO; OUTPUTS];
    let mut direct_constant = [0.0; OUTPUTS];
    direct_harmonic[G] = C64::new(0.0, -p.mu * p.a / m);
    direct_constant[G] = -p.f2 / m;
    let lin = Linear {
        d: 2,
        slots: [0, 2, 0],
        a: [[0.0, 1.0, 0.0], [-k / m, -(p.h1 + p.h2) / m, 0.0], [0.0; 3]],
        harmonic: [ZERO, C64::new(0.0, -p.a / m), ZERO],
        constant: [0.0, p.f2 / m, 0.0],
        rows,
        direct_harmonic,
        direct_constant,
    };
    let coordinates = locked_coordinates(p);
    linear_or_robust(
        &lin,
        Kind::Locked,
        coordinates,
        (p, omega),
        previous,
        || locked_robust(p, omega),
    )
}

/// The locked mode's coordinates: u1, u2 and v, the momentum average (so that a state a
/// rounding off v1 = v2 is read consistently).
fn locked_coordinates(p: &Params) -> [([f64; 4], C64, f64); 4] {
    let m = 1.0 + p.mu;
    let average = ([0.0, 0.0, 1.0 / m, p.mu / m], ZERO, 0.0);
    [plain(PICK[0]), plain(PICK[1]), average, plain([0.0; 4])]
}

/// The locked mode by divided differences, whatever its exponents.
pub(crate) fn locked_robust(p: &Params, omega: f64) -> Result<Mode, Error> {
    let mut b = Builder::new(omega);
    let (k, m) = (p.n1 * p.n1, 1.0 + p.mu);
    let damping = (p.h1 + p.h2) / m;
    let [r1, r2] = quadratic_roots(-damping, k / m);
    let roots = [b.node(r1), b.node(r2)];
    let input = b
        .harmonic(C64::new(0.0, -p.a / m))
        .plus(&b.constant(p.f2 / m), re(1.0));
    let none = Signal::default();
    let y0 = [source(0, re(1.0)), source(2, re(1.0))];
    let [u1, v] = block2(
        [[0.0, 1.0], [-k / m, -damping]],
        roots,
        r1,
        y0,
        [&none, &input],
    );
    let u2 = b.held(1).plus(&v.integral(b.zero), re(1.0));
    // N = [μ·a·sin − μ·k·u1 − (μ·h1 − h2)·v − f2]/(1 + μ), linear in the state and the load.
    let contact = b
        .harmonic(C64::new(0.0, -p.mu * p.a / m))
        .plus(&b.constant(-p.f2 / m), re(1.0))
        .plus(&u1, re(-p.mu * k / m))
        .plus(&v, re(-(p.mu * p.h1 - p.h2) / m));
    b.outputs = [u1, u2, v.clone(), v, Signal::default(), contact];
    b.finish(Kind::Locked, locked_coordinates(p), p, omega)
}

/// The engaged mode of the penalty model, its fast relative motion taken out exactly. In
/// (u1, V, w) the mode's matrix is
/// ```text
/// u1' = V + m_w·w,                       m_w = μ/(1 + μ)
/// V'  = [−k·u1 − (h1 + h2)·V]/(1 + μ) + a_Vw·w + (a·sin + f2)/(1 + μ)
/// w'  = −k·u1 − (h1 − h2/μ)·V − (c_w + Λ)·w + a·sin − f2/μ,   Λ = λ(1 + μ)/μ
/// ```
/// With x_f its real eigenvalue best separated from the others and l = (l_u, l_V, 1, l_s, l_c,
/// l_1) the left eigenvector on (u1, V, w, sin, cos, 1), η = l·z obeys η' = x_f·η exactly, and
/// (u1, V) is a two-coordinate block driven by η, the load and f2; w = η − l·(the rest).
/// Coordinates (u1, u2, V, η); left where w turns negative. Rebuilt from `previous` (the
/// engaged mode at another ω) where it can be.
pub(crate) fn engaged(p: &Params, omega: f64, previous: Option<Mode>) -> Result<Mode, Error> {
    if p.lambda == 0.0 {
        // No coupling: the free mode's motion, engaged or not, and left where w turns negative.
        let mut mode = free(p, omega, None)?;
        mode.kind = Kind::Engaged;
        // Its responses are no longer the free mode's eigen-decomposition's: never rebuilt.
        mode.eigen = None;
        mode.response.copy_output(W, G);
        return Ok(mode.prepared());
    }
    let f = Deflation::new(p, omega)?;
    let m = 1.0 + p.mu;
    let mut rows = [[0.0; 3]; OUTPUTS];
    rows[U1] = [1.0, 0.0, 0.0];
    rows[W] = [-f.l_u, -f.l_v, 1.0];
    rows[V1] = [-f.m_w * f.l_u, 1.0 - f.m_w * f.l_v, f.m_w];
    rows[V2] = [f.l_u / m, 1.0 + f.l_v / m, -1.0 / m];
    rows[G] = rows[W];
    let mut direct_harmonic = [ZERO; OUTPUTS];
    let mut direct_constant = [0.0; OUTPUTS];
    for (o, scale) in [(W, 1.0), (G, 1.0), (V1, f.m_w), (V2, -1.0 / m)] {
        direct_harmonic[o] = -f.l_harm * scale;
        direct_constant[o] = -f.l_1 * scale;
    }
    let lin = Linear {
        d: 3,
        slots: [0, 2, 3],
        a: [
            [f.slow[0][0], f.slow[0][1], f.m_w],
            [f.slow[1][0], f.slow[1][1], f.a_vw],
            [0.0, 0.0, f.x_f],
        ],
        harmonic: [
            -f.l_harm * f.m_w,
            -f.l_harm * f.a_vw + C64::new(0.0, -p.a / m),
            ZERO,
        ],
        constant: [-f.m_w * f.l_1, -f.a_vw * f.l_1 + p.f2 / m, 0.0],
        rows,
        direct_harmonic,
        direct_constant,
    };
    linear_or_robust(
        &lin,
        Kind::Engaged,
        f.coordinates(p),
        (p, omega),
        previous,
        || engaged_robust_with(p, omega, &f),
    )
}

/// The engaged mode's split into its fast relative motion and the slow rest.
struct Deflation {
    /// The fast real eigenvalue.
    x_f: f64,
    /// The left eigenvector's parts on u1, V and on the load (sin, cos, 1).
    l_u: f64,
    l_v: f64,
    l_harm: C64,
    l_1: f64,
    /// w's coefficients in u1' and V'.
    m_w: f64,
    a_vw: f64,
    /// The slow block on (u1, V), w replaced by η − l·(the rest).
    slow: [[f64; 2]; 2],
}

impl Deflation {
    fn new(p: &Params, omega: f64) -> Result<Self, Error> {
        let (k, mu, lambda) = (p.n1 * p.n1, p.mu, p.lambda);
        let m = 1.0 + mu;
        let c2 = p.h1 + lambda + (p.h2 + lambda) / mu;
        let c1 = (p.h1 * p.h2 + lambda * (p.h1 + p.h2)) / mu + k;
        let c0 = k * (p.h2 + lambda) / mu;
        let roots = cubic_roots(c2, c1, c0);
        // The real root whose left eigenvector has the best-conditioned w-normalisation.
        let det = |x: f64| x * ((p.h1 + p.h2) / m + x) + k / m;
        let x_f = roots
            .iter()
            .filter(|r| r.im == 0.0 && r.re != 0.0)
            .map(|r| r.re)
            .max_by(|a, b| (det(*a).abs()).total_cmp(&det(*b).abs()))
            .ok_or(NOT_SEPARABLE)?;
        let d = det(x_f);
        let scale = x_f * x_f + k / m + ((p.h1 + p.h2) / m).powi(2);
        if d.is_nan() || d.abs() <= 1e-9 * scale {
            return Err(NOT_SEPARABLE);
        }
        let (m_w, a_vw) = (mu / m, -(p.h1 * mu - p.h2) / (m * m));
        let l_u = k * (-p.h2 / mu - x_f) / d;
        let l_v = -(x_f * (p.h1 - p.h2 / mu) + k) / d;
        // The load's part of l: l_f·(R_f − x_f I) = −(l_mech·G), R_f the rotation of (sin, cos).
        let g_s = l_v * p.a / m + p.a;
        let g_1 = l_v * p.f2 / m - p.f2 / mu;
        let denom = omega * omega + x_f * x_f;
        let (l_s, l_c, l_1) = (g_s * x_f / denom, g_s * omega / denom, g_1 / x_f);
        let slow = [
            [-m_w * l_u, 1.0 - m_w * l_v],
            [-k / m - a_vw * l_u, -(p.h1 + p.h2) / m - a_vw * l_v],
        ];
        Ok(Self {
            x_f,
            l_u,
            l_v,
            // l_f·f(σ) = Re(Z·(l_c − i·l_s)·e^{iωσ}) + l_1.
            l_harm: C64::new(l_c, -l_s),
            l_1,
            m_w,
            a_vw,
            slow,
        })
    }

    /// The coordinates (u1, u2, V, η) from a state: V = (v1 + μ·v2)/(1 + μ) and
    /// η = w + l_u·u1 + l_V·V + l_f·f(t₀).
    fn coordinates(&self, p: &Params) -> [([f64; 4], C64, f64); 4] {
        let m = 1.0 + p.mu;
        let eta_row = [
            self.l_u,
            0.0,
            1.0 + self.l_v / m,
            -1.0 + self.l_v * p.mu / m,
        ];
        [
            plain(PICK[0]),
            plain(PICK[1]),
            ([0.0, 0.0, 1.0 / m, p.mu / m], ZERO, 0.0),
            (eta_row, self.l_harm, self.l_1),
        ]
    }
}

/// The engaged mode by divided differences, whatever its exponents.
#[cfg(test)]
pub(crate) fn engaged_robust(p: &Params, omega: f64) -> Result<Mode, Error> {
    engaged_robust_with(p, omega, &Deflation::new(p, omega)?)
}

fn engaged_robust_with(p: &Params, omega: f64, f: &Deflation) -> Result<Mode, Error> {
    let (k, m) = (p.n1 * p.n1, 1.0 + p.mu);
    let (m_w, a_vw, l_u, l_v) = (f.m_w, f.a_vw, f.l_u, f.l_v);
    let mut b = Builder::new(omega);
    let fast = b.node(re(f.x_f));
    let eta = Signal::part(source(3, re(1.0)), &[fast]);
    let load_part = b.harmonic(f.l_harm).plus(&b.constant(f.l_1), re(1.0));
    let slow = f.slow;
    let [r1, r2] = quadratic_roots(
        slow[0][0] + slow[1][1],
        slow[0][0] * slow[1][1] - slow[0][1] * slow[1][0],
    );
    let slow_roots = [b.node(r1), b.node(r2)];
    let u_input = eta.clone().plus(&load_part, re(-1.0));
    let u_input = Signal::default().plus(&u_input, re(m_w));
    let v_input = Signal::default()
        .plus(&eta, re(a_vw))
        .plus(&load_part, re(-a_vw))
        .plus(&b.harmonic(C64::new(0.0, -p.a / m)), re(1.0))
        .plus(&b.constant(p.f2 / m), re(1.0));
    let y0 = [source(0, re(1.0)), source(2, re(1.0))];
    let [u1, v] = block2(slow, slow_roots, r1, y0, [&u_input, &v_input]);
    let w = eta
        .plus(&load_part, re(-1.0))
        .plus(&u1, re(-l_u))
        .plus(&v, re(-l_v));
    let v1 = v.clone().plus(&w, re(m_w));
    let v2 = v.plus(&w, re(-1.0 / m));
    let u2 = b.held(1).plus(&v2.integral(b.zero), re(1.0));
    b.outputs = [u1, u2, v1, v2, w.clone(), w];
    let _ = k;
    b.finish(Kind::Engaged, f.coordinates(p), p, omega)
}

#[cfg(test)]
mod tests;
