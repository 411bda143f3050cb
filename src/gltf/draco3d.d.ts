// draco3d ships no type declarations. Only what Patina (and its tests) call is declared.

declare module 'draco3d/draco_decoder_nodejs.js' {
  const createDecoderModule: (options?: { wasmBinary?: ArrayBuffer }) => Promise<unknown>;
  export default createDecoderModule;
}

declare module 'draco3d' {
  export function createDecoderModule(options?: { wasmBinary?: ArrayBuffer }): Promise<unknown>;
  export function createEncoderModule(options?: { wasmBinary?: ArrayBuffer }): Promise<unknown>;
}
