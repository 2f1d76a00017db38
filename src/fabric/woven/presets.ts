/**
 * The designer's and the tests' woven presets: the built-in weaves on two contrasting yarns, and
 * a segment filling pattern in the manner of the paper's Fig. 4 and Fig. 10 — regions of three
 * colours, one of them in two places apart, so its weft floats across the back between them.
 */
export const WOVEN_WEAVE_PRESETS = ['plain', 'twill 2/2', 'twill 2/1', 'twill 3/1 S', 'satin 5', 'sateen 5', 'satin 8/3', 'basket 2', 'warp rib 2', 'weft rib 2'] as const;

/** A 24 × 24 pattern: a disc (b) on a ground (a), two side bands of c apart from each other. */
export function segmentFillingRows(size = 24): string[] {
  const rows: string[] = [];
  const c = size / 2;
  for (let r = 0; r < size; r++) {
    let row = '';
    for (let e = 0; e < size; e++) {
      const inDisc = (e + 0.5 - c) ** 2 + (r + 0.5 - c) ** 2 < (size * 0.28) ** 2;
      const band = (e < size / 6 || e >= size - size / 6) && r >= size / 4 && r < size - size / 4;
      row += inDisc ? 'b' : band ? 'c' : 'a';
    }
    rows.push(row);
  }
  return rows;
}

/** The segment filling preset's spec document (yarns included). */
export function segmentFillingDocument(size = 24): Record<string, unknown> {
  return {
    version: 1,
    kind: 'woven',
    ends: size,
    picks: size,
    yarns: [
      { id: 'warp', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:cotton', color: '#f4f0e8' },
      { id: 'ground', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:cotton', color: '#d8b040' },
      { id: 'disc', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:red' },
      { id: 'band', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:cotton', color: '#2a56b8' },
    ],
    warp: { yarns: ['warp'] },
    regions: { rows: segmentFillingRows(size), key: { a: { yarn: 'ground', weave: 'plain' }, b: { yarn: 'disc', weave: 'plain' }, c: { yarn: 'band', weave: 'twill 2/1' } } },
  };
}
