/**
 * PBR maps derived from scalar fields (§3.1 and §5.1 of the fuzzy-yarn paper: the tile becomes
 * albedo, roughness, metalness, height, opacity and AO maps). Shared by the built-in procedural
 * yarn and the photo pipeline: both produce a height field, an opacity field and a colour field
 * as Float32Arrays (0..1, row-major, top row first) and pack them here.
 */
import type { RgbaImage } from '../yarn/appearance';

function createImage(width: number, height: number): RgbaImage {
  return { width, height, data: new Uint8ClampedArray(width * height * 4) };
}

function checkSize(values: ArrayLike<number>, width: number, height: number, what: string): void {
  if (values.length !== width * height) {
    throw new Error(`${what} has ${values.length} values but a ${width}×${height} map needs ${width * height}.`);
  }
}

const LITTLE_ENDIAN = new Uint8Array(new Uint32Array([1]).buffer)[0] === 1;

/** One RGBA pixel as the 32-bit word that stores it (one write per pixel instead of four clamped bytes). */
function word(r: number, g: number, b: number, a: number): number {
  return LITTLE_ENDIAN ? (r | (g << 8) | (b << 16) | (a << 24)) >>> 0 : ((r << 24) | (g << 16) | (b << 8) | a) >>> 0;
}

function toByte(v: number): number {
  const b = (v * 255 + 0.5) | 0;
  return b < 0 ? 0 : b > 255 ? 255 : b;
}

function pixels(img: RgbaImage): Uint32Array {
  return new Uint32Array(img.data.buffer, img.data.byteOffset, img.width * img.height);
}

/** Packs a 0..1 field into a gray image: R = G = B = round(255·v), A = 255. */
export function grayImage(values: Float32Array, width: number, height: number): RgbaImage {
  checkSize(values, width, height, 'gray field');
  const img = createImage(width, height);
  const px = pixels(img);
  const table = new Uint32Array(256);
  for (let g = 0; g < 256; g++) table[g] = word(g, g, g, 255);
  for (let i = 0; i < values.length; i++) px[i] = table[toByte(values[i])];
  return img;
}

/** Packs an opacity field the way YarnMaps.opacity wants it: the value in every channel, alpha included. */
export function opacityImage(alpha: Float32Array, width: number, height: number): RgbaImage {
  checkSize(alpha, width, height, 'opacity field');
  const img = createImage(width, height);
  const px = pixels(img);
  const table = new Uint32Array(256);
  for (let a = 0; a < 256; a++) table[a] = word(a, a, a, a);
  for (let i = 0; i < alpha.length; i++) px[i] = table[toByte(alpha[i])];
  return img;
}

/** Reads one channel (0 R, 1 G, 2 B, 3 A) of an image back into a 0..1 field. */
export function imageChannel(img: RgbaImage, channel = 0): Float32Array {
  const n = img.width * img.height;
  const out = new Float32Array(n);
  const d = img.data;
  for (let i = 0; i < n; i++) out[i] = d[i * 4 + channel] / 255;
  return out;
}

/** sRGB transfer function, component 0..1. */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

export function linearToSrgb(c: number): number {
  if (c <= 0) return 0;
  if (c >= 1) return 1;
  return c <= 0.0031308 ? c * 12.92 : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
}

/**
 * Packs a linear RGB field (3 floats per pixel) into an sRGB albedo image with A = 255. Where
 * `fill` is given, pixels with opacity 0 get that linear colour instead, so that mipmaps and
 * bilinear filtering of the transparent background do not pull dark fringes into the fuzz.
 */
export function albedoImage(
  linearRgb: Float32Array,
  width: number,
  height: number,
  opacity?: Float32Array,
  fill?: [number, number, number],
): RgbaImage {
  checkSize({ length: linearRgb.length / 3 }, width, height, 'colour field');
  const img = createImage(width, height);
  const px = pixels(img);
  // a 4096-entry table makes the sRGB encode cheap (well below one 8-bit step of error)
  const lut = new Uint8Array(4097);
  for (let i = 0; i <= 4096; i++) lut[i] = Math.round(linearToSrgb(i / 4096) * 255);
  const enc = (c: number): number => {
    const k = (c * 4096 + 0.5) | 0;
    return lut[k < 0 ? 0 : k > 4096 ? 4096 : k];
  };
  const fillWord = fill ? word(enc(fill[0]), enc(fill[1]), enc(fill[2]), 255) : 0;
  const n = width * height;
  for (let i = 0; i < n; i++) {
    if (fill && opacity && opacity[i] <= 0) px[i] = fillWord;
    else px[i] = word(enc(linearRgb[i * 3]), enc(linearRgb[i * 3 + 1]), enc(linearRgb[i * 3 + 2]), 255);
  }
  return img;
}

