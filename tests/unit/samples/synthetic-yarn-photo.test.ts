import { describe, expect, it } from 'vitest';
import { decode } from 'jpeg-js';
import type { RgbaImage } from '../../../src/yarn/appearance';
import {
  SAMPLE_YARNS,
  SYNTHETIC_PHOTO_DEFAULTS,
  syntheticYarnPhoto,
  type SyntheticYarnPhotoOptions,
  type SyntheticYarnPhotoTruth,
} from '../../../samples/synthetic-photo/synthetic-yarn-photo';

// small photos keep the suite fast
const SMALL: Partial<SyntheticYarnPhotoOptions> = {
  seed: 5,
  width: 400,
  height: 300,
  coreDiameterPx: 60,
  twistPeriodPx: 50,
  fuzzLength: 0.5,
  fuzzDensity: 40,
  angleDeg: 0,
  yarnColor: [0.8, 0.2, 0.15],
  backgroundColor: [0.88, 0.88, 0.86],
  backgroundTexture: 0.3,
  lightingGradient: 0,
  noise: 3,
};

function px(img: RgbaImage, x: number, y: number): [number, number, number] {
  const i = (y * img.width + x) * 4;
  return [img.data[i], img.data[i + 1], img.data[i + 2]];
}

/** bilinear luminance at a fractional position (pixel centres at +0.5) */
function lumAt(img: RgbaImage, fx: number, fy: number): number {
  const x = fx - 0.5;
  const y = fy - 0.5;
  const x0 = Math.max(0, Math.min(img.width - 2, Math.floor(x)));
  const y0 = Math.max(0, Math.min(img.height - 2, Math.floor(y)));
  const tx = x - x0;
  const ty = y - y0;
  const l = (xx: number, yy: number): number => {
    const [r, g, b] = px(img, xx, yy);
    return 0.299 * r + 0.587 * g + 0.114 * b;
  };
  return (l(x0, y0) * (1 - tx) + l(x0 + 1, y0) * tx) * (1 - ty) + (l(x0, y0 + 1) * (1 - tx) + l(x0 + 1, y0 + 1) * tx) * ty;
}

/** yarn-local (a along the axis, b across) of pixel (x, y), from the truth alone */
function local(truth: SyntheticYarnPhotoTruth, x: number, y: number): [number, number] {
  const t = (truth.angleDeg * Math.PI) / 180;
  const dx = x + 0.5 - truth.center[0];
  const dy = y + 0.5 - truth.center[1];
  // axis (cos t, −sin t) on screen (y down), across (sin t, cos t)
  return [dx * Math.cos(t) - dy * Math.sin(t), dx * Math.sin(t) + dy * Math.cos(t)];
}

function onAxis(truth: SyntheticYarnPhotoTruth, a: number, b: number): [number, number] {
  const t = (truth.angleDeg * Math.PI) / 180;
  return [truth.center[0] + a * Math.cos(t) + b * Math.sin(t), truth.center[1] - a * Math.sin(t) + b * Math.cos(t)];
}

/** lag (fractional, parabolic refinement) of the autocorrelation peak of the core centre line */
function periodAlongAxis(img: RgbaImage, truth: SyntheticYarnPhotoTruth, minLag: number, maxLag: number): number {
  const R = truth.coreDiameterPx / 2;
  const half = truth.yarnLengthPx / 2 - 4;
  const prof: number[] = [];
  for (let a = -half; a <= half; a += 1) {
    let s = 0;
    let n = 0;
    for (let b = -0.3 * R; b <= 0.3 * R; b += 1) {
      const [x, y] = onAxis(truth, a, b);
      if (x < 1 || y < 1 || x > img.width - 1 || y > img.height - 1) continue;
      s += lumAt(img, x, y);
      n++;
    }
    if (n > 0) prof.push(s / n);
  }
  const mean = prof.reduce((p, v) => p + v, 0) / prof.length;
  const z = prof.map((v) => v - mean);
  const ac = (lag: number): number => {
    let s = 0;
    for (let i = 0; i + lag < z.length; i++) s += z[i] * z[i + lag];
    return s / (z.length - lag);
  };
  let best = minLag;
  let bestV = -Infinity;
  for (let lag = minLag; lag <= maxLag; lag++) {
    const v = ac(lag);
    if (v > bestV) {
      bestV = v;
      best = lag;
    }
  }
  const l = ac(best - 1);
  const r = ac(best + 1);
  const den = l - 2 * bestV + r;
  return den < 0 ? best + (0.5 * (l - r)) / den : best;
}

