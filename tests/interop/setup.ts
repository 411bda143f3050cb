// Global setup of the interop suite: finds three.js' module build in the benchmark harness's
// dependency cache (../shared/bench/lib/deps.mjs installs it there from the harness's own lockfile
// on first use, outside both folders), so the README's three.js example can be run without three.js
// being a dependency of Patina.

import { existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

export default async function setup(): Promise<void> {
  const deps = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..', '..', 'shared', 'bench', 'lib', 'deps.mjs');
  if (!existsSync(deps)) throw new Error(`the interop suite needs ../shared/bench (its three.js); ${deps} is missing`);
  const { depsDir } = (await import(pathToFileURL(deps).href)) as { depsDir: () => string };
  const build = join(depsDir(), 'node_modules', 'three', 'build');
  if (!existsSync(join(build, 'three.module.js'))) throw new Error(`no three.js module build in ${build}`);
  process.env.PATINA_THREE_BUILD = build;
}
