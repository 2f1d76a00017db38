/**
 * Finds the yarn in a photo (§3.1 of the fuzzy-yarn paper, Fig. 2a: "cropped to focus on the
 * yarn"): separates yarn from background on a downscaled working copy (background-model.ts,
 * Otsu), takes the principal axis of the yarn's dense core (PCA) as its direction, refines it
 * with a line through the core's centres along the axis, and measures how far the yarn runs
 * and how far its fuzz reaches. Refuses, with one sentence, a blank photo, a fully transparent
 * PNG and a photo with several (crossing) yarns.
 */
import type { RgbaImage } from '../yarn/appearance';
import { alphaModel, fitBackground, scorePlanes, type BackgroundModel } from './background-model';
import { histogram256, otsuThreshold } from './otsu';
import { PhotoError } from './photo-error';
import { PhotoPyramid, type PhotoPlanes } from './photo-planes';

/** a second core run at least SECOND_STRAND as long, SIDE_BY_SIDE_GAP core widths or more apart on a perpendicular line, is a second strand. */
const SECOND_STRAND = 0.3;
const SIDE_BY_SIDE_GAP = 0.2;
/** on more than this share of the perpendicular lines. */
const SECOND_STRAND_SHARE = 0.5;

/** yarn over more of the photo than this, and no single strand in it: a fabric, a coil or a ball. */
const FABRIC_SHARE = 0.35;

/** The working copy holds about this many pixels (a 12 MP photo is box-averaged 5×5). */
const WORK_PIXELS = 600_000;

export interface YarnLocation {
  model: BackgroundModel;
  /** Otsu threshold of the score on the working copy (0..255). */
  autoThreshold: number;
  /** Otsu separability η of that split, 0..1. */
  separability: number;
  /** yarn axis, degrees counter-clockwise from +x as the photo is viewed (y down), in (−90, 90]. */
  angleDeg: number;
  /** a point on the axis, photo pixels (pixel centres at integer + 0.5). */
  centerX: number;
  centerY: number;
  /** the core is seen from uMin to uMax along the axis (photo px from the centre). */
  uMin: number;
  uMax: number;
  /** rough core width and the fuzz reach from the axis (photo px). */
  coreWidthPx: number;
  fuzzReachPx: number;
}

export interface FindYarnOptions {
  /** a known axis angle (degrees, as YarnLocation.angleDeg): skips the automatic estimate. */
  angleDeg?: number;
  /** the working-copy size (pixels). */
  workPixels?: number;
  /** shared box-filtered copies of the photo (one is made when absent). */
  pyramid?: PhotoPyramid;
}

/** 8-connected components of a mask: label per pixel (0 = none) and the size of each label. */
function components(mask: Uint8Array, w: number, h: number): { label: Int32Array; sizes: number[] } {
  const label = new Int32Array(mask.length);
  const sizes = [0];
  const stack = new Int32Array(mask.length);
  for (let s = 0; s < mask.length; s++) {
    if (!mask[s] || label[s]) continue;
    const id = sizes.length;
    let top = 0;
    let n = 0;
    stack[top++] = s;
    label[s] = id;
    while (top > 0) {
      const p = stack[--top];
      n++;
      const x = p % w;
      const y = (p - x) / w;
      for (let dy = -1; dy <= 1; dy++) {
        const yy = y + dy;
        if (yy < 0 || yy >= h) continue;
        for (let dx = -1; dx <= 1; dx++) {
          const xx = x + dx;
          if (xx < 0 || xx >= w) continue;
          const q = yy * w + xx;
          if (mask[q] && !label[q]) {
            label[q] = id;
            stack[top++] = q;
          }
        }
      }
    }
    sizes.push(n);
  }
  return { label, sizes };
}

/**
 * The yarn's dense core: foreground pixels whose 5×5 neighbourhood is mostly foreground. Fuzz
 * is sparse hairs, so this keeps the core (and dense halo) and drops hairs, specks and grain.
 */
