/**
 * The plain background behind the yarn, as a smooth function of position, and the "yarn score"
 * of a pixel: how far its colour is from the background there. Binarizing the score with T is
 * §3.1 of the fuzzy-yarn paper ("pixel values ≥ T set to 1", Fig. 2b), made independent of
 * whether the yarn is lighter or darker than the background and of uneven lighting: a
 * quadratic surface per channel absorbs a lamp's gradient or vignetting, so T need not fight it.
 */
import { otsuThreshold, histogram256 } from './otsu';
import type { PhotoPlanes } from './photo-planes';

/**
 * Which difference from the background the score measures: `color` the RMS channel
 * difference ‖ΔRGB‖/√3, `luma` |ΔY| (Rec. 709), one channel's |Δ|, or `alpha` for cut-out
 * PNGs (the score is the alpha itself). Differences are taken in linear light and scaled to
 * 0..255: light mixes linearly there, so a pixel half covered by yarn scores half what solid
 * yarn scores — which the soft opacity and Eq. 1–4 rely on — whether the yarn is lighter or
 * darker than the background.
 */
export type ScoreKind = 'color' | 'luma' | 'red' | 'green' | 'blue' | 'alpha';

export interface BackgroundModel {
  kind: ScoreKind;
  /**
   * 3 channels × 6 coefficients of c0 + c1·x + c2·y + c3·x² + c4·x·y + c5·y² (linear light
   * 0..255; x = px/W − ½, y = py/H − ½): lighting is multiplicative, so smooth in linear light.
   */
  coef: Float64Array;
  /** the photo size the normalised coordinates refer to. */
  photoWidth: number;
  photoHeight: number;
  /** robust spread (1.4826·MAD) of the score on background pixels: the noise floor. */
  noise: number;
}

/** Background colour (linear light 0..255) at photo pixel (px, py) into out[0..2]. */
export function backgroundAt(m: BackgroundModel, px: number, py: number, out: Float64Array): void {
  const x = px / m.photoWidth - 0.5;
  const y = py / m.photoHeight - 0.5;
  const c = m.coef;
  for (let k = 0; k < 3; k++) {
    const o = k * 6;
    out[k] = c[o] + c[o + 1] * x + c[o + 2] * y + c[o + 3] * x * x + c[o + 4] * x * y + c[o + 5] * y * y;
  }
}

/** Score of one pixel (0..255) against its background colour (both linear light 0..255). */
export function scoreOf(kind: ScoreKind, r: number, g: number, b: number, a: number, br: number, bg: number, bb: number): number {
  if (kind === 'alpha') return a;
  const dr = r - br;
  const dg = g - bg;
  const db = b - bb;
  let s: number;
  switch (kind) {
    case 'color':
      s = Math.sqrt((dr * dr + dg * dg + db * db) / 3);
      break;
    case 'luma':
      s = Math.abs(0.2126 * dr + 0.7152 * dg + 0.0722 * db);
      break;
    case 'red':
      s = Math.abs(dr);
      break;
    case 'green':
      s = Math.abs(dg);
      break;
    case 'blue':
      s = Math.abs(db);
      break;
    default:
      s = a;
  }
  return s > 255 ? 255 : s;
}

/** The score of every plane pixel (the background's quadratic evaluated row by row). */
export function scorePlanes(p: PhotoPlanes, m: BackgroundModel): Float32Array {
  const out = new Float32Array(p.width * p.height);
  const f = p.factor;
  const c = m.coef;
  const xs = new Float64Array(p.width);
  for (let i = 0; i < p.width; i++) xs[i] = ((i + 0.5) * f - 0.5) / m.photoWidth - 0.5;
  const k0 = new Float64Array(3);
  const k1 = new Float64Array(3);
  const k2 = new Float64Array(3);
  for (let j = 0; j < p.height; j++) {
    const y = ((j + 0.5) * f - 0.5) / m.photoHeight - 0.5;
    for (let ch = 0; ch < 3; ch++) {
      const o = ch * 6;
      k0[ch] = c[o] + c[o + 2] * y + c[o + 5] * y * y;
      k1[ch] = c[o + 1] + c[o + 4] * y;
      k2[ch] = c[o + 3];
    }
    const row = j * p.width;
    for (let i = 0; i < p.width; i++) {
      const x = xs[i];
      const k = row + i;
      out[k] = scoreOf(m.kind, p.r[k], p.g[k], p.b[k], p.a[k], k0[0] + (k1[0] + k2[0] * x) * x, k0[1] + (k1[1] + k2[1] * x) * x, k0[2] + (k1[2] + k2[2] * x) * x);
    }
  }
  return out;
}

