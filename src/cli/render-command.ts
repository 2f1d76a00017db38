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

interface PageApi {
  yarnlab: { load(spec: unknown): Promise<FabricStats> };
}

/**
 * Render a spec to a PNG with the built embed page in headless Chromium (puppeteer-core),
 * waiting on the page test API (window.yarnlab.load resolves after the first frame), never a sleep.
 */
export async function renderToPng(req: RenderRequest): Promise<FabricStats> {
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
    const result = await page.evaluate(async (spec) => {
      try {
        return { ok: true as const, stats: await (window as unknown as PageApi).yarnlab.load(spec) };
      } catch (e) {
        return { ok: false as const, message: e instanceof Error ? e.message : String(e) };
      }
    }, req.spec as unknown as Record<string, unknown>);
    if (!result.ok) throw new UsageError(result.message);
    if (pageErrors.length > 0) req.log(`page reported: ${pageErrors[0]}`);
    const png = await page.screenshot({ type: 'png', omitBackground: false });
    await writeFile(req.out, png);
    return result.stats;
  } finally {
    await browser.close();
    await server.close();
  }
}
