import type { Band } from './rotate-crop';

/**
 * Objects beside the yarn (issue 11, item 2): another yarn, the coil a rope lies on, a finger, the
 * end of a skein. Binarized with the yarn, they widen its core and put their texture in the tile.
 * They are solid where the fuzz is not: an opening of the yarn mask (score ≥ T) by a square
 * OPEN_CORE × the core's width across (0.6 of it) removes hairs and bouclé loops, and keeps the core and
 * anything that thick. The core's edges are taken column by column (the run of the opened mask
 * through the axis) and their median over the band — a robust statistic, so a finger touching a
 * few columns does not move them. What the eroded mask holds beyond those edges, grown back by
 * the erosion's reach, is a neighbour: its samples become background (score 0) for everything
 * that follows — diameter, fuzz reach, tile and maps. A neighbour lying along the whole yarn and
 * touching it cannot be told from a wider yarn this way; the width variation in the verdict is
 * what catches one touching part of it.
 */
const OPEN_CORE = 0.3;
/** gaps in the core up to this × its width (dark grooves) are bridged when its edges are found. */
const GROOVE = 0.3;
/** the core's edges may stand this far (× its width) outside their medians before what lies there is a neighbour. */
const EDGE_SLACK = 0.12;

export interface NeighbourRemoval {
  /** the share of the band's valid samples that were a neighbour's. */
  removed: number;
}

/** Clear the neighbours out of `band.score` in place. `centerRow`: the axis; `coreRows`: a rough core width, band rows. */
export function removeNeighbours(band: Band, threshold: number, centerRow: number, coreRows: number): NeighbourRemoval {
  const { width, height, score, validStart: c0, validEnd: c1 } = band;
  const k = Math.max(1, Math.round(OPEN_CORE * coreRows));
  if (c1 - c0 < 3 || coreRows < 4) return { removed: 0 };
  const mask = new Uint8Array(width * height);
  for (let i = 0; i < mask.length; i++) mask[i] = score[i] >= threshold ? 1 : 0;
  const eroded = erode(mask, width, height, k);
  const opened = dilate(eroded, width, height, k);
  // (the opening widens a groove by 2k)
  const edges = coreEdges(opened, width, height, c0, c1, Math.round(centerRow), Math.max(2, Math.round(GROOVE * coreRows) + 2 * k));
  if (edges === null) return { removed: 0 };
  // seeds: the opening's centres (the eroded mask) beyond the edges — the core's own, where a
  // ply stands out past the median edge, lie k inside it
  const slack = EDGE_SLACK * (edges.bottom - edges.top + 1);
  const seed = new Uint8Array(width * height);
  let seeds = 0;
  for (let r = 0; r < height; r++) {
    if (r >= edges.top - slack && r <= edges.bottom + slack) continue;
    for (let c = 0; c < width; c++) {
      if (!eroded[r * width + c]) continue;
      seed[r * width + c] = 1;
      seeds++;
    }
  }
  if (seeds === 0) return { removed: 0 };
  // back to the neighbour's full extent (the erosion shrank it by k; a rounded end, thinner than
  // the square, by up to 2k) with its antialiased rim; the core between its median edges stays,
  // whatever touches it
  const body = dilate(seed, width, height, k + 2);
  const ends = dilate(seed, width, height, 2 * k + 2);
  const faint = 0.5 * threshold;
  let removed = 0;
  for (let r = 0; r < height; r++) {
    if (r >= edges.top && r <= edges.bottom) continue;
    for (let c = 0; c < width; c++) {
      const i = r * width + c;
      if (!body[i] && !(ends[i] && score[i] >= faint)) continue;
      if (score[i] > 0 && c >= c0 && c < c1) removed++;
      score[i] = 0;
    }
  }
  return { removed: removed / Math.max(1, (c1 - c0) * height) };
}

/** The median top and bottom rows of the opened mask's run through the axis, over the columns that have one. */
function coreEdges(opened: Uint8Array, width: number, height: number, c0: number, c1: number, centre: number, gap: number): { top: number; bottom: number } | null {
  const tops: number[] = [];
  const bottoms: number[] = [];
  const at = (r: number, c: number): boolean => r >= 0 && r < height && opened[r * width + c] === 1;
  for (let c = c0; c < c1; c++) {
    // the run through the axis row (or the nearest within `gap`), bridging gaps up to `gap`
    // rows: the opening breaks the core where a dark groove between plies fell under T
    let r0 = -1;
    for (let d = 0; d <= gap && r0 < 0; d++) r0 = at(centre - d, c) ? centre - d : at(centre + d, c) ? centre + d : -1;
    if (r0 < 0) continue;
    const reach = (from: number, dir: number): number => {
      let last = from;
      for (let r = from + dir, miss = 0; r >= 0 && r < height && miss <= gap; r += dir) {
        if (at(r, c)) [last, miss] = [r, 0];
        else miss++;
      }
      return last;
    };
    const t = reach(r0, -1);
    const b = reach(r0, 1);
    tops.push(t);
    bottoms.push(b);
  }
  if (tops.length < 0.5 * (c1 - c0)) return null;
  return { top: median(tops), bottom: median(bottoms) };
}

function median(values: number[]): number {
  const s = [...values].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)];
}

/** Binary erosion by a (2k+1)² square, separably (rows, then columns); outside the band counts as empty. */
function erode(m: Uint8Array, w: number, h: number, k: number): Uint8Array {
  return columns(rows(m, w, h, k, 0), w, h, k, 0);
}

/** Binary dilation by a (2k+1)² square, separably. */
function dilate(m: Uint8Array, w: number, h: number, k: number): Uint8Array {
  return columns(rows(m, w, h, k, 1), w, h, k, 1);
}

/** Along each row: for `keep` 0 (erode) a sample stays set when all 2k+1 around it are; for 1 (dilate) when any is. Running counts keep it linear. */
function rows(m: Uint8Array, w: number, h: number, k: number, keep: 0 | 1): Uint8Array {
  const out = new Uint8Array(m.length);
  const full = 2 * k + 1;
  for (let r = 0; r < h; r++) {
    const o = r * w;
    let count = 0;
    for (let c = 0; c < Math.min(w, k); c++) count += m[o + c];
    for (let c = 0; c < w; c++) {
      if (c + k < w) count += m[o + c + k];
      if (c - k - 1 >= 0) count -= m[o + c - k - 1];
      out[o + c] = keep === 1 ? (count > 0 ? 1 : 0) : count === full ? 1 : 0;
    }
  }
  return out;
}

function columns(m: Uint8Array, w: number, h: number, k: number, keep: 0 | 1): Uint8Array {
  const out = new Uint8Array(m.length);
  const full = 2 * k + 1;
  for (let c = 0; c < w; c++) {
    let count = 0;
    for (let r = 0; r < Math.min(h, k); r++) count += m[r * w + c];
    for (let r = 0; r < h; r++) {
      if (r + k < h) count += m[(r + k) * w + c];
      if (r - k - 1 >= 0) count -= m[(r - k - 1) * w + c];
      out[r * w + c] = keep === 1 ? (count > 0 ? 1 : 0) : count === full ? 1 : 0;
    }
  }
  return out;
}
