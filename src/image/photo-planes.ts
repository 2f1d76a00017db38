/**
 * A photo as float colour planes in linear light (0..255; alpha 0..255), box-downscaled by an
 * integer factor: the cheap working copy on which the yarn is located (find-yarn.ts), and the
 * prefiltered source the band is resampled from when it is shrunk (rotate-crop.ts), so
 * bilinear sampling never aliases. Linear light because light mixes linearly there: averaging,
 * resampling and the yarn/background mixing of a fuzzy pixel all stay physical.
 */
import type { RgbaImage } from '../yarn/appearance';

export interface PhotoPlanes {
  width: number;
  height: number;
  /** photo pixels per plane pixel (1 = full resolution). */
  factor: number;
  /** linear light, 0..255. */
  r: Float32Array;
  g: Float32Array;
  b: Float32Array;
  a: Float32Array;
}

/** sRGB byte → linear light on the 0..255 scale. */
export const SRGB8_TO_LINEAR = (() => {
  const t = new Float32Array(256);
  for (let i = 0; i < 256; i++) {
    const c = i / 255;
    t[i] = 255 * (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
  }
  return t;
})();

/** Linear light 0..255 → sRGB 0..255 (for previews), 4096 steps. */
const LINEAR_TO_SRGB = (() => {
  const t = new Uint8Array(4097);
  for (let i = 0; i <= 4096; i++) {
    const c = i / 4096;
    t[i] = Math.round(255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055));
  }
  return t;
})();

export function linearToSrgb8(v: number): number {
  const k = (v * 4096) / 255;
  return LINEAR_TO_SRGB[k <= 0 ? 0 : k >= 4096 ? 4096 : Math.round(k)];
}

/**
 * Box average over factor×factor blocks (the last partial blocks averaged over what they hold).
 * Plane pixel (i, j) is centred on photo pixel ((i + 0.5)·factor − 0.5, (j + 0.5)·factor − 0.5).
 */
export function photoPlanes(img: RgbaImage, factor: number): PhotoPlanes {
  const f = Math.max(1, Math.floor(factor));
  const { width: W, height: H, data } = img;
  const w = Math.ceil(W / f);
  const h = Math.ceil(H / f);
  const r = new Float32Array(w * h);
  const g = new Float32Array(w * h);
  const b = new Float32Array(w * h);
  const a = new Float32Array(w * h);
  const lut = SRGB8_TO_LINEAR;
  if (f === 2 && LITTLE_ENDIAN) {
    halve(data, W, H, w, h, r, g, b, a);
    return { width: w, height: h, factor: 2, r, g, b, a };
  }
  // one output pixel at a time, summing its f×f block: each plane is written once per pixel
  for (let j = 0; j < h; j++) {
    const y0 = j * f;
    const y1 = Math.min(H, y0 + f);
    for (let i = 0; i < w; i++) {
      const x0 = i * f;
      const x1 = Math.min(W, x0 + f);
      let sr = 0;
      let sg = 0;
      let sb = 0;
      let sa = 0;
      for (let y = y0; y < y1; y++) {
        let src = (y * W + x0) * 4;
        for (let x = x0; x < x1; x++, src += 4) {
          sr += lut[data[src]];
          sg += lut[data[src + 1]];
          sb += lut[data[src + 2]];
          sa += data[src + 3];
        }
      }
      const inv = 1 / ((y1 - y0) * (x1 - x0));
      const k = j * w + i;
      r[k] = sr * inv;
      g[k] = sg * inv;
      b[k] = sb * inv;
      a[k] = sa * inv;
    }
  }
  return { width: w, height: h, factor: f, r, g, b, a };
}

const LITTLE_ENDIAN = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/**
 * The 2×2 box average (the hot path for big photos): two source rows at a time, each pixel
 * read as one little-endian 32-bit word (RGBA bytes), so a 12 MP photo costs one pass.
 */
