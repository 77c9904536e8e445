//! The fast way to a mode's solution, for the usual case where its exponents are well apart:
//! the eigen-decomposition of the mode's matrix, written out. Each coordinate's response is a
//! sum of e^{λσ} over the eigenvalues λ, the harmonic input's adds e^{iωσ} (divided by iω − λ)
//! and the constant input's 1 (divided by −λ); u2 integrates v2 term by term. This is what the
//! divided differences of `modes.rs` reduce to when no two exponents are close, at a fraction
//! of their cost; where two are close, `modes.rs` builds the mode its robust way instead.

use nalgebra::{Matrix2, Matrix3};

use super::expoly::{Nodes, C64};
use super::mode::{
    harmonic_terms, Eigen, Kind, Mode, Response, CONST, HARM, MAX_NODES, MAX_TERMS, OUTPUTS,
    SOURCES, U2, V1, V2, W,
};
use crate::model::params::Params;

/// Exponents closer than this (times the period) take the robust way.
const GAP: f64 = 0.05;

const ZERO: C64 = C64::new(0.0, 0.0);

/// A mode as a linear system: its dynamic coordinates (at most three, the last decoupled
/// from nothing but driving the first two), their inputs, and the outputs as rows over them.
pub(crate) struct Linear {
    /// How many dynamic coordinates, and the source slot of each.
    pub(crate) d: usize,
    pub(crate) slots: [usize; 3],
    /// The mode's matrix: a 2×2 block on the first two coordinates, and for d = 3 a third
    /// coordinate with its own rate that drives them (row 3 is (0, 0, a₃₃)).
    pub(crate) a: [[f64; 3]; 3],
    /// The input Re(Z·h·e^{iωσ}) + c on each coordinate.
    pub(crate) harmonic: [C64; 3],
    pub(crate) constant: [f64; 3],
    /// Each output (except u2, which integrates v2) as a row over the coordinates, plus the
    /// load's own harmonic and constant parts where it enters directly.
    pub(crate) rows: [[f64; 3]; OUTPUTS],
    pub(crate) direct_harmonic: [C64; OUTPUTS],
    pub(crate) direct_constant: [f64; OUTPUTS],
}

/// The roots of x² − trace·x + det, the larger in magnitude first and the other from Vieta's
/// product, so that neither loses digits.
pub(crate) fn quadratic_roots(trace: f64, det: f64) -> [C64; 2] {
    let disc = trace * trace - 4.0 * det;
    if disc >= 0.0 {
        let s = disc.sqrt();
        let big = 0.5 * (trace + if trace >= 0.0 { s } else { -s });
        if big == 0.0 {
            return [C64::new(0.0, 0.0); 2];
        }
        [C64::new(big, 0.0), C64::new(det / big, 0.0)]
    } else {
        let im = 0.5 * (-disc).sqrt();
        [C64::new(0.5 * trace, im), C64::new(0.5 * trace, -im)]
    }
}

/// The bits of the parameters a mode's matrix, outputs and constant inputs come from.
fn parameter_bits(p: &Params) -> [u64; 7] {
    [p.mu, p.h1, p.h2, p.n1, p.a, p.f2, p.lambda].map(f64::to_bits)
}

/// The modal coordinates of an input on the coordinates: `inverse`·`g`, over the first `d`.
fn modal(inverse: &Matrix3<C64>, d: usize, g: &[C64; 3]) -> [C64; 3] {
    std::array::from_fn(|m| {
        if m < d {
            (0..d).map(|j| inverse[(m, j)] * g[j]).sum()
        } else {
            ZERO
        }
    })
}

