// The GUI's shell: the tabs, the shared 3-D view, the event stream and the handler tool's indicator. graspd serves it
// with every window; `grasp view` (no daemon) only with the dataset viewer.
import { call, subscribe } from './api.js';
import { EVENT } from './events.js';
import { Viewer3D } from './viewer3d.js';
import { teachView } from './views/teach.js';
import { datasetView } from './views/dataset.js';
import { feederView } from './views/feeder.js';
import { selectView } from './views/select.js';
import { localisationView } from './views/localisation.js';
import { firmwareView } from './views/firmware.js';

const views = {
  teach: teachView, dataset: datasetView, feeder: feederView, select: selectView,
  localisation: localisationView, firmware: firmwareView,
};

// The handler tool's LED in each state (docs/protocol/handler-tool.md §7).
const LED = {
  'waiting server': ['#e3c400', 'blink-slow'], running: ['#ffffff', ''], 'active gripper': ['#00d0d0', ''],
  saving: ['#2f6bff', 'blink-slow'], success: ['#1fbf3f', ''], cancelling: ['#1fbf3f', 'blink-fast'],
  error: ['#e5231b', 'blink-slow'], 'host lost': ['#d000d0', 'blink-fast'],
};

const MAX_LOG = 500;

class App {
  constructor() {
    this.viewer = new Viewer3D(document.getElementById('viewport'));
    this.panel = document.getElementById('panel');
    this.log = []; // {level, message, time}
    this.grasps = [];
    this.listeners = new Set();
    window.grasp = this; // for the browser tests and the frame-rate benchmark
  }

  async start() {
    this.status = await call('GET', '/status');
    this.scene = await call('GET', '/scene');
    this.daemon = this.status.mode !== 'view';
    for (const button of document.querySelectorAll('#tabs button')) {
      const name = button.dataset.view;
      button.hidden = !this.daemon && name !== 'dataset';
      button.addEventListener('click', () => this.show(name));
    }
    document.getElementById('tool-indicator').hidden = !this.daemon;
    await this.viewer.setObjectModel(this.scene.object_model).catch((e) => this.problem(`object model: ${e.message}`));
    this.viewer.frameAll();
    if (this.daemon) {
      this.grasps = (await call('GET', '/grasps')).grasps;
      this.initialGrasps = this.grasps.length; // what was taught before this page subscribed
      this.showTool(this.status.tool);
      subscribe((event) => this.onEvent(event), (state) => this.emit('stream', state));
      setInterval(() => this.refreshStatus(), 2000);
    }
    const wanted = new URLSearchParams(location.search).get('view');
    await this.show(views[wanted] && (this.daemon || wanted === 'dataset') ? wanted : this.daemon ? 'teach' : 'dataset');
    document.body.dataset.ready = 'true';
  }

  async show(name) {
    if (this.current) this.current.leave?.(this);
    this.viewer.clearCandidates();
    this.viewer.setObjectPose(null);
    this.listeners.clear();
    for (const button of document.querySelectorAll('#tabs button')) {
      button.classList.toggle('active', button.dataset.view === name);
    }
    this.panel.replaceChildren();
    this.current = views[name];
    this.currentName = name;
    await this.current.enter(this);
  }

  // Views hear 'event', 'grasps', 'status' and 'stream' while they are shown.
  on(listener) { this.listeners.add(listener); }
  emit(kind, data) { for (const listener of this.listeners) listener(kind, data); }

  onEvent(event) {
    if (event.event === EVENT.log) {
      this.log.push({ level: event.level || 'info', message: event.message, time: event.time });
      if (this.log.length > MAX_LOG) this.log.shift();
    }
    if (event.event === EVENT.grasp_taught) {
      // The stream's backlog repeats grasps GET /grasps already gave.
      if (this.grasps.some((g) => g.sequence === event.sequence)) return this.emit('event', event);
      this.grasps.push(event);
      this.emit('grasps', this.grasps);
    } else if (event.event === EVENT.grasp_removed || event.event === EVENT.resumed) {
      call('GET', '/grasps').then((r) => { this.grasps = r.grasps; this.emit('grasps', this.grasps); });
    } else if (event.event === EVENT.tool_state) {
      this.showTool({ connected: true, state: event.state });
    } else if (event.event === EVENT.tool_lost) {
      this.showTool({ connected: false });
    }
    this.emit('event', event);
  }

  async refreshStatus() {
    try {
      this.status = await call('GET', '/status');
      this.showTool(this.status.tool);
      this.emit('status', this.status);
      document.getElementById('problem').hidden = true;
    } catch (e) {
      this.problem(`graspd does not answer: ${e.message}`);
    }
  }

  showTool(tool) {
    const led = document.getElementById('tool-led');
    const label = document.getElementById('tool-state');
    const state = tool && tool.connected ? tool.state || 'connected' : '';
    const [colour, blink] = LED[state] || ['#333333', ''];
    led.style.background = colour;
    led.className = `led ${blink}`;
    label.textContent = state ? `tool: ${state}` : 'tool: not connected';
    led.dataset.state = state;
  }

  problem(text) {
    const footer = document.getElementById('problem');
    footer.textContent = text;
    footer.hidden = false;
  }
}

new App().start().catch((e) => {
  document.getElementById('problem').textContent = `the GUI could not start: ${e.message}`;
  document.getElementById('problem').hidden = false;
  document.body.dataset.ready = 'failed';
});
