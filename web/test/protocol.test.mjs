// foxglove.websocket.v1 as a Node client sees it: the server's info and channels, every topic's
// messages validated against the JSON Schema the server advertised, poses against
// trajectory.csv, playback control; then the security rules: path traversal, methods, client
// and message bounds, malformed and oversized frames, a client that never reads.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync, cpSync, symlinkSync, mkdirSync, statSync } from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import Ajv from 'ajv';
import WebSocket from 'ws';
import { teamRun, startServer, connect, readTrajectory, outDir, cli } from './helpers.mjs';

let run;
let srv;
let traj;

before(async () => {
  // A copy of the team run with symlinks pointing out of it (and one pointing inside).
  const team = teamRun();
  run = path.join(outDir, `run-security-${process.pid}`);
  cpSync(team, run, { recursive: true });
  mkdirSync(path.join(outDir, 'outside'), { recursive: true });
  writeFileSync(path.join(outDir, 'outside', 'secret.txt'), 'SECRET\n');
  symlinkSync(path.join(outDir, 'outside', 'secret.txt'), path.join(run, 'leak.txt'));
  symlinkSync(path.join(outDir, 'outside'), path.join(run, 'leakdir'));
  symlinkSync('/etc/passwd', path.join(run, 'passwd'));
  symlinkSync(path.join(run, 'metrics.json'), path.join(run, 'metrics-link.json'));
  traj = readTrajectory(readFileSync(path.join(run, 'trajectory.csv'), 'utf8'));
  srv = await startServer(run);
});

after(async () => {
  await srv?.stop();
});

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

function subscribeAll(c, base = 1000) {
  c.send({ op: 'subscribe', subscriptions: c.channels.map((ch) => ({ id: base + ch.id, channelId: ch.id })) });
  return new Map(c.channels.map((ch) => [base + ch.id, ch]));
}

function poseOf(payload) {
  const m = JSON.parse(payload);
  const q = m.pose.orientation;
  return [m.pose.position.x, m.pose.position.y, 2 * Math.atan2(q.z, q.w)];
}

test('serverInfo and advertise describe the run', async () => {
  const c = await connect(srv.ws);
  assert.equal(c.ws.protocol, 'foxglove.websocket.v1');
  assert.equal(c.info.op, 'serverInfo');
  assert.ok(c.info.capabilities.includes('time'));
  assert.equal(c.info.metadata.robots, 'r0,r1,r2');
  const topics = c.channels.map((ch) => ch.topic).sort();
  const expected = ['/events', '/team/map', '/team/topology', '/world/map'];
  for (const r of ['r0', 'r1', 'r2'])
    for (const t of ['tf', 'true_pose', 'estimated_pose', 'map', 'route', 'rays']) expected.push(`/${r}/${t}`);
  assert.deepEqual(topics, expected.sort());
  const ajv = new Ajv({ strict: false });
  for (const ch of c.channels) {
    assert.equal(ch.encoding, 'json');
    assert.equal(ch.schemaEncoding, 'jsonschema');
    assert.ok(ch.schemaName.startsWith('foxglove.'));
    assert.doesNotThrow(() => ajv.compile(JSON.parse(ch.schema)), ch.topic);
  }
  c.ws.close();
});

