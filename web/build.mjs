// Build the page into the Python package (democollect/web/static): one minified bundle for
// the page (three.js included: labs run offline, no CDN), one for the optional XR emulator,
// and the HTML and CSS copied. `npm ci && npm run build`; the output is checked in.
import { build } from "esbuild";
import { copyFileSync, mkdirSync, rmSync } from "node:fs";

const out = new URL("../democollect/web/static/", import.meta.url).pathname;
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
const common = { bundle: true, minify: true, format: "esm", target: "es2022", legalComments: "none", logLevel: "info" };
await build({ ...common, entryPoints: ["src/main.js"], outfile: `${out}app.js` });
await build({ ...common, entryPoints: ["src/xr-emulator.js"], outfile: `${out}xr-emulator.js` });
for (const f of ["index.html", "style.css"]) copyFileSync(f, `${out}${f}`);
