// `npm ci` / `npm install` (prepare): also link the package's own `yarnlab` bin into
// node_modules/.bin, so scripts that call node_modules/.bin/yarnlab work as `npx yarnlab` does.
import { existsSync, lstatSync, mkdirSync, symlinkSync, unlinkSync } from 'node:fs';
import { join, resolve } from 'node:path';

const root = resolve(import.meta.dirname, '..');
const binDir = join(root, 'node_modules', '.bin');
const link = join(binDir, 'yarnlab');
if (existsSync(join(root, 'node_modules'))) {
  mkdirSync(binDir, { recursive: true });
  try {
    if (lstatSync(link)) unlinkSync(link);
  } catch {
    // no previous link
  }
  symlinkSync('../../bin/yarnlab.mjs', link);
}
