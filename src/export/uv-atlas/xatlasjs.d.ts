// Types for the parts of xatlasjs (no bundled types) that Patina imports: its Node build, used by the unit tests.
declare module 'xatlasjs/dist/node/xatlas.js' {
  const createXAtlasModule: (moduleArg?: object) => Promise<unknown>;
  export default createXAtlasModule;
}
declare module 'xatlasjs/dist/node/api.mjs' {
  export const Api: (createModule: (moduleArg?: object) => Promise<unknown>) => new (
    onLoad: () => void,
    locateFile?: (path: string, dir: string) => string,
    onAtlasProgress?: (category: number, percent: number) => void,
  ) => import('./atlas-core').XatlasApi;
}
