/**
 * Accuracy of the yarn photo pipeline (issue 3, item 11) on generated photos with known truth:
 * core diameter (Eq. 1–4 of the fuzzy-yarn paper) within ±8%, repeat period within ±5%, and a
 * seam no more visible than an ordinary column step. The set spans fuzz length 0–3× the core,
 * fuzz density, rotation ±30°, light and dark backgrounds, bouclé, JPEG artefacts, plies,
 * uneven lighting and sensor noise. Prints the error table (console.info) for the record.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import { syntheticYarnPhoto, type SyntheticYarnPhotoOptions } from '../../../samples/synthetic-photo/synthetic-yarn-photo';
import type { RgbaImage } from '../../../src/yarn/appearance';

type Case = Partial<SyntheticYarnPhotoOptions> & { id: string };

const SMALL = { width: 600, height: 400 };
const CASES: Case[] = (
  [
  { id: 'smooth, no fuzz', seed: 1, coreDiameterPx: 40, twistPeriodPx: 64, fuzzLength: 0, fuzzDensity: 0, angleDeg: 0 },
  { id: 'fine fuzz 0.3×', seed: 2, coreDiameterPx: 36, twistPeriodPx: 50, fuzzLength: 0.3, fuzzDensity: 30, angleDeg: 12, plies: 3 },
  { id: 'fuzz 0.6×', seed: 3, coreDiameterPx: 44, twistPeriodPx: 70, fuzzLength: 0.6, fuzzDensity: 40, angleDeg: -8 },
  { id: 'dense 1×, dark', seed: 4, coreDiameterPx: 40, twistPeriodPx: 60, fuzzLength: 1, fuzzDensity: 120, angleDeg: 25, background: 'dark', yarnColor: [0.85, 0.8, 0.7] },
  { id: 'sparse 1.5×, −30°', seed: 5, coreDiameterPx: 34, twistPeriodPx: 56, fuzzLength: 1.5, fuzzDensity: 15, angleDeg: -30 },
  { id: 'halo 2×, dark', seed: 6, coreDiameterPx: 32, twistPeriodPx: 52, fuzzLength: 2, fuzzDensity: 160, angleDeg: 5, background: 'dark', yarnColor: [0.9, 0.75, 0.8] },
  { id: 'long 2.5×', seed: 7, coreDiameterPx: 30, twistPeriodPx: 48, fuzzLength: 2.5, fuzzDensity: 60, angleDeg: 18 },
  { id: 'mohair 3×, dark', seed: 8, coreDiameterPx: 30, twistPeriodPx: 60, fuzzLength: 3, fuzzDensity: 200, angleDeg: -15, background: 'dark', yarnColor: [0.86, 0.7, 0.76] },
  { id: 'long 3×, +30°', seed: 9, coreDiameterPx: 28, twistPeriodPx: 44, fuzzLength: 3, fuzzDensity: 50, angleDeg: 30, yarnColor: [0.25, 0.3, 0.55] },
  { id: 'bouclé 0.5', seed: 10, coreDiameterPx: 38, twistPeriodPx: 48, fuzzLength: 0.4, fuzzDensity: 30, boucle: 0.5, angleDeg: 7 },
  { id: 'bouclé 0.9, dark', seed: 11, coreDiameterPx: 36, twistPeriodPx: 54, fuzzLength: 0.4, fuzzDensity: 30, boucle: 0.9, angleDeg: -22, background: 'dark', yarnColor: [0.83, 0.66, 0.38] },
  { id: 'JPEG q60', seed: 12, coreDiameterPx: 42, twistPeriodPx: 66, fuzzLength: 0.8, fuzzDensity: 50, angleDeg: 15, jpegQuality: 60 },
  { id: 'JPEG q80, dark', seed: 13, coreDiameterPx: 34, twistPeriodPx: 58, fuzzLength: 1.2, fuzzDensity: 90, angleDeg: -12, background: 'dark', yarnColor: [0.7, 0.85, 0.6], jpegQuality: 80 },
  { id: 'single ply', seed: 14, coreDiameterPx: 40, twistPeriodPx: 40, fuzzLength: 0.5, fuzzDensity: 30, plies: 1, angleDeg: 20 },
  { id: 'four plies', seed: 15, coreDiameterPx: 48, twistPeriodPx: 90, fuzzLength: 0.5, fuzzDensity: 30, plies: 4, angleDeg: -25 },
  { id: 'long period', seed: 16, coreDiameterPx: 36, twistPeriodPx: 120, fuzzLength: 0.7, fuzzDensity: 40, angleDeg: 3 },
  { id: 'thin core 24 px', seed: 17, coreDiameterPx: 24, twistPeriodPx: 40, fuzzLength: 1, fuzzDensity: 60, angleDeg: -5 },
  { id: 'thick core 70 px', seed: 18, coreDiameterPx: 70, twistPeriodPx: 100, fuzzLength: 0.4, fuzzDensity: 40, angleDeg: 10 },
  { id: 'uneven light, grain', seed: 19, coreDiameterPx: 40, twistPeriodPx: 62, fuzzLength: 1, fuzzDensity: 60, angleDeg: -18, lightingGradient: 1, backgroundTexture: 0.8 },
  { id: 'noise σ8, dark', seed: 20, coreDiameterPx: 38, twistPeriodPx: 58, fuzzLength: 1.8, fuzzDensity: 100, angleDeg: 28, background: 'dark', yarnColor: [0.95, 0.95, 0.92], noise: 8 },
  { id: 'low contrast', seed: 21, coreDiameterPx: 40, twistPeriodPx: 60, fuzzLength: 0.6, fuzzDensity: 40, angleDeg: -10, yarnColor: [0.7, 0.68, 0.62] },
  { id: 'dense 2.5×, light', seed: 22, coreDiameterPx: 34, twistPeriodPx: 50, fuzzLength: 2.5, fuzzDensity: 120, angleDeg: 22, yarnColor: [0.45, 0.25, 0.2] },
  ] satisfies Case[]
).map((c) => ({ ...SMALL, ...c }));

/**
 * Seam visibility of a tile: mean absolute difference (premultiplied colour and opacity, 0..255)
 * across the horizontal wrap, divided by the mean difference between neighbouring columns.
 */
