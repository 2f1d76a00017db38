/**
 * No yarn–yarn interpenetration in woven fabrics (DESIGN.md "Testing"): over the built fabric's
 * dump (the whole cloth, replicated instances expanded), the centerlines of any two yarns — or of
 * one yarn more than three thread spacings apart along it — stay at least 90 % of the sum of
 * their radii apart (tests/unit/fabric/yarn-clearance.ts: 1 = touching). The samples are dense
 * (mesh.samplesPerLoop 96: 16 per crossing) so that a pass between samples is not missed.
 * Cases: every built-in weave at the default spacing with equal and with unequal yarns, the
 * segment filling preset (24 and 60 square), the three WIF fixtures as the CLI reads them, two
 * weft yarns turning at the selvedges or cut there, the small region patterns that put wefts in
 * each other's way, and 28 seeded patterns of overlapping rectangles.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { dumpCenterlines } from '../../../../src/fabric/centerline-dump';
import { parseSpec } from '../../../../src/fabric/spec';
import type { WovenSpec } from '../../../../src/fabric/spec-types';
import { TINTED_BASE, wifSpecDocument } from '../../../../src/fabric/woven/draft-spec';
import { WOVEN_WEAVE_PRESETS, segmentFillingDocument } from '../../../../src/fabric/woven/presets';
import { readWif } from '../../../../src/fabric/woven/wif/wif-draft';
import { REGISTERED_APPEARANCES, appearanceById } from '../../../../src/image/appearance-registry';
import { buildFabric, releaseFabric } from '../../../../src/image/registered-build';
import { minClearance } from '../yarn-clearance';
import { presetsDoc, patternDoc } from './woven-docs';

const mesh = { samplesPerLoop: 96, radialSegments: 3 };
const MIN_RATIO = 0.9;

/** The smallest clearance ratio of a spec document's built fabric, and where it is. */
function clearanceOf(doc: Record<string, unknown>): { ratio: number; where: string } {
  const spec = parseSpec({ ...doc, mesh }, REGISTERED_APPEARANCES) as WovenSpec;
  const f = buildFabric(spec);
  const dump = dumpCenterlines(f, (id) => appearanceById(id).meanColor);
  releaseFabric(f);
  const lines = dump.yarns.map((y, i) => ({ points: Float64Array.from(y.points.flat()), radius: y.radius, flatness: y.flatness, name: `${y.role} ${i} (${y.id})` }));
  return minClearance(lines, 3 * Math.max(spec.warp.spacing, spec.weft.spacing));
}

function expectClear(doc: Record<string, unknown>): void {
  const c = clearanceOf(doc);
  expect(c.ratio, `clearance ${c.ratio.toFixed(4)} at ${c.where}`).toBeGreaterThanOrEqual(MIN_RATIO);
}

describe('every built-in weave, 30 × 30, default spacing', () => {
  it.each(WOVEN_WEAVE_PRESETS.map((w) => [w]))('%s, warp and weft 1 mm tubes', (weave) => {
    expectClear(presetsDoc(weave, 30, 30, 1, 1));
  });

  it.each(WOVEN_WEAVE_PRESETS.map((w) => [w]))('%s, warp 0.6 mm, weft 1.0 mm', (weave) => {
    expectClear(presetsDoc(weave, 30, 30, 0.6, 1.0));
  });
});

describe('every built-in weave in flattened yarns, 24 × 24, default spacing (yarns[].flatness: the sections are ellipses)', () => {
  it.each(WOVEN_WEAVE_PRESETS.flatMap((w) => [[w, 0.4], [w, 0.7]] as const))('%s, flatness %s, warp 1 mm and weft 0.8 mm wide', (weave, flatness) => {
    expectClear(presetsDoc(weave, 24, 24, 1, 0.8, flatness));
  });
});

describe('two weft yarns (1 mm tubes) in stripes', () => {
  it.each([['cut'], ['turn']])('selvedge %s', (selvedge) => {
    expectClear({ ...presetsDoc('plain', 30, 30, 1, 1), weft: { yarns: ['a', 'b'], selvedge } });
  });
});

/** Seeded patterns of overlapping rectangles: `count` of them, W × H up to the given sizes, regions b… taking `weaves`. */
function rectanglePatterns(seed: number, count: number, maxW: number, maxH: number, rectangles: number): string[][] {
  const rnd = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  const out: string[][] = [];
  for (let n = 0; n < count; n++) {
    const W = 8 + Math.floor(rnd() * (maxW - 7));
    const H = 6 + Math.floor(rnd() * (maxH - 5));
    const k = 2 + Math.floor(rnd() * 3);
    const g = Array.from({ length: H }, () => Array<string>(W).fill('a'));
    for (let r = 0; r < rectangles; r++) {
      const [x0, y0] = [Math.floor(rnd() * W), Math.floor(rnd() * H)];
      const [w, h] = [1 + Math.floor((rnd() * W) / 2), 1 + Math.floor((rnd() * H) / 2)];
      const c = 'abcd'[1 + Math.floor(rnd() * (k - 1))];
      for (let y = y0; y < Math.min(H, y0 + h); y++) for (let x = x0; x < Math.min(W, x0 + w); x++) g[y][x] = c;
    }
    out.push(g.map((row) => row.join('')));
  }
  return out;
}

