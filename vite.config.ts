import { defineConfig, type Plugin } from 'vite';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { stripGlslComments } from './src/render/glsl-comments';

/** The shaders (imported `?raw` by src/render/shader-sources.ts) ship without their comments. */
function glslWithoutComments(): Plugin {
  return {
    name: 'patina:glsl-without-comments',
    enforce: 'pre',
    load(id) {
      const [file, query] = id.split('?');
      if (!file.endsWith('.glsl') || query !== 'raw') return null;
      return `export default ${JSON.stringify(stripGlslComments(readFileSync(file, 'utf8')))};`;
    },
  };
}

// Relative base: the build works from any sub-path and inside an iframe. Two pages: the app
// (index.html) and an example host page that embeds it and drives it by postMessage (embed.html).
export default defineConfig({
  base: './',
  plugins: [glslWithoutComments()],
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
