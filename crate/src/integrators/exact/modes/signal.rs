//! The robust way to a mode: its outputs as signals, sums of divided differences of the
//! exponentials e^{νσ} (`expoly.rs`) times combinations of the mode's sources, built block by
//! block and turned into a [`Mode`] by [`Builder::finish`].

use super::super::expoly::{ExpPoly, NodeSet, Nodes, C64};
use super::super::mode::{
    Kind, Mode, Response, CONST, HARM, MAX_NODES, MAX_TERMS, OUTPUTS, SOURCES, V1, V2, W,
};
use crate::model::error::Error;
use crate::model::params::Params;

/// A coefficient for each source slot.
pub(super) type Sources = [C64; SOURCES];

pub(super) const ZERO: C64 = C64::new(0.0, 0.0);

pub(super) fn source(slot: usize, c: C64) -> Sources {
    let mut s = [ZERO; SOURCES];
    s[slot] = c;
    s
}

pub(super) fn re(x: f64) -> C64 {
    C64::new(x, 0.0)
}

/// A signal of σ: a sum of divided differences e[S](σ), each times a combination of sources.
#[derive(Debug, Clone, Default)]
pub(super) struct Signal {
    pub(super) parts: Vec<(Sources, NodeSet)>,
}

impl Signal {
    pub(super) fn part(sources: Sources, nodes: &[usize]) -> Self {
        Self {
            parts: vec![(sources, NodeSet::of(nodes))],
        }
    }

    pub(super) fn plus(mut self, other: &Signal, scale: C64) -> Self {
        for (s, n) in &other.parts {
            self.parts.push((s.map(|c| c * scale), *n));
        }
        self
    }

    /// ∫₀^σ: every divided difference gains the node 0.
    pub(super) fn integral(&self, zero: usize) -> Self {
        self.through(zero)
    }

    /// The response of y' = x·y + (this signal), y(0) = 0: convolution with e^{xσ} adds x.
    pub(super) fn through(&self, x: usize) -> Self {
        let mut out = self.clone();
        for (_, n) in &mut out.parts {
            *n = n.with(x);
        }
        out
    }
}

/// A two-coordinate block y' = M y + u(σ), solved by Putzer's formula: the propagator is
/// e[r₁]·I + e[r₁, r₂]·(M − r₁I), and the response to an input e[S] adds r₁ (and r₂) to its
/// nodes. `y0` are the initial values as combinations of sources, `u` the inputs.
pub(super) fn block2(
    m: [[f64; 2]; 2],
    roots: [usize; 2],
    r1: C64,
    y0: [Sources; 2],
    u: [&Signal; 2],
) -> [Signal; 2] {
    let shifted = [
        [re(m[0][0]) - r1, re(m[0][1])],
        [re(m[1][0]), re(m[1][1]) - r1],
    ];
    let mut out = [Signal::default(), Signal::default()];
    for (i, out_i) in out.iter_mut().enumerate() {
        for j in 0..2 {
            // The initial value: e[r₁]·δᵢⱼ + e[r₁, r₂]·(M − r₁I)ᵢⱼ.
            if i == j {
                out_i.parts.push((y0[j], NodeSet::of(&roots[..1])));
            }
            let scaled = y0[j].map(|c| c * shifted[i][j]);
            out_i.parts.push((scaled, NodeSet::of(&roots)));
            // The inputs, convolved with the propagator.
            for (s, n) in &u[j].parts {
                let first = n.with(roots[0]);
                let second = first.with(roots[1]);
                if i == j {
                    out_i.parts.push((*s, first));
                }
                out_i.parts.push((s.map(|c| c * shifted[i][j]), second));
            }
        }
    }
    out
}

/// Collects the signals of a mode and turns them into a [`Mode`].
pub(super) struct Builder {
    nodes: Nodes,
    /// The node ν = 0 (constants, and the integral of a signal).
    pub(super) zero: usize,
    omega_node: usize,
    /// Each output's signal (u1, u2, v1, v2, w, g), set by the mode being built.
    pub(super) outputs: [Signal; OUTPUTS],
}

impl Builder {
    pub(super) fn new(omega: f64) -> Self {
        let period = 2.0 * std::f64::consts::PI / omega;
        let mut nodes = Nodes::new(period, MAX_NODES);
        let zero = nodes.index(re(0.0));
        let omega_node = nodes.index(C64::new(0.0, omega));
        nodes.index(C64::new(0.0, -omega));
        Self {
            nodes,
            zero,
            omega_node,
            outputs: Default::default(),
        }
    }

    /// The signal that is the value of coordinate `j` held constant.
    pub(super) fn held(&self, j: usize) -> Signal {
        Signal::part(source(j, re(1.0)), &[self.zero])
    }

    /// Re(Z·c·e^{iωσ}): a harmonic signal of complex amplitude c.
    pub(super) fn harmonic(&self, c: C64) -> Signal {
        Signal::part(source(HARM, c), &[self.omega_node])
    }

    /// A constant signal.
    pub(super) fn constant(&self, c: f64) -> Signal {
        Signal::part(source(CONST, re(c)), &[self.zero])
    }

