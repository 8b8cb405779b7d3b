// Browser test of the web console against a real hamr-manager running a real
// synchronous match: Debian's chromium driven by playwright-core, kept off
// the network. Starts every process it needs and stops them all.
//
//   node tests/web/console.test.mjs --manager build/server/hamr-manager \
//     --web-root web --artifacts build/test-artifacts/web [--sim PATH] [--agent PATH]
//
// Checks: the live view shows 22 robots and a moving ball; killing a robot
// from the page removes it from the pitch and the API reports it killed; a
// task injected by clicking the pitch is shown awarded; the start form shows
// the API's field errors; the history page shows the stopped match.
// Prints the time to first full render and the frame counters.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { Harness } from './harness.mjs';

const kWaitMs = 90000;
const harness = new Harness({ name: 'web-test', port_base: 20000, wait_ms: kWaitMs });
const { opts, token, page_errors } = harness;
const api = (method, route, body) => harness.api(method, route, body);
const until = (what, fn, timeout) => harness.until(what, fn, timeout);
const shot = (name) => harness.shot(name);
const step = (name, body) => harness.step(name, body);
let base = '';
let page = null;
let match = null;

function module_bytes(dir) {
  let total = 0;
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const full = path.join(dir, entry.name);
    total += entry.isDirectory() ? module_bytes(full) : fs.statSync(full).size;
  }
  return total;
}

