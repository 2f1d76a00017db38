/**
 * One tile of the procedural yarn being drawn (procedural-yarn.ts): the core of twisted plies,
 * the fibres on its surface, and the stray hairs and loose loops of the fuzz, as anti-aliased
 * strokes composited "over" in premultiplied linear colour.
 */
import type { Rng } from './prng';
import type { ProceduralYarnOptions } from './procedural-yarn-options';
import { CoreShader, clamp01 } from './yarn-tile-core';
import { PeriodicNoise } from './periodic-noise';
import { srgbToLinear } from './pbr-maps';

/** How far (× core radius) the ply crowns bulge past the core band at the silhouette. */
const PLY_BULGE = 0.08;

export type Rgb = [number, number, number];

/** How a hair curves: constant bend (rad/px), a gentle wave (crimp) and random wiggle. */
interface HairShape {
  bend: number;
  waveAmp: number;
  waveLen: number;
  wavePhase: number;
  wiggle: number;
}


/** Rounded ply profile at helical coordinate s: 1 on the crown, 0 in the groove. */
function ridgeOf(s: number): number {
  return Math.sin(Math.PI * (s - Math.floor(s)));
}

/**
 * One tile being drawn: premultiplied accumulation buffers (linear colour, opacity, height,
 * core share) and the yarn's geometry. Strokes are anti-aliased polylines composited "over";
 * a per-stroke coverage stamp keeps a stroke's own joints from being counted twice.
 */
export class YarnTile {
  readonly W: number;
  readonly H: number;
  readonly R: number;
  readonly yc: number;
  readonly col: Float32Array;
  readonly alpha: Float32Array;
  readonly hgt: Float32Array;
  readonly coreW: Float32Array;
  /** silhouette half-height above / below the centre line per column, ≥ R */
  readonly edgeTop: Float32Array;
  readonly edgeBot: Float32Array;
  private readonly rowFade: Float32Array;
  private readonly stamp: Int32Array;
  private readonly cov: Float32Array;
  private touched = new Int32Array(4096);
  private nTouched = 0;
  private strokeId = 0;
  readonly pts = new Float64Array(2 * 1024);
  readonly plyTone: Rgb[] = [];
  readonly phase: number;

  constructor(
    readonly o: ProceduralYarnOptions,
    readonly rng: Rng,
  ) {
    const W = (this.W = o.lengthPx);
    const H = (this.H = o.widthPx);
    this.R = (o.coreRatio * H) / 2;
    this.yc = H / 2;
    const n = W * H;
    this.col = new Float32Array(n * 3);
    this.alpha = new Float32Array(n);
    this.hgt = new Float32Array(n);
    this.coreW = new Float32Array(n);
    this.stamp = new Int32Array(n).fill(-1);
    this.cov = new Float32Array(n);
    // hairs thin out toward the tile's long edges instead of being cut off there (first and
    // last rows stay empty, so the ribbon's edges never show a hard cut)
    this.rowFade = new Float32Array(H);
    const margin = Math.max(2, 0.07 * H);
    for (let y = 0; y < H; y++) {
      const t = Math.min(1, Math.min(y, H - 1 - y) / margin);
      this.rowFade[y] = t * t * (3 - 2 * t);
    }
    // heather: every ply a slightly different tone (and a touch of hue)
    const base = o.color.map(srgbToLinear);
    const cv = o.colorVariation;
    for (let i = 0; i < o.plies; i++) {
      const t = 1 + cv * rng.range(-0.7, 0.7);
      this.plyTone.push([0, 1, 2].map((c) => base[c] * t * (1 + cv * 0.12 * rng.normal())) as Rgb);
    }
    this.phase = rng.next();
    // silhouette: a ply crown at the edge bulges a little past the core band, a groove does
    // not; the core band itself (|y − yc| ≤ R) is always fully opaque (Eq. 3's X)
    const nEdgeX = Math.max(1, Math.round(W / 10));
    const edgeNoise = new PeriodicNoise(rng, nEdgeX, 2);
    this.edgeTop = new Float32Array(W);
    this.edgeBot = new Float32Array(W);
    for (let x = 0; x < W; x++) {
      const u = ((x + 0.5) / W) * nEdgeX;
      this.edgeTop[x] = this.R * (1 + PLY_BULGE * (0.75 * ridgeOf(this.plyCoord(-Math.PI / 2, x + 0.5)) + 0.25 * edgeNoise.at(u, 0)));
      this.edgeBot[x] = this.R * (1 + PLY_BULGE * (0.75 * ridgeOf(this.plyCoord(Math.PI / 2, x + 0.5)) + 0.25 * edgeNoise.at(u, 1)));
    }
  }

