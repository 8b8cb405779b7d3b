// Unit tests of the console's modules that need no browser: the newest-frame
// render loop (with a hand-driven requestAnimationFrame) and the Coordinator
// log behind the utility chart and the auction log; the experiments page's
// histogram binning and statistics formatting.
//
//   node --test tests/web/modules.test.mjs

import assert from 'node:assert/strict';
import { beforeEach, describe, it } from 'node:test';

// A clock the test advances: requestAnimationFrame callbacks run only when
// tick(ms) is called, with the time stamp it gives.
const raf = { queue: [], now: 0 };
globalThis.requestAnimationFrame = (fn) => {
  raf.queue.push(fn);
  return raf.queue.length;
};
globalThis.cancelAnimationFrame = () => { raf.queue = []; };
globalThis.document = { hidden: false };
function tick(ms) {
  raf.now += ms;
  const due = raf.queue;
  raf.queue = [];
  for (const fn of due) fn(raf.now);
}

const { RenderLoop } = await import('../../web/js/render_loop.js');
const { CoordinatorLog } = await import('../../web/js/coordinator_log.js');
const fmt = await import('../../web/js/format.js');

const frame = (cycle, robots = 22) => ({ cycle, players: Array.from({ length: robots }, (_, i) => ({ unum: i })) });

describe('RenderLoop', () => {
  beforeEach(() => {
    raf.queue = [];
    raf.now = 1000;
  });

  it('draws only the newest of the frames offered between two animation frames', () => {
    const drawn = [];
    const loop = new RenderLoop((f) => drawn.push(f.cycle), 22);
    loop.start();
    tick(16.7);
    for (let c = 1; c <= 5; c += 1) loop.offer(frame(c));
    tick(16.7);
    assert.deepEqual(drawn, [5]);
    const s = loop.stats();
    assert.equal(s.frames_received, 5);
    assert.equal(s.frames_drawn, 1);
    assert.equal(s.frames_superseded, 4);
  });

  it('does not draw the same frame twice, and redraw() draws it again', () => {
    const drawn = [];
    const loop = new RenderLoop((f) => drawn.push(f.cycle), 22);
    loop.start();
    loop.offer(frame(7));
    tick(16.7);
    tick(16.7);
    assert.deepEqual(drawn, [7]);
    loop.redraw();
    tick(16.7);
    assert.deepEqual(drawn, [7, 7]);
    assert.equal(loop.stats().frames_superseded, 0);
  });

  it('counts the animation frames a long gap missed', () => {
    const loop = new RenderLoop(() => {}, 22);
    loop.start();
    tick(16.7);
    tick(16.7);
    tick(16.7);
    assert.equal(loop.stats().animation_frames_dropped, 0);
    tick(16.7 * 4);
    const s = loop.stats();
    assert.equal(s.animation_frames_dropped, 3);
    assert.equal(s.animation_frames, 3);
  });

  it('records the first full render only for a frame with every robot', () => {
    const loop = new RenderLoop(() => {}, 22);
    loop.start();
    loop.offer(frame(1, 20));
    tick(16.7);
    assert.notEqual(loop.stats().first_frame_ms, null);
    assert.equal(loop.stats().first_full_render_ms, null);
    loop.offer(frame(2, 22));
    tick(16.7);
    assert.notEqual(loop.stats().first_full_render_ms, null);
  });
});