function denseCore(mask: Uint8Array, w: number, h: number, r: number): Uint8Array {
  const out = new Uint8Array(mask.length);
  const integral = new Int32Array((w + 1) * (h + 1));
  for (let y = 0; y < h; y++) {
    let row = 0;
    for (let x = 0; x < w; x++) {
      row += mask[y * w + x];
      integral[(y + 1) * (w + 1) + x + 1] = integral[y * (w + 1) + x + 1] + row;
    }
  }
  for (let y = 0; y < h; y++) {
    const y0 = Math.max(0, y - r);
    const y1 = Math.min(h, y + r + 1);
    for (let x = 0; x < w; x++) {
      if (!mask[y * w + x]) continue;
      const x0 = Math.max(0, x - r);
      const x1 = Math.min(w, x + r + 1);
      const s = integral[y1 * (w + 1) + x1] - integral[y0 * (w + 1) + x1] - integral[y1 * (w + 1) + x0] + integral[y0 * (w + 1) + x0];
      if (s >= 0.85 * (y1 - y0) * (x1 - x0)) out[y * w + x] = 1;
    }
  }
  return out;
}

interface Axis {
  cx: number;
  cy: number;
  ux: number;
  uy: number;
  elongation: number;
}

/** Principal axis of the set pixels (working-copy coordinates). */
function principalAxis(mask: Uint8Array, w: number, h: number): Axis {
  let n = 0;
  let sx = 0;
  let sy = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (!mask[y * w + x]) continue;
      n++;
      sx += x;
      sy += y;
    }
  }
  const cx = sx / n;
  const cy = sy / n;
  let cxx = 0;
  let cyy = 0;
  let cxy = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (!mask[y * w + x]) continue;
      const dx = x - cx;
      const dy = y - cy;
      cxx += dx * dx;
      cyy += dy * dy;
      cxy += dx * dy;
    }
  }
  cxx /= n;
  cyy /= n;
  cxy /= n;
  const tr = cxx + cyy;
  const det = cxx * cyy - cxy * cxy;
  const disc = Math.sqrt(Math.max(0, (tr * tr) / 4 - det));
  const l1 = tr / 2 + disc;
  const l2 = Math.max(1e-9, tr / 2 - disc);
  const phi = 0.5 * Math.atan2(2 * cxy, cxx - cyy);
  return { cx, cy, ux: Math.cos(phi), uy: Math.sin(phi), elongation: Math.sqrt(l1 / l2) };
}

interface LineRun {
  u: number;
  /** centre (v) and length of the longest core run on this perpendicular line. */
  v: number;
  len: number;
  /** another substantial core run, apart from the longest one. */
  other: boolean;
}

