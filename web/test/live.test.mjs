// Live mode (`swarmmap run SCENARIO --serve`), over the Foxglove WebSocket protocol: a client
// connected while the run goes gets the advertised topics and their messages with times that
// only grow, every message matching its schema; once the run ends the live channels are
// unadvertised and the finished run's advertised; Ctrl-C then ends the process cleanly. The run
// directory is byte for byte the one a run without --serve writes (wall times aside), also with
// a viewer that never reads at the fastest pace.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync, statSync, existsSync, rmSync } from 'node:fs';
import path from 'node:path';
import Ajv from 'ajv';
import { repo, cli, outDir, connect, startLive } from './helpers.mjs';

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const team = path.join(repo, 'scenarios', 'team-map1.yaml');
const frontier = path.join(repo, 'scenarios', 'explore-frontier-lidar-map1.yaml');

/// Every file of a run directory, relative paths.
function files(dir, rel = '') {
  const out = [];
  for (const name of readdirSync(path.join(dir, rel))) {
    const r = path.join(rel, name);
    if (statSync(path.join(dir, r)).isDirectory()) out.push(...files(dir, r));
    else out.push(r);
  }
  return out.sort();
}

// Two run directories hold the same files with the same bytes, but for the wall time the run
// took (metrics.json wall_time_s and real_time_factor, the report's two lines of them).
function assertSameRun(a, b) {
  assert.deepEqual(files(a), files(b));
  for (const f of files(a)) {
    let x = readFileSync(path.join(a, f));
    let y = readFileSync(path.join(b, f));
    if (f === 'metrics.json') {
      const [mx, my] = [JSON.parse(x), JSON.parse(y)];
      for (const m of [mx, my]) { delete m.wall_time_s; delete m.real_time_factor; }
      assert.deepEqual(mx, my, f);
      continue;
    }
    if (f === 'report.html') {
      const strip = (s) => s.toString().replace(/<tr><th>(wall time|real-time factor)<\/th><td>[^<]*<\/td><\/tr>/g, '');
      [x, y] = [strip(x), strip(y)];
      assert.ok(x === y, f);
      continue;
    }
    assert.ok(x.equals(y), `${f} differs`);
  }
}

function plainRun(scenario, out, extra = []) {
  rmSync(out, { recursive: true, force: true });
  execFileSync(cli, ['run', scenario, '--out', out, '--quiet', ...extra], { stdio: ['ignore', 'ignore', 'inherit'] });
}

