//! A solved mode: the basis of terms σᵏe^{νσ} over its exponents, and each output's response
//! to each source (the mode's coordinates, the harmonic input, the constant input) as
//! coefficients over that basis. Built by `modes.rs` (robustly) or `linear.rs` (fast).

use nalgebra::Matrix3;

use super::expoly::{Nodes, C64};

const ZERO: C64 = C64::new(0.0, 0.0);

/// Output indices.
pub(crate) const U1: usize = 0;
pub(crate) const U2: usize = 1;
pub(crate) const V1: usize = 2;
pub(crate) const V2: usize = 3;
pub(crate) const W: usize = 4;
/// The switching function: the mode is left where it turns negative.
pub(crate) const G: usize = 5;
pub(crate) const OUTPUTS: usize = 6;

/// Source slots: the mode's coordinates (at most four), the harmonic input and the constant.
pub(crate) const HARM: usize = 4;
pub(crate) const CONST: usize = 5;
pub(crate) const SOURCES: usize = 6;

/// The most exponents and basis terms a mode may have (the hot loops keep them on the stack).
/// A mode has at most seven exponents; only confluent ones have powers of σ beyond the first.
pub(crate) const MAX_NODES: usize = 12;
pub(crate) const MAX_TERMS: usize = 48;
const _: () = assert!(
    MAX_TERMS <= 64,
    "output_terms keeps a mode's terms as the bits of a u64"
);

/// The coupling modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// The masses move apart (penalty model with du1/dt ≤ du2/dt, or the clutch released).
    Free,
    /// The penalty damper acts (du1/dt > du2/dt).
    Engaged,
    /// The ideal clutch holds the masses together.
    Locked,
}

/// One mode, solved: the basis of terms, and each output's response to each source.
#[derive(Debug, Clone)]
pub(crate) struct Mode {
    pub(crate) kind: Kind,
    pub(crate) nodes: Nodes,
    /// The basis: (node, power of σ).
    pub(crate) basis: Vec<(usize, usize)>,
    /// The index of each term's complex conjugate in the basis.
    pub(crate) conj: Vec<usize>,
    /// `response[(o, s)]`: output o's coefficients over the basis for source slot s.
    pub(crate) response: Response,
    /// How the coordinates follow from a state: coordinate j = row·(u1, u2, v1, v2) +
    /// Re(Z·harmonic) + constant.
    pub(crate) coordinates: [([f64; 4], C64, f64); 4],
    /// The basis terms v1 uses, for ∫v1·sin ωt.
    pub(crate) v1_terms: Vec<usize>,
    /// The pairs of basis terms (s, t) whose products the quadratic integrals (∫v1², ∫v2², ∫w²)
    /// need, each with its weight (see [`quadratic_pairs`]).
    pub(crate) pairs: Vec<(usize, usize, f64)>,
    /// For each node, the index of its complex conjugate.
    pub(crate) conj_node: Vec<usize>,
    /// One term of each conjugate pair with weight 2, and each term that is its own conjugate
    /// with weight 1: a real function's value Σ Re(cₜbₜ) is Σ w·Re(cₜbₜ) over these, with
    /// about half the products (see [`half_terms`]).
    pub(crate) half: Vec<(usize, f64)>,
    /// The longest step at which the switching function is sampled to bracket its roots.
    pub(crate) scan: f64,
    /// s where the switching function's response is s times w's, term by term and to the bit
    /// (the free mode's is −w, the penalty's engaged mode's w), so that `Piece::restart` takes
    /// its coefficients from w's instead of computing them a second time; `None` where it is
    /// not, or not looked at (see [`Mode::prepared`]).
    pub(crate) switch_of_w: Option<f64>,
    /// The nonzero responses as the pieces walk them (see [`Mode::prepared`]).
    pub(crate) lists: Lists,
    /// What the mode's eigen-decomposition leaves that does not depend on ω, where it was
    /// built by one (`linear.rs`), so that the next ω of a sweep rebuilds it from there
    /// (`linear::rebuild`); `None` for a mode built the robust way.
    pub(crate) eigen: Option<Box<Eigen>>,
}

