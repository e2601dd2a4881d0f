// The page in Debian's Chromium (playwright-core): it draws the world, robots move when played,
// a seek shows the pose trajectory.csv recorded, layers switch off and on. Screenshots and the
// measured frame and load times go to the test's output folder (no timing is asserted).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { teamRun, startServer, launchChromium, connect, readTrajectory, outDir } from './helpers.mjs';

let srv;
let ctx;
let page;
let run;
let traj;
let world; // the ground-truth grid as the server sends it
const figures = {};

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

before(async () => {
  run = teamRun();
  traj = readTrajectory(readFileSync(path.join(run, 'trajectory.csv'), 'utf8'));
  srv = await startServer(run);
  const c = await connect(srv.ws);
  const ch = c.channels.find((x) => x.topic === '/world/map');
  c.send({ op: 'subscribe', subscriptions: [{ id: 1, channelId: ch.id }] });
  await c.waitFor(() => c.data.length > 0);
  const g = JSON.parse(c.data[0].payload);
  world = { ...g, cells: Buffer.from(g.data, 'base64') };
  c.ws.close();
  ctx = await launchChromium('browser');
  page = await ctx.newPage();
  page.on('pageerror', (e) => console.error('page error:', e.message));
  const t0 = Date.now();
  await page.goto(srv.url);
  await page.waitForFunction(() => window.viewer?.stats.loadedAt && window.viewer.state.lastRequest === 'init');
  figures.page_load_wall_ms = Date.now() - t0;
  figures.page_load_in_page_ms = await page.evaluate(() => window.viewer.stats.loadedAt);
  figures.dom_content_loaded_ms = await page.evaluate(() => performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd);
});

