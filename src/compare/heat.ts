// |A − B| as a heat map: per pixel the largest channel difference of two same-size RGBA images,
// times HEAT_GAIN, through a black → red → yellow → white ramp (a "hot" colour map, so a small
// difference still shows and zero stays black). Pure: no DOM.

/** Differences are multiplied by this before the ramp: 64 of 255 levels already reads white. */
export const HEAT_GAIN = 4;

export interface Pixels {
  data: ArrayLike<number>;
  width: number;
  height: number;
}

/** The hot ramp at t in [0, 1]: black, red at 1/3, yellow at 2/3, white at 1. */
export function hotColour(t: number): [number, number, number] {
  const x = Math.min(1, Math.max(0, t)) * 3;
  return [Math.min(1, x), Math.min(1, Math.max(0, x - 1)), Math.min(1, Math.max(0, x - 2))].map((c) => Math.round(c * 255)) as [number, number, number];
}

/** RGBA bytes of the heat map of |a − b| (opaque). */
export function differenceHeatBytes(a: Pixels, b: Pixels): Uint8ClampedArray<ArrayBuffer> {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`cannot compare a ${a.width}×${a.height} image with a ${b.width}×${b.height} one`);
  const out = new Uint8ClampedArray(new ArrayBuffer(a.width * a.height * 4));
  for (let i = 0; i < out.length; i += 4) {
    const d = Math.max(Math.abs(a.data[i] - b.data[i]), Math.abs(a.data[i + 1] - b.data[i + 1]), Math.abs(a.data[i + 2] - b.data[i + 2]));
    const [r, g, bl] = hotColour((d * HEAT_GAIN) / 255);
    out[i] = r;
    out[i + 1] = g;
    out[i + 2] = bl;
    out[i + 3] = 255;
  }
  return out;
}

/** The same as an ImageData for a 2D canvas. */
export function differenceHeat(a: ImageData, b: ImageData): ImageData {
  return new ImageData(differenceHeatBytes(a, b), a.width, a.height);
}
