/**
 * The designer's woven mode (issue 10): the structure select gains "woven" and keeps each mode's
 * edits; the weave picker (built-ins and a typed matrix whose errors name the row and column),
 * ends and picks, yarn orders, sett and selvedge; a WIF draft opened with the file input or
 * dropped anywhere (warnings listed, a WifError's section and line in #message with nothing
 * lost); a pattern image chosen or dropped (a weave per colour region; too many colours is one
 * sentence and the cloth stays); and a woven spec's round trip through the URL. Small tube
 * fabrics keep SwiftShader quick.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import type { FabricSpec, WeftKnitSpec, WovenSpec } from '../../src/fabric/spec-types';
import { diffImages } from './golden';
import { canvasShot, openPage, waitForState } from './page-helpers';

const COMMON = {
  version: 1,
  mesh: { samplesPerLoop: 12, radialSegments: 6 },
  replicate: 'never',
  render: { view: 'front', lighting: 'ambient' },
};
const WEFT = { ...COMMON, wales: 8, courses: 6, yarns: [{ id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' }] };
const WOVEN = {
  ...COMMON,
  kind: 'woven',
  ends: 10,
  picks: 8,
  yarns: [
    { id: 'a', model: 'tube', coreDiameter: 0.6, appearance: 'builtin:cotton' },
    { id: 'b', model: 'tube', coreDiameter: 0.6, appearance: 'builtin:red' },
  ],
};

const WIF_8452 = readFileSync('tests/fixtures/wif/8452.wif');
const WIF_WARNINGS = readFileSync('tests/fixtures/wif/liftplan with defaults.wif');
/** Shafts is not a number: the reader names [WEAVING] and the line. */
const BAD_WIF = Buffer.from('[WEAVING]\nShafts=x\n[WARP]\nThreads=4\n[WEFT]\nThreads=4\n');

/** Loads the page again from its address (query or fragment), as a shared link would. */
async function reload(page: Page): Promise<void> {
  await page.reload();
  await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading' && window.yarnlab !== undefined, null, { timeout: 60_000 });
  await waitForState(page, 'ready');
}

async function open(page: Page, spec: object): Promise<void> {
  await openPage(page, `index.html?spec=${encodeURIComponent(JSON.stringify(spec))}`);
  await waitForState(page, 'ready');
}

const spec = (page: Page) => page.evaluate(() => window.yarnlab!.spec() as FabricSpec | null);
const woven = async (page: Page) => (await spec(page)) as WovenSpec;
const stats = (page: Page) => page.evaluate(() => window.yarnlab!.stats());

/** A PNG of `w` × `h` pixels coloured by `color(x, y)`. */
function png(w: number, h: number, color: (x: number, y: number) => [number, number, number]): Buffer {
  const img = new PNG({ width: w, height: h });
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = 4 * (y * w + x);
      [img.data[i], img.data[i + 1], img.data[i + 2]] = color(x, y);
      img.data[i + 3] = 255;
    }
  }
  return PNG.sync.write(img);
}

/** Three regions: a blue band on the left (a), a yellow ground (b), a red block (c). */
const PATTERN = png(12, 8, (x, y) => (x < 4 ? [40, 80, 200] : x >= 6 && x < 10 && y >= 2 && y < 6 ? [200, 40, 40] : [230, 200, 90]));
/** 40 blocks of 4 × 4 pixels, each its own colour (channels of 40, 110, 180, 250: no two within the merging distance). */
const LEVELS = [40, 110, 180, 250];
const FORTY = png(32, 20, (x, y) => {
  const k = Math.floor(y / 4) * 8 + Math.floor(x / 4);
  return [LEVELS[k % 4], LEVELS[Math.floor(k / 4) % 4], LEVELS[Math.floor(k / 16)]];
});

/** Drops `bytes` as a file named `name` on `selector` (at x, from the element's left edge, when given). */
async function dropFile(page: Page, selector: string, name: string, type: string, bytes: Buffer, atX?: number): Promise<void> {
  const dataTransfer = await page.evaluateHandle(
    ([b64, n, t]) => {
      const dt = new DataTransfer();
      dt.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], n, { type: t }));
      return dt;
    },
    [bytes.toString('base64'), name, type] as const,
  );
  const box = await page.locator(selector).boundingBox();
  const clientX = atX === undefined || !box ? 0 : box.x + atX * box.width;
  await page.dispatchEvent(selector, 'drop', { dataTransfer, clientX, clientY: box ? box.y + box.height / 2 : 0 });
}

