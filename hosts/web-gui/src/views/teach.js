// The main window (thesis Figure 4.9): the object, a frame per grasp as the operator teaches it, the log, and the
// session's buttons. Everything it shows comes from GET /grasps, /status and the event stream.
import { call } from '../api.js';
import { taughtCandidates } from '../candidates.js';
import { colour } from '../colours.js';
import { el, say } from '../dom.js';
import { EVENT } from '../events.js';

export const teachView = {
  async enter(app) {
    const summary = el('p', { id: 'session-summary' });
    const message = el('div', { id: 'session-message' });
    const log = el('div', { class: 'log', id: 'log' });
    const action = (label, id, run) => el('button', { id, text: label, onclick: () => run().catch((e) => say(message, e.message, false)) });
    app.panel.append(
      el('h2', { text: 'Mimic-grasping session' }),
      summary,
      el('div', {},
        action('Start', 'session-start', async () => { await call('POST', '/session/start'); await app.refreshStatus(); }),
        action('Stop', 'session-stop', async () => { await call('POST', '/session/stop'); await app.refreshStatus(); }),
        action('Export dataset', 'session-export', async () => {
          const r = await call('POST', '/export');
          say(message, `exported ${r.grasps} grasps to ${r.file}`);
          app.grasps = (await call('GET', '/grasps')).grasps;
          draw();
        })),
      message,
      el('h3', { text: 'Log' }),
      log,
    );
    const draw = () => {
      const candidates = taughtCandidates(app.grasps);
      app.viewer.setCandidates(candidates, colour(candidates, 'method').colours,
        { scene: app.scene, axisLength: 0.03 });
      summary.textContent = `${app.status.phase}: ${app.grasps.length} grasps taught; dataset ${app.status.dataset_file}`;
      summary.dataset.grasps = String(app.grasps.length);
      app.viewer.keepFramed();
    };
    const line = (entry) => el('div', { class: entry.level, text: `${new Date(entry.time * 1000).toLocaleTimeString()} ${entry.message}` });
    log.append(...app.log.map(line));
    log.scrollTop = log.scrollHeight;
    app.on((kind, data) => {
      if (kind === 'grasps' || kind === 'status') draw();
      if (kind === 'event' && data.event === EVENT.log) {
        log.append(line(app.log[app.log.length - 1]));
        log.scrollTop = log.scrollHeight;
      }
    });
    draw();
    app.viewer.frameAll();
  },
};
