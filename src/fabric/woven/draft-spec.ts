import { linearToSrgb, srgbToLinear } from '../../math/srgb';
import { SPEC_LIMITS } from '../spec-limits';
import { defaultSpacing } from './woven-geometry';
import { drawdown, type Rgb, type WifDraft } from './wif/wif-draft';
import { WifError } from './wif/wif-sections';

/**
 * Spec documents for the two woven inputs that are not specs — a WIF draft and a segment filling
 * pattern — to be parsed (and overridden with --set) like any spec. Their yarns are the white
 * cotton tinted to each thread's colour, so the cloth and the dump's `color` show the draft's.
 */
export const TINTED_BASE = 'builtin:cotton';
/** A thread's diameter where the draft gives none, mm (a 20/2 cotton). */
export const DEFAULT_THREAD_MM = 0.5;
/** Thickness over width of the yarns of a draft set closer than round yarns lie: a dense cloth's pressed yarn (Peirce's racetrack sections run 0.3–0.6). */
export const DRAFT_FLATNESS = 0.4;

type Linear = [number, number, number];

/** The sRGB tint that turns an appearance of mean colour `mean` (linear) into the colour `target` (sRGB 0–255). */
export function tintFor(target: Rgb, mean: Linear): string {
  const hex = target.map((c, i) => {
    const want = srgbToLinear(c / 255);
    const t = Math.min(1, want / Math.max(1e-6, mean[i]));
    return Math.round(linearToSrgb(t) * 255).toString(16).padStart(2, '0');
  });
  return '#' + hex.join('');
}

interface YarnDoc {
  id: string;
  model: 'tube';
  coreDiameter: number;
  flatness?: number;
  appearance: string;
  color: string;
}

/**
 * A WIF draft as a woven spec: its drawdown as the weave (the cloth is the draft, end for end),
 * a yarn per warp and per weft colour and thickness, spacing the mean of the draft's (or the
 * default). A draft set closer than round yarns lie is woven at its sett in flattened yarns,
 * narrowed if need be (a note goes to `warnings`). Throws WifError when the draft is larger than a spec builds or has too many colours.
 */