test('woven mode: weaves, size, threads, WIF drafts (warnings, a bad one kept out) and the other modes kept', async ({ page }) => {
  await open(page, WEFT);
  await page.locator('#chart-rows').fill('kp'); // a weft edit to come back to
  await expect.poll(async () => ((await spec(page)) as WeftKnitSpec | null)?.chart.rows).toEqual(['kp']);
  await waitForState(page, 'ready');

  const structure = page.locator('#structure');
  await structure.selectOption('woven');
  await expect.poll(async () => (await stats(page))?.kind).toBe('woven');
  await waitForState(page, 'ready');
  await expect(page.locator('#chart-rows')).toBeHidden();
  await expect(page.locator('#bar-list')).toBeHidden();
  await expect(page.locator('#loop-depth')).toBeHidden();
  await expect(page.locator('#yarn-layout')).toBeHidden();
  await expect(page.locator('label[for="wales"]')).toHaveText('Ends');
  await expect(page.locator('label[for="courses"]')).toHaveText('Picks');
  await expect(page.locator('#wales-number')).toHaveValue('8'); // a first woven cloth takes the size
  expect((await woven(page)).weave.preset).toBe('plain');

  // a built-in weave fills the matrix
  await page.locator('#weave').selectOption('twill 2/2');
  await expect(page.locator('#weave-rows')).toHaveValue('++--\n+--+\n--++\n-++-');
  await expect.poll(async () => (await woven(page)).weave).toEqual({ preset: 'twill 2/2', rows: ['++--', '+--+', '--++', '-++-'] });
  await waitForState(page, 'ready');
  expect(await stats(page)).toMatchObject({ kind: 'woven', loops: 8 * 6, period: { wales: 4, courses: 4 } });

  // ends and picks
  await page.locator('#wales-number').fill('16');
  await expect.poll(async () => (await woven(page)).ends).toBe(16);
  await waitForState(page, 'ready');
  expect(await stats(page)).toMatchObject({ kind: 'woven', loops: 16 * 6 });
  const good = await stats(page);

  // a typed matrix: a bad cell is named by row and column, the text and the cloth stay
  const rows = page.locator('#weave-rows');
  await rows.fill('+-\n+x');
  await waitForState(page, 'error');
  const message = page.locator('#message');
  await expect(message).toContainText('row 2, column 2');
  expect(await message.textContent()).toMatch(/^[^\n]+[.!?]$/);
  expect(await stats(page)).toEqual(good);
  await expect(rows).toHaveValue('+-\n+x');
  await expect(page.locator('#weave')).toHaveValue('custom');
  await rows.fill('+-\n-+');
  await expect.poll(async () => (await woven(page)).weave.rows).toEqual(['+-', '-+']);
  await waitForState(page, 'ready');
  await expect(message).toBeHidden();
  await expect(page.locator('#weave')).toHaveValue('plain'); // the rows spell plain weave

  // threads: a second yarn, a warp order, a sett (and back to automatic), the selvedge
  await page.locator('#add-yarn').click();
  await page.locator('#warp-yarns').fill('2a 2b');
  await expect.poll(async () => (await woven(page)).warp.yarns).toEqual(['a', 'a', 'b', 'b']);
  const autoSpacing = (await woven(page)).warp.spacing;
  await page.locator('#warp-sett').fill('0.01'); // a spacing of 1 m: said as a sett, the cloth stays
  await waitForState(page, 'error');
  await expect(message).toContainText('Warp sett must be 0.05–200 ends per cm');
  expect((await woven(page)).warp.spacing).toBe(autoSpacing);
  await page.locator('#warp-sett').fill('20'); // 0.5 mm: closer than round 0.6 mm yarns lie woven
  await waitForState(page, 'error');
  await expect(message).toContainText('closer than these yarns lie woven');
  expect((await woven(page)).warp.spacing).toBe(autoSpacing);
  await page.locator('#warp-sett').fill('2.5');
  await expect.poll(async () => (await woven(page)).warp.spacing).toBe(4);
  await expect(message).toBeHidden();
  await expect(page.locator('#warp-sett-note')).toContainText('4 mm');
  await page.locator('#warp-sett-auto').click();
  await expect.poll(async () => (await woven(page)).warp.spacing).toBe(autoSpacing);
  await expect(page.locator('#warp-sett-auto')).toBeHidden();
  await page.locator('#weft-yarns').fill('a b');
  await expect.poll(async () => (await woven(page)).weft).toMatchObject({ yarns: ['a', 'b'], selvedge: 'cut' }); // several wefts: cut
  await page.locator('#selvedge').selectOption('turn');
  await expect.poll(async () => (await woven(page)).weft.selvedge).toBe('turn');
  await waitForState(page, 'ready');

  // a WIF draft through the file input
  await page.locator('#wif-input').setInputFiles({ name: '8452.wif', mimeType: 'text/plain', buffer: WIF_8452 });
  await expect.poll(async () => (await woven(page)).ends, { timeout: 60_000 }).toBe(84);
  await waitForState(page, 'ready');
  expect((await woven(page)).picks).toBe(100);
  expect(await stats(page)).toMatchObject({ kind: 'woven', loops: 84 * 100 });
  await expect(page.locator('#wales-number')).toHaveValue('84');
  await expect(page.locator('#courses-number')).toHaveValue('100');
  await expect(page.locator('#draft-note')).toContainText('8452.wif');
  await expect(page.locator('#weave')).toHaveValue('custom');
  const draft = await stats(page);
  const draftSpec = await woven(page);

  // a bad WIF: the section and line in one sentence; the draft on screen and the panel stay
  await page.locator('#wif-input').setInputFiles({ name: 'bad.wif', mimeType: 'text/plain', buffer: BAD_WIF });
  await waitForState(page, 'error');
  await expect(message).toContainText('bad.wif');
  await expect(message).toContainText('[WEAVING] line 2');
  expect(await message.textContent()).toMatch(/^[^\n]+[.!?]$/);
  expect(await stats(page)).toEqual(draft);
  expect(await woven(page)).toEqual(draftSpec);
  await expect(page.locator('#wales-number')).toHaveValue('84');
  await expect(page.locator('#draft-note')).toContainText('8452.wif');

  // the page API says the same, and a draft without a needed section is named too
  const api = await page.evaluate((text) => window.yarnlab!.loadWif(text, 'short.wif').then(() => 'loaded', (e: Error) => e.message), '[WEAVING]\nShafts=2\n');
  expect(api).toBe('short.wif: the WIF file has no [WARP] section, which a draft needs.');
  await expect(message).toHaveText(api);
  expect(await stats(page)).toEqual(draft);

  // a WIF with forgiven problems, dropped on the panel (not a drop zone): it opens, its warnings listed
  await dropFile(page, '#panel h1', 'liftplan with defaults.wif', '', WIF_WARNINGS);
  await expect.poll(async () => (await woven(page)).ends, { timeout: 60_000 }).toBe(4);
  await waitForState(page, 'ready');
  await expect(message).toBeHidden();
  await expect(page.locator('#draft-warnings')).toBeVisible();
  await expect(page.locator('#draft-warnings li')).toHaveCount(5);
  await expect(page.locator('#draft-note')).toContainText('liftplan with defaults.wif');

  // the weft knit kept its chart; and back to the woven draft
  await structure.selectOption('weft-knit');
  await expect.poll(async () => (await stats(page))?.kind).toBe('weft-knit');
  await waitForState(page, 'ready');
  await expect(page.locator('#chart-rows')).toHaveValue('kp');
  await expect(page.locator('label[for="wales"]')).toHaveText('Wales');
  await structure.selectOption('woven');
  await expect.poll(async () => (await stats(page))?.kind).toBe('woven');
  await waitForState(page, 'ready');
  expect(await woven(page)).toMatchObject({ ends: 4, picks: 6 });
});

