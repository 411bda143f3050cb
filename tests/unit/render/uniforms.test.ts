import { describe, expect, it } from 'vitest';
import { PARAMS, defaults } from '../../../src/params/schema';
import { frameUniforms, hexToLinear, paramDefines, uploadFrameUniforms, type FrameUniform } from '../../../src/render/uniforms';
import type { Program } from '../../../src/render/program-cache';

const byName = (list: readonly FrameUniform[]) => new Map(list.map((u) => [u.name, u]));

describe('frame uniforms', () => {
  it('one entry per schema uniform, values converted for the GPU', () => {
    const p = { ...defaults(), albedo: '#808080', materialOverride: true, light2On: false, octaves: 5, roughness: 0.6, noiseOffset: [1, 2, 3] as [number, number, number] };
    const list = frameUniforms(p);
    expect(list.map((u) => u.name).sort()).toEqual(PARAMS.filter((d) => d.uniform).map((d) => d.uniform!).sort());
    const u = byName(list);
    expect(u.get('u_albedo')).toEqual({ name: 'u_albedo', kind: 'vec3', value: hexToLinear('#808080') });
    expect((u.get('u_albedo')!.value as number[])[0]).toBeCloseTo(0.2159, 4); // linear, not sRGB 0.502
    expect(u.get('u_lightOn[1]')).toEqual({ name: 'u_lightOn[1]', kind: 'int', value: 0 });
    expect(u.get('u_lightOn[0]')).toEqual({ name: 'u_lightOn[0]', kind: 'int', value: 1 });
    expect(u.get('u_roughness')).toEqual({ name: 'u_roughness', kind: 'float', value: 0.6 });
    expect(u.get('u_noiseSeed')?.kind).toBe('int');
    expect(u.get('u_noiseOffset')).toEqual({ name: 'u_noiseOffset', kind: 'vec3', value: [1, 2, 3] });
  });

  it('uploads each value with its own call, skipping uniforms the program does not use', () => {
    const calls: string[] = [];
    const gl = {
      uniform1i: (loc: string, v: number) => calls.push(`1i ${loc} ${v}`),
      uniform1f: (loc: string, v: number) => calls.push(`1f ${loc} ${v}`),
      uniform3fv: (loc: string, v: number[]) => calls.push(`3fv ${loc} ${v.join(',')}`),
    } as unknown as WebGL2RenderingContext;
    const program = { location: (name: string) => (name === 'u_unused' ? null : name) } as unknown as Program;
    uploadFrameUniforms(gl, program, [
      { name: 'u_a', kind: 'int', value: 1 },
      { name: 'u_unused', kind: 'float', value: 2 },
      { name: 'u_b', kind: 'float', value: 0.5 },
      { name: 'u_c', kind: 'vec3', value: [1, 2, 3] },
    ]);
    expect(calls).toEqual(['1i u_a 1', '1f u_b 0.5', '3fv u_c 1,2,3']);
  });

  it('defines: enums by option index, booleans, integers', () => {
    const d = paramDefines({ ...defaults(), study: 'water', bumpOn: true, octaves: 6 });
    expect(d.STUDY).toBe(4);
    expect(d.BUMP_LAYER).toBe(true);
    expect(d.NOISE_OCTAVES).toBe(6);
  });
});
