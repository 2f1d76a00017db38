/**
 * Yarn photos in the browser (issue 3): a shipped sample picked in the yarn list, a spec naming
 * a sample, loadPhoto with generated photos (EXIF orientation honoured), bad input (one
 * sentence, the fabric and its yarn stay), cancellation by a newer photo, and a main thread
 * free of long tasks while a 12 MP photo is analysed in the worker.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { diffImages } from './golden';
import { canvasShot, currentSpec, loadSpec, openPage, waitForState } from './page-helpers';
import { blankPng, drawnYarnPng, hugeHeaderPng, pngToJpeg, withExifOrientation } from './photo-fixtures';

interface Report {
  photoWidth: number;
  photoHeight: number;
  threshold: number;
  autoThreshold: number;
  angleDeg: number;
  coreRatio: number;
  coreDiameterPx: number;
  coreDiameterMm: number | null;
  meanColor: [number, number, number];
  quality: { verdict: 'good' | 'usable' | 'poor'; reasons: string[] };
}

interface PhotoInfo {
  appearance: string;
  name: string;
  options: { threshold?: number };
  report: Report;
  timings: { postedAt: number; resultAt: number; framesAtPost: number; framesAtResult: number };
}

type Outcome = { report: Report | null; error: string | null };

/** window.yarnlab.loadPhoto(bytes, name): the report, or the rejection's message. */
async function loadPhoto(page: Page, bytes: Buffer, name: string, options: Record<string, unknown> = {}): Promise<Outcome> {
  return page.evaluate(
    async ({ b64, name, options }) => {
      const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      try {
        return { report: (await window.yarnlab!.loadPhoto(bytes, name, options)) as unknown as Report, error: null };
      } catch (e) {
        return { report: null, error: e instanceof Error ? e.message : String(e) };
      }
    },
    { b64: bytes.toString('base64'), name, options },
  );
}

const photoInfo = (page: Page) => page.evaluate(() => window.yarnlab!.photo() as unknown as PhotoInfo | null);
const firstYarn = async (page: Page) => ((await currentSpec(page)).yarns as Array<Record<string, unknown>>)[0];
const ONE_SENTENCE = /^[^\n]+[.!?]$/;

