// Export shader (issue 12): the current look's noise field, layers and bump as one self-contained
// GLSL chunk to paste into another renderer's fragment shader (three.js onBeforeCompile, see the
// README's "Export" section). Loaded lazily, from the Share & save button or patina.exportShader().
//
// The chunk is the app's own GLSL, not a transcription: export/patina-surface.glsl (its entry
// functions) with the chunks it includes, resolved by the app's include resolver, with the
// defines the renderer would compile for these parameters (paramDefines, withDerivedDefines and
// the enums' named constants), then preprocessed away (render/glsl-preprocess.ts: no #define of
// the app's leaks into the host) and cut to what the entry functions reach (glsl-prune.ts). The
// values the app uploads as uniforms (frameUniforms: linear colours, integers) become consts.

import { version } from '../../package.json';
import { defaults, PARAMS, type Params } from '../params/schema';
import { writeParamValues } from '../params/url';
import { queryString } from '../params/link';
import { resolveIncludes } from '../render/include';
import { preprocess } from '../render/glsl-preprocess';
import { SHADER_SOURCES } from '../render/shader-sources';
import { ENUM_CONSTANTS } from '../render/enum-defines';
import { frameUniforms, paramDefines, type FrameUniform } from '../render/uniforms';
import { withDerivedDefines } from '../render/procedural-defines';
import type { Defines } from '../render/program-cache';
import { userHeightChunks, userHeightDefines } from '../render/user-height';
import '../render/user-height-shaders'; // the live height function's scope, when one is exported
import { declarations, identifiers, reachable, type Declaration } from './glsl-prune';

