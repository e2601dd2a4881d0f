// The 2D view: grids as images (truth, the robots' occupancy grids, point maps), radio links, frontiers and goals, routes, trails, bodies,
// estimates, on one canvas. World x east,
// y north (up on screen); the view fits the world's bounds, or follows the selected robot.

const BACKGROUND = '#f3f1ec';

export function robotColor(i) {
  const palette = ['#d62728', '#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2'];
  return palette[i % palette.length];
}

// A grid drawn once into an offscreen canvas; occupied cells in `occupied`, free in `free`
// (null: transparent), unknown transparent.
function gridImage(grid, occupied, free) {
  const c = document.createElement('canvas');
  c.width = grid.width;
  c.height = grid.height;
  const ctx = c.getContext('2d');
  const img = ctx.createImageData(grid.width, grid.height);
  for (let y = 0; y < grid.height; y++) {
    for (let x = 0; x < grid.width; x++) {
      const v = grid.cells[y * grid.width + x];
      const col = v >= 50 ? occupied : v === 0 ? free : null;
      if (!col) continue;
      const o = ((grid.height - 1 - y) * grid.width + x) * 4; // grid row 0 is the south edge
      img.data.set(col, o);
    }
  }
  ctx.putImageData(img, 0, 0);
  return c;
}

function hexCss(hex, a) {
  const [r, g, b] = hexRgba(hex, 0);
  return `rgba(${r}, ${g}, ${b}, ${a})`;
}

function hexRgba(hex, a) {
  const n = parseInt(hex.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255, a];
}

