/**
 * The built-in weaves (src/fabric/woven/weaves.ts) against their textbook definitions, written
 * here as rules over the matrix rather than as copies of the code's formulas: plain is a
 * checkerboard; a twill's float moves one end per pick (Z: rising to the right, S: to the left);
 * a satin interlaces once per end and per pick with no two interlacings touching; a sateen is the
 * satin turned over; basket and ribs work threads in groups. Cells are the paper's Y (1 weft over,
 * −1 under); "warp up" below means the weft is under (−1). Names that are not weaves and matrix rows
 * that are not matrices are refused with one sentence naming what is wrong.
 */
import { describe, expect, it } from 'vitest';
import { SpecError } from '../../../../src/fabric/spec-error';
import { parseSpec } from '../../../../src/fabric/spec';
import { OVER, UNDER, namedWeave, weaveAt, weaveFromRows, weaveRows, type Weave } from '../../../../src/fabric/woven/weaves';
import { REGISTERED_APPEARANCES } from '../../../../src/image/appearance-registry';

function weave(name: string): Weave {
  const w = namedWeave(name);
  if (typeof w === 'string') throw new Error(`${name}: ${w}`);
  return w;
}

/** The cell at (end, pick) of the weave repeated over the plane (negative indices too). */
const at = (w: Weave, e: number, p: number): number => w.cells[(((p % w.picks) + w.picks) % w.picks) * w.ends + (((e % w.ends) + w.ends) % w.ends)];
const warpUp = (w: Weave, e: number, p: number): boolean => at(w, e, p) === UNDER;
const cellsOf = (w: Weave): number[] => Array.from(w.cells);
const range = (n: number): number[] => Array.from({ length: n }, (_, i) => i);

describe('plain', () => {
  it('is a 2 × 2 checkerboard: every neighbour across or along is the other face', () => {
    const w = weave('plain');
    expect([w.ends, w.picks]).toEqual([2, 2]);
    for (let p = 0; p < 2; p++) {
      for (let e = 0; e < 2; e++) {
        expect([OVER, UNDER]).toContain(at(w, e, p));
        expect(at(w, e + 1, p)).toBe(-at(w, e, p));
        expect(at(w, e, p + 1)).toBe(-at(w, e, p));
      }
    }
    // the first end is up on the first pick (the rows as written: top row = last pick)
    expect(weaveRows(w)).toEqual(['+-', '-+']);
  });
});

describe('twills', () => {
  it.each([
    ['twill 2/2', 2, 2, 'Z'],
    ['twill 2/2 Z', 2, 2, 'Z'],
    ['twill 2/1', 2, 1, 'Z'],
    ['twill 1/2', 1, 2, 'Z'],
    ['twill 3/1 S', 3, 1, 'S'],
    ['twill 1/3 s', 1, 3, 'S'],
    ['twill 3/2', 3, 2, 'Z'],
  ] as const)('%s: warp over %i picks and under %i on every end, the diagonal %s', (name, up, down, dir) => {
    const w = weave(name);
    const n = up + down;
    expect([w.ends, w.picks]).toEqual([n, n]);
    for (let e = 0; e < n; e++) {
      // each end: one run of `up` warp-up picks and one of `down` (cyclically)
      const column = range(n).map((p) => warpUp(w, e, p));
      expect(column.filter(Boolean)).toHaveLength(up);
      const starts = range(n).filter((p) => column[p] && !column[(p + n - 1) % n]);
      expect(starts, `end ${e} has one warp float`).toHaveLength(1);
      // each pick likewise: `up` ends raised in one run
      expect(range(n).filter((x) => warpUp(w, x, e))).toHaveLength(up);
    }
    // Z: the pattern one pick up is the pattern moved one end to the right (a "/" diagonal); S: to the left
    const step = dir === 'Z' ? 1 : -1;
    for (let p = 0; p < n; p++) for (let e = 0; e < n; e++) expect(at(w, e + step, p + 1), `(${e}, ${p})`).toBe(at(w, e, p));
    // and not the other way round (a 2/2 twill moved the wrong way is a different cloth)
    expect(range(n).some((e) => at(w, e - step, 1) !== at(w, e, 0))).toBe(true);
  });

  it('twill 2/1 is warp-faced: two of three cells of every end and every pick are "-" (warp over)', () => {
    const w = weave('twill 2/1');
    for (const row of weaveRows(w)) expect([...row].filter((c) => c === '-')).toHaveLength(2);
    for (let e = 0; e < 3; e++) expect(range(3).filter((p) => at(w, e, p) === UNDER)).toHaveLength(2);
  });

  it('S is Z mirrored left to right', () => {
    const z = weave('twill 3/1');
    const s = weave('twill 3/1 S');
    for (let p = 0; p < 4; p++) for (let e = 0; e < 4; e++) expect(at(s, e, p)).toBe(at(z, -e, p));
  });
});

