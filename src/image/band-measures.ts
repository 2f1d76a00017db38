import type { Band } from './rotate-crop';

/**
 * What the quality verdict (photo-quality.ts) reads off the analysed band: whether the core
 * shows any texture along the yarn, how steady its width is from column to column, and over how
 * much of the band's length it is missing.
 */

/** Relative spread of the core's brightness from column to column: below TEXTURED the core is plain (a monofilament: no repeat to find). */
export const TEXTURED = 0.02;
export function alongTexture(lum: Float32Array, band: Band, mid: number, coreRows: number): number {
  const r0 = Math.max(0, Math.round(mid - 0.3 * coreRows));
  const r1 = Math.min(band.height, Math.max(r0 + 1, Math.round(mid + 0.3 * coreRows)));
  const means: number[] = [];
  for (let c = band.validStart; c < band.validEnd; c++) {
    let s = 0;
    for (let r = r0; r < r1; r++) s += lum[r * band.width + c];
    means.push(s / (r1 - r0));
  }
  const mean = means.reduce((a, b) => a + b, 0) / Math.max(1, means.length);
  const sd = Math.sqrt(means.reduce((a, b) => a + (b - mean) ** 2, 0) / Math.max(1, means.length));
  return sd / Math.max(1e-6, mean);
}

/**
 * The core's width column by column — from the first to the last row at least half covered within
 * 0.75 core of the axis (a groove, or a core patchy at a threshold raised over a halo, does not
 * narrow it) — : its median absolute deviation over its median.
 */
export function coreWidthVariation(cov: Float32Array, band: Band, mid: number, coreRows: number): number {
  const r0 = Math.max(0, Math.floor(mid - 0.75 * coreRows));
  const r1 = Math.min(band.height, Math.ceil(mid + 0.75 * coreRows));
  const widths: number[] = [];
  for (let c = band.validStart; c < band.validEnd; c++) {
    let first = -1;
    let last = -2;
    for (let r = r0; r < r1; r++) {
      if (cov[r * band.width + c] < 0.5) continue;
      if (first < 0) first = r;
      last = r;
    }
    widths.push(last - first + 1);
  }
  const median = (v: number[]): number => [...v].sort((a, b) => a - b)[v.length >> 1] ?? 0;
  const m = median(widths);
  return m > 0 ? median(widths.map((w) => Math.abs(w - m))) / m : 1;
}

/**
 * The share of the band's columns where the core is missing at the axis: under half of the rows
 * within a quarter core of it covered. One unbroken strand has none; a band laid across separate
 * things in a row (a figure, a chart beside a photo, a yarn cut or hidden part of the way) has
 * them, which the median of coreWidthVariation does not see.
 */
export function coreGapShare(cov: Float32Array, band: Band, mid: number, coreRows: number): number {
  const r0 = Math.max(0, Math.floor(mid - 0.25 * coreRows));
  const r1 = Math.min(band.height, Math.max(r0 + 1, Math.ceil(mid + 0.25 * coreRows)));
  let gaps = 0;
  for (let c = band.validStart; c < band.validEnd; c++) {
    let covered = 0;
    for (let r = r0; r < r1; r++) if (cov[r * band.width + c] >= 0.5) covered++;
    if (covered < 0.5 * (r1 - r0)) gaps++;
  }
  return gaps / Math.max(1, band.validEnd - band.validStart);
}
