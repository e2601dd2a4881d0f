// swarmmap's viewer page: connects to the server it was loaded from over the Foxglove WebSocket
// protocol, keeps the latest state of every topic and draws it in 2D and 3D at display rate.
import { FoxgloveClient, decodeGrid, yawOf } from './client.js';
import { View2D } from './view2d.js';

const $ = (id) => document.getElementById(id);

const state = {
  robots: [],
  robotRadius: 0.05,
  selected: null,
  follow: false,
  time: 0, // ns
  start: 0,
  end: 1,
  playing: false,
  speed: 1,
  grids: new Map(), // 'world' | 'team' | robot -> decoded grid
  poses: new Map(), // robot -> {truth, est}
  routes: new Map(), // robot -> [line, line]
  routesVersion: 0,
  rays: new Map(), // robot -> [[x0, y0, x1, y1], ...]
  frontiers: new Map(), // robot -> {frontiers: [{status, cells: [[x, y], ...], cell}], goal: [x, y] | null}
  topology: [], // [[x0, y0, x1, y1], ...] radio links
  live: false, // the server runs the simulation now
  following: false,
  trails: new Map(), // robot -> [[x, y], ...] true positions since the last seek
  log: [],
  metrics: null,
  layers: { truth: true, grid: true, maps: true, team: true, bodies: true, estimates: true, routes: true, trails: true, rays: true, frontiers: true, topology: true },
  dirty: true,
};

const LAYER_NAMES = {
  truth: 'truth map', grid: 'robot grids', maps: 'robot maps', team: 'merged map', bodies: 'bodies',
  estimates: 'estimates', routes: 'routes', trails: 'trails', rays: 'rays', frontiers: 'frontiers',
  topology: 'radio links',
};

const view2d = new View2D($('map2d'), state);
const params = new URLSearchParams(location.search);
// The 3D view (three.js, most of the code) loads after the 2D view is up, so that the page is
// usable before it is parsed; ?3d=0 leaves it out.
let view3d = { ok: false, draw() {} };
let view3dLoaded = params.get('3d') === '0';
function load3d() {
  if (view3dLoaded) return;
  import('./view3d.js').then(({ View3D }) => {
    view3d = new View3D($('view3d'), state);
    view3dLoaded = true;
    state.dirty3d = true;
  });
}
const stats = { frameTimes: [], drawTimes: [], loadedAt: null, frames: 0 };

function robotOf(topic) {
  const m = /^\/([^/]+)\/([a-z_]+)$/.exec(topic);
  return m && m[1] !== 'world' && m[1] !== 'team' ? [m[1], m[2]] : [null, null];
}

function onMessage(channel, msg) {
  const topic = channel.topic;
  if (topic === '/world/map') state.grids.set('world', decodeGrid(msg));
  else if (topic === '/team/map') state.grids.set('team', decodeGrid(msg));
  else if (topic === '/events') addLog(msg);
  else if (topic === '/team/topology') {
    const segs = [];
    for (const e of msg.entities)
      for (const line of e.lines)
        for (let i = 0; i + 1 < line.points.length; i += 2) {
          const [a, b] = [line.points[i], line.points[i + 1]];
          segs.push([a.x, a.y, b.x, b.y]);
        }
    state.topology = segs;
  }
  else {
    const [robot, kind] = robotOf(topic);
    if (!robot) return;
    const p = state.poses.get(robot) ?? {};
    if (kind === 'true_pose') {
      p.truth = { x: msg.pose.position.x, y: msg.pose.position.y, yaw: yawOf(msg.pose.orientation) };
      const trail = state.trails.get(robot) ?? [];
      const last = trail[trail.length - 1];
      if (!last || Math.hypot(last[0] - p.truth.x, last[1] - p.truth.y) > 0.005) trail.push([p.truth.x, p.truth.y]);
      state.trails.set(robot, trail);
    } else if (kind === 'estimated_pose') {
      p.est = { x: msg.pose.position.x, y: msg.pose.position.y, yaw: yawOf(msg.pose.orientation) };
    } else if (kind === 'map') {
      state.grids.set(robot, decodeGrid(msg));
    } else if (kind === 'grid') {
      state.grids.set(`grid:${robot}`, decodeGrid(msg)); // an occupancy-grid robot's belief
    } else if (kind === 'route') {
      state.routes.set(robot, msg.entities.flatMap((e) => e.lines));
      state.routesVersion++;
    } else if (kind === 'frontiers') {
      // One entity per frontier (cells as cubes, its status in the metadata), one for the goal.
      const f = { frontiers: [], goal: null };
      for (const e of msg.entities) {
        const meta = Object.fromEntries((e.metadata ?? []).map((kv) => [kv.key, kv.value]));
        if (meta.goal) {
          const pts = e.lines[0]?.points ?? [];
          if (pts.length) f.goal = [pts.reduce((a, p) => a + p.x, 0) / pts.length, pts.reduce((a, p) => a + p.y, 0) / pts.length];
        } else {
          f.frontiers.push({
            status: meta.status ?? 'candidate',
            cell: e.cubes?.[0]?.size.x ?? 0.05,
            cells: (e.cubes ?? []).map((c) => [c.pose.position.x, c.pose.position.y]),
          });
        }
      }
      state.frontiers.set(robot, f);
    } else if (kind === 'rays') {
      // A SceneUpdate line list: sensor origin, end of the ray, pair after pair (world frame).
      const segs = [];
      for (const e of msg.entities)
        for (const line of e.lines)
          for (let i = 0; i + 1 < line.points.length; i += 2) {
            const [a, b] = [line.points[i], line.points[i + 1]];
            segs.push([a.x, a.y, b.x, b.y]);
          }
      state.rays.set(robot, segs);
    }
    state.poses.set(robot, p);
  }
  state.dirty = true;
}

