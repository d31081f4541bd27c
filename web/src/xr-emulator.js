// An emulated Quest 3 (Meta's Immersive Web Emulation Runtime), for trying the immersive
// session without a headset (`?emulate=quest3`) and for the tests. Installs navigator.xr;
// the device is window.democollect.xrDevice (its controllers' poses and buttons can be set).
import { XRDevice, metaQuest3 } from "iwer";

const device = new XRDevice(metaQuest3);
device.installRuntime({ forceInstall: true }); // over Chromium's own navigator.xr (no device behind it here)
window.democollect = Object.assign(window.democollect || {}, { xrDevice: device });
