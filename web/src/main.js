// The web headset page: connects to the station that served it, draws what the station
// says, and sends the goal every rendered frame - from the desktop gizmo in a normal tab,
// from the right controller (or hand) in an immersive session. docs/webxr.md.
import * as THREE from "three";
import * as codec from "./codec.js";
import * as frames from "./frames.js";
import { DesktopControls } from "./desktop.js";
import { Hud } from "./hud.js";
import { HeadsetLink } from "./link.js";
import { StationScene } from "./scene.js";
import { XRControls } from "./xr.js";

const HELD_BITS = { pause: 0, start_stop: 1, success: 2, failure: 3, discard: 4 };
const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);

function rootPlacement() {
  // Where the robot base stands in the immersive space (local-floor metres, three.js axes):
  // by default 0.3 m in front of the operator, the table at 0.8 m.
  const v = (params.get("root") || "0,0.8,-0.3").split(",").map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? v : [0, 0.8, -0.3];
}

async function boot() {
  if (params.get("emulate")) {
    const emulator = "./xr-emulator.js"; // built beside app.js; loaded only when asked for
    await import(emulator);
  }
  const token = params.get("token");
  if (!token) { $("pair").hidden = false; return; }
  const info = await (await fetch("/scene.json")).json();
  $("task").textContent = info.instruction || info.task;

  const renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.xr.enabled = true;
  $("view").appendChild(renderer.domElement);

  const world = new StationScene(info);
  const camera = new THREE.PerspectiveCamera(60, window.innerWidth / window.innerHeight, 0.01, 20);
  world.scene.add(camera);
  // The desktop view: from behind and above the robot base, looking over the table.
  camera.position.copy(frames.worldToThreePosition([-0.45, 0, 0.95]));
  const lookAt = frames.worldToThreePosition([0.6, 0, 0.0]);
  camera.lookAt(lookAt);

  const watch = params.get("watch") === "1";
  const state = { update: null, linkState: "connecting", live: false, goalHome: false, immersive: null };
  const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/link?token=${encodeURIComponent(token)}${watch ? "&watch=1" : ""}`;
  const link = new HeadsetLink(url, {
    onUpdate: (u) => {
      world.apply(u);
      state.update = u;
      // The desktop gizmo has no hand to bring back: a goal the station holds off as a jump
      // (after a link hold) goes back on the hand, which is what re-engaging asks for.
      if (!state.goalHome || (!state.immersive && u.goal.status === "blocked" && u.goal.reason === "jump")) goHome();
    },
    onState: (s) => { state.linkState = s; },
  });
  const press = (name) => { if (!watch) link.press(name); };
  function goHome() {
    // The goal starts on the hand (where the station says it is): no jump to re-engage.
    world.goal.position.copy(world.hand.position);
    world.goal.quaternion.copy(world.hand.quaternion);
    world.goal.visible = !watch;
    desktop.width = xr.width = state.update ? state.update.width : info.gripper_max_width;
    state.goalHome = true;
  }

  const desktop = new DesktopControls({ camera, dom: renderer.domElement, scene: world.scene, goal: world.goal,
    root: world.root, maxWidth: info.gripper_max_width, onPress: press, onHome: goHome });
  desktop.setTarget(lookAt);
  if (watch) desktop.gizmo.enabled = false;
  const xr = new XRControls({ renderer, root: world.root, goal: world.goal, maxWidth: info.gripper_max_width,
    onPress: press, onModeChange: (mode) => {
      state.immersive = mode;
      world.root.position.set(...(mode ? rootPlacement() : [0, 0, 0]));
      world.scene.background = mode === "immersive-ar" ? null : new THREE.Color(0x20232a);
      desktop.gizmo.getHelper().visible = !mode;
    } });
  const hud = new Hud($("hud"), camera);

  for (const [id, mode] of [["enter-vr", "immersive-vr"], ["enter-ar", "immersive-ar"]]) {
    const button = $(id);
    if (await xr.supported(mode)) {
      button.hidden = false;
      button.onclick = () => xr.enter(mode).catch((e) => { $("error").textContent = `cannot start ${mode}: ${e.message}`; });
    }
  }
  document.querySelectorAll("[data-press]").forEach((b) => { b.onclick = () => press(b.dataset.press); });
  $("mode").onclick = () => desktop.setMode(desktop.gizmo.mode === "translate" ? "rotate" : "translate");
  window.addEventListener("resize", () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  let last = performance.now();
  const frameStats = { frames: 0, sentBytes: 0, renderMs: 0 };
  renderer.setAnimationLoop((time, xrFrame) => {
    const dt = Math.min(0.1, (time - last) / 1000);
    last = time;
    let goalValid = state.goalHome && !watch;
    let held = 0, width = desktop.width, bends = null;
    let controller = null;
    if (xrFrame && xr.session) {
      goalValid = xr.step(xrFrame, dt, world.blocked) && goalValid;
      held = xr.held; width = xr.width; bends = xr.bends;
      const p = new THREE.Vector3(), q = new THREE.Quaternion();
      xr.controllerPose.decompose(p, q, new THREE.Vector3());
      controller = { position: frames.threeToUnityPosition(p), quaternion: frames.threeToUnityQuaternion(q) };
    } else {
      desktop.step(dt);
      for (const name of desktop.down) if (HELD_BITS[name] !== undefined) held |= 1 << HELD_BITS[name];
    }
    const goal = { position: frames.threeToUnityPosition(world.goal.position),
      quaternion: frames.threeToUnityQuaternion(world.goal.quaternion) };
    state.live = link.live;
    hud.show(state, !!state.immersive);
    const drawStart = performance.now();
    renderer.render(world.scene, camera);
    frameStats.renderMs += performance.now() - drawStart;
    // Sent once the frame is drawn, so the station's answer is read while the page idles
    // rather than waiting behind the drawing (a headset's round trip is then the link's).
    if (!watch) {
      frameStats.sentBytes += link.sendFrame({ goal, width, controller: controller || goal, held, bends,
        known: world.knownKeys(), unknown: world.unknownKeys(), goalValid });
    }
    frameStats.frames++;
  });

  // For tests and for a curious operator's console.
  Object.assign(window.democollect, {
    ready: true, link, world, camera, renderer, desktop, xr, state, frameStats, info,
    /** Where an object (or "hand" / "goal") is drawn: pixel coordinates in the page. */
    project(key) {
      const o = key === "hand" ? world.hand : key === "goal" ? world.goal : world.objects.get(key);
      if (!o) return null;
      const v = o.getWorldPosition(new THREE.Vector3()).project(camera);
      return { x: (v.x + 1) / 2 * window.innerWidth, y: (1 - v.y) / 2 * window.innerHeight, depth: v.z };
    },
  });
}

window.democollect = { ready: false, codec, frames };
boot().catch((e) => { $("error").textContent = `the page failed to start: ${e.message}`; console.error(e); });
