/**
 * Resamples the yarn band of a photo so the yarn runs horizontally (§3.1 of the fuzzy-yarn
 * paper, Fig. 2a: the photo cropped to the yarn): bilinear sampling along the axis found by
 * find-yarn.ts (or given by the user), from a box-prefiltered copy when the band is shrunk so
 * the samples never alias. Each band pixel also gets its yarn score against the background
 * model, which binarization (T) and the soft opacity are read from.
 */
import type { RgbaImage } from '../yarn/appearance';
import { backgroundAt, scoreOf, type BackgroundModel } from './background-model';
import { linearToSrgb8, SRGB8_TO_LINEAR, type PhotoPlanes, type PhotoPyramid } from './photo-planes';

export interface BandGeometry {
  /** a point on the axis, photo px (pixel centres at integer + 0.5). */
  centerX: number;
  centerY: number;
  /** axis angle, degrees counter-clockwise from +x as viewed. */
  angleDeg: number;
  /** band spans u ∈ [u0, u1] along the axis and v ∈ [−halfHeight, +halfHeight] across (photo px). */
  u0: number;
  u1: number;
  halfHeight: number;
  /** band pixels per photo pixel. */
  scale: number;
}

export interface Band {
  geometry: BandGeometry;
  width: number;
  height: number;
  /**
   * linear-light 0..255 samples, row-major; rows run along +v (down the photo when the angle
   * is 0). Empty when the band was resampled for its scores only.
   */
  r: Float32Array;
  g: Float32Array;
  b: Float32Array;
  /** the background model the scores were taken against (backgroundRow() reads it per row). */
  model: BackgroundModel;
  /** yarn score 0..255 of each sample. */
  score: Float32Array;
  /**
   * 1 where the sample lies inside the photo (or crop). Outside it the background model stands in
   * (its colour, score 0): a yarn that fills the frame or runs off its edge keeps every column
   * whose axis is in the photo, measured with the part that is.
   */
  inside: Uint8Array;
  /** the longest run of columns whose axis sample lies inside the photo: [validStart, validEnd). */
  validStart: number;
  validEnd: number;
}

/** Photo position (continuous px) of band pixel (i, j). */
export function bandToPhoto(g: BandGeometry, i: number, j: number): [number, number] {
  const t = (g.angleDeg * Math.PI) / 180;
  const ux = Math.cos(t);
  const uy = -Math.sin(t);
  const u = g.u0 + (i + 0.5) / g.scale;
  const v = -g.halfHeight + (j + 0.5) / g.scale;
  return [g.centerX + u * ux - v * uy, g.centerY + u * uy + v * ux];
}

/** What a band is sampled from: box-prefiltered linear planes, or the photo itself at full size. */
export type PhotoSource = PhotoPlanes | { factor: 1; image: RgbaImage };

/** The source for sampling at `scale` (band px per photo px): the photo's bytes or a pyramid level. */
export function sourceFor(pyramid: PhotoPyramid, scale: number): PhotoSource {
  const f = pyramid.forScale(scale);
  return f === 1 ? { factor: 1, image: pyramid.image } : pyramid.level(f);
}

