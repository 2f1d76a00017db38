import type { CrossSection } from './cross-section';
import { allocSection, requirePositive } from './cross-section';

/**
 * Smooth ribbon section (Fig. 6a of the fuzzy-yarn paper, the green line): a straight segment of
 * the full texture width H along s, centred, at t = 0, facing the viewer (normal (0, 1)), with v
 * running 0..1 across so the whole photo — core and fuzz — maps 1:1 onto it.
 * `segments` subdivides it evenly (default 1: two points are enough geometrically).
 */
export function ribbonSection(textureWidth: number, segments = 1): CrossSection {
  requirePositive('Ribbon texture width', textureWidth);
  if (!Number.isInteger(segments) || segments < 1) {
    throw new RangeError(`Ribbon segments must be a positive integer, got ${String(segments)}.`);
  }
  const sec = allocSection(segments + 1, false);
  const half = textureWidth / 2;
  for (let i = 0; i <= segments; i++) {
    const v = i / segments;
    // Travel toward +s so the normal (0, 1) is on the left (cross-section.ts rule).
    sec.points[2 * i] = i === segments ? half : -half + textureWidth * v;
    sec.points[2 * i + 1] = 0;
    sec.normals[2 * i] = 0;
    sec.normals[2 * i + 1] = 1;
    sec.v[i] = v;
  }
  return sec;
}
