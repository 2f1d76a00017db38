/**
 * The viewer in a host page (issue 13 item 4): a lost WebGL context comes back with the same
 * picture, and the viewer and the <yarnlab-viewer> element run under a strict
 * Content-Security-Policy (no inline script or style, no eval) without a single violation.
 */
import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { extname, join, normalize } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';

const VIEWER = 'http://127.0.0.1:4173';
const DIST = join(import.meta.dirname, '..', '..', 'dist');
const spec = Buffer.from(JSON.stringify({ version: 1, kind: 'weft-knit', wales: 6, courses: 5 })).toString('base64url');

/** A strict policy: scripts, styles, workers and fetches from the page's own origin only; images also data: and blob:. */
const STRICT = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; worker-src 'self'; object-src 'none'; base-uri 'none'";
const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.jpg': 'image/jpeg', '.png': 'image/png' };

/** dist/ served with the strict policy on every response; /host.html a shop page (its own strict policy) with the element. */
function strictServer(): Promise<{ origin: string; server: Server }> {
  const server = createServer((req, res) => {
    const path = new URL(req.url ?? '/', 'http://x').pathname;
    if (path === '/host.html') {
      // the shop's own policy: its one inline script by nonce, the viewer's script and frame from the viewer's origin, no inline style at all
      res.writeHead(200, { 'content-type': 'text/html', 'content-security-policy': `default-src 'none'; script-src 'nonce-shop' ${VIEWER}; frame-src ${VIEWER}; style-src 'none'` });
      res.end(`<!doctype html><title>shop</title><script src="${VIEWER}/yarnlab-viewer.js"></script>
<yarnlab-viewer id="v" spec='{"version":1,"kind":"weft-knit","wales":5,"courses":5}'></yarnlab-viewer>
<script nonce="shop">window.shown = null; document.getElementById('v').addEventListener('yarnlab:ready', (e) => (window.shown = e.detail.stats.loops));</script>`);
      return;
    }
    const file = normalize(join(DIST, path));
    if (!file.startsWith(DIST) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'content-security-policy': STRICT });
    createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({ origin: `http://127.0.0.1:${(server.address() as { port: number }).port}`, server })));
}

let strict: { origin: string; server: Server };
test.beforeAll(async () => {
  strict = await strictServer();
});
test.afterAll(() => strict.server.close());

/** Every CSP violation any frame of the page reports, recorded before the page's own scripts run. */
async function recordViolations(page: Page): Promise<() => Promise<string[]>> {
  const seen: string[] = [];
  await page.exposeFunction('reportViolation', (v: string) => seen.push(v));
  await page.addInitScript(() => {
    addEventListener('securitypolicyviolation', (e: SecurityPolicyViolationEvent) => (window as unknown as { reportViolation(v: string): void }).reportViolation(`${e.violatedDirective} ${e.blockedURI} ${location.href}`));
  });
  return async () => seen;
}

const ready = (page: Page) => page.waitForFunction(() => document.documentElement.dataset.state === 'ready', null, { timeout: 60_000 });

function differingPixels(a: Buffer, b: Buffer): number {
  const [pa, pb] = [PNG.sync.read(a), PNG.sync.read(b)];
  expect([pa.width, pa.height]).toEqual([pb.width, pb.height]);
  let n = 0;
  for (let i = 0; i < pa.data.length; i += 4) if (Math.abs(pa.data[i] - pb.data[i]) + Math.abs(pa.data[i + 1] - pb.data[i + 1]) + Math.abs(pa.data[i + 2] - pb.data[i + 2]) > 6) n++;
  return n;
}

