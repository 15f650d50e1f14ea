// The only way the GUI changes anything: graspd's (or grasp view's) HTTP API and its event stream (docs/api.md).
// The token, when the server has one, comes in the page's fragment (#token=...), which browsers never send to a
// server or write to its logs.

const token = new URLSearchParams(location.hash.slice(1)).get('token') || '';

// A page the VIEWER step wrote carries its data inside (<script id="grasp-embedded">) and answers the viewer's few
// reads from it: no server, no network.
const embeddedElement = document.getElementById('grasp-embedded');
const embedded = embeddedElement ? JSON.parse(embeddedElement.textContent) : null;

function fromEmbedded(method, path) {
  const names = Object.keys(embedded.datasets);
  if (method === 'GET' && path === '/status') return { mode: 'view', datasets: names };
  if (method === 'GET' && path === '/scene') return embedded.scene;
  if (method === 'GET' && path === '/datasets') {
    return { datasets: names.map((name) => ({ name, candidates: embedded.datasets[name].length })) };
  }
  const name = decodeURIComponent(path.replace(/^\/datasets\//, ''));
  if (method === 'GET' && names.includes(name)) return { name, candidates: embedded.datasets[name] };
  throw new ApiError(404, { error: `a viewer page has no ${method} ${path}` });
}

export class ApiError extends Error {
  constructor(status, body) {
    super(body && body.error ? body.error : `HTTP ${status}`);
    this.status = status;
    this.field = body && body.field ? body.field : '';
    this.body = body;
  }
}

function headers(extra = {}) {
  return token ? { ...extra, Authorization: `Bearer ${token}` } : extra;
}

export async function call(method, path, body) {
  if (embedded) return fromEmbedded(method, path);
  const response = await fetch(path, {
    method,
    headers: headers(body === undefined ? {} : { 'Content-Type': 'application/json' }),
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const parsed = await response.json().catch(() => null);
  if (!response.ok) throw new ApiError(response.status, parsed);
  return parsed;
}

export async function bytes(path) {
  if (embedded && path === 'embedded:object_model') {
    return Uint8Array.from(atob(embedded.object_model_base64), (c) => c.charCodeAt(0)).buffer;
  }
  const response = await fetch(path, { headers: headers() });
  if (!response.ok) throw new ApiError(response.status, await response.json().catch(() => null));
  return response.arrayBuffer();
}

export async function text(path) {
  return new TextDecoder().decode(await bytes(path));
}

function hex(value) {
  return Array.from(new TextEncoder().encode(value), (b) => b.toString(16).padStart(2, '0')).join('');
}

// Calls `onEvent` with every event of GET /events/stream (the backlog first), reconnecting after a drop; `onState`
// hears 'open' and 'closed'.
export function subscribe(onEvent, onState = () => {}) {
  let lastSeq = -1;
  const connect = () => {
    const url = `ws://${location.host}/events/stream`;
    const socket = token ? new WebSocket(url, [`grasp-token.${hex(token)}`]) : new WebSocket(url);
    socket.onopen = () => onState('open');
    socket.onmessage = (message) => {
      const event = JSON.parse(message.data);
      if (typeof event.seq === 'number') {
        if (event.seq <= lastSeq) return; // the backlog again after a reconnection
        lastSeq = event.seq;
      }
      onEvent(event);
    };
    socket.onclose = () => {
      onState('closed');
      setTimeout(connect, 2000);
    };
  };
  connect();
}
