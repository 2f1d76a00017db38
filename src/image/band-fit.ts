import { rowProfile } from './core-diameter';
import type { Band } from './rotate-crop';

/** Two fits of the analysed band: the axis angle's residual from the core's drift, and how far from the core the fuzz reaches. */

/**
 * Refines the axis angle from the core's drift across the band: the band's rows are split
 * into chunks along the axis, each chunk's row profile is matched (least squares, sub-row)
 * against the whole band's profile, and a line through the shifts gives the residual slope.
 * Matching whole profiles is robust to a loop or a tuft that would move one edge of a chunk.
 */
export function refineAngle(band: Band, alpha: Float32Array, halfCoreRows: number): number | null {
  const g = band.geometry;
  const L = band.validEnd - band.validStart;
  const chunks = Math.max(4, Math.min(16, Math.floor(L / Math.max(32, 4 * halfCoreRows))));
  const tpl = rowProfile(alpha, band.width, band.height, band.validStart, band.validEnd);
  const H = band.height;
  const mid = H / 2;
  const r0 = Math.max(0, Math.floor(mid - 2.5 * halfCoreRows));
  const r1 = Math.min(H, Math.ceil(mid + 2.5 * halfCoreRows));
  const maxShift = Math.max(2, Math.ceil(0.6 * halfCoreRows));
  const pts: { u: number; v: number }[] = [];
  for (let k = 0; k < chunks; k++) {
    const c0 = band.validStart + Math.floor((k * L) / chunks);
    const c1 = band.validStart + Math.floor(((k + 1) * L) / chunks);
    const p = rowProfile(alpha, band.width, band.height, c0, c1);
    const sse = (d: number): number => {
      let s = 0;
      for (let r = r0; r < r1; r++) {
        const q = r - d;
        const t = q >= 0 && q < H ? tpl[q] : 0;
        s += (p[r] - t) * (p[r] - t);
      }
      return s;
    };
    let best = Infinity;
    let bestD = 0;
    for (let d = -maxShift; d <= maxShift; d++) {
      const e = sse(d);
      if (e < best) {
        best = e;
        bestD = d;
      }
    }
    const ea = sse(bestD - 1);
    const ec = sse(bestD + 1);
    const den = ea - 2 * best + ec;
    const off = den > 0 ? Math.max(-0.5, Math.min(0.5, (0.5 * (ea - ec)) / den)) : 0;
    pts.push({ u: (c0 + c1) / 2, v: bestD + off });
  }
  if (pts.length < 3) return null;
  // least squares, then once more without the worst outliers
  let use = pts;
  let b = 0;
  for (let pass = 0; pass < 2; pass++) {
    const n = use.length;
    const su = use.reduce((s, q) => s + q.u, 0);
    const sv = use.reduce((s, q) => s + q.v, 0);
    const suu = use.reduce((s, q) => s + q.u * q.u, 0);
    const suv = use.reduce((s, q) => s + q.u * q.v, 0);
    const den = n * suu - su * su;
    if (Math.abs(den) < 1e-9) return null;
    b = (n * suv - su * sv) / den;
    const a = (sv - b * su) / n;
    const res = pts.map((q) => Math.abs(q.v - (a + b * q.u)));
    const tol = Math.max(0.5, 2.5 * [...res].sort((x, y) => x - y)[res.length >> 1]);
    const kept = pts.filter((_q, i) => res[i] <= tol);
    if (kept.length < 3 || kept.length === use.length) break;
    use = kept;
  }
  // rows run along +n: a drift b (rows per column) turns the axis by −atan(b)
  const delta = (Math.atan(b) * 180) / Math.PI;
  return Math.abs(delta) <= 3 ? g.angleDeg - delta : null;
}

/** A row this share of the columns past T is solid: fuzz that thinned out never fills a row again. */
const SOLID_ROW = 0.8;
/** …when it rises this much above the emptiest row between it and the core. */
const RISE = 0.3;

/**
 * Farthest row distance from the core centre where yarn (score ≥ T) is still found, per side, in
 * band rows — short of a strand running beside the yarn along its whole length (a thin thread, a
 * second yarn): where, going out, the rows past T thin out and then fill again (SOLID_ROW, RISE),
 * the reach stops at the emptiest row between, on both sides (the crop is symmetric about the core).
 */
export function fuzzExtentRows(band: Band, T: number, centerRow: number, minRows: number): { reach: number; strandBeside: boolean } {
  const { width, height, score } = band;
  const frac = new Float64Array(height);
  const c0 = band.validStart;
  const c1 = band.validEnd;
  for (let r = 0; r < height; r++) {
    let n = 0;
    for (let c = c0; c < c1; c++) if (score[r * width + c] >= T) n++;
    frac[r] = n / Math.max(1, c1 - c0);
  }
  // clutter that passes T everywhere (background grain) sets a floor: the emptiest row's share;
  // when even that row holds fuzz, the fuzz runs past the band and the whole band is kept
  let floor = 1;
  for (let r = 0; r < height; r++) floor = Math.min(floor, frac[r]);
  if (floor > 0.004) return { reach: Math.min(centerRow, height - centerRow), strandBeside: false };
  let reach = minRows;
  let cap = Infinity;
  for (const dir of [-1, 1]) {
    let least = Infinity;
    let leastAt = 0;
    for (let d = Math.ceil(minRows); ; d++) {
      const r = Math.round(centerRow + dir * d - 0.5);
      if (r < 0 || r >= height) break;
      if (frac[r] < least) [least, leastAt] = [frac[r], d];
      if (frac[r] >= SOLID_ROW && frac[r] - least >= RISE) {
        cap = Math.min(cap, leastAt);
        break;
      }
      if (frac[r] - floor > 0.004) reach = Math.max(reach, d);
    }
  }
  return { reach: Math.min(reach, cap), strandBeside: cap < Infinity };
}
