// The page on a live run (`swarmmap run --serve`) in Debian's Chromium: it follows the run (the
// robot moves while the page watches), draws the frontier explorer's frontiers and goal with a
// layer that switches them off and on, pauses and goes back to live, and shows the finished run
// as a replay once the run ends. Screenshots go to the test's output folder.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { repo, outDir, launchChromium, startLive } from './helpers.mjs';

let live;
let ctx;
let page;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

before(async () => {
  const scenario = path.join(repo, 'scenarios', 'explore-frontier-lidar-map1.yaml');
  live = await startLive(scenario, path.join(outDir, `browser-live-${process.pid}`), ['--duration', '60', '--pace', '3']);
  ctx = await launchChromium('browser-live');
  page = await ctx.newPage();
  page.on('pageerror', (e) => console.error('page error:', e.message));
  await page.goto(`http://127.0.0.1:${live.port}/?3d=0`);
  await page.waitForFunction(() => window.viewer?.state.live && window.viewer.state.poses.get('r0')?.truth);
});

after(async () => {
  await ctx?.close();
  live?.proc.kill('SIGINT');
  if (live) await live.exited;
});

const pose = () => page.evaluate(() => ({ ...window.viewer.state.poses.get('r0').truth, t: window.viewer.state.time }));

test('the page follows the live run and draws its frontiers; the layer toggles', async () => {
  const a = await pose();
  await sleep(1500);
  const b = await pose();
  assert.ok(b.t > a.t, `live time ${a.t} then ${b.t}`);
  await page.waitForFunction(() => (window.viewer.state.frontiers.get('r0')?.frontiers.length ?? 0) > 0 && window.viewer.state.frontiers.get('r0').goal, null, { timeout: 20000 });
  assert.equal(await page.textContent('#status'), 'live');
  // Pause: the clock stops; the frontiers stay; a chosen frontier cell is drawn green.
  await page.click('#play');
  await page.waitForFunction(() => !window.viewer.state.playing && !window.viewer.state.following);
  await sleep(300);
  // A frontier cell on the canvas and away from the robot's body, its estimate and the goal ring
  // (the chosen frontier's cells first).
  const cell = await page.evaluate(() => {
    const st = window.viewer.state;
    const f = st.frontiers.get('r0');
    const p = st.poses.get('r0');
    const canvas = document.getElementById('map2d');
    const far = (x, y, q) => !q || Math.hypot(x - q.x, y - q.y) > 4 * st.robotRadius;
    const order = [...f.frontiers].sort((a, b) => (b.status === 'chosen') - (a.status === 'chosen'));
    for (const fr of order)
      for (const [x, y] of fr.cells) {
        const [px, py] = window.viewer.toCanvas(x, y);
        const awayFromGoal = !f.goal || Math.hypot(x - f.goal[0], y - f.goal[1]) > 0.15;
        if (px > 2 && py > 2 && px < canvas.width - 2 && py < canvas.height - 2 && far(x, y, p.truth) && far(x, y, p.est) && awayFromGoal)
          return [px, py];
      }
    return null;
  });
  assert.ok(cell, 'a frontier cell clear of the robot');
  const rgb = () => page.evaluate(([x, y]) => [...document.getElementById('map2d').getContext('2d').getImageData(Math.round(x), Math.round(y), 1, 1).data].slice(0, 3), cell);
  const on = await rgb();
  await page.screenshot({ path: path.join(outDir, 'live-frontiers.png') });
  await page.click('input[data-layer="frontiers"]');
  await sleep(200);
  const off = await rgb();
  await page.click('input[data-layer="frontiers"]');
  await sleep(200);
  assert.notDeepEqual(on, off, 'the frontier cell changes when its layer is switched off');
  // Back on: the cell's colour is the frontier's again (nearer the first than the layer-off
  // one; what lies under it may have changed a little meanwhile).
  const back = await rgb();
  const dist = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  assert.ok(dist(back, on) < dist(back, off), `on ${on}, off ${off}, back ${back}`);
  // Back to live: the clock runs again.
  const paused = await pose();
  await page.click('#golive');
  // (or the run ended meanwhile, on a slow machine: then the page is on the replay).
  await page.waitForFunction((t) => (window.viewer.state.following && window.viewer.state.time > t) || !window.viewer.state.live, paused.t);
});

