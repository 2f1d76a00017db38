/**
 * Issue 11, item 4: further threshold candidates when Otsu's finds no core, and the message that
 * blames the threshold only when the user set it. The halo check of the verdict (periodic-core.ts)
 * on generated photos: a dense halo joined to the core is flagged, a clean or bouclé yarn is not.
 */
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import type { CoreDiameter } from '../../../src/image/core-diameter';
import type { Band } from '../../../src/image/rotate-crop';
import { firstWithCore, thresholdsAbove } from '../../../src/image/threshold-candidates';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';

/** A band whose scores are 40 (background), 120 (halo) and 220 (core). */
function band(): Band {
  const width = 50;
  const height = 30;
  const score = new Float32Array(width * height);
  for (let r = 0; r < height; r++) for (let c = 0; c < width; c++) score[r * width + c] = Math.abs(r - 15) < 4 ? 220 : Math.abs(r - 15) < 9 ? 120 : 40;
  return { width, height, score } as unknown as Band;
}

describe('threshold candidates', () => {
  it('above T, ascending: two-level Otsu between halo and core, and a ladder to the top of the scores', () => {
    const c = thresholdsAbove(band(), 80);
    expect(c.every((t, i) => t > 80 && t <= 254 && (i === 0 || t > c[i - 1]))).toBe(true);
    expect(c.some((t) => t > 120 && t < 220)).toBe(true);
    expect(c[c.length - 1]).toBe(254);
  });

  it('the lowest candidate that finds a core is kept', () => {
    const core = { diameterRows: 8 } as CoreDiameter;
    const tried: number[] = [];
    const found = firstWithCore([100, 140, 180], (t) => (tried.push(t), t >= 140 ? core : null));
    expect(found).toEqual({ threshold: 140, core });
    expect(tried).toEqual([100, 140]);
    expect(firstWithCore([100], () => null)).toBeNull();
  });

  it('a threshold set by hand that finds no core is named in the message', () => {
    const { image } = syntheticYarnPhoto({ seed: 9, width: 900, height: 600, coreDiameterPx: 60, twistPeriodPx: 90, angleDeg: 5 });
    expect(() => analyzeYarnPhoto(image, { name: 'y.jpg', threshold: 254 })).toThrow(/^y\.jpg: no solid yarn core found .*\(is the threshold 254 too high\?\)\.$/);
  });
});

describe('the verdict on a halo as dense as the core', () => {
  const photo = (fuzzLength: number, fuzzDensity: number, boucle = 0) => syntheticYarnPhoto({ seed: 9, width: 1400, height: 1000, coreDiameterPx: 60, twistPeriodPx: 90, angleDeg: 5, fuzzLength, fuzzDensity, boucle }).image;
  const HALO = /^Only \d+ % of the core's width repeats with the twist: fuzz as dense as the core may be counted in it/;

  it.each([
    ['fuzz 2.5 × the core, 800 hairs per 100 px', 2.5, 800],
    ['fuzz 3 × the core, 1200 hairs per 100 px', 3, 1200],
  ])('%s: flagged (the core comes out 40–130 % wide)', (_name, length, density) => {
    const r = analyzeYarnPhoto(photo(length, density), {});
    expect(r.report.coreDiameterPx).toBeGreaterThan(1.3 * 60);
    expect(r.report.quality.reasons.some((s) => HALO.test(s)), r.report.quality.reasons.join(' ')).toBe(true);
  });

  it.each([
    ['fuzz 0.6 × the core', 0.6, 40, 0],
    ['bouclé loops', 0.6, 40, 0.5],
  ])('%s: not flagged', (_name, length, density, boucle) => {
    const r = analyzeYarnPhoto(photo(length, density, boucle), {});
    expect(r.report.quality.reasons.filter((s) => HALO.test(s))).toEqual([]);
  });
});
