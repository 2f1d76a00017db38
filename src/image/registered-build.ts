import { buildFabric as buildWith, type BuildOptions } from '../fabric/build';
import type { BuiltFabric } from '../fabric/built-fabric';
import type { FabricSpec } from '../fabric/spec-types';
import { appearanceById } from './appearance-registry';

export { INSTANCE_MATRIX_BYTES, releaseFabric } from '../fabric/build';

/**
 * buildFabric with the appearances registered in this process (built-in, samples, photos) as
 * the default resolver: the page, the CLI and the tests build through this, so fabric/ itself
 * imports no registry (issue 9 Part 1).
 */
export function buildFabric(spec: FabricSpec, options: Partial<BuildOptions> = {}): BuiltFabric {
  return buildWith(spec, { ...options, appearanceOf: options.appearanceOf ?? ((yarn) => appearanceById(yarn.appearance)) });
}
