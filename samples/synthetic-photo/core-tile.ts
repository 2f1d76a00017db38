import type { Rng } from '../../src/image/prng';
import { srgbToLinear, type Rgb } from './photo-light';
import type { SyntheticYarnPhotoOptions } from './photo-options';
import { capsuleCoverage } from './stroke-layer';

/** The core of a synthetic photo: one seamless tile, one twist period long, of helical plies. */

export interface CoreTile {
  na: number;
  nb: number;
  rgb: Float32Array;
}

/** One anti-aliased fibre segment into the tile's brightness/hue buffers, wrapping in a. */
function splatTile(
  mul: Float32Array,
  hue: Float32Array,
  na: number,
  nb: number,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  w: number,
  alpha: number,
  tone: number,
  hr: number,
  hg: number,
  hb: number,
): void {
  const r = w / 2 + 1;
  const xa = Math.floor(Math.min(x0, x1) - r);
  const xb = Math.ceil(Math.max(x0, x1) + r);
  const ya = Math.max(0, Math.floor(Math.min(y0, y1) - r));
  const yb = Math.min(nb - 1, Math.ceil(Math.max(y0, y1) + r));
  const dx = x1 - x0;
  const dy = y1 - y0;
  const dd = dx * dx + dy * dy || 1e-9;
  const edge = 0.5 + w / 2;
  for (let y = ya; y <= yb; y++) {
    const py = y + 0.5 - y0;
    for (let x = xa; x <= xb; x++) {
      let c = capsuleCoverage(x + 0.5 - x0, py, dx, dy, dd, edge);
      if (c <= 0) continue;
      if (c > 1) c = 1;
      c *= alpha;
      const p = y * na + (((x % na) + na) % na);
      mul[p] += (tone - mul[p]) * c;
      hue[p * 3] += (hr - hue[p * 3]) * c;
      hue[p * 3 + 1] += (hg - hue[p * 3 + 1]) * c;
      hue[p * 3 + 2] += (hb - hue[p * 3 + 2]) * c;
    }
  }
}

/**
 * Renders the core over a ∈ [0, P), b ∈ [−R, R] at 2 samples per px (1 for big cores). All of it is a
 * function of the ply coordinate s = σ·k·θ/2π + a/P (θ = asin(b/R) on the cylinder), which
 * advances by exactly one ply per period, of a/P through integer frequencies, or is drawn
 * with wrap-around in a (the fibre strokes), so the tile is seamless and the photo's core
 * repeats every P. The plies are identical, so the minimal period is P, not P/k.
 */
