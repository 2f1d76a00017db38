/**
 * Shared start-up of both pages: viewer on the canvas, controller, page API, and the first
 * fabric: `?spec=` when given (an invalid one shows its message over the default sample).
 */
import { DEFAULT_SPEC } from '../fabric/spec';
import { FabricViewer } from '../render/fabric-viewer';
import { resolveAppearance } from './appearances';
import { FabricController } from './fabric-controller';
import type { ControllerHooks } from './fabric-controller';
import { installPageApi } from './page-api';
import { setPageState, userMessage } from './page-state';
import { specFromUrl } from './url-spec';

export interface Booted {
  viewer: FabricViewer;
  controller: FabricController;
}

export function boot(canvas: HTMLCanvasElement, hooks: ControllerHooks = {}): Booted {
  setPageState('loading');
  const viewer = new FabricViewer(canvas, resolveAppearance);
  const controller = new FabricController(viewer, hooks);
  installPageApi(controller, viewer);
  const fromUrl = specFromUrl();
  const first = fromUrl ?? DEFAULT_SPEC;
  controller.load(first).catch(async (error: unknown) => {
    // the URL's spec was invalid: show the sample, then put its message back up.
    if (fromUrl === null) return;
    await controller.load(DEFAULT_SPEC).catch(() => undefined);
    controller.reportError(userMessage(error));
  });
  window.addEventListener('resize', () => {
    if (viewer.resize()) viewer.requestRender();
  });
  return { viewer, controller };
}
