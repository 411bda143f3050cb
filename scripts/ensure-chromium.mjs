#!/usr/bin/env node
// Finds the Chromium the browser tests drive: $CHROMIUM_PATH, then Debian's /usr/bin/chromium.
// Playwright's own browser download is impossible here, so when neither exists we install
// Debian's package (as root) or stop with a one-line instruction.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';

export function findChromium() {
  const candidates = [process.env.CHROMIUM_PATH, '/usr/bin/chromium'].filter(Boolean);
  return candidates.find((p) => existsSync(p)) ?? null;
}

function main() {
  const found = findChromium();
  if (found) {
    console.log(`chromium: ${found}`);
    return;
  }
  const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!isRoot) {
    console.error('Chromium not found: run `sudo apt-get install -y chromium` (or set CHROMIUM_PATH) and try again.');
    process.exit(1);
  }
  console.log('chromium: not found, installing Debian package with apt-get …');
  execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', {
    stdio: 'inherit',
  });
  if (!findChromium()) {
    console.error('Chromium install failed: run `apt-get install -y chromium` and try again.');
    process.exit(1);
  }
}

if (import.meta.url === `file://${process.argv[1]}`) main();
