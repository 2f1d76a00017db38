/**
 * `npm run bench`, responsiveness part (issue 15 item 4: timings belong here, not in tests): a
 * 12 MP JPEG yarn photo dropped on the built embed page in headless Chromium; while its decode
 * and analysis run in the photo worker, the main thread's long tasks (PerformanceObserver
 * "longtask", ≥ 50 ms) are recorded. Reported: the longest one and how many there were, next
 * to the whole time from posting the photo to its result. Skipped without Chromium.
 */
import { existsSync } from 'node:fs';
import { encode as encodeJpeg } from 'jpeg-js';
import { ensureBuiltPage } from '../src/cli/built-page';
import { CHROMIUM_ARGS, CHROMIUM_PATH } from '../src/cli/chromium';
import { serveFolder } from '../src/cli/static-server';
import { syntheticYarnPhoto } from '../samples/synthetic-photo/synthetic-yarn-photo';

/** A slider moved in the designer: the loop height changed, rebuilt, drawn (load() resolves once the GPU has finished the frame). */
export interface SliderTiming {
  fabric: string;
  sweep: 'gpu' | 'cpu';
  /** median of the moves, ms (NaN: failed). */
  ms: number;
  runs: number;
  /** why the moves did not finish (a timeout past MOVE_LIMIT_MS, the tab out of memory). */
  failed?: string;
}

export interface ResponsivenessResult {
  skipped?: string;
  /** index.html (the designer): a slider move to its new frame, SwiftShader (a CPU GPU: slower than any real one). */
  slider?: SliderTiming[];
  megapixels?: number;
  /** posting the photo to the worker → its result on the page. */
  photoMs?: number;
  longTasks?: number;
  longestTaskMs?: number;
}

interface PageApi {
  yarnlab: { loadPhoto(blob: Blob, name: string): Promise<unknown>; photo(): { timings: { postedAt: number; resultAt: number } } | null };
}

export async function runResponsivenessBench(): Promise<ResponsivenessResult> {
  if (!existsSync(CHROMIUM_PATH)) return { skipped: `no Chromium at ${CHROMIUM_PATH}` };
  const photo = syntheticYarnPhoto({ seed: 12, width: 4000, height: 3000, coreDiameterPx: 160, twistPeriodPx: 240, fuzzLength: 0.8, fuzzDensity: 40, angleDeg: 8 }).image;
  const jpeg = Buffer.from(encodeJpeg({ width: photo.width, height: photo.height, data: photo.data }, 90).data).toString('base64');
  const dist = await ensureBuiltPage(() => undefined);
  const server = await serveFolder(dist);
  const puppeteer = await import('puppeteer-core');
  const browser = await puppeteer.launch({ executablePath: CHROMIUM_PATH, headless: true, args: CHROMIUM_ARGS, defaultViewport: { width: 480, height: 360 }, protocolTimeout: MOVE_LIMIT_MS });
  try {
    const page = await browser.newPage();
    await page.goto(`${server.url}/embed.html`, { waitUntil: 'load' });
    await page.waitForFunction(() => document.documentElement.dataset.state === 'ready');
    const r = await page.evaluate(async (base64) => {
      const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
      const blob = new Blob([bytes], { type: 'image/jpeg' });
      const tasks: Array<{ start: number; duration: number }> = [];
      const observer = new PerformanceObserver((list) => {
        for (const e of list.getEntries()) tasks.push({ start: e.startTime, duration: e.duration });
      });
      observer.observe({ type: 'longtask', buffered: false });
      const api = (window as unknown as PageApi).yarnlab;
      await api.loadPhoto(blob, 'bench.jpg');
      await new Promise((done) => setTimeout(done, 50)); // the observer delivers asynchronously
      observer.disconnect();
      const t = api.photo()!.timings;
      const during = tasks.filter((k) => k.start + k.duration > t.postedAt && k.start < t.resultAt);
      return { photoMs: t.resultAt - t.postedAt, longTasks: during.length, longestTaskMs: Math.max(0, ...during.map((k) => k.duration)) };
    }, jpeg);
    const sliderPage = await browser.newPage();
    sliderPage.setDefaultTimeout(MOVE_LIMIT_MS);
    const slider = await sliderTimings(sliderPage, `${server.url}/index.html`);
    return { megapixels: (photo.width * photo.height) / 1e6, photoMs: Math.round(r.photoMs), longTasks: r.longTasks, longestTaskMs: Math.round(r.longestTaskMs), slider };
  } finally {
    await browser.close();
    await server.close();
  }
}

