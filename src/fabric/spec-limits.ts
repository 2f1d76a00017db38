import { pliedPointCount } from '../yarn/plied';

/** Limits a user can rely on (README "Spec format"). */
export const SPEC_LIMITS = {
  size: { min: 1, max: 2000 },
  yarns: { max: 16 },
  coreDiameter: { min: 0.05, max: 20 },
  flatness: { min: 0.2, max: 1 },
  fuzzWidth: { min: 0, max: 40 },
  loopSize: { min: 0.05, max: 200 },
  samplesPerLoop: { min: 4, max: 128 },
  radialSegments: { min: 3, max: 64 },
  /** a loop-by-loop build beyond this many vertices would not fit a browser tab. */
  maxVertices: 20_000_000,
} as const;

/** Points across one swept section, the most any yarn model uses (for the size limits). */
export function sectionPoints(model: 'tube' | 'ribbon' | 'grooved-ribbon' | 'plied', radialSegments: number, plies = 8): number {
  if (model === 'tube') return radialSegments + 1;
  if (model === 'plied') return pliedPointCount(plies, radialSegments);
  if (model === 'ribbon') return 2;
  return 8;
}
