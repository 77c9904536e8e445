/**
 * The edit transaction of one control: a slider's value or a reset applies at once; text typed
 * into a field applies when the typing pauses or is committed (Enter, leaving the field), so a
 * number typed key by key ("1e-3", "-0.002") is neither refused at "1e-" nor run, and its
 * curves restarted, at every keystroke. DOM-free: the page hands in the state, the attempt that
 * commits a candidate, the view that shows values and messages, and the timers.
 *
 * A typing session keeps the state from before its first keystroke (`typedFrom`): a value
 * applied at a pause that the rest of the typing turns into a refused text is taken back, and
 * so is anything the typing did on Escape. A refused text stays in the field marked refused
 * while the field has the focus (to be corrected) and is replaced by the value in effect when
 * the focus leaves, the message saying what was refused. The view writes a message only when
 * its words change, so a screen reader announces each refusal once.
 */
import { pageCheck, parseNumber } from './state.js';

/** The pause after which a typed number is applied (ms). */
export const PAUSE_MS = 600;

/** The pause after which text that is no number yet ("1e-", "−", ".") is refused (ms): it is
 * most likely unfinished, so it gets longer before a message interrupts. */
export const UNREADABLE_PAUSE_MS = 2000;

export class Edits {
  /**
   * @param {object} hooks
   *   getState(): the state in effect;
   *   attempt(next, changed): null when `next` took effect, else why not (the state stays);
   *   view: { show(name, value, { keepField }), message(name, text), refused(name, on),
   *           text(name) } — the panel;
   *   labelOf(name): a control's name in words;
   *   timers: { set(f, ms), clear(id) }, setTimeout and clearTimeout by default.
   */
  constructor({ getState, attempt, view, labelOf, timers }) {
    Object.assign(this, { getState, attempt, view, labelOf });
    this.timers = timers ?? { set: (f, ms) => setTimeout(f, ms), clear: (id) => clearTimeout(id) };
    this.typedFrom = null; // { name, state } of the typing session, if one is open
    this.pending = new Map(); // name → { text, timer }: typed, not yet validated
    this.refusedText = new Set(); // fields that show a refused text
  }

  /** The fields an edit of `name` changes: h₂ follows h₁ (and back) under "same friction". */
  fieldsOf(name) {
    return this.getState().sameH && (name === 'h1' || name === 'h2') ? [name, name === 'h1' ? 'h2' : 'h1'] : [name];
  }

  /** Puts `value` into `name` (and its twin); null when it took effect, else why not. */
  tryValue(name, value) {
    const next = { ...this.getState() };
    for (const n of this.fieldsOf(name)) next[n] = value;
    // A number of periods typed or slid is the user's choice, no longer the automatic one.
    if (name === 'periods') next.periodsAuto = false;
    return pageCheck(name, value, next) ?? this.attempt(next, this.fieldsOf(name));
  }

  mark(name, on) {
    if (on) this.refusedText.add(name);
    else this.refusedText.delete(name);
    this.view.refused(name, on);
  }

  /**
   * Shows the outcome of an edit of `name`: the values in effect, and `err` if refused, with
   * the refused number (`what`) named, since the field will not keep showing it.
   */
  shown(name, err, { keepField, what }) {
    const state = this.getState();
    if (err) {
      const refused = what === undefined ? '' : `${what} is not applied: `;
      this.view.message(name, `${this.labelOf(name)}: ${refused}${err}. Still using ${state[name]}.`);
      this.mark(name, keepField);
      this.view.show(name, state[name], { keepField });
      return;
    }
    for (const n of this.fieldsOf(name)) {
      this.view.message(n, '');
      this.mark(n, false);
      this.view.show(n, state[n], { keepField: n === name && keepField });
    }
  }

  /** A slider's value or a reset: applied at once; the field's unfinished typing is dropped. */
  set(name, value) {
    this.drop(name);
    this.typedFrom = null;
    const err = this.tryValue(name, value);
    this.shown(name, err, { keepField: false, what: value });
    return err;
  }

  /** The field's text changed (a keystroke, a paste): validated at a pause, or on commit. */
  type(name, text) {
    if (this.typedFrom?.name !== name) this.typedFrom = { name, state: this.getState() };
    // An edited text is no longer the refused one; its message stays until the next verdict.
    if (this.refusedText.has(name)) this.mark(name, false);
    const old = this.pending.get(name);
    if (old) this.timers.clear(old.timer);
    const wait = parseNumber(text) === null ? UNREADABLE_PAUSE_MS : PAUSE_MS;
    const timer = this.timers.set(() => this.validate(name, { leaving: false }), wait);
    this.pending.set(name, { text, timer });
  }

  /** Enter: the text is validated now. */
  commit(name) {
    return this.validate(name, { leaving: false });
  }

  /**
   * The focus left the field: its text is validated now, the typing session ends, and a
   * refused text gives way to the value in effect (a projector must not show λ = 1e9 as if
   * it applied).
   */
  leave(name) {
    const err = this.validate(name, { leaving: true });
    if (this.typedFrom?.name === name) this.typedFrom = null;
    if (this.refusedText.has(name)) {
      this.mark(name, false);
      this.view.show(name, this.getState()[name]);
    }
    return err;
  }

  /** Escape: back to the value from before the typing, the field showing it. */
  escape(name) {
    this.drop(name);
    this.untype(name);
    this.typedFrom = null;
    this.mark(name, false);
    this.view.show(name, this.getState()[name]);
    this.view.message(name, '');
  }

  /** Validates the field's pending text; returns null, the refusal, or undefined if none. */
  validate(name, { leaving }) {
    const p = this.pending.get(name);
    if (!p) return undefined;
    this.drop(name);
    const value = parseNumber(p.text);
    const err = value === null ? `“${p.text}” is not a number` : this.tryValue(name, value);
    if (err) this.untype(name);
    // A value applied as typed keeps its text ("1e-3") in the field; leaving shows it too
    // unless it reads as another number.
    const keepField = err ? !leaving : !leaving || parseNumber(this.view.text(name)) === this.getState()[name];
    // Text that is no number says so itself; a number refused is named in the message.
    this.shown(name, err, { keepField, what: value === null ? undefined : p.text.trim() });
    return err;
  }

  /** Back to the state before this field's typing, if the typing changed it. */
  untype(name) {
    const from = this.typedFrom;
    if (from?.name !== name) return;
    const state = this.getState();
    const back = { ...state };
    if (name === 'periods') back.periodsAuto = from.state.periodsAuto;
    for (const n of this.fieldsOf(name)) back[n] = from.state[n];
    const changed = this.fieldsOf(name).some((n) => back[n] !== state[n]) || back.periodsAuto !== state.periodsAuto;
    if (changed) this.attempt(back, this.fieldsOf(name));
    for (const n of this.fieldsOf(name)) if (n !== name) this.view.show(n, this.getState()[n]);
  }

  /** Forgets the field's pending text without validating it. */
  drop(name) {
    const p = this.pending.get(name);
    if (!p) return;
    this.timers.clear(p.timer);
    this.pending.delete(name);
  }

  /** Validates every pending text now (the page is being left: a reload keeps what was typed). */
  flush() {
    for (const name of [...this.pending.keys()]) this.validate(name, { leaving: true });
  }

  /** The state changed by other means (a preset, a link): any typing session ends there. */
  end() {
    for (const name of [...this.pending.keys()]) this.drop(name);
    this.typedFrom = null;
    for (const name of [...this.refusedText]) this.mark(name, false);
  }
}
