// Options from the page's query string, so that a link can open a file in a given state:
//   ?src=URL           the .glb to open
//   &colormap=NAME     start with this colormap instead of the file's
//   &range=LO,HI       start with a fixed range instead of the file's
//   &unlit=1           flat colours (no lighting): pixels show the colormap exactly
//   &up=z|y            which model axis points up (default: y, glTF's; z turns a file
//                      whose z-up parts are not turned upright in the file itself)
//   &live              follow `imp view`'s preview (its /events and /mesh.glb)
// Malformed values are reported, not guessed at.

import { colormapNames, isColormap } from './colormaps.js';

export function readOptions(search) {
  const params = new URLSearchParams(search);
  const options = { src: null, colormap: null, range: null, unlit: false, up: null, live: false, problems: [] };

  const src = params.get('src');
  if (src) options.src = src;

  const colormap = params.get('colormap');
  if (colormap !== null) {
    if (isColormap(colormap)) options.colormap = colormap;
    else options.problems.push(`unknown colormap "${colormap}" (known: ${colormapNames.join(', ')})`);
  }

  const range = params.get('range');
  if (range !== null) {
    const parts = range.split(',').map((s) => Number(s.trim()));
    if (parts.length === 2 && parts.every(Number.isFinite) && parts[0] < parts[1]) options.range = parts;
    else options.problems.push(`range must be "lo,hi" with lo < hi, not "${range}"`);
  }

  const unlit = params.get('unlit');
  if (unlit !== null) {
    if (['1', 'true', 'yes', ''].includes(unlit)) options.unlit = true;
    else if (['0', 'false', 'no'].includes(unlit)) options.unlit = false;
    else options.problems.push(`unlit must be 1 or 0, not "${unlit}"`);
  }

  const up = params.get('up');
  if (up !== null) {
    if (up === 'y' || up === 'z') options.up = up;
    else options.problems.push(`up must be y or z, not "${up}"`);
  }
  options.live = params.has('live');
  return options;
}
