// The colour legend: the quantity's name, a vertical bar through the current colormap
// (high values on top) and tick labels for the current range.

import { sampleSrgb } from './colormaps.js';

const layout = {
  width: 196,
  height: 260,
  barLeft: 12,
  barWidth: 18,
  barTop: 46,
  barHeight: 196,
  ticks: 5,
};

// Short, stable labels: three significant digits, no exponent for ordinary sizes.
export function formatValue(v) {
  if (v === 0 || !Number.isFinite(v)) return String(v);
  const magnitude = Math.abs(v);
  if (magnitude >= 1e-3 && magnitude < 1e5) return String(Number(v.toPrecision(3)));
  return v.toExponential(2);
}

export function drawLegend(canvas, { title, colormap, range: [lo, hi] }) {
  const ratio = window.devicePixelRatio || 1;
  canvas.width = layout.width * ratio;
  canvas.height = layout.height * ratio;
  canvas.style.width = `${layout.width}px`;
  canvas.style.height = `${layout.height}px`;
  const ctx = canvas.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.clearRect(0, 0, layout.width, layout.height);

  ctx.fillStyle = '#e8e8e8';
  ctx.font = '600 13px system-ui, sans-serif';
  ctx.textBaseline = 'top';
  ctx.fillText(title, layout.barLeft, 6);
  ctx.font = '12px system-ui, sans-serif';
  ctx.fillStyle = '#b0b0b0';
  ctx.fillText(colormap, layout.barLeft, 24);

  // One row per device pixel, sampled at the row's centre.
  const rows = Math.round(layout.barHeight * ratio);
  for (let row = 0; row < rows; row++) {
    const t = 1 - (row + 0.5) / rows;
    const [r, g, b] = sampleSrgb(colormap, t).map((c) => Math.round(255 * c));
    ctx.fillStyle = `rgb(${r}, ${g}, ${b})`;
    ctx.fillRect(layout.barLeft, layout.barTop + row / ratio, layout.barWidth, 1 / ratio + 0.02);
  }
  ctx.strokeStyle = '#808080';
  ctx.lineWidth = 1;
  ctx.strokeRect(layout.barLeft - 0.5, layout.barTop - 0.5, layout.barWidth + 1, layout.barHeight + 1);

  ctx.fillStyle = '#e8e8e8';
  ctx.textBaseline = 'middle';
  for (let i = 0; i < layout.ticks; i++) {
    const f = i / (layout.ticks - 1);
    const y = layout.barTop + (1 - f) * layout.barHeight;
    const x = layout.barLeft + layout.barWidth;
    ctx.fillRect(x, y - 0.5, 5, 1);
    const value = hi > lo ? lo + f * (hi - lo) : lo;
    ctx.fillText(formatValue(value), x + 9, y);
  }
}