describe('syntheticYarnPhoto', () => {
  it('is deterministic per seed', () => {
    const a = syntheticYarnPhoto(SMALL);
    const b = syntheticYarnPhoto(SMALL);
    const c = syntheticYarnPhoto({ ...SMALL, seed: 6 });
    expect(a.image.width).toBe(400);
    expect(a.image.height).toBe(300);
    expect(a.image.data.length).toBe(400 * 300 * 4);
    expect(Buffer.from(a.image.data).equals(Buffer.from(b.image.data))).toBe(true);
    expect(Buffer.from(a.image.data).equals(Buffer.from(c.image.data))).toBe(false);
    expect(a.jpeg).toBeNull();
  });

  it('reports the truth it was asked for', () => {
    const cheap = { ...SMALL, fuzzDensity: 0 };
    const { truth } = syntheticYarnPhoto({ ...cheap, angleDeg: 30, twistPeriodPx: 47.5 });
    expect(truth.coreDiameterPx).toBe(60);
    expect(truth.periodPx).toBe(47.5);
    expect(truth.angleDeg).toBe(30);
    expect(truth.center).toEqual([200, 150]);
    expect(truth.fuzzLengthPx).toBeCloseTo(30, 9);
    // the axis through the centre at 30° leaves through the left and right edges
    expect(truth.yarnLengthPx).toBeCloseTo(400 / Math.cos(Math.PI / 6), 6);
    expect(syntheticYarnPhoto({ ...cheap, angleDeg: 0 }).truth.yarnLengthPx).toBeCloseTo(400, 9);
    // bouclé loops widen the envelope to a core diameter
    expect(syntheticYarnPhoto({ ...cheap, boucle: 0.5 }).truth.fuzzLengthPx).toBeCloseTo(60, 9);
    expect(SYNTHETIC_PHOTO_DEFAULTS.width).toBe(1600);
    expect(SYNTHETIC_PHOTO_DEFAULTS.height).toBe(1200);
  });

  it('draws an opaque yarn-coloured core band and leaves background beyond the envelope', () => {
    for (const angleDeg of [0, 17, -30]) {
      const { image, truth } = syntheticYarnPhoto({ ...SMALL, angleDeg });
      const R = truth.coreDiameterPx / 2;
      const far = R + truth.fuzzLengthPx + 2;
      let core = 0;
      let back = 0;
      let badCore = 0;
      let worstBack = 0;
      for (let y = 0; y < image.height; y++) {
        for (let x = 0; x < image.width; x++) {
          const [, b] = local(truth, x, y);
          const [r, g, bl] = px(image, x, y);
          if (Math.abs(b) < 0.4 * truth.coreDiameterPx) {
            core++;
            // red-dominated, clearly darker than the pale ground
            if (!(r / (r + g + bl + 1) > 0.5 && 0.299 * r + 0.587 * g + 0.114 * bl < 170)) badCore++;
          } else if (Math.abs(b) > far) {
            back++;
            const err = Math.max(Math.abs(r - 0.88 * 255), Math.abs(g - 0.88 * 255), Math.abs(bl - 0.86 * 255));
            worstBack = Math.max(worstBack, err);
          }
        }
      }
      expect(badCore, `angle ${angleDeg}`).toBe(0);
      expect(worstBack, `angle ${angleDeg}`).toBeLessThan(25);
      expect(core).toBeGreaterThan(400 * 40);
      expect(back).toBeGreaterThan(400 * 100);
    }
  });

  it('keeps a light yarn on a dark ground inside its envelope, under uneven lighting', () => {
    const { image, truth } = syntheticYarnPhoto({
      ...SMALL,
      background: 'dark',
      backgroundColor: undefined,
      yarnColor: [0.9, 0.86, 0.78],
      fuzzLength: 1.5,
      fuzzDensity: 120,
      angleDeg: 30,
      lightingGradient: 1,
      backgroundTexture: 1,
    });
    const far = truth.coreDiameterPx / 2 + truth.fuzzLengthPx + 2;
    let darkestCore = 255;
    let brightestBack = 0;
    for (let y = 0; y < image.height; y++) {
      for (let x = 0; x < image.width; x++) {
        const [, b] = local(truth, x, y);
        const [r, g, bl] = px(image, x, y);
        const lum = 0.299 * r + 0.587 * g + 0.114 * bl;
        if (Math.abs(b) < 0.4 * truth.coreDiameterPx) darkestCore = Math.min(darkestCore, lum);
        else if (Math.abs(b) > far) brightestBack = Math.max(brightestBack, lum);
      }
    }
    expect(darkestCore).toBeGreaterThan(90);
    expect(brightestBack).toBeLessThan(60);
  });

  it('repeats along the core centre line with the truth period', () => {
    const cases: Partial<SyntheticYarnPhotoOptions>[] = [
      { angleDeg: 0, twistPeriodPx: 50 },
      { angleDeg: 25, twistPeriodPx: 47.5, plies: 3 },
      { angleDeg: -30, twistPeriodPx: 64, plies: 1, background: 'dark', backgroundColor: undefined, yarnColor: [0.85, 0.8, 0.7] },
      { angleDeg: 10, twistPeriodPx: 56, plies: 4, fuzzLength: 1.5, fuzzDensity: 100 },
      { angleDeg: 5, twistPeriodPx: 60, plies: 3, braid: true, grooveDepth: 0.9 },
    ];
    for (const c of cases) {
      const { image, truth } = syntheticYarnPhoto({ ...SMALL, ...c });
      const P = truth.periodPx;
      const found = periodAlongAxis(image, truth, Math.round(0.6 * P), Math.round(1.6 * P));
      expect(Math.abs(found - P) / P).toBeLessThan(0.02);
    }
  });

  it('puts the core where the truth angle says', () => {
    for (const angleDeg of [30, -30]) {
      for (const background of ['light', 'dark'] as const) {
        const yarnColor: [number, number, number] = background === 'light' ? [0.15, 0.3, 0.6] : [0.95, 0.9, 0.8];
        const { image, truth } = syntheticYarnPhoto({ ...SMALL, angleDeg, background, backgroundColor: undefined, yarnColor });
        const lumAtPx = (x: number, y: number): number => lumAt(image, x, y);
        const far = truth.coreDiameterPx / 2 + truth.fuzzLengthPx + 6;
        const [gx, gy] = onAxis(truth, 0, far + 20);
        const bgLum = lumAtPx(gx, gy);
        for (let a = -160; a <= 160; a += 20) {
          const [x, y] = onAxis(truth, a, 0);
          if (x < 2 || y < 2 || x > image.width - 2 || y > image.height - 2) continue;
          expect(Math.abs(lumAtPx(x, y) - bgLum)).toBeGreaterThan(50);
          for (const side of [1, -1]) {
            const [qx, qy] = onAxis(truth, a, side * far);
            if (qx < 2 || qy < 2 || qx > image.width - 2 || qy > image.height - 2) continue;
            expect(Math.abs(lumAtPx(qx, qy) - bgLum)).toBeLessThan(25);
          }
        }
        // and not where the mirrored angle would put it
        const [mx, my] = onAxis({ ...truth, angleDeg: -angleDeg }, 150, 0);
        expect(Math.abs(lumAtPx(mx, my) - bgLum)).toBeLessThan(25);
      }
    }
  });

  it('returns valid JPEG bytes and the decoded image when asked to', () => {
    const raw = syntheticYarnPhoto(SMALL);
    const { image, jpeg } = syntheticYarnPhoto({ ...SMALL, jpegQuality: 85 });
    expect(jpeg).not.toBeNull();
    const bytes = jpeg as Uint8Array;
    expect(bytes[0]).toBe(0xff);
    expect(bytes[1]).toBe(0xd8);
    expect(bytes[bytes.length - 2]).toBe(0xff);
    expect(bytes[bytes.length - 1]).toBe(0xd9);
    expect(bytes.length).toBeLessThan(400 * 300 * 3);
    const dec = decode(bytes, { useTArray: true, formatAsRGBA: true });
    expect(dec.width).toBe(400);
    expect(dec.height).toBe(300);
    expect(Buffer.from(dec.data).equals(Buffer.from(image.data))).toBe(true);
    let diff = 0;
    for (let i = 0; i < raw.image.data.length; i++) diff += Math.abs(raw.image.data[i] - image.data[i]);
    const mean = diff / raw.image.data.length;
    expect(mean).toBeGreaterThan(0); // real artefacts
    expect(mean).toBeLessThan(5);
  });

  it('renders the shipped presets (small) and bouclé loops', () => {
    for (const [id, preset] of Object.entries(SAMPLE_YARNS)) {
      expect(preset.label).toMatch(/synthetic/i);
      const { image, truth } = syntheticYarnPhoto({ ...preset, width: 240, height: 180 });
      expect(image.data.length, id).toBe(240 * 180 * 4);
      expect(truth.coreDiameterPx, id).toBe(preset.coreDiameterPx);
    }
    // loops stand off the core: more non-background pixels just outside the core edge
    const count = (boucle: number): number => {
      const { image, truth } = syntheticYarnPhoto({ ...SMALL, fuzzLength: 0, boucle });
      const R = truth.coreDiameterPx / 2;
      let n = 0;
      for (let y = 0; y < image.height; y++) {
        for (let x = 0; x < image.width; x++) {
          const [, b] = local(truth, x, y);
          if (Math.abs(b) > R + 3 && Math.abs(b) < R + 0.6 * truth.coreDiameterPx && px(image, x, y)[1] < 150) n++;
        }
      }
      return n;
    };
    expect(count(0)).toBe(0);
    expect(count(0.8)).toBeGreaterThan(2000);
  });

  it('draws a neighbour behind the yarn in its colour, and leaves the yarn and its truth as they were', () => {
    const plain = syntheticYarnPhoto(SMALL);
    const D = plain.truth.coreDiameterPx;
    const withFinger = syntheticYarnPhoto({ ...SMALL, neighbours: [{ kind: 'blob', a: 0, b: D / 2 + 40, size: 30, length: 60, color: [0.1, 0.8, 0.1] }] });
    expect(withFinger.truth).toEqual(plain.truth);
    let green = 0;
    let changedCore = 0;
    for (let y = 0; y < plain.image.height; y++) {
      for (let x = 0; x < plain.image.width; x++) {
        const [, b] = local(plain.truth, x, y);
        const [r, g] = px(withFinger.image, x, y);
        if (Math.abs(b) < 0.4 * D && px(plain.image, x, y).some((v, c) => Math.abs(v - px(withFinger.image, x, y)[c]) > 0)) changedCore++;
        if (g > 1.5 * r && b > D / 2) green++;
      }
    }
    // the blob's area, about π·30·60 px, less what the yarn's fuzz covers
    expect(green).toBeGreaterThan(0.7 * Math.PI * 30 * 60);
    expect(changedCore).toBe(0);
  });

  it('defocus softens the core\'s edge; camera shake blurs along x only', () => {
    const sharp = syntheticYarnPhoto({ ...SMALL, angleDeg: 0 });
    const soft = syntheticYarnPhoto({ ...SMALL, angleDeg: 0, defocusPx: 4 });
    const shaken = syntheticYarnPhoto({ ...SMALL, angleDeg: 90, motionBlurPx: 16 });
    const upright = syntheticYarnPhoto({ ...SMALL, angleDeg: 90 });
    // the steepest step in green down the middle column (a horizontal yarn's edges) and along the middle row (an upright one's)
    const steepest = (img: typeof sharp.image, alongX: boolean): number => {
      let best = 0;
      const n = alongX ? img.width : img.height;
      for (let i = 1; i < n; i++) {
        const [x0, y0, x1, y1] = alongX ? [i - 1, img.height >> 1, i, img.height >> 1] : [img.width >> 1, i - 1, img.width >> 1, i];
        best = Math.max(best, Math.abs(px(img, x1, y1)[1] - px(img, x0, y0)[1]));
      }
      return best;
    };
    expect(steepest(soft.image, false)).toBeLessThan(0.5 * steepest(sharp.image, false));
    expect(steepest(shaken.image, true)).toBeLessThan(0.5 * steepest(upright.image, true));
  });

  it('rejects an out-of-range option with a sentence naming it', () => {
    expect(() => syntheticYarnPhoto({ plies: 5 })).toThrow(/option plies is 5 but must be an integer from 1 to 4/);
    expect(() => syntheticYarnPhoto({ fuzzLength: 4 })).toThrow(/fuzzLength/);
    expect(() => syntheticYarnPhoto({ jpegQuality: 0 })).toThrow(/jpegQuality/);
    expect(() => syntheticYarnPhoto({ defocusPx: -1 })).toThrow(/defocusPx/);
    expect(() => syntheticYarnPhoto({ grooveDepth: 1 })).toThrow(/option grooveDepth is 1 but must be a number from 0 to 0.95/);
    expect(() => syntheticYarnPhoto({ braid: 'yes' as unknown as boolean })).toThrow(/option braid is "yes" but must be true or false/);
    expect(() => syntheticYarnPhoto({ neighbours: [{ kind: 'yarn', b: 0, size: -1, color: [0, 0, 0] }] })).toThrow(/neighbours\[0\]/);
  });
});
