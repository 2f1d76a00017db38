/**
 * What real yarn photos do to the pipeline (issue 11), on generated photos with known truth.
 *
 * Item 1: a yarn that fills the frame or runs off its edge. The band across the yarn
 * may reach past the photo (or the crop): the background model stands in for what lies outside,
 * and every column whose axis is in the photo counts. Generated photos a little taller than the
 * yarn and its fuzz (the fuzz cut off by the long edges), and crops that cut through the fuzz:
 * core diameter and period within ±10 % (the limit where the yarn fills the frame). Before
 * this, only the few columns wholly inside the photo were kept, and the period came out wrong
 * (strength 0) on the first two cases.
 *
 * Item 3: grooves are not holes. On a dark background the shaded groove between plies is as dark
 * as the background and falls under T; the opacity map is still opaque everywhere inside the
 * core (before: 6–11 % of the core's texels were see-through, down to alpha 0). So is a braid's or
 * a 3-strand rope's, whose grooves are nearly black on either ground (grooveDepth 0.9–0.95).
 */
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import { syntheticYarnPhoto, type SyntheticYarnPhotoOptions } from '../../../samples/synthetic-photo/synthetic-yarn-photo';
import { seeThroughInCore } from './see-through';

type Case = Partial<SyntheticYarnPhotoOptions> & { id: string; crop?: { x: number; y: number; width: number; height: number } };

const CASES: Case[] = [
  { id: 'core 100 px in a 200 px tall photo, fuzz cut off', seed: 31, width: 900, height: 200, coreDiameterPx: 100, twistPeriodPx: 110, fuzzLength: 0.6, angleDeg: 2 },
  { id: 'core 75 px in a 150 px tall photo, fuzz cut off', seed: 32, width: 900, height: 150, coreDiameterPx: 75, twistPeriodPx: 110, fuzzLength: 0.6, angleDeg: 1 },
  { id: 'core 70 px in 150 px, tilted 3°, the yarn leaving through the long edges', seed: 33, width: 900, height: 150, coreDiameterPx: 70, twistPeriodPx: 90, fuzzLength: 0.8, angleDeg: 3 },
  { id: 'a crop through the fuzz, 40 px beyond the core each side', seed: 34, width: 1200, height: 900, coreDiameterPx: 80, twistPeriodPx: 100, fuzzLength: 1, angleDeg: 0, crop: { x: 100, y: 450 - 80, width: 1000, height: 160 } },
];

describe('a yarn that fills the frame or runs off the crop', () => {
  it.each(CASES.map((c) => [c.id, c]))('%s', (_id, c) => {
    const { crop, ...options } = c as Case;
    const photo = syntheticYarnPhoto(options);
    const r = analyzeYarnPhoto(photo.image, { name: c.id, crop });
    const coreError = r.report.coreDiameterPx / photo.truth.coreDiameterPx - 1;
    const periodError = r.report.periodPx / photo.truth.periodPx - 1;
    expect(Math.abs(coreError), `core ${r.report.coreDiameterPx.toFixed(1)} px, truth ${photo.truth.coreDiameterPx}`).toBeLessThanOrEqual(0.1);
    expect(Math.abs(periodError), `period ${r.report.periodPx.toFixed(1)} px (strength ${r.report.periodStrength.toFixed(2)}), truth ${photo.truth.periodPx}`).toBeLessThanOrEqual(0.1);
    // usable, and it says why when the photo's edge leaves little room beside the core
    expect(r.report.quality.verdict, r.report.quality.reasons.join(' ')).not.toBe('poor');
    if (options.height !== undefined && options.height < 2.5 * (options.coreDiameterPx ?? 0)) {
      expect(r.report.quality.reasons.join(' ')).toMatch(/px beside the core: fuzz reaching farther is cut off/);
    }
  });
});

describe('the grooves between plies on a dark background', () => {
  it.each([
    ['two plies, fuzz 0.6', 2, 0.6],
    ['three plies, nearly bare', 3, 0.2],
    ['four plies, fuzz 0.4', 4, 0.4],
  ] as const)('%s: the core is opaque in the opacity map', (_name, plies, fuzzLength) => {
    const photo = syntheticYarnPhoto({ seed: 3, width: 900, height: 600, coreDiameterPx: 80, plies, twistPeriodPx: 100, fuzzLength, angleDeg: 5, background: 'dark', yarnColor: [0.8, 0.7, 0.5] });
    const r = analyzeYarnPhoto(photo.image, {});
    const { texels, rows } = seeThroughInCore(r);
    expect(rows).toBeGreaterThan(0.5 * r.tile.height * r.report.coreRatio);
    expect(texels, `${texels} see-through texels inside the core`).toBe(0);
  });
});