describe('segment filling', () => {
  it('the preset (ground, disc, and a band in two places)', () => {
    expectClear(segmentFillingDocument());
  });

  it('the preset at 60 × 60 (long floats of three wefts over each other)', () => {
    expectClear({ ...segmentFillingDocument(60), mesh: { samplesPerLoop: 48, radialSegments: 3 } });
  });

  it('a region woven in two bands of rows, another between them', () => {
    expectClear(patternDoc([...Array(4).fill('aaaa'), ...Array(3).fill('bbbb'), ...Array(4).fill('aaaa')]));
  });

  it('a diagonal band, the ground on both sides of it', () => {
    expectClear(patternDoc(['ooooaaaa', 'oooaaaao', 'ooaaaaoo', 'oaaaaooo']));
  });

  it('two regions side by side, turning in one gap between ends', () => {
    expectClear(patternDoc(Array(6).fill('aaaabbbb')));
  });

  it.each(rectanglePatterns(5, 12, 17, 13, 4).map((rows, i) => [i, rows]))('overlapping rectangles, plain, seeded %i', (_i, rows) => {
    expectClear(patternDoc(rows as string[]));
  });

  it.each(rectanglePatterns(77, 16, 23, 19, 5).map((rows, i) => [i, rows]))('overlapping rectangles, plain, twill and satin regions, seeded %i', (i, rows) => {
    expectClear(patternDoc(rows as string[], (i as number) % 2 === 0 ? {} : { b: 'twill 2/1', c: 'satin 5/2' }));
  });

  // KNOWN DEFECTS, issue 10: seeded rectangle patterns still below 0.9 × (r1 + r2) after the
  // relaxation. Of 240 patterns up to 20 × 18 with four rectangles (seeds 7919·k, k = 1…8, plain /
  // twill and satin mixes) five measure 0.41–0.81, all where two wefts change sides in one gap
  // beside a narrow region: one weft's float rises to its crossing past the end where the other's
  // float rises to its own (their dives cross, both climbing to the cloth), or a float behind a
  // one-cell region passes the dive of that region's weft. Two more from the 12 × 16 seeds measure
  // 0.85–0.89. Kept measuring: `it.fails` turns red the day one clears, and then its marker goes.
  it.fails.each([
    ['a column of the ground between two stacked rectangles', ['aaaaaaaaa', 'aaaaaaaaa', 'aaaaaaaaa', 'aaaaaaaaa', 'aabbbbaaa', 'aabbbbaaa', 'aaaaaaaaa', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'bbbaaabbb', 'bbbaaabbb'], {}],
    ['a two-end column beside a one-end column, twill and satin', ['aaaaddddddaaaaa', 'bbbaaaaaaaaaaaa', 'aaaaaaaaaaaaccc', 'aaaaaaaaaaaaccc', 'aaaaaaaaaaaaccc', 'aaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaa', 'aaaaaaaaaaabbcc', 'aaaaaaaaaaabbcc', 'aaaaaaaaaaaaaaa'], { b: 'twill 2/1', c: 'satin 5/2' }],
    ['two floats rising to neighbouring ends of one pick from opposite sides (0.41)', ['aaaaaaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaabbbaa', 'aaabbbaa', 'aaabbbaa', 'aaabbbaa', 'aacbbbbb', 'aacbbbac', 'aacaaaaa'], { b: 'satin 5/2', c: 'twill 2/2' }],
    ['a float behind a one-cell region, beside that region\'s dive (0.51)', ['aaaaaaaaaa', 'aaaaaaaaaa', 'aaaaaabbbb', 'aaaaaabbbb', 'aaaaaabbbb', 'aaaaaabbbb', 'aabaaabbbb', 'aabaaaaaab', 'aaaabaaaaa', 'aaaabaaaaa', 'aaaabaaaaa'], {}],
    ['a one-end column beside a two-end one at the bottom edge (0.55)', ['aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaab', 'aaaaaaaaaaaaaaab', 'aaaabbbbaaaaaaab', 'aaacbbbbcccaaaab', 'aaacbbbbcccaaaab'], {}],
  ])('%s', (_name, rows, weaves) => {
    expectClear(patternDoc(rows as string[], weaves as Record<string, string>));
  });
});

describe('the WIF fixtures, as the CLI reads them', () => {
  const FIXTURES = join(import.meta.dirname, '../../../fixtures/wif');
  it.each([['8452.wif'], ['liftplan with defaults.wif'], ['treadles with defaults and private sections.wif']])('%s', (name) => {
    const draft = readWif(readFileSync(join(FIXTURES, name), 'utf8'));
    expectClear(wifSpecDocument(draft, name, appearanceById(TINTED_BASE).meanColor));
  });
});