test('a pattern image: a weave per region, too many colours refused, the URL round trip', async ({ page }) => {
  await open(page, WOVEN);
  await expect(page.locator('#structure')).toHaveValue('woven');
  await expect(page.locator('#region-list')).toBeHidden();

  // chosen with the file input: three regions, plain in each
  await page.locator('#pattern-input').setInputFiles({ name: 'blocks.png', mimeType: 'image/png', buffer: PATTERN });
  await expect.poll(async () => Object.keys((await woven(page)).regions?.key ?? {}), { timeout: 60_000 }).toEqual(['a', 'b', 'c']);
  await waitForState(page, 'ready');
  expect(await stats(page)).toMatchObject({ kind: 'woven', loops: 12 * 8 });
  const items = page.locator('#region-list li');
  await expect(items).toHaveCount(3);
  await expect(page.locator('#region-count')).toHaveText('3 regions, 12×8');
  await expect(page.locator('#region-2-weave')).toHaveValue('plain');
  await expect(page.locator('#weave')).toBeHidden(); // each region has its weave
  await expect(page.locator('#weft-yarns')).toBeHidden(); // and its weft
  await expect(page.locator('#draft-note')).toContainText('blocks.png');
  const swatch = await items.nth(0).locator('.swatch').evaluate((el) => getComputedStyle(el).backgroundColor);
  expect(swatch).toMatch(/^rgb\((\d+), (\d+), (\d+)\)$/);
  const [r, , b] = swatch.match(/\d+/g)!.map(Number);
  expect(b).toBeGreaterThan(r); // region a is the blue band
  const plain = await canvasShot(page);

  // one region's weave: rebuilt
  await page.locator('#region-2-weave').selectOption('twill 2/1');
  await expect.poll(async () => (await woven(page)).regions?.key.b.weave.preset).toBe('twill 2/1');
  await waitForState(page, 'ready');
  expect((await woven(page)).regions?.key.a.weave.preset).toBe('plain');
  expect(diffImages(await canvasShot(page), plain).fraction).toBeGreaterThan(0.002);
  const good = await stats(page);
  const goodSpec = await woven(page);

  // 40 colours dropped on the panel's zone: one sentence, the cloth and its regions stay
  await dropFile(page, '#draft-drop', 'forty.png', 'image/png', FORTY);
  await waitForState(page, 'error');
  const message = page.locator('#message');
  await expect(message).toContainText('forty.png has 40 distinct colours');
  expect(await message.textContent()).toMatch(/^[^\n]+[.!?]$/);
  expect(await stats(page)).toEqual(good);
  expect(await woven(page)).toEqual(goodSpec);
  await expect(items).toHaveCount(3);
  await expect(page.locator('#region-2-weave')).toHaveValue('twill 2/1');

  // the URL carries the woven spec: a reload shows the same cloth and regions
  await expect.poll(() => page.evaluate(() => new URLSearchParams(location.search).get('spec')?.includes('twill 2/1') ?? false)).toBe(true);
  await reload(page);
  expect(await woven(page)).toEqual(goodSpec);
  await expect(page.locator('#structure')).toHaveValue('woven');
  await expect(items).toHaveCount(3);
  await expect(page.locator('#region-2-weave')).toHaveValue('twill 2/1');

  // "One weave" drops the pattern; a pattern dropped on the right half of the fabric is one again
  await page.locator('#regions-clear').click();
  await expect.poll(async () => (await woven(page)).regions).toBeUndefined();
  await waitForState(page, 'ready');
  await expect(page.locator('#weave')).toBeVisible();
  await dropFile(page, '#stage', 'blocks.png', 'image/png', PATTERN, 0.75);
  await expect.poll(async () => Object.keys((await woven(page)).regions?.key ?? {}), { timeout: 60_000 }).toEqual(['a', 'b', 'c']);
  await waitForState(page, 'ready');
  // and a .wif there is a draft, whichever half it lands on
  await dropFile(page, '#stage', '8452.wif', '', WIF_8452, 0.75);
  await expect.poll(async () => (await woven(page)).ends, { timeout: 60_000 }).toBe(84);
  await waitForState(page, 'ready');
  expect((await woven(page)).regions).toBeUndefined();
});

test('a long woven spec goes in the URL fragment and comes back from it', async ({ page }) => {
  await open(page, WOVEN);
  // an 80 × 80 matrix: far too long for the query
  const rows = Array.from({ length: 80 }, (_, p) => Array.from({ length: 80 }, (_, e) => ((e * 7 + p * 13 + ((e * p) % 5)) % 3 === 0 ? '-' : '+')).join(''));
  await page.locator('#weave-rows').fill(rows.join('\n'));
  await expect.poll(async () => (await woven(page)).weave.rows).toEqual(rows);
  await waitForState(page, 'ready');
  await expect.poll(() => page.evaluate(() => location.hash.startsWith('#spec='))).toBe(true);
  expect(await page.evaluate(() => location.search)).toBe('');
  const before = await woven(page);
  await reload(page);
  expect(await woven(page)).toEqual(before);
  await expect(page.locator('#weave-rows')).toHaveValue(rows.join('\n'));
});