test('a lost WebGL context comes back with the same picture', async ({ page }) => {
  test.setTimeout(90_000);
  await page.goto(`${VIEWER}/embed.html?spec=${spec}`);
  await ready(page);
  const canvas = page.locator('#viewport');
  const before = await canvas.screenshot();
  const frames = () => page.evaluate(() => window.yarnlab!.renderInfo().frames);
  const lost = await page.evaluate(async () => {
    const gl = (document.getElementById('viewport') as HTMLCanvasElement).getContext('webgl2')!;
    const ext = gl.getExtension('WEBGL_lose_context')!;
    const event = new Promise((r) => gl.canvas.addEventListener('webglcontextlost', r, { once: true }));
    ext.loseContext();
    await event;
    (window as unknown as { restore(): void }).restore = () => ext.restoreContext();
    return gl.isContextLost();
  });
  expect(lost).toBe(true);
  const drawn = await frames();
  await page.evaluate(() => (window as unknown as { restore(): void }).restore());
  await expect.poll(frames).toBeGreaterThan(drawn);
  expect(await page.evaluate(() => (document.getElementById('viewport') as HTMLCanvasElement).getContext('webgl2')!.isContextLost())).toBe(false);
  const after = await canvas.screenshot();
  expect(differingPixels(before, after)).toBe(0);
  // and it is the fabric, not a cleared canvas: a blank canvas differs
  const blank = await page.evaluate(() => window.yarnlab!.load({ version: 1, kind: 'weft-knit', wales: 1, courses: 1, render: { view: 'side' } }).then(() => 0));
  expect(differingPixels(before, await canvas.screenshot()) + blank).toBeGreaterThan(1000);
});

test('embed.html runs under a strict Content-Security-Policy without a violation', async ({ page }) => {
  test.setTimeout(90_000);
  const violations = await recordViolations(page);
  await page.goto(`${strict.origin}/embed.html?spec=${spec}`);
  await ready(page);
  expect(await page.evaluate(() => window.yarnlab!.stats()!.loops)).toBe(30);
  // a big build goes to the worker (worker-src 'self'), and the photo samples are fetched (connect-src 'self')
  expect(await page.evaluate(() => window.yarnlab!.load({ version: 1, kind: 'weft-knit', wales: 160, courses: 160, replicate: 'never', mesh: { samplesPerLoop: 8, radialSegments: 4 }, render: { lighting: 'ambient', fuzz: 'cutout' } }).then((s) => s.loops))).toBe(25600);
  expect((await page.evaluate(() => window.yarnlab!.samples())).length).toBeGreaterThan(0);
  expect(await violations()).toEqual([]);
});

test('<yarnlab-viewer> on a shop page whose policy refuses inline styles: no violation, the element sized and shown', async ({ page }) => {
  test.setTimeout(90_000);
  const violations = await recordViolations(page);
  await page.goto(`${strict.origin}/host.html`);
  await expect.poll(() => page.evaluate(() => (window as unknown as { shown: number | null }).shown), { timeout: 60_000 }).toBe(25);
  const box = await page.locator('yarnlab-viewer').boundingBox();
  expect([box?.width, box?.height]).toEqual([300, 150]);
  expect(await violations()).toEqual([]);
});

test('load() resolves, and data-state turns ready, only once the GPU has finished the frame (a fence, polled, not a blocking read-back)', async ({ page }) => {
  test.setTimeout(90_000);
  // the page's own WebGL calls, watched: every fence made, and the status each poll saw
  await page.addInitScript(() => {
    const log: string[] = ((window as unknown as { gpuLog: string[] }).gpuLog = []);
    const proto = WebGL2RenderingContext.prototype;
    const fenceSync = proto.fenceSync;
    const getSyncParameter = proto.getSyncParameter;
    const readPixels = proto.readPixels;
    proto.fenceSync = function (...a) {
      log.push('fence');
      return fenceSync.apply(this, a);
    };
    proto.getSyncParameter = function (...a) {
      const v = getSyncParameter.apply(this, a);
      log.push(v === this.SIGNALED ? 'signaled' : 'pending');
      return v;
    };
    proto.readPixels = function (this: WebGL2RenderingContext, ...a: unknown[]) {
      log.push('readPixels');
      return (readPixels as (...b: unknown[]) => void).apply(this, a);
    } as typeof readPixels;
  });
  await page.goto(`${VIEWER}/embed.html?spec=${spec}`);
  await ready(page);
  const log = await page.evaluate(async () => {
    const gpuLog = (window as unknown as { gpuLog: string[] }).gpuLog;
    gpuLog.length = 0;
    await window.yarnlab!.load({ version: 1, kind: 'weft-knit', wales: 40, courses: 40, replicate: 'never' });
    return [...gpuLog, document.documentElement.dataset.state];
  });
  expect(log[0]).toBe('fence');
  expect(log.filter((e) => e !== 'pending').slice(-2)).toEqual(['signaled', 'ready']);
  expect(log).not.toContain('readPixels');
});