describe('braids and 3-strand ropes with deep grooves', () => {
  it.each([
    ['a 3-strand rope on a light ground', { plies: 3, grooveDepth: 0.95 }],
    ['a 3-strand rope on a dark ground', { plies: 3, grooveDepth: 0.95, background: 'dark' as const }],
    ['a 4-strand braid on a light ground', { plies: 4, braid: true, grooveDepth: 0.9 }],
    ['a 3-strand braid on a dark ground', { plies: 3, braid: true, grooveDepth: 0.95, background: 'dark' as const }],
  ])('%s: core within 8 %, period within 5 %, opaque between its edges', (_name, change) => {
    const photo = syntheticYarnPhoto({ seed: 8, width: 1200, height: 800, coreDiameterPx: 80, twistPeriodPx: 120, fuzzLength: 0.5, angleDeg: 7, ...change });
    const r = analyzeYarnPhoto(photo.image, {});
    expect(Math.abs(r.report.coreDiameterPx / photo.truth.coreDiameterPx - 1), `core ${r.report.coreDiameterPx} px`).toBeLessThanOrEqual(0.08);
    expect(Math.abs(r.report.periodPx / photo.truth.periodPx - 1), `period ${r.report.periodPx} px`).toBeLessThanOrEqual(0.05);
    expect(seeThroughInCore(r).texels, 'see-through texels inside the core').toBe(0);
  });
});

// A light yarn on a dark ground: the core's shaded rim reads as a shoulder at about half the
// coverage, and the silhouette lies outside it (core-diameter.ts). Before, the edge was taken at
// the shoulder: the core came out 14–18 % narrow with sparse fuzz (dense fuzz hid it).
describe('a yarn with a dark rim on a dark ground', () => {
  it.each([
    ['cream, two plies', { yarnColor: [0.8, 0.75, 0.6] as [number, number, number] }],
    ['cream, three plies', { yarnColor: [0.8, 0.75, 0.6] as [number, number, number], plies: 3 }],
    ['cream, one ply, level', { yarnColor: [0.8, 0.75, 0.6] as [number, number, number], plies: 1, angleDeg: 0 }],
    ['red, two plies', {}],
    ['cream, a 40 px core', { yarnColor: [0.8, 0.75, 0.6] as [number, number, number], coreDiameterPx: 40 }],
  ])('%s: the core within 3 %', (_name, change) => {
    const photo = syntheticYarnPhoto({ seed: 5, width: 1200, height: 800, coreDiameterPx: 80, twistPeriodPx: 100, fuzzLength: 0.6, angleDeg: 8, background: 'dark', ...change });
    const r = analyzeYarnPhoto(photo.image, {});
    expect(Math.abs(r.report.coreDiameterPx / photo.truth.coreDiameterPx - 1), `core ${r.report.coreDiameterPx} px, truth ${photo.truth.coreDiameterPx}`).toBeLessThanOrEqual(0.03);
  });
});

// Item 6's blur conditions: a phone that did not quite focus, or moved. Core within ±8 %, period
// within ±5 % (the limits where the fuzz is visible).
describe('defocus and camera shake', () => {
  it.each([
    ['defocus σ 2 px', { defocusPx: 2 }],
    ['defocus σ 4 px', { defocusPx: 4 }],
    ['defocus σ 8 px (a tenth of the core)', { defocusPx: 8 }],
    ['defocus σ 3 px on a dark ground', { defocusPx: 3, background: 'dark' as const }],
    ['shake 8 px along the yarn', { motionBlurPx: 8 }],
    ['shake 20 px along the yarn', { motionBlurPx: 20 }],
    ['shake 12 px across a yarn at 60°', { motionBlurPx: 12, angleDeg: 60 }],
  ])('%s', (_name, change) => {
    const photo = syntheticYarnPhoto({ seed: 7, width: 1200, height: 800, coreDiameterPx: 70, twistPeriodPx: 100, fuzzLength: 0.6, angleDeg: 10, ...change });
    const r = analyzeYarnPhoto(photo.image, {});
    expect(Math.abs(r.report.coreDiameterPx / photo.truth.coreDiameterPx - 1), `core ${r.report.coreDiameterPx} px`).toBeLessThanOrEqual(0.08);
    expect(Math.abs(r.report.periodPx / photo.truth.periodPx - 1), `period ${r.report.periodPx} px`).toBeLessThanOrEqual(0.05);
    expect(r.report.quality.verdict).not.toBe('poor');
  });
});
