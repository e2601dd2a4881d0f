// Shared by the viewer tests: a swarmmap run to serve, `swarmmap serve` on a free loopback
// port, Debian's Chromium through playwright-core, and a Foxglove protocol client.
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync } from 'node:fs';
import path from 'node:path';
import { after } from 'node:test';
import { fileURLToPath } from 'node:url';
import WebSocket from 'ws';

export const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const cli = process.env.SWARMMAP_CLI ?? path.join(repo, 'build', 'swarmmap');
export const outDir = process.env.VIEWER_TEST_OUT ?? path.join(repo, 'build', 'viewer-test-output');
mkdirSync(outDir, { recursive: true });

/// The team demo's run directory, made once per test process (a 3-robot run takes seconds).
export function teamRun() {
  const dir = path.join(outDir, `run-team-map1-${process.pid}`);
  if (!existsSync(path.join(dir, 'metrics.json'))) {
    execFileSync(cli, ['run', path.join(repo, 'scenarios', 'team-map1.yaml'), '--out', dir, '--quiet', '--force'], {
      stdio: ['ignore', 'ignore', 'inherit'],
    });
  }
  return dir;
}

/// Starts `swarmmap serve DIR --port 0` and resolves once it prints its address.
export function startServer(runDir, extra = []) {
  return new Promise((resolve, reject) => {
    const proc = spawn(cli, ['serve', runDir, '--port', '0', ...extra], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error(`serve did not start: ${out} ${err}`)), 20000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        const port = Number(m[1]);
        resolve({ proc, port, url: `http://127.0.0.1:${port}/`, ws: `ws://127.0.0.1:${port}/`, stderr: () => err,
          stop: () => new Promise((r) => { proc.once('exit', r); proc.kill('SIGTERM'); }) });
      }
    });
    proc.stderr.on('data', (d) => { err += d; });
    proc.once('exit', (code) => { clearTimeout(timer); reject(new Error(`serve exited ${code}: ${err}`)); });
  });
}

export const chromiumArgs = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

export async function launchChromium(userDataTag) {
  const { chromium } = await import('playwright-core');
  const userDataDir = path.join(outDir, `chromium-profile-${userDataTag}-${process.pid}`);
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: chromiumArgs,
    viewport: { width: 1220, height: 860 },
  });
  return context;
}

/// trajectory.csv as {robot: [[t, x, y, yaw], ...]} (true pose).
export function readTrajectory(text) {
  const rows = {};
  for (const line of text.trim().split('\n').slice(1)) {
    const f = line.split(',');
    (rows[f[1]] ??= []).push([Number(f[0]), Number(f[2]), Number(f[3]), Number(f[4])]);
  }
  return rows;
}

/// A foxglove.websocket.v1 client for tests: collects serverInfo, advertise, status, data.
export function connect(url, options = {}) {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, ['foxglove.websocket.v1'], options);
    const c = { ws, info: null, channels: [], statuses: [], states: [], data: [], times: [], closed: null };
    ws.on('message', (data, isBinary) => {
      if (!isBinary) {
        const m = JSON.parse(data.toString());
        if (m.op === 'serverInfo') c.info = m;
        else if (m.op === 'advertise') { c.channels.push(...m.channels); resolve(c); }
        else if (m.op === 'status') c.statuses.push(m);
        else if (m.op === 'playbackState') c.states.push(m);
        return;
      }
      const op = data.readUInt8(0);
      if (op === 1) c.data.push({ sub: data.readUInt32LE(1), t: data.readBigUInt64LE(5), payload: data.subarray(13).toString() });
      else if (op === 2) c.times.push(data.readBigUInt64LE(1));
    });
    ws.on('close', (code, reason) => { c.closed = { code, reason: reason.toString() }; });
    ws.on('error', (e) => { if (!c.info) reject(e); });
    c.send = (o) => ws.send(typeof o === 'string' ? o : JSON.stringify(o));
    c.waitFor = async (pred, ms = 10000) => {
      const until = Date.now() + ms;
      while (!pred()) {
        if (Date.now() > until) throw new Error('timed out waiting');
        await new Promise((r) => setTimeout(r, 20));
      }
    };
  });
}

// Live runs serve until Ctrl-C: a test that fails before it sends one must not leave the
// server running (its open pipes would keep the test process alive until ctest's timeout).
const liveProcs = [];
after(() => {
  for (const p of liveProcs) if (p.exitCode === null && p.signalCode === null) p.kill('SIGKILL');
});

/// Starts `swarmmap run SCENARIO --serve --port 0 ...`; resolves once it prints its address.
export function startLive(scenario, out, extra) {
  rmSync(out, { recursive: true, force: true });
  return new Promise((resolve, reject) => {
    const proc = spawn(cli, ['run', scenario, '--out', out, '--quiet', '--serve', '--port', '0', ...extra],
      { stdio: ['ignore', 'pipe', 'pipe'] });
    liveProcs.push(proc);
    let stdout = '';
    let stderr = '';
    const exited = new Promise((r) => proc.once('exit', (code, signal) => r({ code, signal })));
    const timer = setTimeout(() => reject(new Error(`no address: ${stdout} ${stderr}`)), 20000);
    proc.stdout.on('data', (d) => {
      stdout += d;
      const m = /live \(([^)]*)\) at http:\/\/127\.0\.0\.1:(\d+)\//.exec(stdout);
      if (m && !proc.started) {
        proc.started = true;
        clearTimeout(timer);
        const port = Number(m[2]);
        resolve({ proc, port, ws: `ws://127.0.0.1:${port}/`, pace: m[1], exited,
          stdout: () => stdout, stderr: () => stderr });
      }
    });
    proc.stderr.on('data', (d) => { stderr += d; });
    proc.once('exit', (code) => { clearTimeout(timer); if (!proc.started) reject(new Error(`run exited ${code}: ${stderr}`)); });
  });
}

