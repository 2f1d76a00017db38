/** Yarn appearances known to the page: the built-in procedural yarns (generated once, cached there). */
import { builtinAppearance } from '../image/procedural-yarn';
import type { YarnAppearance } from '../yarn/appearance';

export function resolveAppearance(id: string): YarnAppearance {
  return builtinAppearance(id);
}
