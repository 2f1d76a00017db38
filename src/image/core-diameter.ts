/**
 * Core diameter from the opacity map, Eq. 1–4 of §3.2 of the fuzzy-yarn paper:
 *   N·A = X + Y                (1)  opaque pixels = core pixels + fuzz pixels
 *   Y ≈ (N − X)·C              (2)  fuzz fills the non-core pixels at the guide lines' rate C
 *   N·A ≈ X + (N − X)·C        (3)  ⇒ X = N·(A − C)/(1 − C)
 *   2r ≈ H·X/N                 (4)  core diameter in texture rows
 * Pixels count by their opacity (a binarized map is the case α ∈ {0, 1}); the profile read
 * here is the linear coverage of yarn-opacity.ts (`coverage`: what T keeps, scaled so that
 * the core's middle is 1, not clamped), so a row's mean is the share of it that yarn covers.
 *
 * Guide lines (Fig. 4) — where we put them and why. Eq. 2 assumes the fuzz next to the core is
 * as dense as along the guide lines, and fuzz thins out with distance from the core, so the
 * lines go as close to the core as the silhouette allows. The row profile (mean opacity of
 * each row over whole repeat periods) falls from the core's level to the fuzz's at the
 * silhouette; that fall is spread over a few rows by the optics and the resampling
 * (`blurRows`) and is steepest at the silhouette itself, so the edge rows are the `blurRows`
 * rows centred on the steepest fall found between half-way out from the core's centre and
 * the point where the profile drops to half its peak. The first guide line is the next row out — the first row wholly in
 * the fuzz — and two more follow it, one row apart, on each side of the core. C is the opaque
 * share along the first guide line of each side; the next two give the fuzz's gradient, which
 * carries C the last row or two inward to the edge rows (fuzz is densest at the core).
 * Core pixels have the opacity P of the core rows just inside the edge (1 for a solid,
 * binarized core; the photo's shading makes it vary across a core), so Eq. 3 reads
 * N·A ≈ P·X + (N − X)·C and is solved on each edge row: the core's share of that row is
 * (A − C)/(P − C). The core's rows between the edge rows count whole.
 */

export interface CoreDiameter {
  /** core diameter 2r in rows of the analysed field (Eq. 4). */
  diameterRows: number;
  /** the core's centre row (fractional; row k spans [k, k + 1)). */
  centerRow: number;
  /** the silhouette edges (fractional rows). */
  topEdge: number;
  bottomEdge: number;
  /** guide-line rows (Fig. 4) above and below the core. */
  guideTop: number;
  guideBottom: number;
  /** Eq. 1–3 on the strip between the guide lines: pixel count N, opacity ratio A, core pixels X. */
  stripN: number;
  stripA: number;
  /** opaque share along the guide lines (Eq. 2). */
  fuzzC: number;
  coreX: number;
  /** mean opacity of the core's plateau (≈ 1 when the core is solid). */
  plateau: number;
}

/** Mean opacity of each row over columns [c0, c1). */
export function rowProfile(alpha: Float32Array, width: number, height: number, c0: number, c1: number): Float64Array {
  const p = new Float64Array(height);
  const n = Math.max(1, c1 - c0);
  for (let r = 0; r < height; r++) {
    let s = 0;
    const row = r * width;
    for (let c = c0; c < c1; c++) s += alpha[row + c];
    p[r] = s / n;
  }
  return p;
}

/**
 * The silhouette lies inside the first row, from the band's edge in, at this share of the profile's
 * peak. Not half: on a dark ground a core's shaded rim reads as a shoulder at half its coverage
 * (0.5–0.55 of a peak a highlight lifts past 1) with the real silhouette outside it.
 */
const SILHOUETTE_FLOOR = 0.3;
/** a fall at least this share of the steepest, nearer the axis, is taken for the edge. */
const INNER_FALL = 0.6;

interface Side {
  edge: number;
  guide: number;
  c: number;
  level: number;
}

/** The row boundary (row k spans [k, k + 1)) of the steepest outward fall of the profile. */
function steepestFall(p: Float64Array, c: number, dir: number, from: number, to: number): number | null {
  const H = p.length;
  const fall = (k: number): number => (k >= 0 && k < H && k + dir >= 0 && k + dir < H ? p[k] - p[k + dir] : -Infinity);
  let best = -Infinity;
  let bestK = -1;
  const lo = Math.max(0, Math.min(from, to));
  const hi = Math.min(H - 2, Math.max(from, to));
  // [1 2 1]/4 smoothing keeps one noisy row from winning
  const smoothed = (k: number): number => (fall(k - 1) === -Infinity ? fall(k) : fall(k - 1)) + 2 * fall(k) + (fall(k + 1) === -Infinity ? fall(k) : fall(k + 1));
  for (let k = lo; k <= hi; k++) {
    if ((k - c) * dir < 0) continue;
    const f = smoothed(k);
    if (f > best) {
      best = f;
      bestK = k;
    }
  }
  if (bestK < 0) return null;
  // the innermost fall nearly as steep: the core's edge, not bouclé loops or a halo's rim beyond it
  for (let k = dir > 0 ? lo : hi; best > 0 && (k - bestK) * dir < 0; k += dir) {
    if ((k - c) * dir < 0) continue;
    const f = smoothed(k);
    if (f >= INNER_FALL * best && f >= smoothed(k - dir) && f >= smoothed(k + dir)) {
      [best, bestK] = [f, k];
      break;
    }
  }
  const sm = (k: number): number => {
    const f0 = fall(k);
    if (f0 === -Infinity) return best;
    const fa = fall(k - 1) === -Infinity ? f0 : fall(k - 1);
    const fb = fall(k + 1) === -Infinity ? f0 : fall(k + 1);
    return fa + 2 * f0 + fb;
  };
  const a = sm(bestK - dir);
  const b = best;
  const cc = sm(bestK + dir);
  const den = a - 2 * b + cc;
  const off = den < 0 ? Math.max(-0.5, Math.min(0.5, (0.5 * (a - cc)) / den)) : 0;
  // the fall between rows k and k + dir sits on their shared boundary
  return (dir > 0 ? bestK + 1 : bestK) + dir * off;
}

