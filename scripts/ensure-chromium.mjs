#!/usr/bin/env node
// Browser tests drive the system Chromium (DESIGN.md "Environment facts": no browser downloads).
// Installs it with apt when running as root, otherwise says how and exits 1.
import { existsSync } from 'node:fs';
import { spawnSync } from 'node:child_process';

const CHROMIUM = '/usr/bin/chromium';

if (existsSync(CHROMIUM)) process.exit(0);

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
if (!isRoot) {
  console.error(`${CHROMIUM} is missing: install it with "sudo apt-get update && sudo apt-get install -y chromium".`);
  process.exit(1);
}

console.log(`${CHROMIUM} is missing: installing the Debian package "chromium".`);
const run = (args) => spawnSync('apt-get', args, { stdio: 'inherit', env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
if (run(['update']).status !== 0 || run(['install', '-y', 'chromium']).status !== 0 || !existsSync(CHROMIUM)) {
  console.error('apt-get could not install chromium; install it by hand and run the tests again.');
  process.exit(1);
}
