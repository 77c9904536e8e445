//! One stretch of motion in one mode, from a state at t₀: its exact value at any σ = t − t₀,
//! the first instant its switching function turns negative (`piece/search.rs`), its integrals
//! and its Jacobian.

use nalgebra::Matrix3;

use super::expoly::{cexp, integral_of_exp, C64};
use super::mode::{Kind, Mode, G, MAX_NODES, MAX_TERMS, OUTPUTS, U1, U2, V1, V2, W};

mod search;

const ZERO: C64 = C64::new(0.0, 0.0);

/// Where a piece's switching function turns negative: σ, and e^{νσ} for every node where the
/// root finder evaluated them at σ itself (the piece's end then needs them again: its state
/// and integrals; `None` where σ is a point of the scan, whose exponentials are marched).
pub(crate) struct Crossing {
    pub(crate) sigma: f64,
    pub(crate) exps: Option<[C64; MAX_NODES]>,
}

/// A mode's motion from one state: each output as one real-valued exponential polynomial.
pub(crate) struct Piece<'m> {
    mode: &'m Mode,
    /// e^{iωt₀}.
    z: C64,
    /// Each output's coefficients over the mode's basis, output after output.
    ///
    /// Sized to the mode's basis, not to [`MAX_TERMS`]: a fixed block for the largest basis
    /// (4.6 KB) had to be zeroed for every period, while the fast path's modes use a handful
    /// of terms.
    coefficients: Vec<C64>,
    /// The switching function's terms as its value and slope read them, one of each
    /// conjugate pair (`Mode::half`) with the pair's weight (1 or 2) taken into both
    /// coefficients: laid out in the order they are read, for the scan's hundred evaluations
    /// a period (see `switching_at`), and with each coefficient times the term's exponent ν,
    /// so that the slope costs two real products a term, as the value does.
    switch_terms: Vec<SwitchTerm>,
    /// Whether the piece starts from a state given to it (`Piece::new`), not at a switch: only
    /// there can a fast decay start with weight and turn the switching function within the
    /// scan's first step (see [`Piece::transient`]).
    fresh: bool,
}

/// One term of the switching function: weight × coefficient c, weight × c·ν, and the term's
/// node and power of σ. The weight is 1 or 2, so taking it in first changes no bit.
#[derive(Debug, Clone, Copy)]
struct SwitchTerm {
    c: C64,
    rate: C64,
    node: usize,
    k: usize,
}

impl<'m> Piece<'m> {
    /// The motion from (u1, u2, v1, v2) at t₀; `omega` is the load's frequency.
    pub(crate) fn new(mode: &'m Mode, t0: f64, state: [f64; 4], omega: f64) -> Self {
        let mut piece = Self {
            mode,
            z: ZERO,
            coefficients: Vec::with_capacity(OUTPUTS * mode.basis.len()),
            switch_terms: Vec::with_capacity(mode.half.len()),
            fresh: true,
        };
        piece.restart(mode, t0, state, omega);
        piece.fresh = true;
        piece
    }

    /// Makes this the motion in `mode` from (u1, u2, v1, v2) at t₀, in place.
    ///
    /// Why in place: a period's pieces reuse one piece's storage rather than allocate their
    /// own.
    pub(crate) fn restart(&mut self, mode: &'m Mode, t0: f64, state: [f64; 4], omega: f64) {
        let (s, c) = crate::math::sin_cos(omega * t0);
        let z = C64::new(c, s);
        let mut q = [0.0; 4];
        for (qj, (row, harm, cons)) in q.iter_mut().zip(&mode.coordinates) {
            *qj = row.iter().zip(&state).map(|(r, x)| r * x).sum::<f64>() + (z * harm).re + cons;
        }
        let n = mode.basis.len();
        self.coefficients.clear();
        self.coefficients.resize(OUTPUTS * n, ZERO);
        let outputs = &mut self.coefficients[..];
        // Re(Z·h(σ)) = (Z·h + conj(Z·h))/2: the harmonic part and its conjugate. (Halving Z
        // first is exact, so Z/2 times h is (Z·h)/2 to the bit.)
        let half_z = z * 0.5;
        let mut sources = mode.lists.restart_sources.iter();
        for entry in &mode.lists.restart {
            let mut v = entry.constant;
            for &(j, r) in sources.by_ref().take(entry.sources) {
                v += r * q[j];
            }
            outputs[entry.at] += v;
            if entry.harmonic != ZERO {
                let h = entry.harmonic * half_z;
                outputs[entry.at] += h;
                outputs[entry.conj_at] += h.conj();
            }
        }
        if let Some(sign) = mode.switch_of_w {
            // Its response is w's times `sign` exactly, so its coefficients are too (the same
            // sums of the same products, negated or not).
            let (w, g) = outputs.split_at_mut(G * n);
            for (g, w) in g.iter_mut().zip(&w[W * n..]) {
                *g = *w * sign;
            }
        }
        self.switch_terms.clear();
        let g = &outputs[G * n..(G + 1) * n];
        self.switch_terms.extend(mode.half.iter().map(|&(t, w)| {
            let (node, k) = mode.basis[t];
            SwitchTerm {
                c: g[t] * w,
                rate: g[t] * mode.nodes.get(node) * w,
                node,
                k,
            }
        }));
        (self.mode, self.z, self.fresh) = (mode, z, false);
    }

