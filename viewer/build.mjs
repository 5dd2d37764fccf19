// Bundles src/main.js (three.js + OrbitControls + the viewer) into one minified IIFE.
// Usage: node build.mjs [outfile]   (default: the committed Python package asset)
// Deterministic: pinned versions (package-lock.json), no sourcemap, no timestamps.
import { build } from "esbuild";
import { fileURLToPath } from "node:url";
import path from "node:path";

const here = path.dirname(fileURLToPath(import.meta.url));
const outfile = process.argv[2]
  ? path.resolve(process.argv[2])
  : path.join(here, "..", "src", "coopsim", "viz", "assets", "viewer.bundle.js");

await build({
  entryPoints: [path.join(here, "src", "main.js")],
  absWorkingDir: here,
  bundle: true,
  minify: true,
  format: "iife",
  target: ["es2020"],
  legalComments: "inline",   // keeps three.js's MIT licence comment
  charset: "utf8",
  sourcemap: false,
  logLevel: "warning",
  outfile,
});
console.log(`wrote ${path.relative(process.cwd(), outfile)}`);
