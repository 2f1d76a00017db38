/**
 * The designer's warp-knit mode (issue 9 item 11): the structure select switches the panel
 * between weft knit and warp knit, each keeping its own edits; a preset fills the guide bars; a
 * bad chain is the parser's one sentence naming the bar in #message while the fabric and the
 * typed text stay; a warp knit loaded by URL or the API fills the bar editor. Small tube
 * fabrics keep SwiftShader quick.
 */
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import type { FabricSpec, WarpKnitSpec, WeftKnitSpec } from '../../src/fabric/spec-types';
import { loadSpec, openPage, waitForState } from './page-helpers';

const COMMON = {
  version: 1,
  wales: 8,
  courses: 6,
  mesh: { samplesPerLoop: 12, radialSegments: 6 },
  replicate: 'never',
  render: { view: 'front', lighting: 'ambient' },
};
const WEFT = { ...COMMON, yarns: [{ id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' }] };
const WARP = {
  ...COMMON,
  kind: 'warp-knit',
  yarns: [
    { id: 'ground', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' },
    { id: 'accent', model: 'tube', coreDiameter: 1, appearance: 'builtin:red' },
  ],
  bars: [
    { name: 'front', chain: '1-0/1-2//', threading: '1 in 1 out', yarn: 'ground' },
    { name: 'back', chain: '0-1/2-1//', threading: '.|', yarn: 'accent', twist: 2 },
  ],
};

async function open(page: Page, spec: object): Promise<void> {
  await openPage(page, `index.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
  await waitForState(page, 'ready');
}

const spec = (page: Page) => page.evaluate(() => window.yarnlab!.spec() as FabricSpec | null);
const stats = (page: Page) => page.evaluate(() => window.yarnlab!.stats());

test('warp-knit mode: a preset, a bad chain kept with its message, and the weft edits kept', async ({ page }) => {
  await open(page, WEFT);
  const structure = page.locator('#structure');
  await expect(structure).toHaveValue('weft-knit');
  await expect(page.locator('#bar-list')).toBeHidden();

  // weft edits to come back to
  await page.locator('#chart-rows').fill('kp');
  await page.locator('#wales-number').fill('10');
  await expect.poll(async () => ((await spec(page)) as WeftKnitSpec | null)?.chart.rows).toEqual(['kp']);
  await expect.poll(async () => (await spec(page))?.wales).toBe(10);

  await structure.selectOption('warp-knit');
  await expect(page.locator('#chart-rows')).toBeHidden();
  await expect(page.locator('#loop-depth')).toBeHidden();
  await expect(page.locator('#yarn-layout')).toBeHidden();
  await expect(page.locator('#bar-1-chain')).toBeVisible();
  await expect(page.locator('#wales-number')).toHaveValue('10'); // a first warp knit takes the size
  await expect.poll(async () => (await spec(page))?.kind).toBe('warp-knit');

  const preset = page.locator('#warp-preset');
  await preset.selectOption('locknit');
  await expect(page.locator('#bar-1-chain')).toHaveValue('2-3/1-0//');
  await expect(page.locator('#warp-preset-note')).toContainText('locknit');
  await expect.poll(async () => ((await spec(page)) as WarpKnitSpec | null)?.bars[0].chain).toBe('2-3/1-0//');

  await preset.selectOption('tricot');
  await expect(page.locator('#bar-1-chain')).toHaveValue('1-0/1-2//');
  await expect(page.locator('#bar-2-chain')).toHaveValue('1-2/1-0//');
  await expect(page.locator('#bar-1-threading')).toHaveValue('full');
  await expect(page.locator('#bar-2-name')).toHaveValue('GB2');
  await expect(page.locator('#warp-preset-note')).toContainText('two-bar tricot');
  await expect(page.locator('#warp-preset-note')).toContainText('textbook');
  await expect.poll(async () => ((await spec(page)) as WarpKnitSpec | null)?.bars.map((b) => b.chain)).toEqual(['1-0/1-2//', '1-2/1-0//']);
  await waitForState(page, 'ready');
  const good = await stats(page);
  // two full-set stitching bars: a loop per needle, course and bar
  expect(good).toMatchObject({ kind: 'warp-knit', loops: 10 * 6 * 2 });

  // a bad chain: one sentence naming the bar; the text and the fabric stay
  const chain = page.locator('#bar-1-chain');
  await chain.fill('1-0/1-x//');
  await waitForState(page, 'error');
  const message = page.locator('#message');
  await expect(message).toBeVisible();
  // in the designer's words (the page API keeps "bars[0].chain"), under the Guide bars section
  await expect(message).toContainText("Guide bar 1's chain (GB1)");
  expect(await message.textContent()).toMatch(/^[^\n]+[.!?]$/);
  await expect(chain).toHaveValue('1-0/1-x//');
  expect(await stats(page)).toEqual(good);
  expect(((await spec(page)) as WarpKnitSpec).bars[0].chain).toBe('1-0/1-2//');
  await expect(preset).toHaveValue('custom');

  // back to the weft knit: its edits are there and rebuilt
  await structure.selectOption('weft-knit');
  await expect.poll(async () => (await stats(page))?.kind).toBe('weft-knit');
  await waitForState(page, 'ready');
  expect((await stats(page))?.loops).toBe(10 * 6);
  await expect(page.locator('#chart-rows')).toHaveValue('kp');
  await expect(page.locator('#wales-number')).toHaveValue('10');
  await expect(page.locator('#bar-1-chain')).toBeHidden();
  await expect(message).toBeHidden();

  // and to the warp knit again: the chain as typed, its error again, then fixed
  await structure.selectOption('warp-knit');
  await waitForState(page, 'error');
  await expect(chain).toHaveValue('1-0/1-x//');
  await expect(message).toContainText("Guide bar 1's chain (GB1)");
  await chain.fill('1-0/1-2//');
  await expect.poll(async () => (await stats(page))?.kind).toBe('warp-knit');
  await waitForState(page, 'ready');
  expect(await stats(page)).toMatchObject({ kind: 'warp-knit', loops: 10 * 6 * 2 });
  await expect(preset).toHaveValue('tricot');

  // the spacer field shows only for two beds
  const spacer = page.locator('#spacer');
  await expect(spacer).toBeHidden();
  await page.locator('#beds').selectOption('2');
  await expect(spacer).toBeVisible();
  await page.locator('#beds').selectOption('1');
  await expect(spacer).toBeHidden();
});

test('a warp knit by URL fills the bar editor; an edit keeps its yarns and bars', async ({ page }) => {
  await open(page, WARP);
  await expect(page.locator('#structure')).toHaveValue('warp-knit');
  await expect(page.locator('#bar-1-name')).toHaveValue('front');
  await expect(page.locator('#bar-1-threading')).toHaveValue('1 in 1 out');
  await expect(page.locator('#bar-2-chain')).toHaveValue('0-1/2-1//');
  await expect(page.locator('#bar-2-threading')).toHaveValue('.|');
  await expect(page.locator('#bar-2-yarn')).toHaveValue('b');
  await expect(page.locator('#bar-2-twist')).toHaveValue('2');
  await expect(page.locator('#yarn-b-appearance')).toHaveValue('builtin:red');
  await expect(page.locator('#warp-preset')).toHaveValue('net-1x1');
  await expect(page.locator('#bar-3-chain')).toHaveCount(0);

  await page.locator('#bar-2-twist').fill('1');
  await expect.poll(async () => ((await spec(page)) as WarpKnitSpec | null)?.bars[1].twist).toBe(1);
  const edited = (await spec(page)) as WarpKnitSpec;
  expect(edited.bars.map((b) => [b.name, b.yarn])).toEqual([['front', 'a'], ['back', 'b']]);
  expect(edited.yarns.map((y) => y.appearance)).toEqual(['builtin:smooth', 'builtin:red']);

  // a third bar, then removed again
  await page.locator('#add-bar').click();
  await expect(page.locator('#bar-3-name')).toHaveValue('GB3');
  await expect.poll(async () => ((await spec(page)) as WarpKnitSpec | null)?.bars.length).toBe(3);
  await page.locator('#bar-1-remove').click();
  await expect(page.locator('#bar-1-name')).toHaveValue('back');
  await expect.poll(async () => ((await spec(page)) as WarpKnitSpec | null)?.bars.map((b) => b.name)).toEqual(['back', 'GB3']);

  // a weft knit by the API switches the panel; the structure select brings the warp bars back
  const { error } = await loadSpec(page, WEFT);
  expect(error).toBeNull();
  await expect(page.locator('#structure')).toHaveValue('weft-knit');
  await expect(page.locator('#bar-list')).toBeHidden();
  await page.locator('#structure').selectOption('warp-knit');
  await expect.poll(async () => ((await spec(page)) as WarpKnitSpec | null)?.bars?.map((b) => b.name)).toEqual(['back', 'GB3']);
  await expect(page.locator('#yarn-b-appearance')).toHaveValue('builtin:red');
});
