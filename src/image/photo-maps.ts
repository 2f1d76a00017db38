/**
 * The PBR maps of a yarn photo's repeat unit (§3.1 and §5.1 of the fuzzy-yarn paper: albedo,
 * opacity, roughness, metalness, height, normal, AO). The seamless tile (seamless-tile.ts) is
 * sampled from the rotated band into power-of-two maps: x along the yarn (wrapping), y across
 * with the core centred, as every YarnAppearance expects (see yarn/appearance.ts).
 *  - opacity: the soft coverage of yarn-opacity.ts;
 *  - albedo: the yarn's own colour with the background un-mixed out of partly covered pixels
 *    (I = α·Y + (1 − α)·B in linear light), so the fuzz keeps its colour on any background;
 *  - height: a cylinder across the core plus the photo's shading detail (ply grooves are
 *    darker, hence lower), low fuzz; normal and AO follow from height.
 */
import type { RgbaImage, YarnMaps } from '../yarn/appearance';
import {
  albedoImage,
  ambientOcclusionFromHeight,
  grayImage,
  heightToNormalMap,
  metalnessMap,
  opacityImage,
  roughnessMap,
  smoothBlur,
} from './pbr-maps';
import { backgroundRow, type Band } from './rotate-crop';
import { seamSample, type SeamPlan, type SeamSample } from './seamless-tile';

export interface TileLayout {
  plan: SeamPlan;
  /** band row (fractional) of the tile's top edge and the tile's height in band rows. */
  rowTop: number;
  rows: number;
  /** core centre row and core diameter in band rows. */
  coreCenterRow: number;
  coreDiameterRows: number;
  /** texture size (powers of two). */
  width: number;
  height: number;
}

export interface TileFields {
  width: number;
  height: number;
  alpha: Float32Array;
  /** un-mixed linear yarn colour, 3 per pixel. */
  rgb: Float32Array;
  /** 1 on the core, 0 in the fuzz, soft over about a texel. */
  coreWeight: Float32Array;
  heightField: Float32Array;
  meanColor: [number, number, number];
}

/** The nearest power of two to x, clamped to [lo, hi]. */
export function powerOfTwo(x: number, lo: number, hi: number): number {
  const p = Math.pow(2, Math.round(Math.log2(Math.max(1, x))));
  return Math.max(lo, Math.min(hi, p));
}

/**
 * Per band pixel: premultiplied linear yarn colour (observed minus the background showing
 * through, I − (1 − α)·B), which mixes linearly under resampling and cross-fading.
 */
export function premultipliedYarnColour(band: Band, alpha: Float32Array): Float32Array {
  const { width, height } = band;
  const out = new Float32Array(width * height * 3);
  const bg = new Float32Array(width * 3);
  for (let j = 0; j < height; j++) {
    backgroundRow(band, j, bg);
    for (let x = 0; x < width; x++) {
      const i = j * width + x;
      const a = alpha[i];
      if (a <= 0) continue;
      const k = 1 - a;
      // band samples and background are linear light on the 0..255 scale
      out[i * 3] = Math.max(0, (band.r[i] - k * bg[x * 3]) / 255);
      out[i * 3 + 1] = Math.max(0, (band.g[i] - k * bg[x * 3 + 1]) / 255);
      out[i * 3 + 2] = Math.max(0, (band.b[i] - k * bg[x * 3 + 2]) / 255);
    }
  }
  return out;
}

/** Bilinear read of plane `f` (stride `ch`, channel `c`) at fractional band (x, y), clamped. */
function bilinear(f: Float32Array, w: number, h: number, x: number, y: number, ch: number, c: number): number {
  const xx = x < 0 ? 0 : x > w - 1 ? w - 1 : x;
  const yy = y < 0 ? 0 : y > h - 1 ? h - 1 : y;
  const x0 = Math.min(w - 2, xx | 0);
  const y0 = Math.min(h - 2, yy | 0);
  const fx = xx - x0;
  const fy = yy - y0;
  const i = y0 * w + x0;
  const a = f[i * ch + c] + (f[(i + 1) * ch + c] - f[i * ch + c]) * fx;
  const b = f[(i + w) * ch + c] + (f[(i + w + 1) * ch + c] - f[(i + w) * ch + c]) * fx;
  return a + (b - a) * fy;
}

/**
 * Samples the tile from the band: each texel averages a few bilinear taps when the band is
 * larger than the texture (no aliasing), and the first plan.fade columns blend the two ends.
 */
