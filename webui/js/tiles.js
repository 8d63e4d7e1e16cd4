// Tiles: decodes the server's tile messages (server/protocol/PROTOCOL.md) and keeps each
// tile's cell bytes and an image of it. A diff is the XOR against the version held here.
const HEADER_BYTES = 32;
export const TILE_CELLS = 128;  // PROTOCOL.md: a wire tile is 128 cells square

async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

export const OCCUPANCY = 0;
export const TEMPERATURE = 1;
export const OBJECTS = 2;

function occupancyColour(value) {
  if (value === 255) return [127, 130, 133, 255];  // never seen
  return [value, value, value, 255];               // 0 always hit (black) .. 254 free (white)
}

// Temperature bytes are 2 C steps from -20 C (PROTOCOL.md); 255 = none.
export function celsiusFromByte(value) { return value * 2 - 20; }

// Blue cold .. red hot over 0..150 C, as the thermal feed and the thesis colour walls.
export function heatColour(celsius) {
  const t = Math.min(1, Math.max(0, celsius / 150));
  const stops = [[0, 0, 127], [0, 0, 255], [0, 255, 255], [255, 255, 0], [255, 0, 0], [127, 0, 0]];
  const f = t * (stops.length - 1), i = Math.min(stops.length - 2, Math.floor(f)), u = f - i;
  return stops[i].map((c, k) => Math.round(c + (stops[i + 1][k] - c) * u));
}

// Object bytes: 81 x class + 80 x probability (PROTOCOL.md); 255 = never observed.
export function objectFromByte(value) {
  if (value === 255) return null;
  return { objectClass: Math.floor(value / 81), probability: (value % 81) / 80 };
}

function objectColour(value) {
  const o = objectFromByte(value);
  if (!o || o.objectClass === 0 || o.probability < 0.2) return [0, 0, 0, 0];  // only where an object may be
  const alpha = Math.round(255 * Math.min(1, o.probability));
  return o.objectClass === 1 ? [255, 59, 48, alpha] : [255, 149, 0, alpha];
}

function temperatureColour(value) {
  if (value === 255) return [0, 0, 0, 0];  // no observation: transparent, the wall shows black
  return [...heatColour(celsiusFromByte(value)), 255];
}

export class TileStore {
  constructor() {
    this.tiles = new Map();  // "layer:x:y" -> {x, y, version, bytes, canvas}
    this.resolution = 0.05;
    this.pending = Promise.resolve();
    this.onChange = () => {};
    this.onTemperature = () => {};
  }

  key(layer, x, y) { return `${layer}:${x}:${y}`; }

  clear() { this.tiles.clear(); this.onChange(); }

  // Messages are applied in arrival order: each may depend on the one before.
  receive(message) {
    this.pending = this.pending.then(() => this.apply(message)).catch((e) => console.warn('tile', e));
  }

  async apply(message) {
    const view = new DataView(message.buffer, message.byteOffset, message.byteLength);
    const layer = message[1], keyframe = (message[2] & 1) === 1;
    const x = view.getInt32(4, true), y = view.getInt32(8, true);
    const version = view.getUint32(12, true), base = view.getUint32(16, true);
    this.resolution = view.getFloat32(20, true);
    const stamp = view.getFloat64(24, true);
    const body = await inflate(message.subarray(HEADER_BYTES));
    const key = this.key(layer, x, y);
    const held = this.tiles.get(key);
    if (!keyframe) {
      if (!held || held.version !== base) throw new Error(`diff for ${key} against ${base}, held ${held && held.version}`);
      for (let i = 0; i < body.length; i++) body[i] ^= held.bytes[i];
    }
    const tile = held || { x, y, layer, canvas: document.createElement('canvas') };
    tile.version = version;
    tile.stamp = stamp;
    tile.bytes = body;
    this.draw(tile);
    this.tiles.set(key, tile);
    if (layer === TEMPERATURE) this.onTemperature(tile);
    this.onChange();
  }

  draw(tile) {
    tile.canvas.width = TILE_CELLS;
    tile.canvas.height = TILE_CELLS;
    const context = tile.canvas.getContext('2d');
    const image = context.createImageData(TILE_CELLS, TILE_CELLS);
    for (let row = 0; row < TILE_CELLS; row++) {
      // Byte row 0 is the tile's south edge; canvas row 0 is its top.
      const canvasRow = TILE_CELLS - 1 - row;
      for (let col = 0; col < TILE_CELLS; col++) {
        const value = tile.bytes[row * TILE_CELLS + col];
        const [r, g, b, a] = tile.layer === TEMPERATURE ? temperatureColour(value)
          : tile.layer === OBJECTS ? objectColour(value) : occupancyColour(value);
        const o = 4 * (canvasRow * TILE_CELLS + col);
        image.data[o] = r; image.data[o + 1] = g; image.data[o + 2] = b; image.data[o + 3] = a;
      }
    }
    context.putImageData(image, 0, 0);
  }

  // The byte of a layer at a map point, or null where that layer has no tile.
  cellAt(xMeters, yMeters, layer = OCCUPANCY) {
    const cx = Math.floor(xMeters / this.resolution), cy = Math.floor(yMeters / this.resolution);
    const tx = Math.floor(cx / TILE_CELLS), ty = Math.floor(cy / TILE_CELLS);
    const tile = this.tiles.get(this.key(layer, tx, ty));
    if (!tile) return null;
    const value = tile.bytes[(cy - ty * TILE_CELLS) * TILE_CELLS + (cx - tx * TILE_CELLS)];
    return { cx, cy, value };
  }
}
