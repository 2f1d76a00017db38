/**
 * Shared start-up of both pages: viewer on the canvas, controller, photo controller (samples
 * named by a spec are analysed in the worker before it is built), the woven files (WIF drafts,
 * pattern images), page API, and the first fabric: `?spec=` (or `#spec=`, url-spec.ts) when
 * given (an invalid one shows its message over the default sample). A link pasted into the
 * address bar that changes only `#spec=` loads its spec without a reload.
 */
import { defaultSpec } from '../fabric/spec';
import { REGISTERED_APPEARANCES } from '../image/appearance-registry';
import { FabricViewer } from '../render/fabric-viewer';
import { resolveAppearance } from './appearances';
import { FabricController, isSuperseded } from './fabric-controller';
import type { ControllerHooks } from './fabric-controller';
import { installPageApi } from './page-api';
import { setPageState, userMessage } from './page-state';
import { PhotoController } from './photo-controller';
import type { PhotoHooks } from './photo-controller';
import { specFromUrl } from './url-spec';
import type { FabricStats } from '../fabric/spec-types';
import { DraftController } from './woven-files';
import type { DraftHooks } from './woven-files';

export interface Booted {
  viewer: FabricViewer;
  controller: FabricController;
  photos: PhotoController;
  drafts: DraftController;
}

export interface BootOptions {
  /** false: nothing is loaded yet (the embed loads later: a lazy frame, a spec fetched from `src`). */
  firstLoad?: boolean;
  /** the spec to load for the text of `?spec=` / `#spec=` (default: the text itself). */
  readSpec?: (text: string) => unknown;
}

export function boot(canvas: HTMLCanvasElement, hooks: ControllerHooks = {}, photoHooks: PhotoHooks = {}, draftHooks: DraftHooks = {}, options: BootOptions = {}): Booted {
  setPageState('loading');
  const viewer = new FabricViewer(canvas, resolveAppearance);
  const controller = new FabricController(viewer, hooks);
  const photos = new PhotoController(controller, viewer, photoHooks);
  controller.setAppearanceLoader((ids) => photos.ensureAppearances(ids));
  const drafts = new DraftController(controller, draftHooks);
  installPageApi(controller, viewer, photos, drafts);
  const read = options.readSpec ?? ((text: string) => text);
  const fromUrl = specFromUrl();
  if (options.firstLoad !== false) showFirst(controller, fromUrl === null ? null : read(fromUrl)).catch(() => undefined);
  window.addEventListener('resize', () => viewer.fitToSize());
  // (replaceState, which keeps the address bar in step, fires no hashchange)
  window.addEventListener('hashchange', () => {
    const text = specFromUrl();
    if (text !== null) controller.load(read(text)).catch(() => undefined); // errors are shown in #message
  });
  return { viewer, controller, photos, drafts };
}

/**
 * The first fabric: `input` (the page's own spec; null: the built-in sample). When it is invalid
 * the sample is shown and its message put back up (not when a newer load() replaced it: that one
 * owns the screen now); the promise rejects with its error either way.
 */
export async function showFirst(controller: FabricController, input: unknown): Promise<FabricStats> {
  try {
    return await controller.load(input ?? defaultSpec(REGISTERED_APPEARANCES));
  } catch (error) {
    if (input !== null && !isSuperseded(error)) {
      await controller.load(defaultSpec(REGISTERED_APPEARANCES)).catch(() => undefined);
      controller.reportError(userMessage(error), error);
    }
    throw error;
  }
}
