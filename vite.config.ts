import { resolve } from 'node:path';
import { defineConfig } from 'vite';

// Two pages: the designer (index.html) and the chrome-less viewer for iframes (embed.html); and
// the <yarnlab-viewer> element's script, at a fixed address (dist/yarnlab-viewer.js) for shop pages.
export default defineConfig({
  base: './',
  // two pages and no client-side routes: an address that names no file is a 404, not a page
  appType: 'mpa',
  build: {
    target: 'es2022',
    outDir: 'dist',
    chunkSizeWarningLimit: 1500,
    rollupOptions: {
      input: {
        main: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'embed.html'),
        'yarnlab-viewer': resolve(import.meta.dirname, 'src/app/yarnlab-viewer-element.ts'),
      },
      output: {
        entryFileNames: (chunk) => (chunk.name === 'yarnlab-viewer' ? 'yarnlab-viewer.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  server: { host: '127.0.0.1', port: 5173 },
  preview: { host: '127.0.0.1', port: 4173 },
});
