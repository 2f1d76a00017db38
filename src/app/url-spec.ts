/** `?spec=` (URL-encoded JSON) in and out of the address bar. */
import type { FabricSpec } from '../fabric/spec-types';

/** The raw `?spec=` text, or null when absent. URLSearchParams has already decoded it. */
export function specFromUrl(search: string = location.search): string | null {
  const text = new URLSearchParams(search).get('spec');
  return text === null || text.trim() === '' ? null : text;
}

export function urlForSpec(spec: FabricSpec, base: string = location.href): string {
  const url = new URL(base);
  url.searchParams.set('spec', JSON.stringify(spec));
  return url.toString();
}