export function resampleBand(src: PhotoSource, geometry: BandGeometry, model: BackgroundModel, keepColour = true): Band {
  const g = geometry;
  const width = Math.max(1, Math.round((g.u1 - g.u0) * g.scale));
  const height = Math.max(1, Math.round(2 * g.halfHeight * g.scale));
  const n = width * height;
  const r = new Float32Array(keepColour ? n : 0);
  const gg = new Float32Array(keepColour ? n : 0);
  const b = new Float32Array(keepColour ? n : 0);
  const score = new Float32Array(n);
  const inside = new Uint8Array(n);
  const valid = new Uint8Array(width);
  const axisRow = Math.min(height - 1, Math.floor(height / 2));
  const t = (g.angleDeg * Math.PI) / 180;
  const ux = Math.cos(t);
  const uy = -Math.sin(t);
  const f = src.factor;
  const planes = 'image' in src ? null : src;
  const bytes = 'image' in src ? src.image.data : null;
  const w = planes ? planes.width : (src as { image: RgbaImage }).image.width;
  const h = planes ? planes.height : (src as { image: RgbaImage }).image.height;
  const lut = SRGB8_TO_LINEAR;
  const bgc = new Float64Array(3);
  const outside = new Float64Array(3);
  // plane coordinates of a photo point P: P/f − ½ (plane pixel k is centred on photo (k + ½)·f)
  const stepU = 1 / g.scale;
  for (let j = 0; j < height; j++) {
    const v = -g.halfHeight + (j + 0.5) * stepU;
    const px0 = g.centerX + (g.u0 + 0.5 * stepU) * ux - v * uy;
    const py0 = g.centerY + (g.u0 + 0.5 * stepU) * uy + v * ux;
    let bgAt = -8;
    for (let i = 0; i < width; i++) {
      const px = px0 + i * stepU * ux;
      const py = py0 + i * stepU * uy;
      let qx = px / f - 0.5;
      let qy = py / f - 0.5;
      const o = j * width + i;
      if (qx < -0.5 || qy < -0.5 || qx > w - 0.5 || qy > h - 0.5) {
        // outside the photo: the background model's colour, no yarn
        if (keepColour) {
          backgroundAt(model, px, py, outside);
          r[o] = outside[0];
          gg[o] = outside[1];
          b[o] = outside[2];
        }
        score[o] = 0;
        continue;
      }
      inside[o] = 1;
      if (j === axisRow) valid[i] = 1;
      qx = qx < 0 ? 0 : qx > w - 1 ? w - 1 : qx;
      qy = qy < 0 ? 0 : qy > h - 1 ? h - 1 : qy;
      const x0 = Math.min(w - 2, Math.floor(qx));
      const y0 = Math.min(h - 2, Math.floor(qy));
      const fx = qx - x0;
      const fy = qy - y0;
      const k00 = y0 * w + x0;
      const k10 = k00 + 1;
      const k01 = k00 + w;
      const k11 = k01 + 1;
      const w00 = (1 - fx) * (1 - fy);
      const w10 = fx * (1 - fy);
      const w01 = (1 - fx) * fy;
      const w11 = fx * fy;
      let sr: number;
      let sg: number;
      let sb: number;
      let sa: number;
      if (planes) {
        sr = planes.r[k00] * w00 + planes.r[k10] * w10 + planes.r[k01] * w01 + planes.r[k11] * w11;
        sg = planes.g[k00] * w00 + planes.g[k10] * w10 + planes.g[k01] * w01 + planes.g[k11] * w11;
        sb = planes.b[k00] * w00 + planes.b[k10] * w10 + planes.b[k01] * w01 + planes.b[k11] * w11;
        sa = planes.a[k00] * w00 + planes.a[k10] * w10 + planes.a[k01] * w01 + planes.a[k11] * w11;
      } else {
        const d = bytes as Uint8ClampedArray;
        const a00 = k00 * 4;
        const a10 = k10 * 4;
        const a01 = k01 * 4;
        const a11 = k11 * 4;
        sr = lut[d[a00]] * w00 + lut[d[a10]] * w10 + lut[d[a01]] * w01 + lut[d[a11]] * w11;
        sg = lut[d[a00 + 1]] * w00 + lut[d[a10 + 1]] * w10 + lut[d[a01 + 1]] * w01 + lut[d[a11 + 1]] * w11;
        sb = lut[d[a00 + 2]] * w00 + lut[d[a10 + 2]] * w10 + lut[d[a01 + 2]] * w01 + lut[d[a11 + 2]] * w11;
        sa = d[a00 + 3] * w00 + d[a10 + 3] * w10 + d[a01 + 3] * w01 + d[a11 + 3] * w11;
      }
      if (keepColour) {
        r[o] = sr;
        gg[o] = sg;
        b[o] = sb;
      }
      // the background model is smooth: evaluate it every 8 samples and hold it in between
      if (i - bgAt >= 8) {
        backgroundAt(model, px, py, bgc);
        bgAt = i;
      }
      score[o] = scoreOf(model.kind, sr, sg, sb, sa, bgc[0], bgc[1], bgc[2]);
    }
  }
  // longest run of columns whose axis lies inside the photo
  let bestStart = 0;
  let bestLen = 0;
  for (let i = 0; i < width; ) {
    if (!valid[i]) {
      i++;
      continue;
    }
    let k = i;
    while (k < width && valid[k]) k++;
    if (k - i > bestLen) {
      bestLen = k - i;
      bestStart = i;
    }
    i = k;
  }
  return { geometry: g, model, width, height, r, g: gg, b, score, inside, validStart: bestStart, validEnd: bestStart + bestLen };
}

