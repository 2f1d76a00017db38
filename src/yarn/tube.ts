import type { CrossSection } from './cross-section';
import { allocSection, closeSeam, requirePositive } from './cross-section';

/**
 * Tubular yarn section (Fig. 7a/d of the fuzzy-yarn paper): a circle of `radialSegments` around the
 * core of radius r. The tube shows only the core, so it maps only the core band of the texture,
 * v ∈ [c0, c1] = [(1−k)/2, (1+k)/2] with k = coreRatio (Eq. 3–4 core ratio X/N).
 *
 * The band is mirrored around the circumference: v goes c0→c1 over the front half (t ≥ 0) and back
 * c1→c0 over the back half, so there is no texture discontinuity. v is linear in s (the frontal
 * projection), not in angle: the photographed core band is itself a projection of the round core,
 * so the front view of the tube reproduces the photo and its core matches the ribbon models'
 * core (the paper notes the core shapes of all models agree in front view, Fig. 7a–c).
 *
 * Points run clockwise in (s, t) starting at s = −r, over the front (+t) and back, so the outward
 * normal lies on the left of travel (cross-section.ts rule). radialSegments + 1 points: the last
 * repeats the first (seam duplicated; with the mirrored mapping its v equals the first's).
 */
export function tubeSection(radius: number, radialSegments: number, coreRatio: number): CrossSection {
  requirePositive('Tube radius', radius);
  if (!Number.isInteger(radialSegments) || radialSegments < 3) {
    throw new RangeError(`radialSegments must be an integer of at least 3, got ${String(radialSegments)}.`);
  }
  if (!(Number.isFinite(coreRatio) && coreRatio > 0 && coreRatio <= 1)) {
    throw new RangeError(`coreRatio must be in (0, 1], got ${String(coreRatio)}.`);
  }
  const n = radialSegments;
  const sec = allocSection(n + 1, true);
  const c0 = (1 - coreRatio) / 2;
  const dv = coreRatio;
  for (let i = 0; i < n; i++) {
    // φ = π at the seam (s = −r), decreasing: clockwise through the front half first.
    const phi = Math.PI - (2 * Math.PI * i) / n;
    const cs = Math.cos(phi);
    const sn = Math.sin(phi);
    sec.points[2 * i] = radius * cs;
    sec.points[2 * i + 1] = radius * sn;
    sec.normals[2 * i] = cs;
    sec.normals[2 * i + 1] = sn;
    // (s + r)/(2r) = (1 + cos φ)/2, clamped against rounding.
    sec.v[i] = c0 + dv * Math.min(1, Math.max(0, (1 + cs) / 2));
  }
  closeSeam(sec);
  return sec;
}
