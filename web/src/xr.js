// The immersive session: immersive-vr (and immersive-ar passthrough where offered). The
// right controller moves the goal while its grip (squeeze) is held - a clutch: the goal
// keeps the offset it had to the controller when the grip closed, so it never jumps. The
// trigger closes the gripper (the right thumbstick, up/down, when the trigger is released).
// Buttons: A start/stop, B pause; on the left controller X success, Y failure, thumbstick
// press discard. With hand tracking the right hand is the controller: the goal follows
// its wrist while tracked, the finger bends go to the station and the thumb-index pinch
// sets the width. A blocked goal pulses the right controller.
import * as THREE from "three";

// xr-standard gamepad buttons
const TRIGGER = 0, SQUEEZE = 1, STICK_PRESS = 3, BUTTON_A = 4, BUTTON_B = 5;
export const XR_BUTTONS = {
  right: { [BUTTON_A]: "start_stop", [BUTTON_B]: "pause" },
  left: { [BUTTON_A]: "success", [BUTTON_B]: "failure", [STICK_PRESS]: "discard" },
};
const HELD_BIT = { pause: 0, start_stop: 1, success: 2, failure: 3, discard: 4 };
const FINGERS = ["thumb", "index-finger", "middle-finger", "ring-finger", "pinky-finger"];
const PULSE_EVERY_MS = 150;

function jointsOf(finger) {
  if (finger === "thumb") return ["wrist", "thumb-metacarpal", "thumb-phalanx-proximal", "thumb-phalanx-distal", "thumb-tip"];
  return [`${finger}-metacarpal`, `${finger}-phalanx-proximal`, `${finger}-phalanx-intermediate`,
    `${finger}-phalanx-distal`, `${finger}-tip`];
}

/** A finger's bend 0 (straight) .. 1 (curled): the flexion summed over its joints, 0.45 pi a joint being fully curled. */
export function fingerBend(points) {
  let angle = 0;
  for (let i = 1; i + 1 < points.length; i++) {
    const a = points[i].clone().sub(points[i - 1]).normalize();
    const b = points[i + 1].clone().sub(points[i]).normalize();
    angle += Math.acos(Math.min(1, Math.max(-1, a.dot(b))));
  }
  return Math.min(1, angle / ((points.length - 2) * Math.PI * 0.45));
}

export class XRControls {
  constructor({ renderer, root, goal, maxWidth, onPress, onModeChange }) {
    this.renderer = renderer; this.root = root; this.goal = goal; this.maxWidth = maxWidth;
    this.onPress = onPress; this.onModeChange = onModeChange || (() => {});
    this.width = maxWidth;
    this.stickClosure = 0;
    this.prev = { left: [], right: [] };
    this.offset = null; // goal in the controller's frame, while the clutch is closed
    this.session = null;
    this.held = 0;
    this.bends = null;
    this.tracked = false;
    this.lastPulse = 0;
    this.controllerPose = new THREE.Matrix4();
  }

  async supported(mode) {
    return !!(navigator.xr && await navigator.xr.isSessionSupported(mode).catch(() => false));
  }

  async enter(mode) {
    const session = await navigator.xr.requestSession(mode, { optionalFeatures: ["local-floor", "hand-tracking"] });
    this.renderer.xr.setReferenceSpaceType("local-floor");
    await this.renderer.xr.setSession(session);
    this.session = session; this.mode = mode;
    session.addEventListener("end", () => { this.session = null; this.offset = null; this.onModeChange(null); });
    this.onModeChange(mode);
    return session;
  }

  /** Read the inputs of this XR frame; moves the goal; returns whether the goal is valid. */
  step(frame, dt, blocked) {
    const space = this.renderer.xr.getReferenceSpace();
    this.held = 0; this.bends = null;
    let right = null;
    for (const source of this.session.inputSources) {
      if (source.handedness === "left" && source.gamepad) this._buttons("left", source.gamepad);
      if (source.handedness !== "right") continue;
      right = source;
    }
    if (!right) { this.tracked = false; this.offset = null; return false; }
    let pose = null, engaged = false;
    if (right.hand) {
      const wrist = frame.getJointPose && frame.getJointPose(right.hand.get("wrist"), space);
      pose = wrist ? wrist.transform.matrix : null;
      engaged = !!pose;
      if (pose) this._hand(frame, right.hand, space);
    } else if (right.gripSpace) {
      const p = frame.getPose(right.gripSpace, space);
      pose = p ? p.transform.matrix : null;
      const pad = right.gamepad;
      if (pad) {
        this._buttons("right", pad);
        engaged = !!pad.buttons[SQUEEZE]?.pressed;
        const trigger = pad.buttons[TRIGGER]?.value || 0;
        const stick = pad.axes.length >= 4 ? -pad.axes[3] : 0; // up opens
        if (Math.abs(stick) > 0.2) this.stickClosure = Math.min(1, Math.max(0, this.stickClosure - stick * dt));
        const closure = trigger > 0.02 ? trigger : this.stickClosure;
        this.width = this.maxWidth * (1 - closure);
        if (blocked && engaged) this._pulse(pad, 0.6, 40);
      }
    }
    this.tracked = !!pose;
    if (!pose) { this.offset = null; return false; }
    // the controller in the station root's frame
    this.root.updateMatrixWorld();
    const inRoot = new THREE.Matrix4().copy(this.root.matrixWorld).invert().multiply(new THREE.Matrix4().fromArray(pose));
    this.controllerPose.copy(inRoot);
    if (!engaged) { this.offset = null; return true; }
    if (!this.offset) {
      this.goal.updateMatrix();
      this.offset = new THREE.Matrix4().copy(inRoot).invert().multiply(this.goal.matrix);
    }
    new THREE.Matrix4().multiplyMatrices(inRoot, this.offset).decompose(this.goal.position, this.goal.quaternion, new THREE.Vector3());
    return true;
  }

  _buttons(hand, pad) {
    const table = XR_BUTTONS[hand];
    const prev = this.prev[hand];
    pad.buttons.forEach((b, i) => {
      const name = table[i];
      if (!name) return;
      if (b.pressed) this.held |= 1 << HELD_BIT[name];
      if (b.pressed && !prev[i]) this.onPress(name);
      prev[i] = b.pressed;
    });
  }

  _hand(frame, hand, space) {
    const bends = FINGERS.map((finger) => {
      const pts = [];
      for (const j of jointsOf(finger)) {
        const jp = frame.getJointPose(hand.get(j), space);
        if (!jp) return 0;
        const p = jp.transform.position;
        pts.push(new THREE.Vector3(p.x, p.y, p.z));
      }
      return fingerBend(pts);
    });
    this.bends = bends;
    this.width = this.maxWidth * (1 - (bends[0] + bends[1]) / 2);
  }

  _pulse(pad, intensity, ms) {
    const now = performance.now();
    if (now - this.lastPulse < PULSE_EVERY_MS) return;
    this.lastPulse = now;
    const actuator = pad.hapticActuators && pad.hapticActuators[0];
    if (actuator && actuator.pulse) actuator.pulse(intensity, ms);
    else if (pad.vibrationActuator) pad.vibrationActuator.playEffect("dual-rumble", { duration: ms, strongMagnitude: intensity });
    this.pulses = (this.pulses || 0) + 1;
  }
}