/** Solves the 6×6 normal equations A·x = y by Gaussian elimination with partial pivoting. */
function solve6(a: Float64Array, y: Float64Array): Float64Array {
  const n = 6;
  const m = new Float64Array(a);
  const v = new Float64Array(y);
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(m[r * n + c]) > Math.abs(m[p * n + c])) p = r;
    if (Math.abs(m[p * n + c]) < 1e-12) continue;
    if (p !== c) {
      for (let k = 0; k < n; k++) [m[c * n + k], m[p * n + k]] = [m[p * n + k], m[c * n + k]];
      [v[c], v[p]] = [v[p], v[c]];
    }
    for (let r = c + 1; r < n; r++) {
      const f = m[r * n + c] / m[c * n + c];
      for (let k = c; k < n; k++) m[r * n + k] -= f * m[c * n + k];
      v[r] -= f * v[c];
    }
  }
  const x = new Float64Array(n);
  for (let r = n - 1; r >= 0; r--) {
    let s = v[r];
    for (let k = r + 1; k < n; k++) s -= m[r * n + k] * x[k];
    x[r] = Math.abs(m[r * n + r]) < 1e-12 ? 0 : s / m[r * n + r];
  }
  return x;
}

/** Least-squares quadratic surface per channel over the plane pixels where `use` is set. */
function fitQuadratic(p: PhotoPlanes, use: Uint8Array, photoWidth: number, photoHeight: number): Float64Array {
  const ata = new Float64Array(36);
  const aty = [new Float64Array(6), new Float64Array(6), new Float64Array(6)];
  const t = new Float64Array(6);
  const planes = [p.r, p.g, p.b];
  const f = p.factor;
  let count = 0;
  const stride = p.width * p.height > 200_000 ? 2 : 1;
  for (let j = 0; j < p.height; j += stride) {
    const y = ((j + 0.5) * f - 0.5) / photoHeight - 0.5;
    for (let i = 0; i < p.width; i += stride) {
      const k = j * p.width + i;
      if (!use[k]) continue;
      const x = ((i + 0.5) * f - 0.5) / photoWidth - 0.5;
      t[0] = 1;
      t[1] = x;
      t[2] = y;
      t[3] = x * x;
      t[4] = x * y;
      t[5] = y * y;
      for (let r = 0; r < 6; r++) {
        for (let c = 0; c < 6; c++) ata[r * 6 + c] += t[r] * t[c];
        for (let ch = 0; ch < 3; ch++) aty[ch][r] += t[r] * planes[ch][k];
      }
      count++;
    }
  }
  const coef = new Float64Array(18);
  if (count < 12) return coef;
  // a touch of ridge keeps the fit stable when the background is seen only near one edge
  for (let r = 1; r < 6; r++) ata[r * 6 + r] += 1e-6 * count;
  for (let ch = 0; ch < 3; ch++) coef.set(solve6(ata, aty[ch]), ch * 6);
  return coef;
}

/** Median of the border ring (outer ~4%) per channel: the first guess of the background. */
function borderMedian(p: PhotoPlanes): Float64Array {
  const ring = Math.max(1, Math.round(0.04 * Math.min(p.width, p.height)));
  const planes = [p.r, p.g, p.b];
  const coef = new Float64Array(18);
  const idx: number[] = [];
  for (let j = 0; j < p.height; j++) {
    for (let i = 0; i < p.width; i++) {
      if (j < ring || j >= p.height - ring || i < ring || i >= p.width - ring) idx.push(j * p.width + i);
    }
  }
  for (let ch = 0; ch < 3; ch++) {
    // median by a 1024-bin histogram of the 0..255 values
    const bins = new Uint32Array(1024);
    for (let k = 0; k < idx.length; k++) {
      const v = planes[ch][idx[k]] * 4;
      bins[v <= 0 ? 0 : v >= 1023 ? 1023 : v | 0]++;
    }
    let acc = 0;
    for (let k = 0; k < 1024; k++) {
      acc += bins[k];
      if (acc * 2 >= idx.length) {
        coef[ch * 6] = (k + 0.5) / 4;
        break;
      }
    }
  }
  return coef;
}

/** Marks pixels within `r` of a set pixel (square neighbourhood, separable running max). */
export function dilate(mask: Uint8Array, w: number, h: number, r: number): Uint8Array {
  const tmp = new Uint8Array(mask.length);
  const out = new Uint8Array(mask.length);
  for (let j = 0; j < h; j++) {
    let last = -1e9;
    for (let i = 0; i < w; i++) {
      if (mask[j * w + i]) last = i;
      if (i - last <= r) tmp[j * w + i] = 1;
    }
    last = 1e9;
    for (let i = w - 1; i >= 0; i--) {
      if (mask[j * w + i]) last = i;
      if (last - i <= r) tmp[j * w + i] = 1;
    }
  }
  for (let i = 0; i < w; i++) {
    let last = -1e9;
    for (let j = 0; j < h; j++) {
      if (tmp[j * w + i]) last = j;
      if (j - last <= r) out[j * w + i] = 1;
    }
    last = 1e9;
    for (let j = h - 1; j >= 0; j--) {
      if (tmp[j * w + i]) last = j;
      if (last - j <= r) out[j * w + i] = 1;
    }
  }
  return out;
}

