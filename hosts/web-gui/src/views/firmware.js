// The firmware window (thesis Figure 4.11): the handler tool's connection, firmware version and capabilities, its
// timings (the configure message) and an output test (LED colour, relays) through the protocol.
import { call } from '../api.js';
import { el, say } from '../dom.js';

const COLOURS = ['off', 'red', 'green', 'yellow', 'blue', 'magenta', 'cyan', 'white'];

export const firmwareView = {
  async enter(app) {
    const info = el('table', { id: 'firmware-info' });
    const message = el('div', { id: 'firmware-message' });
    const led = el('select', { id: 'test-led' }, ...COLOURS.map((c, i) => el('option', { value: String(i), text: c })));
    const twoFinger = el('input', { type: 'checkbox', id: 'test-two-finger' });
    const suction = el('input', { type: 'checkbox', id: 'test-suction' });
    const timing = (key, label) => [key, el('input', { type: 'number', id: `timing-${key}`, min: '0', max: '60000', placeholder: '0 keeps it' }), label];
    const timings = [timing('hold_ms', 'hold save to cancel (ms)'), timing('slow_blink_ms', 'slow blink (ms)'),
      timing('fast_blink_ms', 'fast blink (ms)'), timing('heartbeat_timeout_ms', 'heartbeat timeout (ms)'),
      timing('debounce_ms', 'button debounce (ms)')];
    const show = (status) => {
      const t = status.tool;
      const row = (k, v) => el('tr', {}, el('th', { text: k }), el('td', { text: v }));
      info.replaceChildren(row('device', t.device), row('connected', t.connected ? 'yes' : 'no'), row('state', t.state),
        row('firmware', t.firmware || '—'), row('capabilities', (t.capabilities || []).join(', ') || '—'),
        row('gripper type', String(t.gripper_type)), row('gripper parameters', (t.gripper_parameters || []).join(', ')));
    };
    const act = (label, id, run) => el('button', { id, text: label, onclick: () => run().catch((e) => say(message, e.message, false)) });
    app.panel.append(
      el('h2', { text: 'Handler tool firmware' }), info,
      el('h3', { text: 'Output test (in Running only: no held part drops)' }),
      el('label', {}, 'LED ', led), el('label', {}, twoFinger, ' two-finger relay'), el('label', {}, suction, ' suction relay'),
      act('Test outputs', 'test-outputs', async () => {
        const relays = (twoFinger.checked ? 1 : 0) | (suction.checked ? 2 : 0);
        await call('POST', '/tool/test', { led: Number(led.value), relays });
        say(message, `the tool shows ${COLOURS[led.value]} with relay mask ${relays} until it leaves Running`);
      }),
      el('h3', { text: 'Timings (until the tool is powered off)' }),
      ...timings.map(([, input, label]) => el('label', {}, `${label} `, input)),
      act('Configure', 'configure-tool', async () => {
        const body = {};
        for (const [key, input] of timings) if (input.value !== '') body[key] = Number(input.value);
        await call('POST', '/tool/configure', body);
        say(message, 'the timings were sent to the tool');
      }),
      message);
    show(app.status);
    app.on((kind, data) => { if (kind === 'status') show(data); });
  },
};