describe('CoordinatorLog', () => {
  it('keeps the best utility per robot and cycle, or one target\'s', () => {
    const log = new CoordinatorLog();
    log.from_telemetry('left-4', { event: 'utility', cycle: 10, what: 'mark', target: 9, utility: 40, wire: 40 });
    log.from_telemetry('left-4', { event: 'utility', cycle: 10, what: 'task', target: 3, utility: 75, wire: 75 });
    log.from_telemetry('left-4', { event: 'utility', cycle: 11, what: 'mark', target: 9, utility: 50, wire: 50 });
    log.from_telemetry('left-2', { event: 'utility', cycle: 10, what: 'mark', target: 9, utility: 20, wire: 20 });
    log.from_telemetry('right-2', { event: 'utility', cycle: 10, what: 'mark', target: 9, utility: 99, wire: 99 });
    assert.deepEqual(log.series('left', ''), [
      { label: 'left-2', points: [[10, 20]] },
      { label: 'left-4', points: [[10, 75], [11, 50]] },
    ]);
    assert.deepEqual(log.series('left', 'mark 9')[1].points, [[10, 40], [11, 50]]);
    assert.deepEqual(log.targets('left'), ['mark 9', 'task 3']);
    assert.equal(log.last_utility('left-4').utility, 50);
    assert.equal(log.last_utility('left-9'), null);
  });

  it('files the history in cycle order, and a stream report of a bid it holds joins that bid (the gap resync)', () => {
    const bids = [{ cycle: 12, robot: 'left-2', task: 3, bidder: 6, utility: 80 },
      { cycle: 12, robot: 'left-6', task: 3, bidder: 6, utility: 80 }];
    const awards = [{ cycle: 11, robot: 'left-2', task: 2, assignees: [4], reassigned: false }];
    const utilities = [{ cycle: 12, robot: 'left-6', what: 'task', target: 3, utility: 80 }];
    const log = new CoordinatorLog().add_history(utilities, bids, awards);
    log.from_telemetry('left-9', { event: 'bid', cycle: 13, task: 3, unum: 6, utility: 80, own: false });
    const auction = log.auction();
    assert.deepEqual(auction.map((e) => [e.type, e.cycle, e.task]), [['bid', 12, 3], ['award', 11, 2]]);
    assert.deepEqual(auction[0].heard_by, [2, 9], 'the bidder\'s own report is no hearing; left-9\'s joins');
    assert.equal(log.last_utility('left-6').utility, 80);
  });

  it('thins a long series to 300 evenly spaced points', () => {
    const log = new CoordinatorLog();
    for (let c = 0; c < 1200; c += 1) log.add_utility({ cycle: c, robot: 'left-1', what: 'mark', target: 9, utility: c });
    const [series] = log.series('left', '');
    assert.equal(series.points.length, 300);
    assert.deepEqual(series.points[0], [0, 0]);
    assert.deepEqual(series.points[1], [4, 4]);
  });

  it('lists bids and awards newest first, filtered by task', () => {
    const log = new CoordinatorLog();
    log.from_telemetry('left-4', { event: 'bid', cycle: 12, task: 3, unum: 6, utility: 80, own: false });
    log.from_telemetry('left-4', { event: 'bid', cycle: 13, task: 5, unum: 4, utility: 60, own: true });
    log.from_telemetry('left-4', { event: 'award', cycle: 32, task: 3, assignees: [6], reassigned: false, self: false });
    assert.equal(log.from_telemetry('left-4', { event: 'say', cycle: 32, text: 'x' }), false);
    assert.deepEqual(log.auction().map((r) => [r.type, r.cycle]), [['award', 32], ['bid', 13], ['bid', 12]]);
    assert.deepEqual(log.auction(3).map((r) => r.type), ['award', 'bid']);
    assert.deepEqual(log.auction(3)[0].assignees, [6]);
    assert.deepEqual(log.auction_tasks(), [3, 5]);
  });

  // Issue 13: every team-mate reports the bid it heard, and the log showed 11 copies.
  it('keeps one entry per bid with who heard it', () => {
    const log = new CoordinatorLog();
    log.from_telemetry('left-7', { event: 'bid', cycle: 40, task: 3, unum: 7, utility: 80, own: true });
    for (const unum of [5, 2, 9, 5]) {
      log.from_telemetry(`left-${unum}`, { event: 'bid', cycle: 41, task: 3, unum: 7, utility: 80, own: false });
    }
    log.from_telemetry('right-2', { event: 'bid', cycle: 41, task: 3, unum: 7, utility: 80, own: false });
    log.from_telemetry('left-2', { event: 'bid', cycle: 41, task: 3, unum: 4, utility: 60, own: false });
    log.from_telemetry('left-2', { event: 'bid', cycle: 90, task: 3, unum: 7, utility: 80, own: false });
    const bids = log.auction().reverse().map((r) => [r.side, r.bidder, r.cycle, r.heard_by]);
    assert.deepEqual(bids, [['left', 7, 40, [2, 5, 9]], ['right', 7, 41, [2]], ['left', 4, 41, [2]], ['left', 7, 90, [2]]]);
  });

  it('keeps one entry per award with who reported it', () => {
    const log = new CoordinatorLog();
    for (const unum of [3, 1, 7]) {
      log.from_telemetry(`left-${unum}`, { event: 'award', cycle: 50 + (unum % 2), task: 1, assignees: [3], reassigned: false, self: unum === 3 });
    }
    log.from_telemetry('left-1', { event: 'award', cycle: 52, task: 1, assignees: [4], reassigned: true, self: false });
    const awards = log.auction().reverse().map((r) => [r.side, r.task, r.assignees, r.reassigned, r.reported_by]);
    assert.deepEqual(awards, [['left', 1, [3], false, [1, 3, 7]], ['left', 1, [4], true, [1]]]);
  });
});

