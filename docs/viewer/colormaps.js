// The colormaps imp colours curvature with. Each maps t in [0, 1] to an sRGB colour
// [r, g, b] with channels in [0, 1]. They are the exporter's colormaps (the C++ side,
// color/colormap.cpp) sample for sample, so recolouring a file here reproduces the
// colours it was written with; tests/viewer checks the two against each other.

export const colormapNames = ['jet', 'hsv', 'viridis', 'coolwarm', 'gray'];

const clamp01 = (x) => Math.min(1, Math.max(0, x));

// MATLAB's jet: dark blue, blue, cyan, yellow, red, dark red; each channel a trapezoid.
function jet(t) {
  const ramp = (x) => clamp01(1.5 - Math.abs(x));
  return [ramp(4 * t - 3), ramp(4 * t - 2), ramp(4 * t - 1)];
}

// Full saturation and value, hue from 0 (red) to 300 degrees (magenta): the whole circle
// would make both ends of the range red.
function hsv(t) {
  const h = 5 * t; // in sixths of the circle
  const x = 1 - Math.abs((h % 2) - 1);
  switch (Math.min(Math.floor(h), 4)) {
    case 0: return [1, x, 0];
    case 1: return [x, 1, 0];
    case 2: return [0, 1, x];
    case 3: return [0, x, 1];
    default: return [x, 0, 1];
  }
}

// matplotlib's viridis (van der Walt and Smith; CC0), its 256-entry table sampled at
// t = k / 32.
const viridisTable = [
  [0.267004, 0.004874, 0.329415], [0.276987, 0.050151, 0.375542],
  [0.282302, 0.094624, 0.417024], [0.282902, 0.135449, 0.453035],
  [0.278919, 0.174879, 0.482972], [0.270788, 0.213324, 0.506643],
  [0.259266, 0.250672, 0.524378], [0.245374, 0.286704, 0.536971],
  [0.230223, 0.321297, 0.545488], [0.214836, 0.354470, 0.551027],
  [0.199995, 0.386377, 0.554533], [0.186132, 0.417256, 0.556682],
  [0.173302, 0.447386, 0.557850], [0.161265, 0.477036, 0.558125],
  [0.149668, 0.506440, 0.557329], [0.138415, 0.535767, 0.555090],
  [0.128148, 0.565107, 0.550893], [0.120875, 0.594465, 0.544158],
  [0.120325, 0.623765, 0.534308], [0.130961, 0.652859, 0.520817],
  [0.155378, 0.681539, 0.503240], [0.192974, 0.709556, 0.481231],
  [0.241467, 0.736626, 0.454543], [0.298636, 0.762445, 0.423019],
  [0.362859, 0.786695, 0.386589], [0.432985, 0.809056, 0.345271],
  [0.508094, 0.829231, 0.299221], [0.587266, 0.846982, 0.248871],
  [0.669358, 0.862217, 0.195444], [0.752867, 0.875089, 0.142650],
  [0.835913, 0.886110, 0.102462], [0.916550, 0.896130, 0.100822],
  [0.993248, 0.906157, 0.143936],
];

// Moreland's cool-warm diverging map ("Diverging Color Maps for Scientific
// Visualization", 2009): his published 33-sample table, in 8-bit sRGB.
const coolwarmTable = [
  [59, 76, 192], [68, 90, 204], [77, 104, 215], [87, 117, 225],
  [98, 130, 234], [108, 142, 241], [119, 154, 247], [130, 165, 251],
  [141, 176, 254], [152, 185, 255], [163, 194, 255], [174, 201, 253],
  [184, 208, 249], [194, 213, 244], [204, 217, 238], [213, 219, 230],
  [221, 221, 221], [229, 216, 209], [236, 211, 197], [241, 204, 185],
  [245, 196, 173], [247, 187, 160], [247, 177, 148], [247, 166, 135],
  [244, 154, 123], [241, 141, 111], [236, 127, 99], [229, 112, 88],
  [222, 96, 77], [213, 80, 66], [203, 62, 56], [192, 40, 47],
  [180, 4, 38],
].map((c) => c.map((v) => v / 255));

// Linear interpolation (in sRGB, as the tables' authors did) between the neighbouring
// samples of a 33-entry table.
function fromTable(table, t) {
  const x = t * 32;
  const k = Math.min(Math.floor(x), 31);
  const f = x - k;
  const a = table[k];
  const b = table[k + 1];
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])];
}

const maps = {
  jet,
  hsv,
  viridis: (t) => fromTable(viridisTable, t),
  coolwarm: (t) => fromTable(coolwarmTable, t),
  gray: (t) => [t, t, t],
};

export function isColormap(name) {
  return Object.hasOwn(maps, name);
}

// Whether the map is diverging (coolwarm): its middle stands for zero and its two ends
// for the two signs. The others are sequential: low to high.
export function isDiverging(name) {
  return name === 'coolwarm';
}

// t clamped to [0, 1]; NaN reads as 0.
function clampPosition(t) {
  return t >= 0 ? Math.min(t, 1) : 0;
}

// The sRGB colour of t in the named map.
export function sampleSrgb(name, t) {
  const map = maps[name];
  if (!map) throw new Error(`unknown colormap "${name}" (known: ${colormapNames.join(', ')})`);
  return map(clampPosition(t));
}

// Where a value falls in the range [lo, hi], clamped to [0, 1].
export function normalizedValue(value, lo, hi) {
  return clampPosition((value - lo) / (hi - lo));
}

// n evenly spaced samples of a map, in sRGB: what a test compares pixels with.
export function ramp(name, n) {
  return Array.from({ length: n }, (_, i) => sampleSrgb(name, i / (n - 1)));
}

// The sRGB transfer function, inverted: an sRGB component in [0, 1] -> linear light.
export function srgbToLinear(c) {
  c = Math.min(1, Math.max(0, c));
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}
