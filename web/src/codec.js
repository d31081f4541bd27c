// Link v1 (docs/protocol.md, part 1) in the browser: HeadsetFrame datagrams out,
// StationUpdate datagrams in. Every pose and vector here is in the wire's Unity frame
// (left-handed, y up); frames.js converts to and from three.js. The station's Python
// codec (democollect/link/codec.py) is the reference; tests/test_web_headset_page.py
// checks this file against it byte for byte.

export const MAGIC0 = 0x44; // "D"
export const MAGIC1 = 0x43; // "C"
export const VERSION = 1;
export const TYPE_HEADSET_FRAME = 1;
export const TYPE_STATION_UPDATE = 2;
export const HEADER_SIZE = 28;
export const MAX_FRAGMENT_PAYLOAD = 1200;
const HF_FIXED = 91; // 15 f32, u8 levels, 5 u8 presses, u8 flags, u32 ack, 5 f32 bends
const SU_FIXED = 62;
const FLAG_FINGERS = 0x01;
const FLAG_NO_GOAL = 0x02;

export const BUTTONS = ["pause", "start_stop", "success", "failure", "discard"];
export const GOAL_STATUS = ["none", "accepted", "clamped", "blocked"];
export const BLOCK_REASON = { 0: "none", 1: "workspace walls", 2: "step/speed limit", 3: "jump", 4: "paused",
  5: "link", 6: "not ready", 7: "invalid", 255: "other" };
export const EPISODE_STATE = ["idle", "recording", "resetting", "awaiting label", "done"];
export const EPISODE_LABEL = ["none", "success", "failure", "discarded"];
export const LINK_STATE = ["unknown", "live", "hold", "lost"];

export class CodecError extends Error {}

const utf8Enc = new TextEncoder();
const utf8Dec = new TextDecoder("utf-8", { fatal: true });

// ------------------------------------------------------------------ writing

class Writer {
  constructor(size) { this.buf = new ArrayBuffer(size); this.dv = new DataView(this.buf); this.off = 0; }
  ensure(n) {
    if (this.off + n <= this.buf.byteLength) return;
    const bigger = new ArrayBuffer(Math.max(this.buf.byteLength * 2, this.off + n));
    new Uint8Array(bigger).set(new Uint8Array(this.buf));
    this.buf = bigger; this.dv = new DataView(bigger);
  }
  u8(v) { this.ensure(1); this.dv.setUint8(this.off, v); this.off += 1; }
  u16(v) { this.ensure(2); this.dv.setUint16(this.off, v, true); this.off += 2; }
  u32(v) { this.ensure(4); this.dv.setUint32(this.off, v >>> 0, true); this.off += 4; }
  f32(v) { this.ensure(4); this.dv.setFloat32(this.off, v, true); this.off += 4; }
  str(s) {
    const b = utf8Enc.encode(s);
    if (b.length > 255) throw new RangeError(`string ${s.slice(0, 40)} is ${b.length} bytes; the limit is 255`);
    this.u8(b.length); this.ensure(b.length); new Uint8Array(this.buf, this.off, b.length).set(b); this.off += b.length;
  }
  keys(list) { this.u16(list.length); for (const k of list) this.str(k); }
  bytes() { return new Uint8Array(this.buf, 0, this.off); }
}

function checkPose(p, what) {
  if (p.position.length !== 3 || p.quaternion.length !== 4) throw new RangeError(`${what}: position 3, quaternion 4`);
  for (const v of [...p.position, ...p.quaternion]) if (!Number.isFinite(v)) throw new RangeError(`${what} not finite`);
}

/**
 * The payload of a HeadsetFrame. `f`: {goal: {position, quaternion}, width, controller,
 * held: bitmask, presses: [5], bends: [5] | null, ack, known: [keys], unknown: [keys], goalValid}
 */
export function encodeHeadsetFramePayload(f) {
  checkPose(f.goal, "goal"); checkPose(f.controller, "controller");
  const w = new Writer(HF_FIXED + 64);
  for (const v of f.goal.position) w.f32(v);
  for (const v of f.goal.quaternion) w.f32(v);
  w.f32(f.width);
  for (const v of f.controller.position) w.f32(v);
  for (const v of f.controller.quaternion) w.f32(v);
  w.u8(f.held & 0x1f);
  for (let i = 0; i < 5; i++) w.u8(f.presses[i] & 0xff);
  let flags = f.bends ? FLAG_FINGERS : 0;
  if (f.goalValid === false) flags |= FLAG_NO_GOAL;
  w.u8(flags);
  w.u32(f.ack || 0);
  for (let i = 0; i < 5; i++) w.f32(f.bends ? f.bends[i] : 0);
  w.keys(f.known || []);
  w.keys(f.unknown || []);
  return w.bytes();
}

