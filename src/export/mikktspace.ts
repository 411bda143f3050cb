// MikkTSpace tangents (the standard glTF asks for when a file has no TANGENT, and what Blender
// and glTF-Transform's tangents() compute), from the `mikktspace` package's WebAssembly build,
// loaded when an export first needs it. The package's own JavaScript glue imports the .wasm as an
// ES module, which needs a bundler plugin; this file is a small binding to the same exports
// (wasm-bindgen ABI: generateTangents(retptr, ptr, len, …) writes the result's pointer and length
// at retptr). Input is unindexed (three vertices per triangle); output is xyzw per vertex with
// MikkTSpace's sign convention, which glTF's handedness w is the negation of (glTF-Transform's
// tangents() negates it the same way).

import wasmUrl from 'mikktspace/dist/module/mikktspace_module_bg.wasm?url';

interface MikkExports {
  memory: WebAssembly.Memory;
  generateTangents(retptr: number, p: number, pl: number, n: number, nl: number, t: number, tl: number): void;
  __wbindgen_add_to_stack_pointer(delta: number): number;
  __wbindgen_malloc(bytes: number): number;
  __wbindgen_free(ptr: number, bytes: number): void;
}

export type GenerateTangents = (positions: Float32Array, normals: Float32Array, uvs: Float32Array) => Float32Array;

/** Binds an instantiated module's exports (tests pass the bytes from disk). */
export async function mikkTSpaceFromBytes(bytes: BufferSource): Promise<GenerateTangents> {
  const errors: unknown[] = [];
  const imports = {
    './mikktspace_module_bg.js': {
      // Rust panics arrive as a string, then are thrown back: keep them in a small table.
      __wbindgen_string_new: (ptr: number, len: number) => errors.push(new TextDecoder().decode(new Uint8Array(wasm.memory.buffer, ptr, len))) - 1,
      __wbindgen_rethrow: (index: number) => {
        throw new Error(`MikkTSpace failed: ${String(errors[index])}`);
      },
    },
  };
  const { instance } = await WebAssembly.instantiate(bytes, imports);
  const wasm = instance.exports as unknown as MikkExports;
  const pass = (a: Float32Array): number => {
    const ptr = wasm.__wbindgen_malloc(a.length * 4);
    new Float32Array(wasm.memory.buffer, ptr, a.length).set(a);
    return ptr;
  };
  return (positions, normals, uvs) => {
    const n = positions.length / 3;
    if (normals.length !== n * 3 || uvs.length !== n * 2 || n % 3 !== 0) throw new Error('MikkTSpace needs unindexed triangles with a normal and a UV per corner');
    const retptr = wasm.__wbindgen_add_to_stack_pointer(-16);
    try {
      wasm.generateTangents(retptr, pass(positions), positions.length, pass(normals), normals.length, pass(uvs), uvs.length);
      const [ptr, len] = new Int32Array(wasm.memory.buffer, retptr, 2);
      const tangents = new Float32Array(wasm.memory.buffer, ptr, len).slice();
      wasm.__wbindgen_free(ptr, len * 4);
      for (let i = 3; i < tangents.length; i += 4) tangents[i] = -tangents[i];
      return tangents;
    } finally {
      wasm.__wbindgen_add_to_stack_pointer(16);
    }
  };
}

let loaded: Promise<GenerateTangents> | null = null;

export function loadMikkTSpace(): Promise<GenerateTangents> {
  loaded ??= fetch(wasmUrl)
    .then((r) => {
      if (!r.ok) throw new Error(`the MikkTSpace module failed to download (HTTP ${r.status})`);
      return r.arrayBuffer();
    })
    .then(mikkTSpaceFromBytes);
  loaded.catch(() => (loaded = null)); // a later export may try again
  return loaded;
}
