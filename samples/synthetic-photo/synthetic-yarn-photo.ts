/**
 * Seeded synthetic "phone photos" of one real yarn lying straight across a plain background,
 * with exact ground truth — test inputs for the photo → maps pipeline of §3.1–3.2 of the
 * fuzzy-yarn paper (find the yarn, binarize with T, find the minimal repeat unit, Eq. 1–4
 * core diameter) and sample photos for the UI.
 *
 * Model, in yarn-local coordinates (a along the axis, b across; rotated by angleDeg about the
 * photo centre, pixel (x, y) has its centre at (x + 0.5, y + 0.5)):
 *  - core: a band of exactly coreDiameterPx, fully opaque, shaded as a cylinder of `plies`
 *    helical plies (rounded tubes, dark grooves, fibre striations, soft light and a fibre
 *    sheen). It is rendered once into a tile one twist period long, seamless along a, and
 *    sampled at a mod periodPx, so the core repeats exactly every periodPx (and its minimal
 *    period is periodPx: the plies are identical and shifted by one period each);
 *  - hairs: anti-aliased curved strokes rooted at the core edge, path length ≤ the fuzz cap
 *    fuzzLength·coreDiameterPx, so nothing reaches farther than coreDiameterPx/2 + cap;
 *    plus a faint fibre haze fading to zero at the cap;
 *  - bouclé: loops of twisted fibre bundles leaving and re-entering the core edge, with their
 *    soft shadows, all within one core diameter of the edge (truth.fuzzLengthPx is then ≥ D);
 *  - background grain, a soft contact shadow inside the fuzz envelope, a slight lens blur,
 *    uneven illumination (vignette + linear ramp, multiplicative on everything), Gaussian
 *    sensor noise, clamp, then an optional JPEG round trip through jpeg-js.
 * Compositing is in linear light; all randomness comes from createRng, split per layer.
 * This file composes the scene; the layers are drawn by core-tile.ts, background-grain.ts,
 * hairs.ts and boucle-loops.ts (through stroke-layer.ts), finished by photo-finish.ts.
 */
import { decode as decodeJpeg } from 'jpeg-js';
import type { RgbaImage } from '../../src/yarn/appearance';
import { makeGrainTile, makeOctaves } from './background-grain';
import { LOOP_MAX_HEIGHT, drawLoops } from './boucle-loops';
import { buildCoreTile } from './core-tile';
import { drawHairs } from './hairs';
import { blurRows121, defocusAndShake, encodeJpegBytes } from './photo-finish';
import { LIGHT_PHOTO, LIN_TO_SRGB, layerRng, srgbToLinear, type Rgb } from './photo-light';
import { DARK_BACKGROUND, LIGHT_BACKGROUND, SYNTHETIC_PHOTO_DEFAULTS, validate, type SyntheticYarnPhoto, type SyntheticYarnPhotoOptions, type SyntheticYarnPhotoTruth } from './photo-options';
import { neighbourLayer } from './neighbours';
import { StrokeLayer, type Frame } from './stroke-layer';

export { SAMPLE_YARNS, SYNTHETIC_PHOTO_DEFAULTS, type SyntheticYarnPhoto, type SyntheticYarnPhotoOptions, type SyntheticYarnPhotoTruth } from './photo-options';

