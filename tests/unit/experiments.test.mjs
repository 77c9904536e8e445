// experiments.js: every experiment sets only fields of the page's state, with values the page
// accepts, says two or three sentences, and grows its "exact integrator" sentence only when
// the engine offers that integrator.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { EXPERIMENTS, experiment, experimentState, experimentText, capabilities } from '../../www/experiments.js';
import { pageCheck } from '../../www/state.js';
import { CONTROLS, FLAGS, WINDOWS } from '../../www/defs.js';
import { DEFAULTS, ENGINE_SETTINGS } from './fakes.mjs';

/** Sentences of a text: ends of sentences followed by a space or the end. */
const sentences = (text) => text.split(/(?<=[.!?])\s+(?=[A-Z“(])/).filter(Boolean);

test('about five experiments, each with a unique id and a title', () => {
  assert.ok(EXPERIMENTS.length >= 5 && EXPERIMENTS.length <= 7, `${EXPERIMENTS.length} experiments`);
  assert.equal(new Set(EXPERIMENTS.map((e) => e.id)).size, EXPERIMENTS.length);
  for (const e of EXPERIMENTS) {
    assert.match(e.id, /^[a-z-]+$/);
    assert.ok(e.title.length > 5);
    assert.equal(experiment(e.id), e);
  }
});

test('each sets only fields of the state, to values the page and its choices accept', () => {
  for (const e of EXPERIMENTS) {
    const s = experimentState(e, DEFAULTS);
    for (const k of Object.keys(e.state)) assert.ok(k in DEFAULTS, `${e.id}: ${k} is no field of the state`);
    for (const c of CONTROLS) {
      assert.equal(typeof s[c.name], 'number', `${e.id}: ${c.name}`);
      assert.equal(pageCheck(c.name, s[c.name], s), null, `${e.id}: ${c.name}`);
    }
    assert.ok(['penalty', 'clutch', 'both'].includes(s.model));
    assert.ok(WINDOWS.includes(String(s.window)), `${e.id}: window ${s.window}`);
    for (const k of Object.keys(FLAGS)) assert.equal(typeof s[k], typeof FLAGS[k], `${e.id}: ${k}`);
    if (e.show !== undefined) assert.ok(['u1', 'u2', 'v1', 'v2', 'w'].includes(e.show), `${e.id}: show ${e.show}`);
  }
});

test('an experiment starts from the defaults, whatever was on the page', () => {
  const load = experiment('load');
  const s = experimentState(load, DEFAULTS);
  assert.equal(s.f2, -0.01);
  assert.equal(s.mu, DEFAULTS.mu);
  assert.equal(experimentState(experiment('slow'), DEFAULTS).f2, DEFAULTS.f2);
});

test('each says two or three sentences, one per entry', () => {
  for (const e of EXPERIMENTS) {
    assert.ok(e.text.length >= 2 && e.text.length <= 3, `${e.id}: ${e.text.length} entries`);
    for (const t of e.text) assert.equal(sentences(t).length, 1, `${e.id}: “${t}”`);
    assert.equal(sentences(experimentText(e)).length, e.text.length);
  }
});

test('the exact integrator\'s sentence appears once the engine\'s settings know `method`', () => {
  const step = experiment('time-step');
  assert.ok(step.exact);
  const now = capabilities(ENGINE_SETTINGS);
  assert.deepEqual(now, { exact: false });
  assert.ok(!experimentText(step, now).includes(step.exact));
  const later = capabilities({ ...ENGINE_SETTINGS, method: 'newmark' });
  assert.ok(experimentText(step, later).endsWith(step.exact));
  assert.equal(experimentText(experiment('slow'), later), experimentText(experiment('slow'), now));
});
