// The robot's generated texture set (scripts/models/robot-textures.mjs): sizes, and that the
// channels say what glTF expects them to — paint in the panels, dark AO and a tilted normal at the
// grooves, flat normals and full AO in the middle of a panel, bare metal only where worn.
import { PNG } from 'pngjs';
import { beforeAll, describe, expect, it } from 'vitest';
// @ts-expect-error the generator is plain JavaScript without declarations
import { robotTextures } from '../../../scripts/models/robot-textures.mjs';

type Slot = 'baseColor' | 'metallicRoughness' | 'occlusion' | 'normal';
let tex: Record<Slot, PNG>;

beforeAll(() => {
  const bytes = robotTextures() as Record<Slot, Uint8Array>;
  tex = Object.fromEntries(Object.entries(bytes).map(([k, b]) => [k, PNG.sync.read(Buffer.from(b))])) as unknown as Record<Slot, PNG>;
});

/** RGB at UV (u, v), v down the image as in glTF. */
const at = (png: PNG, u: number, v: number) => {
  const x = Math.min(png.width - 1, Math.floor(u * png.width)), y = Math.min(png.height - 1, Math.floor(v * png.height));
  const i = 4 * (y * png.width + x);
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
};

describe('robotTextures', () => {
  it('draws four 256² textures, the same every time', () => {
    for (const png of Object.values(tex)) expect([png.width, png.height]).toEqual([256, 256]);
    const again = robotTextures() as Record<Slot, Uint8Array>;
    const first = robotTextures() as Record<Slot, Uint8Array>;
    for (const k of Object.keys(first) as Slot[]) expect(Buffer.from(again[k]).equals(Buffer.from(first[k]))).toBe(true);
  });

  it('bakes occlusion into the grooves and keeps the panel middle unoccluded', () => {
    const middle = at(tex.occlusion, 0.3, 0.3)[0], groove = at(tex.occlusion, 0.08, 0.3)[0];
    expect(middle).toBeGreaterThan(250);
    expect(groove).toBeLessThan(middle * 0.6);
  });

  it('tilts the normal at a groove wall and leaves it flat in the panel', () => {
    expect(at(tex.normal, 0.3, 0.3)).toEqual([128, 128, 255]);
    // Just past the groove's centre line the height rises with u, so the normal leans towards −u.
    const wall = at(tex.normal, 0.08 + 0.006, 0.3);
    expect(wall[0]).toBeLessThan(108);
  });

  it('paints the panels as a dielectric and marks worn spots as bare metal', () => {
    const mr = tex.metallicRoughness;
    let metal = 0, paintRough = 0, n = 0;
    for (let i = 0; i < mr.data.length; i += 4) {
      n++;
      if (mr.data[i + 2] > 128) metal++;
      else paintRough += mr.data[i + 1] / 255;
    }
    expect(metal / n).toBeGreaterThan(0.01); // some wear…
    expect(metal / n).toBeLessThan(0.15); // …but mostly paint
    expect(paintRough / (n - metal)).toBeCloseTo(0.5, 1);
    const paint = at(tex.baseColor, 0.3, 0.25);
    expect(paint[0]).toBeGreaterThan(paint[2] + 100); // warm yellow-orange
  });
});
