// One run in three.js: its surface (plane or hemisphere), the drones, their trails and cells at
// the frame shown, under an orbit camera. Renders only when something changed.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { droneColor } from './density.js';
import { PlaneSurface } from './plane.js';
import { HemisphereSurface } from './hemisphere.js';

// Larger teams are drawn without trails: thousands of lines would hide the drones, and slow the page.
const MAX_TRAILS = 256;
const PIECES = 16;

// The point a fraction f of the way from a to b along their great circle (same radius).
function slerp(a, b, f) {
  const angle = a.angleTo(b);
  if (angle < 1e-9) return b.clone();
  return a.clone().multiplyScalar(Math.sin((1 - f) * angle) / Math.sin(angle))
    .add(b.clone().multiplyScalar(Math.sin(f * angle) / Math.sin(angle)));
}

export class ReplayScene {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0xf4f4f2);
    container.appendChild(this.renderer.domElement);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1000);
    this.camera.up.set(0, 0, 1);  // the world is ENU, z up
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.requestRender());
    new ResizeObserver(() => this.resize()).observe(container);
  }

  load(run) {
    this.run = run;
    this.scene = new THREE.Scene();
    // Mostly ambient, so the density's colours read true; a light from above and behind the
    // default camera shades the hemisphere and the drones just enough to show their shape.
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(1, -1, 2);
    this.scene.add(new THREE.AmbientLight(0xffffff, 2.0), sun);
    const group = new THREE.Group();
    this.scene.add(group);
    this.surface = run.surface === 'hemisphere' ? new HemisphereSurface(group, run) : new PlaneSurface(group, run);
    this.dim = run.surface === 'hemisphere' ? 3 : 2;
    this.positionDim = run.position_dim ?? this.dim;  // a flown plane run: each drone at its own altitude

    const n = run.drones;
    this.drones = new THREE.InstancedMesh(new THREE.SphereGeometry(this.surface.droneRadius(n), 20, 12),
      new THREE.MeshLambertMaterial(), n);
    for (let i = 0; i < n; ++i) this.drones.setColorAt(i, new THREE.Color(droneColor(i)));
    group.add(this.drones);
    this.trails = [];
    for (let i = 0; i < (n <= MAX_TRAILS ? n : 0); ++i) {
      const trail = this.trail(i);
      if (trail) group.add(trail.line), this.trails.push(trail);
    }
    this.cells = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true }));
    group.add(this.cells);
    this.surface.frameCamera(this.camera, this.controls);
    this.resize();
  }

  // Drone i's position at frame k as shown, or null when it is not in the world.
  position(k, i) {
    const p = this.run.positions[k], o = i * this.positionDim;
    if (p[o] === null || p[o] === undefined) return null;
    return this.surface.dronePoint(p[o], p[o + 1], this.positionDim === 3 ? p[o + 2] : 0);
  }

  // A line through every frame from the drone's first in the world; frames it missed since then
  // repeat its last point. On the hemisphere each step follows the great circle, in PIECES parts.
  trail(i) {
    const frames = this.run.positions.length, pieces = this.dim === 3 ? PIECES : 1;
    let first = 0;
    while (first < frames && !this.position(first, i)) ++first;
    if (first === frames) return null;
    let last = this.position(first, i);
    const points = [last];
    for (let k = first + 1; k < frames; ++k) {
      const p = this.position(k, i) ?? last;
      for (let j = 1; j <= pieces; ++j) points.push(pieces === 1 ? p : slerp(last, p, j / pieces));
      last = p;
    }
    const color = new THREE.Color(droneColor(i));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
      new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.55 }));
    return { line, first, pieces };
  }

  show(k) {
    this.frame = k;
    this.surface.show(k);
    const m = new THREE.Matrix4(), hidden = new THREE.Matrix4().makeScale(0, 0, 0);
    for (let i = 0; i < this.run.drones; ++i) {
      const p = this.position(k, i);
      this.drones.setMatrixAt(i, p ? m.makeTranslation(p.x, p.y, p.z) : hidden);
    }
    this.drones.instanceMatrix.needsUpdate = true;
    this.drones.computeBoundingSphere();
    for (const t of this.trails) t.line.geometry.setDrawRange(0, k < t.first ? 0 : (k - t.first) * t.pieces + 1);
    this.showCells(k);
    this.requestRender();
  }

  // Each drone's cell at frame k as line segments in its colour.
  showCells(k) {
    const rings = this.run.cells?.[k] ?? [];
    const lift = this.surface.cellLift(), xyz = [], rgb = [];
    rings.forEach((ring, i) => {
      if (!ring) return;
      const c = new THREE.Color(droneColor(i)), m = ring.length / this.dim;
      for (let a = 0; a < m; ++a)
        for (const b of [a, (a + 1) % m]) {
          const o = b * this.dim;
          if (this.dim === 3) {
            const s = 1 + lift / this.run.radius;
            xyz.push(ring[o] * s, ring[o + 1] * s, ring[o + 2] * s);
          } else xyz.push(ring[o], ring[o + 1], lift);
          rgb.push(c.r, c.g, c.b);
        }
    });
    const g = this.cells.geometry;
    g.setAttribute('position', new THREE.Float32BufferAttribute(xyz, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(rgb, 3));
    g.computeBoundingSphere();
  }

  // The drones' centres as drawn (from the instance matrices), null for a hidden one.
  dronePositions() {
    const m = new THREE.Matrix4(), p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
    const out = [];
    for (let i = 0; i < this.run.drones; ++i) {
      this.drones.getMatrixAt(i, m);
      m.decompose(p, q, s);
      out.push(s.x === 0 ? null : [p.x, p.y, p.z]);
    }
    return out;
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    if (this.pending || !this.scene) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.scene, this.camera);
      this.rendered = (this.rendered ?? 0) + 1;
    });
  }
}
