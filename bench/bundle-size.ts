/**
 * What a page makes the browser download before its first frame: the JavaScript its HTML loads
 * (module scripts and modulepreloads) and everything those import statically, raw and gzipped
 * (level 9, as a server's gzip roughly does). Workers and dynamic imports load later, when a large
 * build or a photo needs them, and are listed apart. Issue 13: the embed's JavaScript ≤ 250 KB gzipped.
 */
import { existsSync, readFileSync } from 'node:fs';
import { basename, dirname, join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';

export const EMBED_GZIP_LIMIT = 250_000;

export interface BundleRow {
  /** the page (or script) measured, relative to dist/. */
  page: string;
  files: string[];
  jsBytes: number;
  jsGzipBytes: number;
  /** the JavaScript it loads later (workers, dynamic imports), gzipped. */
  laterGzipBytes: number;
  limitGzipBytes: number | null;
}

const gz = (bytes: Buffer): number => gzipSync(bytes, { level: 9 }).length;

/** Static imports of a built module (`import … from "./x.js"`, `import "./x.js"`, `export … from`), as files. */
function staticImports(file: string, code: string): string[] {
  const out: string[] = [];
  for (const m of code.matchAll(/(?:^|[;\s}])(?:import|export)\s*(?:[\w*{}\s,$]+from\s*)?["'`](\.{1,2}\/[^"'`]+\.js)["'`]/g)) out.push(join(dirname(file), m[1]));
  return out;
}

/** Files a built module loads later: dynamic imports and workers (`new URL("…js", import.meta.url)`). */
function laterImports(file: string, code: string, dist: string): string[] {
  const out: string[] = [];
  for (const m of code.matchAll(/import\(\s*["'`](\.{1,2}\/[^"'`]+\.js)["'`]\s*\)/g)) out.push(join(dirname(file), m[1]));
  for (const m of code.matchAll(/new URL\(\s*["'`]([^"'`]+\.js)["'`]\s*,\s*import\.meta\.url\s*\)/g)) out.push(m[1].startsWith('/') ? join(dist, m[1]) : join(dirname(file), m[1]));
  return out;
}

export function measureEntry(dist: string, entry: string): BundleRow {
  const roots: string[] = [];
  if (entry.endsWith('.html')) {
    const html = readFileSync(join(dist, entry), 'utf8');
    for (const m of html.matchAll(/<(?:script[^>]*\bsrc|link[^>]*rel="modulepreload"[^>]*\bhref)="([^"]+\.js)"/g)) roots.push(join(dist, m[1]));
  } else roots.push(join(dist, entry));
  const seen = new Set<string>();
  const later = new Set<string>();
  const visit = (file: string): void => {
    if (seen.has(file) || !existsSync(file)) return;
    seen.add(file);
    const code = readFileSync(file, 'utf8');
    for (const f of laterImports(file, code, dist)) later.add(f);
    for (const f of staticImports(file, code)) visit(f);
  };
  roots.forEach(visit);
  const files = [...seen];
  const sizes = files.map((f) => readFileSync(f));
  const laterFiles = [...later].filter((f) => !seen.has(f) && existsSync(f));
  return {
    page: entry,
    files: files.map((f) => relative(dist, f)),
    jsBytes: sizes.reduce((s, b) => s + b.length, 0),
    jsGzipBytes: sizes.reduce((s, b) => s + gz(b), 0),
    laterGzipBytes: laterFiles.reduce((s, f) => s + gz(readFileSync(f)), 0),
    limitGzipBytes: entry === 'embed.html' ? EMBED_GZIP_LIMIT : null,
  };
}

export function runBundleBench(dist: string): BundleRow[] {
  return ['embed.html', 'index.html', 'yarnlab-viewer.js'].map((entry) => measureEntry(dist, entry));
}

export function printBundleBench(rows: BundleRow[]): void {
  process.stdout.write('\nJavaScript a page loads before its first frame (static imports), gzipped -9; "later": workers and dynamic imports.\n');
  for (const r of rows) {
    const kb = (n: number): string => `${(n / 1000).toFixed(1)} KB`;
    const limit = r.limitGzipBytes === null ? '' : `  (limit ${kb(r.limitGzipBytes)}: ${r.jsGzipBytes <= r.limitGzipBytes ? 'met' : 'OVER'})`;
    process.stdout.write(`${basename(r.page).padEnd(18)} ${kb(r.jsGzipBytes).padStart(9)} gzip, ${kb(r.jsBytes).padStart(9)} raw, ${r.files.length} file(s); later ${kb(r.laterGzipBytes)}${limit}\n`);
  }
}
