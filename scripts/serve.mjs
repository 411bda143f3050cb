#!/usr/bin/env node
// A small static file server for the browser tests: serves a folder (dist/) on loopback, plus
// optional extra mounts (`--mount /corpus/=../shared/corpus`). No caching, no directory listing.
// Usage: node scripts/serve.mjs DIR [--port N] [--mount PREFIX=DIR]...
import { createServer } from 'node:http';
import { createReadStream, statSync } from 'node:fs';
import { extname, join, normalize, resolve, sep } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css',
  '.json': 'application/json', '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.webp': 'image/webp',
  '.svg': 'image/svg+xml', '.wasm': 'application/wasm', '.glb': 'model/gltf-binary', '.gltf': 'model/gltf+json',
  '.bin': 'application/octet-stream', '.ktx2': 'image/ktx2',
};

function parseArgs(argv) {
  const opts = { root: 'dist', port: 4179, mounts: [] };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--port') opts.port = Number(argv[++i]);
    else if (a === '--mount') {
      const [prefix, dir] = argv[++i].split('=');
      opts.mounts.push({ prefix, dir: resolve(dir) });
    } else opts.root = a;
  }
  opts.mounts.push({ prefix: '/', dir: resolve(opts.root) });
  return opts;
}

export function startServer({ root = 'dist', port = 0, mounts = [] } = {}) {
  const all = [...mounts, { prefix: '/', dir: resolve(root) }];
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const mount = all.find((m) => path.startsWith(m.prefix));
    let file = normalize(join(mount.dir, path.slice(mount.prefix.length)));
    if (!file.startsWith(mount.dir + sep) && file !== mount.dir) {
      res.writeHead(403).end('forbidden');
      return;
    }
    try {
      if (statSync(file).isDirectory()) file = join(file, 'index.html');
      const size = statSync(file).size;
      res.writeHead(200, { 'Content-Type': TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream', 'Content-Length': size, 'Cache-Control': 'no-store' });
      createReadStream(file).pipe(res);
    } catch {
      res.writeHead(404, { 'Content-Type': 'text/plain' }).end(`not found: ${path}`);
    }
  });
  return new Promise((res) => server.listen(port, '127.0.0.1', () => res(server)));
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const opts = parseArgs(process.argv.slice(2));
  const server = await startServer({ root: opts.root, port: opts.port, mounts: opts.mounts.slice(0, -1) });
  console.log(`serving ${opts.root} at http://127.0.0.1:${server.address().port}/`);
}
