// What the browser tests and the frame-rate benchmark share: Debian's Chromium headless through playwright-core
// (WebGL through SwiftShader), pages that fail on any console error, and the real binaries as child processes.
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

export const SKIP = 77; // ctest's SKIP_RETURN_CODE

export const config = {
  bin: process.env.GRASP_BIN_DIR,
  modules: process.env.GRASP_WEB_MODULES,
  web: process.env.GRASP_WEB_DIR,
  chromium: process.env.CHROMIUM || '/usr/bin/chromium',
  screenshots: process.env.GRASP_SCREENSHOT_DIR,
};

// Exits with SKIP (and says why) when what the browser tests need is not here.
export function requireBrowser() {
  const missing = [];
  if (!config.web || !existsSync(path.join(config.web, 'index.html'))) missing.push(`the built GUI (${config.web}/index.html)`);
  if (!config.modules || !existsSync(path.join(config.modules, 'playwright-core'))) missing.push('playwright-core (npm)');
  if (!existsSync(config.chromium)) missing.push(`Chromium at ${config.chromium} (Debian's chromium package)`);
  if (missing.length) {
    console.log(`SKIPPED: the browser tests need ${missing.join(', ')}`);
    process.exit(SKIP);
  }
}

export async function launch() {
  const { chromium } = createRequire(path.join(config.modules, 'x.js'))('playwright-core');
  return chromium.launch({
    executablePath: config.chromium,
    args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox', '--ignore-gpu-blocklist'],
  });
}

// A page that records every console error and uncaught exception (`errors`), every HTTP answer of 400 or more
// (`failures`, "METHOD path status": Chromium logs each as a console error too, and a test provokes some on purpose)
// and every URL it requested (`requested`).
export async function open(browser, url, viewport = { width: 1280, height: 800 }) {
  const page = await browser.newPage({ viewport });
  page.errors = [];
  page.failures = [];
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) page.errors.push(`console: ${m.text()}`);
  });
  page.on('response', (r) => {
    if (r.status() >= 400) page.failures.push(`${r.request().method()} ${new URL(r.url()).pathname} ${r.status()}`);
  });
  page.on('pageerror', (e) => page.errors.push(`exception: ${e.message}`));
  page.requested = []; // every URL the page asked for, from its first request on
  page.on('request', (r) => page.requested.push(r.url()));
  // A software rasteriser on a loaded 2-core machine (the sanitizer run beside the other tests) is slow: be patient.
  page.setDefaultTimeout(120000);
  await page.goto(url, { timeout: 120000 });
  await page.waitForSelector('body[data-ready]', { timeout: 120000 });
  const ready = await page.getAttribute('body', 'data-ready');
  if (ready !== 'true') throw new Error(`the GUI did not start: ${await page.textContent('#problem')}`);
  return page;
}

export async function screenshot(page, name) {
  if (!config.screenshots) return;
  await page.evaluate(() => window.grasp.viewer.nextFrame());
  mkdirSync(config.screenshots, { recursive: true });
  await page.screenshot({ path: path.join(config.screenshots, `${name}.png`) });
}

// How much of the 3-D canvas is neither the clear colour nor empty: read back from the drawing buffer once the
// renderer says it has drawn a frame of the scene as it is when this is called (however slow the rasteriser).
export async function paintedShare(page) {
  return page.evaluate(async () => {
    await window.grasp.viewer.nextFrame();
    const source = document.querySelector('#viewport canvas');
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const context = copy.getContext('2d');
    context.drawImage(source, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    let painted = 0;
    for (let i = 0; i < data.length; i += 4) {
      const clear = Math.abs(data[i] - 0xe9) < 6 && Math.abs(data[i + 1] - 0xed) < 6 && Math.abs(data[i + 2] - 0xf1) < 6;
      if (!clear && data[i + 3] > 0) painted += 1;
    }
    return painted / (data.length / 4);
  });
}

// A child process whose output lines are kept; waitFor(regex) resolves with the first line that matches.
export function start(program, args, options = {}) {
  const child = spawn(program, args, { stdio: ['ignore', 'pipe', 'pipe'], ...options });
  const lines = [];
  const waiters = [];
  let exited = null;
  const take = (chunk, stream) => {
    for (const line of chunk.toString().split('\n')) {
      if (!line) continue;
      lines.push(line);
      if (process.env.GRASP_VERBOSE) console.log(`[${path.basename(program)} ${stream}] ${line}`);
      for (const w of [...waiters]) {
        if (w.pattern.test(line)) {
          waiters.splice(waiters.indexOf(w), 1);
          w.resolve(line);
        }
      }
    }
  };
  child.stdout.on('data', (c) => take(c, 'out'));
  child.stderr.on('data', (c) => take(c, 'err'));
  const ended = new Promise((resolve) => child.on('exit', (code, signal) => {
    exited = { code, signal };
    for (const w of waiters) w.reject(new Error(`${program} ended (${code ?? signal}) before printing ${w.pattern}:\n${lines.slice(-15).join('\n')}`));
    resolve(exited);
  }));
  return {
    child, lines, ended,
    waitFor(pattern, timeoutMs = 60000) {
      const seen = lines.find((l) => pattern.test(l));
      if (seen) return Promise.resolve(seen);
      if (exited) return Promise.reject(new Error(`${program} has ended: ${lines.slice(-15).join('\n')}`));
      return new Promise((resolve, reject) => {
        const waiter = { pattern, resolve, reject };
        waiters.push(waiter);
        setTimeout(() => {
          if (waiters.includes(waiter)) {
            waiters.splice(waiters.indexOf(waiter), 1);
            reject(new Error(`no line matched ${pattern} within ${timeoutMs} ms:\n${lines.slice(-15).join('\n')}`));
          }
        }, timeoutMs);
      });
    },
  };
}

// Runs the named checks in order; prints each, exits 1 at the first failure (the rest depend on it). `cleanup`
// hears whether one failed.
export async function run(checks, cleanup = async () => {}) {
  let failed = false;
  for (const [name, check] of checks) {
    const started = Date.now();
    try {
      await check();
      console.log(`ok    ${name} (${Date.now() - started} ms)`);
    } catch (e) {
      console.log(`FAIL  ${name}: ${e.stack || e.message}`);
      failed = true;
      break;
    }
  }
  await cleanup(failed);
  process.exit(failed ? 1 : 0);
}
