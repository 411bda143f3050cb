// Every key of the page URL that is not a parameter id, in one table: what it means, whether the
// link writer owns it (rewrites it from the state) and whether it only makes sense inside an
// iframe (dropped from "open the full app"). The lists other modules use are derived from it.

export interface PageKey {
  key: string;
  meaning: string;
  /** Written by the link from the current state (so a rewrite replaces it). */
  written?: boolean;
  /** Only meaningful in an embed; "open the full app" drops it. */
  embedOnly?: boolean;
}

export const PAGE_KEYS = [
  { key: 'model', meaning: 'bundled model id or URL of the model to open', written: true },
  { key: 'cam', meaning: 'camera pose yaw,pitch,distance,tx,ty,tz[,fovY]', written: true },
  { key: 'preset', meaning: 'preset applied under the explicit parameters', written: true },
  { key: 'height', meaning: 'the live height function: base64url of its GLSL source', written: true },
  { key: 'embed', meaning: 'embed=1: no panel, a small overlay', embedOnly: true },
  { key: 'controls', meaning: 'controls=0: no UI at all', embedOnly: true },
  { key: 'zoom', meaning: 'zoom=0: the wheel scrolls the host page', embedOnly: true },
  { key: 'allowOrigin', meaning: 'origins the postMessage API accepts', embedOnly: true },
  { key: 'bg', meaning: 'bg=transparent, or a short alias of the background colour', embedOnly: true },
  { key: 'bench', meaning: 'bench=1: the benchmark page instead of the app' },
  { key: 'w', meaning: 'benchmark canvas width' },
  { key: 'h', meaning: 'benchmark canvas height' },
  { key: 'waterRes', meaning: 'benchmark water grid resolution' },
  { key: 't', meaning: 'animation clock frozen at this many seconds' },
  { key: 'compare', meaning: 'split view: side B is a preset (compare=fig12-phong) or one change (compare=shading:phong)' },
  { key: 'sweep', meaning: 'sweep sheet of one or two parameters (sweep=metallic:0,0.5,1;roughness:0.1,0.5,0.9)' },
  { key: 'lab', meaning: 'lab=1: open the noise lab panel' },
  { key: 'tour', meaning: 'tour=<chapter>: a guided tour of a thesis chapter (1, 2, 3)' },
  { key: 'step', meaning: 'step=<n>: the step of the tour, from 1' },
] as const satisfies readonly PageKey[];

export type PageKeyName = (typeof PAGE_KEYS)[number]['key'];

const keysWhere = (pick: (k: PageKey) => boolean | undefined): readonly PageKeyName[] =>
  PAGE_KEYS.filter((k: PageKey) => pick(k)).map((k) => k.key);

/** Query keys that are not schema ids. A schema id must never take one of these names. */
export const RESERVED_KEYS: readonly PageKeyName[] = PAGE_KEYS.map((k) => k.key);

/** Keys the link writer owns besides the parameter ids. */
export const WRITTEN_KEYS: readonly PageKeyName[] = keysWhere((k) => k.written);

/** Keys of the page URL that only make sense inside an iframe; dropped from "open the full app". */
export const EMBED_ONLY_KEYS: readonly PageKeyName[] = keysWhere((k) => k.embedOnly);
