import { guideReach } from './built-guides';
import type { LappingAnalysis } from './lapping';

/** Courses around the relaxed cell, so its contacts are those of the fabric's inside. */
export const COURSE_MARGIN = 1;

/**
 * The periodic cell the contact relaxation works on (warp-polygons.ts): one threading repeat of
 * guides and one lapping repeat of courses, with margins as wide as a yarn reaches sideways and
 * a course above and below.
 */
export function cellSize(guideRepeat: number, lapping: LappingAnalysis): { guides: number; courses: number; guideMargin: number } {
  const guideMargin = guideReach(lapping);
  return { guides: guideRepeat + 2 * guideMargin, courses: lapping.courses / lapping.cycles + 2 * COURSE_MARGIN, guideMargin };
}
