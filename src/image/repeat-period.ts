/**
 * The minimal repeat unit along the yarn (§3.1 of the fuzzy-yarn paper: "the natural repeating
 * pattern of the yarn texture"): the smallest lag with a strong normalised autocorrelation of
 * the core's appearance along the axis. The core (twisted plies) repeats; the fuzz does not,
 * so only core rows are correlated. Sub-pixel: a parabola through the peak, then a
 * least-squares fit through the peaks at 2P, 3P, … (a long lag pins the period down better).
 */

export interface RepeatPeriod {
  /** repeat period in columns of the analysed field (fractional). */
  period: number;
  /** normalised autocorrelation at that lag, −1..1 (≥ 0.5 strong; < 0.2 hardly periodic). */
  strength: number;
  /** how many multiples of the period agreed in the refinement. */
  multiples: number;
}

export interface RepeatPeriodOptions {
  /** rows [rowStart, rowEnd) of the field that hold the core. */
  rowStart: number;
  rowEnd: number;
  /** columns [colStart, colEnd) to use. */
  colStart: number;
  colEnd: number;
  /** lag search range (columns). */
  minLag: number;
  maxLag: number;
}

/** Rows averaged into at most this many signals: enough to keep a slanted ply pattern. */
const MAX_SIGNALS = 24;
/** Coarse search runs on signals at most this long, refined at full resolution. */
const COARSE_LENGTH = 1024;

/** Row-group signals of a field, each with its quadratic trend (uneven lighting) removed. */
function signals(field: Float32Array, width: number, o: RepeatPeriodOptions): Float64Array[] {
  const rows = o.rowEnd - o.rowStart;
  const groups = Math.max(1, Math.min(MAX_SIGNALS, rows));
  const L = o.colEnd - o.colStart;
  const out: Float64Array[] = [];
  for (let gi = 0; gi < groups; gi++) {
    const r0 = o.rowStart + Math.floor((gi * rows) / groups);
    const r1 = o.rowStart + Math.floor(((gi + 1) * rows) / groups);
    const s = new Float64Array(L);
    for (let r = r0; r < r1; r++) for (let i = 0; i < L; i++) s[i] += field[r * width + o.colStart + i];
    detrendQuadratic(s);
    out.push(s);
  }
  return out;
}

function detrendQuadratic(s: Float64Array): void {
  const n = s.length;
  if (n < 3) return;
  // least squares on t ∈ [−1, 1] with the orthogonal basis 1, t, t² − mean(t²)
  let m0 = 0;
  let m1 = 0;
  let m2 = 0;
  let t2m = 0;
  for (let i = 0; i < n; i++) {
    const t = (2 * i) / (n - 1) - 1;
    t2m += t * t;
  }
  t2m /= n;
  let n1 = 0;
  let n2 = 0;
  for (let i = 0; i < n; i++) {
    const t = (2 * i) / (n - 1) - 1;
    const q = t * t - t2m;
    m0 += s[i];
    m1 += s[i] * t;
    m2 += s[i] * q;
    n1 += t * t;
    n2 += q * q;
  }
  m0 /= n;
  m1 /= n1;
  m2 = n2 > 0 ? m2 / n2 : 0;
  for (let i = 0; i < n; i++) {
    const t = (2 * i) / (n - 1) - 1;
    s[i] -= m0 + m1 * t + m2 * (t * t - t2m);
  }
}

function decimate(s: Float64Array, d: number): Float64Array {
  const n = Math.floor(s.length / d);
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    let a = 0;
    for (let k = 0; k < d; k++) a += s[i * d + k];
    out[i] = a / d;
  }
  return out;
}

/** Normalised autocorrelation at integer lag τ, summed over all signals. */
function corrAt(sig: Float64Array[], tau: number): number {
  let sxy = 0;
  let sxx = 0;
  let syy = 0;
  for (const s of sig) {
    const n = s.length - tau;
    for (let i = 0; i < n; i++) {
      const a = s[i];
      const b = s[i + tau];
      sxy += a * b;
      sxx += a * a;
      syy += b * b;
    }
  }
  return sxx > 0 && syy > 0 ? sxy / Math.sqrt(sxx * syy) : 0;
}

/** Parabolic vertex offset (−½..½) through three samples around a maximum. */
function vertex(a: number, b: number, c: number): number {
  const d = a - 2 * b + c;
  return d < 0 ? Math.max(-0.5, Math.min(0.5, (0.5 * (a - c)) / d)) : 0;
}

/** Best lag near `guess` (± span) at full resolution, with its sub-pixel vertex. */
function refinePeak(sig: Float64Array[], guess: number, span: number, maxLag: number): { lag: number; r: number } {
  let best = -2;
  let bestTau = Math.round(guess);
  const lo = Math.max(1, Math.floor(guess - span));
  const hi = Math.min(maxLag, Math.ceil(guess + span));
  const rs = new Map<number, number>();
  for (let t = lo; t <= hi; t++) {
    const r = corrAt(sig, t);
    rs.set(t, r);
    if (r > best) {
      best = r;
      bestTau = t;
    }
  }
  const a = rs.get(bestTau - 1) ?? corrAt(sig, bestTau - 1);
  const c = rs.get(bestTau + 1) ?? corrAt(sig, bestTau + 1);
  return { lag: bestTau + vertex(a, best, c), r: best };
}

export function findRepeatPeriod(field: Float32Array, width: number, o: RepeatPeriodOptions): RepeatPeriod {
  const full = signals(field, width, o);
  const L = o.colEnd - o.colStart;
  const maxLag = Math.max(2, Math.min(o.maxLag, Math.floor(L * 0.75)));
  const minLag = Math.max(2, Math.min(o.minLag, maxLag - 1));
  const d = Math.max(1, Math.ceil(L / COARSE_LENGTH));
  const coarse = d > 1 ? full.map((s) => decimate(s, d)) : full;
  const lo = Math.max(1, Math.floor(minLag / d));
  const hi = Math.max(lo + 2, Math.floor(maxLag / d));
  const r = new Float64Array(hi + 2);
  for (let t = Math.max(1, lo - 1); t <= hi + 1; t++) r[t] = corrAt(coarse, t);
  // local maxima in the search range; the global best sets what "strong" means
  const peaks: { t: number; r: number }[] = [];
  for (let t = lo; t <= hi; t++) if (r[t] >= r[t - 1] && r[t] > r[t + 1] && r[t] > 0) peaks.push({ t, r: r[t] });
  if (peaks.length === 0) return { period: maxLag, strength: 0, multiples: 0 };
  const rMax = Math.max(...peaks.map((p) => p.r));
  const first = peaks.find((p) => p.r >= 0.8 * rMax) ?? peaks[0];
  const p1 = refinePeak(full, first.t * d, d + 1, maxLag);
  // multiples 2P, 3P, … that are themselves strong peaks tighten the estimate
  let num = p1.lag;
  let den = 1;
  let multiples = 1;
  for (let m = 2; m * p1.lag <= maxLag; m++) {
    const pk = refinePeak(full, m * (num / den), Math.max(2, 0.08 * p1.lag), maxLag);
    if (pk.r < 0.7 * p1.r) break;
    num += m * pk.lag;
    den += m * m;
    multiples++;
  }
  return { period: num / den, strength: p1.r, multiples };
}
