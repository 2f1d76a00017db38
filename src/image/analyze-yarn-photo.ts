/**
 * Yarn photo → YarnAppearance: §3.1–3.2 of the fuzzy-yarn paper end to end. Pure TS on typed
 * arrays (no DOM), so it runs in Node and in a Web Worker.
 *   1. find the yarn (find-yarn.ts): background model, Otsu, PCA axis, crossing/blank checks;
 *   2. a generous band along the axis (rotate-crop.ts); refine the axis from the core's
 *      centre line; measure how far the fuzz reaches; binarize with T (automatic: Otsu);
 *   3. the final band, cropped to the fuzz, at a resolution suited to the maps;
 *   4. the minimal repeat period of the core (repeat-period.ts);
 *   5. the core diameter by Eq. 1–4 over whole periods (core-diameter.ts);
 *   6. the seamless tile of one period (or a few, when the period is weak) and its PBR maps.
 */
import type { RgbaImage, YarnAppearance } from '../yarn/appearance';
import type { ScoreKind } from './background-model';
import { coreDiameterFromProfile, rowProfile, type CoreDiameter } from './core-diameter';
import { findYarn, type YarnLocation } from './find-yarn';
import { histogram256, otsuThreshold } from './otsu';
import { PhotoCancelledError, PhotoError } from './photo-error';
import { powerOfTwo, premultipliedYarnColour, sampleTile, tileMaps, type TileLayout } from './photo-maps';
import { cropImage, PhotoPyramid } from './photo-planes';
import { removeNeighbours } from './neighbour-mask';
import { periodicCore, type PeriodicCore } from './periodic-core';
import { firstWithCore, repeatMatch, thresholdsAbove } from './threshold-candidates';
import { findRepeatPeriod } from './repeat-period';
import { alongTexture, coreGapShare, coreWidthVariation, TEXTURED } from './band-measures';
import { fuzzExtentRows, refineAngle } from './band-fit';
import { HALO_SHARE, photoQuality, type PhotoQuality } from './photo-quality';
import { fittingHalfHeight, resampleBand, sourceFor, type Band, type BandGeometry } from './rotate-crop';
import { planSeamlessTile } from './seamless-tile';
import { binarize, coverage, opacityLevels, opaqueCore, softOpacity } from './yarn-opacity';

export interface AnalyzeYarnPhotoOptions {
  /** binarization threshold T on the yarn score, 0–255 (default: automatic, Otsu). */
  threshold?: number;
  /** yarn axis, degrees counter-clockwise from +x as viewed (default: automatic). */
  angleDeg?: number;
  /** analyse only this rectangle of the photo (photo px). */
  crop?: { x: number; y: number; width: number; height: number };
  /** photo scale, for the core diameter in mm. */
  pxPerMm?: number;
  /**
   * or the yarn count (tex = g per km) with a bulk density (g/cm³, default 0.6 — spun yarn is
   * roughly half fibre, half air): the core is then taken to be the circle of that mass per
   * length, d = √(4·tex / (1000·π·ρ)) mm, which sets the photo's scale.
   */
  tex?: number;
  yarnDensity?: number;
  /** texture height of the maps (a power of two; default 256). */
  textureHeight?: number;
  /** the photo's name in error messages (default "the photo"). */
  name?: string;
  onProgress?: (fraction: number, stage: string) => void;
  isCancelled?: () => boolean;
}

