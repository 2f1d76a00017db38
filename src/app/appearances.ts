/** Yarn appearances known to the page: the built-in procedural yarns (generated once, cached there). */
import { appearanceById } from '../image/appearance-registry';
import type { YarnAppearance } from '../yarn/appearance';

export function resolveAppearance(id: string): YarnAppearance {
  return appearanceById(id);
}