test('live: topics, growing times, schemas, then the finished run as a replay; Ctrl-C exits 0', async () => {
  const out = path.join(outDir, `live-team-${process.pid}`);
  const live = await startLive(team, out, ['--duration', '60', '--pace', '20']);
  assert.equal(live.pace, '20x');
  const c = await connect(live.ws);
  assert.equal(c.info.metadata.live, 'true');
  assert.match(c.info.name, /^swarmmap live: team-map1/);
  const topics = c.channels.map((ch) => ch.topic);
  for (const t of ['/world/map', '/team/map', '/team/topology', '/events', '/r0/tf', '/r0/true_pose',
    '/r0/estimated_pose', '/r0/map', '/r0/route', '/r0/rays', '/r2/rays'])
    assert.ok(topics.includes(t), t);
  const liveChannels = new Map(c.channels.map((ch) => [ch.id, ch]));
  c.send({ op: 'subscribe', subscriptions: c.channels.map((ch) => ({ id: ch.id, channelId: ch.id })) });
  // Collect until the server switches to the replay (unadvertise, then advertise).
  const ops = [];
  c.ws.on('message', (d, bin) => { if (!bin) ops.push(JSON.parse(d.toString())); });
  await c.waitFor(() => ops.some((m) => m.op === 'unadvertise'), 30000);
  await c.waitFor(() => ops.some((m) => m.op === 'advertise'), 5000);
  // The replay's playback state follows its advertise (possibly in a later message).
  await c.waitFor(() => ops.some((m, i) => m.op === 'playbackState' &&
    i > ops.findIndex((a) => a.op === 'advertise')), 5000);
  const liveData = c.data.filter((d) => liveChannels.has(d.sub));

  // Times grow: the clock messages never go back, and end near the run's 60 s.
  assert.ok(c.times.length > 20, `${c.times.length} time messages`);
  for (let i = 1; i < c.times.length; i++) assert.ok(c.times[i] >= c.times[i - 1], `time ${i} goes back`);
  assert.ok(c.times[c.times.length - 1] > c.times[0]);
  // Each pose topic's messages come in time order and there are many of them while it runs.
  const ajv = new Ajv({ strict: false });
  const validators = new Map(c.channels.map((ch) => [ch.id, ajv.compile(JSON.parse(ch.schema))]));
  const perTopic = new Map();
  for (const d of liveData) {
    const ch = liveChannels.get(d.sub);
    const msg = JSON.parse(d.payload);
    assert.ok(validators.get(ch.id)(msg), `${ch.topic}: ${ajv.errorsText(validators.get(ch.id).errors)}`);
    if (!perTopic.has(ch.topic)) perTopic.set(ch.topic, []);
    perTopic.get(ch.topic).push(d.t);
  }
  for (const t of ['/r0/true_pose', '/r1/estimated_pose', '/r2/tf', '/r0/rays', '/team/topology']) {
    const ts = perTopic.get(t) ?? [];
    assert.ok(ts.length > 10, `${t}: ${ts.length} messages`);
    for (let i = 1; i < ts.length; i++) assert.ok(ts[i] >= ts[i - 1], `${t} goes back at ${i}`);
    assert.ok(ts[ts.length - 1] > ts[0], `${t} advances`);
  }
  for (const t of ['/world/map', '/r0/map', '/events']) assert.ok(perTopic.get(t)?.length > 0, t);
  // The topology of team-map1 (radio without range): every pair of r0, r1, r2 and the fusion node.
  const topo = JSON.parse(liveData.findLast((d) => liveChannels.get(d.sub).topic === '/team/topology').payload);
  assert.equal(topo.entities[0].lines[0].points.length, 2 * 6);
  assert.equal(topo.entities[0].metadata[0].value, 'r0-r1 r0-r2 r0-fusion r1-r2 r1-fusion r2-fusion');

  // The switch: the live channels go, the finished run's come with new ids.
  const un = ops.find((m) => m.op === 'unadvertise');
  assert.deepEqual([...un.channelIds].sort((a, b) => a - b), [...liveChannels.keys()].sort((a, b) => a - b));
  const adv = ops.findLast((m) => m.op === 'advertise');
  assert.ok(adv.channels.every((ch) => !liveChannels.has(ch.id)));
  assert.ok(adv.channels.some((ch) => ch.topic === '/team/topology'));
  const st = ops.findLast((m) => m.op === 'playbackState');
  assert.equal(st.live, false);
  assert.ok(st.endTime > 59e9 && st.endTime <= 60e9, String(st.endTime));
  // The replay answers a seek as `swarmmap serve` would.
  c.send({ op: 'subscribe', subscriptions: adv.channels.map((ch) => ({ id: 9000 + ch.id, channelId: ch.id })) });
  c.send({ op: 'playbackControl', seekTime: 30e9, requestId: 'replay-seek' });
  await c.waitFor(() => ops.some((m) => m.requestId === 'replay-seek'));
  c.ws.close();

  live.proc.kill('SIGINT');
  const { code } = await live.exited;
  assert.equal(code, 0, live.stderr());
  assert.match(live.stdout(), /team-map1: 60 s simulated/);
  assert.ok(existsSync(path.join(out, 'report.html')));

  // The same run without --serve: the same directory.
  const plain = path.join(outDir, `live-team-plain-${process.pid}`);
  plainRun(team, plain, ['--duration', '60']);
  assertSameRun(plain, out);
});