/** The datagrams (Uint8Array each) of a message: header + fragment. `sentNs` is a BigInt. */
export function encodeDatagrams(type, sessionId, seq, sentNs, payload, maxPayload = MAX_FRAGMENT_PAYLOAD) {
  const count = Math.max(1, Math.ceil(payload.length / maxPayload));
  const out = [];
  for (let i = 0; i < count; i++) {
    const chunk = payload.subarray(i * maxPayload, Math.min(payload.length, (i + 1) * maxPayload));
    const d = new Uint8Array(HEADER_SIZE + chunk.length);
    const dv = new DataView(d.buffer);
    d[0] = MAGIC0; d[1] = MAGIC1; d[2] = VERSION; d[3] = type;
    dv.setUint32(4, sessionId >>> 0, true);
    dv.setUint32(8, seq >>> 0, true);
    dv.setBigInt64(12, BigInt(sentNs), true);
    dv.setUint16(20, i, true); dv.setUint16(22, count, true); dv.setUint16(24, chunk.length, true);
    dv.setUint16(26, 0, true);
    d.set(chunk, HEADER_SIZE);
    out.push(d);
  }
  return out;
}

export function encodeHeadsetFrame(sessionId, seq, sentNs, f) {
  return encodeDatagrams(TYPE_HEADSET_FRAME, sessionId, seq, sentNs, encodeHeadsetFramePayload(f));
}

// ------------------------------------------------------------------ reading

class Reader {
  constructor(bytes) { this.b = bytes; this.dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength); this.off = 0; }
  need(n) { if (this.off + n > this.b.length) throw new CodecError(`payload ends at byte ${this.b.length}, needed ${this.off + n}`); }
  u8() { this.need(1); return this.dv.getUint8(this.off++); }
  u16() { this.need(2); const v = this.dv.getUint16(this.off, true); this.off += 2; return v; }
  u32() { this.need(4); const v = this.dv.getUint32(this.off, true); this.off += 4; return v; }
  i64() { this.need(8); const v = this.dv.getBigInt64(this.off, true); this.off += 8; return v; }
  f32() { this.need(4); const v = this.dv.getFloat32(this.off, true); this.off += 4; if (!Number.isFinite(v)) throw new CodecError("non-finite value"); return v; }
  fs(n) { const a = new Array(n); for (let i = 0; i < n; i++) a[i] = this.f32(); return a; }
  str() {
    const n = this.u8(); this.need(n);
    let s;
    try { s = utf8Dec.decode(this.b.subarray(this.off, this.off + n)); } catch (e) { throw new CodecError("string is not UTF-8"); }
    this.off += n; return s;
  }
  keys() { const n = this.u16(); const out = []; for (let i = 0; i < n; i++) out.push(this.str()); return out; }
  done() { if (this.off !== this.b.length) throw new CodecError(`${this.b.length - this.off} unexpected bytes after the message`); }
}

function enumValue(table, v, what) {
  const name = table[v];
  if (name === undefined) throw new CodecError(`undefined ${what} ${v}`);
  return name;
}

/** The header of one datagram, and its fragment payload; throws CodecError. */
export function decodeHeader(d) {
  if (d.length < HEADER_SIZE) throw new CodecError(`datagram of ${d.length} bytes is shorter than the header`);
  const dv = new DataView(d.buffer, d.byteOffset, d.byteLength);
  if (d[0] !== MAGIC0 || d[1] !== MAGIC1) throw new CodecError("bad magic");
  if (d[2] !== VERSION) throw new CodecError(`protocol version ${d[2]}`);
  const type = d[3];
  if (type !== TYPE_HEADSET_FRAME && type !== TYPE_STATION_UPDATE) throw new CodecError(`unknown message type ${type}`);
  const h = { type, sessionId: dv.getUint32(4, true), seq: dv.getUint32(8, true), sentNs: dv.getBigInt64(12, true),
    index: dv.getUint16(20, true), count: dv.getUint16(22, true), length: dv.getUint16(24, true) };
  if (h.length !== d.length - HEADER_SIZE) throw new CodecError("payload length disagrees with the datagram");
  if (h.count === 0 || h.index >= h.count) throw new CodecError(`fragment ${h.index} of ${h.count}`);
  if (h.seq === 0) throw new CodecError("sequence number 0");
  return [h, d.subarray(HEADER_SIZE)];
}

