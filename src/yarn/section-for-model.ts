import type { CrossSection } from './cross-section';
import { requirePositive } from './cross-section';
import { groovedRibbonSection } from './grooved-ribbon';
import { pliedSection } from './plied';
import { ribbonSection } from './ribbon';
import { tubeSection } from './tube';

export interface SectionParams {
  model: 'tube' | 'ribbon' | 'grooved-ribbon' | 'plied';
  /** plied only: circles around the axis (default 3). */
  plies?: number;
  /** core diameter 2r, mm. */
  coreDiameter: number;
  /** fuzz width on each side of the core, mm. */
  fuzzWidth: number;
  /** segments around a tube section. */
  radialSegments: number;
  /** tube and plied: thickness (along t) over width (along s); 1 or absent: round. */
  flatness?: number;
  /** core ratio X/N of the appearance (Eq. 3–4); used by the tube's texture band. */
  coreRatio: number;
}

/** The cross-section of a yarn model (§4.1, Fig. 6–7), with texture width H = coreDiameter + 2·fuzzWidth. */
export function sectionForModel(p: SectionParams): CrossSection {
  requirePositive('Yarn coreDiameter', p.coreDiameter);
  if (!(Number.isFinite(p.fuzzWidth) && p.fuzzWidth >= 0)) {
    throw new RangeError(`Yarn fuzzWidth must be a non-negative number of millimetres, got ${String(p.fuzzWidth)}.`);
  }
  const r = p.coreDiameter / 2;
  const H = p.coreDiameter + 2 * p.fuzzWidth;
  switch (p.model) {
    case 'tube':
      return flattened(tubeSection(r, p.radialSegments, p.coreRatio), p.flatness ?? 1);
    case 'ribbon':
      return ribbonSection(H);
    case 'grooved-ribbon':
      return groovedRibbonSection(r, H);
    case 'plied':
      return flattened(pliedSection(r, p.plies ?? 3, p.radialSegments, p.coreRatio), p.flatness ?? 1);
    default:
      throw new RangeError(`Unknown yarn model "${String(p.model as unknown)}" (expected tube, ribbon, grooved-ribbon or plied).`);
  }
}

/**
 * A section pressed flat: t scaled by `f`, the width kept. Normals of the scaled shape are the
 * old ones with their t scaled by 1/f (the inverse transpose of the scaling), renormalized.
 */
function flattened(sec: CrossSection, f: number): CrossSection {
  if (f === 1) return sec;
  if (!(Number.isFinite(f) && f > 0 && f <= 1)) throw new RangeError(`Yarn flatness must be in (0, 1], got ${String(f)}.`);
  for (let i = 0; i < sec.pointCount; i++) {
    sec.points[2 * i + 1] *= f;
    const ns = sec.normals[2 * i];
    const nt = sec.normals[2 * i + 1] / f;
    const len = Math.hypot(ns, nt);
    sec.normals[2 * i] = ns / len;
    sec.normals[2 * i + 1] = nt / len;
  }
  return sec;
}
