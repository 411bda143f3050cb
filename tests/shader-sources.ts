// Every .glsl file under src/shaders, keyed by its path relative to src/shaders with forward
// slashes ("noise/perlin.glsl"), as the app's shader library sees them.

import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

export const SHADER_ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', 'src', 'shaders');

export function loadShaderSources(root = SHADER_ROOT): Record<string, string> {
  const out: Record<string, string> = {};
  const walk = (dir: string): void => {
    for (const name of readdirSync(dir)) {
      const path = join(dir, name);
      if (statSync(path).isDirectory()) walk(path);
      else if (name.endsWith('.glsl')) out[relative(root, path).split(sep).join('/')] = readFileSync(path, 'utf8');
    }
  };
  walk(root);
  return out;
}
