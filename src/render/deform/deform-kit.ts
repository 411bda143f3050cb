// Everything that animates a model on the GPU, in one lazy chunk: only a model with animations
// or skins downloads it (app.ts imports it when the loaded asset has a rig), so the page's first
// paint does not carry the pose, the sampler, the CPU mirror or the deform uploads.

import type { RigDesc } from '../../gltf/asset';
import { deformAttributes, deleteDeform, uploadDeform } from './deform-data';
import { ModelMotion } from './model-motion';

export interface DeformKit {
  motion: ModelMotion;
  deformAttributes: typeof deformAttributes;
  uploadDeform: typeof uploadDeform;
  deleteDeform: typeof deleteDeform;
}

export function createDeformKit(gl: WebGL2RenderingContext, rig: RigDesc): DeformKit {
  return { motion: new ModelMotion(gl, rig), deformAttributes, uploadDeform, deleteDeform };
}
