import type { Rng } from '../../src/image/prng';
import { srgbToLinear, type Rgb } from './photo-light';
import type { SyntheticYarnPhotoOptions } from './photo-options';
import { toPhoto, type Frame, type StrokeLayer } from './stroke-layer';

/** Bouclé loops of a synthetic photo: thick twisted fibre bundles on irregular ¾ circles standing off the core. */

/** loops (and their shadows) stay within this multiple of the core diameter beyond the core edge. */
export const LOOP_MAX_HEIGHT = 1;

export function drawLoops(o: SyntheticYarnPhotoOptions, F: Frame, layer: StrokeLayer, rng: Rng, aMin: number, aMax: number, L: Rgb): void {
  if (o.boucle <= 0) return;
  const D = o.coreDiameterPx;
  const R = D / 2;
  const count = Math.round((o.boucle * (aMax - aMin)) / (0.09 * D));
  const yarn = o.yarnColor.map(srgbToLinear) as Rgb;
  const col: Rgb = [0, 0, 0];
  const black: Rgb = [0, 0, 0];
  const dark = o.background === 'dark';
  // key light in yarn-local (a, b); the shadow falls away from it on the table
  const la = L[0] * F.ux + L[1] * F.uy;
  const lb = L[0] * F.nx + L[1] * F.ny;
  const shA = -la * 0.12 * D;
  const shB = -lb * 0.12 * D;
  const strayLen = Math.max(3, 0.12 * D);
  const limit = LOOP_MAX_HEIGHT * D - Math.hypot(shA, shB) - strayLen - 3;
  const pts: number[] = [];
  const spacing = (2 * (aMax - aMin)) / Math.max(1, count);
  for (let l = 0; l < count; l++) {
    // stratified along each side, so the loops are crowded but not clumped
    const side = l % 2 === 0 ? 1 : -1;
    const ac = aMin + (Math.floor(l / 2) + rng.range(-0.4, 1.4)) * spacing;
    const front = rng.next() < 0.3; // rooted on the face of the core, reaching over its edge
    const rootB = front ? R * rng.range(0.25, 0.8) : R - rng.range(0.03, 0.1) * D;
    const rho = D * (0.12 + 0.24 * Math.pow(rng.next(), 1.5));
    const c = rho * rng.range(0.45, 0.95); // a nearly closed ring standing on the core
    const squash = rng.range(0.75, 1.25);
    const lean = rng.range(-0.7, 0.7);
    const cl = Math.cos(lean);
    const sl = Math.sin(lean);
    const w1 = rng.range(0, 2 * Math.PI);
    const w2 = rng.range(0, 2 * Math.PI);
    const wob = rng.range(0.05, 0.2);
    // the two legs cross at the foot of the loop and dive into the core
    const start = Math.acos(Math.min(1, c / rho)) - rng.range(0.25, 0.6);
    const sweep = 2 * Math.PI - 2 * start;
    const bw = Math.max(3, D * rng.range(0.09, 0.15)); // bundle width, px
    const twists = rng.range(3, 8);
    const tone = Math.exp(0.15 * rng.normal());
    for (let c3 = 0; c3 < 3; c3++) col[c3] = Math.min(1, yarn[c3] * tone);
    // loop centre line in the outward frame (da along a, db outward from rootB)
    const nSteps = Math.max(12, Math.ceil((sweep * rho) / 1.2));
    pts.length = 0;
    let maxDb = 0;
    for (let i = 0; i <= nSteps; i++) {
      const psi = start + (i / nSteps) * sweep;
      const rr = rho * (1 + wob * Math.sin(2 * psi + w1) + 0.5 * wob * Math.sin(3 * psi + w2));
      const da = Math.sin(psi) * rr * squash;
      const db = c - Math.cos(psi) * rr;
      const ra = da * cl - db * sl;
      const rb = da * sl + db * cl;
      pts.push(ra, rb);
      maxDb = Math.max(maxDb, rb);
    }
    // keep the loop (plus half its width) within the envelope
    const reach = rootB - R + maxDb + bw / 2;
    const scale = reach > limit ? Math.max(0.2, (limit - (rootB - R) - bw / 2) / maxDb) : 1;
    const at = (i: number, off: number): [number, number, number, number] => {
      const ra = pts[2 * i] * scale;
      const rb = pts[2 * i + 1] * scale;
      const j = Math.min(nSteps, i + 1);
      const k = Math.max(0, i - 1);
      let ta = pts[2 * j] - pts[2 * k];
      let tb = pts[2 * j + 1] - pts[2 * k + 1];
      const tn = Math.hypot(ta, tb) || 1;
      ta /= tn;
      tb /= tn;
      // offset across the bundle, perpendicular to the centre line
      return [ac + ra - tb * off, side * (rootB + rb + ta * off), -tb, ta];
    };
    if (!dark) {
      // soft shadow of the standing loop on the table (and on the core)
      for (let i = 1; i <= nSteps; i++) {
        const [a0, b0] = at(i - 1, 0);
        const [a1, b1] = at(i, 0);
        const p0 = toPhoto(F, a0 + shA, b0 + shB);
        const p1 = toPhoto(F, a1 + shA, b1 + shB);
        layer.segment(p0[0], p0[1], p1[0], p1[1], bw + 3, 0.22, 1);
      }
      layer.flush(black);
    }
    // the bundle: side-by-side strands shaded as a tube, with the effect yarn's twist stripes
    const strands = Math.max(3, Math.ceil(bw / 0.8));
    for (let st = 0; st < strands; st++) {
      const u = (st + 0.5) / strands; // 0..1 across the bundle
      const off = (u - 0.5) * bw;
      const ou = 2 * u - 1;
      const nz = Math.sqrt(Math.max(0, 1 - ou * ou));
      let prev: [number, number] | null = null;
      for (let i = 0; i <= nSteps; i++) {
        const [a, b, na, nb] = at(i, off);
        const p = toPhoto(F, a, b);
        if (prev) {
          const ndl = ou * (na * la + side * nb * lb) + nz * L[2];
          const stripe = 0.82 + 0.18 * Math.sin(2 * Math.PI * (twists * (i / nSteps) + 0.8 * ou));
          const sh = (0.38 + 0.85 * Math.max(0, ndl)) * stripe * (0.7 + 0.3 * nz);
          layer.segment(prev[0], prev[1], p[0], p[1], 1.3, 0.95, sh);
        }
        prev = p;
      }
    }
    layer.flush(col);
    // stray fibres splaying from the bundle
    const strays = 3 + rng.int(6);
    for (let f = 0; f < strays; f++) {
      const i = 1 + rng.int(nSteps - 1);
      const [a, b, na, nb] = at(i, rng.range(-0.5, 0.5) * bw);
      const dirA = na + rng.range(-0.8, 0.8);
      const dirB = side * nb + rng.range(-0.8, 0.8);
      const dn = Math.hypot(dirA, dirB) || 1;
      const len = rng.range(0.3, 1) * strayLen;
      let [x0, y0] = toPhoto(F, a, b);
      const curl = rng.range(-0.08, 0.08);
      let da = dirA / dn;
      let db = dirB / dn;
      let pa = a;
      let pb = b;
      for (let sArc = 0; sArc < len; sArc += 1.5) {
        const ca = Math.cos(curl * 1.5);
        const sa = Math.sin(curl * 1.5);
        [da, db] = [da * ca - db * sa, da * sa + db * ca];
        pa += da * 1.5;
        pb += db * 1.5;
        const [x1, y1] = toPhoto(F, pa, pb);
        layer.segment(x0, y0, x1, y1, 0.8, 0.7 * (1 - sArc / len), 1);
        x0 = x1;
        y0 = y1;
      }
      layer.flush(col);
    }
  }
}
