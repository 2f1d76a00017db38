/**
 * embed.html driven from a shop's page on another origin by postMessage: messages are obeyed only
 * from the origins the page lists in `?origins=`, replies go to the asking origin, a bad spec is
 * answered with one sentence and the fabric shown stays. The shop pages are served by small HTTP
 * servers of this test on other ports of 127.0.0.1 (other origins than the viewer's preview server
 * at http://127.0.0.1:4173, as a shop's page is).
 */
import { createServer, type Server } from 'node:http';
import { expect, test, type Frame, type Page } from '@playwright/test';
import { PNG } from 'pngjs';

const VIEWER = 'http://127.0.0.1:4173';
const small = (wales: number) => ({ version: 1, kind: 'weft-knit', wales, courses: 5 });

interface Reply {
  origin: string;
  data: { type: string; stats?: { loops: number }; message?: string };
}

const LISTEN = `<script>window.replies = []; addEventListener('message', (e) => replies.push({ origin: e.origin, data: e.data }));</script>`;

/**
 * A shop's server. GET /?q=<the viewer's query> answers a page holding the viewer in an iframe
 * (with &below=1: under a screen-high block, out of view); GET /element?html=<markup> a page
 * that includes the viewer's element script and holds the markup.
 */
function shopServer(): Promise<{ origin: string; server: Server }> {
  const server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://shop');
    res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' });
    if (url.pathname === '/element') {
      // (the page's own names before and after the script: it must add none but the element; a
      // name it declared at the top level would make the page's own `let e` a SyntaxError)
      res.end(`<!doctype html><title>shop</title><script>window.before = Object.getOwnPropertyNames(window);</script>
<script src="${VIEWER}/yarnlab-viewer.js"></script><script>let e = 1, t = 2, n = 3, r = 4, i = 5, a = 6;
window.added = Object.getOwnPropertyNames(window).filter((name) => !before.includes(name));</script>${url.searchParams.get('html') ?? ''}`);
      return;
    }
    const query = url.searchParams.get('q') ?? '';
    const spacer = url.searchParams.get('below') ? '<div id="spacer" style="height: 3000px"></div>' : '';
    res.end(`<!doctype html><title>shop</title>${spacer}<iframe id="viewer" src="${VIEWER}/embed.html${query}" width="320" height="240"></iframe>${LISTEN}`);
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
  // the viewer tells an allowed page when its first fabric is shown
  await expect.poll(async () => (await replies(page)).map((r) => r.data.type)).toEqual(['yarnlab:ready']);
  await post(page, { type: 'yarnlab:load', spec: small(7), id: 'a' });
  await expect.poll(async () => (await replies(page)).map((r) => r.data.type)).toEqual(['yarnlab:ready', 'yarnlab:ready', 'yarnlab:loaded']);
  const [, ready, loaded] = await replies(page);
  expect(ready.origin).toBe(VIEWER);
  expect(ready.data).toMatchObject({ id: 'a', stats: { loops: 35 } });
  expect(loaded.data).toMatchObject({ id: 'a', stats: { loops: 35 } });
  expect(await loops(frame)).toBe(35);

  await post(page, { type: 'yarnlab:load', spec: { ...small(7), wales: 0 } });
  await expect.poll(async () => (await replies(page)).length).toBe(4);
  expect((await replies(page))[3].data).toEqual({ type: 'yarnlab:error', message: 'wales must be an integer 1–2000, got 0.' });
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
          if (e.data?.type === 'yarnlab:ready') resolve(e.data.stats?.loops);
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

test('set, view and screenshot messages; unknown, malformed and oversize ones get one sentence and the fabric stays', async ({ page }) => {
  test.setTimeout(150_000);
  const frame = await shopPage(page, shop.origin, `?origins=${shop.origin}`);
  await expect.poll(async () => (await replies(page)).length).toBe(1);
  const ask = async (message: object): Promise<Reply['data'] & { dataUrl?: string; width?: number; height?: number }> => {
    const before = (await replies(page)).length;
    await post(page, message);
    await expect.poll(async () => (await replies(page)).length, { timeout: 60_000 }).toBeGreaterThan(before);
    return (await replies(page))[before].data;
  };
  await ask({ type: 'yarnlab:load', spec: small(6) });
  await expect.poll(async () => (await replies(page)).length).toBe(3); // ready + loaded
  // a colour from the shop's swatch
  expect(await ask({ type: 'yarnlab:set', id: 1, path: 'yarns[0].color', value: '#aa3322' })).toMatchObject({ type: 'yarnlab:ready', id: 1, stats: { loops: 30 } });
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.yarns[0].color)).toBe('#aa3322');
  expect(await ask({ type: 'yarnlab:view', view: 'iso', background: '#ffffff' })).toMatchObject({ type: 'yarnlab:ready' });
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.render)).toMatchObject({ view: 'iso', background: '#ffffff' });
  const shot = await ask({ type: 'yarnlab:screenshot', id: 'shot', width: 200 });
  expect(shot).toMatchObject({ type: 'yarnlab:screenshot', id: 'shot', width: 200, height: 150 });
  expect(shot.dataUrl).toMatch(/^data:image\/png;base64,/);
  const png = Buffer.from(shot.dataUrl!.split(',')[1], 'base64');
  expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([200, 150]);

  const huge = { ...small(6), pad: 'x'.repeat(4_000_000) };
  const errors: [object, string][] = [
    [{ type: 'yarnlab:zoom' }, 'The viewer does not know the message type "yarnlab:zoom"; it takes yarnlab:load, yarnlab:set, yarnlab:view, yarnlab:screenshot.'],
    [{ type: 'yarnlab:set', path: 'yarns[0].colour', value: '#000000' }, 'yarns[0].colour is not a known key (known: id, model, coreDiameter, flatness, fuzzWidth, appearance, color, plies).'],
    [{ type: 'yarnlab:set', path: 'yarns[0].color', value: 'red' }, 'yarns[0].color must be a hex colour like "#ffffff", got "red".'],
    [{ type: 'yarnlab:view', view: 'top' }, 'The view must be front, back, side or iso, got "top".'],
    [{ type: 'yarnlab:load', spec: '{"version": 1,' }, ''],
    [{ type: 'yarnlab:load', spec: huge }, `The spec is ${JSON.stringify(huge).length.toLocaleString('en-US')} characters of JSON, over the 4,000,000 a message may carry.`],
  ];
  for (const [message, sentence] of errors) {
    const reply = await ask(message);
    expect(reply.type, JSON.stringify(message).slice(0, 80)).toBe('yarnlab:error');
    if (sentence) expect(reply.message).toBe(sentence);
    else expect(reply.message).toMatch(/^The spec is not valid JSON: .*\.$/);
  }
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.yarns[0].color)).toBe('#aa3322');
  expect(await loops(frame)).toBe(30);
  // messages that are not the viewer's are none of its business: no reply
  const count = (await replies(page)).length;
  await post(page, { hello: 'world' });
  await post(page, 'yarnlab:load');
  await ask({ type: 'yarnlab:view', reset: true });
  expect((await replies(page)).length).toBe(count + 1);
});