describe('satins and sateens', () => {
  /** Interlacings: the cells where the face yarn does not float (satin: weft over; sateen: weft under). */
  const interlacings = (w: Weave, face: number): Array<[number, number]> => {
    const out: Array<[number, number]> = [];
    for (let p = 0; p < w.picks; p++) for (let e = 0; e < w.ends; e++) if (at(w, e, p) !== face) out.push([e, p]);
    return out;
  };

  it.each([
    ['satin 5', 5, 2],
    ['satin 5/2', 5, 2],
    ['satin 5/3', 5, 3],
    ['satin 7', 7, 2],
    ['satin 8/3', 8, 3],
    ['satin 8/5', 8, 5],
    ['satin 10/3', 10, 3],
  ] as const)('%s: one interlacing per end and per pick, none touching another (the counter is %i/%i)', (name, n, step) => {
    const w = weave(name);
    expect([w.ends, w.picks]).toEqual([n, n]);
    // a satin is warp-faced: the warp floats, the weft comes over once per end
    const points = interlacings(w, UNDER);
    expect(points.every(([e, p]) => at(w, e, p) === OVER)).toBe(true);
    for (let i = 0; i < n; i++) {
      expect(points.filter(([, p]) => p === i), `pick ${i}`).toHaveLength(1);
      expect(points.filter(([e]) => e === i), `end ${i}`).toHaveLength(1);
    }
    // no two interlacings side by side, one above the other, or diagonally next to each other (the cloth repeats)
    for (const [e, p] of points) {
      for (const [de, dp] of [[1, 0], [0, 1], [1, 1], [1, -1]]) expect(at(w, e + de, p + dp), `(${e}, ${p}) + (${de}, ${dp})`).toBe(UNDER);
    }
    // the counter: one pick up, the interlacing is `step` ends on
    const [e0] = points.find(([, p]) => p === 0)!;
    const [e1] = points.find(([, p]) => p === 1)!;
    expect((e1 - e0 + n) % n).toBe(step);
  });

  it.each([['5'], ['8/3'], ['7']])('sateen %s is satin %s turned over: every cell the other face', (n) => {
    const satin = weave(`satin ${n}`);
    const sateen = weave(`sateen ${n}`);
    expect([sateen.ends, sateen.picks]).toEqual([satin.ends, satin.picks]);
    expect(cellsOf(sateen)).toEqual(cellsOf(satin).map((v) => -v));
    // weft-faced: the weft floats, one warp interlacing per pick
    for (let p = 0; p < sateen.picks; p++) expect(range(sateen.ends).filter((e) => at(sateen, e, p) === UNDER)).toHaveLength(1);
  });
});

