// Guided tours, one per thesis chapter, as data: each step sets a preset (src/params/presets.ts),
// optionally a few parameters and a camera, points at one control of the panel, quotes the thesis
// (Portuguese, verbatim from the full text in /work/shared/reference/, with an English
// translation) and asks for something the store can check. `solution` is a change that meets the
// check ("Show me" applies it; the tests use it too). The UI is tour-panel.ts, a lazy chunk.
// Links: ?tour=<chapter>&step=<n> (tour-link.ts).

import type { CameraPose } from '../params/camera-pose';
import type { ParamId, Params } from '../params/schema';

export interface TourQuote {
  /** verbatim from the thesis */
  readonly pt: string;
  readonly en: string;
  /** where in the thesis */
  readonly source: string;
}

export interface TourStep {
  readonly title: string;
  /** a preset id */
  readonly preset: string;
  /** applied on top of the preset */
  readonly params?: Partial<Params>;
  /** applied after the preset's model is on screen, on top of its home view (degrees, model units); absent: the home view */
  readonly camera?: Partial<CameraPose>;
  /** the control to look at */
  readonly focus: ParamId;
  readonly quote: TourQuote;
  /** what to do, in words */
  readonly task: string;
  /** whether the store meets the task */
  readonly done: (p: Readonly<Params>) => boolean;
  /** one change that meets it */
  readonly solution: Partial<Params>;
}

export interface Tour {
  readonly chapter: number;
  readonly title: string;
  readonly steps: readonly TourStep[];
}

const CHAPTER_1: Tour = {
  chapter: 1,
  title: 'Noise and the nature studies',
  steps: [
    {
      title: 'Octaves: detail on detail',
      preset: 'marble-vase',
      params: { debugView: 'fbm', octaves: 2 },
      focus: 'octaves',
      quote: {
        pt: 'A solução para lidar com todos esses detalhes é simples. Várias funções de ruído com frequências e amplitudes variadas são criadas. Essas funções são chamadas de oitavas.',
        en: 'The solution for handling all these details is simple. Several noise functions with varied frequencies and amplitudes are created. These functions are called octaves.',
        source: 'section 1.3, Construção do Ruído',
      },
      task: 'The view shows the fBm itself with 2 octaves: smooth blobs. Raise Octaves to 6 or more and watch finer and finer detail come in (the Noise lab plots each octave).',
      done: (p) => p.octaves >= 6,
      solution: { octaves: 6 },
    },
    {
      title: 'Persistence: how much the fine octaves count',
      preset: 'marble-vase',
      params: { debugView: 'fbm', octaves: 6, persistence: 0.7 },
      focus: 'persistence',
      quote: {
        pt: 'Uma configuração mais padrão seria uma persistência menor que 1.0 que diminui o efeito de oitavas de maior frequência.',
        en: 'A more standard setting would be a persistence below 1.0, which lessens the effect of the higher-frequency octaves.',
        source: 'section 1.3, Persistência',
      },
      task: 'Lower Persistence to 0.3 or less: each octave gets less than a third of the one before, and only the coarse shapes stay.',
      done: (p) => p.persistence <= 0.3,
      solution: { persistence: 0.3 },
    },
    {
      title: 'Marble: sine stripes bent by fBm',
      preset: 'marble-vase',
      focus: 'marbleDistortion',
      camera: { yaw: 20, pitch: 10 },
      quote: {
        pt: 'O resultado é o valor absoluto do seno da coordenada x da posição (pois os veios estão na vertical) somado com a função de soma de oitavas.',
        en: 'The result is the absolute value of the sine of the position’s x coordinate (because the veins are vertical) added to the sum-of-octaves function.',
        source: 'section 1.4, Figure 6',
      },
      task: 'Set Marble distortion s to 0: without the fBm the veins become the straight stripes |sin(k·x)|.',
      done: (p) => p.marbleDistortion === 0,
      solution: { marbleDistortion: 0 },
    },
  ],
};