test('URL parameters: a base64url spec with its view, lighting and background; a spec file from src; a src that 404s is one sentence over the sample', async ({ page }) => {
  test.setTimeout(150_000);
  const spec = Buffer.from(JSON.stringify(small(8))).toString('base64url');
  let frame = await shopPage(page, shop.origin, `?spec=${spec}&view=side&lighting=ambient&background=%23f0ece4&controls=0`);
  expect(await loops(frame)).toBe(40);
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.render)).toMatchObject({ view: 'side', lighting: 'ambient', background: '#f0ece4' });
  expect(await frame.evaluate(() => document.getElementById('message')!.hidden)).toBe(true);
  // controls=0: a drag over the fabric does not turn the camera (the Reset view button, shown once it moves, stays hidden)
  const drag = async () => {
    const box = (await page.locator('#viewer').boundingBox())!;
    await page.mouse.move(box.x + 160, box.y + 120);
    await page.mouse.down();
    await page.mouse.move(box.x + 260, box.y + 150, { steps: 5 });
    await page.mouse.up();
  };
  await drag();
  await page.waitForTimeout(300);
  expect(await frame.evaluate(() => document.getElementById('view-reset')!.hidden)).toBe(true);
  // (and with controls the same drag does)
  frame = await shopPage(page, shop.origin, `?spec=${spec}`);
  await drag();
  await expect.poll(() => frame.evaluate(() => document.getElementById('view-reset')!.hidden), { timeout: 30_000 }).toBe(false);

  // autorotate: the camera turns on its own, frame after frame
  frame = await shopPage(page, shop.origin, `?spec=${spec}&autorotate`);
  const frames = await frame.evaluate(() => window.yarnlab!.renderInfo().frames);
  // (a frame of software GL on a loaded machine can take a second or more: the poll waits for frames, not for a time)
  await expect.poll(() => frame.evaluate(() => window.yarnlab!.renderInfo().frames), { timeout: 30_000 }).toBeGreaterThan(frames + 3);

  // a parameter it cannot read is said over the fabric, which is fine: data-state is ready
  frame = await shopPage(page, shop.origin, `?spec=${spec}&view=top&lighting=ambient`);
  expect(await frame.evaluate(() => [document.getElementById('message')!.textContent, window.yarnlab!.spec()!.render.lighting])).toEqual(['The view parameter must be front, back, side or iso, got "top".', 'ambient']);

  frame = await shopPage(page, shop.origin, '?src=specs/cable-sweater.json&view=iso');
  expect(await frame.evaluate(() => [window.yarnlab!.stats()!.loops, window.yarnlab!.spec()!.render.view])).toEqual([320, 'front']); // the file's own view wins

  await page.goto(`${shop.origin}/?q=${encodeURIComponent(`?src=specs/missing.json&origins=${shop.origin}`)}`);
  await expect.poll(async () => (await replies(page)).map((r) => r.data.type), { timeout: 60_000 }).toEqual(['yarnlab:error']);
  expect((await replies(page))[0].data.message).toBe(`The spec file ${VIEWER}/specs/missing.json could not be loaded: the server answered 404 Not Found.`);
  frame = page.frames().find((f) => f.url().startsWith(`${VIEWER}/embed.html`))!;
  await expect.poll(() => frame.evaluate(() => window.yarnlab!.stats()?.loops ?? null)).toBe(16 * 12);
  expect(await frame.evaluate(() => document.getElementById('message')!.textContent)).toBe((await replies(page))[0].data.message);
});

