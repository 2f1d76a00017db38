/**
 * The sweep on the GPU (issue 14 item 2, `mesh.sweep`): the viewer's default path uploads
 * samples, frames and sections and the vertex shader makes the mesh; `cpu` uploads the CPU mesh.
 * Both draw the same picture within the golden tolerance — a fuzzy grooved ribbon with soft fuzz
 * and VSM shadows (the fuzz pass is drawn into the VSM map too), a replicated two-yarn fabric in
 * the iso view (instanced copies), a plied warp knit and a woven back view — the GPU path uploads
 * a fraction of the bytes, and the comparison can fail. (Every figure golden is drawn on the GPU
 * path by default; `YARNLAB_SWEEP=cpu npx playwright test figures` draws them on the CPU path.)
 */
import { expect, test } from '@playwright/test';
import { COMPARE_DEFAULTS, diffImages } from './golden';
import { canvasShot, loadSpec, openPage, QUIET_START } from './page-helpers';

const SCENES: Record<string, Record<string, unknown>> = {
  'fuzzy grooved ribbon, soft fuzz, VSM': { version: 1, kind: 'weft-knit', wales: 12, courses: 10, yarns: [{ id: 'a', model: 'grooved-ribbon', appearance: 'builtin:fuzzy' }], replicate: 'never' },
  'replicated seed in two yarns, iso': {
    version: 1, kind: 'weft-knit', wales: 30, courses: 30, chart: { preset: 'seed' }, stripes: ['a', 'a', 'b'], replicate: 'always',
    yarns: [{ id: 'a', model: 'grooved-ribbon', appearance: 'builtin:fuzzy' }, { id: 'b', model: 'tube', appearance: 'builtin:red' }],
    mesh: { samplesPerLoop: 12, radialSegments: 6 }, render: { view: 'iso' },
  },
  'woven twill, mohair ribbon weft, back': {
    version: 1, kind: 'woven', ends: 16, picks: 16, weave: 'twill 2/2', warp: { yarns: ['a'] }, weft: { yarns: ['b'] },
    yarns: [{ id: 'a', model: 'plied', plies: 3, appearance: 'builtin:smooth' }, { id: 'b', model: 'ribbon', appearance: 'sample:mohair' }],
    mesh: { samplesPerLoop: 12, radialSegments: 6 }, render: { view: 'back' },
  },
};

const withSweep = (spec: Record<string, unknown>, sweep: 'gpu' | 'cpu') => ({ ...spec, mesh: { ...((spec.mesh as object | undefined) ?? {}), sweep } });

test.describe.configure({ timeout: 180_000 });

for (const [name, spec] of Object.entries(SCENES)) {
  test(`${name}: the GPU sweep draws the CPU mesh's picture from a fraction of its bytes`, async ({ page }) => {
    await openPage(page, `embed.html${QUIET_START}`);
    const shots: Buffer[] = [];
    const bytes: number[] = [];
    for (const sweep of ['gpu', 'cpu'] as const) {
      const { error } = await loadSpec(page, withSweep(spec, sweep));
      expect(error).toBeNull();
      shots.push(await canvasShot(page));
      // what the scene holds for the GPU is what the build says it made
      const [held, built] = await page.evaluate(() => [window.yarnlab!.renderInfo().geometryBytes, (window.yarnlab!.stats() as unknown as { geometryBytes: number }).geometryBytes]);
      expect(held).toBe(built);
      bytes.push(held as number);
    }
    const diff = diffImages(shots[0], shots[1]);
    expect(diff.match, `${(diff.fraction * 100).toFixed(3)} % of pixels differ`).toBe(true);
    expect(diff.fraction).toBeLessThanOrEqual(COMPARE_DEFAULTS.maxDiffFraction);
    expect(bytes[0]).toBeLessThan(bytes[1] / 2);
  });
}

test('the comparison can fail: the GPU path of another loop height is not the same picture', async ({ page }) => {
  await openPage(page, `embed.html${QUIET_START}`);
  const spec = SCENES['fuzzy grooved ribbon, soft fuzz, VSM'];
  const cpu = (await loadSpec(page, withSweep(spec, 'cpu')), await canvasShot(page));
  await loadSpec(page, { ...withSweep(spec, 'gpu'), loop: { width: 4, height: 3.6, depth: 1 } });
  expect(diffImages(await canvasShot(page), cpu).fraction).toBeGreaterThan(COMPARE_DEFAULTS.maxDiffFraction);
});
