/**
 * Seeded synthetic "phone photos" of one real yarn lying straight across a plain background,
 * with exact ground truth — test inputs for the photo → maps pipeline of §3.1–3.2 of the
 * fuzzy-yarn paper (find the yarn, binarize with T, find the minimal repeat unit, Eq. 1–4
 * core diameter) and sample photos for the UI.
 *
 * Model, in yarn-local coordinates (a along the axis, b across; rotated by angleDeg about the
 * photo centre, pixel (x, y) has its centre at (x + 0.5, y + 0.5)):
 *  - core: a band of exactly coreDiameterPx, fully opaque, shaded as a cylinder of `plies`
 *    helical plies (rounded tubes, dark grooves, fibre striations, soft light and a fibre
 *    sheen). It is rendered once into a tile one twist period long, seamless along a, and
 *    sampled at a mod periodPx, so the core repeats exactly every periodPx (and its minimal
 *    period is periodPx: the plies are identical and shifted by one period each);
 *  - hairs: anti-aliased curved strokes rooted at the core edge, path length ≤ the fuzz cap
 *    fuzzLength·coreDiameterPx, so nothing reaches farther than coreDiameterPx/2 + cap;
 *    plus a faint fibre haze fading to zero at the cap;
 *  - bouclé: loops of twisted fibre bundles leaving and re-entering the core edge, with their
 *    soft shadows, all within one core diameter of the edge (truth.fuzzLengthPx is then ≥ D);
 *  - background grain, a soft contact shadow inside the fuzz envelope, a slight lens blur,
 *    uneven illumination (vignette + linear ramp, multiplicative on everything), Gaussian
 *    sensor noise, clamp, then an optional JPEG round trip through jpeg-js.
 * Compositing is in linear light; all randomness comes from createRng, split per layer.
 */
import { decode as decodeJpeg, encode as encodeJpeg } from 'jpeg-js';
import type { RgbaImage } from '../yarn/appearance';
import { createRng, type Rng } from './prng';

export interface SyntheticYarnPhotoOptions {
  seed: number;
  /** photo size, px. */
  width: number;
  height: number;
  /** true core diameter, px. */
  coreDiameterPx: number;
  /** 1–4 plies twisted into the core. */
  plies: number;
  /** repeat period along the axis, px: the ply pattern repeats exactly every twistPeriodPx. */
  twistPeriodPx: number;
  /** hair length cap as a multiple of the core diameter, 0–3 (0 = no hairs). */
  fuzzLength: number;
  /** hairs per 100 px of yarn length (both sides together). */
  fuzzDensity: number;
  /** 0–1: amount of bouclé loops. */
  boucle: number;
  /** yarn axis, degrees counter-clockwise from +x as the photo is viewed (y down). */
  angleDeg: number;
  /** 'light': paper-like grain; 'dark': fine woven-cloth grain. Picks the default backgroundColor. */
  background: 'light' | 'dark';
  /** sRGB 0..1. */
  yarnColor: [number, number, number];
  /** sRGB 0..1, the lit colour at the photo centre. */
  backgroundColor: [number, number, number];
  /** 0–1 grain amplitude. */
  backgroundTexture: number;
  /** 0–1 uneven illumination (vignette + linear gradient). */
  lightingGradient: number;
  /** sensor noise sigma on the 0..255 scale. */
  noise: number;
  /** null: no JPEG round trip; else 1–100. */
  jpegQuality: number | null;
}

const LIGHT_BACKGROUND: [number, number, number] = [0.9, 0.89, 0.86];
const DARK_BACKGROUND: [number, number, number] = [0.1, 0.1, 0.11];

export const SYNTHETIC_PHOTO_DEFAULTS: SyntheticYarnPhotoOptions = {
  seed: 1,
  width: 1600,
  height: 1200,
  coreDiameterPx: 90,
  plies: 2,
  twistPeriodPx: 110,
  fuzzLength: 0.6,
  fuzzDensity: 40,
  boucle: 0,
  angleDeg: 12,
  background: 'light',
  yarnColor: [0.78, 0.36, 0.28],
  backgroundColor: LIGHT_BACKGROUND,
  backgroundTexture: 0.35,
  lightingGradient: 0.35,
  noise: 3,
  jpegQuality: null,
};

export interface SyntheticYarnPhotoTruth {
  coreDiameterPx: number;
  periodPx: number;
  angleDeg: number;
  /** the axis passes through this point (the photo centre), px. */
  center: [number, number];
  /** envelope: nothing yarn-coloured lies farther than coreDiameterPx/2 + fuzzLengthPx from the axis. */
  fuzzLengthPx: number;
  /** length of the axis inside the photo, px. */
  yarnLengthPx: number;
}

export interface SyntheticYarnPhoto {
  image: RgbaImage;
  truth: SyntheticYarnPhotoTruth;
  /** the encoded bytes when jpegQuality != null (image is then the decoded JPEG). */
  jpeg: Uint8Array | null;
}

/** Named presets for the shipped samples. */
export const SAMPLE_YARNS: Record<'cotton' | 'mohair' | 'boucle', Partial<SyntheticYarnPhotoOptions> & { label: string }> = {
  cotton: {
    label: 'Cotton, 3-ply, smooth (synthetic photo)',
    seed: 11,
    coreDiameterPx: 84,
    plies: 3,
    twistPeriodPx: 96,
    fuzzLength: 0.3,
    fuzzDensity: 100,
    angleDeg: 14,
    background: 'light',
    yarnColor: [0.2, 0.42, 0.55],
    backgroundColor: [0.9, 0.89, 0.86],
    backgroundTexture: 0.4,
    lightingGradient: 0.4,
  },
  mohair: {
    label: 'Mohair, brushed, long dense halo (synthetic photo)',
    seed: 23,
    coreDiameterPx: 52,
    plies: 2,
    twistPeriodPx: 120,
    fuzzLength: 2.6,
    fuzzDensity: 260,
    angleDeg: -17,
    background: 'dark',
    yarnColor: [0.86, 0.7, 0.76],
    backgroundColor: [0.085, 0.085, 0.095],
    backgroundTexture: 0.5,
    lightingGradient: 0.45,
  },
  boucle: {
    label: 'Bouclé fancy yarn (synthetic photo)',
    seed: 37,
    coreDiameterPx: 80,
    plies: 2,
    twistPeriodPx: 100,
    fuzzLength: 0.4,
    fuzzDensity: 30,
    boucle: 0.85,
    angleDeg: 7,
    background: 'light',
    yarnColor: [0.83, 0.66, 0.38],
    backgroundColor: [0.91, 0.9, 0.88],
    backgroundTexture: 0.35,
    lightingGradient: 0.35,
  },
};

type Rgb = [number, number, number];

function fail(name: string, value: unknown, want: string): never {
  throw new Error(`Synthetic yarn photo option ${name} is ${JSON.stringify(value)} but must be ${want}.`);
}

