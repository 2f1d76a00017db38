import type { BuiltFabric } from '../../../src/fabric/built-fabric';

/**
 * The least clearance between a selvedge turn's samples and every sample of the fabric's other
 * yarn stretches, skipping what lies within `alongMm` along the yarn of the turn (its own
 * samples, and the ends of the two courses it joins, which it continues).
 */
export function turnClearance(fabric: BuiltFabric, alongMm: number): { ratio: number; where: string } {
  let ratio = Infinity;
  let where = '';
  const pieces = fabric.yarns.flatMap((y) => y.pieces.map((piece) => ({ piece, y })));
  for (const { piece: t, y: ty } of pieces.filter((q) => q.piece.carry)) {
    const tl = t.centerline;
    const n = tl.length / 3;
    const arc = arcs(tl);
    const start = [tl[0], tl[1], tl[2]];
    const end = [tl[3 * n - 3], tl[3 * n - 2], tl[3 * n - 1]];
    for (const { piece: q, y: qy } of pieces) {
      if (q === t) continue;
      const ql = q.centerline;
      const m = ql.length / 3;
      const qa = arcs(ql);
      // along-yarn distance from each end of q to the turn's start / end, when they meet there
      const meets = (k: number, pt: number[]): boolean => ty.yarn.id === qy.yarn.id && Math.hypot(ql[3 * k] - pt[0], ql[3 * k + 1] - pt[1], ql[3 * k + 2] - pt[2]) < 1e-9;
      for (let j = 0; j < m; j++) {
        for (let i = 0; i < n; i++) {
          let along = Infinity;
          if (meets(0, start)) along = Math.min(along, qa[j] + arc[i]);
          if (meets(m - 1, start)) along = Math.min(along, qa[m - 1] - qa[j] + arc[i]);
          if (meets(0, end)) along = Math.min(along, qa[j] + arc[n - 1] - arc[i]);
          if (meets(m - 1, end)) along = Math.min(along, qa[m - 1] - qa[j] + arc[n - 1] - arc[i]);
          if (along < alongMm) continue;
          const d = Math.hypot(tl[3 * i] - ql[3 * j], tl[3 * i + 1] - ql[3 * j + 1], tl[3 * i + 2] - ql[3 * j + 2]) / (ty.radius + qy.radius);
          if (d < ratio) {
            ratio = d;
            where = `turn of course ${t.course} sample ${i} and ${q.carry ? 'turn' : 'course'} ${q.course} sample ${j}`;
          }
        }
      }
    }
  }
  return { ratio, where };
}

function arcs(line: Float64Array): Float64Array {
  const n = line.length / 3;
  const a = new Float64Array(n);
  for (let i = 1; i < n; i++) a[i] = a[i - 1] + Math.hypot(line[3 * i] - line[3 * i - 3], line[3 * i + 1] - line[3 * i - 2], line[3 * i + 2] - line[3 * i - 1]);
  return a;
}
