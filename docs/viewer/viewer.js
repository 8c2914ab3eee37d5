// The imp viewer: shows one .glb at a time, recolours its surfaces from per-vertex
// curvature with the chosen colormap and range, and reads the curvature under the mouse.
//
// The page tells scripts what it is doing through attributes on <body>:
//   data-state = starting | empty | loading | ready | error
//   data-frame = how many frames have been drawn (it grows after every redraw)
// and in live mode (?live, the page `imp view` opens):
//   data-live-mesh  = the version of the preview's mesh on show
//   data-live-error = true while the script's last run failed
//   data-camera     = the camera's position, x,y,z

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { colormapNames } from './colormaps.js';
import { shadeCreasesSharp } from './creases.js';
import { drawLegend, formatValue } from './legend.js';
import { frameModel } from './framing.js';
import { describeStage, followPreview, meshUrl } from './live.js';
import { ParameterPanel, postSettings } from './parameters.js';
import { featureAttribute, fetchGlb, parseGlb } from './loader.js';
import { readOptions } from './options.js';
import { curvatureUnderPointer } from './pick.js';
import { automaticRange } from './range.js';
import { recolourSurface } from './recolour.js';

const ui = Object.fromEntries(
  ['file', 'colouring', 'colormap', 'range-auto', 'range-lo', 'range-hi', 'unlit', 'status', 'file-info',
    'stage', 'view', 'legend', 'readout', 'live', 'live-error'].map((id) => [id, document.getElementById(id)]),
);

const options = readOptions(window.location.search);

const state = {
  model: null,          // what loader.parseGlb returned
  colormap: 'jet',
  autoRange: true,
  range: [0, 1],
  unlit: options.unlit,
  frame: 0,
};

// --- Rendering --------------------------------------------------------------------

const renderer = new THREE.WebGLRenderer({ canvas: ui.view, antialias: true, preserveDrawingBuffer: true });
renderer.outputColorSpace = THREE.SRGBColorSpace;
renderer.setPixelRatio(window.devicePixelRatio || 1);

const scene = new THREE.Scene();
scene.background = new THREE.Color(getComputedStyle(document.documentElement).getPropertyValue('--background').trim() || '#1c1e22');

const camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
scene.add(camera);
scene.add(new THREE.HemisphereLight(0xffffff, 0x3a3a44, 1.6));
// A light that moves with the camera keeps the side facing the viewer lit.
const headlight = new THREE.DirectionalLight(0xffffff, 1.6);
headlight.position.set(0.25, 0.5, 1);
camera.add(headlight);

const controls = new OrbitControls(camera, ui.view);
controls.addEventListener('change', render);

function render() {
  renderer.render(scene, camera);
  if (options.live) document.body.dataset.camera = camera.position.toArray().map((v) => v.toFixed(4)).join(',');
  state.frame += 1;
  document.body.dataset.frame = String(state.frame);
}

function resize() {
  const { clientWidth: width, clientHeight: height } = ui.stage;
  if (width === 0 || height === 0) return;
  renderer.setSize(width, height, false);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
  render();
}
new ResizeObserver(resize).observe(ui.stage);

function frame(root) {
  const target = frameModel(root, camera);
  if (!target) return;
  controls.target.copy(target);
  controls.update();
}

// --- Status -----------------------------------------------------------------------

function setState(name, message) {
  document.body.dataset.state = name;
  ui.status.textContent = message;
}

function showError(err) {
  console.error(err);
  setState('error', err instanceof Error ? err.message : String(err));
}

// --- Opening files ----------------------------------------------------------------

// Opening is asynchronous; only the latest request may show its model or its error.
let latestOpen = 0;

async function open(name, readBuffer, how = {}) {
  const request = ++latestOpen;
  setState('loading', `Opening ${name}\u2026`);
  try {
    const model = await parseGlb(await readBuffer(), name);
    if (request === latestOpen) show(model, how);
  } catch (err) {
    if (request === latestOpen) showError(err);
  }
}

const openFile = (file) => open(file.name, () => file.arrayBuffer());
const openUrl = (url) => open(url.split('/').pop() || url, () => fetchGlb(url));

// Holds the model. glTF files are y-up like the view (imp's own stand upright through
// their root node); `up=z` turns a file whose parts are z-up and not turned in the file.
const holder = new THREE.Group();
scene.add(holder);