function validate(o: SyntheticYarnPhotoOptions): void {
  const num = (name: keyof SyntheticYarnPhotoOptions, lo: number, hi: number): void => {
    const v = o[name];
    if (typeof v !== 'number' || !Number.isFinite(v) || v < lo || v > hi) fail(name, v, `a number from ${lo} to ${hi}`);
  };
  const int = (name: keyof SyntheticYarnPhotoOptions, lo: number, hi: number): void => {
    const v = o[name];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < lo || v > hi) fail(name, v, `an integer from ${lo} to ${hi}`);
  };
  const rgb = (name: 'yarnColor' | 'backgroundColor'): void => {
    const v = o[name];
    if (!Array.isArray(v) || v.length !== 3 || v.some((c) => typeof c !== 'number' || !(c >= 0 && c <= 1))) {
      fail(name, v, 'three sRGB components from 0 to 1');
    }
  };
  num('seed', -2147483648, 4294967295);
  int('width', 8, 16384);
  int('height', 8, 16384);
  num('coreDiameterPx', 4, Math.min(o.width, o.height) / 2);
  int('plies', 1, 4);
  num('twistPeriodPx', 8, 4096);
  num('fuzzLength', 0, 3);
  num('fuzzDensity', 0, 2000);
  num('boucle', 0, 1);
  num('angleDeg', -360, 360);
  if (o.background !== 'light' && o.background !== 'dark') fail('background', o.background, '"light" or "dark"');
  rgb('yarnColor');
  rgb('backgroundColor');
  num('backgroundTexture', 0, 1);
  num('lightingGradient', 0, 1);
  num('noise', 0, 64);
  if (o.jpegQuality !== null) num('jpegQuality', 1, 100);
}

function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

/** linear 0..1 → sRGB 0..255 (float), 4096 steps. */
const LIN_TO_SRGB = (() => {
  const t = new Float32Array(4097);
  for (let i = 0; i <= 4096; i++) {
    const c = i / 4096;
    t[i] = 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055);
  }
  return t;
})();

/** Independent streams per layer, so e.g. changing the noise leaves the hairs where they were. */
function layerRng(seed: number, layer: number): Rng {
  return createRng((Math.imul(Math.floor(seed) | 0, 0x2c1b3c6d) ^ Math.imul(layer + 1, 0x297a2d39)) >>> 0);
}

/** Key light of the scene in photo coordinates (x right, y down, z toward the camera): upper left. */
const LIGHT_PHOTO: Rgb = (() => {
  const v: Rgb = [-0.42, -0.58, 0.7];
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
})();

// ---------------------------------------------------------------------------------------------
// Core: one seamless tile, one twist period long.

interface CoreTile {
  na: number;
  nb: number;
  rgb: Float32Array;
}

/** One anti-aliased fibre segment into the tile's brightness/hue buffers, wrapping in a. */
function splatTile(
  mul: Float32Array,
  hue: Float32Array,
  na: number,
  nb: number,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  w: number,
  alpha: number,
  tone: number,
  hr: number,
  hg: number,
  hb: number,
): void {
  const r = w / 2 + 1;
  const xa = Math.floor(Math.min(x0, x1) - r);
  const xb = Math.ceil(Math.max(x0, x1) + r);
  const ya = Math.max(0, Math.floor(Math.min(y0, y1) - r));
  const yb = Math.min(nb - 1, Math.ceil(Math.max(y0, y1) + r));
  const dx = x1 - x0;
  const dy = y1 - y0;
  const dd = dx * dx + dy * dy || 1e-9;
  const edge = 0.5 + w / 2;
  for (let y = ya; y <= yb; y++) {
    const py = y + 0.5 - y0;
    for (let x = xa; x <= xb; x++) {
      const px = x + 0.5 - x0;
      let t = (px * dx + py * dy) / dd;
      t = t < 0 ? 0 : t > 1 ? 1 : t;
      const ex = px - t * dx;
      const ey = py - t * dy;
      let c = edge - Math.sqrt(ex * ex + ey * ey);
      if (c <= 0) continue;
      if (c > 1) c = 1;
      c *= alpha;
      const p = y * na + (((x % na) + na) % na);
      mul[p] += (tone - mul[p]) * c;
      hue[p * 3] += (hr - hue[p * 3]) * c;
      hue[p * 3 + 1] += (hg - hue[p * 3 + 1]) * c;
      hue[p * 3 + 2] += (hb - hue[p * 3 + 2]) * c;
    }
  }
}

/**
 * Renders the core over a ∈ [0, P), b ∈ [−R, R] at 2 samples per px (1 for big cores). All of it is a
 * function of the ply coordinate s = σ·k·θ/2π + a/P (θ = asin(b/R) on the cylinder), which
 * advances by exactly one ply per period, of a/P through integer frequencies, or is drawn
 * with wrap-around in a (the fibre strokes), so the tile is seamless and the photo's core
 * repeats every P. The plies are identical, so the minimal period is P, not P/k.
 */
