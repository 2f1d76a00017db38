import { WifError, readWifText, type WifEntry, type WifSection } from './wif-sections';

/**
 * A weave draft read from a WIF file (version 1.1 and the 1.2 files some programs write), and its
 * drawdown. Required: [WEAVING] Shafts (and Treadles when a tie-up is used), [WARP] and [WEFT]
 * Threads, [THREADING], and either [LIFTPLAN] or [TIEUP] with [TREADLING]. Entries list shafts or
 * treadles as "1,2,4"; empty or 0 is none (an unthreaded end, a pick with no treadle). Errors
 * name the section and line; forgivable problems (unknown colour indices, text the standard does
 * not know) are warnings, and the draft is read on.
 */
export type Rgb = [number, number, number];

export interface WifDraft {
  ends: number;
  picks: number;
  shafts: number;
  /** true: listed shafts rise (the standard's default); false: they sink. */
  risingShed: boolean;
  /** per end (0-based), the shafts (1-based) it is threaded on; empty: unthreaded. */
  threading: number[][];
  /** per pick (0-based), the shafts the liftplan, or the tie-up of its treadles, moves. */
  shed: number[][];
  warpColors: Rgb[];
  weftColors: Rgb[];
  /** mm per end and per pick (null where the file gives none). */
  warpSpacing: Array<number | null>;
  weftSpacing: Array<number | null>;
  warpThickness: Array<number | null>;
  weftThickness: Array<number | null>;
  warnings: string[];
}

/** A thread's colour where the file names none, or names one it does not define. */
const NO_COLOUR: Rgb = [128, 128, 128];
/** The most ends or picks a draft may have. */
export const MAX_THREADS = 10_000;

const TRUE = new Set(['TRUE', 'YES', 'ON', '1']);
const FALSE = new Set(['FALSE', 'NO', 'OFF', '0']);