test.describe('yarn photos in the designer', () => {
  test.use({ viewport: { width: 900, height: 560 } });

  test('a sample from the yarn list re-renders the fabric; the panel shows maps, core diameter and a live threshold', async ({ page }) => {
    test.setTimeout(150_000);
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    await expect(page.locator('#photo-panel')).toBeHidden();
    const before = await canvasShot(page);
    const core = (await firstYarn(page)).coreDiameter as number;

    await expect(page.locator('#appearance option[value="sample:mohair"]')).toHaveCount(1);
    await page.locator('#appearance').selectOption('sample:mohair');
    await expect.poll(async () => (await firstYarn(page)).appearance, { timeout: 60_000 }).toBe('sample:mohair');
    await waitForState(page, 'ready');
    expect(diffImages(await canvasShot(page), before).fraction).toBeGreaterThan(0.05);

    // Fig. 3: same core diameter, the photo's fuzz width (fuzz = D·(1/k − 1)/2)
    const info = (await photoInfo(page))!;
    const yarn = await firstYarn(page);
    expect(yarn.coreDiameter).toBe(core);
    expect(yarn.fuzzWidth as number).toBeCloseTo((core * (1 / info.report.coreRatio - 1)) / 2, 1);
    await expect(page.locator('#fuzz-width')).toHaveValue(String(yarn.fuzzWidth));

    const panel = page.locator('#photo-panel');
    await expect(panel).toBeVisible();
    await expect(panel.locator('#photo-maps canvas')).toHaveCount(7);
    for (const id of ['#photo-binarized', '#photo-tile', '#photo-source']) {
      expect(await panel.locator(id).evaluate((c: HTMLCanvasElement) => c.width * c.height)).toBeGreaterThan(0);
    }
    await expect(panel.locator('#photo-core')).toHaveText(/^\d+(\.\d)? px$/);
    // how far to trust it: the verdict, and each reason as the page API reports them
    await expect(panel.locator('#photo-quality')).toHaveClass(`quality-${info.report.quality.verdict}`);
    await expect(panel.locator('#photo-quality-reasons li')).toHaveText(info.report.quality.reasons);
    await expect(panel.locator('#photo-threshold')).toHaveValue(String(info.report.autoThreshold));

    // live preview: a new threshold re-analyses the same photo into a new appearance
    const t = info.report.autoThreshold + 20;
    await panel.locator('#photo-threshold').fill(String(t));
    await expect.poll(async () => (await photoInfo(page))?.report.threshold, { timeout: 60_000 }).toBe(t);
    await waitForState(page, 'ready');
    expect((await firstYarn(page)).appearance).toMatch(/^photo:/);
    await expect(panel.locator('#photo-threshold-value')).toHaveText(String(t));
    // and "auto" goes back to the sample
    await panel.locator('#photo-threshold-auto').click();
    await expect.poll(async () => (await firstYarn(page)).appearance, { timeout: 60_000 }).toBe('sample:mohair');
  });

  test('a dropped photo is used; bad input shows one sentence and keeps the fabric and its yarn', async ({ page }) => {
    await openPage(page, 'index.html');
    await waitForState(page, 'ready');
    // drop a photo on the canvas area
    const dataTransfer = await page.evaluateHandle((b64) => {
      const dt = new DataTransfer();
      dt.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], 'drawn.png', { type: 'image/png' }));
      return dt;
    }, drawnYarnPng().toString('base64'));
    await page.dispatchEvent('#stage', 'drop', { dataTransfer });
    await expect.poll(async () => (await firstYarn(page)).appearance, { timeout: 60_000 }).toMatch(/^photo:/);
    await waitForState(page, 'ready');
    await expect(page.locator('#photo-name')).toHaveText('Photo: drawn.png');
    const yarn = await firstYarn(page);
    const before = await canvasShot(page);

    // the file input
    await page.locator('#photo-input').setInputFiles({ name: 'notes.txt', mimeType: 'text/plain', buffer: Buffer.from('not a photo\n') });
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toHaveText(/^notes\.txt is not a PNG, JPEG or WebP image[^\n]*\.$/);
    await expect(page.locator('.row.photo-open + #message')).toBeVisible(); // under the photo row (issue 12)

    const jpeg = readFileSync('public/samples/cotton.jpg');
    const cases: Array<[string, Buffer, RegExp]> = [
      ['empty.png', Buffer.alloc(0), /empty\.png.*empty/],
      ['half.jpg', jpeg.subarray(0, Math.floor(jpeg.length * 0.4)), /half\.jpg.*(truncated|corrupt)/],
      ['bomb.png', hugeHeaderPng(), /bomb\.png.*100000×100000.*limit/],
      ['blank.png', blankPng(), /blank\.png/],
    ];
    for (const [name, bytes, expected] of cases) {
      const { error } = await loadPhoto(page, bytes, name);
      expect(error, name).toMatch(expected);
      expect(error, name).toMatch(ONE_SENTENCE);
      await waitForState(page, 'error');
      await expect(page.locator('#message')).toHaveText(error!);
      await expect(page.locator('#message')).toHaveAttribute('role', 'alert');
      expect(await firstYarn(page), name).toEqual(yarn);
    }
    expect(diffImages(await canvasShot(page), before).fraction).toBeLessThan(0.001);
  });
});