function buildCoreTile(o: SyntheticYarnPhotoOptions, rng: Rng, L: Rgb): CoreTile {
  const P = o.twistPeriodPx;
  const D = o.coreDiameterPx;
  const R = D / 2;
  const k = o.plies;
  const S = D > 120 ? 1 : 2; // samples per px; big cores are sharp enough at 1
  const na = Math.max(16, Math.round(P * S));
  const nb = Math.max(8, Math.ceil(D * S));
  const pxA = P / na; // px per texel along a
  const pxB = D / nb;
  const n = na * nb;
  const sigma = rng.next() < 0.5 ? 1 : -1; // S or Z plying
  const albedo = o.yarnColor.map(srgbToLinear) as Rgb;

  // ply geometry: ds/da and ds/d(arc) on the cylinder surface
  const dsA = 1 / P;
  const dsArc = (sigma * k) / (2 * Math.PI * R);
  // fibres: φ = m·f − a/P (f = frac s) lies between the ply direction and the axis, as on a
  // balanced plied yarn where the ply twist partly undoes the singles twist
  const m = 2;
  const dphA = (m - 1) / P;
  const dphArc = m * dsArc;
  const plyAngle = Math.atan(Math.abs(dsArc) / dsA);
  const nFib = Math.max(6, Math.round((P * Math.sin(plyAngle)) / (m * 2.6)));
  const fibTone = new Float32Array(nFib);
  for (let i = 0; i < nFib; i++) fibTone[i] = Math.max(0.75, Math.min(1.25, 1 + 0.1 * rng.normal()));
  // slow periodic mottling: a seeded sum of sines with periods P/j, tilted across the yarn
  const mot: { j: number; amp: number; ph: number; kb: number }[] = [];
  for (let j = 1; j <= 5; j++) mot.push({ j, amp: (0.06 * rng.range(0.4, 1)) / Math.sqrt(j), ph: rng.next(), kb: rng.range(-3, 3) });

  const haze = Math.min(1, o.fuzzLength / 2.2); // fuzzy yarns hide their ply grooves under fibres
  const groove = (k === 1 ? 0.25 : 0.55) * (1 - 0.5 * haze);
  const tiltAmt = (k === 1 ? 0.4 : 0.8) * (1 - 0.4 * haze);
  const sheen = 0.05 + 0.07 * haze;
  const H: Rgb = [L[0], L[1], L[2] + 1];
  const hn = Math.hypot(H[0], H[1], H[2]);
  for (let c = 0; c < 3; c++) H[c] /= hn;

  const base = new Float32Array(n); // lit shade
  const spec = new Float32Array(n);
  const plyS = new Float32Array(n); // ply coordinate s at the texel (unwrapped over the tile)
  const rowDir = new Float32Array(nb * 2); // projected fibre direction per row, in texels
  for (let j = 0; j < nb; j++) {
    const b = -R + (j + 0.5) * pxB;
    const v = Math.max(-0.999, Math.min(0.999, b / R));
    const theta = Math.asin(v);
    const cz = Math.sqrt(1 - v * v);
    // surface tangents: along a, and along the circumference (b, z) = R(sin θ, cos θ)
    const tb = cz;
    const tz = -v;
    let esA = dsA;
    let esB = dsArc * tb;
    let esZ = dsArc * tz;
    const esN = Math.hypot(esA, esB, esZ);
    esA /= esN;
    esB /= esN;
    esZ /= esN;
    let tA = -dphArc;
    let tB = dphA * tb;
    let tZ = dphA * tz;
    const tN = Math.hypot(tA, tB, tZ);
    tA /= tN;
    tB /= tN;
    tZ /= tN;
    const dA = tA / pxA;
    const dB = tB / pxB;
    const dn = Math.hypot(dA, dB) || 1;
    rowDir[2 * j] = (sigma * dA) / dn;
    rowDir[2 * j + 1] = (sigma * dB) / dn;
    // Kajiya–Kay sheen along the fibres
    const th = tA * H[0] + tB * H[1] + tZ * H[2];
    const sp = sheen * Math.pow(Math.sqrt(Math.max(0, 1 - th * th)), 30) * Math.sqrt(cz);
    const sTheta = (sigma * k * theta) / (2 * Math.PI);
    for (let i = 0; i < na; i++) {
      const t = (i + 0.5) / na; // a / P
      const s = sTheta + t;
      const f = s - Math.floor(s);
      const x = 2 * f - 1;
      const hp = Math.sqrt(Math.max(0, 1 - x * x));
      // rounded ply: the normal tilts across the ply
      const tilt = (tiltAmt * x) / Math.sqrt(1 - 0.75 * x * x);
      let nA = tilt * esA;
      let nB = v + tilt * esB;
      let nZ = cz + tilt * esZ;
      const nn = Math.hypot(nA, nB, nZ);
      nA /= nn;
      nB /= nn;
      nZ /= nn;
      const ndl = nA * L[0] + nB * L[1] + nZ * L[2];
      const diffuse = Math.max(0, (ndl + 0.4) / 1.4);
      const ao = 1 - groove * Math.pow(1 - hp, 2.2);
      // fine striation from a per-fibre table (φ periodic, so seamless)
      let ph = m * f - t;
      ph -= Math.floor(ph);
      const fu = ph * nFib;
      const fi = Math.floor(fu) % nFib;
      const w = fu - Math.floor(fu);
      const ws = w * w * (3 - 2 * w);
      const tone = fibTone[fi] + (fibTone[(fi + 1) % nFib] - fibTone[fi]) * ws;
      let mottle = 1;
      for (const q of mot) mottle += q.amp * Math.sin(2 * Math.PI * (q.j * t + q.ph + q.kb * v));
      const p = j * na + i;
      base[p] = (0.36 * ao + 0.8 * diffuse * (0.4 + 0.6 * ao)) * tone * mottle;
      spec[p] = sp * ao * hp;
      plyS[p] = s;
    }
  }

  // surface fibres: short strokes along the fibre direction, each within one ply, drawn with
  // wrap-around in a; they set a brightness multiplier and a slight hue
  const mul = new Float32Array(n).fill(1);
  const hue = new Float32Array(n * 3).fill(1);
  // about three layers of fibres over the tile
  const maxLen = Math.max(8, 0.4 * Math.min(P, D));
  const count = Math.round((3 * P * D) / (((6 + maxLen) / 2) * 0.85));
  for (let q = 0; q < count; q++) {
    let ti = rng.range(0, na);
    let tj = rng.range(0, nb);
    const j0 = Math.min(nb - 1, Math.floor(tj));
    const i0 = Math.floor(ti) % na;
    const s0 = plyS[j0 * na + i0];
    const ply = Math.floor(s0);
    const len = rng.range(6, maxLen) / pxA; // texels (≈ along a)
    const tone = Math.exp(0.22 * rng.normal());
    const hr = 1 + 0.04 * rng.normal();
    const hg = 1 + 0.04 * rng.normal();
    const hb = 1 + 0.04 * rng.normal();
    const alpha = rng.range(0.25, 0.6);
    const width = rng.range(0.5, 1.2) * S; // texels
    const wob = rng.range(-0.15, 0.15);
    const dir = rng.next() < 0.5 ? 1 : -1;
    // ti stays unwrapped: s(ti + na) = s(ti) + 1
    const step = 1.5 * S;
    for (let st = 0; st < len; st += step) {
      const jj = Math.min(nb - 1, Math.max(0, Math.floor(tj)));
      const ni = ti + rowDir[2 * jj] * dir * step;
      const nj = tj + (rowDir[2 * jj + 1] * dir + wob * 0.2) * step;
      if (nj < 0 || nj >= nb) break;
      const fi = Math.floor(ni);
      const wrap = Math.floor(fi / na);
      if (Math.floor(plyS[Math.floor(nj) * na + (fi - wrap * na)] + wrap) !== ply) break; // stay on its ply
      splatTile(mul, hue, na, nb, ti, tj, ni, nj, width, alpha * (1 - (st / len) ** 2), tone, hr, hg, hb);
      ti = ni;
      tj = nj;
    }
  }

  const rgb = new Float32Array(n * 3);
  for (let p = 0; p < n; p++) {
    const sh = base[p] * mul[p];
    for (let c = 0; c < 3; c++) rgb[p * 3 + c] = Math.min(1, albedo[c] * hue[p * 3 + c] * sh + spec[p]);
  }
  return { na, nb, rgb };
}

// ---------------------------------------------------------------------------------------------
// Background grain: coarse value-noise octaves over the photo (per-column tables) plus a
// tileable fine-grain texture.

interface Octave {
  cell: number;
  amp: number;
  gw: number;
  grid: Float32Array;
  ix: Int32Array;
  tx: Float32Array;
}

