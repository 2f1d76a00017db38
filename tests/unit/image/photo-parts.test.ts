/**
 * The parts of the yarn photo pipeline on inputs with exact answers: Otsu, the repeat period,
 * Eq. 1–4 on row profiles, EXIF orientation, the seamless wrap, manual overrides, progress and
 * cancellation — and one yarn drawn with ImageMagick (not by our generator).
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { analyzeYarnPhoto } from '../../../src/image/analyze-yarn-photo';
import { coreDiameterFromProfile } from '../../../src/image/core-diameter';
import { decodePhotoFile } from '../../../src/image/decode-node';
import { applyExifOrientation } from '../../../src/image/exif-orientation';
import { readImageHeader } from '../../../src/image/image-header';
import { histogram256, otsuThreshold } from '../../../src/image/otsu';
import { PhotoCancelledError } from '../../../src/image/photo-error';
import { findRepeatPeriod } from '../../../src/image/repeat-period';
import { seamSample, type SeamPlan } from '../../../src/image/seamless-tile';
import { syntheticYarnPhoto } from '../../../samples/synthetic-photo/synthetic-yarn-photo';

const FIXTURES = join(import.meta.dirname, '..', '..', 'fixtures', 'photos');

describe('otsu', () => {
  it('splits two modes in the middle of the gap', () => {
    const v = new Float32Array(2000);
    for (let i = 0; i < v.length; i++) v[i] = i < 1500 ? 20 + (i % 11) : 180 + (i % 13);
    const o = otsuThreshold(histogram256(v));
    expect(o.threshold).toBeGreaterThan(30);
    expect(o.threshold).toBeLessThanOrEqual(180);
    expect(Math.abs(o.threshold - 105)).toBeLessThan(3);
    expect(o.separability).toBeGreaterThan(0.95);
    expect(o.highShare).toBeCloseTo(0.25, 6);
  });
});

describe('repeat period', () => {
  it('finds a non-integer period of a slanted stripe pattern to a small fraction of a pixel', () => {
    const W = 900;
    const H = 20;
    const P = 37.4;
    const f = new Float32Array(W * H);
    for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) f[y * W + x] = 100 + 40 * Math.sin((2 * Math.PI * (x + 1.3 * y)) / P) + 15 * Math.sin((4 * Math.PI * x) / P + 1) + 0.02 * x;
    const r = findRepeatPeriod(f, W, { rowStart: 0, rowEnd: H, colStart: 0, colEnd: W, minLag: 5, maxLag: 400 });
    expect(r.period).toBeCloseTo(P, 1);
    expect(r.strength).toBeGreaterThan(0.9);
    expect(r.multiples).toBeGreaterThan(3);
  });
});

describe('core diameter (Eq. 1–4) on row profiles', () => {
  /** rows of 1 px: a core of diameter D centred at c, blurred over ±b px, on fuzz decaying from f0. */
  function profile(H: number, c: number, D: number, f0: number, decay: number, blur: number): Float64Array {
    const p = new Float64Array(H);
    const S = 20;
    for (let r = 0; r < H; r++) {
      let s = 0;
      for (let k = 0; k < S; k++) {
        const v = r + (k + 0.5) / S + (((k * 7) % S) / S - 0.5) * 2 * blur;
        const d = Math.abs(v - c) - D / 2;
        s += d <= 0 ? 1 : f0 * Math.exp(-d / decay);
      }
      p[r] = s / S;
    }
    return p;
  }

  it('recovers the core with no fuzz, sparse fuzz and a dense halo', () => {
    for (const [f0, decay] of [
      [0, 1],
      [0.2, 15],
      [0.7, 12],
    ]) {
      const p = profile(200, 100.3, 40, f0, decay, 0.8);
      const d = coreDiameterFromProfile(p, 300, 100, 20, 2);
      expect(d, `fuzz ${f0}`).not.toBeNull();
      expect(Math.abs((d?.diameterRows ?? 0) - 40), `fuzz ${f0}`).toBeLessThan(0.08 * 40);
      expect(Math.abs((d?.centerRow ?? 0) - 100.3)).toBeLessThan(0.8);
      // the guide lines lie just outside the core, and C is read on them
      expect(d?.guideTop).toBeLessThan(80.3);
      expect(d?.guideBottom).toBeGreaterThan(120.3);
      expect(d?.fuzzC).toBeCloseTo(0.5 * ((p[d?.guideTop ?? 0]) + p[d?.guideBottom ?? 0]), 6);
    }
  });

  it('measures a core inside a dense, decaying halo to 0.75 % — Eq. 3 needs its fuzz term and the fuzz gradient', () => {
    // Halos of density f0 near the core decaying over `decay` rows, two diameters, two sub-row
    // centres. Today's worst error here is 0.56 %; without the fuzz gradient carried to the edge
    // rows it is 0.6–2.1 %, without Eq. 3's fuzz term (C = 0) 1.8–8.9 %, so either fails.
    const worst: string[] = [];
    let max = 0;
    for (const [f0, decay] of [
      [0.7, 12],
      [0.9, 30],
      [0.5, 4],
      [0.4, 6],
    ]) {
      for (const c of [100.3, 99.8]) {
        for (const D of [40, 23.6]) {
          const d = coreDiameterFromProfile(profile(200, c, D, f0, decay, 0.8), 300, 100, D / 2, 2);
          const error = Math.abs((d?.diameterRows ?? 0) - D) / D;
          if (error > max) max = error;
          if (error > 0.0075) worst.push(`f0 ${f0}, decay ${decay}, centre ${c}, D ${D}: ${(error * 100).toFixed(2)} %`);
        }
      }
    }
    expect(worst, `worst ${(max * 100).toFixed(2)} %`).toEqual([]);
  });

  it('returns null when the core fills the band (no fuzz zone to read C from)', () => {
    expect(coreDiameterFromProfile(new Float64Array(50).fill(1), 10, 25, 20, 2)).toBeNull();
  });
});

