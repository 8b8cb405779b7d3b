// Browser test of the console's experiments pages against a real
// hamr-manager playing a real (tiny) experiment: Debian's chromium driven by
// playwright-core, kept off the network. Starts every process it needs and
// stops them all.
//
//   node tests/web/experiments.test.mjs --manager build/server/app/hamr-manager \
//     --web-root web --artifacts build/test-artifacts/web-experiments [--sim PATH] [--agent PATH]
//
// Checks: an experiment of two arms of two 3-v-3 synchronous games (two at a
// time) shows its progress, then for each arm the report's row (n, mean…),
// the comparison between the arms, one SVG histogram per arm whose bars count
// that arm's games, the robustness table of the arm that kills a robot, and
// every game linked to its match page and each match (its page, history,
// the matches list) back to its experiment; report.csv downloads with its header
// and a row per game, report.html with its SVGs; a second, long experiment is
// stopped from the page (the token dialog first) and the list shows both;
// the list's start form shows the API's field errors next to its fields,
// then starts one game of the ready-made aa plan and opens it.

import fs from 'node:fs';
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { Harness } from './harness.mjs';

const kWaitMs = 120000;
// report.csv's first columns (docs/api.md); per-game summaries may follow.
const kCsvColumns = ['experiment', 'arm', 'arm_name', 'game', 'seed', 'studied_side', 'state', 'match', 'attempts',
  'studied_score', 'opponent_score', 'goal_diff', 'cycles'];

const harness = new Harness({ name: 'web-xp-test', port_base: 24000, wait_ms: kWaitMs });
const { token, page_errors } = harness;
const api = (method, route, body) => harness.api(method, route, body);
const until = (what, fn, timeout) => harness.until(what, fn, timeout);
const shot = (name) => harness.shot(name);
const step = (name, body) => harness.step(name, body);
let base = '';
let page = null;

// A plan of `arms` arms of `games` 3-v-3 games of `half_time` seconds; the
// arms of index in `killing` kill one studied robot at cycle 100.
function small_plan(name, arms, games, half_time, killing = []) {
  return {
    plan: {
      name, studied: 'HAMR', seed: 7, parallel: 2,
      arms: Array.from({ length: arms }, (_, a) => ({
        name: `arm-${a}`, games, server: { half_time },
        left: { name: 'HAMR', architecture: 'hamr', players: 3 },
        right: { name: 'Reactive', architecture: 'reactive', players: 3 },
        ...(killing.includes(a) ? { faults: { kill: { cycle: 100, count: 1 } } } : {}),
      })),
    },
  };
}

const count = (selector) => page.locator(selector).count();

