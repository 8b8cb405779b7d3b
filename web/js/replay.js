// Replay of a match that is over, from its stored RCG through
// GET /matches/{id}/frames: a clock that turns play, pause, speed and seeks
// into a cycle, and a bounded cache of frame pages that fetches the page
// under the clock and the next one ahead. No DOM; owned by the live page.
// Single-threaded (the page's event loop).

export const kReplaySpeeds = [1, 4, 16];
export const kCyclesPerSecond = 10;
const kPageCycles = 300;
const kPagesKept = 4;

// The replayed cycle: 0..last, advancing kCyclesPerSecond × speed cycles a
// second while playing and stopping at the last cycle.
export class ReplayClock {
  constructor(last_cycle) {
    this.last_ = Math.max(0, last_cycle);
    this.position_ = 0;
    this.speed = 1;
    this.playing = false;
  }

  get cycle() {
    return Math.floor(this.position_);
  }

  get last() {
    return this.last_;
  }

  // advance(ms) moves the clock on by ms of wall time while playing; at the
  // last cycle it pauses. Returns whether the cycle changed.
  advance(ms) {
    if (!this.playing) return false;
    const before = this.cycle;
    this.position_ = Math.min(this.last_, this.position_ + (ms / 1000) * kCyclesPerSecond * this.speed);
    if (this.position_ >= this.last_) this.playing = false;
    return this.cycle !== before;
  }

  seek(cycle) {
    this.position_ = Math.max(0, Math.min(this.last_, Math.floor(Number(cycle) || 0)));
  }

  // play() from the end starts again from cycle 0.
  play() {
    if (this.position_ >= this.last_) this.position_ = 0;
    this.playing = true;
  }

  pause() {
    this.playing = false;
  }
}

// Pages of kPageCycles cycles, aligned on multiples of it, fetched with
// fetch_page(from, to) → Promise<{frames, next}> and kept for the
// kPagesKept most recently used. on_loaded() is called after a page arrives
// (the page then draws the cycle it waited for); on_error(error) when a
// fetch fails (that page is asked again on the next frame_at).
export class ReplayFrames {
  constructor(fetch_page, on_loaded, on_error) {
    this.fetch_ = fetch_page;
    this.on_loaded_ = on_loaded;
    this.on_error_ = on_error;
    this.pages_ = new Map();
    this.loading_ = new Set();
  }

  // frame_at(cycle) is the frame of that cycle, or of the latest cycle
  // before it that the log shows on the same page; null while the page
  // loads. Also fetches the next page once the cycle is in the second half
  // of its own.
  frame_at(cycle) {
    const start = Math.floor(cycle / kPageCycles) * kPageCycles;
    if (cycle - start >= kPageCycles / 2) this.load_(start + kPageCycles);
    const page = this.pages_.get(start);
    if (!page) {
      this.load_(start);
      return null;
    }
    this.pages_.delete(start);
    this.pages_.set(start, page);
    let found = null;
    for (const frame of page) {
      if (frame.cycle > cycle) break;
      found = frame;
    }
    return found ?? page[0] ?? null;
  }

  async load_(start) {
    if (this.pages_.has(start) || this.loading_.has(start)) return;
    this.loading_.add(start);
    try {
      const answer = await this.fetch_(start, start + kPageCycles - 1);
      this.pages_.set(start, answer.frames);
      while (this.pages_.size > kPagesKept) this.pages_.delete(this.pages_.keys().next().value);
      this.on_loaded_();
    } catch (error) {
      this.on_error_(error);
    } finally {
      this.loading_.delete(start);
    }
  }
}

