import { FLOAT_OFFSET, type KeyPoint, type WeftTrajectory } from './segment-filling';

/** A run passes over what lies within OVER picks of it, further than AWAY ends from its own ends. */
const OVER = 0.3;
const AWAY = 0.6;

/**
 * A float leaves its pick below it and arrives above it (segment-filling.ts floatRoute), so that
 * within a row the float leaving a gap passes the one arriving in it; a float between rows leaves
 * and arrives towards the other row. But another weft may pass through that same gap on that same
 * side of the pick — turning back there (a return or step), or diving to or rising from its own
 * float: then the float's end moves to the other side of its pick, when nothing lies there, and
 * the keys between its ends follow (they stay on the straight run from end to end) — unless that
 * would lay its run over another weft's turn or float end where it did not lie before. A float
 * straight down one end whose two ends both move runs along the pick on that side instead.
 */

export function dodgeTurns(trajectories: readonly WeftTrajectory[]): void {
  // what passes through each gap between picks, by weft and where across (ends)
  const gaps = new Map<number, Array<{ weft: number; x: number; key: KeyPoint }>>();
  const add = (weft: number, x: number, y: number, key: KeyPoint): void => {
    const list = gaps.get(Math.floor(y));
    if (list) list.push({ weft, x, key });
    else gaps.set(Math.floor(y), [{ weft, x, key }]);
  };
  const remove = (key: KeyPoint, y: number): void => {
    const list = gaps.get(Math.floor(y)) ?? [];
    list.splice(list.findIndex((o) => o.key === key), 1);
  };
  const floatEnds: Array<{ weft: number; end: KeyPoint; crossing: KeyPoint; far: KeyPoint }> = [];
  trajectories.forEach((t, weft) => {
    t.keys.forEach((k, i) => {
      if (k.kind === 'return' || k.kind === 'step') add(weft, k.x, k.y, k);
      const at = floatEndAt(t.keys, i);
      if (at === null) return;
      const crossing = t.keys[at.crossing];
      add(weft, (k.x + crossing.x) / 2, k.y, k);
      floatEnds.push({ weft, end: k, crossing, far: t.keys[at.far] });
    });
  });
  // something of another weft in the gap between these two ends, at pick y
  const taken = (weft: number, x: number, y: number, self: KeyPoint): boolean => (gaps.get(Math.floor(y)) ?? []).some((o) => o.weft !== weft && o.key !== self && Math.abs(o.x - x) < 0.6);
  const target = new Map<KeyPoint, number>();
  // whether moving the end would lay the float's run (straight from this end to its far one)
  // over another weft's turn or float end away from its own ends, where it did not lie before:
  // that weft's dive would then cross the run at its level
  const runsInto = (weft: number, end: KeyPoint, far: KeyPoint, other: number): boolean => {
    const yFar = target.get(far) ?? far.y;
    const [lo, hi] = [Math.min(end.x, far.x) + AWAY, Math.max(end.x, far.x) - AWAY];
    const yAt = (yEnd: number, x: number): number => (far.x === end.x ? yEnd : yEnd + ((x - end.x) / (far.x - end.x)) * (yFar - yEnd));
    // (an entry lies in the gap of its key's pick or, moved, the next one: the run after the move passes only these)
    const [yLo, yHi] = [Math.min(other, yFar) - OVER, Math.max(other, yFar) + OVER];
    for (let g = Math.floor(yLo) - 1; g <= Math.floor(yHi) + 1; g++) {
      for (const o of gaps.get(g) ?? []) {
        if (o.weft === weft || o.x < lo || o.x > hi) continue;
        if (Math.abs(yAt(other, o.x) - o.key.y) < OVER && Math.abs(yAt(end.y, o.x) - o.key.y) >= OVER) return true;
      }
    }
    return false;
  };
  for (const { weft, end, crossing, far } of floatEnds) {
    const x = (end.x + crossing.x) / 2;
    const other = 2 * crossing.y - end.y;
    if (!taken(weft, x, end.y, end) || taken(weft, x, other, end) || runsInto(weft, end, far, other)) continue;
    remove(end, end.y);
    add(weft, x, other, end);
    target.set(end, other);
  }
  trajectories.forEach((t) => {
    const keys = t.keys;
    for (let a = 1; a < keys.length; a++) {
      if (!keys[a].back || keys[a].z > 0 || keys[a - 1].kind !== 'crossing') continue;
      let b = a;
      while (b + 1 < keys.length && keys[b + 1].back) b++;
      const [first, last] = [keys[a], keys[b]];
      const yFirst = target.get(first) ?? first.y;
      const yLast = target.get(last) ?? last.y;
      if (yFirst === first.y && yLast === last.y) {
        a = b;
        continue;
      }
      if (first.x === last.x && Math.abs(yFirst - yLast) < 1e-9) {
        // a float straight down one end, both of whose ends moved to one side: it runs along that
        // side of the pick instead, its ends a quarter end either side of the end it passes behind
        if (b === a + 1) {
          first.x += 0.25 * Math.sign(keys[a - 1].x - first.x);
          last.x += 0.25 * Math.sign(keys[b + 1].x - last.x);
          first.y = yFirst;
          last.y = yLast;
        }
      } else moveEnds(keys, a, b, yFirst, yLast);
      a = b;
    }
  });
}

/** Give a float's first and last keys new picks, the keys between keeping their place on the run between. */
function moveEnds(keys: KeyPoint[], a: number, b: number, yFirst: number, yLast: number): void {
  const [first, last] = [keys[a], keys[b]];
  const along = (k: KeyPoint): number => (last.x !== first.x ? (k.x - first.x) / (last.x - first.x) : last.y !== first.y ? (k.y - first.y) / (last.y - first.y) : 0.5);
  const t = keys.slice(a + 1, b).map(along);
  first.y = yFirst;
  last.y = yLast;
  t.forEach((f, i) => (keys[a + 1 + i].y = yFirst + f * (yLast - yFirst)));
}

/**
 * Key k of a weft as a float's end next to its crossing, FLOAT_OFFSET off that crossing's pick (a
 * float behind the cloth, not a carry in front of it): that crossing's index and the float's other
 * end's; null when k is no such end.
 */
function floatEndAt(keys: readonly KeyPoint[], k: number): { crossing: number; far: number } | null {
  const key = keys[k];
  if (!key.back || key.z > 0) return null;
  const step = keys[k - 1]?.kind === 'crossing' ? 1 : keys[k + 1]?.kind === 'crossing' ? -1 : 0;
  if (step === 0 || Math.abs(Math.abs(key.y - keys[k - step].y) - FLOAT_OFFSET) > 1e-9) return null;
  let far = k;
  while (keys[far + step]?.back) far += step;
  return { crossing: k - step, far };
}

/** Whether key k of a weft is a float's end next to its crossing (floatEndAt). */
export function isFloatEnd(keys: readonly KeyPoint[], k: number): boolean {
  return floatEndAt(keys, k) !== null;
}

/** Move float end k to the other side of its crossing's pick, the float's keys between following (they stay on its run). */
export function flipFloatEnd(keys: KeyPoint[], k: number): void {
  const at = floatEndAt(keys, k);
  if (at === null) return;
  const [a, b] = at.far > k ? [k, at.far] : [at.far, k];
  const flipped = 2 * keys[at.crossing].y - keys[k].y;
  if (a === b) keys[k].y = flipped;
  else moveEnds(keys, a, b, k === a ? flipped : keys[a].y, k === b ? flipped : keys[b].y);
}
