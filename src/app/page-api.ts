/**
 * `window.yarnlab` (DESIGN.md "Page test API"): load(spec) resolves with the stats after the
 * first frame of that spec is rendered; stats() returns the stats of the fabric on screen.
 */
import type { FabricSpec, FabricStats } from '../fabric/spec-types';
import type { FabricController } from './fabric-controller';

export interface YarnlabPageApi {
  load(spec: unknown): Promise<FabricStats>;
  stats(): FabricStats | null;
  /** the normalized spec on screen. */
  spec(): FabricSpec | null;
}

declare global {
  interface Window {
    yarnlab?: YarnlabPageApi;
  }
}

export function installPageApi(controller: FabricController): YarnlabPageApi {
  const api: YarnlabPageApi = {
    load: (spec) => controller.load(spec),
    stats: () => controller.stats(),
    spec: () => (controller.current ? structuredClone(controller.current) : null),
  };
  window.yarnlab = api;
  return api;
}
