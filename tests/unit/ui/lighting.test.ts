import { describe, expect, it } from 'vitest';
import { PARAMS, type EnumParam, type ParamDef } from '../../../src/params/schema';
import { ENVIRONMENT_ID, environmentParam, lightingView } from '../../../src/ui/lighting';

/** An `environment` parameter shaped like the one the image-based-light work adds. */
const environment: EnumParam = {
  id: ENVIRONMENT_ID, group: 'Rendering', label: 'Environment', type: 'enum', default: 'none', define: 'ENVIRONMENT',
  options: [
    { value: 'none', label: 'None (thesis lights)' },
    { value: 'studio', label: 'Studio' },
    { value: 'sky', label: 'Sky' },
  ],
  doc: 'Image-based light from a procedural environment.',
};
const withEnvironment: readonly ParamDef[] = [...(PARAMS as readonly ParamDef[]).filter((p) => p.id !== ENVIRONMENT_ID), environment];

describe('environmentParam', () => {
  it('finds an environment enum with a none and a studio option, by id', () => {
    expect(environmentParam(withEnvironment)).toBe(environment);
    expect(environmentParam(PARAMS)?.id, "the schema's own").toBe(ENVIRONMENT_ID);
  });

  it('is null without one, or when it cannot switch between thesis and studio', () => {
    expect(environmentParam((PARAMS as readonly ParamDef[]).filter((p) => p.id !== ENVIRONMENT_ID))).toBeNull();
    expect(environmentParam([{ ...environment, options: environment.options.filter((o) => o.value !== 'studio') }])).toBeNull();
    expect(environmentParam([{ id: ENVIRONMENT_ID, group: 'Rendering', label: 'Environment', type: 'boolean', default: false, doc: '' }])).toBeNull();
  });
});

describe('lightingView', () => {
  it('without the parameter: thesis lighting and no switch', () => {
    const v = lightingView(null, undefined);
    expect(v.name + v.detail).toBe('Thesis lighting: four point lights');
    expect(v.switch).toBeNull();
  });

  it('environment none: thesis lighting, the switch goes to studio', () => {
    const v = lightingView(environment, 'none');
    expect(v.name).toBe('Thesis lighting');
    expect(v.switch).toEqual({ label: 'Use studio lighting', to: 'studio' });
  });

  it('studio or any other environment: names it, the switch goes back to the thesis lighting', () => {
    const studio = lightingView(environment, 'studio');
    expect(studio.name).toBe('Studio lighting');
    expect(studio.switch).toEqual({ label: 'Use thesis lighting', to: 'none' });
    const sky = lightingView(environment, 'sky');
    expect(sky.name).toBe('Sky lighting');
    expect(sky.switch?.to).toBe('none');
  });

  it('an unknown value reads as the thesis lighting', () => {
    expect(lightingView(environment, 'bogus').name).toBe('Thesis lighting');
  });
});
