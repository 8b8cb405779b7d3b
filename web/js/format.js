// Number and time formatting with units, shared by every page. The simulator
// runs 10 cycles per simulated second (rcssserver's default).

export const kCyclesPerSecond = 10;

const na = '—';

export const cycles = (n) => (n === null || n === undefined ? na : `${n} cycles`);

// seconds_of(cycles) formats a cycle count as simulated seconds.
export const seconds_of = (n) => (n === null || n === undefined ? na : `${(n / kCyclesPerSecond).toFixed(1)} s`);

// cycle_span(n) "14 cycles (1.4 s)".
export const cycle_span = (n) => (n === null || n === undefined ? na : `${cycles(n)} (${seconds_of(n)})`);

export const metres = (v) => (v === null || v === undefined ? na : `${Number(v).toFixed(1)} m`);

export const degrees = (v) => (v === null || v === undefined ? na : `${Math.round(v)}°`);

export const stamina = (v) => (v === null || v === undefined ? na : `${Math.round(v)} (of 8000)`);

export const utility = (v) => (v === null || v === undefined ? na : Number(v).toFixed(1));

export const ms = (v) => `${Math.round(v)} ms`;

// when(iso) shows an ISO time stamp in the person's locale, '—' for null.
export function when(iso) {
  if (!iso) return na;
  const date = new Date(iso);
  return Number.isNaN(date.getTime()) ? iso : date.toLocaleString();
}

// score(match) "2 – 0".
export const score = (match) => `${match.left?.score ?? 0} – ${match.right?.score ?? 0}`;

// Play modes as people say them: "kick_off_r" → "kick-off, right",
// "goal_l" → "goal, left", "play_on" → "play on".
const kModeWords = { kick_off: 'kick-off', before_kick_off: 'before kick-off', play_on: 'play on',
  time_over: 'time over', drop_ball: 'drop ball' };
export function play_mode(mode) {
  if (!mode) return na;
  const match = /^(.*?)_(l|r)(?:_\d+)?$/.exec(String(mode));
  const [base, side] = match ? [match[1], match[2] === 'l' ? 'left' : 'right'] : [String(mode), null];
  const words = kModeWords[base] ?? base.replaceAll('_', ' ');
  return side ? `${words}, ${side}` : words;
}

// process_exit(how, exit) "exited with code 3", "killed by signal 9" (how:
// what happened, exit: {code, signal}), as hamrctl watch says it; just
// `how` when neither is known.
export function process_exit(how, exit) {
  if (exit?.signal !== null && exit?.signal !== undefined) return `${how} by signal ${exit.signal}`;
  if (exit?.code !== null && exit?.code !== undefined) return `${how} with code ${exit.code}`;
  return how;
}

// process_event(kind, data) describes a stored robot_* event: "started,
// pid 4121", "exited with code 3", "killed by signal 9, held task #3".
export function process_event(kind, data = {}) {
  if (kind === 'restart_pending') return `restart pending${data?.reason ? `: ${data.reason}` : ''}`;
  if (kind === 'restart_cancelled') return 'restart cancelled';
  const how = kind.replace('robot_', '');
  const parts = [kind === 'robot_exited' || kind === 'robot_killed' ? process_exit(how, data) : how];
  if (data?.pid) parts.push(`pid ${data.pid}`);
  const tasks = (data?.tasks || []).map((t) => `#${t?.id ?? t}`);
  if (tasks.length) parts.push(`held task${tasks.length > 1 ? 's' : ''} ${tasks.join(', ')}`);
  return parts.join(', ');
}

// event_text(event, team_name) describes a stored event in words: "goal,
// HAMR (1:0)", "play on → free kick, left", "killed by signal 9",
// "replan (sequencer): no play"; other kinds their fields as words
// ("match started: player port 31003, seed 5"), never JSON.
export function event_text(event, team_name = (side) => side) {
  const data = event.data || {};
  if (event.kind === 'goal') {
    return `goal, ${team_name(data.side)}${data.score ? ` (${data.score.left}:${data.score.right})` : ''}`;
  }
  if (event.kind === 'play_mode') return `${play_mode(data.from)} → ${play_mode(data.to)}`;
  if (String(event.kind).startsWith('robot_') || String(event.kind).startsWith('restart_')) return process_event(event.kind, data);
  const kind = String(event.kind).replaceAll('_', ' ');
  if (event.kind === 'replan') return `replan (${data.layer ?? 'a layer'}): ${String(data.reason ?? 'no reason').replaceAll('_', ' ')}`;
  if (event.kind === 'play') {
    return [`play ${data.type ?? '?'}`, data.formation ? `formation ${data.formation}` : '',
      Number.isInteger(data.handler) && data.handler > 0 ? `handler #${data.handler}` : '',
      data.deadline ? `deadline ${data.deadline} cycles` : ''].filter(Boolean).join(', ');
  }
  if (typeof data.text === 'string' && Object.keys(data).length === 1) return `${kind}: ${data.text}`;
  // Any other kind: its fields as words, never JSON.
  const value = (v) => (v === null || v === undefined ? 'none' : typeof v === 'object' ? JSON.stringify(v).replace(/[{}"]/g, '') : String(v));
  const fields = Object.entries(data).map(([k, v]) => `${k.replaceAll('_', ' ')} ${value(v)}`);
  return fields.length ? `${kind}: ${fields.join(', ')}` : kind;
}

// process_state(robot) describes a robot's process as GET …/robots and the
// stream's process messages give it: "killed, killed on request, restart
// pending: the server refuses …" (restart_pending: why a restart waits for
// the next stoppage).
export function process_state(robot) {
  const parts = [robot.state ?? 'unknown'];
  if (robot.pid) parts.push(`pid ${robot.pid}`);
  if (robot.killed_by_request) parts.push('killed on request');
  if (robot.restart_pending) parts.push(`restart pending: ${robot.restart_pending}`);
  return parts.join(', ');
}

// task_status(task) "expired (match finished)": the status, with why the
// task ended once it is final.
export const task_status = (task) => (task.end_reason ? `${task.status} (${task.end_reason})` : (task.status || na));

// holders(task) "#6, #4": the task's assignees, or when it has none left
// (done, failed) the last ones its events named, marked "(held)".
export function holders(task) {
  const list = (units) => units.map((u) => `#${u}`).join(', ');
  if (task.assignees?.length) return list(task.assignees);
  const last = [...(task.events || [])].reverse().find((e) => e.assignees?.length);
  return last ? `${list(last.assignees)} (held)` : na;
}

// lifecycle(task) "bidding → awarded → underway": the statuses its events
// moved it through (the manager's lifecycle: reports it did not apply, such
// as a team-mate's after the task ended, are history, not steps), repeats
// (several robots report each change) collapsed, at most the last six.
export function lifecycle(task) {
  const steps = [];
  for (const e of task.events || []) {
    if (e.applied === false) continue;
    if (steps.length === 0 && e.from) steps.push(e.from);
    if (steps[steps.length - 1] !== e.to) steps.push(e.to);
  }
  if (steps.length === 0) return task.status || na;
  return (steps.length > 6 ? ['…', ...steps.slice(-6)] : steps).join(' → ');
}
