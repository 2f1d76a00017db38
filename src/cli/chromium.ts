import { existsSync } from 'node:fs';
import { UsageError } from './cli-error';

/** Debian's Chromium; browser downloads are not possible on our machines (DESIGN.md). */
export const CHROMIUM_PATH = process.env.YARNLAB_CHROMIUM ?? '/usr/bin/chromium';

/** WebGL2 through SwiftShader, no network chatter, root-safe. */
export const CHROMIUM_ARGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--hide-scrollbars',
  '--mute-audio',
];

export function requireChromium(): string {
  if (!existsSync(CHROMIUM_PATH)) {
    throw new UsageError(`Chromium is not installed at ${CHROMIUM_PATH}; install it with "apt-get install -y chromium" (as root) or set YARNLAB_CHROMIUM.`);
  }
  return CHROMIUM_PATH;
}