export interface YarnPhotoReport {
  /** map size, texture px. */
  width: number;
  height: number;
  photoWidth: number;
  photoHeight: number;
  /** T used, and the automatic T (Otsu on the band's score). */
  threshold: number;
  autoThreshold: number;
  /** what the score (the thresholded value) measures: colour distance to the background, … */
  score: ScoreKind;
  /** yarn axis, degrees counter-clockwise from +x as viewed; automatic unless given. */
  angleDeg: number;
  angleAuto: boolean;
  /** the tile's rectangle in the photo: centre, axis, length along and height across (photo px). */
  band: { centerX: number; centerY: number; angleDeg: number; lengthPx: number; heightPx: number };
  /** axis-aligned bounding box of the analysed yarn band (photo px), usable as a manual crop. */
  crop: { x: number; y: number; width: number; height: number };
  /** repeat period along the yarn, photo px; its autocorrelation strength; periods per tile. */
  periodPx: number;
  periodStrength: number;
  tilePeriods: number;
  /** Eq. 1: opacity ratio A of the whole texture (N = width·height). */
  opacityRatioA: number;
  /** Eq. 2: opaque share C along the guide lines (Fig. 4). */
  fuzzRatioC: number;
  /** Eq. 3–4: core ratio X/N = 2r/H. */
  coreRatio: number;
  /** Eq. 4: core diameter 2r in the original photo's pixels, in texture pixels, and in mm (with pxPerMm). */
  coreDiameterPx: number;
  coreDiameterTexturePx: number;
  coreDiameterMm: number | null;
  pxPerMm: number | null;
  /** where the mm scale came from: the user's pixels per mm, the yarn count, or none. */
  scaleFrom: 'px-per-mm' | 'tex' | null;
  /** guide-line rows in the texture (Fig. 4), and Eq. 1–3 on the strip between them. */
  guideLines: { top: number; bottom: number };
  strip: { rows: number; opacityRatio: number };
  /** texture width H across the yarn in photo px (what the texture spans), and tile length along it. */
  tileHeightPx: number;
  tileLengthPx: number;
  /** mean |Δopacity| of the two strips the seam blends (0 = the fuzz matched perfectly). */
  seamMismatch: number;
  /** tile length / tile width, as YarnAppearance.aspect. */
  aspect: number;
  meanColor: [number, number, number];
  /** how far to trust the result (photo-quality.ts): a verdict and one sentence per reason. */
  quality: PhotoQuality;
}

export interface YarnPhotoResult {
  appearance: YarnAppearance;
  report: YarnPhotoReport;
  /** the binarized band (§3.1, Fig. 2b): white yarn on black, rotated horizontal and cropped. */
  binarized: RgbaImage;
  /** the repeat unit (Fig. 2c): the albedo with the opacity in alpha, at texture size. */
  tile: RgbaImage;
}

/** Largest band the analysis works on across the yarn (rows): precise enough, and fast. */
const MAX_BAND_ROWS = 512;
/** The final band holds at most this many columns along the yarn. */
const MAX_BAND_COLUMNS = 2048;
/** The fuzz reach is searched up to this many core widths from the core's edge. */
const MAX_FUZZ_CORE_WIDTHS = 3.4;

function checkOptions(o: AnalyzeYarnPhotoOptions, image: RgbaImage): void {
  if (o.threshold !== undefined && !(Number.isFinite(o.threshold) && o.threshold >= 0 && o.threshold <= 255)) {
    throw new PhotoError(`The threshold must be a number from 0 to 255, got ${o.threshold}.`);
  }
  if (o.angleDeg !== undefined && !Number.isFinite(o.angleDeg)) throw new PhotoError(`The yarn angle must be a number of degrees, got ${o.angleDeg}.`);
  if (o.pxPerMm !== undefined && !(Number.isFinite(o.pxPerMm) && o.pxPerMm > 0)) {
    throw new PhotoError(`The scale must be a positive number of pixels per mm, got ${o.pxPerMm}.`);
  }
  if (o.tex !== undefined && !(Number.isFinite(o.tex) && o.tex > 0)) throw new PhotoError(`The yarn count must be a positive number of tex, got ${o.tex}.`);
  if (o.yarnDensity !== undefined && !(Number.isFinite(o.yarnDensity) && o.yarnDensity > 0 && o.yarnDensity < 3)) {
    throw new PhotoError(`The yarn density must be between 0 and 3 g/cm³, got ${o.yarnDensity}.`);
  }
  if (o.textureHeight !== undefined && ![64, 128, 256, 512, 1024].includes(o.textureHeight)) {
    throw new PhotoError(`The texture height must be 64, 128, 256, 512 or 1024, got ${o.textureHeight}.`);
  }
  const c = o.crop;
  if (c) {
    const ok = [c.x, c.y, c.width, c.height].every(Number.isFinite) && c.x >= 0 && c.y >= 0 && c.width >= 16 && c.height >= 16;
    if (!ok || c.x + c.width > image.width || c.y + c.height > image.height) {
      throw new PhotoError(`The crop ${JSON.stringify(c)} must lie inside the ${image.width}×${image.height} photo and be at least 16×16 pixels.`);
    }
  }
}

/** Luminance (Rec. 709, linear light) of each band pixel: the core's appearance for the period. */
function luminance(band: Band): Float32Array {
  const n = band.width * band.height;
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) out[i] = 0.2126 * band.r[i] + 0.7152 * band.g[i] + 0.0722 * band.b[i];
  return out;
}

