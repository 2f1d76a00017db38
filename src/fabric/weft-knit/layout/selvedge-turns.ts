import type { CarryTurn } from './yarn-runs';
import { yarnAt, type YarnAssignment } from './yarn-layout';

/**
 * The selvedges of a weft knit knitted flat (`edges: "selvedge"`): at the fabric's sides each
 * course's yarn turns into its next course, so a one-yarn fabric is one continuous yarn.
 *
 * - Intarsia blocks: every course is knitted across by all its block yarns, left to right on even
 *   courses and back on odd ones (as carryTurns inside the fabric); the yarn of the edge block
 *   turns up at the side where the course ends when the block above it at that side has the
 *   same yarn, and ends there otherwise.
 * - Whole courses (stripes, or yarns in turn): each yarn knits its own courses back and forth,
 *   the first left to right, so it always starts a course at the side where it left its last one,
 *   and is carried up that side past the courses the other yarns knit in between (as a hand
 *   knitter carries the yarn of a stripe that is not in use).
 */
export function selvedgeTurns(a: YarnAssignment, courses: number, wales: number, blocks: boolean): CarryTurn[] {
  const turns: CarryTurn[] = [];
  if (blocks) {
    for (let c = 0; c + 1 < courses; c++) {
      const rightward = c % 2 === 0;
      const wale = rightward ? wales - 1 : 0;
      const yarn = yarnAt(a, c, wale);
      if (yarnAt(a, c + 1, wale) !== yarn) continue;
      const edge = rightward ? wales : 0;
      turns.push({ yarn, course: c, upper: c + 1, from: edge, to: edge, rightward });
    }
    return turns;
  }
  const last = new Map<number, { course: number; knitted: number }>();
  for (let c = 0; c < courses; c++) {
    const yarn = yarnAt(a, c, 0);
    const before = last.get(yarn);
    if (before) {
      // its courses so far alternate from left to right: after the 1st, 3rd … it stands at the right
      const rightward = before.knitted % 2 === 1;
      const edge = rightward ? wales : 0;
      turns.push({ yarn, course: before.course, upper: c, from: edge, to: edge, rightward });
    }
    last.set(yarn, { course: c, knitted: (before?.knitted ?? 0) + 1 });
  }
  return turns;
}
