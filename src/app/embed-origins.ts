/**
 * Which pages may drive an embedded viewer by postMessage: the viewer's own origin, and the
 * origins the embedding page lists in `?origins=` (comma-separated, e.g.
 * `origins=https://shop.example,https://www.shop.example`; `*` for any page). A message from any
 * other origin is ignored, so a page on another site cannot change the fabric a shop shows.
 */
export interface OriginPolicy {
  allows(origin: string): boolean;
  /** entries of `?origins=` that are not origins (left out, for a console warning). */
  ignored: string[];
  /** targetOrigins for an event the viewer sends unasked (to the page around it): the allowed ones, or "*". */
  targets: string[];
}

export function originPolicy(ownOrigin: string, param: string | null): OriginPolicy {
  const listed = new Set<string>();
  const ignored: string[] = [];
  let any = false;
  for (const entry of (param ?? '').split(',').map((e) => e.trim()).filter((e) => e.length > 0)) {
    if (entry === '*') {
      any = true;
      continue;
    }
    const origin = originOf(entry);
    if (origin === null) ignored.push(entry);
    else listed.add(origin);
  }
  // An opaque origin ("null": a file: page, a sandboxed frame) is never "the same" as another one.
  const own = ownOrigin === 'null' ? null : ownOrigin;
  const targets = any ? ['*'] : [...new Set([...(own === null ? [] : [own]), ...listed])];
  return { allows: (origin) => any || (origin !== 'null' && (origin === own || listed.has(origin))), ignored, targets };
}

function originOf(entry: string): string | null {
  try {
    const origin = new URL(entry).origin;
    return origin === 'null' ? null : origin;
  } catch {
    return null;
  }
}
