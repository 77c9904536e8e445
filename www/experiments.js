/**
 * Guided experiments for a lecture: each is one click that sets a whole state and two or three
 * sentences on what to watch (`text`, one sentence per entry), written for a student who has not read the paper. Data and text
 * only (guide.js shows them), so they can be tested and added to.
 *
 * Each experiment's `state` changes the page's default state (the paper's values, ω = 0.1, the
 * automatic time step…), so it shows the same thing whatever was on the page before. What the
 * texts claim was checked against the engine (the end-to-end tests check it again, with the
 * native engine): at the paper's values the speed peaks and η is smallest at ω ≈ 1.02; with the
 * paper's switching rule, λ = 1000 and dt = 0.02 the coupling switches dozens of times a
 * period and the energy balance fails; f₂ = −0.01 leaves mass 2 going backwards below ω ≈ 0.1.
 *
 * `show` names the time history the presentation mode shows (u1, u2, v1, v2 or w for
 * du₁/dt − du₂/dt; u₂ when not named), the one the text asks to watch.
 *
 * `exact` is the sentence an experiment adds once the engine offers the exact, step-free
 * integrator (its settings then have a `method` field), and `exactState` what it then changes
 * besides: the experiment stays true without them. `needs: 'exact'` marks an experiment that
 * only that integrator can show (it is not offered without it).
 */

export const EXPERIMENTS = [
  {
    id: 'slow',
    title: 'Slow shaking (the paper’s Fig. 1)',
    state: { omega: 0.1 },
    text: [
      'The force shakes mass 1 ten times slower than it would swing by itself (ω = 0.1, while n₁ = 1), so it simply follows the force back and forth.',
      'Mass 2 is pushed only while mass 1 moves forward faster than it (the green shading), and friction slows it down in between.',
      'Watch u₂: it climbs in steps, one per period.',
    ],
  },
  {
    id: 'fast',
    title: 'Fast shaking (the paper’s Fig. 2)',
    state: { omega: 3 },
    text: [
      'Now the force shakes mass 1 three times faster than its own frequency, and mass 1 hardly moves: its swing is about five times smaller than at ω = 0.1.',
      'Yet mass 2 drifts faster: it is kicked every short period, too often to slow down in between, so u₂ grows almost in a straight line.',
      'Compare the mean du₂/dt with the slow experiment’s.',
    ],
  },
  {
    id: 'resonance',
    title: 'Resonance: fastest is not most efficient',
    state: { omega: 1 },
    show: 'u1',
    text: [
      'At ω = n₁ = 1 the force shakes mass 1 at its own frequency (resonance): it swings widest and pushes mass 2 fastest — the peak of the mean du₂/dt curve.',
      'But most of the drive’s work A_v goes into that swinging and is lost to friction, so η, the share that becomes useful work, is at its lowest right there (the red line on the η curve).',
    ],
  },
  {
    id: 'time-step',
    title: 'The time step limits λ',
    state: { omega: 1, lambda: 1000, dtAuto: false, dt: 0.02, rule: 'stepstart', window: '1' },
    show: 'w',
    text: [
      'The coupling imitates a rigid push with a very stiff damper λ, and the paper’s integrator, which fixes the coupling for each whole time step, can follow it only with a step under the chatter bound (about 2μ/(λ(1+μ)), a little less with friction) shown with “dt used”.',
      'Here λ = 1000 puts dt = 0.02 fifteen times over it: the coupling switches on and off from step to step (the green shading flickers, du₁/dt − du₂/dt jumps), the energy balance fails and the steady state takes dozens of periods.',
      'The warning’s button returns to the automatic step, which stays under the bound.',
    ],
    exactState: { method: 'both' },
    exact: 'The orange lines are the true motion, from the exact integrator, which takes no time steps and so needs no bound and never chatters: the flicker is Newmark’s, not the model’s, and “Newmark’s error” says how far off its numbers are.',
  },
  {
    id: 'stiff',
    title: 'A very stiff coupling, λ = 10⁶',
    needs: 'exact',
    state: { omega: 1, mu: 0.1, lambda: 1e6, method: 'exact', model: 'both', window: '2' },
    show: 'w',
    text: [
      'The stiffer the coupling λ, the closer the penalty model comes to a rigid push, but Newmark’s method must keep its time step under the chatter bound, so at λ = 10⁶ and a light mass 2 (μ = 0.1) it would need some 70 million steps, and the page refuses it (choose Newmark under Integrator to see the message).',
      'The exact integrator takes no time steps: λ = 10⁶ costs it about as many evaluations as λ = 100 (the count under “periods”).',
      'The penalty model (blue) now lies on the ideal clutch of λ → ∞ (orange), and while mass 1 pushes, du₁/dt − du₂/dt stays at zero.',
    ],
  },
  {
    id: 'clutch',
    title: 'Penalty coupling or ideal clutch',
    state: { omega: 0.5, model: 'both', window: '2' },
    text: [
      'The paper’s coupling is a stiff damper (λ = 100) that can only push; its limit λ → ∞ is an ideal one-way clutch that locks the two masses together while mass 1 pushes, drawn in orange on top.',
      'At λ = 100 the two almost coincide; drag λ down towards 1 and they part, since a soft coupling slips and mass 2 is pushed less.',
    ],
  },
  {
    id: 'load',
    title: 'Driving against a load (f₂ < 0)',
    state: { omega: 3, f2: -0.01 },
    text: [
      'A negative f₂ is a load holding mass 2 back, like a rope it has to pull.',
      'Mass 2 still moves forward and delivers work to the load, so A_n < 0 and, by the paper’s sign, η = A_n/A_v is negative, its size the share of the drive’s work that reaches the load.',
      'On the η curve that share is again smallest near resonance, and below ω ≈ 0.1 the load wins: mass 2 slides backwards.',
    ],
  },
];

/** An experiment by id. */
export function experiment(id) {
  return EXPERIMENTS.find((e) => e.id === id);
}

/**
 * The state an experiment sets: the page's defaults with its changes, and those it makes when
 * the engine has the exact integrator (`caps`, from `capabilities`).
 */
export function experimentState(exp, defaults, caps = {}) {
  return { ...defaults, ...exp.state, ...(caps.exact ? exp.exactState : {}) };
}

/** The experiments an engine with `caps` can show. */
export function available(caps = {}) {
  return EXPERIMENTS.filter((e) => !e.needs || caps[e.needs]);
}

/**
 * What the engine can do, from its settings object: `exact` once it knows the `method` field
 * (the exact integrator).
 */
export function capabilities(engineSettings) {
  return { exact: Boolean(engineSettings) && Object.hasOwn(engineSettings, 'method') };
}

/** An experiment's text for an engine with `caps`: its sentences, and `exact`'s if it applies. */
export function experimentText(exp, caps = {}) {
  const parts = [...exp.text];
  if (caps.exact && exp.exact) parts.push(exp.exact);
  return parts.join(' ');
}
