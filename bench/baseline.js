/**
 * The benchmark's baseline (issue 5): the paper's model as a web developer would write it in
 * plain JavaScript, with none of the engine's shortcuts. It lives only in the benchmark.
 *
 * - Newmark's constant average acceleration (β = 1/4, γ = 1/2), the 2×2 system solved afresh
 *   every step by Cramer's rule.
 * - The coupling (eq. 6–7) decided from the velocities at the start of each step.
 * - The load a·sin ωt evaluated with Math.sin at every step.
 * - 40 periods per ω, dt = T / max(400, ⌈T/0.005⌉), the characteristics (8)–(12) from the
 *   last period by the trapezoidal rule.
 */

/** The paper's parameters (13) and initial conditions (14). */
export const PAPER = {
  mu: 2,
  h1: 0.1,
  h2: 0.1,
  n1: 1,
  a: 0.5,
  f2: 0.001,
  lambda: 100,
  initial: { u1: 0, u2: 0, v1: 0.05, v2: 0.15 },
};

/** SWEEP-120's grid, which the baseline and the engine are timed over: ω = 0.1 … 3.0 in 120
 * evenly spaced points. */
export function sweep120() {
  return Float64Array.from({ length: 120 }, (_, i) => 0.1 + (2.9 * i) / 119);
}

/** Periods integrated per ω. */
export const PERIODS = 40;

/** The characteristics at one ω, and the steps it took. */
export function baselinePoint(p, omega) {
  const { mu, h1, h2, n1, a, f2, lambda } = p;
  const k = n1 * n1;
  const T = (2 * Math.PI) / omega;
  const stepsPerPeriod = Math.max(400, Math.ceil(T / 0.005));
  const dt = T / stepsPerPeriod;
  const total = PERIODS * stepsPerPeriod;
  const lastStart = total - stepsPerPeriod;

  let t = 0;
  let { u1, u2, v1, v2 } = p.initial;
  // Initial accelerations from the equations of motion: M a = F − C v − K u.
  let s = v1 > v2 ? lambda : 0;
  let a1 = a * Math.sin(0) - (h1 + s) * v1 + s * v2 - k * u1;
  let a2 = (f2 + s * v1 - (h2 + s) * v2) / mu;

  let intV2 = 0;
  let intV1Sin = 0;
  for (let n = 0; n < total; n++) {
    s = v1 > v2 ? lambda : 0;
    const c11 = h1 + s;
    const c12 = -s;
    const c22 = h2 + s;
    const tNext = t + dt;
    // Predictors.
    const u1p = u1 + dt * v1 + ((dt * dt) / 4) * a1;
    const u2p = u2 + dt * v2 + ((dt * dt) / 4) * a2;
    const v1p = v1 + (dt / 2) * a1;
    const v2p = v2 + (dt / 2) * a2;
    // (M + dt/2·C + dt²/4·K) a = F − C v* − K u*.
    const m11 = 1 + (dt / 2) * c11 + ((dt * dt) / 4) * k;
    const m12 = (dt / 2) * c12;
    const m22 = mu + (dt / 2) * c22;
    const r1 = a * Math.sin(omega * tNext) - c11 * v1p - c12 * v2p - k * u1p;
    const r2 = f2 - c12 * v1p - c22 * v2p;
    const det = m11 * m22 - m12 * m12;
    const a1n = (r1 * m22 - m12 * r2) / det;
    const a2n = (m11 * r2 - m12 * r1) / det;
    const u1n = u1p + ((dt * dt) / 4) * a1n;
    const u2n = u2p + ((dt * dt) / 4) * a2n;
    const v1n = v1p + (dt / 2) * a1n;
    const v2n = v2p + (dt / 2) * a2n;
    if (n >= lastStart) {
      intV2 += (dt / 2) * (v2 + v2n);
      intV1Sin += (dt / 2) * (v1 * Math.sin(omega * t) + v1n * Math.sin(omega * tNext));
    }
    t = tNext;
    u1 = u1n;
    u2 = u2n;
    v1 = v1n;
    v2 = v2n;
    a1 = a1n;
    a2 = a2n;
  }
  const aN = f2 * intV2;
  const aV = a * intV1Sin;
  return { omega, mean_v2: intV2 / T, a_n: aN, a_v: aV, eta: aN / aV, steps: total };
}

/** The baseline's sweep: every ω in turn on the calling thread, results as arrays. */
export function baselineSweep(p, omegas) {
  const n = omegas.length;
  const out = {
    omega: new Float64Array(n),
    mean_v2: new Float64Array(n),
    a_n: new Float64Array(n),
    a_v: new Float64Array(n),
    eta: new Float64Array(n),
    steps: 0,
  };
  for (let i = 0; i < n; i++) {
    const c = baselinePoint(p, omegas[i]);
    out.omega[i] = c.omega;
    out.mean_v2[i] = c.mean_v2;
    out.a_n[i] = c.a_n;
    out.a_v[i] = c.a_v;
    out.eta[i] = c.eta;
    out.steps += c.steps;
  }
  return out;
}
