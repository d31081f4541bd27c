// The page's end of the link: a secure WebSocket to the station (`/link?token=<pairing
// code>`), one binary message per v1 datagram. The page sends one HeadsetFrame per
// rendered frame (its rAF rate: 72-120 Hz on a headset) and applies each StationUpdate as
// it arrives. Round trips are timed from the echoed sender time (protocol.md section 9).
import { BUTTONS, UpdateReceiver, encodeHeadsetFrame } from "./codec.js";

export function nowNs() {
  return BigInt(Math.round((performance.timeOrigin + performance.now()) * 1e6));
}

function randomSession() {
  const a = new Uint32Array(1);
  do { crypto.getRandomValues(a); } while (a[0] === 0);
  return a[0];
}

export class HeadsetLink {
  constructor(url, { onUpdate, onState } = {}) {
    this.url = url;
    this.onUpdate = onUpdate || (() => {});
    this.onState = onState || (() => {});
    this.session = randomSession();
    this.seq = 0;
    this.presses = [0, 0, 0, 0, 0];
    this.held = 0;
    this.ack = 0;
    this.receiver = new UpdateReceiver();
    this.sent = new Map(); // seq -> sender ns, of recent frames (for round trips)
    this.lastTimed = 0;
    this.rtts = []; // ms, every timed round trip
    this.framesSent = 0;
    this.lastUpdateMs = null;
    this.state = "connecting";
    this._open();
  }

  _open() {
    const ws = new WebSocket(this.url);
    ws.binaryType = "arraybuffer";
    ws.onopen = () => this._setState("open");
    ws.onclose = () => {
      // A refused pairing code (HTTP 403) and an unreachable station look alike from here.
      this._setState(this.state === "open" ? "closed: reconnecting" : "cannot connect (wrong pairing code, or no station)");
      setTimeout(() => { if (this.state !== "open") this._open(); }, 1000); // keep trying, as a headset keeps sending
    };
    ws.onmessage = (e) => this._receive(new Uint8Array(e.data));
    this.ws = ws;
  }

  _setState(s) { this.state = s; this.onState(s); }

  _receive(d) {
    const u = this.receiver.feed(d, performance.now() / 1000);
    if (!u) return;
    this.ack = u.seq;
    this.lastUpdateMs = performance.now();
    const echoed = u.goal.seq;
    if (echoed > this.lastTimed && this.sent.has(echoed)) {
      this.lastTimed = echoed;
      this.rtts.push(Number(nowNs() - this.sent.get(echoed)) / 1e6);
      if (this.rtts.length > 100000) this.rtts.splice(0, 50000);
    }
    this.onUpdate(u);
  }

  /** Press a button (a counter increment; the station acts on it once). */
  press(name) {
    const i = BUTTONS.indexOf(name);
    if (i < 0) throw new RangeError(`no button ${name}`);
    this.presses[i] = (this.presses[i] + 1) & 0xff;
  }

  /** Send this frame: `f` as codec.encodeHeadsetFramePayload takes it (session, seq, ack added here). */
  sendFrame(f) {
    if (!this.ws || this.ws.readyState !== WebSocket.OPEN) return 0;
    this.seq = (this.seq + 1) >>> 0;
    const t = nowNs();
    const frame = { ...f, presses: this.presses, held: f.held ?? this.held, ack: this.ack };
    let bytes = 0;
    for (const d of encodeHeadsetFrame(this.session, this.seq, t, frame)) { this.ws.send(d); bytes += d.length; }
    this.sent.set(this.seq, t);
    if (this.sent.size > 512) this.sent.delete(this.sent.keys().next().value);
    this.framesSent++;
    return bytes;
  }

  /** Link lost after 0.5 s without an update (protocol.md section 11). */
  get live() { return this.lastUpdateMs !== null && performance.now() - this.lastUpdateMs < 500; }
}
