import type { CrossSection } from './cross-section';
import { allocSection, requirePositive, setPolylineNormals } from './cross-section';

const SQRT3 = Math.sqrt(3);

/**
 * Grooved ribbon section (Fig. 6b–f of the fuzzy-yarn paper). The section is built on an
 * equilateral hexagon of side 2r whose bottom side (t = 0, s ∈ [−r, r]) is the core of width 2r.
 * The fuzz, f = (H − 2r)/2 on each side, runs along the neighbouring hexagon edges "according to
 * its length" (Fig. 6d–f): first the edge inclined 60° toward the viewer (+t), then the edge that
 * turns inward toward the top side, then along the top side. The result is an open channel that
 * opens toward +t, so fuzz leans in front of the core and covers neighbouring yarns (Fig. 6f).
 *
 * Right half path from the core end, with cumulative length:
 *   (r, 0) –2r→ (2r, √3r) –2r→ (r, 2√3r) –r→ (0, 2√3r)
 * so at most 5r of fuzz fits per side (H ≤ 12r, the whole hexagon perimeter). Longer fuzz is
 * CLAMPED at the centre of the top side where the two fuzz ends meet; the v mapping keeps its
 * 1:1 scale (v = arc length from the unclamped left fuzz end / H), so the core band still lands
 * on the core edge and only the outermost fuzz tips of the texture are cut off.
 *
 * Points: polyline vertices, left fuzz end to right fuzz end (left of travel = hexagon interior,
 * cross-section.ts rule). Normals: the interior side, which faces the viewer (+t) on the core and
 * the 60° edges; on the inward-turning edge and the top side (only reached when f > 2r) the
 * interior side faces away from +t and the viewer sees the back face (ribbons render double-sided).
 * Normals are averaged at corners. If H ≤ 2r the section is just the core edge, v 0..1.
 */
export function groovedRibbonSection(coreRadius: number, textureWidth: number): CrossSection {
  requirePositive('Grooved ribbon core radius', coreRadius);
  requirePositive('Grooved ribbon texture width', textureWidth);
  const r = coreRadius;
  const H = textureWidth;
  const eps = 1e-9 * r;
  const fuzz = (H - 2 * r) / 2;

  if (fuzz <= eps) {
    const sec = allocSection(2, false);
    sec.points.set([-r, 0, r, 0]);
    sec.normals.set([0, 1, 0, 1]);
    sec.v.set([0, 1]);
    return sec;
  }

  // Right half path beyond the core end (the left half mirrors it in s).
  const pathS = [r, 2 * r, r, 0];
  const pathT = [0, SQRT3 * r, 2 * SQRT3 * r, 2 * SQRT3 * r];
  const pathLen = [0, 2 * r, 4 * r, 5 * r];
  const fc = Math.min(fuzz, 5 * r);

  // Right-half points after (r, 0): whole vertices strictly inside the fuzz, then the fuzz end.
  const hs: number[] = [];
  const ht: number[] = [];
  const hl: number[] = [];
  for (let k = 1; k < pathLen.length; k++) {
    if (pathLen[k] < fc - eps) {
      hs.push(pathS[k]);
      ht.push(pathT[k]);
      hl.push(pathLen[k]);
      continue;
    }
    if (pathLen[k] <= fc + eps) {
      // The fuzz ends on this vertex: use it exactly.
      hs.push(pathS[k]);
      ht.push(pathT[k]);
      hl.push(pathLen[k]);
    } else {
      const a = (fc - pathLen[k - 1]) / (pathLen[k] - pathLen[k - 1]);
      hs.push(pathS[k - 1] + a * (pathS[k] - pathS[k - 1]));
      ht.push(pathT[k - 1] + a * (pathT[k] - pathT[k - 1]));
      hl.push(fc);
    }
    break;
  }

  const m = hs.length;
  const sec = allocSection(2 * m + 2, false);
  const p = sec.points;
  const v = sec.v;
  // v = (arc length from the unclamped left fuzz end) / H; arc to a right-half point at path
  // length L is fuzz + 2r + L, to its left mirror fuzz − L.
  let w = 0;
  for (let k = m - 1; k >= 0; k--, w++) {
    p[2 * w] = -hs[k];
    p[2 * w + 1] = ht[k];
    v[w] = (fuzz - hl[k]) / H;
  }
  p[2 * w] = -r;
  p[2 * w + 1] = 0;
  v[w++] = fuzz / H;
  p[2 * w] = r;
  p[2 * w + 1] = 0;
  v[w++] = (fuzz + 2 * r) / H;
  for (let k = 0; k < m; k++, w++) {
    p[2 * w] = hs[k];
    p[2 * w + 1] = ht[k];
    v[w] = (fuzz + 2 * r + hl[k]) / H;
  }
  setPolylineNormals(sec);
  return sec;
}
