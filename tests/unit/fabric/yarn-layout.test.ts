import { describe, expect, it } from 'vitest';
import { buildFabric, releaseFabric } from '../../../src/image/registered-build';
import { MAX_STRIPES, yarnAssignment, yarnAt, type YarnAssignment } from '../../../src/fabric/weft-knit/layout/yarn-layout';
import { SpecError, parseSpec } from '../../../src/fabric/spec';
import type { WeftKnitSpec } from '../../../src/fabric/spec-types';
import { REGISTERED_APPEARANCES } from '../../../src/image/appearance-registry';
import { dumpCenterlines } from '../../../src/fabric/centerline-dump';

const grey = (): [number, number, number] => [0.5, 0.5, 0.5];

/**
 * Multi-yarn layouts (issue 4): the spec's `stripes` and `blocks` keys, read through parseSpec,
 * and the periodic yarn grid they become (yarnAssignment / yarnAt).
 */
const BASE = {
  version: 1,
  kind: 'weft-knit',
  wales: 8,
  courses: 6,
  yarns: [{ id: 'a', model: 'tube' }, { id: 'b', model: 'tube', appearance: 'builtin:red' }, { id: 'c', model: 'tube', appearance: 'builtin:smooth' }],
  mesh: { samplesPerLoop: 8, radialSegments: 4 },
  replicate: 'never',
};

function spec(extra: Record<string, unknown>) {
  return parseSpec({ ...BASE, ...extra }, REGISTERED_APPEARANCES) as WeftKnitSpec;
}

/** The SpecError parseSpec throws for `extra`, or a failure when it accepts it. */
function errorOf(extra: Record<string, unknown>): SpecError {
  try {
    spec(extra);
  } catch (e) {
    expect(e).toBeInstanceOf(SpecError);
    return e as SpecError;
  }
  throw new Error(`expected ${JSON.stringify(extra)} to be rejected`);
}

/** One sentence: a single line ending in a full stop with no sentence break inside. */
function expectOneSentence(message: string): void {
  expect(message).toMatch(/^[^\n]+\.$/);
  expect(message.split(/\.\s/).length).toBe(1);
}

/** The yarn grid as ids, course by course from course 0, over a wales × courses fabric. */
function idsOver(a: YarnAssignment, ids: readonly string[], wales: number, courses: number): string[] {
  const out: string[] = [];
  for (let c = 0; c < courses; c++) {
    let row = '';
    for (let w = 0; w < wales; w++) row += ids[yarnAt(a, c, w)];
    out.push(row);
  }
  return out;
}

const IDS = ['a', 'b', 'c'];

describe('stripes (a yarn per course, first course first)', () => {
  it('accepts an array, a space-separated string and a comma-separated string alike', () => {
    const fromArray = spec({ stripes: ['a', 'a', 'b'] });
    expect(fromArray.stripes).toEqual(['a', 'a', 'b']);
    expect(spec({ stripes: 'a a b' }).stripes).toEqual(['a', 'a', 'b']);
    expect(spec({ stripes: 'a,a,b' }).stripes).toEqual(['a', 'a', 'b']);
    expect(spec({ stripes: ' a, a ,\nb ' }).stripes).toEqual(['a', 'a', 'b']);
    expect(fromArray.blocks).toBeUndefined();
  });

  it('applies bottom-up in knitting order: course 0 is stripes[0], repeated upward', () => {
    const s = spec({ stripes: ['a', 'a', 'b'] });
    const a = yarnAssignment(s);
    expect(a).toMatchObject({ width: 1, height: 3 });
    expect(Array.from(a.cells)).toEqual([0, 0, 1]);
    // 7 courses × 5 wales: every course is one yarn, the pattern a a b repeats upward.
    expect(idsOver(a, IDS, 5, 7)).toEqual(['aaaaa', 'aaaaa', 'bbbbb', 'aaaaa', 'aaaaa', 'bbbbb', 'aaaaa']);
    // The cell index is a yarn index, in spec.yarns order, not stripe order.
    expect(Array.from(yarnAssignment(spec({ stripes: 'c b' })).cells)).toEqual([2, 1]);
  });

  it.each([
    [{ stripes: ['a', 'a', 'd'] }, 'stripes[2]', 'stripes[2] "d" is not a yarn id; the spec\'s yarns are "a", "b", "c".'],
    [{ stripes: 'a a d' }, 'stripes[2]', 'stripes[2] "d" is not a yarn id'],
    [{ stripes: 'a,d' }, 'stripes[1]', 'stripes[1] "d" is not a yarn id'],
    [{ stripes: ['a', 7] }, 'stripes[1]', 'stripes[1] 7 is not a yarn id'],
    [{ stripes: ['A'] }, 'stripes[0]', 'stripes[0] "A" is not a yarn id'],
    [{ stripes: [] }, 'stripes', 'stripes must be an array of 1–2000 yarn ids'],
    [{ stripes: '' }, 'stripes', 'stripes must be an array of 1–2000 yarn ids (one per course, first course first), got "".'],
    [{ stripes: ' , ,' }, 'stripes', 'stripes must be an array of 1–2000 yarn ids'],
    [{ stripes: 3 }, 'stripes', 'got 3.'],
    [{ stripes: [] }, 'stripes', 'got an empty list.'],
    [{ stripes: { a: 1 } }, 'stripes', 'got an object.'],
    [{ stripes: null }, 'stripes', 'got null.'],
  ])('rejects %j with one sentence naming %s', (extra, path, text) => {
    const e = errorOf(extra);
    expect(e.path).toBe(path);
    expect(e.message).toContain(text);
    expect(e.message.startsWith(path)).toBe(true);
    expectOneSentence(e.message);
  });

  it(`takes up to MAX_STRIPES = ${MAX_STRIPES} entries and no more`, () => {
    const many = Array.from({ length: MAX_STRIPES }, (_, i) => (i % 3 === 0 ? 'b' : 'a'));
    expect(spec({ stripes: many }).stripes).toHaveLength(MAX_STRIPES);
    const e = errorOf({ stripes: [...many, 'a'] });
    expect(e.path).toBe('stripes');
    expectOneSentence(e.message);
  });
});

