/**
 * Writes every map of every built-in yarn as PNG, for looking at them:
 *   npx tsx scripts/write-builtin-maps.ts OUTDIR
 * Produces OUTDIR/<name>/<map>.png (name = id without "builtin:") plus preview.png: the albedo
 * lit by the normal and AO maps, composited by the opacity over a dark backdrop, tiled twice
 * along the yarn so a seam would show.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { BUILTIN_YARNS, builtinAppearance } from '../src/image/procedural-yarn';
import type { RgbaImage, YarnMaps } from '../src/yarn/appearance';

function writePng(path: string, img: RgbaImage): void {
  const png = new PNG({ width: img.width, height: img.height });
  png.data = Buffer.from(img.data.buffer, img.data.byteOffset, img.data.byteLength);
  writeFileSync(path, PNG.sync.write(png));
}

function preview(maps: YarnMaps): RgbaImage {
  const { width: w, height: h } = maps.albedo;
  const out: RgbaImage = { width: 2 * w, height: h, data: new Uint8ClampedArray(2 * w * h * 4) };
  const L = [-0.45, 0.55, 0.7];
  const ln = Math.hypot(L[0], L[1], L[2]);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < 2 * w; x++) {
      const i = (y * w + (x % w)) * 4;
      const nx = maps.normal.data[i] / 127.5 - 1;
      const ny = maps.normal.data[i + 1] / 127.5 - 1;
      const nz = maps.normal.data[i + 2] / 127.5 - 1;
      // normal map +y is up the image: flip to a y-down light direction consistently
      const diff = Math.max(0, (nx * L[0] + ny * L[1] + nz * L[2]) / ln);
      const light = (0.35 + 0.75 * diff) * (maps.ao.data[i] / 255);
      const a = maps.opacity.data[i] / 255;
      const o = (y * 2 * w + x) * 4;
      const bg = [38, 40, 46];
      for (let c = 0; c < 3; c++) out.data[o + c] = bg[c] * (1 - a) + maps.albedo.data[i + c] * light * a;
      out.data[o + 3] = 255;
    }
  }
  return out;
}

const outDir = process.argv[2];
if (!outDir) {
  console.error('error: usage: npx tsx scripts/write-builtin-maps.ts OUTDIR');
  process.exit(2);
}
for (const id of Object.keys(BUILTIN_YARNS)) {
  const t0 = performance.now();
  const app = builtinAppearance(id);
  const ms = performance.now() - t0;
  const dir = join(outDir, id.replace(/^builtin:/, ''));
  mkdirSync(dir, { recursive: true });
  for (const [name, img] of Object.entries(app.maps)) writePng(join(dir, `${name}.png`), img);
  writePng(join(dir, 'preview.png'), preview(app.maps));
  const info = { id: app.id, label: app.label, coreRatio: app.coreRatio, aspect: app.aspect, meanColor: app.meanColor };
  writeFileSync(join(dir, 'yarn.json'), JSON.stringify(info, null, 2) + '\n');
  console.log(`${id}: ${app.maps.albedo.width}×${app.maps.albedo.height} in ${ms.toFixed(1)} ms → ${dir}`);
}
