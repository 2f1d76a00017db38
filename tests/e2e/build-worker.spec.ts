/**
 * Issue 4 item 7: big fabrics are built in a Web Worker — the page keeps drawing frames while
 * they build, a progress bar shows meanwhile, a newer spec cancels the build in flight (the
 * superseded fabric is never shown), an invalid spec keeps the fabric on screen, and a
 * 1000 × 1000 replicated fabric loads. Frames are counted, never timed.
 */
import { expect, test } from '@playwright/test';
import type { Page } from '@playwright/test';
import { QUIET_START, loadSpec, openPage, waitForState } from './page-helpers';
import type { PageStats } from './page-helpers';

const CHEAP = {
  mesh: { samplesPerLoop: 8, radialSegments: 3 },
  render: { view: 'front', lighting: 'none' },
};

function jersey(wales: number, courses: number, replicate: 'never' | 'auto' = 'never') {
  return { version: 1, kind: 'weft-knit', wales, courses, replicate, yarns: [{ id: 'a', model: 'tube', coreDiameter: 1 }], ...CHEAP };
}

/** 300 × 300 loop by loop: far over the worker threshold (≈ 5.8 M work units). */
const BIG = jersey(300, 300);
/** 170 × 170 loop by loop: also built in the worker, cheaper to draw. */
const MEDIUM = jersey(170, 170);
const SMALL = jersey(5, 4);

