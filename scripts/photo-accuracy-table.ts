/**
 * Issue 11's accuracy table: every real-world condition, on photos from the generator
 * (samples/synthetic-photo/) and on the ImageMagick-drawn ones (tests/fixtures/photos/im-*.jpg),
 * measured with the automatic threshold, as markdown:
 *   npx tsx scripts/photo-accuracy-table.ts
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { analyzeYarnPhoto } from '../src/image/analyze-yarn-photo';
import { decodePhotoFile } from '../src/image/decode-node';
import { syntheticYarnPhoto, type SyntheticYarnPhotoOptions } from '../samples/synthetic-photo/synthetic-yarn-photo';
import type { RgbaImage } from '../src/yarn/appearance';

const BASE: Partial<SyntheticYarnPhotoOptions> = { seed: 5, width: 1200, height: 800, coreDiameterPx: 80, twistPeriodPx: 100, fuzzLength: 0.6, angleDeg: 8 };
const SKIN: [number, number, number] = [0.86, 0.64, 0.52];
type Row = { condition: string; source: string; image: RgbaImage; core: number; period: number; limit: string; crop?: { x: number; y: number; width: number; height: number } };
const rows: Row[] = [];
const generated = (condition: string, change: Partial<SyntheticYarnPhotoOptions>, limit = '±8 % / ±5 %', crop?: Row['crop']): void => {
  const p = syntheticYarnPhoto({ ...BASE, ...change });
  rows.push({ condition, source: 'generator', image: p.image, core: p.truth.coreDiameterPx, period: p.truth.periodPx, limit, crop });
};
generated('clean, fuzz 0.6 × the core', {});
generated('frame filling: core 100 px in a 200 px tall photo', { width: 900, height: 200, coreDiameterPx: 100, angleDeg: 2 }, '±10 % / ±10 %');
generated('crossing both edges, tilted 3°, 150 px tall', { width: 900, height: 150, coreDiameterPx: 70, twistPeriodPx: 90, fuzzLength: 0.8, angleDeg: 3 }, '±10 % / ±10 %');
generated('a crop through the fuzz', { width: 1200, height: 900, angleDeg: 0, fuzzLength: 1 }, '±10 % / ±10 %', { x: 100, y: 450 - 80, width: 1000, height: 160 });
generated('a coil touching the core', { neighbours: [{ kind: 'blob', a: -150, b: -80, size: 50, length: 150, color: [0.75, 0.4, 0.3] }] });
generated('a fingertip touching the core', { neighbours: [{ kind: 'blob', a: 100, b: 110, size: 80, length: 180, color: SKIN }] });
generated('a thread 0.3 D thick beside it, 0.2 D off', { neighbours: [{ kind: 'yarn', b: 40 + 16 + 12, size: 24, color: [0.3, 0.5, 0.7] }] });
generated('3-strand rope, grooves 0.95', { plies: 3, grooveDepth: 0.95, twistPeriodPx: 120 });
generated('4-strand braid, grooves 0.9, dark ground', { plies: 4, braid: true, grooveDepth: 0.9, twistPeriodPx: 120, background: 'dark' });
generated('uneven light and vignetting (lightingGradient 1)', { lightingGradient: 1 });
generated('defocus σ 4 px', { defocusPx: 4 });
generated('camera shake 20 px', { motionBlurPx: 20 });
generated('sensor noise σ 12, JPEG q70', { noise: 12, jpegQuality: 70 });
generated('heavy fuzz, light ground: 2.5 × the core, 250 hairs / 100 px', { fuzzLength: 2.5, fuzzDensity: 250, coreDiameterPx: 60, twistPeriodPx: 90 });
generated('heavy fuzz, light ground: 3 ×, 300 hairs / 100 px', { fuzzLength: 3, fuzzDensity: 300, coreDiameterPx: 60, twistPeriodPx: 90 });
generated('extreme halo, light ground: 2 ×, 400 hairs / 100 px', { fuzzLength: 2, fuzzDensity: 400, coreDiameterPx: 60, twistPeriodPx: 90 });
generated('extreme halo, light ground: 2.5 ×, 800 hairs / 100 px', { fuzzLength: 2.5, fuzzDensity: 800, coreDiameterPx: 60, twistPeriodPx: 90 });
generated('extreme halo, light ground: 3 ×, 1200 hairs / 100 px', { fuzzLength: 3, fuzzDensity: 1200, coreDiameterPx: 60, twistPeriodPx: 90 });
generated('mohair 3 ×, dark ground', { fuzzLength: 3, fuzzDensity: 260, background: 'dark', yarnColor: [0.86, 0.7, 0.76], coreDiameterPx: 52, twistPeriodPx: 120 });
generated('12 MP, 4000 × 3000, core 160 px', { width: 4000, height: 3000, coreDiameterPx: 160, twistPeriodPx: 240 });

const dir = join(import.meta.dirname, '..', 'tests', 'fixtures', 'photos');
const truth = JSON.parse(readFileSync(join(dir, 'im-conditions.json'), 'utf8')) as Record<string, { coreDiameterPx: number; periodPx: number; fillsFrame?: boolean }>;
for (const [name, t] of Object.entries(truth)) {
  rows.push({ condition: name, source: 'ImageMagick', image: decodePhotoFile(new Uint8Array(readFileSync(join(dir, name))), name), core: t.coreDiameterPx, period: t.periodPx, limit: t.fillsFrame ? '±10 % / ±10 %' : '±8 % / ±5 %' });
}

const pct = (x: number): string => `${x >= 0 ? '+' : '−'}${Math.abs(100 * x).toFixed(1)} %`;
console.log('| condition | photo | core (truth) | core error | period error | limit core / period | verdict |');
console.log('|---|---|---|---|---|---|---|');
for (const r of rows) {
  try {
    const out = analyzeYarnPhoto(r.image, { crop: r.crop });
    const ce = out.report.coreDiameterPx / r.core - 1;
    const pe = out.report.periodPx / r.period - 1;
    console.log(`| ${r.condition} | ${r.source} | ${out.report.coreDiameterPx.toFixed(1)} (${r.core}) | ${pct(ce)} | ${pct(pe)} | ${r.limit} | ${out.report.quality.verdict} |`);
  } catch (e) {
    console.log(`| ${r.condition} | ${r.source} | — (${r.core}) | refused | | ${r.limit} | ${(e as Error).message} |`);
  }
}
