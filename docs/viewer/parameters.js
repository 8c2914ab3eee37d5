// The live preview's parameter panel: one input for each `param` of the script, from
// the list imp view sends with its state (as `imp params --json` prints it). Changing
// one posts the page's settings to /parameters, and imp view meshes the script again
// with them, as with `-D NAME=VALUE` on its command line.

// A value as imp source: what a -D setting takes.
export function impText(value) {
  if (typeof value === 'string') return `"${value.replace(/\\/g, '\\\\').replace(/"/g, '\\"')}"`;
  if (Array.isArray(value)) return `[${value.map(impText).join(', ')}]`;
  return String(value);
}

// What a change of the input means, as imp source. Numbers and vectors are typed as
// imp source already; strings are quoted, so that `sphere` stays text.
export function settingFromInput(parameter, input) {
  if (parameter.choices) return impText(parameter.choices[Number(input.value)]);
  if (parameter.type === 'bool') return input.checked ? 'true' : 'false';
  if (parameter.type === 'string') return impText(input.value);
  return input.value.trim();
}

// Changes when the inputs must be built anew: other names, types, ranges or choices.
export function layoutKey(parameters) {
  return JSON.stringify(parameters.map((p) => [p.name, p.type, p.min, p.max, p.choices, p.description]));
}

function inputFor(parameter) {
  if (parameter.choices) {
    const select = document.createElement('select');
    parameter.choices.forEach((choice, i) => select.add(new Option(typeof choice === 'string' ? choice : impText(choice), String(i))));
    return select;
  }
  const input = document.createElement('input');
  if (parameter.type === 'bool') {
    input.type = 'checkbox';
  } else if (parameter.type === 'number') {
    input.type = 'number';
    input.step = 'any';
    if (parameter.min !== undefined) input.min = String(parameter.min);
    if (parameter.max !== undefined) input.max = String(parameter.max);
  } else {
    input.type = 'text';
    input.spellcheck = false;
  }
  return input;
}

function showValue(parameter, input) {
  if (parameter.choices) {
    const at = parameter.choices.findIndex((c) => impText(c) === parameter.text);
    if (at >= 0) input.value = String(at);
  } else if (parameter.type === 'bool') {
    input.checked = parameter.value === true;
  } else if (parameter.type === 'string') {
    input.value = parameter.value;
  } else if (parameter.type === 'number') {
    input.value = parameter.value === null ? '' : String(parameter.value);
  } else {
    input.value = parameter.text;
  }
}

export class ParameterPanel {
  // `fieldset` holds the inputs; `post(settings)` sends NAME: imp text for each setting.
  constructor(fieldset, post) {
    this.fieldset = fieldset;
    this.post = post;
    this.settings = {};
    this.key = null;
    this.inputs = new Map();
  }

  show(parameters) {
    this.fieldset.hidden = parameters.length === 0;
    const key = layoutKey(parameters);
    if (key !== this.key) this.build(parameters, key);
    for (const p of parameters) {
      const input = this.inputs.get(p.name);
      // What the user is typing, or has set (a setting that still applies), stays.
      if (input && document.activeElement !== input && !(p.name in this.settings)) showValue(p, input);
    }
  }

  build(parameters, key) {
    this.key = key;
    this.inputs.clear();
    const list = this.fieldset.querySelector('.parameter-list');
    list.replaceChildren();
    for (const p of parameters) {
      const row = document.createElement('label');
      row.className = 'row parameter';
      row.dataset.parameter = p.name;
      const name = document.createElement('span');
      name.textContent = p.name;
      if (p.description) row.title = p.description;
      const input = inputFor(p);
      input.name = p.name;
      input.addEventListener('change', () => {
        this.settings[p.name] = settingFromInput(p, input);
        this.post({ ...this.settings });
      });
      row.append(name, input);
      list.append(row);
      if (p.description) {
        const hint = document.createElement('small');
        hint.className = 'parameter-hint';
        hint.textContent = p.description;
        list.append(hint);
      }
      this.inputs.set(p.name, input);
      showValue(p, input);
    }
  }

  // Back to the script's defaults (or the command line's -D).
  reset(parameters) {
    this.settings = {};
    this.key = null;
    this.post({});
    this.show(parameters);
  }
}

export function postSettings(settings) {
  return fetch('/parameters', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(settings),
  });
}
