/**
 * Pattern image → colour regions (paper 001, Methods: "the initial pattern Z0 is first processed
 * … to divide the color minimum region"). Every pixel is one cell (one warp end × one pick); each
 * colour cluster becomes one symbol, later woven by one continuous weft. Designers' files carry
 * JPEG noise and antialiased edges, so colours are clustered rather than taken literally:
 *  1. pixels are binned at 5 bits per channel (fast, and bin means are exact pixel sums);
 *  2. bins, most populous first, join the nearest cluster within `tolerance` (CIELAB ΔE76) or
 *     seed a new one; two nearest-centre passes then settle the boundaries;
 *  3. blends: a thin cluster (≥ 90 % of its pixels 4-touch another cluster) whose colour lies
 *     within 2 × tolerance of the sRGB line between two larger solid clusters (a quarter past the
 *     ends allowed, for ringing) is antialiasing or JPEG ringing: each of its bins goes to the
 *     nearer end;
 *  4. specks: a cluster under 0.2 % of the pixels and under 64 pixels goes to the nearest big one.
 * Pixels with alpha < 128 form their own cluster (never merged by colour), kept when it is a real
 * region. Pure and deterministic: typed arrays only, no Node or DOM.
 */
import { oneLineMessage } from '../math/user-text';

export interface PatternRegions {
  width: number;
  height: number;
  /** one string per image row, TOP row first, one symbol per pixel */
  rows: string[];
  /** the symbols in order of first appearance scanning from the top-left: 'a', 'b', ... (lowercase letters, then uppercase, then digits) */
  symbols: string[];
  /** '#rrggbb' per symbol: the mean sRGB colour of its pixels */
  colors: string[];
}

/** A pattern image that cannot be woven; the message is one sentence naming the file. */
export class PatternError extends Error {
  constructor(message: string) {
    super(oneLineMessage(message));
    this.name = 'PatternError';
  }
}

/** Region colours a pattern may have: a weft yarn each, and the warp's, within the spec's 16 yarns. */
export const MAX_PATTERN_COLORS = 15;
export const MAX_PATTERN_SIDE = 2000;
/** CIELAB ΔE76 (2.3 is a just-noticeable difference): JPEG noise of ±6 per channel merges, distinct yarn colours do not. */
export const DEFAULT_PATTERN_TOLERANCE = 10;

const ALPHABET = 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789';
const TRANSPARENT = 32768; // the bin of every pixel with alpha < 128
const MAX_CLUSTERS = 1024; // beyond this the image is a photo, not a pattern: stop counting
const SPECK_FRACTION = 0.002;
const SPECK_PIXELS = 64;
const THIN_FRACTION = 0.9;
/** JPEG ringing of chroma strays off the blend line; a distinct outline colour lies far further off. */
const BLEND_SLACK = 2;

/** Throws PatternError when a side is over MAX_PATTERN_SIDE (readPatternFile checks the header with it). */
export function checkPatternSize(width: number, height: number, name: string): void {
  if (Math.max(width, height) > MAX_PATTERN_SIDE) {
    throw new PatternError(`${name} is ${width}×${height} pixels, larger than the ${MAX_PATTERN_SIDE} ends × ${MAX_PATTERN_SIDE} picks a pattern may have; scale it down so neither side exceeds ${MAX_PATTERN_SIDE} pixels.`);
  }
}

const LINEAR = new Float64Array(256).map((_, i) => (i / 255 <= 0.04045 ? i / 255 / 12.92 : ((i / 255 + 0.055) / 1.055) ** 2.4));
const lin = (v: number): number => LINEAR[Math.max(0, Math.min(255, Math.round(v)))];
const f = (t: number): number => (t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116);

/** sRGB (0–255, fractional allowed) → CIELAB under D65, written to out[at..at+2]. */
function toLab(r: number, g: number, b: number, out: Float64Array, at: number): void {
  const R = lin(r), G = lin(g), B = lin(b);
  const x = f((0.4124 * R + 0.3576 * G + 0.1805 * B) / 0.95047);
  const y = f(0.2126 * R + 0.7152 * G + 0.0722 * B);
  const z = f((0.0193 * R + 0.1192 * G + 0.9505 * B) / 1.08883);
  out[at] = 116 * y - 16;
  out[at + 1] = 500 * (x - y);
  out[at + 2] = 200 * (y - z);
}

const dist = (p: Float64Array, i: number, q: Float64Array, j: number): number =>
  Math.hypot(p[i] - q[j], p[i + 1] - q[j + 1], p[i + 2] - q[j + 2]);