function halve(
  data: Uint8ClampedArray,
  W: number,
  H: number,
  w: number,
  h: number,
  r: Float32Array,
  g: Float32Array,
  b: Float32Array,
  a: Float32Array,
): void {
  const lut = SRGB8_TO_LINEAR;
  const bytes = data.byteOffset % 4 === 0 ? data : data.slice();
  const d = new Uint32Array(bytes.buffer, bytes.byteOffset, W * H);
  const fullW = W >> 1;
  for (let j = 0; j < h; j++) {
    const y0 = 2 * j;
    let p0 = y0 * W;
    // a missing last row is the row above counted twice
    let p1 = y0 + 1 < H ? p0 + W : p0;
    const k0 = j * w;
    for (let i = 0; i < fullW; i++, p0 += 2, p1 += 2) {
      const u = d[p0];
      const v = d[p0 + 1];
      const x = d[p1];
      const y = d[p1 + 1];
      const k = k0 + i;
      r[k] = (lut[u & 255] + lut[v & 255] + lut[x & 255] + lut[y & 255]) * 0.25;
      g[k] = (lut[(u >>> 8) & 255] + lut[(v >>> 8) & 255] + lut[(x >>> 8) & 255] + lut[(y >>> 8) & 255]) * 0.25;
      b[k] = (lut[(u >>> 16) & 255] + lut[(v >>> 16) & 255] + lut[(x >>> 16) & 255] + lut[(y >>> 16) & 255]) * 0.25;
      a[k] = ((u >>> 24) + (v >>> 24) + (x >>> 24) + (y >>> 24)) * 0.25;
    }
    if (w > fullW) {
      // odd width: the last column averages one pixel per row
      const u = d[p0];
      const x = d[p1];
      const k = k0 + fullW;
      r[k] = (lut[u & 255] + lut[x & 255]) * 0.5;
      g[k] = (lut[(u >>> 8) & 255] + lut[(x >>> 8) & 255]) * 0.5;
      b[k] = (lut[(u >>> 16) & 255] + lut[(x >>> 16) & 255]) * 0.5;
      a[k] = ((u >>> 24) + (x >>> 24)) * 0.5;
    }
  }
}

/** Box-averages planes by a further integer factor (a pyramid step: no second pass over the photo). */
export function downscalePlanes(p: PhotoPlanes, k: number): PhotoPlanes {
  const n = Math.max(1, Math.floor(k));
  if (n === 1) return p;
  const w = Math.ceil(p.width / n);
  const h = Math.ceil(p.height / n);
  const src = [p.r, p.g, p.b, p.a];
  const out = src.map(() => new Float32Array(w * h));
  for (let j = 0; j < h; j++) {
    const y0 = j * n;
    const y1 = Math.min(p.height, y0 + n);
    for (let i = 0; i < w; i++) {
      const x0 = i * n;
      const x1 = Math.min(p.width, x0 + n);
      const inv = 1 / ((y1 - y0) * (x1 - x0));
      for (let c = 0; c < 4; c++) {
        const plane = src[c];
        let s = 0;
        for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) s += plane[y * p.width + x];
        out[c][j * w + i] = s * inv;
      }
    }
  }
  return { width: w, height: h, factor: p.factor * n, r: out[0], g: out[1], b: out[2], a: out[3] };
}

/** The sub-image x0 ≤ x < x0 + width, y0 ≤ y < y0 + height (clamped to the image). */
export function cropImage(img: RgbaImage, x0: number, y0: number, width: number, height: number): RgbaImage {
  const x = Math.max(0, Math.min(img.width, Math.round(x0)));
  const y = Math.max(0, Math.min(img.height, Math.round(y0)));
  const w = Math.max(0, Math.min(img.width - x, Math.round(width)));
  const h = Math.max(0, Math.min(img.height - y, Math.round(height)));
  const out = new Uint8ClampedArray(w * h * 4);
  for (let j = 0; j < h; j++) out.set(img.data.subarray(((y + j) * img.width + x) * 4, ((y + j) * img.width + x + w) * 4), j * w * 4);
  return { width: w, height: h, data: out };
}

/**
 * Box-filtered copies of one photo, made once and shared: level 1 is the photo's own bytes,
 * level 2 a 2×2 average, each further level halves again from the one below — so a 12 MP
 * photo is read in full once (for level 2), not once per copy.
 */
export class PhotoPyramid {
  private readonly levels = new Map<number, PhotoPlanes>();
  constructor(readonly image: RgbaImage) {}

  /** planes averaged over f×f blocks (f ≥ 2 a power of two). */
  level(f: number): PhotoPlanes {
    const hit = this.levels.get(f);
    if (hit) return hit;
    const p = f <= 2 ? photoPlanes(this.image, 2) : downscalePlanes(this.level(f / 2), 2);
    this.levels.set(f, p);
    return p;
  }

  /** The working copy of about `maxPixels` pixels (find-yarn.ts). */
  working(maxPixels: number): PhotoPlanes {
    const { width: W, height: H } = this.image;
    const f = Math.max(1, Math.ceil(Math.sqrt((W * H) / maxPixels)));
    if (f < 4) return photoPlanes(this.image, f);
    // an even factor built on level 2, which the band resampling reuses
    const m = Math.ceil(f / 2);
    return downscalePlanes(this.level(2), m);
  }

  /** The coarsest level whose factor does not exceed 1/scale: 1 (the bytes), 2, 4, … */
  forScale(scale: number): number {
    let f = 1;
    while (f * 2 <= 1 / Math.max(1e-6, scale) + 0.25) f *= 2;
    return f;
  }
}