/** Index of column x, wrapped or clamped. */
function edge(i: number, n: number, wrap: boolean): number {
  if (i >= 0 && i < n) return i;
  if (wrap) return ((i % n) + n) % n;
  return i < 0 ? 0 : n - 1;
}

/**
 * Tangent-space normal map from a height field by the Sobel operator (OpenGL convention: +x
 * right, +y up the image, +z out of the surface). `strength` scales height units (0..1) to
 * pixel units: a slope of 1/strength per pixel tilts the normal by 45°. Borders wrap where the
 * tile repeats (along the yarn) and replicate otherwise. `strengthScale` (optional, per pixel)
 * tempers the relief locally, e.g. to keep one-pixel hairs from getting steep flanks that would
 * render them dark.
 */
export function heightToNormalMap(
  height: Float32Array,
  width: number,
  h: number,
  strength: number,
  wrapX: boolean,
  wrapY: boolean,
  strengthScale?: Float32Array,
): RgbaImage {
  checkSize(height, width, h, 'height field');
  if (strengthScale) checkSize(strengthScale, width, h, 'normal strength field');
  const img = createImage(width, h);
  const px = pixels(img);
  const xl = new Int32Array(width);
  const xr = new Int32Array(width);
  for (let x = 0; x < width; x++) {
    xl[x] = edge(x - 1, width, wrapX);
    xr[x] = edge(x + 1, width, wrapX);
  }
  for (let y = 0; y < h; y++) {
    const up = edge(y - 1, h, wrapY) * width; // row above (smaller index)
    const mid = y * width;
    const dn = edge(y + 1, h, wrapY) * width;
    for (let x = 0; x < width; x++) {
      const l = xl[x];
      const r = xr[x];
      // Sobel, normalised to a per-pixel derivative (weights sum to 8)
      const gx =
        (height[up + r] + 2 * height[mid + r] + height[dn + r] - height[up + l] - 2 * height[mid + l] - height[dn + l]) /
        8;
      const gRow =
        (height[dn + l] + 2 * height[dn + x] + height[dn + r] - height[up + l] - 2 * height[up + x] - height[up + r]) / 8;
      // surface z = s·h(x, yUp), with dh/dyUp = −dh/dRow: n ∝ (−s·∂h/∂x, −s·∂h/∂yUp, 1)
      const k = strengthScale ? strength * strengthScale[mid + x] : strength;
      let nx = -k * gx;
      let ny = k * gRow;
      let nz = 1;
      const inv = 1 / Math.sqrt(nx * nx + ny * ny + nz * nz);
      nx *= inv;
      ny *= inv;
      nz *= inv;
      px[mid + x] = word(toByte(nx * 0.5 + 0.5), toByte(ny * 0.5 + 0.5), toByte(nz * 0.5 + 0.5), 255);
    }
  }
  return img;
}

/** For a running-sum blur of radius r over n samples: the index entering and leaving at step i. */
function slideTables(n: number, r: number, wrap: boolean): { add: Int32Array; sub: Int32Array; init: Int32Array } {
  const add = new Int32Array(n);
  const sub = new Int32Array(n);
  const init = new Int32Array(2 * r + 1);
  for (let k = -r; k <= r; k++) init[k + r] = edge(k, n, wrap);
  for (let i = 0; i < n; i++) {
    add[i] = edge(i + r + 1, n, wrap);
    sub[i] = edge(i - r, n, wrap);
  }
  return { add, sub, init };
}

/**
 * Box blur of radius r (window 2r+1), separable running sums: O(w·h) whatever r. `out` and
 * `tmp` (same size as src, distinct from it) may be passed in to avoid allocating.
 */
export function boxBlur(
  src: Float32Array,
  width: number,
  height: number,
  r: number,
  wrapX: boolean,
  wrapY: boolean,
  out: Float32Array = new Float32Array(src.length),
  tmp: Float32Array = new Float32Array(src.length),
): Float32Array {
  checkSize(src, width, height, 'blur input');
  const norm = 1 / (2 * r + 1);
  const hx = slideTables(width, r, wrapX);
  for (let y = 0; y < height; y++) {
    const row = y * width;
    let sum = 0;
    for (let k = 0; k < hx.init.length; k++) sum += src[row + hx.init[k]];
    for (let x = 0; x < width; x++) {
      tmp[row + x] = sum * norm;
      sum += src[row + hx.add[x]] - src[row + hx.sub[x]];
    }
  }
  // vertical pass row by row (cache friendly), one running sum per column
  const vy = slideTables(height, r, wrapY);
  const sums = new Float64Array(width);
  for (let k = 0; k < vy.init.length; k++) {
    const row = vy.init[k] * width;
    for (let x = 0; x < width; x++) sums[x] += tmp[row + x];
  }
  for (let y = 0; y < height; y++) {
    const row = y * width;
    const addRow = vy.add[y] * width;
    const subRow = vy.sub[y] * width;
    for (let x = 0; x < width; x++) {
      out[row + x] = sums[x] * norm;
      sums[x] += tmp[addRow + x] - tmp[subRow + x];
    }
  }
  return out;
}

