//! Exponential polynomials, the exact solutions of the model's linear modes: sums of terms
//! c·σᵏ·e^{νσ} with complex c and ν. They are built from divided differences of σ ↦ e^{zσ} over
//! the modes' exponents (eigenvalues, ±iω, 0), which solve every constant-coefficient linear
//! ODE with exponential input: y' = xy + e^{ρσ}, y(0) = 0 has y = e[x, ρ](σ), a 2×2 system's
//! propagator is e[r₁]·I + e[r₁, r₂]·(M − r₁I) (Putzer), its forced response
//! e[r₁, ρ]·I + e[r₁, r₂, ρ]·(M − r₁I), and an integral adds the node 0.
//!
//! Exponents that (nearly) coincide — a double root at critical damping, a root at ±iω at an
//! undamped resonance, a zero root meeting a constant load — make the textbook formula
//! (e^{aσ} − e^{bσ})/(a − b) lose digits. Nodes closer than [`CLUSTER`] (relative to the time
//! scale) are therefore taken as one cluster and expanded in a Taylor series about one of them,
//! which gives terms σᵏe^{νσ} with k > 0: exact to rounding whatever the spacing.

use nalgebra::Complex;

/// A complex number.
pub(crate) type C64 = Complex<f64>;

/// Nodes closer than this, times the time scale, form a cluster (expanded, not differenced).
/// Differencing nodes at least this far apart loses at most about eps/CLUSTER ≈ 2e-13.
const CLUSTER: f64 = 1e-3;

/// Taylor terms of a cluster expansion beyond the first: the next would be below
/// (2·CLUSTER)⁷/7! ≈ 3e-23 of the first, whatever the cluster's size.
const EXPANSION: usize = 6;

/// e^z on every target by the same `libm` path.
pub(crate) fn cexp(z: C64) -> C64 {
    let (s, c) = crate::math::sin_cos(z.im);
    let m = crate::math::exp(z.re);
    C64::new(m * c, m * s)
}

/// A multiset of node indices (at most [`SET`]), kept sorted so that equal sets compare equal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NodeSet {
    n: [u8; SET],
    len: u8,
}

/// The most nodes in one divided difference.
const SET: usize = 8;

impl NodeSet {
    /// The set of the given indices.
    pub(crate) fn of(nodes: &[usize]) -> Self {
        let mut s = Self {
            n: [0; SET],
            len: 0,
        };
        for &i in nodes {
            s = s.with(i);
        }
        s
    }

    /// This set with one more index.
    pub(crate) fn with(mut self, i: usize) -> Self {
        let len = usize::from(self.len);
        assert!(len < SET, "a divided difference over more than {SET} nodes");
        // The first `len` are sorted: insert in place (no general sort, whose code the .wasm
        // would carry for eight bytes).
        let mut at = len;
        while at > 0 && self.n[at - 1] > i as u8 {
            self.n[at] = self.n[at - 1];
            at -= 1;
        }
        self.n[at] = i as u8;
        self.len += 1;
        self
    }

    fn without(mut self, k: usize) -> Self {
        let len = usize::from(self.len);
        self.n.copy_within(k + 1..len, k);
        self.len -= 1;
        self
    }

    fn get(&self, k: usize) -> usize {
        usize::from(self.n[k])
    }

    fn len(&self) -> usize {
        usize::from(self.len)
    }
}

/// The exponents of one mode, by index; the time scale sets what counts as close.
#[derive(Debug, Clone)]
pub(crate) struct Nodes {
    nu: Vec<C64>,
    scale: f64,
}

impl Nodes {
    /// An empty table for a mode integrated over times of about `scale`, with room for
    /// `room` exponents: a mode's every exponent at once, since a table grown push by push was
    /// a good part of the allocations a mode's construction makes for every ω.
    pub(crate) fn new(scale: f64, room: usize) -> Self {
        Self {
            nu: Vec::with_capacity(room),
            scale,
        }
    }

    /// The index of exponent `nu`, added if new (equal exponents share an index).
    pub(crate) fn index(&mut self, nu: C64) -> usize {
        if let Some(i) = self.nu.iter().position(|&v| v == nu) {
            return i;
        }
        self.nu.push(nu);
        self.nu.len() - 1
    }

    /// The table at another time scale, with the exponents at the given indices replaced
    /// (the load's ±iω where a mode is rebuilt at another ω).
    pub(crate) fn retime(&mut self, scale: f64, changes: &[(usize, C64)]) {
        self.scale = scale;
        for &(i, nu) in changes {
            self.nu[i] = nu;
        }
    }

