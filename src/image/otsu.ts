/**
 * Otsu's threshold on a 256-bin histogram: the automatic T of §3.1 of the fuzzy-yarn paper
 * ("pixel values ≥ T set to 1") when the user gives none.
 */

export interface OtsuResult {
  /** values ≥ threshold are foreground. */
  threshold: number;
  /** separability η = σ²_between / σ²_total, 0..1: how well the two classes split. */
  separability: number;
  /** mean of the class below / at-or-above the threshold. */
  meanLow: number;
  meanHigh: number;
  /** share of samples at or above the threshold. */
  highShare: number;
}

/** Histogram of 0..255 values (non-integers are floored; out-of-range clamped). */
export function histogram256(values: ArrayLike<number>, mask?: Uint8Array): Float64Array {
  const h = new Float64Array(256);
  for (let i = 0; i < values.length; i++) {
    if (mask && !mask[i]) continue;
    const v = values[i];
    h[v <= 0 ? 0 : v >= 255 ? 255 : v | 0]++;
  }
  return h;
}

/**
 * Maximises the between-class variance over thresholds 1..255 (class "low" = bins < t).
 * Ties keep the middle of the flat optimum, so a histogram with an empty gap between two
 * modes gets its threshold in the gap's middle rather than at its edge.
 */
export function otsuThreshold(hist: ArrayLike<number>): OtsuResult {
  let total = 0;
  let sum = 0;
  let sumSq = 0;
  for (let i = 0; i < 256; i++) {
    total += hist[i];
    sum += i * hist[i];
    sumSq += i * i * hist[i];
  }
  if (total === 0) return { threshold: 128, separability: 0, meanLow: 0, meanHigh: 0, highShare: 0 };
  const mean = sum / total;
  const varTotal = sumSq / total - mean * mean;
  let w0 = 0;
  let s0 = 0;
  let best = -1;
  let bestLo = 128;
  let bestHi = 128;
  for (let t = 1; t < 256; t++) {
    w0 += hist[t - 1];
    s0 += (t - 1) * hist[t - 1];
    const w1 = total - w0;
    if (w0 === 0 || w1 === 0) continue;
    const m0 = s0 / w0;
    const m1 = (sum - s0) / w1;
    const between = (w0 * w1 * (m0 - m1) * (m0 - m1)) / (total * total);
    if (between > best * (1 + 1e-12)) {
      best = between;
      bestLo = t;
      bestHi = t;
    } else if (between >= best * (1 - 1e-12)) {
      bestHi = t;
    }
  }
  const threshold = Math.round((bestLo + bestHi) / 2);
  let n0 = 0;
  let t0 = 0;
  for (let i = 0; i < threshold; i++) {
    n0 += hist[i];
    t0 += i * hist[i];
  }
  const n1 = total - n0;
  return {
    threshold,
    separability: varTotal > 0 ? Math.max(0, best) / varTotal : 0,
    meanLow: n0 > 0 ? t0 / n0 : 0,
    meanHigh: n1 > 0 ? (sum - t0) / n1 : 0,
    highShare: n1 / total,
  };
}