  /** helical ply coordinate at surface angle θ and column x: integer part = ply, fraction = place across it */
  plyCoord(theta: number, x: number): number {
    const p = this.o.plies;
    return p * (theta / (2 * Math.PI) - (this.o.twistPerTile * x) / this.W) + this.phase * p;
  }

  plyOf(s: number): number {
    const p = this.o.plies;
    return ((Math.floor(s) % p) + p) % p;
  }

  /** The plied core: a cylinder whose local radius is the silhouette, plies as helical tubes. */
  drawCore(): void {
    const shader = new CoreShader(this);
    const reach = this.R * (1 + PLY_BULGE) + 1;
    const y1 = Math.min(this.H, Math.ceil(this.yc + reach));
    // one call per row keeps the hot loop small, so it is optimised early
    for (let y = Math.max(0, Math.floor(this.yc - reach)); y < y1; y++) shader.row(y);
  }

  /** A fibre colour near ply `ply`'s tone, brightness factor f (loose fibres catch more light). */
  fibreColor(ply: number, f: number): Rgb {
    const t = this.plyTone[ply];
    const j = this.o.colorVariation * 0.3;
    const rng = this.rng;
    return [
      Math.min(1, t[0] * f * (1 + j * rng.normal())),
      Math.min(1, t[1] * f * (1 + j * rng.normal())),
      Math.min(1, t[2] * f * (1 + j * rng.normal())),
    ];
  }

  shape(L: number, bendRad: number, waveRad: number, wiggle: number): HairShape {
    const rng = this.rng;
    const waveLen = L * rng.range(0.35, 0.9) + 4;
    return {
      bend: (bendRad * rng.normal()) / L,
      waveAmp: ((waveRad * rng.next() * 2 * Math.PI) / waveLen) * (rng.next() < 0.5 ? 1 : -1),
      waveLen,
      wavePhase: rng.range(0, 2 * Math.PI),
      wiggle,
    };
  }

  /** Traces a hair into `pts` as a curved random walk from (x0, y0) along `heading`; returns the point count. */
  trace(x0: number, y0: number, heading: number, length: number, shape: HairShape): number {
    const out = this.pts;
    const rng = this.rng;
    const n = Math.min(out.length / 2 - 1, Math.max(2, Math.ceil(length / 1.5)));
    const ds = length / n;
    const sq = Math.sqrt(ds);
    const k = (2 * Math.PI) / shape.waveLen;
    let x = x0;
    let y = y0;
    let a = heading;
    out[0] = x;
    out[1] = y;
    for (let i = 1; i <= n; i++) {
      a += (shape.bend + shape.waveAmp * Math.sin(k * i * ds + shape.wavePhase)) * ds + shape.wiggle * sq * rng.normal();
      x += Math.cos(a) * ds;
      y += Math.sin(a) * ds;
      out[2 * i] = x;
      out[2 * i + 1] = y;
    }
    return n + 1;
  }

  /**
   * Draws the first `count` points of `pts` as one fibre (x unwrapped — pixels wrap along x):
   * width in px, opacity tapering toward the tip, composited over what is there.
   */
  stroke(count: number, width: number, alpha: number, rgb: Rgb, hairHeight: number): void {
    const pts = this.pts;
    const id = this.strokeId++;
    this.nTouched = 0;
    const core = Math.min(width, 1);
    const half = Math.max(width, 1) / 2 + 0.5; // coverage reaches 0 at this distance
    for (let k = 0; k + 1 < count; k++) {
      const t = (k + 0.5) / (count - 1);
      const a = alpha * core * (1 - 0.85 * t * t * t); // hairs taper to fine tips
      const ax = pts[2 * k];
      const ay = pts[2 * k + 1];
      this.segment(ax, ay, pts[2 * k + 2] - ax, pts[2 * k + 3] - ay, a, half, id);
    }
    this.composite(rgb, hairHeight);
  }