    /// The exponent of index `i`.
    pub(crate) fn get(&self, i: usize) -> C64 {
        self.nu[i]
    }

    /// How many exponents.
    pub(crate) fn len(&self) -> usize {
        self.nu.len()
    }

    /// The divided difference e[ν_S](σ) of σ ↦ e^{zσ} over the nodes `set` (repeats
    /// allowed); `memo` keeps the ones computed, since the recursion meets each many times.
    pub(crate) fn divided_difference(
        &self,
        set: NodeSet,
        memo: &mut Vec<(NodeSet, ExpPoly)>,
    ) -> usize {
        if let Some(i) = memo.iter().position(|(s, _)| *s == set) {
            return i;
        }
        let nu = |k: usize| self.nu[set.get(k)];
        let n = set.len();
        // The two nodes farthest apart.
        let (mut ia, mut ib, mut far) = (0, 0, 0.0);
        for i in 0..n {
            for j in i + 1..n {
                let d = (nu(i) - nu(j)).norm_sqr();
                if d > far {
                    (ia, ib, far) = (i, j, d);
                }
            }
        }
        let out = if n == 1 {
            ExpPoly::exp(set.get(0))
        } else if far * self.scale * self.scale < CLUSTER * CLUSTER {
            self.cluster(set)
        } else {
            // f[S] = (f[S∖a] − f[S∖b]) / (ν_b − ν_a), a division by the largest gap, so each
            // level loses at most the digits of one well-separated gap.
            let inv = (nu(ib) - nu(ia)).inv();
            let a = self.divided_difference(set.without(ia), memo);
            let b = self.divided_difference(set.without(ib), memo);
            let mut out = memo[a].1.clone().scaled(inv);
            out.add_scaled(&memo[b].1, -inv);
            out
        };
        memo.push((set, out));
        memo.len() - 1
    }

    /// A cluster's divided difference as a Taylor series about its first node m:
    /// e[S](σ) = e^{mσ} Σⱼ hⱼ(δ) σ^{n+j}/(n+j)!, δ the nodes' offsets from m, n = |S| − 1 and
    /// hⱼ the complete homogeneous symmetric polynomial of degree j.
    fn cluster(&self, set: NodeSet) -> ExpPoly {
        let m = self.nu[set.get(0)];
        let n = set.len() - 1;
        // hⱼ(δ) are the coefficients of Π 1/(1 − δx): multiply the series in one factor at a time.
        let mut h = [C64::new(0.0, 0.0); EXPANSION + 1];
        h[0] = C64::new(1.0, 0.0);
        for k in 1..set.len() {
            let d = self.nu[set.get(k)] - m;
            for j in 1..=EXPANSION {
                h[j] += d * h[j - 1];
            }
        }
        let mut factorial = (1..=n).fold(1.0, |f, i| f * i as f64);
        let mut out = ExpPoly::default();
        for (j, hj) in h.iter().enumerate() {
            if j > 0 {
                factorial *= (n + j) as f64;
            }
            if *hj != C64::new(0.0, 0.0) {
                out.push(*hj / factorial, set.get(0), n + j);
            }
        }
        out
    }
}

/// One term c·σᵏ·e^{νσ}, its exponent by index into the mode's [`Nodes`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Term {
    pub(crate) c: C64,
    pub(crate) node: usize,
    pub(crate) k: usize,
}

/// A sum of [`Term`]s, at most one per (node, k).
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct ExpPoly {
    terms: Vec<Term>,
}

impl ExpPoly {
    /// e^{νσ} for the node of index `node`.
    pub(crate) fn exp(node: usize) -> Self {
        let mut p = Self::default();
        p.push(C64::new(1.0, 0.0), node, 0);
        p
    }

    /// The terms.
    pub(crate) fn terms(&self) -> &[Term] {
        &self.terms
    }

    /// Adds c·σᵏ·e^{νσ}.
    pub(crate) fn push(&mut self, c: C64, node: usize, k: usize) {
        match self.terms.iter_mut().find(|t| t.node == node && t.k == k) {
            Some(t) => t.c += c,
            None => self.terms.push(Term { c, node, k }),
        }
    }

    /// Adds `s` times `other`.
    pub(crate) fn add_scaled(&mut self, other: &ExpPoly, s: C64) {
        for t in other.terms() {
            self.push(t.c * s, t.node, t.k);
        }
    }

    /// This polynomial times `s`.
    pub(crate) fn scaled(mut self, s: C64) -> Self {
        for t in &mut self.terms {
            t.c *= s;
        }
        self
    }
}

