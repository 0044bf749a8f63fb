// The plane: the domain Q with the density as a heat map on the ground, the obstacles and, with
// perception, the target and the drones' estimates of it.
import * as THREE from 'three';
import { planeDensity, rampColor, normaliser, droneColor } from './density.js';

const TEXELS = 256;

export class PlaneSurface {
  constructor(group, run) {
    this.run = run;
    const d = run.domain;
    this.outline = [];
    for (let i = 0; i < d.length; i += 2) this.outline.push(new THREE.Vector2(d[i], d[i + 1]));
    const box = new THREE.Box2().setFromPoints(this.outline);
    this.box = box;
    const size = box.getSize(new THREE.Vector2());

    // The heat map: a canvas texture over the domain's bounding box, drawn on the domain's shape.
    this.canvas = document.createElement('canvas');
    this.canvas.width = this.canvas.height = TEXELS;
    this.texture = new THREE.CanvasTexture(this.canvas);
    this.texture.colorSpace = THREE.SRGBColorSpace;
    this.texture.repeat.set(1 / size.x, 1 / size.y);
    this.texture.offset.set(-box.min.x / size.x, -box.min.y / size.y);
    const ground = new THREE.Mesh(new THREE.ShapeGeometry(new THREE.Shape(this.outline)),
      new THREE.MeshBasicMaterial({ map: this.texture }));
    group.add(ground);
    const edge = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(this.outline.map((p) => new THREE.Vector3(p.x, p.y, 0.02))),
      new THREE.LineBasicMaterial({ color: 0x333333 }));
    group.add(edge);

    for (const [cx, cy, r] of run.obstacles ?? []) {
      const disc = new THREE.Mesh(new THREE.CircleGeometry(r, 48), new THREE.MeshBasicMaterial({ color: 0x555555 }));
      disc.position.set(cx, cy, 0.03);
      group.add(disc);
    }
    // A mission with a hemisphere phase: its wire frame about the object while the phase lasts.
    if (run.hemisphere) {
      const c = run.hemisphere.center;
      this.dome = new THREE.LineSegments(new THREE.WireframeGeometry(new THREE.SphereGeometry(1, 24, 8, 0, 2 * Math.PI, 0, Math.PI / 2)),
        new THREE.LineBasicMaterial({ color: 0x777777, transparent: true, opacity: 0.5 }));
      this.dome.rotation.x = Math.PI / 2;  // three.js puts the pole on +y; the world is z-up
      this.dome.position.set(c[0], c[1], c[2]);
      group.add(this.dome);
    }
    this.shownDensity = -1;
    // With perception: the true target, and each drone's estimate as a disc of radius 2 s.
    // Both drawn no smaller than a fraction of the field, to be seen.
    this.minimum = 0.008 * Math.max(size.x, size.y);
    if (run.target) {
      this.target = new THREE.Mesh(new THREE.RingGeometry(1.5 * this.minimum, 2.5 * this.minimum, 32),
        new THREE.MeshBasicMaterial({ color: 0xcc0000 }));
      this.target.position.z = 0.06;
      group.add(this.target);
      this.estimates = [];
      for (let i = 0; i < run.drones; ++i) {
        const disc = new THREE.Mesh(new THREE.CircleGeometry(1, 32),
          new THREE.MeshBasicMaterial({ color: droneColor(i), transparent: true, opacity: 0.3, depthWrite: false }));
        disc.position.z = 0.04;
        group.add(disc);
        this.estimates.push(disc);
      }
    }
  }

  // Where drones fly and cells lie: drones at the mission altitude (or, flown, their own), cells
  // on the ground.
  dronePoint(x, y, z) { return new THREE.Vector3(x, y, this.run.position_dim === 3 ? z : this.run.altitude); }
  cellLift() { return 0.05; }

  show(k) {
    const index = this.run.density_of_frame[k];
    if (index !== this.shownDensity) this.paintDensity(this.run.densities[index]), (this.shownDensity = index);
    if (this.dome) {
      const R = this.run.hemisphere.radius[k];
      this.dome.visible = R !== null && R !== undefined;
      if (this.dome.visible) this.dome.scale.setScalar(R);
    }
    if (!this.target) return;
    const t = this.run.target[k];
    this.target.visible = !!t;
    if (t) this.target.position.set(t[0], t[1], 0.06);
    const e = this.run.estimates[k];
    this.estimates.forEach((disc, i) => {
      const x = e[3 * i];
      disc.visible = x !== null && x !== undefined;
      if (disc.visible) disc.position.set(x, e[3 * i + 1], 0.04), disc.scale.setScalar(Math.max(this.minimum, 2 * e[3 * i + 2]));
    });
  }

  paintDensity(density) {
    const phi = planeDensity(density);
    const { min, max } = this.box;
    const values = new Float64Array(TEXELS * TEXELS);
    for (let j = 0; j < TEXELS; ++j)
      for (let i = 0; i < TEXELS; ++i)
        values[j * TEXELS + i] = phi(min.x + ((i + 0.5) / TEXELS) * (max.x - min.x), min.y + ((j + 0.5) / TEXELS) * (max.y - min.y));
    const scale = normaliser(values);
    const ctx = this.canvas.getContext('2d');
    const image = ctx.createImageData(TEXELS, TEXELS);
    for (let j = 0; j < TEXELS; ++j)
      for (let i = 0; i < TEXELS; ++i) {
        const rgb = rampColor(scale(values[j * TEXELS + i]));
        const o = ((TEXELS - 1 - j) * TEXELS + i) * 4;  // canvas rows run downwards, y upwards
        image.data.set([rgb[0] * 255, rgb[1] * 255, rgb[2] * 255, 255], o);
      }
    ctx.putImageData(image, 0, 0);
    this.texture.needsUpdate = true;
  }

  // A camera above the domain's centre, tilted a little so the altitude shows when orbiting.
  frameCamera(camera, controls) {
    const c = this.box.getCenter(new THREE.Vector2()), size = this.box.getSize(new THREE.Vector2());
    const reach = 0.5 * Math.max(size.x, size.y) / Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
    camera.position.set(c.x, c.y - 0.001 * reach, 1.08 * reach);
    camera.near = reach / 100, camera.far = reach * 10;
    camera.updateProjectionMatrix();
    controls.target.set(c.x, c.y, 0);
    controls.update();
  }

  // Big enough to see in a small team, a quarter of the spacing in a large one.
  droneRadius(drones) {
    const size = this.box.getSize(new THREE.Vector2());
    return Math.min(0.008 * Math.max(size.x, size.y), 0.25 * Math.sqrt((size.x * size.y) / Math.max(1, drones)));
  }
}