/** Walks perpendicular lines along the axis and records the core runs on each. */
function perpendicularRuns(core: Uint8Array, w: number, h: number, ax: Axis, step: number): LineRun[] {
  const nx = -ax.uy;
  const ny = ax.ux;
  const reach = Math.hypot(w, h);
  const lines: LineRun[] = [];
  for (let u = -reach; u <= reach; u += step) {
    const bx = ax.cx + u * ax.ux;
    const by = ax.cy + u * ax.uy;
    const runs: { v0: number; v1: number }[] = [];
    let start = NaN;
    // only the part of the line inside the image (slab clipping), plus a step past each end
    let lo = -reach;
    let hi = reach;
    for (const [p0, d, max] of [
      [bx, nx, w - 1],
      [by, ny, h - 1],
    ]) {
      if (Math.abs(d) < 1e-9) {
        if (p0 < 0 || p0 > max) hi = lo - 1;
        continue;
      }
      const a = -p0 / d;
      const b = (max - p0) / d;
      lo = Math.max(lo, Math.min(a, b));
      hi = Math.min(hi, Math.max(a, b));
    }
    const inside = hi >= lo;
    for (let v = Math.floor(lo) - 1; inside && v <= Math.ceil(hi) + 1; v += 1) {
      const x = Math.round(bx + v * nx);
      const y = Math.round(by + v * ny);
      const ok = x >= 0 && y >= 0 && x < w && y < h;
      const on = ok && core[y * w + x] === 1;
      if (on && Number.isNaN(start)) start = v;
      if (!on && !Number.isNaN(start)) {
        runs.push({ v0: start, v1: v });
        start = NaN;
      }
    }
    if (!inside || runs.length === 0) continue;
    // merge runs split by a gap of a pixel or two (a dark ply groove, a JPEG block)
    const merged: { v0: number; v1: number }[] = [];
    for (const r of runs) {
      const last = merged[merged.length - 1];
      if (last && r.v0 - last.v1 <= 2) last.v1 = r.v1;
      else merged.push({ ...r });
    }
    merged.sort((a, b) => b.v1 - b.v0 - (a.v1 - a.v0));
    const main = merged[0];
    const len = main.v1 - main.v0;
    // (a gap of a fifth of the core or more is no groove: two strands side by side)
    const other = merged.slice(1).some((r) => r.v1 - r.v0 >= SECOND_STRAND * len && Math.min(Math.abs(r.v0 - main.v1), Math.abs(main.v0 - r.v1)) > SIDE_BY_SIDE_GAP * len);
    lines.push({ u, v: (main.v0 + main.v1) / 2, len, other });
  }
  return lines;
}

function median(values: number[]): number {
  if (values.length === 0) return 0;
  const s = [...values].sort((a, b) => a - b);
  return s[s.length >> 1];
}

/** Least-squares line v = a + b·u through the run centres, twice, dropping outliers the second time. */
function fitCentreLine(lines: LineRun[], tol: number): { a: number; b: number; resid: number } {
  let use = lines;
  let a = 0;
  let b = 0;
  for (let pass = 0; pass < 3; pass++) {
    let n = 0;
    let su = 0;
    let sv = 0;
    let suu = 0;
    let suv = 0;
    for (const l of use) {
      n++;
      su += l.u;
      sv += l.v;
      suu += l.u * l.u;
      suv += l.u * l.v;
    }
    const d = n * suu - su * su;
    if (n < 2 || Math.abs(d) < 1e-9) break;
    b = (n * suv - su * sv) / d;
    a = (sv - b * su) / n;
    const kept = lines.filter((l) => Math.abs(l.v - (a + b * l.u)) <= tol);
    if (kept.length < 0.5 * lines.length) break;
    use = kept;
  }
  const resid = median(lines.map((l) => Math.abs(l.v - (a + b * l.u))));
  return { a, b, resid };
}

