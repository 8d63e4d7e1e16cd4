// Panels: the connection banner, the status list and the camera feeds.
export function showConnection(state, retryMs) {
  const banner = document.getElementById('banner');
  banner.className = `banner ${state}`;
  banner.textContent = state === 'online' ? 'Live' : `Connection lost — retrying in ${Math.round(retryMs / 1000)} s`;
}

export function showStatus(status) {
  const list = document.getElementById('status-list');
  const rows = [];
  if (status.source) {
    const src = status.source;
    rows.push(['Source', `${src.description} (${src.state})`]);
    // A device: whether it is there, what it says it is, and what went wrong last.
    if (src.connections > 0) {
      const clock = src.clock_offset_seconds == null ? 'no clock sync' : `clock offset ${src.clock_offset_seconds.toFixed(3)} s`;
      rows.push(['Device', `${src.connected ? 'connected' : 'NOT CONNECTED'}${src.device ? ` — ${src.device}` : ''}, ` +
        `${src.rate_hz.toFixed(1)} Hz, ${src.frames_dropped} frames dropped, ${src.connections} connection(s), ${clock}`]);
      if (src.last_error) rows.push(['Device error', src.last_error]);
    }
  }
  for (const d of status.devices || []) {
    rows.push([d.description, `${d.connected ? 'connected' : 'NOT CONNECTED'}, ${d.rate_hz.toFixed(1)} Hz, ` +
      `${d.messages} frames, ${d.frames_dropped} dropped${d.last_error ? ` — ${d.last_error}` : ''}`]);
  }
  if (status.mapper) {
    // The graph has no particles: what it says of itself is the loops it closed.
    const graph = status.mapper.graph;
    const slam = graph
      ? `graph: ${graph.loop_closures} loop closures of ${graph.loop_searches} searches, ${graph.optimizations} corrections`
      : `${status.mapper.particles} particles, Neff ${status.mapper.neff.toFixed(1)}`;
    rows.push(['Mapper', `${status.mapper.processed}/${status.mapper.scans} scans, ${slam}, dropped ${status.mapper.dropped}`]);
  }
  // The saved map (serve --state): a save that fails must be seen, since a crash would then
  // lose what was mapped since the last good one.
  const warning = document.getElementById('state-warning');
  const state = status.state;
  let warn = '';
  if (state) {
    rows.push(['Saved map', state.saves > 0
      ? `version ${state.saved_version}, ${(state.saved_bytes / 1e6).toFixed(1)} MB, ${state.saves} saves${state.failures ? `, ${state.failures} failed` : ''}`
      : 'not saved yet']);
    if (state.failing) warn = `⚠ The map is not being saved: ${state.last_error}. Mapping goes on in memory; a crash now would lose what was mapped since the last save.`;
    else if (state.resumed && state.resumed.refused && state.resumed.refused.length) {
      warn = state.resumed.path
        ? `⚠ Resumed from an older saved map: ${state.resumed.refused.join('; ')}`
        : `⚠ No saved map could be read; a new map was started: ${state.resumed.refused.join('; ')}`;
    }
  }
  if (warning) {
    warning.textContent = warn;
    warning.hidden = warn === '';
  }
  for (const [name, s] of Object.entries(status.sensors || {})) {
    rows.push([name, `${s.rate_hz.toFixed(1)} Hz, ${s.messages} msgs${s.rejected ? `, ${s.rejected} rejected` : ''}`]);
  }
  list.replaceChildren(...rows.flatMap(([k, v]) => {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    return [dt, dd];
  }));
}

// Video messages (server/protocol/PROTOCOL.md): a 24-byte header, the frame's overlay as JSON
// (its length in bytes 2-3), then the JPEG. One frame is decoded at a time per feed; a frame
// arriving meanwhile replaces the one waiting. The overlay is drawn over the picture it came
// with, on a canvas: boxes and laser points are never burnt into the image.
const CLASS_COLOURS = { gas_cylinder: '#ff3b30', fire_extinguisher: '#ff9500' };