// `how.keep`: a new version of the model on show (live mode), which keeps the camera and
// the colouring chosen in the panel.
function show(model, how = {}) {
  const keep = how.keep && state.model !== null;
  if (state.model) disposeModel(state.model);
  state.model = model;
  for (const mesh of model.meshes) shadeCreasesSharp(mesh, featureAttribute);
  for (const surface of model.surfaces) surface.litMaterial = surface.mesh.material;
  holder.rotation.x = options.up === 'z' ? -Math.PI / 2 : 0;
  holder.add(model.root);
  holder.updateMatrixWorld(true);
  document.body.dataset.hasModel = 'true';

  const canColour = model.surfaces.length > 0 && model.extras.kind !== 'none';
  ui.colouring.disabled = !canColour;
  if (keep) {
    if (state.autoRange) state.range = automaticRange(model, state.colormap);
  } else {
    state.colormap = options.colormap ?? model.extras.colormap;
    state.autoRange = options.range === null;
    state.range = options.range ?? automaticRange(model, state.colormap);
  }
  ui.colormap.value = state.colormap;
  ui['range-auto'].checked = state.autoRange;
  showRange();

  applyMaterials();
  if (canColour) recolourAll();
  else ui.legend.hidden = true;
  if (!keep) frame(holder);

  const notes = [...model.extras.notes];
  if (!canColour) notes.push('no per-vertex curvature: showing the file\'s own colours');
  ui['file-info'].textContent = [
    `${model.triangleCount.toLocaleString('en')} triangles`,
    model.extras.kindLabel,
    model.extent ? `data ${formatValue(model.extent[0])} \u2026 ${formatValue(model.extent[1])}` : null,
    ...notes,
  ].filter(Boolean).join('\n');

  render();
  setState('ready', `Showing ${model.name}`);
  how.shown?.();
}

function disposeModel(model) {
  holder.remove(model.root);
  model.root.traverse((object) => {
    object.geometry?.dispose();
    for (const material of [object.material].flat()) material?.dispose();
  });
  for (const surface of model.surfaces) {
    for (const material of [surface.litMaterial, surface.flatMaterial].flat()) material?.dispose();
  }
}

// --- Colouring --------------------------------------------------------------------

function recolourAll() {
  const model = state.model;
  if (!model) return;
  for (const surface of model.surfaces) recolourSurface(surface, state.colormap, state.range);
  ui.legend.hidden = false;
  drawLegend(ui.legend, { title: model.extras.kindLabel, colormap: state.colormap, range: state.range });
}

// Flat mode swaps each surface's material for an unlit one with the same vertex colours,
// so a pixel shows exactly its colormap colour.
function applyMaterials() {
  for (const surface of state.model?.surfaces ?? []) {
    if (state.unlit) {
      surface.flatMaterial ??= flatCopy(surface.litMaterial);
      surface.mesh.material = surface.flatMaterial;
    } else {
      surface.mesh.material = surface.litMaterial;
    }
  }
}

function flatCopy(material) {
  const source = [material].flat()[0];
  return new THREE.MeshBasicMaterial({ vertexColors: true, side: source?.side ?? THREE.FrontSide });
}

function showRange() {
  const [lo, hi] = state.range;
  // Six digits are plenty to read and to edit from; the file's own range stays exact.
  ui['range-lo'].value = String(Number(lo.toPrecision(6)));
  ui['range-hi'].value = String(Number(hi.toPrecision(6)));
  ui['range-lo'].disabled = ui['range-hi'].disabled = state.autoRange;
  ui['range-lo'].removeAttribute('aria-invalid');
  ui['range-hi'].removeAttribute('aria-invalid');
}

for (const name of colormapNames) ui.colormap.add(new Option(name, name));

ui.colormap.addEventListener('change', () => {
  state.colormap = ui.colormap.value;
  if (state.autoRange && state.model) {
    state.range = automaticRange(state.model, state.colormap);
    showRange();
  }
  recolourAll();
  render();
});

ui['range-auto'].addEventListener('change', () => {
  state.autoRange = ui['range-auto'].checked;
  if (state.autoRange && state.model) state.range = automaticRange(state.model, state.colormap);
  showRange();
  recolourAll();
  render();
});

for (const input of [ui['range-lo'], ui['range-hi']]) {
  input.addEventListener('input', () => {
    const lo = ui['range-lo'].valueAsNumber;
    const hi = ui['range-hi'].valueAsNumber;
    const valid = Number.isFinite(lo) && Number.isFinite(hi) && lo < hi;
    for (const field of [ui['range-lo'], ui['range-hi']]) field.setAttribute('aria-invalid', String(!valid));
    if (!valid) {
      ui.status.textContent = 'The range needs two numbers, low below high.';
      return;
    }
    state.range = [lo, hi];
    recolourAll();
    render();
    if (state.model) ui.status.textContent = `Showing ${state.model.name}`;
  });
}

