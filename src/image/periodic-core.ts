/**
 * The core as the part of the yarn that repeats (issue 11, item 4). Its plies twist with the
 * period P, so every row across the core repeats along the yarn at lag P; the fuzz does not: its
 * hairs lie at random. Where a dense halo of hairs is as dark as the core and no threshold parts
 * them (a heavily fuzzy yarn on a light background), the rows that still repeat say where the
 * core ends. Per row, the normalized autocorrelation of luminance at lag P; the core is the run
 * of rows through the axis whose repeat keeps at least EDGE × that of the axis rows. The edge rows
 * repeat less (shading, hairs over them): the width comes out up to a fifth short, so it serves to
 * tell a threshold that takes in the halo (its core far wider) from one that does not.
 */
const EDGE = 0.3;
/** rows around the axis whose repeat sets the core's level, × the core rows. */
const AXIS_ROWS = 0.2;

export interface PeriodicCore {
  /** the rows [top, bottom] whose repeat holds, and the width between (rows). */
  top: number;
  bottom: number;
  widthRows: number;
  /** the repeat of the axis rows (0–1). */
  level: number;
}

/** `lum`: the band's luminance, row-major `width` wide; columns [c0, c1); `mid` the axis row; `coreRows` a rough core width. */
export function periodicCore(lum: Float32Array, width: number, height: number, c0: number, c1: number, period: number, mid: number, coreRows: number): PeriodicCore | null {
  const lag = Math.round(period);
  if (lag < 2 || c1 - c0 < 2 * lag) return null;
  const repeat = new Float64Array(height);
  for (let r = 0; r < height; r++) repeat[r] = rowRepeat(lum, r * width, c0, c1, lag);
  // smoothed over three rows: one row of a hair lying along the yarn should not end the core
  const smooth = (r: number): number => (repeat[Math.max(0, r - 1)] + repeat[r] + repeat[Math.min(height - 1, r + 1)]) / 3;
  const half = Math.max(1, Math.round(AXIS_ROWS * coreRows));
  const m = Math.round(mid);
  let level = 0;
  let n = 0;
  for (let r = Math.max(0, m - half); r <= Math.min(height - 1, m + half); r++, n++) level += repeat[r];
  level /= Math.max(1, n);
  if (!(level > 0.3)) return null;
  let top = m;
  while (top > 0 && smooth(top - 1) >= EDGE * level) top--;
  let bottom = m;
  while (bottom < height - 1 && smooth(bottom + 1) >= EDGE * level) bottom++;
  return { top, bottom, widthRows: bottom - top + 1, level };
}

/** Pearson correlation of a row with itself shifted by `lag` columns. */
function rowRepeat(lum: Float32Array, o: number, c0: number, c1: number, lag: number): number {
  let sa = 0;
  let sb = 0;
  const n = c1 - c0 - lag;
  for (let c = c0; c < c1 - lag; c++) {
    sa += lum[o + c];
    sb += lum[o + c + lag];
  }
  const ma = sa / n;
  const mb = sb / n;
  let ab = 0;
  let aa = 0;
  let bb = 0;
  for (let c = c0; c < c1 - lag; c++) {
    const a = lum[o + c] - ma;
    const b = lum[o + c + lag] - mb;
    ab += a * b;
    aa += a * a;
    bb += b * b;
  }
  return aa > 1e-9 && bb > 1e-9 ? ab / Math.sqrt(aa * bb) : 0;
}