export function buildCoreTile(o: SyntheticYarnPhotoOptions, rng: Rng, L: Rgb): CoreTile {
  const P = o.twistPeriodPx;
  const D = o.coreDiameterPx;
  const R = D / 2;
  const k = o.plies;
  const S = D > 120 ? 1 : 2; // samples per px; big cores are sharp enough at 1
  const na = Math.max(16, Math.round(P * S));
  const nb = Math.max(8, Math.ceil(D * S));
  const pxA = P / na; // px per texel along a
  const pxB = D / nb;
  const n = na * nb;
  const sigma = rng.next() < 0.5 ? 1 : -1; // S or Z plying
  const albedo = o.yarnColor.map(srgbToLinear) as Rgb;

  // ply geometry: ds/da and ds/d(arc) on the cylinder surface
  const dsA = 1 / P;
  const dsArc = (sigma * k) / (2 * Math.PI * R);
  // fibres: φ = m·f − a/P (f = frac s) lies between the ply direction and the axis, as on a
  // balanced plied yarn where the ply twist partly undoes the singles twist
  const m = 2;
  const dphA = (m - 1) / P;
  const plyAngle = Math.atan(Math.abs(dsArc) / dsA);
  const nFib = Math.max(6, Math.round((P * Math.sin(plyAngle)) / (m * 2.6)));
  const fibTone = new Float32Array(nFib);
  for (let i = 0; i < nFib; i++) fibTone[i] = Math.max(0.75, Math.min(1.25, 1 + 0.1 * rng.normal()));
  // slow periodic mottling: a seeded sum of sines with periods P/j, tilted across the yarn
  const mot: { j: number; amp: number; ph: number; kb: number }[] = [];
  for (let j = 1; j <= 5; j++) mot.push({ j, amp: (0.06 * rng.range(0.4, 1)) / Math.sqrt(j), ph: rng.next(), kb: rng.range(-3, 3) });

  const haze = Math.min(1, o.fuzzLength / 2.2); // fuzzy yarns hide their ply grooves under fibres
  const groove = o.grooveDepth ?? (k === 1 ? 0.25 : 0.55) * (1 - 0.5 * haze);
  const tiltAmt = (k === 1 ? 0.4 : 0.8) * (1 - 0.4 * haze);
  const sheen = 0.05 + 0.07 * haze;
  const H: Rgb = [L[0], L[1], L[2] + 1];
  const hn = Math.hypot(H[0], H[1], H[2]);
  for (let c = 0; c < 3; c++) H[c] /= hn;

  const base = new Float32Array(n); // lit shade
  const spec = new Float32Array(n);
  const plyS = new Float32Array(n); // ply coordinate s at the texel (unwrapped over the tile)
  const rowDir = new Float32Array(nb * 2); // projected fibre direction per row, in texels
  for (let j = 0; j < nb; j++) {
    const b = -R + (j + 0.5) * pxB;
    const v = Math.max(-0.999, Math.min(0.999, b / R));
    const theta = Math.asin(v);
    const cz = Math.sqrt(1 - v * v);
    // (on a braid's far half the strands run the other way)
    const dsArcRow = o.braid && v < 0 ? -dsArc : dsArc;
    const dphArcRow = m * dsArcRow;
    // surface tangents: along a, and along the circumference (b, z) = R(sin θ, cos θ)
    const tb = cz;
    const tz = -v;
    let esA = dsA;
    let esB = dsArcRow * tb;
    let esZ = dsArcRow * tz;
    const esN = Math.hypot(esA, esB, esZ);
    esA /= esN;
    esB /= esN;
    esZ /= esN;
    let tA = -dphArcRow;
    let tB = dphA * tb;
    let tZ = dphA * tz;
    const tN = Math.hypot(tA, tB, tZ);
    tA /= tN;
    tB /= tN;
    tZ /= tN;
    const dA = tA / pxA;
    const dB = tB / pxB;
    const dn = Math.hypot(dA, dB) || 1;
    rowDir[2 * j] = (sigma * dA) / dn;
    rowDir[2 * j + 1] = (sigma * dB) / dn;
    // Kajiya–Kay sheen along the fibres
    const th = tA * H[0] + tB * H[1] + tZ * H[2];
    const sp = sheen * Math.pow(Math.sqrt(Math.max(0, 1 - th * th)), 30) * Math.sqrt(cz);
    // (a braid: the far half's strands lean the other way, a chevron at the axis; s stays
    // continuous across it, so the tile is still seamless and repeats every P)
    const sTheta = (sigma * k * (o.braid ? Math.abs(theta) : theta)) / (2 * Math.PI);
    for (let i = 0; i < na; i++) {
      const t = (i + 0.5) / na; // a / P
      const s = sTheta + t;
      const f = s - Math.floor(s);
      const x = 2 * f - 1;
      const hp = Math.sqrt(Math.max(0, 1 - x * x));
      // rounded ply: the normal tilts across the ply
      const tilt = (tiltAmt * x) / Math.sqrt(1 - 0.75 * x * x);
      let nA = tilt * esA;
      let nB = v + tilt * esB;
      let nZ = cz + tilt * esZ;
      const nn = Math.hypot(nA, nB, nZ);
      nA /= nn;
      nB /= nn;
      nZ /= nn;
      const ndl = nA * L[0] + nB * L[1] + nZ * L[2];
      const diffuse = Math.max(0, (ndl + 0.4) / 1.4);
      const ao = 1 - groove * Math.pow(1 - hp, 2.2);
      // fine striation from a per-fibre table (φ periodic, so seamless)
      let ph = m * f - t;
      ph -= Math.floor(ph);
      const fu = ph * nFib;
      const fi = Math.floor(fu) % nFib;
      const w = fu - Math.floor(fu);
      const ws = w * w * (3 - 2 * w);
      const tone = fibTone[fi] + (fibTone[(fi + 1) % nFib] - fibTone[fi]) * ws;
      let mottle = 1;
      for (const q of mot) mottle += q.amp * Math.sin(2 * Math.PI * (q.j * t + q.ph + q.kb * v));
      const p = j * na + i;
      base[p] = (0.36 * ao + 0.8 * diffuse * (0.4 + 0.6 * ao)) * tone * mottle;
      spec[p] = sp * ao * hp;
      plyS[p] = s;
    }
  }

  // surface fibres: short strokes along the fibre direction, each within one ply, drawn with
  // wrap-around in a; they set a brightness multiplier and a slight hue
  const mul = new Float32Array(n).fill(1);
  const hue = new Float32Array(n * 3).fill(1);
  // about three layers of fibres over the tile
  const maxLen = Math.max(8, 0.4 * Math.min(P, D));
  const count = Math.round((3 * P * D) / (((6 + maxLen) / 2) * 0.85));
  for (let q = 0; q < count; q++) {
    let ti = rng.range(0, na);
    let tj = rng.range(0, nb);
    const j0 = Math.min(nb - 1, Math.floor(tj));
    const i0 = Math.floor(ti) % na;
    const s0 = plyS[j0 * na + i0];
    const ply = Math.floor(s0);
    const len = rng.range(6, maxLen) / pxA; // texels (≈ along a)
    const tone = Math.exp(0.22 * rng.normal());
    const hr = 1 + 0.04 * rng.normal();
    const hg = 1 + 0.04 * rng.normal();
    const hb = 1 + 0.04 * rng.normal();
    const alpha = rng.range(0.25, 0.6);
    const width = rng.range(0.5, 1.2) * S; // texels
    const wob = rng.range(-0.15, 0.15);
    const dir = rng.next() < 0.5 ? 1 : -1;
    // ti stays unwrapped: s(ti + na) = s(ti) + 1
    const step = 1.5 * S;
    for (let st = 0; st < len; st += step) {
      const jj = Math.min(nb - 1, Math.max(0, Math.floor(tj)));
      const ni = ti + rowDir[2 * jj] * dir * step;
      const nj = tj + (rowDir[2 * jj + 1] * dir + wob * 0.2) * step;
      if (nj < 0 || nj >= nb) break;
      const fi = Math.floor(ni);
      const wrap = Math.floor(fi / na);
      if (Math.floor(plyS[Math.floor(nj) * na + (fi - wrap * na)] + wrap) !== ply) break; // stay on its ply
      splatTile(mul, hue, na, nb, ti, tj, ni, nj, width, alpha * (1 - (st / len) ** 2), tone, hr, hg, hb);
      ti = ni;
      tj = nj;
    }
  }

  const rgb = new Float32Array(n * 3);
  for (let p = 0; p < n; p++) {
    const sh = base[p] * mul[p];
    for (let c = 0; c < 3; c++) rgb[p * 3 + c] = Math.min(1, albedo[c] * hue[p * 3 + c] * sh + spec[p]);
  }
  return { na, nb, rgb };
}
