import { PeriodicNoise } from './periodic-noise';
import type { YarnTile } from './yarn-tile';

export function clamp01(v: number): number {
  return v < 0 ? 0 : v > 1 ? 1 : v;
}

/** Shades the core rows of a tile: albedo, opacity, height and core share. */
export class CoreShader {
  private readonly fine: PeriodicNoise;
  private readonly coarse: PeriodicNoise;
  private readonly nFineX: number;
  private readonly nCoarseX: number;
  /** per column: sideways wander of the fibre streaks */
  private readonly warpX: Float32Array;
  /** per ply and column: slow tone drift along the yarn */
  private readonly toneX: Float32Array;

  constructor(private readonly t: YarnTile) {
    const { W, R, rng } = t;
    const p = t.o.plies;
    const cv = t.o.colorVariation;
    this.nFineX = Math.max(1, Math.round(W / 30));
    this.fine = new PeriodicNoise(rng, this.nFineX, Math.ceil((Math.PI * R) / 1.8) + 8);
    this.nCoarseX = Math.max(1, Math.round(W / 80));
    this.coarse = new PeriodicNoise(rng, this.nCoarseX, Math.ceil((Math.PI * R) / 6) + 8);
    const nToneX = Math.max(1, Math.round(W / 128));
    const tone = new PeriodicNoise(rng, nToneX, p + 1);
    const nWarpX = Math.max(1, Math.round(W / 48));
    const warp = new PeriodicNoise(rng, nWarpX, 2);
    this.warpX = new Float32Array(W);
    this.toneX = new Float32Array(W * p);
    for (let x = 0; x < W; x++) {
      const xn = (x + 0.5) / W;
      this.warpX[x] = 2 * warp.at(xn * nWarpX, 0.5);
      for (let i = 0; i < p; i++) this.toneX[i * W + x] = 1 + cv * (tone.at(xn * nToneX, i + 0.5) - 0.5);
    }
  }

  row(y: number): void {
    const t = this.t;
    const { W, R, col, alpha, hgt, coreW } = t;
    const { fine, coarse, warpX, toneX } = this;
    const fineX = this.nFineX / W;
    const coarseX = this.nCoarseX / W;
    const p = t.o.plies;
    const twist = (p * t.o.twistPerTile) / W;
    const phase = t.phase * p;
    const dy = y + 0.5 - t.yc;
    const ad = Math.abs(dy);
    const edgeRow = dy < 0 ? t.edgeTop : t.edgeBot;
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
      const s = (p * theta) / (2 * Math.PI) - twist * xc + phase; // = t.plyCoord(theta, xc)
      const fl = Math.floor(s);
      const ply = ((fl % p) + p) % p;
      const u = s - fl;
      const ridge = Math.sin(Math.PI * u);
      // fibres on the surface of a balanced plied yarn lie roughly along the yarn axis: streaks long in x
      const f1 = fine.at(xc * fineX, arc / 1.8 + ply * 5.3 + warpX[x]);
      const f2 = coarse.at(xc * coarseX, arc / 6 + ply * 3.1);
      const streak = 0.85 + 0.3 * f1 * (0.5 + f2);
      // baked soft light as in a photo: each ply a lit tube (one flank a little brighter),
      // darker toward the silhouette, narrow dark grooves between plies
      const tube = (0.3 + 0.7 * Math.sqrt(ridge)) * (1 + 0.14 * (1 - 2 * u));
      const shade = facing * tube * streak * toneX[ply * W + x] * c;
      const tc = t.plyTone[ply];
      const i = y * W + x;
      col[i * 3] = tc[0] * shade;
      col[i * 3 + 1] = tc[1] * shade;
      col[i * 3 + 2] = tc[2] * shade;
      alpha[i] = c;
      const hc = 0.1 + 0.66 * (0.6 * cosT + 0.4 * sqrtCos) + 0.2 * ridge * sqrtCos + 0.01 * (f1 - 0.5);
      hgt[i] = Math.min(1, hc) * c;
      coreW[i] = c;
    }
  }
}