/// What evaluating exponential polynomials at one σ needs (in tests): e^{νσ} for every node.
#[cfg(test)]
pub(crate) struct At {
    sigma: f64,
    exp: Vec<C64>,
}

#[cfg(test)]
impl At {
    /// The exponentials of every node at σ.
    pub(crate) fn new(nodes: &Nodes, sigma: f64) -> Self {
        Self {
            sigma,
            exp: nodes.nu.iter().map(|&v| cexp(v * sigma)).collect(),
        }
    }
}

#[cfg(test)]
impl ExpPoly {
    /// The value at the instant `at` describes.
    pub(crate) fn eval(&self, at: &At) -> C64 {
        self.terms().iter().fold(C64::new(0.0, 0.0), |acc, t| {
            acc + t.c * at.exp[t.node] * at.sigma.powi(t.k as i32)
        })
    }

    /// d/dσ: each term c·σᵏe^{νσ} gives c·ν·σᵏe^{νσ} + c·k·σ^{k−1}e^{νσ}.
    pub(crate) fn derivative(&self, nodes: &Nodes) -> Self {
        let mut out = Self::default();
        for t in self.terms() {
            out.push(t.c * nodes.get(t.node), t.node, t.k);
            if t.k > 0 {
                out.push(t.c * t.k as f64, t.node, t.k - 1);
            }
        }
        out
    }
}

/// The coefficients 1/(m+1)! of φ₁(x) = Σ xᵐ/(m+1)!, m = 0 … 17.
const PHI1: [f64; 18] = {
    let mut c = [1.0; 18];
    let mut m = 1;
    while m < 18 {
        c[m] = c[m - 1] / (m + 1) as f64;
        m += 1;
    }
    c
};

