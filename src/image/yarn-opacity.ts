/**
 * Soft opacity of the yarn band: the share of each pixel covered by yarn, from its score (its
 * colour distance to the background). Under the usual mixing model a pixel that is a fraction α
 * yarn scores α times what solid yarn scores, so α = (s − floor)/(core − floor), clamped —
 * anti-aliased at the core's silhouette and faint on a thin hair. The binarization of §3.1
 * ("values ≥ T set to 1") decides what counts as yarn at all: below T the opacity fades to 0.
 */
import type { CoreDiameter } from './core-diameter';
import type { Band } from './rotate-crop';

export interface OpacityLevels {
  /** score of solid yarn per band column (the core's level, following uneven lighting): a low percentile. */
  coreLevel: Float32Array;
  /** the mean score of the core's central rows per column: the reference for linear coverage. */
  coreMean: Float32Array;
  /** score of bare background (the noise floor). */
  floor: number;
}

/** Percentile (0..1) of scores (0..255) by a 1024-bin histogram: O(n), no sort. */
function percentile(values: Float32Array, q: number): number {
  if (values.length === 0) return 0;
  const bins = new Uint32Array(1024);
  for (let i = 0; i < values.length; i++) {
    const v = values[i] * 4;
    bins[v <= 0 ? 0 : v >= 1023 ? 1023 : v | 0]++;
  }
  const target = q * (values.length - 1);
  let acc = 0;
  for (let k = 0; k < 1024; k++) {
    acc += bins[k];
    if (acc > target) return (k + 0.5) / 4;
  }
  return 255;
}

/**
 * Core level per column: a low percentile (5%) of the scores in the core's central rows, per
 * block of columns, linearly interpolated between blocks. A low percentile makes nearly every
 * core pixel (grooves between plies included) count as fully opaque.
 */
export function opacityLevels(band: Band, coreRow0: number, coreRow1: number, block: number): OpacityLevels {
  const { width, height, score } = band;
  const r0 = Math.max(0, Math.floor(coreRow0));
  const r1 = Math.min(height, Math.max(r0 + 1, Math.ceil(coreRow1)));
  const b = Math.max(8, Math.round(block));
  const nBlocks = Math.max(1, Math.round(width / b));
  const centres = new Float64Array(nBlocks);
  const levels = new Float64Array(nBlocks);
  const means = new Float64Array(nBlocks);
  for (let k = 0; k < nBlocks; k++) {
    const c0 = Math.floor((k * width) / nBlocks);
    const c1 = Math.floor(((k + 1) * width) / nBlocks);
    const vals = new Float32Array((c1 - c0) * (r1 - r0));
    let n = 0;
    let sum = 0;
    for (let r = r0; r < r1; r++) for (let c = c0; c < c1; c++) sum += vals[n++] = score[r * width + c];
    means[k] = sum / Math.max(1, n);
    centres[k] = (c0 + c1) / 2;
    levels[k] = percentile(vals, 0.05);
  }
  const coreLevel = interpolateBlocks(centres, levels, width);
  const coreMean = interpolateBlocks(centres, means, width);
  // the background floor: median score of the band's outermost rows (beyond the fuzz)
  const edgeRows = Math.max(1, Math.round(0.08 * height));
  const outer = new Float32Array(2 * edgeRows * width);
  let n = 0;
  for (let r = 0; r < edgeRows; r++) {
    for (let c = 0; c < width; c++) {
      outer[n++] = score[r * width + c];
      outer[n++] = score[(height - 1 - r) * width + c];
    }
  }
  const floor = percentile(outer, 0.5);
  return { coreLevel, coreMean, floor };
}

function interpolateBlocks(centres: Float64Array, values: Float64Array, width: number): Float32Array {
  const n = centres.length;
  const out = new Float32Array(width);
  let k = 0;
  for (let c = 0; c < width; c++) {
    while (k < n - 1 && centres[k + 1] <= c) k++;
    if (n === 1 || c <= centres[0]) out[c] = values[0];
    else if (k >= n - 1) out[c] = values[n - 1];
    else out[c] = values[k] + ((values[k + 1] - values[k]) * (c - centres[k])) / (centres[k + 1] - centres[k]);
  }
  return out;
}

/**
 * Linear coverage for Eq. 1–4: (s − floor)/(mean core score − floor), not clamped (a row's
 * mean then is its covered share, whatever the core's shading). What T binarizes away is
 * transparent, as in §3.2's opacity map, with the same fade over [T/2, T] as the soft
 * opacity, so the silhouette's anti-aliased pixels keep most of their share.
 */
export function coverage(band: Band, levels: OpacityLevels, threshold: number): Float32Array {
  const { width, height, score } = band;
  const out = new Float32Array(width * height);
  const inv = new Float32Array(width);
  const lo = 0.5 * threshold;
  const span = Math.max(1e-6, threshold - lo);
  for (let c = 0; c < width; c++) inv[c] = 1 / Math.max(1, levels.coreMean[c] - levels.floor);
  for (let r = 0; r < height; r++) {
    const row = r * width;
    for (let c = 0; c < width; c++) {
      const s = score[row + c];
      if (s <= lo) continue;
      let a = Math.max(0, (s - levels.floor) * inv[c]);
      if (s < threshold) {
        const t = (s - lo) / span;
        a *= t * t * (3 - 2 * t);
      }
      out[row + c] = a;
    }
  }
  return out;
}

/** The binarized band of §3.1 (Fig. 2b): 1 where score ≥ T. */
export function binarize(score: Float32Array, threshold: number): Uint8Array {
  const out = new Uint8Array(score.length);
  for (let i = 0; i < score.length; i++) out[i] = score[i] >= threshold ? 1 : 0;
  return out;
}

/**
 * Opacity 0..1 per band pixel for the opacity map: coverage against the core's low level
 * (so every core pixel, ply grooves included, is opaque), clamped. Scores below T fade out
 * over [T/2, T] (smoothstep) rather than stepping, so the fuzz's edge stays anti-aliased.
 */
export function softOpacity(band: Band, levels: OpacityLevels, threshold: number): Float32Array {
  const { width, height, score } = band;
  const out = new Float32Array(width * height);
  const lo = 0.5 * threshold;
  const span = Math.max(1e-6, threshold - lo);
  const inv = new Float32Array(width);
  for (let c = 0; c < width; c++) inv[c] = 1 / Math.max(1, levels.coreLevel[c] - levels.floor);
  for (let r = 0; r < height; r++) {
    const row = r * width;
    for (let c = 0; c < width; c++) {
      const s = score[row + c];
      if (s <= lo) continue;
      let a = (s - levels.floor) * inv[c];
      a = a < 0 ? 0 : a > 1 ? 1 : a;
      if (s < threshold) {
        const t = (s - lo) / span;
        a *= t * t * (3 - 2 * t);
      }
      out[row + c] = a;
    }
  }
  return out;
}

/**
 * Grooves are not holes (issue 11, item 3): the shaded groove between two plies of a rope or the
 * strands of a braid can be as dark as a dark background and fall under T, but it lies inside
 * the yarn. Every row between the core's two silhouette edges is opaque; the groove's darkness
 * stays in the albedo, the height and the AO, which are read from the colour.
 */
export function opaqueCore(alpha: Float32Array, band: Band, core: Pick<CoreDiameter, 'topEdge' | 'bottomEdge'>): void {
  for (let r = Math.max(0, Math.ceil(core.topEdge)); r < Math.min(band.height, Math.floor(core.bottomEdge)); r++) {
    alpha.fill(1, r * band.width + band.validStart, r * band.width + band.validEnd);
  }
}
