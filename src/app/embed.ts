/**
 * embed.html: the viewer without the panel (full-window canvas for iframes on shop pages).
 * Its URL parameters are read by embed-params.ts, its postMessage API by embed-messages.ts (both
 * list what they take); messages are obeyed only from the viewer's own origin and those listed in
 * `?origins=` (embed-origins.ts), and answered to the asking origin only. `window.yarnlab` (the
 * page test API) works here as in the designer. Large fabrics build in a worker; #build-progress
 * shows meanwhile.
 */
import { defaultSpec } from '../fabric/spec';
import { setSpecValue } from '../fabric/spec-override';
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { boot, showFirst } from './boot';
import { BuildProgress } from './build-progress';
import { readRequest, type EmbedRequest } from './embed-messages';
import { originPolicy } from './embed-origins';
import { readEmbedParams, withRenderDefaults } from './embed-params';
import { isSuperseded } from './fabric-controller';
import { showMessage, userMessage } from './page-state';
import { installViewReset } from './view-reset';
import { fetchSpecText } from './spec-fetch';

const { params, problems } = readEmbedParams(location.search, location.href, location.hash);
for (const problem of problems) console.warn(`Yarnlab embed: ${problem}`);

/** A spec document (or its JSON text) with the URL's render defaults under its own render keys. */
function withDefaults(input: unknown): unknown {
  if (typeof input === 'string') {
    try {
      input = JSON.parse(input);
    } catch {
      return input; // the controller names where the JSON breaks
    }
  }
  return withRenderDefaults(input, params.render);
}

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const progress = new BuildProgress(document.getElementById('build-progress'));
const { controller, viewer } = boot(canvas, { onBuildProgress: (fraction) => progress.set(fraction) }, {}, {}, { firstLoad: false, readSpec: withDefaults });
// the embed has no panel: its Reset view button shows over the canvas once the camera is moved
installViewReset(viewer, canvas);
viewer.setControlsEnabled(params.controls);
const reducedMotion = (): boolean => typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
const autorotate = (on: boolean): void => viewer.setAutoRotate(on && !reducedMotion());
autorotate(params.autorotate);

const origins = originPolicy(location.origin, params.origins);
if (origins.ignored.length > 0) console.warn(`Yarnlab embed: ?origins= entries that are not origins are ignored: ${origins.ignored.join(', ')}.`);

/** The origin of the page around the frame where the browser tells it (Chromium, Safari; else the referrer's). */
function parentOrigin(): string | null {
  const ancestors = location.ancestorOrigins as DOMStringList | undefined;
  if (ancestors && ancestors.length > 0) return ancestors[0];
  try {
    return document.referrer ? new URL(document.referrer).origin : null;
  } catch {
    return null;
  }
}

/** An event the viewer sends unasked, to the page around it if that page is an allowed origin. */
function announce(message: unknown): void {
  if (window.parent === window) return;
  const origin = parentOrigin();
  if (origin === null) {
    for (const target of origins.targets) window.parent.postMessage(message, target);
  } else if (origins.allows(origin)) window.parent.postMessage(message, origin === 'null' ? '*' : origin);
}

const poster = params.poster === null ? null : Object.assign(document.createElement('img'), { id: 'poster', alt: '', src: params.poster });
if (poster) canvas.after(poster);

/**
 * Requests run in order where order matters: a set or view message changes the fabric as the
 * loads before it leave it (it waits for them), a screenshot shows what was asked for before it;
 * a load supersedes whatever is in flight (newest wins, the superseded one answers an error with
 * `superseded: true`).
 */
let tail: Promise<unknown> = Promise.resolve();

function settle<T>(promise: Promise<T>): Promise<T> {
  tail = promise.catch(() => undefined);
  return promise;
}

/** After the requests before it: `input` built from the spec on screen. */
function change(input: (current: FabricSpec) => unknown): Promise<FabricStats> {
  return settle(
    tail.then(() => {
      const current = controller.current;
      if (current === null) throw new Error('No fabric is shown yet; send yarnlab:load first.');
      return controller.load(input(current));
    }),
  );
}