describe('blocks (a yarn per stitch, drawn like the chart)', () => {
  const KEY = { a: 'a', b: 'b' };

  it('accepts rows as an array or as one text block with newlines (blank lines and spaces ignored)', () => {
    const fromArray = spec({ blocks: { rows: ['aab', 'bba'], key: KEY } });
    expect(fromArray.blocks).toEqual({ rows: ['aab', 'bba'], key: KEY });
    expect(spec({ blocks: { rows: 'aab\nbba', key: KEY } }).blocks).toEqual(fromArray.blocks);
    expect(spec({ blocks: { rows: '\r\na a b\r\n\n  b b a\n', key: KEY } }).blocks).toEqual(fromArray.blocks);
    expect(fromArray.stripes).toBeUndefined();
  });

  it('draws the top row first: the last row string is course 0, column 0 is wale 0', () => {
    const s = spec({ blocks: { rows: ['abc', 'bbb', 'aac'], key: { a: 'a', b: 'b', c: 'c' } } });
    const a = yarnAssignment(s);
    expect(a).toMatchObject({ width: 3, height: 3 });
    // cells row-major from the bottom row: "aac", then "bbb", then "abc".
    expect(Array.from(a.cells)).toEqual([0, 0, 2, 1, 1, 1, 0, 1, 2]);
    expect(yarnAt(a, 0, 2)).toBe(2); // bottom row, third column: "c"
    expect(yarnAt(a, 2, 1)).toBe(1); // top row, second column: "b"
  });

  it('repeats over a fabric larger than the block in both directions', () => {
    const a = yarnAssignment(spec({ blocks: { rows: ['ab', 'bb', 'ba'], key: KEY } }));
    // 5 wales × 7 courses, course 0 first: rows cycle "ba", "bb", "ab" upward; columns cycle by 2.
    expect(idsOver(a, IDS, 5, 7)).toEqual(['babab', 'bbbbb', 'ababa', 'babab', 'bbbbb', 'ababa', 'babab']);
  });

  it('maps symbols through the key: several symbols may name one yarn, a symbol need not be a yarn id', () => {
    const a = yarnAssignment(spec({ blocks: { rows: ['xy#', '#yx'], key: { x: 'c', y: 'c', '#': 'a' } } }));
    expect(idsOver(a, IDS, 3, 2)).toEqual(['acc', 'cca']);
  });

  it.each([
    [{ blocks: { rows: ['ab'], key: { a: 'a', X: 'zz' } } }, 'blocks.key.X', 'blocks.key.X "zz" is not a yarn id; the spec\'s yarns are "a", "b", "c".'],
    [{ blocks: { rows: ['ab'], key: { a: 'a', b: 2 } } }, 'blocks.key.b', 'blocks.key.b 2 is not a yarn id'],
    [{ blocks: { rows: ['ab'], key: { a: 'a', bb: 'b' } } }, 'blocks.key.bb', 'block symbols must be single characters'],
    [{ blocks: { rows: ['a'], key: {} } }, 'blocks.key', 'blocks.key must be an object mapping one-character symbols to yarn ids, got an empty object.'],
    [{ blocks: { rows: ['😀'], key: { '😀': 'a' } } }, 'blocks.key.😀', 'not spaces or emoji'],
    [{ blocks: { rows: ['a'], key: ['a'] } }, 'blocks.key', 'got an array.'],
    [{ blocks: { rows: ['a'] } }, 'blocks.key', 'got nothing.'],
    [{ blocks: { key: KEY } }, 'blocks.rows', 'blocks.rows must be an array of 1–200 row strings (top row first), got nothing.'],
    [{ blocks: { rows: [], key: KEY } }, 'blocks.rows', 'blocks.rows must be an array of 1–200 row strings'],
    [{ blocks: { rows: '\n \n', key: KEY } }, 'blocks.rows', 'blocks.rows must be an array of 1–200 row strings'],
    [{ blocks: { rows: [''], key: KEY } }, 'blocks.rows[0]', 'blocks.rows[0] must have 1–200 symbols, got 0.'],
    [{ blocks: { rows: ['a'.repeat(201)], key: KEY } }, 'blocks.rows[0]', 'blocks.rows[0] must have 1–200 symbols, got 201.'],
    [{ blocks: { rows: Array.from({ length: 201 }, () => 'a'), key: KEY } }, 'blocks.rows', 'blocks.rows must be an array of 1–200 row strings'],
    [{ blocks: { rows: ['ab', 5], key: KEY } }, 'blocks.rows[1]', 'blocks.rows[1] must be a string of block symbols.'],
    [{ blocks: { rows: ['ab'], key: KEY, colours: 1 } }, 'blocks.colours', 'blocks.colours is not a known key'],
    [{ blocks: 'ab' }, 'blocks', 'blocks must be a JSON object, got "ab".'],
    [{ blocks: { rows: ['ab'], key: KEY }, stripes: ['a'] }, 'blocks', 'blocks and stripes cannot both be given'],
  ])('rejects %j with one sentence naming %s', (extra, path, text) => {
    const e = errorOf(extra);
    expect(e.path).toBe(path);
    expect(e.message).toContain(text);
    expect(e.message.startsWith(path)).toBe(true);
    expectOneSentence(e.message);
  });

  it('names the row (counted from the bottom) and the column of a symbol missing from the key', () => {
    // Three rows drawn top first: the "X" is in the middle string → row 2 from the bottom, column 3.
    const e = errorOf({ blocks: { rows: ['aaaa', 'abXa', 'aaaa'], key: KEY } });
    expect(e.path).toBe('blocks.rows[1]');
    expect(e.message).toBe('blocks.rows[1] (row 2 from the bottom), column 3: symbol "X" is not in blocks.key ("a", "b").');
    expectOneSentence(e.message);
    // In the last string: row 1 from the bottom. Columns count after spaces are removed.
    const last = errorOf({ blocks: { rows: 'ab\na ?', key: KEY } });
    expect(last.path).toBe('blocks.rows[1]');
    expect(last.message).toContain('(row 1 from the bottom), column 2: symbol "?"');
    // The top row of four.
    expect(errorOf({ blocks: { rows: ['c', 'a', 'a', 'a'], key: KEY } }).message).toContain('blocks.rows[0] (row 4 from the bottom), column 1: symbol "c"');
  });

  it('names the ragged row and both widths', () => {
    const e = errorOf({ blocks: { rows: ['ab', 'ab', 'abb'], key: KEY } });
    expect(e.path).toBe('blocks.rows[2]');
    expect(e.message).toBe('blocks.rows[2] (row 1 from the bottom) has 3 symbols but the top row has 2; every row needs the same width.');
    expectOneSentence(e.message);
    const short = errorOf({ blocks: { rows: 'aab\nab\naab', key: KEY } });
    expect(short.path).toBe('blocks.rows[1]');
    expect(short.message).toContain('(row 2 from the bottom) has 2 symbols but the top row has 3');
  });
});

