// window.patina: the public script API. Tests, the embed bridge and later features use it;
// the README documents it.

import type { App, AppInfo } from './app';
import type { ParamStore } from './params/store';
import type { Params } from './params/schema';
import type { CheckedPartial } from './params/validate';
import { filesFromFileList, type InputFile } from './gltf/load';

export interface BundledModel {
  id: string;
  label: string;
  url: string;
}

export interface PatinaApi {
  ready: Promise<void>;
  get(): Params;
  set(partial: Partial<Params>): CheckedPartial;
  models(): BundledModel[];
  load(source: string | File[] | InputFile[]): Promise<void>;
  screenshot(options?: { scale?: number }): Promise<Blob>;
  info(): AppInfo;
}

export function createApi(
  app: App,
  store: ParamStore,
  models: BundledModel[],
  ready: Promise<void>,
  resolveModel: (idOrUrl: string) => string,
): PatinaApi {
  return {
    ready,
    get: () => store.get(),
    set: (partial) => store.set(partial),
    models: () => models.map((m) => ({ ...m })),
    async load(source) {
      if (typeof source === 'string') return app.load(resolveModel(source));
      const files = source.length && source[0] instanceof File ? await filesFromFileList(source as File[]) : (source as InputFile[]);
      return app.load(files);
    },
    screenshot: (options) => app.screenshot(options?.scale ?? 1),
    info: () => app.info(),
  };
}
