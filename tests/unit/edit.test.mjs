// edit.js: typing key by key applies at a pause or on commit, refuses once, takes back a
// prefix the rest of the typing turned bad, and leaves no refused text standing in a field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Edits, PAUSE_MS, UNREADABLE_PAUSE_MS } from '../../www/edit.js';
import { DEFAULTS, fakeTimers } from './fakes.mjs';

/**
 * A page around the edits: a state, an attempt that refuses λ > 10⁶ (as the step budget does)
 * and μ ≤ 0, and a view that keeps the fields' texts and counts what a screen reader would
 * announce (a message written with new, non-empty words).
 */
function page() {
  let state = { ...DEFAULTS };
  const runs = [];
  const texts = {};
  const messages = {};
  const announced = [];
  const refused = new Set();
  const view = {
    show(name, v, { keepField = false } = {}) {
      if (!keepField) texts[name] = String(v);
    },
    message(name, text) {
      if ((messages[name] ?? '') === text) return;
      messages[name] = text;
      if (text) announced.push(text);
    },
    refused(name, on) {
      if (on) refused.add(name);
      else refused.delete(name);
    },
    text: (name) => texts[name] ?? '',
  };
  const attempt = (next) => {
    if (next.lambda > 1e6) return 'over the step budget';
    if (!(next.mu > 0)) return `mu must be > 0, got ${next.mu}`;
    state = next;
    runs.push(next);
    return null;
  };
  const timers = fakeTimers();
  const edits = new Edits({ getState: () => state, attempt, view, labelOf: (n) => n, timers });
  /** Types `text` key by key into `name`, `gap` ms apart. */
  const keys = (name, text, gap = 100) => {
    for (let i = 1; i <= text.length; i++) {
      texts[name] = text.slice(0, i);
      edits.type(name, texts[name]);
      timers.run(gap);
    }
  };
  return { edits, timers, runs, texts, messages, announced, refused, keys, get state() { return state; } };
}

for (const [name, text, value] of [['h1', '1e-3', 0.001], ['f2', '-0.002', -0.002], ['omega', '0.25', 0.25]]) {
  test(`typing ${text} key by key runs nothing and says nothing until the typing pauses`, () => {
    const p = page();
    p.keys(name, text);
    assert.deepEqual(p.runs, [], 'no run per keystroke (no sweep restarted)');
    assert.deepEqual(p.announced, [], 'nothing announced while typing');
    p.timers.run(PAUSE_MS);
    assert.equal(p.runs.length, 1);
    assert.equal(p.state[name], value);
    assert.deepEqual(p.announced, []);
    assert.equal(p.texts[name], text, 'the text stays as typed');
  });
}

test('Enter applies the text at once, and the pause after it does nothing more', () => {
  const p = page();
  p.keys('mu', '3', 10);
  p.edits.commit('mu');
  assert.equal(p.state.mu, 3);
  p.timers.run(UNREADABLE_PAUSE_MS);
  assert.equal(p.runs.length, 1);
  assert.equal(p.timers.pending, 0);
});

test('text that is no number yet waits longer, then is refused once', () => {
  const p = page();
  p.keys('omega', '1e-', 50);
  p.timers.run(PAUSE_MS);
  assert.deepEqual(p.announced, []);
  p.timers.run(UNREADABLE_PAUSE_MS);
  assert.deepEqual(p.announced, ['omega: “1e-” is not a number. Still using 0.1.']);
  p.edits.leave('omega');
  assert.equal(p.announced.length, 1, 'leaving does not repeat it');
  assert.equal(p.texts.omega, '0.1', 'the field shows the value in effect again');
});

test('a refused value is marked while the field has the focus, and gives way when it is left', () => {
  const p = page();
  p.texts.lambda = '100';
  p.keys('lambda', '1e9');
  p.timers.run(PAUSE_MS);
  assert.equal(p.state.lambda, 100);
  assert.deepEqual(p.announced, ['lambda: 1e9 is not applied: over the step budget. Still using 100.']);
  assert.ok(p.refused.has('lambda'));
  assert.equal(p.texts.lambda, '1e9', 'kept to be corrected');
  p.edits.leave('lambda');
  assert.ok(!p.refused.has('lambda'));
  assert.equal(p.texts.lambda, '100', 'not left standing as if applied');
  assert.equal(p.messages.lambda, 'lambda: 1e9 is not applied: over the step budget. Still using 100.', 'the message says what was refused');
  assert.equal(p.announced.length, 1);
});

test('a prefix applied at a pause is taken back when the rest of the typing is refused', () => {
  const p = page();
  p.keys('lambda', '1', 10);
  p.timers.run(PAUSE_MS);
  assert.equal(p.state.lambda, 1);
  p.keys('lambda', '1e9', 10);
  p.edits.commit('lambda');
  assert.equal(p.state.lambda, 100, 'the value from before the typing, not its prefix');
});

test('Escape returns to the value from before the typing, and clears the message', () => {
  const p = page();
  p.keys('mu', '5', 10);
  p.timers.run(PAUSE_MS);
  assert.equal(p.state.mu, 5);
  p.keys('mu', '-1', 10);
  p.edits.commit('mu');
  assert.ok(p.messages.mu);
  p.edits.escape('mu');
  assert.equal(p.state.mu, 2);
  assert.equal(p.texts.mu, '2');
  assert.equal(p.messages.mu, '');
});

test('a slider drops the field\'s unfinished typing and applies at once', () => {
  const p = page();
  p.keys('mu', '7', 10);
  p.edits.set('mu', 4);
  assert.equal(p.state.mu, 4);
  p.timers.run(UNREADABLE_PAUSE_MS);
  assert.equal(p.state.mu, 4, 'the typed 7 never applies');
  assert.equal(p.runs.length, 1);
});

test('under "same friction" h₁ carries h₂ along', () => {
  const p = page();
  p.keys('h1', '0.3', 10);
  p.edits.commit('h1');
  assert.equal(p.state.h1, 0.3);
  assert.equal(p.state.h2, 0.3);
  assert.equal(p.texts.h2, '0.3');
});

test('flush applies what is still pending (the page is being left), end() drops it', () => {
  const p = page();
  p.keys('h1', '0.2', 10);
  p.edits.flush();
  assert.equal(p.state.h1, 0.2);
  p.keys('mu', '9', 10);
  p.edits.end();
  p.timers.run(UNREADABLE_PAUSE_MS);
  assert.equal(p.state.mu, 2);
});

test('typing N turns the automatic N off', () => {
  const p = page();
  p.keys('periods', '9', 10);
  p.edits.commit('periods');
  assert.equal(p.state.periods, 9);
  assert.equal(p.state.periodsAuto, false);
});