export class View2D {
  constructor(canvas, state) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.state = state;
    this.images = new Map(); // grid key -> {grid, image}
    this.scale = 1;
    this.ox = 0;
    this.oy = 0;
  }

  image(key, grid, occupied, free) {
    const cached = this.images.get(key);
    if (cached && cached.grid === grid) return cached.image;
    const image = gridImage(grid, occupied, free);
    this.images.set(key, { grid, image });
    return image;
  }

  bounds() {
    const w = this.state.grids.get('world');
    if (w) return { x0: w.x0, y0: w.y0, x1: w.x0 + w.width * w.cell, y1: w.y0 + w.height * w.cell };
    const b = { x0: -1, y0: -1, x1: 1, y1: 1 };
    for (const p of this.state.poses.values()) {
      if (!p.truth) continue;
      b.x0 = Math.min(b.x0, p.truth.x - 0.5);
      b.x1 = Math.max(b.x1, p.truth.x + 0.5);
      b.y0 = Math.min(b.y0, p.truth.y - 0.5);
      b.y1 = Math.max(b.y1, p.truth.y + 0.5);
    }
    return b;
  }

  fit() {
    const { canvas, state } = this;
    const b = this.bounds();
    let cx = (b.x0 + b.x1) / 2;
    let cy = (b.y0 + b.y1) / 2;
    let span = Math.max(b.x1 - b.x0, b.y1 - b.y0) * 1.04;
    const sel = state.poses.get(state.selected);
    if (state.follow && sel?.truth) {
      cx = sel.truth.x;
      cy = sel.truth.y;
      span /= 2.5;
    }
    this.scale = Math.min(canvas.width, canvas.height) / span;
    this.ox = canvas.width / 2 - cx * this.scale;
    this.oy = canvas.height / 2 + cy * this.scale;
  }

  /// Canvas pixel of a world point (m).
  toCanvas(x, y) {
    return [this.ox + x * this.scale, this.oy - y * this.scale];
  }

  drawGrid(key, grid, occupied, free) {
    const img = this.image(key, grid, occupied, free);
    const [px, py] = this.toCanvas(grid.x0, grid.y0 + grid.height * grid.cell);
    this.ctx.drawImage(img, px, py, grid.width * grid.cell * this.scale, grid.height * grid.cell * this.scale);
  }

  draw() {
    const { ctx, canvas, state } = this;
    const L = state.layers;
    this.fit();
    ctx.imageSmoothingEnabled = false;
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    const world = state.grids.get('world');
    if (L.truth && world) this.drawGrid('world', world, [40, 40, 40, 255], [255, 255, 255, 255]);
    // Occupancy-grid robots' beliefs: free light, occupied dark (in the robot's hue), unknown
    // transparent; under the point maps, routes and bodies.
    if (L.grid)
      state.robots.forEach((name, i) => {
        const g = state.grids.get(`grid:${name}`);
        if (!g) return;
        const [r, gr, b] = hexRgba(robotColor(i), 0);
        const light = (v) => Math.round(v + (255 - v) * 0.75);
        this.drawGrid(`grid:${name}`, g, [Math.round(r * 0.35), Math.round(gr * 0.35), Math.round(b * 0.35), 235],
          [light(r), light(gr), light(b), 150]);
      });
    if (L.team && state.grids.get('team'))
      this.drawGrid('team', state.grids.get('team'), [120, 60, 170, 200], null);
    if (L.maps)
      state.robots.forEach((name, i) => {
        const g = state.grids.get(name);
        if (g) this.drawGrid(name, g, hexRgba(robotColor(i), 170), null);
      });
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    if (L.trails)
      state.robots.forEach((name, i) => {
        const trail = state.trails.get(name);
        if (!trail || trail.length < 2) return;
        ctx.strokeStyle = robotColor(i);
        ctx.globalAlpha = 0.45;
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        trail.forEach(([x, y], k) => (k ? ctx.lineTo(...this.toCanvas(x, y)) : ctx.moveTo(...this.toCanvas(x, y))));
        ctx.stroke();
        ctx.globalAlpha = 1;
      });
    if (L.rays)
      state.robots.forEach((name, i) => {
        const scan = state.rays.get(name);
        if (!scan) return;
        ctx.strokeStyle = robotColor(i);
        ctx.globalAlpha = 0.5;
        ctx.lineWidth = 1;
        ctx.beginPath();
        for (const [x0, y0, x1, y1] of scan) {
          ctx.moveTo(...this.toCanvas(x0, y0));
          ctx.lineTo(...this.toCanvas(x1, y1));
        }
        ctx.stroke();
        ctx.globalAlpha = 1;
      });
    if (L.topology && state.topology.length) {
      ctx.strokeStyle = 'rgba(70, 110, 230, 0.55)';
      ctx.lineWidth = 1.5;
      ctx.setLineDash([6, 4]);
      ctx.beginPath();
      for (const [x0, y0, x1, y1] of state.topology) {
        ctx.moveTo(...this.toCanvas(x0, y0));
        ctx.lineTo(...this.toCanvas(x1, y1));
      }
      ctx.stroke();
      ctx.setLineDash([]);
    }
    if (L.frontiers)
      state.robots.forEach((name, i) => {
        const f = state.frontiers.get(name);
        if (!f) return;
        for (const fr of f.frontiers) {
          ctx.fillStyle = fr.status === 'chosen' ? 'rgba(20, 180, 60, 0.85)'
            : fr.status === 'candidate' ? hexCss(robotColor(i), 0.55) : 'rgba(128, 128, 128, 0.45)';
          const s = Math.max(2, fr.cell * this.scale);
          for (const [x, y] of fr.cells) {
            const [px, py] = this.toCanvas(x, y);
            ctx.fillRect(px - s / 2, py - s / 2, s, s);
          }
        }
        if (f.goal) {
          const [gx, gy] = this.toCanvas(f.goal[0], f.goal[1]);
          ctx.strokeStyle = '#d0109a';
          ctx.lineWidth = 2;
          ctx.beginPath();
          ctx.arc(gx, gy, Math.max(5, 0.06 * this.scale), 0, 2 * Math.PI);
          ctx.moveTo(gx - 4, gy);
          ctx.lineTo(gx + 4, gy);
          ctx.moveTo(gx, gy - 4);
          ctx.lineTo(gx, gy + 4);
          ctx.stroke();
        }
      });
    if (L.routes)
      state.robots.forEach((name, i) => {
        const lines = state.routes.get(name);
        if (!lines) return;
        lines.forEach((line, k) => {
          ctx.strokeStyle = k === 0 ? '#999' : robotColor(i);
          ctx.setLineDash(k === 0 ? [4, 4] : []);
          ctx.lineWidth = k === 0 ? 1.5 : 2.5;
          ctx.beginPath();
          line.points.forEach((p, j) => (j ? ctx.lineTo(...this.toCanvas(p.x, p.y)) : ctx.moveTo(...this.toCanvas(p.x, p.y))));
          ctx.stroke();
        });
        ctx.setLineDash([]);
      });
    const r = state.robotRadius * this.scale;
    state.robots.forEach((name, i) => {
      const p = state.poses.get(name);
      if (!p) return;
      const color = robotColor(i);
      if (L.estimates && p.est) {
        const [x, y] = this.toCanvas(p.est.x, p.est.y);
        ctx.strokeStyle = color;
        ctx.lineWidth = 1.5;
        ctx.setLineDash([3, 3]);
        ctx.beginPath();
        ctx.arc(x, y, r, 0, 2 * Math.PI);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      if (L.bodies && p.truth) {
        const [x, y] = this.toCanvas(p.truth.x, p.truth.y);
        ctx.fillStyle = color;
        ctx.beginPath();
        ctx.arc(x, y, r, 0, 2 * Math.PI);
        ctx.fill();
        ctx.strokeStyle = name === state.selected ? '#000' : '#fff';
        ctx.lineWidth = name === state.selected ? 2.5 : 1;
        ctx.stroke();
        ctx.strokeStyle = '#fff';
        ctx.lineWidth = Math.max(1.5, r / 4);
        ctx.beginPath();
        ctx.moveTo(x, y);
        ctx.lineTo(x + Math.cos(p.truth.yaw) * r, y - Math.sin(p.truth.yaw) * r);
        ctx.stroke();
      }
    });
  }

  /// The robot whose body is under a canvas pixel, or null.
  pick(px, py) {
    let best = null;
    let bestD = Infinity;
    for (const [name, p] of this.state.poses) {
      if (!p.truth) continue;
      const [x, y] = this.toCanvas(p.truth.x, p.truth.y);
      const d = Math.hypot(px - x, py - y);
      if (d < bestD && d <= Math.max(8, this.state.robotRadius * this.scale * 1.5)) {
        best = name;
        bestD = d;
      }
    }
    return best;
  }
}
