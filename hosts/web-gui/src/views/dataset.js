// The dataset viewer: any dataset with the object's model and the gripper at each candidate, coloured by method,
// quality, cost in the last selection or evaluation outcome, filtered, and every field of a clicked candidate.
import { call } from '../api.js';
import { taughtCandidates } from '../candidates.js';
import { colour, valueOf } from '../colours.js';
import { el, fieldsTable } from '../dom.js';
import { UrdfGripper } from '../urdf_gripper.js';

const TAUGHT = '(taught in this session)';
// Beyond this many, candidates are drawn as frames (Viewer3D's level of detail) unless asked otherwise: fewer on a
// software rasteriser, where every gripper's pixels cost (docs/gui.md has the frame rates).
const grippersUpTo = (viewer) => (viewer.software ? 300 : 2000);

async function datasetsOf(app) {
  const names = (await call('GET', '/datasets')).datasets.map((d) => d.name);
  return app.daemon ? [TAUGHT, ...names] : names;
}

async function candidatesOf(app, name) {
  if (name === TAUGHT) return taughtCandidates((await call('GET', '/grasps')).grasps);
  return (await call('GET', `/datasets/${encodeURIComponent(name)}`)).candidates;
}

export const datasetView = {
  async enter(app) {
    const choose = el('select', { id: 'dataset-name' });
    const colourBy = el('select', { id: 'colour-by' },
      ...['method', 'quality', 'cost', 'evaluation'].map((m) => el('option', { value: m, text: m })));
    const methods = el('div', { id: 'method-filter' });
    const low = el('input', { type: 'number', id: 'value-min', step: 'any', placeholder: 'min' });
    const high = el('input', { type: 'number', id: 'value-max', step: 'any', placeholder: 'max' });
    const idFilter = el('input', { type: 'text', id: 'id-filter', placeholder: 'id contains…' });
    const allGrippers = el('input', { type: 'checkbox', id: 'all-grippers' });
    const count = el('p', { id: 'dataset-count' });
    const details = el('div', { id: 'candidate-details' });
    const legend = el('div', { class: 'legend', id: 'legend' });
    app.viewer.container.append(legend);
    this.legend = legend;
    app.panel.append(
      el('h2', { text: 'Dataset viewer' }),
      el('label', {}, 'Dataset ', choose),
      el('label', {}, 'Colour by ', colourBy),
      el('h3', { text: 'Filters' }), methods,
      el('label', {}, 'Colour value between ', low, high),
      el('label', {}, idFilter),
      el('label', { title: `above ${grippersUpTo(app.viewer)} candidates each is drawn as its approach and closing axis` },
        allGrippers, ' a gripper at every candidate, however many'),
      count, el('h3', { text: 'Candidate' }), details,
      el('p', { class: 'note', text: 'Click a gripper to see its fields. Drag to orbit, scroll to zoom.' }),
    );
    let all = [];
    let shown = [];
    const draw = () => {
      const mode = colourBy.value;
      const allowed = new Set([...methods.querySelectorAll('input:checked')].map((i) => Number(i.value)));
      const min = low.value === '' ? -Infinity : Number(low.value);
      const max = high.value === '' ? Infinity : Number(high.value);
      shown = all.filter((c) => {
        if (!allowed.has(c.method) || (idFilter.value && !String(c.id).includes(idFilter.value))) return false;
        if (mode === 'method' || (min === -Infinity && max === Infinity)) return true;
        const v = valueOf(c, mode, app.costs);
        return v !== undefined && v >= min && v <= max;
      });
      const { colours, legend: text } = colour(shown, mode, app.costs);
      // ?render=naive: a mesh per part and candidate, the reference of the frame-rate benchmark (bench/viewer_fps.mjs).
      const naive = new URLSearchParams(location.search).get('render') === 'naive';
      const detail = allGrippers.checked || naive || shown.length <= grippersUpTo(app.viewer) ? 'grippers' : 'frames';
      app.viewer.setCandidates(shown, colours, { scene: app.scene, naive, detail });
      legend.textContent = detail === 'frames' ? `${text}; drawn as approaches (more than ${grippersUpTo(app.viewer)})` : text;
      count.textContent = `${shown.length} of ${all.length} candidates shown`;
      count.dataset.shown = String(shown.length);
    };
    let latest = 0;
    const load = async () => {
      const asked = ++latest;
      const loaded = await candidatesOf(app, choose.value);
      if (asked !== latest) return; // another dataset was chosen meanwhile
      all = loaded;
      const types = [...new Set(all.map((c) => c.method))].sort((a, b) => a - b);
      methods.replaceChildren(...types.map((t) => el('label', {},
        el('input', { type: 'checkbox', value: String(t), checked: true, onchange: draw }), ` method type ${t}`)));
      details.replaceChildren();
      draw();
      app.viewer.frameAll();
    };
    // The picked candidate also gets the gripper's own URDF, when the scene has one.
    const urdf = app.scene.gripper_urdf ? await UrdfGripper.load(app.scene.gripper_urdf, app.scene.dof_joints) : null;
    app.viewer.onPick = (index) => {
      const fields = { ...shown[index] };
      if (urdf) {
        fields.urdf_joints = urdf.place(shown[index]);
        app.viewer.objectFrame.add(urdf.robot);
      }
      details.replaceChildren(fieldsTable(fields));
      details.dataset.id = shown[index].id;
    };
    this.urdf = urdf;
    for (const input of [colourBy, low, high, idFilter, allGrippers]) input.addEventListener('change', draw);
    choose.addEventListener('change', load);
    const names = await datasetsOf(app);
    choose.replaceChildren(...names.map((n) => el('option', { value: n, text: n })));
    const wanted = new URLSearchParams(location.search).get('dataset');
    if (wanted && names.includes(wanted)) choose.value = wanted;
    else if (names.length > 1 && app.daemon && app.grasps.length === 0) choose.value = names[1];
    if (names.length > 0) await load();
  },
  leave(app) {
    this.legend.remove();
    if (this.urdf) app.viewer.objectFrame.remove(this.urdf.robot);
    app.viewer.onPick = () => {};
  },
};
