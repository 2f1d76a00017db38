/**
 * embed.html: the viewer without the panel (full-window canvas for iframes on shop pages).
 * Besides `window.yarnlab` and `?spec=`, a parent page can post
 * `{ type: 'yarnlab:load', spec }` and gets `{ type: 'yarnlab:loaded', stats }` or
 * `{ type: 'yarnlab:error', message }` back (with `superseded: true` when a newer spec replaced
 * it before it was shown). Large fabrics build in a worker; #build-progress shows meanwhile.
 */
import { boot } from './boot';
import { BuildProgress } from './build-progress';
import { isSuperseded } from './fabric-controller';
import { installViewReset } from './view-reset';

const canvas = document.getElementById('viewport') as HTMLCanvasElement;
const progress = new BuildProgress(document.getElementById('build-progress'));
const { controller, viewer } = boot(canvas, { onBuildProgress: (fraction) => progress.set(fraction) });
// the embed has no panel: its Reset view button shows over the canvas once the camera is moved
installViewReset(viewer, canvas);

window.addEventListener('message', (event: MessageEvent) => {
  const data = event.data as { type?: unknown; spec?: unknown } | null;
  if (!data || data.type !== 'yarnlab:load') return;
  const reply = (msg: unknown) => (event.source as Window | null)?.postMessage(msg, { targetOrigin: event.origin || '*' });
  controller.load(data.spec).then(
    (stats) => reply({ type: 'yarnlab:loaded', stats }),
    (error: unknown) =>
      reply({ type: 'yarnlab:error', message: error instanceof Error ? error.message : String(error), ...(isSuperseded(error) ? { superseded: true } : {}) }),
  );
});
