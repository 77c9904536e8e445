// state.js: the URL hash read as a hostile source — unknown, duplicate, huge and malformed
// fields — and the objects sent to the engine holding no field it does not know.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { decodeHash, encodeHash, linkState, linkStateByParts, parseNumber, pageCheck, paramsOf, settingsOf, MAX_HASH_LENGTH } from '../../www/state.js';
import { DEFAULTS, ENGINE_SETTINGS } from './fakes.mjs';

const names = (bad) => bad.map((b) => b.name);

test('a hash the page wrote reads back as the same state, with nothing reported', () => {
  const state = { ...DEFAULTS, omega: 1.3, mu: 3, f2: -0.002, model: 'both', window: '2', log: false, dtAuto: false, dt: 0.004 };
  const { values, bad } = decodeHash(encodeHash(state));
  assert.deepEqual(bad, []);
  const back = linkState(encodeHash(state), DEFAULTS, () => null).next;
  assert.deepEqual(back, state);
  assert.equal(values.omega, 1.3);
});

test('unknown keys, prototype names among them, are reported and pollute nothing', () => {
  const { values, bad } = decodeHash('#__proto__=1&constructor=2&toString=3&omega=0.5&hasOwnProperty=x');
  assert.deepEqual(names(bad).sort(), ['__proto__', 'constructor', 'hasOwnProperty', 'toString']);
  for (const b of bad) assert.match(b.reason, /unknown field/);
  assert.deepEqual(Object.keys(values), ['omega']);
  assert.equal({}.polluted, undefined);
  assert.equal(typeof {}.toString, 'function');
  const { next } = linkState('#constructor=1&__proto__=2', DEFAULTS, () => null);
  assert.deepEqual(next, DEFAULTS);
});

test('markup, malformed escapes and non-numbers are refused as text, never parsed further', () => {
  const { values, bad } = decodeHash('#omega=%3Cscript%3Ealert(1)%3C/script%3E&mu=%E0%A4%A&h1=0x&lambda=Infinity&a=');
  assert.deepEqual(values, {});
  assert.deepEqual(names(bad).sort(), ['a', 'h1', 'lambda', 'mu', 'omega']);
  assert.equal(bad.find((b) => b.name === 'omega').raw, '<script>alert(1)</script>');
  for (const b of bad) assert.equal(b.reason, 'not a number');
});

test('a huge hash is refused whole, without being read', () => {
  const huge = '#' + 'omega=0.5&'.repeat(200_000);
  assert.ok(huge.length > 100 * MAX_HASH_LENGTH);
  const { values, bad } = decodeHash(huge);
  assert.deepEqual(values, {});
  assert.equal(bad.length, 1);
  assert.equal(bad[0].name, 'link');
  assert.match(bad[0].reason, /longer than any link of this page/);
  // Just under the limit, many unknown keys are all reported (the notice lists a few).
  const many = '#' + Array.from({ length: 300 }, (_, i) => `k${i}=1`).join('&');
  assert.ok(many.length <= MAX_HASH_LENGTH);
  assert.equal(decodeHash(many).bad.length, 300);
});

test('a key given twice is reported and neither value is used', () => {
  const { values, bad } = decodeHash('#omega=1&mu=3&omega=2&model=clutch&model=both');
  assert.deepEqual(values, { mu: 3 });
  const omega = bad.find((b) => b.name === 'omega');
  assert.equal(omega.raw, '1, 2');
  assert.match(omega.reason, /given 2 times; none is used/);
  assert.ok(names(bad).includes('model'));
});

test('the history window takes only the choices the page offers: window=1e-9 is refused', () => {
  for (const [raw, want] of [['all', 'all'], ['1', '1'], ['2.0', '2'], ['5', '5']]) {
    const { values, bad } = decodeHash(`#window=${raw}`);
    assert.deepEqual(bad, [], raw);
    assert.equal(values.window, want, raw);
  }
  for (const raw of ['1e-9', '0', '-1', '3', '1e9', 'none', '']) {
    const { values, bad } = decodeHash(`#window=${raw}`);
    assert.equal(values.window, undefined, raw);
    assert.deepEqual(names(bad), ['window'], raw);
  }
});

test('flags take only their allowed values', () => {
  const { values, bad } = decodeHash('#model=turbo&dt-auto=yes&log=1&rule=stepstart');
  assert.deepEqual(values, { log: true, rule: 'stepstart' });
  assert.deepEqual(names(bad).sort(), ['dt-auto', 'model']);
});

test('linkState keeps each value its check accepts and reports the others', () => {
  const check = (name, s) => (s.mu <= 0 ? 'mu must be > 0' : null);
  const link = linkState('#mu=-1&omega=0.7&h1=0.3', DEFAULTS, check);
  assert.equal(link.next.mu, DEFAULTS.mu);
  assert.equal(link.next.omega, 0.7);
  assert.equal(link.next.h1, 0.3);
  // h₁ ≠ h₂ now, so the frictions are no longer "the same".
  assert.equal(link.next.sameH, false);
  assert.deepEqual(link.bad, [{ name: 'mu', raw: '-1', reason: 'mu must be > 0' }]);
});

test('linkStateByParts drops only the value that makes the whole too costly', () => {
  const link = linkState('#h1=0.3&h2=0.3&lambda=1e9&mu=3', DEFAULTS, () => null);
  const runs = (s) => (s.lambda > 1e6 ? 'over the step budget' : null);
  const kept = linkStateByParts(link, DEFAULTS, runs);
  assert.equal(kept.lambda, DEFAULTS.lambda);
  assert.equal(kept.mu, 3);
  assert.equal(kept.h1, 0.3);
  assert.equal(kept.sameH, true);
  assert.deepEqual(names(link.bad), ['lambda']);
});

test('parseNumber reads what a person types, and nothing that is not a number', () => {
  assert.equal(parseNumber('1e-3'), 0.001);
  assert.equal(parseNumber(' −0.002 '), -0.002); // the typographic minus the page shows
  assert.equal(parseNumber('-0'), -0);
  for (const t of ['', ' ', '-', '1e-', '.', 'NaN', 'Infinity', 'abc', '1,5']) assert.equal(parseNumber(t), null, t);
});

test('pageCheck refuses what only the page knows is wrong', () => {
  assert.equal(pageCheck('periods', 20, DEFAULTS), null);
  assert.match(pageCheck('periods', 2.5, DEFAULTS), /whole number/);
  assert.match(pageCheck('omega-points', 1, DEFAULTS), /whole number from 2/);
  assert.match(pageCheck('omega-min', 9, DEFAULTS), /must be below/);
  assert.match(pageCheck('omega-max', 0.01, DEFAULTS), /must be above/);
  assert.equal(pageCheck('mu', -1, DEFAULTS), null); // the engine's to refuse
});

test('the engine is sent only the fields it knows (it will refuse any other)', () => {
  const params = paramsOf(DEFAULTS);
  assert.deepEqual(Object.keys(params).sort(), ['a', 'f2', 'h1', 'h2', 'initial', 'lambda', 'mu', 'n1']);
  assert.deepEqual(Object.keys(params.initial).sort(), ['u1', 'u2', 'v1', 'v2']);
  const known = new Set(Object.keys(ENGINE_SETTINGS));
  for (const s of [settingsOf(DEFAULTS), settingsOf({ ...DEFAULTS, model: 'both', dtAuto: false }, { mainThread: false })]) {
    for (const k of Object.keys(s)) assert.ok(known.has(k), `settings field ${k}`);
  }
  assert.equal(settingsOf({ ...DEFAULTS, model: 'both' }).model, 'penalty');
});
