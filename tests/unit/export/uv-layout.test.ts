import { describe, expect, it } from 'vitest';
import { uvLayoutProblem } from '../../../src/export/uv-layout';

const quadUv = (x0: number, y0: number, s: number) => new Float32Array([x0, y0, x0 + s, y0, x0 + s, y0 + s, x0, y0 + s]);
const quad = new Uint32Array([0, 1, 2, 0, 2, 3]);

describe('uvLayoutProblem', () => {
  it('keeps two primitives whose UVs lie side by side', () => {
    expect(uvLayoutProblem([{ uv: quadUv(0, 0, 0.4), indices: quad, shared: false }, { uv: quadUv(0.5, 0.5, 0.4), indices: quad, shared: false }])).toBeNull();
  });

  it('names overlap between two primitives that each look fine alone', () => {
    const a = { uv: quadUv(0, 0, 1), indices: quad, shared: false };
    expect(uvLayoutProblem([a])).toBeNull();
    expect(uvLayoutProblem([a, { ...a }])).toMatch(/overlapping UVs \(100\.0 %/);
  });

  it('names missing UVs, a mesh placed twice and tiling UVs', () => {
    expect(uvLayoutProblem([{ uv: null, indices: quad, shared: false }])).toMatch(/no UVs/);
    expect(uvLayoutProblem([{ uv: quadUv(0, 0, 1), indices: quad, shared: true }])).toMatch(/placed more than once/);
    expect(uvLayoutProblem([{ uv: quadUv(0, 0, 2), indices: quad, shared: false }])).toMatch(/outside \[0, 1\]/);
  });
});
