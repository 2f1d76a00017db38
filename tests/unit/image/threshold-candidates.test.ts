/**
 * Issue 11, item 4: further threshold candidates when Otsu's finds no core, and the message that
 * blames the threshold only when the user set it. Over a halo as dense as the core the automatic
 * threshold goes up to the lowest candidate that keeps the rows repeating with the twist
 * (periodic-core.ts); where none does, the verdict flags it; a clean or bouclé yarn is neither.
 */
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import type { CoreDiameter } from '../../../src/image/core-diameter';
import type { Band } from '../../../src/image/rotate-crop';
import { firstWithCore, repeatMatch, thresholdsAbove } from '../../../src/image/threshold-candidates';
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

  it('over a halo, the lowest candidate whose core is 0.9–1.25 × the rows that repeat is kept', () => {
    const widths: Record<number, number> = { 100: 120, 140: 70, 180: 62, 220: 50 };
    const measure = (t: number): CoreDiameter => ({ diameterRows: widths[t] }) as CoreDiameter;
    expect(repeatMatch([100, 140, 180, 220], measure, 60)?.threshold).toBe(140);
    expect(repeatMatch([100, 220], measure, 60)).toBeNull();
    expect(repeatMatch([220], measure, 54)?.threshold).toBe(220);
  });

  it('a threshold set by hand that finds no core is named in the message', () => {
    const { image } = syntheticYarnPhoto({ seed: 9, width: 900, height: 600, coreDiameterPx: 60, twistPeriodPx: 90, angleDeg: 5 });
    expect(() => analyzeYarnPhoto(image, { name: 'y.jpg', threshold: 254 })).toThrow(/^y\.jpg: no solid yarn core found .*\(is the threshold 254 too high\?\)\.$/);
  });
});

describe('the verdict on a halo as dense as the core', () => {
  const photo = (fuzzLength: number, fuzzDensity: number, boucle = 0) => syntheticYarnPhoto({ seed: 9, width: 1400, height: 1000, coreDiameterPx: 60, twistPeriodPx: 90, angleDeg: 5, fuzzLength, fuzzDensity, boucle }).image;
  const HALO = /^Only \d+ % of the core's width repeats with the twist: fuzz as dense as the core may be counted in it/;
  const RAISED = /^The threshold \d+ took in fuzz as dense as the core \(only \d+ % of that width repeats with the twist\); \d+ keeps the part that repeats/;

  it('fuzz 2.5 × the core, 800 hairs per 100 px: the threshold goes up until the core is about the rows that repeat (within 8 %)', () => {
    const r = analyzeYarnPhoto(photo(2.5, 800), {});
    expect(Math.abs(r.report.coreDiameterPx / 60 - 1), `core ${r.report.coreDiameterPx} px`).toBeLessThanOrEqual(0.08);
    expect(r.report.quality.reasons.some((s) => RAISED.test(s)), r.report.quality.reasons.join(' ')).toBe(true);
    expect(r.report.quality.reasons.filter((s) => HALO.test(s))).toEqual([]);
  });

  it('fuzz 3 × the core, 1200 hairs per 100 px: no threshold keeps only those rows, so it is flagged (the core comes out 40–130 % wide)', () => {
    const r = analyzeYarnPhoto(photo(3, 1200), {});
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
