// Type-level test, checked by `npx tsc --noEmit` (tsconfig includes tests/): a mistyped parameter
// id must not compile anywhere. Each @ts-expect-error fails the build if the line compiles.
// Not run by vitest (nothing here executes).

import { num, str, type ParamId, type Params } from '../../src/params/schema';
import type { ParamStore } from '../../src/params/store';
import type { Preset } from '../../src/params/presets';

export function typeChecks(params: Params, store: ParamStore): unknown[] {
  const id: ParamId = 'light4Intensity';
  // @ts-expect-error: no parameter "roughnes"
  const badId: ParamId = 'roughnes';
  // @ts-expect-error: no parameter "light5On" (four lights)
  const badLight: ParamId = 'light5On';
  // @ts-expect-error: params.foo
  const foo = params.foo;
  // @ts-expect-error: num(p, 'foo')
  const n = num(params, 'foo');
  // @ts-expect-error: num() of a boolean parameter
  const notNumber = num(params, 'bumpOn');
  // @ts-expect-error: store.set({ foo: 1 })
  store.set({ foo: 1 });
  // @ts-expect-error: a value of the wrong type
  store.set({ roughness: 'high' });
  // @ts-expect-error: an enum value that is not an option
  store.set({ study: 'waves' });
  // @ts-expect-error: store.reset(['foo'])
  store.reset(['foo']);
  // @ts-expect-error: a preset with a mistyped id
  const preset: Preset = { id: 'x', label: 'x', group: 'x', doc: 'x', params: { bumOn: true } };
  // What is right compiles: ids, value types, enum options.
  store.set({ roughness: 0.5, study: 'water', bumpFractal: 'marble', light2Position: [0, 1, 2] });
  const water: 'none' | 'clouds' | 'sun' | 'marble' | 'water' = params.study;
  return [id, badId, badLight, foo, n, notNumber, preset, water, str(params, 'background')];
}

// Presets made by a helper (map over a list) are checked as presets too: no cast hides a typo.
export const sweep: Preset[] = [1, 2].map((octaves): Preset => ({
  id: `w${octaves}`, label: 'x', group: 'x', doc: 'x',
  // @ts-expect-error: "octave" is not a parameter
  params: { octave: octaves },
}));