describe('default layout (neither stripes nor blocks)', () => {
  it('knits course i with yarns[i mod n]', () => {
    const s = spec({});
    expect(s.stripes).toBeUndefined();
    expect(s.blocks).toBeUndefined();
    const a = yarnAssignment(s);
    expect(a).toMatchObject({ width: 1, height: 3 });
    expect(idsOver(a, IDS, 2, 7)).toEqual(['aa', 'bb', 'cc', 'aa', 'bb', 'cc', 'aa']);
    const one = yarnAssignment(parseSpec({ ...BASE, yarns: [{ id: 'solo' }] }, REGISTERED_APPEARANCES) as WeftKnitSpec);
    expect(one).toMatchObject({ width: 1, height: 1 });
    expect(yarnAt(one, 17, 9)).toBe(0);
  });
});

describe('normalized specs with stripes or blocks', () => {
  it.each([
    ['stripes array', { stripes: ['a', 'a', 'b'] }],
    ['stripes string', { stripes: 'c, a b' }],
    ['blocks array', { blocks: { rows: ['ab c', 'cba'], key: { a: 'a', b: 'b', c: 'c' } } }],
    ['blocks text', { blocks: { rows: 'xy\nyx\n', key: { x: 'a', y: 'c' } } }],
  ])('parse to themselves (%s)', (_, extra) => {
    const once = spec(extra);
    const twice = parseSpec(JSON.parse(JSON.stringify(once)), REGISTERED_APPEARANCES);
    expect(twice).toEqual(once);
    expect(yarnAssignment(twice)).toEqual(yarnAssignment(once));
  });
});

