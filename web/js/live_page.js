// Live view of one match: the pitch from the WebSocket stream, the robots
// (selectable on the pitch or from a list, with kill and restart), task
// injection (pitch clicks or the form), the task list, and the Coordinator
// panels. Everything it shows comes from the stream or the REST API; every
// failure goes to the error region.

import { scoped } from './api.js';
import { CoordinatorLog, kSeriesPoints } from './coordinator_log.js';
import { line_chart, traffic_chart } from './charts.js';
import { band_chart, series_band } from './history_plots.js';
import { el, patch, replace } from './dom.js';
import { show_error } from './errors.js';
import { experiment_link } from './experiment_link.js';
import * as fmt from './format.js';
import { kStatusClass } from './palette.js';
import { Pitch } from './pitch.js';
import { RenderLoop } from './render_loop.js';
import { ReplayClock, ReplayFrames, ReplayTraffic, kReplaySpeeds, robot_at, seek_events, task_at } from './replay.js';
import { MatchStream } from './stream.js';
import { live_task_table, params_text, task_done } from './task_table.js';

const kPanelMs = 1000;
const kPollMs = 3000;
// A robot's utility line breaks where it reported nothing for this many
// cycles (killed, restarting, or its history page not loaded).
const kUtilityGap = 50;
const kTerminal = new Set(['finished', 'failed', 'aborted', 'stopped']);
const kTaskKinds = ['goto', 'guard', 'mark', 'intercept', 'defend_goal', 'pass_to'];
const kProcessKinds = ['robot_started', 'robot_exited', 'robot_killed', 'robot_restarted', 'restart_pending',
  'restart_cancelled'];
const kKeep = 200;
// The telemetry events the live view shows (the rest reach it through
// /summary and the task messages).
const kTelemetryKinds = new Set(['utility', 'bid', 'award', 'control_error', 'telemetry_overflow']);

const robot_key = (side, unum) => `${side}-${unum}`;

// team_frame(side, x, y): a point of the global (monitor) frame in the frame
// a team's robots use (each attacks +x, so the right team's is mirrored).
function team_frame(side, x, y) {
  const r = (v) => Math.round(v * 10) / 10 + 0;
  return side === 'right' ? { x: r(-x), y: r(-y) } : { x: r(x), y: r(y) };
}

// keep_focus(container, render) re-renders container's content and gives
// the focus back to the control (same id or data-key) that had it.
function keep_focus(container, render) {
  const active = document.activeElement;
  const inside = active && container.contains(active);
  const key = inside ? (active.id ? `#${CSS.escape(active.id)}` : active.dataset.key ? `[data-key="${CSS.escape(active.dataset.key)}"]` : null) : null;
  render();
  if (key) container.querySelector(key)?.focus();
}

