/**
 * The guided experiments' panel (#guide): one button per experiment of experiments.js, and the
 * chosen one's text in a polite live region, so a screen reader reads what to watch.
 */
import { available, experiment, experimentState, experimentText, capabilities } from './experiments.js';
import { el } from './controls.js';

/**
 * Fills #guide-list and wires its buttons. `applyState(next, changed)` sets a state (null when
 * it took effect); `settings` are the engine's, to learn what it can do.
 * Returns { choose(id) } for scripts.
 */
export function wireGuide({ defaults, applyState, settings }) {
  const list = document.getElementById('guide-list');
  const text = document.getElementById('guide-text');
  const caps = capabilities(settings);
  const buttons = available(caps).map((exp) => {
    const b = el('button', { type: 'button', id: `exp-${exp.id}`, class: 'experiment', 'aria-pressed': 'false', text: exp.title });
    b.addEventListener('click', () => choose(exp.id));
    return b;
  });
  list.replaceChildren(...buttons.map((b) => el('li', {}, b)));

  function choose(id) {
    const exp = experiment(id);
    if (!exp || !available(caps).includes(exp)) return;
    const next = experimentState(exp, defaults, caps);
    const err = applyState(next, Object.keys(next).filter((k) => next[k] !== defaults[k]).concat('mu'));
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.id === `exp-${id}` && !err));
    text.replaceChildren(el('strong', { text: `${exp.title}. ` }), err ? `It could not be set: ${err}` : experimentText(exp, caps));
    text.hidden = false;
    // The presentation mode shows the time history the text asks to watch.
    if (!err) document.documentElement.dataset.show = exp.show ?? 'u2';
  }
  return { choose };
}
