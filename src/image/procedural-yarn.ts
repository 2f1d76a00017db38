/**
 * The built-in yarn appearance: a procedurally drawn yarn tile standing in for the processed
 * photo of §3.1 of the fuzzy-yarn paper (Fig. 2c), so the app works before any upload.
 *
 * Tile layout (what yarn/ and render/ expect of every YarnAppearance): x runs along the yarn
 * and repeats seamlessly — the plies complete a whole number of turns per tile and every
 * stroke that crosses the x edge wraps round; y runs across, with the core centred in a band of
 * coreRatio·widthPx rows (Eq. 3–4: the opaque core share X/N) and the fuzz in the margins.
 *
 * The core is a cylinder of twisted plies seen from the side: for a pixel at height v = y/R
 * on the cylinder the surface angle is θ = asin v, and the helical ply coordinate
 * s = plies·(θ/2π − twist·x/L) picks the ply and the place across it, which gives the helical
 * ridges and grooves in albedo and height. Fibres on the core surface, stray hairs and loose
 * loops are anti-aliased polyline strokes composited "over" in premultiplied linear colour.
 */
import type { RgbaImage, YarnAppearance } from '../yarn/appearance';
import { createRng, type Rng } from './prng';
import {
  albedoImage,
  ambientOcclusionFromHeight,
  heightToNormalMap,
  metalnessMap,
  opacityImage,
  roughnessMap,
  grayImage,
  srgbToLinear,
} from './pbr-maps';

export interface ProceduralYarnOptions {
  seed: number;
  /** tile length along the yarn (x), px. */
  lengthPx: number;
  /** tile width across the yarn (y), px. */
  widthPx: number;
  /** share of widthPx taken by the opaque core band, centred. */
  coreRatio: number;
  plies: number;
  /** whole turns of the ply helix per tile length (an integer, so the tile repeats). */
  twistPerTile: number;
  /** hair count multiplier; 1 ≈ 36 hairs per side per core diameter of yarn length. */
  fuzzDensity: number;
  /** longest hair, as a multiple of the core diameter. */
  fuzzLength: number;
  /** mean colour, sRGB 0..1. */
  color: [number, number, number];
  /** 0..1: ply-to-ply, fibre-to-fibre and along-the-yarn colour variation (heather). */
  colorVariation: number;
}

/** A fuzzy mohair-like wool: thin plied core, long soft hairs. */
export const PROCEDURAL_YARN_DEFAULTS: ProceduralYarnOptions = {
  seed: 1,
  lengthPx: 512,
  widthPx: 256,
  coreRatio: 0.34,
  plies: 2,
  twistPerTile: 2,
  fuzzDensity: 1.2,
  fuzzLength: 0.95,
  color: [0.9, 0.86, 0.79],
  colorVariation: 0.1,
};

/** How far (× core radius) the ply crowns bulge past the core band at the silhouette. */
const PLY_BULGE = 0.08;

function fail(name: string, value: unknown, want: string): never {
  throw new Error(`Procedural yarn option ${name} is ${JSON.stringify(value)} but must be ${want}.`);
}

function validate(o: ProceduralYarnOptions): void {
  const int = (name: keyof ProceduralYarnOptions, lo: number, hi: number): void => {
    const v = o[name] as number;
    if (!Number.isInteger(v) || v < lo || v > hi) fail(name, v, `an integer from ${lo} to ${hi}`);
  };
  const num = (name: keyof ProceduralYarnOptions, lo: number, hi: number, open = false): void => {
    const v = o[name] as number;
    if (typeof v !== 'number' || !Number.isFinite(v) || v < lo || v > hi || (open && (v === lo || v === hi))) {
      fail(name, v, `a number ${open ? 'strictly ' : ''}between ${lo} and ${hi}`);
    }
  };
  if (!Number.isFinite(o.seed)) fail('seed', o.seed, 'a finite number');
  int('lengthPx', 16, 8192);
  int('widthPx', 16, 8192);
  num('coreRatio', 0, 1, true);
  int('plies', 1, 12);
  int('twistPerTile', 0, 64);
  num('fuzzDensity', 0, 20);
  num('fuzzLength', 0, 10);
  num('colorVariation', 0, 1);
  if (!Array.isArray(o.color) || o.color.length !== 3 || o.color.some((c) => !(c >= 0 && c <= 1))) {
    fail('color', o.color, 'three sRGB components between 0 and 1');
  }
}

