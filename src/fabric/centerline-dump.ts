import { linearToSrgb, srgbToLinear } from '../math/srgb';
import type { BuiltFabric, BuiltYarn, YarnRole } from './built-fabric';

/** `--dump centerlines` (DESIGN.md "CLI"): every yarn piece of the whole fabric, mm. */
export interface CenterlineDump {
  yarns: Array<{ id: string; role: YarnRole; color: string; radius: number; flatness?: number; points: Array<[number, number, number]> }>;
}

/** `--dump centerlines` prints at most this many points (about 600 MB of JSON); beyond it the CLI refuses up front. */
export const MAX_DUMP_POINTS = 20_000_000;

type DumpEntry = CenterlineDump['yarns'][number];

interface DumpPart {
  course: number;
  first: number;
  carry: boolean;
  yarn: BuiltYarn;
  line: Float64Array;
  dx: number;
  dy: number;
}

/** Every yarn piece of every instance, in fabric order: by course, along it, a turn after the run it leaves. */
function dumpParts(fabric: BuiltFabric): DumpPart[] {
  const parts: DumpPart[] = [];
  for (const y of fabric.yarns) {
    const inst = y.instances;
    const count = inst?.count ?? 1;
    for (let i = 0; i < count; i++) {
      const dRow = inst ? inst.steps[2 * i] : 0;
      const dSample = inst ? inst.steps[2 * i + 1] : 0;
      // in double precision (the Float32 offsets are for the GPU)
      const dx = inst ? inst.offsetsMm[3 * i] : 0;
      const dy = inst ? inst.offsetsMm[3 * i + 1] : 0;
      for (const p of y.pieces) parts.push({ course: p.course + dRow, first: p.firstSample + dSample, carry: p.carry === true, yarn: y, line: p.centerline, dx, dy });
    }
  }
  parts.sort((a, b) => a.course - b.course || a.first - b.first || Number(a.carry) - Number(b.carry));
  return parts;
}

/**
 * An upper bound of the points the dump of this fabric holds, counted without making them (a
 * part that continues a run shares its first point with it, so the dump has a few fewer), for
 * the CLI to refuse a dump past MAX_DUMP_POINTS before printing anything.
 */
export function centerlineDumpPoints(fabric: BuiltFabric): number {
  let points = 0;
  for (const y of fabric.yarns) {
    const count = y.instances?.count ?? 1;
    for (const p of y.pieces) points += count * (p.centerline.length / 3);
  }
  return points;
}

/**
 * One entry per continuous yarn piece of the whole fabric (a course, or a run of stitches of one
 * yarn within a course), in fabric order: by course, then along it. Replicated patches are
 * expanded (each instance's translation added) and the parts of one course that lie in
 * neighbouring patches are joined again, so the dump is the same whichever way the fabric was
 * built. A block's yarn carried up to the next course (intarsia) is an entry of its own after
 * the run it leaves. `color` is the yarn's effective colour: the appearance's mean colour times the spec's
 * tint, as sRGB hex. Entries are yielded a course at a time (a run never continues into the next
 * course), so a large dump streams in memory of one course.
 */
export function* centerlineEntries(fabric: BuiltFabric, meanColorOf: (appearanceId: string) => [number, number, number]): Generator<DumpEntry> {
  const colors = new Map<BuiltYarn, string>();
  const colorOf = (y: BuiltYarn): string => {
    let c = colors.get(y);
    if (c === undefined) colors.set(y, (c = tintedHex(meanColorOf(y.yarn.appearance), y.yarn.color)));
    return c;
  };
  let pending: DumpEntry[] = [];
  let pendingCourse = Number.NaN;
  // per yarn id, the run entry that the next part of its course may continue
  const open = new Map<string, { course: number; end: number; points: Array<[number, number, number]> }>();
  for (const part of dumpParts(fabric)) {
    if (part.course !== pendingCourse) {
      yield* pending;
      pending = [];
      pendingCourse = part.course;
    }
    const samples = part.line.length / 3;
    const id = part.yarn.yarn.id;
    const prev = open.get(id);
    // A part that continues a run (same course and yarn, starting on its last sample) joins it.
    const joins = !part.carry && prev !== undefined && prev.course === part.course && prev.end === part.first;
    let points: Array<[number, number, number]>;
    if (joins) points = prev.points;
    else {
      points = [];
      const flat = part.yarn.yarn.flatness;
      // a flattened yarn: radius is its half-width, radius × flatness its half-thickness
      pending.push({ id, role: part.yarn.role, color: colorOf(part.yarn), radius: part.yarn.radius, ...(flat === undefined ? {} : { flatness: flat }), points });
    }
    for (let i = joins ? 1 : 0; i < samples; i++) {
      points.push([round(part.line[3 * i] + part.dx), round(part.line[3 * i + 1] + part.dy), round(part.line[3 * i + 2])]);
    }
    if (!part.carry) open.set(id, { course: part.course, end: part.first + samples - 1, points });
  }
  yield* pending;
}

/** The whole dump as one object (tests, small fabrics); the CLI streams centerlineEntries. */
export function dumpCenterlines(fabric: BuiltFabric, meanColorOf: (appearanceId: string) => [number, number, number]): CenterlineDump {
  return { yarns: [...centerlineEntries(fabric, meanColorOf)] };
}

function round(x: number): number {
  return Math.round(x * 1e4) / 1e4;
}

/** A linear mean colour (0..1) times an sRGB "#rrggbb" tint, as sRGB "#rrggbb". */
export function tintedHex(meanLinear: [number, number, number], tint: string): string {
  const t = [1, 3, 5].map((i) => srgbToLinear(parseInt(tint.slice(i, i + 2), 16) / 255));
  return '#' + meanLinear.map((m, i) => Math.round(linearToSrgb(Math.min(1, Math.max(0, m * t[i]))) * 255).toString(16).padStart(2, '0')).join('');
}

