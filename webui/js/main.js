// The console's wiring: connection -> state -> views. Views never touch the socket.
import { Connection } from './connection.js';
import { TileStore } from './tiles.js';
import { MapView } from './map_view.js';
import { Feeds, showConnection, showStatus } from './panels.js';
import { attachTeleop } from './teleop.js';

const state = { pose: null, path: [], status: null };
const tiles = new TileStore();
const view = new MapView(document.getElementById('map'), tiles, state);
const feeds = new Feeds();
tiles.onChange = () => view.invalidate();
window.richmap = { state, tiles, view };  // read by the browser tests

const connection = new Connection({
  onState: (s, retryMs) => showConnection(s, retryMs),
  onText: (message) => {
    if (message.type === 'pose') {
      state.pose = message;
      view.invalidate();
    } else if (message.type === 'status') {
      state.status = message;
      if (message.path) state.path = message.path;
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
connection.start();

document.getElementById('follow').addEventListener('click', () => view.setFollow(!view.follow));
document.getElementById('zoom-in').addEventListener('click', () => view.zoomBy(1.5));
document.getElementById('zoom-out').addEventListener('click', () => view.zoomBy(1 / 1.5));
for (const box of document.querySelectorAll('#layers input')) {
  box.addEventListener('change', () => {
    view.layers[box.dataset.layer] = box.checked;
    view.invalidate();
  });
}
view.onTap = (p) => {
  const info = document.getElementById('cell-info');
  const cell = tiles.cellAt(p.x, p.y);
  const occupancy = !cell || cell.value === 255 ? 'not seen' : `${Math.round(100 * (1 - cell.value / 254))} % occupied`;
  info.textContent = `x ${p.x.toFixed(2)} m, y ${p.y.toFixed(2)} m — ${occupancy}`;
  info.hidden = false;
};
attachTeleop(document.getElementById('teleop'), document.getElementById('stick'), (c) => connection.send(c));
