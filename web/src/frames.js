// The wire's Unity frame (left-handed, y up; docs/protocol.md section 3) and three.js's
// (right-handed, y up) differ by the sign of z: a mirror, so a position maps to
// (x, y, -z) and a quaternion to (-x, -y, z, w), both ways. The station's world frame is
// then: forward (world +x) = three -z, left (world +y) = three -x, up (world +z) = three +y.
import * as THREE from "three";

export function unityToThreePosition(p, out = new THREE.Vector3()) { return out.set(p[0], p[1], -p[2]); }
export function unityToThreeQuaternion(q, out = new THREE.Quaternion()) { return out.set(-q[0], -q[1], q[2], q[3]); }
export function threeToUnityPosition(v) { return [v.x, v.y, -v.z]; }
export function threeToUnityQuaternion(q) { return [-q.x, -q.y, q.z, q.w]; }

/** A world-frame position (x forward, y left, z up) in three.js coordinates of the station root. */
export function worldToThreePosition(w, out = new THREE.Vector3()) { return out.set(-w[1], w[2], -w[0]); }
