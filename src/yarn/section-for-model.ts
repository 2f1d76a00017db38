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
      return tubeSection(r, p.radialSegments, p.coreRatio);
    case 'ribbon':
      return ribbonSection(H);
    case 'grooved-ribbon':
      return groovedRibbonSection(r, H);
    case 'plied':
      return pliedSection(r, p.plies ?? 3, p.radialSegments, p.coreRatio);
    default:
      throw new RangeError(`Unknown yarn model "${String(p.model as unknown)}" (expected tube, ribbon, grooved-ribbon or plied).`);
  }
}