/** Smooth value noise on a lattice that repeats every px × py cells (used with px = cells per tile). */
function periodicNoise(rng: Rng, px: number, py: number): (u: number, v: number) => number {
  const lat = new Float32Array(px * py);
  for (let i = 0; i < lat.length; i++) lat[i] = rng.next();
  return (u, v) => {
    const fu = Math.floor(u);
    const fv = Math.floor(v);
    let tu = u - fu;
    let tv = v - fv;
    tu = tu * tu * (3 - 2 * tu);
    tv = tv * tv * (3 - 2 * tv);
    const x0 = ((fu % px) + px) % px;
    const x1 = x0 + 1 === px ? 0 : x0 + 1;
    const y0 = (((fv % py) + py) % py) * px;
    const y1 = y0 + px === px * py ? 0 : y0 + px;
    const a = lat[y0 + x0] + (lat[y0 + x1] - lat[y0 + x0]) * tu;
    const b = lat[y1 + x0] + (lat[y1 + x1] - lat[y1 + x0]) * tu;
    return a + (b - a) * tv;
  };
}

/** Premultiplied accumulation buffers plus a per-stroke coverage stamp (so joints are not counted twice). */
interface Canvas {
  w: number;
  h: number;
  /** premultiplied linear RGB. */
  col: Float32Array;
  alpha: Float32Array;
  /** premultiplied height. */
  hgt: Float32Array;
  /** how much of the pixel is core rather than fuzz (for roughness). */
  coreW: Float32Array;
  rowFade: Float32Array;
  stamp: Int32Array;
  cov: Float32Array;
  touched: Int32Array;
  nTouched: number;
  strokeId: number;
}

function createCanvas(w: number, h: number): Canvas {
  const n = w * h;
  const rowFade = new Float32Array(h);
  // hairs thin out toward the tile's long edges instead of being cut off there (first and
  // last rows stay empty, so the ribbon's edges never show a hard cut)
  const margin = Math.max(2, 0.07 * h);
  for (let y = 0; y < h; y++) {
    const t = Math.min(1, Math.min(y, h - 1 - y) / margin);
    rowFade[y] = t * t * (3 - 2 * t);
  }
  return {
    w,
    h,
    col: new Float32Array(n * 3),
    alpha: new Float32Array(n),
    hgt: new Float32Array(n),
    coreW: new Float32Array(n),
    rowFade,
    stamp: new Int32Array(n).fill(-1),
    cov: new Float32Array(n),
    touched: new Int32Array(4096),
    nTouched: 0,
    strokeId: 0,
  };
}

/**
 * Draws one fibre: an anti-aliased polyline (x,y pairs, x unwrapped — pixels wrap along x)
 * of the given width, opacity tapering toward the tip, composited over what is there.
 */
