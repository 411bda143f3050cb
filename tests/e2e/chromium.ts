// Launch settings shared by every Playwright config: Debian's Chromium with software WebGL2.
import { existsSync } from 'node:fs';

export const chromiumPath =
  [process.env.CHROMIUM_PATH, '/usr/bin/chromium'].find((p) => p && existsSync(p)) ?? '/usr/bin/chromium';

export const chromiumArgs = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
  '--disable-gpu-sandbox',
];

/** The settings every Playwright config shares: small viewport, Debian's Chromium, our server. */
export function browserTestSettings(port: number, serveCommand: string) {
  return {
    reporter: [['list']] as [string][],
    use: {
      baseURL: `http://127.0.0.1:${port}/`,
      viewport: { width: 320, height: 240 },
      deviceScaleFactor: 1,
      launchOptions: { executablePath: chromiumPath, args: chromiumArgs },
    },
    webServer: {
      command: serveCommand,
      url: `http://127.0.0.1:${port}/`,
      reuseExistingServer: !process.env.CI,
      timeout: 60_000,
    },
  };
}
