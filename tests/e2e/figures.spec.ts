/**
 * Golden screenshots of the fuzzy-yarn paper's figures, each family with negative checks: the
 * same scene with the loop 10 % taller, the yarn ×0.9 / ×1.1 as bright or hue-shifted, the VSM
 * shadow off and the fuzz off must each be REPORTED as a mismatch by the same comparator, so the
 * tolerance provably passes on a re-run and fails when geometry, colour or light change.
 *
 *   Fig. 7 — one loop (wales 1, courses 1) in the tube, smooth-ribbon and grooved-ribbon
 *            models, front (a–c) and left/side (d–f) views;
 *   Fig. 8 — grooved ribbon: loop front/side (a, b) and a small fabric front/side (c, d);
 *   Fig. 9 — one fabric under the four lighting presets: none, ambient, + directional, + VSM.
 */
import { expect, test } from '@playwright/test';
import { checkColourNegatives, checkGolden, checkNegative, type Spec } from './figure-checks';
import { diffImages } from './golden';
import { canvasShot, openPage, QUIET_START } from './page-helpers';

// The paper's single loop (Fig. 7, 8a–b) is the 9-point NURBS of Eq. 5 with its sinker ends
// level: cut edges, not the cast-on a one-course fabric would get by default.
const loopSpec = (model: string, view: string, extra: Partial<Spec> = {}): Spec => ({
  version: 1,
  wales: 1,
  courses: 1,
  edges: 'cut',
  yarns: [{ id: 'a', model, coreDiameter: 1, fuzzWidth: 0.7, appearance: 'builtin:fuzzy' }],
  mesh: { samplesPerLoop: 64, radialSegments: 12 },
  seed: 1,
  render: { view, lighting: 'vsm' },
  ...extra,
});

const fig8Yarn = [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1, fuzzWidth: 0.9, appearance: 'builtin:red' }];
const fig8Loop = (view: string): Spec => ({ ...loopSpec('grooved-ribbon', view), yarns: fig8Yarn });
const fig8Fabric = (view: string): Spec => ({
  version: 1,
  wales: 6,
  courses: 5,
  yarns: fig8Yarn,
  mesh: { samplesPerLoop: 32, radialSegments: 8 },
  render: { view, lighting: 'vsm' },
});
const fig9Fabric = (lighting: string): Spec => ({
  version: 1,
  wales: 6,
  courses: 5,
  yarns: [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1, fuzzWidth: 0.7, appearance: 'builtin:fuzzy' }],
  mesh: { samplesPerLoop: 32, radialSegments: 8 },
  render: { view: 'front', lighting },
});

// each figure renders a dozen or more scenes in SwiftShader (goldens and negatives): minutes on 2 loaded cores
test.describe.configure({ timeout: 300_000 });

test.beforeEach(async ({ page }) => {
  await openPage(page, `embed.html${QUIET_START}`);
});

test('Fig. 7 — one loop in the three yarn models, front and left views', async ({ page }, info) => {
  const panels: [string, string, string][] = [
    ['fig7a-tube-front', 'tube', 'front'],
    ['fig7b-ribbon-front', 'ribbon', 'front'],
    ['fig7c-grooved-front', 'grooved-ribbon', 'front'],
    ['fig7d-tube-side', 'tube', 'side'],
    ['fig7e-ribbon-side', 'ribbon', 'side'],
    ['fig7f-grooved-side', 'grooved-ribbon', 'side'],
  ];
  for (const [name, model, view] of panels) await checkGolden(page, info, name, loopSpec(model, view));
  await checkNegative(page, info, 'fig7b-ribbon-front', loopSpec('ribbon', 'front'));
  await checkNegative(page, info, 'fig7f-grooved-side', loopSpec('grooved-ribbon', 'side'));
  await checkColourNegatives(page, info, 'fig7c-grooved-front', loopSpec('grooved-ribbon', 'front'));
});

test('Fig. 8 — grooved-ribbon loop and fabric, front and side views', async ({ page }, info) => {
  await checkGolden(page, info, 'fig8a-loop-front', fig8Loop('front'));
  await checkGolden(page, info, 'fig8b-loop-side', fig8Loop('side'));
  await checkGolden(page, info, 'fig8c-fabric-front', fig8Fabric('front'));
  await checkGolden(page, info, 'fig8d-fabric-side', fig8Fabric('side'));
  await checkNegative(page, info, 'fig8c-fabric-front', fig8Fabric('front'));
  await checkColourNegatives(page, info, 'fig8c-fabric-front', fig8Fabric('front'));
});

test('Fig. 9 — one fabric under the four lighting presets', async ({ page }, info) => {
  const presets: [string, string][] = [
    ['fig9a-none', 'none'],
    ['fig9b-ambient', 'ambient'],
    ['fig9c-directional', 'directional'],
    ['fig9d-vsm', 'vsm'],
  ];
  const shots: Buffer[] = [];
  for (const [name, lighting] of presets) {
    await checkGolden(page, info, name, fig9Fabric(lighting));
    shots.push(await canvasShot(page));
  }
  // each preset changes the picture: the presets really differ.
  for (let i = 1; i < shots.length; i++) expect(diffImages(shots[i], shots[i - 1]).fraction).toBeGreaterThan(0.02);
  await checkNegative(page, info, 'fig9d-vsm', fig9Fabric('vsm'));
  await checkColourNegatives(page, info, 'fig9d-vsm', fig9Fabric('vsm'));
});
