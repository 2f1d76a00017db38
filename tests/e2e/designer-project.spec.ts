/**
 * Projects in the designer (issue 13 item 6): autosave brings the design back after a reload (a
 * photo yarn's maps included), undo and redo step through design edits (a drag is one step), a
 * saved project opens exactly as it was, and a damaged or newer project file is one sentence with
 * nothing lost; a link is refused for a design that uses a photo of the user's.
 */
import { readFileSync, writeFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { drawnYarnPng } from './photo-fixtures';
import { currentSpec, loadSpec, openPage, waitForState } from './page-helpers';

const wales = async (page: Page) => (await currentSpec(page)).wales;
const autosaved = (page: Page) =>
  page.evaluate(
    () =>
      new Promise<number | null>((resolve) => {
        const open = indexedDB.open('yarnlab', 1);
        open.onerror = () => resolve(null);
        open.onsuccess = () => {
          const get = open.result.transaction('autosave').objectStore('autosave').get('last');
          get.onsuccess = () => resolve((get.result as { spec?: { wales: number } } | undefined)?.spec?.wales ?? null);
          get.onerror = () => resolve(null);
        };
      }),
  );

async function loadPhoto(page: Page, bytes: Buffer, name: string): Promise<void> {
  await page.evaluate(async ({ b64, name }) => void (await window.yarnlab!.loadPhoto(Uint8Array.from(atob(b64), (c) => c.charCodeAt(0)), name)), { b64: bytes.toString('base64'), name });
}

test('autosave: a reload, or opening the designer again, comes back to the last design, its photo yarn included', async ({ page }) => {
  test.setTimeout(150_000);
  await openPage(page, 'index.html');
  await waitForState(page, 'ready');
  await loadPhoto(page, drawnYarnPng(), 'green.png');
  const spec = await currentSpec(page);
  const appearance = (spec.yarns as { appearance: string }[])[0].appearance;
  expect(appearance).toMatch(/^photo:/);
  await loadSpec(page, { ...spec, wales: 9 });
  await expect.poll(() => autosaved(page), { timeout: 10_000 }).toBe(9);
  // the address keeps the spec, but not the photo's maps: those come from the autosave
  await page.reload();
  await waitForState(page, 'ready');
  expect(await wales(page)).toBe(9);
  expect(((await currentSpec(page)).yarns as { appearance: string }[])[0].appearance).toBe(appearance);
  expect(await page.locator('#message').isHidden()).toBe(true);
  // the bare address: the autosaved design, not the sample
  await page.goto('index.html');
  await waitForState(page, 'ready');
  expect(await wales(page)).toBe(9);
  // a link cannot carry the photo: said, not copied
  await page.click('#copy-link');
  await expect(page.locator('#message')).toHaveText('A link cannot carry your photo yarn “green.png”; use Save… to keep the design in a project file, and send that instead.');
});

test('undo and redo step through design edits; a drag of a slider is one step, however slowly it draws', async ({ page }) => {
  test.setTimeout(90_000);
  await openPage(page, 'index.html');
  await waitForState(page, 'ready');
  expect(await page.locator('#undo').isDisabled()).toBe(true);
  // a small, quickly drawn fabric (a step after the sample)
  await loadSpec(page, { version: 1, kind: 'weft-knit', wales: 16, courses: 4, mesh: { samplesPerLoop: 8, radialSegments: 4 }, render: { lighting: 'ambient', fuzz: 'cutout' } });
  const start = await wales(page);
  await page.locator('#wales').fill('10');
  await page.locator('#wales').dispatchEvent('change'); // (fill sends input only; a hand lets go of the slider)
  await expect.poll(() => wales(page)).toBe(10);
  // a drag: the slider's input events, frame after frame, then it is let go (change)
  await page.evaluate(async () => {
    const slider = document.getElementById('wales') as HTMLInputElement;
    for (const v of [11, 12, 13, 14]) {
      slider.value = String(v);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    }
    slider.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await expect.poll(() => wales(page)).toBe(14);
  await page.click('#undo');
  await expect.poll(() => wales(page)).toBe(10);
  await page.click('#undo');
  await expect.poll(() => wales(page)).toBe(start);
  await page.locator('#stage').click({ position: { x: 5, y: 5 } }); // (keys outside a text field)
  await page.keyboard.press('Control+Shift+Z');
  await expect.poll(() => wales(page)).toBe(10);
  await page.keyboard.press('Control+y');
  await expect.poll(() => wales(page)).toBe(14);
  await page.keyboard.press('Control+z');
  await expect.poll(() => wales(page)).toBe(10);
  expect(await page.locator('#wales').inputValue()).toBe('10'); // the panel follows
  // An edit let go before its build is shown (input and change in one task), then a drag whose
  // frames are shown while it is held: two steps (the drag once merged into the edit before it).
  const slide = (value: number, letGo: boolean) =>
    page.evaluate(({ value, letGo }) => {
      const slider = document.getElementById('wales') as HTMLInputElement;
      slider.value = String(value);
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      if (letGo) slider.dispatchEvent(new Event('change', { bubbles: true }));
    }, { value, letGo });
  await slide(12, true);
  await expect.poll(() => wales(page)).toBe(12);
  await slide(13, false);
  await expect.poll(() => wales(page)).toBe(13);
  await slide(14, true);
  await expect.poll(() => wales(page)).toBe(14);
  await page.click('#undo');
  await expect.poll(() => wales(page)).toBe(12);
});

test('a saved project opens exactly as it was; a damaged or newer project file is one sentence and nothing is lost', async ({ page }) => {
  test.setTimeout(150_000);
  await openPage(page, 'index.html');
  await waitForState(page, 'ready');
  await loadPhoto(page, drawnYarnPng({ color: [150, 40, 40] }), 'red.png');
  const saved = { ...(await currentSpec(page)), wales: 7, courses: 6 };
  await loadSpec(page, saved);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save-project')]);
  expect(download.suggestedFilename()).toBe('yarnlab-weft-knit-7x6.yarnlab.json');
  const file = readFileSync((await download.path())!, 'utf8');
  const doc = JSON.parse(file);
  expect([doc.format, doc.version, doc.appearances.length]).toEqual(['yarnlab-project', 1, 1]);

  // another session: a new page that never saw the photo opens the project
  const context = await page.context().browser()!.newContext({ viewport: { width: 480, height: 360 } });
  const other = await context.newPage();
  await openPage(other, 'index.html');
  await waitForState(other, 'ready');
  const dir = mkdtempSync(join(tmpdir(), 'yarnlab-project-'));
  const path = join(dir, 'swatch.yarnlab.json');
  writeFileSync(path, file);
  await other.setInputFiles('#project-input', path);
  await expect.poll(() => wales(other)).toBe(7);
  expect(await currentSpec(other)).toEqual(await currentSpec(page));
  await waitForState(other, 'ready');

  const bad: [string, string][] = [
    ['broken.json', 'broken.json: The project file is damaged: it is not JSON.'],
    ['newer.json', `newer.json: This project was saved by a newer Yarnlab (project version 2); this one opens version 1. Update Yarnlab to open it.`],
  ];
  writeFileSync(join(dir, 'broken.json'), file.slice(0, 1000));
  writeFileSync(join(dir, 'newer.json'), JSON.stringify({ ...doc, version: 2 }));
  for (const [name, sentence] of bad) {
    await other.setInputFiles('#project-input', join(dir, name));
    await expect(other.locator('#project-row + #message')).toHaveText(sentence);
    expect(await wales(other)).toBe(7);
  }
  await context.close();
});
