import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    environment: 'node',
    include: ['tests/unit/**/*.test.ts'],
    setupFiles: ['tests/unit/setup.ts'],
    testTimeout: 60_000,
    // vitest's default leaves one core idle: on the two-core CI machine that is one worker for the
    // whole suite; two keep both busy (the suite is mostly computation, not waiting)
    maxWorkers: Math.max(2, availableParallelism() - 1),
  },
});
