// Whether the picture changes with time under these parameters. The app only keeps drawing
// frames while it does (render on demand), so a still scene costs nothing.

import type { Params, Vec3Value } from './schema';

const LAYERS = ['dirtOn', 'roughnessNoiseOn', 'albedoNoiseOn', 'metallicNoiseOn', 'bumpOn', 'reliefOn'];

export function isAnimated(p: Readonly<Params>): boolean {
  if (!p.play || p.timeSpeed === 0) return false;
  if (p.study === 'water') return p.waterFlow !== 0 || p.waterSpeed !== 0;
  const flowing = (p.noiseFlow as Vec3Value).some((v) => v !== 0);
  const noiseShown = p.study !== 'none' || p.debugView !== 'final' || LAYERS.some((id) => p[id] === true);
  return flowing && noiseShown;
}