function addLog(msg) {
  state.log.push(msg);
  if (state.log.length > 200) state.log.splice(0, state.log.length - 200);
  state.logDirty = true;
}

function renderLog() {
  const ol = $('log');
  ol.replaceChildren(...state.log.slice(-100).map((m) => {
    const li = document.createElement('li');
    const t = m.timestamp.sec + m.timestamp.nsec * 1e-9;
    li.textContent = `${t.toFixed(2).padStart(7)} ${m.name} ${m.message}`;
    if (m.level >= 3) li.classList.add('warn');
    if (m.name === state.selected) li.classList.add('sel');
    return li;
  }));
  ol.scrollTop = ol.scrollHeight;
  state.logDirty = false;
}

function renderMetrics() {
  const body = $('metrics').tBodies[0];
  const r = state.metrics?.robots?.find((x) => x.name === state.selected);
  const rows = [];
  const fmt = (v) => (typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toFixed(3)) : String(v));
  const add = (obj, prefix) => {
    for (const [k, v] of Object.entries(obj ?? {})) {
      if (k === 'name' || k === 'node_series') continue;
      if (Array.isArray(v)) rows.push([prefix + k, v.map((e) => e.section ?? JSON.stringify(e)).join(' ')]);
      else if (v && typeof v === 'object') add(v, `${prefix}${k}.`);
      else rows.push([prefix + k, v === null ? '–' : fmt(v)]);
    }
  };
  add(r, '');
  body.replaceChildren(...rows.map(([k, v]) => {
    const tr = document.createElement('tr');
    tr.innerHTML = '<td></td><td></td>';
    tr.cells[0].textContent = k;
    tr.cells[1].textContent = v;
    return tr;
  }));
}

function select(name) {
  state.selected = name;
  $('robot').value = name;
  renderMetrics();
  state.logDirty = true;
  state.dirty = true;
}

function updateClock() {
  const t = (state.time - state.start) * 1e-9;
  $('clock').textContent = `${t.toFixed(1)} s / ${((state.end - state.start) * 1e-9).toFixed(1)} s`;
  if (!state.sliding) $('slider').value = String(Math.round(((state.time - state.start) / Math.max(1, state.end - state.start)) * 1000));
  $('play').textContent = state.playing ? 'Pause' : 'Play';
  $('golive').hidden = !state.live;
  $('golive').classList.toggle('on', state.following);
  if (state.live) $('status').textContent = state.following ? 'live' : 'live (behind)';
}

// Seek clears what depends on history; the server then sends the state at the new time.
function seek(tNs) {
  const t = Math.max(state.start, Math.min(state.end, Math.round(tNs)));
  state.trails.clear();
  state.log = [];
  state.rays.clear();
  state.frontiers.clear();
  state.topology = [];
  for (const k of [...state.grids.keys()]) if (k !== 'world') state.grids.delete(k);
  state.routes.clear();
  state.routesVersion++;
  state.time = t;
  client.control({ seekTime: t, requestId: `seek-${t}` });
  state.dirty = true;
  state.logDirty = true;
}

