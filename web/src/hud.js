// The status HUD: episode (state, index / count, elapsed), label, link, and the blocked
// reason. On the desktop it is a DOM panel; in a headset a canvas texture floating in
// front of the operator (the DOM is not drawn in an immersive session).
import * as THREE from "three";

export function hudLines(s) {
  const u = s.update;
  const lines = [];
  if (!u) {
    lines.push(`link: ${s.linkState}`);
    return lines;
  }
  const e = u.episode;
  const count = e.count ? ` / ${e.count}` : "";
  lines.push(`episode ${e.index}${count}: ${e.state}${e.paused ? " (paused)" : ""}  ${e.elapsed.toFixed(1)} s`);
  if (e.label !== "none") lines.push(`label: ${e.label}`);
  lines.push(`link: ${s.live ? e.link : "lost"}`);
  if (u.goal.status === "blocked" || u.goal.status === "clamped") {
    lines.push(`goal ${u.goal.status}: ${u.goal.reason}${u.goal.text ? ` - ${u.goal.text}` : ""}`);
  }
  return lines;
}

export class Hud {
  constructor(dom, camera) {
    this.dom = dom;
    this.canvas = document.createElement("canvas");
    this.canvas.width = 512; this.canvas.height = 160;
    this.texture = new THREE.CanvasTexture(this.canvas);
    this.mesh = new THREE.Mesh(new THREE.PlaneGeometry(0.4, 0.125),
      new THREE.MeshBasicMaterial({ map: this.texture, transparent: true, depthTest: false }));
    this.mesh.position.set(0, -0.15, -0.6);
    this.mesh.renderOrder = 10;
    this.mesh.visible = false;
    camera.add(this.mesh);
    this.text = "";
  }

  show(state, immersive) {
    const lines = hudLines(state);
    const text = lines.join("\n");
    this.mesh.visible = immersive;
    if (text === this.text) return;
    this.text = text;
    this.dom.textContent = text;
    this.dom.classList.toggle("blocked", state.update?.goal.status === "blocked");
    const g = this.canvas.getContext("2d");
    g.clearRect(0, 0, 512, 160);
    g.fillStyle = "rgba(0,0,0,0.6)"; g.fillRect(0, 0, 512, 160);
    g.font = "28px sans-serif";
    lines.forEach((l, i) => {
      g.fillStyle = l.startsWith("goal blocked") ? "#ff5555" : "#ffffff";
      g.fillText(l, 12, 36 + i * 36);
    });
    this.texture.needsUpdate = true;
  }
}
