/** Spec documents the woven tests share: a cloth of one weave, one warp yarn "a" and one weft yarn "b", both tubes. */
export function presetsDoc(weave: string, ends: number, picks: number, warpMm: number, weftMm: number): Record<string, unknown> {
  return {
    version: 1,
    kind: 'woven',
    ends,
    picks,
    yarns: [
      { id: 'a', model: 'tube', coreDiameter: warpMm, appearance: 'builtin:smooth' },
      { id: 'b', model: 'tube', coreDiameter: weftMm, appearance: 'builtin:red' },
    ],
    weave,
    warp: { yarns: ['a'] },
    weft: { yarns: ['b'] },
  };
}