    /// Output `o`'s coefficients over the mode's basis.
    fn out(&self, o: usize) -> &[C64] {
        let n = self.mode.basis.len();
        &self.coefficients[o * n..(o + 1) * n]
    }

    /// The basis σᵏe^{νσ} at σ, given e^{νσ} for every node (`Mode::exps`): its terms in
    /// `mode.half`, the only ones [`Piece::dot`] reads (the others are left zero).
    ///
    /// Why the exponentials are passed in: a piece's end needs them for its state and its
    /// integrals alike, and they were computed twice there (some 3 % of a steady state).
    pub(crate) fn basis_at(&self, sigma: f64, exps: &[C64; MAX_NODES]) -> [C64; MAX_TERMS] {
        let mut b = [ZERO; MAX_TERMS];
        for &(t, _) in &self.mode.half {
            let (node, k) = self.mode.basis[t];
            let p = match k {
                0 => 1.0,
                1 => sigma,
                _ => sigma.powi(k as i32),
            };
            b[t] = exps[node] * p;
        }
        b
    }

    /// Re Σ cₜ·bₜ over the mode's basis, for coefficients of a real function (conjugate
    /// terms with conjugate coefficients): over one term of each conjugate pair, twice.
    fn dot(&self, coefficients: &[C64], basis: &[C64; MAX_TERMS]) -> f64 {
        self.mode.half.iter().fold(0.0, |acc, &(t, w)| {
            let (c, b) = (coefficients[t], basis[t]);
            acc + w * (c.re * b.re - c.im * b.im)
        })
    }

    /// (u1, u2, v1, v2) where the basis is `basis` (from [`Piece::basis_at`]).
    pub(crate) fn state_from(&self, basis: &[C64; MAX_TERMS]) -> [f64; 4] {
        [U1, U2, V1, V2].map(|o| self.dot(self.out(o), basis))
    }

    /// The switching function and its slope at σ, given e^{νσ} for every node.
    ///
    /// Fused, not through [`Values`]: the root finders call this a hundred times a period,
    /// and building the whole basis (two arrays of `MAX_TERMS`, zeroed first) for one
    /// function cost more than evaluating it.
    fn switching_at(&self, sigma: f64, exps: &[C64; MAX_NODES]) -> (f64, f64) {
        let (mut g, mut slope) = (0.0, 0.0);
        // A term c·σᵏe^{νσ} has the slope c·(ν·σᵏ + k·σᵏ⁻¹)e^{νσ}: with r = c·ν precomputed,
        // its real parts are Re(c·e) and Re(r·e), two real products each; one term of each
        // conjugate pair stands for both, weighted (see `Mode::half`, `SwitchTerm`).
        for &SwitchTerm {
            c,
            rate: r,
            node,
            k,
        } in &self.switch_terms
        {
            let e = exps[node];
            let ce = c.re * e.re - c.im * e.im;
            let re = r.re * e.re - r.im * e.im;
            match k {
                0 => {
                    g += ce;
                    slope += re;
                }
                1 => {
                    g += ce * sigma;
                    slope += re * sigma + ce;
                }
                _ => {
                    let p = sigma.powi(k as i32 - 1);
                    g += ce * p * sigma;
                    slope += re * p * sigma + ce * k as f64 * p;
                }
            }
        }
        (g, slope)
    }

    /// The switching function and its slope at σ.
    fn switching(&self, sigma: f64) -> (f64, f64) {
        self.switching_at(sigma, &self.mode.exps(sigma))
    }

