import { yarnAt, type YarnAssignment } from './yarn-layout';

/** Stitches [from, to) of one course knitted by one yarn (index into spec.yarns). */
export interface YarnRun {
  yarn: number;
  course: number;
  from: number;
  to: number;
}

/** The runs of one yarn each along wales [from, to) of a course. */
export function courseRuns(a: YarnAssignment, course: number, from: number, to: number): YarnRun[] {
  const runs: YarnRun[] = [];
  let start = from;
  let yarn = yarnAt(a, course, from);
  for (let k = from + 1; k <= to; k++) {
    const next = k < to ? yarnAt(a, course, k) : -1;
    if (next !== yarn) {
      runs.push({ yarn, course, from: start, to: k });
      start = k;
      yarn = next;
    }
  }
  return runs;
}

/**
 * Where a yarn is carried up from one of its courses to its next one. Inside the fabric
 * (`carryTurns`, intarsia knitted flat): course c runs left to right when c is even, so a block's
 * yarn leaves its run at the run's right end and comes back along course c + 1 from the right
 * end of its run there; after an odd course, at the left ends. A turn joins a run of course c to
 * the run of the same yarn in course c + 1 whose matching end is within `reach` wales (a block
 * that moves sideways, e.g. a diagonal edge), each run end at most once. At the fabric's own
 * edges the selvedge turns of selvedge-turns.ts do the same.
 */
export interface CarryTurn {
  yarn: number;
  /** the lower course. */
  course: number;
  /** the course the yarn goes up to (course + 1, or the yarn's next course in a stripe pattern). */
  upper: number;
  /** the wale boundary where it leaves the lower course, and where it enters the upper one. */
  from: number;
  to: number;
  /** the yarn leaves the lower course going right (and comes back along the upper one going left). */
  rightward: boolean;
}

export const CARRY_REACH = 2;

export function carryTurns(lower: readonly YarnRun[], upper: readonly YarnRun[], course: number, wales: number): CarryTurn[] {
  const turns: CarryTurn[] = [];
  const right = course % 2 === 0;
  // the yarn whose run in the upper course has its matching end at each wale boundary
  const yarnAtEdge = new Int32Array(wales + 1).fill(-1);
  for (const u of upper) yarnAtEdge[right ? u.to : u.from] = u.yarn;
  for (const r of lower) {
    const edge = right ? r.to : r.from;
    if (edge === 0 || edge === wales) continue;
    for (let d = 0; d <= CARRY_REACH; d++) {
      // the nearer end first; on a tie, the one further along the way the yarn was going
      const e = [right ? edge + d : edge - d, right ? edge - d : edge + d].find((x) => x > 0 && x < wales && yarnAtEdge[x] === r.yarn);
      if (e !== undefined) {
        turns.push({ yarn: r.yarn, course, upper: course + 1, from: edge, to: e, rightward: right });
        yarnAtEdge[e] = -1; // one yarn end takes one turn: each yarn stays a single strand
        break;
      }
    }
  }
  return turns;
}
