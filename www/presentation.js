/**
 * The presentation mode, for a projector: the main sliders, the η curve and a time history in
 * one screen, with large labels; the secondary controls step aside (style.css, html.presenting).
 * The #presentation button or the P key enters and leaves it; Escape leaves it too (a field's
 * own Escape, which restores its value, stays the field's: controls.js stops it there).
 */

/** How much larger the charts' texts are drawn while presenting (wiring.js `fit`). */
export const PRESENT_ZOOM = 1.35;

/** Whether a key press belongs to what has the focus (typing, a select's letters). */
function typingIn(target) {
  if (!(target instanceof Element)) return false;
  if (target.isContentEditable) return true;
  const tag = target.tagName;
  return tag === 'TEXTAREA' || tag === 'SELECT' || (tag === 'INPUT' && !['checkbox', 'radio', 'range', 'button'].includes(target.type));
}

export class Presentation {
  /** @param {{ button: HTMLButtonElement, onChange?: (on: boolean) => void }} parts */
  constructor({ button, onChange }) {
    this.button = button;
    this.onChange = onChange;
    this.on = false;
    button.addEventListener('click', () => this.toggle());
    document.addEventListener('keydown', (ev) => {
      if (ev.defaultPrevented || ev.ctrlKey || ev.metaKey || ev.altKey || typingIn(ev.target)) return;
      if (ev.key === 'p' || ev.key === 'P') {
        ev.preventDefault();
        this.toggle();
      } else if (ev.key === 'Escape' && this.on) {
        this.toggle(false);
      }
    });
  }

  /** The charts' text zoom in the current mode. */
  get zoom() {
    return this.on ? PRESENT_ZOOM : 1;
  }

  toggle(on = !this.on) {
    if (on === this.on) return;
    this.on = on;
    document.documentElement.classList.toggle('presenting', on);
    this.button.setAttribute('aria-pressed', String(on));
    this.button.textContent = on ? 'Leave presentation (P)' : 'Presentation (P)';
    // A focused control that steps aside would take the focus with it: it goes to the button.
    const focused = document.activeElement;
    if (focused instanceof HTMLElement && focused !== document.body && focused.offsetParent === null) this.button.focus();
    this.onChange?.(on);
  }
}
