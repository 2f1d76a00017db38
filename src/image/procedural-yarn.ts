/**
 * The built-in yarn appearance: a procedurally drawn yarn tile standing in for the processed
 * photo of §3.1 of the fuzzy-yarn paper (Fig. 2c), so the app works before any upload.
 *
 * Tile layout (what yarn/ and render/ expect of every YarnAppearance): x runs along the yarn
 * and repeats seamlessly — the plies complete a whole number of turns per tile and every
 * stroke that crosses the x edge wraps round; y runs across, with the core centred in a band of
 * coreRatio·widthPx rows (Eq. 3–4: the opaque core share X/N) and the fuzz in the margins.
 *
 * The core is a cylinder of twisted plies seen from the side: for a pixel at height v = y/r
 * (r the local silhouette radius, R plus a small ply bulge) the surface angle is θ = asin v,
 * and the helical ply coordinate s = plies·(θ/2π − twist·x/L) picks the ply and the place
 * across it, which gives the helical ridges and grooves in albedo and height. Fibres on the core surface, stray hairs and loose
 * loops are anti-aliased polyline strokes composited "over" in premultiplied linear colour
 * (yarn-tile.ts; its options in procedural-yarn-options.ts).
 */
import type { RgbaImage, YarnAppearance } from '../yarn/appearance';
import { createRng } from './prng';
import {
  albedoImage,
  ambientOcclusionFromHeight,
  heightToNormalMap,
  metalnessMap,
  opacityImage,
  roughnessMap,
  grayImage,
} from './pbr-maps';
import { PROCEDURAL_YARN_DEFAULTS, validate, type ProceduralYarnOptions } from './procedural-yarn-options';
import { YarnTile, type Rgb } from './yarn-tile';

export { PROCEDURAL_YARN_DEFAULTS, type ProceduralYarnOptions } from './procedural-yarn-options';

/**
 * Turns the premultiplied buffers into straight colour and opacity, in place, fills the
 * normal-map relief scale, and returns the opacity-weighted mean linear colour. Pixels that would round to opacity 0 become exactly
 * transparent (their albedo takes the mean colour later).
 */
function unpremultiply(tile: YarnTile, relief: Float32Array): Rgb {
  const { col, alpha, coreW } = tile;
  const n = alpha.length;
  let sr = 0;
  let sg = 0;
  let sb = 0;
  let sa = 0;
  for (let i = 0; i < n; i++) {
    const a = alpha[i];
    sr += col[i * 3];
    sg += col[i * 3 + 1];
    sb += col[i * 3 + 2];
    sa += a;
    // full normal-map relief on the core, a faint one on the hairs (see createProceduralYarn)
    relief[i] = 0.05 + 0.95 * coreW[i];
    if (a * 255 < 0.5) {
      alpha[i] = 0;
      continue;
    }
    const inv = 1 / a;
    col[i * 3] *= inv;
    col[i * 3 + 1] *= inv;
    col[i * 3 + 2] *= inv;
  }
  return sa > 0 ? [sr / sa, sg / sa, sb / sa] : [0, 0, 0];
}

function hashOptions(o: ProceduralYarnOptions): string {
  const s = JSON.stringify(o);
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193) >>> 0;
  return h.toString(16).padStart(8, '0');
}

/** Builds the full PBR map set (§5.1) of a procedural yarn. Deterministic for given options. */
export function createProceduralYarn(options: Partial<ProceduralYarnOptions> = {}, id?: string, label?: string): YarnAppearance {
  const o: ProceduralYarnOptions = { ...PROCEDURAL_YARN_DEFAULTS, ...options };
  validate(o);
  const tile = new YarnTile(o, createRng(o.seed));
  tile.drawCore();
  tile.drawSurfaceFibres();
  tile.drawFuzz();
  // full relief on the core, a faint one on the hairs: a one-pixel hair standing 0.2 above an
  // empty background would otherwise get two near-horizontal flanks and render dark
  const relief = new Float32Array(o.lengthPx * o.widthPx);
  const meanColor = unpremultiply(tile, relief);
  const { W, H, R, hgt, coreW, col: rgb, alpha: opacity } = tile;
  const maps = {
    albedo: albedoImage(rgb, W, H, opacity, meanColor),
    opacity: opacityImage(opacity, W, H),
    roughness: roughnessMap(opacity, coreW, W, H, hgt),
    metalness: metalnessMap(W, H, 0),
    height: grayImage(hgt, W, H),
    // strength ∝ core radius: the cylinder's relief (≈0.5 of the height range over R px) tilts ~45° near the edge
    normal: heightToNormalMap(hgt, W, H, Math.max(2, 0.9 * R), true, false, relief),
    ao: ambientOcclusionFromHeight(hgt, W, H, { wrapX: true, wrapY: false }),
  } satisfies Record<string, RgbaImage>;
  return {
    id: id ?? `procedural:${hashOptions(o)}`,
    label: label ?? 'Procedural yarn',
    maps,
    coreRatio: o.coreRatio,
    aspect: W / H,
    meanColor,
  };
}

/** Named built-in yarns, selectable in specs as appearance ids. */
export const BUILTIN_YARNS: Record<string, Partial<ProceduralYarnOptions> & { label: string }> = {
  'builtin:fuzzy': {
    label: 'Fuzzy mohair, off-white',
    seed: 3,
    fuzzDensity: 2.2,
    fuzzLength: 1.3,
  },
  'builtin:smooth': {
    label: 'Smooth cotton, light blue',
    seed: 23,
    lengthPx: 1024,
    widthPx: 256,
    coreRatio: 0.72,
    plies: 4,
    twistPerTile: 1,
    fuzzDensity: 0.6,
    fuzzLength: 0.12,
    color: [0.5, 0.62, 0.78],
    colorVariation: 0.05,
  },
  'builtin:cotton': {
    // near-white and hardly hairy: the base that woven drafts and patterns tint with their colours
    label: 'Cotton, white (for tinting)',
    seed: 41,
    lengthPx: 1024,
    widthPx: 256,
    coreRatio: 0.78,
    plies: 2,
    twistPerTile: 1,
    fuzzDensity: 0.4,
    fuzzLength: 0.1,
    color: [1, 1, 1],
    colorVariation: 0.02,
  },
  'builtin:red': {
    label: 'Red wool',
    seed: 37,
    coreRatio: 0.5,
    plies: 3,
    twistPerTile: 1,
    fuzzDensity: 1.6,
    fuzzLength: 0.6,
    color: [0.7, 0.09, 0.11],
    colorVariation: 0.12,
  },
};

const cache = new Map<string, YarnAppearance>();

export function isBuiltinAppearance(id: string): boolean {
  return Object.prototype.hasOwnProperty.call(BUILTIN_YARNS, id);
}

/** The appearance of a built-in yarn, generated once per id and cached. */
export function builtinAppearance(id: string): YarnAppearance {
  const hit = cache.get(id);
  if (hit) return hit;
  if (!isBuiltinAppearance(id)) {
    throw new Error(`Unknown built-in yarn appearance "${id}" (known: ${Object.keys(BUILTIN_YARNS).join(', ')}).`);
  }
  const { label, ...options } = BUILTIN_YARNS[id];
  const appearance = createProceduralYarn(options, id, label);
  cache.set(id, appearance);
  return appearance;
}