function drawStroke(
  cv: Canvas,
  pts: Float64Array,
  count: number,
  width: number,
  alpha: number,
  rgb: [number, number, number],
  hairHeight: number,
): void {
  const { w, h, stamp, cov } = cv;
  const id = cv.strokeId++;
  cv.nTouched = 0;
  const core = Math.min(width, 1);
  const half = Math.max(width, 1) / 2 + 0.5; // coverage reaches 0 at this distance
  const half2 = half * half;
  for (let k = 0; k + 1 < count; k++) {
    const ax = pts[2 * k];
    const ay = pts[2 * k + 1];
    const bx = pts[2 * k + 2];
    const by = pts[2 * k + 3];
    const t = (k + 0.5) / (count - 1);
    const a = alpha * core * (1 - 0.85 * t * t * t); // hairs taper to fine tips
    const ex = bx - ax;
    const ey = by - ay;
    const inv = 1 / (ex * ex + ey * ey || 1e-9);
    const x0 = Math.floor(Math.min(ax, bx) - half);
    const x1 = Math.ceil(Math.max(ax, bx) + half);
    const y0 = Math.max(0, Math.floor(Math.min(ay, by) - half));
    const y1 = Math.min(h - 1, Math.ceil(Math.max(ay, by) + half));
    // pixels wrap along x: shift the run into [0, w) once, wrap again only if it straddles the edge
    const shift = x0 >= 0 ? 0 : Math.ceil(-x0 / w) * w;
    for (let py = y0; py <= y1; py++) {
      const cy = py + 0.5;
      const row = py * w;
      const qy = cy - ay;
      for (let px = x0; px <= x1; px++) {
        const qx = px + 0.5 - ax;
        let u = (qx * ex + qy * ey) * inv;
        u = u < 0 ? 0 : u > 1 ? 1 : u;
        const dx = qx - u * ex;
        const dy = qy - u * ey;
        const d2 = dx * dx + dy * dy;
        if (d2 >= half2) continue;
        const c = a * Math.min(1, half - Math.sqrt(d2));
        let xi = px + shift;
        if (xi >= w) xi %= w;
        const idx = row + xi;
        if (stamp[idx] !== id) {
          stamp[idx] = id;
          cov[idx] = c;
          if (cv.nTouched === cv.touched.length) {
            const grown = new Int32Array(cv.touched.length * 2);
            grown.set(cv.touched);
            cv.touched = grown;
          }
          cv.touched[cv.nTouched++] = idx;
        } else if (c > cov[idx]) {
          cov[idx] = c;
        }
      }
    }
  }
  const { col, alpha: A, hgt, coreW, rowFade, touched } = cv;
  for (let i = 0; i < cv.nTouched; i++) {
    const idx = touched[i];
    const c = cov[idx] * rowFade[(idx / w) | 0];
    if (c <= 0) continue;
    const k = 1 - c;
    col[idx * 3] = col[idx * 3] * k + rgb[0] * c;
    col[idx * 3 + 1] = col[idx * 3 + 1] * k + rgb[1] * c;
    col[idx * 3 + 2] = col[idx * 3 + 2] * k + rgb[2] * c;
    A[idx] = A[idx] * k + c;
    // a fibre lying on the core sits just above it; a free hair floats at hairHeight
    const top = Math.max(hairHeight, hgt[idx] + 0.012);
    hgt[idx] = hgt[idx] * k + Math.min(1, top) * c;
    coreW[idx] *= k;
  }
}

/** How a hair curves: constant bend (rad/px), a gentle wave (mohair crimp) and random wiggle. */
interface HairShape {
  bend: number;
  waveAmp: number;
  waveLen: number;
  wavePhase: number;
  wiggle: number;
}

/** Traces a hair as a curved random walk from (x0, y0) along `heading`; returns the point count. */
function traceHair(rng: Rng, out: Float64Array, x0: number, y0: number, heading: number, length: number, shape: HairShape): number {
  const step = 1.5;
  const n = Math.min(out.length / 2 - 1, Math.max(2, Math.ceil(length / step)));
  const ds = length / n;
  const k = (2 * Math.PI) / shape.waveLen;
  let x = x0;
  let y = y0;
  let a = heading;
  out[0] = x;
  out[1] = y;
  for (let i = 1; i <= n; i++) {
    a += (shape.bend + shape.waveAmp * Math.sin(k * i * ds + shape.wavePhase)) * ds + shape.wiggle * Math.sqrt(ds) * rng.normal();
    x += Math.cos(a) * ds;
    y += Math.sin(a) * ds;
    out[2 * i] = x;
    out[2 * i + 1] = y;
  }
  return n + 1;
}