function seamRatio(tile: RgbaImage): number {
  const { width: W, height: H, data: d } = tile;
  const step = (x0: number, x1: number): number => {
    let s = 0;
    for (let y = 0; y < H; y++) {
      const i = (y * W + x0) * 4;
      const j = (y * W + x1) * 4;
      const a = d[i + 3] / 255;
      const b = d[j + 3] / 255;
      for (let c = 0; c < 3; c++) s += Math.abs(d[i + c] * a - d[j + c] * b);
      s += Math.abs(d[i + 3] - d[j + 3]);
    }
    return s / (4 * H);
  };
  let inner = 0;
  for (let x = 0; x < W - 1; x++) inner += step(x, x + 1);
  return step(W - 1, 0) / (inner / (W - 1));
}

interface Row {
  id: string;
  trueD: number;
  d: number;
  trueP: number;
  p: number;
  seam: number;
}

const rows: Row[] = [];
const pct = (x: number, truth: number): number => (100 * (x - truth)) / truth;

afterAll(() => {
  if (rows.length === 0) return;
  const lines = rows.map(
    (r) =>
      `${r.id.padEnd(22)} D ${String(r.trueD).padStart(3)} → ${r.d.toFixed(1).padStart(5)} (${pct(r.d, r.trueD).toFixed(1).padStart(5)}%)  ` +
      `P ${String(r.trueP).padStart(3)} → ${r.p.toFixed(1).padStart(5)} (${pct(r.p, r.trueP).toFixed(2).padStart(5)}%)  seam ${r.seam.toFixed(2)}`,
  );
  const eD = rows.map((r) => Math.abs(pct(r.d, r.trueD)));
  const eP = rows.map((r) => Math.abs(pct(r.p, r.trueP)));
  const mean = (a: number[]): number => a.reduce((s, x) => s + x, 0) / a.length;
  lines.push(
    `${rows.length} photos: |ΔD| max ${Math.max(...eD).toFixed(2)}% mean ${mean(eD).toFixed(2)}%; |ΔP| max ${Math.max(...eP).toFixed(2)}% mean ${mean(eP).toFixed(2)}%; seam ratio max ${Math.max(...rows.map((r) => r.seam)).toFixed(2)}`,
  );
  console.info(`yarn photo accuracy (core diameter D, repeat period P, seam = wrap step / mean column step)\n${lines.join('\n')}`);
});

function check(c: Case): void {
  const { id, ...options } = c;
  const photo = syntheticYarnPhoto(options);
  const { report, tile } = analyzeYarnPhoto(photo.image, { name: id });
  const row: Row = { id, trueD: photo.truth.coreDiameterPx, d: report.coreDiameterPx, trueP: photo.truth.periodPx, p: report.periodPx, seam: seamRatio(tile) };
  rows.push(row);
  expect(Math.abs(pct(row.d, row.trueD)), `${id}: core diameter ${row.d} px vs ${row.trueD} px`).toBeLessThanOrEqual(8);
  expect(Math.abs(pct(row.p, row.trueP)), `${id}: period ${row.p} px vs ${row.trueP} px`).toBeLessThanOrEqual(5);
  expect(row.seam, `${id}: seam ratio`).toBeLessThanOrEqual(1.5);
  // the maps are power-of-two sized and the angle is found
  expect(Math.log2(report.width) % 1).toBe(0);
  expect(Math.log2(report.height) % 1).toBe(0);
  expect(Math.abs(report.angleDeg - photo.truth.angleDeg)).toBeLessThan(1);
  // a clean photo of one strand measured this well is never judged poor (photo-quality.ts)
  expect(report.quality.verdict, `${id}: ${report.quality.reasons.join(' ')}`).not.toBe('poor');
}

describe('yarn photo → core diameter, repeat period, seamless tile (generated photos)', () => {
  it.each(CASES.map((c) => [c.id, c] as const))('%s', (_id, c) => check(c));

  it('a 12 MP photo', () => {
    check({ id: '12 MP, 4000×3000', seed: 31, width: 4000, height: 3000, coreDiameterPx: 160, twistPeriodPx: 240, fuzzLength: 1.2, fuzzDensity: 40, angleDeg: 14 });
  });
});