/** Silhouette spread in band rows: about a photo pixel of optics/anti-aliasing plus the resampling's own. */
function blurRows(scale: number): number {
  return Math.max(2, Math.ceil(1.5 * scale) + 1);
}

export function analyzeYarnPhoto(image: RgbaImage, options: AnalyzeYarnPhotoOptions = {}): YarnPhotoResult {
  const name = options.name ?? 'the photo';
  checkOptions(options, image);
  const progress = (f: number, stage: string): void => {
    if (options.isCancelled?.()) throw new PhotoCancelledError();
    options.onProgress?.(f, stage);
  };
  progress(0, 'locating the yarn');
  const ox = options.crop ? Math.round(options.crop.x) : 0;
  const oy = options.crop ? Math.round(options.crop.y) : 0;
  const src = options.crop ? cropImage(image, ox, oy, options.crop.width, options.crop.height) : image;
  const pyramid = new PhotoPyramid(src);
  const loc: YarnLocation = findYarn(src, name, { angleDeg: options.angleDeg, pyramid });
  progress(0.25, 'straightening the yarn');

  // pass 1: a generous band (the working copy loses fine hairs, so the reach is searched wide)
  const coreW = loc.coreWidthPx;
  const diag = Math.hypot(src.width, src.height);
  const wanted = Math.min(diag / 2, Math.max(1.3 * loc.fuzzReachPx, coreW / 2 + MAX_FUZZ_CORE_WIDTHS * coreW) + 4);
  const half1 = Math.max(coreW, fittingHalfHeight(loc.centerX, loc.centerY, loc.angleDeg, wanted, src.width, src.height, 0.6));
  const s1 = Math.min(1, (0.75 * MAX_BAND_ROWS) / (2 * half1));
  const g1: BandGeometry = { centerX: loc.centerX, centerY: loc.centerY, angleDeg: loc.angleDeg, u0: loc.uMin, u1: loc.uMax, halfHeight: half1, scale: s1 };
  // pass 1 only needs scores (centre line, fuzz reach, rough core): no colour planes
  const band1 = resampleBand(sourceFor(pyramid, s1), g1, loc.model, false);
  const levels1 = opacityLevels(band1, band1.height / 2 - 0.25 * coreW * s1, band1.height / 2 + 0.25 * coreW * s1, 64);
  const autoThreshold = bandThreshold(band1, levels1.floor);
  const manual = options.threshold !== undefined;
  let T = options.threshold ?? autoThreshold;
  const beside1 = removeNeighbours(band1, T, band1.height / 2, coreW * s1);
  const cov1 = coverage(band1, levels1, T);
  // the refined angle is used from pass 2 on; over pass 1's length its drift is a fraction of a pixel
  const angle1 = options.angleDeg === undefined ? refineAngle(band1, cov1, (coreW / 2) * s1) : null;
  const measure1 = (t: number): CoreDiameter | null =>
    coreDiameterFromProfile(rowProfile(t === T ? cov1 : coverage(band1, levels1, t), band1.width, band1.height, band1.validStart, band1.validEnd), band1.validEnd - band1.validStart, band1.height / 2, (coreW / 2) * s1, blurRows(s1));
  let d1 = measure1(T);
  // no core at Otsu's threshold: the further candidates, lowest first (threshold-candidates.ts)
  const found = d1 || manual ? null : firstWithCore(thresholdsAbove(band1, T), measure1);
  if (found) [T, d1] = [found.threshold, found.core];
  if (!d1) {
    throw new PhotoError(
      manual
        ? `${name}: no solid yarn core found along the yarn (is the threshold ${T} too high?).`
        : `${name}: no solid yarn core found along the yarn at any threshold from ${T} up (is the photo blurred, or the yarn lost in its fuzz?); photograph it sharper or set the threshold by hand.`,
    );
  }
  const coreRows1 = Math.max(2, d1.diameterRows);
  const { reach: extentRows, strandBeside } = fuzzExtentRows(band1, T, d1.centerRow, coreRows1 / 2 + 2);
  progress(0.45, 'cropping to the fuzz');

  // pass 2: the band cropped to the fuzz (symmetric about the core), at the maps' resolution
  const g1b = band1.geometry;
  const halfCrop = (extentRows + 1.5) / s1;
  const corePhoto = coreRows1 / s1;
  const up = Math.max(1, Math.min(2, 48 / Math.max(1, corePhoto)));
  const s2 = Math.min(up, MAX_BAND_ROWS / (2 * halfCrop));
  const t1 = (g1b.angleDeg * Math.PI) / 180;
  const dv = -g1b.halfHeight + d1.centerRow / s1;
  const cx2 = g1b.centerX - dv * -Math.sin(t1);
  const cy2 = g1b.centerY + dv * Math.cos(t1);
  const u0 = g1b.u0 + band1.validStart / s1;
  const u1 = g1b.u0 + band1.validEnd / s1;
  // a band of at most MAX_BAND_COLUMNS columns, centred: many periods for Eq. 1–4, fast
  const uMid = (u0 + u1) / 2;
  const uHalf = Math.min((u1 - u0) / 2, MAX_BAND_COLUMNS / (2 * s2));
  const g2: BandGeometry = { centerX: cx2, centerY: cy2, angleDeg: angle1 ?? g1b.angleDeg, u0: uMid - uHalf, u1: uMid + uHalf, halfHeight: halfCrop + 2 / s2, scale: s2 };
  const band2 = resampleBand(sourceFor(pyramid, s2), g2, loc.model);
  const L2 = band2.validEnd - band2.validStart;
  const mid2 = band2.height / 2;
  const coreRows2 = corePhoto * s2;
  const beside2 = removeNeighbours(band2, T, mid2, coreRows2);
  progress(0.6, 'finding the repeat');

  // the minimal repeat period of the core's appearance (central core rows)
  const lum = luminance(band2);
  const per = findRepeatPeriod(lum, band2.width, {
    rowStart: Math.round(mid2 - 0.3 * coreRows2),
    rowEnd: Math.max(Math.round(mid2 - 0.3 * coreRows2) + 1, Math.round(mid2 + 0.3 * coreRows2)),
    colStart: band2.validStart,
    colEnd: band2.validEnd,
    minLag: Math.max(3, Math.round(0.25 * coreRows2)),
    maxLag: Math.floor(L2 / 2),
  });
  const strong = per.strength >= 0.3;
  const P = strong ? per.period : Math.min(L2 / 3, Math.max(2 * halfCrop * s2, 2 * coreRows2));

  // Eq. 1–4 over as many whole periods as the band holds
  const levels2 = opacityLevels(band2, mid2 - 0.25 * coreRows2, mid2 + 0.25 * coreRows2, Math.max(32, P));
  const kP = Math.max(1, Math.floor(L2 / P));
  const span = Math.min(L2, Math.round(kP * P));
  const c0 = band2.validStart + Math.floor((L2 - span) / 2);
  const measure2 = (t: number): CoreDiameter | null => coreDiameterFromProfile(rowProfile(coverage(band2, levels2, t), band2.width, band2.height, c0, c0 + span), span, mid2, coreRows2 / 2, blurRows(s2));
  let d2 = measure2(T);
  if (!d2) throw new PhotoError(`${name}: no solid yarn core found in the cropped band${manual ? ` (is the threshold ${T} too high?)` : ' (is the photo blurred, or the yarn lost in its fuzz?)'}.`);
  // a halo as dense as the core passes T with it: the rows that repeat with the twist tell, and
  // an automatic T goes up to the lowest candidate that keeps about those rows (threshold-candidates.ts)
  const repeatAt = (d: CoreDiameter): PeriodicCore | null => (per.strength >= CLEAR_REPEAT ? periodicCore(lum, band2.width, band2.height, c0, c0 + span, P, d.centerRow, d.diameterRows) : null);
  let repeat = repeatAt(d2);
  let haloShare: number | null = null;
  if (!manual && repeat && repeat.widthRows < HALO_SHARE * d2.diameterRows) {
    const kept = repeatMatch(thresholdsAbove(band2, T), measure2, repeat.widthRows);
    if (kept) {
      haloShare = repeat.widthRows / d2.diameterRows;
      [T, d2] = [kept.threshold, kept.core];
      repeat = repeatAt(d2);
    }
  }
  const cov2 = coverage(band2, levels2, T);
  progress(0.75, 'building the maps');

  // the tile: one period when the repeat is strong, else a few, cross-faded at the seam
  const periods = per.strength >= 0.5 ? 1 : per.strength >= 0.3 ? 2 : 1;
  const length = Math.min(L2 - 4, periods * P);
  const fade = Math.max(0, Math.min(0.35 * length, L2 - length - 4));
  const alpha = softOpacity(band2, levels2, T);
  opaqueCore(alpha, band2, d2);
  const halfRows = Math.min(d2.centerRow, band2.height - d2.centerRow, halfCrop * s2);
  const rowTop = d2.centerRow - halfRows;
  const visible = new Float32Array(alpha.length);
  for (let i = 0; i < visible.length; i++) visible[i] = alpha[i] * lum[i];
  const plan = planSeamlessTile(visible, band2.width, Math.floor(rowTop), Math.ceil(rowTop + 2 * halfRows), band2.validStart, band2.validEnd, length, fade);
  const H = options.textureHeight ?? 256;
  const W = powerOfTwo((H * length) / (2 * halfRows), 32, 4096);
  const layout: TileLayout = { plan, rowTop, rows: 2 * halfRows, coreCenterRow: d2.centerRow, coreDiameterRows: d2.diameterRows, width: W, height: H };
  const fields = sampleTile(band2, alpha, premultipliedYarnColour(band2, alpha), layout);
  const coreRatio = d2.diameterRows / (2 * halfRows);
  const maps = tileMaps(fields, coreRatio * H);
  progress(0.95, 'reporting');

  let sumA = 0;
  for (let i = 0; i < fields.alpha.length; i++) sumA += fields.alpha[i];
  const texPerRow = H / (2 * halfRows);
  const tileHeightPx = (2 * halfRows) / s2;
  const tileLengthPx = length / s2;
  const angle = g2.angleDeg;
  const tileCenter = tileCentre(g2, plan.start + length / 2, d2.centerRow);
  const coreDiameterPx = d2.diameterRows / s2;
  const aspect = length / (2 * halfRows);
  // mm: from the user's scale, else from the yarn count (a solid circle of that mass per length)
  const texMm = options.tex ? Math.sqrt((4 * options.tex) / (1000 * Math.PI * (options.yarnDensity ?? 0.6))) : null;
  const pxPerMm = options.pxPerMm ?? (texMm ? coreDiameterPx / texMm : null);
  const quality = photoQuality({
    corePx: coreDiameterPx,
    periodStrength: per.strength,
    textured: alongTexture(lum, band2, mid2, coreRows2) > TEXTURED,
    seamMismatch: plan.mismatch,
    coreWidthVariation: coreWidthVariation(cov2, band2, mid2, coreRows2),
    // at the lower of T and Otsu's: a core left patchy by a threshold raised over a halo is not missing
    coreGapShare: coreGapShare(T > autoThreshold ? coverage(band2, levels2, autoThreshold) : cov2, band2, d2.centerRow, d2.diameterRows),
    // the room the photo (or crop) leaves beside the core, where its edge held the band in
    roomBesideCorePx: half1 < wanted - 1 ? half1 - coreDiameterPx / 2 : null,
    neighbourShare: Math.max(beside1.removed, beside2.removed),
    strandBeside,
    thresholdRaised: T !== autoThreshold && !manual ? { from: autoThreshold, to: T, halo: haloShare } : null,
    repeatingCoreShare: repeat ? repeat.widthRows / d2.diameterRows : null,
  });
  const report: YarnPhotoReport = {
    width: W,
    height: H,
    photoWidth: image.width,
    photoHeight: image.height,
    threshold: T,
    autoThreshold,
    score: loc.model.kind,
    angleDeg: round(normaliseAngle(angle), 3),
    angleAuto: options.angleDeg === undefined,
    band: { centerX: round(tileCenter[0] + ox, 2), centerY: round(tileCenter[1] + oy, 2), angleDeg: round(normaliseAngle(angle), 3), lengthPx: round(tileLengthPx, 2), heightPx: round(tileHeightPx, 2) },
    crop: bandBox(g2, band2, ox, oy, image),
    periodPx: round(P / s2, 3),
    periodStrength: round(per.strength, 3),
    tilePeriods: periods,
    opacityRatioA: round(sumA / fields.alpha.length, 4),
    fuzzRatioC: round(d2.fuzzC, 4),
    coreRatio: round(coreRatio, 4),
    coreDiameterPx: round(coreDiameterPx, 2),
    coreDiameterTexturePx: round(coreRatio * H, 2),
    coreDiameterMm: pxPerMm ? round(coreDiameterPx / pxPerMm, 4) : null,
    pxPerMm: pxPerMm ? round(pxPerMm, 4) : null,
    scaleFrom: options.pxPerMm ? 'px-per-mm' : texMm ? 'tex' : null,
    guideLines: { top: round((d2.guideTop + 0.5 - rowTop) * texPerRow, 1), bottom: round((d2.guideBottom + 0.5 - rowTop) * texPerRow, 1) },
    strip: { rows: round((d2.guideBottom - d2.guideTop - 1) * texPerRow, 1), opacityRatio: round(d2.stripA, 4) },
    tileHeightPx: round(tileHeightPx, 2),
    tileLengthPx: round(tileLengthPx, 2),
    seamMismatch: round(plan.mismatch, 4),
    aspect: round(aspect, 4),
    meanColor: fields.meanColor.map((c) => round(c, 4)) as [number, number, number],
    quality,
  };
  const appearance: YarnAppearance = {
    id: `photo:${hashReport(report)}`,
    label: options.name ? `Photo ${options.name}` : 'Yarn photo',
    maps,
    coreRatio,
    aspect,
    meanColor: fields.meanColor,
  };
  const binarized = binarizedImage(band2, T, Math.max(0, Math.floor(rowTop)), Math.min(band2.height, Math.ceil(rowTop + 2 * halfRows)));
  const tile = { width: W, height: H, data: new Uint8ClampedArray(maps.albedo.data) };
  for (let i = 0; i < W * H; i++) tile.data[i * 4 + 3] = maps.opacity.data[i * 4];
  progress(1, 'done');
  return { appearance, report, binarized, tile };
}

