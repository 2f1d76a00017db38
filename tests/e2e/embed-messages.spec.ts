/**
 * embed.html driven from a shop's page on another origin by postMessage: messages are obeyed only
 * from the origins the page lists in `?origins=`, replies go to the asking origin, a bad spec is
 * answered with one sentence and the fabric shown stays. The shop pages are served by small HTTP
 * servers of this test on other ports of 127.0.0.1 (other origins than the viewer's preview server
 * at http://127.0.0.1:4173, as a shop's page is).
 */
import { createServer, type Server } from 'node:http';
import { expect, test, type Frame, type Page } from '@playwright/test';

const VIEWER = 'http://127.0.0.1:4173';
const small = (wales: number) => ({ version: 1, kind: 'weft-knit', wales, courses: 5 });

interface Reply {
  origin: string;
  data: { type: string; stats?: { loops: number }; message?: string };
}

/** A shop's server: GET /?q=<the viewer's query> answers a page holding the viewer in an iframe. */
function shopServer(): Promise<{ origin: string; server: Server }> {
  const server = createServer((req, res) => {
    const query = new URL(req.url ?? '/', 'http://shop').searchParams.get('q') ?? '';
    res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
    res.end(`<!doctype html><title>shop</title><iframe id="viewer" src="${VIEWER}/embed.html${query}" width="320" height="240"></iframe>
<script>window.replies = []; addEventListener('message', (e) => replies.push({ origin: e.origin, data: e.data }));</script>`);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve({ origin: `http://127.0.0.1:${(server.address() as { port: number }).port}`, server })));
}

let shop: { origin: string; server: Server };
let other: { origin: string; server: Server };
test.beforeAll(async () => {
  [shop, other] = await Promise.all([shopServer(), shopServer()]);
});
test.afterAll(() => {
  shop.server.close();
  other.server.close();
});

/** The shop page at `origin` with the viewer (`query` after embed.html), and the viewer's frame once it has drawn. */
async function shopPage(page: Page, origin: string, query: string): Promise<Frame> {
  await page.goto(`${origin}/?q=${encodeURIComponent(query)}`);
  const viewer = (): Frame | undefined => page.frames().find((f) => f.url().startsWith(`${VIEWER}/embed.html`));
  await expect.poll(() => viewer()?.url(), { timeout: 30_000 }).toContain('/embed.html');
  const frame = viewer()!;
  await frame.waitForFunction(() => document.documentElement.dataset.state === 'ready', null, { timeout: 60_000 });
  return frame;
}

const post = (page: Page, message: unknown) =>
  page.evaluate((m) => (document.getElementById('viewer') as HTMLIFrameElement).contentWindow!.postMessage(m, '*'), message);
const replies = (page: Page) => page.evaluate(() => (window as unknown as { replies: Reply[] }).replies);
const loops = (frame: Frame) => frame.evaluate(() => window.yarnlab!.stats()?.loops);

test('an allowed shop origin loads a fabric and gets the reply; a bad spec gets one sentence and the fabric stays', async ({ page }) => {
  test.setTimeout(120_000);
  const frame = await shopPage(page, shop.origin, `?origins=${shop.origin}`);
  await post(page, { type: 'yarnlab:load', spec: small(7) });
  await expect.poll(async () => (await replies(page)).map((r) => r.data.type)).toEqual(['yarnlab:loaded']);
  const [loaded] = await replies(page);
  expect(loaded.origin).toBe(VIEWER);
  expect(loaded.data.stats?.loops).toBe(35);
  expect(await loops(frame)).toBe(35);

  await post(page, { type: 'yarnlab:load', spec: { ...small(7), wales: 0 } });
  await expect.poll(async () => (await replies(page)).length).toBe(2);
  expect((await replies(page))[1].data).toEqual({ type: 'yarnlab:error', message: 'wales must be an integer 1–2000, got 0.' });
  expect(await loops(frame)).toBe(35);
});

test('a page on an origin the viewer was not told of cannot change the fabric, and hears nothing back', async ({ page }) => {
  test.setTimeout(120_000);
  const frame = await shopPage(page, other.origin, `?origins=${shop.origin}`);
  const before = await loops(frame);
  await post(page, { type: 'yarnlab:load', spec: small(7) });
  // The viewer's own origin is always obeyed: its own message, posted after the other page's,
  // is handled after it (one task queue), so once it is answered the other one has had its turn.
  const own = await frame.evaluate(
    (spec) =>
      new Promise<number | undefined>((resolve) => {
        addEventListener('message', (e) => {
          if (e.data?.type === 'yarnlab:loaded') resolve(e.data.stats?.loops);
        });
        postMessage({ type: 'yarnlab:load', spec }, location.origin);
      }),
    small(9),
  );
  expect(own).toBe(45);
  expect(before).not.toBe(35);
  expect(await loops(frame)).toBe(45);
  // Had the other page's message been obeyed, it would have been answered (loaded, or superseded).
  expect(await replies(page)).toEqual([]);
});
