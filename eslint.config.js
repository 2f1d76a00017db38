import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

export default tseslint.config(
  { ignores: ['dist/**', 'node_modules/**', 'scripts/tmp/**', 'test-results/**', 'playwright-report/**', 'out/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // Design rule: three.js lives only in src/render and src/app.
    files: ['src/**/*.ts'],
    ignores: ['src/render/**', 'src/app/**'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [{ group: ['three', 'three/*'], message: 'three is imported only in src/render and src/app.' }] }],
    },
  },
  ...[
    // Design rules (DESIGN.md "Fabric families"): fabric/ is pure — no registry (image/), page,
    // renderer or CLI — and the families never import each other.
    { files: ['src/fabric/**/*.ts'], also: [] },
    { files: ['src/fabric/weft-knit/**/*.ts'], also: ['**/warp-knit/**'] },
    { files: ['src/fabric/warp-knit/**/*.ts'], also: ['**/weft-knit/**'] },
  ].map(({ files, also }) => ({
    files,
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            { group: ['three', 'three/*'], message: 'three is imported only in src/render and src/app.' },
            { group: ['**/image/**', '**/render/**', '**/app/**', '**/cli/**', ...also], message: 'fabric/ imports no registry, page, renderer or CLI, and one family never imports another.' },
          ],
        },
      ],
    },
  })),
);
