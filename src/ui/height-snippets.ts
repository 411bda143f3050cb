// The height editor's snippets: each a whole `float height(vec3 p) { … }` in the scope of
// bump/user-height.glsl (cnoise, bandWeight, fbm, turbulence, marble, the Noise parameters).
// The bump's threshold and invert still apply to what they return. Lazy (the editor's chunk).

export interface HeightSnippet {
  id: string;
  label: string;
  source: string;
}

/** The built-in fBm written out: the same picture as bumpFractal = fbm (the bump's gradient by central differences instead of analytically). */
export const FBM_AS_TEXT = `// The built-in fBm, written out: the same octave loop as noise/field.glsl.
float height(vec3 p) {
  float sum = 0.0;
  float f = frequency;
  float a = amplitude;
  for (int i = 0; i < octaves; i++) {
    sum += a * bandWeight(f) * cnoise(f * p);
    f *= lacunarity;
    a *= persistence;
  }
  return sum;
}
`;

export const HEIGHT_SNIPPETS: readonly HeightSnippet[] = [
  { id: 'fbm', label: 'Built-in fBm, written out', source: FBM_AS_TEXT },
  {
    id: 'fig3',
    label: 'Thesis Figure 3: turbulence',
    source: `// Thesis, Figure 3 ("Funcao de Turbulencia"), verbatim but for GLSL ES:
// float literals (0.0, 4.0, 2.0) and noise() as Patina's cnoise().
// Its own parameters shadow the Noise panel's.
float height(vec3 pos)
{
    float z = 0.0;
    float frequency = 4.0;
    float amplitude = 0.5;
    float persistency = 0.5;
    float lacunarity = 2.0;

    int numOctaves = 4;
    for(int i = 0; i < numOctaves; i++)
    {
        float octave = cnoise(frequency * pos) * amplitude;
        z += abs(octave);
        frequency *= lacunarity;
        amplitude *= persistency;
    }
    return z;
}
`,
  },
  {
    id: 'scratches',
    label: 'Scratches',
    source: `// Scratches: noise stretched along x, so its zero crossings become long thin
// grooves; a second, rotated set crosses the first.
float height(vec3 p) {
  float a = abs(cnoise(p * vec3(1.5, 60.0, 60.0)));
  vec3 r = vec3(p.x * 0.8 + p.y * 0.6, p.x * 0.6 - p.y * 0.8, p.z);
  float b = abs(cnoise(r * vec3(1.5, 45.0, 45.0) + 3.7));
  float lines = max(1.0 - smoothstep(0.0, 0.05, a), 1.0 - smoothstep(0.0, 0.05, b));
  return -0.3 * lines * smoothstep(-0.2, 0.2, cnoise(p * 3.0)); // some scratches fade out
}
`,
  },
  {
    id: 'corrosion',
    label: 'Corrosion pits',
    source: `// Corrosion: the fBm's valleys (as the thesis' min(threshold, fBm)), deepened into
// pits where a coarser noise says the metal is attacked.
float height(vec3 p) {
  float f = fbm(p);
  float attacked = smoothstep(0.0, 0.3, cnoise(p * 1.5 + 11.0));
  float pits = smoothstep(-0.05, -0.25, f);
  return f - 0.4 * pits * attacked;
}
`,
  },
  {
    id: 'cracks',
    label: 'Cracks',
    source: `// Cracks: where two octaves of noise cross zero together, a network of thin
// channels (the bump's threshold keeps the surface between them flat).
float height(vec3 p) {
  float n = abs(cnoise(p * 5.0) + 0.5 * cnoise(p * 10.0 + 5.3));
  float crack = 1.0 - smoothstep(0.0, 0.04, n);
  return 0.1 - 0.4 * crack;
}
`,
  },
];
