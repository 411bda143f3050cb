// Named constants for the enum defines. An enum parameter reaches the shaders as the index of
// its option (`#define STUDY 4`); every program also gets one constant per option
// (`#define STUDY_WATER 4`), so GLSL compares against names (`#if STUDY == STUDY_WATER`) and
// reordering an enum's options changes no picture. Convention: /work/briefs/enums.md.

import { PARAMS, type EnumParam, type ParamDef } from '../params/schema';

/** glTF alphaMode → the ALPHA_MODE define the renderer sets per material. */
export const ALPHA_MODES = { OPAQUE: 0, MASK: 1, BLEND: 2 } as const;

/** `<PREFIX>_<VALUE>`: the value upper-cased, every non-alphanumeric character replaced by `_`. */
export function constantName(prefix: string, value: string): string {
  return `${prefix}_${value.toUpperCase().replace(/[^A-Z0-9]/g, '_')}`;
}

/** The prefix of an enum's constants: `defineConstants` when several enums share one set. */
export function constantPrefix(def: EnumParam & { define: string }): string {
  return def.defineConstants ?? def.define;
}

function isDefinedEnum(def: ParamDef): def is EnumParam & { define: string } {
  return def.type === 'enum' && def.define !== undefined;
}

/**
 * One constant per option of every enum parameter with a define: name → option index.
 * Enums that share a prefix must list the same options in the same order; otherwise this
 * throws, so a mismatch fails at start-up and in the unit tests.
 */
export function enumConstants(defs: readonly ParamDef[]): Record<string, number> {
  const out: Record<string, number> = {};
  const first = new Map<string, { id: string; values: string }>();
  for (const def of defs) {
    if (!isDefinedEnum(def)) continue;
    const prefix = constantPrefix(def);
    const values = def.options.map((o) => o.value).join(', ');
    const seen = first.get(prefix);
    if (seen && seen.values !== values) {
      throw new Error(`enums sharing ${prefix}_* need identical options: ${seen.id} has [${seen.values}], ${def.id} has [${values}]`);
    }
    first.set(prefix, seen ?? { id: def.id, values });
    def.options.forEach((option, index) => {
      out[constantName(prefix, option.value)] = index;
    });
  }
  return out;
}

/** ALPHA_MODE_OPAQUE, ALPHA_MODE_MASK, ALPHA_MODE_BLEND. */
export function alphaModeConstants(modes: Readonly<Record<string, number>> = ALPHA_MODES): Record<string, number> {
  return Object.fromEntries(Object.entries(modes).map(([mode, index]) => [constantName('ALPHA_MODE', mode), index]));
}

/** Every named enum constant a program is compiled with: the schema's enums and ALPHA_MODE_*. */
export const ENUM_CONSTANTS: Readonly<Record<string, number>> = Object.freeze({ ...enumConstants(PARAMS), ...alphaModeConstants() });
