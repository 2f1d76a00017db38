/**
 * Level of detail (issue 13 item 8): from the whole of a 1000 × 1000 replicated jersey (144 M
 * triangles of yarn) down to one loop, no frame's main pass draws more than 2 M triangles: far
 * away one textured plane stands in for the copies, up close only the copies in view are drawn.
 * Every view still shows fabric, not background.
 */
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { canvasShot, loadSpec, openPage, waitForState, QUIET_START } from './page-helpers';

const BACKGROUND = [0x1e, 0x22, 0x26];
const info = (page: Page) => page.evaluate(() => window.yarnlab!.renderInfo());

/** Share of the canvas's pixels that are not the background colour. */
function fabricShare(png: Buffer): number {
  const img = PNG.sync.read(png);
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) if (Math.abs(img.data[i] - BACKGROUND[0]) + Math.abs(img.data[i + 1] - BACKGROUND[1]) + Math.abs(img.data[i + 2] - BACKGROUND[2]) > 30) n++;
  return n / (img.width * img.height);
}

/** OrbitControls zooms by 0.95^(|deltaY| / 100) a wheel event: one event of this size zooms by `factor`. */
const wheelFor = (factor: number) => (100 * Math.log(factor)) / Math.log(1 / 0.95);

test('a 1000 × 1000 fabric from the whole to one loop: at most 2 M triangles a frame, fabric in every view', async ({ page }) => {
  test.setTimeout(240_000);
  await openPage(page, `embed.html${QUIET_START}`);
  await waitForState(page, 'ready');
  const { stats, error } = await loadSpec(page, { version: 1, kind: 'weft-knit', wales: 1000, courses: 1000, replicate: 'always', render: { background: '#1e2226' } });
  expect(error).toBeNull();
  expect(stats!.triangles).toBeGreaterThan(100_000_000);
  const seen: number[] = [];
  const look = async (label: string): Promise<number> => {
    const { triangles } = await info(page);
    seen.push(triangles);
    expect(triangles, label).toBeLessThanOrEqual(2_000_000);
    expect(fabricShare(await canvasShot(page)), label).toBeGreaterThan(0.3);
    return triangles;
  };
  const whole = await look('the whole fabric');
  const box = (await page.locator('#viewport').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (const [factor, label] of [[10, '×10'], [10, '×100: a few dozen loops'], [10, '×1000: one loop']] as const) {
    const frames = (await info(page)).frames;
    await page.mouse.wheel(0, -wheelFor(factor));
    await expect.poll(async () => (await info(page)).frames, { timeout: 120_000 }).toBeGreaterThan(frames);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await look(label);
  }
  // up close the yarn itself is drawn (many triangles, but only the copies in view), far away the stand-in
  expect(seen.at(-1)!).toBeGreaterThan(whole);
  expect(seen.at(-1)!).toBeLessThan(stats!.triangles / 100);
});

test('a loop-by-loop fabric over the budget: its whole drawn as one picture, a close view in pieces of yarn, at most 2 M triangles a frame', async ({ page }) => {
  test.setTimeout(240_000);
  await openPage(page, `embed.html${QUIET_START}`);
  await waitForState(page, 'ready');
  const { stats, error } = await loadSpec(page, { version: 1, kind: 'weft-knit', wales: 90, courses: 90, replicate: 'never', render: { background: '#1e2226', lighting: 'directional' } });
  expect(error).toBeNull();
  expect(2 * stats!.triangles).toBeGreaterThan(2_000_000); // core and fuzz pass: over the budget in full
  const whole = (await info(page)).triangles;
  expect(whole).toBeLessThanOrEqual(2_000_000);
  expect(fabricShare(await canvasShot(page))).toBeGreaterThan(0.3);
  const box = (await page.locator('#viewport').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const frames = (await info(page)).frames;
  await page.mouse.wheel(0, -wheelFor(9));
  await expect.poll(async () => (await info(page)).frames, { timeout: 120_000 }).toBeGreaterThan(frames);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const close = (await info(page)).triangles;
  // the yarn itself, but only the pieces in view
  expect(close).toBeGreaterThan(whole);
  expect(close).toBeLessThanOrEqual(2_000_000);
  expect(fabricShare(await canvasShot(page))).toBeGreaterThan(0.3);
});
