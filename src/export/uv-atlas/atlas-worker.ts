// The UV atlas worker (issue 12): xatlasjs' prebuilt worker bundle, which compiles xatlas' WebAssembly
// and exposes its `Api` class over comlink to the page (index.ts drives it). Nothing else runs here.
import 'xatlasjs/dist/xatlas.js';