/** Opens the page on one plain loop and settles it on a small unlit fabric (the sample's VSM frame can keep a software GPU busy). */
async function open(page: Page, path = 'index.html'): Promise<void> {
  await page.setViewportSize({ width: 320, height: 200 });
  await openPage(page, `${path}${QUIET_START}`);
  await waitForState(page, 'ready');
  expect((await loadSpec(page, SMALL)).stats?.loops).toBe(20);
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

for (const path of ['index.html', 'embed.html']) {
  test(`${path}: a big build runs in the worker, frames keep coming and the progress bar shows, then hides`, async ({ page }) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await open(page, path);
    const r = await page.evaluate(async (spec) => {
      const bar = document.getElementById('build-progress') as HTMLElement;
      let frames = 0;
      let framesWhileBuilding = 0;
      let shown = false;
      const values: number[] = [];
      let running = true;
      const observer = new MutationObserver(() => {
        if (bar.hidden) return;
        shown = true;
        values.push(Number(bar.getAttribute('aria-valuenow')));
      });
      observer.observe(bar, { attributes: true, attributeFilter: ['hidden', 'aria-valuenow'] });
      const tick = () => {
        if (!running) return;
        frames++;
        if (!bar.hidden) framesWhileBuilding++;
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
      const stateAfterCall: string[] = [];
      const pending = window.yarnlab!.load(spec);
      stateAfterCall.push(document.documentElement.dataset.state ?? '');
      const stats = await pending;
      running = false;
      observer.disconnect();
      return {
        stats,
        frames,
        framesWhileBuilding,
        shown,
        values,
        hiddenAtEnd: bar.hidden,
        role: bar.getAttribute('role'),
        state: document.documentElement.dataset.state,
        stateAfterCall,
      };
    }, BIG);
    expect((r.stats as unknown as PageStats).loops).toBe(90_000);
    expect(r.role).toBe('progressbar');
    expect(r.stateAfterCall).toEqual(['loading']);
    expect(r.shown, 'the progress bar was shown').toBe(true);
    // animation frames ran while the fabric was being built: the main thread was free.
    expect(r.framesWhileBuilding).toBeGreaterThan(0);
    expect(r.hiddenAtEnd, 'the progress bar is hidden when done').toBe(true);
    expect(r.state).toBe('ready');
    for (const v of r.values) expect(v >= 0 && v <= 100).toBe(true);
    expect([...r.values].sort((a, b) => a - b)).toEqual(r.values); // never goes back
    // a small build afterwards is synchronous: the bar stays hidden.
    const small = await page.evaluate(async (spec) => {
      const bar = document.getElementById('build-progress') as HTMLElement;
      let shown = false;
      const observer = new MutationObserver(() => (shown ||= !bar.hidden));
      observer.observe(bar, { attributes: true });
      const stats = await window.yarnlab!.load(spec);
      observer.disconnect();
      return { loops: stats.loops, shown };
    }, { ...SMALL, wales: 6 });
    expect(small).toEqual({ loops: 24, shown: false });
    // the big fabric was retired (its storage posted back to the worker's pool); build big again.
    expect((await loadSpec(page, { ...BIG, render: { ...BIG.render, view: 'back' } })).stats?.loops).toBe(90_000);
    expect(errors).toEqual([]);
  });
}

test('a newer spec cancels the build in flight: the superseded fabric is never shown', async ({ page }) => {
  await open(page);
  const r = await page.evaluate(
    async ({ big, medium, small }) => {
      const api = window.yarnlab!;
      const bar = document.getElementById('build-progress') as HTMLElement;
      const seen = new Set<number>();
      let running = true;
      const tick = () => {
        const s = api.stats();
        if (s) seen.add(s.loops);
        if (running) requestAnimationFrame(tick);
      };
      tick();
      const outcome = (p: Promise<unknown>) => p.then(() => 'resolved', (e: unknown) => (e instanceof Error ? e.message : String(e)));
      const barShown = () =>
        new Promise<void>((resolve) => {
          if (!bar.hidden) return resolve();
          const o = new MutationObserver(() => {
            if (!bar.hidden) {
              o.disconnect();
              resolve();
            }
          });
          o.observe(bar, { attributes: true });
        });

      // 1. A (big, in the worker) is running; B (small, synchronous) replaces it.
      const a1 = outcome(api.load(big));
      await barShown();
      const b1 = (await api.load(small)).loops;
      const a1Result = await a1;
      const afterB = { loops: api.stats()?.loops, barHidden: bar.hidden, state: document.documentElement.dataset.state };

      // 2. A and B in the same task.
      const a2 = outcome(api.load(big));
      const b2 = (await api.load({ ...small, wales: 6 })).loops;
      const a2Result = await a2;

      // 3. A (worker) replaced by C (worker): the worker is restarted for C.
      const a3 = outcome(api.load(big));
      await barShown();
      const c3 = (await api.load(medium)).loops;
      const a3Result = await a3;

      // 4. A replaced by a render-only change of the fabric on screen (C lit differently).
      const a4 = outcome(api.load(big));
      const c4 = (await api.load({ ...medium, render: { ...medium.render, view: 'iso' } })).loops;
      const a4Result = await a4;

      running = false;
      return {
        b1,
        a1Result,
        afterB,
        b2,
        a2Result,
        c3,
        a3Result,
        c4,
        a4Result,
        final: api.stats()?.loops,
        view: api.spec()?.render.view,
        seen: [...seen],
        message: (document.getElementById('message') as HTMLElement).hidden,
      };
    },
    { big: BIG, medium: MEDIUM, small: SMALL },
  );
  const superseded = 'The spec was superseded by a newer spec before it was shown.';
  expect(r.b1).toBe(20);
  expect(r.a1Result).toBe(superseded);
  expect(r.afterB).toEqual({ loops: 20, barHidden: true, state: 'ready' });
  expect(r.b2).toBe(24);
  expect(r.a2Result).toBe(superseded);
  expect(r.c3).toBe(170 * 170);
  expect(r.a3Result).toBe(superseded);
  expect(r.c4).toBe(170 * 170);
  expect(r.a4Result).toBe(superseded);
  expect(r.final).toBe(170 * 170);
  expect(r.view).toBe('iso');
  expect(r.seen, 'the big fabric never reached the screen').not.toContain(90_000);
  expect(r.message, 'a superseded spec shows no message').toBe(true);
  await waitForState(page, 'ready');
});

test('an invalid spec after a good one keeps the good one, also while a big build runs', async ({ page }) => {
  await open(page); // SMALL is on screen

  const bad = await loadSpec(page, { ...SMALL, wales: 0 });
  expect(bad.error).toBe('wales must be an integer 1–2000, got 0.');
  await waitForState(page, 'error');
  await expect(page.locator('#message')).toBeVisible();
  await expect(page.locator('#message')).toHaveText('Wales must be an integer 1–2000, got 0.'); // the designer's words
  expect(await page.evaluate(() => window.yarnlab!.stats()?.loops)).toBe(20);

  // a big build in flight, then an invalid spec: the big one is cancelled, the good one stays.
  const r = await page.evaluate(
    async ({ big, invalid }) => {
      const api = window.yarnlab!;
      const outcome = (p: Promise<unknown>) => p.then(() => 'resolved', (e: unknown) => (e instanceof Error ? e.message : String(e)));
      const a = outcome(api.load(big));
      const b = await outcome(api.load(invalid));
      const aResult = await a;
      // a frame later nothing else arrives
      await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
      return {
        aResult,
        b,
        loops: api.stats()?.loops,
        state: document.documentElement.dataset.state,
        barHidden: (document.getElementById('build-progress') as HTMLElement).hidden,
      };
    },
    { big: BIG, invalid: { ...BIG, yarns: [{ id: 'a', model: 'felt' }] } },
  );
  expect(r.aResult).toBe('The spec was superseded by a newer spec before it was shown.');
  expect(r.b).toMatch(/yarns\[0\]\.model/);
  expect(r.loops).toBe(20);
  expect(r.state).toBe('error');
  expect(r.barHidden).toBe(true);

  // and the good one after that clears the error
  const again = await loadSpec(page, MEDIUM);
  expect(again.stats?.loops).toBe(170 * 170);
  await waitForState(page, 'ready');
  await expect(page.locator('#message')).toBeHidden();
});

test('a 1000 × 1000 replicated fabric loads on the designer', async ({ page }) => {
  await open(page);
  const spec = {
    ...jersey(1000, 1000, 'auto'),
    yarns: [{ id: 'a', model: 'ribbon', coreDiameter: 1 }],
    mesh: { samplesPerLoop: 4, radialSegments: 3 },
  };
  const { stats, error } = await loadSpec(page, spec);
  expect(error).toBeNull();
  expect(stats?.loops).toBe(1_000_000);
  const full = await page.evaluate(() => window.yarnlab!.stats() as unknown as { replicated: boolean; storedVertices: number; vertices: number });
  expect(full.replicated).toBe(true);
  expect(full.storedVertices).toBeLessThan(full.vertices / 100);
  await waitForState(page, 'ready');
});
