// Polls /api/v1/status and shows the live simulator state; the full console replaces it.
'use strict';

function row(cells, header) {
  const tr = document.createElement('tr');
  for (const c of cells) {
    const td = document.createElement(header ? 'th' : 'td');
    td.textContent = c;
    tr.appendChild(td);
  }
  return tr;
}

function fill(id, headers, rows) {
  const table = document.getElementById(id);
  table.replaceChildren(row(headers, true), ...rows.map((r) => row(r, false)));
}

async function poll() {
  const banner = document.getElementById('banner');
  try {
    const response = await fetch('api/v1/status', { cache: 'no-store' });
    const status = await response.json();
    banner.textContent = 'live';
    banner.className = 'ok';
    document.getElementById('source').textContent = `${status.source.description} — ${status.source.state}`;
    const sim = status.simulator;
    if (sim) {
      fill('robot', ['', 'x (m)', 'y (m)', 'θ (°)'], [
        ['true', sim.robot.x_meters.toFixed(2), sim.robot.y_meters.toFixed(2), sim.robot.theta_degrees.toFixed(1)],
        ...(sim.odometry ? [['odometry', sim.odometry.x_meters.toFixed(2), sim.odometry.y_meters.toFixed(2),
          sim.odometry.theta_degrees.toFixed(1)]] : []),
        ['time', `${sim.time_seconds.toFixed(1)} s`, '', ''],
      ]);
      fill('objects', ['id', 'kind', 'x', 'y'], sim.objects.map((o) =>
        [o.id, o.kind, o.x_meters.toFixed(2), o.y_meters.toFixed(2)]));
    }
    fill('sensors', ['sensor', 'messages', 'rate (Hz)', 'rejected'], Object.entries(status.sensors).map(([name, s]) =>
      [name, s.messages, s.rate_hz.toFixed(1), s.rejected]));
    document.getElementById('raw').textContent = JSON.stringify(status, null, 1);
  } catch (e) {
    banner.textContent = 'disconnected — retrying';
    banner.className = '';
  }
  setTimeout(poll, 500);
}

poll();