/** Locates the single yarn in the photo; throws PhotoError when there is none or several. */
export function findYarn(image: RgbaImage, name: string, options: FindYarnOptions = {}): YarnLocation {
  const pyramid = options.pyramid ?? new PhotoPyramid(image);
  const planes = pyramid.working(options.workPixels ?? WORK_PIXELS);
  const { width: w, height: h } = planes;
  const fit = segmentationModel(planes, image, name);
  const score = fit.score;
  const T = fit.threshold;
  const mask = new Uint8Array(w * h);
  let fgCount = 0;
  for (let i = 0; i < mask.length; i++) {
    if (score[i] < T) continue;
    mask[i] = 1;
    fgCount++;
  }
  const contrast = (fit.meanHigh - fit.meanLow) / Math.max(1, fit.model.noise);
  const blank = `${name} shows no yarn: nothing in it stands out from the background (photograph one yarn across a plain background).`;
  // two classes well apart, yet the "background" as varied as they are: one texture edge to edge
  const filled = `${name} seems to be filled edge to edge with one texture (a fabric, a yarn so close that neither of its edges shows, or a patterned background), with no plain background around a strand: photograph one yarn across a plain background, with background on both sides of it.`;
  if (fit.model.kind !== 'alpha' && fit.meanHigh - fit.meanLow >= 12 && contrast < 6) throw new PhotoError(filled);
  if (fit.model.kind !== 'alpha' && (contrast < 6 || fit.meanHigh - fit.meanLow < 12)) throw new PhotoError(blank);
  if (fgCount < 0.001 * mask.length) throw new PhotoError(blank);

  // the dense core, restricted to its largest connected piece (dust and specks drop out)
  const r = Math.max(1, Math.round(Math.min(w, h) / 250));
  const dense = denseCore(mask, w, h, r);
  const { label, sizes } = components(dense, w, h);
  let big = 0;
  for (let i = 1; i < sizes.length; i++) if (sizes[i] > sizes[big]) big = i;
  if (big === 0 || sizes[big] < 0.002 * mask.length) throw new PhotoError(blank);
  const core = new Uint8Array(mask.length);
  // other large pieces (a second yarn not touching the first) stay in for the crossing test
  const minPiece = 0.25 * sizes[big];
  for (let i = 0; i < core.length; i++) if (label[i] && sizes[label[i]] >= minPiece) core[i] = 1;

  let ax = principalAxis(core, w, h);
  if (options.angleDeg !== undefined) {
    const t = (options.angleDeg * Math.PI) / 180;
    ax = { ...ax, ux: Math.cos(t), uy: -Math.sin(t) };
  }
  // what it seems to show: yarn over much of the photo is a fabric, a coil or a ball, not strands side by side
  const share = fgCount / mask.length;
  const several =
    share > FABRIC_SHARE
      ? `${name} seems to show a fabric, a coil or a ball of yarn (yarn over ${Math.round(100 * share)} % of it), not one strand: photograph a single, straight piece of yarn across a plain background.`
      : `${name} seems to show several yarns (or one strongly curved): photograph a single, straight piece of yarn.`;
  let lines = perpendicularRuns(core, w, h, ax, Math.max(1, Math.min(w, h) / 200));
  if (lines.length < 8) throw new PhotoError(blank);
  const coreW = median(lines.map((l) => l.len));
  // a second strand along most of the yarn (a fingertip or a skein's end beside part of it is left out later: neighbour-mask.ts)
  if (lines.filter((l) => l.other).length > SECOND_STRAND_SHARE * lines.length) throw new PhotoError(several);
  // refine the axis with the line through the core centres (PCA is pulled by fuzz and ends)
  for (let pass = 0; pass < 2; pass++) {
    const line = fitCentreLine(lines, Math.max(2, 0.5 * coreW));
    if (line.resid > Math.max(2, 0.6 * coreW)) throw new PhotoError(several);
    const nx = -ax.uy;
    const ny = ax.ux;
    const cx = ax.cx + line.a * nx;
    const cy = ax.cy + line.a * ny;
    if (options.angleDeg !== undefined) {
      ax = { ...ax, cx, cy };
    } else {
      const phi = Math.atan2(ax.uy, ax.ux) + Math.atan(line.b);
      ax = { ...ax, cx, cy, ux: Math.cos(phi), uy: Math.sin(phi) };
    }
    lines = perpendicularRuns(core, w, h, ax, Math.max(1, Math.min(w, h) / 200));
  }
  const line = fitCentreLine(lines, Math.max(2, 0.5 * coreW));
  if (line.resid > Math.max(2, 0.6 * coreW)) throw new PhotoError(several);
  // the core's extent along the axis: lines whose core run sits on the fitted centre line
  const onAxis = lines.filter((l) => Math.abs(l.v - (line.a + line.b * l.u)) <= Math.max(2, 0.5 * coreW));
  const uMin = Math.min(...onAxis.map((l) => l.u));
  const uMax = Math.max(...onAxis.map((l) => l.u));
  if (uMax - uMin < 3 * coreW) throw new PhotoError(`${name} shows too short a piece of yarn: it should run at least several yarn widths across the photo.`);
  const reach = fuzzReach(mask, w, h, ax, uMin, uMax, coreW);

  // working copy → photo pixels (plane pixel i is centred on photo (i + 0.5)·f − 0.5 in
  // integer-centred coordinates, i.e. (i + 0.5)·f with centres at integer + 0.5)
  const f = planes.factor;
  let angleDeg = (Math.atan2(-ax.uy, ax.ux) * 180) / Math.PI;
  if (angleDeg <= -90) angleDeg += 180;
  if (angleDeg > 90) angleDeg -= 180;
  const flip = Math.abs(angleDeg - (Math.atan2(-ax.uy, ax.ux) * 180) / Math.PI) > 90;
  return {
    model: fit.model,
    autoThreshold: T,
    separability: fit.separability,
    angleDeg,
    centerX: (ax.cx + 0.5) * f,
    centerY: (ax.cy + 0.5) * f,
    uMin: (flip ? -uMax : uMin) * f,
    uMax: (flip ? -uMin : uMax) * f,
    coreWidthPx: coreW * f,
    fuzzReachPx: reach * f,
  };
}

