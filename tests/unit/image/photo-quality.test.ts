/**
 * The quality verdict of a yarn photo (issue 11, item 5; src/image/photo-quality.ts): every rule
 * on its own, with its sentence, and the verdict they make together. A plain monofilament with
 * no repeat is a good photo.
 */
import { describe, expect, it } from 'vitest';
import { photoQuality, type QualityMeasures } from '../../../src/image/photo-quality';

const CLEAN: QualityMeasures = { corePx: 80, periodStrength: 0.95, textured: true, seamMismatch: 3, coreWidthVariation: 0.02, coreGapShare: 0, roomBesideCorePx: null, neighbourShare: 0, strandBeside: false, thresholdRaised: null, repeatingCoreShare: 1 };

describe('photo quality', () => {
  it('a clean photo is good, with no reasons', () => {
    expect(photoQuality(CLEAN)).toEqual({ verdict: 'good', reasons: [] });
  });

  it.each([
    ['a core of 10 px', { corePx: 10 }, 'poor', /^The core is only 10 px across: take the photo closer/],
    ['a core of 24 px', { corePx: 24 }, 'usable', /^The core is 24 px across: a closer photo/],
    ['no repeat along a textured yarn', { periodStrength: 0.1 }, 'poor', /^No repeat was found along the yarn \(strength 0\.10\)/],
    ['a weak repeat', { periodStrength: 0.4 }, 'usable', /^The repeat along the yarn is weak \(strength 0\.40\)/],
    ['a seam that does not match', { seamMismatch: 30 }, 'poor', /^The tile's seam does not match \(mismatch 30\.0\)/],
    ['a seam that shows a little', { seamMismatch: 15 }, 'usable', /^The tile's seam shows a little/],
    ['a core width that varies by a third', { coreWidthVariation: 0.33 }, 'poor', /varies by 33 % along the yarn: something touches it, or it is not one strand/],
    ['a core width that varies by 15 %', { coreWidthVariation: 0.15 }, 'usable', /varies by 15 % along the yarn\.$/],
    ['the core missing over 40 % of the band', { coreGapShare: 0.4 }, 'poor', /^The core is missing over 40 % of the yarn's length: the photo shows separate things in a row, or a yarn cut or hidden part of the way; photograph one unbroken strand\.$/],
    ['the core missing over 5 % of the band', { coreGapShare: 0.05 }, 'usable', /^The core is missing over 5 % of the yarn's length \(cut, thin or hidden there\)\.$/],
    ['20 px beside an 80 px core', { roomBesideCorePx: 20 }, 'usable', /^The photo leaves only 20 px beside the core: fuzz reaching farther is cut off/],
    ['a dense halo joined to the core', { repeatingCoreShare: 0.5 }, 'usable', /^Only 50 % of the core's width repeats with the twist: fuzz as dense as the core may be counted in it, so the diameter may be high/],
    ['no core at Otsu\'s threshold', { thresholdRaised: { from: 60, to: 130, halo: null } }, 'usable', /^No solid core showed at the threshold 60; 130 found one: check the diameter/],
    ['Otsu\'s threshold took in a halo', { thresholdRaised: { from: 60, to: 170, halo: 0.33 } }, 'usable', /^The threshold 60 took in fuzz as dense as the core \(only 33 % of that width repeats with the twist\); 170 keeps the part that repeats: check the diameter/],
    ['a thread beside the yarn along its whole length, cropped off', { strandBeside: true }, 'usable', /^A thread or yarn runs beside this one along its whole length: it was cut off the band/],
    ['a finger beside the yarn, left out', { neighbourShare: 0.07 }, 'usable', /^Something beside the yarn \(7 % of the band\) was left out of the measures and the tile/],
  ] as const)('%s', (_name, change, verdict, sentence) => {
    const q = photoQuality({ ...CLEAN, ...change });
    expect(q.verdict).toBe(verdict);
    expect(q.reasons).toHaveLength(1);
    expect(q.reasons[0]).toMatch(sentence);
  });

  it('a plain monofilament with no repeat is good', () => {
    expect(photoQuality({ ...CLEAN, textured: false, periodStrength: 0 })).toEqual({ verdict: 'good', reasons: [] });
  });

  it('poor wins over usable; the poor reasons come first', () => {
    const q = photoQuality({ ...CLEAN, corePx: 24, seamMismatch: 30 });
    expect(q.verdict).toBe('poor');
    expect(q.reasons[0]).toMatch(/^The tile's seam does not match/);
    expect(q.reasons[1]).toMatch(/^The core is 24 px across/);
  });

  it('a stray clump left out (under half a per cent of the band) is no reason', () => {
    expect(photoQuality({ ...CLEAN, neighbourShare: 0.003 }).verdict).toBe('good');
  });

  it('ample room beside the core is no reason', () => {
    expect(photoQuality({ ...CLEAN, roomBesideCorePx: 200 }).verdict).toBe('good');
  });
});