// Issue 13: process events showed raw JSON ({"code":3,"signal":null}).
describe('process events', () => {
  it('say how a robot ended, as hamrctl watch does', () => {
    assert.equal(fmt.process_event('robot_exited', { code: 3, signal: null }), 'exited with code 3');
    assert.equal(fmt.process_event('robot_killed', { code: null, signal: 9, tasks: [3, 4] }),
      'killed by signal 9, held tasks #3, #4');
    assert.equal(fmt.process_event('robot_started', { pid: 4121 }), 'started, pid 4121');
    assert.equal(fmt.process_exit('exited', { code: null, signal: null }), 'exited');
  });
});

describe('event_text', () => {
  it('describes goals, play modes and exits in words', () => {
    const names = (side) => ({ left: 'HAMR', right: 'Reactive' })[side];
    assert.equal(fmt.event_text({ kind: 'goal', data: { side: 'right', score: { left: 0, right: 1 } } }, names),
      'goal, Reactive (0:1)');
    assert.equal(fmt.event_text({ kind: 'play_mode', data: { from: 'play_on', to: 'free_kick_l' } }), 'play on → free kick, left');
    assert.equal(fmt.event_text({ kind: 'robot_exited', data: { code: 3, signal: null } }), 'exited with code 3');
    // Issue 13: every kind in words, never its JSON.
    assert.equal(fmt.event_text({ kind: 'replan', data: { layer: 'sequencer', reason: 'play_type_changed' } }),
      'replan (sequencer): play type changed');
    assert.equal(fmt.event_text({ kind: 'play', data: { deadline: 200, formation: 'kickoff', handler: 0, type: 'KICKOFF_THEM' } }),
      'play KICKOFF_THEM, formation kickoff, deadline 200 cycles');
    assert.equal(fmt.event_text({ kind: 'server_started', data: { text: 'pid 5387' } }), 'server started: pid 5387');
    assert.equal(fmt.event_text({ kind: 'match_started', data: { player_port: 31003, seed: 5 } }),
      'match started: player port 31003, seed 5');
    assert.equal(fmt.event_text({ kind: 'restart_cancelled', data: {} }), 'restart cancelled');
    assert.doesNotMatch(fmt.event_text({ kind: 'new_kind', data: { a: { b: 1 }, c: null } }), /[{}"]/);
  });
});

describe('play_mode', () => {
  it('reads as people say it', () => {
    assert.equal(fmt.play_mode('kick_off_r'), 'kick-off, right');
    assert.equal(fmt.play_mode('free_kick_l'), 'free kick, left');
    assert.equal(fmt.play_mode('goal_l'), 'goal, left');
    assert.equal(fmt.play_mode('goal_r_2'), 'goal, right');
    assert.equal(fmt.play_mode('play_on'), 'play on');
    assert.equal(fmt.play_mode('before_kick_off'), 'before kick-off');
  });
});

describe('process_state', () => {
  it('shows a pending restart with its reason', () => {
    assert.equal(fmt.process_state({ state: 'killed', pid: null, killed_by_request: true,
      restart_pending: 'the server refuses a reconnect during play_on' }),
    'killed, killed on request, restart pending: the server refuses a reconnect during play_on');
  });
  it('shows a live process without one', () => {
    assert.equal(fmt.process_state({ state: 'running', pid: 41, killed_by_request: false, restart_pending: null }),
      'running, pid 41');
  });
});

// Issue 9: a completed task read "completed → bidding → awarded" once a
// team-mate that had not heard the completion reported a new round.
describe('task lifecycle', () => {
  const task = {
    status: 'completed', final: true, end_reason: 'completed by 2',
    events: [
      { from: 'bidding', to: 'awarded', applied: true },
      { from: 'underway', to: 'completed', applied: true },
      { from: 'underway', to: 'bidding', applied: false },
      { from: 'bidding', to: 'awarded', applied: false },
    ],
  };
  it('lists only the steps the manager applied', () => {
    assert.equal(fmt.lifecycle(task), 'bidding → awarded → completed');
  });
  it('shows why a final task ended', () => {
    assert.equal(fmt.task_status(task), 'completed (completed by 2)');
    assert.equal(fmt.task_status({ status: 'underway', final: false, end_reason: null }), 'underway');
  });
});

const xstats = await import('../../web/js/experiment_stats.js');

describe('experiment statistics helpers', () => {
  it('bins goal differentials per integer over a range every arm shares', () => {
    const samples = [[2, 3, 3, -1], [0, 5]];
    const range = xstats.histogram_range(samples);
    assert.deepEqual(range, { lo: -1, hi: 5 });
    const bins = xstats.histogram(samples[0], range);
    assert.deepEqual(bins.map((b) => b.x), [-1, 0, 1, 2, 3, 4, 5]);
    assert.deepEqual(bins.map((b) => b.count), [1, 0, 0, 1, 2, 0, 0]);
    assert.equal(xstats.histogram(samples[1], range).reduce((n, b) => n + b.count, 0), 2);
  });

  it('keeps at least -1..1 in view and skips missing values', () => {
    assert.deepEqual(xstats.histogram_range([[], [0]]), { lo: -1, hi: 1 });
    assert.deepEqual(xstats.histogram([null, 0, undefined], { lo: -1, hi: 1 }).map((b) => b.count), [0, 1, 0]);
  });

  it('takes only finished games, per arm, in game order', () => {
    const games = [
      { arm: 0, game: 0, state: 'finished', goal_diff: 2 },
      { arm: 1, game: 0, state: 'running', goal_diff: null },
      { arm: 0, game: 1, state: 'failed', goal_diff: null },
      { arm: 1, game: 1, state: 'finished', goal_diff: -3 },
      { arm: 0, game: 2, state: 'finished', goal_diff: 0 },
    ];
    assert.deepEqual(xstats.arm_samples(games, 2), [[2, 0], [-3]]);
  });

  it('formats the report: null statistics as a dash, intervals, p-values, chi2 bins', () => {
    assert.equal(xstats.fixed(8.3), '8.30');
    assert.equal(xstats.fixed(null), '—');
    assert.equal(xstats.interval([7.391, 9.209]), '[7.39, 9.21]');
    assert.equal(xstats.interval([null, 1]), '—');
    assert.equal(xstats.p_value(2.2e-6), '< 0.0001');
    assert.equal(xstats.p_value(0.0123456), '0.0123');
    assert.equal(xstats.p_value(null), '—');
    assert.equal(xstats.chi2_bins({ bins: [{ lo: null, hi: 8, observed: 16, expected: 13.53 },
      { lo: 8, hi: null, observed: 14, expected: 16.47 }] }), '(−∞, 8.00]: 16 of 13.5 · (8.00, +∞]: 14 of 16.5');
    assert.equal(xstats.chi2_bins(null), '—');
  });

  it('says the progress in games done, running and pending', () => {
    const progress = { games: 30, pending: 24, running: 2, finished: 4, failed: 0, stopped: 0 };
    assert.equal(xstats.progress_text(progress), '4 of 30 games done, 2 running, 24 pending');
    assert.equal(xstats.progress_text({ ...progress, failed: 1, stopped: 2 }),
      '4 of 30 games done, 2 running, 24 pending, 1 failed, 2 stopped');
    assert.equal(xstats.done_count({ ...progress, failed: 1, stopped: 2 }), 7);
  });
});

const replay = await import('../../web/js/replay.js');

describe('replay', () => {
  it('the clock plays at 10 cycles a second times the speed and pauses at the last cycle', () => {
    const clock = new replay.ReplayClock(100);
    assert.equal(clock.advance(1000), false, 'nothing moves while paused');
    clock.play();
    clock.advance(1000);
    assert.equal(clock.cycle, 10);
    clock.speed = 16;
    clock.advance(250);
    assert.equal(clock.cycle, 50);
    clock.advance(1000);
    assert.equal(clock.cycle, 100);
    assert.equal(clock.playing, false, 'paused at the end');
    clock.play();
    assert.equal(clock.cycle, 0, 'play at the end starts again');
    clock.seek(250);
    assert.equal(clock.cycle, 100, 'a seek stays inside the match');
    clock.seek(-3);
    assert.equal(clock.cycle, 0);
  });

  it('frames are fetched a page at a time, the next page ahead, and the latest earlier frame stands in', async () => {
    const asked = [];
    let loaded = 0;
    const frames = new replay.ReplayFrames(async (from, to) => {
      asked.push([from, to]);
      const out = [];
      for (let c = from; c <= to; c += 2) out.push({ cycle: c });
      return { frames: out, next: to + 1 };
    }, () => { loaded += 1; }, (error) => { throw error; });
    assert.equal(frames.frame_at(5), null, 'not loaded yet');
    await new Promise((resolve) => setTimeout(resolve, 0));
    assert.deepEqual(asked, [[0, 299]]);
    assert.equal(loaded, 1);
    assert.equal(frames.frame_at(5).cycle, 4, 'the latest frame before a cycle the log skipped');
    assert.equal(frames.frame_at(200).cycle, 200);
    await new Promise((resolve) => setTimeout(resolve, 0));
    assert.deepEqual(asked, [[0, 299], [300, 599]], 'the next page is fetched ahead');
    assert.equal(frames.frame_at(301).cycle, 300);
  });

  it('message counts up to a cycle add the windows before it (asked once) to the part of its own', async () => {
    const asked = [];
    // One coordinator say per cycle on the left; a heard of it from cycle 1500 on.
    const traffic = new replay.ReplayTraffic(async (from, to) => {
      asked.push([from, to]);
      const heard = Math.max(0, to - Math.max(from, 1500) + 1);
      return { left: { coordinator: { sent: to - from + 1, heard, blocked: 0 } }, right: {} };
    });
    assert.deepEqual(await traffic.until(10), { left: { coordinator: { sent: 11, heard: 0, blocked: 0 } }, right: {} });
    assert.deepEqual(asked, [[0, 10]]);
    assert.deepEqual(await traffic.until(2500), { left: { coordinator: { sent: 2501, heard: 1001, blocked: 0 } }, right: {} });
    assert.deepEqual(await traffic.until(2600), { left: { coordinator: { sent: 2601, heard: 1101, blocked: 0 } }, right: {} });
    assert.deepEqual(asked, [[0, 10], [2000, 2500], [0, 999], [1000, 1999], [2000, 2600]],
      'the whole windows are asked once');
    assert.deepEqual(replay.add_message_counts([
      { left: { sequencer: { sent: 1, heard: 2, blocked: 0 } }, right: {} },
      { left: { coordinator: { sent: 0, heard: 0, blocked: 3 }, sequencer: { sent: 1, heard: 0, blocked: 0 } },
        right: { unknown: { sent: 0, heard: 4, blocked: 0 } } },
    ]), { left: { coordinator: { sent: 0, heard: 0, blocked: 3 }, sequencer: { sent: 2, heard: 2, blocked: 0 } },
      right: { unknown: { sent: 0, heard: 4, blocked: 0 } } });
  });

  it('seek events are goals, kills and task awards in cycle order', () => {
    const events = replay.seek_events(
      [{ cycle: 900, data: { side: 'left', score: { left: 1, right: 0 } } }],
      [{ cycle: 400, robot: 'left-7' }],
      [{ id: 3, kind: 'mark', awarded_cycle: 120, assignees: [4] }, { id: 4, kind: 'goto', awarded_cycle: null }],
      (side) => (side === 'left' ? 'HAMR' : 'Reactive'));
    assert.deepEqual(events.map((e) => [e.cycle, e.kind, e.text]), [
      [120, 'award', 'task 3 mark awarded to #4'],
      [400, 'kill', 'left-7 killed'],
      [900, 'goal', 'goal HAMR (1:0)'],
    ]);
  });
});

const plots = await import('../../web/js/history_plots.js');

describe('history plots', () => {
  it('the utility band is the team robots\' best per bin and the robot\'s own line', () => {
    // GET …/utility-series?width=10 items: each robot's best per bin.
    const bin = (n) => ({ bin: n, cycle_from: n * 10, cycle_to: n * 10 + 9 });
    const items = [
      { ...bin(0), robot: 'left-1', best: 30 }, { ...bin(0), robot: 'left-2', best: 5 },
      { ...bin(0), robot: 'right-1', best: 99 }, { ...bin(1), robot: 'left-2', best: 7 },
      { ...bin(3), robot: 'right-1', best: 1 },
    ];
    const band = plots.utility_band(items, 'left-1');
    assert.deepEqual(band, [
      { cycle_from: 0, cycle_to: 9, robot_best: 30, team_min: 5, team_max: 30, team_robots: 2 },
      { cycle_from: 10, cycle_to: 19, robot_best: null, team_min: 7, team_max: 7, team_robots: 1 },
    ]);
    assert.equal(plots.utility_csv(band), 'cycle_from,cycle_to,robot_best,team_min,team_max,team_robots\r\n'
      + '0,9,30,5,30,2\r\n10,19,,7,7,1\r\n');
    assert.deepEqual(plots.utility_band(items, 'right-1').map((b) => [b.cycle_from, b.robot_best]), [[0, 99], [30, 1]]);
  });

  it('messages are counted per bin, side and layer, every bin of the match listed', () => {
    // GET …/message-series?width=10 of a match at cycle 19: bins 0 and 1.
    const series = plots.message_bins({ width: 10, items: [
      { bin: 0, side: 'left', layer: 'coordinator', count: 2 },
      { bin: 1, side: 'left', layer: 'coordinator', count: 1 },
      { bin: 1, side: 'right', layer: 'deliberator', count: 1 },
    ] }, 19);
    assert.deepEqual(series.map((s) => [s.side, s.layer, s.width, s.counts]), [
      ['left', 'coordinator', 10, [2, 1]], ['right', 'deliberator', 10, [0, 1]]]);
    assert.equal(plots.messages_csv(series), 'cycle_from,cycle_to,side,layer,sent\r\n'
      + '0,9,left,coordinator,2\r\n10,19,left,coordinator,1\r\n0,9,right,deliberator,0\r\n10,19,right,deliberator,1\r\n');
    // A heard message has no layer ("none"); a bin past the match's cycle (a
    // running match's rows ahead of it) is kept, not folded into the last.
    const later = plots.message_bins({ width: 10, items: [{ bin: 3, side: 'left', layer: 'none', count: 4 }] }, 19);
    assert.deepEqual(later.map((s) => [s.layer, s.counts]), [['none', [0, 0, 0, 4]]]);
    assert.deepEqual(plots.message_bins({ width: 5, items: [] }, 19), []);
    assert.equal(plots.csv(['a'], [['x,"y"']]), 'a\r\n"x,""y"""\r\n');
  });

  it('the live band bins the robots\' series: the robot\'s highest against the team\'s range', () => {
    const series = [{ label: 'left-1', points: [[100, 10], [104, 30], [120, 5]] },
      { label: 'left-2', points: [[101, 20], [119, 50]] }];
    assert.deepEqual(plots.series_band(series, 'left-1', 2), [
      { x: 105, value: 30, low: 20, high: 30 }, { x: 116, value: 5, low: 5, high: 50 }]);
    assert.deepEqual(plots.series_band(series, 'left-3', 2).map((p) => p.value), [null, null]);
    assert.deepEqual(plots.series_band([], 'left-1'), []);
  });

  it('stamina is sampled per frame: the robot against its team\'s lowest and highest', () => {
    const player = (side, unum, stamina) => ({ side, unum, stamina });
    const frames = [
      { cycle: 0, players: [player('left', 1, 8000), player('left', 2, 7000), player('right', 1, 10)] },
      { cycle: 50, players: [player('left', 2, 6500)] },
      { cycle: 100, players: [player('right', 1, 20)] },
    ];
    assert.deepEqual(plots.stamina_band(frames, 'left-1'), [
      { x: 0, value: 8000, low: 7000, high: 8000, robots: 2 },
      { x: 50, value: null, low: 6500, high: 6500, robots: 1 }]);
    assert.equal(plots.stamina_csv(frames), 'cycle,robot,stamina\r\n0,left-1,8000\r\n0,left-2,7000\r\n0,right-1,10\r\n'
      + '50,left-2,6500\r\n100,right-1,20\r\n');
  });
});

const auctions = await import('../../web/js/auction_timeline.js');

describe('auction timeline', () => {
  const task = { id: 3, side: 'left', kind: 'mark', status: 'completed', created_cycle: 100, ended_cycle: 300,
    end_reason: 'completed by 4', events: [
      { cycle: 101, to: 'bidding', assignees: [], applied: true },
      { cycle: 120, to: 'awarded', assignees: [2], applied: true },
      { cycle: 125, to: 'underway', assignees: [2], applied: true },
      { cycle: 150, to: 'failed', assignees: [], applied: false },
      { cycle: 200, to: 'awarded', assignees: [4], applied: true, reassigned: true },
      { cycle: 300, to: 'completed', assignees: [], applied: true }] };
  const bids = [
    { cycle: 110, robot: 'left-2', task: 3, bidder: 2, utility: 40, own: true },
    { cycle: 110, robot: 'left-4', task: 3, bidder: 2, utility: 40, own: false },
    { cycle: 111, robot: 'left-4', task: 3, bidder: 4, utility: 30, own: true },
    { cycle: 111, robot: 'right-4', task: 3, bidder: 4, utility: 99, own: true }];
  const awards = [
    { cycle: 120, robot: 'left-2', task: 3, assignees: [2], reassigned: false },
    { cycle: 120, robot: 'left-4', task: 3, assignees: [2], reassigned: false },
    { cycle: 200, robot: 'left-4', task: 3, assignees: [4], reassigned: true }];
  const kills = [{ cycle: 190, robot: 'left-2' }, { cycle: 190, robot: 'right-2' }, { cycle: 400, robot: 'left-5' }];

  it('a task\'s row: bidding, then each holder in turn, its marks once each, its team\'s kills in its span', () => {
    const [row] = auctions.task_rows([task], bids, awards, kills, 500);
    assert.deepEqual(row.phases, [
      { from: 100, to: 120, phase: 'bidding', holders: [] },
      { from: 120, to: 200, phase: 'held', holders: [2] },
      { from: 200, to: 300, phase: 'held', holders: [4] }]);
    assert.deepEqual(row.bids, [{ cycle: 110, bidder: 2, utility: 40, reporters: [2, 4] },
      { cycle: 111, bidder: 4, utility: 30, reporters: [4] }]);
    assert.deepEqual(row.awards.map((a) => [a.cycle, a.assignees, a.reassigned, a.reporters]),
      [[120, [2], false, [2, 4]], [200, [4], true, [4]]]);
    assert.deepEqual(row.kills, [{ cycle: 190, robot: 'left-2' }]);
    assert.deepEqual(row.end, { cycle: 300, status: 'completed', reason: 'completed by 4' });
    const open = auctions.task_rows([{ ...task, id: 4, ended_cycle: null, status: 'bidding', events: [] }], [], [], [], 500)[0];
    assert.deepEqual(open.phases, [{ from: 100, to: 500, phase: 'bidding', holders: [] }]);
    assert.equal(open.end, null);
  });

  it('its CSV has one line per mark in cycle order', () => {
    const text = auctions.timeline_csv(auctions.task_rows([task], bids, awards, kills, 500));
    assert.deepEqual(text.split('\r\n').filter(Boolean), [
      'side,task,task_kind,cycle,event,robots,utility,detail',
      'left,3,mark,100,created,,,',
      'left,3,mark,110,bid,#2,40,reported by #2 #4',
      'left,3,mark,111,bid,#4,30,reported by #4',
      'left,3,mark,120,held,#2,,',
      'left,3,mark,120,award,#2,,reported by #2 #4',
      'left,3,mark,190,killed,left-2,,',
      'left,3,mark,200,held,#4,,',
      'left,3,mark,200,award (reassigned),#4,,reported by #4',
      'left,3,mark,300,completed,,,completed by 4']);
  });
});

describe('replayed robots', () => {
  const events = [
    { cycle: 0, kind: 'robot_started', data: { pid: 10 } },
    { cycle: 100, kind: 'robot_killed', data: { code: null, signal: 9, tasks: [] } },
    { cycle: 120, kind: 'restart_pending', data: { reason: 'waiting for a stoppage' } },
    { cycle: 150, kind: 'robot_restarted', data: { pid: 11 } },
    { cycle: 300, kind: 'robot_exited', data: { code: 0, signal: null } }];
  const robot = { id: 'left-7', state: 'exited', restarts: 1, stamina: 7000, task: 3, last_cycle: 300 };
  it('a robot is shown as it stood at the replayed cycle, from its process events', () => {
    assert.equal(replay.robot_at({ id: 'left-7' }, events, -1).state, 'starting');
    assert.deepEqual([replay.robot_at(robot, events, 50)].map((r) => [r.state, r.pid, r.restarts, r.stamina, r.task])[0],
      ['running', 10, 0, undefined, null]);
    const killed = replay.robot_at(robot, events, 130);
    assert.deepEqual([killed.state, killed.pid, killed.killed_by_request, killed.exit, killed.restart_pending],
      ['killed', null, true, { code: null, signal: 9, cycle: 100 }, 'waiting for a stoppage']);
    const back = replay.robot_at(robot, events, 200);
    assert.deepEqual([back.state, back.pid, back.restarts, back.exit, back.restart_pending, back.killed_by_request],
      ['running', 11, 1, null, null, false]);
    assert.deepEqual(replay.robot_at(robot, events, 300).exit, { code: 0, signal: null, cycle: 300 });
    assert.equal(fmt.process_event('restart_pending', { reason: 'waiting for a stoppage' }), 'restart pending: waiting for a stoppage');
  });
});

describe('replayed tasks', () => {
  const task = { id: 1, status: 'completed', final: true, created_cycle: 100, awarded_cycle: 110, ended_cycle: 200,
    assignees: [], end_reason: 'completed by 2', events: [
      { cycle: 105, from: 'queued', to: 'bidding', applied: true },
      { cycle: 110, from: 'bidding', to: 'awarded', assignees: [2], applied: true },
      { cycle: 150, from: 'awarded', to: 'underway', assignees: [2], applied: true },
      { cycle: 160, from: 'underway', to: 'failed', applied: false },
      { cycle: 200, from: 'underway', to: 'completed', applied: true }] };
  it('a task is shown as it stood at the replayed cycle', () => {
    assert.equal(replay.task_at(task, 99), null, 'not created yet');
    const awarded = replay.task_at(task, 120);
    assert.equal(awarded.status, 'awarded');
    assert.deepEqual(awarded.assignees, [2]);
    assert.equal(awarded.final, false);
    assert.equal(awarded.events.length, 2);
    assert.equal(replay.task_at(task, 170).status, 'underway', 'a report the lifecycle refused changes nothing');
    assert.equal(replay.task_at(task, 100).status, 'queued');
    assert.equal(replay.task_at(task, 100).awarded_cycle, null);
    assert.equal(replay.task_at(task, 250), task, 'as it ended');
  });
});