const CHAPTER_2: Tour = {
  chapter: 2,
  title: 'Physically based rendering',
  steps: [
    {
      title: 'Phong against PBR',
      preset: 'fig12-phong',
      focus: 'shading',
      quote: {
        pt: 'Como a renderização com base em física visa imitar a luz de uma maneira fisicamente plausível, geralmente parece mais realista em comparação com outros algoritmos de iluminação bastante usados em computação gráfica, como Phong e Blinn-Phong.',
        en: 'As physically based rendering aims to imitate light in a physically plausible way, it usually looks more realistic than other lighting algorithms widely used in computer graphics, such as Phong and Blinn-Phong.',
        source: 'chapter 2, Figure 12',
      },
      task: 'The robot is shaded with Blinn-Phong: a plastic-looking white highlight. Switch Shading to PBR and see the metal take its colour from the albedo.',
      done: (p) => p.shading === 'pbr',
      solution: { shading: 'pbr' },
    },
    {
      title: 'Roughness: microfacets',
      preset: 'fig11-pbr',
      params: { roughness: 0.2 },
      focus: 'roughness',
      quote: {
        pt: 'Uma superfície mais áspera obtém reflexos mais amplos e borrados, enquanto uma superfície lisa obtém reflexos focados e claros.',
        en: 'A rougher surface gets wider, blurred reflections, while a smooth surface gets focused, clear reflections.',
        source: 'section 2.2, Rugosidade',
      },
      task: 'Raise Roughness to 0.7 or more: the highlights widen and dim, and the energy they carry stays the same (the normal distribution D spreads).',
      done: (p) => p.roughness >= 0.7,
      solution: { roughness: 0.7 },
    },
    {
      title: 'Metallic: no diffuse colour',
      preset: 'fig20a',
      focus: 'metallic',
      quote: {
        pt: 'Por isso, superfícies metálicas não mostram cor difusa [3].',
        en: 'That is why metallic surfaces show no diffuse colour [3].',
        source: 'section 2.1.2, Conservação de energia',
      },
      task: 'Set Metallic to 0: the teapot becomes a dielectric, with a diffuse body and a faint white highlight (F0 = 0.04) instead of a coloured mirror.',
      done: (p) => p.metallic === 0,
      solution: { metallic: 0 },
    },
  ],
};

const CHAPTER_3: Tour = {
  chapter: 3,
  title: 'Imperfections: dirt and bump',
  steps: [
    {
      title: 'Dirt: light and heavy',
      preset: 'fig13-light-dirt',
      focus: 'dirtFractal',
      quote: {
        pt: 'A primeira gerava um aspecto de uma sujeira menos pesada e a segunda de uma sujeira pesada.',
        en: 'The first gave the look of lighter dirt and the second of heavy dirt.',
        source: 'section 3.1, Figures 13–14',
      },
      task: 'The robot wears light dirt from turbulence. Switch the dirt’s Fractal to fBm for the heavy dirt of Figure 13.',
      done: (p) => p.dirtOn && p.dirtFractal === 'fbm',
      solution: { dirtFractal: 'fbm' },
    },
    {
      title: 'Unclamped bump looks polluted',
      preset: 'fig17a',
      focus: 'bumpThresholdOn',
      quote: {
        pt: 'Isso acontece porque em todos os pontos da malha a normal foi perturbada causando uma impressão de diferentes elevações em todos os pontos.',
        en: 'This happens because the normal was perturbed at every point of the mesh, giving an impression of different elevations everywhere.',
        source: 'section 3.2.3, Figure 17 (a)',
      },
      task: 'The turbulence bumps every point. Turn the Threshold on, so that h = min(threshold, turbulence).',
      done: (p) => p.bumpOn && p.bumpThresholdOn,
      solution: { bumpThresholdOn: true },
    },
    {
      title: 'Scratches from a low threshold',
      preset: 'fig17b',
      focus: 'bumpThreshold',
      quote: {
        pt: 'No caso da função de cálculo de *z* que utilizava a função de turbulência, os valores 0.05 e 0.1 na função de *min* foram os que geraram melhores resultados que se assemelhavam à arranhões.',
        en: 'For the z function that used turbulence, the values 0.05 and 0.1 in the min function gave the best results, resembling scratches.',
        source: 'section 3.2.3, Figure 17',
      },
      task: 'Lower the threshold until only scratches remain: 0.1 or below (the Noise lab shades the valleys that survive).',
      done: (p) => p.bumpOn && p.bumpThresholdOn && p.bumpFractal === 'turbulence' && p.bumpThreshold <= 0.1,
      solution: { bumpThreshold: 0.1 },
    },
    {
      title: 'Corrosion from fBm',
      preset: 'fig18b',
      focus: 'bumpFractal',
      quote: {
        pt: 'Nesse caso, as imperfeições se assemelham mais com corrosões, como pode-se perceber na Figura 18 (d) e Figura 18 (e).',
        en: 'In this case the imperfections look more like corrosion, as Figure 18 (d) and Figure 18 (e) show.',
        source: 'section 3.2.3, Figure 18',
      },
      task: 'With fBm as the height, lower the threshold to 0.1 or below for the pitted corrosion of Figure 18 (d–e).',
      done: (p) => p.bumpOn && p.bumpThresholdOn && p.bumpFractal === 'fbm' && p.bumpThreshold <= 0.1,
      solution: { bumpThreshold: 0.05 },
    },
  ],
};

export const TOURS: readonly Tour[] = [CHAPTER_1, CHAPTER_2, CHAPTER_3];

export function tourByChapter(chapter: number): Tour | undefined {
  return TOURS.find((t) => t.chapter === chapter);
}
