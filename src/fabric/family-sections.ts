import type { JsonObject } from './spec-reader';
import type { CommonSpec, FabricKind, FabricSpec } from './spec-types';
import { WARP_KNIT_KEYS, readWarpKnitSection } from './warp-knit/warp-knit-spec';
import { WEFT_KNIT_KEYS, readWeftKnitSection } from './weft-knit/weft-knit-spec';
import { WOVEN_KEYS, readWovenSection } from './woven/woven-spec';

/** A family's own part of the spec: the keys it adds and how it reads and checks them. */
export interface FamilySection {
  keys: readonly string[];
  readSection(top: JsonObject, common: CommonSpec): FabricSpec;
}

/** Every family's spec section by `kind` (with families.ts, the only place that imports families). */
export const FAMILY_SECTIONS: Record<FabricKind, FamilySection> = {
  'weft-knit': { keys: WEFT_KNIT_KEYS, readSection: readWeftKnitSection },
  'warp-knit': { keys: WARP_KNIT_KEYS, readSection: readWarpKnitSection },
  woven: { keys: WOVEN_KEYS, readSection: readWovenSection },
};