// seek_events(goals, kills, tasks) are the moments a replay can jump to,
// in cycle order: goals (events kind goal), kills (robot_killed) and task
// awards (the tasks' awarded_cycle), each {cycle, kind, text}.
export function seek_events(goals, kills, tasks, team_name = (side) => side) {
  const events = [
    ...goals.map((e) => ({ cycle: e.cycle, kind: 'goal',
      text: `goal${e.data?.side ? ` ${team_name(e.data.side)}` : ''}${e.data?.score ? ` (${e.data.score.left}:${e.data.score.right})` : ''}` })),
    ...kills.map((e) => ({ cycle: e.cycle, kind: 'kill', text: `${e.robot ?? 'a robot'} killed` })),
    ...tasks.filter((t) => Number.isInteger(t.awarded_cycle)).map((t) => ({ cycle: t.awarded_cycle, kind: 'award',
      text: `task ${t.id} ${t.kind ?? ''} awarded to ${(t.assignees || []).map((u) => `#${u}`).join(', ') || 'a robot'}`.replace('  ', ' ') })),
  ];
  return events.sort((a, b) => a.cycle - b.cycle || a.kind.localeCompare(b.kind));
}

const kFinal = new Set(['completed', 'failed', 'cancelled', 'expired']);

// task_at(task, cycle): the task (with its `events`, as GET …/tasks/{id}
// gives it) as it stood at `cycle`: null before it was created; as it ended
// once it had; else its status and holders from its last applied event up
// to the cycle ('queued' before any), with only those events.
export function task_at(task, cycle) {
  if (!(Number.isInteger(task.created_cycle) && task.created_cycle <= cycle)) return null;
  if (Number.isInteger(task.ended_cycle) && task.ended_cycle <= cycle) return task;
  const events = (task.events || []).filter((e) => e.cycle <= cycle);
  const applied = events.filter((e) => e.applied !== false);
  const last = applied[applied.length - 1];
  const status = last?.to ?? 'queued';
  return { ...task, events, status, assignees: last?.assignees ?? [], final: kFinal.has(status),
    end_reason: null, ended_cycle: null,
    awarded_cycle: Number.isInteger(task.awarded_cycle) && task.awarded_cycle <= cycle ? task.awarded_cycle : null };
}

// robot_at(robot, events, cycle): the robot (GET …/robots item, or {id})
// as it stood at `cycle`, from its stored process events (robot_started,
// robot_restarted, robot_killed, robot_exited, restart_pending,
// restart_cancelled) in cycle order: state ('starting' before any), pid,
// restarts, exit {code, signal, cycle}, restart_pending, killed_by_request.
// The stamina, task and last cycle of the robot's row are the match's end,
// not the cycle's: they are left out.
export function robot_at(robot, events, cycle) {
  const at = { ...robot, state: 'starting', pid: null, restarts: 0, exit: null, restart_pending: null,
    killed_by_request: false, stamina: undefined, task: null, last_cycle: null };
  for (const e of events) {
    if (e.cycle > cycle) break;
    const data = e.data || {};
    if (e.kind === 'robot_started' || e.kind === 'robot_restarted') {
      Object.assign(at, { state: 'running', pid: data.pid ?? null, exit: null, restart_pending: null, killed_by_request: false });
      if (e.kind === 'robot_restarted') at.restarts += 1;
    } else if (e.kind === 'robot_killed' || e.kind === 'robot_exited') {
      Object.assign(at, { state: e.kind === 'robot_killed' ? 'killed' : 'exited', pid: null,
        exit: { code: data.code ?? null, signal: data.signal ?? null, cycle: e.cycle } });
      if (e.kind === 'robot_killed') at.killed_by_request = true;
    } else if (e.kind === 'restart_pending') {
      at.restart_pending = data.reason ?? 'waiting for a stoppage';
    } else if (e.kind === 'restart_cancelled') {
      at.restart_pending = null;
    }
  }
  return at;
}

// add_message_counts(parts) sums summaries' `messages` objects ({left:
// {layer: {sent, heard, blocked}}, right: …}) into one of the same shape,
// each side's layers in name order (as the summary lists them).
export function add_message_counts(parts) {
  const out = { left: {}, right: {} };
  for (const side of ['left', 'right']) {
    const sums = {};
    for (const part of parts) {
      for (const [layer, counts] of Object.entries(part?.[side] || {})) {
        const sum = sums[layer] ?? (sums[layer] = { sent: 0, heard: 0, blocked: 0 });
        for (const k of ['sent', 'heard', 'blocked']) sum[k] += counts[k] || 0;
      }
    }
    for (const layer of Object.keys(sums).sort()) out[side][layer] = sums[layer];
  }
  return out;
}

export const kCountCycles = 1000;

// The messages per side and layer from cycle 0 up to a replayed cycle, from
// windows of GET /matches/{id}/message-counts: fetch_counts(from, to) →
// Promise<messages>. The windows of kCountCycles cycles aligned on multiples
// of it that end before the cycle are asked once and kept (the history of a
// match that is over does not change); the window the cycle is in is asked
// up to the cycle each time.
export class ReplayTraffic {
  constructor(fetch_counts) {
    this.fetch_ = fetch_counts;
    this.windows_ = new Map();
  }

  async until(cycle) {
    const start = Math.floor(cycle / kCountCycles) * kCountCycles;
    const whole = [];
    for (let from = 0; from < start; from += kCountCycles) whole.push(from);
    const [partial, ...kept] = await Promise.all([this.fetch_(start, cycle),
      ...whole.map(async (from) => {
        if (!this.windows_.has(from)) this.windows_.set(from, await this.fetch_(from, from + kCountCycles - 1));
        return this.windows_.get(from);
      })]);
    return add_message_counts([...kept, partial]);
  }
}
