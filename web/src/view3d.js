// The 3D view (three.js): the workspace's occupied cells as blocks, the robots as cylinders, the
// routes as lines, under an orbiting camera. Rebuilt only when a grid or route changes.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { robotColor } from './view2d.js';

export class View3D {
  constructor(canvas, state) {
    this.state = state;
    this.ok = false;
    try {
      this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
    } catch (e) {
      return; // no WebGL: the 2D view still works
    }
    this.ok = true;
    this.renderer.setPixelRatio(1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#e8eef3');
    this.camera = new THREE.PerspectiveCamera(45, canvas.width / canvas.height, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, canvas);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    this.static = new THREE.Group();
    this.scene.add(this.static);
    this.bodies = new Map();
    this.routeLines = new THREE.Group();
    this.scene.add(this.routeLines);
    this.builtWorld = null;
    this.builtRoutes = null;
  }

  buildWorld(grid) {
    this.static.clear();
    const w = grid.width * grid.cell;
    const h = grid.height * grid.cell;
    const floor = new THREE.Mesh(
      new THREE.PlaneGeometry(w, h),
      new THREE.MeshLambertMaterial({ color: '#ffffff' }),
    );
    floor.position.set(grid.x0 + w / 2, grid.y0 + h / 2, 0);
    this.static.add(floor);
    // Occupied cells merged into horizontal runs: one block per run keeps the instance count (and
    // a software WebGL's work) low.
    const runs = [];
    for (let y = 0; y < grid.height; y++) {
      let x = 0;
      while (x < grid.width) {
        if (grid.cells[y * grid.width + x] < 50) {
          x++;
          continue;
        }
        const x0 = x;
        while (x < grid.width && grid.cells[y * grid.width + x] >= 50) x++;
        runs.push([x0, x, y]);
      }
    }
    const height = 0.1;
    const box = new THREE.BoxGeometry(1, 1, 1);
    const blocks = new THREE.InstancedMesh(box, new THREE.MeshLambertMaterial({ color: '#555b66' }), runs.length);
    const m = new THREE.Matrix4();
    runs.forEach(([x0, x1, y], k) => {
      m.makeScale((x1 - x0) * grid.cell, grid.cell, height);
      m.setPosition(grid.x0 + ((x0 + x1) / 2) * grid.cell, grid.y0 + (y + 0.5) * grid.cell, height / 2);
      blocks.setMatrixAt(k, m);
    });
    this.static.add(blocks);
    const cx = grid.x0 + w / 2;
    const cy = grid.y0 + h / 2;
    const span = Math.max(w, h);
    this.camera.position.set(cx, cy - span * 0.95, span * 0.9);
    this.controls.target.set(cx, cy, 0);
    this.controls.update();
  }

  buildRoutes() {
    this.routeLines.clear();
    this.state.robots.forEach((name, i) => {
      const lines = this.state.routes.get(name);
      if (!lines) return;
      lines.forEach((line, k) => {
        const pts = line.points.map((p) => new THREE.Vector3(p.x, p.y, 0.02));
        const geo = new THREE.BufferGeometry().setFromPoints(pts);
        this.routeLines.add(new THREE.Line(geo, new THREE.LineBasicMaterial({ color: k === 0 ? '#999999' : robotColor(i) })));
      });
    });
  }

  draw() {
    if (!this.ok) return;
    const s = this.state;
    const world = s.grids.get('world');
    if (world && world !== this.builtWorld) {
      this.buildWorld(world);
      this.builtWorld = world;
    }
    if (s.routesVersion !== this.builtRoutes) {
      this.buildRoutes();
      this.builtRoutes = s.routesVersion;
    }
    this.routeLines.visible = s.layers.routes;
    s.robots.forEach((name, i) => {
      let body = this.bodies.get(name);
      if (!body) {
        const geo = new THREE.CylinderGeometry(s.robotRadius, s.robotRadius, 0.05, 24);
        geo.rotateX(Math.PI / 2);
        body = new THREE.Mesh(geo, new THREE.MeshLambertMaterial({ color: robotColor(i) }));
        this.scene.add(body);
        this.bodies.set(name, body);
      }
      const p = s.poses.get(name);
      body.visible = !!p?.truth && s.layers.bodies;
      if (p?.truth) {
        body.position.set(p.truth.x, p.truth.y, 0.025);
        body.rotation.z = p.truth.yaw;
      }
    });
    this.renderer.render(this.scene, this.camera);
  }
}
