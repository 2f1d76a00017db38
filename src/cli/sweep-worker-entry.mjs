// A sweep worker thread's entry (parallel-sweeper.ts): a worker starts without the main
// thread's TypeScript loader, so it registers tsx itself, as bin/yarnlab.mjs does.
import { register } from 'tsx/esm/api';

register();
await import('./sweep-worker.ts');
