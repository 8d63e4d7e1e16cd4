// The console in a real headless Chromium at a tablet viewport with touch, against a live
// `richmap serve` on the simulator. Waits are on conditions in the page, never on time.
// Screenshots are kept in $RICHMAP_ARTIFACTS (default: ./artifacts).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const binary = process.env.RICHMAP_BIN || '../../build/richmap';
const artifacts = process.env.RICHMAP_ARTIFACTS || 'artifacts';
mkdirSync(artifacts, { recursive: true });

// Starts the server (on `port`, 0 = any) and resolves with the port it printed.
function startServer(port, extra = []) {
  const child = spawn(binary, ['serve', '--sim', 'warehouse', '--host', '127.0.0.1', '--port', String(port),
    '--speed', '2', ...extra], { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve({ child, port: Number(m[1]) });
    });
    child.on('exit', (code) => reject(new Error(`richmap serve exited with ${code}: ${out}`)));
  });
}

function stopServer(child) {
  return new Promise((resolve) => {
    child.removeAllListeners('exit');
    child.on('exit', resolve);
    child.kill('SIGTERM');
  });
}

let server, browser, page;

before(async () => {
  server = await startServer(0);
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  const context = await browser.newContext({ viewport: { width: 1024, height: 768 }, hasTouch: true, isMobile: true,
    deviceScaleFactor: 1 });
  page = await context.newPage();
  await page.goto(`http://127.0.0.1:${server.port}/`);
});

after(async () => {
  if (browser) await browser.close();
  if (server) await stopServer(server.child);
});

test('the page loads, connects, and map tiles appear', async () => {
  await page.waitForFunction(() => document.getElementById('banner').classList.contains('online'));
  await page.waitForFunction(() => window.richmap.tiles.tiles.size >= 4);
  await page.screenshot({ path: `${artifacts}/01-loaded.png` });
});

test('the status panel says what the mapper is: the graph, with its loop closures', async () => {
  await page.waitForFunction(() => [...document.querySelectorAll('#status-list dt')].some((dt) => dt.textContent === 'Mapper'));
  const mapper = await page.evaluate(() => {
    const dt = [...document.querySelectorAll('#status-list dt')].find((d) => d.textContent === 'Mapper');
    return dt.nextElementSibling.textContent;
  });
  assert.match(mapper, /scans, graph: \d+ loop closures of \d+ searches, \d+ corrections, dropped/);
});

test('tiles update and the robot moves', async () => {
  const before = await page.evaluate(() => ({
    pose: window.richmap.state.pose,
    versions: [...window.richmap.tiles.tiles.values()].map((t) => t.version).reduce((a, b) => Math.max(a, b), 0),
  }));
  await page.waitForFunction((v) => [...window.richmap.tiles.tiles.values()].some((t) => t.version > v), before.versions);
  await page.waitForFunction((p) => {
    const q = window.richmap.state.pose;
    return q && Math.hypot(q.x - p.x, q.y - p.y) > 0.3;
  }, before.pose);
  await page.screenshot({ path: `${artifacts}/02-moved.png` });
});

test('the temperature layer arrives and toggles', async () => {
  await page.waitForFunction(() => [...window.richmap.tiles.tiles.values()].some((t) => t.layer === 1));
  await page.tap('#layers input[data-layer="temperature"]');
  assert.equal(await page.evaluate(() => window.richmap.view.layers.temperature), false);
  await page.tap('#layers input[data-layer="temperature"]');
  assert.equal(await page.evaluate(() => window.richmap.view.layers.temperature), true);
});

test('both camera feeds show frames', async () => {
  await page.waitForFunction(() => Number(document.querySelector('#feed-visible img').dataset.frames || 0) >= 3);
  await page.waitForFunction(() => Number(document.querySelector('#feed-thermal img').dataset.frames || 0) >= 3);
  const sizes = await page.evaluate(() => [...document.querySelectorAll('.feed img')].map((i) => Number(i.dataset.width)));
  assert.deepEqual(sizes, [1280, 320]);
});

test('camera overlays: laser points on both feeds, detection boxes on the front camera', async () => {
  await page.waitForFunction(() => Number(document.getElementById('feed-thermal').dataset.laserPoints) > 10);
  await page.waitForFunction(() => Number(document.getElementById('feed-visible').dataset.laserPoints) > 10);
  // The tour starts facing an extinguisher and a cylinder down the hall.
  await page.waitForFunction(() => Number(document.getElementById('feed-visible').dataset.boxes) >= 1, null,
    { timeout: 60000 });
  await page.click('#feed-visible');
  await page.waitForFunction(() => document.getElementById('feed-visible').classList.contains('enlarged'));
  await page.screenshot({ path: `${artifacts}/03b-front-camera-overlay.png` });
  await page.click('#feed-visible');
});

test('the objects layer arrives as tiles beside the instances', async () => {
  await page.waitForFunction(() => [...window.richmap.tiles.tiles.values()].some((t) => t.layer === 2), null,
    { timeout: 60000 });
});

test('a layer toggles off and on', async () => {
  await page.tap('#layers input[data-layer="occupancy"]');
  assert.equal(await page.evaluate(() => window.richmap.view.layers.occupancy), false);
  await page.screenshot({ path: `${artifacts}/03-layer-off.png` });
  await page.tap('#layers input[data-layer="occupancy"]');
  assert.equal(await page.evaluate(() => window.richmap.view.layers.occupancy), true);
});

