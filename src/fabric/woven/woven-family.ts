import type { FabricFamily } from '../family';
import type { WovenSpec } from '../spec-types';
import { wovenPlan, type WovenPlan } from './woven-plan';
import { wovenStrands } from './woven-strands';

/** Weaving (the segment-filling paper): weaves and WIF drafts, segment filling insertion from a pattern. */
export const woven: FabricFamily<WovenSpec, WovenPlan> = {
  kind: 'woven',
  plan: wovenPlan,
  strands: wovenStrands,
};