  /**
   * Records the coverage a·(anti-aliased capsule of radius half) of one segment, max per pixel
   * within a stroke. Walks the segment's major axis and visits only the pixels of the band
   * around it along the minor axis (hairs are thin, a bounding box would be mostly empty).
   */
  private segment(ax: number, ay: number, ex: number, ey: number, a: number, half: number, id: number): void {
    const shallow = Math.abs(ex) >= Math.abs(ey);
    const inv = 1 / (ex * ex + ey * ey || 1e-9);
    if (shallow) {
      const slope = ex !== 0 ? ey / ex : 0;
      const band = half * Math.sqrt(1 + slope * slope); // vertical half-thickness
      const x0 = Math.floor(Math.min(ax, ax + ex) - half);
      const x1 = Math.ceil(Math.max(ax, ax + ex) + half);
      for (let px = x0; px <= x1; px++) {
        const t = ex !== 0 ? clamp01((px + 0.5 - ax) / ex) : 0;
        const yl = ay + t * ey;
        const y0 = Math.max(0, Math.ceil(yl - band - 0.5));
        const y1 = Math.min(this.H - 1, Math.floor(yl + band - 0.5));
        for (let py = y0; py <= y1; py++) this.cover(px, py, ax, ay, ex, ey, inv, a, half, id);
      }
    } else {
      const slope = ex / ey;
      const band = half * Math.sqrt(1 + slope * slope); // horizontal half-thickness
      const y0 = Math.max(0, Math.floor(Math.min(ay, ay + ey) - half));
      const y1 = Math.min(this.H - 1, Math.ceil(Math.max(ay, ay + ey) + half));
      for (let py = y0; py <= y1; py++) {
        const xl = ax + clamp01((py + 0.5 - ay) / ey) * ex;
        const x0 = Math.ceil(xl - band - 0.5);
        const x1 = Math.floor(xl + band - 0.5);
        for (let px = x0; px <= x1; px++) this.cover(px, py, ax, ay, ex, ey, inv, a, half, id);
      }
    }
  }

  /** Coverage of pixel (px, py) — px unwrapped — by the capsule; keeps the stroke's maximum. */
  private cover(px: number, py: number, ax: number, ay: number, ex: number, ey: number, inv: number, a: number, half: number, id: number): void {
    const qx = px + 0.5 - ax;
    const qy = py + 0.5 - ay;
    let u = (qx * ex + qy * ey) * inv;
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    const dx = qx - u * ex;
    const dy = qy - u * ey;
    const d2 = dx * dx + dy * dy;
    if (d2 >= half * half) return;
    const c = a * Math.min(1, half - Math.sqrt(d2));
    const w = this.W;
    let xi = px % w;
    if (xi < 0) xi += w;
    const idx = py * w + xi;
    const cov = this.cov;
    if (this.stamp[idx] !== id) {
      this.stamp[idx] = id;
      cov[idx] = c;
      if (this.nTouched === this.touched.length) {
        const grown = new Int32Array(this.touched.length * 2);
        grown.set(this.touched);
        this.touched = grown;
      }
      this.touched[this.nTouched++] = idx;
    } else if (c > cov[idx]) {
      cov[idx] = c;
    }
  }

  /** Composites the recorded stroke coverage "over" the buffers. */
  private composite(rgb: Rgb, hairHeight: number): void {
    const { W: w, cov, col, alpha: A, hgt, coreW, rowFade, touched } = this;
    const r = rgb[0];
    const g = rgb[1];
    const b = rgb[2];
    for (let i = 0; i < this.nTouched; i++) {
      const idx = touched[i];
      const c = cov[idx] * rowFade[(idx / w) | 0];
      if (c <= 0) continue;
      const k = 1 - c;
      col[idx * 3] = col[idx * 3] * k + r * c;
      col[idx * 3 + 1] = col[idx * 3 + 1] * k + g * c;
      col[idx * 3 + 2] = col[idx * 3 + 2] * k + b * c;
      A[idx] = A[idx] * k + c;
      // a fibre lying on the core sits just above it; a free hair floats at hairHeight
      const top = Math.max(hairHeight, hgt[idx] + 0.012);
      hgt[idx] = hgt[idx] * k + Math.min(1, top) * c;
      coreW[idx] *= k;
    }
  }

  /** Fibres lying on the core surface: they break up the smooth ply shading. */
  drawSurfaceFibres(): void {
    const { W, R, yc, rng, o } = this;
    const D = 2 * R;
    const helixAngle = Math.atan((2 * Math.PI * R * o.twistPerTile) / W); // ply slope at the centre line
    const n = Math.round(((W * D) / 100) * (0.7 + 0.3 * Math.min(2, o.fuzzDensity)));
    for (let k = 0; k < n; k++) {
      const x0 = rng.range(0, W);
      const v0 = rng.range(-0.95, 0.95);
      const ply = this.plyOf(this.plyCoord(Math.asin(v0), x0));
      const dir = rng.next() < 0.5 ? 0 : Math.PI;
      const heading = dir + 0.3 * helixAngle * (dir === 0 ? -1 : 1) + 0.22 * rng.normal();
      const L = D * rng.range(0.1, 0.5);
      const count = this.trace(x0, yc + v0 * R, heading, L, this.shape(L, 0.3, 0.1, 0.015));
      this.stroke(count, rng.range(0.4, 0.85), rng.range(0.2, 0.55), this.fibreColor(ply, rng.range(0.7, 1.4)), 0.2);
    }
  }

