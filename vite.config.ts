import { defineConfig } from 'vite';
import { resolve } from 'node:path';

// Relative base: the build works from any sub-path and inside an iframe. Two pages: the app
// (index.html) and an example host page that embeds it and drives it by postMessage (embed.html).
export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    outDir: 'dist',
    assetsInlineLimit: 0,
    rolldownOptions: {
      input: {
        main: resolve(import.meta.dirname, 'index.html'),
        embed: resolve(import.meta.dirname, 'embed.html'),
      },
    },
  },
  server: { host: '127.0.0.1' },
});