function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/** Renders the tile into premultiplied buffers. */
function renderYarn(o: ProceduralYarnOptions): Canvas {
  const W = o.lengthPx;
  const H = o.widthPx;
  const rng = createRng(o.seed);
  const cv = createCanvas(W, H);
  const R = (o.coreRatio * H) / 2;
  const D = 2 * R;
  const yc = H / 2;
  const p = o.plies;
  const T = o.twistPerTile;
  const cv2 = o.colorVariation;
  const base = o.color.map(srgbToLinear) as [number, number, number];

  // heather: every ply a slightly different tone (and a touch of hue)
  const plyTone: [number, number, number][] = [];
  for (let i = 0; i < p; i++) {
    const t = 1 + cv2 * rng.range(-0.7, 0.7);
    plyTone.push([0, 1, 2].map((c) => base[c] * t * (1 + cv2 * 0.25 * rng.normal())) as [number, number, number]);
  }
  const phase = rng.next();
  const nStreakX = Math.max(1, Math.round(W / 30));
  const fine = periodicNoise(rng, nStreakX, Math.ceil((Math.PI * R) / 1.8) + 8);
  const nCoarseX = Math.max(1, Math.round(W / 80));
  const coarse = periodicNoise(rng, nCoarseX, Math.ceil((Math.PI * R) / 6) + 8);
  const nToneX = Math.max(1, Math.round(W / 128));
  const tone = periodicNoise(rng, nToneX, p + 1);
  const nWarpX = Math.max(1, Math.round(W / 48));
  const warp = periodicNoise(rng, nWarpX, 2);
  const nEdgeX = Math.max(1, Math.round(W / 10));
  const edgeNoise = periodicNoise(rng, nEdgeX, 2);

  /** helical ply coordinate at surface angle θ and column centre x: integer part = ply, fraction = place across it */
  const plyCoord = (theta: number, x: number): number => p * (theta / (2 * Math.PI) - (T * x) / W) + phase * p;
  /** rounded ply profile, 1 on the crown, 0 in the groove */
  const ridgeOf = (s: number): number => Math.sin(Math.PI * (s - Math.floor(s)));
  const plyOf = (s: number): number => ((Math.floor(s) % p) + p) % p;

  // silhouette: a ply crown at the edge bulges a little past the core band, a groove does not;
  // the core band itself (|y − yc| ≤ R) is always fully opaque (Eq. 3's X)
  const edgeTop = new Float32Array(W);
  const edgeBot = new Float32Array(W);
  for (let x = 0; x < W; x++) {
    const u = ((x + 0.5) / W) * nEdgeX;
    edgeTop[x] = R * (1 + PLY_BULGE * (0.75 * ridgeOf(plyCoord(-Math.PI / 2, x + 0.5)) + 0.25 * edgeNoise(u, 0)));
    edgeBot[x] = R * (1 + PLY_BULGE * (0.75 * ridgeOf(plyCoord(Math.PI / 2, x + 0.5)) + 0.25 * edgeNoise(u, 1)));
  }

  // --- core ---
  const { col, alpha, hgt, coreW } = cv;
  const warpX = new Float32Array(W);
  const toneX: Float32Array[] = [];
  for (let i = 0; i < p; i++) toneX.push(new Float32Array(W));
  for (let x = 0; x < W; x++) {
    const xn = (x + 0.5) / W;
    warpX[x] = 2 * warp(xn * nWarpX, 0.5);
    for (let i = 0; i < p; i++) toneX[i][x] = 1 + cv2 * (tone(xn * nToneX, i + 0.5) - 0.5);
  }
  const reach = R * (1 + PLY_BULGE) + 1;
  for (let y = Math.max(0, Math.floor(yc - reach)); y < Math.min(H, Math.ceil(yc + reach)); y++) {
    const dy = y + 0.5 - yc;
    const ad = Math.abs(dy);
    const edgeRow = dy < 0 ? edgeTop : edgeBot;
    for (let x = 0; x < W; x++) {
      const e = edgeRow[x];
      const c = clamp01(e - ad + 0.5); // area coverage of the pixel's rows
      if (c <= 0) continue;
      // the cylinder's local radius is the silhouette here, so shading runs smoothly into the bumps
      const v = Math.max(-1, Math.min(1, dy / e));
      const theta = Math.asin(v);
      const cosT = Math.sqrt(1 - v * v);
      const sqrtCos = Math.sqrt(cosT);
      const facing = 0.45 + 0.55 * sqrtCos;
      const arc = (theta + Math.PI / 2) * R; // px along the surface, across the yarn
      const xc = x + 0.5;
      const s = plyCoord(theta, xc);
      const ply = plyOf(s);
      const u = s - Math.floor(s);
      const ridge = Math.sin(Math.PI * u);
      // fibres on the surface of a balanced plied yarn lie roughly along the yarn axis: streaks long in x
      const across = arc / 1.8 + ply * 5.3 + warpX[x];
      const f1 = fine((xc / W) * nStreakX, across);
      const f2 = coarse((xc / W) * nCoarseX, arc / 6 + ply * 3.1);
      const streak = 0.85 + 0.3 * f1 * (0.5 + f2);
      const tv = toneX[ply][x];
      // baked soft light as in a photo: each ply a lit tube (one flank a little brighter),
      // darker toward the silhouette, narrow dark grooves between plies
      const tube = (0.3 + 0.7 * Math.sqrt(ridge)) * (1 + 0.14 * (1 - 2 * u));
      const shade = facing * tube * streak * tv;
      const tc = plyTone[ply];
      const i = y * W + x;
      col[i * 3] = tc[0] * shade * c;
      col[i * 3 + 1] = tc[1] * shade * c;
      col[i * 3 + 2] = tc[2] * shade * c;
      alpha[i] = c;
      const hc = 0.1 + 0.66 * (0.6 * cosT + 0.4 * sqrtCos) + 0.2 * ridge * sqrtCos + 0.01 * (f1 - 0.5);
      hgt[i] = Math.min(1, hc) * c;
      coreW[i] = c;
    }
  }

  const pts = new Float64Array(2 * 1024);
  const deg = Math.PI / 180;
  const helixAngle = Math.atan((2 * Math.PI * R * T) / W); // ply slope at the yarn's centre line
  const fibreColor = (ply: number, f: number): [number, number, number] => {
    const t = plyTone[ply];
    const j = cv2 * 0.3;
    return [
      Math.min(1, t[0] * f * (1 + j * rng.normal())),
      Math.min(1, t[1] * f * (1 + j * rng.normal())),
      Math.min(1, t[2] * f * (1 + j * rng.normal())),
    ];
  };
  const shapeFor = (L: number, bendRad: number, waveRad: number, wiggle: number): HairShape => {
    const waveLen = L * rng.range(0.35, 0.9) + 4;
    return {
      bend: (bendRad * rng.normal()) / L,
      waveAmp: ((waveRad * rng.next() * 2 * Math.PI) / waveLen) * (rng.next() < 0.5 ? 1 : -1),
      waveLen,
      wavePhase: rng.range(0, 2 * Math.PI),
      wiggle,
    };
  };

  // --- fibres lying on the core surface (break up the smooth ply shading) ---
  const nSurface = Math.round(((W * D) / 60) * (0.7 + 0.3 * Math.min(2, o.fuzzDensity)));
  for (let k = 0; k < nSurface; k++) {
    const x0 = rng.range(0, W);
    const v0 = rng.range(-0.95, 0.95);
    const ply = plyOf(plyCoord(Math.asin(v0), x0));
    const dir = rng.next() < 0.5 ? 0 : Math.PI;
    const heading = dir + 0.3 * helixAngle * (dir === 0 ? -1 : 1) + 0.22 * rng.normal();
    const L = D * rng.range(0.1, 0.5);
    const n = traceHair(rng, pts, x0, yc + v0 * R, heading, L, shapeFor(L, 0.3, 0.1, 0.015));
    drawStroke(cv, pts, n, rng.range(0.35, 0.8), rng.range(0.15, 0.5), fibreColor(ply, rng.range(0.7, 1.4)), 0.2);
  }

  const Lmax = o.fuzzLength * D;
  if (Lmax >= 1) {
    /** a hair rooted just inside the silhouette on one side, heading out at `beta` to the axis */
    const edgeHair = (side: number, L: number, beta: number, width: number, a: number, bright: number, shape: HairShape): void => {
      const edgeRow = side < 0 ? edgeTop : edgeBot;
      const x0 = rng.range(0, W);
      const root = edgeRow[Math.min(W - 1, Math.floor(x0))] - rng.range(0, 0.18) * R; // root hidden in the core
      const ply = plyOf(plyCoord((side * Math.PI) / 2, x0));
      // the twist drags hairs one way along the yarn more often than the other
      const heading = rng.next() < 0.62 ? side * beta : Math.PI - side * beta;
      const n = traceHair(rng, pts, x0, yc + side * root, heading, L, shape);
      drawStroke(cv, pts, n, width, a, fibreColor(ply, bright), rng.range(0.14, 0.32));
    };
    for (let side = -1; side <= 1; side += 2) {
      // --- halo: many short fine fibre ends that soften the silhouette ---
      const nHalo = Math.round(o.fuzzDensity * 60 * (W / D));
      for (let k = 0; k < nHalo; k++) {
        const L = Math.min(Lmax, 0.22 * D) * rng.range(0.15, 1);
        const beta = (2 + 12 * Math.abs(rng.normal())) * deg;
        edgeHair(side, L, beta, rng.range(0.3, 0.6), rng.range(0.25, 0.6), rng.range(0.9, 1.3), shapeFor(L, 0.3, 0.08, 0.03));
      }
      // --- stray hairs: random length up to fuzzLength·D, mostly at shallow angles ---
      const nHairs = Math.round(o.fuzzDensity * 64 * (W / D));
      for (let k = 0; k < nHairs; k++) {
        const L = Lmax * (0.08 + 0.92 * Math.pow(rng.next(), 1.4));
        const beta = rng.next() < 0.88 ? (3 + 14 * Math.abs(rng.normal())) * deg : rng.range(25, 75) * deg;
        const thin = rng.next();
        edgeHair(side, L, beta, 0.3 + 0.5 * thin, rng.range(0.3, 0.8), rng.range(1.05, 1.6), shapeFor(L, 0.5, 0.2, 0.025));
      }
      // --- loose loops: a fibre that leaves the core and comes back in ---
      const edgeRow = side < 0 ? edgeTop : edgeBot;
      const nLoops = Math.round(nHairs * 0.05);
      for (let k = 0; k < nLoops; k++) {
        const x0 = rng.range(0, W);
        const hL = Lmax * rng.range(0.1, 0.45);
        const span = hL * rng.range(0.8, 2.6);
        const dir = rng.next() < 0.5 ? 1 : -1;
        const skew = rng.range(-0.4, 0.4) * span;
        const n = Math.min(pts.length / 2, Math.max(8, Math.ceil((span + 2 * hL) / 1.5)));
        const root = edgeRow[Math.min(W - 1, Math.floor(x0))] - rng.range(0.05, 0.2) * R;
        for (let j = 0; j < n; j++) {
          const t = j / (n - 1);
          const lift = Math.pow(Math.sin(Math.PI * t), 0.8);
          pts[2 * j] = x0 + dir * span * t + skew * lift * (1 - t) + 0.4 * rng.normal();
          pts[2 * j + 1] = yc + side * (root + hL * lift);
        }
        const ply = plyOf(plyCoord((side * Math.PI) / 2, x0));
        drawStroke(cv, pts, n, rng.range(0.4, 0.8), rng.range(0.45, 0.8), fibreColor(ply, rng.range(0.95, 1.3)), 0.25);
      }
    }
    // --- veil: long hairs rooted on the core's face, lying across it (mohair hides its core) ---
    const nVeil = Math.round(o.fuzzDensity * Math.min(1, o.fuzzLength) * 48 * (W / D));
    for (let k = 0; k < nVeil; k++) {
      const x0 = rng.range(0, W);
      const v0 = rng.range(-0.9, 0.9);
      const ply = plyOf(plyCoord(Math.asin(v0), x0));
      const heading = (rng.next() < 0.5 ? 0 : Math.PI) + 22 * deg * rng.normal();
      const L = Lmax * rng.range(0.25, 1);
      const n = traceHair(rng, pts, x0, yc + v0 * R, heading, L, shapeFor(L, 0.8, 0.35, 0.035));
      drawStroke(cv, pts, n, rng.range(0.3, 0.65), rng.range(0.2, 0.55), fibreColor(ply, rng.range(1, 1.45)), 0.25);
    }
  }
  return cv;
}