    /// The integrals of the characteristics over [0, τ]: ∫v1·sin ωt, ∫v1², ∫v2², ∫w², given
    /// e^{ντ} for every node (`Mode::exps`); with `gradient`, also each one's gradient with
    /// respect to the piece's starting (u1, v1, v2).
    ///
    /// How the gradient is had cheaply: each integral is a form in the output's coefficients
    /// c (linear for ∫v1·sin, quadratic for the others), and the coefficients move with the
    /// mode's coordinates q by the responses r_q. So δI = Re Σₜ Mₜ·δcₜ with Mₜ the form's
    /// weights (for a quadratic form Σ wₛₜcₛcₜPₛₜ, Mₛ gathers wₛₜPₛₜcₜ and Mₜ wₛₜPₛₜcₛ),
    /// gathered once from the integrals of the basis this function computes anyway; then
    /// ∂I/∂q = Re Σₜ Mₜ·r_q,ₜ, and the state's rows take it to (u1, v1, v2).
    pub(crate) fn integrals(
        &self,
        tau: f64,
        omega: f64,
        exps: &[C64; MAX_NODES],
        gradient: Option<&mut [[f64; 3]; 4]>,
    ) -> [f64; 4] {
        let mode = self.mode;
        let wanted = gradient.is_some();
        // The forms' weights, ∫v1·sin's, then ∫v1²'s, ∫v2²'s and ∫w²'s, each over the basis:
        // only where the gradient is wanted (the other periods need not zero them).
        let n = mode.basis.len();
        let mut weights = if wanted {
            vec![ZERO; 4 * n]
        } else {
            Vec::new()
        };
        let nodes = &mode.nodes;
        let nu = |t: usize| nodes.get(mode.basis[t].0);
        let power = |t: usize| mode.basis[t].1;
        // ∫v1·sin(ω(t₀ + σ)), sin(ω(t₀ + σ)) = (−iZ·e^{iωσ} + i·conj(Z)·e^{−iωσ})/2.
        let iw = C64::new(0.0, omega);
        let up = C64::new(0.0, -0.5) * self.z;
        let rotation = cexp(iw * tau);
        // The term conjugate to t contributes to the e^{−iωσ} half the conjugate of what t
        // contributes to the e^{iωσ} half: twice the real part of the one half is the whole.
        let mut v1_sin = 0.0;
        for &t in &mode.v1_terms {
            let c = self.out(V1)[t];
            if c == ZERO && !wanted {
                continue;
            }
            let e = exps[mode.basis[t].0];
            let plus = power_integral(power(t), nu(t) + iw, tau, e * rotation);
            v1_sin += 2.0 * (c * (up * plus)).re;
            if wanted {
                weights[t] = 2.0 * up * plus;
            }
        }
        // The quadratic integrals share the integrals of the basis' pairwise products; only
        // the pairs the velocities use take part (`Mode::pairs`, one of each conjugate
        // couple), and w² only where the coupling dissipates.
        let outputs: &[usize] = if mode.kind == Kind::Engaged {
            &[V1, V2, W]
        } else {
            &[V1, V2]
        };
        let mut sq = [0.0; 3];
        for &(s, t, weight) in &mode.pairs {
            let mut products = [ZERO; 3];
            for (p, &o) in products.iter_mut().zip(outputs) {
                let c = self.out(o);
                *p = c[s] * c[t];
            }
            let (es, et) = (exps[mode.basis[s].0], exps[mode.basis[t].0]);
            let pair = power_integral(power(s) + power(t), nu(s) + nu(t), tau, es * et) * weight;
            for (acc, p) in sq.iter_mut().zip(products) {
                *acc += (p * pair).re;
            }
            if wanted {
                for (i, &o) in outputs.iter().enumerate() {
                    let c = self.out(o);
                    let form = &mut weights[(i + 1) * n..(i + 2) * n];
                    form[s] += pair * c[t];
                    form[t] += pair * c[s];
                }
            }
        }
        if let Some(g) = gradient {
            let forms = [V1, V1, V2, W];
            for (i, (g, &o)) in g.iter_mut().zip(&forms).enumerate() {
                if i == 3 && mode.kind != Kind::Engaged {
                    continue;
                }
                for (slot, (row, _, _)) in mode.coordinates.iter().enumerate() {
                    let response = &mode.response[(o, slot)];
                    let form = &weights[i * n..(i + 1) * n];
                    let by_q: f64 = form.iter().zip(response).map(|(m, r)| (m * r).re).sum();
                    if by_q == 0.0 {
                        continue;
                    }
                    add_through_row(g, by_q, row);
                }
            }
        }
        [v1_sin, sq[0], sq[1], sq[2]]
    }

