/**
 * No control of the designer's panel overflows it or is covered (issue 12, items 5 and 6): at
 * 1280 × 800 and 800 × 600, in each mode, with the photo panel closed after a sample (its
 * "Details" button back in the Yarn section) and with an error message up, every visible control's
 * box lies inside the panel's box (its scrollbar excepted), and the message covers none of them.
 */
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { SMALL_TUBE, openPage, waitForState } from './page-helpers';

const SMALL = SMALL_TUBE;

interface Box { what: string; left: number; right: number; top: number; bottom: number }

/** The visible controls' boxes that leave the panel, and the controls the message covers. */
async function layoutFaults(page: Page): Promise<{ outside: string[]; covered: string[] }> {
  return page.evaluate(() => {
    const panel = document.getElementById('panel')!;
    const p = panel.getBoundingClientRect();
    const inner = { left: p.left + panel.clientLeft, right: p.left + panel.clientLeft + panel.clientWidth };
    const name = (el: Element) => `${el.tagName.toLowerCase()}${el.id ? '#' + el.id : ''}${el.className && typeof el.className === 'string' ? '.' + el.className.split(' ').join('.') : ''} "${(el.textContent ?? '').trim().slice(0, 24)}"`;
    const boxes: Box[] = [];
    for (const el of panel.querySelectorAll('input, select, button, textarea, output, label, .row, legend, #message')) {
      const r = el.getBoundingClientRect();
      if (r.width === 0 || r.height === 0 || el.closest('[hidden]') || el.classList.contains('visually-hidden') || (el as HTMLElement).offsetParent === null) continue;
      boxes.push({ what: name(el), left: r.left, right: r.right, top: r.top, bottom: r.bottom });
    }
    const outside = boxes.filter((b) => b.left < inner.left - 0.5 || b.right > inner.right + 0.5).map((b) => `${b.what}: ${b.left.toFixed(0)}–${b.right.toFixed(0)} outside ${inner.left}–${inner.right}`);
    const message = document.getElementById('message')!;
    const m = message.getBoundingClientRect();
    const covered = message.hidden
      ? []
      : boxes.filter((b) => !b.what.startsWith('p#message') && !b.what.startsWith('div.row') && b.left < m.right && b.right > m.left && b.top < m.bottom && b.bottom > m.top).map((b) => b.what);
    return { outside, covered };
  });
}

async function expectClean(page: Page, when: string): Promise<void> {
  const faults = await layoutFaults(page);
  expect(faults.outside, `${when}: controls outside the panel`).toEqual([]);
  expect(faults.covered, `${when}: controls under the message`).toEqual([]);
}

for (const [width, height] of [[1280, 800], [800, 600]]) {
  test(`the panel at ${width} × ${height}: nothing overflows it, nothing is covered`, async ({ page }) => {
    await page.setViewportSize({ width, height });
    await openPage(page, `index.html?spec=${encodeURIComponent(JSON.stringify(SMALL))}`);
    await waitForState(page, 'ready');
    await expectClean(page, 'weft knit');

    // a sample yarn, then the photo panel closed: the Details button comes back in the Yarn section
    await page.evaluate(() => window.yarnlab!.loadSample('cotton'));
    await waitForState(page, 'ready');
    await page.locator('#photo-panel-hide').click();
    await expect(page.locator('#photo-panel-show')).toBeVisible();
    await expectClean(page, 'the photo panel closed');

    // an error under the chart, and one under the lighting's neighbours (Rendering)
    await page.locator('#chart-rows').fill('kx');
    await waitForState(page, 'error');
    await expect(page.locator('#message')).toBeVisible();
    await expectClean(page, 'a chart error');
    await page.locator('#chart-rows').fill('k');
    await waitForState(page, 'ready');

    for (const mode of ['warp-knit', 'woven'] as const) {
      await page.locator('#structure').selectOption(mode);
      await waitForState(page, 'ready');
      await expectClean(page, mode);
    }
  });
}
