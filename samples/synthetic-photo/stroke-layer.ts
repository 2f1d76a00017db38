import type { Rgb } from './photo-light';

/**
 * Strokes of a synthetic photo: anti-aliased polylines, a stroke's own coverage combined with max
 * (so its joints are not counted twice), then composited "over" in linear colour.
 */

/**
 * How much of a pixel centred (px, py) from a segment's start an anti-aliased capsule covers: the
 * segment runs (dx, dy) (dd its squared length), `edge` is half its width + ½ px. Above 1: inside.
 */
export function capsuleCoverage(px: number, py: number, dx: number, dy: number, dd: number, edge: number): number {
  let t = (px * dx + py * dy) / dd;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const ex = px - t * dx;
  const ey = py - t * dy;
  return edge - Math.sqrt(ex * ex + ey * ey);
}

export class StrokeLayer {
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
        let c = capsuleCoverage(x + 0.5 - x0, py, dx, dy, dd, edge);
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
export interface Frame {
  cx: number;
  cy: number;
  ux: number;
  uy: number;
  nx: number;
  ny: number;
}

export function toPhoto(F: Frame, a: number, b: number): [number, number] {
  return [F.cx + a * F.ux + b * F.nx, F.cy + a * F.uy + b * F.ny];
}