test('live at max pace with a viewer that never reads: the run is not held back nor changed', async () => {
  const out = path.join(outDir, `live-stuck-${process.pid}`);
  const live = await startLive(team, out, ['--pace', 'max']);
  assert.equal(live.pace, 'max pace');
  const stuck = await connect(live.ws);
  stuck.send({ op: 'subscribe', subscriptions: stuck.channels.map((ch) => ({ id: ch.id, channelId: ch.id })) });
  stuck.ws._socket.pause();
  // The run ends (the summary is printed when it does) although the client reads nothing.
  const until = Date.now() + 60000;
  while (!/team-map1: 169 s simulated/.test(live.stdout()) && Date.now() < until) await sleep(50);
  assert.match(live.stdout(), /team-map1: 169 s simulated/);
  stuck.ws._socket.resume();
  stuck.ws.close();
  live.proc.kill('SIGINT');
  assert.equal((await live.exited).code, 0, live.stderr());
  const plain = path.join(outDir, `live-stuck-plain-${process.pid}`);
  plainRun(team, plain);
  assertSameRun(plain, out);
});

test('live: a frontier explorer\'s frontiers and goal, recorded for the replay', async () => {
  const out = path.join(outDir, `live-frontier-${process.pid}`);
  const live = await startLive(frontier, out, ['--duration', '12', '--pace', '4']);
  const c = await connect(live.ws);
  const ch = c.channels.find((x) => x.topic === '/r0/frontiers');
  assert.ok(ch, 'advertised');
  const gridCh = c.channels.find((x) => x.topic === '/r0/grid'); // an occupancy-grid robot
  assert.ok(gridCh, '/r0/grid advertised');
  assert.equal(gridCh.schemaName, 'foxglove.Grid');
  c.send({ op: 'subscribe', subscriptions: [{ id: 1, channelId: ch.id }, { id: 2, channelId: gridCh.id }] });
  await c.waitFor(() => /12 s simulated/.test(live.stdout()), 60000);
  live.proc.kill('SIGINT');
  assert.equal((await live.exited).code, 0, live.stderr());
  const validate = new Ajv({ strict: false }).compile(JSON.parse(ch.schema));
  const msgs = c.data.filter((d) => d.sub === 1).map((d) => JSON.parse(d.payload));
  assert.ok(msgs.length > 0);
  for (const m of msgs) assert.ok(validate(m), JSON.stringify(validate.errors));
  // viewer.jsonl holds them: a goal with a chosen frontier whose cells lie on the map grid.
  const recs = readFileSync(path.join(out, 'viewer.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l))
    .filter((r) => r.kind === 'frontiers');
  const withGoal = recs.filter((r) => r.goal);
  assert.ok(withGoal.length > 0, 'some choice had a goal');
  for (const r of withGoal) {
    const chosen = r.frontiers.filter((f) => f.status === 'chosen');
    assert.equal(chosen.length, 1);
    assert.ok(chosen[0].cells.length > 0);
  }
  const last = msgs[msgs.length - 1];
  assert.equal(last.deletions[0].type, 1); // each message replaces the previous frontiers
  // The grid: valid foxglove.Grid messages, at most one a simulated second (and the end), the
  // last one the cells of viewer.jsonl's last `grid` record.
  const validateGrid = new Ajv({ strict: false }).compile(JSON.parse(gridCh.schema));
  const grids = c.data.filter((d) => d.sub === 2).map((d) => JSON.parse(d.payload));
  assert.ok(grids.length >= 5 && grids.length <= 14, `${grids.length} grid messages in 12 s`);
  for (const g of grids) assert.ok(validateGrid(g), JSON.stringify(validateGrid.errors));
  const rec = readFileSync(path.join(out, 'viewer.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l))
    .filter((r) => r.kind === 'grid').pop();
  const want = [];
  for (const [, s, n] of rec.rle.matchAll(/([ufo])(\d+)/g)) for (let i = 0; i < Number(n); i++) want.push(s === 'f' ? 0 : s === 'o' ? 100 : -1);
  const lastGrid = grids[grids.length - 1];
  assert.equal(lastGrid.column_count, rec.width);
  assert.deepEqual([...new Int8Array(Buffer.from(lastGrid.data, 'base64'))], want);
});