/// What a mode built by `linear::build` keeps of its eigen-decomposition for
/// `linear::rebuild`: the parts that do not depend on ω, and the parameters they came from.
#[derive(Debug, Clone)]
pub(crate) struct Eigen {
    /// The parameters the kept numbers came from, to the bit: the mode's matrix, its outputs'
    /// rows, its constant inputs and its coordinates' rows depend on them alone, not on ω
    /// (test `a_rebuilt_mode_is_the_mode_built_afresh`).
    pub(crate) from: [u64; 7],
    /// The mode's matrix's eigenvalues, the inverse of its eigenvector matrix, and each
    /// output's part along each eigenvector.
    pub(crate) lambda: [C64; 3],
    pub(crate) inverse: Matrix3<C64>,
    pub(crate) along: [[C64; 3]; OUTPUTS],
    /// The nodes of the eigenvalues, of iω (−iω the next) and of zero.
    pub(crate) lam: [usize; 3],
    pub(crate) n_iw: usize,
    pub(crate) n_zero: usize,
    /// The terms each output's harmonic response was nonzero on at the ω the mode was last
    /// built for ([`harmonic_terms`]), for the next rebuild to compare against.
    pub(crate) harmonic: [u64; OUTPUTS],
}

/// A mode's responses where they are not zero, in the orders its pieces read them: built
/// once a mode is complete ([`Mode::prepared`]), empty before.
#[derive(Debug, Clone, Default)]
pub(crate) struct Lists {
    /// What `Piece::restart` computes, coefficient by coefficient, its zeros left out (see
    /// [`Restart`]); and the coordinates' responses the entries take in turn.
    pub(crate) restart: Vec<Restart>,
    pub(crate) restart_sources: Vec<(usize, C64)>,
    /// For `Piece::sensitivity`: each output's response (but w's, never asked for) to each
    /// coordinate that reads u1, v1 or v2, over the terms of `half` where it is not zero,
    /// with the term's weight taken in (1 or 2, so no bit changes);
    /// `sensitivity_ranges[o][slot]` is where it lies in `sensitivity_terms`.
    pub(crate) sensitivity_terms: Vec<(usize, C64)>,
    pub(crate) sensitivity_ranges: [[(usize, usize); HARM]; OUTPUTS],
}

/// One coefficient of one output as a piece's start makes it: the constant source's
/// response, plus each coordinate's response times the coordinate (the next `sources` of
/// `Lists::restart_sources`), and the harmonic source's response times Z/2 with its conjugate
/// added to the conjugate term.
///
/// Why a list: most responses are zero (mass 1's outputs never see mass 2's coordinate, the
/// load reaches only some terms), and the piece starts three times a period; the list holds
/// the nonzero ones in the order the dense sums took them, so that the sums are the same.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Restart {
    /// The coefficient's place (output × basis length + term) and its conjugate term's.
    pub(crate) at: usize,
    pub(crate) conj_at: usize,
    pub(crate) constant: C64,
    pub(crate) harmonic: C64,
    pub(crate) sources: usize,
}

/// Each output's coefficients over a mode's basis for each source slot, in one block:
/// `response[(o, s)]` is output o's for slot s.
///
/// One block, not a vector per output and slot: a mode is solved for every ω (and every
/// parameter set) a sweep or a map visits, and thirty-six allocations cost as much as the
/// solution's arithmetic.
#[derive(Debug, Clone)]
pub(crate) struct Response {
    terms: usize,
    data: Vec<C64>,
}

impl Response {
    /// All zero, over a basis of `terms` terms.
    pub(crate) fn zeros(terms: usize) -> Self {
        Self {
            terms,
            data: vec![C64::new(0.0, 0.0); OUTPUTS * SOURCES * terms],
        }
    }