/** a repeat this clear (bouclé loops and slubs blur it) makes its rows a fair judge of the core (periodic-core.ts). */
const CLEAR_REPEAT = 0.5;

/** Automatic T: Otsu on the band's score histogram (yarn vs background in the band). */
function bandThreshold(band: Band, floor: number): number {
  const o = otsuThreshold(histogram256(band.score));
  return Math.max(Math.ceil(floor) + 2, o.threshold);
}

function tileCentre(g: BandGeometry, col: number, row: number): [number, number] {
  const t = (g.angleDeg * Math.PI) / 180;
  const ux = Math.cos(t);
  const uy = -Math.sin(t);
  const u = g.u0 + col / g.scale;
  const v = -g.halfHeight + row / g.scale;
  return [g.centerX + u * ux - v * uy, g.centerY + u * uy + v * ux];
}

function bandBox(g: BandGeometry, band: Band, ox: number, oy: number, image: RgbaImage): { x: number; y: number; width: number; height: number } {
  const corners = [
    tileCentre(g, band.validStart, 0),
    tileCentre(g, band.validEnd, 0),
    tileCentre(g, band.validStart, band.height),
    tileCentre(g, band.validEnd, band.height),
  ];
  const x0 = Math.max(0, Math.floor(Math.min(...corners.map((c) => c[0])) + ox));
  const y0 = Math.max(0, Math.floor(Math.min(...corners.map((c) => c[1])) + oy));
  const x1 = Math.min(image.width, Math.ceil(Math.max(...corners.map((c) => c[0])) + ox));
  const y1 = Math.min(image.height, Math.ceil(Math.max(...corners.map((c) => c[1])) + oy));
  return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
}

