// MapView: draws the map in metres on a canvas — tiles, path, robot — with one-finger pan,
// two-finger pinch zoom, wheel zoom and tap-for-details. It reads state, never the socket.
import { OBJECTS, OCCUPANCY, TEMPERATURE, TILE_CELLS } from './tiles.js';

export class MapView {
  constructor(canvas, tiles, state) {
    this.canvas = canvas;
    this.tiles = tiles;
    this.state = state;
    this.scale = 20;          // pixels per metre
    this.center = { x: 0, y: 0 };  // map point at the canvas centre
    this.follow = true;
    this.layers = { occupancy: true, temperature: true, objects: true, robot: true, alerts: true };
    this.alerts = [];  // {x, y, celsius}, drawn as rings
    this.pointers = new Map();
    this.onTap = () => {};
    this.dirty = true;
    this.listen();
    const loop = () => { if (this.dirty) this.draw(); requestAnimationFrame(loop); };
    requestAnimationFrame(loop);
  }

  invalidate() { this.dirty = true; }

  toScreen(x, y) {
    return [this.canvas.width / 2 + (x - this.center.x) * this.scale * this.dpr,
            this.canvas.height / 2 - (y - this.center.y) * this.scale * this.dpr];
  }
  toMap(px, py) {
    return { x: this.center.x + (px * this.dpr - this.canvas.width / 2) / (this.scale * this.dpr),
             y: this.center.y - (py * this.dpr - this.canvas.height / 2) / (this.scale * this.dpr) };
  }

  zoomBy(factor, px, py) {
    const before = px === undefined ? null : this.toMap(px, py);
    this.scale = Math.min(400, Math.max(1, this.scale * factor));
    if (before) {
      const after = this.toMap(px, py);
      this.center.x += before.x - after.x;
      this.center.y += before.y - after.y;
    }
    this.invalidate();
  }

  listen() {
    const c = this.canvas;
    c.addEventListener('pointerdown', (e) => {
      c.setPointerCapture(e.pointerId);
      this.pointers.set(e.pointerId, { x: e.offsetX, y: e.offsetY, startX: e.offsetX, startY: e.offsetY, t: performance.now() });
    });
    c.addEventListener('pointermove', (e) => {
      const p = this.pointers.get(e.pointerId);
      if (!p) return;
      if (this.pointers.size === 1) {
        this.center.x -= (e.offsetX - p.x) / this.scale;
        this.center.y += (e.offsetY - p.y) / this.scale;
        if (Math.hypot(e.offsetX - p.startX, e.offsetY - p.startY) > 8) this.setFollow(false);
      } else if (this.pointers.size === 2) {
        const [a, b] = [...this.pointers.values()];
        const other = a === p ? b : a;
        const before = Math.hypot(p.x - other.x, p.y - other.y);
        const after = Math.hypot(e.offsetX - other.x, e.offsetY - other.y);
        if (before > 0) this.zoomBy(after / before, (e.offsetX + other.x) / 2, (e.offsetY + other.y) / 2);
      }
      p.x = e.offsetX;
      p.y = e.offsetY;
      this.invalidate();
    });
    const end = (e) => {
      const p = this.pointers.get(e.pointerId);
      this.pointers.delete(e.pointerId);
      if (p && this.pointers.size === 0 && Math.hypot(e.offsetX - p.startX, e.offsetY - p.startY) < 8 &&
          performance.now() - p.t < 500) {
        this.onTap(this.toMap(e.offsetX, e.offsetY), e.offsetX, e.offsetY);
      }
    };
    c.addEventListener('pointerup', end);
    c.addEventListener('pointercancel', (e) => this.pointers.delete(e.pointerId));
    c.addEventListener('wheel', (e) => { e.preventDefault(); this.zoomBy(e.deltaY < 0 ? 1.2 : 1 / 1.2, e.offsetX, e.offsetY); },
                       { passive: false });
    new ResizeObserver(() => this.invalidate()).observe(c);
  }

  setFollow(on) {
    this.follow = on;
    document.getElementById('follow').setAttribute('aria-pressed', String(on));
    this.invalidate();
  }

