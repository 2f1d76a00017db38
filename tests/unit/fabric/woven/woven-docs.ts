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

/** Seeded patterns of overlapping rectangles: `count` of them, W × H up to the given sizes, regions b… taking `weaves`. */
export function rectanglePatterns(seed: number, count: number, maxW: number, maxH: number, rectangles: number): string[][] {
  const rnd = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  const out: string[][] = [];
  for (let n = 0; n < count; n++) {
    const W = 8 + Math.floor(rnd() * (maxW - 7));
    const H = 6 + Math.floor(rnd() * (maxH - 5));
    const k = 2 + Math.floor(rnd() * 3);
    const g = Array.from({ length: H }, () => Array<string>(W).fill('a'));
    for (let r = 0; r < rectangles; r++) {
      const [x0, y0] = [Math.floor(rnd() * W), Math.floor(rnd() * H)];
      const [w, h] = [1 + Math.floor((rnd() * W) / 2), 1 + Math.floor((rnd() * H) / 2)];
      const c = 'abcd'[1 + Math.floor(rnd() * (k - 1))];
      for (let y = y0; y < Math.min(H, y0 + h); y++) for (let x = x0; x < Math.min(W, x0 + w); x++) g[y][x] = c;
    }
    out.push(g.map((row) => row.join('')));
  }
  return out;
}
