import { writeFile } from 'node:fs/promises';
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import { ensureBuiltPage } from './built-page';
import { CHROMIUM_ARGS, requireChromium } from './chromium';
import { UsageError } from './cli-error';
import { serveFolder } from './static-server';

export interface RenderRequest {
  spec: FabricSpec;
  out: string;
  width: number;
  height: number;
  log: (line: string) => void;
}

export interface RenderJob {
  spec: FabricSpec;
  out: string;
}

export interface BatchRequest {
  jobs: readonly RenderJob[];
  width: number;
  height: number;
  log: (line: string) => void;
  /** after each image is written (in order): its job, its index and the fabric's stats. */
  onImage(job: RenderJob, index: number, stats: FabricStats, ms: number): void;
}

interface PageApi {
  yarnlab: { load(spec: unknown): Promise<FabricStats> };
}

/** Render a spec to a PNG (one image: renderBatch with one job). */
export async function renderToPng(req: RenderRequest): Promise<FabricStats> {
  let stats: FabricStats | null = null;
  await renderBatch({ jobs: [{ spec: req.spec, out: req.out }], width: req.width, height: req.height, log: req.log, onImage: (_job, _i, s) => (stats = s) });
  return stats as unknown as FabricStats;
}

/**
 * Render specs to PNGs with the built embed page in headless Chromium (puppeteer-core): one
 * browser and one page for the whole batch, each spec loaded through the page test API
 * (window.yarnlab.load resolves after the first frame is on the canvas), never a sleep. Renders
 * are deterministic on one machine: a spec gives the same PNG bytes alone or anywhere in a batch
 * (the viewer's state is its spec; tests/e2e/cli-render.spec.ts checks it).
 */
export async function renderBatch(req: BatchRequest): Promise<void> {
  const executablePath = requireChromium();
  const dist = await ensureBuiltPage(req.log);
  const server = await serveFolder(dist);
  const puppeteer = await import('puppeteer-core');
  const browser = await puppeteer.launch({
    executablePath,
    headless: true,
    args: [...CHROMIUM_ARGS, `--window-size=${req.width},${req.height}`],
    defaultViewport: { width: req.width, height: req.height, deviceScaleFactor: 1 },
  });
  try {
    const page = await browser.newPage();
    const pageErrors: string[] = [];
    page.on('pageerror', (e) => pageErrors.push(e instanceof Error ? e.message : String(e)));
    await page.goto(`${server.url}/embed.html`, { waitUntil: 'load', timeout: 60_000 });
    await page.waitForFunction(() => (window as unknown as Partial<PageApi>).yarnlab !== undefined, { timeout: 60_000 });
    for (const [index, job] of req.jobs.entries()) {
      const started = performance.now();
      const result = await page.evaluate(async (spec) => {
        try {
          return { ok: true as const, stats: await (window as unknown as PageApi).yarnlab.load(spec) };
        } catch (e) {
          return { ok: false as const, message: e instanceof Error ? e.message : String(e) };
        }
      }, job.spec as unknown as Record<string, unknown>);
      if (!result.ok) throw new UsageError(req.jobs.length > 1 ? `${job.out}: ${result.message}` : result.message);
      if (pageErrors.length > 0) req.log(`page reported: ${pageErrors.splice(0).join('; ')}`);
      const png = await page.screenshot({ type: 'png', omitBackground: false });
      await writeFile(job.out, png);
      req.onImage(job, index, result.stats, performance.now() - started);
    }
  } finally {
    await browser.close();
    await server.close();
  }
}
