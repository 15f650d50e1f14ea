// The localisation window (thesis Figure 4.10): for the tool's and the object's localiser, the plugin (from the
// catalog), its configuration as a form generated from the plugin's JSON Schema, and the executor and terminator
// commands. Saving goes through PUT /localisation/<role>, which checks the schema and names each bad field.
import { call } from '../api.js';
import { el, say } from '../dom.js';

// A form for `schema` filled with `value`; read() gives the JSON back. Inputs carry data-field = "config/<pointer>".
function schemaForm(schema, value, pointer = '') {
  const type = Array.isArray(schema.type) ? schema.type[0] : schema.type;
  const field = `config${pointer}`;
  if (type === 'object' || schema.properties) {
    const members = Object.entries(schema.properties || {}).map(([key, sub]) => {
      const form = schemaForm(sub, value && typeof value === 'object' ? value[key] : undefined, `${pointer}/${key}`);
      return { key, form };
    });
    const node = el('fieldset', { 'data-field': field },
      ...members.map(({ key, form }) => el('label', { title: form.description || '' }, `${key} `, form.node,
        el('div', { class: 'field-error', 'data-error-for': `${field}/${key}` }))));
    return {
      node,
      read: () => {
        const out = {};
        for (const { key, form } of members) {
          const v = form.read();
          if (v !== undefined) out[key] = v;
        }
        return out;
      },
    };
  }
  const shown = value === undefined ? schema.default : value;
  if (schema.enum) {
    const node = el('select', { 'data-field': field },
      ...schema.enum.map((option) => el('option', { value: JSON.stringify(option), text: String(option) })));
    if (shown !== undefined) node.value = JSON.stringify(shown);
    return { node, read: () => JSON.parse(node.value) };
  }
  if (type === 'boolean') {
    const node = el('input', { type: 'checkbox', 'data-field': field, checked: Boolean(shown) });
    return { node, read: () => node.checked };
  }
  if (type === 'number' || type === 'integer') {
    const node = el('input', { type: 'text', 'data-field': field, value: shown === undefined ? '' : String(shown) });
    // Sent as typed: a value the schema refuses is the server's to name, not the form's to hide.
    return { node, read: () => (node.value.trim() === '' ? undefined : Number.isNaN(Number(node.value)) ? node.value : Number(node.value)) };
  }
  if (type === 'array') {
    const node = el('input', { type: 'text', 'data-field': field, value: Array.isArray(shown) ? JSON.stringify(shown) : '' });
    return { node, read: () => (node.value.trim() === '' ? undefined : JSON.parse(node.value)) };
  }
  const node = el('input', { type: 'text', 'data-field': field, value: shown === undefined ? '' : String(shown) });
  return { node, read: () => (node.value === '' && shown === undefined ? undefined : node.value) };
}

function roleEditor(role, current, plugins) {
  const choose = el('select', { id: `${role}-plugin` }, ...plugins.map((p) => el('option', { value: p.name, text: p.name })));
  choose.value = current.plugin_name;
  const executor = el('input', { type: 'text', id: `${role}-executor`, value: current.executor_cmd });
  const terminator = el('input', { type: 'text', id: `${role}-terminator`, value: current.terminator_cmd });
  const formHolder = el('div', { id: `${role}-config` });
  const message = el('div', { id: `${role}-message` });
  let form;
  const build = () => {
    const plugin = plugins.find((p) => p.name === choose.value);
    // Each plugin's own saved configuration for this role: switching to another plugin and back loses nothing.
    form = schemaForm(plugin.schema || {}, (current.configs || {})[choose.value]);
    formHolder.replaceChildren(el('p', { class: 'note', text: plugin.description }), form.node);
  };
  choose.addEventListener('change', build);
  build();
  const save = async () => {
    for (const node of formHolder.querySelectorAll('.invalid')) node.classList.remove('invalid');
    for (const node of formHolder.querySelectorAll('.field-error')) node.textContent = '';
    let config;
    try {
      config = form.read();
    } catch (e) {
      say(message, `not JSON: ${e.message}`, false);
      return;
    }
    try {
      const r = await call('PUT', `/localisation/${role}`, {
        plugin_name: choose.value, config, executor_cmd: executor.value, terminator_cmd: terminator.value,
      });
      current.configs = { ...(current.configs || {}), [choose.value]: config };
      say(message, `saved ${r.saved.join(', ')}; it applies ${r.applies}`);
    } catch (e) {
      say(message, `${e.field ? `${e.field}: ` : ''}${e.message}`, false);
      const violations = e.body && e.body.violations ? e.body.violations : [{ field: e.field, message: e.message }];
      for (const v of violations) {
        const input = formHolder.querySelector(`[data-field="${v.field}"]`);
        if (input) input.classList.add('invalid');
        const slot = formHolder.querySelector(`[data-error-for="${v.field}"]`);
        if (slot) slot.textContent = v.message;
      }
    }
  };
  return el('section', { id: `${role}-localiser` },
    el('h3', { text: `The ${role} localiser` }),
    el('label', {}, 'Plugin ', choose), formHolder,
    el('label', {}, 'Executor command (brings the outer system up) ', executor),
    el('label', {}, 'Terminator command (brings it down) ', terminator),
    el('button', { id: `${role}-save`, text: 'Save', onclick: save }), message);
}

export const localisationView = {
  async enter(app) {
    const described = await call('GET', '/localisation');
    app.panel.append(
      el('h2', { text: 'Localisation' }),
      el('p', { class: 'note', text: `Saved into ${described.config_file} and the plugins' files; graspd uses them when it next starts.` }),
      roleEditor('tool', described.roles.tool, described.plugins),
      roleEditor('object', described.roles.object, described.plugins));
  },
};
