// Where the inspector's read-back pass puts each value: the vec4 slots of
// shaders/inspect/inspect-pass.glsl (INSPECT_SLOT_*), mirrored here (tests/unit/inspect/layout.test.ts
// reads the GLSL and checks both agree).

export const SLOT = {
  FRAG: 0,
  COVER: 1,
  WORLD: 2,
  VIEW: 3,
  NOISE_P: 4,
  FIELD: 5,
  HEIGHT: 6,
  GRADIENT: 7,
  GEOMETRIC: 8,
  SHADING: 9,
  BUMPED: 10,
  BASE: 11,
  BASE2: 12,
  ALBEDO: 13,
  MATERIAL: 14,
  MASKS: 15,
  MASKS2: 16,
  AMBIENT: 17,
  LINEAR: 18,
  TONEMAPPED: 19,
  OCTAVES: 20,
  LIGHTS: 28,
  LAYERS: 44,
  DEPTH: 45,
  EMISSIVE: 46,
  EMISSIVE_TEXEL: 47,
} as const;

export const INSPECT_SLOTS = 48;
/** Four float targets per draw (the WebGL 2 minimum of MAX_DRAW_BUFFERS). */
export const SLOTS_PER_PAGE = 4;
export const INSPECT_PAGES = Math.ceil(INSPECT_SLOTS / SLOTS_PER_PAGE);
/** Slots per light from SLOT.LIGHTS on. */
export const LIGHT_SLOTS = 4;

/** One pixel's slots as vec4 readers. */
export function slotReader(slots: Float32Array): (slot: number) => [number, number, number, number] {
  return (slot) => [slots[slot * 4], slots[slot * 4 + 1], slots[slot * 4 + 2], slots[slot * 4 + 3]];
}
