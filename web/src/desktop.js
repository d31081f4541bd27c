// The desktop fallback: the goal gripper moved by a mouse gizmo (three's TransformControls:
// drag its arrows or rings) or the keyboard, the camera by orbiting (right drag, wheel).
// Keys (while held, per rendered frame): arrows forward/back/left/right (world x, y),
// r/f up/down, q/e turn about the vertical, [ ] close/open the gripper, h puts the goal
// back on the hand. The episode keys are the terminal's: s start/stop, y success,
// n failure, d discard, p pause.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { TransformControls } from "three/addons/controls/TransformControls.js";

const SPEED = 0.15; // m/s
const TURN = Math.PI / 2; // rad/s
const GRIP = 0.1; // m/s of gripper width
export const EPISODE_KEYS = { s: "start_stop", y: "success", n: "failure", d: "discard", p: "pause" };

// World directions in three.js (frames.js): forward -z, left -x, up +y.
const MOVES = {
  ArrowUp: [0, 0, -1], ArrowDown: [0, 0, 1], ArrowLeft: [-1, 0, 0], ArrowRight: [1, 0, 0],
  r: [0, 1, 0], f: [0, -1, 0],
};

export class DesktopControls {
  constructor({ camera, dom, scene, goal, root, maxWidth, onPress, onHome }) {
    this.goal = goal; this.root = root; this.maxWidth = maxWidth;
    this.width = maxWidth;
    this.onPress = onPress; this.onHome = onHome;
    this.down = new Set();
    this.orbit = new OrbitControls(camera, dom);
    this.orbit.mouseButtons = { LEFT: null, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.ROTATE };
    this.gizmo = new TransformControls(camera, dom);
    this.gizmo.setSize(0.8);
    this.gizmo.attach(goal);
    this.gizmo.addEventListener("dragging-changed", (e) => { this.orbit.enabled = !e.value; });
    scene.add(this.gizmo.getHelper());
    window.addEventListener("keydown", (e) => this._key(e, true));
    window.addEventListener("keyup", (e) => this._key(e, false));
    window.addEventListener("blur", () => this.down.clear());
  }

  setTarget(worldPoint) { this.orbit.target.copy(worldPoint); this.orbit.update(); }

  setMode(mode) { this.gizmo.setMode(mode); } // "translate" | "rotate"

  _key(e, isDown) {
    if (e.target instanceof HTMLInputElement) return;
    const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (isDown && !e.repeat) {
      if (EPISODE_KEYS[k]) this.onPress(EPISODE_KEYS[k]);
      if (k === "h") this.onHome();
      if (k === "t") this.setMode(this.gizmo.mode === "translate" ? "rotate" : "translate");
    }
    if (MOVES[k] || k === "q" || k === "e" || k === "[" || k === "]") {
      e.preventDefault();
      if (isDown) this.down.add(k); else this.down.delete(k);
    }
  }

  /** Move the goal by the keys held, for `dt` seconds. */
  step(dt) {
    const v = new THREE.Vector3();
    for (const k of this.down) if (MOVES[k]) v.add(new THREE.Vector3(...MOVES[k]));
    if (v.lengthSq() > 0) this.goal.position.addScaledVector(v.normalize(), SPEED * dt);
    const turn = (this.down.has("q") ? 1 : 0) - (this.down.has("e") ? 1 : 0);
    if (turn) this.goal.quaternion.premultiply(new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(0, 1, 0), turn * TURN * dt));
    const grip = (this.down.has("]") ? 1 : 0) - (this.down.has("[") ? 1 : 0);
    this.width = Math.min(this.maxWidth, Math.max(0, this.width + grip * GRIP * dt));
  }
}