function hashOptions(o: ProceduralYarnOptions): string {
  const s = JSON.stringify(o);
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193) >>> 0;
  return h.toString(16).padStart(8, '0');
}

/** Builds the full PBR map set (§5.1) of a procedural yarn. Deterministic for given options. */
export function createProceduralYarn(options: Partial<ProceduralYarnOptions> = {}, id?: string, label?: string): YarnAppearance {
  const o: ProceduralYarnOptions = { ...PROCEDURAL_YARN_DEFAULTS, ...options };
  validate(o);
  const cv = renderYarn(o);
  const W = o.lengthPx;
  const H = o.widthPx;
  const n = W * H;
  const { col, alpha, hgt, coreW } = cv;
  // mean linear colour of the yarn, opacity-weighted
  let sr = 0;
  let sg = 0;
  let sb = 0;
  let sa = 0;
  for (let i = 0; i < n; i++) {
    sr += col[i * 3];
    sg += col[i * 3 + 1];
    sb += col[i * 3 + 2];
    sa += alpha[i];
  }
  const meanColor: [number, number, number] = sa > 0 ? [sr / sa, sg / sa, sb / sa] : [0, 0, 0];
  // un-premultiply; pixels that will read as transparent take the mean colour
  const rgb = new Float32Array(n * 3);
  const opacity = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const a = alpha[i];
    opacity[i] = a;
    if (a * 255 < 0.5) {
      opacity[i] = 0;
      continue;
    }
    rgb[i * 3] = col[i * 3] / a;
    rgb[i * 3 + 1] = col[i * 3 + 1] / a;
    rgb[i * 3 + 2] = col[i * 3 + 2] / a;
  }
  const R = (o.coreRatio * H) / 2;
  const maps = {
    albedo: albedoImage(rgb, W, H, opacity, meanColor),
    opacity: opacityImage(opacity, W, H),
    roughness: roughnessMap(opacity, coreW, W, H, hgt),
    metalness: metalnessMap(W, H, 0),
    height: grayImage(hgt, W, H),
    // strength ∝ core radius: the cylinder's relief (≈0.5 of the height range over R px) tilts ~45° near the edge
    normal: heightToNormalMap(hgt, W, H, Math.max(2, 0.9 * R), true, false),
    ao: ambientOcclusionFromHeight(hgt, W, H, { wrapX: true, wrapY: false }),
  } satisfies Record<string, RgbaImage>;
  return {
    id: id ?? `procedural:${hashOptions(o)}`,
    label: label ?? 'Procedural yarn',
    maps,
    coreRatio: o.coreRatio,
    aspect: W / H,
    meanColor,
  };
}