export function wifSpecDocument(d: WifDraft, name: string, baseMean: Linear, warnings?: string[]): Record<string, unknown> {
  const { max } = SPEC_LIMITS.size;
  if (d.ends > max || d.picks > max) throw new WifError(`${name} has ${d.ends} ends × ${d.picks} picks; at most ${max} of each are built.`);
  const yarns: YarnDoc[] = [];
  const keyOf = new Map<string, string>();
  const threadYarns = (side: 'warp' | 'weft', colors: Rgb[], thickness: Array<number | null>): string[] =>
    colors.map((c, i) => {
      const dia = Math.round(Math.min(SPEC_LIMITS.coreDiameter.max, Math.max(SPEC_LIMITS.coreDiameter.min, thickness[i] ?? DEFAULT_THREAD_MM)) * 1000) / 1000;
      const key = `${side} ${c.join(',')} ${dia}`;
      let id = keyOf.get(key);
      if (id === undefined) {
        id = `${side}-${yarns.filter((y) => y.id.startsWith(side)).length + 1}`;
        keyOf.set(key, id);
        yarns.push({ id, model: 'tube', coreDiameter: dia, appearance: TINTED_BASE, color: tintFor(c, baseMean) });
      }
      return id;
    });
  const warp = threadYarns('warp', d.warpColors, d.warpThickness);
  const weft = threadYarns('weft', d.weftColors, d.weftThickness);
  if (yarns.length > SPEC_LIMITS.yarns.max) {
    throw new WifError(`${name} uses ${yarns.length} warp and weft colours (with their thicknesses); at most ${SPEC_LIMITS.yarns.max} yarns are built, so merge some colours in the weaving program.`);
  }
  const raised = drawdown(d);
  const rows: string[] = [];
  for (let p = d.picks - 1; p >= 0; p--) {
    let row = '';
    for (let e = 0; e < d.ends; e++) row += raised[p * d.ends + e] ? '-' : '+';
    rows.push(row);
  }
  const doc: Record<string, unknown> = { version: 1, kind: 'woven', ends: d.ends, picks: d.picks, yarns, weave: { rows }, warp: { yarns: warp }, weft: { yarns: weft }, render: { view: 'front', lighting: 'vsm' } };
  const mean = (list: Array<number | null>): number | undefined => {
    const given = list.filter((v): v is number => v !== null && v > 0);
    return given.length > 0 ? Math.round((given.reduce((a, b) => a + b, 0) / given.length) * 1000) / 1000 : undefined;
  };
  const ws = mean(d.warpSpacing);
  const fs = mean(d.weftSpacing);
  // round yarns cannot lie closer than the default spacing for their diameters. A draft set
  // closer assumes yarns pressed flat, as they are in a dense cloth: they are woven flattened,
  // narrowed where even flat ones would not fit, and the weaver told — the draft's sett is kept
  const dia = (ids: string[]): number => Math.max(...ids.map((id) => yarns.find((y) => y.id === id)!.coreDiameter));
  const round = defaultSpacing(dia(warp), dia(weft), false);
  if ((ws ?? Infinity) >= round.warp && (fs ?? Infinity) >= round.weft) {
    if (ws !== undefined) (doc.warp as Record<string, unknown>).spacing = clampSpacing(ws);
    if (fs !== undefined) (doc.weft as Record<string, unknown>).spacing = clampSpacing(fs);
    return doc;
  }
  const flat = defaultSpacing(dia(warp), dia(weft), false, DRAFT_FLATNESS);
  const scale = Math.min(1, (ws ?? flat.warp) / flat.warp, (fs ?? flat.weft) / flat.weft);
  for (const y of yarns) {
    y.coreDiameter = Math.max(SPEC_LIMITS.coreDiameter.min, Math.floor(y.coreDiameter * scale * 1000) / 1000);
    y.flatness = DRAFT_FLATNESS;
  }
  const sett = [ws === undefined ? null : `${ws} mm between ends`, fs === undefined ? null : `${fs} mm between picks`].filter(Boolean).join(' and ');
  const widest = Math.max(...yarns.map((y) => y.coreDiameter));
  warnings?.push(`[WARP]/[WEFT] Spacing: round yarns of these thicknesses cannot lie ${sett}; they are woven at the draft's sett, pressed flat (thickness ${DRAFT_FLATNESS} of the width)${scale < 1 ? ` and at most ${widest} mm wide` : ''}.`);
  const spaced = defaultSpacing(dia(warp), dia(weft), false, DRAFT_FLATNESS);
  (doc.warp as Record<string, unknown>).spacing = clampSpacing(Math.max(ws ?? spaced.warp, spaced.warp));
  (doc.weft as Record<string, unknown>).spacing = clampSpacing(Math.max(fs ?? spaced.weft, spaced.weft));
  return doc;
}

function clampSpacing(mm: number): number {
  return Math.min(SPEC_LIMITS.loopSize.max, Math.max(SPEC_LIMITS.loopSize.min, mm));
}

/** A pattern's regions (image/pattern-image.ts's PatternRegions) as a segment filling spec, plain weave in every region. */
export function patternSpecDocument(pattern: { width: number; height: number; rows: string[]; symbols: string[]; colors: string[] }, baseMean: Linear): Record<string, unknown> {
  const yarns = pattern.symbols.map((s, i) => ({ id: `region-${s}`, model: 'tube', coreDiameter: DEFAULT_THREAD_MM, appearance: TINTED_BASE, color: tintFor(hexRgb(pattern.colors[i]), baseMean) }));
  // the warp: one white end throughout, as a segment filling loom is warped
  yarns.push({ id: 'warp', model: 'tube', coreDiameter: DEFAULT_THREAD_MM, appearance: TINTED_BASE, color: '#ffffff' });
  const key = Object.fromEntries(pattern.symbols.map((s) => [s, { yarn: `region-${s}`, weave: 'plain' }]));
  return { version: 1, kind: 'woven', ends: pattern.width, picks: pattern.height, yarns, warp: { yarns: ['warp'] }, regions: { rows: pattern.rows, key }, render: { view: 'front', lighting: 'vsm' } };
}

function hexRgb(hex: string): Rgb {
  return [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as Rgb;
}