test('a spec naming a sample is built once the sample is analysed; an unknown photo id is refused', async ({ page }) => {
  const spec = { version: 1, wales: 4, courses: 3, yarns: [{ id: 'a', model: 'grooved-ribbon', coreDiameter: 1, appearance: 'sample:boucle' }] };
  await openPage(page, `embed.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
  await waitForState(page, 'ready');
  const yarn = await firstYarn(page);
  expect(yarn.appearance).toBe('sample:boucle');
  expect(yarn.fuzzWidth as number).toBeGreaterThan(0);

  const { error } = await loadSpec(page, { ...spec, yarns: [{ id: 'a', appearance: 'photo:0badf00d' }] });
  expect(error).toMatch(/yarns\[0\]\.appearance.*photo:0badf00d.*not loaded/);
  await waitForState(page, 'error');
  expect((await firstYarn(page)).appearance).toBe('sample:boucle');
});

test('loadPhoto: a drawn PNG, a JPEG whose EXIF says "turn 90°", and a newer photo cancelling an older one', async ({ page }) => {
  await openPage(page, 'embed.html');
  await waitForState(page, 'ready');
  const png = drawnYarnPng();
  const { report, error } = await loadPhoto(page, png, 'drawn.png');
  expect(error).toBeNull();
  expect(report!.photoWidth).toBe(640);
  expect(report!.angleDeg).toBeCloseTo(8, 0);
  expect(report!.coreDiameterPx).toBeGreaterThan(36);
  expect(report!.coreDiameterPx).toBeLessThan(44);
  expect((await firstYarn(page)).appearance).toMatch(/^photo:[0-9a-f]+$/);

  // EXIF orientation 6: the stored 640×400 image is shown turned 90° clockwise
  const rotated = await loadPhoto(page, withExifOrientation(pngToJpeg(png), 6), 'rotated.jpg', { pxPerMm: 40 });
  expect(rotated.error).toBeNull();
  expect([rotated.report!.photoWidth, rotated.report!.photoHeight]).toEqual([400, 640]);
  expect(Math.abs(rotated.report!.angleDeg)).toBeGreaterThan(80);
  expect(rotated.report!.coreDiameterMm!).toBeCloseTo(1, 0);
  expect((await firstYarn(page)).coreDiameter as number).toBeCloseTo(rotated.report!.coreDiameterMm!, 2);

  // two photos in a row: the first is cancelled, the second is the result
  const red = drawnYarnPng({ color: [170, 30, 30], seed: 9, angleDeg: -12 });
  const both = await page.evaluate(
    async ({ a, b }) => {
      const bytes = (s: string) => Uint8Array.from(atob(s), (c) => c.charCodeAt(0));
      const settle = (p: Promise<unknown>) => p.then((r) => ({ ok: true, value: r }), (e: Error) => ({ ok: false, value: e.message }));
      const first = settle(window.yarnlab!.loadPhoto(bytes(a), 'green.png'));
      const second = settle(window.yarnlab!.loadPhoto(bytes(b), 'red.png'));
      return { first: await first, second: await second, photo: window.yarnlab!.photo() };
    },
    { a: drawnYarnPng({ seed: 3 }).toString('base64'), b: red.toString('base64') },
  );
  expect(both.first).toEqual({ ok: false, value: 'The photo analysis was cancelled.' });
  expect(both.second.ok).toBe(true);
  expect(both.photo?.name).toBe('red.png');
  const colour = both.photo!.report.meanColor;
  expect(colour[0]).toBeGreaterThan(2 * colour[1]);
  await waitForState(page, 'ready');
});

test('the main thread keeps running tasks while a 12 MP photo is decoded and analysed in the worker', async ({ page }) => {
  test.setTimeout(180_000);
  await openPage(page, 'embed.html');
  await waitForState(page, 'ready');
  const result = await page.evaluate(async () => {
    // a 4000×3000 photo of a striped yarn, drawn and encoded before the measurement starts
    const w = 4000;
    const h = 3000;
    const canvas = new OffscreenCanvas(w, h);
    const ctx = canvas.getContext('2d')!;
    ctx.fillStyle = '#e4e0d8';
    ctx.fillRect(0, 0, w, h);
    ctx.translate(w / 2, h / 2);
    ctx.rotate((-10 * Math.PI) / 180);
    const core = 180;
    for (let x = -w; x < w; x += 60) {
      ctx.fillStyle = '#7a2f3f';
      ctx.beginPath();
      ctx.moveTo(x, -core / 2);
      ctx.lineTo(x + 40, -core / 2);
      ctx.lineTo(x + 80, core / 2);
      ctx.lineTo(x + 40, core / 2);
      ctx.fill();
      ctx.fillStyle = '#5a1f2c';
      ctx.beginPath();
      ctx.moveTo(x + 40, -core / 2);
      ctx.lineTo(x + 60, -core / 2);
      ctx.lineTo(x + 100, core / 2);
      ctx.lineTo(x + 80, core / 2);
      ctx.fill();
    }
    const blob = await canvas.convertToBlob({ type: 'image/jpeg', quality: 0.9 });

    // A task loop on the main thread: each turn posts the next one through a MessageChannel.
    // If the decode or the analysis ran on the main thread, no turn could run while it did.
    const turns: number[] = [];
    const channel = new MessageChannel();
    let running = true;
    channel.port1.onmessage = () => {
      turns.push(performance.now());
      if (running) channel.port2.postMessage(0);
    };
    channel.port2.postMessage(0);
    const report = await window.yarnlab!.loadPhoto(blob, 'big.jpg');
    running = false;
    const t = window.yarnlab!.photo()!.timings;
    // turns of the loop that ran while the photo was being processed (before its result reached the page)
    return { report, timings: t, turnsDuring: turns.filter((at) => at > t.postedAt && at < t.resultAt).length };
  });
  expect(result.report.photoWidth).toBe(4000);
  expect(result.report.photoHeight).toBe(3000);
  // render-on-demand: no frame was drawn while the worker ran
  expect(result.timings.framesAtResult).toBe(result.timings.framesAtPost);
  // the main thread kept running tasks all through the 12 MP decode and analysis (a count,
  // not a duration: how long tasks take is measured by `npm run bench`, not asserted here)
  expect(result.turnsDuring).toBeGreaterThan(50);
});