    /// Output `o`'s coefficients for each source slot in turn.
    pub(crate) fn output(&self, o: usize) -> impl Iterator<Item = &[C64]> {
        let block = SOURCES * self.terms;
        self.data[o * block..(o + 1) * block].chunks_exact(self.terms.max(1))
    }

    /// Makes output `to`'s coefficients those of output `from`.
    pub(crate) fn copy_output(&mut self, from: usize, to: usize) {
        let block = SOURCES * self.terms;
        self.data
            .copy_within(from * block..(from + 1) * block, to * block);
    }
}

impl std::ops::Index<(usize, usize)> for Response {
    type Output = [C64];

    fn index(&self, (o, s): (usize, usize)) -> &[C64] {
        let at = (o * SOURCES + s) * self.terms;
        &self.data[at..at + self.terms]
    }
}

impl std::ops::IndexMut<(usize, usize)> for Response {
    fn index_mut(&mut self, (o, s): (usize, usize)) -> &mut [C64] {
        let at = (o * SOURCES + s) * self.terms;
        &mut self.data[at..at + self.terms]
    }
}

/// For each output, the terms its response to the harmonic source is nonzero on, as bits.
pub(crate) fn harmonic_terms(response: &Response) -> [u64; OUTPUTS] {
    let mut bits = [0u64; OUTPUTS];
    for (o, bits) in bits.iter_mut().enumerate() {
        for (t, c) in response[(o, HARM)].iter().enumerate() {
            *bits |= u64::from(*c != ZERO) << t;
        }
    }
    bits
}

/// The terms of [`Mode::half`] from the index of each term's conjugate.
///
/// Why it holds to rounding: the response of a real output (or of one to a real source) has
/// conjugate coefficients on conjugate terms, since the modes' arithmetic treats a number and
/// its conjugate alike, and a piece adds the harmonic part's conjugate where it adds the part.
pub(crate) fn half_terms(conj: &[usize]) -> Vec<(usize, f64)> {
    // Allocated at its largest: a filtered collect starts small and grows.
    let mut half = Vec::with_capacity(conj.len());
    for (t, &c) in conj.iter().enumerate() {
        if t <= c {
            half.push((t, if t == c { 1.0 } else { 2.0 }));
        }
    }
    half
}

/// For each velocity output, the terms it can have a coefficient on, as bits: those where some
/// source's response has one, and the conjugates of those where the harmonic source's has
/// one (a piece adds the harmonic part's conjugate there).
/// Only the velocities' (v1, v2, w) are worked out: the integrals need no other.
pub(crate) fn output_terms(response: &Response, conj: &[usize]) -> [u64; OUTPUTS] {
    std::array::from_fn(|o| {
        let mut bits = 0u64;
        if ![V1, V2, W].contains(&o) {
            return bits;
        }
        for (slot, r) in response.output(o).enumerate() {
            for (t, c) in r.iter().enumerate() {
                if *c != ZERO {
                    bits |= 1 << t;
                    if slot == HARM {
                        bits |= 1 << conj[t];
                    }
                }
            }
        }
        bits
    })
}