describe('web console', { concurrency: false }, () => {
  before(async () => {
    // A teams file with one external team (issue 12): the start form lists it.
    const teams = path.join(harness.temp, 'teams.json');
    fs.writeFileSync(teams, JSON.stringify({ helios: { kind: 'command', name: 'HELIOS',
      argv: ['/opt/helios/start.sh', '-h', '{host}', '-p', '{port}', '-t', '{team}'] } }));
    base = await harness.start_manager(['--teams', teams]);
    match = await api('POST', '/matches', {
      server: { kind: 'embedded', synch_mode: true, half_time: 3600, seed: 5 },
      left: { name: 'HAMR', architecture: 'hamr', players: 11 },
      right: { name: 'Reactive', architecture: 'reactive', players: 11 },
    });
    let states = '';
    await until('22 running robots', async () => {
      const robots = await api('GET', `/matches/${match.id}/robots`);
      states = robots.items.map((r) => `${r.id}:${r.state}`).join(' ');
      return robots.items.filter((r) => r.state === 'running').length === 22;
    }).catch((error) => {
      throw new Error(`${error.message} (robots: ${states || 'none'}; manager log:\n${harness.manager_log.join('')})`);
    });
    page = await harness.open_browser();
  });

  after(() => harness.close());

  it('shows 22 robots and the ball moving in the live view', step('live', async () => {
    await page.goto(`${base}#/matches/${match.id}`);
    await page.waitForFunction(() => Number(document.getElementById('pitch')?.dataset.robots) === 22, null, { timeout: kWaitMs });
    await page.reload();
    await page.waitForFunction(() => window.hamr_console?.stats().first_full_render_ms !== null, null, { timeout: kWaitMs });
    const load = await page.evaluate(() => {
      const nav = performance.getEntriesByType('navigation')[0];
      return { dom_content_loaded_ms: nav.domContentLoadedEventEnd, load_ms: nav.loadEventEnd,
        first_full_render_ms: window.hamr_console.stats().first_full_render_ms };
    });
    console.log(`# page load on loopback: DOMContentLoaded ${load.dom_content_loaded_ms.toFixed(0)} ms, `
      + `first full render (22 robots) ${load.first_full_render_ms.toFixed(0)} ms after navigation start (target 500 ms); `
      + `web/ is ${module_bytes(opts['web-root'])} bytes unminified; load average ${os.loadavg()[0].toFixed(1)} on ${os.cpus().length} cores`);
    const first = await page.evaluate(() => window.hamr_console.frame());
    assert.equal(first.robots, 22);
    await page.waitForFunction((start) => {
      const f = window.hamr_console.frame();
      return f && f.cycle > start.cycle && (f.ball.x !== start.ball.x || f.ball.y !== start.ball.y);
    }, first, { timeout: kWaitMs });
    const before_stats = await page.evaluate(() => window.hamr_console.stats());
    await page.waitForTimeout(3000);
    const after_stats = await page.evaluate(() => window.hamr_console.stats());
    const d = (key) => after_stats[key] - before_stats[key];
    console.log(`# frames over 3 s: received ${d('frames_received')} (${(d('frames_received') / 3).toFixed(0)}/s), `
      + `drawn ${d('frames_drawn')}, superseded ${d('frames_superseded')}; animation frames ${d('animation_frames')}, `
      + `dropped ${d('animation_frames_dropped')}; draw ${after_stats.draw_ms_mean.toFixed(2)} ms mean, ${after_stats.draw_ms_max.toFixed(2)} ms max; `
      + `stream messages ${after_stats.stream.messages - before_stats.stream.messages} `
      + `(${after_stats.stream.gaps - before_stats.stream.gaps} gap notices, ${after_stats.stream.dropped - before_stats.stream.dropped} events dropped), handled in `
      + `${(after_stats.stream.handle_ms - before_stats.stream.handle_ms).toFixed(0)} ms of the 3000; load average ${os.loadavg()[0].toFixed(1)}`);
    assert.ok(d('frames_received') > 0, 'stream frames arrive');
    assert.ok(d('frames_drawn') > 0, 'frames are drawn');
    assert.ok(d('frames_drawn') <= d('animation_frames') + 1, 'at most one draw per animation frame');
    // Issue 13: the play mode as people say it ("play on", "kick-off, left"), not rcssserver's token.
    assert.doesNotMatch(await page.textContent('.scoreboard .mode'), /_/);
    assert.equal(await page.textContent('.stream-state'), 'stream: open');
    await shot('live');
  }));

  it('kills a robot from the page: it leaves the pitch and the API reports it killed', step('kill', async () => {
    await page.click('button[data-robot="left-7"]');
    await page.waitForSelector('dl.facts[data-robot="left-7"]');
    // Issue 13: the utility panel shows the selected robot against its team's band, not eleven lines.
    await page.waitForSelector('#util-robot option[value="left-7"]:checked', { state: 'attached', timeout: kWaitMs });
    await page.waitForSelector('.panel svg.utility-band path.band', { timeout: kWaitMs });
    await page.click('#kill-robot');
    // The kill is the first mutating call of this tab: the page asks for the token.
    await page.waitForSelector('#token-dialog[open]');
    await page.fill('#token-input', token);
    await page.click('#token-dialog button[value="ok"]');
    const robot = await until('left-7 reported killed', async () => {
      const robots = await api('GET', `/matches/${match.id}/robots`);
      const found = robots.items.find((r) => r.id === 'left-7');
      return found.state === 'killed' && found.killed_by_request ? found : null;
    });
    assert.equal(robot.killed_by_request, true);
    await page.waitForFunction(() => {
      const f = window.hamr_console.frame();
      return f && !f.players.includes('left-7') && f.players.length === 21;
    }, null, { timeout: kWaitMs });
    await page.waitForSelector('button[data-robot="left-7"][data-state="killed"]', { timeout: kWaitMs });
    await shot('killed');
  }));

  it('restarts the killed robot from the page', step('restart', async () => {
    await page.click('button[data-robot="left-7"]');
    await page.click('#restart-robot');
    const robot = await until('left-7 running again', async () => {
      const robots = await api('GET', `/matches/${match.id}/robots`);
      const found = robots.items.find((r) => r.id === 'left-7');
      return found.state === 'running' && found.restarts >= 1 ? found : null;
    });
    assert.equal(robot.restarts, 1);
    await page.waitForFunction(() => window.hamr_console.frame()?.players.includes('left-7'), null, { timeout: kWaitMs });
  }));

  it('injects a goto task by clicking the pitch and shows it awarded', step('inject', async () => {
    await page.selectOption('#inj-side', 'left');
    await page.selectOption('#click-kind', 'goto');
    // Find a spot on our half with no robot within 40 px, so the click hits grass.
    const spot = await page.evaluate(() => {
      const f = window.hamr_console.frame();
      const robots = f.players.map((id) => window.hamr_console.robot_at(id)).filter(Boolean);
      for (let x = -40; x <= 0; x += 5) {
        for (let y = -25; y <= 25; y += 5) {
          const p = window.hamr_console.point_at(x, y);
          if (robots.every((r) => Math.hypot(r.x - p.x, r.y - p.y) > 40)) return { x, y };
        }
      }
      return null;
    });
    assert.ok(spot);
    const box = await page.locator('#pitch').boundingBox();
    const px = await page.evaluate(({ x, y }) => window.hamr_console.point_at(x, y), spot);
    await page.mouse.click(box.x + px.x, box.y + px.y);
    const row = await page.waitForSelector('table.tasks tbody tr[data-task]', { timeout: kWaitMs });
    const id = Number(await row.getAttribute('data-task'));
    await page.evaluate((task) => { window.task_row = document.querySelector(`table.tasks tr[data-task="${task}"]`); }, id);
    // Awarded at least once: the row shows its award (time to award, holder)
    // whatever later happened to it (robots may re-auction it).
    const awarded = await page.waitForSelector(`table.tasks tr[data-task="${id}"][data-awarded="true"]`, { timeout: kWaitMs });
    assert.match(await awarded.innerText(), /awarded/);
    // The table is redrawn every second, in place: the row (and its Cancel button) stays the same node.
    assert.ok(await page.evaluate((task) => window.task_row === document.querySelector(`table.tasks tr[data-task="${task}"]`), id),
      'the task row was patched, not rebuilt');
    // Issue 13: one auction line per bid, naming who heard it (the team-mates each report it).
    await page.waitForSelector('.auction-log li.bid', { timeout: kWaitMs });
    const bids = await page.$$eval('.auction-log li.bid', (items) => items.map((li) => li.textContent));
    assert.match(bids[0], /bid of #\d+ on task \d+: utility [\d.]+ — heard by (#\d+(, )?)+|no team-mate yet/);
    assert.equal(new Set(bids).size, bids.length, `no bid listed twice: ${bids.slice(0, 5).join(' | ')}`);
    const awards = await page.$$eval('.auction-log li.award', (items) => items.map((li) => li.textContent));
    assert.ok(awards.length >= 1, 'the award is listed');
    assert.match(awards[0], /task \d+ awarded to #\d+.* — reported by #\d+/);
    assert.equal(new Set(awards).size, awards.length, `no award listed twice: ${awards.slice(0, 5).join(' | ')}`);
    const task = await api('GET', `/matches/${match.id}/tasks/${id}`);
    assert.ok(task.events.some((e) => e.to === 'awarded' && e.assignees.length >= 1),
      `task ${id} was awarded to a robot: ${JSON.stringify(task.events)}`);
    assert.notEqual(task.awarded_cycle, null);
    await shot('task-awarded');
  }));

  it('reads the Coordinator history again after a gap in the stream', step('gap', async () => {
    // Between the manager and the page, the auction's telemetry is withheld
    // (as when the manager drops events for a slow reader) and, once a new
    // task is awarded, a gap notice counts it: the page shows the task's bids
    // from the stored history.
    let task_id = null;
    let withheld = 0;
    let noticed = false;
    await page.routeWebSocket(/\/api\/v1\/stream/, (ws) => {
      const server = ws.connectToServer();
      server.onMessage((text) => {
        const message = JSON.parse(text);
        if (message.type === 'telemetry' && ['bid', 'award'].includes(message.event.event)) {
          withheld += 1;
          return;
        }
        ws.send(text);
        if (!noticed && message.type === 'task' && message.task.id === task_id && message.task.awarded_cycle !== null) {
          noticed = true;
          ws.send(JSON.stringify({ type: 'gap', dropped: withheld }));
        }
      });
    });
    await page.reload();
    await page.waitForFunction(() => window.hamr_console?.frame()?.robots === 22, null, { timeout: kWaitMs });
    const created = await api('POST', `/matches/${match.id}/tasks`, { side: 'left', kind: 'goto', params: { x: -20, y: 15 } });
    task_id = created.id;
    await page.waitForSelector(`.process-log li.stream_gap`, { timeout: kWaitMs });
    const bid = await page.waitForSelector(`.auction-log li.bid:has-text("on task ${task_id}:")`, { timeout: kWaitMs });
    assert.match(await bid.textContent(), /heard by/);
    assert.ok(withheld > 0, 'the route withheld the auction telemetry');
    const counts = await page.evaluate(() => window.hamr_console.stats().stream);
    assert.equal(counts.gaps, 1);
    console.log(`# gap in the stream: ${withheld} bid and award events withheld; task ${task_id}'s bids shown from the history`);
    await page.unrouteAll();
    await page.reload();
    await page.waitForFunction(() => window.hamr_console?.frame()?.robots === 22, null, { timeout: kWaitMs });
  }));

  it('shows the API field errors next to the start form fields', step('form', async () => {
    await page.goto(`${base}#/matches/new`);
    await page.fill('#fld-left-name', 'bad name!');
    await page.click('form.start button[type="submit"]');
    const message = await page.waitForSelector('[data-error-for="left.name"]:not(:empty)', { timeout: kWaitMs });
    assert.match(await message.textContent(), /character/);
    assert.equal(await page.getAttribute('#fld-left-name', 'aria-invalid'), 'true');
    // Issue 12: either side may play a named team of the teams file; its
    // stack is the file's, so only name and robots stay.
    await page.waitForSelector('#fld-right-team option[value="helios"]', { state: 'attached', timeout: kWaitMs });
    assert.equal(await page.locator('#fld-left-team option[value="helios"]').count(), 1, 'the left side lists it too');
    await page.selectOption('#fld-right-team', 'helios');
    assert.equal(await page.inputValue('#fld-right-name'), 'HELIOS');
    assert.equal(await page.isHidden('#fld-right-architecture'), true, 'no architecture for a named team');
    assert.match(await page.textContent('#fld-right-team-hint'), /start\.sh — not found/);
    // Issue 13: every drop-down shows its whole choice ("embedded (hamr-sim)"
    // was cut off), and the server and both teams share the page's width.
    const clipped = await page.$$eval('form.start select', (selects) => selects.filter((select) => {
      const probe = document.createElement('span');
      probe.style.cssText = 'position:absolute;visibility:hidden;white-space:nowrap;font:inherit';
      probe.textContent = select.selectedOptions[0]?.textContent ?? '';
      select.parentElement.append(probe);
      const cut = probe.getBoundingClientRect().width > select.clientWidth;
      probe.remove();
      return cut;
    }).map((select) => select.id));
    assert.deepEqual(clipped, [], 'no drop-down cut off');
    const layout = await page.evaluate(() => {
      const sets = [...document.querySelectorAll('form.start > fieldset')].map((node) => node.getBoundingClientRect());
      return { tops: sets.map((b) => Math.round(b.top)), right: sets.at(-1).right,
        width: document.querySelector('form.start').getBoundingClientRect().right };
    });
    assert.equal(new Set(layout.tops).size, 1, 'server and both teams side by side');
    assert.ok(layout.right >= layout.width - 2, `the right team reaches the form's right edge (${layout.right} of ${layout.width})`);
    await shot('start-form-errors');
  }));

  it('stops the match from the page and shows its history', step('history', async () => {
    await page.goto(`${base}#/matches/${match.id}`);
    await page.click('.live-head button');
    await until('match stopped', async () => {
      const m = await api('GET', `/matches/${match.id}`);
      return ['stopped', 'finished'].includes(m.status);
    });
    // Issue 13: a match that is over takes no task and has no open stream.
    await page.waitForSelector('form.inject[hidden]', { state: 'attached', timeout: kWaitMs });
    await page.waitForFunction(() => /^stream: ended \(match (stopped|finished)\)$/
      .test(document.querySelector('.stream-state').textContent), null, { timeout: kWaitMs });
    const asked = Date.now();
    const summary = await api('GET', `/matches/${match.id}/summary`);
    console.log(`# summary of the stopped match (${summary.cycles} cycles, ${summary.telemetry.stored} telemetry events stored): `
      + `${Date.now() - asked} ms`);
    // The test match scores no goal: the timeline is given one goal per team
    // (the stored events of kind goal, routed) to show a lane per team.
    const goals_route = (url) => url.pathname.endsWith(`/matches/${match.id}/events`) && url.searchParams.get('kind') === 'goal';
    const goal = (cycle, side, left, right) => ({ cycle, robot: null, kind: 'goal',
      data: { side, team: side === 'left' ? 'HAMR' : 'Reactive', score: { left, right } } });
    await page.route(goals_route, (route) => route.fulfill({ status: 200, contentType: 'application/json',
      body: JSON.stringify({ items: [goal(100, 'left', 1, 0), goal(300, 'right', 1, 1)], total: 2, offset: 0, limit: 1000 }) }));
    await page.goto(`${base}#/matches/${match.id}/history`);
    await page.waitForSelector('svg.timeline [data-lane="goals, HAMR"]', { state: 'attached', timeout: kWaitMs });
    assert.equal(await page.textContent('svg.timeline [data-lane="goals, Reactive"] title'), 'cycle 300: goal, Reactive (1:1)');
    await page.unroute(goals_route);
    const final = await page.waitForSelector('p.final[data-status]', { timeout: kWaitMs });
    assert.match(await final.getAttribute('data-status'), /^(stopped|finished)$/);
    assert.match(await final.textContent(), /HAMR .* Reactive/);
    await page.waitForSelector('table.tasks tbody tr[data-task]');
    await page.waitForSelector('#sum-title ~ dl.facts', { timeout: kWaitMs });
    await page.waitForSelector('svg.timeline', { timeout: kWaitMs });
    // Issue 13: the events table says every kind in words (replans, plays, server lines), never JSON.
    await page.waitForSelector('table.events tbody tr', { timeout: kWaitMs });
    assert.doesNotMatch(await page.textContent('table.events tbody'), /[{}]/);
    await shot('history');
    const awards = await api('GET', `/matches/${match.id}/awards`, undefined);
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }), page.click('a[data-csv="awards"]')]);
    const csv = fs.readFileSync(await download.path(), 'utf8').split('\r\n').filter((line) => line !== '');
    assert.equal(csv[0].split(',')[0], 'cycle', 'header row first');
    assert.equal(csv.length, awards.total + 1, 'every award once, one header row');
    // Issue 13: the game log link downloads the stored RCG (the browser asks
    // for gzip and undoes it).
    const [log] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }), page.click('a[data-log="rcg"]')]);
    assert.equal(log.suggestedFilename(), `match-${match.id}.rcg`);
    assert.equal(fs.readFileSync(await log.path()).subarray(0, 3).toString(), 'ULG', 'an RCG, from its header');
    await page.goto(`${base}#/matches`);
    await page.waitForSelector(`tr[data-match="${match.id}"]`);
    await shot('matches');
    assert.deepEqual(page_errors.filter((e) => !/status of 4\d\d/.test(e)), [], 'no script error on the pages');
  }));

  it('shows a match stopped on creation as over: no task form, no open stream', step('ended', async () => {
    // A match stopped as soon as it was made ends with few cycles or none.
    const dead = await api('POST', '/matches', {
      server: { kind: 'embedded', synch_mode: true, half_time: 3600, seed: 6 },
      left: { name: 'HAMR', architecture: 'hamr', players: 1 },
      right: { name: 'Reactive', architecture: 'reactive', players: 1 },
    });
    const asked = Date.now();
    await api('POST', `/matches/${dead.id}/stop`);
    const over = await until('the match without a server over', async () => {
      const m = await api('GET', `/matches/${dead.id}`);
      return ['finished', 'failed', 'aborted', 'stopped'].includes(m.status) ? m : null;
    });
    console.log(`# a match stopped on creation: ${over.status} after ${Date.now() - asked} ms at cycle ${over.cycle}`);
    await page.goto(`${base}#/matches/${dead.id}`);
    await page.waitForFunction((status) => document.querySelector('.stream-state').textContent === `stream: ended (match ${status})`,
      over.status, { timeout: kWaitMs });
    assert.equal(await page.isHidden('form.inject'), true, 'no task form');
    assert.equal(await page.isHidden('#replay-controls'), over.cycle > 0 ? false : true);
  }));

  it('replays the stopped match: play at 16x, pause, seek by cycle and by event', step('replay', async () => {
    const kills = await api('GET', `/matches/${match.id}/events?kind=robot_killed`);
    const stored = await api('GET', `/matches/${match.id}`);
    // The traffic panel's bars ("HAMR · coordinator sent: 12"), and the same
    // lines from the API's counts of cycles 0..cycle (windows of 1000 cycles).
    const traffic_panel = (cycle) => page.waitForSelector(`#traffic-panel[data-cycle="${cycle}"]`, { state: 'attached', timeout: kWaitMs })
      .then(() => page.$$eval('#traffic-panel svg rect title', (titles) => titles.map((t) => t.textContent).sort()));
    const traffic_expected = async (cycle) => {
      const lines = new Map();
      for (let from = 0; from <= cycle; from += 1000) {
        const window = await api('GET', `/matches/${match.id}/message-counts?from=${from}&to=${Math.min(cycle, from + 999)}`);
        for (const side of ['left', 'right']) {
          for (const [layer, counts] of Object.entries(window.messages[side])) {
            for (const k of ['sent', 'heard', 'blocked']) {
              const key = `${stored[side].name} · ${layer} ${k}`;
              lines.set(key, (lines.get(key) ?? 0) + counts[k]);
            }
          }
        }
      }
      return [...lines].map(([key, n]) => `${key}: ${n}`).sort();
    };
    await page.goto(`${base}#/matches/${match.id}`);
    await page.waitForSelector('#replay-controls:not([hidden]) #replay-play', { timeout: kWaitMs });
    await page.evaluate(() => { window.replay_play_button = document.getElementById('replay-play'); });
    await page.selectOption('#replay-speed', '16');
    await page.click('#replay-play');
    // 16x is 160 cycles a second: past cycle 480 in about 3 s, a robots poll included.
    await page.waitForFunction(() => Number(document.getElementById('pitch').dataset.cycle) > 480
      && window.hamr_console.replay().playing, null, { timeout: kWaitMs });
    await page.click('#replay-play');
    const paused = await page.evaluate(() => window.hamr_console.replay());
    assert.equal(paused.playing, false);
    assert.equal(await page.textContent('#replay-play'), 'Play');
    assert.ok(await page.evaluate(() => window.replay_play_button === document.getElementById('replay-play')),
      'the controls are built once, never rebuilt by a poll');
    await page.evaluate(() => {
      const slider = document.getElementById('replay-cycle');
      slider.value = '200';
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => Number(document.getElementById('pitch').dataset.cycle) === 200, null, { timeout: kWaitMs });
    assert.equal((await page.evaluate(() => window.hamr_console.frame())).robots >= 20, true, 'the replayed frame has the robots');
    // The auction log follows the replayed cycle: nothing newer than it.
    await page.waitForFunction(() => [...document.querySelectorAll('.auction-log .cyc')]
      .every((node) => Number(node.textContent.slice(1)) <= 200), null, { timeout: kWaitMs });
    // The task table too: the goto this test injected late is not created yet.
    await page.waitForSelector('text=No task created by cycle 200.', { timeout: kWaitMs });
    // So do the robots and their process events: left-7 runs, nothing after cycle 200 is listed.
    await page.waitForSelector('button[data-robot="left-7"][data-state="running"]', { timeout: kWaitMs });
    await page.evaluate(() => { window.left7_button = document.querySelector('button[data-robot="left-7"]'); });
    const early = await page.$$eval('.process-log li', (items) => items.map((li) => li.textContent));
    assert.ok(early.length > 0 && early.every((line) => /^c\d+ /.test(line) && Number(line.slice(1, line.indexOf(' '))) <= 200),
      `process events up to cycle 200 only: ${early.slice(0, 3).join(' | ')}`);
    assert.equal(await page.$('.process-log li.robot_killed'), null, 'the kill is not listed before it happened');
    // The message traffic follows the replayed cycle too: the counts up to it, not the match's.
    const traffic_200 = await traffic_panel(200);
    assert.deepEqual(traffic_200, await traffic_expected(200));
    assert.match(await page.textContent('#traffic-panel figcaption'), /up to cycle 200/);
    await page.evaluate(() => { window.traffic_figure = document.querySelector('#traffic-panel figure'); });
    assert.ok(kills.items.length > 0, 'the test killed left-7');
    const kill = kills.items[0].cycle;
    const option = await page.waitForSelector(`#replay-event option[data-kind="kill"][value="${kill}"]`, { state: 'attached', timeout: kWaitMs });
    assert.match(await option.textContent(), /left-7 killed/);
    await page.selectOption('#replay-event', String(kill));
    await page.waitForFunction((c) => Number(document.getElementById('pitch').dataset.cycle) === c, kill, { timeout: kWaitMs });
    // At the kill the robot list says left-7 is killed, updated in place (the same button).
    await page.waitForSelector('button[data-robot="left-7"][data-state="killed"]', { timeout: kWaitMs });
    const traffic_kill = await traffic_panel(kill);
    assert.deepEqual(traffic_kill, await traffic_expected(kill));
    assert.notDeepEqual(traffic_kill, traffic_200, `more messages by cycle ${kill} than by cycle 200`);
    const counted = (lines) => lines.reduce((n, line) => n + Number(line.slice(line.lastIndexOf(' ') + 1)), 0);
    console.log(`# traffic panel in the replay: ${counted(traffic_200)} messages (sent + heard + blocked) by cycle 200, `
      + `${counted(traffic_kill)} by cycle ${kill}`);
    // What the windows cost, and whether those of the whole match add up to the summary (a measure, not a check).
    const asked = Date.now();
    const whole = await traffic_expected(stored.cycle);
    const took = Date.now() - asked;
    const summary = await api('GET', `/matches/${match.id}/summary`);
    const totals = Object.entries(summary.messages).flatMap(([side, layers]) => Object.entries(layers)
      .flatMap(([layer, counts]) => ['sent', 'heard', 'blocked'].map((k) => `${stored[side].name} · ${layer} ${k}: ${counts[k]}`))).sort();
    console.log(`# message-counts of cycles 0..${stored.cycle} in ${Math.ceil((stored.cycle + 1) / 1000)} windows: ${took} ms, `
      + `${JSON.stringify(whole) === JSON.stringify(totals) ? 'equal to' : 'different from'} the summary's counts`);
    assert.ok(await page.evaluate(() => window.traffic_figure === document.querySelector('#traffic-panel figure')),
      'the traffic panel is patched in place, not rebuilt');
    assert.ok(await page.evaluate(() => window.left7_button === document.querySelector('button[data-robot="left-7"]')),
      'the robot list is updated in place, not rebuilt');
    await page.click('button[data-robot="left-7"]');
    await page.waitForSelector('dl.facts[data-robot="left-7"]');
    assert.match(await page.textContent('dl.facts[data-robot="left-7"]'), /Processkilled, killed on request/);
    assert.equal(await page.isDisabled('#kill-robot'), true, 'no kill in a replay');
    assert.equal(await page.isDisabled('#restart-robot'), true, 'no restart in a replay');
    await shot('replay');
    // Issue 13: the stored process events in words, never their JSON.
    const kill_line = await page.textContent('.process-log li.robot_killed');
    assert.match(kill_line, /left-7 killed (by signal \d+|with code \d+)/);
    assert.doesNotMatch(await page.textContent('.process-log'), /[{}]/);
    // Without a readable game log the page says so in place of the controls.
    const frames_route = '**/api/v1/matches/*/frames*';
    await page.route(frames_route, (route) => route.fulfill({ status: 404, contentType: 'application/json',
      body: JSON.stringify({ error: { code: 'log.not_found', message: `match ${match.id} has no RCG game log` } }) }));
    await page.reload();
    const none = await page.waitForSelector('#replay-unavailable', { timeout: kWaitMs });
    assert.equal(await none.textContent(), `Nothing to replay: match ${match.id} has no RCG game log`);
    await page.unroute(frames_route);
    assert.deepEqual(page_errors.filter((e) => !/status of 4\d\d/.test(e)), [], 'no script error in the replay');
  }));

  it('plots the history: a robot\'s utility against its team\'s band, messages over time, saved as SVG and CSV', step('plots', async () => {
    await page.goto(`${base}#/matches/${match.id}/history`);
    await page.waitForSelector('#utility-plot svg.utility-band path.band', { timeout: kWaitMs });
    await page.waitForSelector('#messages-plot svg path', { timeout: kWaitMs });
    await page.selectOption('#plot-robot', 'left-9');
    await page.waitForSelector('#utility-plot figcaption:has-text("left-9")', { timeout: kWaitMs });
    const [drawing] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }),
      page.click('#utility-plot button[data-save="svg"]')]);
    assert.equal(drawing.suggestedFilename(), `match-${match.id}-utility-left-9.svg`);
    assert.match(fs.readFileSync(await drawing.path(), 'utf8'), /^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    const [data] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }),
      page.click('#messages-plot button[data-save="csv"]')]);
    const rows = fs.readFileSync(await data.path(), 'utf8').split('\r\n').filter((line) => line !== '');
    assert.equal(rows[0], 'cycle_from,cycle_to,side,layer,sent');
    const sent = rows.slice(1).reduce((total, row) => total + Number(row.split(',')[4]), 0);
    const messages = await api('GET', `/matches/${match.id}/messages?direction=sent&limit=1`);
    assert.equal(sent, messages.total, 'every sent message counted once');
    // The series the two plots read equal the rows they bin (the whole lists, as CSV): each robot's best utility
    // and the sent messages per side and layer, per bin of the page's width; and what each call costs (a measure).
    const width = Math.ceil(((await api('GET', `/matches/${match.id}`)).cycle + 1) / 120);
    const timed = async (route) => {
      const asked = Date.now();
      const answer = await api('GET', route);
      return [answer, Date.now() - asked];
    };
    const [best, best_ms] = await timed(`/matches/${match.id}/utility-series?width=${width}`);
    const [counts, counts_ms] = await timed(`/matches/${match.id}/message-series?width=${width}&direction=sent`);
    const records = async (route) => (await api('GET', route)).split('\r\n').slice(1).filter((line) => line !== '')
      .map((line) => line.split(','));
    const highest = new Map();
    for (const [cycle, robot, , , utility] of await records(`/matches/${match.id}/utilities?format=csv`)) {
      const key = `${Math.floor(cycle / width)} ${robot}`;
      highest.set(key, Math.max(highest.get(key) ?? -Infinity, Number(utility)));
    }
    assert.deepEqual(new Map(best.items.map((item) => [`${item.bin} ${item.robot}`, item.best])), highest);
    const per_layer = new Map();
    for (const [cycle, robot, , layer] of await records(`/matches/${match.id}/messages?direction=sent&format=csv`)) {
      const key = `${Math.floor(cycle / width)} ${robot.split('-')[0]} ${layer}`;
      per_layer.set(key, (per_layer.get(key) ?? 0) + 1);
    }
    assert.deepEqual(new Map(counts.items.map((item) => [`${item.bin} ${item.side} ${item.layer}`, item.count])), per_layer);
    console.log(`# plot series of ${messages.total} sent messages in bins of ${width} cycles: utility-series ${best_ms} ms `
      + `(${best.items.length} items), message-series ${counts_ms} ms (${counts.items.length} items)`);
    // Issue 13: stamina of the picked robot against its team's band, from a sampled replay page.
    await page.waitForSelector('#stamina-plot svg.stamina-band path.band', { timeout: kWaitMs });
    await page.waitForSelector('#stamina-plot figcaption:has-text("left-9")', { timeout: kWaitMs });
    const [stamina] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }),
      page.click('#stamina-plot button[data-save="csv"]')]);
    const stamina_rows = fs.readFileSync(await stamina.path(), 'utf8').split('\r\n').filter((line) => line !== '');
    assert.equal(stamina_rows[0], 'cycle,robot,stamina');
    const left9 = stamina_rows.slice(1).filter((row) => row.split(',')[1] === 'left-9');
    assert.ok(left9.length >= 20, `left-9's stamina sampled across the match (${left9.length} rows)`);
    assert.ok(left9.every((row) => { const v = Number(row.split(',')[2]); return v >= 0 && v <= 8000; }), 'stamina within 0..8000');
    // The auction timeline: a row per task with its award; its CSV lists the same award.
    const tasks = (await api('GET', `/matches/${match.id}/tasks?limit=1000`)).items;
    const awarded = tasks.find((t) => Number.isInteger(t.awarded_cycle));
    assert.ok(awarded, 'the injected goto was awarded');
    await page.waitForSelector(`#auction-plot svg.auction-timeline g.task-row[data-task="left-${awarded.id}"] path.award`,
      { state: 'attached', timeout: kWaitMs });
    assert.equal(await page.$$eval('#auction-plot g.task-row', (rows) => rows.length), tasks.length, 'one row per task');
    const [timeline] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }),
      page.click('#auction-plot button[data-save="csv"]')]);
    assert.equal(timeline.suggestedFilename(), `match-${match.id}-auctions.csv`);
    const marks = fs.readFileSync(await timeline.path(), 'utf8').split('\r\n').filter((line) => line !== '');
    assert.equal(marks[0], 'side,task,task_kind,cycle,event,robots,utility,detail');
    assert.ok(marks.some((line) => line.startsWith(`left,${awarded.id},goto,${awarded.awarded_cycle},award,`)),
      `the award of task ${awarded.id} at cycle ${awarded.awarded_cycle}: ${marks.slice(0, 6).join(' | ')}`);
    assert.ok(marks.some((line) => line.startsWith(`left,${awarded.id},goto,${awarded.created_cycle},created`)), 'its creation');
    const [timeline_svg] = await Promise.all([page.waitForEvent('download', { timeout: kWaitMs }),
      page.click('#auction-plot button[data-save="svg"]')]);
    assert.match(fs.readFileSync(await timeline_svg.path(), 'utf8'), /^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"[^>]*><style>/);
    await (await page.$('#plots-title')).scrollIntoViewIfNeeded();
    await shot('history-plots');
    await (await page.$('#auction-plot')).scrollIntoViewIfNeeded();
    await page.screenshot({ path: path.join(opts.artifacts, 'history-auctions.png') });
    console.log(`# screenshot of history-auctions: ${path.join(opts.artifacts, 'history-auctions.png')}`);
    assert.deepEqual(page_errors.filter((e) => !/status of 4\d\d/.test(e)), [], 'no script error on the plots');
  }));
});