function binarizedImage(band: Band, T: number, r0: number, r1: number): RgbaImage {
  const w = band.validEnd - band.validStart;
  const h = Math.max(1, r1 - r0);
  const bin = binarize(band.score, T);
  const data = new Uint8ClampedArray(w * h * 4);
  for (let r = 0; r < h; r++) {
    for (let c = 0; c < w; c++) {
      const v = bin[(r0 + r) * band.width + band.validStart + c] ? 255 : 0;
      const o = (r * w + c) * 4;
      data[o] = v;
      data[o + 1] = v;
      data[o + 2] = v;
      data[o + 3] = 255;
    }
  }
  return { width: w, height: h, data };
}

function normaliseAngle(a: number): number {
  let x = a % 180;
  if (x <= -90) x += 180;
  if (x > 90) x -= 180;
  return x;
}

function round(x: number, digits: number): number {
  const k = Math.pow(10, digits);
  return Math.round(x * k) / k;
}

function hashReport(r: YarnPhotoReport): string {
  const s = JSON.stringify([r.photoWidth, r.photoHeight, r.threshold, r.angleDeg, r.band, r.periodPx, r.coreDiameterPx, r.meanColor]);
  let h = 0x811c9dc5;
  for (let i = 0; i < s.length; i++) h = Math.imul(h ^ s.charCodeAt(i), 0x01000193) >>> 0;
  return h.toString(16).padStart(8, '0');
}
