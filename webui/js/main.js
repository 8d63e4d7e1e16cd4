// The console's wiring: connection -> state -> views. Views never touch the socket.
import { Connection } from './connection.js';
import { TEMPERATURE, TILE_CELLS, TileStore, celsiusFromByte } from './tiles.js';
import { MapView } from './map_view.js';
import { Feeds, showConnection, showStatus } from './panels.js';
import { attachTeleop } from './teleop.js';

const state = { pose: null, path: [], status: null, objects: [] };
const knownCylinders = [];  // positions already announced
const cylinderAlerts = [];
const tiles = new TileStore();
const view = new MapView(document.getElementById('map'), tiles, state);
const feeds = new Feeds();
tiles.onChange = () => view.invalidate();
window.richmap = { state, tiles, view };  // read by the browser tests (connection added below)

const connection = new Connection({
  onState: (s, retryMs) => showConnection(s, retryMs),
  onText: (message) => {
    if (message.type === 'pose') {
      state.pose = message;
      view.invalidate();
    } else if (message.type === 'status') {
      state.status = message;
      if (message.path) state.path = message.path;
      if (message.objects) {
        state.objects = message.objects;
        // A gas cylinder not within 0.5 m of one announced before is new: alert.
        for (const o of message.objects) {
          if (o.class !== 'gas_cylinder') continue;
          if (knownCylinders.some((k) => Math.hypot(k.x - o.x_meters, k.y - o.y_meters) < 0.5)) continue;
          knownCylinders.push({ x: o.x_meters, y: o.y_meters });
          cylinderAlerts.push(`New gas cylinder at (${o.x_meters.toFixed(1)}, ${o.y_meters.toFixed(1)}) m`);
          refreshAlerts();
        }
      }
      showStatus(message);
      view.invalidate();
    } else if (message.type === 'resync') {
      tiles.clear();
    } else if (message.type === 'error') {
      console.warn('server:', message.message);
    }
  },
  onBinary: (bytes) => {
    if (bytes[0] === 1) tiles.receive(bytes);
    else if (bytes[0] === 2) feeds.receive(bytes);
  },
});
window.richmap.connection = connection;
connection.start();

document.getElementById('follow').addEventListener('click', () => view.setFollow(!view.follow));
document.getElementById('zoom-in').addEventListener('click', () => view.zoomBy(1.5));
document.getElementById('zoom-out').addEventListener('click', () => view.zoomBy(1 / 1.5));
for (const box of document.querySelectorAll('#layers input')) {
  box.addEventListener('change', () => {
    if (box.dataset.layer === 'overlays') return feeds.setOverlays(box.checked);
    view.layers[box.dataset.layer] = box.checked;
    view.invalidate();
  });
}
view.onTap = (p) => {
  const info = document.getElementById('cell-info');
  const cell = tiles.cellAt(p.x, p.y);
  const occupancy = !cell || cell.value === 255 ? 'not seen' : `${Math.round(100 * (1 - cell.value / 254))} % occupied`;
  // A wall's temperature sits in its cell; look one cell around a tap for it.
  let temperature = '';
  for (let dy = -1; dy <= 1 && !temperature; dy++) {
    for (let dx = -1; dx <= 1 && !temperature; dx++) {
      const t = tiles.cellAt(p.x + dx * tiles.resolution, p.y + dy * tiles.resolution, TEMPERATURE);
      if (t && t.value !== 255) temperature = `, ${celsiusFromByte(t.value)} °C`;
    }
  }
  info.textContent = `x ${p.x.toFixed(2)} m, y ${p.y.toFixed(2)} m — ${occupancy}${temperature}`;
  info.hidden = false;
};

// Alerts: a surface hotter than the threshold (?alert=C, default 60 C), one per tile at its
// hottest cell; listed in the panel and ringed on the map.
const alertCelsius = Number(new URLSearchParams(location.search).get('alert') || 60);
const hotTiles = new Map();
tiles.onTemperature = (tile) => {
  let hottest = -1, at = -1;
  tile.bytes.forEach((v, i) => { if (v !== 255 && v > hottest) { hottest = v; at = i; } });
  const key = `${tile.x}:${tile.y}`;
  if (hottest >= 0 && celsiusFromByte(hottest) >= alertCelsius) {
    const cx = tile.x * TILE_CELLS + (at % TILE_CELLS), cy = tile.y * TILE_CELLS + Math.floor(at / TILE_CELLS);
    hotTiles.set(key, { x: (cx + 0.5) * tiles.resolution, y: (cy + 0.5) * tiles.resolution, celsius: celsiusFromByte(hottest) });
  } else {
    hotTiles.delete(key);
  }
  view.alerts = [...hotTiles.values()];
  refreshAlerts();
};

function refreshAlerts() {
  const hot = [...view.alerts].sort((a, b) => b.celsius - a.celsius).slice(0, 8)
    .map((a) => `${a.celsius} °C at (${a.x.toFixed(1)}, ${a.y.toFixed(1)}) m`);
  const lines = [...cylinderAlerts.slice(-4), ...hot];
  document.getElementById('alerts').replaceChildren(...lines.map((text) => {
    const li = document.createElement('li');
    li.textContent = text;
    return li;
  }));
  document.getElementById('alerts-box').hidden = lines.length === 0;
}
attachTeleop(document.getElementById('teleop'), document.getElementById('stick'), (c) => connection.send(c));

// Export plan: links to the server's plan endpoints with the chosen paper and scale (and the
// commander's token, as every export needs it when one is set).
function refreshPlanLinks() {
  const token = new URLSearchParams(location.search).get('token');
  const query = new URLSearchParams({
    paper: document.getElementById('plan-paper').value,
    scale: document.getElementById('plan-scale').value,
  });
  if (token) query.set('token', token);
  for (const format of ['pdf', 'svg', 'geojson']) {
    document.getElementById(`plan-${format}`).href = `/api/v1/plan.${format}?${query}`;
  }
}
for (const id of ['plan-paper', 'plan-scale']) document.getElementById(id).addEventListener('change', refreshPlanLinks);
refreshPlanLinks();