describe('console experiments pages', { concurrency: false }, () => {
  let small = null;

  before(async () => {
    base = await harness.start_manager();
    page = await harness.open_browser();
  });

  after(() => harness.close());

  it('shows a running experiment\'s progress, then its report, histograms and game links', step('report', async () => {
    small = await api('POST', '/experiments', small_plan('tiny', 2, 2, 30, [1]));
    await page.goto(`${base}#/experiments/${small.id}`);
    const line = await page.waitForSelector('#experiment-progress-text[data-games="4"]', { timeout: kWaitMs });
    assert.match(await line.textContent(), /of 4 games done, \d+ running, \d+ pending/);
    await page.waitForSelector('#experiment-progress-text[data-finished="4"]', { timeout: kWaitMs });
    const done = await api('GET', `/experiments/${small.id}`);
    assert.equal(done.status, 'finished', JSON.stringify(done.progress));
    await page.waitForSelector('section[data-finished="4"] table.report-arms', { timeout: kWaitMs });
    assert.equal(await page.locator('#experiment-progress').getAttribute('max'), '4');
    assert.equal(await page.locator('#stop-experiment').isDisabled(), true, 'no stop once finished');

    const report = await api('GET', `/experiments/${small.id}/report`);
    for (const arm of report.arms) {
      const cells = await page.locator(`table.report-arms tr[data-arm="${arm.name}"] td`).allTextContents();
      assert.equal(cells[0], String(arm.n));
      assert.equal(cells[1], arm.mean === null ? '—' : arm.mean.toFixed(2));
      // Its histogram: one bar count per goal differential, summing to n.
      const bars = await page.locator(`.histograms [data-arm="${arm.name}"] svg.histogram rect.bar`)
        .evaluateAll((rects) => rects.map((r) => Number(r.dataset.count)));
      assert.equal(bars.reduce((a, b) => a + b, 0), arm.n, `${arm.name}'s histogram counts its games`);
    }
    assert.equal(await count('table.report-arms tbody tr'), 2);
    assert.equal(await count('table.report-comparisons tbody tr[data-first="arm-0"][data-second="arm-1"]'), 1);
    assert.equal(await count('svg.histogram'), 2);
    // arm-1 kills one robot: the robustness table pools it as hamr, k = 1.
    assert.equal(report.by_kills.length, 1);
    const kills = await page.locator('table.report-kills tr[data-architecture="hamr"][data-k="1"] td').allTextContents();
    assert.deepEqual(kills.slice(0, 3), ['1', 'arm-1', String(report.by_kills[0].n)]);
    // ...with the studied team's messages a game, per k.
    const said = report.by_kills[0].studied_messages_per_game;
    assert.ok(said && said.sent > 0, JSON.stringify(report.by_kills[0]));
    assert.equal(kills[7], ['sent', 'heard', 'blocked'].map((k) => said[k].toFixed(0)).join(' / '));

    const matches = done.games.map((g) => g.match).sort((a, b) => a - b);
    const linked = (await page.locator('table.games a[data-match]').evaluateAll((links) => links.map((a) => a.getAttribute('href'))))
      .map((href) => Number(href.replace('#/matches/', ''))).sort((a, b) => a - b);
    assert.deepEqual(linked, matches, 'every game linked to its match page');
    await shot('experiment-report');

    const [download] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }), page.click('a[data-report="report.csv"]')]);
    const csv = fs.readFileSync(await download.path(), 'utf8').split(/\r?\n/).filter((l) => l !== '');
    assert.equal(csv[0].split(',').slice(0, kCsvColumns.length).join(','), kCsvColumns.join(','), 'the documented columns first');
    assert.equal(csv.length, 5, 'a header and one row per game');
    const [page_file] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }), page.click('a[data-report="report.html"]')]);
    assert.equal(page_file.suggestedFilename(), `experiment-${small.id}.html`);
    const html = fs.readFileSync(await page_file.path(), 'utf8');
    assert.match(html, /<svg/, 'report.html draws its histograms');
    assert.match(html, /Robustness: per k robots killed/, 'and the per-k table');

    await page.click(`table.games a[data-match="${matches[0]}"]`);
    await page.waitForFunction((id) => location.hash === `#/matches/${id}`, matches[0]);
    // Each game's match links back to its experiment game: on its page, its
    // history and the matches list.
    const first = done.games.find((g) => g.match === matches[0]);
    const back = await page.waitForSelector(`#match-experiment a[data-experiment="${small.id}"]`, { timeout: kWaitMs });
    assert.equal(await back.getAttribute('href'), `#/experiments/${small.id}`);
    assert.equal(await back.getAttribute('data-arm'), String(first.arm));
    assert.equal(await back.getAttribute('data-game'), String(first.game));
    await page.goto(`${base}#/matches/${matches[0]}/history`);
    await page.waitForSelector(`p.final a[data-experiment="${small.id}"]`, { timeout: kWaitMs });
    await page.goto(`${base}#/matches`);
    for (const id of matches) {
      await page.waitForSelector(`tr[data-match="${id}"] a[data-experiment="${small.id}"]`, { timeout: kWaitMs });
    }
    await page.click(`tr[data-match="${matches[0]}"] a[data-experiment="${small.id}"]`);
    await page.waitForFunction((id) => location.hash === `#/experiments/${id}`, small.id);
  }));

  it('stops a running experiment from the page and lists both', step('stop', async () => {
    const long = await api('POST', '/experiments', small_plan('long', 1, 2, 600));
    await page.goto(`${base}#/experiments/${long.id}`);
    const running = await page.waitForSelector('#experiment-progress-text[data-running="2"]', { timeout: kWaitMs });
    assert.equal(await running.textContent(), '0 of 2 games done, 2 running, 0 pending');
    await page.waitForSelector('#stop-experiment:not([disabled])', { timeout: kWaitMs });
    await page.click('#stop-experiment');
    // The stop is the first mutating call of this tab: the page asks for the token.
    await page.waitForSelector('#token-dialog[open]');
    await page.fill('#token-input', token);
    await page.click('#token-dialog button[value="ok"]');
    await until('experiment stopped', async () => (await api('GET', `/experiments/${long.id}`)).status === 'stopped');
    await page.waitForSelector('.live-head .status:text("stopped")', { timeout: kWaitMs });
    assert.equal(await page.locator('#stop-experiment').isDisabled(), true);
    await until('its games stopped', async () => {
      const x = await api('GET', `/experiments/${long.id}`);
      return x.progress.running === 0;
    });
    // The page keeps polling until its games stopped, and shows them so.
    await page.waitForSelector('#experiment-progress-text[data-running="0"]', { timeout: kWaitMs });
    await page.waitForFunction(() => document.querySelectorAll('table.games tr[data-state="stopped"]').length === 2,
      null, { timeout: kWaitMs });
    await page.goto(`${base}#/experiments`);
    await page.waitForSelector(`tr[data-experiment="${long.id}"][data-status="stopped"]`, { timeout: kWaitMs });
    await page.waitForSelector(`tr[data-experiment="${small.id}"][data-status="finished"]`, { timeout: kWaitMs });
    assert.equal(await page.getAttribute('a[data-nav="experiments"]', 'aria-current'), 'page');
    await shot('experiments-list');
  }));

  it('starts an experiment from the form, showing the API\'s field errors first', step('start', async () => {
    await page.goto(`${base}#/experiments`);
    await page.fill('#xp-plan', 'nope');
    await page.fill('#xp-games', '0');
    await page.click('form.experiment-start button[type="submit"]');
    const plan_error = await page.waitForSelector('[data-error-for="plan"]:not(:empty)', { timeout: kWaitMs });
    assert.match(await plan_error.textContent(), /unknown plan "nope": one of aa/);
    assert.match(await page.textContent('[data-error-for="games"]'), /1/);
    assert.equal(await page.getAttribute('#xp-plan', 'aria-invalid'), 'true');
    assert.equal(await page.getAttribute('#xp-games', 'aria-invalid'), 'true');

    // One 11-v-11 game of 1 s halves of the ready-made aa plan.
    await page.fill('#xp-plan', 'aa');
    await page.fill('#xp-games', '1');
    await page.fill('#xp-half_time', '1');
    await page.fill('#xp-parallel', '1');
    await page.fill('#xp-seed', '11');
    await page.click('form.experiment-start button[type="submit"]');
    await page.waitForFunction(() => /^#\/experiments\/\d+$/.test(location.hash), null, { timeout: kWaitMs });
    const id = Number((await page.evaluate(() => location.hash)).split('/')[2]);
    const made = await api('GET', `/experiments/${id}`);
    assert.equal(made.name, 'aa');
    assert.equal(made.seed, 11);
    assert.equal(made.progress.games, 1);
    assert.equal(made.plan.arms[0].server.half_time, 1);
    await page.waitForSelector('#experiment-progress-text[data-finished="1"]', { timeout: kWaitMs });
    await page.waitForSelector('section[data-finished="1"] table.report-arms tr[data-arm="hamr-vs-hamr"]', { timeout: kWaitMs });
    assert.equal(await count('.histograms [data-arm="hamr-vs-hamr"] svg.histogram rect.bar[data-count="1"]'), 1);
    assert.deepEqual(page_errors.filter((e) => !/status of 4\d\d/.test(e)), [], 'no script error on the pages');
  }));
});