const wsUrl = params.get('ws') ?? `ws://${location.host}/`;
const client = new FoxgloveClient(wsUrl, {
  open: () => {
    $('status').textContent = 'connected';
  },
  close: () => {
    $('status').textContent = 'disconnected';
  },
  serverInfo: (info) => {
    const md = info.metadata ?? {};
    $('run').textContent = md.run ?? info.name;
    state.robots = (md.robots ?? '').split(',').filter(Boolean);
    state.robotRadius = Number(md.robotRadius ?? 0.05);
    state.start = Number(md.startTime ?? 0);
    state.end = Number(md.endTime ?? 1);
    $('robot').replaceChildren(...state.robots.map((r) => new Option(r, r)));
    if (state.robots.length) select(state.robots[0]);
    state.live = md.live === 'true';
    // Live: follow the run as it goes; replay: start paused at 0 (or playing with ?autoplay=1).
    if (state.live) client.control({ live: true, requestId: 'init' });
    else client.control({ playing: params.get('autoplay') === '1', seekTime: 0, requestId: 'init' });
    updateClock();
  },
  unadvertise: () => {
    // The live run has ended: the finished run is advertised next; start over from its state.
    state.trails.clear();
    state.rays.clear();
    state.frontiers.clear();
    state.topology = [];
    state.routes.clear();
    state.routesVersion++;
    state.log = [];
    state.logDirty = true;
    fetchMetrics();
  },
  playbackState: (s) => {
    state.playing = s.playing;
    state.speed = s.speed;
    state.time = s.currentTime;
    state.start = s.startTime;
    state.end = s.endTime;
    if (s.requestId) state.lastRequest = s.requestId;
    if (state.live && s.live === false) {
      state.live = false;
      $('status').textContent = 'connected: the run has ended (replay)';
    }
    state.following = !!s.following;
    updateClock();
  },
  time: (t) => {
    state.time = t;
    if (state.live && t > state.end) state.end = t; // a live run grows
    updateClock();
  },
  message: onMessage,
});

function fetchMetrics() {
  fetch('/run/metrics.json').then((r) => (r.ok ? r.json() : null)).then((m) => {
    state.metrics = m;
    renderMetrics();
  }).catch(() => {});
}
fetchMetrics(); // a live run has none until it ends

for (const [key, label] of Object.entries(LAYER_NAMES)) {
  const l = document.createElement('label');
  l.innerHTML = `<input type="checkbox" data-layer="${key}" checked> ${label}`;
  l.firstChild.addEventListener('change', (e) => {
    state.layers[key] = e.target.checked;
    state.dirty = true;
  });
  $('layers').append(l);
}
$('play').onclick = () => client.control({ playing: !state.playing, speed: state.speed });
$('golive').onclick = () => client.control({ live: true, requestId: 'golive' });
$('step').onclick = () => seek(state.time + 0.5e9);
$('back').onclick = () => seek(state.time - 0.5e9);
$('speed').onchange = (e) => client.control({ speed: Number(e.target.value) });
$('slider').oninput = () => {
  state.sliding = true;
};
$('slider').onchange = (e) => {
  state.sliding = false;
  seek(state.start + (Number(e.target.value) / 1000) * (state.end - state.start));
};
$('robot').onchange = (e) => select(e.target.value);
$('follow').onchange = (e) => {
  state.follow = e.target.checked;
  state.dirty = true;
};
$('map2d').addEventListener('click', (e) => {
  const rect = e.target.getBoundingClientRect();
  const name = view2d.pick(e.clientX - rect.left, e.clientY - rect.top);
  if (name) select(name);
});
document.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && e.target.tagName !== 'SELECT') {
    e.preventDefault();
    $('play').click();
  }
});

let last = performance.now();
let frameNo = 0;
function frame(now) {
  frameNo++;
  stats.frameTimes.push(now - last);
  if (stats.frameTimes.length > 2000) stats.frameTimes.shift();
  last = now;
  if (state.dirty || state.dirty3d) {
    const t0 = performance.now();
    if (state.dirty) view2d.draw();
    // The 3D view redraws at most every other frame: under a software WebGL (headless Chromium)
    // it is the costliest part of a frame, and the 2D view should keep the display rate.
    state.dirty3d = state.dirty3d || state.dirty;
    if (state.dirty3d && frameNo % 2 === 0) {
      view3d.draw();
      state.dirty3d = false;
    }
    stats.drawTimes.push(performance.now() - t0);
    if (stats.drawTimes.length > 2000) stats.drawTimes.shift();
    state.dirty = false;
    stats.frames++;
    if (!stats.loadedAt && state.grids.get('world') && state.poses.size) {
      stats.loadedAt = performance.now();
      load3d(); // only now: parsing three.js must not delay the first 2D picture
    }
  }
  if (state.logDirty) renderLog();
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

// For the browser tests and for debugging from the console.
window.viewer = {
  state,
  stats,
  view2d,
  has3d: () => view3d.ok,
  view3dLoaded: () => view3dLoaded,
  toCanvas: (x, y) => view2d.toCanvas(x, y),
  seek,
  control: (f) => client.control(f),
};