/// ∫₀^τ e^{zσ} dσ = τ·φ₁(zτ), φ₁(x) = (eˣ − 1)/x, without cancellation near x = 0.
pub(crate) fn integral_of_exp(z: C64, tau: f64) -> C64 {
    let x = z * tau;
    if x.norm_sqr() < 0.25 {
        // φ₁(x) = Σ xᵐ/(m+1)!: 18 terms leave less than 0.5¹⁸/19! ≈ 3e-23. By Horner's rule
        // on the coefficients' table: the characteristics' integrals take this path for
        // every pair of terms whose exponents nearly cancel, and a division per term was the
        // costliest arithmetic of a period.
        // Only as many terms as |x| needs for a remainder below 1e-19 (|x|ᵐ/(m+1)!).
        let r2 = x.norm_sqr();
        let terms = if r2 == 0.0 {
            return C64::new(tau, 0.0);
        } else if r2 < 1e-8 {
            5
        } else if r2 < 1e-4 {
            8
        } else if r2 < 1e-2 {
            11
        } else {
            PHI1.len()
        };
        let mut sum = C64::new(PHI1[terms - 1], 0.0);
        for &c in PHI1[..terms - 1].iter().rev() {
            sum = sum * x + c;
        }
        sum * tau
    } else {
        (cexp(x) - 1.0) / z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> C64 {
        C64::new(re, im)
    }

    fn dd(nodes: &Nodes, set: &[usize]) -> ExpPoly {
        let mut memo = Vec::new();
        let i = nodes.divided_difference(NodeSet::of(set), &mut memo);
        memo.swap_remove(i).1
    }

    /// The textbook divided difference by recursion, for well-separated nodes.
    fn plain(nu: &[C64], sigma: f64) -> C64 {
        if nu.len() == 1 {
            return cexp(nu[0] * sigma);
        }
        let n = nu.len() - 1;
        (plain(&nu[1..], sigma) - plain(&nu[..n], sigma)) / (nu[n] - nu[0])
    }

    /// e[a, a + d](σ) = e^{aσ}·σ·φ₁(dσ) by its power series, independent of the cluster logic.
    fn pair_by_series(a: C64, d: C64, sigma: f64) -> C64 {
        let x = d * sigma;
        let (mut term, mut sum) = (c(1.0, 0.0), c(1.0, 0.0));
        for m in 1..40 {
            term = term * x / (m + 1) as f64;
            sum += term;
        }
        cexp(a * sigma) * sigma * sum
    }

    #[test]
    fn separated_nodes_give_the_textbook_value() {
        let mut nodes = Nodes::new(6.0, 8);
        let ids: Vec<usize> = [c(-0.05, 1.0), c(-0.05, -1.0), c(0.0, 3.0), c(-2.0, 0.0)]
            .into_iter()
            .map(|v| nodes.index(v))
            .collect();
        for sigma in [0.0, 0.3, 2.5, 6.0] {
            for len in 1..=4 {
                let nu: Vec<C64> = ids[..len].iter().map(|&i| nodes.get(i)).collect();
                let want = plain(&nu, sigma);
                let got = dd(&nodes, &ids[..len]).eval(&At::new(&nodes, sigma));
                assert!(
                    (got - want).norm() <= 1e-13 * (1.0 + want.norm()),
                    "{len} nodes, σ = {sigma}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn confluent_and_nearly_confluent_nodes_stay_exact() {
        for gap in [0.0, 1e-12, 1e-8, 1e-5, 2e-4, 3e-3, 0.1] {
            let mut nodes = Nodes::new(6.0, 8);
            let a = nodes.index(c(-0.3, 0.7));
            let b = nodes.index(c(-0.3 + gap, 0.7));
            let p = dd(&nodes, &[a, b]);
            for sigma in [0.5, 3.0, 6.0] {
                let want = pair_by_series(nodes.get(a), nodes.get(b) - nodes.get(a), sigma);
                let got = p.eval(&At::new(&nodes, sigma));
                // Differencing loses about eps/gap absolutely, whatever σ: relative to the
                // value the divided difference reaches over the time scale (6), not at σ.
                let scale = want.norm().max(6.0 * cexp(nodes.get(a) * sigma).norm());
                assert!(
                    (got - want).norm() <= 1e-13 * scale,
                    "gap {gap}, σ = {sigma}: {got} vs {want}"
                );
            }
            // The exact limit: e[a, a](σ) = σe^{aσ}.
            if gap == 0.0 {
                let at = At::new(&nodes, 2.0);
                assert!((p.eval(&at) - 2.0 * cexp(nodes.get(a) * 2.0)).norm() < 1e-15);
            }
        }
    }

    #[test]
    fn a_double_zero_integrated_twice_is_a_parabola() {
        // e[0, 0, 0](σ) = σ²/2: a constant load on a free, frictionless mass, integrated twice.
        let mut nodes = Nodes::new(10.0, 8);
        let z = nodes.index(c(0.0, 0.0));
        let p = dd(&nodes, &[z, z, z]);
        let at = At::new(&nodes, 3.0);
        assert!((p.eval(&at) - 4.5).norm() < 1e-14, "{:?}", p);
        // And next to a far node the recursion and the expansion combine.
        let far = nodes.index(c(-5.0, 0.0));
        let q = dd(&nodes, &[z, z, far]);
        let want = |s: f64| ((-5.0f64 * s).exp() - 1.0 + 5.0 * s) / 25.0; // e[0,0,-5](σ)
        for s in [0.1, 1.0, 7.0] {
            let got = q.eval(&At::new(&nodes, s));
            assert!(
                (got.re - want(s)).abs() < 1e-15 && got.im.abs() < 1e-15,
                "σ = {s}: {got}"
            );
        }
    }

    #[test]
    fn the_derivative_of_a_divided_difference_is_its_own_recurrence() {
        let mut nodes = Nodes::new(6.0, 8);
        let a = nodes.index(c(-0.2, 1.3));
        let b = nodes.index(c(-0.2, 1.3 + 1e-6));
        let z = nodes.index(c(0.0, 0.0));
        let p = dd(&nodes, &[a, b, z]);
        let dp = p.derivative(&nodes);
        let h = 1e-5;
        for s in [0.5, 4.0] {
            let fd =
                (p.eval(&At::new(&nodes, s + h)) - p.eval(&At::new(&nodes, s - h))) / (2.0 * h);
            let got = dp.eval(&At::new(&nodes, s));
            assert!(
                (got - fd).norm() < 1e-9 * got.norm().max(1.0),
                "σ = {s}: {got} vs {fd}"
            );
        }
    }

    #[test]
    fn the_integral_of_an_exponential_is_exact_near_zero_exponents() {
        for z in [
            c(0.0, 0.0),
            c(1e-12, 0.0),
            c(-1e-3, 2e-3),
            c(-0.7, 2.0),
            c(-300.0, 0.0),
        ] {
            for tau in [0.1, 2.0] {
                let got = integral_of_exp(z, tau);
                let want = if (z * tau).norm() < 1e-2 {
                    pair_by_series(c(0.0, 0.0), z, tau)
                } else {
                    (cexp(z * tau) - 1.0) / z
                };
                assert!(
                    (got - want).norm() <= 1e-14 * want.norm(),
                    "z = {z}, τ = {tau}: {got} vs {want}"
                );
            }
        }
    }
}
