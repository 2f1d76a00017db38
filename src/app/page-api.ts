/**
 * `window.yarnlab` (DESIGN.md "Page test API"): load(spec) resolves with the stats after the
 * first frame of that spec is rendered; stats() returns the stats of the fabric on screen.
 */
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import type { FabricViewer } from '../render/fabric-viewer';
import type { FabricController } from './fabric-controller';

export interface YarnlabPageApi {
  load(spec: unknown): Promise<FabricStats>;
  stats(): FabricStats | null;
  /** the normalized spec on screen. */
  spec(): FabricSpec | null;
  /** GPU resources held by the renderer (tests check that rebuilds dispose what they replace). */
  renderInfo(): RenderInfo;
}

export interface RenderInfo {
  geometries: number;
  textures: number;
  programs: number;
  frames: number;
}

declare global {
  interface Window {
    yarnlab?: YarnlabPageApi;
  }
}

export function installPageApi(controller: FabricController, viewer: FabricViewer): YarnlabPageApi {
  const api: YarnlabPageApi = {
    load: (spec) => controller.load(spec),
    stats: () => controller.stats(),
    spec: () => (controller.current ? structuredClone(controller.current) : null),
    renderInfo: () => {
      const info = viewer.renderer.info;
      return { geometries: info.memory.geometries, textures: info.memory.textures, programs: info.programs?.length ?? 0, frames: viewer.frames };
    },
  };
  window.yarnlab = api;
  return api;
}
