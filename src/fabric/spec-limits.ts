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
  /** a CPU mesh (mesh.sweep "cpu", exports, the CLI's builds) beyond this many vertices would not fit a browser tab. */
  maxVertices: 20_000_000,
  /**
   * The GPU sweep (mesh.sweep "gpu", the viewer's default) stores 48 bytes a centerline sample,
   * not 32 a vertex and 24 a quad's indices (≈ a tenth for a tube): a fabric it draws may make
   * this many vertices (a 500 × 500 loop-by-loop tube jersey makes 54 M).
   */
  maxGpuVertices: 60_000_000,
} as const;

/** The vertex limit of a build drawn by `sweep`. */
export function vertexLimit(sweep: 'gpu' | 'cpu'): number {
  return sweep === 'gpu' ? SPEC_LIMITS.maxGpuVertices : SPEC_LIMITS.maxVertices;
}

/** The limit's sentence tail: which meshes it is for. */
export function vertexLimitWords(sweep: 'gpu' | 'cpu'): string {
  return `${vertexLimit(sweep).toLocaleString('en-US')} ${sweep === 'gpu' ? 'for the GPU sweep' : 'for a CPU mesh (mesh.sweep "cpu")'}`;
}

/** Points across one swept section, the most any yarn model uses (for the size limits). */
export function sectionPoints(model: 'tube' | 'ribbon' | 'grooved-ribbon' | 'plied', radialSegments: number, plies = 8): number {
  if (model === 'tube') return radialSegments + 1;
  if (model === 'plied') return pliedPointCount(plies, radialSegments);
  if (model === 'ribbon') return 2;
  return 8;
}