test('once the run ends the page shows it as a replay', async () => {
  await page.waitForFunction(() => !window.viewer.state.live, null, { timeout: 60000 });
  await page.waitForFunction(() => /replay/.test(document.getElementById('status').textContent));
  // The replay plays: seek to 20 s, the pose is the one recorded there.
  await page.evaluate(() => window.viewer.seek(20e9));
  await page.waitForFunction(() => window.viewer.state.lastRequest === 'seek-20000000000' && window.viewer.state.poses.get('r0')?.truth);
  await page.screenshot({ path: path.join(outDir, 'live-replay.png') });
  const end = await page.evaluate(() => window.viewer.state.end);
  assert.ok(end > 59e9 && end <= 60e9, String(end));
});

// The robot's occupancy grid (/r0/grid): free cells drawn light, occupied dark, and its layer
// toggles them. Truth and point maps off, so the grid lies on the plain background.
test('the replay draws the robot grid: free light, occupied dark; the layer toggles', async () => {
  await page.waitForFunction(() => window.viewer.state.grids.get('grid:r0'));
  for (const l of ['truth', 'maps', 'frontiers', 'routes', 'rays', 'trails']) await page.setChecked(`input[data-layer="${l}"]`, false);
  await sleep(200);
  // Cells whose 3 x 3 neighbourhood has one state, on the canvas and away from the robot.
  const probes = await page.evaluate(() => {
    const st = window.viewer.state;
    const g = st.grids.get('grid:r0');
    const p = st.poses.get('r0');
    const canvas = document.getElementById('map2d');
    const out = { free: [], occupied: [] };
    for (let y = 1; y < g.height - 1; y++)
      for (let x = 1; x < g.width - 1; x++) {
        const v = g.cells[y * g.width + x];
        if (v !== 0 && v !== 100) continue;
        let same = true;
        for (let dy = -1; dy <= 1 && same; dy++) for (let dx = -1; dx <= 1 && same; dx++) same = g.cells[(y + dy) * g.width + x + dx] === v;
        const wx = g.x0 + (x + 0.5) * g.cell;
        const wy = g.y0 + (y + 0.5) * g.cell;
        const [px, py] = window.viewer.toCanvas(wx, wy);
        const far = [p.truth, p.est].every((q) => !q || Math.hypot(wx - q.x, wy - q.y) > 4 * st.robotRadius);
        if (same && far && px > 2 && py > 2 && px < canvas.width - 2 && py < canvas.height - 2) (v === 0 ? out.free : out.occupied).push([px, py]);
      }
    const pick = (a) => a.filter((_, i) => i % Math.max(1, Math.floor(a.length / 10)) === 0).slice(0, 10);
    return { free: pick(out.free), occupied: pick(out.occupied) };
  });
  assert.ok(probes.free.length >= 5 && probes.occupied.length >= 1, `${probes.free.length} free, ${probes.occupied.length} occupied probes`);
  const rgbs = (pts) => page.evaluate((ps) => ps.map(([x, y]) => [...document.getElementById('map2d').getContext('2d').getImageData(Math.round(x), Math.round(y), 1, 1).data].slice(0, 3)), pts);
  const sum = (c) => c[0] + c[1] + c[2];
  for (const c of await rgbs(probes.free)) assert.ok(sum(c) > 600, `free drawn light: ${c}`);
  for (const c of await rgbs(probes.occupied)) assert.ok(sum(c) < 300, `occupied drawn dark: ${c}`);
  await page.screenshot({ path: path.join(outDir, 'live-replay-grid.png') });
  const before = await rgbs([...probes.free, ...probes.occupied]);
  await page.setChecked('input[data-layer="grid"]', false);
  await sleep(200);
  const off = await rgbs([...probes.free, ...probes.occupied]);
  off.forEach((c, i) => assert.notDeepEqual(c, before[i], `probe ${i} changes with the grid layer off`));
  for (const c of off.slice(probes.free.length)) assert.ok(sum(c) > 600, `no grid: background ${c}`);
  await page.setChecked('input[data-layer="grid"]', true);
});
