// The scene the station describes: the robot hand (where the station says it is), the
// goal gripper (where the operator puts it), every object from creates / updates /
// deletes, the workspace walls, a table and the robot base. Everything station-driven is
// a child of `root`, whose origin is the robot base (docs/webxr.md says where it stands).
import * as THREE from "three";
import { ConvexGeometry } from "three/addons/geometries/ConvexGeometry.js";
import { unityToThreePosition, unityToThreeQuaternion, worldToThreePosition } from "./frames.js";

const GOAL_OK = 0x33cc66;
const GOAL_BLOCKED = 0xff2222;

/** A two-finger gripper drawn along its own z (fingers) with the opening along y. */
function gripperModel(color, opacity) {
  const group = new THREE.Group();
  const material = new THREE.MeshStandardMaterial({ color, transparent: opacity < 1, opacity, roughness: 0.6 });
  const palm = new THREE.Mesh(new THREE.BoxGeometry(0.02, 0.1, 0.03), material);
  palm.position.z = -0.065; // the palm sits behind the tool-centre point, fingers reach it
  const fingers = [0, 1].map(() => {
    const f = new THREE.Mesh(new THREE.BoxGeometry(0.018, 0.01, 0.05), material);
    f.position.z = -0.025;
    group.add(f);
    return f;
  });
  group.add(palm);
  group.userData = { material, fingers };
  setGripperWidth(group, 0.08);
  return group;
}

export function setGripperWidth(gripper, width) {
  const [a, b] = gripper.userData.fingers;
  const half = Math.max(0, width) / 2 + 0.005;
  a.position.y = half; b.position.y = -half;
}

export class StationScene {
  constructor(info) {
    this.info = info;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x20232a);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(1, 3, 2);
    this.scene.add(sun);
    this.root = new THREE.Group();
    this.scene.add(this.root);
    this.objects = new Map(); // key -> mesh
    this.unknown = new Set();
    this._addScenery(info);
    this.hand = gripperModel(0xb0b0b8, 1.0);
    this.hand.visible = false;
    this.root.add(this.hand);
    this.goal = gripperModel(GOAL_OK, 0.45);
    this.goal.visible = false;
    this.root.add(this.goal);
  }

  _addScenery(info) {
    const h = info.table_height || 0;
    const table = new THREE.Mesh(new THREE.BoxGeometry(1.0, 0.02, 1.0),
      new THREE.MeshStandardMaterial({ color: 0x8a7a66, roughness: 0.9 }));
    table.position.copy(worldToThreePosition([0.6, 0, h - 0.011]));
    this.root.add(table);
    const base = new THREE.Mesh(new THREE.CylinderGeometry(0.07, 0.08, 0.1, 24),
      new THREE.MeshStandardMaterial({ color: 0xeeeeee }));
    base.position.copy(worldToThreePosition([0, 0, h + 0.05]));
    this.root.add(base);
    const corners = (info.walls || []).map((c) => unityToThreePosition(c));
    if (corners.length >= 4) {
      const geometry = new ConvexGeometry(corners);
      this.walls = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
        color: 0x66aaff, transparent: true, opacity: 0.06, side: THREE.DoubleSide, depthWrite: false }));
      this.root.add(this.walls);
      this.root.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry),
        new THREE.LineBasicMaterial({ color: 0x66aaff, transparent: true, opacity: 0.5 })));
    }
  }

  /** Apply one StationUpdate (docs/protocol.md section 10, headset side). */
  apply(u) {
    for (const key of u.deletes) {
      const m = this.objects.get(key);
      if (m) { this.root.remove(m); m.geometry.dispose(); m.material.dispose(); this.objects.delete(key); }
      this.unknown.delete(key);
    }
    for (const c of u.creates) {
      const old = this.objects.get(c.key);
      if (old) { this.root.remove(old); this.objects.delete(c.key); }
      this.unknown.delete(c.key);
      if (c.type !== "block") continue; // a type this page cannot build stays out of the known keys
      const [r, g, b, a] = c.color;
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(c.size[0], c.size[1], c.size[2]),
        new THREE.MeshStandardMaterial({ color: new THREE.Color(r, g, b), transparent: a < 1, opacity: a,
          depthWrite: a >= 1, roughness: 0.7 }));
      mesh.name = c.key;
      mesh.userData = { name: c.name, color: [r, g, b, a] };
      this.objects.set(c.key, mesh);
      this.root.add(mesh);
    }
    for (const o of u.updates) {
      const m = this.objects.get(o.key);
      if (!m) { this.unknown.add(o.key); continue; }
      unityToThreePosition(o.position, m.position);
      unityToThreeQuaternion(o.quaternion, m.quaternion);
    }
    unityToThreePosition(u.hand.position, this.hand.position);
    unityToThreeQuaternion(u.hand.quaternion, this.hand.quaternion);
    setGripperWidth(this.hand, u.width);
    this.hand.visible = true;
    this.setBlocked(u.goal.status === "blocked");
  }

  setBlocked(blocked) {
    this.goal.userData.material.color.setHex(blocked ? GOAL_BLOCKED : GOAL_OK);
    this.blocked = blocked;
  }

  knownKeys() { return [...this.objects.keys()]; }
  unknownKeys() { return [...this.unknown]; }
}
