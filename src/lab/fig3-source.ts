// Thesis Figure 3 beside Patina's own GLSL: the thesis' turbulence listing, quoted verbatim, and
// the octave loop Patina compiles for the current variant — the app's shader sources resolved,
// preprocessed with the renderer's defines for these parameters (the same path as the shader
// export: render/glsl-preprocess.ts) and cut to what sampleNoiseField reaches — with the fragment's
// call site and the live uniform values written inline. Pure: no DOM, no GL.

import { resolveIncludes } from '../render/include';
import { preprocess } from '../render/glsl-preprocess';
import { SHADER_SOURCES } from '../render/shader-sources';
import { ENUM_CONSTANTS } from '../render/enum-defines';
import { frameUniforms, paramDefines, type FrameUniform } from '../render/uniforms';
import { withDerivedDefines } from '../render/procedural-defines';
import { declarations, reachable } from '../export/glsl-prune';
import type { Params } from '../params/schema';

/**
 * The thesis' Figure 3, verbatim (B. F. D. Fragoso, "Aplicação de textura e bump procedural em
 * superfícies", PUC-Rio 2019, section 1.3; /work/shared/reference/, the full text).
 */
export const THESIS_FIG3_CODE = `//Função de Turbulência
float turbulence(vec3 pos)
{
    float z = 0;
    float frequency = 4;
    float amplitude = 0.5;
    float persistency = 0.5;
    float lacunarity = 2;

    int numOctaves = 4;
    for(int i = 0; i < numOctaves; i++)
    {
        float octave = noise(frequency * pos) * amplitude;
        z += abs(octave);
        frequency *= lacunarity;
        amplitude *= persistency;
    }
    return z;
}`;

export const THESIS_FIG3_CAPTION = {
  pt: 'Figura 3: Exemplo de função que calcula oitavas com os parâmetros descritos e faz uma soma de seus módulos',
  en: 'Figure 3: Example of a function that computes octaves with the parameters described and sums their absolute values',
};

/** The variant's noise GLSL as Patina compiles it. */
export interface VariantSource {
  /** the fragment's lines that build p and the noise parameters, with uniform values inline */
  callSite: string;
  /** the octave-level functions sampleNoiseField reaches for this variant (noise/fractal.glsl, noise/field.glsl, …; preprocessed: NOISE_OCTAVES etc. expanded); cnoise itself is left out */
  functions: string;
  /** the names of those functions, callers first */
  names: string[];
  /** false when no layer reads the noise, so no program compiles it; the text is then what a layer would compile */
  compiled: boolean;
}

const CALL_SITE_FIRST = /vec3 p = noiseSpacePosition\(/;
const CALL_SITE_LAST = /NoiseField field = sampleNoiseField\(/;
const MESH_ENTRY = 'entry/mesh.frag.glsl';
const FIELD_CHUNK = 'material/field-sample.glsl';
/** The chunks of the octave loop and the field built on it. */
const OCTAVE_FILES: ReadonlySet<string> = new Set(['noise/fractal.glsl', 'noise/field.glsl', 'noise/tiled.glsl', FIELD_CHUNK]);

/** "4", "0.5", "vec3(0, 0, 0)": a uniform's value as a reader would write it. */
export function uniformText(u: FrameUniform): string {
  const num = (x: number): string => String(Number(x.toFixed(4)));
  return u.kind === 'vec3' ? `vec3(${u.value.map(num).join(', ')})` : num(u.value);
}

/** Each `u_name` in `line` followed by its value as a comment: `u_frequency /* = 4 *\/`. */
export function withUniformValues(line: string, values: ReadonlyMap<string, FrameUniform>): string {
  return line.replace(/\bu_\w+\b/g, (name) => {
    const u = values.get(name);
    return u ? `${name} /* = ${uniformText(u)} */` : name;
  });
}

export function variantSource(params: Readonly<Params>, sources: Readonly<Record<string, string>> = SHADER_SOURCES): VariantSource {
  let defines = withDerivedDefines(paramDefines(params));
  const compiled = defines.PROCEDURAL === true;
  if (!compiled) defines = withDerivedDefines(paramDefines({ ...params, dirtOn: true }));
  const plain = preprocess(resolveIncludes(FIELD_CHUNK, sources), { ...ENUM_CONSTANTS, ...defines });
  // The octave level only: the noise itself (noise/perlin.glsl, noise/common.glsl) is named, not shown.
  const kept = reachable(declarations(plain), ['sampleNoiseField']).filter((d) => d.kind === 'function' && OCTAVE_FILES.has(d.at.file));

  const uniforms = new Map(frameUniforms(params).map((u) => [u.name, u]));
  const mesh = (sources[MESH_ENTRY] ?? '').split('\n');
  const first = mesh.findIndex((l) => CALL_SITE_FIRST.test(l));
  const last = mesh.findIndex((l) => CALL_SITE_LAST.test(l));
  const site = first >= 0 && last >= first ? mesh.slice(first, last + 1) : [];
  const indent = Math.min(...site.filter((l) => l.trim()).map((l) => /^\s*/.exec(l)![0].length));
  const callSite = site.map((l) => withUniformValues(l.slice(Number.isFinite(indent) ? indent : 0).replace(/\s*\/\/.*$/, ''), uniforms)).join('\n');

  const callerFirst = [...kept].reverse(); // read top-down: sampleNoiseField, the field, the loop
  return { callSite, functions: callerFirst.map((d) => d.text).join('\n\n'), names: callerFirst.map((d) => d.name), compiled };
}