describe('basket and ribs', () => {
  it('basket 2: plain weave with pairs of ends and pairs of picks working together', () => {
    const w = weave('basket 2');
    expect([w.ends, w.picks]).toEqual([4, 4]);
    for (let p = 0; p < 4; p++) {
      for (let e = 0; e < 4; e++) {
        const [be, bp] = [e - (e % 2), p - (p % 2)];
        expect(at(w, e, p), `(${e}, ${p}) is its block's`).toBe(at(w, be, bp));
      }
    }
    // the blocks form a checkerboard
    expect(at(w, 2, 0)).toBe(-at(w, 0, 0));
    expect(at(w, 0, 2)).toBe(-at(w, 0, 0));
    expect(at(w, 2, 2)).toBe(at(w, 0, 0));
  });

  it('basket 3 works threes', () => {
    const w = weave('basket 3');
    expect([w.ends, w.picks]).toEqual([6, 6]);
    expect(weaveRows(w)).toEqual(['+++---', '+++---', '+++---', '---+++', '---+++', '---+++']);
  });

  it('warp rib 2: every end floats over two picks and under two; along a pick the ends alternate', () => {
    const w = weave('warp rib 2');
    expect([w.ends, w.picks]).toEqual([2, 4]);
    for (let e = 0; e < 2; e++) expect(range(4).map((p) => warpUp(w, e, p))).toEqual(e === 0 ? [true, true, false, false] : [false, false, true, true]);
    for (let p = 0; p < 4; p++) expect(at(w, 1, p)).toBe(-at(w, 0, p));
  });

  it('weft rib 2: the weft floats over two ends and under two; along an end the picks alternate', () => {
    const w = weave('weft rib 2');
    expect([w.ends, w.picks]).toEqual([4, 2]);
    expect(range(4).map((e) => warpUp(w, e, 0))).toEqual([true, true, false, false]);
    for (let e = 0; e < 4; e++) expect(at(w, e, 1)).toBe(-at(w, e, 0));
  });

  it('weft rib n is warp rib n turned a quarter (ends and picks swapped)', () => {
    const warp = weave('warp rib 3');
    const weft = weave('weft rib 3');
    for (let p = 0; p < 6; p++) for (let e = 0; e < 2; e++) expect(at(weft, p, e)).toBe(at(warp, e, p));
  });
});

describe('weave names', () => {
  it('are read case- and space-insensitively', () => {
    expect(cellsOf(weave('  Twill   2/2  z '))).toEqual(cellsOf(weave('twill 2/2')));
    expect(cellsOf(weave('SATIN 8/3'))).toEqual(cellsOf(weave('satin 8/3')));
    expect(cellsOf(weave('Warp  Rib 2'))).toEqual(cellsOf(weave('warp rib 2')));
  });

  it.each([
    ['twill 1/1', /plain/],
    ['twill 0/3', /twill/],
    ['twill 2/0', /twill/],
    ['twill 40/40', /64/],
    ['satin 4', /5–64 ends/],
    ['satin 6', /6-end satin has no move/],
    ['sateen 6', /6-end sateen has no move/],
    ['satin 8/2', /move must be 2–6 with no common factor with 8, got 2/],
    ['satin 5/1', /got 1/],
    ['satin 5/4', /got 4/],
    ['basket 1', /basket works 2–32/],
    ['weft rib 40', /weft rib works 2–32/],
    ['linen', /a weave is one of "plain"/],
    ['twill 2/2 X', /a weave is one of/],
    ['', /a weave is one of/],
  ])('%j is refused with one sentence: %s', (name, pattern) => {
    const w = namedWeave(name);
    expect(typeof w).toBe('string');
    const message = w as string;
    expect(message).toMatch(pattern);
    expect(message).not.toMatch(/\n/);
    // one sentence: no full stop followed by another sentence (the spec reader adds the final one)
    expect(message).not.toMatch(/\.\s+\S/);
    expect(message).not.toMatch(/\.$/);
  });

  it('a bad name in a spec is one sentence naming the JSON path', () => {
    const doc = (extra: Record<string, unknown>) => ({ version: 1, kind: 'woven', ends: 6, picks: 6, yarns: [{ id: 'a', model: 'tube', coreDiameter: 0.5 }], ...extra });
    const error = (extra: Record<string, unknown>): SpecError => {
      try {
        parseSpec(doc(extra), REGISTERED_APPEARANCES);
      } catch (err) {
        if (err instanceof SpecError) return err;
        throw err;
      }
      throw new Error('no error');
    };
    const e1 = error({ weave: 'satin 6' });
    expect(e1.path).toBe('weave');
    expect(e1.message).toMatch(/^weave "satin 6" is not a weave: a 6-end satin has no move .*\.$/);
    const e2 = error({ regions: { rows: ['ab'], key: { a: { yarn: 'a', weave: 'plain' }, b: { yarn: 'a', weave: 'twill 1/1' } } } });
    expect(e2.path).toBe('regions.key.b.weave');
    expect(e2.message).toMatch(/^regions\.key\.b\.weave "twill 1\/1" is not a weave/);
    for (const e of [e1, e2]) expect(e.message.split('\n')).toHaveLength(1);
  });
});

