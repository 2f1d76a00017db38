/**
 * The pages work: the default sample renders, controls rebuild the fabric live, invalid specs
 * are reported in one sentence while the last good fabric stays, `?spec=` is honoured.
 */
import { expect, test } from '@playwright/test';
import { diffImages } from './golden';
import { canvasShot, loadSpec, openPage, pixelStats, waitForState } from './page-helpers';
import type { PageStats } from './page-helpers';
import type { WeftKnitSpec } from '../../src/fabric/spec-types';

const stats = (page: import('@playwright/test').Page) => page.evaluate(() => window.yarnlab!.stats() as unknown as PageStats | null);

test.describe('designer page', () => {
  test('the default sample renders a non-blank fabric', async ({ page }) => {
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    const s = await stats(page);
    expect(s?.kind).toBe('weft-knit');
    expect(s?.loops).toBeGreaterThan(1);
    expect(s?.triangles).toBeGreaterThan(0);
    const px = pixelStats(await canvasShot(page));
    // yarn covers a good part of the frame, is shaded (not flat) and textured (many colours).
    expect(px.foreground).toBeGreaterThan(0.2);
    expect(px.lumaStd).toBeGreaterThan(12);
    expect(px.colours).toBeGreaterThan(30);
    await expect(page.locator('#message')).toBeHidden();
  });

  test('changing a control rebuilds the picture', async ({ page }) => {
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    const before = await canvasShot(page);
    const courses = await page.evaluate(() => window.yarnlab!.spec()!.courses);

    await page.locator('#wales').fill('4');
    await expect.poll(async () => (await stats(page))?.loops).toBe(4 * courses);
    await waitForState(page, 'ready');
    await expect(page.locator('#wales-value')).toHaveText('4');
    const fewerWales = await canvasShot(page);
    expect(diffImages(fewerWales, before).fraction).toBeGreaterThan(0.05);

    await page.locator('#yarn-model').selectOption('tube');
    await expect.poll(() => page.evaluate(() => window.yarnlab!.spec()?.yarns[0].model)).toBe('tube');
    const tube = await canvasShot(page);
    expect(diffImages(tube, fewerWales).fraction).toBeGreaterThan(0.02);

    await page.locator('#lighting').selectOption('none');
    await expect.poll(() => page.evaluate(() => window.yarnlab!.spec()?.render.lighting)).toBe('none');
    const unlit = await canvasShot(page);
    expect(diffImages(unlit, tube).fraction).toBeGreaterThan(0.02);
  });

  test('the stitch select switches the chart preset', async ({ page }) => {
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    const before = await canvasShot(page);
    await page.locator('#stitch').selectOption('rib-2x2');
    await expect.poll(() => page.evaluate(() => (window.yarnlab!.spec() as WeftKnitSpec | null)?.chart.preset)).toBe('rib-2x2');
    await waitForState(page, 'ready');
    expect(diffImages(await canvasShot(page), before).fraction).toBeGreaterThan(0.02);
  });

  test('a burst of slider input events ends on the last value', async ({ page }) => {
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    await page.evaluate(() => {
      const input = document.getElementById('courses') as HTMLInputElement;
      for (let v = 2; v <= 30; v++) {
        input.value = String(v);
        input.dispatchEvent(new Event('input', { bubbles: true }));
      }
    });
    await expect.poll(() => page.evaluate(() => window.yarnlab!.spec()?.courses)).toBe(30);
    await waitForState(page, 'ready');
  });

  test('an invalid spec shows one sentence and keeps the last fabric', async ({ page }) => {
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    const before = await canvasShot(page);
    const good = await stats(page);

    const { error } = await loadSpec(page, { version: 1, wales: -3 });
    expect(error).toMatch(/wales/);
    expect(error).toMatch(/^[^\n]+[.!?]$/);
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toBeVisible();
    // the page API keeps the JSON path; the designer says it in its words, under the Wales row (issue 12)
    expect(error).toBe('wales must be an integer 1–2000, got -3.');
    await expect(page.locator('#message')).toHaveText('Wales must be an integer 1–2000, got -3.');
    await expect(page.locator('#message')).toHaveAttribute('role', 'alert');
    await expect(page.locator('.row:has(#wales) + #message')).toBeVisible();
    expect(await stats(page)).toEqual(good);
    const after = await canvasShot(page);
    expect(diffImages(after, before).fraction).toBeLessThan(0.001);

    // the next good spec clears the message.
    const { stats: next } = await loadSpec(page, { version: 1, wales: 3, courses: 2 });
    expect(next?.loops).toBe(6);
    await waitForState(page, 'ready');
    await expect(page.locator('#message')).toBeHidden();
  });

  test('?spec= loads a spec and the panel reflects it', async ({ page }) => {
    const spec = {
      version: 1,
      wales: 5,
      courses: 4,
      yarns: [{ id: 'a', model: 'ribbon', coreDiameter: 1.2, fuzzWidth: 0.5, appearance: 'builtin:red' }],
      render: { view: 'iso', lighting: 'directional' },
    };
    await openPage(page, `index.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
    await waitForState(page, 'ready');
    expect((await stats(page))?.loops).toBe(20);
    await expect(page.locator('#wales')).toHaveValue('5');
    await expect(page.locator('#courses')).toHaveValue('4');
    await expect(page.locator('#core-diameter')).toHaveValue('1.2');
    await expect(page.locator('#fuzz-width')).toHaveValue('0.5');
    await expect(page.locator('#yarn-model')).toHaveValue('ribbon');
    await expect(page.locator('#appearance')).toHaveValue('builtin:red');
    await expect(page.locator('#lighting')).toHaveValue('directional');
    await expect(page.locator('#view')).toHaveValue('iso');
    await expect(page.locator('label[for="loop-height"]')).toHaveText('Loop height');
  });

  test('an invalid ?spec= shows its message over the default sample', async ({ page }) => {
    await openPage(page, `index.html?spec=${encodeURIComponent('{"version":1,"wales":"many"}')}`);
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toContainText('Wales must be an integer');
    expect((await stats(page))?.loops).toBeGreaterThan(1);
    expect(pixelStats(await canvasShot(page)).foreground).toBeGreaterThan(0.2);
  });
});

test.describe('embed page', () => {
  test('full-window viewer without the panel, honouring ?spec=', async ({ page }) => {
    const spec = { version: 1, wales: 3, courses: 3, render: { view: 'back', lighting: 'vsm' } };
    await openPage(page, `embed.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
    await waitForState(page, 'ready');
    expect((await stats(page))?.loops).toBe(9);
    await expect(page.locator('#controls')).toHaveCount(0);
    const box = await page.locator('#viewport').boundingBox();
    expect(box).toEqual({ x: 0, y: 0, width: 480, height: 360 });
    expect(pixelStats(await canvasShot(page)).foreground).toBeGreaterThan(0.2);

    const { error } = await loadSpec(page, { version: 1, yarns: [{ id: 'a', model: 'rope' }] });
    expect(error).toMatch(/yarns\[0\]\.model|yarns\.0\.model|model/);
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toBeVisible();
    expect((await stats(page))?.loops).toBe(9);
  });
});

test('rebuilds release the geometry they replace; textures are cached per appearance', async ({ page }) => {
  await openPage(page, 'embed.html');
  await waitForState(page, 'ready');
  const info = () => page.evaluate(() => window.yarnlab!.renderInfo());
  await loadSpec(page, { version: 1, wales: 4, courses: 4 });
  const first = await info();
  for (const wales of [5, 6, 7, 3]) {
    const { error } = await loadSpec(page, { version: 1, wales, courses: 4 });
    expect(error).toBeNull();
  }
  const later = await info();
  expect(later.geometries).toBe(first.geometries);
  expect(later.textures).toBe(first.textures);
  expect(later.frames).toBeGreaterThan(first.frames);
});
