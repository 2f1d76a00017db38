/**
 * embed.html: the viewer without the panel (full-window canvas for iframes on shop pages).
 * Besides `window.yarnlab` and `?spec=`, a parent page can post
 * `{ type: 'yarnlab:load', spec }` and gets `{ type: 'yarnlab:loaded', stats }` or
 * `{ type: 'yarnlab:error', message }` back (with `superseded: true` when a newer spec replaced
 * it before it was shown), sent to its origin only. Messages are obeyed only from the viewer's
 * own origin and those listed in `?origins=` (embed-origins.ts). Large fabrics build in a
 * worker; #build-progress shows meanwhile.
 */
import { boot } from './boot';
import { BuildProgress } from './build-progress';
import { isSuperseded } from './fabric-controller';
import { installViewReset } from './view-reset';
import { originPolicy } from './embed-origins';

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const progress = new BuildProgress(document.getElementById('build-progress'));
const { controller, viewer } = boot(canvas, { onBuildProgress: (fraction) => progress.set(fraction) });
// the embed has no panel: its Reset view button shows over the canvas once the camera is moved
installViewReset(viewer, canvas);

const origins = originPolicy(location.origin, new URLSearchParams(location.search).get('origins'));
if (origins.ignored.length > 0) console.warn(`Yarnlab embed: ?origins= entries that are not origins are ignored: ${origins.ignored.join(', ')}.`);

window.addEventListener('message', (event: MessageEvent) => {
  if (!origins.allows(event.origin)) return;
  const data = event.data as { type?: unknown; spec?: unknown } | null;
  if (!data || data.type !== 'yarnlab:load') return;
  // (an opaque origin, let in only by "*", can be answered only with "*")
  const reply = (msg: unknown) => (event.source as Window | null)?.postMessage(msg, { targetOrigin: event.origin === 'null' ? '*' : event.origin });
  controller.load(data.spec).then(
    (stats) => reply({ type: 'yarnlab:loaded', stats }),
    (error: unknown) =>
      reply({ type: 'yarnlab:error', message: error instanceof Error ? error.message : String(error), ...(isSuperseded(error) ? { superseded: true } : {}) }),
  );
});
