// 2D textures from decoded images, with the glTF sampler applied and mipmaps generated.
// Colour textures (base colour, emissive) use SRGB8_ALPHA8 so the GPU decodes sRGB before
// filtering; data textures (normal, metallic-roughness, occlusion) stay linear RGBA8.

import type { SamplerDesc } from '../gltf/asset';

const MIPMAP_FILTERS = new Set([9984, 9985, 9986, 9987]);

export function createImageTexture(
  gl: WebGL2RenderingContext,
  image: TexImageSource,
  sampler: SamplerDesc,
  srgb: boolean,
): WebGLTexture {
  const tex = gl.createTexture();
  if (!tex) throw new Error('could not create a texture (is the WebGL context lost?)');
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false); // glTF UV (0,0) is the first texel row
  gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
  gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
  gl.texImage2D(gl.TEXTURE_2D, 0, srgb ? gl.SRGB8_ALPHA8 : gl.RGBA8, gl.RGBA, gl.UNSIGNED_BYTE, image);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, sampler.magFilter);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, sampler.minFilter);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, sampler.wrapS);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, sampler.wrapT);
  if (MIPMAP_FILTERS.has(sampler.minFilter)) gl.generateMipmap(gl.TEXTURE_2D);
  const aniso = gl.getExtension('EXT_texture_filter_anisotropic');
  if (aniso && MIPMAP_FILTERS.has(sampler.minFilter)) gl.texParameterf(gl.TEXTURE_2D, aniso.TEXTURE_MAX_ANISOTROPY_EXT, 4);
  return tex;
}
