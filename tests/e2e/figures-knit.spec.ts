/**
 * Golden screenshots of the fuzzy-yarn paper's fabric figures (issue 4), with the sample yarns
 * shipped in public/samples (synthetic photos analysed by the photo pipeline):
 *
 *   Fig. 10 — a fuzz-rich yarn (sample:mohair) in the smooth and the grooved ribbon model, full
 *             view and detail (the detail is a smaller piece of the same fabric, so the same
 *             canvas shows the loops larger);
 *   Fig. 11 — plain (jersey) and cable (cable-6) fabrics in three yarns (cotton, mohair, bouclé),
 *             with a detail of each cable;
 *   Fig. 12 — multi-yarn fabrics: stripes of three yarns, and intarsia colour blocks;
 *   and the equivalence of issue 4 item 5 on screen: the same 30 × 30 fabric built by
 *   replication and loop by loop gives the same picture within the golden tolerance.
 */
import { expect, test } from '@playwright/test';
import { checkColourNegatives, checkGolden, checkNegative, render, type Spec } from './figure-checks';
import { COMPARE_DEFAULTS, diffImages } from './golden';
import { openPage, QUIET_START } from './page-helpers';

const yarn = (id: string, appearance: string, model = 'grooved-ribbon'): Record<string, unknown> => ({ id, model, coreDiameter: 1, appearance });

const fabric = (wales: number, courses: number, yarns: Record<string, unknown>[], extra: Partial<Spec> = {}): Spec => ({
  version: 1,
  kind: 'weft-knit',
  wales,
  courses,
  yarns,
  mesh: { samplesPerLoop: 24, radialSegments: 8 },
  replicate: 'never',
  seed: 1,
  render: { view: 'front', lighting: 'vsm' },
  ...extra,
});

// each figure renders a dozen or more scenes in SwiftShader (goldens and negatives): minutes on 2 loaded cores
test.describe.configure({ timeout: 300_000 });

test.beforeEach(async ({ page }) => {
  await openPage(page, `embed.html${QUIET_START}`);
});

test('Fig. 10 — smooth vs grooved ribbon on a fuzz-rich yarn, full view and detail', async ({ page }, info) => {
  const full = (model: string) => fabric(12, 10, [yarn('a', 'sample:mohair', model)]);
  const detail = (model: string) => fabric(4, 3, [yarn('a', 'sample:mohair', model)]);
  const smooth = await checkGolden(page, info, 'fig10c-smooth-full', full('ribbon'));
  const grooved = await checkGolden(page, info, 'fig10d-grooved-full', full('grooved-ribbon'));
  const smoothDetail = await checkGolden(page, info, 'fig10f-smooth-detail', detail('ribbon'));
  const groovedDetail = await checkGolden(page, info, 'fig10g-grooved-detail', detail('grooved-ribbon'));
  // the point of the figure: the two models look different, most of all in the detail
  expect(diffImages(smooth, grooved).fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction * 4);
  expect(diffImages(smoothDetail, groovedDetail).fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction * 4);
  await checkNegative(page, info, 'fig10d-grooved-full', full('grooved-ribbon'));
  await checkColourNegatives(page, info, 'fig10d-grooved-full', full('grooved-ribbon'));
});

test('Fig. 11 — plain and cable fabrics in three sample yarns, with detail', async ({ page }, info) => {
  const samples: [string, string][] = [
    ['a', 'cotton'],
    ['b', 'mohair'],
    ['c', 'boucle'],
  ];
  for (const [letter, sample] of samples) {
    // 14 × 12 (Fig. 10's full view is 12 × 10 of the same mohair: one scene must not be two goldens)
    await checkGolden(page, info, `fig11${letter}-plain-${sample}`, fabric(14, 12, [yarn('y', `sample:${sample}`)]));
  }
  for (const [letter, sample] of samples) {
    const panel = String.fromCharCode(letter.charCodeAt(0) + 3);
    await checkGolden(page, info, `fig11${panel}-cable-${sample}`, fabric(20, 16, [yarn('y', `sample:${sample}`)], { chart: { preset: 'cable-6' } }));
  }
  for (const [letter, sample] of samples) {
    const panel = String.fromCharCode(letter.charCodeAt(0) + 6);
    await checkGolden(page, info, `fig11${panel}-cable-detail-${sample}`, fabric(10, 9, [yarn('y', `sample:${sample}`)], { chart: { preset: 'cable-6' } }));
  }
  await checkNegative(page, info, 'fig11d-cable-cotton', fabric(20, 16, [yarn('y', 'sample:cotton')], { chart: { preset: 'cable-6' } }));
  await checkColourNegatives(page, info, 'fig11d-cable-cotton', fabric(20, 16, [yarn('y', 'sample:cotton')], { chart: { preset: 'cable-6' } }));
});

test('Fig. 12 — multi-yarn fabrics: stripes and intarsia blocks', async ({ page }, info) => {
  const three = [yarn('cream', 'sample:cotton'), yarn('rust', 'builtin:red'), yarn('grey', 'sample:mohair')];
  const stripes = fabric(16, 14, three, { stripes: ['cream', 'cream', 'cream', 'rust', 'rust', 'grey', 'grey'] });
  const blocks = fabric(16, 12, three.slice(0, 2), {
    chart: { preset: 'rib-2x2' },
    blocks: { rows: ['aaaabbbb', 'aaaabbbb', 'aaaabbbb', 'bbbbaaaa', 'bbbbaaaa', 'bbbbaaaa'], key: { a: 'cream', b: 'rust' } },
  });
  await checkGolden(page, info, 'fig12a-stripes', stripes);
  await checkGolden(page, info, 'fig12b-blocks-front', blocks);
  await checkGolden(page, info, 'fig12c-blocks-back', { ...blocks, render: { view: 'back', lighting: 'vsm' } });
  await checkNegative(page, info, 'fig12a-stripes', stripes);
  await checkColourNegatives(page, info, 'fig12a-stripes', stripes);
});

test('replicated and loop-by-loop builds of one 30 × 30 fabric give the same picture', async ({ page }) => {
  const spec = (replicate: string) => fabric(30, 30, [yarn('a', 'builtin:fuzzy'), yarn('b', 'builtin:red', 'tube')], { chart: { preset: 'seed' }, stripes: ['a', 'a', 'b'], replicate, render: { view: 'iso', lighting: 'vsm' } });
  const replicated = await render(page, spec('always'));
  const replicatedStats = await page.evaluate(() => window.yarnlab!.stats());
  const loopByLoop = await render(page, spec('never'));
  const loopStats = await page.evaluate(() => window.yarnlab!.stats());
  expect(replicatedStats?.replicated).toBe(true);
  expect(loopStats?.replicated).toBe(false);
  const diff = diffImages(replicated, loopByLoop);
  expect(diff.fraction, `${(diff.fraction * 100).toFixed(3)} % of pixels differ`).toBeLessThanOrEqual(COMPARE_DEFAULTS.maxDiffFraction);
  // and the comparison can fail: a different stripe order is not the same picture
  const other = await render(page, { ...spec('always'), stripes: ['a', 'b', 'b'] });
  expect(diffImages(replicated, other).fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction);
});
