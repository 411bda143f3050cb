// The GLSL the tests see: every .glsl file under src/shaders (what the app ships) and under
// tests/glsl (test-only chunks, e.g. noise/simplex.glsl), keyed by its path relative to its root
// with forward slashes ("noise/perlin.glsl"), as the app's shader library sees them. Test chunks
// include app chunks by the same paths, so the two trees form one include namespace; a path
// present in both is an error (the test copy would silently shadow the shipped one).

import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const REPO = join(dirname(fileURLToPath(import.meta.url)), '..');
/** The app's shaders (shipped). */
export const SHADER_ROOT = join(REPO, 'src', 'shaders');
/** Test-only GLSL (not shipped). */
export const TEST_GLSL_ROOT = join(REPO, 'tests', 'glsl');

/** The .glsl files under `roots` (default: the app's shaders and the test-only GLSL). */
export function loadShaderSources(roots: readonly string[] = [SHADER_ROOT, TEST_GLSL_ROOT]): Record<string, string> {
  const out: Record<string, string> = {};
  for (const root of roots) {
    const walk = (dir: string): void => {
      for (const name of readdirSync(dir)) {
        const path = join(dir, name);
        if (statSync(path).isDirectory()) walk(path);
        else if (name.endsWith('.glsl')) {
          const key = relative(root, path).split(sep).join('/');
          if (key in out) throw new Error(`${key} exists under two shader roots (${roots.join(', ')})`);
          out[key] = readFileSync(path, 'utf8');
        }
      }
    };
    walk(root);
  }
  return out;
}
