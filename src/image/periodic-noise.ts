import type { Rng } from './prng';

/** Smooth value noise on a lattice that repeats every px × py cells (used with px = cells per tile). */
export class PeriodicNoise {
  private readonly lat: Float32Array;
  constructor(
    rng: Rng,
    private readonly px: number,
    private readonly py: number,
  ) {
    this.lat = new Float32Array(px * py);
    for (let i = 0; i < this.lat.length; i++) this.lat[i] = rng.next();
  }

  at(u: number, v: number): number {
    const { px, py, lat } = this;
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
  }
}