describe('EXIF orientation', () => {
  // a 3×2 image whose pixels are numbered 0..5 in their red channel
  const img = { width: 3, height: 2, data: new Uint8ClampedArray(24) };
  for (let i = 0; i < 6; i++) img.data[i * 4] = i;
  const red = (o: number): number[][] => {
    const r = applyExifOrientation(img, o);
    const rows: number[][] = [];
    for (let y = 0; y < r.height; y++) rows.push(Array.from({ length: r.width }, (_v, x) => r.data[(y * r.width + x) * 4]));
    return rows;
  };
  it('maps stored pixels to displayed ones for all eight orientations', () => {
    expect(red(1)).toEqual([[0, 1, 2], [3, 4, 5]]);
    expect(red(2)).toEqual([[2, 1, 0], [5, 4, 3]]);
    expect(red(3)).toEqual([[5, 4, 3], [2, 1, 0]]);
    expect(red(4)).toEqual([[3, 4, 5], [0, 1, 2]]);
    expect(red(5)).toEqual([[0, 3], [1, 4], [2, 5]]);
    expect(red(6)).toEqual([[3, 0], [4, 1], [5, 2]]);
    expect(red(7)).toEqual([[5, 2], [4, 1], [3, 0]]);
    expect(red(8)).toEqual([[2, 5], [1, 4], [0, 3]]);
  });

  it('reads the orientation tag of a JPEG APP1 segment and applies it on decode', () => {
    const jpg = new Uint8Array(readFileSync(join(FIXTURES, 'rgb-yarn-half.jpg')));
    // APP1 "Exif\0\0" + a big-endian TIFF header with one IFD entry: 0x0112 SHORT 1 = 6
    const tiff = [0x4d, 0x4d, 0, 42, 0, 0, 0, 8, 0, 1, 0x01, 0x12, 0, 3, 0, 0, 0, 1, 0, 6, 0, 0, 0, 0, 0, 0, 0, 0];
    const app1 = [0xff, 0xe1, 0, 2 + 6 + tiff.length, 0x45, 0x78, 0x69, 0x66, 0, 0, ...tiff];
    const withExif = new Uint8Array(jpg.length + app1.length);
    withExif.set(jpg.subarray(0, 2));
    withExif.set(app1, 2);
    withExif.set(jpg.subarray(2), 2 + app1.length);
    expect(readImageHeader(withExif, 'rot.jpg').orientation).toBe(6);
    const plain = decodePhotoFile(jpg, 'plain.jpg');
    const turned = decodePhotoFile(withExif, 'rot.jpg');
    expect([turned.width, turned.height]).toEqual([plain.height, plain.width]);
    // orientation 6: displayed (x, y) is stored (y, H − 1 − x)
    const at = (im: typeof plain, x: number, y: number): number => im.data[(y * im.width + x) * 4 + 1];
    expect(at(turned, 10, 20)).toBe(at(plain, 20, plain.height - 1 - 10));
  });
});

describe('seamless wrap', () => {
  it('reads the column after the tile at t = 0 and blends back to the tile start by the fade end', () => {
    const plan: SeamPlan = { start: 100, length: 60, fade: 20, mismatch: 0 };
    const s = { ua: 0, ub: 0, w: 0 };
    seamSample(plan, 0, s);
    expect(s).toEqual({ ua: 100, ub: 160, w: 0 }); // continues tile(length − ε) = band(159.99…)
    seamSample(plan, 20, s);
    expect(s.w).toBe(1);
    seamSample(plan, 10, s);
    expect(s.w).toBeCloseTo(0.5, 6);
  });
});