test('every topic delivers messages that match its advertised schema', async () => {
  const c = await connect(srv.ws);
  const subs = subscribeAll(c);
  const end = Number(c.info.metadata.endTime);
  // Play the whole run fast: every message of every topic passes by.
  c.send({ op: 'playbackControl', playing: true, speed: 2000, requestId: 'go' });
  await c.waitFor(() => c.states.some((s) => s.ended), 20000);
  await sleep(200);
  const ajv = new Ajv({ strict: false });
  const validators = new Map(c.channels.map((ch) => [ch.id, ajv.compile(JSON.parse(ch.schema))]));
  const seen = new Map();
  let lastTime = -1n;
  for (const d of c.data) {
    const ch = subs.get(d.sub);
    assert.ok(ch, `unknown subscription ${d.sub}`);
    const msg = JSON.parse(d.payload);
    const ok = validators.get(ch.id)(msg);
    assert.ok(ok, `${ch.topic}: ${JSON.stringify(validators.get(ch.id).errors)}`);
    assert.ok(d.t <= BigInt(end), `${ch.topic} time ${d.t} after the end ${end}`);
    seen.set(ch.topic, (seen.get(ch.topic) ?? 0) + 1);
  }
  for (const ch of c.channels) assert.ok(seen.get(ch.topic) > 0, `no message on ${ch.topic}`);
  // Time messages go forwards and end at the run's end.
  for (const t of c.times) {
    assert.ok(t >= lastTime);
    lastTime = t;
  }
  assert.equal(lastTime, BigInt(end));
  // Every line of events.jsonl arrived once, in time order, on /events.
  const lines = readFileSync(path.join(run, 'events.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
  const eventsSub = [...subs].find(([, ch]) => ch.topic === '/events')[0];
  const logs = c.data.filter((d) => d.sub === eventsSub).map((d) => JSON.parse(d.payload));
  assert.equal(logs.length, lines.length);
  assert.deepEqual(logs.map((l) => l.line).sort((a, b) => a - b), lines.map((_, i) => i + 1));
  for (const l of logs) {
    const e = lines[l.line - 1];
    assert.equal(l.name, e.robot);
    assert.ok(Math.abs(l.timestamp.sec + l.timestamp.nsec * 1e-9 - e.t_s) < 1e-9);
    assert.ok(l.message.startsWith(e.kind));
  }
  c.ws.close();
});

test('grids decode to their cells: ground truth and the robots\' maps', async () => {
  const c = await connect(srv.ws);
  const subs = subscribeAll(c, 2000);
  c.send({ op: 'playbackControl', seekTime: Number(c.info.metadata.endTime), requestId: 'end' });
  await c.waitFor(() => c.states.some((s) => s.requestId === 'end'));
  const grids = new Map();
  for (const d of c.data) {
    const ch = subs.get(d.sub);
    if (ch.schemaName === 'foxglove.Grid') grids.set(ch.topic, JSON.parse(d.payload));
  }
  assert.deepEqual([...grids.keys()].sort(), ['/r0/map', '/r1/map', '/r2/map', '/team/map', '/world/map']);
  for (const [topic, g] of grids) {
    const cells = Buffer.from(g.data, 'base64');
    assert.equal(cells.length % g.row_stride, 0, topic);
    assert.equal(g.row_stride, g.column_count * g.cell_stride, topic);
    const values = new Set([...cells].map((v) => (v << 24) >> 24));
    if (topic === '/world/map') assert.deepEqual([...values].sort((a, b) => a - b), [0, 100]);
    else assert.deepEqual([...values].sort((a, b) => a - b), [-1, 100], topic); // points: occupied or unknown
  }
  // The robot's map: each occupied cell holds at least one of its obstacle points.
  const g = grids.get('/r0/map');
  const cells = Buffer.from(g.data, 'base64');
  const pts = readFileSync(path.join(run, 'points_r0.csv'), 'utf8').trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
  const hit = new Set(pts.map(([x, y]) => Math.floor((y - g.pose.position.y) / g.cell_size.y) * g.column_count + Math.floor((x - g.pose.position.x) / g.cell_size.x)));
  let occupied = 0;
  cells.forEach((v, i) => {
    if (v === 100) {
      occupied++;
      assert.ok(hit.has(i), `occupied cell ${i} holds no point`);
    }
  });
  assert.equal(occupied, hit.size);
  c.ws.close();
});

test('seeking gives the recorded pose, and between samples the interpolated one', async () => {
  const c = await connect(srv.ws);
  const subs = subscribeAll(c, 3000);
  await sleep(200); // the subscriptions' first messages are in
  const subOf = (topic) => [...subs].find(([, ch]) => ch.topic === topic)[0];
  for (const robot of ['r0', 'r2']) {
    const rows = traj[robot];
    const k = Math.floor(rows.length * 0.37);
    const [t0, x0, y0, yaw0] = rows[k];
    const [t1, x1, y1] = rows[k + 1];
    for (const [t, want] of [[t0, [x0, y0, yaw0]], [(t0 + t1) / 2, [(x0 + x1) / 2, (y0 + y1) / 2]]]) {
      const id = `seek-${robot}-${t}`;
      c.data.length = 0;
      c.send({ op: 'playbackControl', seekTime: Math.round(t * 1e9), requestId: id });
      await c.waitFor(() => c.states.some((s) => s.requestId === id));
      const d = c.data.findLast((m) => m.sub === subOf(`/${robot}/true_pose`));
      assert.ok(d, 'a pose after the seek');
      assert.equal(d.t, BigInt(Math.round(t * 1e9)));
      const got = poseOf(d.payload);
      assert.ok(Math.abs(got[0] - want[0]) < 1e-6 && Math.abs(got[1] - want[1]) < 1e-6, `${robot} at ${t}: ${got} vs ${want}`);
      if (want.length === 3) assert.ok(Math.abs(Math.atan2(Math.sin(got[2] - want[2]), Math.cos(got[2] - want[2]))) < 1e-6);
    }
  }
  c.ws.close();
});

test('play, pause and speed drive the clock', async () => {
  const c = await connect(srv.ws);
  c.send({ op: 'playbackControl', seekTime: 0, playing: true, speed: 20, requestId: 'p' });
  await c.waitFor(() => c.times.length > 0 && c.times.at(-1) > 2_000_000_000n);
  assert.ok(c.states.find((s) => s.requestId === 'p').playing);
  c.send({ op: 'playbackControl', playing: false, requestId: 'stop' });
  await c.waitFor(() => c.states.some((s) => s.requestId === 'stop'));
  const stopped = c.states.find((s) => s.requestId === 'stop');
  assert.equal(stopped.playing, false);
  assert.equal(stopped.speed, 20);
  const n = c.times.length;
  await sleep(300);
  assert.ok(c.times.slice(n).every((t) => t === BigInt(stopped.currentTime)), 'paused clock does not move');
  c.ws.close();
});

test('recorded rays start on the robot; recorded maps grow over the run', async () => {
  const c = await connect(srv.ws);
  const subs = subscribeAll(c, 7000);
  const subOf = (topic) => [...subs].find(([, ch]) => ch.topic === topic)[0];
  const radius = Number(c.info.metadata.robotRadius);
  const occupiedAt = async (tS) => {
    const id = `grow-${tS}`;
    c.data.length = 0;
    c.send({ op: 'playbackControl', seekTime: Math.round(tS * 1e9), requestId: id });
    await c.waitFor(() => c.states.some((s) => s.requestId === id));
    const g = c.data.findLast((d) => d.sub === subOf('/r0/map'));
    const rays = c.data.findLast((d) => d.sub === subOf('/r0/rays'));
    const cells = g ? Buffer.from(JSON.parse(g.payload).data, 'base64') : Buffer.alloc(0);
    return { occupied: [...cells].filter((v) => v === 100).length, rays: rays && JSON.parse(rays.payload) };
  };
  await sleep(200);
  const early = await occupiedAt(5);
  const late = await occupiedAt(100);
  assert.ok(early.occupied > 0 && late.occupied > early.occupied, `${early.occupied} then ${late.occupied} cells`);
  // Rays at t = 100 s: pairs of points, each pair starting within the body of r0 at that time.
  const rows = traj.r0;
  const tRay = late.rays.entities[0].timestamp.sec + late.rays.entities[0].timestamp.nsec * 1e-9;
  const row = rows.reduce((a, b) => (Math.abs(b[0] - tRay) < Math.abs(a[0] - tRay) ? b : a));
  const pts = late.rays.entities[0].lines[0].points;
  assert.equal(late.rays.entities[0].lines[0].type, 2); // LINE_LIST
  assert.ok(pts.length >= 2 && pts.length % 2 === 0);
  for (let i = 0; i < pts.length; i += 2)
    assert.ok(Math.hypot(pts[i].x - row[1], pts[i].y - row[2]) <= radius + 0.01, `ray ${i / 2} starts on the robot`);
  c.ws.close();
});

// ---- security -----------------------------------------------------------------------------

// A raw HTTP/1.1 request, so that the target reaches the server exactly as written.
function rawGet(target, method = 'GET') {
  return new Promise((resolve, reject) => {
    const s = net.connect(srv.port, '127.0.0.1', () => {
      s.write(`${method} ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n`);
    });
    let buf = '';
    s.on('data', (d) => { buf += d; });
    s.on('end', () => resolve({ status: Number(buf.split(' ')[1]), body: buf.slice(buf.indexOf('\r\n\r\n') + 4) }));
    s.on('error', reject);
  });
}

test('HTTP serves the page and the run directory, read-only, and nothing else', async () => {
  assert.equal((await rawGet('/')).status, 200);
  const metrics = await rawGet('/run/metrics.json');
  assert.equal(metrics.status, 200);
  assert.equal(metrics.body, readFileSync(path.join(run, 'metrics.json'), 'utf8'));
  assert.equal((await rawGet('/run/metrics-link.json')).status, 200); // a symlink that stays inside
  for (const target of [
    '/../../../../etc/passwd', '/run/../../../../etc/passwd', '/run/%2e%2e/%2e%2e/%2e%2e/etc/passwd',
    '/run/%2E%2E%2F%2E%2E%2F%2E%2E%2Fetc%2Fpasswd', '/%2e%2e/%2e%2e/etc/passwd', '/run/..%5c..%5cetc%5cpasswd',
    '/run//etc/passwd', '/run/%2fetc%2fpasswd', '/run/leak.txt', '/run/leakdir/secret.txt', '/run/passwd',
    '/run/', '/run', '/run/plots', '/run/plots/', '/run/%00metrics.json', '/run/metrics.json%00.html',
    '/run/.', '/run/./metrics.json', '/run/%zz', '/../run/metrics.json', 'etc/passwd',
  ]) {
    const r = await rawGet(target);
    assert.ok(r.status === 404 || r.status === 400, `${target}: ${r.status}`);
    assert.ok(!r.body.includes('root:') && !r.body.includes('SECRET'), target);
  }
  const before = statSync(path.join(run, 'metrics.json')).mtimeMs;
  for (const m of ['POST', 'PUT', 'DELETE', 'PATCH']) assert.equal((await rawGet('/run/metrics.json', m)).status, 405, m);
  assert.equal(statSync(path.join(run, 'metrics.json')).mtimeMs, before);
});

test('a WebSocket without the foxglove subprotocol is refused', async () => {
  const ws = new WebSocket(srv.ws, ['something-else']);
  const status = await new Promise((resolve) => {
    ws.on('unexpected-response', (_req, res) => resolve(res.statusCode));
    ws.on('open', () => resolve('open'));
  });
  assert.equal(status, 400);
});

test('malformed and oversized messages close only their own connection', async () => {
  const good = await connect(srv.ws);
  const cases = [
    [(c) => c.send('this is not json'), 1008],
    [(c) => c.send({ op: 'subscribe', subscriptions: 'all' }), 1008],
    [(c) => c.send({ op: 'playbackControl', seekTime: 'soon' }), 1008],
    [(c) => c.ws.send(Buffer.from([1, 2, 3])), 1003],
    [(c) => c.send('x'.repeat(200 * 1024)), 1009],
  ];
  for (const [act, code] of cases) {
    const bad = await connect(srv.ws);
    act(bad);
    await bad.waitFor(() => bad.closed);
    assert.equal(bad.closed.code, code);
  }
  // A frame that breaks the WebSocket framing itself (reserved opcode 0x3), on a raw socket.
  const raw = await new Promise((resolve) => {
    const s = net.connect(srv.port, '127.0.0.1', () => {
      s.write('GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n' +
        'Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n' +
        'Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n');
    });
    let upgraded = false;
    s.on('data', (d) => {
      if (!upgraded && d.toString().startsWith('HTTP/1.1 101')) {
        upgraded = true;
        s.write(Buffer.from([0x83, 0x80, 1, 2, 3, 4])); // FIN + opcode 3, masked, empty
      }
    });
    s.on('close', () => resolve(upgraded));
  });
  assert.equal(raw, true, 'the raw client was upgraded, then closed');
  // The good client still works.
  good.send({ op: 'playbackControl', seekTime: 1e9, requestId: 'still-here' });
  await good.waitFor(() => good.states.some((s) => s.requestId === 'still-here'));
  assert.equal(good.closed, null);
  good.ws.close();
});

test('a client that never reads is dropped; the others keep going', async () => {
  const stuck = await connect(srv.ws);
  subscribeAll(stuck, 5000);
  await sleep(100);
  stuck.ws._socket.pause(); // stop reading: the server's queue for it can only grow
  const end = Number(stuck.info.metadata.endTime);
  const other = await connect(srv.ws);
  let requests = 0;
  // Each seek makes the server queue the state of every topic for the stuck client.
  for (let i = 0; i < 400 && !/dropped/.test(srv.stderr()); i++) {
    for (let k = 0; k < 20; k++, requests++) stuck.send({ op: 'playbackControl', seekTime: ((i * 20 + k) % 97) / 97 * end });
    await sleep(10);
  }
  assert.match(srv.stderr(), /dropped/);
  stuck.ws._socket.resume();
  await stuck.waitFor(() => stuck.closed, 20000);
  assert.ok(stuck.data.length < requests * stuck.channels.length, 'it did not get everything it asked for');
  other.send({ op: 'playbackControl', seekTime: 2e9, requestId: 'alive' });
  await other.waitFor(() => other.states.some((s) => s.requestId === 'alive'));
  other.ws.close();
});

test('at most 16 clients at once; the next is refused until one leaves', async () => {
  // Earlier tests' connections may still be closing: wait for room rather than for a time.
  const connectWhenFree = async () => {
    for (let i = 0; ; i++) {
      try {
        return await connect(srv.ws);
      } catch (e) {
        if (i > 100 || !/503/.test(e.message)) throw e;
        await sleep(100);
      }
    }
  };
  const clients = [];
  for (let i = 0; i < 16; i++) clients.push(await connectWhenFree());
  const refused = await new Promise((resolve) => {
    const ws = new WebSocket(srv.ws, ['foxglove.websocket.v1']);
    ws.on('unexpected-response', (_req, res) => resolve(res.statusCode));
    ws.on('open', () => resolve('open'));
  });
  assert.equal(refused, 503);
  clients.pop().ws.close();
  const again = await connectWhenFree();
  assert.ok(again.info);
  for (const c of [...clients, again]) c.ws.close();
  for (const c of [...clients, again]) await c.waitFor(() => c.closed);
  await sleep(200);
});

test('the server binds to loopback unless told, and warns when told otherwise', () => {
  assert.match(srv.url, /^http:\/\/127\.0\.0\.1:/);
  // 192.0.2.1 is a documentation address (RFC 5737) no interface has: the warning is printed,
  // then binding fails, so nothing listens and no traffic is sent.
  const r = spawnSync(cli, ['serve', run, '--bind', '192.0.2.1', '--port', '0'], { encoding: 'utf8', timeout: 20000 });
  assert.match(r.stderr, /WARNING: listening on 192\.0\.2\.1, not loopback/);
  assert.equal(r.status, 2);
});