test('loading=lazy builds nothing until the frame is scrolled into view', async ({ page }) => {
  test.setTimeout(120_000);
  // (a poster: a 1 × 1 PNG, shown until the first frame)
  const poster = `data:image/png;base64,${PNG.sync.write(Object.assign(new PNG({ width: 1, height: 1 }), { data: Buffer.from([200, 40, 40, 255]) })).toString('base64')}`;
  await page.goto(`${shop.origin}/?below=1&q=${encodeURIComponent(`?loading=lazy&origins=${shop.origin}&poster=${encodeURIComponent(poster)}`)}`);
  const viewer = (): Frame | undefined => page.frames().find((f) => f.url().startsWith(`${VIEWER}/embed.html`));
  await expect.poll(() => viewer()?.url(), { timeout: 30_000 }).toContain('/embed.html');
  const frame = viewer()!;
  await frame.waitForFunction(() => window.yarnlab !== undefined);
  expect(await frame.evaluate(() => document.documentElement.dataset.lazy)).toBe('waiting');
  await page.waitForTimeout(3000); // (an eager frame has drawn the sample by now)
  expect(await frame.evaluate(() => [window.yarnlab!.stats(), window.yarnlab!.renderInfo().frames, document.documentElement.dataset.lazy])).toEqual([null, 0, 'waiting']);
  expect(await frame.evaluate(() => (document.getElementById('poster') as HTMLImageElement | null)?.complete)).toBe(true);
  await page.evaluate(() => document.getElementById('viewer')!.scrollIntoView());
  await frame.waitForFunction(() => document.documentElement.dataset.state === 'ready', null, { timeout: 60_000 });
  expect(await frame.evaluate(() => document.getElementById('poster'))).toBeNull();
  expect(await frame.evaluate(() => window.yarnlab!.stats()!.loops)).toBe(16 * 12);
});

