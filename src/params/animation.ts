// Whether the picture changes with time under these parameters. The app only keeps drawing
// frames while it does (render on demand), so a still scene costs nothing.

import { LAYER_PARAMS, type Params } from './schema';

export function isAnimated(p: Readonly<Params>): boolean {
  if (!p.play || p.timeSpeed === 0) return false;
  if (p.study === 'water') return p.waterFlow !== 0 || p.waterSpeed !== 0;
  const flowing = p.noiseFlow.some((v) => v !== 0);
  const noiseShown = p.study !== 'none' || p.debugView !== 'final' || LAYER_PARAMS.some((id) => p[id] === true);
  return flowing && noiseShown;
}
