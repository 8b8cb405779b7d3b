// The console's live view at a real match's stream rate: a real hamr-manager
// on 127.0.0.1:0 plays a real-time 11 v 11 match (one frame per 100 ms
// cycle, as rcssserver's monitors get them), headless Debian chromium opens
// its live page, and for MEASURE_SECONDS seconds the page's own counters say how
// many animation frames ran and were dropped, how long a draw took and how
// much of the time the stream's messages took. The console test measures the
// same counters under a synchronous match, whose 22 robots and simulator
// keep both cores busy; this measures the page when the match runs at the
// pace people watch it.
//
//   cmake --build build --target hamr-manager hamr-sim hamr-agent
//   npm ci --prefix tests/web
//   node bench/web/live_view.mjs [BUILD_DIR]        (BUILD_DIR defaults to build)
//
// Environment: MEASURE_SECONDS (10), HAMR_CHROMIUM (/usr/bin/chromium). Everything it
// starts is stopped before it exits.
import { spawn } from 'node:child_process';
import crypto from 'node:crypto';
import { once } from 'node:events';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import readline from 'node:readline';
import { fileURLToPath, pathToFileURL } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const build = path.resolve(process.argv[2] ?? path.join(repo, 'build'));
const seconds = Number(process.env.MEASURE_SECONDS ?? 10);
const chromium_path = process.env.HAMR_CHROMIUM || '/usr/bin/chromium';
const flags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

const driver = path.join(repo, 'tests/web/node_modules/playwright-core/index.mjs');
if (!fs.existsSync(driver)) {
  console.error('live_view: playwright-core is not installed: run npm ci --prefix tests/web');
  process.exit(2);
}
const { chromium } = await import(pathToFileURL(driver).href);

const token = crypto.randomBytes(16).toString('hex');
const temp = fs.mkdtempSync(path.join(os.tmpdir(), 'hamr-live-view-'));
const manager = spawn(path.join(build, 'server/app/hamr-manager'), [
  '--listen', '127.0.0.1:0', '--db', path.join(temp, 'hamr.db'), '--web-root', path.join(repo, 'web'),
  '--data-dir', path.join(temp, 'data'), '--sim', path.join(build, 'sim/match/hamr-sim'),
  '--agent', path.join(build, 'agent/hamr-agent'), '--port-base', String(41000 + (process.pid % 100) * 30),
], { env: { ...process.env, HAMR_TOKEN: token }, stdio: ['ignore', 'pipe', 'inherit'] });
let context = null;

async function stop() {
  if (context) await context.close();
  if (manager.exitCode === null && manager.signalCode === null) {
    const exited = once(manager, 'exit');
    manager.kill('SIGTERM');
    await exited;
  }
  fs.rmSync(temp, { recursive: true, force: true });
}

async function api(method, route, body) {
  const response = await fetch(`${base}api/v1${route}`, {
    method, headers: { Authorization: `Bearer ${token}`, 'Content-Type': 'application/json' },
    body: body ? JSON.stringify(body) : undefined,
  });
  const json = await response.json();
  if (!response.ok) throw new Error(`${method} ${route}: ${response.status} ${JSON.stringify(json)}`);
  return json;
}

let base = '';
try {
  base = await new Promise((resolve, reject) => {
    readline.createInterface({ input: manager.stdout }).on('line', (line) => {
      const found = line.match(/hamr-manager listening on (http:\/\/\S+\/)/);
      if (found) resolve(found[1]);
    });
    manager.once('exit', (code) => reject(new Error(`hamr-manager exited (code ${code})`)));
  });
  const match = await api('POST', '/matches', {
    server: { kind: 'embedded', synch_mode: false, half_time: 300, seed: 5 },
    left: { name: 'HAMR', architecture: 'hamr', players: 11 },
    right: { name: 'Reactive', architecture: 'reactive', players: 11 },
  });
  for (let waited = 0; ; waited += 100) {
    const robots = await api('GET', `/matches/${match.id}/robots`);
    if (robots.items.filter((r) => r.state === 'running').length === 22) break;
    if (waited > 60000) throw new Error('22 robots did not start within 60 s');
    await new Promise((resolve) => { setTimeout(resolve, 100); });
  }
  context = await chromium.launchPersistentContext(path.join(temp, 'profile'), {
    executablePath: chromium_path, headless: true, args: flags, viewport: { width: 1400, height: 1000 },
  });
  const page = context.pages()[0] || await context.newPage();
  await page.goto(`${base}#/matches/${match.id}`);
  await page.waitForFunction(() => window.hamr_console?.stats().first_full_render_ms !== null, null,
    { timeout: 60000 });
  const load = await page.evaluate(() => ({
    dom_content_loaded_ms: performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd,
    first_full_render_ms: window.hamr_console.stats().first_full_render_ms,
  }));
  const before = await page.evaluate(() => window.hamr_console.stats());
  await page.waitForTimeout(seconds * 1000);
  const after = await page.evaluate(() => window.hamr_console.stats());
  const d = (key) => after[key] - before[key];
  console.log(`page load: DOMContentLoaded ${load.dom_content_loaded_ms.toFixed(0)} ms, `
    + `first full render ${load.first_full_render_ms.toFixed(0)} ms`);
  console.log(`over ${seconds} s: frames received ${d('frames_received')} (${(d('frames_received') / seconds).toFixed(1)}/s), `
    + `drawn ${d('frames_drawn')}; animation frames ${d('animation_frames')}, dropped ${d('animation_frames_dropped')}; `
    + `draw ${after.draw_ms_mean.toFixed(2)} ms mean, ${after.draw_ms_max.toFixed(2)} ms max; `
    + `stream messages ${after.stream.messages - before.stream.messages}, handled in `
    + `${(after.stream.handle_ms - before.stream.handle_ms).toFixed(0)} ms; load average ${os.loadavg()[0].toFixed(1)}`);
} finally {
  await stop();
}