test('Export plan links fetch a PDF and GeoJSON of the live map at the chosen paper and scale', async () => {
  await page.selectOption('#plan-paper', 'A4');
  await page.selectOption('#plan-scale', 'fit');
  const href = await page.getAttribute('#plan-pdf', 'href');
  assert.match(href, /^\/api\/v1\/plan\.pdf\?paper=A4&scale=fit/);
  const fetched = await page.evaluate(async () => {
    const pdf = await fetch(document.getElementById('plan-pdf').href);
    const geojson = await fetch(document.getElementById('plan-geojson').href);
    return { status: pdf.status, type: pdf.headers.get('content-type'), head: (await pdf.text()).slice(0, 5),
      geo: (await geojson.json()).type };
  });
  assert.deepEqual(fetched, { status: 200, type: 'application/pdf', head: '%PDF-', geo: 'FeatureCollection' });
  await page.screenshot({ path: `${artifacts}/03c-export-plan.png` });
});

test('pinch zoom with two fingers changes the scale', async () => {
  const scale = await page.evaluate(() => window.richmap.view.scale);
  const cdp = await page.context().newCDPSession(page);
  const box = await page.locator('#map').boundingBox();
  const cx = box.x + box.width / 2, cy = box.y + box.height / 2;
  const touch = (type, d) => cdp.send('Input.dispatchTouchEvent', {
    type,
    touchPoints: type === 'touchEnd' ? [] : [{ x: cx - d, y: cy, id: 1 }, { x: cx + d, y: cy, id: 2 }],
  });
  await touch('touchStart', 40);
  for (let d = 50; d <= 160; d += 10) await touch('touchMove', d);
  await touch('touchEnd', 0);
  const zoomed = await page.evaluate(() => window.richmap.view.scale);
  assert.ok(zoomed > scale * 2, `scale ${scale} -> ${zoomed}`);
  await page.screenshot({ path: `${artifacts}/04-pinched.png` });
});

test('after the server restarts the page reconnects and shows the map again', async () => {
  const port = server.port;
  await stopServer(server.child);
  await page.waitForFunction(() => document.getElementById('banner').classList.contains('offline'));
  await page.screenshot({ path: `${artifacts}/05-offline.png` });
  server = await startServer(port);
  await page.waitForFunction(() => document.getElementById('banner').classList.contains('online'), null, { timeout: 60000 });
  // The new server's map starts over: its resync clears the old tiles and sends its own.
  await page.waitForFunction(() => window.richmap.tiles.tiles.size >= 4, null, { timeout: 60000 });
  await page.screenshot({ path: `${artifacts}/06-reconnected.png` });
});

test('a map that cannot be saved shows a warning on the console, naming why', async () => {
  // A folder where the temporary file goes: every save fails, as on a read-only or full disk.
  const dir = mkdtempSync(join(tmpdir(), 'richmap-state-'));
  mkdirSync(join(dir, '.state.tmp', 'blocked'), { recursive: true });
  const blocked = await startServer(0, ['--state', dir, '--state-interval', '0.5']);
  const other = await browser.newPage();
  try {
    await other.goto(`http://127.0.0.1:${blocked.port}/`);
    await other.waitForFunction(() => !document.getElementById('state-warning').hidden, null, { timeout: 60000 });
    const text = await other.textContent('#state-warning');
    assert.match(text, /not being saved/);
    assert.match(text, /Is a directory/);
    await other.screenshot({ path: `${artifacts}/08-state-warning.png` });
  } finally {
    await other.close();
    await stopServer(blocked.child);
    rmSync(dir, { recursive: true, force: true });
  }
});

test('over https the page loads, its WebSocket is wss, and tiles appear', async () => {
  // A throwaway self-signed certificate, made for this run only.
  const dir = mkdtempSync(join(tmpdir(), 'richmap-tls-'));
  execFileSync('openssl', ['req', '-x509', '-newkey', 'rsa:2048', '-nodes', '-sha256', '-days', '1', '-subj', '/CN=127.0.0.1',
    '-keyout', join(dir, 'key.pem'), '-out', join(dir, 'cert.pem')], { stdio: 'ignore' });
  const tls = await startServer(0, ['--tls-cert', join(dir, 'cert.pem'), '--tls-key', join(dir, 'key.pem')]);
  try {
    const context = await browser.newContext({ viewport: { width: 768, height: 1024 }, hasTouch: true, isMobile: true,
      ignoreHTTPSErrors: true });
    const secure = await context.newPage();
    await secure.goto(`https://127.0.0.1:${tls.port}/`);
    await secure.waitForFunction(() => document.getElementById('banner').classList.contains('online'));
    const url = await secure.evaluate(() => window.richmap.connection.socket.url);
    assert.match(url, /^wss:\/\/127\.0\.0\.1:\d+\/ws/);
    await secure.waitForFunction(() => window.richmap.tiles.tiles.size >= 4);
    await secure.screenshot({ path: `${artifacts}/07-https-portrait.png` });
    await context.close();
  } finally {
    await stopServer(tls.child);
  }
});