/** Fabrics of the slider timing: 20 × 20, 100 × 100, and a 300 × 300 one built loop by loop as a non-periodic fabric is. */
const SLIDER_FABRICS: Array<[string, number, string]> = [
  ['20 × 20 jersey', 20, 'auto'],
  ['100 × 100 jersey', 100, 'auto'],
  ['300 × 300 loop by loop', 300, 'never'],
];

/** A move that takes longer than this is reported as not finished (SwiftShader draws a 300 × 300 CPU mesh of 19 M vertices very slowly). */
const MOVE_LIMIT_MS = 240_000;

async function sliderTimings(page: import('puppeteer-core').Page, url: string): Promise<SliderTiming[]> {
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => document.documentElement.dataset.state === 'ready', { timeout: 120_000 });
  const out: SliderTiming[] = [];
  const load = (spec: unknown): Promise<number> =>
    page.evaluate(async (s) => {
      const t0 = performance.now();
      await (window as unknown as { yarnlab: { load(s: unknown): Promise<unknown> } }).yarnlab.load(s);
      return performance.now() - t0;
    }, spec);
  for (const [fabric, n, replicate] of SLIDER_FABRICS) {
    for (const sweep of ['gpu', 'cpu'] as const) {
      const runs = n >= 300 ? 2 : 5;
      const spec = (height: number): unknown => ({ version: 1, kind: 'weft-knit', wales: n, courses: n, yarns: [{ id: 'a', model: 'grooved-ribbon', appearance: 'builtin:fuzzy' }], replicate, mesh: { sweep }, loop: { width: 4, height, depth: 1 } });
      try {
        await load(spec(3.3));
        const times: number[] = [];
        for (let i = 0; i < runs; i++) times.push(await load(spec(i % 2 === 0 ? 3.5 : 3.3)));
        times.sort((a, b) => a - b);
        out.push({ fabric, sweep, ms: Math.round(times[times.length >> 1]), runs });
      } catch (error) {
        out.push({ fabric, sweep, ms: NaN, runs: 0, failed: error instanceof Error ? error.message.split('\n')[0] : String(error) });
        await page.goto(url, { waitUntil: 'load' });
        await page.waitForFunction(() => document.documentElement.dataset.state === 'ready', { timeout: 120_000 });
      }
    }
  }
  return out;
}

export function printResponsivenessBench(r: ResponsivenessResult): void {
  if (r.skipped) {
    process.stdout.write(`\nPage responsiveness: skipped (${r.skipped}).\n`);
    return;
  }
  process.stdout.write(
    `\nPage responsiveness while a ${r.megapixels} MP JPEG is decoded and analysed in the photo worker (embed.html, headless Chromium):\n` +
      `photo posted → result ${r.photoMs} ms; main-thread long tasks (≥ 50 ms) meanwhile: ${r.longTasks}, the longest ${r.longestTaskMs} ms.\n`,
  );
  if (!r.slider) return;
  process.stdout.write('\nThe designer (index.html, SwiftShader): a slider move (loop height) to its new frame, median ms, GPU sweep and CPU mesh:\n');
  for (const t of r.slider) process.stdout.write(`${t.fabric.padEnd(24)} ${t.sweep}  ${t.failed ? `did not finish: ${t.failed}` : `${String(t.ms).padStart(7)} ms  (${t.runs} moves)`}\n`);
}