/// Each output's response to the harmonic input (u2's aside), added to `response`: along each
/// eigenvector e[λ, iω] = (e^{iωσ} − e^{λσ})/(iω − λ), and the load's direct part.
fn harmonic_responses(response: &mut Response, e: &Eigen, d: usize, lin: &Linear, iw: C64) {
    let gh = modal(&e.inverse, d, &lin.harmonic);
    for o in 0..OUTPUTS {
        if o == U2 {
            continue;
        }
        for mi in 0..d {
            let h = e.along[o][mi] * gh[mi] / (iw - e.lambda[mi]);
            response[(o, HARM)][e.n_iw] += h;
            response[(o, HARM)][e.lam[mi]] -= h;
        }
        response[(o, HARM)][e.n_iw] += lin.direct_harmonic[o];
    }
}

/// u2 = u2(0) + ∫v2 for source slot `s`: each e^{νσ} integrates to (e^{νσ} − 1)/ν, the
/// constant to σ (the basis's last term, σ¹ at zero).
fn u2_response(
    response: &mut Response,
    basis: &[(usize, usize)],
    nodes: &Nodes,
    n_zero: usize,
    s: usize,
) {
    let sigma = nodes.len();
    for (t, &(node, k)) in basis.iter().enumerate() {
        let c = response[(V2, s)][t];
        if c == ZERO || k != 0 {
            continue;
        }
        if node == n_zero {
            response[(U2, s)][sigma] += c;
        } else {
            let nu = nodes.get(node);
            response[(U2, s)][t] += c / nu;
            response[(U2, s)][n_zero] -= c / nu;
        }
    }
}

/// Whether two of a mode's exponents (its eigenvalues, ±iω, 0) are within [`GAP`]/T of each
/// other, where the eigen-decomposition would lose digits.
fn too_close(lambda: &[C64], omega: f64) -> bool {
    let period = 2.0 * std::f64::consts::PI / omega;
    let d = lambda.len();
    let iw = C64::new(0.0, omega);
    let mut all = [ZERO; 6];
    all[..d].copy_from_slice(lambda);
    all[d..d + 3].copy_from_slice(&[iw, -iw, ZERO]);
    let all = &all[..d + 3];
    // Squared distances against the squared gap: the same test without a square root (a
    // hypot) for each of the fifteen pairs, for every mode a sweep builds.
    let gap = GAP / period;
    for (i, x) in all.iter().enumerate() {
        for y in &all[i + 1..] {
            if (x - y).norm_sqr() < gap * gap {
                return true;
            }
        }
    }
    false
}

/// The longest step at which the switching function is sampled: 0.5 over the fastest angular
/// frequency among the mode's eigenvalues', the load's and mass 1's own (a twelfth of its
/// oscillation), and at most a sixteenth of the period.
fn scan(lambda: &[C64], params: &Params, omega: f64) -> f64 {
    let period = 2.0 * std::f64::consts::PI / omega;
    let fastest = lambda
        .iter()
        .map(|x| x.im.abs())
        .fold(omega, f64::max)
        .max(params.n1);
    (0.5 / fastest).min(period / 16.0)
}