/** The export's own GLSL (src/shaders/export/), kept out of the renderer's SHADER_SOURCES and so out of first paint. */
export const EXPORT_SOURCES: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(import.meta.glob('../shaders/export/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>).map(
    ([path, text]) => [path.replace(/^\.\.\/shaders\//, ''), text],
  ),
);

export const EXPORT_ENTRY = 'export/patina-surface.glsl';
/** The functions a host calls; everything else in the file is what they reach. */
export const EXPORT_ROOTS: readonly string[] = ['patinaSurface', 'patinaHeight'];

/** What the exported file says about where it came from. */
export interface ShaderExportContext {
  /** bundled id, URL or file name of the model on screen */
  readonly model?: string | null;
  readonly preset?: string | null;
  /** the model's bounding sphere in its file's units (Asset.bounds, patina.info().bounds) */
  readonly bounds?: { readonly center: readonly number[]; readonly radius: number } | null;
  /** the live height function on screen (patina.setHeight), exported in place of the built-in fractal; null: the built-in */
  readonly userHeight?: string | null;
}

// ---- what the chunks are and where their formulas come from --------------------------------------

/** One line per inlined file: what it holds and whom it cites (the chunks' headers, shortened). */
export const FILE_NOTES: Readonly<Record<string, string>> = {
  'noise/common.glsl': 'mod289, permute, taylorInvSqrt, fade: S. Gustavson & I. McEwan, webgl-noise (MIT, notice below); fadeDerivative: Patina',
  'noise/perlin.glsl': "classic 3D noise cnoise: S. Gustavson, webgl-noise classicnoise3D / glsl-noise classic/3d.glsl (MIT), the seed's lattice shift added; cnoiseGrad, its analytic gradient: Patina",
  'noise/tiled.glsl': 'the tiled volume of the fast noise (Patina)',
  'noise/fractal.glsl': 'octave sums: fBm (F. K. Musgrave in Ebert et al., "Texturing and Modeling"), turbulence and marble (K. Perlin, "An image synthesizer", SIGGRAPH 1985); band-limiting after Norton, Rockwood & Skolmoski, "Clamping", SIGGRAPH 1982',
  'noise/field.glsl': "the one noise field every layer reads: fBm, turbulence and marble with their gradients from one octave loop, on the seed's lattice (Patina)",
  'material/field-sample.glsl': "the noise space, the band-limit footprint, the marble axis (Patina)",
  'material/surface-point.glsl': 'the shaded point: glTF 2.0 metallic-roughness parameters',
  'bump/height.glsl': "h = min(threshold, f) and the relief mask: thesis section 3.2.3",
  'material/layers.glsl': 'the layers: dirt, worn roughness, albedo and metallic noise (thesis 3.1, Figures 13-15), relief colour (3.2.3, Figure 21)',
  'bump/perturb.glsl': "bump by gradient N' = normalize(N - s(g - (g.N)N)): S. Gustavson & I. McEwan, psrdnoise (2022); M. Mikkelsen, \"Bump Mapping Unparametrized Surfaces on the GPU\" (2010)",
  'bump/procedural-bump.glsl': "the bump's threshold and invert (thesis 3.2.2-3.2.3)",
  'export/patina-surface.glsl': "the entry functions: the steps of Patina's mesh.frag.glsl main()",
  'bump/user-height.glsl': "the live height function's scope: the Noise parameters as globals, cnoise, bandWeight, fbm, turbulence, marble; its gradient by central differences (Patina)",
  'user/height.glsl': 'the live height function, as written in Patina (patina.setHeight, the Height function editor)',
};

const THESIS = 'B. F. D. Fragoso, "Aplicação de textura e bump procedural em superfícies" (Application of procedural texture and bump on surfaces), final-year project report, PUC-Rio, 2019';

const NOISE_LICENCE = [
  'webgl-noise / glsl-noise (mod289, permute, taylorInvSqrt, fade, cnoise):',
  'Copyright (C) 2011 by Ashima Arts (Simplex noise)',
  'Copyright (C) 2011 by Stefan Gustavson (Classic noise)',
  'Permission is hereby granted, free of charge, to any person obtaining a copy of this software and',
  'associated documentation files (the "Software"), to deal in the Software without restriction,',
  'including without limitation the rights to use, copy, modify, merge, publish, distribute,',
  'sublicense, and/or sell copies of the Software, and to permit persons to whom the Software is',
  'furnished to do so, subject to the following conditions:',
  'The above copyright notice and this permission notice shall be included in all copies or',
  'substantial portions of the Software.',
  'THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED, INCLUDING BUT',
  'NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND',
  'NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM,',
  'DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT',
  'OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.',
];

// ---- the variant -------------------------------------------------------------------------------

/** The parameters as the export compiles them: exact noise, analytic bump (see the header's "Not in this file"). */
function exportParams(params: Readonly<Params>): Params {
  // A pipeline view keeps every procedural define even with no layer on (patinaHeight is always
  // exported); the fBm view asks for no mask and no other code.
  return { ...params, noiseQuality: 'exact', bumpMethod: 'analytic', debugView: 'fbm', study: 'none' };
}

/** The defines the export's chunk is preprocessed with: the renderer's for these parameters, without the mesh's. */
export function exportDefines(params: Readonly<Params>, userHeight: string | null = null): Defines {
  const d = withDerivedDefines({ ...paramDefines(exportParams(params)), ...userHeightDefines(userHeight) });
  for (const k of Object.keys(d)) if (/^(DEBUG_VIEW|PLACEMENT_|HAS_MESH_MASKS|[A-Z]+_MASK_|MASK_HEIGHT_FROM)/.test(k)) delete d[k];
  return { ...ENUM_CONSTANTS, ...d };
}

/** u_dirtAmount → PATINA_DIRT_AMOUNT: the const that carries a schema uniform's value. */
export function constName(uniform: string): string {
  return `PATINA_${uniform.replace(/^u_/, '').replace(/([a-z0-9])([A-Z])/g, '$1_$2').toUpperCase()}`;
}

/** A GLSL float literal for a float32: the shortest decimal that reads back as the same float32. */
export function floatLiteral(x: number): string {
  const f = Math.fround(x);
  let text = String(f);
  for (let p = 1; p <= 9; p++) {
    const t = Number(f.toPrecision(p));
    if (Math.fround(t) === f) {
      text = String(t);
      break;
    }
  }
  return /[.e]/.test(text) ? text : `${text}.0`;
}

function constDeclaration(u: FrameUniform, name: string): string {
  switch (u.kind) {
    case 'int':
      return `const int ${name} = ${Math.round(u.value)};`;
    case 'float':
      return `const float ${name} = ${floatLiteral(u.value)};`;
    case 'vec3':
      return `const vec3 ${name} = vec3(${u.value.map(floatLiteral).join(', ')});`;
  }
}

// ---- the file ----------------------------------------------------------------------------------

interface Assembled {
  readonly kept: readonly Declaration[];
  /** the PATINA_* consts the kept code reads */
  readonly consts: readonly string[];
}

function assemble(params: Readonly<Params>, userHeight: string | null): Assembled {
  const sources = { ...SHADER_SOURCES, ...EXPORT_SOURCES, ...userHeightChunks(userHeight) };
  const plain = preprocess(resolveIncludes(EXPORT_ENTRY, sources), exportDefines(params, userHeight));
  const kept = reachable(declarations(plain), EXPORT_ROOTS);
  const declared = new Set(kept.map((d) => d.name));
  const consts = [...new Set(kept.flatMap((d) => [...identifiers(d.text)]))].filter((n) => n.startsWith('PATINA_') && !declared.has(n));
  return { kept, consts };
}

/** Non-default parameters as a link's query (`a=1&b=2`), or '' for the defaults. */
function nonDefaults(params: Readonly<Params>): string {
  const q = new URLSearchParams();
  writeParamValues(q, params, [defaults()]);
  return queryString(q).replace(/^\?/, '');
}

const FRACTAL_NAMES: Readonly<Record<string, string>> = { turbulence: 'turbulence', fbm: 'fBm', marble: 'marble' };

function layerSummary(params: Readonly<Params>, userHeight: string | null): string[] {
  const on: string[] = [];
  if (params.dirtOn) on.push(`dirt (${FRACTAL_NAMES[params.dirtFractal]}, amount ${params.dirtAmount})`);
  if (params.roughnessNoiseOn) on.push(`worn roughness (${FRACTAL_NAMES[params.roughnessFractal]}, towards ${params.roughnessTarget})`);
  if (params.albedoNoiseOn) on.push(`albedo noise (${FRACTAL_NAMES[params.albedoFractal]})`);
  if (params.metallicNoiseOn) on.push(`metallic noise (${FRACTAL_NAMES[params.metallicFractal]}, towards ${params.metallicTarget})`);
  if (params.bumpOn) on.push(`bump (${userHeight === null ? FRACTAL_NAMES[params.bumpFractal] : 'the live height function'}, ${params.bumpThresholdOn ? `threshold ${params.bumpThreshold}` : 'no threshold'}, strength ${params.bumpStrength}${params.bumpInvert ? ', inverted' : ''})`);
  if (params.reliefOn) on.push(`relief colour ${params.reliefColor}`);
  return on;
}

/** What the app draws that the file does not carry, for these parameters. */
function omissions(params: Readonly<Params>): string[] {
  const out: string[] = [];
  const masked = (
    [['dirtOn', 'dirtMask'], ['roughnessNoiseOn', 'roughnessMask'], ['albedoNoiseOn', 'albedoMask'], ['metallicNoiseOn', 'metallicMask'], ['bumpOn', 'bumpMask'], ['reliefOn', 'reliefMask']] as const
  ).filter(([on, mask]) => params[on] && params[mask] !== 'everywhere').map(([, mask]) => `${mask}=${params[mask]}`);
  out.push(
    `Placement masks: every layer applies everywhere (LayerMasks everywhere()); the edge, cavity, up and height masks need Patina's mesh analysis and vertex AO.${masked.length ? ` In Patina this look has ${masked.join(', ')}.` : ''}`,
  );
  if (params.noiseQuality !== 'exact') out.push(`Noise quality: Patina drew noiseQuality=${params.noiseQuality} (a lookup in a 3D texture it bakes); this file has the exact noise, the pattern noiseQuality=exact shows.`);
  if (params.bumpOn && params.bumpMethod !== 'analytic') out.push("Bump method: Patina drew bumpMethod=thesis (four screen-space neighbours); this file has the analytic bump, which agrees with it and needs no screen derivatives of the position.");
  if (params.study !== 'none') out.push(`Nature study: study=${params.study} is not exported (only the surface layers are).`);
  out.push('The glTF material, the lights, tone mapping and the pipeline views stay with the host renderer.');
  return out;
}

function callingNotes(params: Readonly<Params>, context: ShaderExportContext): string[] {
  const uv = params.noiseSpace === 'uv';
  const pos = uv ? 'vec3 position, ' : '';
  const b = context.bounds;
  const lines = [
    `void  patinaSurface(vec3 p, ${pos}inout vec3 albedo, inout float roughness, inout float metallic, inout vec3 normal)`,
    `void  patinaSurface(vec3 p, float time, ${pos}inout vec3 albedo, inout float roughness, inout float metallic, inout vec3 normal)`,
    'float patinaHeight(vec3 p)   float patinaHeight(vec3 p, float time)',
    '  albedo: linear RGB, roughness: perceptual (glTF / three.js roughness), metallic 0..1, changed in place by the layers.',
    uv
      ? '  normal: unit, in any frame, with position (the surface point in that frame, e.g. view space): the bump goes through dFdx/dFdy.'
      : "  normal: unit, in the frame of p (the model's own axes; normalised and file space share them), bumped in place.",
    '  patinaHeight: the bump height h = min(threshold, f(p)) (negated when inverted), e.g. for displacement.',
    '  time: seconds of the noise flow (PATINA_NOISE_FLOW units/s); the overloads without it are time 0.',
  ];
  if (params.noiseSpace === 'object') {
    lines.push(
      "  p (noiseSpace=object): the normalised model position, (position - centre) / radius, with the model's bounding sphere as",
      '    Patina normalises it: centre = the centre of the bounding box of every vertex (node transforms applied), radius = the',
      `    distance from it to the farthest vertex (patina.info().bounds gives both).${b ? ` This model: centre (${b.center.map((c) => floatLiteral(c)).join(', ')}), radius ${floatLiteral(b.radius)}.` : ''}`,
    );
  } else if (params.noiseSpace === 'world') {
    lines.push("  p (noiseSpace=world): the position in the model file's own units (its scene space: node transforms applied).");
  } else {
    lines.push('  p (noiseSpace=uv): vec3(uv, 0.0), the first texture coordinates.');
  }
  lines.push('  Pass the rest pose (the position before skinning or morphing) so the wear stays on a moving surface, as in Patina.');
  if (params.bandLimit) lines.push('  Band-limited octaves (bandLimit on): the functions use dFdx/dFdy, so call them from a fragment shader.');
  return lines;
}

/**
 * The exported GLSL: a header (what, where from, how to call it, sources, licence), the look's
 * values as consts, and the app's code for these parameters. GLSL ES 3.00 (WebGL2), with no
 * #version, no main, no precision statement, no uniform and no preprocessor directive.
 */
export function exportShader(params: Readonly<Params>, context: ShaderExportContext = {}): string {
  const userHeight = context.userHeight ?? null;
  const { kept, consts } = assemble(params, userHeight);
  const byName = new Map(frameUniforms(params).map((u) => [constName(u.name), u]));
  const defs = new Map(PARAMS.filter((p) => p.uniform).map((p) => [constName(p.uniform!), p]));
  const constLines = consts.map((name) => {
    const u = byName.get(name);
    const def = defs.get(name);
    if (!u || !def) throw new Error(`${EXPORT_ENTRY} reads ${name}, which is no schema uniform`);
    return `${constDeclaration(u, name)} // ${def.group} › ${def.label} (${def.id})`;
  });

  const files = [...new Set(kept.map((d) => d.at.file))];
  for (const f of files) if (!FILE_NOTES[f]) throw new Error(`the export inlines ${f}, which has no entry in FILE_NOTES`);
  const code: string[] = [];
  let file = '';
  for (const d of kept) {
    if (d.at.file !== file) {
      file = d.at.file;
      code.push('', `// ---- ${file} (Patina src/shaders): ${FILE_NOTES[file]}`);
    }
    // Blank runs left by the stripped comments become one blank line; an empty macro (the uv
    // variant's position parameter) leaves a double space after a comma.
    code.push('', d.text.replace(/\n\s*\n(\s*\n)+/g, '\n\n').replace(/, {2,}(?=\S)/g, ', ').replace(/\s+$/, ''));
  }

  const summary = nonDefaults(params);
  const layers = layerSummary(params, userHeight);
  const where = [context.model ? `model ${context.model}` : null, context.preset ? `preset ${context.preset}` : null].filter(Boolean).join(', ');
  const comment = (lines: readonly string[]): string[] => lines.map((l) => (l ? `// ${l}` : '//'));
  const header = comment([
    "Patina — procedural surface imperfections: this look's noise field, layers and bump as one GLSL chunk.",
    `Made by Patina ${version}${where ? ` from ${where}` : ''}.`,
    `Non-default parameters: ${summary || 'none (the defaults)'}`,
    '',
    'What it is',
    "  Patina's own shader code for these parameters (src/shaders, with its #defines applied), self-contained: the noise",
    '  functions, the fractal sums, the layers and the bump. GLSL ES 3.00 (WebGL2): no #version, no main, no precision',
    "  statement, no uniform, no texture, no #define. Paste it into a fragment shader after the host's own declarations.",
    `  Layers on: ${layers.length ? layers.join('; ') : 'none (patinaSurface changes nothing; patinaHeight still gives the bump height)'}.`,
    ...(userHeight === null
      ? []
      : [
          "  Bump height f: the live height function written in Patina (user/height.glsl below, verbatim), not the built-in fractal;",
          '  its scope (bump/user-height.glsl) adds the globals frequency, amplitude, persistence, lacunarity, marbleFrequency,',
          '  marbleDistortion, seed, octaves and the functions height, cnoise(vec3), bandWeight, fbm, turbulence, marble.',
        ]),
    `  Noise: ${params.octaves} octaves, frequency ${params.frequency}, seed ${params.noiseSeed}, noise space ${params.noiseSpace}; exact classic Perlin noise.`,
    '',
    'How to call it',
    ...callingNotes(params, context).map((l) => `  ${l}`),
    '  three.js: see the "Export" section of Patina\'s README (MeshStandardMaterial.onBeforeCompile).',
    '',
    'Not in this file',
    ...omissions(params).map((l) => `  ${l}`),
    '',
    'Sources',
    `  Thesis: ${THESIS}.`,
    "  Noise: Stefan Gustavson's classic Perlin noise, webgl-noise (github.com/stegu/webgl-noise, npm glsl-noise); S. Gustavson,",
    '  "Simplex noise demystified" (2005); S. Gustavson & I. McEwan, "Efficient computational noise in GLSL", JGT 16(2), 2012;',
    '  K. Perlin, "An image synthesizer" (SIGGRAPH 1985) and "Improving noise" (SIGGRAPH 2002, the quintic fade).',
    '  Inlined files, in order:',
    ...files.map((f) => `    ${f}: ${FILE_NOTES[f]}`),
    '',
    'Licence of the noise functions (MIT):',
    ...NOISE_LICENCE.map((l) => `  ${l}`),
  ]);
  const constHeader = comment([
    '',
    "The look's values as consts, not uniforms: the file then needs no host code to set them, and the compiler folds them.",
    'To drive one from the host instead, replace its line with e.g. `uniform float PATINA_BUMP_STRENGTH;` and set the uniform',
    '(the value here is the one Patina used). Colours are linear RGB, as Patina uploads them.',
  ]);
  return [...header, ...constHeader, ...constLines, ...code, ''].join('\n');
}
