// A moving primitive's data on the GPU (geometry/deform.glsl): its mesh-local attributes
// (locations 9–13), its morph targets as one float texture read by gl_VertexID, and the defines
// that pick the deform variant. Rebuilt with the mask geometry, whose vertex order differs.

import { LIMITS, type DeformDesc } from '../../gltf/asset';
import type { AttributeData } from '../../gl/geometry';
import type { Defines } from '../program-cache';

/** Attribute locations of the deformation data (mesh.vert.glsl; 0–8 are the glTF and mask attributes). */
export const DEFORM_ATTRIBUTES = { localPosition: 9, localNormal: 10, localTangent: 11, joints: 12, jointWeights: 13 } as const;

/** Row width of the morph texture: WebGL2 guarantees 2048 texels per side; wider where the GPU allows (fewer rows). */
const MORPH_WIDTH = 2048;

export interface MorphLayout {
  targets: number;
  /** Attributes per target in the texture: positions, then normals and tangents when any target has them. */
  slots: number;
  normalSlot: number; // −1: none
  tangentSlot: number;
  width: number;
  height: number;
  vertices: number;
}

export interface GpuDeform {
  desc: DeformDesc;
  morph: (MorphLayout & { texture: WebGLTexture }) | null;
  defines: Defines;
  /** Part of the primitive's variant key. */
  key: string;
  /** Why its morph targets are not drawn (too many texels for this GPU), or null. */
  warning: string | null;
}

export function deformAttributes(d: DeformDesc): AttributeData[] {
  const out: AttributeData[] = [
    { location: DEFORM_ATTRIBUTES.localPosition, size: 3, data: d.positions },
    { location: DEFORM_ATTRIBUTES.localNormal, size: 3, data: d.normals },
  ];
  if (d.tangents) out.push({ location: DEFORM_ATTRIBUTES.localTangent, size: 4, data: d.tangents });
  if (d.skin !== null && d.joints && d.jointWeights) {
    out.push({ location: DEFORM_ATTRIBUTES.joints, size: 4, data: Float32Array.from(d.joints) });
    out.push({ location: DEFORM_ATTRIBUTES.jointWeights, size: 4, data: d.jointWeights });
  }
  return out;
}

/** The morph texture's layout and texels (RGBA32F, xyz = delta, rows of `rowWidth`): null without targets. */
export function morphTexels(d: DeformDesc, rowWidth = MORPH_WIDTH): { layout: MorphLayout; data: Float32Array } | null {
  const targets = Math.min(d.targets.length, LIMITS.maxMorphTargets);
  if (targets === 0) return null;
  const used = d.targets.slice(0, targets);
  const normals = used.some((t) => t.normals);
  const tangents = !!d.tangents && used.some((t) => t.tangents);
  const slots = 1 + (normals ? 1 : 0) + (tangents ? 1 : 0);
  const vertices = d.positions.length / 3;
  const texels = targets * slots * vertices;
  const width = Math.min(rowWidth, Math.max(1, texels));
  const height = Math.ceil(texels / width);
  const data = new Float32Array(width * height * 4);
  const put = (target: number, slot: number, src: Float32Array | null) => {
    if (!src) return; // a target without this attribute leaves it alone: zeros
    const base = (target * slots + slot) * vertices;
    for (let v = 0; v < vertices; v++) data.set(src.subarray(v * 3, v * 3 + 3), (base + v) * 4);
  };
  used.forEach((t, k) => {
    put(k, 0, t.positions);
    if (normals) put(k, 1, t.normals);
    if (tangents) put(k, normals ? 2 : 1, t.tangents);
  });
  return { layout: { targets, slots, normalSlot: normals ? 1 : -1, tangentSlot: tangents ? slots - 1 : -1, width, height, vertices }, data };
}

export function deformDefines(d: DeformDesc, morph: MorphLayout | null): Defines {
  const out: Defines = { HAS_DEFORM: true };
  if (d.skin !== null && d.joints) out.HAS_SKIN = true;
  if (morph) {
    out.MORPH_TARGETS = morph.targets;
    out.MORPH_SLOTS = morph.slots;
    out.MORPH_NORMAL_SLOT = morph.normalSlot;
    out.MORPH_TANGENT_SLOT = morph.tangentSlot;
  }
  return out;
}

export function uploadDeform(gl: WebGL2RenderingContext, d: DeformDesc): GpuDeform {
  const maxSize = gl.getParameter(gl.MAX_TEXTURE_SIZE) as number;
  const texels = morphTexels(d, Math.max(MORPH_WIDTH, Math.min(maxSize, 8192)));
  let morph: GpuDeform['morph'] = null;
  let warning: string | null = null;
  if (texels && texels.layout.height > maxSize) {
    warning = `${d.targets.length} morph targets × ${texels.layout.vertices.toLocaleString('en-US')} vertices do not fit in a ${maxSize}-texel texture on this GPU; that mesh is drawn without them.`;
  } else if (texels) {
    const texture = createDataTexture(gl, texels.layout.width, texels.layout.height, texels.data);
    morph = { ...texels.layout, texture };
  }
  const defines = deformDefines(d, morph);
  return { desc: d, morph, defines, key: Object.entries(defines).map(([k, v]) => `${k}=${v}`).join(','), warning };
}

export function deleteDeform(gl: WebGL2RenderingContext, g: GpuDeform | null): void {
  if (g?.morph) gl.deleteTexture(g.morph.texture);
}

/** An RGBA32F texture read with texelFetch (no filtering, no mipmaps). */
export function createDataTexture(gl: WebGL2RenderingContext, width: number, height: number, data: Float32Array | null): WebGLTexture {
  const tex = gl.createTexture();
  if (!tex) throw new Error('could not create a texture (is the WebGL context lost?)');
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  return tex;
}