export class Feeds {
  constructor() {
    this.waiting = {};
    this.showOverlays = true;
    this.shown = {};  // id -> {overlay, width, height} of the frame on screen
    for (const id of ['feed-visible', 'feed-thermal']) {
      const figure = document.getElementById(id);
      figure.addEventListener('click', () => {
        figure.classList.toggle('enlarged');
        this.drawOverlay(id);
      });
    }
  }

  setOverlays(on) {
    this.showOverlays = on;
    for (const id of Object.keys(this.shown)) this.drawOverlay(id);
  }

  receive(message) {
    const view = new DataView(message.buffer, message.byteOffset, message.byteLength);
    const thermal = message[1] === 1;
    const id = thermal ? 'feed-thermal' : 'feed-visible';
    const figure = document.getElementById(id);
    const overlayBytes = view.getUint16(2, true);
    let overlay = null;
    if (overlayBytes > 0) {
      try {
        overlay = JSON.parse(new TextDecoder().decode(message.subarray(24, 24 + overlayBytes)));
      } catch (e) {
        overlay = null;  // a bad overlay never costs the picture
      }
    }
    this.waiting[id] = {
      blob: new Blob([message.subarray(24 + overlayBytes)], { type: 'image/jpeg' }),
      overlay, width: view.getUint16(12, true), height: view.getUint16(14, true),
    };
    if (thermal) {
      figure.querySelector('.age').textContent = `${view.getFloat32(16, true)}–${view.getFloat32(20, true)} °C`;
    }
    const img = figure.querySelector('img');
    if (img.dataset.busy !== '1') this.show(id, img);
  }

  show(id, img) {
    const frame = this.waiting[id];
    if (!frame) return;
    this.waiting[id] = null;
    img.dataset.busy = '1';
    const url = URL.createObjectURL(frame.blob);
    img.onload = img.onerror = () => {
      // The size of the last frame shown; naturalWidth reads 0 while the next one loads.
      if (img.naturalWidth > 0) img.dataset.width = String(img.naturalWidth);
      URL.revokeObjectURL(url);
      img.dataset.busy = '0';
      img.dataset.frames = String(Number(img.dataset.frames || 0) + 1);
      this.shown[id] = frame;
      this.drawOverlay(id);
      this.show(id, img);
    };
    img.src = url;
  }

  drawOverlay(id) {
    const figure = document.getElementById(id);
    const img = figure.querySelector('img');
    const canvas = figure.querySelector('canvas.overlay');
    const frame = this.shown[id];
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
    const g = canvas.getContext('2d');
    g.clearRect(0, 0, w, h);
    const overlay = frame && frame.overlay;
    figure.dataset.laserPoints = String(overlay ? overlay.laser.length : 0);
    figure.dataset.boxes = String(overlay ? overlay.boxes.length : 0);
    if (!this.showOverlays || !overlay || !frame.width || !frame.height) return;
    // The picture is scaled to fit (letterboxed when enlarged): map image pixels to the canvas.
    const scale = Math.min(img.clientWidth / frame.width, img.clientHeight / frame.height);
    const ox = (w - frame.width * scale) / 2, oy = (h - frame.height * scale) / 2;
    g.fillStyle = '#39ff14';
    for (const [u, v] of overlay.laser) g.fillRect(ox + u * scale - 1.5, oy + v * scale - 1.5, 3, 3);
    g.lineWidth = 2;
    g.font = '12px sans-serif';
    for (const b of overlay.boxes) {
      const colour = CLASS_COLOURS[b.class] || '#ffffff';
      g.strokeStyle = colour;
      g.strokeRect(ox + b.x * scale, oy + b.y * scale, b.w * scale, b.h * scale);
      g.fillStyle = colour;
      g.fillText(`${b.class === 'gas_cylinder' ? 'Gas cylinder' : 'Extinguisher'} ${Math.round(b.score * 100)}%`,
        ox + b.x * scale, Math.max(12, oy + b.y * scale - 3));
    }
  }
}
