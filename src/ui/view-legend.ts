// The legend of the pipeline-stage views: while `debugView` shows something other than the lit
// image, a small card over the canvas names what is shown and how to read it — a grey scale from
// 0 (black) to 1 (white) for the scalar views (noise, masks, AO, curvature), or what the colours
// mean for the others. It reads the parameter by id and never draws a frame itself.

import type { EnumParam, ParamDef } from '../params/schema';

export interface Legend {
  title: string;
  /** Labels of the two ends of a black-to-white scale, or null for a colour view. */
  scale: [low: string, high: string] | null;
  meaning: string;
}

const SCALARS: Readonly<Record<string, { scale: [string, string]; meaning: string }>> = {
  fbm: { scale: ['−1', '1'], meaning: 'grey 0.5 is zero: fBm · 0.5 + 0.5' },
  turbulence: { scale: ['0', '1'], meaning: 'Σ a·|noise|' },
  marble: { scale: ['0', '1'], meaning: '|sin(k·axis + s·fBm)|' },
  height: { scale: ['−0.25', '0.25'], meaning: 'the bump height h(p) · 2 + 0.5' },
  roughness: { scale: ['0 smooth', '1 rough'], meaning: 'roughness after the layers' },
  metallic: { scale: ['0 dielectric', '1 metal'], meaning: 'metallic after the layers' },
  relief: { scale: ['0', '1'], meaning: 'where the relief colour goes' },
  ao: { scale: ['0 enclosed', '1 open'], meaning: 'per-vertex ambient occlusion within half the model radius' },
  curvature: { scale: ['concave', 'convex'], meaning: 'mean curvature R·H; grey is flat, the ends are twice the rounded-edge curvature' },
  'mask-edge': { scale: ['0', '1 worn'], meaning: 'convex feature edges and rounded edges, after break-up' },
  'mask-cavity': { scale: ['0', '1 grime'], meaning: 'concave edges, hollows and occlusion, after break-up' },
  'mask-up': { scale: ['0', '1 dust'], meaning: 'facing the up direction, times the occlusion, after break-up' },
  'mask-height': { scale: ['0', '1'], meaning: 'a band from the bottom (or top), after break-up' },
  'brdf-d': { scale: ['0', '1 peak'], meaning: 'GGX D(n·h) of the light shown, over its peak 1/(πα²): white at the highlight' },
  'brdf-g': { scale: ['0 shadowed', '1'], meaning: 'Smith G(n·v, n·l) of the light shown' },
  'brdf-kd': { scale: ['0', '1'], meaning: 'k_d = (1 − F)(1 − metallic) of the light shown: the share left for diffuse, 0 on a metal' },
  octaves: { scale: ['0', 'all octaves'], meaning: 'the octaves band-limiting keeps: Σ weights ÷ the octave count' },
};

const COLOURS: Readonly<Record<string, string>> = {
  normal: 'the shading normal: red +x, green +y, blue +z (N · 0.5 + 0.5)',
  albedo: 'the albedo after the layers, unlit',
  'brdf-f': 'Fresnel F = F0 + (1 − F0)(1 − v·h)⁵ of the light shown, 0 black … 1 white per channel',
  diffuse: 'k_d·c/π·(n·l)·radiance summed over the lights, tone-mapped like the final image',
  specular: 'D·G·F/(4 n·v n·l)·(n·l)·radiance summed over the lights, tone-mapped like the final image',
  'light-contribution': "the light shown's diffuse + specular, tone-mapped like the final image",
  'height-contour': 'the bump height (grey −0.25 … 0.25) with the threshold contour f = threshold in red',
};

/** The legend for `view` (the option value), using the option's label as its title; null for the lit image. */
export function legendFor(def: EnumParam | null, view: unknown): Legend | null {
  const value = String(view ?? 'final');
  if (value === 'final') return null;
  const title = def?.options.find((o) => o.value === value)?.label ?? value;
  const scalar = SCALARS[value] ?? (value.startsWith('mask-') ? { scale: ['0', '1 applies'] as [string, string], meaning: "this layer's final mask: where its amount applies" } : undefined);
  if (scalar) return { title, scale: scalar.scale, meaning: scalar.meaning };
  return { title, scale: null, meaning: COLOURS[value] ?? '' };
}

export interface LegendStore {
  peek(): Readonly<Record<string, unknown>>;
  subscribe(listener: (changed: ReadonlySet<string>) => void): () => void;
}

export class ViewLegend {
  private readonly def: EnumParam | null;
  private readonly unsubscribe: () => void;

  constructor(
    private store: LegendStore,
    private el: HTMLElement,
    schema: readonly ParamDef[],
  ) {
    const def = schema.find((p) => p.id === 'debugView');
    this.def = def?.type === 'enum' ? def : null;
    this.unsubscribe = store.subscribe((changed) => {
      if (changed.has('debugView')) this.show();
    });
    this.show();
  }

  private show(): void {
    const legend = legendFor(this.def, this.store.peek().debugView);
    this.el.hidden = legend === null;
    if (!legend) return;
    const title = Object.assign(document.createElement('strong'), { textContent: legend.title });
    const parts: HTMLElement[] = [title];
    if (legend.scale) {
      const bar = Object.assign(document.createElement('div'), { className: 'legend-scale' });
      bar.append(
        Object.assign(document.createElement('span'), { textContent: legend.scale[0] }),
        Object.assign(document.createElement('span'), { className: 'legend-ramp', ariaHidden: 'true' }),
        Object.assign(document.createElement('span'), { textContent: legend.scale[1] }),
      );
      parts.push(bar);
    }
    if (legend.meaning) parts.push(Object.assign(document.createElement('span'), { className: 'legend-meaning', textContent: legend.meaning }));
    this.el.replaceChildren(...parts);
  }

  dispose(): void {
    this.unsubscribe();
  }
}