describe('matrix rows', () => {
  it('read top row = last pick, and weaveRows writes them back', () => {
    const rows = ['++-', '+--', '-+-', '--+'];
    const w = weaveFromRows(rows) as Weave;
    expect([w.ends, w.picks]).toEqual([3, 4]);
    // the bottom row is pick 0
    expect(range(3).map((e) => at(w, e, 0))).toEqual([UNDER, UNDER, OVER]);
    expect(range(3).map((e) => at(w, e, 3))).toEqual([OVER, OVER, UNDER]);
    expect(weaveRows(w)).toEqual(rows);
  });

  it('arrays of 1 / −1 / 0 are the same matrix as "+", "-", "."', () => {
    const a = weaveFromRows([[1, -1, 0], [0, 1, -1]]) as Weave;
    const b = weaveFromRows(['+-.', '.+-']) as Weave;
    expect(cellsOf(a)).toEqual(cellsOf(b));
    expect(weaveRows(a)).toEqual(['+-.', '.+-']);
  });

  it('every built-in weave round-trips through its rows', () => {
    for (const name of ['plain', 'twill 2/1', 'twill 3/1 S', 'satin 8/3', 'sateen 5', 'basket 2', 'warp rib 3', 'weft rib 2']) {
      const w = weave(name);
      const back = weaveFromRows(weaveRows(w)) as Weave;
      expect([back.ends, back.picks, cellsOf(back)], name).toEqual([w.ends, w.picks, cellsOf(w)]);
    }
  });

  it('weaveAt repeats the weave from the bottom-left corner', () => {
    const w = weave('twill 2/1');
    for (let p = 0; p < 9; p++) for (let e = 0; e < 9; e++) expect(weaveAt(w, e, p)).toBe(at(w, e % 3, p % 3));
  });

  it.each([
    [[], 'the matrix has no rows'],
    [[''], 'row 1 is empty'],
    [['+-', '+-+'], 'row 2 has 3 cells, row 1 has 2; every row must be as wide'],
    [['+-+', '+x+'], /^row 2, column 2 is "x"; cells are "\+"/],
    [['+-', '+-', '-*'], /^row 3, column 2 is "\*"/],
    [[[1, -1], [1, 2]], /^row 2, column 2 is 2;/],
    [[[1, -1], [0.5, 1]], /^row 2, column 1 is 0\.5;/],
  ] as Array<[Array<string | number[]>, string | RegExp]>)('%j is refused naming the row and column', (rows, message) => {
    const w = weaveFromRows(rows);
    expect(typeof w).toBe('string');
    expect(w).toMatch(message);
  });

  it('the spec reader names the row and refuses "." in a weave', () => {
    const doc = (weave: unknown) => ({ version: 1, kind: 'woven', ends: 4, picks: 4, yarns: [{ id: 'a', model: 'tube', coreDiameter: 0.5 }], weave });
    expect(() => parseSpec(doc({ rows: ['+-', '+x'] }), REGISTERED_APPEARANCES)).toThrow(/^weave\.rows: row 2, column 2 is "x"/);
    expect(() => parseSpec(doc({ rows: ['+-', '+.'] }), REGISTERED_APPEARANCES)).toThrow(/^weave\.rows: a weave crosses every end on every pick, so "\." \(absent\) has no place in it/);
    const spec = parseSpec(doc({ rows: ['+-', '-+'] }), REGISTERED_APPEARANCES);
    expect(spec.kind === 'woven' && spec.weave.rows).toEqual(['+-', '-+']);
  });
});
