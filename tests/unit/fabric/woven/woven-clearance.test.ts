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
import { presetsDoc, patternDoc, rectanglePatterns } from './woven-docs';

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

  // Two wefts changing sides in one gap beside a narrow region: these five measured 0.41–0.85
  // before the float ends held back from other wefts' turns (float-ends.ts), floats of different
  // wefts nested whichever is longer (float-levels.ts) and the relaxation leaned one of two wefts
  // passing through each other off the cloth (float-relaxation.ts DEPTH_LEAN).
  it.each([
    ['a column of the ground between two stacked rectangles', ['aaaaaaaaa', 'aaaaaaaaa', 'aaaaaaaaa', 'aaaaaaaaa', 'aabbbbaaa', 'aabbbbaaa', 'aaaaaaaaa', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'aaaaaabbb', 'bbbaaabbb', 'bbbaaabbb'], {}],
    ['a two-end column beside a one-end column, twill and satin', ['aaaaddddddaaaaa', 'bbbaaaaaaaaaaaa', 'aaaaaaaaaaaaccc', 'aaaaaaaaaaaaccc', 'aaaaaaaaaaaaccc', 'aaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaa', 'aaaaaaaaaaabbcc', 'aaaaaaaaaaabbcc', 'aaaaaaaaaaaaaaa'], { b: 'twill 2/1', c: 'satin 5/2' }],
    ['two floats rising to neighbouring ends of one pick from opposite sides', ['aaaaaaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaabbbaa', 'aaabbbaa', 'aaabbbaa', 'aaabbbaa', 'aacbbbbb', 'aacbbbac', 'aacaaaaa'], { b: 'satin 5/2', c: 'twill 2/2' }],
    ['a float behind a one-cell region, beside that region\'s dive', ['aaaaaaaaaa', 'aaaaaaaaaa', 'aaaaaabbbb', 'aaaaaabbbb', 'aaaaaabbbb', 'aaaaaabbbb', 'aabaaabbbb', 'aabaaaaaab', 'aaaabaaaaa', 'aaaabaaaaa', 'aaaabaaaaa'], {}],
    ['a one-end column beside a two-end one at the bottom edge', ['aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaab', 'aaaaaaaaaaaaaaab', 'aaaabbbbaaaaaaab', 'aaacbbbbcccaaaab', 'aaacbbbbcccaaaab'], {}],
  ])('%s', (_name, rows, weaves) => {
    expectClear(patternDoc(rows as string[], weaves as Record<string, string>));
  });

  // Two wefts interlocked like chain links in one pick, each float's dive under the other's run, so
  // that no float level parts them: 0.45–0.82 before the relaxation's closest contact sent a float
  // end next to it to the other side of its pick and the cloth was laid out again (woven-plan.ts).
  it.each([
    ['two wefts rising from below into one gap, each under the other\'s first end', ['aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaadddaa', 'aaaaaaaadddcc', 'aaaaaaaadddcc', 'dddaacccdddcc', 'aaaaaaaaaaccc', 'aaaaaaaaaaccc', 'aaaaaaaaaaccc', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaad', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa'], { b: 'twill 2/1', c: 'satin 5/2' }],
    ['a one-pick band above a two-pick one, floats past both', ['aaaaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaaaa', 'aaaaaaaaaaaabbbbba', 'aaaaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaaaa', 'aaaaaaaaaaaaaaaaaa', 'aaaaaaaabbbbaaaaaa', 'aaabbaaabbbbaaaaab'], {}],
  ])('%s', (_name, rows, weaves) => {
    expectClear(patternDoc(rows as string[], weaves as Record<string, string>));
  });

  // After the relaxation measured a float's short run next to a moving dive as it bends with it
  // (relaxation-samples.ts): 0.87 before.
  it('a band beside a two-row block, twill and satin', () => {
    expectClear(patternDoc(['aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaaaaaaa', 'aaaaaaaacccaa', 'bbbbbaaacccaa', 'bbbbbaaacccaa', 'bbbbbaaacccaa', 'bbbbbaaaccbba', 'bbbbbaaaccbba', 'bbbbbaaacccac'], { b: 'twill 2/1', c: 'satin 5/2' }));
  });

  // A float's run passing over the stretch where another weft leaves its crossing for its own
  // float: 0.85 and 0.899 before a dive was taken to start at that crossing (float-levels.ts
  // backFloats), so that the run passing over it lies off the first level. Since, none of the
  // 1,080 seeded patterns of scripts/woven-clearance-scan.ts is below 0.9 (the least 0.914).
  it.each([
    ['two floats leaving one region\'s row from opposite sides', ['aaaaaaaaaaaa', 'aaaaaaaaaaaa', 'aaaaaaaaaaaa', 'aaaaaaaaaaaa', 'aaaaaaaaaaaa', 'aaaaaaaaaaaa', 'aaaaaaaaaaaa', 'aaaaacccccca', 'aaaaacccccca', 'aaaaacccccca', 'aaaaacccccca', 'aaaaacccccca', 'aabbbaaaaaaa', 'aabbbaaaaaaa', 'aabbbaaaaaaa', 'aaaaaacccaaa', 'aaaaaacccaaa', 'aaaaaacccaaa', 'aaaaaacccaaa'], {}],
    ['one-end columns of two regions side by side, twill', ['aaaabaaa', 'aaaaaaaa', 'aaaaaaaa', 'aaaaadaa', 'aaaaadaa', 'aaaaadaa', 'aaaaadbb', 'aaaaadbb', 'aaaaaaad', 'aaaaaaad', 'aaaaaaad'], { b: 'twill 2/1', c: 'satin 5/2' }],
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