  /** A hair rooted just inside the silhouette on one side (−1 top, +1 bottom), leaving at `beta` to the axis. */
  edgeHair(side: number, L: number, beta: number, width: number, a: number, bright: number, shape: HairShape): void {
    const { W, R, yc, rng } = this;
    const edgeRow = side < 0 ? this.edgeTop : this.edgeBot;
    const x0 = rng.range(0, W);
    const root = edgeRow[Math.min(W - 1, Math.floor(x0))] - rng.range(0, 0.18) * R; // root hidden in the core
    const ply = this.plyOf(this.plyCoord((side * Math.PI) / 2, x0));
    // the twist drags hairs one way along the yarn more often than the other
    const heading = rng.next() < 0.62 ? side * beta : Math.PI - side * beta;
    const count = this.trace(x0, yc + side * root, heading, L, shape);
    this.stroke(count, width, a, this.fibreColor(ply, bright), rng.range(0.14, 0.32));
  }

  /** Halo, stray hairs (random length up to fuzzLength·D, mostly shallow) and loose loops. */
  drawFuzz(): void {
    const { W, R, yc, rng, o, pts } = this;
    const D = 2 * R;
    const Lmax = o.fuzzLength * D;
    if (Lmax < 1) return;
    const deg = Math.PI / 180;
    for (let side = -1; side <= 1; side += 2) {
      // halo: many short fine fibre ends that soften the silhouette
      const nHalo = Math.round(o.fuzzDensity * 45 * (W / D));
      for (let k = 0; k < nHalo; k++) {
        const L = Math.min(Lmax, 0.22 * D) * rng.range(0.15, 1);
        const beta = (2 + 12 * Math.abs(rng.normal())) * deg;
        this.edgeHair(side, L, beta, rng.range(0.3, 0.6), rng.range(0.25, 0.6), rng.range(0.9, 1.3), this.shape(L, 0.3, 0.08, 0.03));
      }
      const nHairs = Math.round(o.fuzzDensity * 64 * (W / D));
      for (let k = 0; k < nHairs; k++) {
        const L = Lmax * (0.08 + 0.92 * Math.pow(rng.next(), 1.4));
        const beta = rng.next() < 0.88 ? (3 + 14 * Math.abs(rng.normal())) * deg : rng.range(25, 75) * deg;
        const width = 0.35 + 0.5 * rng.next();
        this.edgeHair(side, L, beta, width, rng.range(0.4, 0.9), rng.range(1.05, 1.6), this.shape(L, 0.5, 0.2, 0.025));
      }
      // loose loops: a fibre that leaves the core and comes back in
      const edgeRow = side < 0 ? this.edgeTop : this.edgeBot;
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
        const ply = this.plyOf(this.plyCoord((side * Math.PI) / 2, x0));
        this.stroke(n, rng.range(0.4, 0.8), rng.range(0.45, 0.8), this.fibreColor(ply, rng.range(0.95, 1.3)), 0.25);
      }
    }
    // veil: long hairs rooted on the core's face, lying across it (mohair half hides its core)
    const nVeil = Math.round(o.fuzzDensity * Math.min(1, o.fuzzLength) * 48 * (W / D));
    for (let k = 0; k < nVeil; k++) {
      const x0 = rng.range(0, W);
      const v0 = rng.range(-0.9, 0.9);
      const ply = this.plyOf(this.plyCoord(Math.asin(v0), x0));
      const heading = (rng.next() < 0.5 ? 0 : Math.PI) + 22 * deg * rng.normal();
      const L = Lmax * rng.range(0.25, 1);
      const count = this.trace(x0, yc + v0 * R, heading, L, this.shape(L, 0.8, 0.35, 0.035));
      this.stroke(count, rng.range(0.3, 0.65), rng.range(0.2, 0.55), this.fibreColor(ply, rng.range(1, 1.45)), 0.25);
    }
  }
}
