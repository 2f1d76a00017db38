/**
 * Golden screenshots of the warp-knit paper's figures and of every warp-knit preset (issue 9
 * item 9), rendered on embed.html:
 *
 *   Fig. 8  — the Cardinal spline's root tension: the paper's straight roots (t = 1) and smooth
 *             roots (t = 0) on a two-bar tricot, seen from the side where the roots turn;
 *   Fig. 9  — an inlay's long underlap ("0-0/3-3//" behind a tricot ground) with and without
 *             Eq. 5's interpolated points, seen from the technical back;
 *   Fig. 12 — powernet (two half-set ground bars, two elastane inlay bars drawn 0.3), front and
 *             back, and hexnet in a fancy (bouclé) yarn;
 *   Fig. 13 — two-bar tricot in plied yarns with less and more twist;
 *   Fig. 14 — the double-bed spacer, front and side;
 *   and locknit, sharkskin, queenscord and the 1×1 net, front and back.
 * Each figure's pair is checked to differ (the point of the figure), and the family has the
 * +10 % loop-height negative and the colour negatives on one golden (figure-checks.ts).
 * Where each preset's lapping comes from: src/fabric/warp-knit/presets.ts.
 */
import { expect, test } from '@playwright/test';
import { WARP_KNIT_PRESETS, type WarpKnitPreset } from '../../src/fabric/warp-knit/presets';
import { checkColourNegatives, checkGolden, checkNegative, type Spec } from './figure-checks';
import { COMPARE_DEFAULTS, diffImages } from './golden';
import { openPage, QUIET_START } from './page-helpers';

const NYLON = { id: 'n', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth', color: '#f2ead8' };
const RED = { id: 'r', model: 'tube', coreDiameter: 1, appearance: 'builtin:red' };

function warp(wales: number, courses: number, yarns: object[], bars: object[], extra: Record<string, unknown> = {}): Spec {
  return { version: 1, kind: 'warp-knit', wales, courses, yarns, bars, mesh: { samplesPerLoop: 24, radialSegments: 8 }, replicate: 'never', seed: 1, render: { view: 'front', lighting: 'vsm' }, ...extra };
}

/** A preset's bars on the given yarns, in turn. */
function presetBars(name: WarpKnitPreset, yarns: string[], extra: (i: number) => object = () => ({})): object[] {
  return WARP_KNIT_PRESETS[name].bars.map((b, i) => ({ ...b, yarn: yarns[i % yarns.length], ...extra(i) }));
}

const view = (spec: Spec, v: string): Spec => ({ ...spec, render: { view: v, lighting: 'vsm' } });
const differ = (a: Buffer, b: Buffer): void => expect(diffImages(a, b).fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction * 4);

// a dozen SwiftShader scenes per test: minutes on 2 loaded cores
test.describe.configure({ timeout: 300_000 });

test.beforeEach(async ({ page }) => {
  await openPage(page, `embed.html${QUIET_START}`);
});

test('warp Fig. 8 and 9 — root tension; an inlay with and without Eq. 5 points', async ({ page }, info) => {
  const tricot = (t: number) => view(warp(4, 4, [NYLON, RED], presetBars('tricot', ['n', 'r']), { spline: { rootTension: t, underlapPoints: true } }), 'side');
  differ(await checkGolden(page, info, 'wk-fig8a-roots-straight', tricot(1)), await checkGolden(page, info, 'wk-fig8b-roots-smooth', tricot(0)));
  const inlay = (points: boolean) => view(warp(8, 8, [NYLON, RED], [{ name: 'GB1', chain: '1-0/1-2//', yarn: 'n' }, { name: 'GB2', chain: '0-0/3-3//', yarn: 'r' }], { spline: { rootTension: 1, underlapPoints: points } }), 'back');
  differ(await checkGolden(page, info, 'wk-fig9a-inlay-points', inlay(true)), await checkGolden(page, info, 'wk-fig9b-inlay-no-points', inlay(false)));
});

test('warp Fig. 12 — powernet front and back, hexnet in a fancy yarn', async ({ page }, info) => {
  const elastane = { id: 'e', model: 'tube', coreDiameter: 0.7, appearance: 'builtin:smooth', color: '#ffffff' };
  const powernet = warp(12, 12, [NYLON, elastane], presetBars('powernet', ['n', 'n', 'e', 'e'], (i) => (i >= 2 ? { draw: 0.3 } : {})));
  await checkGolden(page, info, 'wk-fig12a-powernet-front', powernet);
  await checkGolden(page, info, 'wk-fig12a-powernet-back', view(powernet, 'back'));
  const boucle = { id: 'b', model: 'grooved-ribbon', coreDiameter: 1, appearance: 'sample:boucle' };
  await checkGolden(page, info, 'wk-fig12b-hexnet-boucle', warp(12, 12, [boucle], presetBars('hexnet', ['b'])));
  await checkNegative(page, info, 'wk-fig12a-powernet-front', powernet);
  await checkColourNegatives(page, info, 'wk-fig12a-powernet-front', powernet);
});

test('warp Fig. 13 and 14 — tricot with less and more twist; the double-bed spacer', async ({ page }, info) => {
  const plied = (id: string, appearance: string) => ({ id, model: 'plied', plies: 3, coreDiameter: 1, appearance });
  const twisted = (twist: number) => warp(6, 6, [plied('a', 'builtin:smooth'), plied('b', 'builtin:red')], presetBars('tricot', ['a', 'b'], () => ({ twist })), { mesh: { samplesPerLoop: 48, radialSegments: 12 } });
  differ(await checkGolden(page, info, 'wk-fig13a-twist-less', twisted(1)), await checkGolden(page, info, 'wk-fig13b-twist-more', twisted(4)));
  const pile = { id: 'p', model: 'tube', coreDiameter: 0.5, appearance: 'builtin:red' };
  const spacer = warp(10, 10, [NYLON, pile], presetBars('spacer', ['n', 'p', 'n']), { beds: 2 });
  await checkGolden(page, info, 'wk-fig14a-spacer-front', spacer);
  await checkGolden(page, info, 'wk-fig14b-spacer-side', view(spacer, 'side'));
});

test('warp presets — locknit, sharkskin, queenscord, 1×1 net, front and back', async ({ page }, info) => {
  for (const name of ['locknit', 'sharkskin', 'queenscord', 'net-1x1'] as const) {
    const spec = warp(12, 12, [NYLON, RED], presetBars(name, ['n', 'r']));
    await checkGolden(page, info, `wk-${name}-front`, spec);
    await checkGolden(page, info, `wk-${name}-back`, view(spec, 'back'));
  }
});