export function syntheticYarnPhoto(options: Partial<SyntheticYarnPhotoOptions> = {}): SyntheticYarnPhoto {
  const o: SyntheticYarnPhotoOptions = { ...SYNTHETIC_PHOTO_DEFAULTS, ...options };
  if (options.backgroundColor === undefined) o.backgroundColor = o.background === 'dark' ? DARK_BACKGROUND : LIGHT_BACKGROUND;
  validate(o);
  const W = o.width;
  const H = o.height;
  const D = o.coreDiameterPx;
  const R = D / 2;
  const P = o.twistPeriodPx;
  const th = (o.angleDeg * Math.PI) / 180;
  // axis u (counter-clockwise from +x on screen, y down), across n
  const F: Frame = { cx: W / 2, cy: H / 2, ux: Math.cos(th), uy: -Math.sin(th), nx: Math.sin(th), ny: Math.cos(th) };
  const cap = o.fuzzLength * D;
  const envelope = Math.max(cap, o.boucle > 0 ? LOOP_MAX_HEIGHT * D : 0);
  const halfLen = Math.min(Math.abs(F.ux) > 1e-12 ? W / 2 / Math.abs(F.ux) : Infinity, Math.abs(F.uy) > 1e-12 ? H / 2 / Math.abs(F.uy) : Infinity);
  const truth: SyntheticYarnPhotoTruth = {
    coreDiameterPx: D,
    periodPx: P,
    angleDeg: o.angleDeg,
    center: [W / 2, H / 2],
    fuzzLengthPx: envelope,
    yarnLengthPx: 2 * halfLen,
  };

  // key light in yarn-local (a, b, z)
  const Ly: Rgb = [LIGHT_PHOTO[0] * F.ux + LIGHT_PHOTO[1] * F.uy, LIGHT_PHOTO[0] * F.nx + LIGHT_PHOTO[1] * F.ny, LIGHT_PHOTO[2]];
  const tile = buildCoreTile(o, layerRng(o.seed, 1), Ly);

  // background grain
  const grng = layerRng(o.seed, 2);
  const dark = o.background === 'dark';
  // light: paper (cloudy blotches, fibre-scale grain); dark: cloth (fine weave + grain)
  const octaves = makeOctaves(grng, W, H, dark ? [[70, 0.35]] : [[110, 0.4]]);
  const grainN = Math.max(W, H) > 512 ? 512 : 256;
  const grainTile = makeGrainTile(
    grng,
    grainN,
    dark
      ? [
          [9, 0.25],
          [1.6, 0.4],
        ]
      : [
          [26, 0.3],
          [6.4, 0.25],
          [1.7, 0.35],
        ],
  );
  const grain = o.backgroundTexture * (dark ? 0.14 : 0.05);
  const weaveAmp = dark ? o.backgroundTexture * 0.12 : 0;
  const weavePitch = grng.range(5, 7.5);
  const weaveRot = grng.range(-0.2, 0.2);
  // cos(k·x + l·y) = cos(kx)cos(ly) − sin(kx)sin(ly): per-column and per-row tables
  const kw = (2 * Math.PI) / weavePitch;
  const k1x = kw * Math.cos(weaveRot);
  const k1y = kw * Math.sin(weaveRot);
  const k2x = -kw * Math.sin(weaveRot);
  const k2y = kw * Math.cos(weaveRot);
  const c1x = new Float32Array(W);
  const s1x = new Float32Array(W);
  const c2x = new Float32Array(W);
  const s2x = new Float32Array(W);
  for (let x = 0; x < W; x++) {
    c1x[x] = Math.cos(k1x * x);
    s1x[x] = Math.sin(k1x * x);
    c2x[x] = Math.cos(k2x * x);
    s2x[x] = Math.sin(k2x * x);
  }

  // contact shadow: soft, on the side away from the light, inside the fuzz envelope
  const shadowReach = Math.min(0.3 * D, cap);
  const shadowSide = Ly[1] > 0 ? -1 : 1;

  const bg = o.backgroundColor.map(srgbToLinear) as Rgb;

  // fibre haze: the unresolved mass of fine short fibres near the core of a fuzzy yarn, a
  // translucent yarn-coloured glow fading out to zero at the hair cap, patchy along the yarn
  const hazeAmt = cap >= 2 ? Math.min(0.2, 0.001 * o.fuzzDensity * o.fuzzLength) : 0;
  const yarnLin = o.yarnColor.map(srgbToLinear) as Rgb;
  const hazeCol = yarnLin.map((c) => Math.min(1, c * (dark ? 1.1 : 1))) as Rgb;
  const hazeCell = Math.max(8, 0.9 * D);
  const hazeA0 = -halfLen - 2 * hazeCell;
  const hazeN = Math.ceil((2 * halfLen + 4 * hazeCell) / hazeCell) + 2;
  const hazeTab = new Float32Array(hazeN * 2);
  if (hazeAmt > 0) {
    const hr = layerRng(o.seed, 7);
    for (let i = 0; i < hazeTab.length; i++) hazeTab[i] = hr.range(0.5, 1.3);
  }
  const buf = new Float32Array(W * H * 3);
  const { na, nb, rgb: trgb } = tile;
  const rowG = new Float32Array(W);
  const envelopeIn = R + Math.max(shadowReach, hazeAmt > 0 ? cap : 0);
  // what lies beside the yarn, behind it: it stands in for the background where it covers it
  const beside = o.neighbours.length > 0 ? neighbourLayer(o.neighbours, Ly) : null;
  const under = new Float64Array(3);
  for (let y = 0; y < H; y++) {
    // background grain for this row, one tight loop per octave
    rowG.fill(0);
    for (const oc of octaves) {
      const v = (y + 0.5) / oc.cell;
      const iy = Math.floor(v);
      let ty = v - iy;
      ty = ty * ty * (3 - 2 * ty);
      const gr = oc.grid;
      const o0 = iy * oc.gw;
      const o1 = o0 + oc.gw;
      const ix = oc.ix;
      const tx = oc.tx;
      const amp = oc.amp * grain;
      for (let x = 0; x < W; x++) {
        const i = ix[x];
        const t = tx[x];
        const top = gr[o0 + i] + (gr[o0 + i + 1] - gr[o0 + i]) * t;
        const bot = gr[o1 + i] + (gr[o1 + i + 1] - gr[o1 + i]) * t;
        rowG[x] += amp * (top + (bot - top) * ty);
      }
    }
    const gt = (y % grainN) * grainN;
    const gm = grainN - 1;
    for (let x = 0; x < W; x++) rowG[x] += grain * grainTile[gt + (x & gm)];
    if (weaveAmp > 0) {
      const c1y = Math.cos(k1y * y);
      const s1y = Math.sin(k1y * y);
      const c2y = Math.cos(k2y * y);
      const s2y = Math.sin(k2y * y);
      for (let x = 0; x < W; x++) {
        const wv = (c1x[x] * c1y - s1x[x] * s1y) * (c2x[x] * c2y - s2x[x] * s2y);
        const g = rowG[x];
        rowG[x] = (1 + g) * (1 + weaveAmp * wv * (0.6 + (0.4 * g) / Math.max(grain, 1e-6))) - 1;
      }
    }
    const dy = y + 0.5 - F.cy;
    const dx0 = 0.5 - F.cx;
    let a = dx0 * F.ux + dy * F.uy;
    let b = dx0 * F.nx + dy * F.ny;
    let p3 = y * W * 3;
    for (let x = 0; x < W; x++, a += F.ux, b += F.nx, p3 += 3) {
      const ab = b < 0 ? -b : b;
      const m = 1 + rowG[x];
      under[0] = bg[0] * m;
      under[1] = bg[1] * m;
      under[2] = bg[2] * m;
      if (beside !== null && ab < beside.reach) beside.shade(a, b, under);
      if (ab >= envelopeIn + 0.5) {
        buf[p3] = under[0];
        buf[p3 + 1] = under[1];
        buf[p3 + 2] = under[2];
        continue;
      }
      const coreCov = ab < R + 0.5 ? Math.min(1, R + 0.5 - ab) : 0;
      let r = 0;
      let g = 0;
      let bl = 0;
      if (coreCov < 1) {
        let mm = 1;
        if (shadowReach > 1 && ab < R + shadowReach) {
          const d = 1 - Math.max(0, ab - R) / shadowReach;
          const depth = (b > 0 ? 1 : -1) === shadowSide ? 0.16 : 0.05;
          mm *= 1 - depth * d * d;
        }
        r = under[0] * mm;
        g = under[1] * mm;
        bl = under[2] * mm;
        if (hazeAmt > 0 && ab < R + cap) {
          const d = Math.max(0, ab - R) / cap;
          let u = (a - hazeA0) / hazeCell;
          u = u < 0 ? 0 : u > hazeN - 2 ? hazeN - 2 : u;
          const ui = Math.floor(u);
          const uf = u - ui;
          const o2 = ui * 2 + (b > 0 ? 1 : 0);
          const patch = hazeTab[o2] + (hazeTab[o2 + 2] - hazeTab[o2]) * uf;
          const e = 1 - d;
          const h = hazeAmt * patch * Math.exp(-d * 2.5) * e * e;
          r += (hazeCol[0] - r) * h;
          g += (hazeCol[1] - g) * h;
          bl += (hazeCol[2] - bl) * h;
        }
        const k = 1 - coreCov;
        r *= k;
        g *= k;
        bl *= k;
      }
      if (coreCov > 0) {
        // the core tile, sampled at a mod P: exact period P along the axis
        let aa = ((a - P * Math.floor(a / P)) / P) * na - 0.5;
        if (aa < 0) aa += na;
        let i0 = Math.floor(aa);
        const fa = aa - i0;
        if (i0 >= na) i0 -= na;
        const i1 = i0 + 1 === na ? 0 : i0 + 1;
        let tb = ((b + R) / D) * nb - 0.5;
        tb = tb < 0 ? 0 : tb > nb - 1 ? nb - 1 : tb;
        const j0 = Math.min(nb - 2, Math.floor(tb));
        const fb = tb - j0;
        const o00 = (j0 * na + i0) * 3;
        const o01 = (j0 * na + i1) * 3;
        const o10 = o00 + na * 3;
        const o11 = o01 + na * 3;
        const w00 = (1 - fa) * (1 - fb) * coreCov;
        const w01 = fa * (1 - fb) * coreCov;
        const w10 = (1 - fa) * fb * coreCov;
        const w11 = fa * fb * coreCov;
        r += trgb[o00] * w00 + trgb[o01] * w01 + trgb[o10] * w10 + trgb[o11] * w11;
        g += trgb[o00 + 1] * w00 + trgb[o01 + 1] * w01 + trgb[o10 + 1] * w10 + trgb[o11 + 1] * w11;
        bl += trgb[o00 + 2] * w00 + trgb[o01 + 2] * w01 + trgb[o10 + 2] * w10 + trgb[o11 + 2] * w11;
      }
      buf[p3] = r;
      buf[p3 + 1] = g;
      buf[p3 + 2] = bl;
    }
  }

  // strokes: roots over the visible axis plus a margin so hairs from outside can poke in
  if ((cap >= 2 && o.fuzzDensity > 0) || o.boucle > 0) {
    const layer = new StrokeLayer(W, H, buf);
    const margin = envelope + D;
    drawLoops(o, F, layer, layerRng(o.seed, 3), -halfLen - margin, halfLen + margin, LIGHT_PHOTO);
    drawHairs(o, F, layer, layerRng(o.seed, 4), -halfLen - margin, halfLen + margin);
  }

  // a touch of lens softness, as in any phone photo: separable [1 2 1]/4 blur (the vertical
  // half is folded into the pass below)
  blurRows121(buf, W, H);
  defocusAndShake(buf, W, H, o.defocusPx, o.motionBlurPx);

  // uneven illumination (vignette + linear ramp), sRGB, sensor noise, clamp
  const lrng = layerRng(o.seed, 5);
  const lg = o.lightingGradient;
  const rampAng = lrng.range(0, 2 * Math.PI);
  const rampX = Math.cos(rampAng);
  const rampY = Math.sin(rampAng);
  const rmax = Math.hypot(W / 2, H / 2);
  const vigC = lrng.range(-0.15, 0.15);
  const vigX = W / 2 + vigC * W;
  const vigY = H / 2 + lrng.range(-0.15, 0.15) * H;
  const nrng = layerRng(o.seed, 6);
  const NT = 1 << 16;
  const ntab = new Float32Array(NT);
  for (let i = 0; i < NT; i++) ntab[i] = nrng.normal();
  // luminance-correlated noise, as after a phone's demosaic; per channel σ stays `noise`
  const sL = 0.8 * o.noise;
  const sC = 0.6 * o.noise;
  const out = new Uint8ClampedArray(W * H * 4);
  const colX = new Float32Array(W);
  const rampCol = new Float32Array(W);
  for (let x = 0; x < W; x++) {
    colX[x] = (x + 0.5 - vigX) / rmax;
    rampCol[x] = ((x + 0.5 - W / 2) / rmax) * rampX;
  }
  const vig = 0.42 * lg;
  const rampK = 0.28 * lg;
  for (let y = 0; y < H; y++) {
    const vy = (y + 0.5 - vigY) / rmax;
    const vy2 = vy * vy;
    const ry = ((y + 0.5 - H / 2) / rmax) * rampY;
    let p3 = y * W * 3;
    const up = y > 0 ? -W * 3 : 0;
    const dn = y < H - 1 ? W * 3 : 0;
    let p4 = y * W * 4;
    for (let x = 0; x < W; x++, p3 += 3, p4 += 4) {
      const vx = colX[x];
      const r2 = vx * vx + vy2;
      const light = (1 - vig * r2 * (0.6 + 0.4 * r2)) * (1 + rampK * (rampCol[x] + ry));
      // one draw per pixel: two 16-bit indices into a table of seeded normals
      const u = (nrng.next() * 4294967296) >>> 0;
      const il = u & 0xffff;
      const ic = u >>> 16;
      const nl = sL * ntab[il];
      const l4 = 0.25 * light;
      let v0 = (buf[p3 + up] + 2 * buf[p3] + buf[p3 + dn]) * l4;
      let v1 = (buf[p3 + up + 1] + 2 * buf[p3 + 1] + buf[p3 + dn + 1]) * l4;
      let v2 = (buf[p3 + up + 2] + 2 * buf[p3 + 2] + buf[p3 + dn + 2]) * l4;
      v0 = v0 < 0 ? 0 : v0 > 1 ? 1 : v0;
      v1 = v1 < 0 ? 0 : v1 > 1 ? 1 : v1;
      v2 = v2 < 0 ? 0 : v2 > 1 ? 1 : v2;
      out[p4] = LIN_TO_SRGB[(v0 * 4096 + 0.5) | 0] + nl + sC * ntab[ic];
      out[p4 + 1] = LIN_TO_SRGB[(v1 * 4096 + 0.5) | 0] + nl + sC * ntab[(ic + 21911) & 0xffff];
      out[p4 + 2] = LIN_TO_SRGB[(v2 * 4096 + 0.5) | 0] + nl + sC * ntab[(ic + 43853) & 0xffff];
      out[p4 + 3] = 255;
    }
  }
  let image: RgbaImage = { width: W, height: H, data: out };
  let jpeg: Uint8Array | null = null;
  if (o.jpegQuality !== null) {
    jpeg = encodeJpegBytes(image, Math.round(o.jpegQuality));
    const dec = decodeJpeg(jpeg, { useTArray: true, formatAsRGBA: true });
    image = { width: dec.width, height: dec.height, data: new Uint8ClampedArray(dec.data.buffer, dec.data.byteOffset, dec.data.byteLength) };
  }
  return { image, truth, jpeg };
}