/// The terms and pairs of terms the integrals of a mode's pieces need (the fields `v1_terms`
/// and `pairs` of [`Mode`]), from the terms each output uses ([`output_terms`]) and the
/// basis terms the velocities use (`velocity`, closed under conjugation).
///
/// A quadratic integral is Σ cₛcₜ∫bₛbₜ over pairs of terms, and real: the pair of the two
/// conjugate terms contributes the conjugate of the pair's, so only one pair of each
/// conjugate couple is kept, with weight 2 (1 for a pair that is its own conjugate), times 2
/// for s ≠ t (the sum runs over s ≤ t). Pairs whose product no velocity output has are left
/// out: in the free mode, mass 1's terms never meet mass 2's.
pub(crate) fn quadratic_terms(
    kind: Kind,
    conj: &[usize],
    uses: &[u64; OUTPUTS],
    velocity: &[usize],
) -> (Vec<usize>, Vec<(usize, usize, f64)>) {
    let has = |o: usize, t: usize| uses[o] & (1 << t) != 0;
    let mut v1_terms = Vec::with_capacity(velocity.len());
    v1_terms.extend(velocity.iter().copied().filter(|&t| has(V1, t)));
    let outputs: &[usize] = if kind == Kind::Engaged {
        &[V1, V2, W]
    } else {
        &[V1, V2]
    };
    let mut pairs = Vec::with_capacity(velocity.len() * (velocity.len() + 1) / 2);
    for (i, &s) in velocity.iter().enumerate() {
        for &t in &velocity[i..] {
            let shared = outputs.iter().any(|&o| has(o, s) && has(o, t));
            let (cs, ct) = (conj[s], conj[t]);
            let mirror = (cs.min(ct), cs.max(ct));
            let key = (s.min(t), s.max(t));
            if !shared || mirror < key {
                continue;
            }
            let orbit = if mirror == key { 1.0 } else { 2.0 };
            let weight = if s == t { 1.0 } else { 2.0 };
            pairs.push((s, t, orbit * weight));
        }
    }
    (v1_terms, pairs)
}

impl Mode {
    /// The mode made ready for its pieces, once its responses are final (the engaged mode of
    /// λ = 0 copies w's response over the free mode's after it is built): whether the
    /// switching function's response is ±w's exactly ([`Mode::switch_of_w`]), the list of
    /// what a piece's start computes ([`Restart`]), and the sensitivity lists.
    pub(crate) fn prepared(mut self) -> Self {
        self.restart_lists();
        self.sensitivity_lists();
        self
    }

    /// Whether the switching function's response is ±w's exactly ([`Mode::switch_of_w`]),
    /// and the list of what a piece's start computes ([`Restart`]): the lists that change
    /// with ω (`linear::rebuild` remakes them, in the vectors they already have).
    pub(crate) fn restart_lists(&mut self) {
        self.switch_of_w = self.switch_function_of_w();
        let r = &self.response;
        let n = self.basis.len();
        // One output's responses to every source, slot after slot (`Response`'s layout),
        // read straight from the block: this runs twice for every ω a sweep visits.
        let block = |o: usize| &r.data[o * SOURCES * n..(o + 1) * SOURCES * n];
        // Sized for the densest case at once: growing them a push at a time reallocated
        // each several times, for every mode a sweep builds.
        let mut restart = std::mem::take(&mut self.lists.restart);
        let mut sources = std::mem::take(&mut self.lists.restart_sources);
        restart.clear();
        sources.clear();
        restart.reserve(OUTPUTS * n);
        sources.reserve(OUTPUTS * n * HARM);
        for o in 0..OUTPUTS {
            if o == G && self.switch_of_w.is_some() {
                continue;
            }
            let b = block(o);
            for t in 0..n {
                let before = sources.len();
                for slot in 0..HARM {
                    let c = b[slot * n + t];
                    if c != ZERO {
                        sources.push((slot, c));
                    }
                }
                let entry = Restart {
                    at: o * n + t,
                    conj_at: o * n + self.conj[t],
                    constant: b[CONST * n + t],
                    harmonic: b[HARM * n + t],
                    sources: sources.len() - before,
                };
                if entry.sources > 0 || entry.constant != ZERO || entry.harmonic != ZERO {
                    restart.push(entry);
                }
            }
        }
        (self.lists.restart, self.lists.restart_sources) = (restart, sources);
    }

