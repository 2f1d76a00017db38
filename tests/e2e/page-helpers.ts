/** Shared helpers of the browser tests: waiting on the page API, screenshots, pixel statistics. */
import { expect } from '@playwright/test';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';

/** What window.yarnlab.stats() returns (FabricStats). */
export interface PageStats {
  kind: string;
  loops: number;
  yarns: number;
  vertices: number;
  triangles: number;
}

/** A small tube fabric, loop by loop with ambient light: quick in SwiftShader (the panel's and the view's tests). */
export const SMALL_TUBE = {
  version: 1,
  wales: 8,
  courses: 6,
  yarns: [{ id: 'a', model: 'tube', coreDiameter: 1, appearance: 'builtin:smooth' }],
  mesh: { samplesPerLoop: 12, radialSegments: 6 },
  replicate: 'never',
  render: { view: 'front', lighting: 'ambient' },
};

export async function waitForState(page: Page, state: 'ready' | 'error'): Promise<void> {
  await expect(page.locator('html')).toHaveAttribute('data-state', state, { timeout: 60_000 });
}

/**
 * A query that opens a page on one plain unlit loop instead of the built-in sample: about 0.7 s
 * instead of 6 s in SwiftShader (the sample is a fuzzy fabric with soft shadows). For tests that
 * load their own fabric first thing.
 */
export const QUIET_START = `?spec=${encodeURIComponent(JSON.stringify({ version: 1, kind: 'weft-knit', wales: 1, courses: 1, yarns: [{ id: 'a', model: 'tube', appearance: 'builtin:smooth' }], render: { lighting: 'none' } }))}`;

export async function openPage(page: Page, path: string): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(path);
  await page.waitForFunction(() => document.documentElement.dataset.state !== 'loading' && window.yarnlab !== undefined, null, { timeout: 60_000 });
  expect(errors, 'no uncaught page errors').toEqual([]);
}

/** window.yarnlab.load(spec): resolves with the stats, or with the rejection message. */
export async function loadSpec(page: Page, spec: unknown): Promise<{ stats: PageStats | null; error: string | null }> {
  return page.evaluate(async (s) => {
    try {
      const stats = (await window.yarnlab!.load(s)) as unknown as PageStats;
      return { stats, error: null };
    } catch (e) {
      return { stats: null, error: e instanceof Error ? e.message : String(e) };
    }
  }, spec);
}

export async function currentSpec(page: Page): Promise<Record<string, unknown>> {
  return page.evaluate(() => window.yarnlab!.spec() as unknown as Record<string, unknown>);
}

export async function canvasShot(page: Page): Promise<Buffer> {
  return page.locator('#viewport').screenshot({ animations: 'disabled', caret: 'hide' });
}

export interface PixelStats {
  /** share of pixels farther than 24/255 (any channel) from the corner (background) colour. */
  foreground: number;
  /** standard deviation of luminance, 0..255. */
  lumaStd: number;
  /** distinct colours after quantizing to 4 bits per channel. */
  colours: number;
}

export function pixelStats(png: Buffer): PixelStats {
  const img = PNG.sync.read(png);
  const d = img.data;
  const bg = [d[0], d[1], d[2]];
  let fg = 0;
  let sum = 0;
  let sum2 = 0;
  const seen = new Set<number>();
  const n = img.width * img.height;
  for (let i = 0; i < n; i++) {
    const r = d[4 * i], g = d[4 * i + 1], b = d[4 * i + 2];
    if (Math.abs(r - bg[0]) > 24 || Math.abs(g - bg[1]) > 24 || Math.abs(b - bg[2]) > 24) fg++;
    const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    sum += y;
    sum2 += y * y;
    seen.add(((r >> 4) << 8) | ((g >> 4) << 4) | (b >> 4));
  }
  const mean = sum / n;
  return { foreground: fg / n, lumaStd: Math.sqrt(Math.max(0, sum2 / n - mean * mean)), colours: seen.size };
}
