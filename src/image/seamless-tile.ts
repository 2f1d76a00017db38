/**
 * Makes the repeat unit continuous across its horizontal wrap (§3.1 of the fuzzy-yarn paper,
 * Fig. 2c: "bidirectional continuity on the horizontal axis"). The core repeats every period,
 * so a cut of whole periods already matches in the core; the fuzz does not repeat. The tile's
 * first `fade` columns are therefore cross-faded from the yarn just past the tile's end (which
 * continues its last column exactly) to the yarn at the tile's start, and the cut is placed
 * where the fuzz at both ends of the fade agrees best, so the blend ghosts least.
 */

export interface SeamPlan {
  /** first band column of the tile (fractional). */
  start: number;
  /** tile length in band columns (whole periods). */
  length: number;
  /** cross-fade length in band columns at the tile's start. */
  fade: number;
  /** mean |Δα| between the two blended strips (0 = identical fuzz). */
  mismatch: number;
}

/** How tile position t ∈ [0, length) is sampled: w·band(ua) + (1 − w)·band(ub). */
export interface SeamSample {
  ua: number;
  ub: number;
  w: number;
}

/**
 * Picks the start column: every column where the tile plus its fade fit inside
 * [validStart, validEnd) is tried. The cost is what the seam leaves visible in `visible`
 * (opacity × luminance): the mismatch of the two strips the fade blends, plus the column step
 * right at the wrap — an ordinary step of the yarn, but steps differ along a ply (a groove's
 * flank is steep), so the wrap goes where the yarn changes least. Ties go to the middle.
 */
export function planSeamlessTile(
  visible: Float32Array,
  width: number,
  rowStart: number,
  rowEnd: number,
  validStart: number,
  validEnd: number,
  length: number,
  fade: number,
): SeamPlan {
  const span = validEnd - validStart;
  const need = length + fade + 2;
  const mid = validStart + (span - length) / 2;
  if (span <= need) return { start: Math.max(validStart, validStart + (span - need) / 2 + 1), length, fade: Math.max(0, Math.min(fade, span - length - 2)), mismatch: NaN };
  // candidates within a few tile lengths of the middle: the cleanest yarn, and bounded work
  const lo = Math.max(validStart + 1, Math.floor(mid - 3 * length));
  const hi = Math.min(Math.floor(validEnd - need + 1), Math.ceil(mid + 3 * length));
  const rs = Math.max(0, rowStart);
  const re = Math.min(Math.round(visible.length / width), rowEnd);
  const rowStep = Math.max(1, Math.floor((re - rs) / 64));
  const colStep = Math.max(1, Math.floor(fade / 32));
  const at = (r: number, x: number): number => {
    // linear interpolation between columns (tile positions are fractional)
    const x0 = Math.floor(x);
    const f = x - x0;
    const row = r * width;
    return visible[row + x0] + (visible[row + x0 + 1] - visible[row + x0]) * f;
  };
  let best = { start: mid, cost: Infinity, mismatch: 0 };
  for (let s = lo; s <= hi; s++) {
    let mis = 0;
    let step = 0;
    let n = 0;
    let m = 0;
    for (let r = rs; r < re; r += rowStep) {
      for (let t = 0; t < fade; t += colStep) {
        mis += Math.abs(at(r, s + t) - at(r, s + length + t));
        n++;
      }
      step += Math.abs(at(r, s + length) - at(r, s + length - 1));
      m++;
    }
    mis = n > 0 ? mis / n : 0;
    step = m > 0 ? step / m : 0;
    const cost = (0.5 * mis + step) * (1 + (0.1 * Math.abs(s - mid)) / Math.max(1, span));
    if (cost < best.cost) best = { start: s, cost, mismatch: mis };
  }
  return { start: best.start, length, fade, mismatch: best.mismatch };
}

/** Where tile position t (band columns from the tile start, 0 ≤ t < length) is read from. */
export function seamSample(plan: SeamPlan, t: number, out: SeamSample): SeamSample {
  out.ua = plan.start + t;
  if (plan.fade > 0 && t < plan.fade) {
    // t = 0 reads band(start + length): the column right after the tile's last one
    const x = t / plan.fade;
    out.w = x * x * (3 - 2 * x);
    out.ub = plan.start + plan.length + t;
  } else {
    out.w = 1;
    out.ub = out.ua;
  }
  return out;
}
