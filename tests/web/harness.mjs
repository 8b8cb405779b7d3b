// What the console's browser tests share: their command line, a real
// hamr-manager of their own on loopback (a fresh database, data folder and
// token in a temporary folder, its own range of UDP ports), Debian's
// chromium driven by playwright-core and kept off the network, direct API
// calls, polling, screenshots, and failure reports that carry what the page
// and the manager said. Each test file makes one Harness and closes it.

import { spawn } from 'node:child_process';
import { once } from 'node:events';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import readline from 'node:readline';
import crypto from 'node:crypto';

let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (error) {
  console.error(`playwright-core is not installed (${error.message}): run npm ci --prefix tests/web`);
  process.exit(1);
}

const kStartTimeoutMs = 30000;
const kChromium = process.env.HAMR_CHROMIUM || '/usr/bin/chromium';
const kChromiumFlags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// The test's arguments: --manager, --web-root and --artifacts (required),
// --sim and --agent (optional), each made absolute.
function options() {
  const args = process.argv.slice(2);
  const out = {};
  for (let i = 0; i < args.length; i += 2) {
    if (!args[i].startsWith('--') || args[i + 1] === undefined) throw new Error(`bad argument ${args[i]}`);
    out[args[i].slice(2)] = args[i + 1];
  }
  for (const needed of ['manager', 'web-root', 'artifacts']) {
    if (!out[needed]) throw new Error(`--${needed} is required`);
  }
  for (const key of ['manager', 'web-root', 'artifacts', 'sim', 'agent']) {
    if (out[key]) out[key] = path.resolve(out[key]);
  }
  return out;
}

export class Harness {
  // `name` names the temporary folder; `port_base` is the start of the UDP
  // port range this test's runs draw from (by pid, so tests running in
  // parallel rarely probe the same blocks); `wait_ms` bounds until().
  constructor({ name, port_base, wait_ms }) {
    this.opts = options();
    this.token = crypto.randomBytes(16).toString('hex');
    this.temp = fs.mkdtempSync(path.join(os.tmpdir(), `hamr-${name}-`));
    this.port_base = port_base;
    this.wait_ms = wait_ms;
    this.manager = null;
    this.manager_log = [];
    this.base = '';
    this.context = null;
    this.page = null;
    this.page_errors = [];
    fs.mkdirSync(this.opts.artifacts, { recursive: true });
  }

  // Starts the manager and resolves to its base URL once it listens.
  // start_manager(extra) starts hamr-manager with more options `extra`.
  async start_manager(extra = []) {
    const { opts } = this;
    const args = ['--listen', '127.0.0.1:0', '--db', path.join(this.temp, 'hamr.db'), '--web-root', opts['web-root'],
      '--data-dir', path.join(this.temp, 'data'),
      '--port-base', String(this.port_base + (process.pid % 1000) * 30), '--port-blocks', '8', ...extra];
    if (opts.sim) args.push('--sim', opts.sim);
    if (opts.agent) args.push('--agent', opts.agent);
    const manager = spawn(opts.manager, args, {
      env: { ...process.env, HAMR_TOKEN: this.token }, stdio: ['ignore', 'pipe', 'pipe'],
    });
    this.manager = manager;
    manager.stderr.on('data', (chunk) => { this.manager_log.push(chunk.toString()); });
    const lines = readline.createInterface({ input: manager.stdout });
    const exited = once(manager, 'exit').then(([code, signal]) => {
      throw new Error(`hamr-manager exited (code ${code}, signal ${signal}) before listening:\n${this.manager_log.join('')}`);
    });
    const listening = new Promise((resolve) => {
      lines.on('line', (line) => {
        this.manager_log.push(`${line}\n`);
        const found = line.match(/hamr-manager listening on (http:\/\/\S+\/)/);
        if (found) resolve(found[1]);
      });
    });
    const timeout = new Promise((_, reject) => {
      setTimeout(() => reject(new Error(`hamr-manager printed no "listening on" line in ${kStartTimeoutMs} ms`)),
        kStartTimeoutMs).unref();
    });
    this.base = await Promise.race([listening, exited, timeout]);
    return this.base;
  }

  // Opens chromium on a profile of its own; script errors and console
  // errors of the page are kept in page_errors.
  async open_browser() {
    this.context = await chromium.launchPersistentContext(path.join(this.temp, 'chromium-profile'), {
      executablePath: kChromium, headless: true, args: kChromiumFlags, viewport: { width: 1400, height: 1000 },
    });
    const page = this.context.pages()[0] || await this.context.newPage();
    page.on('pageerror', (error) => this.page_errors.push(error.message));
    page.on('console', (message) => { if (message.type() === 'error') this.page_errors.push(message.text()); });
    this.page = page;
    return page;
  }

  // Closes the browser, stops the manager (SIGTERM, SIGKILL after 15 s)
  // and removes the temporary folder.
  async close() {
    if (this.context) await this.context.close();
    const { manager } = this;
    if (manager && manager.exitCode === null && manager.signalCode === null) {
      const exited = once(manager, 'exit');
      manager.kill('SIGTERM');
      const timer = setTimeout(() => manager.kill('SIGKILL'), 15000);
      await exited;
      clearTimeout(timer);
    }
    fs.rmSync(this.temp, { recursive: true, force: true });
  }

  // api(method, route, body) calls the manager directly (with the token)
  // and resolves to the parsed answer (its text if not JSON); a non-2xx
  // answer throws with its status and body.
  async api(method, route, body) {
    const response = await fetch(`${this.base}api/v1${route}`, {
      method, headers: { Authorization: `Bearer ${this.token}`, 'Content-Type': 'application/json' },
      body: body === undefined ? undefined : JSON.stringify(body),
    });
    const text = await response.text();
    let json = null;
    try {
      json = JSON.parse(text);
    } catch {
      json = text;
    }
    if (!response.ok) throw new Error(`${method} ${route}: ${response.status} ${text}`);
    return json;
  }

  // until(what, fn) polls fn (an async predicate returning a value or
  // falsy) every 100 ms until it gives a value; fails after `timeout`.
  async until(what, fn, timeout = this.wait_ms) {
    const end = Date.now() + timeout;
    let last = null;
    for (;;) {
      try {
        const value = await fn();
        if (value) return value;
      } catch (error) {
        last = error;
      }
      if (Date.now() > end) throw new Error(`timed out waiting for ${what}${last ? `: ${last.message}` : ''}`);
      await new Promise((resolve) => { setTimeout(resolve, 100); });
    }
  }

  // Saves a full-page screenshot NAME.png in the artifacts folder.
  async shot(name) {
    const file = path.join(this.opts.artifacts, `${name}.png`);
    await this.page.screenshot({ path: file, fullPage: true });
    console.log(`# screenshot of ${name}: ${file}`);
  }

  // step(name, body) runs one test's body; when it fails, it saves a
  // screenshot failed-NAME.png and adds what the page's error region, the
  // page's scripts and the manager's log (its tail) said.
  step(name, body) {
    return async () => {
      try {
        await body();
      } catch (error) {
        let shown = '';
        try {
          await this.shot(`failed-${name}`);
          shown = await this.page.locator('#errors').innerText({ timeout: 5000 });
        } catch (inner) {
          shown = `(no screenshot: ${inner.message})`;
        }
        error.message += `\npage errors region: ${shown || '(empty)'}\nscript errors: ${this.page_errors.join(' | ') || 'none'}`
          + `\nmanager log (tail):\n${this.manager_log.join('').slice(-3000)}`;
        throw error;
      }
    };
  }
}
