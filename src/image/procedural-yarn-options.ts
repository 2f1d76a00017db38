/** Options of the procedural yarn (procedural-yarn.ts), their defaults and their checks. */

export interface ProceduralYarnOptions {
  seed: number;
  /** tile length along the yarn (x), px. */
  lengthPx: number;
  /** tile width across the yarn (y), px. */
  widthPx: number;
  /** share of widthPx taken by the opaque core band, centred. */
  coreRatio: number;
  plies: number;
  /** whole turns of the ply helix per tile length (an integer, so the tile repeats). */
  twistPerTile: number;
  /** hair count multiplier; 1 ≈ 64 stray hairs and 45 short halo fibres per side per core diameter of yarn length. */
  fuzzDensity: number;
  /** longest hair, as a multiple of the core diameter. */
  fuzzLength: number;
  /** mean colour, sRGB 0..1. */
  color: [number, number, number];
  /** 0..1: ply-to-ply, fibre-to-fibre and along-the-yarn colour variation (heather). */
  colorVariation: number;
}

/** A fuzzy mohair-like wool: thin plied core, long soft hairs. */
export const PROCEDURAL_YARN_DEFAULTS: ProceduralYarnOptions = {
  seed: 1,
  lengthPx: 512,
  widthPx: 256,
  coreRatio: 0.34,
  plies: 2,
  twistPerTile: 2,
  fuzzDensity: 1.2,
  fuzzLength: 0.95,
  color: [0.9, 0.86, 0.79],
  colorVariation: 0.1,
};

function fail(name: string, value: unknown, want: string): never {
  throw new Error(`Procedural yarn option ${name} is ${JSON.stringify(value)} but must be ${want}.`);
}

export function validate(o: ProceduralYarnOptions): void {
  const int = (name: keyof ProceduralYarnOptions, lo: number, hi: number): void => {
    const v = o[name] as number;
    if (!Number.isInteger(v) || v < lo || v > hi) fail(name, v, `an integer from ${lo} to ${hi}`);
  };
  const num = (name: keyof ProceduralYarnOptions, lo: number, hi: number, open = false): void => {
    const v = o[name] as number;
    if (typeof v !== 'number' || !Number.isFinite(v) || v < lo || v > hi || (open && (v === lo || v === hi))) {
      fail(name, v, `a number ${open ? 'strictly ' : ''}between ${lo} and ${hi}`);
    }
  };
  if (!Number.isFinite(o.seed)) fail('seed', o.seed, 'a finite number');
  int('lengthPx', 16, 8192);
  int('widthPx', 16, 8192);
  num('coreRatio', 0, 1, true);
  int('plies', 1, 12);
  int('twistPerTile', 0, 64);
  num('fuzzDensity', 0, 20);
  num('fuzzLength', 0, 10);
  num('colorVariation', 0, 1);
  if (!Array.isArray(o.color) || o.color.length !== 3 || o.color.some((c) => !(c >= 0 && c <= 1))) {
    fail('color', o.color, 'three sRGB components between 0 and 1');
  }
}