/** One side of the core: dir −1 walks up (smaller rows), +1 down. */
function side(p: Float64Array, c: number, dir: number, halfWidth: number, blurRows: number): Side | null {
  const H = p.length;
  let peak = 0;
  for (let r = 0; r < H; r++) peak = Math.max(peak, p[r]);
  // from the band's edge inward to the first row at half the peak: the silhouette lies inside
  let out = dir > 0 ? H - 1 : 0;
  while ((out - c) * dir > 0 && p[out] < SILHOUETTE_FLOOR * peak) out -= dir;
  const pos = steepestFall(p, c, dir, Math.round(c + dir * 0.5 * halfWidth), out + 2 * dir);
  if (pos === null) return null;
  // the edge rows: blurRows rows centred on the steepest fall
  const lo = Math.round(pos - blurRows / 2);
  const inner = dir > 0 ? lo - 1 : lo + blurRows;
  const g = dir > 0 ? lo + blurRows : lo - 1;
  const g2 = g + 2 * dir;
  if (g2 < 0 || g2 >= H || inner - dir < 0 || inner - dir >= H || inner < 0 || inner >= H) return null;
  // Eq. 3's P: the core rows just inside the edge
  const level = Math.max(1e-6, p[inner], p[inner - dir]);
  const C = Math.max(0, Math.min(0.98 * level, p[g]));
  // the fuzz's gradient over the next guide lines (denser toward the core, never negative)
  const slope = Math.max(0, (p[g] - p[g2]) / 2);
  let share = 0;
  for (let k = 0; k < blurRows; k++) {
    const row = lo + k;
    const ck = Math.min(0.98 * level, C + slope * Math.abs(g - row));
    // Eq. 3 on this edge row: N·A = P·X + (N − X)·C ⇒ X/N = (A − C)/(P − C)
    share += Math.max(0, Math.min(1, (Math.min(level, p[row]) - ck) / (level - ck)));
  }
  const edge = dir > 0 ? lo + share : lo + blurRows - share;
  return { edge, guide: g, c: C, level };
}

/**
 * Eq. 1–4 on a row profile. `centerGuess` is a row inside the core, `halfWidthGuess` a rough
 * half core width (rows) used to read the plateau, `blurRows` how many rows the silhouette's
 * edge is spread over. Returns null when no core plateau with fuzz rows around it is found.
 */
export function coreDiameterFromProfile(
  p: Float64Array,
  columns: number,
  centerGuess: number,
  halfWidthGuess: number,
  blurRows = 2,
): CoreDiameter | null {
  const H = p.length;
  const c = Math.max(0, Math.min(H - 1, Math.round(centerGuess)));
  const hw = Math.max(1, Math.round(0.5 * halfWidthGuess));
  const plateauRows: number[] = [];
  for (let r = Math.max(0, c - hw); r <= Math.min(H - 1, c + hw); r++) plateauRows.push(p[r]);
  plateauRows.sort((a, b) => a - b);
  const plateau = plateauRows[plateauRows.length >> 1];
  if (!(plateau > 0.3)) return null;
  const br = Math.max(1, Math.round(blurRows));
  const top = side(p, c, -1, halfWidthGuess, br);
  const bot = side(p, c, 1, halfWidthGuess, br);
  if (!top || !bot) return null;
  const diameterRows = Math.max(0, bot.edge - top.edge);
  // Eq. 1–3 over the strip between the first guide lines (rows top.guide+1 .. bot.guide−1)
  const rows = bot.guide - top.guide - 1;
  let sum = 0;
  for (let r = top.guide + 1; r < bot.guide; r++) sum += Math.min(Math.max(top.level, bot.level), p[r]);
  const N = rows * columns;
  return {
    diameterRows,
    centerRow: (top.edge + bot.edge) / 2,
    topEdge: top.edge,
    bottomEdge: bot.edge,
    guideTop: top.guide,
    guideBottom: bot.guide,
    stripN: N,
    stripA: sum / Math.max(1, rows),
    fuzzC: 0.5 * (top.c + bot.c),
    coreX: diameterRows * columns,
    plateau,
  };
}
