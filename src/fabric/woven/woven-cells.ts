import type { WovenSpec } from '../spec-types';
import { weaveAt, weaveFromRows, type Weave } from './weaves';

/**
 * The cloth cell by cell (end e, pick p; `[p · ends + e]`, pick 0 first woven, end 0 leftmost):
 * which weft class crosses the end there and how — the paper's matrices Z_k (a class's cells) and
 * Y_k (its weave filling them: 1 weft over, −1 under). A class is a region of a segment filling
 * pattern, or a weft yarn of an ordinary cloth (its picks by `weft.yarns`).
 */
export interface WovenCells {
  ends: number;
  picks: number;
  classes: number;
  classOf: Uint8Array;
  interlacement: Int8Array;
  /** per class, the index of its yarn in spec.yarns. */
  classYarn: number[];
  /** per class, its symbol in the pattern (regions) or its yarn id. */
  classNames: string[];
}

/** A weave from the spec (rows already checked by the spec reader). */
export function specWeave(rows: string[]): Weave {
  const w = weaveFromRows(rows);
  if (typeof w === 'string') throw new Error(`woven: a checked weave failed to read (${w})`);
  return w;
}

export function wovenCells(spec: WovenSpec): WovenCells {
  const { ends, picks } = spec;
  const yarnIndex = (id: string): number => spec.yarns.findIndex((y) => y.id === id);
  const classOf = new Uint8Array(ends * picks);
  const interlacement = new Int8Array(ends * picks);
  if (spec.regions) {
    const symbols = Object.keys(spec.regions.key);
    const weaves = symbols.map((s) => specWeave(spec.regions!.key[s].weave.rows));
    const index = new Map(symbols.map((s, i) => [s, i]));
    const rows = spec.regions.rows;
    for (let p = 0; p < picks; p++) {
      // the pattern repeats over the cloth, its bottom row at the first pick
      const row = rows[rows.length - 1 - (p % rows.length)];
      for (let e = 0; e < ends; e++) {
        const c = index.get(row[e % row.length])!;
        classOf[p * ends + e] = c;
        interlacement[p * ends + e] = weaveAt(weaves[c], e, p);
      }
    }
    return { ends, picks, classes: symbols.length, classOf, interlacement, classYarn: symbols.map((s) => yarnIndex(spec.regions!.key[s].yarn)), classNames: symbols };
  }
  const weave = specWeave(spec.weave.rows);
  const ids = [...new Set(spec.weft.yarns)];
  for (let p = 0; p < picks; p++) {
    const c = ids.indexOf(spec.weft.yarns[p % spec.weft.yarns.length]);
    for (let e = 0; e < ends; e++) {
      classOf[p * ends + e] = c;
      interlacement[p * ends + e] = weaveAt(weave, e, p);
    }
  }
  return { ends, picks, classes: ids.length, classOf, interlacement, classYarn: ids.map(yarnIndex), classNames: ids };
}

/** `--dump interlacement`: raised[p][e] = 1 where warp end e+1 lies over pick p+1 (the weft under). */
export function interlacementDump(cells: WovenCells): { ends: number; picks: number; raised: number[][] } {
  const raised: number[][] = [];
  for (let p = 0; p < cells.picks; p++) {
    const row: number[] = new Array(cells.ends);
    for (let e = 0; e < cells.ends; e++) row[e] = cells.interlacement[p * cells.ends + e] < 0 ? 1 : 0;
    raised.push(row);
  }
  return { ends: cells.ends, picks: cells.picks, raised };
}
