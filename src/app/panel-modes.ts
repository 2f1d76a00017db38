/**
 * The designer's modes, one per fabric family (#structure): weft knit (Stitches, the loop
 * sliders, the yarn layout), warp knit (Guide bars) and woven (Weave, Warp and weft). Size,
 * yarns and rendering are shared controls, but each mode keeps its own values; a mode shown for
 * the first time starts from the common keys of the mode on screen (its size, yarns and
 * rendering) with its family's default structure.
 */
import { defaultSpec, parseSpec } from '../fabric/spec';
import type { CommonSpec, FabricKind, WeftKnitSpec } from '../fabric/spec-types';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import type { WarpKnitDocument } from './warp-designer';
import type { WovenDocument } from './woven-document';

/** The families the panel edits. */
export type Structure = FabricKind;

/** What the panel hands to `onChange`: a weft-knit spec, or a warp-knit or woven spec document. */
export type PanelSpec = WeftKnitSpec | WarpKnitDocument | WovenDocument;

export const STRUCTURE_OPTIONS: readonly { value: Structure; label: string }[] = [
  { value: 'weft-knit', label: 'Weft knit' },
  { value: 'warp-knit', label: 'Warp knit' },
  { value: 'woven', label: 'Woven' },
];

/** Which sections each mode shows (the others are hidden, their editors keep their text). */
export const MODE_SECTIONS: Record<Structure, readonly string[]> = {
  'weft-knit': ['Stitches'],
  'warp-knit': ['Guide bars'],
  woven: ['Weave', 'Warp and weft'],
};

/** A first weft knit from another mode's common keys: jersey, default loop (the parser's defaults). */
export function firstWeft(from: CommonSpec): WeftKnitSpec {
  const { version, wales, courses, yarns, mesh, replicate, seed, render } = from;
  try {
    return parseSpec({ version, kind: 'weft-knit', wales, courses, yarns, mesh, replicate, seed, render }, REGISTERED_APPEARANCES) as WeftKnitSpec;
  } catch {
    return defaultSpec(REGISTERED_APPEARANCES) as WeftKnitSpec;
  }
}