test('<yarnlab-viewer>: one script and one element; its methods and events; removing it frees the frame', async ({ page }) => {
  test.setTimeout(150_000);
  const html = `<yarnlab-viewer id="v" spec='${JSON.stringify(small(5))}' view="iso" style="width: 320px; height: 240px"></yarnlab-viewer>
<script>window.events = []; const v = document.getElementById('v');
for (const t of ['yarnlab:ready', 'yarnlab:error']) v.addEventListener(t, (e) => events.push([t, e.detail]));</script>`;
  const pageErrors: string[] = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(`${shop.origin}/element?html=${encodeURIComponent(html)}`);
  type Events = [string, { stats?: { loops: number }; message?: string }][];
  const events = () => page.evaluate(() => (window as unknown as { events: Events }).events);
  await expect.poll(async () => (await events()).length, { timeout: 60_000 }).toBe(1);
  expect((await events())[0]).toEqual(['yarnlab:ready', { stats: expect.objectContaining({ loops: 25 }) }]);
  // nothing of the viewer leaks into the page: no globals but the element, no styles
  expect(await page.evaluate(() => [(window as unknown as { added: string[] }).added, document.styleSheets.length, !!customElements.get('yarnlab-viewer')])).toEqual([['before'], 0, true]);

  const frame = page.frames().find((f) => f.url().startsWith(`${VIEWER}/embed.html`))!;
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.render.view)).toBe('iso');
  type El = HTMLElement & { set(p: string, v: unknown): Promise<{ loops: number }>; load(s: unknown): Promise<{ loops: number }>; screenshot(o?: object): Promise<string> };
  const stats = await page.evaluate(() => (document.getElementById('v') as El).set('yarns[0].color', '#3355aa'));
  expect(stats.loops).toBe(25);
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.yarns[0].color)).toBe('#3355aa');
  expect(await page.evaluate(() => (document.getElementById('v') as El).load({ version: 1, kind: 'weft-knit', wales: 0 }).catch((e: Error) => e.message))).toBe('wales must be an integer 1–2000, got 0.');
  expect((await events()).at(-1)).toEqual(['yarnlab:error', { message: 'wales must be an integer 1–2000, got 0.' }]);
  expect(await page.evaluate(() => (document.getElementById('v') as El).screenshot())).toMatch(/^data:image\/png;base64,/);
  // an attribute change reaches the frame without reloading it
  await page.evaluate(() => document.getElementById('v')!.setAttribute('view', 'side'));
  await expect.poll(() => frame.evaluate(() => window.yarnlab!.spec()!.render.view)).toBe('side');
  expect(await frame.evaluate(() => window.yarnlab!.spec()!.yarns[0].color)).toBe('#3355aa');
  // a new spec attribute (here as base64url) is loaded into the same frame
  await page.evaluate((b64) => document.getElementById('v')!.setAttribute('spec', b64), Buffer.from(JSON.stringify(small(4))).toString('base64url'));
  await expect.poll(() => frame.evaluate(() => window.yarnlab!.stats()?.loops)).toBe(20);

  await page.evaluate(() => document.getElementById('v')!.remove());
  await expect.poll(() => page.frames().length).toBe(1);
  expect(pageErrors).toEqual([]);
});

test('the viewer fills its frame, and its drawing buffer follows a new device pixel ratio', async ({ page }) => {
  test.setTimeout(90_000);
  await page.goto(`${VIEWER}/embed.html?spec=${Buffer.from(JSON.stringify(small(5))).toString('base64url')}`);
  await page.waitForFunction(() => document.documentElement.dataset.state === 'ready', null, { timeout: 60_000 });
  const size = () => page.evaluate(() => { const c = document.getElementById('viewport') as HTMLCanvasElement; return [c.width, c.height, c.clientWidth, c.clientHeight]; });
  expect(await size()).toEqual([480, 360, 480, 360]);
  const frames = await page.evaluate(() => window.yarnlab!.renderInfo().frames);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setDeviceMetricsOverride', { width: 480, height: 360, deviceScaleFactor: 2, mobile: false });
  // (the emulated change fires neither the resolution media query nor a resize, as a page zoom does: the test fires the resize)
  await page.evaluate(() => dispatchEvent(new Event('resize')));
  await expect.poll(size).toEqual([960, 720, 480, 360]);
  await expect.poll(() => page.evaluate(() => window.yarnlab!.renderInfo().frames)).toBeGreaterThan(frames);
});