function makeOctaves(rng: Rng, W: number, H: number, spec: [number, number][]): Octave[] {
  return spec.map(([cell, amp]) => {
    const gw = Math.ceil(W / cell) + 2;
    const gh = Math.ceil(H / cell) + 2;
    const grid = new Float32Array(gw * gh);
    for (let i = 0; i < grid.length; i++) grid[i] = 2 * rng.next() - 1;
    const ix = new Int32Array(W);
    const tx = new Float32Array(W);
    for (let x = 0; x < W; x++) {
      const u = (x + 0.5) / cell;
      ix[x] = Math.floor(u);
      const t = u - ix[x];
      tx[x] = t * t * (3 - 2 * t);
    }
    return { cell, amp, gw, grid, ix, tx };
  });
}

/**
 * Fine and mid grain as one tileable texture (value noise on lattices that divide the tile),
 * so the per-pixel cost is a single lookup; at these scales a 256–512 px repeat is invisible.
 * spec: [cell size px, amplitude].
 */
function makeGrainTile(rng: Rng, N: number, spec: [number, number][]): Float32Array {
  const out = new Float32Array(N * N);
  for (const [cellPx, amp] of spec) {
    const cells = Math.max(2, Math.round(N / cellPx));
    const lat = new Float32Array(cells * cells);
    for (let i = 0; i < lat.length; i++) lat[i] = 2 * rng.next() - 1;
    const ix = new Int32Array(N);
    const ix1 = new Int32Array(N);
    const tx = new Float32Array(N);
    for (let x = 0; x < N; x++) {
      const u = ((x + 0.5) * cells) / N;
      ix[x] = Math.floor(u);
      ix1[x] = (ix[x] + 1) % cells;
      const t = u - ix[x];
      tx[x] = t * t * (3 - 2 * t);
    }
    for (let y = 0; y < N; y++) {
      const r0 = ix[y] * cells;
      const r1 = ix1[y] * cells;
      const ty = tx[y];
      const o = y * N;
      for (let x = 0; x < N; x++) {
        const i0 = ix[x];
        const i1 = ix1[x];
        const t = tx[x];
        const top = lat[r0 + i0] + (lat[r0 + i1] - lat[r0 + i0]) * t;
        const bot = lat[r1 + i0] + (lat[r1 + i1] - lat[r1 + i0]) * t;
        out[o + x] += amp * (top + (bot - top) * ty);
      }
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Strokes: anti-aliased polylines, a stroke's own coverage combined with max (so its joints
// are not counted twice), then composited "over" in linear colour.

class StrokeLayer {
  private readonly cov: Float32Array;
  private readonly shade: Float32Array;
  private touched = new Int32Array(1 << 14);
  private n = 0;

  constructor(
    private readonly W: number,
    private readonly H: number,
    private readonly buf: Float32Array,
  ) {
    this.cov = new Float32Array(W * H);
    this.shade = new Float32Array(W * H);
  }

  /** segment (x0,y0)–(x1,y1) in pixels, width w px, opacity alpha, brightness multiplier sh. */
  segment(x0: number, y0: number, x1: number, y1: number, w: number, alpha: number, sh: number): void {
    const r = w / 2 + 1;
    const xa = Math.max(0, Math.floor(Math.min(x0, x1) - r));
    const xb = Math.min(this.W - 1, Math.ceil(Math.max(x0, x1) + r));
    const ya = Math.max(0, Math.floor(Math.min(y0, y1) - r));
    const yb = Math.min(this.H - 1, Math.ceil(Math.max(y0, y1) + r));
    if (xa > xb || ya > yb) return;
    const dx = x1 - x0;
    const dy = y1 - y0;
    const dd = dx * dx + dy * dy || 1e-9;
    const wMax = Math.min(1, w);
    const edge = 0.5 + w / 2;
    const { cov, shade } = this;
    for (let y = ya; y <= yb; y++) {
      const py = y + 0.5 - y0;
      for (let x = xa; x <= xb; x++) {
        const px = x + 0.5 - x0;
        let t = (px * dx + py * dy) / dd;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        const ex = px - t * dx;
        const ey = py - t * dy;
        let c = edge - Math.sqrt(ex * ex + ey * ey);
        if (c <= 0) continue;
        if (c > wMax) c = wMax;
        c *= alpha;
        const p = y * this.W + x;
        if (c > cov[p]) {
          if (cov[p] === 0) this.push(p);
          cov[p] = c;
          shade[p] = sh;
        }
      }
    }
  }

  private push(p: number): void {
    if (this.n === this.touched.length) {
      const t = new Int32Array(this.touched.length * 2);
      t.set(this.touched);
      this.touched = t;
    }
    this.touched[this.n++] = p;
  }

  /** composite the stroke drawn since the last flush in colour col (linear) and clear it. */
  flush(col: Rgb): void {
    const { cov, shade, buf } = this;
    for (let i = 0; i < this.n; i++) {
      const p = this.touched[i];
      const A = cov[p];
      const s = shade[p];
      const o = p * 3;
      buf[o] += (Math.min(1, col[0] * s) - buf[o]) * A;
      buf[o + 1] += (Math.min(1, col[1] * s) - buf[o + 1]) * A;
      buf[o + 2] += (Math.min(1, col[2] * s) - buf[o + 2]) * A;
      cov[p] = 0;
    }
    this.n = 0;
  }
}

/** Yarn-local (a, b) → photo pixel coordinates. */
interface Frame {
  cx: number;
  cy: number;
  ux: number;
  uy: number;
  nx: number;
  ny: number;
}

function toPhoto(F: Frame, a: number, b: number): [number, number] {
  return [F.cx + a * F.ux + b * F.nx, F.cy + a * F.uy + b * F.ny];
}

// ---------------------------------------------------------------------------------------------
// Hairs.

function drawHairs(o: SyntheticYarnPhotoOptions, F: Frame, layer: StrokeLayer, rng: Rng, aMin: number, aMax: number): void {
  const D = o.coreDiameterPx;
  const R = D / 2;
  const cap = o.fuzzLength * D;
  if (cap < 2 || o.fuzzDensity <= 0) return;
  const mean = 0.5 * cap;
  const count = Math.round((o.fuzzDensity * (aMax - aMin)) / 100);
  const yarn = o.yarnColor.map(srgbToLinear) as Rgb;
  const dark = o.background === 'dark';
  const long = Math.min(1, o.fuzzLength / 2);
  const leanBias = 0.7 + 0.15 * long; // brushed / spun fibres mostly point one way along the yarn
  const overShare = 0.05 + 0.15 * long; // hairs lying back across the front of the core
  const col: Rgb = [0, 0, 0];
  for (let h = 0; h < count; h++) {
    const a0 = rng.range(aMin, aMax);
    const side = rng.next() < 0.5 ? 1 : -1;
    // exponential-ish length with mean cap/2, capped: the path length never exceeds the cap,
    // so a hair rooted at the core edge stays within coreDiameterPx/2 + cap of the axis
    const len = Math.min(cap, -Math.log(1 - rng.next() * 0.999) * mean);
    const lean = rng.next() < leanBias ? 1 : -1;
    const over = rng.next() < overShare;
    // leaves at a shallow random angle, then flattens toward the axis (long hairs) or curls
    const psi0 = over ? -rng.range(0.03, 0.25) : rng.range(0.1, 0.25 + 0.85 * rng.next());
    const bend = (rng.normal() * (0.8 - 0.4 * long) - long * rng.range(0, 0.7) * psi0) / Math.max(len, 12);
    const waveAmp = rng.range(0, 0.14 + 0.04 * long);
    const waveLen = rng.range(30, 80 + 120 * long);
    const wavePh = rng.range(0, 2 * Math.PI);
    // depth of field: hairs off the focal plane are wider and fainter
    const defocus = Math.abs(rng.normal()) * (0.4 + 0.9 * long);
    const width = rng.range(0.7, 1.35) + 1.3 * defocus;
    const alpha = (dark ? rng.range(0.35, 0.8) : rng.range(0.55, 0.95)) / (1 + 0.9 * defocus);
    // lighter or darker than the core; on a dark ground fine fibres catch the light
    const tone = Math.exp(0.22 * rng.normal()) * (dark ? 1.2 : 0.85);
    const white = dark ? rng.range(0, 0.3) : rng.range(0, 0.06);
    for (let c = 0; c < 3; c++) col[c] = Math.min(1, yarn[c] * tone * (1 - white) + white * 0.8);
    if (len < 3) continue;
    let a = a0;
    let b = side * (R - rng.range(0.5, Math.max(1, (over ? 0.04 : 0.1) * D)));
    let [x0, y0] = toPhoto(F, a, b);
    const nSteps = Math.max(2, Math.ceil(len / 1.5));
    const ds = len / nSteps;
    for (let i = 0; i < nSteps; i++) {
      const sArc = (i + 0.5) * ds;
      const psi = psi0 + bend * sArc + waveAmp * Math.sin(wavePh + (2 * Math.PI * sArc) / waveLen);
      a += lean * Math.cos(psi) * ds;
      b += side * Math.sin(psi) * ds;
      const x1 = F.cx + a * F.ux + b * F.nx;
      const y1 = F.cy + a * F.uy + b * F.ny;
      const u = sArc / len;
      layer.segment(x0, y0, x1, y1, width * (1 - 0.4 * u), alpha * (1 - 0.75 * u * u), 1);
      x0 = x1;
      y0 = y1;
    }
    layer.flush(col);
  }
}

// ---------------------------------------------------------------------------------------------
// Bouclé loops: thick twisted fibre bundles on irregular ¾ circles standing off the core.

/** loops (and their shadows) stay within this multiple of the core diameter beyond the core edge. */
const LOOP_MAX_HEIGHT = 1;

function drawLoops(o: SyntheticYarnPhotoOptions, F: Frame, layer: StrokeLayer, rng: Rng, aMin: number, aMax: number, L: Rgb): void {
  if (o.boucle <= 0) return;
  const D = o.coreDiameterPx;
  const R = D / 2;
  const count = Math.round((o.boucle * (aMax - aMin)) / (0.09 * D));
  const yarn = o.yarnColor.map(srgbToLinear) as Rgb;
  const col: Rgb = [0, 0, 0];
  const black: Rgb = [0, 0, 0];
  const dark = o.background === 'dark';
  // key light in yarn-local (a, b); the shadow falls away from it on the table
  const la = L[0] * F.ux + L[1] * F.uy;
  const lb = L[0] * F.nx + L[1] * F.ny;
  const shA = -la * 0.12 * D;
  const shB = -lb * 0.12 * D;
  const strayLen = Math.max(3, 0.12 * D);
  const limit = LOOP_MAX_HEIGHT * D - Math.hypot(shA, shB) - strayLen - 3;
  const pts: number[] = [];
  const spacing = (2 * (aMax - aMin)) / Math.max(1, count);
  for (let l = 0; l < count; l++) {
    // stratified along each side, so the loops are crowded but not clumped
    const side = l % 2 === 0 ? 1 : -1;
    const ac = aMin + (Math.floor(l / 2) + rng.range(-0.4, 1.4)) * spacing;
    const front = rng.next() < 0.3; // rooted on the face of the core, reaching over its edge
    const rootB = front ? R * rng.range(0.25, 0.8) : R - rng.range(0.03, 0.1) * D;
    const rho = D * (0.12 + 0.24 * Math.pow(rng.next(), 1.5));
    const c = rho * rng.range(0.45, 0.95); // a nearly closed ring standing on the core
    const squash = rng.range(0.75, 1.25);
    const lean = rng.range(-0.7, 0.7);
    const cl = Math.cos(lean);
    const sl = Math.sin(lean);
    const w1 = rng.range(0, 2 * Math.PI);
    const w2 = rng.range(0, 2 * Math.PI);
    const wob = rng.range(0.05, 0.2);
    // the two legs cross at the foot of the loop and dive into the core
    const start = Math.acos(Math.min(1, c / rho)) - rng.range(0.25, 0.6);
    const sweep = 2 * Math.PI - 2 * start;
    const bw = Math.max(3, D * rng.range(0.09, 0.15)); // bundle width, px
    const twists = rng.range(3, 8);
    const tone = Math.exp(0.15 * rng.normal());
    for (let c3 = 0; c3 < 3; c3++) col[c3] = Math.min(1, yarn[c3] * tone);
    // loop centre line in the outward frame (da along a, db outward from rootB)
    const nSteps = Math.max(12, Math.ceil((sweep * rho) / 1.2));
    pts.length = 0;
    let maxDb = 0;
    for (let i = 0; i <= nSteps; i++) {
      const psi = start + (i / nSteps) * sweep;
      const rr = rho * (1 + wob * Math.sin(2 * psi + w1) + 0.5 * wob * Math.sin(3 * psi + w2));
      const da = Math.sin(psi) * rr * squash;
      const db = c - Math.cos(psi) * rr;
      const ra = da * cl - db * sl;
      const rb = da * sl + db * cl;
      pts.push(ra, rb);
      maxDb = Math.max(maxDb, rb);
    }
    // keep the loop (plus half its width) within the envelope
    const reach = rootB - R + maxDb + bw / 2;
    const scale = reach > limit ? Math.max(0.2, (limit - (rootB - R) - bw / 2) / maxDb) : 1;
    const at = (i: number, off: number): [number, number, number, number] => {
      const ra = pts[2 * i] * scale;
      const rb = pts[2 * i + 1] * scale;
      const j = Math.min(nSteps, i + 1);
      const k = Math.max(0, i - 1);
      let ta = pts[2 * j] - pts[2 * k];
      let tb = pts[2 * j + 1] - pts[2 * k + 1];
      const tn = Math.hypot(ta, tb) || 1;
      ta /= tn;
      tb /= tn;
      // offset across the bundle, perpendicular to the centre line
      return [ac + ra - tb * off, side * (rootB + rb + ta * off), -tb, ta];
    };
    if (!dark) {
      // soft shadow of the standing loop on the table (and on the core)
      for (let i = 1; i <= nSteps; i++) {
        const [a0, b0] = at(i - 1, 0);
        const [a1, b1] = at(i, 0);
        const p0 = toPhoto(F, a0 + shA, b0 + shB);
        const p1 = toPhoto(F, a1 + shA, b1 + shB);
        layer.segment(p0[0], p0[1], p1[0], p1[1], bw + 3, 0.22, 1);
      }
      layer.flush(black);
    }
    // the bundle: side-by-side strands shaded as a tube, with the effect yarn's twist stripes
    const strands = Math.max(3, Math.ceil(bw / 0.8));
    for (let st = 0; st < strands; st++) {
      const u = (st + 0.5) / strands; // 0..1 across the bundle
      const off = (u - 0.5) * bw;
      const ou = 2 * u - 1;
      const nz = Math.sqrt(Math.max(0, 1 - ou * ou));
      let prev: [number, number] | null = null;
      for (let i = 0; i <= nSteps; i++) {
        const [a, b, na, nb] = at(i, off);
        const p = toPhoto(F, a, b);
        if (prev) {
          const ndl = ou * (na * la + side * nb * lb) + nz * L[2];
          const stripe = 0.82 + 0.18 * Math.sin(2 * Math.PI * (twists * (i / nSteps) + 0.8 * ou));
          const sh = (0.38 + 0.85 * Math.max(0, ndl)) * stripe * (0.7 + 0.3 * nz);
          layer.segment(prev[0], prev[1], p[0], p[1], 1.3, 0.95, sh);
        }
        prev = p;
      }
    }
    layer.flush(col);
    // stray fibres splaying from the bundle
    const strays = 3 + rng.int(6);
    for (let f = 0; f < strays; f++) {
      const i = 1 + rng.int(nSteps - 1);
      const [a, b, na, nb] = at(i, rng.range(-0.5, 0.5) * bw);
      const dirA = na + rng.range(-0.8, 0.8);
      const dirB = side * nb + rng.range(-0.8, 0.8);
      const dn = Math.hypot(dirA, dirB) || 1;
      const len = rng.range(0.3, 1) * strayLen;
      let [x0, y0] = toPhoto(F, a, b);
      const curl = rng.range(-0.08, 0.08);
      let da = dirA / dn;
      let db = dirB / dn;
      let pa = a;
      let pb = b;
      for (let sArc = 0; sArc < len; sArc += 1.5) {
        const ca = Math.cos(curl * 1.5);
        const sa = Math.sin(curl * 1.5);
        [da, db] = [da * ca - db * sa, da * sa + db * ca];
        pa += da * 1.5;
        pb += db * 1.5;
        const [x1, y1] = toPhoto(F, pa, pb);
        layer.segment(x0, y0, x1, y1, 0.8, 0.7 * (1 - sArc / len), 1);
        x0 = x1;
        y0 = y1;
      }
      layer.flush(col);
    }
  }
}

// ---------------------------------------------------------------------------------------------

/** In-place horizontal [1 2 1]/4 blur of a linear RGB buffer (edges clamped). */
function blurRows121(buf: Float32Array, W: number, H: number): void {
  const row = new Float32Array(W * 3);
  for (let y = 0; y < H; y++) {
    const o = y * W * 3;
    row.set(buf.subarray(o, o + W * 3));
    for (let x = 0; x < W; x++) {
      const l = (x > 0 ? x - 1 : 0) * 3;
      const r = (x < W - 1 ? x + 1 : W - 1) * 3;
      const q = o + x * 3;
      buf[q] = 0.25 * (row[l] + row[r]) + 0.5 * row[x * 3];
      buf[q + 1] = 0.25 * (row[l + 1] + row[r + 1]) + 0.5 * row[x * 3 + 1];
      buf[q + 2] = 0.25 * (row[l + 2] + row[r + 2]) + 0.5 * row[x * 3 + 2];
    }
  }
}

/** jpeg-js returns a Node Buffer whenever `module` exists; give it a Uint8Array stand-in in a browser. */
function encodeJpegBytes(img: RgbaImage, quality: number): Uint8Array {
  const g = globalThis as { Buffer?: unknown };
  const shim = g.Buffer === undefined;
  if (shim) g.Buffer = { from: (x: ArrayLike<number>) => Uint8Array.from(x) };
  try {
    const out = encodeJpeg({ width: img.width, height: img.height, data: img.data }, quality);
    return new Uint8Array(out.data.buffer, out.data.byteOffset, out.data.byteLength);
  } finally {
    if (shim) delete g.Buffer;
  }
}

export function syntheticYarnPhoto(options: Partial<SyntheticYarnPhotoOptions> = {}): SyntheticYarnPhoto {
  const o: SyntheticYarnPhotoOptions = { ...SYNTHETIC_PHOTO_DEFAULTS, ...options };
  if (options.backgroundColor === undefined) o.backgroundColor = o.background === 'dark' ? DARK_BACKGROUND : LIGHT_BACKGROUND;
  validate(o);
  const W = o.width;
  const H = o.height;
  const D = o.coreDiameterPx;
  const R = D / 2;
  const P = o.twistPeriodPx;
  const th = (o.angleDeg * Math.PI) / 180;
  // axis u (counter-clockwise from +x on screen, y down), across n
  const F: Frame = { cx: W / 2, cy: H / 2, ux: Math.cos(th), uy: -Math.sin(th), nx: Math.sin(th), ny: Math.cos(th) };
  const cap = o.fuzzLength * D;
  const envelope = Math.max(cap, o.boucle > 0 ? LOOP_MAX_HEIGHT * D : 0);
  const halfLen = Math.min(Math.abs(F.ux) > 1e-12 ? W / 2 / Math.abs(F.ux) : Infinity, Math.abs(F.uy) > 1e-12 ? H / 2 / Math.abs(F.uy) : Infinity);
  const truth: SyntheticYarnPhotoTruth = {
    coreDiameterPx: D,
    periodPx: P,
    angleDeg: o.angleDeg,
    center: [W / 2, H / 2],
    fuzzLengthPx: envelope,
    yarnLengthPx: 2 * halfLen,
  };

  // key light in yarn-local (a, b, z)
  const Ly: Rgb = [LIGHT_PHOTO[0] * F.ux + LIGHT_PHOTO[1] * F.uy, LIGHT_PHOTO[0] * F.nx + LIGHT_PHOTO[1] * F.ny, LIGHT_PHOTO[2]];
  const tile = buildCoreTile(o, layerRng(o.seed, 1), Ly);

  // background grain
  const grng = layerRng(o.seed, 2);
  const dark = o.background === 'dark';
  // light: paper (cloudy blotches, fibre-scale grain); dark: cloth (fine weave + grain)
  const octaves = makeOctaves(grng, W, H, dark ? [[70, 0.35]] : [[110, 0.4]]);
  const grainN = Math.max(W, H) > 512 ? 512 : 256;
  const grainTile = makeGrainTile(
    grng,
    grainN,
    dark
      ? [
          [9, 0.25],
          [1.6, 0.4],
        ]
      : [
          [26, 0.3],
          [6.4, 0.25],
          [1.7, 0.35],
        ],
  );
  const grain = o.backgroundTexture * (dark ? 0.14 : 0.05);
  const weaveAmp = dark ? o.backgroundTexture * 0.12 : 0;
  const weavePitch = grng.range(5, 7.5);
  const weaveRot = grng.range(-0.2, 0.2);
  // cos(k·x + l·y) = cos(kx)cos(ly) − sin(kx)sin(ly): per-column and per-row tables
  const kw = (2 * Math.PI) / weavePitch;
  const k1x = kw * Math.cos(weaveRot);
  const k1y = kw * Math.sin(weaveRot);
  const k2x = -kw * Math.sin(weaveRot);
  const k2y = kw * Math.cos(weaveRot);
  const c1x = new Float32Array(W);
  const s1x = new Float32Array(W);
  const c2x = new Float32Array(W);
  const s2x = new Float32Array(W);
  for (let x = 0; x < W; x++) {
    c1x[x] = Math.cos(k1x * x);
    s1x[x] = Math.sin(k1x * x);
    c2x[x] = Math.cos(k2x * x);
    s2x[x] = Math.sin(k2x * x);
  }

  // contact shadow: soft, on the side away from the light, inside the fuzz envelope
  const shadowReach = Math.min(0.3 * D, cap);
  const shadowSide = Ly[1] > 0 ? -1 : 1;

  const bg = o.backgroundColor.map(srgbToLinear) as Rgb;

  // fibre haze: the unresolved mass of fine short fibres near the core of a fuzzy yarn, a
  // translucent yarn-coloured glow fading out to zero at the hair cap, patchy along the yarn
  const hazeAmt = cap >= 2 ? Math.min(0.2, 0.001 * o.fuzzDensity * o.fuzzLength) : 0;
  const yarnLin = o.yarnColor.map(srgbToLinear) as Rgb;
  const hazeCol = yarnLin.map((c) => Math.min(1, c * (dark ? 1.1 : 1))) as Rgb;
  const hazeCell = Math.max(8, 0.9 * D);
  const hazeA0 = -halfLen - 2 * hazeCell;
  const hazeN = Math.ceil((2 * halfLen + 4 * hazeCell) / hazeCell) + 2;
  const hazeTab = new Float32Array(hazeN * 2);
  if (hazeAmt > 0) {
    const hr = layerRng(o.seed, 7);
    for (let i = 0; i < hazeTab.length; i++) hazeTab[i] = hr.range(0.5, 1.3);
  }
  const buf = new Float32Array(W * H * 3);
  const { na, nb, rgb: trgb } = tile;
  const rowG = new Float32Array(W);
  const envelopeIn = R + Math.max(shadowReach, hazeAmt > 0 ? cap : 0);
  for (let y = 0; y < H; y++) {
    // background grain for this row, one tight loop per octave
    rowG.fill(0);
    for (const oc of octaves) {
      const v = (y + 0.5) / oc.cell;
      const iy = Math.floor(v);
      let ty = v - iy;
      ty = ty * ty * (3 - 2 * ty);
      const gr = oc.grid;
      const o0 = iy * oc.gw;
      const o1 = o0 + oc.gw;
      const ix = oc.ix;
      const tx = oc.tx;
      const amp = oc.amp * grain;
      for (let x = 0; x < W; x++) {
        const i = ix[x];
        const t = tx[x];
        const top = gr[o0 + i] + (gr[o0 + i + 1] - gr[o0 + i]) * t;
        const bot = gr[o1 + i] + (gr[o1 + i + 1] - gr[o1 + i]) * t;
        rowG[x] += amp * (top + (bot - top) * ty);
      }
    }
    const gt = (y % grainN) * grainN;
    const gm = grainN - 1;
    for (let x = 0; x < W; x++) rowG[x] += grain * grainTile[gt + (x & gm)];
    if (weaveAmp > 0) {
      const c1y = Math.cos(k1y * y);
      const s1y = Math.sin(k1y * y);
      const c2y = Math.cos(k2y * y);
      const s2y = Math.sin(k2y * y);
      for (let x = 0; x < W; x++) {
        const wv = (c1x[x] * c1y - s1x[x] * s1y) * (c2x[x] * c2y - s2x[x] * s2y);
        const g = rowG[x];
        rowG[x] = (1 + g) * (1 + weaveAmp * wv * (0.6 + (0.4 * g) / Math.max(grain, 1e-6))) - 1;
      }
    }
    const dy = y + 0.5 - F.cy;
    const dx0 = 0.5 - F.cx;
    let a = dx0 * F.ux + dy * F.uy;
    let b = dx0 * F.nx + dy * F.ny;
    let p3 = y * W * 3;
    for (let x = 0; x < W; x++, a += F.ux, b += F.nx, p3 += 3) {
      const ab = b < 0 ? -b : b;
      const m = 1 + rowG[x];
      if (ab >= envelopeIn + 0.5) {
        buf[p3] = bg[0] * m;
        buf[p3 + 1] = bg[1] * m;
        buf[p3 + 2] = bg[2] * m;
        continue;
      }
      const coreCov = ab < R + 0.5 ? Math.min(1, R + 0.5 - ab) : 0;
      let r = 0;
      let g = 0;
      let bl = 0;
      if (coreCov < 1) {
        let mm = m;
        if (shadowReach > 1 && ab < R + shadowReach) {
          const d = 1 - Math.max(0, ab - R) / shadowReach;
          const depth = (b > 0 ? 1 : -1) === shadowSide ? 0.16 : 0.05;
          mm *= 1 - depth * d * d;
        }
        r = bg[0] * mm;
        g = bg[1] * mm;
        bl = bg[2] * mm;
        if (hazeAmt > 0 && ab < R + cap) {
          const d = Math.max(0, ab - R) / cap;
          let u = (a - hazeA0) / hazeCell;
          u = u < 0 ? 0 : u > hazeN - 2 ? hazeN - 2 : u;
          const ui = Math.floor(u);
          const uf = u - ui;
          const o2 = ui * 2 + (b > 0 ? 1 : 0);
          const patch = hazeTab[o2] + (hazeTab[o2 + 2] - hazeTab[o2]) * uf;
          const e = 1 - d;
          const h = hazeAmt * patch * Math.exp(-d * 2.5) * e * e;
          r += (hazeCol[0] - r) * h;
          g += (hazeCol[1] - g) * h;
          bl += (hazeCol[2] - bl) * h;
        }
        const k = 1 - coreCov;
        r *= k;
        g *= k;
        bl *= k;
      }
      if (coreCov > 0) {
        // the core tile, sampled at a mod P: exact period P along the axis
        let aa = ((a - P * Math.floor(a / P)) / P) * na - 0.5;
        if (aa < 0) aa += na;
        let i0 = Math.floor(aa);
        const fa = aa - i0;
        if (i0 >= na) i0 -= na;
        const i1 = i0 + 1 === na ? 0 : i0 + 1;
        let tb = ((b + R) / D) * nb - 0.5;
        tb = tb < 0 ? 0 : tb > nb - 1 ? nb - 1 : tb;
        const j0 = Math.min(nb - 2, Math.floor(tb));
        const fb = tb - j0;
        const o00 = (j0 * na + i0) * 3;
        const o01 = (j0 * na + i1) * 3;
        const o10 = o00 + na * 3;
        const o11 = o01 + na * 3;
        const w00 = (1 - fa) * (1 - fb) * coreCov;
        const w01 = fa * (1 - fb) * coreCov;
        const w10 = (1 - fa) * fb * coreCov;
        const w11 = fa * fb * coreCov;
        r += trgb[o00] * w00 + trgb[o01] * w01 + trgb[o10] * w10 + trgb[o11] * w11;
        g += trgb[o00 + 1] * w00 + trgb[o01 + 1] * w01 + trgb[o10 + 1] * w10 + trgb[o11 + 1] * w11;
        bl += trgb[o00 + 2] * w00 + trgb[o01 + 2] * w01 + trgb[o10 + 2] * w10 + trgb[o11 + 2] * w11;
      }
      buf[p3] = r;
      buf[p3 + 1] = g;
      buf[p3 + 2] = bl;
    }
  }

  // strokes: roots over the visible axis plus a margin so hairs from outside can poke in
  if ((cap >= 2 && o.fuzzDensity > 0) || o.boucle > 0) {
    const layer = new StrokeLayer(W, H, buf);
    const margin = envelope + D;
    drawLoops(o, F, layer, layerRng(o.seed, 3), -halfLen - margin, halfLen + margin, LIGHT_PHOTO);
    drawHairs(o, F, layer, layerRng(o.seed, 4), -halfLen - margin, halfLen + margin);
  }

  // a touch of lens softness, as in any phone photo: separable [1 2 1]/4 blur (the vertical
  // half is folded into the pass below)
  blurRows121(buf, W, H);

  // uneven illumination (vignette + linear ramp), sRGB, sensor noise, clamp
  const lrng = layerRng(o.seed, 5);
  const lg = o.lightingGradient;
  const rampAng = lrng.range(0, 2 * Math.PI);
  const rampX = Math.cos(rampAng);
  const rampY = Math.sin(rampAng);
  const rmax = Math.hypot(W / 2, H / 2);
  const vigC = lrng.range(-0.15, 0.15);
  const vigX = W / 2 + vigC * W;
  const vigY = H / 2 + lrng.range(-0.15, 0.15) * H;
  const nrng = layerRng(o.seed, 6);
  const NT = 1 << 16;
  const ntab = new Float32Array(NT);
  for (let i = 0; i < NT; i++) ntab[i] = nrng.normal();
  // luminance-correlated noise, as after a phone's demosaic; per channel σ stays `noise`
  const sL = 0.8 * o.noise;
  const sC = 0.6 * o.noise;
  const out = new Uint8ClampedArray(W * H * 4);
  const colX = new Float32Array(W);
  const rampCol = new Float32Array(W);
  for (let x = 0; x < W; x++) {
    colX[x] = (x + 0.5 - vigX) / rmax;
    rampCol[x] = ((x + 0.5 - W / 2) / rmax) * rampX;
  }
  const vig = 0.42 * lg;
  const rampK = 0.28 * lg;
  for (let y = 0; y < H; y++) {
    const vy = (y + 0.5 - vigY) / rmax;
    const vy2 = vy * vy;
    const ry = ((y + 0.5 - H / 2) / rmax) * rampY;
    let p3 = y * W * 3;
    const up = y > 0 ? -W * 3 : 0;
    const dn = y < H - 1 ? W * 3 : 0;
    let p4 = y * W * 4;
    for (let x = 0; x < W; x++, p3 += 3, p4 += 4) {
      const vx = colX[x];
      const r2 = vx * vx + vy2;
      const light = (1 - vig * r2 * (0.6 + 0.4 * r2)) * (1 + rampK * (rampCol[x] + ry));
      // one draw per pixel: two 16-bit indices into a table of seeded normals
      const u = (nrng.next() * 4294967296) >>> 0;
      const il = u & 0xffff;
      const ic = u >>> 16;
      const nl = sL * ntab[il];
      const l4 = 0.25 * light;
      let v0 = (buf[p3 + up] + 2 * buf[p3] + buf[p3 + dn]) * l4;
      let v1 = (buf[p3 + up + 1] + 2 * buf[p3 + 1] + buf[p3 + dn + 1]) * l4;
      let v2 = (buf[p3 + up + 2] + 2 * buf[p3 + 2] + buf[p3 + dn + 2]) * l4;
      v0 = v0 < 0 ? 0 : v0 > 1 ? 1 : v0;
      v1 = v1 < 0 ? 0 : v1 > 1 ? 1 : v1;
      v2 = v2 < 0 ? 0 : v2 > 1 ? 1 : v2;
      out[p4] = LIN_TO_SRGB[(v0 * 4096 + 0.5) | 0] + nl + sC * ntab[ic];
      out[p4 + 1] = LIN_TO_SRGB[(v1 * 4096 + 0.5) | 0] + nl + sC * ntab[(ic + 21911) & 0xffff];
      out[p4 + 2] = LIN_TO_SRGB[(v2 * 4096 + 0.5) | 0] + nl + sC * ntab[(ic + 43853) & 0xffff];
      out[p4 + 3] = 255;
    }
  }
  let image: RgbaImage = { width: W, height: H, data: out };
  let jpeg: Uint8Array | null = null;
  if (o.jpegQuality !== null) {
    jpeg = encodeJpegBytes(image, Math.round(o.jpegQuality));
    const dec = decodeJpeg(jpeg, { useTArray: true, formatAsRGBA: true });
    image = { width: dec.width, height: dec.height, data: new Uint8ClampedArray(dec.data.buffer, dec.data.byteOffset, dec.data.byteLength) };
  }
  return { image, truth, jpeg };
}
