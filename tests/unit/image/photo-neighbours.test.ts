/**
 * Issue 11, item 2: objects beside the yarn — a fingertip, a piece of the coil a rope lies on —
 * are left out of the diameter, the fuzz reach and the tile (src/image/neighbour-mask.ts), and the
 * verdict says so. Generated photos (samples/synthetic-photo/neighbours.ts) of the same yarn with
 * and without the neighbour: with it, the core within ±8 % of the truth, and the tile the height
 * and colour of the tile without it. Before, the tile took in the finger (2.7× as tall) and its
 * skin colour. A photo with nothing beside the yarn never gets the sentence.
 */
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto, type YarnPhotoResult } from '../../../src/image/analyze-yarn-photo';
import type { Neighbour } from '../../../samples/synthetic-photo/neighbours';
import { syntheticYarnPhoto, type SyntheticYarnPhotoOptions } from '../../../samples/synthetic-photo/synthetic-yarn-photo';

const D = 80;
const SKIN: [number, number, number] = [0.86, 0.64, 0.52];
const ROPE: [number, number, number] = [0.75, 0.4, 0.3];
const BASE: Partial<SyntheticYarnPhotoOptions> = { seed: 5, width: 1200, height: 800, coreDiameterPx: D, twistPeriodPx: 100, fuzzLength: 0.6, angleDeg: 8 };

const CASES: Array<[string, Partial<SyntheticYarnPhotoOptions>, Neighbour]> = [
  ['a fingertip touching the core', {}, { kind: 'blob', a: 100, b: D / 2 + 70, size: 80, length: 180, color: SKIN }],
  ['a piece of the coil touching the core over 300 px', {}, { kind: 'blob', a: -150, b: -(D / 2 + 40), size: 50, length: 150, color: ROPE }],
  ['a piece of the coil 10 px off the core', {}, { kind: 'blob', a: 200, b: D / 2 + 55, size: 45, length: 150, color: ROPE }],
  ['a fingertip on a dark background', { background: 'dark', yarnColor: [0.8, 0.75, 0.6] }, { kind: 'blob', a: -60, b: -(D / 2 + 60), size: 75, length: 170, color: SKIN }],
  ['a fingertip in a long, dense fuzz', { fuzzLength: 1.5, fuzzDensity: 250 }, { kind: 'blob', a: 0, b: D / 2 + 90, size: 80, length: 180, color: SKIN }],
];

const LEFT_OUT = /^Something beside the yarn \(\d+ % of the band\) was left out of the measures and the tile/;

function analyse(options: Partial<SyntheticYarnPhotoOptions>): { r: YarnPhotoResult; truth: number } {
  const photo = syntheticYarnPhoto({ ...BASE, ...options });
  return { r: analyzeYarnPhoto(photo.image, {}), truth: photo.truth.coreDiameterPx };
}

describe('objects beside the yarn are left out', () => {
  it.each(CASES)('%s', (_name, options, neighbour) => {
    const alone = analyse(options).r;
    const { r, truth } = analyse({ ...options, neighbours: [neighbour] });
    // the same measures as the photo without it
    expect(Math.abs(r.report.coreDiameterPx / alone.report.coreDiameterPx - 1), `core ${r.report.coreDiameterPx} px, alone ${alone.report.coreDiameterPx} px`).toBeLessThanOrEqual(0.02);
    expect(Math.abs(r.report.coreDiameterPx / truth - 1)).toBeLessThanOrEqual(0.08);
    expect(Math.abs(r.report.periodPx / alone.report.periodPx - 1)).toBeLessThanOrEqual(0.02);
    // the tile: as tall, and without the neighbour's colour
    expect(Math.abs(r.report.tileHeightPx / alone.report.tileHeightPx - 1), `tile ${r.report.tileHeightPx} px tall, alone ${alone.report.tileHeightPx} px`).toBeLessThanOrEqual(0.1);
    const colourShift = Math.max(...r.report.meanColor.map((c, i) => Math.abs(c - alone.report.meanColor[i])));
    expect(colourShift).toBeLessThan(0.03);
    expect(r.report.quality.reasons.some((s) => LEFT_OUT.test(s)), r.report.quality.reasons.join(' ')).toBe(true);
    expect(r.report.quality.verdict).toBe('usable');
  });

  it.each([
    ['plain, light', {}],
    ['bouclé, dark', { boucle: 0.9, background: 'dark' as const }],
    ['long dense fuzz', { fuzzLength: 1.5, fuzzDensity: 250 }],
    ['three plies on a dark background (dark grooves)', { plies: 3, background: 'dark' as const, yarnColor: [0.8, 0.75, 0.6] as [number, number, number] }],
  ])('nothing beside the yarn, nothing left out: %s', (_name, options) => {
    const { r } = analyse(options);
    expect(r.report.quality.reasons.filter((s) => LEFT_OUT.test(s))).toEqual([]);
  });
});

// A thin thread lying beside the yarn along its whole length: the rows past T thin out in the gap
// and fill again at the thread (band-fit.ts fuzzExtentRows), so the band is cropped short of it.
// Before, the tile took in the thread (1.7× as tall, its blue in the colour) and the verdict was good.
describe('a thread beside the yarn along its whole length', () => {
  const BLUE: [number, number, number] = [0.3, 0.5, 0.7];
  it.each([
    ['0.3 D thick, 0.2 D off the core', 0.3, 0.2],
    ['0.3 D thick, 0.5 D off the core', 0.3, 0.5],
    ['0.2 D thick, 0.1 D off the core', 0.2, 0.1],
  ])('%s: cut off the band, the tile as without it, and said', (_name, size, gap) => {
    const alone = analyse({}).r;
    const { r, truth } = analyse({ neighbours: [{ kind: 'yarn', b: D / 2 + gap * D + (size * D) / 2, size: size * D, color: BLUE }] });
    expect(Math.abs(r.report.coreDiameterPx / truth - 1)).toBeLessThanOrEqual(0.08);
    expect(r.report.tileHeightPx, `tile ${r.report.tileHeightPx} px tall, alone ${alone.report.tileHeightPx} px`).toBeLessThanOrEqual(1.1 * alone.report.tileHeightPx);
    const colourShift = Math.max(...r.report.meanColor.map((c, i) => Math.abs(c - alone.report.meanColor[i])));
    expect(colourShift).toBeLessThan(0.03);
    expect(r.report.quality.reasons.some((s) => /^A thread or yarn runs beside this one along its whole length: it was cut off the band/.test(s)), r.report.quality.reasons.join(' ')).toBe(true);
  });
});