describe('buildFabric stats.yarns', () => {
  const small = { wales: 4, courses: 3, mesh: { samplesPerLoop: 4, radialSegments: 3 } };

  // Pieces of a 4 × 3 fabric counted by hand: `runs` of one yarn per course, the blocks' inner
  // `turns` (layout/yarn-runs.ts carryTurns: after an even course at the runs' right ends, after
  // an odd one at their left ends, never at the fabric's edges) and the `sides` (selvedge-turns.ts:
  // at the fabric's edges), each carrying a yarn up and joining two runs into one yarn: the dump
  // has runs − turns − sides entries (with `edges: "cut"`, no sides).
  it.each([
    // "ab": a b a b in every course, 4 runs each; 3 inner run ends per course turn up (×2
    // courses); b turns up at the right after course 0, a at the left after course 1: 4 yarns.
    ['blocks "ab"', { blocks: { rows: ['ab'], key: { a: 'a', b: 'b' } } }, 12, 6, 2, 4],
    // "aabb": 2 runs a course; a turns up at wale 2 after course 0, b at wale 2 after course 1,
    // and b at the right, a at the left: one yarn each.
    ['blocks "aabb"', { blocks: { rows: ['aabb'], key: { a: 'a', b: 'b' } } }, 6, 2, 2, 2],
    // courses (course 0 first) "abba", "aaaa", "abba" (rows cut to 4 wales): 3 + 1 + 3 runs, no
    // inner turn (b has no run above, a's only run above ends at the fabric's edges); a turns up
    // at the right after course 0 and at the left after course 1: 5 yarns.
    ['blocks of two rows', { blocks: { rows: ['aaa', 'abb'], key: { a: 'a', b: 'b' } } }, 7, 0, 2, 5],
    // two symbols for one yarn are one run; the selvedges make the three courses one yarn.
    ['blocks "xy", both yarn a', { blocks: { rows: ['xy'], key: { x: 'a', y: 'a' } } }, 3, 0, 2, 1],
    // stripes a a b: a turns up at the right into its second course; b knits one course.
    ['stripes', { stripes: ['a', 'a', 'b'] }, 3, 0, 1, 2],
    // the default: courses a, b, c in turn; none knits twice in three courses.
    ['default', {}, 3, 0, 0, 3],
  ])('counts one piece per run of one yarn per course, plus block turns and selvedges (%s)', (_, extra, runs, turns, sides, yarns) => {
    const fabric = buildFabric(spec({ ...small, ...extra }));
    const cut = buildFabric(spec({ ...small, ...extra, edges: 'cut' }));
    try {
      const pieces = fabric.yarns.flatMap((y) => y.pieces);
      expect(pieces.filter((p) => !p.carry)).toHaveLength(runs);
      expect(pieces.filter((p) => p.carry)).toHaveLength(turns + sides);
      expect(cut.yarns.flatMap((y) => y.pieces).filter((p) => p.carry)).toHaveLength(turns);
      // every course piece is one yarn's run: whole loops, ends on loop boundaries
      for (const p of pieces.filter((q) => !q.carry)) {
        expect(p.firstSample % 4).toBe(0);
        expect((p.sampleCount - 1) % 4).toBe(0);
      }
      expect(fabric.stats.yarns).toBe(yarns);
      expect(dumpCenterlines(fabric, grey).yarns).toHaveLength(yarns);
      expect(cut.stats.yarns).toBe(runs - turns);
      expect(dumpCenterlines(cut, grey).yarns).toHaveLength(runs - turns);
    } finally {
      releaseFabric(fabric);
      releaseFabric(cut);
    }
  });
});
