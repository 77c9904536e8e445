/**
 * The animated schematic: mass 1 on its spring n₁² and damper h₁ against the wall, mass 2 on
 * the ground with its damper h₂ and the force f₂, and the one-way coupling between them drawn
 * engaged (solid, green) or free (dashed, grey). It replays the computed history; nothing here
 * integrates anything: positions are read from the samples, interpolated between them.
 *
 * Mass 2 drifts without bound, so the view follows it: the ground's tick marks scroll past
 * instead, at the same scale as the oscillation of mass 1.
 */

// Text colours at 4.5:1 or more on white; the engaged link is drawn in the same green.
const GREEN = '#1f7a3e';
const GREY = '#5f6368';
const INK = '#1e1e1e';
const BLUE = '#1f61b4';

/** How long each still picture of a reduced-motion playback stays (ms). */
const SLIDE_MS = 400;

/** Index of the last sample at or before t (binary search in the sorted times). */
function sampleAt(t, times) {
  let lo = 0;
  let hi = times.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** A zig-zag spring from (x0, y) to (x1, y). */
function spring(ctx, x0, x1, y, coils = 7, amp = 9) {
  const lead = 10;
  ctx.beginPath();
  ctx.moveTo(x0, y);
  ctx.lineTo(x0 + lead, y);
  const span = x1 - x0 - 2 * lead;
  for (let i = 0; i < 2 * coils; i++) ctx.lineTo(x0 + lead + ((i + 0.5) * span) / (2 * coils), y + (i % 2 ? amp : -amp));
  ctx.lineTo(x1 - lead, y);
  ctx.lineTo(x1, y);
  ctx.stroke();
}

/** A dashpot (damper) from (x0, y) to (x1, y): a cylinder and a piston. */
function dashpot(ctx, x0, x1, y) {
  const mid = (x0 + x1) / 2;
  ctx.beginPath();
  ctx.moveTo(x0, y);
  ctx.lineTo(mid - 12, y);
  ctx.moveTo(mid - 12, y - 9);
  ctx.lineTo(mid + 14, y - 9);
  ctx.moveTo(mid - 12, y + 9);
  ctx.lineTo(mid + 14, y + 9);
  ctx.moveTo(mid - 12, y - 9);
  ctx.lineTo(mid - 12, y + 9);
  ctx.moveTo(mid + 4, y - 6);
  ctx.lineTo(mid + 4, y + 6);
  ctx.moveTo(mid + 4, y);
  ctx.lineTo(x1, y);
  ctx.stroke();
}

/** A mass: a box `w` wide and 60 high from x, centred on y, filled with `fill`, and its label. */
function mass(ctx, x, y, w, fill, label) {
  ctx.fillStyle = fill;
  ctx.fillRect(x, y - 30, w, 60);
  ctx.strokeRect(x, y - 30, w, 60);
  ctx.fillStyle = INK;
  ctx.font = 'bold 18px sans-serif';
  ctx.fillText(label, x + w / 2 - 5, y + 6);
}

/** An arrow from (x0, y) to (x1, y) with a label above it. */
function arrow(ctx, x0, x1, y, label, color) {
  ctx.save();
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.moveTo(x0, y);
  ctx.lineTo(x1, y);
  ctx.stroke();
  const d = Math.sign(x1 - x0) || 1;
  if (Math.abs(x1 - x0) > 2) {
    ctx.beginPath();
    ctx.moveTo(x1, y);
    ctx.lineTo(x1 - d * 10, y - 6);
    ctx.lineTo(x1 - d * 10, y + 6);
    ctx.closePath();
    ctx.fill();
  }
  ctx.font = '15px sans-serif';
  ctx.textAlign = 'center';
  ctx.fillText(label, (x0 + x1) / 2, y - 10);
  ctx.restore();
}

export class Schematic {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.data = null;
    this.t = 0;
    this.playing = false;
    this.speed = 0.5; // excitation periods per second of real time
    this.last = null;
    this._dirty = false;
    // With "reduce motion" asked for, a playback shows still pictures a few times a second,
    // not a moving one, and stops at the end instead of looping.
    this.motion = typeof matchMedia === 'function' ? matchMedia('(prefers-reduced-motion: reduce)') : null;
    this.slideTimer = null;
    /** Called when the schematic needs an animation frame: the page draws only on demand. */
    this.onChange = null;
  }

  /** Whether the next tick redraws; setting it asks for a frame (see `onChange`). */
  get dirty() {
    return this._dirty;
  }

  set dirty(on) {
    this._dirty = on;
    if (on) this.onChange?.();
  }

  /**
   * New motion to show: `series` packed as history_series() (t, u1, u2, v1, v2, engaged),
   * `omega`, `a` and `f2` for the force arrows. Playback keeps its time where it can.
   */
  setData(series, { omega, a, f2 }) {
    const n = series.length / 6;
    if (!Number.isInteger(n) || n < 2) {
      this.data = null;
      return;
    }
    const block = (k) => series.subarray(k * n, (k + 1) * n);
    const [t, u1, u2, v1, v2, engaged] = [0, 1, 2, 3, 4, 5].map(block);
    let maxU1 = 0;
    for (const x of u1) maxU1 = Math.max(maxU1, Math.abs(x));
    this.data = { t, u1, u2, v1, v2, engaged, n, omega, a, f2, maxU1: maxU1 || 1, tEnd: t[n - 1] };
    if (this.t > this.data.tEnd) this.t = 0;
    this.dirty = true;
  }

  play(on = !this.playing) {
    this.playing = on;
    this.last = null;
    this.onChange?.();
  }

  /** Advances by a fiftieth of a period. */
  step() {
    if (!this.data) return;
    this.playing = false;
    this.t = Math.min(this.data.tEnd, this.t + (2 * Math.PI) / this.data.omega / 50);
    this.dirty = true;
  }

  reset() {
    this.t = 0;
    this.dirty = true;
  }

  /** Whether the user asked for reduced motion. */
  get reduced() {
    return Boolean(this.motion?.matches);
  }

  /** Called every animation frame with the frame's timestamp (ms). */
  tick(now) {
    if (this.playing && this.data) {
      if (this.last === null) {
        this.last = now;
        this.dirty = true;
      } else if (this.reduced && now - this.last < SLIDE_MS) {
        // The next still picture, when it is due: no frames in between.
        this.slideTimer ??= setTimeout(() => {
          this.slideTimer = null;
          this.onChange?.();
        }, SLIDE_MS - (now - this.last));
      } else {
        const period = (2 * Math.PI) / this.data.omega;
        this.t += ((now - this.last) / 1000) * this.speed * period;
        this.last = now;
        if (this.t > this.data.tEnd) {
          // The replay loops, so a lecture demo can run unattended; reduced, it ends.
          this.t = this.reduced ? this.data.tEnd : 0;
          if (this.reduced) this.playing = false;
        }
        this.dirty = true;
      }
    }
    if (this.dirty) {
      this.dirty = false;
      this.draw();
    }
  }

  /** The state at the playback time, interpolated between samples. */
  state() {
    const d = this.data;
    const i = sampleAt(this.t, d.t);
    const j = Math.min(i + 1, d.n - 1);
    const f = j > i ? (this.t - d.t[i]) / (d.t[j] - d.t[i]) : 0;
    const lerp = (arr) => arr[i] + f * (arr[j] - arr[i]);
    return { t: this.t, u1: lerp(d.u1), u2: lerp(d.u2), v1: lerp(d.v1), v2: lerp(d.v2), engaged: d.engaged[i] > 0.5 };
  }

  draw() {
    const c = this.canvas;
    const ctx = c.getContext('2d');
    // The page sizes the pixel buffer to the CSS box times devicePixelRatio (wiring.js fit), so
    // the CSS size follows from it without reading the layout, which would force one mid-frame.
    const dpr = window.devicePixelRatio || 1;
    const W = c.width / dpr;
    const H = c.height / dpr;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, W, H);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, W, H);
    if (!this.data) return;
    const s = this.state();
    const d = this.data;
    const scale = (0.22 * W) / d.maxU1; // px per unit of displacement
    const centre = 0.5 * W;
    const y1 = 0.3 * H;
    const y2 = 0.72 * H;
    ctx.lineWidth = 2;
    ctx.strokeStyle = INK;
    ctx.fillStyle = INK;
    ctx.font = '16px sans-serif';

    // The wall, with the spring n1² and damper h1 to mass 1.
    const wall = 40;
    ctx.fillRect(wall - 8, y1 - 45, 8, 90);
    const m1w = 70;
    const x1 = centre + s.u1 * scale - m1w / 2;
    spring(ctx, wall, x1, y1 - 18);
    dashpot(ctx, wall, x1, y1 + 18);
    ctx.font = '14px sans-serif';
    ctx.fillText('n₁²', (wall + x1) / 2 - 10, y1 - 32);
    ctx.fillText('h₁', (wall + x1) / 2 - 6, y1 + 44);
    mass(ctx, x1, y1, m1w, '#dbe7f7', '1');
    const force = d.a * Math.sin(d.omega * s.t);
    arrow(ctx, x1 + m1w + 8, x1 + m1w + 8 + (force / (Math.abs(d.a) || 1)) * 60, y1 - 40, 'a·sin ωt', '#b0306a');

    // The ground scrolls by −u2 so that mass 2, drawn at the centre, is seen to translate.
    const groundY = y2 + 32;
    ctx.fillStyle = INK;
    ctx.fillRect(0, groundY, W, 3);
    const spacing = 40;
    const shift = ((s.u2 * scale) % spacing + spacing) % spacing;
    ctx.lineWidth = 1.5;
    for (let x = -shift; x < W + spacing; x += spacing) {
      ctx.beginPath();
      ctx.moveTo(x, groundY + 3);
      ctx.lineTo(x - 10, groundY + 14);
      ctx.stroke();
    }
    const m2w = 110;
    const x2 = centre - m2w / 2;
    ctx.lineWidth = 2;
    mass(ctx, x2, y2, m2w, '#f6e2d3', '2');
    ctx.font = '14px sans-serif';
    ctx.fillText('h₂ (friction with the ground)', x2 + m2w + 10, groundY - 6);
    // f2 acts along +u (to the right) when positive: drawn pushing on the mass's left face,
    // or pulling it back when negative.
    if (d.f2 > 0) arrow(ctx, x2 - 60, x2 - 4, y2, 'f₂', '#6a4fb0');
    else if (d.f2 < 0) arrow(ctx, x2 - 4, x2 - 60, y2, 'f₂', '#6a4fb0');

    // The one-way coupling from mass 1 to mass 2.
    ctx.save();
    ctx.lineWidth = s.engaged ? 5 : 2.5;
    ctx.strokeStyle = s.engaged ? GREEN : GREY;
    ctx.setLineDash(s.engaged ? [] : [8, 6]);
    ctx.beginPath();
    ctx.moveTo(x1 + m1w / 2, y1 + 30);
    ctx.lineTo(centre, y2 - 30);
    ctx.stroke();
    ctx.restore();
    ctx.font = 'bold 15px sans-serif';
    ctx.fillStyle = s.engaged ? GREEN : GREY;
    const tag = s.engaged ? 'coupling engaged: mass 1 pushes mass 2' : 'coupling free (du₁/dt ≤ du₂/dt)';
    // Top right, where neither mass nor the link ever goes.
    ctx.textAlign = 'right';
    ctx.fillText(tag, W - 12, 20);
    ctx.textAlign = 'left';

    // Numbers of the shown instant.
    ctx.fillStyle = INK;
    ctx.font = '15px sans-serif';
    const fmt = (x) => (Math.abs(x) >= 1000 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(2) : x.toFixed(3));
    const period = (2 * Math.PI) / d.omega;
    ctx.fillText(`t = ${fmt(s.t)}  (period ${Math.floor(s.t / period) + 1} of ${Math.ceil(d.tEnd / period - 1e-9)})`, 12, 20);
    // On a white box: the ground's hatching runs beneath them.
    const lines = [`u₁ = ${fmt(s.u1)}   du₁/dt = ${fmt(s.v1)}`, `u₂ = ${fmt(s.u2)}   du₂/dt = ${fmt(s.v2)}`];
    ctx.fillStyle = 'rgba(255, 255, 255, 0.9)';
    ctx.fillRect(6, H - 46, Math.max(...lines.map((l) => ctx.measureText(l).width)) + 12, 44);
    ctx.fillStyle = BLUE;
    lines.forEach((line, i) => ctx.fillText(line, 12, H - 30 + 20 * i));
  }
}