  draw() {
    this.dirty = false;
    const c = this.canvas;
    this.dpr = window.devicePixelRatio || 1;
    const w = Math.round(c.clientWidth * this.dpr), h = Math.round(c.clientHeight * this.dpr);
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const pose = this.state.pose;
    if (this.follow && pose) this.center = { x: pose.x, y: pose.y };
    const g = c.getContext('2d');
    g.fillStyle = '#7f8285';
    g.fillRect(0, 0, w, h);
    g.imageSmoothingEnabled = false;
    const cellPixels = this.tiles.resolution * this.scale * this.dpr;
    const thicken = cellPixels < 2 ? Math.ceil(2 - cellPixels) : 0;
    for (const [layer, on] of [[OCCUPANCY, this.layers.occupancy], [TEMPERATURE, this.layers.temperature],
      [OBJECTS, this.layers.objects]]) {
      if (!on) continue;
      const size = TILE_CELLS * this.tiles.resolution;
      for (const tile of this.tiles.tiles.values()) {
        if (tile.layer !== layer) continue;
        const [x0, y0] = this.toScreen(tile.x * size, (tile.y + 1) * size);
        const side = size * this.scale * this.dpr;
        if (x0 > w || y0 > h || x0 + side < 0 || y0 + side < 0) continue;
        g.drawImage(tile.canvas, x0, y0, side + 0.5, side + 0.5);
        if (thicken > 0) {
          // Cells under 2 px: draw the tile again a pixel over, so a wall one cell thick
          // shows 2 px wide and its temperature colour can be seen (as the plan does). For
          // occupancy 'darken' spreads the walls without spreading free space.
          g.globalCompositeOperation = layer === OCCUPANCY ? 'darken' : 'source-over';
          for (const [dx, dy] of [[thicken, 0], [0, thicken], [thicken, thicken]]) {
            g.drawImage(tile.canvas, x0 + dx, y0 + dy, side + 0.5, side + 0.5);
          }
          g.globalCompositeOperation = 'source-over';
        }
      }
    }
    if (this.layers.objects) this.drawObjects(g);
    if (this.layers.alerts) this.drawAlerts(g);
    if (this.layers.robot) this.drawRobot(g);
    this.drawScaleBar();
  }

  drawRobot(g) {
    const path = this.state.path;
    if (path && path.length > 1) {
      g.strokeStyle = '#1e88e5';
      g.lineWidth = 3 * this.dpr;
      g.beginPath();
      path.forEach(([x, y], i) => { const [px, py] = this.toScreen(x, y); i ? g.lineTo(px, py) : g.moveTo(px, py); });
      g.stroke();
    }
    const pose = this.state.pose;
    if (!pose) return;
    const [px, py] = this.toScreen(pose.x, pose.y);
    const r = Math.max(8, 0.3 * this.scale) * this.dpr;
    g.save();
    g.translate(px, py);
    g.rotate(-pose.theta);
    g.fillStyle = '#ff9800';
    g.strokeStyle = '#000';
    g.lineWidth = 2 * this.dpr;
    g.beginPath();
    g.moveTo(r * 1.4, 0);
    g.lineTo(-r, r * 0.9);
    g.lineTo(-r * 0.5, 0);
    g.lineTo(-r, -r * 0.9);
    g.closePath();
    g.fill();
    g.stroke();
    g.restore();
  }

  // Gas cylinders: a green disc marked G; extinguishers: a red square marked E.
  drawObjects(g) {
    const size = 11 * this.dpr;
    g.font = `bold ${13 * this.dpr}px system-ui, sans-serif`;
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    for (const o of this.state.objects || []) {
      const [px, py] = this.toScreen(o.x_meters, o.y_meters);
      const cylinder = o.class === 'gas_cylinder';
      g.fillStyle = cylinder ? '#2e7d32' : '#c62828';
      g.strokeStyle = '#fff';
      g.lineWidth = 2 * this.dpr;
      g.beginPath();
      if (cylinder) g.arc(px, py, size, 0, 2 * Math.PI);
      else g.rect(px - size, py - size, 2 * size, 2 * size);
      g.fill();
      g.stroke();
      g.fillStyle = '#fff';
      g.fillText(cylinder ? 'G' : 'E', px, py + this.dpr);
    }
  }

  drawAlerts(g) {
    g.lineWidth = 3 * this.dpr;
    g.strokeStyle = '#ff1744';
    for (const a of this.alerts) {
      const [px, py] = this.toScreen(a.x, a.y);
      g.beginPath();
      g.arc(px, py, 14 * this.dpr, 0, 2 * Math.PI);
      g.stroke();
    }
  }

  drawScaleBar() {
    // The largest 1-2-5 length that fits in 120 px.
    const metresPer120 = 120 / this.scale;
    const magnitude = Math.pow(10, Math.floor(Math.log10(metresPer120)));
    const length = [5, 2, 1].map((k) => k * magnitude).find((v) => v <= metresPer120) || magnitude;
    document.getElementById('scale-line').style.width = `${length * this.scale}px`;
    document.getElementById('scale-text').textContent = length >= 1 ? `${length} m` : `${Math.round(length * 100)} cm`;
  }
}
