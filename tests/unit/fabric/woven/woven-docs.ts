/** Spec documents the woven tests share: a cloth of one weave, one warp yarn "a" and one weft yarn "b", both tubes (flattened when `flatness` is given). */
export function presetsDoc(weave: string, ends: number, picks: number, warpMm: number, weftMm: number, flatness?: number): Record<string, unknown> {
  const flat = flatness === undefined ? {} : { flatness };
  return {
    version: 1,
    kind: 'woven',
    ends,
    picks,
    yarns: [
      { id: 'a', model: 'tube', coreDiameter: warpMm, appearance: 'builtin:smooth', ...flat },
      { id: 'b', model: 'tube', coreDiameter: weftMm, appearance: 'builtin:red', ...flat },
    ],
    weave,
    warp: { yarns: ['a'] },
    weft: { yarns: ['b'] },
  };
}

/** A region pattern (rows top row first) with a yarn of its own per symbol ("y-" + symbol) and one warp, 0.5 mm tubes. */
export function patternDoc(rows: string[], weaves: Record<string, string> = {}): Record<string, unknown> {
  const symbols = [...new Set(rows.join(''))];
  return {
    version: 1,
    kind: 'woven',
    ends: rows[0].length,
    picks: rows.length,
    yarns: [{ id: 'warp', model: 'tube', coreDiameter: 0.5 }, ...symbols.map((s) => ({ id: `y-${s}`, model: 'tube', coreDiameter: 0.5 }))],
    warp: { yarns: ['warp'] },
    regions: { rows, key: Object.fromEntries(symbols.map((s) => [s, { yarn: `y-${s}`, weave: weaves[s] ?? 'plain' }])) },
  };
}