    /// ∂o(τ)/∂(u1, v1, v2)(0) for output `o`, where the basis is `basis` (from
    /// [`Piece::basis_at`] at τ); u2(0) moves u2(τ) alone, one for one.
    pub(crate) fn sensitivity(&self, o: usize, basis: &[C64; MAX_TERMS]) -> [f64; 3] {
        let mut gradient = [0.0; 3];
        let mode = self.mode;
        for (slot, (row, _, _)) in mode.coordinates.iter().enumerate() {
            // Re Σ w·cₜbₜ over the response's nonzero terms (`Lists::sensitivity_terms`; a
            // coordinate that reads none of u1, v1, v2, u2's, has none).
            let (start, end) = mode.lists.sensitivity_ranges[o][slot];
            let h = mode.lists.sensitivity_terms[start..end]
                .iter()
                .fold(0.0, |acc, &(t, c)| {
                    acc + (c.re * basis[t].re - c.im * basis[t].im)
                });
            if h == 0.0 {
                continue;
            }
            add_through_row(&mut gradient, h, row);
        }
        gradient
    }

    /// The switching function's slope at σ, given e^{νσ} for every node.
    pub(crate) fn switching_slope(&self, sigma: f64, exps: &[C64; MAX_NODES]) -> f64 {
        self.switching_at(sigma, exps).1
    }

    /// ∂(u1, v1, v2)(τ)/∂(u1, v1, v2)(0), the piece's transition matrix, where the basis is
    /// `basis` (from [`Piece::basis_at`] at τ).
    pub(crate) fn jacobian_from(&self, basis: &[C64; MAX_TERMS]) -> Matrix3<f64> {
        let rows = [U1, V1, V2].map(|o| self.sensitivity(o, basis));
        Matrix3::from_fn(|r, c| rows[r][c])
    }
}

/// Adds `h` times a coordinate's row, read at (u1, v1, v2) (a row is over (u1, u2, v1, v2)),
/// to a gradient with respect to the piece's starting (u1, v1, v2): ∂/∂q taken to the state.
fn add_through_row(gradient: &mut [f64; 3], h: f64, row: &[f64; 4]) {
    for (g, x) in gradient.iter_mut().zip([0usize, 2, 3]) {
        *g += h * row[x];
    }
}

/// ∫₀^τ σᵏ·e^{zσ} dσ, given e^{zτ}: the closed form for k = 0, the upward recursion
/// Iₖ = (τᵏe^{zτ} − k·Iₖ₋₁)/z where it is stable (|zτ| beyond 2k + 2), and composite
/// Gauss–Legendre otherwise (only confluent modes have k > 0).
#[inline]
fn power_integral(k: usize, z: C64, tau: f64, exp_tau: C64) -> C64 {
    if k == 0 {
        let n = z.norm_sqr();
        if n * tau * tau < 0.25 {
            return integral_of_exp(z, tau);
        }
        // (e^{zτ} − 1)/z, the division written as a product with conj(z)/|z|².
        return (exp_tau - 1.0) * (z.conj() * n.recip());
    }
    if (z * tau).norm() >= 2.0 * k as f64 + 2.0 {
        let mut i = (exp_tau - 1.0) / z;
        for j in 1..=k {
            i = (exp_tau * tau.powi(j as i32) - i * j as f64) / z;
        }
        return i;
    }
    gauss_legendre(k, z, tau)
}

/// Nodes and weights of 16-point Gauss–Legendre quadrature on [−1, 1] (half of them; the rule
/// is symmetric).
const GL16: [(f64, f64); 8] = [
    (0.095_012_509_837_637_44, 0.189_450_610_455_068_5),
    (0.281_603_550_779_258_9, 0.182_603_415_044_923_6),
    (0.458_016_777_657_227_4, 0.169_156_519_395_002_5),
    (0.617_876_244_402_643_8, 0.149_595_988_816_576_7),
    (0.755_404_408_355_003, 0.124_628_971_255_533_9),
    (0.865_631_202_387_831_7, 0.095_158_511_682_492_8),
    (0.944_575_023_073_232_6, 0.062_253_523_938_647_9),
    (0.989_400_934_991_649_9, 0.027_152_459_411_754_1),
];

/// ∫₀^τ σᵏe^{zσ} dσ by 16-point Gauss–Legendre on subintervals short enough (|z|·h ≤ 1/2)
/// that the rule is exact to rounding for the degrees that occur (k ≤ 14).
fn gauss_legendre(k: usize, z: C64, tau: f64) -> C64 {
    let pieces = ((2.0 * z.norm() * tau).ceil() as usize).clamp(1, 10_000);
    let h = tau / pieces as f64;
    let mut sum = C64::new(0.0, 0.0);
    for p in 0..pieces {
        let mid = (p as f64 + 0.5) * h;
        for &(x, w) in &GL16 {
            for s in [mid - 0.5 * h * x, mid + 0.5 * h * x] {
                sum += cexp(z * s) * (w * s.powi(k as i32));
            }
        }
    }
    sum * (0.5 * h)
}

#[cfg(test)]
mod tests;
