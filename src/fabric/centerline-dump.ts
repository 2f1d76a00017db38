import { hexToLinear, linearToSrgb } from '../math/srgb';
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

/** Parts of one course that follow each other along one yarn (a turn is a run of its own). */
interface DumpRun {
  parts: DumpPart[];
  carry: boolean;
  /** the fabric-mm points at its two ends, as keys. */
  startKey: string;
  endKey: string;
}

/** One continuous yarn of the dump: its runs in order, each maybe walked backwards. */
export interface DumpChain {
  head: Omit<DumpEntry, 'points'>;
  /** its points in order, mm (rounded as printed); a joint between runs is printed once. */
  points(): Generator<[number, number, number]>;
}

function pointKey(id: string, part: DumpPart, sample: number): string {
  const l = part.line;
  return `${id}|${round(l[3 * sample] + part.dx)}|${round(l[3 * sample + 1] + part.dy)}|${round(l[3 * sample + 2])}`;
}

/** The runs of every course (parts of one course that continue each other joined), in fabric order. */
function dumpRuns(fabric: BuiltFabric): DumpRun[] {
  const runs: DumpRun[] = [];
  // per yarn id, the run the next part of its course may continue
  const open = new Map<string, { course: number; end: number; run: DumpRun }>();
  for (const part of dumpParts(fabric)) {
    const id = part.yarn.yarn.id;
    const samples = part.line.length / 3;
    const prev = open.get(id);
    // A part that continues a run (same course and yarn, starting on its last sample) joins it.
    if (!part.carry && prev !== undefined && prev.course === part.course && prev.end === part.first) {
      prev.run.parts.push(part);
      prev.run.endKey = pointKey(id, part, samples - 1);
      prev.end = part.first + samples - 1;
      continue;
    }
    const run: DumpRun = { parts: [part], carry: part.carry, startKey: pointKey(id, part, 0), endKey: pointKey(id, part, samples - 1) };
    runs.push(run);
    if (!part.carry) open.set(id, { course: part.course, end: part.first + samples - 1, run });
  }
  return runs;
}

/**
 * Every continuous yarn of the whole fabric, in fabric order (by the course it starts in, then
 * along it). Replicated patches are expanded (each instance's translation added) and the parts
 * of one course that lie in neighbouring patches are joined again, so the dump is the same
 * whichever way the fabric was built. A turn (a yarn carried up to a later course: a selvedge, an
 * intarsia block's edge, a stripe's yarn carried up the side) joins the run it leaves to the run
 * it enters, which is walked backwards when it was stored the other way (courses are stored left
 * to right, knitted both ways): a weft knit with selvedges of one yarn is one entry. Two runs never
 * join without a turn between them. `color` is the yarn's effective colour: the appearance's mean
 * colour times the spec's tint, as sRGB hex. Only part lists are held; points are made as read.
 */
export function centerlineChains(fabric: BuiltFabric, meanColorOf: (appearanceId: string) => [number, number, number]): DumpChain[] {
  const colors = new Map<BuiltYarn, string>();
  const colorOf = (y: BuiltYarn): string => {
    let c = colors.get(y);
    if (c === undefined) colors.set(y, (c = tintedHex(meanColorOf(y.yarn.appearance), y.yarn.color)));
    return c;
  };
  type Link = { run: DumpRun; reversed: boolean };
  type Chain = { yarn: BuiltYarn; links: Link[]; endsInTurn: boolean; endKey: string; startKey: string; undecided: boolean };
  const chains: Chain[] = [];
  // open chain ends by their end point; a chain of one course run is open at both of its ends
  // (which way it was knitted shows only when a turn leaves it)
  const ends = new Map<string, Chain>();
  const close = (chain: Chain): void => {
    ends.delete(chain.endKey);
    if (chain.undecided) ends.delete(chain.startKey);
  };
  for (const run of dumpRuns(fabric)) {
    const yarn = run.parts[0].yarn;
    let chain: Chain | undefined;
    let reversed = false;
    if (run.carry) {
      chain = ends.get(run.startKey);
      // a lone course run left by its start: it was knitted the other way
      if (chain && chain.undecided && chain.startKey === run.startKey) chain.links[0].reversed = true;
    } else {
      const at = ends.get(run.startKey);
      const back = ends.get(run.endKey);
      if (at && at.endsInTurn) chain = at;
      else if (back && back.endsInTurn) {
        // a course stored the other way round from how the turn enters it
        chain = back;
        reversed = true;
      }
    }
    if (chain) {
      close(chain);
      chain.links.push({ run, reversed });
      chain.undecided = false;
    } else {
      chain = { yarn, links: [{ run, reversed: false }], endsInTurn: false, endKey: '', startKey: run.startKey, undecided: !run.carry };
      chains.push(chain);
    }
    chain.endsInTurn = run.carry;
    chain.endKey = reversed ? run.startKey : run.endKey;
    ends.set(chain.endKey, chain);
    if (chain.undecided) ends.set(chain.startKey, chain);
  }
  return chains.map(({ yarn, links }) => {
    const flat = yarn.yarn.flatness;
    // a flattened yarn: radius is its half-width, radius × flatness its half-thickness
    const head = { id: yarn.yarn.id, role: yarn.role, color: colorOf(yarn), radius: yarn.radius, ...(flat === undefined ? {} : { flatness: flat }) };
    return { head, points: () => chainPoints(links) };
  });
}

function* chainPoints(links: readonly { run: DumpRun; reversed: boolean }[]): Generator<[number, number, number]> {
  let first = true;
  for (const { run, reversed } of links) {
    const parts = reversed ? [...run.parts].reverse() : run.parts;
    for (const part of parts) {
      const samples = part.line.length / 3;
      // every part after the first starts on the point the one before ended on
      for (let j = first ? 0 : 1; j < samples; j++) {
        const i = reversed ? samples - 1 - j : j;
        yield [round(part.line[3 * i] + part.dx), round(part.line[3 * i + 1] + part.dy), round(part.line[3 * i + 2])];
      }
      first = false;
    }
  }
}

/** One entry per continuous yarn (centerlineChains, its points made), in fabric order. */
export function* centerlineEntries(fabric: BuiltFabric, meanColorOf: (appearanceId: string) => [number, number, number]): Generator<DumpEntry> {
  for (const chain of centerlineChains(fabric, meanColorOf)) yield { ...chain.head, points: [...chain.points()] };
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
  const t = hexToLinear(tint);
  return '#' + meanLinear.map((m, i) => Math.round(linearToSrgb(Math.min(1, Math.max(0, m * t[i]))) * 255).toString(16).padStart(2, '0')).join('');
}

