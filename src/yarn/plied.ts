import type { CrossSection } from './cross-section';
import { allocSection, closeSeam, requirePositive } from './cross-section';

/**
 * Plied (or twisted multi-filament) yarn section, warp-knit paper Eq. 15: n circles around the
 * yarn's axis, each touching its two neighbours, all inside the yarn radius R. Swept with a
 * twisted frame (Fig. 13) the circles wind round the axis as the plies of a twisted yarn do.
 *
 * Ply radius rp = R·sin(π/n)/(1 + sin(π/n)), centres at a = R − rp. The outline is each ply's
 * outer arc between its contact points with the two neighbours (a crease there: each contact is
 * two points with the two plies' normals). Points run clockwise in (s, t) like the tube's, so the
 * outward normal lies on the left of travel (cross-section.ts), the last repeating the first;
 * v is the tube's mirrored core band, linear in s.
 */
export function pliedSection(radius: number, plies: number, radialSegments: number, coreRatio: number): CrossSection {
  requirePositive('Plied yarn radius', radius);
  if (!Number.isInteger(plies) || plies < 2) throw new RangeError(`plies must be an integer of at least 2, got ${String(plies)}.`);
  const n = plies;
  const perPly = pliedPointsPerPly(plies, radialSegments);
  const sinA = Math.sin(Math.PI / n);
  const rp = (radius * sinA) / (1 + sinA);
  const a = radius - rp;
  const sec = allocSection(n * perPly + 1, true);
  const c0 = (1 - coreRatio) / 2;
  let p = 0;
  for (let k = 0; k < n; k++) {
    // ply k's centre at angle α (clockwise from s = −R, as the tube), its outer arc from the contact
    // with ply k − 1 to the contact with ply k + 1, through the outermost point
    const alpha = Math.PI - (2 * Math.PI * k) / n;
    const cx = a * Math.cos(alpha);
    const cy = a * Math.sin(alpha);
    const half = Math.PI / 2 + Math.PI / n;
    for (let j = 0; j < perPly; j++) {
      const phi = alpha + half - (2 * half * j) / (perPly - 1);
      const nx = Math.cos(phi);
      const ny = Math.sin(phi);
      sec.points[2 * p] = cx + rp * nx;
      sec.points[2 * p + 1] = cy + rp * ny;
      sec.normals[2 * p] = nx;
      sec.normals[2 * p + 1] = ny;
      sec.v[p] = c0 + coreRatio * Math.min(1, Math.max(0, (1 + sec.points[2 * p] / radius) / 2));
      p++;
    }
  }
  closeSeam(sec);
  return sec;
}

/** Points on each ply's arc: the tube's radialSegments shared out, at least 5, and odd so one lies on the ply's outermost point. */
export function pliedPointsPerPly(plies: number, radialSegments: number): number {
  const n = Math.max(5, Math.ceil(radialSegments / plies) + 1);
  return n % 2 === 1 ? n : n + 1;
}

/** Points of the whole section (sweep ring size). */
export function pliedPointCount(plies: number, radialSegments: number): number {
  return plies * pliedPointsPerPly(plies, radialSegments) + 1;
}
