/**
 * The smallest clearance between yarns of a built fabric: over every pair of centerline samples
 * of different yarn pieces — or of one piece, more than `alongMm` apart along it — the distance
 * over the sum of the two yarns' extents toward each other (their radii, or a flattened yarn's
 * ellipse: 1 touching, below 1 the yarns interpenetrate). A uniform grid
 * keeps it linear in the samples. Reports where the worst pair is, for the failure message.
 */
export interface ClearanceLine {
  points: Float64Array;
  /** the half-width (a round yarn's radius). */
  radius: number;
  /** thickness over width of a flattened yarn, which lies flat in the xy plane (absent: round). */
  flatness?: number;
  name: string;
}

/**
 * A yarn's extent from its axis at sample i toward unit direction u: a round yarn's radius; a
 * flattened one's, the support of its section ellipse (half-width along B, half-thickness along
 * N = +z made ⟂ T, as the frames lie) at u projected into the section plane. A contact along the
 * tangent is no contact: the projection is then short.
 */
function reach(l: ClearanceLine, i: number, ux: number, uy: number, uz: number): number {
  const f = l.flatness ?? 1;
  if (f === 1) return l.radius;
  const p = l.points;
  const n = p.length / 3;
  const a = Math.max(0, i - 1);
  const b = Math.min(n - 1, i + 1);
  let tx = p[3 * b] - p[3 * a], ty = p[3 * b + 1] - p[3 * a + 1], tz = p[3 * b + 2] - p[3 * a + 2];
  const tl = Math.hypot(tx, ty, tz) || 1;
  tx /= tl; ty /= tl; tz /= tl;
  // N: +z made perpendicular to T
  let nx = -tz * tx, ny = -tz * ty, nz = 1 - tz * tz;
  const nl = Math.hypot(nx, ny, nz) || 1;
  nx /= nl; ny /= nl; nz /= nl;
  const ut = ux * tx + uy * ty + uz * tz;
  const un = ux * nx + uy * ny + uz * nz;
  const ub2 = Math.max(0, 1 - ut * ut - un * un);
  return l.radius * Math.sqrt(ub2 + f * f * un * un);
}

export interface Clearance {
  ratio: number;
  where: string;
}

export function minClearance(lines: readonly ClearanceLine[], alongMm: number): Clearance {
  let rmax = 0;
  for (const l of lines) rmax = Math.max(rmax, l.radius);
  const cell = 2 * rmax;
  const grid = new Map<string, Array<[number, number]>>();
  const arcs = lines.map((l) => {
    const arc = new Float64Array(l.points.length / 3);
    for (let i = 1; i < arc.length; i++) arc[i] = arc[i - 1] + Math.hypot(l.points[3 * i] - l.points[3 * i - 3], l.points[3 * i + 1] - l.points[3 * i - 2], l.points[3 * i + 2] - l.points[3 * i - 1]);
    return arc;
  });
  const key = (x: number, y: number, z: number): string => `${Math.floor(x / cell)},${Math.floor(y / cell)},${Math.floor(z / cell)}`;
  lines.forEach((l, li) => {
    for (let i = 0; i < l.points.length / 3; i++) {
      const k = key(l.points[3 * i], l.points[3 * i + 1], l.points[3 * i + 2]);
      let bucket = grid.get(k);
      if (!bucket) grid.set(k, (bucket = []));
      bucket.push([li, i]);
    }
  });
  let best: Clearance = { ratio: Infinity, where: 'no two yarns within a diameter' };
  lines.forEach((l, li) => {
    for (let i = 0; i < l.points.length / 3; i++) {
      const x = l.points[3 * i];
      const y = l.points[3 * i + 1];
      const z = l.points[3 * i + 2];
      const cx = Math.floor(x / cell);
      const cy = Math.floor(y / cell);
      const cz = Math.floor(z / cell);
      for (let a = -1; a <= 1; a++) {
        for (let b = -1; b <= 1; b++) {
          for (let c = -1; c <= 1; c++) {
            for (const [lj, j] of grid.get(`${cx + a},${cy + b},${cz + c}`) ?? []) {
              if (lj < li || (lj === li && (j <= i || arcs[li][j] - arcs[li][i] <= alongMm))) continue;
              const o = lines[lj].points;
              const dist = Math.hypot(x - o[3 * j], y - o[3 * j + 1], z - o[3 * j + 2]);
              const u = dist > 0 ? [(x - o[3 * j]) / dist, (y - o[3 * j + 1]) / dist, (z - o[3 * j + 2]) / dist] : [0, 0, 1];
              const d = dist / (reach(l, i, u[0], u[1], u[2]) + reach(lines[lj], j, u[0], u[1], u[2]));
              if (d < best.ratio) best = { ratio: d, where: `${l.name} at (${x.toFixed(2)}, ${y.toFixed(2)}, ${z.toFixed(2)}) and ${lines[lj].name}` };
            }
          }
        }
      }
    }
  });
  return best;
}