export function quantizePattern(
  rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, name: string,
  options: { maxColors?: number; tolerance?: number } = {},
): PatternRegions {
  const maxColors = Math.min(options.maxColors ?? MAX_PATTERN_COLORS, ALPHABET.length);
  const tol = options.tolerance ?? DEFAULT_PATTERN_TOLERANCE;
  if (!(width > 0 && height > 0)) throw new PatternError(`${name} has no usable colour regions: it is ${width}×${height} pixels.`);
  checkPatternSize(width, height, name);
  const n = width * height;
  if (rgba.length < n * 4) throw new PatternError(`${name} has ${rgba.length} bytes of pixel data, fewer than the ${n * 4} its ${width}×${height} RGBA pixels need.`);

  // 1. bins: count and exact channel sums, so cluster colours are true pixel means
  const binOf = new Uint16Array(n);
  const count = new Float64Array(TRANSPARENT + 1);
  const sum = new Float64Array((TRANSPARENT + 1) * 3);
  for (let i = 0; i < n; i++) {
    const r = rgba[4 * i], g = rgba[4 * i + 1], b = rgba[4 * i + 2];
    const bin = rgba[4 * i + 3] < 128 ? TRANSPARENT : ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
    binOf[i] = bin;
    count[bin]++;
    sum[3 * bin] += r; sum[3 * bin + 1] += g; sum[3 * bin + 2] += b;
  }
  if (count[TRANSPARENT] === n) throw new PatternError(`${name} has no usable colour regions: every pixel is transparent.`);
  const bins: number[] = [];
  for (let q = 0; q < TRANSPARENT; q++) if (count[q] > 0) bins.push(q);
  bins.sort((a, b) => count[b] - count[a] || a - b); // most populous first: noise joins the true colour
  const binLab = new Float64Array((TRANSPARENT + 1) * 3);
  for (const q of [...bins, TRANSPARENT]) if (count[q] > 0) toLab(sum[3 * q] / count[q], sum[3 * q + 1] / count[q], sum[3 * q + 2] / count[q], binLab, 3 * q);

  // 2. leader clustering, then nearest-centre passes; the transparent bin is always its own cluster
  const binCluster = new Int32Array(TRANSPARENT + 1).fill(-1);
  let centres = new Float64Array((MAX_CLUSTERS + 1) * 3);
  let weight = new Float64Array(MAX_CLUSTERS + 1);
  let k = 0;
  const nearest = (bin: number, allowed: (c: number) => boolean): number => {
    let best = -1, bestD = Infinity;
    for (let c = 0; c < k; c++) {
      if (!allowed(c)) continue;
      const d = dist(binLab, 3 * bin, centres, 3 * c);
      if (d < bestD) { bestD = d; best = c; }
    }
    return best;
  };
  for (const bin of bins) {
    let c = nearest(bin, () => true);
    if (c < 0 || dist(binLab, 3 * bin, centres, 3 * c) > tol) {
      if (k === MAX_CLUSTERS) throw tooMany(name, `more than ${MAX_CLUSTERS}`, maxColors);
      c = k++;
    }
    const w = weight[c] + count[bin];
    for (let j = 0; j < 3; j++) centres[3 * c + j] += (binLab[3 * bin + j] - centres[3 * c + j]) * (count[bin] / w);
    weight[c] = w;
    binCluster[bin] = c;
  }
  for (let pass = 0; pass < 2; pass++) {
    for (const bin of bins) binCluster[bin] = nearest(bin, (c) => weight[c] > 0);
    const next = new Float64Array((MAX_CLUSTERS + 1) * 3), nextW = new Float64Array(MAX_CLUSTERS + 1);
    for (const bin of bins) {
      const c = binCluster[bin];
      nextW[c] += count[bin];
      for (let j = 0; j < 3; j++) next[3 * c + j] += binLab[3 * bin + j] * count[bin];
    }
    for (let c = 0; c < k; c++) for (let j = 0; j < 3; j++) next[3 * c + j] /= nextW[c] || 1;
    centres = next; weight = nextW;
  }
  const T = k; // the transparent cluster's index
  if (count[TRANSPARENT] > 0) binCluster[TRANSPARENT] = k++;
  const all = [...bins, TRANSPARENT];
  recount(binCluster, count, weight, all);
  const rgb = meanRgb(binCluster, sum, weight, all, k); // editors antialias by mixing sRGB: blends are lines here
  const lab = new Float64Array(k * 3);
  for (let c = 0; c < k; c++) toLab(rgb[3 * c], rgb[3 * c + 1], rgb[3 * c + 2], lab, 3 * c);

  // 3. blends: thin clusters on the line between two larger solid clusters
  const edge = new Float64Array(k);
  for (let y = 0, i = 0; y < height; y++) {
    for (let x = 0; x < width; x++, i++) {
      const c = binCluster[binOf[i]];
      if ((x > 0 && binCluster[binOf[i - 1]] !== c) || (x < width - 1 && binCluster[binOf[i + 1]] !== c) ||
        (y > 0 && binCluster[binOf[i - width]] !== c) || (y < height - 1 && binCluster[binOf[i + width]] !== c)) edge[c]++;
    }
  }
  const opaque = [...Array(T).keys()];
  const speck = (c: number): boolean => weight[c] > 0 && weight[c] < SPECK_FRACTION * n && weight[c] < SPECK_PIXELS;
  const solid = opaque.filter((c) => edge[c] < THIN_FRACTION * weight[c]);
  // solid clusters that are not specks survive every later step: refuse early (and keep step 3 cheap)
  const lasting = solid.filter((c) => !speck(c)).length + (count[TRANSPARENT] > 0 && !speck(T) ? 1 : 0);
  const nonEmpty = [...Array(k).keys()].filter((c) => weight[c] > 0).length;
  if (lasting > maxColors) throw tooMany(name, lasting === nonEmpty ? String(lasting) : `at least ${lasting}`, maxColors);
  const point = new Float64Array(3);
  const blends: [number, number, number][] = [];
  for (const c of opaque) {
    if (weight[c] === 0 || edge[c] < THIN_FRACTION * weight[c]) continue;
    let best: [number, number, number] | null = null, bestD = BLEND_SLACK * tol;
    for (const a of solid) for (const b of solid) {
      if (b <= a || weight[a] <= weight[c] || weight[b] <= weight[c]) continue;
      let dot = 0, len = 0;
      for (let j = 0; j < 3; j++) { const ab = rgb[3 * b + j] - rgb[3 * a + j]; dot += (rgb[3 * c + j] - rgb[3 * a + j]) * ab; len += ab * ab; }
      const t = Math.max(-0.25, Math.min(1.25, dot / len)); // a little past the ends: JPEG ringing overshoots
      const at = (j: number): number => rgb[3 * a + j] + t * (rgb[3 * b + j] - rgb[3 * a + j]);
      toLab(at(0), at(1), at(2), point, 0);
      const d = dist(lab, 3 * c, point, 0);
      if (d < bestD) { bestD = d; best = [c, a, b]; }
    }
    if (best) blends.push(best);
  }
  for (const [c, a, b] of blends) {
    for (const bin of bins) if (binCluster[bin] === c) binCluster[bin] = dist(binLab, 3 * bin, lab, 3 * a) <= dist(binLab, 3 * bin, lab, 3 * b) ? a : b;
  }
  recount(binCluster, count, weight, all);

  // 4. specks (transparent included) go to the nearest big opaque cluster, if there is one
  const targets = opaque.filter((c) => weight[c] > 0 && !speck(c));
  const isSpeck = new Uint8Array(k).map((_, c) => (speck(c) ? 1 : 0));
  for (const bin of all) {
    if (binCluster[bin] < 0 || !isSpeck[binCluster[bin]] || targets.length === 0) continue;
    let best = targets[0];
    for (const c of targets) if (dist(binLab, 3 * bin, lab, 3 * c) < dist(binLab, 3 * bin, lab, 3 * best)) best = c;
    binCluster[bin] = best;
  }
  recount(binCluster, count, weight, all);

  const used = [...Array(k).keys()].filter((c) => weight[c] > 0);
  if (used.length > maxColors) throw tooMany(name, String(used.length), maxColors);

  // symbols in order of first appearance from the top-left; the RGBA rows are top row first
  const symbolOf = new Int32Array(k).fill(-1);
  const order: number[] = [];
  const rows: string[] = [];
  for (let y = 0; y < height; y++) {
    const line: string[] = new Array(width);
    for (let x = 0; x < width; x++) {
      const c = binCluster[binOf[y * width + x]];
      if (symbolOf[c] < 0) { symbolOf[c] = order.length; order.push(c); }
      line[x] = ALPHABET[symbolOf[c]];
    }
    rows.push(line.join(''));
  }
  const mean = meanRgb(binCluster, sum, weight, all, k);
  const hex = (v: number): string => Math.round(v).toString(16).padStart(2, '0');
  const colors = order.map((c) => '#' + [0, 1, 2].map((j) => hex(mean[3 * c + j])).join(''));
  return { width, height, rows, symbols: order.map((_, s) => ALPHABET[s]), colors };
}

/** Pixels per cluster after bins moved. */
function recount(binCluster: Int32Array, count: Float64Array, weight: Float64Array, bins: number[]): void {
  weight.fill(0);
  for (const bin of bins) if (binCluster[bin] >= 0) weight[binCluster[bin]] += count[bin];
}

/** Mean sRGB of each cluster's pixels, exact: the bins hold channel sums. */
function meanRgb(binCluster: Int32Array, sum: Float64Array, weight: Float64Array, bins: number[], k: number): Float64Array {
  const rgb = new Float64Array(k * 3);
  for (const bin of bins) {
    const c = binCluster[bin];
    if (c >= 0) for (let j = 0; j < 3; j++) rgb[3 * c + j] += sum[3 * bin + j] / weight[c];
  }
  return rgb;
}

function tooMany(name: string, found: string, cap: number): PatternError {
  return new PatternError(`${name} has ${found} distinct colours after merging near-identical shades, more than the ${cap} region colours a pattern may use (a weft yarn each, besides the warp); reduce its palette (posterize it to ${cap} colours or fewer) and try again.`);
}