export function readWif(text: string): WifDraft {
  const { sections, warnings } = readWifText(text);
  const need = (name: string): WifSection => {
    const s = sections.get(name);
    if (!s) throw new WifError(`the WIF file has no [${name}] section, which a draft needs.`);
    return s;
  };
  const where = (s: WifSection, e?: WifEntry): string => `[${s.name}]${e ? ` line ${e.line}` : ` (line ${s.line})`}`;
  const integer = (s: WifSection, key: string, min: number, max: number): number => {
    const e = s.entries.get(key);
    if (!e) throw new WifError(`${where(s)} has no ${key}= entry, which a draft needs.`);
    const n = Number(e.value);
    if (!Number.isInteger(n) || n < min || n > max) throw new WifError(`${where(s, e)}: ${key} must be a whole number ${min}–${max}, got "${e.value}".`);
    return n;
  };
  const flag = (s: WifSection | undefined, key: string, fallback: boolean): boolean => {
    const e = s?.entries.get(key);
    if (!e || e.value === '') return fallback;
    const v = e.value.toUpperCase();
    if (TRUE.has(v)) return true;
    if (FALSE.has(v)) return false;
    warnings.push(`${where(s!, e)}: ${key}="${e.value}" is not true or false; read as ${fallback}.`);
    return fallback;
  };

  const weaving = need('WEAVING');
  const warp = need('WARP');
  const weft = need('WEFT');
  const shafts = integer(weaving, 'SHAFTS', 1, 256);
  const ends = integer(warp, 'THREADS', 1, MAX_THREADS);
  const picks = integer(weft, 'THREADS', 1, MAX_THREADS);
  const risingShed = flag(weaving, 'RISING SHED', true);

  /** Every entry of a numbered section as (index, list of numbers 1..max), both checked. */
  const lists = (s: WifSection, count: number, countWhat: string, item: string, max: number, maxWhat: string): number[][] => {
    const out: number[][] = Array.from({ length: count }, () => []);
    for (const e of s.entries.values()) {
      const index = Number(e.key);
      if (!Number.isInteger(index) || index < 1) {
        warnings.push(`${where(s, e)}: "${e.key}" is not a thread number; the line is ignored.`);
        continue;
      }
      if (index > count) {
        // programs write empty entries past the end ("5=0" in a 4-end draft): harmless, a warning
        const empty = e.value.split(',').every((t) => t.trim() === '' || t.trim() === '0');
        if (!empty) throw new WifError(`${where(s, e)}: ${item} ${index} is beyond ${countWhat}=${count}; the counts disagree.`);
        warnings.push(`${where(s, e)}: ${item} ${index} is beyond ${countWhat}=${count} and lists nothing; ignored.`);
        continue;
      }
      for (const part of e.value.split(',')) {
        const t = part.trim();
        if (t === '' || t === '0') continue;
        const n = Number(t);
        if (!Number.isInteger(n) || n < 0) throw new WifError(`${where(s, e)}: "${t}" is not a number.`);
        if (n > max) throw new WifError(`${where(s, e)}: ${item} ${index} uses ${n}, but ${maxWhat}=${max}.`);
        if (!out[index - 1].includes(n)) out[index - 1].push(n);
      }
    }
    return out;
  };

  const threading = lists(need('THREADING'), ends, '[WARP] Threads', 'end', shafts, '[WEAVING] Shafts');
  let shed: number[][];
  const liftplan = sections.get('LIFTPLAN');
  if (liftplan) {
    shed = lists(liftplan, picks, '[WEFT] Threads', 'pick', shafts, '[WEAVING] Shafts');
  } else {
    if (!sections.has('TIEUP') || !sections.has('TREADLING')) throw new WifError('the WIF file has neither a [LIFTPLAN] nor a [TIEUP] with a [TREADLING]; one of them says which shafts each pick moves.');
    const treadles = integer(weaving, 'TREADLES', 1, 1024);
    const tieup = lists(need('TIEUP'), treadles, '[WEAVING] Treadles', 'treadle', shafts, '[WEAVING] Shafts');
    const treadling = lists(need('TREADLING'), picks, '[WEFT] Threads', 'pick', treadles, '[WEAVING] Treadles');
    shed = treadling.map((ts) => [...new Set(ts.flatMap((t) => tieup[t - 1]))].sort((a, b) => a - b));
  }

  /** A side's value for every thread, with the per-thread overrides of section `overrides` (empty: the side's). */
  const perThread = <T>(fallback: T, overrides: string, count: number, read: (s: WifSection, e: WifEntry) => T | null): T[] => {
    const out: T[] = Array.from({ length: count }, () => fallback);
    const s = sections.get(overrides);
    for (const e of s?.entries.values() ?? []) {
      const i = Number(e.key);
      if (!Number.isInteger(i) || i < 1 || i > count) {
        warnings.push(`${where(s!, e)}: "${e.key}" is not a thread of this draft; the line is ignored.`);
        continue;
      }
      const v = read(s!, e);
      if (v !== null) out[i - 1] = v;
    }
    return out;
  };

  const palette = colourTable(sections, warnings);
  const colours = (side: WifSection, overrides: string, count: number): Rgb[] => {
    const base = side.entries.get('COLOR');
    const fallback = base ? colourOf(palette, base.value, where(side, base), NO_COLOUR, warnings) : NO_COLOUR;
    return perThread(fallback, overrides, count, (s, e) => (e.value === '' ? null : colourOf(palette, e.value, where(s, e), fallback, warnings)));
  };

  const measure = (side: WifSection, key: string, overrides: string, count: number): Array<number | null> => {
    const mm = unitsToMm(side, warnings);
    const read = (s: WifSection, e: WifEntry): number | null => {
      if (e.value === '') return null;
      const v = Number(e.value);
      if (!(v > 0) || !Number.isFinite(v)) {
        warnings.push(`${where(s, e)}: "${e.value}" is not a positive length; ignored.`);
        return null;
      }
      return v * mm;
    };
    const base = side.entries.get(key);
    return perThread(base ? read(side, base) : null, overrides, count, read);
  };

  return {
    ends,
    picks,
    shafts,
    risingShed,
    threading,
    shed,
    warpColors: colours(warp, 'WARP COLORS', ends),
    weftColors: colours(weft, 'WEFT COLORS', picks),
    warpSpacing: measure(warp, 'SPACING', 'WARP SPACING', ends),
    weftSpacing: measure(weft, 'SPACING', 'WEFT SPACING', picks),
    warpThickness: measure(warp, 'THICKNESS', 'WARP THICKNESS', ends),
    weftThickness: measure(weft, 'THICKNESS', 'WEFT THICKNESS', picks),
    warnings,
  };
}