/** Named built-in yarns, selectable in specs as appearance ids. */
export const BUILTIN_YARNS: Record<string, Partial<ProceduralYarnOptions> & { label: string }> = {
  'builtin:fuzzy': {
    label: 'Fuzzy mohair, off-white',
    seed: 11,
  },
  'builtin:smooth': {
    label: 'Smooth cotton, light blue',
    seed: 23,
    lengthPx: 1024,
    widthPx: 256,
    coreRatio: 0.72,
    plies: 4,
    twistPerTile: 1,
    fuzzDensity: 0.6,
    fuzzLength: 0.12,
    color: [0.5, 0.62, 0.78],
    colorVariation: 0.05,
  },
  'builtin:red': {
    label: 'Red wool',
    seed: 37,
    coreRatio: 0.5,
    plies: 3,
    twistPerTile: 1,
    fuzzDensity: 1.4,
    fuzzLength: 0.55,
    color: [0.7, 0.09, 0.11],
    colorVariation: 0.12,
  },
};

const cache = new Map<string, YarnAppearance>();

export function isBuiltinAppearance(id: string): boolean {
  return Object.prototype.hasOwnProperty.call(BUILTIN_YARNS, id);
}

/** The appearance of a built-in yarn, generated once per id and cached. */
export function builtinAppearance(id: string): YarnAppearance {
  const hit = cache.get(id);
  if (hit) return hit;
  if (!isBuiltinAppearance(id)) {
    throw new Error(`Unknown built-in yarn appearance "${id}" (known: ${Object.keys(BUILTIN_YARNS).join(', ')}).`);
  }
  const { label, ...options } = BUILTIN_YARNS[id];
  const appearance = createProceduralYarn(options, id, label);
  cache.set(id, appearance);
  return appearance;
}
