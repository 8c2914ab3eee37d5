// Live mode: the page that `imp view` opens (index.html?live) follows the preview's
// state, which the server pushes as server-sent events on /events whenever it changes:
//   { mesh: version of the last good mesh (0: none yet), stage: "coarse" | "full",
//     resolution: cells along the longest side (0: set by --cell), busy: what is being
//     done now ("" when idle), error: the script's diagnostics as printed ("" when none) }
// The mesh itself is fetched from /mesh.glb.

export const meshUrl = (version) => `/mesh.glb?v=${version}`;

// Calls onState with each state, and onLost when the connection drops (the browser
// reconnects by itself, and the next state follows).
export function followPreview({ onState, onLost }) {
  const source = new EventSource('/events');
  source.addEventListener('state', (event) => onState(JSON.parse(event.data)));
  source.addEventListener('error', () => onLost());
  return source;
}

// The line the panel shows for a state: "full mesh, resolution 128 (version 2)".
export function describeStage(state) {
  const lines = [];
  if (state.mesh > 0) {
    const detail = state.resolution > 0 ? `, resolution ${state.resolution}` : '';
    lines.push(`Live: ${state.stage} mesh${detail} (version ${state.mesh})`);
  } else {
    lines.push('Live: no mesh yet');
  }
  if (state.busy) lines.push(`${state.busy}\u2026`);
  return lines.join('\n');
}