/** Background colours (linear light 0..255) under band row j, 3 per column, into out. */
export function backgroundRow(band: Band, j: number, out: Float32Array): void {
  const g = band.geometry;
  const t = (g.angleDeg * Math.PI) / 180;
  const ux = Math.cos(t);
  const uy = -Math.sin(t);
  const step = 1 / g.scale;
  const v = -g.halfHeight + (j + 0.5) * step;
  const px0 = g.centerX + (g.u0 + 0.5 * step) * ux - v * uy;
  const py0 = g.centerY + (g.u0 + 0.5 * step) * uy + v * ux;
  const c = new Float64Array(3);
  for (let i = 0; i < band.width; i++) {
    backgroundAt(band.model, px0 + i * step * ux, py0 + i * step * uy, c);
    out[i * 3] = c[0];
    out[i * 3 + 1] = c[1];
    out[i * 3 + 2] = c[2];
  }
}

/** The band's colour samples as an sRGB image (the rotated crop, for previews). */
export function bandImage(band: Band): RgbaImage {
  const n = band.width * band.height;
  const data = new Uint8ClampedArray(n * 4);
  for (let i = 0; i < n; i++) {
    data[i * 4] = linearToSrgb8(band.r[i]);
    data[i * 4 + 1] = linearToSrgb8(band.g[i]);
    data[i * 4 + 2] = linearToSrgb8(band.b[i]);
    data[i * 4 + 3] = 255;
  }
  return { width: band.width, height: band.height, data };
}

/**
 * The u-interval along the axis over which a band of half-height h lies inside a w×h photo
 * (both long edges of the band inside), from the four linear constraints per edge.
 */
export function insideSpan(centerX: number, centerY: number, angleDeg: number, halfHeight: number, width: number, height: number): [number, number] {
  const t = (angleDeg * Math.PI) / 180;
  const ux = Math.cos(t);
  const uy = -Math.sin(t);
  const nx = -uy;
  const ny = ux;
  let lo = -Infinity;
  let hi = Infinity;
  const clip = (p0: number, d: number, max: number): void => {
    // 0 ≤ p0 + u·d ≤ max
    if (Math.abs(d) < 1e-12) {
      if (p0 < 0 || p0 > max) {
        lo = Infinity;
        hi = -Infinity;
      }
      return;
    }
    const a = (0 - p0) / d;
    const b = (max - p0) / d;
    lo = Math.max(lo, Math.min(a, b));
    hi = Math.min(hi, Math.max(a, b));
  };
  for (const s of [-1, 1]) {
    clip(centerX + s * halfHeight * nx, ux, width);
    clip(centerY + s * halfHeight * ny, uy, height);
  }
  return [lo, hi];
}

/**
 * The largest band half-height up to `wanted` that keeps at least `keep` (0..1) of the
 * length the axis itself has inside the photo — a wide fuzz search must not eat the yarn.
 */
export function fittingHalfHeight(centerX: number, centerY: number, angleDeg: number, wanted: number, width: number, height: number, keep: number): number {
  const [a0, b0] = insideSpan(centerX, centerY, angleDeg, 0, width, height);
  const full = Math.max(0, b0 - a0);
  const ok = (h: number): boolean => {
    const [a, b] = insideSpan(centerX, centerY, angleDeg, h, width, height);
    return b - a >= keep * full;
  };
  if (ok(wanted)) return wanted;
  let lo = 0;
  let hi = wanted;
  for (let i = 0; i < 30; i++) {
    const m = (lo + hi) / 2;
    if (ok(m)) lo = m;
    else hi = m;
  }
  return lo;
}