/** Two box passes of radius r: a tent of σ = √(r(r+1)/1.5), smooth enough for AO and roughness detail. */
export function smoothBlur(
  src: Float32Array,
  width: number,
  height: number,
  r: number,
  wrapX: boolean,
  wrapY: boolean,
  out: Float32Array = new Float32Array(src.length),
  scratch: [Float32Array, Float32Array] = [new Float32Array(src.length), new Float32Array(src.length)],
): Float32Array {
  const [a, tmp] = scratch;
  boxBlur(src, width, height, r, wrapX, wrapY, a, tmp);
  return boxBlur(a, width, height, r, wrapX, wrapY, out, tmp);
}

export interface AmbientOcclusionOptions {
  /** blur radii in pixels, one cavity term per radius (small: fibre gaps, large: ply grooves). */
  radii: number[];
  /** how strongly a pixel below its blurred neighbourhood darkens (per unit of height). */
  strength: number;
  wrapX: boolean;
  wrapY: boolean;
}

export const AMBIENT_OCCLUSION_DEFAULTS: AmbientOcclusionOptions = { radii: [3, 10], strength: 3.5, wrapX: true, wrapY: false };

/**
 * Cheap cavity AO: a pixel lying below the blurred height of its neighbourhood sees less of
 * the sky, so AO = 1 − strength·mean over scales of max(0, blur_r(h) − h). White (1) on flat
 * or convex surfaces, darker in the grooves between plies and between fibres.
 */
export function ambientOcclusionFromHeight(
  height: Float32Array,
  width: number,
  h: number,
  options: Partial<AmbientOcclusionOptions> = {},
): RgbaImage {
  const o = { ...AMBIENT_OCCLUSION_DEFAULTS, ...options };
  checkSize(height, width, h, 'height field');
  const occ = new Float32Array(height.length);
  const b = new Float32Array(height.length);
  const scratch: [Float32Array, Float32Array] = [new Float32Array(height.length), new Float32Array(height.length)];
  for (const r of o.radii) {
    smoothBlur(height, width, h, Math.max(1, Math.round(r * 1.2)), o.wrapX, o.wrapY, b, scratch);
    for (let i = 0; i < occ.length; i++) {
      const c = b[i] - height[i];
      if (c > 0) occ[i] += c;
    }
  }
  const k = o.strength / Math.max(1, o.radii.length);
  for (let i = 0; i < occ.length; i++) occ[i] = Math.max(0, Math.min(1, 1 - k * occ[i]));
  return grayImage(occ, width, h);
}

export interface RoughnessOptions {
  /** roughness of the compact yarn core (cloth is rough). */
  core: number;
  /** roughness of the fuzz: loose hairs scatter light more diffusely than the core. */
  fuzz: number;
  /** value in fully transparent pixels (only matters for filtering). */
  background: number;
  /** ± variation driven by the height detail (fibre-scale), 0 to disable. */
  detail: number;
}

export const ROUGHNESS_DEFAULTS: RoughnessOptions = { core: 0.82, fuzz: 0.95, background: 0.95, detail: 0.08 };

/**
 * Roughness from how much of each pixel is core (`coreWeight`, 0..1) versus fuzz, with
 * optional fibre-scale detail from the height field: fibre crowns a little smoother (they catch
 * a sheen), gaps rougher. Roughness in every channel (three.js reads G).
 */
export function roughnessMap(
  opacity: Float32Array,
  coreWeight: Float32Array,
  width: number,
  h: number,
  height?: Float32Array,
  options: Partial<RoughnessOptions> = {},
): RgbaImage {
  const o = { ...ROUGHNESS_DEFAULTS, ...options };
  checkSize(opacity, width, h, 'opacity field');
  checkSize(coreWeight, width, h, 'core weight field');
  const out = new Float32Array(opacity.length);
  const blurred = height && o.detail !== 0 ? smoothBlur(height, width, h, 2, true, false) : null;
  for (let i = 0; i < out.length; i++) {
    let r = o.fuzz + (o.core - o.fuzz) * coreWeight[i];
    if (blurred && height) r -= o.detail * Math.max(-1, Math.min(1, (height[i] - blurred[i]) * 10));
    out[i] = o.background + (r - o.background) * opacity[i];
  }
  return grayImage(out, width, h);
}

/** Metalness map: textiles are dielectric, so a constant (default 0) in every channel. */
export function metalnessMap(width: number, h: number, value = 0): RgbaImage {
  return grayImage(new Float32Array(width * h).fill(value), width, h);
}