function robustNoise(score: Float32Array, use: Uint8Array): number {
  const hist = new Float64Array(1024);
  let n = 0;
  for (let i = 0; i < score.length; i++) {
    if (!use[i]) continue;
    hist[Math.min(1023, (score[i] * 4) | 0)]++;
    n++;
  }
  if (n === 0) return 1;
  // the score is a magnitude (≥ 0): its median stands in for the spread of the noise
  let acc = 0;
  for (let b = 0; b < 1024; b++) {
    acc += hist[b];
    if (acc >= n / 2) return Math.max(0.5, (b + 0.5) / 4);
  }
  return 1;
}

export interface BackgroundFit {
  model: BackgroundModel;
  score: Float32Array;
  /** Otsu threshold of `score` and its separability. */
  threshold: number;
  separability: number;
  meanLow: number;
  meanHigh: number;
}

/**
 * Fits the background on the working copy: border median first, then three rounds of
 * "score → Otsu → mask the yarn (dilated, so its fuzz stays out) → quadratic fit on the rest".
 * Then picks the score kind that best separates yarn from background (largest Otsu
 * separability η), which is the "channel that best separates" of issue 3.
 */
export function fitBackground(p: PhotoPlanes, photoWidth: number, photoHeight: number): BackgroundFit {
  let model: BackgroundModel = { kind: 'color', coef: borderMedian(p), photoWidth, photoHeight, noise: 1 };
  let use = new Uint8Array(p.width * p.height).fill(1);
  const dil = Math.max(2, Math.round(0.01 * Math.max(p.width, p.height)));
  for (let round = 0; round < 2; round++) {
    const score = scorePlanes(p, model);
    const otsu = otsuThreshold(histogram256(score));
    const fg = new Uint8Array(score.length);
    // pixels well above the noise are yarn or clutter: keep them (and a margin) out of the fit
    const cut = Math.min(otsu.threshold, Math.max(3, otsu.meanLow + 0.5 * (otsu.threshold - otsu.meanLow)));
    for (let i = 0; i < score.length; i++) fg[i] = score[i] >= cut ? 1 : 0;
    const grown = dilate(fg, p.width, p.height, dil);
    use = new Uint8Array(score.length);
    let n = 0;
    for (let i = 0; i < use.length; i++) {
      if (grown[i]) continue;
      use[i] = 1;
      n++;
    }
    if (n < 0.05 * use.length) break; // almost everything differs from the border: keep the last model
    model = { ...model, coef: fitQuadratic(p, use, photoWidth, photoHeight) };
  }
  // the score kind that separates best, judged on every other pixel of every other row
  const kinds = ['color', 'luma', 'red', 'green', 'blue'] as const;
  const sub = subsample(p, 2);
  let bestKind: ScoreKind = 'color';
  let bestSep = -1;
  for (const kind of kinds) {
    const o = otsuThreshold(histogram256(scorePlanes(sub, { ...model, kind })));
    if (o.separability > bestSep + 0.01) {
      bestSep = o.separability;
      bestKind = kind;
    }
  }
  const m: BackgroundModel = { ...model, kind: bestKind };
  const score = scorePlanes(p, m);
  const o = otsuThreshold(histogram256(score));
  const best: BackgroundFit = { model: m, score, threshold: o.threshold, separability: o.separability, meanLow: o.meanLow, meanHigh: o.meanHigh };
  const fit = best as BackgroundFit;
  fit.model.noise = robustNoise(fit.score, use);
  return fit;
}

/** Every n-th pixel of every n-th row (the factor grows so coordinates stay right). */
function subsample(p: PhotoPlanes, n: number): PhotoPlanes {
  const w = Math.ceil(p.width / n);
  const h = Math.ceil(p.height / n);
  const planes = [p.r, p.g, p.b, p.a].map(() => new Float32Array(w * h));
  const src = [p.r, p.g, p.b, p.a];
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const k = j * n * p.width + i * n;
      for (let c = 0; c < 4; c++) planes[c][j * w + i] = src[c][k];
    }
  }
  // plane pixel i then sits at photo ((i·n + ½)·f − ½): a factor of n·f with a shifted origin;
  // the shift (≤ n·f/2 px) is immaterial for choosing a score kind
  return { width: w, height: h, factor: p.factor * n, r: planes[0], g: planes[1], b: planes[2], a: planes[3] };
}

/** The model for a cut-out PNG: the alpha channel is the score, no background colour needed. */
export function alphaModel(photoWidth: number, photoHeight: number): BackgroundModel {
  return { kind: 'alpha', coef: new Float64Array(18), photoWidth, photoHeight, noise: 1 };
}