describe('analyzeYarnPhoto', () => {
  const { image, truth } = syntheticYarnPhoto({ seed: 51, width: 480, height: 320, coreDiameterPx: 36, twistPeriodPx: 56, fuzzLength: 0.8, fuzzDensity: 50, angleDeg: -14 });

  it('reports progress in order and stops when cancelled', () => {
    const seen: number[] = [];
    const stages: string[] = [];
    analyzeYarnPhoto(image, { onProgress: (f, s) => (seen.push(f), stages.push(s)) });
    expect(seen[0]).toBe(0);
    expect(seen[seen.length - 1]).toBe(1);
    expect([...seen].sort((a, b) => a - b)).toEqual(seen);
    expect(new Set(stages).size).toBeGreaterThan(4);
    let calls = 0;
    expect(() => analyzeYarnPhoto(image, { isCancelled: () => ++calls > 2 })).toThrow(PhotoCancelledError);
  });

  it('follows a manual angle and crop and a manual threshold', () => {
    const auto = analyzeYarnPhoto(image);
    expect(auto.report.angleAuto).toBe(true);
    const manual = analyzeYarnPhoto(image, { angleDeg: -14, crop: { x: 40, y: 20, width: 400, height: 280 }, threshold: 40, pxPerMm: 20 });
    expect(manual.report.angleAuto).toBe(false);
    expect(manual.report.angleDeg).toBeCloseTo(-14, 6);
    expect(manual.report.threshold).toBe(40);
    expect(manual.report.autoThreshold).toBeGreaterThan(0);
    expect(Math.abs(manual.report.coreDiameterPx / truth.coreDiameterPx - 1)).toBeLessThan(0.08);
    expect(manual.report.coreDiameterMm).toBeCloseTo(manual.report.coreDiameterPx / 20, 3);
    expect(manual.report.scaleFrom).toBe('px-per-mm');
    // a 30 tex yarn at 0.6 g/cm³ is a 0.252 mm core, which sets the scale
    const fromTex = analyzeYarnPhoto(image, { tex: 30 }).report;
    expect(fromTex.scaleFrom).toBe('tex');
    expect(fromTex.coreDiameterMm).toBeCloseTo(Math.sqrt(120 / (1000 * Math.PI * 0.6)), 3);
    expect(fromTex.pxPerMm).toBeCloseTo(fromTex.coreDiameterPx / (fromTex.coreDiameterMm ?? 1), 0);
    // the band's centre is reported in the full photo's pixels, on the yarn's axis
    const t = (truth.angleDeg * Math.PI) / 180;
    const off = (manual.report.band.centerX - truth.center[0]) * Math.sin(t) + (manual.report.band.centerY - truth.center[1]) * Math.cos(t);
    expect(Math.abs(off)).toBeLessThan(2);
  });

  it('returns an appearance whose core band and aspect match the report', () => {
    const { appearance, report, binarized, tile } = analyzeYarnPhoto(image);
    expect(appearance.coreRatio).toBeCloseTo(report.coreRatio, 3);
    expect(report.coreDiameterTexturePx).toBeCloseTo(report.coreRatio * report.height, 1);
    expect(appearance.aspect).toBeCloseTo(report.tileLengthPx / report.tileHeightPx, 3);
    for (const m of Object.values(appearance.maps)) expect([m.width, m.height]).toEqual([report.width, report.height]);
    expect(tile.width).toBe(report.width);
    expect(binarized.width).toBeGreaterThan(100);
    // the opacity map is solid across the core band and clear at the tile's top and bottom rows
    const op = appearance.maps.opacity;
    const mid = (op.height >> 1) * op.width * 4;
    expect(op.data[mid]).toBe(255);
    expect(op.data[0]).toBeLessThan(40);
    // Eq. 3 on the strip between the guide lines
    expect(report.guideLines.top).toBeLessThan(report.height / 2 - report.coreDiameterTexturePx / 2 + 1);
    expect(report.fuzzRatioC).toBeGreaterThanOrEqual(0);
    expect(report.fuzzRatioC).toBeLessThan(1);
  });
});

describe('a yarn drawn with ImageMagick (tests/fixtures/photos/imagemagick-yarn.jpg)', () => {
  it('measures the core, the repeat and the angle it was drawn with', () => {
    const image = decodePhotoFile(new Uint8Array(readFileSync(join(FIXTURES, 'imagemagick-yarn.jpg'))), 'imagemagick-yarn.jpg');
    const { report } = analyzeYarnPhoto(image);
    expect(Math.abs(report.coreDiameterPx / 44 - 1)).toBeLessThan(0.08);
    expect(Math.abs(report.periodPx / 64 - 1)).toBeLessThan(0.05);
    expect(Math.abs(report.angleDeg - -18)).toBeLessThan(1);
  });
});
