import type { Rng } from '../../src/image/prng';

/**
 * Background grain of a synthetic photo: coarse value-noise octaves over the photo (per-column
 * tables) plus a tileable fine-grain texture.
 */

export interface Octave {
  cell: number;
  amp: number;
  gw: number;
  grid: Float32Array;
  ix: Int32Array;
  tx: Float32Array;
}

export function makeOctaves(rng: Rng, W: number, H: number, spec: [number, number][]): Octave[] {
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
export function makeGrainTile(rng: Rng, N: number, spec: [number, number][]): Float32Array {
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
