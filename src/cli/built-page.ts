import { existsSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';

/** The package root (this file is src/cli/built-page.ts). */
export const PACKAGE_ROOT = resolve(import.meta.dirname, '..', '..');
const DIST = join(PACKAGE_ROOT, 'dist');

function newestMtime(dir: string): number {
  let newest = 0;
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const p = join(dir, entry.name);
    newest = Math.max(newest, entry.isDirectory() ? newestMtime(p) : statSync(p).mtimeMs);
  }
  return newest;
}

/**
 * The built page folder (vite build → dist/). Built on first use, and rebuilt when a source file
 * is newer than the build, so `yarnlab render` never shows a stale page.
 */
export async function ensureBuiltPage(log: (line: string) => void): Promise<string> {
  const marker = join(DIST, 'embed.html');
  const sources = [join(PACKAGE_ROOT, 'src'), join(PACKAGE_ROOT, 'public')].filter(existsSync);
  const fresh =
    existsSync(marker) &&
    sources.every((d) => newestMtime(d) <= statSync(marker).mtimeMs) &&
    ['index.html', 'embed.html'].every((f) => statSync(join(PACKAGE_ROOT, f)).mtimeMs <= statSync(marker).mtimeMs);
  if (!fresh) {
    log('building the page (vite build) …');
    const { build } = await import('vite');
    await build({ root: PACKAGE_ROOT, logLevel: 'warn', configFile: join(PACKAGE_ROOT, 'vite.config.ts') });
  }
  return DIST;
}
