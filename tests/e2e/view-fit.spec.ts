/**
 * The view re-fits when the window is resized (issue 12, item 5: narrowing the window cropped the
 * fabric, the resize updated only the camera's aspect), in the designer and the embed, unless the
 * user has moved the camera: then their camera stays, and "Reset view" (the designer's panel
 * button; in the embed a button over the canvas that shows once the camera moved) or a double
 * click puts the fitted view back. "Fitted" is checked against a page opened at that size from the start.
 */
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { diffImages } from './golden';
import { SMALL_TUBE, canvasShot, openPage, waitForState } from './page-helpers';

const SMALL = { ...SMALL_TUBE, wales: 10 };
const url = (page: string) => `${page}?spec=${encodeURIComponent(JSON.stringify(SMALL))}`;
const frames = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

/** The canvas of `path` opened at width × height from the start. */
async function fittedAt(page: Page, path: string, width: number, height: number): Promise<Buffer> {
  await page.setViewportSize({ width, height });
  await openPage(page, url(path));
  await waitForState(page, 'ready');
  await frames(page);
  return canvasShot(page);
}

async function drag(page: Page): Promise<void> {
  const box = (await page.locator('#viewport').boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + 60, y + 20, { steps: 5 });
  await page.mouse.up();
}

for (const [path, wide, narrow, reset] of [['embed.html', [640, 360], [300, 360], '#view-reset'], ['index.html', [1280, 800], [800, 600], '#reset-view']] as const) {
  test(`${path}: a resize frames the fabric again, unless the user moved the camera`, async ({ page, browser }) => {
    const fresh = await browser.newPage();
    const expected = await fittedAt(fresh, path, narrow[0], narrow[1]);
    await fresh.close();

    await page.setViewportSize({ width: wide[0], height: wide[1] });
    await openPage(page, url(path));
    await waitForState(page, 'ready');
    await page.setViewportSize({ width: narrow[0], height: narrow[1] });
    await frames(page);
    expect(diffImages(await canvasShot(page), expected).fraction, 'resized = opened at that size').toBeLessThan(0.01);
    if (reset === '#view-reset') await expect(page.locator(reset)).toBeHidden();

    // the user's camera stays through a resize; Reset view frames the fabric again
    await drag(page);
    await expect(page.locator(reset)).toBeVisible();
    await page.setViewportSize({ width: wide[0], height: wide[1] });
    await page.setViewportSize({ width: narrow[0], height: narrow[1] });
    await frames(page);
    await page.locator(reset).click();
    if (reset === '#view-reset') await expect(page.locator(reset)).toBeHidden();
    await frames(page);
    expect(diffImages(await canvasShot(page), expected).fraction, 'reset = fitted').toBeLessThan(0.01);

    // (while moved, the resize kept the user's camera: not the fitted view)
    await drag(page);
    await frames(page);
    expect(diffImages(await canvasShot(page), expected).fraction, 'moved').toBeGreaterThan(0.02);
    await page.locator('#viewport').dblclick();
    if (reset === '#view-reset') await expect(page.locator(reset)).toBeHidden();
    await frames(page);
    expect(diffImages(await canvasShot(page), expected).fraction, 'double click = fitted').toBeLessThan(0.01);
  });
}

test('the VSM shadow map follows the fabric\'s scale on screen: a small canvas draws a small map, a zoom or a larger canvas a finer one', async ({ page }) => {
  const spec = { ...SMALL_TUBE, wales: 30, courses: 24, render: { view: 'front', lighting: 'vsm' } };
  const size = () => page.evaluate(() => window.yarnlab!.renderInfo().shadowMapSize);
  await page.setViewportSize({ width: 480, height: 360 });
  await openPage(page, `embed.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
  await waitForState(page, 'ready');
  // a 30 × 24 fabric over 360 pixels: about 3 pixels a mm, so 6 texels a mm of its ~120 mm, not 32
  const small = await size();
  expect(small).toBeGreaterThanOrEqual(512);
  expect(small).toBeLessThanOrEqual(1024);
  const box = (await page.locator('#viewport').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 8; i++) await page.mouse.wheel(0, -400);
  await expect.poll(size).toBeGreaterThan(small);
  await page.locator('#viewport').dblclick();
  await expect.poll(size).toBe(small);
  await page.setViewportSize({ width: 1280, height: 960 });
  await expect.poll(size).toBeGreaterThan(small);
  // lighting without VSM draws no map
  await page.evaluate((s) => window.yarnlab!.load(s), { ...spec, render: { view: 'front', lighting: 'directional' } });
  expect(await size()).toBe(0);
});