ui.unlit.checked = state.unlit;
ui.unlit.addEventListener('change', () => {
  state.unlit = ui.unlit.checked;
  applyMaterials();
  render();
});

// --- Curvature under the mouse ----------------------------------------------------

let pendingPointer = null;

ui.view.addEventListener('pointermove', (event) => {
  const needsFrame = pendingPointer === null;
  pendingPointer = event;
  if (needsFrame) requestAnimationFrame(updateReadout);
});
ui.view.addEventListener('pointerleave', () => {
  ui.readout.hidden = true;
});

function updateReadout() {
  const event = pendingPointer;
  pendingPointer = null;
  const model = state.model;
  if (!event || !model || model.surfaces.length === 0) return;
  const rect = ui.view.getBoundingClientRect();
  const pointer = new THREE.Vector2(
    ((event.clientX - rect.left) / rect.width) * 2 - 1,
    -((event.clientY - rect.top) / rect.height) * 2 + 1,
  );
  const hit = curvatureUnderPointer(pointer, camera, model.surfaces, model.meshes);
  if (!hit) {
    ui.readout.hidden = true;
    delete ui.readout.dataset.value;
    delete ui.readout.dataset.point;
    return;
  }
  const { x, y, z } = hit.local; // the part's own coordinates: for imp's files, the script's
  const value = Number.isFinite(hit.value) ? hit.value.toPrecision(5) : 'undefined';
  const where = hit.feature ? ` (${hit.feature})` : '';
  ui.readout.textContent = `${model.extras.kindLabel} ${value}${where}  at (${x.toFixed(3)}, ${y.toFixed(3)}, ${z.toFixed(3)})`;
  ui.readout.dataset.value = String(hit.value);
  ui.readout.dataset.point = JSON.stringify([x, y, z]);
  ui.readout.hidden = false;
}

// --- File picker and drag and drop ------------------------------------------------

ui.file.addEventListener('change', () => {
  const file = ui.file.files?.[0];
  if (file) openFile(file);
  ui.file.value = '';
});

window.addEventListener('dragover', (event) => {
  event.preventDefault();
  ui.stage.classList.add('dragging');
});
window.addEventListener('dragleave', (event) => {
  if (event.relatedTarget === null) ui.stage.classList.remove('dragging');
});
window.addEventListener('drop', (event) => {
  event.preventDefault();
  ui.stage.classList.remove('dragging');
  const file = event.dataTransfer?.files?.[0];
  if (file) openFile(file);
  else showError(new Error('Drop a .glb file to open it.'));
});

window.addEventListener('unhandledrejection', (event) => showError(event.reason));

// --- Live mode --------------------------------------------------------------------

let liveRequested = 0;
let liveParameters = [];
// Posts go one at a time, so that imp view takes the settings in the order they were made.
let posting = Promise.resolve();
const parameterPanel = new ParameterPanel(document.getElementById('parameters'), (settings) => {
  posting = posting.then(async () => {
    const res = await postSettings(settings);
    if (!res.ok) showError(new Error(`imp view refused the settings: ${await res.text()}`));
  }).catch(showError);
});
document.getElementById('parameters-reset').addEventListener('click', () => parameterPanel.reset(liveParameters));

function followLive(preview) {
  liveParameters = preview.parameters;
  parameterPanel.show(preview.parameters);
  ui.live.hidden = false;
  ui.live.textContent = describeStage(preview);
  ui['live-error'].textContent = preview.error;
  ui['live-error'].hidden = !preview.error;
  document.body.dataset.liveError = String(Boolean(preview.error));
  if (preview.mesh < liveRequested) liveRequested = 0; // imp view started again: its versions start again
  if (preview.mesh > liveRequested) {
    const version = preview.mesh;
    liveRequested = version;
    const shown = () => { document.body.dataset.liveMesh = String(version); };
    open(`the ${preview.stage} mesh`, () => fetchGlb(meshUrl(version)), { keep: true, shown });
  } else if (preview.mesh === 0 && !preview.error) {
    setState('loading', 'Meshing the script\u2026');
  }
}

function startLive() {
  setState('loading', 'Connecting to imp view\u2026');
  followPreview({
    onState: followLive,
    onLost: () => { ui.live.textContent = 'Live: connection lost; is imp view still running?'; },
  });
}

// --- Start ------------------------------------------------------------------------

resize();
if (options.problems.length > 0) {
  showError(new Error(`Bad page options: ${options.problems.join('; ')}.`));
} else if (options.live) {
  startLive();
} else if (options.src) {
  openUrl(options.src);
} else {
  setState('empty', 'Open a .glb file exported by imp.');
}
