// experiments.js: every experiment sets only fields of the page's state, with values the page
// accepts, says two or three sentences, and grows its "exact integrator" sentence only when
// the engine offers that integrator.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { EXPERIMENTS, available, experiment, experimentState, experimentText, capabilities } from '../../www/experiments.js';
import { METHODS, oneComparison } from '../../www/runs.js';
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
  for (const [e, caps] of EXPERIMENTS.flatMap((e) => [[e, {}], [e, { exact: true }]])) {
    const s = experimentState(e, DEFAULTS, caps);
    for (const k of Object.keys(e.state)) assert.ok(k in DEFAULTS, `${e.id}: ${k} is no field of the state`);
    for (const c of CONTROLS) {
      assert.equal(typeof s[c.name], 'number', `${e.id}: ${c.name}`);
      assert.equal(pageCheck(c.name, s[c.name], s), null, `${e.id}: ${c.name}`);
    }
    assert.ok(['penalty', 'clutch', 'both'].includes(s.model));
    assert.ok(METHODS.includes(s.method), `${e.id}: method ${s.method}`);
    assert.equal(oneComparison(s, s).note, null, `${e.id}: one overlay at a time`);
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

test('the exact integrator\'s sentence and overlay appear only when the engine\'s settings know `method`', () => {
  const step = experiment('time-step');
  assert.ok(step.exact);
  const { method, ...older } = ENGINE_SETTINGS;
  assert.equal(method, 'newmark');
  const before = capabilities(older);
  assert.deepEqual(before, { exact: false });
  assert.ok(!experimentText(step, before).includes(step.exact));
  assert.equal(experimentState(step, DEFAULTS, before).method, 'newmark');
  const now = capabilities(ENGINE_SETTINGS);
  assert.deepEqual(now, { exact: true });
  assert.ok(experimentText(step, now).endsWith(step.exact));
  // The truth beside Newmark's chatter: the exact motion overlaid, the paper's rule still in charge.
  const shown = experimentState(step, DEFAULTS, now);
  assert.equal(shown.method, 'both');
  assert.equal(shown.rule, 'stepstart');
  assert.equal(experimentText(experiment('slow'), now), experimentText(experiment('slow'), before));
});

test('the stiff coupling is offered only with the exact integrator, and asks for it', () => {
  const stiff = experiment('stiff');
  assert.equal(stiff.needs, 'exact');
  assert.ok(!available({}).includes(stiff));
  assert.ok(available({ exact: true }).includes(stiff));
  assert.equal(available({}).length, EXPERIMENTS.length - 1);
  const s = experimentState(stiff, DEFAULTS, { exact: true });
  assert.equal(s.method, 'exact');
  assert.equal(s.lambda, 1e6);
  assert.equal(s.mu, 0.1);
});
