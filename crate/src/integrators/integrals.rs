//! The integrals of the characteristics (eqs. 9–11 and the energy balance), summed by the
//! integrators over the pieces they take: [`Integrals`] holds the sums, the same for every
//! integrator; [`Trapezoid`] is the fixed-step integrators' cheap way of summing the
//! trapezoidal rule over whole steps.

/// What the integrals need of a state at one instant: the two velocities and the load's phase.
pub(crate) trait Integrand {
    /// du1/dt.
    fn v1(&self) -> f64;
    /// du2/dt.
    fn v2(&self) -> f64;
    /// sin ωt.
    fn sin(&self) -> f64;
}

/// The integrand values at one instant, for integrators whose state does not carry sin ωt.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sample {
    pub(crate) v1: f64,
    pub(crate) v2: f64,
    pub(crate) sin: f64,
}

impl Integrand for Sample {
    fn v1(&self) -> f64 {
        self.v1
    }
    fn v2(&self) -> f64 {
        self.v2
    }
    fn sin(&self) -> f64 {
        self.sin
    }
}

/// Sums, over the pieces integrated, of the integrals the characteristics need, and the work
/// it took.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Integrals {
    /// ∫ du1/dt · sin ωt dt.
    pub(crate) v1_sin: f64,
    /// ∫ (du1/dt)² dt.
    pub(crate) v1_sq: f64,
    /// ∫ (du2/dt)² dt.
    pub(crate) v2_sq: f64,
    /// ∫ s·(du1/dt − du2/dt)² dt, s the coupling switch.
    pub(crate) w_sq_engaged: f64,
    /// Time spent with the coupling engaged.
    pub(crate) engaged_time: f64,
    /// Integration steps taken: whole steps and the substeps spent locating and crossing
    /// switches alike. The one counter the step budget, the read-outs and the benchmarks use.
    pub(crate) steps: u64,
    /// Switches of the coupling mode crossed.
    pub(crate) switches: u64,
}

impl Integrals {
    /// Adds the trapezoidal rule over one piece from `a` to `b`; `half` is half its length,
    /// `engaged` its mode.
    #[inline(always)]
    pub(crate) fn add_piece<S: Integrand>(&mut self, a: &S, b: &S, half: f64, engaged: bool) {
        self.v1_sin += half * (a.v1() * a.sin() + b.v1() * b.sin());
        self.v1_sq += half * (a.v1() * a.v1() + b.v1() * b.v1());
        self.v2_sq += half * (a.v2() * a.v2() + b.v2() * b.v2());
        if engaged {
            let (wa, wb) = (a.v1() - a.v2(), b.v1() - b.v2());
            self.w_sq_engaged += half * (wa * wa + wb * wb);
            self.engaged_time += 2.0 * half;
        }
    }
}

/// The trapezoidal rule over consecutive whole steps of one size, summed the cheap way: each
/// step adds its end values once, and each unbroken stretch of steps adds half its first
/// values and takes off half its last (h·Σ fᵢ − h/2·(f₀ − fₙ) is the rule). That halves the
/// rule's arithmetic in the step loop; split steps are integrated piece by piece instead.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Trapezoid {
    /// Σ of (v1·sin, v1², v2², w²) at the ends of whole steps, w² only where engaged.
    ends: [f64; 4],
    /// Σ of the ±½-weighted stretch ends, in the same order.
    edges: [f64; 4],
    engaged_steps: u64,
}

/// The integrands that every step has, whatever its mode: v1·sin ωt, v1², v2².
#[inline(always)]
fn integrands<S: Integrand>(s: &S) -> [f64; 3] {
    [s.v1() * s.sin(), s.v1() * s.v1(), s.v2() * s.v2()]
}

impl Trapezoid {
    /// Starts the rule at `s`, the first stretch opening there.
    #[inline(always)]
    pub(crate) fn open<S: Integrand>(s: &S) -> Self {
        let mut rule = Self::default();
        rule.reopen(s);
        rule
    }

    /// Opens a stretch of whole steps at `s`.
    #[inline(always)]
    pub(crate) fn reopen<S: Integrand>(&mut self, s: &S) {
        for (edge, f) in self.edges.iter_mut().zip(integrands(s)) {
            *edge += f;
        }
    }

    /// Closes the stretch of whole steps ending at `s`; `engaged_run` tells whether the steps
    /// just before `s` were engaged ones, whose stretch of w² closes there too.
    #[inline(always)]
    pub(crate) fn close<S: Integrand>(&mut self, s: &S, engaged_run: bool) {
        for (edge, f) in self.edges.iter_mut().zip(integrands(s)) {
            *edge -= f;
        }
        if engaged_run {
            let w = s.v1() - s.v2();
            self.edges[3] -= w * w;
        }
    }

    /// Adds the whole step from `a` to `b` in mode `engaged`; `engaged_run` tells whether the
    /// step before it was a whole engaged step.
    #[inline(always)]
    pub(crate) fn add_step<S: Integrand>(
        &mut self,
        a: &S,
        b: &S,
        engaged: bool,
        engaged_run: bool,
    ) {
        for (end, f) in self.ends.iter_mut().zip(integrands(b)) {
            *end += f;
        }
        if engaged != engaged_run {
            // A stretch of engaged steps opens or closes at a.
            let w = a.v1() - a.v2();
            self.edges[3] += if engaged { w * w } else { -(w * w) };
        }
        if engaged {
            let w = b.v1() - b.v2();
            self.ends[3] += w * w;
            self.engaged_steps += 1;
        }
    }

    /// Adds the rule's integrals to `sums`, the steps being `dt` long.
    #[inline(always)]
    pub(crate) fn finish(&self, sums: &mut Integrals, dt: f64) {
        let rule = |k: usize| dt * self.ends[k] + 0.5 * dt * self.edges[k];
        sums.v1_sin += rule(0);
        sums.v1_sq += rule(1);
        sums.v2_sq += rule(2);
        sums.w_sq_engaged += rule(3);
        sums.engaged_time += dt * self.engaged_steps as f64;
    }
}
