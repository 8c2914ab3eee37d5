// The automatic colour range: the exporter's rule (src/color/color_range.hpp), number
// for number, so that a colormap chosen here gets the range imp would have written
// for it. Over the defined values of smooth vertices (NaN, infinities and the vertices
// a file marks as on a crease or singular are left out):
//   - lo and hi are the 2nd and 98th percentiles, so that a crease's few wild values
//     do not wash out the rest;
//   - values that agree to sameValue relative are one value v (lo or hi, whichever is
//     larger in magnitude): [-|v|, |v|] on a diverging map, [0, v] or [v, 0] on a
//     sequential one, [-1, 1] for v = 0, so float noise is one colour;
//   - otherwise a diverging map gets [-m, m], with m the 98th percentile of |value|
//     (at least max(|lo|, |hi|)), and a sequential one [lo, hi].
// With no defined values the range is [-1, 1].

import { isDiverging } from './colormaps.js';

export const sameValue = 1e-5;
const lowPercentile = 2;
const highPercentile = 98;

// The percentile (0..100) of ascending values, interpolating linearly between order
// statistics as numpy does (and as the exporter does, operation for operation).
export function percentileOfSorted(sorted, pct) {
  const n = sorted.length;
  const x = (Math.min(Math.max(pct, 0), 100) / 100) * (n - 1);
  const i = Math.floor(x);
  if (i + 1 >= n) return sorted[i];
  return sorted[i] + (x - i) * (sorted[i + 1] - sorted[i]);
}

// The finite values and their magnitudes, each sorted: all the rule needs, for any
// colormap. Sorting a mesh's values is the slow part, so a model keeps this. -0 reads
// as 0, as in the exporter.
export function sortedValues(values) {
  const finite = Float64Array.from(values).filter(Number.isFinite).map((v) => v + 0).sort();
  const magnitudes = finite.map(Math.abs).sort();
  return { finite, magnitudes };
}

// The automatic range of sortedValues(...) for the named colormap.
export function rangeOfSorted({ finite, magnitudes }, colormap) {
  if (finite.length === 0) return [-1, 1];
  const lo = percentileOfSorted(finite, lowPercentile);
  const hi = percentileOfSorted(finite, highPercentile);
  const larger = Math.max(Math.abs(lo), Math.abs(hi));
  if (hi - lo <= sameValue * larger) return oneValueRange(Math.abs(hi) >= Math.abs(lo) ? hi : lo, colormap);
  if (!isDiverging(colormap)) return [lo, hi];
  const m = Math.max(percentileOfSorted(magnitudes, highPercentile), larger);
  return [-m, m];
}

export function autoRange(values, colormap) {
  return rangeOfSorted(sortedValues(values), colormap);
}

function oneValueRange(v, colormap) {
  if (v === 0) return [-1, 1];
  if (isDiverging(colormap)) return [-Math.abs(v), Math.abs(v)];
  return v > 0 ? [0, v] : [v, 0];
}

// The range the viewer shows while the range is automatic: the file's own where the
// colormap is of the file colormap's kind (diverging or sequential), since the file's
// range is the exporter's for that kind (or the one its user chose); for the other
// kind, the rule over the defined curvature of the model's surfaces.
const sortedByModel = new WeakMap();

export function automaticRange(model, colormap) {
  const { extras } = model;
  if (extras.rangeFromFile && isDiverging(colormap) === isDiverging(extras.colormap)) return [...extras.range];
  let sorted = sortedByModel.get(model);
  if (!sorted) {
    sorted = sortedValues(definedCurvature(model.surfaces));
    sortedByModel.set(model, sorted);
  }
  return rangeOfSorted(sorted, colormap);
}

// The curvature of every vertex the file marks neither undefined nor on a crease or
// singular (_FEATURE): the exporter chooses its range over the smooth vertices alone.
export function* definedCurvature(surfaces) {
  for (const { curvature, undefinedMask, features } of surfaces) {
    for (let i = 0; i < curvature.count; i++) {
      if (!undefinedMask?.[i] && !(features?.getX(i) > 0)) yield curvature.getX(i);
    }
  }
}
