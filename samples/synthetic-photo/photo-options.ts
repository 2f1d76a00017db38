import type { RgbaImage } from '../../src/yarn/appearance';
import type { Neighbour } from './neighbours';

/** What a synthetic yarn photo shows (synthetic-yarn-photo.ts draws it), its defaults and checks. */
export interface SyntheticYarnPhotoOptions {
  seed: number;
  /** photo size, px. */
  width: number;
  height: number;
  /** true core diameter, px. */
  coreDiameterPx: number;
  /** 1–4 plies twisted into the core (the strands of a braid). */
  plies: number;
  /**
   * false: plies twisted round the axis (a plied yarn, a twisted rope); true: a braid — the strands
   * of each half of the visible face lean the other way, meeting at the axis in chevrons.
   */
  braid: boolean;
  /** how dark the grooves between plies or strands are, 0–0.95 (a rope's or braid's deep shade); null: from the plies and the fuzz. */
  grooveDepth: number | null;
  /** repeat period along the axis, px: the ply pattern repeats exactly every twistPeriodPx. */
  twistPeriodPx: number;
  /** hair length cap as a multiple of the core diameter, 0–3 (0 = no hairs). */
  fuzzLength: number;
  /** hairs per 100 px of yarn length (both sides together). */
  fuzzDensity: number;
  /** 0–1: amount of bouclé loops. */
  boucle: number;
  /** yarn axis, degrees counter-clockwise from +x as the photo is viewed (y down). */
  angleDeg: number;
  /** 'light': paper-like grain; 'dark': fine woven-cloth grain. Picks the default backgroundColor. */
  background: 'light' | 'dark';
  /** sRGB 0..1. */
  yarnColor: [number, number, number];
  /** sRGB 0..1, the lit colour at the photo centre. */
  backgroundColor: [number, number, number];
  /** 0–1 grain amplitude. */
  backgroundTexture: number;
  /** 0–1 uneven illumination (vignette + linear gradient). */
  lightingGradient: number;
  /** sensor noise sigma on the 0..255 scale. */
  noise: number;
  /** null: no JPEG round trip; else 1–100. */
  jpegQuality: number | null;
  /** defocus: a Gaussian blur of this σ, px (0: sharp, but for the lens's own slight softness). */
  defocusPx: number;
  /** camera shake: a blur this long along the photo's x, px. */
  motionBlurPx: number;
  /** objects beside the yarn, drawn behind it (neighbours.ts): another yarn, a coil, a finger. */
  neighbours: Neighbour[];
}

export const LIGHT_BACKGROUND: [number, number, number] = [0.9, 0.89, 0.86];
export const DARK_BACKGROUND: [number, number, number] = [0.1, 0.1, 0.11];

export const SYNTHETIC_PHOTO_DEFAULTS: SyntheticYarnPhotoOptions = {
  seed: 1,
  width: 1600,
  height: 1200,
  coreDiameterPx: 90,
  plies: 2,
  braid: false,
  grooveDepth: null,
  twistPeriodPx: 110,
  fuzzLength: 0.6,
  fuzzDensity: 40,
  boucle: 0,
  angleDeg: 12,
  background: 'light',
  yarnColor: [0.78, 0.36, 0.28],
  backgroundColor: LIGHT_BACKGROUND,
  backgroundTexture: 0.35,
  lightingGradient: 0.35,
  noise: 3,
  jpegQuality: null,
  defocusPx: 0,
  motionBlurPx: 0,
  neighbours: [],
};

export interface SyntheticYarnPhotoTruth {
  coreDiameterPx: number;
  periodPx: number;
  angleDeg: number;
  /** the axis passes through this point (the photo centre), px. */
  center: [number, number];
  /** envelope: nothing yarn-coloured lies farther than coreDiameterPx/2 + fuzzLengthPx from the axis. */
  fuzzLengthPx: number;
  /** length of the axis inside the photo, px. */
  yarnLengthPx: number;
}

export interface SyntheticYarnPhoto {
  image: RgbaImage;
  truth: SyntheticYarnPhotoTruth;
  /** the encoded bytes when jpegQuality != null (image is then the decoded JPEG). */
  jpeg: Uint8Array | null;
}