/// The mode by eigen-decomposition, or `None` where two of its exponents (eigenvalues, ±iω,
/// 0) are within [`GAP`]/T of each other.
pub(crate) fn build(
    lin: &Linear,
    kind: Kind,
    coordinates: [([f64; 4], C64, f64); 4],
    params: &Params,
    omega: f64,
) -> Option<Mode> {
    let period = 2.0 * std::f64::consts::PI / omega;
    let d = lin.d;
    let a = &lin.a;
    let [r1, r2] = quadratic_roots(a[0][0] + a[1][1], a[0][0] * a[1][1] - a[0][1] * a[1][0]);
    // Fixed arrays, not vectors: d ≤ 3, and a mode is solved for every ω a sweep visits.
    let lambda: [C64; 3] = [r1, r2, C64::new(a[2][2], 0.0)];
    if too_close(&lambda[..d], omega) {
        return None;
    }
    let iw = C64::new(0.0, omega);
    // Eigenvectors: of the 2×2 block for r₁, r₂ (whichever of its rows gives the better
    // conditioned vector), and for the third rate the block's response to its drive.
    let m = |i: usize, j: usize| C64::new(a[i][j], 0.0);
    let pair = |r: C64| -> [C64; 3] {
        let first = [m(0, 1), r - m(0, 0), ZERO];
        let second = [r - m(1, 1), m(1, 0), ZERO];
        let norm = |v: &[C64; 3]| v[0].norm_sqr() + v[1].norm_sqr();
        if norm(&first) >= norm(&second) {
            first
        } else {
            second
        }
    };
    let mut vectors = [pair(r1), pair(r2), [ZERO; 3]];
    if d == 3 {
        let x = lambda[2];
        let block = Matrix2::new(x - m(0, 0), -m(0, 1), -m(1, 0), x - m(1, 1));
        let drive = nalgebra::Vector2::new(m(0, 2), m(1, 2));
        let v = block.try_inverse()? * drive;
        vectors[2] = [v[0], v[1], C64::new(1.0, 0.0)];
    }
    // The inverse of the eigenvector matrix: the modal coordinates of each unit coordinate.
    let mut full = Matrix3::<C64>::identity();
    for (col, v) in vectors[..d].iter().enumerate() {
        for row in 0..d {
            full[(row, col)] = v[row];
        }
    }
    let inverse = full.try_inverse()?;
    // The constant input's modal parts, the same for every output.
    let g0 = modal(&inverse, d, &lin.constant.map(|c| C64::new(c, 0.0)));

    let mut nodes = Nodes::new(period, MAX_NODES);
    let mut lam = [0usize; 3];
    for (l, &x) in lam.iter_mut().zip(&lambda[..d]) {
        *l = nodes.index(x);
    }
    let n_iw = nodes.index(iw);
    nodes.index(-iw);
    let n_zero = nodes.index(ZERO);
    let mut basis: Vec<(usize, usize)> = Vec::with_capacity(nodes.len() + 1);
    basis.extend((0..nodes.len()).map(|n| (n, 0)));
    basis.push((n_zero, 1));
    // Every exponent once with power 0 (in node order), then σ¹ at zero.
    let mut response = Response::zeros(basis.len());
    // Each output's part along each eigenvector (u2's is never used: it integrates v2).
    let mut along = [[ZERO; 3]; OUTPUTS];
    for o in 0..OUTPUTS {
        if o == U2 {
            continue;
        }
        let row = &lin.rows[o];
        along[o] = std::array::from_fn(|mi| (0..d).map(|i| vectors[mi][i] * row[i]).sum());
        for (j, &slot) in lin.slots[..d].iter().enumerate() {
            for mi in 0..d {
                response[(o, slot)][lam[mi]] += along[o][mi] * inverse[(mi, j)];
            }
        }
        // The constant input: e[λ, 0] = (e^{λσ} − 1)/λ along each eigenvector.
        for mi in 0..d {
            let c = along[o][mi] * g0[mi] / lambda[mi];
            response[(o, CONST)][lam[mi]] += c;
            response[(o, CONST)][n_zero] -= c;
        }
        response[(o, CONST)][n_zero] += C64::new(lin.direct_constant[o], 0.0);
    }
    let mut eigen = Eigen {
        from: parameter_bits(params),
        lambda,
        inverse,
        along,
        lam,
        n_iw,
        n_zero,
        harmonic: [0; OUTPUTS],
    };
    harmonic_responses(&mut response, &eigen, d, lin, iw);
    response[(U2, 1)][n_zero] = C64::new(1.0, 0.0);
    for s in 0..SOURCES {
        u2_response(&mut response, &basis, &nodes, n_zero, s);
    }
    eigen.harmonic = harmonic_terms(&response);
    let conj_node: Vec<usize> = (0..nodes.len())
        .map(|i| {
            let target = nodes.get(i).conj();
            (0..nodes.len())
                .find(|&j| nodes.get(j) == target)
                .unwrap_or(i)
        })
        .collect();
    let term = |node: usize, k: usize| if k == 0 { node } else { nodes.len() };
    let conj: Vec<usize> = basis.iter().map(|&(n, k)| term(conj_node[n], k)).collect();
    let uses = super::mode::output_terms(&response, &conj);
    let velocity = uses[V1] | uses[V2] | uses[W];
    let mut velocity_terms = Vec::with_capacity(basis.len());
    velocity_terms.extend(
        (0..basis.len()).filter(|&t| basis[t].1 == 0 && velocity & (1 << t | 1 << conj[t]) != 0),
    );
    let (v1_terms, pairs) = super::mode::quadratic_terms(kind, &conj, &uses, &velocity_terms);
    debug_assert!(basis.len() <= MAX_TERMS);
    let scan = scan(&lambda[..d], params, omega);
    let half = super::mode::half_terms(&conj);
    Some(
        Mode {
            kind,
            nodes,
            basis,
            conj,
            response,
            coordinates,
            v1_terms,
            pairs,
            conj_node,
            half,
            scan,
            switch_of_w: None,
            lists: Default::default(),
            eigen: Some(Box::new(eigen)),
        }
        .prepared(),
    )
}

