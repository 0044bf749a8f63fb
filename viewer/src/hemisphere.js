// The hemisphere of radius R around an object at the origin: the density coloured on its
// surface, the object, the drones on the surface.
import * as THREE from 'three';
import { sphereDensity, rampColor, normaliser } from './density.js';

export class HemisphereSurface {
  constructor(group, run) {
    this.run = run;
    const R = run.radius;
    const top = Math.PI / 2 - (run.min_elevation ?? 0);  // polar angle of the lowest parallel
    const geometry = new THREE.SphereGeometry(R, 96, 48, 0, 2 * Math.PI, 0, top);
    geometry.rotateX(Math.PI / 2);  // three.js puts the pole on +y; the world is z-up
    geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(geometry.attributes.position.count * 3), 3));
    this.surface = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
      vertexColors: true, side: THREE.DoubleSide, transparent: true, opacity: 0.8, depthWrite: false,
    }));
    group.add(this.surface);
    const object = new THREE.Mesh(new THREE.BoxGeometry(R / 8, R / 8, R / 8), new THREE.MeshLambertMaterial({ color: 0x888888 }));
    object.position.z = R / 16;
    group.add(object);
    const rim = new THREE.EllipseCurve(0, 0, R, R).getPoints(128).map((p) => new THREE.Vector3(p.x, p.y, 0));
    group.add(new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(rim), new THREE.LineBasicMaterial({ color: 0x333333 })));
    this.shownDensity = -1;
  }

  // Drones sit a little outside the surface, so that its translucent colour does not veil them.
  dronePoint(x, y, z) { return new THREE.Vector3(x, y, z).multiplyScalar(1 + 0.6 * this.droneRadius(this.run.drones) / this.run.radius); }
  cellLift() { return 0.003 * this.run.radius; }

  show(k) {
    const index = this.run.density_of_frame[k];
    if (index === this.shownDensity) return;
    this.shownDensity = index;
    const phi = sphereDensity(this.run.densities[index]);
    const p = this.surface.geometry.attributes.position, colors = this.surface.geometry.attributes.color;
    const values = [];
    for (let i = 0; i < p.count; ++i) {
      const v = new THREE.Vector3().fromBufferAttribute(p, i).normalize();
      values.push(phi(v.x, v.y, v.z));
    }
    const scale = normaliser(values);
    values.forEach((v, i) => colors.setXYZ(i, ...rampColor(scale(v))));
    colors.needsUpdate = true;
  }

  frameCamera(camera, controls) {
    const R = this.run.radius;
    camera.position.set(1.7 * R, -2.0 * R, 1.5 * R);
    camera.near = R / 100, camera.far = R * 100;
    camera.updateProjectionMatrix();
    controls.target.set(0, 0, 0.3 * R);
    controls.update();
  }

  droneRadius(drones) { return Math.min(0.04, 0.5 / Math.sqrt(Math.max(1, drones))) * this.run.radius; }
}
