#!/usr/bin/env node
// The `yarnlab` command: runs the TypeScript CLI through tsx (installed with the package).
import { register } from 'tsx/esm/api';

register();
const { main } = await import('../src/cli/main.ts');
process.exitCode = await main(process.argv.slice(2));