after(async () => {
  writeFileSync(path.join(outDir, 'figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
  console.log('viewer figures:', JSON.stringify(figures));
  await ctx?.close();
  await srv?.stop();
});

// The RGB of the 2D canvas at world points (m).
async function pixels(points) {
  return page.evaluate((pts) => {
    const ctx = document.getElementById('map2d').getContext('2d');
    return pts.map(([wx, wy]) => {
      const [px, py] = window.viewer.toCanvas(wx, wy);
      const d = ctx.getImageData(Math.round(px), Math.round(py), 1, 1).data;
      return [d[0], d[1], d[2]];
    });
  }, points);
}
const pixel = async (x, y) => (await pixels([[x, y]]))[0];

// Cells whose 5 x 5 neighbourhood is all occupied (or all free): their centres are well inside
// a wall (or open floor) whatever the rounding of the drawing.
function solidCells(value, count) {
  const out = [];
  const w = world.column_count;
  const h = world.cells.length / w;
  const at = (x, y) => world.cells[y * w + x];
  for (let y = 2; y < h - 2 && out.length < count * 20; y++)
    for (let x = 2; x < w - 2; x++) {
      let ok = true;
      for (let dy = -2; dy <= 2 && ok; dy++) for (let dx = -2; dx <= 2 && ok; dx++) ok = at(x + dx, y + dy) === value;
      if (ok) out.push([world.pose.position.x + (x + 0.5) * world.cell_size.x, world.pose.position.y + (y + 0.5) * world.cell_size.y]);
    }
  const step = Math.max(1, Math.floor(out.length / count));
  return out.filter((_, i) => i % step === 0).slice(0, count);
}

// Probes away from every robot's start, where bodies would cover the map.
function farFromRobots(points) {
  return points.filter(([x, y]) => Object.values(traj).every((rows) => Math.hypot(rows[0][1] - x, rows[0][2] - y) > 0.25));
}

const dark = ([r, g, b]) => r < 90 && g < 90 && b < 90;
const light = ([r, g, b]) => r > 225 && g > 225 && b > 225;
const red = ([r, g, b]) => r > 170 && g < 90 && b < 90; // r0 is drawn #d62728

// A point inside a robot's body but off its white heading line: half a radius behind the centre.
async function bodyProbe(x, y, yaw) {
  const r = await page.evaluate(() => window.viewer.state.robotRadius);
  return pixel(x - 0.5 * r * Math.cos(yaw), y - 0.5 * r * Math.sin(yaw));
}

async function setLayer(name, on) {
  await page.setChecked(`input[data-layer="${name}"]`, on);
  await page.waitForFunction(() => !window.viewer.state.dirty);
}

async function seekAndWait(tNs) {
  await page.evaluate((t) => window.viewer.seek(t), tNs);
  await page.waitForFunction((t) => window.viewer.state.lastRequest === `seek-${t}` && !window.viewer.state.dirty, Math.round(tNs));
}

test('the map canvas draws the world: walls dark, floor light', async () => {
  const walls = farFromRobots(solidCells(100, 30));
  const floor = farFromRobots(solidCells(0, 30));
  assert.ok(walls.length >= 10 && floor.length >= 10, `${walls.length} wall and ${floor.length} floor probes`);
  const wallPx = await pixels(walls);
  const floorPx = await pixels(floor);
  walls.forEach(([x, y], i) => assert.ok(dark(wallPx[i]), `wall at ${x}, ${y}: ${wallPx[i]}`));
  floor.forEach(([x, y], i) => assert.ok(light(floorPx[i]), `floor at ${x}, ${y}: ${floorPx[i]}`));
  await page.screenshot({ path: path.join(outDir, 'start.png') });
});

test('robots move when played', async () => {
  const before = await page.evaluate(() => JSON.stringify([...window.viewer.state.poses]));
  // The robots scan in place first: play until trajectory.csv says one has driven 5 cm.
  const moves = Object.values(traj).map((rows) => rows.find((r) => Math.hypot(r[1] - rows[0][1], r[2] - rows[0][2]) > 0.05)?.[0] ?? Infinity);
  const until = Math.min(...moves) + 1;
  assert.ok(Number.isFinite(until));
  await page.selectOption('#speed', '50');
  await page.click('#play');
  await page.waitForFunction((t) => window.viewer.state.playing && window.viewer.state.time > t * 1e9, until);
  await page.click('#play'); // pause
  await page.waitForFunction(() => !window.viewer.state.playing && !window.viewer.state.dirty);
  const after = await page.evaluate(() => [...window.viewer.state.poses]);
  const moved = after.filter(([name, p]) => {
    const b = new Map(JSON.parse(before)).get(name);
    return Math.hypot(p.truth.x - b.truth.x, p.truth.y - b.truth.y) > 0.01;
  });
  assert.ok(moved.length >= 1, 'at least one robot moved');
  const r0 = after.find(([n]) => n === 'r0')[1].truth;
  assert.ok(red(await bodyProbe(r0.x, r0.y, r0.yaw)), 'r0 is drawn where it is');
  await page.screenshot({ path: path.join(outDir, 'played.png') });
});

test('seeking to a time shows the pose trajectory.csv recorded', async () => {
  for (const frac of [0.25, 0.6]) {
    const k = Math.floor(traj.r0.length * frac);
    const t = traj.r0[k][0];
    await seekAndWait(Math.round(t * 1e9));
    const poses = await page.evaluate(() => Object.fromEntries(window.viewer.state.poses));
    for (const [robot, rows] of Object.entries(traj)) {
      const row = rows.find((r) => Math.abs(r[0] - t) < 1e-9);
      const p = poses[robot].truth;
      assert.ok(Math.abs(p.x - row[1]) < 1e-6 && Math.abs(p.y - row[2]) < 1e-6, `${robot} at ${t}: ${p.x},${p.y} vs ${row[1]},${row[2]}`);
      assert.ok(Math.abs(Math.atan2(Math.sin(p.yaw - row[3]), Math.cos(p.yaw - row[3]))) < 1e-6);
    }
    const row0 = traj.r0[k];
    assert.ok(red(await bodyProbe(row0[1], row0[2], row0[3])), `r0 drawn at its recorded position at ${t}`);
    const clock = await page.textContent('#clock');
    assert.ok(clock.startsWith(`${t.toFixed(1)} s`), clock);
  }
  await page.screenshot({ path: path.join(outDir, 'seek.png') });
});

test('the time slider seeks', async () => {
  const end = await page.evaluate(() => window.viewer.state.end);
  await page.$eval('#slider', (el) => {
    el.value = '500';
    el.dispatchEvent(new Event('change'));
  });
  await page.waitForFunction((e) => window.viewer.state.lastRequest === `seek-${Math.round(e / 2)}`, end);
  const t = await page.evaluate(() => window.viewer.state.time);
  assert.equal(t, Math.round(end / 2));
});

test('a layer switches off and on', async () => {
  const walls = farFromRobots(solidCells(100, 10));
  await setLayer('truth', false);
  for (const p of await pixels(walls)) assert.ok(!dark(p), 'wall hidden');
  await page.screenshot({ path: path.join(outDir, 'truth-off.png') });
  await setLayer('truth', true);
  for (const p of await pixels(walls)) assert.ok(dark(p), 'wall shown again');
  const r0 = await page.evaluate(() => window.viewer.state.poses.get('r0').truth);
  await setLayer('bodies', false);
  assert.ok(!red(await bodyProbe(r0.x, r0.y, r0.yaw)), 'body hidden');
  await setLayer('bodies', true);
  assert.ok(red(await bodyProbe(r0.x, r0.y, r0.yaw)), 'body shown again');
});

test('selecting a robot shows its metrics; the 3D view renders', async () => {
  await page.selectOption('#robot', 'r2');
  const metrics = JSON.parse(readFileSync(path.join(run, 'metrics.json'), 'utf8')).robots.find((r) => r.name === 'r2');
  const row = await page.$$eval('#metrics tr', (rows) => rows.map((r) => [r.cells[0].textContent, r.cells[1].textContent]));
  const nodes = row.find(([k]) => k === 'nodes');
  assert.equal(nodes[1], String(metrics.nodes));
  const distance = row.find(([k]) => k === 'distance_m');
  assert.equal(distance[1], metrics.distance_m.toFixed(3));
  // The 3D canvas is not blank: it has the floor's and the walls' colours.
  await page.waitForFunction(() => window.viewer.view3dLoaded());
  await sleep(200);
  if (await page.evaluate(() => window.viewer.has3d())) {
    const distinct = await page.evaluate(() => {
      const c = document.getElementById('view3d');
      const g = document.createElement('canvas');
      g.width = c.width;
      g.height = c.height;
      const x = g.getContext('2d');
      x.drawImage(c, 0, 0);
      const d = x.getImageData(0, 0, g.width, g.height).data;
      const s = new Set();
      for (let i = 0; i < d.length; i += 4 * 97) s.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
      return s.size;
    });
    assert.ok(distinct >= 3, `3D view shows ${distinct} colours`);
  }
});

test('replay frame times (measured, not asserted)', async () => {
  await seekAndWait(0);
  await page.selectOption('#speed', '10');
  await page.evaluate(() => {
    window.viewer.stats.frameTimes.length = 0;
    window.viewer.stats.drawTimes.length = 0;
  });
  await page.click('#play');
  await sleep(4000);
  await page.click('#play');
  const s = await page.evaluate(() => ({ f: window.viewer.stats.frameTimes.slice(1), d: window.viewer.stats.drawTimes }));
  const q = (a, p) => [...a].sort((x, y) => x - y)[Math.min(a.length - 1, Math.floor(p * a.length))];
  figures.replay_speed = 10;
  figures.frames = s.f.length;
  figures.frame_ms_median = q(s.f, 0.5);
  figures.frame_ms_p95 = q(s.f, 0.95);
  figures.fps_mean = 1000 / (s.f.reduce((a, b) => a + b, 0) / s.f.length);
  figures.draw_ms_median = q(s.d, 0.5);
  figures.draw_ms_p95 = q(s.d, 0.95);
  figures.note = '2D view redrawn every frame, 3D view every other frame (software WebGL)';
  await page.screenshot({ path: path.join(outDir, 'replay.png') });
  assert.ok(s.f.length > 0);
});
