import { describe, expect, it } from 'vitest';
import { declarations, identifiers, reachable } from '../../../src/export/glsl-prune';

const src = (code: string) => ({ code, lineMap: code.split('\n').map((_, i) => ({ file: 'a.glsl', line: i + 1 })) });

const CODE = `struct Sums {
  vec4 fbm;
  Lattice lattice;
};

struct Lattice {
  vec3 shift;
};

const Lattice ZERO = Lattice(vec3(0.0));
const float unusedConst = 1.0;

float fbm(vec3 p)
{
  return p.x;
}

float helper(float x);

float helper(float x) { return x; }
float helper(vec2 x) { return x.x; }

Sums sums(vec3 p) {
  Sums s;
  s.fbm = vec4(helper(p.x));
  s.lattice = ZERO;
  return s;
}

float root(vec3 p) {
  return sums(p).fbm.x;
}

float dead() { return fbm(vec3(0.0)); }`;

describe('declarations', () => {
  it('splits top-level structs, consts, prototypes and functions, with where they start', () => {
    const d = declarations(src(CODE));
    expect(d.map((x) => `${x.kind}:${x.name}`)).toEqual([
      'struct:Sums', 'struct:Lattice', 'variable:ZERO', 'variable:unusedConst', 'function:fbm',
      'function:helper', 'function:helper', 'function:helper', 'function:sums', 'function:root', 'function:dead',
    ]);
    expect(d[4].at).toEqual({ file: 'a.glsl', line: 13 });
    expect(d[4].text).toBe('float fbm(vec3 p)\n{\n  return p.x;\n}');
  });

  it('refuses two declarations on one line and unfinished code', () => {
    expect(() => declarations(src('float a = 1.0; float b = 2.0;'))).toThrow(/own line/);
    expect(() => declarations(src('float f() {'))).toThrow(/ends inside/);
  });
});

describe('reachable', () => {
  it('keeps what the roots use, every overload, and struct member types but not member names', () => {
    const kept = reachable(declarations(src(CODE)), ['root']).map((d) => d.name);
    // `fbm` the function is not reached through the member s.fbm nor through Sums' member `fbm`.
    expect(kept).toEqual(['Sums', 'Lattice', 'ZERO', 'helper', 'helper', 'helper', 'sums', 'root']);
  });

  it('names a missing root', () => {
    expect(() => reachable(declarations(src(CODE)), ['patinaSurface'])).toThrow(/patinaSurface is not defined/);
  });

  it('reads identifiers, not member names nor exponents', () => {
    expect([...identifiers('a.b + c(1e5) + d_2')]).toEqual(['a', 'c', 'd_2']);
  });
});
