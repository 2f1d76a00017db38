/**
 * A woven spec document as the designer writes it (the panel's woven base), and the ways one
 * comes about: the first woven fabric from another mode's common keys, a normalized spec shown
 * again, and a draft or pattern document (from a WIF file or a pattern image) made shorter
 * without changing the cloth.
 *
 * The document leaves out what follows the yarns — a thread spacing and a selvedge the parser
 * would choose itself — so that the cloth keeps following the yarns until the designer types a
 * sett or picks a selvedge; a value the spec chose itself is kept.
 */
import { parseSpec } from '../fabric/spec';
import type { CommonSpec, WeaveSpec, WovenSpec } from '../fabric/spec-types';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { shortestRepeat } from './yarn-order';

/** A weave as the document writes it: a built-in name, or its matrix rows (top row = last pick). */
export type WeaveDocument = string | { rows: string[] };

export interface WovenDocument extends Omit<WovenSpec, 'weave' | 'warp' | 'weft' | 'regions'> {
  weave: WeaveDocument;
  warp: { yarns?: string[]; spacing?: number };
  weft: { yarns?: string[]; spacing?: number; selvedge?: 'turn' | 'cut' };
  regions?: { rows: string[]; key: Record<string, { yarn: string; weave: WeaveDocument }> };
}

export function weaveDocument(w: WeaveSpec): WeaveDocument {
  return w.preset !== null ? w.preset : { rows: [...w.rows] };
}

/** The common keys of `spec` as the start of a woven cloth: plain weave, warp yarn a, weft yarn b (or a). */
export function firstWoven(spec: CommonSpec): WovenDocument {
  const { version, wales, courses, yarns, mesh, replicate, seed, render } = structuredClone(spec);
  const ids = yarns.map((y) => y.id);
  return {
    version, kind: 'woven', wales, courses, ends: wales, picks: courses, yarns, mesh, replicate, seed, render,
    weave: 'plain',
    warp: { yarns: [ids[0]] },
    weft: { yarns: [ids[1 % ids.length]] },
  };
}

/**
 * A normalized woven spec as the panel's base: weaves by name where they have one, and the
 * spacing and selvedge left out where they are what the parser would choose for these yarns.
 */
export function wovenDocument(spec: WovenSpec): WovenDocument {
  const doc: WovenDocument = {
    ...structuredClone(spec),
    weave: weaveDocument(spec.weave),
    warp: { yarns: [...spec.warp.yarns] },
    weft: spec.regions ? {} : { yarns: [...spec.weft.yarns] },
    regions: undefined,
  };
  delete doc.regions;
  if (spec.regions) {
    const key: NonNullable<WovenDocument['regions']>['key'] = {};
    for (const [s, k] of Object.entries(spec.regions.key)) key[s] = { yarn: k.yarn, weave: weaveDocument(k.weave) };
    doc.regions = { rows: [...spec.regions.rows], key };
  }
  let auto: WovenSpec | null;
  try {
    auto = parseSpec(doc, REGISTERED_APPEARANCES) as WovenSpec;
  } catch {
    auto = null;
  }
  if (!auto || auto.warp.spacing !== spec.warp.spacing) doc.warp.spacing = spec.warp.spacing;
  if (!auto || auto.weft.spacing !== spec.weft.spacing) doc.weft.spacing = spec.weft.spacing;
  if (!spec.regions && (!auto || auto.weft.selvedge !== spec.weft.selvedge)) doc.weft.selvedge = spec.weft.selvedge;
  return doc;
}

/**
 * A draft's or pattern's document with this fabric's own settings (mesh, rendering, seed, and
 * replication where the cloth can have it): the file brings the structure and the yarns.
 */
export function withSettingsOf(doc: Record<string, unknown>, current: CommonSpec | null): Record<string, unknown> {
  if (!current) return doc;
  const out: Record<string, unknown> = { ...doc, mesh: structuredClone(current.mesh), seed: current.seed, render: structuredClone(current.render) };
  // a region pattern never repeats, so it cannot be replicated "always"
  out.replicate = doc.regions !== undefined && current.replicate === 'always' ? 'auto' : current.replicate;
  return out;
}

/**
 * A WIF draft's document made short: its drawdown (the whole cloth, end for end) cut to the
 * smallest repeat that weaves the same cloth at this size, and its yarn orders to their repeats.
 * The cloth built is the same; the matrix a designer reads and the link are far shorter.
 */
export function compactDraft(doc: Record<string, unknown>): Record<string, unknown> {
  const out = { ...doc };
  const weave = doc.weave as { rows?: unknown } | undefined;
  if (weave && Array.isArray(weave.rows) && weave.rows.every((r) => typeof r === 'string')) out.weave = { rows: smallestWeave(weave.rows as string[]) };
  for (const side of ['warp', 'weft'] as const) {
    const t = doc[side] as { yarns?: unknown } | undefined;
    if (t && Array.isArray(t.yarns)) out[side] = { ...t, yarns: shortestRepeat(t.yarns) };
  }
  return out;
}

/**
 * The smallest matrix whose repetition from the bottom-left corner (pick 1 = the last row) gives
 * every cell of `rows`; `rows` itself when none is smaller.
 */
export function smallestWeave(rows: readonly string[]): string[] {
  const picks = rows.length;
  const ends = rows[0]?.length ?? 0;
  if (picks === 0 || ends === 0 || rows.some((r) => r.length !== ends)) return [...rows];
  const cell = (p: number, e: number): string => rows[picks - 1 - p][e];
  let pe = ends;
  for (let q = 1; q < ends; q++) {
    let ok = true;
    for (let p = 0; p < picks && ok; p++) for (let e = q; e < ends && ok; e++) ok = cell(p, e) === cell(p, e - q);
    if (ok) {
      pe = q;
      break;
    }
  }
  let pp = picks;
  for (let q = 1; q < picks; q++) {
    let ok = true;
    for (let p = q; p < picks && ok; p++) ok = rows[picks - 1 - p].slice(0, pe) === rows[picks - 1 - (p - q)].slice(0, pe);
    if (ok) {
      pp = q;
      break;
    }
  }
  const out: string[] = [];
  for (let p = pp - 1; p >= 0; p--) out.push(rows[picks - 1 - p].slice(0, pe));
  return out;
}
