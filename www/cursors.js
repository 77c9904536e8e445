/**
 * The playback cursors: a vertical line over each time history where the schematic's time
 * falls. They are elements laid over the canvases, so the charts are not redrawn for them.
 */
import { el } from './controls.js';

export class HistoryCursors {
  /** @param {HTMLCanvasElement[]} canvases  the time histories, all laid out alike */
  constructor(canvases) {
    this.canvases = canvases;
    this.lines = canvases.map((canvas) => {
      const line = el('div', { class: 'cursor', 'aria-hidden': 'true' });
      canvas.parentElement.append(line);
      return line;
    });
    this.extent = null; // { left, right (device px), from, to } of the last history drawn
    this.pixelRatio = 1;
    this.placed = null; // what the lines show now
    this.measure();
  }

  /**
   * Reads the histories' device pixels per CSS pixel. Called when the canvases are fitted, so
   * that placing the lines, every frame of a playback, reads no layout.
   */
  measure() {
    const c = this.canvases[0];
    this.pixelRatio = c.width / Math.max(1, c.clientWidth);
    this.placed = null;
  }

  /** The histories were redrawn: the plot spans `left`…`right` device pixels for `from`…`to`. */
  drawn(extent) {
    this.extent = extent;
    this.placed = null;
  }

  /** Puts the lines at time `t` of the schematic (`playing` or not). */
  place(t, playing) {
    const key = `${t}:${playing}`;
    if (key === this.placed || !this.extent) return;
    this.placed = key;
    const { left, right, from, to } = this.extent;
    // At t = 0 before any playback the line would only double the y axis, so it waits.
    const inside = t >= from && t <= to && to > from && (t > 0 || playing);
    const x = `${(left + ((t - from) / (to - from)) * (right - left)) / this.pixelRatio}px`;
    for (const line of this.lines) {
      if (line.hidden !== !inside) line.hidden = !inside;
      if (inside && line.style.left !== x) line.style.left = x;
    }
  }
}