export function sampleTile(band: Band, alpha: Float32Array, premul: Float32Array, layout: TileLayout): TileFields {
  const { width: W, height: H, plan } = layout;
  const bw = band.width;
  const bh = band.height;
  const sx = plan.length / W;
  const sy = layout.rows / H;
  const nx = Math.max(1, Math.ceil(sx - 0.25));
  const ny = Math.max(1, Math.ceil(sy - 0.25));
  const taps = nx * ny;
  const a = new Float32Array(W * H);
  const p = new Float32Array(W * H * 3);
  const s: SeamSample = { ua: 0, ub: 0, w: 1 };
  for (let i = 0; i < W; i++) {
    for (let tx = 0; tx < nx; tx++) {
      const t = (i + (tx + 0.5) / nx) * sx;
      seamSample(plan, t, s);
      // band column k is centred on k + ½: position x reads column x − ½
      const xa = s.ua - 0.5;
      const xb = s.ub - 0.5;
      for (let j = 0; j < H; j++) {
        const o = j * W + i;
        for (let ty = 0; ty < ny; ty++) {
          const y = layout.rowTop + (j + (ty + 0.5) / ny) * sy - 0.5;
          let av = bilinear(alpha, bw, bh, xa, y, 1, 0);
          let r = bilinear(premul, bw, bh, xa, y, 3, 0);
          let g = bilinear(premul, bw, bh, xa, y, 3, 1);
          let b = bilinear(premul, bw, bh, xa, y, 3, 2);
          if (s.w < 1) {
            const k = 1 - s.w;
            av = s.w * av + k * bilinear(alpha, bw, bh, xb, y, 1, 0);
            r = s.w * r + k * bilinear(premul, bw, bh, xb, y, 3, 0);
            g = s.w * g + k * bilinear(premul, bw, bh, xb, y, 3, 1);
            b = s.w * b + k * bilinear(premul, bw, bh, xb, y, 3, 2);
          }
          a[o] += av / taps;
          p[o * 3] += r / taps;
          p[o * 3 + 1] += g / taps;
          p[o * 3 + 2] += b / taps;
        }
      }
    }
  }
  // the outermost rows fade to transparent so the ribbon's edge never shows a cut hair
  const taper = Math.max(1, Math.round(0.02 * H));
  for (let j = 0; j < taper; j++) {
    const k = (j + 0.5) / taper;
    for (let i = 0; i < W; i++) {
      for (const o of [j * W + i, (H - 1 - j) * W + i]) {
        a[o] *= k;
        p[o * 3] *= k;
        p[o * 3 + 1] *= k;
        p[o * 3 + 2] *= k;
      }
    }
  }
  // mean colour of the solid yarn (opacity-weighted), then a regularised un-premultiply:
  // (P + ε·mean)/(α + ε) tends to the mean colour where a pixel is hardly covered
  let sr = 0;
  let sg = 0;
  let sb = 0;
  let sa = 0;
  for (let o = 0; o < W * H; o++) {
    const w = a[o] * a[o];
    sr += p[o * 3] * a[o];
    sg += p[o * 3 + 1] * a[o];
    sb += p[o * 3 + 2] * a[o];
    sa += w;
  }
  const meanColor: [number, number, number] = sa > 0 ? [sr / sa, sg / sa, sb / sa] : [0.5, 0.5, 0.5];
  const eps = 0.08;
  const rgb = new Float32Array(W * H * 3);
  // a faint hair's un-mixed colour is noisy (background error ÷ small α): it is kept within
  // 1.6× the yarn's mean colour, so the albedo shows no white fringes where fuzz meets background
  const cap = meanColor.map((c) => Math.min(1, Math.max(0.05, 1.6 * c)));
  for (let o = 0; o < W * H; o++) {
    const d = a[o] + eps;
    for (let c = 0; c < 3; c++) rgb[o * 3 + c] = Math.min(cap[c], (p[o * 3 + c] + eps * meanColor[c]) / d);
  }
  // core weight and height: a cylinder across the core band plus the photo's shading detail
  // relative to its row (the light's gradient across the yarn is not relief), smoothed a little
  const rTex = (layout.coreDiameterRows / 2) * (H / layout.rows);
  const cTex = (layout.coreCenterRow - layout.rowTop) * (H / layout.rows);
  const coreWeight = new Float32Array(W * H);
  const heightField = new Float32Array(W * H);
  const lum = new Float32Array(W * H);
  for (let o = 0; o < W * H; o++) lum[o] = 0.2126 * rgb[o * 3] + 0.7152 * rgb[o * 3 + 1] + 0.0722 * rgb[o * 3 + 2];
  const detail = smoothBlur(lum, W, H, 1, true, false);
  const reach = Math.max(rTex + 1, H / 2);
  for (let j = 0; j < H; j++) {
    let rowMean = 0;
    for (let i = 0; i < W; i++) rowMean += detail[j * W + i];
    rowMean = Math.max(1e-4, rowMean / W);
    const v = j + 0.5 - cTex;
    const d = Math.abs(v);
    const cw = Math.max(0, Math.min(1, rTex + 0.5 - d));
    const cyl = d < rTex ? Math.sqrt(1 - (v / rTex) * (v / rTex)) : 0;
    const fuzzH = 0.3 * Math.max(0, 1 - Math.max(0, d - rTex) / (reach - rTex));
    for (let i = 0; i < W; i++) {
      const o = j * W + i;
      coreWeight[o] = cw;
      const dt = Math.max(-0.5, Math.min(0.5, detail[o] / rowMean - 1));
      const core = 0.4 + 0.45 * cyl + 0.15 * dt;
      heightField[o] = Math.max(0, Math.min(1, cw * core + (1 - cw) * fuzzH * a[o]));
    }
  }
  return { width: W, height: H, alpha: a, rgb, coreWeight, heightField, meanColor };
}

/** Packs the fields into the YarnMaps of yarn/appearance.ts. */
export function tileMaps(f: TileFields, coreDiameterTex: number): YarnMaps {
  const { width: W, height: H } = f;
  // full relief on the core, a faint one on the hairs (one-pixel hairs must not render dark)
  const relief = new Float32Array(W * H);
  for (let i = 0; i < relief.length; i++) relief[i] = 0.05 + 0.95 * f.coreWeight[i];
  const maps = {
    albedo: albedoImage(f.rgb, W, H, f.alpha, f.meanColor),
    opacity: opacityImage(f.alpha, W, H),
    roughness: roughnessMap(f.alpha, f.coreWeight, W, H, f.heightField),
    metalness: metalnessMap(W, H, 0),
    height: grayImage(f.heightField, W, H),
    normal: heightToNormalMap(f.heightField, W, H, Math.max(2, 0.45 * coreDiameterTex), true, false, relief),
    ao: ambientOcclusionFromHeight(f.heightField, W, H, { wrapX: true, wrapY: false }),
  } satisfies Record<string, RgbaImage>;
  return maps;
}