/** A StationUpdate from its payload (Unity frame); throws CodecError. */
export function decodeStationUpdatePayload(p) {
  const r = new Reader(p);
  r.need(SU_FIXED);
  const hand = { position: r.fs(3), quaternion: r.fs(4) };
  const width = r.f32();
  const status = enumValue(GOAL_STATUS, r.u8(), "goal status");
  const reason = enumValue(BLOCK_REASON, r.u8(), "block reason");
  const goalSeq = r.u32();
  const goalSentNs = r.i64();
  const state = enumValue(EPISODE_STATE, r.u8(), "episode state");
  const label = enumValue(EPISODE_LABEL, r.u8(), "episode label");
  const flags = r.u8();
  const link = enumValue(LINK_STATE, r.u8(), "link state");
  const index = r.u32();
  const count = r.u32();
  const elapsed = r.f32();
  const text = r.str();
  const keys = r.keys();
  const updates = keys.map((key) => ({ key, position: r.fs(3), quaternion: r.fs(4), velocity: r.fs(3), angular: r.fs(3) }));
  const creates = [];
  for (let n = r.u16(), i = 0; i < n; i++) {
    const type = r.str(), key = r.str(), name = r.str();
    creates.push({ type, key, name, size: r.fs(3), color: r.fs(4) });
  }
  const deletes = r.keys();
  r.done();
  return { hand, width, goal: { status, reason, text, seq: goalSeq, sentNs: goalSentNs },
    episode: { state, label, paused: (flags & 1) === 1, link, index, count, elapsed }, updates, creates, deletes };
}

/**
 * The headset's receive path for StationUpdates: header checks, the station's session,
 * sequence order, reassembly (at most 64 fragments, 8 partial messages, 0.5 s).
 * `feed(datagram, nowS)` returns a whole update or null; `counts` says what was dropped.
 */
export class UpdateReceiver {
  constructor() {
    this.session = null; this.highest = 0; this.partial = new Map();
    this.counts = { received: 0, accepted: 0, malformed: 0, stale: 0, incomplete: 0 };
  }
  feed(d, nowS) {
    this.counts.received++;
    let h, chunk;
    try { [h, chunk] = decodeHeader(d); } catch (e) { this.counts.malformed++; return null; }
    if (h.type !== TYPE_STATION_UPDATE || h.count > 64) { this.counts.malformed++; return null; }
    if (h.sessionId !== this.session) { this.session = h.sessionId; this.highest = 0; this.partial.clear(); }
    if (h.seq <= this.highest) { this.counts.stale++; return null; }
    let payload = chunk;
    if (h.count > 1) {
      for (const [s, p] of this.partial) if (nowS - p.started > 0.5) { this.partial.delete(s); this.counts.incomplete++; }
      let p = this.partial.get(h.seq);
      if (!p) {
        if (this.partial.size >= 8) { this.partial.delete(Math.min(...this.partial.keys())); this.counts.incomplete++; }
        p = { count: h.count, started: nowS, parts: new Array(h.count).fill(null), have: 0 };
        this.partial.set(h.seq, p);
      }
      if (p.count !== h.count) { this.counts.malformed++; return null; }
      if (p.parts[h.index] !== null) { this.counts.stale++; return null; }
      p.parts[h.index] = chunk.slice(); p.have++;
      if (p.have < p.count) return null;
      this.partial.delete(h.seq);
      const total = p.parts.reduce((n, c) => n + c.length, 0);
      payload = new Uint8Array(total);
      let off = 0; for (const c of p.parts) { payload.set(c, off); off += c.length; }
    }
    let msg;
    try { msg = decodeStationUpdatePayload(payload); } catch (e) { this.counts.malformed++; return null; }
    for (const s of [...this.partial.keys()]) if (s < h.seq) { this.partial.delete(s); this.counts.incomplete++; }
    this.highest = h.seq;
    this.counts.accepted++;
    msg.seq = h.seq; msg.sessionId = h.sessionId; msg.sentNs = h.sentNs;
    return msg;
  }
}
