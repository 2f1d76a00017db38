/**
 * A band laid across separate things in a row (issue 11, item 5: "no photo of several strands or
 * of a fabric exits 0 without a poor verdict"): the core missing at the axis over part of the
 * band's length (band-measures.ts coreGapShare). A figure of a knitting chart beside a photo of a
 * swatch used to pass as one thick yarn, "usable" (the median core width does not see the white
 * gap between them); a yarn hidden over part of its length likewise.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import { decodePhotoFile } from '../../../src/image/decode-node';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';

const MISSING = /^The core is missing over (\d+) % of the yarn's length/;

/** A 900 × 400 yarn along x, with the columns [x0, x1) painted over by the background 150 rows above. */
function hidden(x0: number, x1: number) {
  const W = 900;
  const { image } = syntheticYarnPhoto({ seed: 12, width: W, height: 400, coreDiameterPx: 60, twistPeriodPx: 90, fuzzLength: 0.6, angleDeg: 0 });
  for (let y = 120; y < 280; y++) for (let x = x0; x < x1; x++) image.data.copyWithin((y * W + x) * 4, ((y - 115) * W + x) * 4, ((y - 115) * W + x + 1) * 4);
  return image;
}

describe('the core missing along the band', () => {
  it('a figure, a knitting chart and a photo of its swatch side by side, is poor, saying what is wrong', () => {
    const bytes = readFileSync(join(import.meta.dirname, '../../fixtures/photos/knitting-program-figure.jpg'));
    const q = analyzeYarnPhoto(decodePhotoFile(bytes, 'figure.jpg'), { name: 'figure.jpg' }).report.quality;
    expect(q.verdict).toBe('poor');
    expect(q.reasons[0]).toMatch(MISSING);
    expect(q.reasons[0]).toMatch(/the photo shows separate things in a row, or a yarn cut or hidden part of the way; photograph one unbroken strand\.$/);
  });

  it('a yarn hidden over a third of its length is poor', () => {
    const q = analyzeYarnPhoto(hidden(300, 600), {}).report.quality;
    expect(q.verdict).toBe('poor');
    expect(Number(q.reasons.find((s) => MISSING.test(s))?.match(MISSING)?.[1])).toBeGreaterThan(20);
  });

  // (the break also spoils the repeat here, which makes the verdict poor on its own)
  it('hidden over a few percent of its length: not good, saying so', () => {
    const q = analyzeYarnPhoto(hidden(420, 460), {}).report.quality;
    expect(q.verdict, q.reasons.join(' ')).not.toBe('good');
    expect(q.reasons.some((s) => /^The core is missing over \d+ % of the yarn's length \(cut, thin or hidden there\)\.$/.test(s)), q.reasons.join(' ')).toBe(true);
  });

  it('one unbroken strand: no word of it', () => {
    const q = analyzeYarnPhoto(hidden(0, 0), {}).report.quality;
    expect(q.reasons.filter((s) => MISSING.test(s))).toEqual([]);
  });
});
