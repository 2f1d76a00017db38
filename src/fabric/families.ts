import type { FabricFamily } from './family';
import type { FabricKind } from './spec-types';
import { warpKnit } from './warp-knit/warp-knit-family';
import { weftKnit } from './weft-knit/weft-knit-family';
import { woven } from './woven/woven-family';

/** Every fabric family by the spec's `kind` (the one place that imports families). */
export const FAMILIES: Partial<Record<FabricKind, FabricFamily>> = {
  'weft-knit': weftKnit,
  'warp-knit': warpKnit,
  woven,
};

export function familyOf(kind: FabricKind): FabricFamily {
  const family = FAMILIES[kind];
  if (!family) throw new Error(`no fabric family for kind "${kind}"`);
  return family;
}