export function mount(main, [id_text]) {
  const api = scoped();
  const match_id = Number(id_text);
  let log = new CoordinatorLog();
  const robots = new Map();
  const tasks = new Map();
  const process_events = [];
  // Every stored process event, in cycle order (a replay shows those up to its cycle).
  let stored_process = [];
  const timers = [];
  let match = null;
  let frame = null;
  let selected = null;
  let panels_dirty = true;
  let closed = false;

  // ---- layout ---------------------------------------------------------
  const title = el('h2', {}, `Match #${match_id}`);
  const status_badge = el('span', { class: 'status' }, '…');
  const scoreboard = {
    left: el('span', { class: 'team left' }, 'left'),
    score: el('output', { class: 'score', 'aria-live': 'off' }, '0 – 0'),
    right: el('span', { class: 'team right' }, 'right'),
    mode: el('output', { class: 'mode' }, '—'),
    cycle: el('output', { class: 'cycle' }, '—'),
    stream: el('span', { class: 'stream-state' }, 'stream: connecting'),
  };
  const stop_button = el('button', { type: 'button', on: { click: stop_match } }, 'Stop match');
  // The experiment game this match was played for; shown once the match is read.
  const experiment_host = el('span', { class: 'experiment-link', id: 'match-experiment' });
  const banner = el('p', { class: 'banner', hidden: true, 'aria-live': 'polite' });
  const replay_host = el('section', { class: 'replay', id: 'replay-controls', hidden: true,
    'aria-label': 'Replay of the stored game log' });
  const canvas = el('canvas', { id: 'pitch', class: 'pitch', role: 'img',
    'aria-label': 'The pitch. Robots are also listed beside it; click a robot to select it, the grass to inject the chosen task there.',
    dataset: { robots: 0, cycle: -1 } });
  const notice = el('p', { class: 'notice', 'aria-live': 'polite' });
  const robot_lists = { left: el('ul', { class: 'robot-list', 'aria-label': 'Left team robots' }),
    right: el('ul', { class: 'robot-list', 'aria-label': 'Right team robots' }) };
  const robot_list_titles = { left: el('h4', {}, 'Left'), right: el('h4', {}, 'Right') };
  const robot_panel = el('section', { class: 'robot-panel', 'aria-labelledby': 'robot-title', 'aria-live': 'polite' });
  const task_host = el('div', { class: 'table-host' });
  const utility_host = el('div', {});
  const auction_host = el('div', {});
  const traffic_host = el('div', { id: 'traffic-panel' });
  const process_host = el('ol', { class: 'process-log', reversed: true });
  const stats_host = el('output', { class: 'stats', id: 'render-stats' });

  // Injection form: the pitch fills and submits it; keyboard users use it directly.
  const inject = {
    side: el('select', { id: 'inj-side', name: 'side' },
      el('option', { value: 'left' }, 'left'), el('option', { value: 'right' }, 'right')),
    kind: el('select', { id: 'inj-kind', name: 'kind' }, kTaskKinds.map((k) => el('option', { value: k }, k))),
    x: el('input', { id: 'inj-x', type: 'number', step: 0.1, value: 0, 'aria-describedby': 'inj-frame' }),
    y: el('input', { id: 'inj-y', type: 'number', step: 0.1, value: 0, 'aria-describedby': 'inj-frame' }),
    radius: el('input', { id: 'inj-radius', type: 'number', step: 0.5, min: 0.5, value: 5 }),
    unum: el('input', { id: 'inj-unum', type: 'number', min: 1, max: 11, value: 9 }),
    priority: el('input', { id: 'inj-priority', type: 'number', value: 0 }),
    deadline: el('input', { id: 'inj-deadline', type: 'number', min: 0, value: 0 }),
    needed: el('input', { id: 'inj-needed', type: 'number', min: 1, max: 11, value: 1 }),
    robot: el('select', { id: 'inj-robot' }, el('option', { value: '' }, 'every live robot of the side')),
  };
  const click_kind = el('select', { id: 'click-kind' },
    el('option', { value: 'goto' }, 'goto'), el('option', { value: 'guard' }, 'guard'));
  const inject_errors = el('ul', { class: 'form-errors', 'aria-live': 'polite' });
  const inject_form = el('form', { class: 'inject', novalidate: true, 'aria-labelledby': 'inject-title',
    on: { submit: (event) => { event.preventDefault(); inject_from_form(); } } },
  el('h3', { id: 'inject-title' }, 'Inject a task'),
  el('div', { class: 'row' },
    el('label', { for: 'inj-side' }, 'Team'), inject.side,
    el('label', { for: 'click-kind' }, 'Pitch click injects'), click_kind),
  el('p', { class: 'hint' }, 'Click the grass to inject the chosen task there; click an opponent of the team to inject ',
    el('code', {}, 'mark'), ' on it; click a team-mate to select it.'),
  el('div', { class: 'row' },
    el('label', { for: 'inj-kind' }, 'Kind'), inject.kind,
    el('label', { for: 'inj-x' }, 'x (m)'), inject.x,
    el('label', { for: 'inj-y' }, 'y (m)'), inject.y,
    el('label', { for: 'inj-radius' }, 'radius (m)'), inject.radius,
    el('label', { for: 'inj-unum' }, 'unum'), inject.unum),
  el('div', { class: 'row' },
    el('label', { for: 'inj-priority' }, 'Priority'), inject.priority,
    el('label', { for: 'inj-deadline' }, 'Deadline (cycles, 0 = none)'), inject.deadline,
    el('label', { for: 'inj-needed' }, 'Robots needed'), inject.needed,
    el('label', { for: 'inj-robot' }, 'Hand to'), inject.robot),
  el('p', { class: 'hint', id: 'inj-frame' }, 'x, y in the pitch frame shown (metres, +x to the right goal, +y down); converted to the team\'s own frame when sent.'),
  inject_errors,
  el('button', { type: 'submit', class: 'primary' }, 'Inject'));

  const utility_side = el('select', { id: 'util-side' },
    el('option', { value: 'left' }, 'left'), el('option', { value: 'right' }, 'right'));
  const utility_target = el('select', { id: 'util-target' }, el('option', { value: '' }, 'best of any target'));
  // '' draws every robot's line; a robot, its line against its team's band
  // (eleven tangled lines are hard to read). Follows the robot selected.
  const utility_robot = el('select', { id: 'util-robot' }, el('option', { value: '' }, 'every robot'));
  const auction_task = el('select', { id: 'auction-task' }, el('option', { value: '' }, 'all tasks'));
  for (const control of [utility_side, utility_target, utility_robot, auction_task]) {
    control.addEventListener('change', () => { panels_dirty = true; render_panels(); });
  }

  replace(main,
    el('div', { class: 'live-head' }, title, status_badge,
      el('a', { href: `#/matches/${match_id}/history` }, 'History'), experiment_host, stop_button),
    el('div', { class: 'scoreboard' }, scoreboard.left, scoreboard.score, scoreboard.right,
      el('span', {}, 'Play mode: ', scoreboard.mode), el('span', {}, 'Cycle: ', scoreboard.cycle),
      scoreboard.stream),
    banner,
    replay_host,
    el('div', { class: 'live-grid' },
      el('div', { class: 'pitch-col' }, canvas, notice, inject_form),
      el('aside', { class: 'side-col' },
        el('section', { 'aria-labelledby': 'robots-title' }, el('h3', { id: 'robots-title' }, 'Robots'),
          el('div', { class: 'robot-lists' },
            el('div', {}, robot_list_titles.left, robot_lists.left),
            el('div', {}, robot_list_titles.right, robot_lists.right))),
        robot_panel)),
    el('section', { 'aria-labelledby': 'tasks-title' }, el('h3', { id: 'tasks-title' }, 'Tasks'), task_host),
    el('h3', {}, 'Coordinators'),
    el('div', { class: 'panels' },
      el('section', { class: 'panel' }, el('h4', {}, 'Utilities per robot'),
        el('div', { class: 'row' }, el('label', { for: 'util-side' }, 'Team'), utility_side,
          el('label', { for: 'util-target' }, 'Target'), utility_target,
          el('label', { for: 'util-robot' }, 'Show'), utility_robot), utility_host),
      el('section', { class: 'panel' }, el('h4', {}, 'Auction log (newest first)'),
        el('div', { class: 'row' }, el('label', { for: 'auction-task' }, 'Task'), auction_task), auction_host),
      el('section', { class: 'panel' }, el('h4', {}, 'Message traffic'), traffic_host),
      el('section', { class: 'panel' }, el('h4', {}, 'Process events (newest first)'), process_host)),
    el('details', { class: 'stats-box' }, el('summary', {}, 'Rendering statistics'), stats_host));

  const pitch = new Pitch(canvas);
  const loop = new RenderLoop(draw_frame, 22);

  // ---- drawing ----------------------------------------------------------
  function set_text(node, text) {
    if (node.textContent !== text) node.textContent = text;
  }

  function draw_frame(f) {
    pitch.set_frame(f);
    pitch.draw();
    canvas.dataset.robots = f.players.length;
    canvas.dataset.cycle = f.cycle;
    if (f.ball) {
      canvas.dataset.ballX = f.ball.x;
      canvas.dataset.ballY = f.ball.y;
    }
    set_text(scoreboard.score, `${f.score?.left ?? 0} – ${f.score?.right ?? 0}`);
    set_text(scoreboard.mode, fmt.play_mode(f.play_mode));
    set_text(scoreboard.cycle, `${f.cycle} (${fmt.seconds_of(f.cycle)})`);
  }

  window.hamr_console = {
    stats: () => ({ ...loop.stats(), stream: stream.counts() }),
    frame: () => frame && { cycle: frame.cycle, robots: frame.players.length, ball: frame.ball,
      players: frame.players.map((p) => robot_key(p.side, p.unum)) },
    robot_at: (id) => {
      const p = frame?.players.find((q) => robot_key(q.side, q.unum) === id);
      if (!p) return null;
      const [x, y] = pitch.to_px(p.x, p.y);
      return { x, y };
    },
    replay: () => replay && { cycle: replay.clock.cycle, last: replay.clock.last,
      playing: replay.clock.playing, speed: replay.clock.speed },
    point_at: (x, y) => {
      const [px, py] = pitch.to_px(x, y);
      return { x: px, y: py };
    },
  };

  function on_resize() {
    pitch.resize();
    loop.redraw();
  }
  window.addEventListener('resize', on_resize);

  // ---- match and robots -------------------------------------------------
  function team_name(side) {
    return match?.[side]?.name || side;
  }

  function show_match(m) {
    match = m;
    set_text(title, `Match #${m.id}: ${team_name('left')} vs ${team_name('right')}`);
    set_text(status_badge, m.status);
    patch(experiment_host, m.experiment ? experiment_link(m) : null);
    status_badge.className = `status ${kStatusClass[m.status] || ''}`;
    status_badge.dataset.status = m.status;
    set_text(scoreboard.left, `${team_name('left')} (${m.left?.architecture ?? '?'})`);
    set_text(scoreboard.right, `${team_name('right')} (${m.right?.architecture ?? '?'})`);
    set_text(robot_list_titles.left, `Left: ${team_name('left')}`);
    set_text(robot_list_titles.right, `Right: ${team_name('right')}`);
    for (const option of inject.side.options) option.textContent = `${option.value}: ${team_name(option.value)}`;
    for (const option of utility_side.options) option.textContent = team_name(option.value);
    if (!frame) {
      set_text(scoreboard.score, fmt.score(m));
      set_text(scoreboard.mode, fmt.play_mode(m.play_mode));
      set_text(scoreboard.cycle, `${m.cycle ?? 0} (${fmt.seconds_of(m.cycle ?? 0)})`);
    }
    const players = (m.config?.left?.players ?? 11) + (m.config?.right?.players ?? 11);
    loop.set_expected(players);
    stop_button.disabled = kTerminal.has(m.status);
    if (kTerminal.has(m.status)) {
      // Over: no task can be injected any more, and the stream has nothing live to say.
      stream.finished();
      inject_form.hidden = true;
      show_stream_state();
      if (!replay && m.cycle > 0) start_replay(m.cycle);
      banner.hidden = false;
      patch(banner, `The match is ${m.status}${m.error ? ` (${m.error})` : ''}. `,
        el('a', { href: `#/matches/${m.id}/history` }, 'Open its history.'));
    }
  }

  // robot_now(id): the robot as the page shows it: its row from the API
  // (live), or as it stood at the replayed cycle.
  function robot_now(id) {
    const robot = robots.get(id);
    if (!replay) return robot;
    return robot_at(robot || { id }, stored_process.filter((e) => e.robot === id), replay.clock.cycle);
  }

  function robot_state(id) {
    const robot = robot_now(id);
    if (robot?.restart_pending) return 'restart pending';
    return robot?.state || (frame?.players.some((p) => robot_key(p.side, p.unum) === id) ? 'on pitch' : 'unknown');
  }

  // A robot button's changing attributes and its off-the-pitch mark.
  function robot_button_facts(id, side, on_pitch) {
    const state = robot_state(id);
    return {
      'data-state': state,
      'aria-pressed': String(id === selected),
      'aria-label': `${team_name(side)} robot ${id.split('-')[1]}, ${state}${on_pitch.has(id) ? '' : ', off the pitch'}`,
      mark: on_pitch.has(id) ? '' : ' ✕',
    };
  }

  function render_robot_lists() {
    const on_pitch = new Set((frame?.players || []).map((p) => robot_key(p.side, p.unum)));
    for (const side of ['left', 'right']) {
      const ids = new Set([...robots.keys()].filter((k) => k.startsWith(`${side}-`)));
      for (const k of on_pitch) if (k.startsWith(`${side}-`)) ids.add(k);
      const sorted = [...ids].sort((a, b) => Number(a.split('-')[1]) - Number(b.split('-')[1]));
      const buttons = [...robot_lists[side].querySelectorAll('button[data-robot]')];
      if (buttons.length === sorted.length && buttons.every((b, i) => b.dataset.robot === sorted[i])) {
        // The same robots: update the buttons in place, so that a button is
        // never replaced under the pointer of someone clicking it (the
        // list is redrawn on every poll and process change).
        for (const button of buttons) {
          const { mark, ...attrs } = robot_button_facts(button.dataset.robot, side, on_pitch);
          for (const [key, value] of Object.entries(attrs)) button.setAttribute(key, value);
          set_text(button.querySelector('.robot-state'), mark);
        }
        continue;
      }
      const focused = document.activeElement?.dataset?.robot;
      replace(robot_lists[side], sorted.map((id) => {
        const { mark, ...attrs } = robot_button_facts(id, side, on_pitch);
        return el('li', {}, el('button', { type: 'button', class: `robot ${side}`, 'data-robot': id,
          ...attrs, on: { click: () => select(id) } },
        id.split('-')[1], el('span', { class: 'robot-state' }, mark)));
      }));
      if (focused) robot_lists[side].querySelector(`[data-robot="${focused}"]`)?.focus();
    }
    // The "Hand to" choices change only when the side's robots do (an open
    // drop-down is not rebuilt by a poll).
    sync_options(inject.robot, [...robots.keys()].filter((k) => k.startsWith(`${inject.side.value}-`)), (v) => v);
  }

  function held_task(id) {
    const [side, unum] = id.split('-');
    const shown = replay ? replay.tasks.map((t) => task_at(t, replay.clock.cycle)).filter(Boolean) : tasks.values();
    for (const task of shown) {
      if (task.side === side && !task_done(task) && (task.assignees || []).includes(Number(unum))) return task;
    }
    if (replay) return null;
    const robot = robots.get(id);
    return robot?.task ? [...tasks.values()].find((t) => t.id === robot.task) || { id: robot.task } : null;
  }

  // The robot panel is built once per selected robot (and side commanded)
  // and then updated in place, so its buttons stay the same nodes while a
  // user points at them; a rebuild on every poll could swap a button out
  // from under a click.
  let robot_view = null;

  function render_robot_panel() {
    keep_focus(robot_panel, draw_robot_panel);
  }

  function build_robot_panel(id, command_side) {
    const [side, unum_text] = id.split('-');
    const unum = Number(unum_text);
    const labels = ['Process', 'Restarts', 'Exit', 'Task', 'Last utility', 'Stamina', 'Position', 'Last cycle'];
    const values = labels.map(() => el('dd'));
    const view = {
      id, command_side, values,
      title: el('h3', { id: 'robot-title' }),
      kill: el('button', { type: 'button', class: 'danger', id: 'kill-robot',
        on: { click: () => robot_action(id, 'kill') } }, 'Kill'),
      restart: el('button', { type: 'button', id: 'restart-robot',
        on: { click: () => robot_action(id, 'restart') } }, 'Restart'),
    };
    const mark = side !== command_side ? el('button', { type: 'button', id: 'mark-robot',
      on: { click: () => inject_task(command_side, 'mark', { unum }) } },
    `${team_name(command_side)}: mark #${unum}`) : null;
    const details = el('details', {}, el('summary', {}, 'Last log lines'), el('pre', { class: 'log', id: 'robot-log' }, '…'));
    details.addEventListener('toggle', () => { if (details.open) load_log(id); });
    replace(robot_panel, view.title,
      el('dl', { class: 'facts', 'data-robot': id }, labels.map((label, i) => [el('dt', {}, label), values[i]])),
      el('div', { class: 'actions' }, view.kill, view.restart, mark),
      details);
    robot_panel.dataset.robot = id;
    return view;
  }

  function draw_robot_panel() {
    if (!selected) {
      robot_view = null;
      replace(robot_panel, el('h3', { id: 'robot-title' }, 'Selected robot'),
        el('p', { class: 'empty' }, 'Select a robot on the pitch or in the list.'));
      return;
    }
    const command_side = inject.side.value;
    if (robot_view?.id !== selected || robot_view.command_side !== command_side) {
      robot_view = build_robot_panel(selected, command_side);
    }
    const [side, unum_text] = selected.split('-');
    const unum = Number(unum_text);
    const robot = robot_now(selected) || {};
    const player = frame?.players.find((p) => p.side === side && p.unum === unum);
    const task = held_task(selected);
    const utility = log.last_utility(selected);
    const stamina = player?.stamina ?? robot.stamina;
    const exit = robot.exit ? `${fmt.process_exit(robot.state === 'killed' ? 'killed' : 'exited', robot.exit)}${robot.exit.cycle === null || robot.exit.cycle === undefined ? '' : ` at cycle ${robot.exit.cycle}`}` : '—';
    const alive = robot.state === 'running' || robot.state === 'starting';
    const values = [
      fmt.process_state(robot),
      String(robot.restarts ?? 0),
      exit,
      task ? `#${task.id}${task.kind ? ` ${task.kind} (${task.status})` : ''}` : 'none',
      utility ? `${fmt.utility(utility.utility)} for ${utility.what} ${utility.target} at cycle ${utility.cycle}` : '—',
      fmt.stamina(stamina),
      player ? `x ${fmt.metres(player.x)}, y ${fmt.metres(player.y)}, body ${fmt.degrees(player.body)}` : 'not on the pitch',
      fmt.cycles(robot.last_cycle),
    ];
    values.forEach((value, i) => set_text(robot_view.values[i], value));
    set_text(robot_view.title, `${team_name(side)} #${unum}${robot.goalie || player?.goalie ? ' (goalie)' : ''}`);
    robot_view.kill.disabled = !alive || kTerminal.has(match?.status);
    robot_view.restart.disabled = alive || Boolean(robot.restart_pending) || kTerminal.has(match?.status);
  }

  async function load_log(id) {
    try {
      const text = await api.get_text(`/matches/${match_id}/robots/${id}/log`, { tail: 200 });
      const pre = robot_panel.querySelector('#robot-log');
      if (pre) pre.textContent = text || '(empty)';
    } catch (error) {
      show_error(`Reading the log of ${id}`, error);
    }
  }

  function select(id) {
    selected = id;
    // The utility panel shows the selected robot against its team's band.
    utility_side.value = id.split('-')[0];
    utility_robot_wanted = id;
    panels_dirty = true;
    pitch.select(id);
    loop.redraw();
    render_robot_lists();
    render_robot_panel();
  }

  async function robot_action(id, action) {
    try {
      const robot = await api.post(`/matches/${match_id}/robots/${id}/${action}`);
      robots.set(robot.id, robot);
      set_text(notice, action === 'kill' ? `Kill requested for ${id}.` : `Restart requested for ${id}.`);
    } catch (error) {
      show_error(`${action === 'kill' ? 'Killing' : 'Restarting'} ${id}`, error);
    }
    render_robot_lists();
    render_robot_panel();
  }

  async function stop_match() {
    try {
      show_match(await api.post(`/matches/${match_id}/stop`));
      set_text(notice, 'Stop requested.');
    } catch (error) {
      show_error('Stopping the match', error);
    }
  }

  // ---- tasks ----------------------------------------------------------
  function upsert_task(task) {
    tasks.set(`${task.side}-${task.id}`, task);
    panels_dirty = true;
  }

  function render_tasks() {
    keep_focus(task_host, draw_tasks);
  }

  function draw_tasks() {
    if (replay) {
      // The tasks as they stood at the replayed cycle (from their events).
      const cycle = replay.clock.cycle;
      const shown = replay.tasks.map((t) => task_at(t, cycle)).filter(Boolean);
      if (!shown.length) {
        patch(task_host, el('p', { class: 'empty' }, `No task created by cycle ${cycle}.`));
        return;
      }
      patch(task_host, live_task_table(shown, { now: cycle, team_name, on_cancel: null }));
      return;
    }
    if (!tasks.size) {
      patch(task_host, el('p', { class: 'empty' }, 'No task injected yet.'));
      return;
    }
    // Patched, not replaced: the table is redrawn every second, and its
    // Cancel buttons must stay the nodes a user is clicking.
    patch(task_host, live_task_table(tasks.values(), { now: frame?.cycle ?? match?.cycle ?? null,
      team_name, on_cancel: cancel_task }));
  }

  async function cancel_task(task) {
    try {
      upsert_task(await api.del(`/matches/${match_id}/tasks/${task.id}`));
    } catch (error) {
      show_error(`Cancelling task #${task.id}`, error);
    }
    render_tasks();
  }

  async function inject_task(side, kind, params, extra = {}) {
    inject_errors.replaceChildren();
    const body = { side, kind, params, priority: Number(inject.priority.value) || 0,
      deadline_cycles: Number(inject.deadline.value) || 0, robots_needed: Number(inject.needed.value) || 1,
      robot: inject.robot.value || null, ...extra };
    try {
      const task = await api.post(`/matches/${match_id}/tasks`, body);
      upsert_task(task);
      render_tasks();
      set_text(notice, `Injected ${kind} task #${task.id} for ${team_name(side)} (${params_text(task)}).`);
      return task;
    } catch (error) {
      if (error.details?.length) {
        for (const d of error.details) inject_errors.append(el('li', {}, `${d.field}: ${d.message}`));
      }
      show_error(`Injecting a ${kind} task`, error);
      return null;
    }
  }

  function inject_from_form() {
    const side = inject.side.value;
    const kind = inject.kind.value;
    const point = team_frame(side, Number(inject.x.value), Number(inject.y.value));
    const params = {};
    if (kind === 'goto' || kind === 'guard') Object.assign(params, point);
    if (kind === 'guard') params.radius = Number(inject.radius.value);
    if (kind === 'mark' || kind === 'pass_to') params.unum = Number(inject.unum.value);
    if (kind === 'goto' || kind === 'guard') {
      pitch.mark({ x: Number(inject.x.value), y: Number(inject.y.value), radius: kind === 'guard' ? params.radius : 0 });
      loop.redraw();
    }
    return inject_task(side, kind, params);
  }

  canvas.addEventListener('click', (event) => {
    const box = canvas.getBoundingClientRect();
    const hit = pitch.hit(event.clientX - box.left, event.clientY - box.top);
    const side = inject.side.value;
    if (hit.robot) {
      const [robot_side, unum] = hit.robot.split('-');
      select(hit.robot);
      if (robot_side !== side) inject_task(side, 'mark', { unum: Number(unum) });
      return;
    }
    inject.kind.value = click_kind.value;
    inject.x.value = Math.round(hit.x * 10) / 10;
    inject.y.value = Math.round(hit.y * 10) / 10;
    inject_from_form();
  });
  inject.side.addEventListener('change', () => { render_robot_lists(); render_robot_panel(); });

  // ---- coordinator panels -------------------------------------------------
  function sync_options(select_node, values, label) {
    const have = [...select_node.options].slice(1).map((o) => o.value);
    const want = values.map(String);
    if (have.join('|') === want.join('|')) return;
    const keep = select_node.value;
    replace(select_node, select_node.options[0], want.map((v) => el('option', { value: v }, label(v))));
    select_node.value = want.includes(keep) ? keep : '';
  }

  // The message counts the traffic panel shows: the match's totals live, in
  // a replay those up to traffic_cycle.
  let traffic = null;
  let traffic_cycle = null;
  // The robot the utility panel is to show at its next redraw (a selection).
  let utility_robot_wanted = null;
  function render_panels() {
    render_tasks();
    if (selected) render_robot_panel();
    render_stats();
    if (replay && process_cycle !== replay.clock.cycle) {
      // The robots and their process events follow the replayed cycle.
      render_robot_lists();
      render_process_log();
    }
    if (!panels_dirty) return;
    panels_dirty = false;
    const side = utility_side.value;
    sync_options(utility_target, log.targets(side), (v) => v);
    sync_options(auction_task, log.auction_tasks(), (v) => `task ${v}`);
    const series = log.series(side, utility_target.value);
    const robots = [...new Set([...series.map((one) => one.label), ...(selected?.startsWith(`${side}-`) ? [selected] : [])])]
      .sort((a, b) => Number(a.split('-')[1]) - Number(b.split('-')[1]));
    sync_options(utility_robot, robots, (v) => `${v} against the team's band`);
    if (utility_robot_wanted !== null) {
      utility_robot.value = robots.includes(utility_robot_wanted) ? utility_robot_wanted : '';
      utility_robot_wanted = null;
    }
    const xs = series.flatMap((one) => [one.points[0][0], one.points[one.points.length - 1][0]]);
    // Thinned series have points up to span/kSeriesPoints apart: break only well beyond that.
    const gap = Math.max(kUtilityGap, xs.length ? (3 * (Math.max(...xs) - Math.min(...xs))) / kSeriesPoints : 0);
    const robot = utility_robot.value;
    // Patched, not rebuilt: the nodes that stay keep their identity (and a
    // list its scroll position) from one redraw to the next.
    patch(utility_host, robot
      ? band_chart({ title: `Utility of ${robot} against ${team_name(side)}'s band`, points: series_band(series, robot),
        robot, y_label: 'utility', band_label: 'team: lowest to highest', kind: 'utility-band', width: 560, height: 220 })
      : line_chart({ title: `Utility per robot, ${team_name(side)}`, series, x_label: 'cycle', y_label: 'utility', gap }));
    const task = auction_task.value === '' ? null : Number(auction_task.value);
    const rows = log.auction(task).slice(0, 100);
    patch(auction_host, rows.length ? el('ol', { class: 'auction-log' }, rows.map((r) => el('li', { class: r.type },
      el('span', { class: 'cyc' }, `c${r.cycle}`), ' ',
      r.type === 'bid'
        ? `${team_name(r.side)}: bid of #${r.bidder} on task ${r.task}: utility ${fmt.utility(r.utility)} — ${r.heard_by.length ? `heard by ${r.heard_by.map((u) => `#${u}`).join(', ')}` : 'heard by no team-mate yet'}`
        : `${team_name(r.side)}: task ${r.task} awarded to ${r.assignees.map((u) => `#${u}`).join(', ') || 'nobody'}${r.reassigned ? ' (reassigned)' : ''} — reported by ${r.reported_by.map((u) => `#${u}`).join(', ')}`)))
      : el('p', { class: 'empty' }, 'No bid or award yet.'));
    if (traffic) {
      const names = { left: team_name('left'), right: team_name('right') };
      patch(traffic_host, traffic_chart(traffic, names,
        traffic_cycle === null ? undefined : `Messages per layer up to cycle ${traffic_cycle} (count)`));
      if (traffic_cycle !== null) traffic_host.dataset.cycle = traffic_cycle;
    }
    render_process_log();
  }

  function render_stats() {
    const s = loop.stats();
    set_text(stats_host, `frames received ${s.frames_received}, drawn ${s.frames_drawn}, superseded ${s.frames_superseded}; `
      + `animation frames ${s.animation_frames}, dropped ${s.animation_frames_dropped}; draw ${s.draw_ms_mean.toFixed(2)} ms mean, `
      + `${s.draw_ms_max.toFixed(2)} ms max; first full render ${s.first_full_render_ms === null ? '—' : fmt.ms(s.first_full_render_ms)} after page start`);
  }

  // The process events, newest first: all of them live, those up to the
  // replayed cycle in a replay. Patched in place.
  let process_cycle = null;
  function render_process_log() {
    const cycle = replay ? replay.clock.cycle : null;
    const shown = replay ? stored_process.filter((e) => e.cycle <= cycle).slice(-kKeep).reverse().map(stored_process_line)
      : process_events;
    patch(process_host, shown.length ? shown.slice(0, kKeep).map((e) => el('li', { class: e.kind }, e.text))
      : el('li', { class: 'empty' }, replay ? `No process event by cycle ${cycle}.` : 'No process event yet.'));
    process_cycle = cycle;
  }

  function stored_process_line(e) {
    return { kind: e.kind, text: `c${e.cycle} ${e.robot ?? ''} ${fmt.process_event(e.kind, e.data || {})}` };
  }

  function add_process_event(kind, text) {
    process_events.unshift({ kind, text });
    if (process_events.length > kKeep) process_events.length = kKeep;
    panels_dirty = true;
  }

  // ---- replay -----------------------------------------------------------
  // A match that is over is replayed from its stored RCG: play, pause,
  // speed, seek by cycle (slider) and by event. The controls are built once
  // and updated in place; the Coordinator panels are reloaded from the
  // history up to the replayed cycle when it is paused or sought and every
  // kReplayHistoryMs while it plays.
  const kReplayTickMs = 100;
  const kReplayHistoryMs = 3000;
  let replay = null;

  function start_replay(last_cycle) {
    const clock = new ReplayClock(last_cycle);
    const frames = new ReplayFrames(
      (from, to) => api.get(`/matches/${match_id}/frames`, { from, to }),
      () => { if (!replay.unavailable) show_replay_cycle(); },
      (error) => replay_failed(error));
    const play = el('button', { type: 'button', id: 'replay-play', class: 'primary',
      on: { click: () => { (clock.playing ? clock.pause() : clock.play()); replay_moved(true); } } }, 'Play');
    const speed = el('select', { id: 'replay-speed',
      on: { change: () => { clock.speed = Number(speed.value); } } },
    kReplaySpeeds.map((v) => el('option', { value: v }, `${v}×`)));
    const slider = el('input', { id: 'replay-cycle', type: 'range', min: 0, max: clock.last, step: 1, value: 0,
      'aria-valuetext': 'cycle 0', on: { input: () => { clock.seek(slider.value); replay_moved(true); } } });
    const at = el('output', { id: 'replay-at', for: 'replay-cycle' });
    const jump = el('select', { id: 'replay-event',
      on: { change: () => { if (jump.value !== '') { clock.seek(jump.value); replay_moved(true); } } } },
    el('option', { value: '' }, 'Jump to an event…'));
    replace(replay_host, el('h3', {}, 'Replay'),
      el('div', { class: 'row' }, play,
        el('label', { for: 'replay-speed' }, 'Speed'), speed,
        el('label', { for: 'replay-cycle' }, 'Cycle'), slider, at,
        el('label', { for: 'replay-event' }, 'Event'), jump));
    replay_host.hidden = false;
    inject_form.hidden = true;
    const counts = new ReplayTraffic((from, to) => api.get(`/matches/${match_id}/message-counts`, { from, to })
      .then((answer) => answer.messages));
    replay = { clock, frames, counts, play, slider, at, jump, tasks: [], history_at: -1, history_ms: 0,
      history_busy: false };
    timers.push(setInterval(() => {
      if (closed || !clock.playing) return;
      clock.advance(kReplayTickMs);
      replay_moved(!clock.playing);
    }, kReplayTickMs));
    load_seek_events();
    replay_moved(true);
  }

  // A page that could not be read pauses the replay (no error per tick); a
  // match without a readable game log says so in place of the controls.
  function replay_failed(error) {
    replay.clock.pause();
    if (error.code === 'log.not_found' || error.code === 'log.unreadable') {
      replay.unavailable = true;
      replace(replay_host, el('p', { class: 'empty', id: 'replay-unavailable' }, `Nothing to replay: ${error.message}`));
      return;
    }
    show_replay_cycle();
    show_error('Reading the replay frames', error);
  }

  async function load_seek_events() {
    try {
      const [goals, kills, task_page] = await Promise.all([latest('events', { kind: 'goal' }),
        latest('events', { kind: 'robot_killed' }), api.get(`/matches/${match_id}/tasks`, { limit: 1000 })]);
      const events = seek_events(goals, kills, task_page.items, team_name);
      replay.jump.append(...events.map((e) => el('option', { value: e.cycle, 'data-kind': e.kind },
        `c${e.cycle} ${e.text}`)));
      replay.tasks = await Promise.all(task_page.items.slice(0, 100)
        .map((t) => api.get(`/matches/${match_id}/tasks/${t.id}`)));
      render_tasks();
    } catch (error) {
      show_error('Loading the events and tasks of the replay', error);
    }
  }

  // After the clock moved: draw its cycle, update the controls, and reload
  // the panels' history up to it when `settled` (paused or sought) or when
  // the last reload is kReplayHistoryMs old.
  function replay_moved(settled) {
    if (replay.unavailable) return;
    show_replay_cycle();
    const now = performance.now();
    if (settled || now - replay.history_ms >= kReplayHistoryMs) {
      replay.history_ms = now;
      load_history_until(replay.clock.cycle);
    }
    if (settled) render_panels();
  }

  function show_replay_cycle() {
    const { clock } = replay;
    set_text(replay.play, clock.playing ? 'Pause' : 'Play');
    replay.play.setAttribute('aria-pressed', String(clock.playing));
    if (Number(replay.slider.value) !== clock.cycle) replay.slider.value = clock.cycle;
    replay.slider.setAttribute('aria-valuetext', `cycle ${clock.cycle}`);
    set_text(replay.at, `${clock.cycle} of ${clock.last} (${fmt.seconds_of(clock.cycle)})`);
    const f = replay.frames.frame_at(clock.cycle);
    if (f && f !== frame) {
      const count_changed = !frame || frame.players.length !== f.players.length;
      frame = f;
      loop.offer(f);
      if (count_changed) render_robot_lists();
    }
  }

  // The Coordinator panels as they were at `cycle`: the newest 1000
  // utilities, bids and awards up to it, and the messages counted up to it.
  async function load_history_until(cycle) {
    if (replay.history_busy || replay.history_at === cycle) return;
    replay.history_busy = true;
    try {
      const to = { to: cycle };
      const [utilities, bids, awards, messages] = await Promise.all([latest('utilities', to), latest('bids', to),
        latest('awards', to), replay.counts.until(cycle)]);
      log = new CoordinatorLog().add_history(utilities, bids, awards);
      traffic = messages;
      traffic_cycle = cycle;
      replay.history_at = cycle;
      panels_dirty = true;
      render_panels();
    } catch (error) {
      show_error('Loading the Coordinator history of the replayed cycle', error);
    } finally {
      replay.history_busy = false;
    }
    if (!replay.clock.playing && replay.clock.cycle !== cycle) load_history_until(replay.clock.cycle);
  }

  // ---- stream ---------------------------------------------------------
  const stream = new MatchStream(match_id, {
    frame: (message) => {
      if (replay) return;
      const first = !frame;
      const count_changed = frame && frame.players.length !== message.players.length;
      frame = message;
      loop.offer(message);
      if (first || count_changed) render_robot_lists();
    },
    telemetry: (message) => {
      if (log.from_telemetry(message.robot, message.event)) panels_dirty = true;
      if (resync_rows) resync_rows.push([message.robot, message.event]);
      const e = message.event || {};
      if (e.event === 'control_error') add_process_event('control_error', `c${e.cycle} ${message.robot} refused a control line: ${e.code} ${e.message}`);
      if (e.event === 'telemetry_overflow') add_process_event('telemetry_overflow', `c${e.cycle} ${message.robot} dropped ${e.dropped} telemetry events (${e.dropped_total} in all)`);
    },
    process: (message) => {
      const robot = robots.get(message.robot) || { id: message.robot };
      robots.set(message.robot, { ...robot, state: message.state, pid: message.pid ?? robot.pid,
        killed_by_request: message.killed_by_request ?? robot.killed_by_request,
        restart_pending: message.restart_pending ?? null });
      const how = [fmt.process_exit(message.state, message), message.killed_by_request ? 'on request' : '',
        message.pid ? `pid ${message.pid}` : '', message.restart_pending ? `restart pending: ${message.restart_pending}` : '']
        .filter(Boolean).join(', ');
      add_process_event(message.state, `${new Date().toLocaleTimeString()} ${message.robot} ${how}`);
      render_robot_lists();
    },
    status: (message) => {
      show_match({ ...(match || {}), status: message.status, cycle: message.cycle,
        left: { ...(match?.left || {}), score: message.score?.left }, right: { ...(match?.right || {}), score: message.score?.right } });
    },
    task: (message) => upsert_task(message.task),
    gap: (message) => {
      if (replay) return;
      add_process_event('stream_gap', `${new Date().toLocaleTimeString()} the stream dropped ${message.dropped} events `
        + 'this page read too slowly; the Coordinator panels are read again from the history');
      resync_coordinator_log();
    },
  }, (state) => { stream_state = state; show_stream_state(); },
  (error) => show_error('Live stream', error), kTelemetryKinds);

  // The stream's state while the match runs; once it is over, that it ended.
  let stream_state = 'connecting';
  function show_stream_state() {
    const over = match && kTerminal.has(match.status);
    set_text(scoreboard.stream, over ? `stream: ended (match ${match.status})` : `stream: ${stream_state}`);
  }

  // ---- loading and polling ----------------------------------------------
  async function load_match() {
    try {
      show_match(await api.get(`/matches/${match_id}`));
    } catch (error) {
      show_error(`Loading match #${match_id}`, error);
    }
  }

  async function load_robots() {
    try {
      const page = await api.get(`/matches/${match_id}/robots`);
      for (const robot of page.items) robots.set(robot.id, robot);
      render_robot_lists();
      panels_dirty = true;
    } catch (error) {
      show_error('Loading robots', error);
    }
  }

  async function load_tasks() {
    try {
      const page = await api.get(`/matches/${match_id}/tasks`, { limit: 1000 });
      for (const task of page.items) upsert_task(task);
    } catch (error) {
      show_error('Loading tasks', error);
    }
  }

  // The match's message totals, while it is not replayed (a replay counts
  // up to its cycle in load_history_until).
  async function load_summary() {
    if (replay) return;
    try {
      const summary = await api.get(`/matches/${match_id}/summary`);
      if (replay) return;
      traffic = summary.messages;
      panels_dirty = true;
    } catch (error) {
      show_error('Loading message counts', error);
    }
  }

  // After a gap in the stream (the manager dropped events this page read
  // too slowly) the Coordinator panels are built again from the stored
  // history, the telemetry that arrives meanwhile filed on top (a report
  // in both is one entry). A gap during the reading reads once more.
  let resync_rows = null;
  let resync_again = false;
  async function resync_coordinator_log() {
    if (resync_rows) {
      resync_again = true;
      return;
    }
    resync_rows = [];
    try {
      const [utilities, bids, awards] = await Promise.all([latest('utilities'), latest('bids'), latest('awards')]);
      const fresh = new CoordinatorLog().add_history(utilities, bids, awards);
      for (const [robot, event] of resync_rows) fresh.from_telemetry(robot, event);
      log = fresh;
      panels_dirty = true;
    } catch (error) {
      show_error('Reading the Coordinator history again after a gap in the stream', error);
    } finally {
      resync_rows = null;
    }
    if (resync_again && !closed) {
      resync_again = false;
      resync_coordinator_log();
    }
  }

  // latest(kind) reads the newest page (up to 1000 rows) of a history kind.
  async function latest(kind, query = {}) {
    const head = await api.get(`/matches/${match_id}/${kind}`, { ...query, limit: 1 });
    const offset = Math.max(0, head.total - 1000);
    return (await api.get(`/matches/${match_id}/${kind}`, { ...query, limit: 1000, offset })).items;
  }

  async function load_history() {
    try {
      const [utilities, bids, awards] = await Promise.all([latest('utilities'), latest('bids'), latest('awards')]);
      // A replay shows the history up to its own cycle instead (load_history_until).
      if (!replay) log.add_history(utilities, bids, awards);
      const events = (await Promise.all(kProcessKinds.map((kind) => latest('events', { kind })))).flat()
        .sort((a, b) => a.cycle - b.cycle);
      for (const e of events) {
        const line = stored_process_line(e);
        add_process_event(line.kind, line.text);
      }
      stored_process = events;
      if (replay) render_robot_lists();
      panels_dirty = true;
    } catch (error) {
      show_error('Loading the Coordinator history', error);
    }
  }

  // every(ms, fn) runs fn every ms while the page is shown; a run whose
  // previous call has not finished is skipped, so a slow manager never
  // gets a pile of the same requests.
  function every(ms, fn) {
    let busy = false;
    timers.push(setInterval(async () => {
      if (busy || document.hidden || closed) return;
      busy = true;
      try {
        await fn();
      } finally {
        busy = false;
      }
    }, ms));
  }

  render_robot_panel();
  loop.start();
  stream.open();
  load_match();
  load_robots();
  load_tasks();
  load_summary();
  load_history();
  every(kPanelMs, render_panels);
  every(kPollMs, load_robots);
  every(kPollMs, load_tasks);
  every(5000, load_summary);
  every(5000, () => (!match || !kTerminal.has(match.status) ? load_match() : null));

  return () => {
    closed = true;
    api.abort();
    stream.close();
    loop.stop();
    for (const t of timers) clearInterval(t);
    window.removeEventListener('resize', on_resize);
    delete window.hamr_console;
  };
}
