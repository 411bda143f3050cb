// The page tests/e2e/uv-atlas.spec.ts builds with Vite and opens: the app's lazy UV atlas module as
// the export would load it (worker, comlink, wasm asset), with meshes and the overlap check to test it.
import { cube, sphere } from '../../unit/helpers/meshes';
import { uvOverlap } from '../../../src/export/uv-overlap';

const page = {
  cube,
  sphere,
  uvOverlap,
  /** Loaded on first use, as the export does. */
  load: () => import('../../../src/export/uv-atlas/index'),
};
export type AtlasPage = typeof page;
(window as unknown as { atlasPage: typeof page }).atlasPage = page;