/** Named presets for the shipped samples. */
export const SAMPLE_YARNS: Record<'cotton' | 'mohair' | 'boucle', Partial<SyntheticYarnPhotoOptions> & { label: string }> = {
  cotton: {
    label: 'Cotton, 3-ply, smooth (synthetic photo)',
    seed: 11,
    coreDiameterPx: 84,
    plies: 3,
    twistPeriodPx: 96,
    fuzzLength: 0.3,
    fuzzDensity: 100,
    angleDeg: 14,
    background: 'light',
    yarnColor: [0.2, 0.42, 0.55],
    backgroundColor: [0.9, 0.89, 0.86],
    backgroundTexture: 0.4,
    lightingGradient: 0.4,
  },
  mohair: {
    label: 'Mohair, brushed, long dense halo (synthetic photo)',
    seed: 23,
    coreDiameterPx: 52,
    plies: 2,
    twistPeriodPx: 120,
    fuzzLength: 2.6,
    fuzzDensity: 260,
    angleDeg: -17,
    background: 'dark',
    yarnColor: [0.86, 0.7, 0.76],
    backgroundColor: [0.085, 0.085, 0.095],
    backgroundTexture: 0.5,
    lightingGradient: 0.45,
  },
  boucle: {
    label: 'Bouclé fancy yarn (synthetic photo)',
    seed: 37,
    coreDiameterPx: 80,
    plies: 2,
    twistPeriodPx: 100,
    fuzzLength: 0.4,
    fuzzDensity: 30,
    boucle: 0.85,
    angleDeg: 7,
    background: 'light',
    yarnColor: [0.83, 0.66, 0.38],
    backgroundColor: [0.91, 0.9, 0.88],
    backgroundTexture: 0.35,
    lightingGradient: 0.35,
  },
};

function fail(name: string, value: unknown, want: string): never {
  throw new Error(`Synthetic yarn photo option ${name} is ${JSON.stringify(value)} but must be ${want}.`);
}

export function validate(o: SyntheticYarnPhotoOptions): void {
  const num = (name: keyof SyntheticYarnPhotoOptions, lo: number, hi: number): void => {
    const v = o[name];
    if (typeof v !== 'number' || !Number.isFinite(v) || v < lo || v > hi) fail(name, v, `a number from ${lo} to ${hi}`);
  };
  const int = (name: keyof SyntheticYarnPhotoOptions, lo: number, hi: number): void => {
    const v = o[name];
    if (typeof v !== 'number' || !Number.isInteger(v) || v < lo || v > hi) fail(name, v, `an integer from ${lo} to ${hi}`);
  };
  const rgb = (name: 'yarnColor' | 'backgroundColor'): void => {
    const v = o[name];
    if (!Array.isArray(v) || v.length !== 3 || v.some((c) => typeof c !== 'number' || !(c >= 0 && c <= 1))) {
      fail(name, v, 'three sRGB components from 0 to 1');
    }
  };
  num('seed', -2147483648, 4294967295);
  int('width', 8, 16384);
  int('height', 8, 16384);
  // up to the photo's smaller side: a frame-filling macro shot, the fuzz cut off
  num('coreDiameterPx', 4, Math.min(o.width, o.height));
  int('plies', 1, 4);
  if (typeof o.braid !== 'boolean') fail('braid', o.braid, 'true or false');
  if (o.grooveDepth !== null) num('grooveDepth', 0, 0.95);
  num('twistPeriodPx', 8, 4096);
  num('fuzzLength', 0, 3);
  num('fuzzDensity', 0, 2000);
  num('boucle', 0, 1);
  num('angleDeg', -360, 360);
  if (o.background !== 'light' && o.background !== 'dark') fail('background', o.background, '"light" or "dark"');
  rgb('yarnColor');
  rgb('backgroundColor');
  num('backgroundTexture', 0, 1);
  num('lightingGradient', 0, 1);
  num('noise', 0, 64);
  if (o.jpegQuality !== null) num('jpegQuality', 1, 100);
  num('defocusPx', 0, 32);
  num('motionBlurPx', 0, 64);
  if (!Array.isArray(o.neighbours)) fail('neighbours', o.neighbours, 'an array');
  o.neighbours.forEach((n, i) => {
    if (n.kind !== 'yarn' && n.kind !== 'blob') fail(`neighbours[${i}].kind`, n.kind, '"yarn" or "blob"');
    if (!Number.isFinite(n.b) || !(n.size > 0) || (n.length !== undefined && !(n.length > 0))) fail(`neighbours[${i}]`, n, 'a place b and a positive size (and length)');
  });
}
