/**
 * How far to trust a yarn photo's result (issue 11, item 5; DESIGN.md: yarn.json's `quality`):
 * a verdict from what the analysis measured, each reason one sentence with the measured value
 * and what to do differently. "poor" when a measure says the maps cannot be right, "usable" when
 * one says they are rougher than they could be, else "good". A smooth monofilament has no repeat
 * to find: without texture along its core a missing period is no fault.
 */
export type PhotoVerdict = 'good' | 'usable' | 'poor';

export interface PhotoQuality {
  verdict: PhotoVerdict;
  reasons: string[];
}

export interface QualityMeasures {
  /** the core's diameter in photo pixels. */
  corePx: number;
  /** autocorrelation strength of the repeat found (0–1), and whether the core shows any texture along the yarn to repeat. */
  periodStrength: number;
  textured: boolean;
  /** the tile's seam mismatch (seamless-tile.ts). */
  seamMismatch: number;
  /** how much the core's width varies along the yarn: median absolute deviation over the median width. */
  coreWidthVariation: number;
  /** the share of the band's length where the core is missing at the axis (band-measures.ts coreGapShare). */
  coreGapShare: number;
  /** photo px of room beside the core when the photo's (or crop's) edge limited the band, else null. */
  roomBesideCorePx: number | null;
  /** the share of the band left out as something beside the yarn (neighbour-mask.ts). */
  neighbourShare: number;
  /** a strand beside the yarn along its whole length was cropped off (band-fit.ts fuzzExtentRows). */
  strandBeside: boolean;
  /**
   * an automatic threshold raised above Otsu's (threshold-candidates.ts): no core showed at Otsu's
   * (`halo` null), or Otsu's took in a halo of which only that share repeats with the twist.
   */
  thresholdRaised: { from: number; to: number; halo: number | null } | null;
  /** the rows that repeat with the twist (periodic-core.ts) over the core's width, where the repeat is clear; else null. */
  repeatingCoreShare: number | null;
}

/** Below these the core has too few pixels for its maps (poor), or only just enough (usable). */
const CORE_PX = { poor: 16, usable: 32 };
const PERIOD_STRENGTH = { poor: 0.3, usable: 0.5 };
/** seam mismatch (mean |Δ(opacity × luminance)| of the blended strips, luminance 0–255): 1–18 on generated photos of every fuzz, 26–42 on photos of no single strand (issue 11). */
const SEAM = { poor: 22, usable: 12 };
const WIDTH_VARIATION = { poor: 0.2, usable: 0.1 };
/** the core missing at the axis over this share of the band's length: 0–0.4 % on every photo of one strand in the accuracy table, 40 % on a figure of a chart beside a swatch photo. */
const CORE_GAPS = { poor: 0.1, usable: 0.02 };
/** the rows that repeat with the twist cover at least this share of a core measured right (periodic-core.ts: 0.8–1 on the generated photos, 0.69 on a bouclé; 0.4–0.55 where a dense halo joins the core and it comes out 40–130 % wide). */
export const HALO_SHARE = 0.6;
/** a neighbour left out over less than this share of the band (a stray fibre clump) is not worth a word. */
const NEIGHBOUR_SHARE = 0.005;
/** room beside the core, in core diameters, below which the fuzz is likely cut off. */
const ROOM_BESIDE_CORE = 0.75;

export function photoQuality(m: QualityMeasures): PhotoQuality {
  const poor: string[] = [];
  const usable: string[] = [];
  const pct = (x: number): string => `${Math.round(100 * x)} %`;
  const px = m.corePx.toFixed(0);
  if (m.corePx < CORE_PX.poor) poor.push(`The core is only ${px} px across: take the photo closer, or at a higher resolution.`);
  else if (m.corePx < CORE_PX.usable) usable.push(`The core is ${px} px across: a closer photo would give sharper maps.`);
  if (m.textured && m.periodStrength < PERIOD_STRENGTH.poor) poor.push(`No repeat was found along the yarn (strength ${m.periodStrength.toFixed(2)}): photograph a longer, straight piece of one strand.`);
  else if (m.textured && m.periodStrength < PERIOD_STRENGTH.usable) usable.push(`The repeat along the yarn is weak (strength ${m.periodStrength.toFixed(2)}): the tile is cross-faded over a few periods.`);
  if (m.seamMismatch > SEAM.poor) poor.push(`The tile's seam does not match (mismatch ${m.seamMismatch.toFixed(1)}): the photo does not repeat along the yarn.`);
  else if (m.seamMismatch > SEAM.usable) usable.push(`The tile's seam shows a little (mismatch ${m.seamMismatch.toFixed(1)}).`);
  if (m.coreWidthVariation > WIDTH_VARIATION.poor) poor.push(`The core's width varies by ${pct(m.coreWidthVariation)} along the yarn: something touches it, or it is not one strand.`);
  else if (m.coreWidthVariation > WIDTH_VARIATION.usable) usable.push(`The core's width varies by ${pct(m.coreWidthVariation)} along the yarn.`);
  if (m.coreGapShare > CORE_GAPS.poor) poor.push(`The core is missing over ${pct(m.coreGapShare)} of the yarn's length: the photo shows separate things in a row, or a yarn cut or hidden part of the way; photograph one unbroken strand.`);
  else if (m.coreGapShare > CORE_GAPS.usable) usable.push(`The core is missing over ${pct(m.coreGapShare)} of the yarn's length (cut, thin or hidden there).`);
  if (m.roomBesideCorePx !== null && m.roomBesideCorePx < ROOM_BESIDE_CORE * m.corePx) {
    usable.push(`The photo leaves only ${Math.max(0, m.roomBesideCorePx).toFixed(0)} px beside the core: fuzz reaching farther is cut off, and the fuzz is measured from what is visible; leave more background around the yarn.`);
  }
  if (m.strandBeside) usable.push('A thread or yarn runs beside this one along its whole length: it was cut off the band, with any fuzz beyond the gap between them; for the best result, photograph the yarn on its own.');
  if (m.neighbourShare > NEIGHBOUR_SHARE) usable.push(`Something beside the yarn (${pct(m.neighbourShare)} of the band) was left out of the measures and the tile: for the best result, photograph the yarn on its own.`);
  const raised = m.thresholdRaised;
  if (raised !== null) {
    usable.push(
      raised.halo === null
        ? `No solid core showed at the threshold ${raised.from}; ${raised.to} found one: check the diameter against the photo.`
        : `The threshold ${raised.from} took in fuzz as dense as the core (only ${pct(raised.halo)} of that width repeats with the twist); ${raised.to} keeps the part that repeats: check the diameter against the photo.`,
    );
  }
  if (m.repeatingCoreShare !== null && m.repeatingCoreShare < HALO_SHARE) {
    usable.push(`Only ${pct(m.repeatingCoreShare)} of the core's width repeats with the twist: fuzz as dense as the core may be counted in it, so the diameter may be high; check it against the photo, or raise the threshold.`);
  }
  const verdict: PhotoVerdict = poor.length > 0 ? 'poor' : usable.length > 0 ? 'usable' : 'good';
  return { verdict, reasons: [...poor, ...usable] };
}
