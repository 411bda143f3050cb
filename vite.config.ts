import { defineConfig } from 'vite';

// Relative base: the build works from any sub-path and inside an iframe.
export default defineConfig({
  base: './',
  build: { target: 'es2022', outDir: 'dist', assetsInlineLimit: 0 },
  server: { host: '127.0.0.1' },
});
