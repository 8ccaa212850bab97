// Writes two classic scripts for the page, so it works offline and from file://:
//   WASM_JS:    self.SYMWASM_WASM_BASE64 = "<the .wasm, base64>";
//   SAMPLES_JS: self.SYM_SAMPLES = [{name, format, text}, ...]  (the bundled assets)
// Usage: node embed.mjs WASM WASM_JS SAMPLES_JS ASSETS_DIR [EXTRA_DIR...]  (ASSETS_DIR may be missing)
// Each EXTRA_DIR (e.g. the paper's shapes in ../shared/data/paper, when present) adds all its
// .obj files as `<dir name>/<file>`.
import { readFileSync, writeFileSync, existsSync, readdirSync } from 'node:fs';
import { join, basename } from 'node:path';

const [wasmPath, wasmJs, samplesJs, assetsDir, ...extraDirs] = process.argv.slice(2);
if (!assetsDir) {
  console.error('usage: node embed.mjs WASM WASM_JS SAMPLES_JS ASSETS_DIR [EXTRA_DIR...]');
  process.exit(2);
}

const b64 = readFileSync(wasmPath).toString('base64');
writeFileSync(wasmJs, `self.SYMWASM_WASM_BASE64 = "${b64}";\n`);

// The samples the page offers: every file of ASSETS_DIR in a format we read (none is fine),
// in name order.
const FORMAT_OF_EXT = { obj: 'obj', txt: 'txt', xyz: 'txt', geojson: 'geojson', json: 'geojson', wkt: 'wkt', svg: 'svg' };

const samples = [];
const assets = existsSync(assetsDir) ? readdirSync(assetsDir).sort() : [];
for (const name of assets) {
  const format = FORMAT_OF_EXT[name.split('.').pop().toLowerCase()];
  if (format) samples.push({ name, format, text: readFileSync(join(assetsDir, name), 'utf8') });
}
for (const dir of extraDirs) {
  if (!existsSync(dir)) continue;
  for (const file of readdirSync(dir).filter((f) => f.endsWith('.obj')).sort()) {
    samples.push({ name: `${basename(dir)}/${file}`, format: 'obj', text: readFileSync(join(dir, file), 'utf8') });
  }
}
writeFileSync(samplesJs, `self.SYM_SAMPLES = ${JSON.stringify(samples)};\n`);
console.log(`embed: ${b64.length} base64 chars, ${samples.length} samples`);
