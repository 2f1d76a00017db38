/**
 * Fuzz at fabric scale (issue 12 item 1): the opacity map drawn as graded transparency, so the
 * hairs around each yarn cover a pixel partly, as a soft translucent halo (Fig. 10–11 of the
 * fuzzy-yarn paper), instead of the crisp one-pixel cut-out of alpha-to-coverage.
 *
 * The measure: the built-in sample (16 × 12 jersey) at the default front view, unlit (Fig. 9a:
 * the albedo as it is, so a pixel's brightness is its yarn coverage) on a black background. A
 * pixel's coverage is its luminance over the yarn's (the 95th percentile); "partial" is 6–60 %.
 * Soft fuzz must give many partial pixels per solid one, spread over the whole range; the same
 * scene drawn as a cut-out (`render.fuzz: "cutout"`) must fail the same bound — the test tells a
 * halo from a hard rim.
 */
import { expect, test } from '@playwright/test';
import { PNG } from 'pngjs';
import { checkColourNegatives, checkGolden } from './figure-checks';
import { canvasShot, loadSpec, openPage, QUIET_START } from './page-helpers';

const scene = (appearance: string, fuzz: 'soft' | 'cutout', lighting = 'none'): Record<string, unknown> => ({
  version: 1,
  kind: 'weft-knit',
  wales: 16,
  courses: 12,
  yarns: [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1, fuzzWidth: 1, appearance }],
  replicate: 'never',
  seed: 1,
  render: { view: 'front', lighting, background: '#000000', fuzz },
});

interface Coverage {
  /** partial-coverage pixels per solid yarn pixel. */
  partialPerSolid: number;
  /** share of the partial pixels in each fifth of the partial range (6–60 %). */
  spread: number[];
}

/** Partial and solid yarn pixels of an unlit shot on black. */
function coverage(png: Buffer): Coverage {
  const img = PNG.sync.read(png);
  const n = img.width * img.height;
  const luma = new Float32Array(n);
  for (let i = 0; i < n; i++) luma[i] = 0.2126 * img.data[4 * i] + 0.7152 * img.data[4 * i + 1] + 0.0722 * img.data[4 * i + 2];
  const lit = Array.from(luma).filter((y) => y > 8).sort((a, b) => a - b);
  const yarn = lit[Math.floor(lit.length * 0.95)];
  const lo = 0.06, hi = 0.6;
  let partial = 0, solid = 0;
  const bins = [0, 0, 0, 0, 0];
  for (let i = 0; i < n; i++) {
    const f = luma[i] / yarn;
    if (f >= hi) solid++;
    else if (f > lo) {
      partial++;
      bins[Math.min(4, Math.floor(((f - lo) / (hi - lo)) * 5))]++;
    }
  }
  return { partialPerSolid: partial / Math.max(1, solid), spread: bins.map((b) => b / Math.max(1, partial)) };
}

/** every fifth of the partial range holds at least 8 % of the partial pixels. */
function graded(c: Coverage): boolean {
  return c.spread.every((s) => s >= 0.08);
}

test.describe.configure({ timeout: 240_000 });

test.beforeEach(async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 600 });
  await openPage(page, `embed.html${QUIET_START}`);
});

for (const appearance of ['builtin:fuzzy', 'sample:mohair']) {
  test(`${appearance}: soft fuzz covers pixels partly around the yarns; a cut-out does not`, async ({ page }, info) => {
    const shot = async (fuzz: 'soft' | 'cutout') => {
      const { error } = await loadSpec(page, scene(appearance, fuzz));
      expect(error).toBeNull();
      return coverage(await canvasShot(page));
    };
    const soft = await shot('soft');
    const cut = await shot('cutout');
    const say = (c: Coverage) => `${c.partialPerSolid.toFixed(3)} partial per solid, spread ${c.spread.map((s) => s.toFixed(2)).join(' ')}`;
    info.annotations.push({ type: 'coverage', description: `${appearance}: soft ${say(soft)}; cutout ${say(cut)}` });
    // graded: every fifth of the partial range holds its share (4 MSAA samples give a cut-out
    // only the 25 % and 50 % levels)
    expect(graded(soft), `soft fuzz is graded: ${say(soft)}`).toBe(true);
    expect(graded(cut), `the cut-out is not: ${say(cut)}`).toBe(false);
    // and there is a halo: the fuzz the cut-out drops adds partial pixels
    expect(soft.partialPerSolid).toBeGreaterThan(0.03);
    expect(soft.partialPerSolid).toBeGreaterThan(1.3 * cut.partialPerSolid);
  });
}

// Goldens of the fuzz at fabric scale: the built-in sample (as the designer opens it) and the
// mohair sample, lit with soft shadows, each rejected by the comparator without its fuzz and with
// its fuzz as a hard cut-out (figure-checks.ts).
for (const [name, appearance] of [['fuzz-builtin-sample', 'builtin:fuzzy'], ['fuzz-mohair-sample', 'sample:mohair']] as const) {
  test(`golden: ${name} at the default view, soft fuzz`, async ({ page }, info) => {
    await page.setViewportSize({ width: 480, height: 360 });
    const spec = { ...scene(appearance, 'soft', 'vsm'), render: { view: 'front', lighting: 'vsm', fuzz: 'soft' } };
    await checkGolden(page, info, name, spec);
    await checkColourNegatives(page, info, name, spec);
  });
}