    /// Adds a node and its conjugate, returning the node's index.
    pub(super) fn node(&mut self, nu: C64) -> usize {
        self.nodes.index(nu.conj());
        self.nodes.index(nu)
    }

    pub(super) fn finish(
        self,
        kind: Kind,
        coordinates: [([f64; 4], C64, f64); 4],
        params: &Params,
        omega: f64,
    ) -> Result<Mode, Error> {
        // Each output as a sum over distinct node sets of their divided difference times a
        // combination of sources (the signals repeat node sets many times over).
        let mut memo: Vec<(NodeSet, ExpPoly)> = Vec::with_capacity(64);
        let mut polys: Vec<Vec<(Sources, usize)>> = Vec::new();
        for signal in &self.outputs {
            let mut merged: Vec<(NodeSet, Sources)> = Vec::new();
            for (s, n) in &signal.parts {
                match merged.iter_mut().find(|(m, _)| m == n) {
                    Some((_, acc)) => acc.iter_mut().zip(s).for_each(|(a, b)| *a += *b),
                    None => merged.push((*n, *s)),
                }
            }
            polys.push(
                merged
                    .into_iter()
                    .map(|(n, s)| (s, self.nodes.divided_difference(n, &mut memo)))
                    .collect(),
            );
        }
        // The basis: every term that occurs, and its conjugate.
        let mut basis: Vec<(usize, usize)> = Vec::new();
        let add = |b: &mut Vec<(usize, usize)>, t: (usize, usize)| {
            if !b.contains(&t) {
                b.push(t);
            }
        };
        for list in &polys {
            for (_, p) in list {
                for t in memo[*p].1.terms() {
                    add(&mut basis, (t.node, t.k));
                }
            }
        }
        let conj_node = |i: usize| -> usize {
            let target = self.nodes.get(i).conj();
            (0..self.nodes.len())
                .find(|&j| self.nodes.get(j) == target)
                .unwrap_or(i)
        };
        for i in 0..basis.len() {
            let (n, k) = basis[i];
            add(&mut basis, (conj_node(n), k));
        }
        let conj: Vec<usize> = basis
            .iter()
            .map(|&(n, k)| {
                basis
                    .iter()
                    .position(|&t| t == (conj_node(n), k))
                    .unwrap_or(0)
            })
            .collect();
        let mut response = Response::zeros(basis.len());
        for (o, list) in polys.iter().enumerate() {
            for (s, p) in list {
                for t in memo[*p].1.terms() {
                    let b = basis.iter().position(|&x| x == (t.node, t.k)).unwrap_or(0);
                    for (slot, c) in s.iter().enumerate() {
                        if *c != ZERO {
                            response[(o, slot)][b] += *c * t.c;
                        }
                    }
                }
            }
        }
        // An output's response to a real source (a coordinate, the constant input) is a real
        // function, read as one term of each conjugate pair twice and a real exponent's term
        // by its real part (`Piece::dot`): so a pair's coefficients must be conjugate and a
        // real term's real. They are, but where a conjugate pair of exponents is close enough
        // to be expanded about its (real) centre (a spring damped within some 1e-6 of
        // critical: e[r₁, r₂]) while one of them also stands alone (Putzer's e[r₁]), they are
        // not, and the reading doubled mass 1's start. Keeping the representation's real
        // part, which is the output, puts that right, and changes nothing elsewhere but
        // rounding. (The harmonic source's response is complex: a piece takes its real part.)
        for o in 0..OUTPUTS {
            for slot in (0..SOURCES).filter(|&s| s != HARM) {
                let r = &mut response[(o, slot)];
                for (t, &u) in conj.iter().enumerate() {
                    if u == t {
                        r[t] = C64::new(r[t].re, 0.0);
                    } else if u > t {
                        let c = (r[t] + r[u].conj()) * 0.5;
                        (r[t], r[u]) = (c, c.conj());
                    }
                }
            }
        }
        let uses = super::super::mode::output_terms(&response, &conj);
        let velocity = uses[V1] | uses[V2] | uses[W];
        let velocity_terms = (0..basis.len())
            .filter(|&t| velocity & (1 << t) != 0)
            .flat_map(|t| [t, conj[t]])
            .fold(Vec::new(), |mut v, t| {
                if !v.contains(&t) {
                    v.push(t);
                }
                v
            });
        let (v1_terms, pairs) =
            super::super::mode::quadratic_terms(kind, &conj, &uses, &velocity_terms);
        let conj_node: Vec<usize> = (0..self.nodes.len()).map(conj_node).collect();
        // Sample the switching function at most every half radian of its fastest oscillation,
        // and sixteen times a period of the load.
        let fastest = (0..self.nodes.len())
            .map(|i| self.nodes.get(i).im.abs())
            .fold(omega, f64::max)
            .max(params.n1);
        let scan = (0.5 / fastest).min(2.0 * std::f64::consts::PI / omega / 16.0);
        if basis.len() > MAX_TERMS || self.nodes.len() > MAX_NODES {
            return Err(Error::ExactUnsupported {
                what: "too many coinciding exponents",
            });
        }
        let half = super::super::mode::half_terms(&conj);
        Ok(Mode {
            kind,
            nodes: self.nodes,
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
            eigen: None,
        }
        .prepared())
    }
}
