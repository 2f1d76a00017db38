/**
 * The designer panel's structure controls (issue 4): the chart textarea and its preset select,
 * more yarns, the yarn layout (in turn / stripes / blocks), typed wales and courses, and the
 * replication select. Invalid text shows the parser's one sentence in #message, keeps the last
 * good fabric, and stays in its field. Small tube fabrics keep SwiftShader quick.
 */
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import type { WeftKnitSpec } from '../../src/fabric/spec-types';
import { diffImages } from './golden';
import { SMALL_TUBE, canvasShot, loadSpec, openPage, waitForState } from './page-helpers';

const SMALL = SMALL_TUBE;

async function openSmall(page: Page, spec: object = SMALL): Promise<void> {
  await openPage(page, `index.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
  await waitForState(page, 'ready');
}

const spec = (page: Page) => page.evaluate(() => window.yarnlab!.spec() as WeftKnitSpec | null);
const stats = (page: Page) => page.evaluate(() => window.yarnlab!.stats());

test.describe('chart', () => {
  test('the textarea shows the chart, a preset fills it, typed rows rebuild', async ({ page }) => {
    await openSmall(page);
    const chart = page.locator('#chart-rows');
    await expect(chart).toHaveValue('k');
    await expect(page.locator('#stitch')).toHaveValue('jersey');
    await expect(page.locator('#chart-legend')).toContainText('purl');
    const jersey = await canvasShot(page);

    await page.locator('#stitch').selectOption('rib-2x2');
    await expect(chart).toHaveValue('kkpp');
    await expect.poll(async () => (await spec(page))?.chart).toEqual({ preset: 'rib-2x2', rows: ['kkpp'] });
    await waitForState(page, 'ready');

    // a pasted block of rows (spaces are ignored); the select follows to "custom chart"
    await chart.fill('k p\nk p\n');
    await expect.poll(async () => (await spec(page))?.chart.rows).toEqual(['kp', 'kp']);
    await expect(page.locator('#stitch')).toHaveValue('custom');
    expect((await spec(page))?.chart.preset).toBeNull();
    await waitForState(page, 'ready');
    expect(diffImages(await canvasShot(page), jersey).fraction).toBeGreaterThan(0.002);
    await expect(chart).toHaveValue('k p\nk p\n'); // the user's text as typed

    // rows that spell a preset select it
    await chart.fill('kkpp');
    await expect.poll(async () => (await spec(page))?.chart).toEqual({ preset: 'rib-2x2', rows: ['kkpp'] });
    await expect(page.locator('#stitch')).toHaveValue('rib-2x2');
  });

  test('a bad symbol or ragged rows show one sentence, keep the fabric and the text', async ({ page }) => {
    await openSmall(page);
    const chart = page.locator('#chart-rows');
    await chart.fill('kp');
    await expect.poll(async () => (await spec(page))?.chart.rows).toEqual(['kp']);
    await waitForState(page, 'ready');
    const good = await stats(page);
    const before = await canvasShot(page);

    await chart.fill('kkpp\nkkxp');
    await waitForState(page, 'error');
    const message = page.locator('#message');
    await expect(message).toBeVisible();
    // in the designer's words (row and stitch, not chart.rows[1] and column), under the chart
    await expect(message).toContainText('Row 1 of the chart (line 2 as typed), stitch 3');
    await expect(message).toContainText('"x"');
    await expect(page.locator('.chart-editor + #message')).toBeVisible();
    expect(await message.textContent()).toMatch(/^[^\n]+[.!?]$/);
    expect(await stats(page)).toEqual(good);
    expect((await spec(page))?.chart.rows).toEqual(['kp']);
    expect(diffImages(await canvasShot(page), before).fraction).toBeLessThan(0.001);
    await expect(chart).toHaveValue('kkpp\nkkxp');

    // the last good spec coming back (as after a photo is analysed) leaves the draft alone
    const current = await spec(page);
    const { error } = await loadSpec(page, current);
    expect(error).toBeNull();
    await expect(chart).toHaveValue('kkpp\nkkxp');

    await chart.fill('kkp\nkkpp');
    await waitForState(page, 'error');
    await expect(message).toContainText('every row needs the same width');
    await expect(message).toContainText('Row 1 of the chart');
    expect(await stats(page)).toEqual(good);
    await expect(chart).toHaveValue('kkp\nkkpp');

    // a spec with another chart replaces the draft
    const { error: other } = await loadSpec(page, { ...SMALL, chart: { preset: 'seed' } });
    expect(other).toBeNull();
    await expect(chart).toHaveValue('pk\nkp');
    await expect(page.locator('#stitch')).toHaveValue('seed');
    await expect(message).toBeHidden();

    await chart.fill('kkpp');
    await expect.poll(async () => (await spec(page))?.chart.rows).toEqual(['kkpp']);
    await waitForState(page, 'ready');
    await expect(message).toBeHidden();
  });
});

test.describe('yarns', () => {
  test('a second yarn in stripes', async ({ page }) => {
    await openSmall(page);
    await expect(page.locator('#yarn-b-appearance')).toHaveCount(0);
    await page.locator('#add-yarn').click();
    await expect(page.locator('#yarn-b-appearance')).toBeVisible();
    await expect(page.locator('#yarn-b-model')).toHaveValue('tube');
    await expect.poll(async () => (await spec(page))?.yarns.map((y) => y.id)).toEqual(['a', 'b']);
    // with neither stripes nor blocks the courses take the yarns in turn
    expect((await spec(page))?.stripes).toBeUndefined();
    await page.locator('#yarn-b-color').fill('#3050c0');
    await expect.poll(async () => (await spec(page))?.yarns[1].color).toBe('#3050c0');

    await page.locator('#yarn-layout').selectOption('stripes');
    const stripes = page.locator('#stripes');
    await expect(stripes).toBeVisible();
    await expect(stripes).toHaveValue('a a b b');
    await expect.poll(async () => (await spec(page))?.stripes).toEqual(['a', 'a', 'b', 'b']);
    await stripes.fill('a a a b');
    await expect.poll(async () => (await spec(page))?.stripes).toEqual(['a', 'a', 'a', 'b']);
    await waitForState(page, 'ready');
    const good = await stats(page);

    await stripes.fill('a, c');
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toContainText('"c"');
    await expect(page.locator('#message')).toContainText('Stripe 2');
    expect(await stats(page)).toEqual(good);
    await expect(stripes).toHaveValue('a, c');

    await stripes.fill('a,b');
    await expect.poll(async () => (await spec(page))?.stripes).toEqual(['a', 'b']);
    await expect(page.locator('#message')).toBeHidden();

    // removing yarn b gives its courses to yarn a
    await page.locator('#yarn-b-remove').click();
    await expect(page.locator('#yarn-b-appearance')).toHaveCount(0);
    await expect(stripes).toHaveValue('a,a');
    await expect.poll(async () => (await spec(page))?.yarns.length).toBe(1);
    expect((await spec(page))?.stripes).toEqual(['a', 'a']);

    await page.locator('#yarn-layout').selectOption('in-turn');
    await expect(stripes).toBeHidden();
    await expect.poll(async () => (await spec(page))?.stripes).toBeUndefined();
  });

  test('colour blocks, and the panel holds up to four yarns', async ({ page }) => {
    await openSmall(page);
    const add = page.locator('#add-yarn');
    await add.click();
    await page.locator('#yarn-layout').selectOption('blocks');
    const blocks = page.locator('#blocks');
    await expect(blocks).toBeVisible();
    await expect(blocks).toHaveValue('aabb\naabb');
    await expect.poll(async () => (await spec(page))?.blocks).toEqual({ rows: ['aabb', 'aabb'], key: { a: 'a', b: 'b' } });
    await waitForState(page, 'ready');
    const before = await canvasShot(page);

    await blocks.fill('ab\nba');
    await expect.poll(async () => (await spec(page))?.blocks).toEqual({ rows: ['ab', 'ba'], key: { a: 'a', b: 'b' } });
    await waitForState(page, 'ready');
    expect(diffImages(await canvasShot(page), before).fraction).toBeGreaterThan(0.005);
    const good = await stats(page);

    await blocks.fill('ab\nbx');
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toContainText('column 2');
    await expect(page.locator('#message')).toContainText('"x"');
    expect(await stats(page)).toEqual(good);
    await expect(blocks).toHaveValue('ab\nbx');

    await blocks.fill('abc\nbca');
    await add.click();
    await expect.poll(async () => (await spec(page))?.blocks?.key).toEqual({ a: 'a', b: 'b', c: 'c' });
    await add.click();
    await expect.poll(async () => (await spec(page))?.yarns.map((y) => y.id)).toEqual(['a', 'b', 'c', 'd']);
    await expect(add).toBeDisabled();
    // distinct tints for the added yarns
    expect(new Set((await spec(page))?.yarns.slice(1).map((y) => y.color)).size).toBe(3);
  });

  test('a spec with stripes and named yarns is shown in letters', async ({ page }) => {
    const named = {
      ...SMALL,
      yarns: [
        { id: 'cream', model: 'tube', appearance: 'builtin:smooth' },
        { id: 'rust', model: 'ribbon', appearance: 'builtin:red', color: '#ffaa88' },
      ],
      stripes: ['cream', 'cream', 'rust'],
    };
    await openSmall(page, named);
    await expect(page.locator('#yarn-layout')).toHaveValue('stripes');
    await expect(page.locator('#stripes')).toHaveValue('a a b');
    await expect(page.locator('#yarn-b-model')).toHaveValue('ribbon');
    await expect(page.locator('#yarn-b-appearance')).toHaveValue('builtin:red');
    await expect(page.locator('#yarn-b-color')).toHaveValue('#ffaa88');
    // the next panel edit names the yarns by their letters, stripes included
    await page.locator('#lighting').selectOption('none');
    await expect.poll(async () => (await spec(page))?.stripes).toEqual(['a', 'a', 'b']);
    expect((await spec(page))?.yarns.map((y) => y.id)).toEqual(['a', 'b']);
  });
});

test.describe('a chart its fabric cuts', () => {
  // issue 12, item 4: cable-6 (10 wide) on 16 wales was refused
  test('cable-6 on 16 wales builds with its cut cross knitted plain, and a notice says so', async ({ page }) => {
    await openSmall(page, { ...SMALL, wales: 16, courses: 8 });
    await expect(page.locator('#chart-notice')).toBeHidden();
    await page.locator('#stitch').selectOption('cable-6');
    await expect.poll(async () => (await spec(page))?.chart.preset).toBe('cable-6');
    await waitForState(page, 'ready');
    await expect(page.locator('#message')).toBeHidden();
    expect((await stats(page))?.loops).toBe(16 * 8);
    await expect(page.locator('#chart-notice')).toHaveText(/^A cable cross at wale 13–16 \(chart row 4 from the bottom\) would run off the fabric's edge, so it is knitted plain; make wales a multiple of the chart width 10 to keep it\.$/);
    await page.locator('#wales-number').fill('20');
    await waitForState(page, 'ready');
    await expect(page.locator('#chart-notice')).toBeHidden();
  });
});

test.describe('size and replication', () => {
  test('wales and courses can be typed beyond the slider; replication has its select', async ({ page }) => {
    await openSmall(page);
    await expect(page.locator('#wales-number')).toHaveValue('8');
    await page.locator('#wales-number').fill('64');
    await expect.poll(async () => (await spec(page))?.wales).toBe(64);
    await expect(page.locator('#wales')).toHaveValue('50'); // the slider stops at its end
    await expect(page.locator('#wales-value')).toHaveText('64');
    await waitForState(page, 'ready');
    expect((await stats(page))?.loops).toBe(64 * 6);
    // the limit the field shows is the one the spec enforces (issue 12: it said 1000, the spec took 2000)
    await expect(page.locator('#wales-number')).toHaveAttribute('max', '2000');
    await expect(page.locator('#wales-number')).toHaveAttribute('aria-label', 'Wales (up to 2000)');
    await page.locator('#wales-number').fill('2001');
    await expect(page.locator('#message')).toContainText('2000');
    expect((await stats(page))?.loops).toBe(64 * 6);
    await page.locator('#wales-number').fill('64');
    await waitForState(page, 'ready');

    // the slider drives the number field
    await page.locator('#courses').fill('3');
    await expect(page.locator('#courses-number')).toHaveValue('3');
    await expect.poll(async () => (await spec(page))?.courses).toBe(3);
    await page.locator('#courses-number').fill('6');
    await expect.poll(async () => (await spec(page))?.courses).toBe(6);
    await expect(page.locator('#courses')).toHaveValue('6');

    const replicate = page.locator('#replicate');
    await expect(replicate.locator('option')).toHaveCount(3);
    await expect(replicate).toHaveValue('never');
    await replicate.selectOption('always');
    // 64 × 6 is too short for a tile between its border strips: one sentence, the fabric stays
    await expect(page.locator('#message')).toContainText('Replicate "always" cannot tile a 64 × 6 fabric');
    await expect(page.locator('.row:has(#replicate) + #message')).toBeVisible(); // under the control it is about
    expect((await stats(page))?.loops).toBe(64 * 6);
    await page.locator('#courses-number').fill('12');
    await expect.poll(async () => (await spec(page))?.replicate).toBe('always');
    await waitForState(page, 'ready');
    expect((await stats(page))?.replicated).toBe(true);
    expect((await stats(page))?.loops).toBe(64 * 12);
  });
});

test.describe('loop size', () => {
  // issue 12: a 2 mm core on the 4 mm default loop packed into scales
  test('follows the core diameter until a loop slider is moved', async ({ page }) => {
    await openSmall(page);
    const loop = async () => (await spec(page))?.loop;
    await expect.poll(loop).toEqual({ width: 4, height: 3.3, depth: 1 });
    await page.locator('#core-diameter').fill('2');
    await expect.poll(loop).toEqual({ width: 8, height: 6.6, depth: 2 });
    await expect(page.locator('#loop-width-value')).toHaveText('8 mm');
    await waitForState(page, 'ready');

    // the user's loop stays when the core changes again
    await page.locator('#loop-width').fill('6');
    await expect.poll(async () => (await loop())?.width).toBe(6);
    await page.locator('#core-diameter').fill('1.5');
    await expect.poll(async () => (await spec(page))?.yarns[0].coreDiameter).toBe(1.5);
    expect(await loop()).toEqual({ width: 6, height: 6.6, depth: 2 });
    await waitForState(page, 'ready');
  });

  test('a spec with a loop of its own keeps it when the core changes', async ({ page }) => {
    await openSmall(page, { ...SMALL, loop: { width: 5, height: 4, depth: 1.2 } });
    await page.locator('#core-diameter').fill('1.5');
    await expect.poll(async () => (await spec(page))?.yarns[0].coreDiameter).toBe(1.5);
    expect((await spec(page))?.loop).toEqual({ width: 5, height: 4, depth: 1.2 });
    await waitForState(page, 'ready');
  });
});

test.describe('edges and fuzz', () => {
  // issue 12 items 1 and 3: the Edges choice (weft knits only) and the Fuzz choice (every mode)
  test('Edges switches selvedges (one continuous yarn) and cut courses; Fuzz switches soft and cut-out', async ({ page }) => {
    await openSmall(page);
    const edges = page.locator('#edges');
    await expect(edges).toHaveValue('selvedge');
    expect((await stats(page))!.yarns).toBe(1);
    await edges.selectOption('cut');
    await expect.poll(async () => (await spec(page))?.edges).toBe('cut');
    await waitForState(page, 'ready');
    expect((await stats(page))!.yarns).toBe(SMALL.courses);
    await edges.selectOption('selvedge');
    await expect.poll(async () => (await stats(page))!.yarns).toBe(1);

    const fuzz = page.locator('#fuzz');
    await expect(fuzz).toHaveValue('soft');
    await fuzz.selectOption('cutout');
    await expect.poll(async () => (await spec(page))?.render.fuzz).toBe('cutout');

    // a warp knit has no Edges row
    await page.locator('#structure').selectOption('warp-knit');
    await waitForState(page, 'ready');
    await expect(edges).toBeHidden();
    await expect(fuzz).toBeVisible();
  });
});
