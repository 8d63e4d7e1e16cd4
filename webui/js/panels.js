// Panels: the connection banner, the status list and the camera feeds.
export function showConnection(state, retryMs) {
  const banner = document.getElementById('banner');
  banner.className = `banner ${state}`;
  banner.textContent = state === 'online' ? 'Live' : `Connection lost — retrying in ${Math.round(retryMs / 1000)} s`;
}

export function showStatus(status) {
  const list = document.getElementById('status-list');
  const rows = [];
  if (status.source) rows.push(['Source', `${status.source.description} (${status.source.state})`]);
  if (status.mapper) {
    rows.push(['Mapper', `${status.mapper.processed}/${status.mapper.scans} scans, ` +
      `${status.mapper.particles} particles, Neff ${status.mapper.neff.toFixed(1)}, dropped ${status.mapper.dropped}`]);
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

// Video messages: a 24-byte header (server/protocol/PROTOCOL.md) and a JPEG. One frame is
// decoded at a time per feed; a frame arriving meanwhile replaces the one waiting.
export class Feeds {
  constructor() {
    this.waiting = {};
    for (const id of ['feed-visible', 'feed-thermal']) {
      const figure = document.getElementById(id);
      figure.addEventListener('click', () => figure.classList.toggle('enlarged'));
    }
  }

  receive(message) {
    const view = new DataView(message.buffer, message.byteOffset, message.byteLength);
    const thermal = message[1] === 1;
    const id = thermal ? 'feed-thermal' : 'feed-visible';
    const figure = document.getElementById(id);
    this.waiting[id] = new Blob([message.subarray(24)], { type: 'image/jpeg' });
    if (thermal) {
      figure.querySelector('.age').textContent = `${view.getFloat32(16, true)}–${view.getFloat32(20, true)} °C`;
    }
    const img = figure.querySelector('img');
    if (img.dataset.busy !== '1') this.show(id, img);
  }

  show(id, img) {
    const blob = this.waiting[id];
    if (!blob) return;
    this.waiting[id] = null;
    img.dataset.busy = '1';
    const url = URL.createObjectURL(blob);
    img.onload = img.onerror = () => {
      // The size of the last frame shown; naturalWidth reads 0 while the next one loads.
      if (img.naturalWidth > 0) img.dataset.width = String(img.naturalWidth);
      URL.revokeObjectURL(url);
      img.dataset.busy = '0';
      img.dataset.frames = String(Number(img.dataset.frames || 0) + 1);
      this.show(id, img);
    };
    img.src = url;
  }
}