/** A yarnlab:load from the page came first: the URL's own fabric (still being fetched, or lazy) is not shown over it. */
let loadedByPage = false;

async function start(): Promise<void> {
  if (loadedByPage) return;
  const sample = defaultSpec(REGISTERED_APPEARANCES);
  const withLook = { ...sample, render: { ...sample.render, ...params.render } };
  let first: unknown = withLook;
  try {
    if (params.spec !== null) first = withDefaults(params.spec);
    else if (params.src !== null) first = withDefaults(await fetchSpecText(params.src));
  } catch (error) {
    if (loadedByPage) return;
    // the src could not be fetched: the sample, with the sentence over it
    await settle(controller.load(withLook)).catch(() => undefined);
    controller.reportError(userMessage(error), error);
    announce({ type: 'yarnlab:error', message: userMessage(error) });
    return;
  }
  if (loadedByPage) return;
  const shown = settle(showFirst(controller, first));
  try {
    const stats = await shown;
    poster?.remove();
    // a parameter left out is said, but the fabric is fine: data-state stays ready
    if (problems.length > 0) showMessage(problems[0]);
    announce({ type: 'yarnlab:ready', stats });
  } catch (error) {
    poster?.remove();
    if (!isSuperseded(error)) announce({ type: 'yarnlab:error', message: userMessage(error) });
  }
}

if (params.loading === 'lazy' && typeof IntersectionObserver === 'function') {
  // nothing is built until the frame is on screen (the observer sees the top page's viewport);
  // meanwhile <html data-lazy="waiting"> says so
  document.documentElement.dataset.lazy = 'waiting';
  const seen = new IntersectionObserver((entries) => {
    if (!entries.some((e) => e.isIntersecting)) return;
    seen.disconnect();
    delete document.documentElement.dataset.lazy;
    void start();
  });
  seen.observe(canvas);
} else void start();

/** Obeys one request; resolves with the replies. */
async function handle(request: EmbedRequest): Promise<object[]> {
  const id = request.id;
  switch (request.type) {
    case 'yarnlab:load': {
      loadedByPage = true;
      const stats = await settle(controller.load(withDefaults(request.spec)));
      poster?.remove();
      return [{ type: 'yarnlab:ready', id, stats }, { type: 'yarnlab:loaded', id, stats }];
    }
    case 'yarnlab:set':
      return [{ type: 'yarnlab:ready', id, stats: await change((current) => setSpecValue(current, request.path, request.value, 'yarnlab:set')) }];
    case 'yarnlab:view': {
      const { view, lighting, background, controls, autorotate: spin, reset } = request;
      if (controls !== undefined) viewer.setControlsEnabled(controls);
      if (spin !== undefined) autorotate(spin);
      const render = Object.fromEntries(Object.entries({ view, lighting, background }).filter(([, v]) => v !== undefined));
      const stats = Object.keys(render).length > 0 ? await change((current) => ({ ...current, render: { ...current.render, ...render } })) : (await tail, controller.stats());
      if (reset) viewer.resetView();
      return [{ type: 'yarnlab:ready', id, stats }];
    }
    case 'yarnlab:screenshot': {
      await tail;
      return [{ type: 'yarnlab:screenshot', id, ...viewer.snapshot(request.width, request.height) }];
    }
  }
}

window.addEventListener('message', (event: MessageEvent) => {
  if (!origins.allows(event.origin)) return;
  const read = readRequest(event.data);
  if (read === null) return;
  // (an opaque origin, let in only by "*", can be answered only with "*")
  const reply = (msg: object) => {
    const clean = Object.fromEntries(Object.entries(msg).filter(([, v]) => v !== undefined)); // (no `id: undefined` when none was sent)
    (event.source as Window | null)?.postMessage(clean, { targetOrigin: event.origin === 'null' ? '*' : event.origin });
  };
  if ('error' in read) {
    reply({ type: 'yarnlab:error', id: read.id, message: read.error });
    return;
  }
  handle(read.request).then(
    (replies) => replies.forEach(reply),
    (error: unknown) => reply({ type: 'yarnlab:error', id: read.request.id, message: userMessage(error), ...(isSuperseded(error) ? { superseded: true } : {}) }),
  );
});