    /// The restart list of a mode whose responses changed in the harmonic source's slot only
    /// (`linear::rebuild`), `harmonic` the terms that slot's are nonzero on now (as
    /// [`harmonic_terms`] gives them): where the list keeps the same entries (the
    /// switching function as much ±w's as before, and every entry that is there for its
    /// harmonic coefficient alone still has one, and no other coefficient has gained one),
    /// each entry's harmonic coefficient is taken again, in place; else the lists are made
    /// afresh. The same list either way, to the bit.
    pub(crate) fn refresh_harmonic(&mut self, harmonic: &[u64; OUTPUTS]) {
        let r = &self.response;
        let switch = self.switch_function_of_w();
        let n = self.basis.len();
        let mut same = switch == self.switch_of_w;
        let mut listed = [0u64; OUTPUTS];
        for entry in &self.lists.restart {
            let (o, t) = (entry.at / n, entry.at % n);
            listed[o] |= 1 << t;
            let harmonic_only = entry.sources == 0 && entry.constant == ZERO;
            same &= !harmonic_only || harmonic[o] & 1 << t != 0;
        }
        for (o, (&now, &listed)) in harmonic.iter().zip(&listed).enumerate() {
            let skipped = o == G && switch.is_some();
            same &= skipped || now & !listed == 0;
        }
        if !same {
            self.restart_lists();
            return;
        }
        for entry in &mut self.lists.restart {
            let (o, t) = (entry.at / n, entry.at % n);
            entry.harmonic = r.data[(o * SOURCES + HARM) * n + t];
        }
    }

    /// s where the switching function's response is s times w's, term by term and to the bit
    /// (see [`Mode::switch_of_w`]).
    fn switch_function_of_w(&self) -> Option<f64> {
        let r = &self.response;
        [1.0, -1.0].into_iter().find(|&s| {
            (0..SOURCES).all(|slot| {
                r[(G, slot)]
                    .iter()
                    .zip(&r[(W, slot)])
                    .all(|(g, w)| *g == *w * s)
            })
        })
    }

    /// The lists `Piece::sensitivity` reads: the responses to the coordinates, which do not
    /// change with ω.
    fn sensitivity_lists(&mut self) {
        let r = &self.response;
        let n = self.basis.len();
        let block = |o: usize| &r.data[o * SOURCES * n..(o + 1) * SOURCES * n];
        let mut terms = Vec::with_capacity(OUTPUTS * HARM * self.half.len());
        // w's sensitivity is never asked for (the switching function's stands for it).
        for o in [U1, U2, V1, V2, G] {
            let b = block(o);
            for (slot, (row, _, _)) in self.coordinates.iter().enumerate() {
                let start = terms.len();
                if row[0] != 0.0 || row[2] != 0.0 || row[3] != 0.0 {
                    for &(t, w) in &self.half {
                        let c = b[slot * n + t];
                        if c != ZERO {
                            terms.push((t, c * w));
                        }
                    }
                }
                self.lists.sensitivity_ranges[o][slot] = (start, terms.len());
            }
        }
        self.lists.sensitivity_terms = terms;
    }

    /// e^{νσ} for every node: one complex exponential per conjugate pair, none for ν = 0.
    pub(crate) fn exps(&self, sigma: f64) -> [C64; MAX_NODES] {
        let mut out = [C64::new(1.0, 0.0); MAX_NODES];
        for (i, &c) in self.conj_node.iter().enumerate() {
            let nu = self.nodes.get(i);
            out[i] = if c < i {
                out[c].conj()
            } else if nu == C64::new(0.0, 0.0) {
                C64::new(1.0, 0.0)
            } else if nu.im == 0.0 {
                // A real exponent needs no sine and cosine, and an imaginary one (the load's
                // ±iω) no real exponential: the general case's very numbers (sin 0 = 0,
                // cos 0 = exp 0 = 1), at a fraction of its cost in the root finders' loops.
                C64::new(crate::math::exp(nu.re * sigma), 0.0)
            } else if nu.re == 0.0 {
                let (s, c) = crate::math::sin_cos(nu.im * sigma);
                C64::new(c, s)
            } else {
                super::expoly::cexp(nu * sigma)
            };
        }
        out
    }
}
