// The colormaps a test holds the viewer's pixels to. The reference is the exporter's
// (the C++ colormaps, printed by colormap_samples.cpp), so that a mistake in the
// viewer's own colormaps.js cannot pass unnoticed; without that program (running the
// test by hand) the viewer's module stands in, and the test says so.

import { execFileSync } from 'node:child_process';
import { colormapNames, ramp, sampleSrgb } from '../../docs/viewer/colormaps.js';

// { name, ramp(map) -> 8-bit sRGB colours, at(map, t) -> sRGB in [0, 1] }
export function loadReference(program) {
  if (!program) {
    return {
      name: "the viewer's own colormaps.js (no exporter samples given)",
      ramp: (map) => ramp(map, 1024).map(to8bit),
      at: (map, t) => sampleSrgb(map, t),
    };
  }
  const samples = new Map();
  const lines = execFileSync(program, { encoding: 'utf8', maxBuffer: 64 << 20 }).trim().split('\n');
  for (const line of lines) {
    const [kind, map, ...numbers] = line.split(' ');
    if (kind !== 'map') continue;
    const [t, r, g, b] = numbers.map(Number);
    if (!samples.has(map)) samples.set(map, []);
    samples.get(map).push({ t, rgb: [r, g, b] });
  }
  for (const map of colormapNames) {
    if (!samples.has(map)) throw new Error(`${program} prints no samples of ${map}`);
    samples.get(map).sort((a, b) => a.t - b.t);
  }
  return {
    name: `the exporter's colormaps (${program})`,
    ramp: (map) => samples.get(map).map(({ rgb }) => to8bit(rgb)),
    // Linear interpolation between the nearest samples, 1/1024 apart.
    at: (map, t) => {
      const list = samples.get(map);
      const clamped = Math.min(1, Math.max(0, t));
      let i = list.findIndex((s) => s.t >= clamped);
      if (i <= 0) return list[Math.max(i, 0)].rgb;
      const a = list[i - 1];
      const b = list[i];
      const f = (clamped - a.t) / (b.t - a.t);
      return a.rgb.map((c, k) => c + f * (b.rgb[k] - c));
    },
  };
}

export const to8bit = (srgb) => srgb.map((c) => Math.round(255 * c));