/// `mode`, built by [`build`] at another ω, made the mode `build` would build at `omega` for
/// the same parameters: what does not depend on ω is kept (the eigen-decomposition, the responses
/// to the coordinates and to the constant input, the terms and pairs the integrals use, the
/// sensitivity lists), and the rest is computed again as `build` computes it (the exponents
/// ±iω, the responses to the harmonic input, the scan, the lists a piece's start reads), in
/// the same operations on the same operands: every number is `build`'s to the bit. Returns
/// false, the mode left unfit for use, where `build` would not take this way at `omega`, or
/// the parameters or the kind of mode are not the same (to the bit), or the harmonic
/// responses reach other terms than before (an exact cancellation): the caller builds the
/// mode afresh.
///
/// Why: a sweep or a map's row visits one ω after another with the same parameters, and
/// building both modes afresh was a fifth of the exact sweep's time.
pub(crate) fn rebuild(
    mode: &mut Mode,
    lin: &Linear,
    kind: Kind,
    coordinates: [([f64; 4], C64, f64); 4],
    params: &Params,
    omega: f64,
) -> bool {
    let d = lin.d;
    let Some(mut e) = mode.eigen.take() else {
        return false;
    };
    // Compared bit by bit in a fold, not with `!=` on the arrays, which the wasm build makes a
    // call to a bytewise memcmp.
    let from = parameter_bits(params);
    let same = e.from.iter().zip(&from).fold(0, |x, (a, b)| x | (a ^ b)) == 0;
    if mode.kind != kind || !same || too_close(&e.lambda[..d], omega) {
        return false;
    }
    let iw = C64::new(0.0, omega);
    let period = 2.0 * std::f64::consts::PI / omega;
    mode.nodes
        .retime(period, &[(e.n_iw, iw), (e.n_iw + 1, -iw)]);
    for o in 0..OUTPUTS {
        mode.response[(o, HARM)].fill(ZERO);
    }
    harmonic_responses(&mut mode.response, &e, d, lin, iw);
    u2_response(&mut mode.response, &mode.basis, &mode.nodes, e.n_zero, HARM);
    // The terms the velocities use, and so the pairs the integrals take, follow from where
    // their responses are nonzero: the same where their harmonic ones are nonzero on the same
    // terms. (Other outputs' may differ: u2's on σ⁰ at zero is a sum that can cancel to 0.)
    let harmonic = harmonic_terms(&mode.response);
    if [V1, V2, W].iter().any(|&o| harmonic[o] != e.harmonic[o]) {
        return false;
    }
    e.harmonic = harmonic;
    mode.scan = scan(&e.lambda[..d], params, omega);
    mode.coordinates = coordinates;
    mode.refresh_harmonic(&harmonic);
    mode.eigen = Some(e);
    true
}
