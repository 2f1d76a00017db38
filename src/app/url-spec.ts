/**
 * The spec in the address bar: `?spec=` (URL-encoded JSON), or `#spec=` for a long one. A woven
 * draft's spec (a WIF's matrix and yarn orders, a pattern's rows) easily runs to tens of kB, and
 * servers refuse request lines that long (Node's, behind `vite preview`, answers 431 above
 * 16 kB); a fragment never leaves the browser, so a long spec goes there. Both are read, the
 * query first.
 */
import type { FabricSpec } from '../fabric/spec-types';

/** Encoded specs up to this length go in the query (under the 8 kB request line most servers take). */
export const MAX_QUERY_SPEC_CHARS = 6000;

/** The raw spec text, or null when absent. URLSearchParams has already decoded it. */
export function specFromUrl(search: string = location.search, hash: string = location.hash): string | null {
  for (const part of [search, hash.replace(/^#/, '?')]) {
    const text = new URLSearchParams(part).get('spec');
    if (text !== null && text.trim() !== '') return text;
  }
  return null;
}

/** This page's address showing `spec`: in the query when it is short, else in the fragment. */
export function urlForSpec(spec: FabricSpec, base: string = location.href): string {
  const url = new URL(base);
  const json = JSON.stringify(spec);
  url.hash = '';
  url.searchParams.delete('spec');
  const short = new URLSearchParams({ spec: json }).toString();
  if (short.length <= MAX_QUERY_SPEC_CHARS) url.searchParams.set('spec', json);
  else url.hash = short;
  return url.toString();
}