/**
 * The drawdown: raised[p·ends + e] = 1 where warp end e lies over pick p. Rising shed: an end is
 * up when a shaft it is threaded on rises; sinking shed: when not every shaft it is on sinks. An
 * unthreaded end stays down (the weft covers it) either way.
 */
export function drawdown(d: WifDraft): Uint8Array {
  const raised = new Uint8Array(d.ends * d.picks);
  for (let p = 0; p < d.picks; p++) {
    const moved = new Set(d.shed[p]);
    for (let e = 0; e < d.ends; e++) {
      const on = d.threading[e];
      if (on.length === 0) continue;
      const up = d.risingShed ? on.some((s) => moved.has(s)) : !on.every((s) => moved.has(s));
      if (up) raised[p * d.ends + e] = 1;
    }
  }
  return raised;
}

interface Palette {
  colours: Map<number, Rgb>;
  range: [number, number];
}

function colourTable(sections: Map<string, WifSection>, warnings: string[]): Palette {
  const palette = sections.get('COLOR PALETTE');
  let range: [number, number] = [0, 255];
  const r = palette?.entries.get('RANGE');
  if (r) {
    const [lo, hi] = r.value.split(',').map((v) => Number(v.trim()));
    if (Number.isFinite(lo) && Number.isFinite(hi) && hi > lo) range = [lo, hi];
    else warnings.push(`[COLOR PALETTE] line ${r.line}: Range="${r.value}" is not "low,high"; 0,255 is used.`);
  }
  const colours = new Map<number, Rgb>();
  const table = sections.get('COLOR TABLE');
  for (const e of table?.entries.values() ?? []) {
    const parts = e.value.split(',').map((v) => Number(v.trim()));
    if (!Number.isInteger(Number(e.key)) || parts.length !== 3 || parts.some((v) => !Number.isFinite(v))) {
      warnings.push(`[COLOR TABLE] line ${e.line}: "${e.key}=${e.value}" is not "index=r,g,b"; ignored.`);
      continue;
    }
    const scale = (v: number): number => Math.round((255 * (Math.min(range[1], Math.max(range[0], v)) - range[0])) / (range[1] - range[0]));
    colours.set(Number(e.key), [scale(parts[0]), scale(parts[1]), scale(parts[2])]);
  }
  return { colours, range };
}

function colourOf(palette: Palette, value: string, where: string, fallback: Rgb, warnings: string[]): Rgb {
  const c = palette.colours.get(Number(value.split(',')[0].trim()));
  if (c) return c;
  warnings.push(`${where}: colour ${value} is not in [COLOR TABLE]; ${fallback === NO_COLOUR ? 'grey' : "the side's colour"} is used.`);
  return fallback;
}

/** mm per unit of a side's Spacing and Thickness (Units=Decipoints, Inches or Centimeters). */
function unitsToMm(side: WifSection, warnings: string[]): number {
  const e = side.entries.get('UNITS');
  const u = (e?.value ?? '').toUpperCase();
  if (u === 'CENTIMETERS' || u === 'CENTIMETRES') return 10;
  if (u === 'INCHES') return 25.4;
  if (u === 'DECIPOINTS') return 25.4 / 720;
  if (e) warnings.push(`[${side.name}] line ${e.line}: Units="${e.value}" is not Decipoints, Inches or Centimeters; read as centimeters.`);
  return 10;
}