/** Background model and score: from alpha for a cut-out PNG, else the fitted background. */
function segmentationModel(planes: PhotoPlanes, image: RgbaImage, name: string): ReturnType<typeof fitBackground> {
  let transparent = 0;
  let opaque = 0;
  for (let i = 0; i < planes.a.length; i++) {
    if (planes.a[i] < 128) transparent++;
    if (planes.a[i] >= 250) opaque++;
  }
  if (opaque === 0 && transparent === planes.a.length) {
    let any = false;
    for (let i = 3; i < image.data.length && !any; i += 4) any = image.data[i] !== 0;
    if (!any) throw new PhotoError(`${name} is fully transparent: it has no visible pixels.`);
  }
  if (transparent > 0.01 * planes.a.length) {
    // a cut-out yarn on a transparent background: alpha is the yarn
    const model = alphaModel(image.width, image.height);
    const score = scorePlanes(planes, model);
    const o = otsuThreshold(histogram256(score));
    return { model, score, threshold: o.threshold, separability: o.separability, meanLow: o.meanLow, meanHigh: o.meanHigh };
  }
  return fitBackground(planes, image.width, image.height);
}

/** Distance from the axis that holds all but a trace of the foreground (fuzz included). */
function fuzzReach(mask: Uint8Array, w: number, h: number, ax: Axis, uMin: number, uMax: number, coreW: number): number {
  const nx = -ax.uy;
  const ny = ax.ux;
  const maxV = Math.ceil(Math.hypot(w, h) / 2);
  const counts = new Float64Array(maxV + 1);
  const totals = new Float64Array(maxV + 1);
  const step = Math.max(1, (uMax - uMin) / 300);
  for (let u = uMin; u <= uMax; u += step) {
    for (let side = -1; side <= 1; side += 2) {
      for (let v = 0; v <= maxV; v++) {
        const x = Math.round(ax.cx + u * ax.ux + side * v * nx);
        const y = Math.round(ax.cy + u * ax.uy + side * v * ny);
        if (x < 0 || y < 0 || x >= w || y >= h) break;
        totals[v]++;
        counts[v] += mask[y * w + x];
      }
    }
  }
  // background clutter that passes T is spread evenly: measure it far out and discount it
  let far = 0;
  let farN = 0;
  for (let v = Math.round(maxV * 0.6); v <= maxV; v++) {
    if (totals[v] === 0) continue;
    far += counts[v] / totals[v];
    farN++;
  }
  const floor = farN > 0 ? far / farN : 0;
  let reach = coreW / 2;
  for (let v = 0; v <= maxV; v++) {
    if (totals[v] < 4) break;
    if (counts[v] / totals[v] - floor > 0.01) reach = v;
    else if (v > reach + Math.max(4, coreW)) break;
  }
  return reach + 1;
}
